//! The Davenport exports (`src/wasm/toolkit/davenport.rs`), called inside
//! wasm as the façade (`js/toolkit/davenport.js`) calls them: the axes as 9
//! numbers, the order as a flag, results in the output area or the batch
//! buffers. The numbers must be the pure core's bit for bit (the binding
//! only passes them through, and converts degrees as the rest of the
//! binding does), the refusals the core's with their fields, and no count
//! or value may panic. Runs with `wasm-pack test --node -- --features toolkit`.
#![cfg(all(target_arch = "wasm32", feature = "toolkit"))]

use rotkit::wasm::batch::Buffers;
use rotkit::wasm::rotation::from_quaternion;
use rotkit::wasm::toolkit::davenport::{davenport_axes_check, from_davenport, to_davenport};
use rotkit::wasm::{take_error, FAILED};
use rotkit::{from_davenport as core_from, to_davenport as core_to, DavenportOrder, Rotation};
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{bits, field, number, out, refusal};

fn flat(a: [[f64; 3]; 3]) -> [f64; 9] {
    [
        a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2],
    ]
}

fn from9(a: [f64; 9], intrinsic: bool, t: [f64; 3], degrees: bool) -> i32 {
    from_davenport(
        a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], intrinsic, t[0], t[1], t[2], degrees,
    )
}

fn to9(a: [f64; 9], intrinsic: bool, q: [f64; 4], degrees: bool) -> i32 {
    to_davenport(
        a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], intrinsic, q[0], q[1], q[2], q[3], degrees,
    )
}

fn check9(a: [f64; 9]) -> i32 {
    davenport_axes_check(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8])
}

fn order(intrinsic: bool) -> DavenportOrder {
    if intrinsic {
        DavenportOrder::Intrinsic
    } else {
        DavenportOrder::Extrinsic
    }
}

/// Axes whose first and third make the angle `lambda`, turned by a fixed
/// rotation, with lengths other than 1.
fn axes(lambda: f64) -> [[f64; 3]; 3] {
    let turn = Rotation::from_quaternion([0.3, -0.5, 0.2, 0.8], false).unwrap();
    let (s, c) = lambda.sin_cos();
    let a = [[2.0, 0.0, 0.0], [0.0, 0.5, 0.0], [3.0 * c, 0.0, -3.0 * s]];
    a.map(|v| turn.apply(v).unwrap())
}

const SCIPY_AXES: [[f64; 3]; 3] = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];

/// Angles over the whole circle and the lock band's edges.
fn angle_sets() -> Vec<[f64; 3]> {
    let mut v = vec![[0.0; 3], [1.0, 0.0, -2.0], [3.0, 3.1, -3.1], [-1e-300, 1e-9, 2.5]];
    for i in 0..12 {
        let t = f64::from(i);
        v.push([0.7 * t - 4.0, 0.55 * t - 3.0, 1.3 - 0.4 * t]);
    }
    v
}

#[test]
fn single_calls_are_the_core_bit_for_bit() {
    for lambda in [
        0.0,
        0.4,
        std::f64::consts::FRAC_PI_2,
        2.0,
        std::f64::consts::PI,
        -1.0,
    ] {
        let a = axes(lambda);
        for intrinsic in [true, false] {
            for t in angle_sets() {
                assert_eq!(from9(flat(a), intrinsic, t, false), 0);
                let ours = out::<4>();
                let core = core_from(a, order(intrinsic), t).unwrap();
                assert_eq!(
                    bits(&ours),
                    bits(&core.to_quaternion(false)),
                    "{lambda} {intrinsic} {t:?}"
                );
                // Degrees are converted as the rest of the binding does,
                // whole turns off first.
                assert_eq!(from9(flat(a), intrinsic, t.map(f64::to_degrees), true), 0);
                let deg = core_from(
                    a,
                    order(intrinsic),
                    t.map(|x| rotkit::degrees_to_radians(x.to_degrees())),
                )
                .unwrap();
                assert_eq!(bits(&out::<4>()), bits(&deg.to_quaternion(false)));

                let lock = to9(flat(a), intrinsic, ours, false);
                let back = core_to(core, a, order(intrinsic)).unwrap();
                assert_eq!(lock, i32::from(back.gimbal_lock));
                assert_eq!(bits(&out::<3>()), bits(&back.angles));
                assert_eq!(to9(flat(a), intrinsic, ours, true), lock);
                assert_eq!(bits(&out::<3>()), bits(&back.angles.map(f64::to_degrees)));
            }
        }
    }
    // SciPy's example (its docstring): extrinsic, 90°, 45°, 30°.
    assert_eq!(from9(flat(SCIPY_AXES), false, [90.0, 45.0, 30.0], true), 0);
    let q = out::<4>();
    let scipy = [0.701057, 0.430459, -0.092296, 0.560986];
    assert!(q.iter().zip(scipy).all(|(a, b)| (a - b).abs() < 1e-6), "{q:?}");
    assert!(take_error().is_undefined(), "no refusal was recorded");
}

#[test]
fn refusals_are_the_core_s_with_their_fields() {
    let e = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    // Not orthogonal: axes 2 and 3 at a cosine of 0.6.
    let bent = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.6, 0.8];
    let calls: [fn([f64; 9]) -> i32; 3] = [
        check9,
        |a| from9(a, true, [0.1, 0.2, 0.3], false),
        |a| to9(a, false, [0.0, 0.0, 0.0, 1.0], true),
    ];
    for call in calls {
        assert!(call(e) >= 0);
        assert_eq!(call(bent), FAILED);
        let r = refusal("axesNotOrthogonal", "axes");
        assert_eq!((number(&r, "first"), number(&r, "second")), (2.0, 3.0));
        let cosine = field(&r, "value").as_f64().unwrap();
        assert!((cosine - 0.6).abs() < 1e-15, "{cosine}");
        assert_eq!(field(&r, "tolerance").as_f64(), Some(1e-7));
        // The first pair is checked first.
        assert_eq!(call([1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0]), FAILED);
        let r = refusal("axesNotOrthogonal", "axes");
        assert_eq!(number(&r, "first"), 1.0);
        assert!((field(&r, "value").as_f64().unwrap() - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert_eq!(call([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), FAILED);
        refusal("zeroNorm", "axes");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut a = e;
            a[4] = bad;
            assert_eq!(call(a), FAILED);
            refusal("nonFinite", "axes");
        }
    }
    for bad in [f64::NAN, f64::INFINITY] {
        assert_eq!(from9(e, false, [0.0, bad, 0.0], false), FAILED);
        refusal("nonFinite", "angles");
        // Any finite angle is accepted, in degrees too.
        assert_eq!(from9(e, false, [1e308, 0.0, 0.0], true), 0);
    }
    // Extreme lengths are normalized, not refused.
    for s in [1e300, 1e-300, 5e-324] {
        assert_eq!(check9(e.map(|x| x * s)), 0, "{s}");
        assert_eq!(from9(e.map(|x| x * s), true, [0.1, 0.2, 0.3], false), 0, "{s}");
    }
}

/// The canonical quaternion that `from_quaternion` writes for `q`.
fn held(q: [f64; 4]) -> [f64; 4] {
    assert_eq!(from_quaternion(q[0], q[1], q[2], q[3], false), 0);
    out()
}

fn read(len: usize, view: impl FnOnce() -> js_sys::Float64Array) -> Vec<f64> {
    let mut v = vec![0.0; len];
    view().copy_to(&mut v);
    v
}

#[test]
fn batches_are_the_single_calls_bit_for_bit() {
    let a = axes(0.9);
    // With the middle angle at ±λ and π ∓ λ: at the lock for one sign.
    let mut sets = angle_sets();
    sets.extend([
        [0.5, -0.9, 0.3],
        [0.5, 0.9, 0.3],
        [0.2, 3.1415926 - 0.9, -1.0],
        [0.2, 0.9 - 3.1415926, -1.0],
    ]);
    let n = sets.len();
    for intrinsic in [true, false] {
        for (degrees, scalar_first) in [(false, false), (true, false), (false, true), (true, true)] {
            let scale = |x: f64| if degrees { x.to_degrees() } else { x };
            // Angles → quaternions.
            let mut b = Buffers::allocate(9 + 3 * n, 4 * n, 0).unwrap();
            let mut input = flat(a).to_vec();
            input.extend(sets.iter().flat_map(|t| t.map(scale)));
            b.input().copy_from(&input);
            assert_eq!(b.davenport_quaternions(intrinsic, n, degrees, scalar_first), 0);
            let q = read(4 * n, || b.output());
            for (i, t) in sets.iter().enumerate() {
                assert_eq!(from9(flat(a), intrinsic, t.map(scale), degrees), 0);
                let [x, y, z, w] = out::<4>();
                let want = if scalar_first { [w, x, y, z] } else { [x, y, z, w] };
                assert_eq!(bits(&q[4 * i..4 * i + 4]), bits(&want), "item {i}");
            }
            // Quaternions → angles, flags after them; quaternions of any
            // length.
            let mut b = Buffers::allocate(9 + 4 * n, 4 * n, 0).unwrap();
            let mut input = flat(a).to_vec();
            for i in 0..n {
                let g = &q[4 * i..4 * i + 4];
                input.extend(g.iter().map(|c| c * 3.0));
            }
            b.input().copy_from(&input);
            assert_eq!(b.davenport_angles(intrinsic, n, degrees, scalar_first), 0);
            let got = read(4 * n, || b.output());
            let mut locks = 0;
            for i in 0..n {
                let g = &q[4 * i..4 * i + 4];
                let xyzw = if scalar_first {
                    [g[1], g[2], g[3], g[0]]
                } else {
                    [g[0], g[1], g[2], g[3]]
                };
                let lock = to9(flat(a), intrinsic, held(xyzw.map(|c| c * 3.0)), degrees);
                assert_eq!(bits(&got[3 * i..3 * i + 3]), bits(&out::<3>()), "item {i}");
                assert_eq!(got[3 * n + i], f64::from(lock), "item {i}: flag");
                locks += lock;
            }
            assert!(locks >= 2, "{locks} at lock");
        }
    }
}

#[test]
fn batch_refusals_name_the_item_and_sizes_never_panic() {
    let e = flat([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]);
    let mut b = Buffers::allocate(9 + 12, 16, 0).unwrap();
    let mut input = e.to_vec();
    input.extend([0.1, 0.2, 0.3, 0.0, f64::NAN, 0.0, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0]);
    b.input().copy_from(&input);
    assert_eq!(b.davenport_quaternions(true, 4, false, false), FAILED);
    let r = refusal("nonFinite", "angles");
    assert_eq!(field(&r, "item").as_f64(), Some(1.0));
    // The same numbers as quaternions: item 1 is [NaN, 0, 1, 2].
    assert_eq!(b.davenport_angles(true, 3, false, false), FAILED);
    let r = refusal("nonFinite", "q");
    assert_eq!(field(&r, "item").as_f64(), Some(1.0));
    let mut z = Buffers::allocate(9 + 8, 8, 0).unwrap();
    let mut input = e.to_vec();
    input.extend([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    z.input().copy_from(&input);
    assert_eq!(z.davenport_angles(false, 2, false, true), FAILED);
    let r = refusal("zeroNorm", "q");
    assert_eq!(field(&r, "item").as_f64(), Some(1.0));
    // Axes are refused before any item, and not as an item.
    let mut bad = Buffers::allocate(9 + 4, 4, 0).unwrap();
    bad.input()
        .copy_from(&[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    for angles in [true, false] {
        let status = if angles {
            bad.davenport_angles(true, 1, false, false)
        } else {
            bad.davenport_quaternions(true, 1, false, false)
        };
        assert_eq!(status, FAILED);
        let r = refusal("axesNotOrthogonal", "axes");
        assert!(field(&r, "item").is_undefined());
    }
    // Counts the buffers cannot hold, up to usize::MAX: a length refusal.
    for count in [5, 1 << 30, usize::MAX / 3, usize::MAX / 4 + 1, usize::MAX] {
        assert_eq!(
            b.davenport_quaternions(true, count, false, false),
            FAILED,
            "{count}"
        );
        take_error();
        assert_eq!(b.davenport_angles(true, count, false, false), FAILED, "{count}");
        take_error();
    }
    // Buffers too short for the axes, and zero items.
    let mut tiny = Buffers::allocate(3, 0, 0).unwrap();
    assert_eq!(tiny.davenport_angles(true, 0, false, false), FAILED);
    let r = refusal("length", "input");
    assert_eq!(number(&r, "expected"), 9.0);
    let mut empty = Buffers::allocate(9, 0, 0).unwrap();
    empty.input().copy_from(&e);
    assert_eq!(empty.davenport_angles(true, 0, false, false), 0);
    assert_eq!(empty.davenport_quaternions(false, 0, true, true), 0);
}
