//! Batch conversions agree with the single-rotation functions for every
//! pair of representations, in native builds (one lane) and in wasm
//! (`wasm-pack test --node`: two SIMD lanes), and refuse what they refuse.
//! Measured as rotation angles (atan2) or component differences.

use std::f64::consts::PI;

use rotkit::batch::{apply_rotations, compose_rotations, convert, BatchOptions, Representation};
use rotkit::{
    from_axis_angle, from_euler, from_matrix, from_rotation_vector, to_axis_angle, to_euler, to_matrix,
    to_rotation_vector, EulerSequence, Rotation,
};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::Lcg;

impl Lcg {
    /// The rotation of a quaternion uniform in [−1, 1)⁴.
    fn rotation(&mut self) -> Rotation {
        let q = [0; 4].map(|_| self.uniform(-1.0, 1.0));
        Rotation::from_quaternion(q, false).unwrap()
    }
}

fn representations() -> Vec<Representation> {
    let mut all = vec![
        Representation::Quaternion,
        Representation::Matrix,
        Representation::AxisAngle,
        Representation::RotationVector,
    ];
    all.extend(EulerSequence::all().map(Representation::Euler));
    all
}

/// The single-rotation encoding of `r` in `rep` (angles in degrees if asked).
fn encode(r: Rotation, rep: Representation, opts: BatchOptions) -> (Vec<f64>, bool) {
    let deg = |x: f64| if opts.degrees { x.to_degrees() } else { x };
    match rep {
        Representation::Quaternion => (r.to_quaternion(opts.scalar_first).to_vec(), false),
        Representation::Euler(seq) => {
            let e = to_euler(r, seq);
            (e.angles.map(deg).to_vec(), e.gimbal_lock)
        }
        Representation::Matrix => (to_matrix(r).to_vec(), false),
        Representation::AxisAngle => {
            let aa = to_axis_angle(r);
            (vec![aa.axis[0], aa.axis[1], aa.axis[2], deg(aa.angle)], false)
        }
        Representation::RotationVector => (to_rotation_vector(r).map(deg).to_vec(), false),
    }
}

/// The rotation an encoded item stands for, through the single functions.
fn decode(item: &[f64], rep: Representation, opts: BatchOptions) -> Rotation {
    let rad = |x: f64| if opts.degrees { x.to_radians() } else { x };
    match rep {
        Representation::Quaternion => {
            Rotation::from_quaternion([item[0], item[1], item[2], item[3]], opts.scalar_first).unwrap()
        }
        Representation::Euler(seq) => from_euler(seq, [rad(item[0]), rad(item[1]), rad(item[2])]).unwrap(),
        Representation::Matrix => from_matrix(item.try_into().unwrap(), false).unwrap(),
        Representation::AxisAngle => from_axis_angle([item[0], item[1], item[2]], rad(item[3])).unwrap(),
        Representation::RotationVector => {
            from_rotation_vector([rad(item[0]), rad(item[1]), rad(item[2])]).unwrap()
        }
    }
}

#[test]
fn every_pair_agrees_with_the_single_functions() {
    let mut rng = Lcg(7);
    let n = 41; // odd: the last item takes the one-lane path in wasm
    for opts in [
        BatchOptions::default(),
        BatchOptions {
            degrees: true,
            scalar_first: true,
            ..BatchOptions::default()
        },
    ] {
        let rotations: Vec<Rotation> = (0..n).map(|_| rng.rotation()).collect();
        for from in representations() {
            let input: Vec<f64> = rotations.iter().flat_map(|r| encode(*r, from, opts).0).collect();
            for to in representations() {
                let mut out = vec![0.0; n * to.stride()];
                let mut flags = vec![7u8; n];
                convert(from, to, &input, &mut out, Some(&mut flags), opts).unwrap();
                for i in 0..n {
                    let item = &input[i * from.stride()..(i + 1) * from.stride()];
                    let (want, lock) = encode(decode(item, from, opts), to, opts);
                    let got = &out[i * to.stride()..(i + 1) * to.stride()];
                    let err = decode(got, to, opts).angle_to(decode(&want, to, opts));
                    assert!(
                        err <= 4e-15,
                        "{from:?} → {to:?} item {i}: {got:?} vs {want:?} ({err:e} rad)"
                    );
                    assert_eq!(flags[i], u8::from(lock), "{from:?} → {to:?} item {i}");
                }
            }
        }
    }
}

#[test]
fn quaternion_to_matrix_batch_gives_the_bits_of_to_matrix() {
    // Unit, not normalized, negated and exactly representable quarter-turn
    // quaternions, an odd count (the last item is a pair with itself in
    // wasm): the batch's kernel must give to_matrix's bits.
    let mut rng = Lcg(17);
    let mut quats: Vec<f64> = vec![0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    for i in 0..60 {
        let r = rng.rotation().to_quaternion(false);
        match i % 3 {
            0 => quats.extend(r),
            1 => quats.extend(r.map(|c| -c)),
            _ => quats.extend([0; 4].map(|_| rng.uniform(-3.0, 3.0))),
        }
    }
    quats.extend([0.3, -0.1, 0.7, 0.2]);
    let n = quats.len() / 4;
    for scalar_first in [false, true] {
        let opts = BatchOptions {
            scalar_first,
            ..BatchOptions::default()
        };
        let mut out = vec![0.0; 9 * n];
        convert(
            Representation::Quaternion,
            Representation::Matrix,
            &quats,
            &mut out,
            None,
            opts,
        )
        .unwrap();
        for i in 0..n {
            let q: [f64; 4] = quats[4 * i..4 * i + 4].try_into().unwrap();
            let want = to_matrix(Rotation::from_quaternion(q, scalar_first).unwrap());
            // Bits, but +0 for −0: a negated quaternion, which the batch
            // does not make canonical first, may give −0 where its
            // canonical sign gives +0 (as `2(yz − wx)` of `[0, 0, −1, 0]`).
            let bits = |m: &[f64]| m.iter().map(|v| (v + 0.0).to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&out[9 * i..9 * i + 9]), bits(&want), "item {i} {q:?}");
        }
    }
    let mut out = [0.0; 9];
    convert(
        Representation::Quaternion,
        Representation::Matrix,
        &[0.0, 0.0, 1.0, 1.0],
        &mut out,
        None,
        BatchOptions::default(),
    )
    .unwrap();
    assert_eq!(out, [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn gimbal_lock_flags_and_zero_third_angle() {
    let zyx = EulerSequence::parse("seq", "ZYX").unwrap();
    let quats: Vec<f64> = [
        0.653, -0.271, 0.653, 0.271, 0.0, 0.0, 0.0, 1.0, 0.9, 0.1, 0.2, 0.3,
    ]
    .to_vec();
    let mut out = vec![0.0; 9];
    let mut flags = vec![0u8; 3];
    let opts = BatchOptions {
        degrees: true,
        scalar_first: true,
        ..BatchOptions::default()
    };
    convert(
        Representation::Quaternion,
        Representation::Euler(zyx),
        &quats,
        &mut out,
        Some(&mut flags),
        opts,
    )
    .unwrap();
    assert_eq!(flags, [1, 0, 0]);
    assert_eq!(out[1], 90.0);
    assert_eq!(out[2], 0.0);
    assert!((out[0] - 45.078).abs() < 5e-4);
}

#[test]
fn invalid_items_are_errors_naming_the_index_or_nan() {
    let mut rng = Lcg(9);
    let mut quats: Vec<f64> = (0..6).flat_map(|_| rng.rotation().to_quaternion(false)).collect();
    quats[4 * 3..4 * 4].copy_from_slice(&[0.0, 0.0, 0.0, 0.0]);
    quats[4 * 5] = f64::NAN;
    let mut out = vec![0.0; 6 * 9];
    let err = convert(
        Representation::Quaternion,
        Representation::Matrix,
        &quats,
        &mut out,
        None,
        BatchOptions::default(),
    )
    .unwrap_err();
    assert_eq!(err.index, 3);
    assert_eq!(err.error.param(), "q");
    // The refused item's slot is NaNs when the refusal is raised too, in every
    // representation: the SIMD pass makes finite Euler angles of a zero quaternion.
    for to in representations() {
        let mut slot = vec![7.0; 6 * to.stride()];
        let raised = convert(
            Representation::Quaternion,
            to,
            &quats,
            &mut slot,
            None,
            BatchOptions::default(),
        );
        assert_eq!(raised.map_err(|e| e.index), Err(3), "{to:?}");
        let item = &slot[3 * to.stride()..4 * to.stride()];
        assert!(item.iter().all(|v| v.is_nan()), "{to:?}: {item:?}");
    }
    let nan = BatchOptions {
        invalid_as_nan: true,
        ..BatchOptions::default()
    };
    convert(
        Representation::Quaternion,
        Representation::Matrix,
        &quats,
        &mut out,
        None,
        nan,
    )
    .unwrap();
    for i in 0..6 {
        let item = &out[9 * i..9 * i + 9];
        assert_eq!(
            item.iter().all(|v| v.is_nan()),
            i == 3 || i == 5,
            "item {i}: {item:?}"
        );
    }
    // Tiny and huge quaternions are valid rotations (the exact path takes them).
    let extreme = [1e300, 0.0, 0.0, 1e300, 1e-300, 0.0, 0.0, 0.0];
    let mut q = vec![0.0; 8];
    convert(
        Representation::Quaternion,
        Representation::Quaternion,
        &extreme,
        &mut q,
        None,
        BatchOptions::default(),
    )
    .unwrap();
    assert!((q[0] - 0.5f64.sqrt()).abs() < 2e-16 && q[4] == 1.0, "{q:?}");
    // Reflections are refused like fromMatrix refuses them.
    let reflection = [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut qq = vec![0.0; 4];
    let err = convert(
        Representation::Matrix,
        Representation::Quaternion,
        &reflection,
        &mut qq,
        None,
        BatchOptions::default(),
    )
    .unwrap_err();
    assert_eq!((err.index, err.error.param()), (0, "m"));
}

#[test]
fn lengths_are_checked() {
    // Which length is refused: quaternions to rotation vectors, every other argument right.
    let param = |input: &[f64], out: &mut [f64], lock: Option<&mut [u8]>| {
        convert(
            Representation::Quaternion,
            Representation::RotationVector,
            input,
            out,
            lock,
            BatchOptions::default(),
        )
        .unwrap_err()
        .error
        .param()
    };
    let mut out = vec![0.0; 3];
    assert_eq!(param(&[0.0; 5], &mut out, None), "input");
    assert_eq!(param(&[0.0, 0.0, 0.0, 1.0], &mut [0.0; 4], None), "out");
    assert_eq!(
        param(&[0.0, 0.0, 0.0, 1.0], &mut out, Some(&mut [0u8; 2])),
        "gimbalLock"
    );
}

#[test]
fn apply_and_compose() {
    let mut rng = Lcg(11);
    let rs: Vec<Rotation> = (0..9).map(|_| rng.rotation()).collect();
    let quats: Vec<f64> = rs.iter().flat_map(|r| r.to_quaternion(false)).collect();
    let vectors: Vec<f64> = (0..27).map(|_| rng.uniform(-5.0, 5.0)).collect();
    let mut out = vec![0.0; 27];
    apply_rotations(&quats, &vectors, &mut out, BatchOptions::default()).unwrap();
    for i in 0..9 {
        let want = rs[i]
            .apply([vectors[3 * i], vectors[3 * i + 1], vectors[3 * i + 2]])
            .unwrap();
        for k in 0..3 {
            assert!((out[3 * i + k] - want[k]).abs() < 1e-14);
        }
    }
    // One quaternion for all vectors.
    apply_rotations(&quats[..4], &vectors, &mut out, BatchOptions::default()).unwrap();
    let want = rs[0].apply([vectors[24], vectors[25], vectors[26]]).unwrap();
    assert!((out[24] - want[0]).abs() < 1e-14);
    let mut composed = vec![0.0; 36];
    compose_rotations(&quats, &quats[..4], &mut composed, BatchOptions::default()).unwrap();
    for i in 0..9 {
        let want = rs[i].multiply(rs[0]);
        let got = Rotation::from_quaternion(composed[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        assert!(got.angle_to(want) <= 4e-16 * 4.0);
    }
    // Two quaternions for nine vectors: the length in numbers, as every
    // length message gives it (it said "must be 9, got 2").
    assert_eq!(
        apply_rotations(&quats[..8], &vectors, &mut out, BatchOptions::default())
            .unwrap_err()
            .error,
        rotkit::Error::Length {
            param: "quaternions",
            len: 8,
            expected: 36,
            multiple: false
        }
    );
}

#[test]
fn compose_broadcasts_one_item_against_any_count() {
    // Equal counts, or one side with exactly one item against any count
    // (0 included); anything else is a length error naming the side whose
    // count does not fit.
    let mut rng = Lcg(23);
    let rs: Vec<Rotation> = (0..3).map(|_| rng.rotation()).collect();
    let quats: Vec<f64> = rs.iter().flat_map(|r| r.to_quaternion(false)).collect();
    let items = |n: usize| &quats[..4 * n];
    let compose = |na: usize, nb: usize, out_items: usize| {
        let mut out = vec![f64::NAN; 4 * out_items];
        compose_rotations(items(na), items(nb), &mut out, BatchOptions::default()).map(|()| out)
    };
    for (na, nb, n) in [
        (0, 1, 0),
        (1, 0, 0),
        (0, 0, 0),
        (1, 1, 1),
        (1, 3, 3),
        (3, 1, 3),
        (3, 3, 3),
    ] {
        let out = compose(na, nb, n).unwrap_or_else(|e| panic!("({na}, {nb}): {e}"));
        assert_eq!(out.len(), 4 * n);
        for i in 0..n {
            let want = rs[if na == 1 { 0 } else { i }].multiply(rs[if nb == 1 { 0 } else { i }]);
            assert_eq!(
                &out[4 * i..4 * i + 4],
                &want.to_quaternion(false),
                "({na}, {nb}) item {i}"
            );
        }
        // The output must fit the broadcast count exactly.
        let err = compose(na, nb, n + 1).unwrap_err();
        assert_eq!(
            (err.index, err.error.param()),
            (usize::MAX, "out"),
            "({na}, {nb})"
        );
        // The whole call's refusal reads as such: it said "item 18446744073709551615: out: …".
        assert!(err.to_string().starts_with("out: length must be"), "{err}");
    }
    for (na, nb, param) in [(0, 3, "a"), (3, 0, "b"), (2, 3, "a"), (3, 2, "b")] {
        let err = compose(na, nb, na.max(nb)).unwrap_err();
        assert_eq!(
            err.error,
            rotkit::Error::Length {
                param,
                len: 4 * na.min(nb),
                expected: 4 * na.max(nb),
                multiple: false
            },
            "({na}, {nb})"
        );
    }
}

#[test]
fn large_angles_take_the_exact_path() {
    let zyx = EulerSequence::parse("seq", "ZYX").unwrap();
    let angles = [1e7, 2.0 * PI * 1e6 + 0.5, -3e9, 0.1, 0.2, 0.3];
    let mut out = vec![0.0; 8];
    convert(
        Representation::Euler(zyx),
        Representation::Quaternion,
        &angles,
        &mut out,
        None,
        BatchOptions::default(),
    )
    .unwrap();
    let want = from_euler(zyx, [1e7, 2.0 * PI * 1e6 + 0.5, -3e9]).unwrap();
    let got = Rotation::from_quaternion(out[..4].try_into().unwrap(), false).unwrap();
    assert!(got.angle_to(want) <= 1e-15);
}

#[test]
fn degree_angles_lose_their_whole_turns_exactly() {
    // x degrees is the rotation of x mod 360 (std's `%` is exact), within
    // ±180, to rounding: the whole turns come off before the conversion to
    // radians, whose rounding would otherwise grow with x (1e6° was 1.3e-12
    // rad off, 3600° 6e-15). In the SIMD loops up to 9.4e7°, beyond in the
    // exact path, also past 2^53 and up to f64::MAX.
    let reduced = |x: f64| {
        let r = x % 360.0;
        (if r > 180.0 {
            r - 360.0
        } else if r < -180.0 {
            r + 360.0
        } else {
            r
        })
        .to_radians()
    };
    let mut rng = Lcg(23);
    let mut angles = vec![
        400.5,
        -3600.25,
        1e6,
        -123_456_789.123,
        2f64.powi(53) + 2.0,
        -1e17,
        7.5e200,
        f64::MAX,
    ];
    for k in 3..16 {
        let size = 10f64.powi(k);
        angles.extend((0..6).map(|_| rng.uniform(-size, size)));
    }
    let opts = BatchOptions {
        degrees: true,
        ..BatchOptions::default()
    };
    for seq in ["ZYX", "zxz"] {
        let seq = EulerSequence::parse("seq", seq).unwrap();
        let items: Vec<[f64; 3]> = angles
            .iter()
            .map(|&a| [a, rng.uniform(-1e4, 1e4), angles[(a.to_bits() % 7) as usize]])
            .collect();
        let input: Vec<f64> = items.iter().flatten().copied().collect();
        let mut out = vec![0.0; 4 * items.len()];
        convert(
            Representation::Euler(seq),
            Representation::Quaternion,
            &input,
            &mut out,
            None,
            opts,
        )
        .unwrap();
        for (i, item) in items.iter().enumerate() {
            let want = from_euler(seq, item.map(reduced)).unwrap();
            let got = Rotation::from_quaternion(out[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
            assert!(
                got.angle_to(want) <= 2e-16,
                "{seq} {item:?}: {:e} rad",
                got.angle_to(want)
            );
        }
    }
    let input: Vec<f64> = angles.iter().flat_map(|&a| [0.3, -0.5, 0.8, a]).collect();
    let mut out = vec![0.0; input.len()];
    convert(
        Representation::AxisAngle,
        Representation::Quaternion,
        &input,
        &mut out,
        None,
        opts,
    )
    .unwrap();
    for (i, &a) in angles.iter().enumerate() {
        let want = from_axis_angle([0.3, -0.5, 0.8], reduced(a)).unwrap();
        let got = Rotation::from_quaternion(out[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        assert!(
            got.angle_to(want) <= 2e-16,
            "axis-angle {a}: {:e} rad",
            got.angle_to(want)
        );
    }
}

#[test]
fn matrices_fast_and_exact_paths_agree_with_from_matrix() {
    // Exactly orthonormal ones take the branch-free Shepperd path; typed,
    // float32-rounded and half-turn ones the exact path with projection.
    let mut rng = Lcg(13);
    let mut mats: Vec<f64> = Vec::new();
    for i in 0..40 {
        let m = to_matrix(rng.rotation());
        match i % 4 {
            0 => mats.extend(m),
            1 => mats.extend(m.map(|v| (v * 1000.0).round() / 1000.0)),
            2 => mats.extend(m.map(|v| v as f32 as f64)),
            _ => mats.extend([1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]),
        }
    }
    let mut out = vec![0.0; 40 * 4];
    convert(
        Representation::Matrix,
        Representation::Quaternion,
        &mats,
        &mut out,
        None,
        BatchOptions::default(),
    )
    .unwrap();
    for i in 0..40 {
        let want = from_matrix(mats[9 * i..9 * i + 9].try_into().unwrap(), false).unwrap();
        let got = Rotation::from_quaternion(out[4 * i..4 * i + 4].try_into().unwrap(), false).unwrap();
        assert!(got.angle_to(want) <= 1e-15, "item {i}");
        assert_eq!(&out[4 * i..4 * i + 4], &want.to_quaternion(false), "item {i}");
    }
}

#[test]
fn refusals_and_locks_in_many_chunks_are_each_reported() {
    // A thousand items span several of the batch loops' chunks; refused,
    // NaN-marked and gimbal-locked items in some of them must not leak into
    // the items after them.
    let zyx: EulerSequence = "ZYX".parse().unwrap();
    let mut rng = Lcg(21);
    let n = 1000;
    let mut rotations: Vec<Rotation> = (0..n).map(|_| rng.rotation()).collect();
    let locked = [3, 300, 301, 777];
    for &i in &locked {
        rotations[i] = from_euler(zyx, [0.3, PI / 2.0, 0.1]).unwrap();
    }
    let quats: Vec<f64> = rotations.iter().flat_map(|r| r.to_quaternion(false)).collect();
    let mut angles = vec![0.0; 3 * n];
    let mut flags = vec![7u8; n];
    let zyx_rep = Representation::Euler(zyx);
    let opts = BatchOptions::default();
    convert(
        Representation::Quaternion,
        zyx_rep,
        &quats,
        &mut angles,
        Some(&mut flags),
        opts,
    )
    .unwrap();
    for (i, r) in rotations.iter().enumerate() {
        let want = to_euler(*r, zyx);
        assert_eq!(flags[i], u8::from(want.gimbal_lock), "item {i}");
        assert_eq!(want.gimbal_lock, locked.contains(&i), "item {i}");
    }
    let refused = [5, 600];
    angles[3 * 5] = f64::NAN;
    angles[3 * 600 + 1] = f64::INFINITY;
    let mut matrices = vec![0.0; 9 * n];
    let err = convert(
        zyx_rep,
        Representation::Matrix,
        &angles,
        &mut matrices,
        None,
        opts,
    )
    .unwrap_err();
    assert_eq!((err.index, err.error.param()), (5, "angles"));
    let nan = BatchOptions {
        invalid_as_nan: true,
        ..opts
    };
    convert(zyx_rep, Representation::Matrix, &angles, &mut matrices, None, nan).unwrap();
    for i in 0..n {
        let got = &matrices[9 * i..9 * i + 9];
        if refused.contains(&i) {
            assert!(got.iter().all(|v| v.is_nan()), "item {i}: {got:?}");
            continue;
        }
        let a = &angles[3 * i..3 * i + 3];
        let want = from_euler(zyx, [a[0], a[1], a[2]]).unwrap();
        let got = from_matrix(got.try_into().unwrap(), false).unwrap();
        assert!(got.angle_to(want) <= 4e-15, "item {i}");
    }
}
