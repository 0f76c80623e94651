//! `unwrap_euler` and `nearest_euler` (src/euler_track.rs): the identities
//! they rely on and the gimbal-lock rule checked against `from_euler`;
//! every output frame the input frame's rotation; the choice checked
//! against a brute-force search; tracks generated from known continuous
//! angle paths recovered (compared to the generating angles, not to the
//! function); the refusals.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::{FRAC_PI_2, PI};

use rotkit::batch::BatchError;
use rotkit::{
    degrees_to_radians, from_euler, nearest_euler, to_euler, unwrap_euler, Error, EulerSequence, Rotation,
    GIMBAL_LOCK_TOLERANCE,
};

mod common;
use common::Rng;

/// The angle between two rotations: 2·atan2(|v|, |w|) of q₁⁻¹q₂.
fn angle_between(r1: Rotation, r2: Rotation) -> f64 {
    let (a, b) = (r1.quat(), r2.quat());
    // conj(a) · b
    let w = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    let x = a.w * b.x - a.x * b.w - a.y * b.z + a.z * b.y;
    let y = a.w * b.y + a.x * b.z - a.y * b.w - a.z * b.x;
    let z = a.w * b.z - a.x * b.y + a.y * b.x - a.z * b.w;
    2.0 * (x * x + y * y + z * z).sqrt().atan2(w.abs())
}

fn radians(a: [f64; 3], degrees: bool) -> [f64; 3] {
    if degrees {
        a.map(degrees_to_radians)
    } else {
        a
    }
}

/// The rotation of angles in the unit.
fn rot(seq: EulerSequence, a: [f64; 3], degrees: bool) -> Rotation {
    from_euler(seq, radians(a, degrees)).unwrap()
}

/// The canonical angles of a rotation, in the unit.
fn canonical(seq: EulerSequence, r: Rotation, degrees: bool) -> [f64; 3] {
    let a = to_euler(r, seq).angles;
    if degrees {
        a.map(f64::to_degrees)
    } else {
        a
    }
}

fn frame(t: &[f64], i: usize) -> [f64; 3] {
    [t[3 * i], t[3 * i + 1], t[3 * i + 2]]
}

/// The distance of the middle angle `b` (radians) from gimbal lock.
fn lock_distance(seq: EulerSequence, b: f64) -> f64 {
    let lock = if seq.is_proper() { 0.0 } else { FRAC_PI_2 };
    let r = ((b - lock) % PI).abs();
    r.min(PI - r)
}

/// The parity of the axes as written: +1 for xyz, yzx, zxy.
fn parity(seq: EulerSequence) -> f64 {
    let [i, j, _] = seq.axes();
    if (i + 1) % 3 == j {
        1.0
    } else {
        -1.0
    }
}

#[test]
fn the_other_solution_and_whole_turns_are_the_same_rotation() {
    let mut rng = Rng(11);
    let mut worst = 0.0f64;
    for seq in EulerSequence::all() {
        for _ in 0..500 {
            let [a, b, c] = [(); 3].map(|()| rng.uniform(-4.0, 4.0));
            let r = from_euler(seq, [a, b, c]).unwrap();
            let other = if seq.is_proper() { -b } else { PI - b };
            let flipped = from_euler(seq, [a + PI, other, c + PI]).unwrap();
            let turned = from_euler(seq, [a - 2.0 * PI, b + 4.0 * PI, c + 2.0 * PI]).unwrap();
            worst = worst.max(angle_between(r, flipped)).max(angle_between(r, turned));
            // Not any other combination: only π on both outer angles works.
            let wrong = from_euler(seq, [a + PI, other, c]).unwrap();
            assert!(angle_between(r, wrong) > 1.0, "{seq}");
        }
    }
    println!("other solution / whole turns: worst {worst:.2e} rad");
    assert!(worst < 4e-15, "{worst}");
}

#[test]
fn at_gimbal_lock_only_a_plus_rho_c_is_determined() {
    // ρ = s·sign(sin b) intrinsic, −s·sign(sin b) extrinsic (Tait-Bryan,
    // s the parity of the axes as written), sign(cos b) proper.
    let mut rng = Rng(12);
    for seq in EulerSequence::all() {
        let locks: &[f64] = if seq.is_proper() {
            &[0.0, PI, -PI, 2.0 * PI]
        } else {
            &[FRAC_PI_2, -FRAC_PI_2, 1.5 * PI]
        };
        for &b in locks {
            let rho = if seq.is_proper() {
                b.cos().signum()
            } else {
                parity(seq) * b.sin().signum() * if seq.is_intrinsic() { 1.0 } else { -1.0 }
            };
            for _ in 0..50 {
                let [a, c, d] = [(); 3].map(|()| rng.uniform(-4.0, 4.0));
                let r = from_euler(seq, [a, b, c]).unwrap();
                let moved = from_euler(seq, [a + rho * d, b, c - d]).unwrap();
                assert!(
                    angle_between(r, moved) < 4e-15,
                    "{seq} b = {b}: {}",
                    angle_between(r, moved)
                );
                let wrong = from_euler(seq, [a - rho * d, b, c - d]).unwrap();
                if (d.sin()).abs() > 0.1 {
                    assert!(angle_between(r, wrong) > 0.1, "{seq} b = {b}");
                }
            }
        }
    }
}

/// Random smooth tracks (angle paths with random steps), converted to
/// canonical angles frame by frame, then shuffled among the triples of the
/// same rotation (whole turns, the other solution), with frames exactly at
/// gimbal lock among them.
fn scrambled_track(seq: EulerSequence, degrees: bool, rng: &mut Rng, n: usize) -> Vec<f64> {
    let unit = if degrees { 180.0 / PI } else { 1.0 };
    let half = PI * unit;
    let mut x = [
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
    ];
    let mut t = Vec::with_capacity(3 * n);
    for i in 0..n {
        for v in &mut x {
            *v += rng.uniform(-0.3, 0.3);
        }
        let mut f = canonical(seq, from_euler(seq, x).unwrap(), degrees);
        if i % 17 == 5 {
            // Exactly at the lock, in the unit (90° is a quarter turn exactly in degrees).
            f = [
                rng.uniform(-half, half),
                if seq.is_proper() { 0.0 } else { half / 2.0 },
                rng.uniform(-half, half),
            ];
        }
        if rng.uniform(0.0, 1.0) < 0.5 {
            let other = if seq.is_proper() { -f[1] } else { half - f[1] };
            f = [f[0] + half, other, f[2] + half];
        }
        let k = [(); 3].map(|_| (rng.uniform(-20.0, 20.0)).round() * 2.0 * half);
        t.extend([f[0] + k[0], f[1] + k[1], f[2] + k[2]]);
    }
    t
}

#[test]
fn every_frame_keeps_its_rotation_all_24_sequences_radians_and_degrees() {
    let mut rng = Rng(13);
    let mut worst = 0.0f64;
    for degrees in [false, true] {
        for seq in EulerSequence::all() {
            for _ in 0..4 {
                let input = scrambled_track(seq, degrees, &mut rng, 300);
                let mut out = input.clone();
                unwrap_euler(seq, &mut out, degrees).unwrap();
                assert_eq!(frame(&out, 0), frame(&input, 0), "the first frame is kept");
                for i in 0..input.len() / 3 {
                    let (x, y) = (frame(&input, i), frame(&out, i));
                    // The angles' size in radians (`radians` reduces degrees first).
                    let size = if degrees { PI / 180.0 } else { 1.0 };
                    let largest = x.iter().chain(&y).fold(1.0f64, |m, v| m.max((v * size).abs()));
                    let e = angle_between(rot(seq, x, degrees), rot(seq, y, degrees)) / largest;
                    worst = worst.max(e);
                    assert!(
                        e <= 1e-14,
                        "{seq} degrees {degrees} frame {i}: {x:?} → {y:?} after {:?}: {e:e}",
                        frame(&out, i.max(1) - 1)
                    );
                }
            }
        }
    }
    println!("rotation kept: worst {worst:.2e} · max(1, largest |angle|) rad");
}

#[test]
fn the_choice_is_the_closest_of_all_triples_of_the_rotation() {
    // Brute force over whole turns −3…3 on each angle and both solutions.
    let mut rng = Rng(14);
    for seq in EulerSequence::all() {
        for _ in 0..300 {
            let x = [
                rng.uniform(-7.0, 7.0),
                rng.uniform(-7.0, 7.0),
                rng.uniform(-7.0, 7.0),
            ];
            let p = [
                rng.uniform(-7.0, 7.0),
                rng.uniform(-7.0, 7.0),
                rng.uniform(-7.0, 7.0),
            ];
            if lock_distance(seq, x[1]) <= GIMBAL_LOCK_TOLERANCE {
                continue;
            }
            let got = nearest_euler(seq, x, p, false).unwrap();
            let cost = |y: [f64; 3]| (0..3).map(|i| (y[i] - p[i]).powi(2)).sum::<f64>();
            let mut best = f64::INFINITY;
            for flip in [false, true] {
                let base = if !flip {
                    x
                } else if seq.is_proper() {
                    [x[0] + PI, -x[1], x[2] + PI]
                } else {
                    [x[0] + PI, PI - x[1], x[2] + PI]
                };
                for k0 in -3..=3 {
                    for k1 in -3..=3 {
                        for k2 in -3..=3 {
                            let k = [k0, k1, k2].map(|k| f64::from(k) * 2.0 * PI);
                            best = best.min(cost([base[0] + k[0], base[1] + k[1], base[2] + k[2]]));
                        }
                    }
                }
            }
            assert!(
                cost(got) <= best * (1.0 + 1e-12) + 1e-24,
                "{seq}: {x:?} near {p:?} gave {got:?}"
            );
        }
    }
}

/// A track generated from a continuous path: each frame's rotation
/// converted to canonical angles (in the unit), as a user's export does.
fn track_of(seq: EulerSequence, path: &[[f64; 3]], degrees: bool) -> Vec<f64> {
    path.iter()
        .flat_map(|p| canonical(seq, rot(seq, *p, degrees), degrees))
        .collect()
}

/// The largest difference of `out` from the generating `path` outside the
/// lock band, relative to what rounding and the conditioning near the lock
/// allow (the canonical angles themselves are ~2e-16/δ off at a distance δ
/// from the lock), the largest difference in radians, and the frames
/// inside the band.
fn recovered(seq: EulerSequence, out: &[f64], path: &[[f64; 3]], degrees: bool) -> (f64, f64, Vec<usize>) {
    let to_rad = if degrees { PI / 180.0 } else { 1.0 };
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    let mut locked = Vec::new();
    for (i, p) in path.iter().enumerate() {
        let delta = lock_distance(seq, p[1] * to_rad);
        if delta <= GIMBAL_LOCK_TOLERANCE {
            locked.push(i);
            continue;
        }
        let y = frame(out, i);
        for k in 0..3 {
            let allowed = 1e-14 * p[k].abs().max(1.0) * to_rad.max(1.0 / 57.0) + 4e-16 / delta;
            worst = worst.max(((y[k] - p[k]) * to_rad).abs() / allowed);
            largest = largest.max(((y[k] - p[k]) * to_rad).abs());
        }
    }
    (worst, largest, locked)
}

/// The largest |Δ| of consecutive output frames beyond the generating
/// path's own step on that angle (plus `extra[k]`), in the unit.
fn largest_excess(out: &[f64], path: &[[f64; 3]], extra: [f64; 3]) -> f64 {
    let mut worst = f64::NEG_INFINITY;
    for i in 1..path.len() {
        let (y0, y1) = (frame(out, i - 1), frame(out, i));
        for k in 0..3 {
            let step = (path[i][k] - path[i - 1][k]).abs();
            worst = worst.max((y1[k] - y0[k]).abs() - step - extra[k]);
        }
    }
    worst
}

#[test]
fn a_yaw_to_7500_degrees_is_recovered() {
    let zyx: EulerSequence = "ZYX".parse().unwrap();
    for degrees in [true, false] {
        let unit = if degrees { 1.0 } else { PI / 180.0 };
        let path: Vec<[f64; 3]> = (0..=1000)
            .map(|i| {
                let t = f64::from(i);
                [
                    7.5 * t * unit,
                    (10.0 + 5.0 * (t / 40.0).sin()) * unit,
                    (3.0 * (t / 25.0).cos()) * unit,
                ]
            })
            .collect();
        let mut out = track_of(zyx, &path, degrees);
        assert!(
            out.iter().all(|a| a.abs() <= 180.0 * unit + 1e-12),
            "canonical first"
        );
        unwrap_euler(zyx, &mut out, degrees).unwrap();
        let (worst, abs, locked) = recovered(zyx, &out, &path, degrees);
        println!("yaw 0 → 7500° (degrees {degrees}): off the path by {abs:.1e} rad at most, {worst:.2} of the allowance");
        assert!(worst <= 1.0 && locked.is_empty(), "{worst}");
        assert!((out[3000] - 7500.0 * unit).abs() < 1e-10);
        assert!(largest_excess(&out, &path, [0.0; 3]) <= 1e-11 * unit.max(1e-2));
    }
}

#[test]
fn a_zxy_hip_whose_x_passes_100_degrees_is_recovered() {
    for name in ["ZXY", "yxz"] {
        let seq: EulerSequence = name.parse().unwrap();
        for degrees in [true, false] {
            let unit = if degrees { 1.0 } else { PI / 180.0 };
            let path: Vec<[f64; 3]> = (0..=600)
                .map(|i| {
                    let t = f64::from(i) / 100.0;
                    [
                        (19.18 + 30.0 * t.sin()) * unit,
                        (85.0 + 40.0 * (1.3 * t).sin()) * unit,
                        (10.0 - 20.0 * t.cos()) * unit,
                    ]
                })
                .collect();
            let mut out = track_of(seq, &path, degrees);
            let flipped = (0..path.len())
                .filter(|&i| (out[3 * i + 1] - path[i][1]).abs() > 1e-6)
                .count();
            assert!(flipped > 100, "{flipped} frames came back as the other solution");
            unwrap_euler(seq, &mut out, degrees).unwrap();
            let (worst, abs, locked) = recovered(seq, &out, &path, degrees);
            println!("{name} X up to 125° (degrees {degrees}): {flipped} frames flipped; off the path by {abs:.1e} rad at most, {worst:.2} of the allowance");
            assert!(worst <= 1.0 && locked.is_empty(), "{worst}");
            assert!(largest_excess(&out, &path, [0.0; 3]) <= 1e-10 * unit);
        }
    }
}

#[test]
fn a_path_through_gimbal_lock_holds_the_third_angle_there() {
    let (mut worst_rotation, mut worst_path) = (0.0f64, 0.0f64);
    for seq in EulerSequence::all() {
        for degrees in [true, false] {
            let unit = if degrees { 1.0 } else { PI / 180.0 };
            // The middle angle goes through the lock exactly at frames 30
            // and 210 (90° and 270°; 0° and 180° for proper sequences).
            let lock = if seq.is_proper() { 0.0 } else { 90.0 };
            let steps = [0.5, 1.0, 0.25];
            let path: Vec<[f64; 3]> = (0..=240)
                .map(|i| {
                    let t = f64::from(i);
                    [
                        (30.0 + steps[0] * t) * unit,
                        (lock - 30.0 + steps[1] * t) * unit,
                        (20.0 + steps[2] * t) * unit,
                    ]
                })
                .collect();
            let mut out = track_of(seq, &path, degrees);
            // Proper sequences start on the other solution (b < 0): the
            // track is to follow the path's, so its first frame is set so.
            out[..3].copy_from_slice(&path[0]);
            let input = out.clone();
            unwrap_euler(seq, &mut out, degrees).unwrap();
            let (worst, abs, locked) = recovered(seq, &out, &path, degrees);
            worst_path = worst_path.max(abs);
            assert!(worst <= 1.0, "{seq} degrees {degrees}: {worst}");
            assert_eq!(locked, [30, 210], "{seq}");
            for &i in &locked {
                let (x, y) = (frame(&input, i), frame(&out, i));
                // The third angle held, exactly; the same rotation (at the
                // lock to rounding: its distance from it is below 1e-16 rad).
                assert_eq!(y[2].to_bits(), out[3 * i - 1].to_bits(), "{seq} frame {i}");
                let e = angle_between(rot(seq, x, degrees), rot(seq, y, degrees));
                worst_rotation = worst_rotation.max(e);
                assert!(e < 2e-15, "{seq} degrees {degrees} frame {i}: {e:e}");
                // The first took the rest: a + ρ(c − c_prev) of the path,
                // the middle the path's.
                let p = path[i];
                let held = path[i - 1][2];
                let b = p[1] * if degrees { PI / 180.0 } else { 1.0 };
                let rho = if seq.is_proper() {
                    b.cos().signum()
                } else {
                    parity(seq) * b.sin().signum() * if seq.is_intrinsic() { 1.0 } else { -1.0 }
                };
                assert!((y[2] - held).abs() < 1e-9 * unit, "{seq} frame {i}");
                assert!(
                    (y[0] - (p[0] + rho * (p[2] - held))).abs() < 1e-9 * unit,
                    "{seq} {i}: {y:?} vs {p:?}"
                );
                assert!((y[1] - p[1]).abs() < 1e-9 * unit, "{seq} {i}: {y:?} vs {p:?}");
            }
            // Consecutive frames: at most the path's step, plus (on the outer
            // angles, at and after a lock frame) the other outer angle's.
            let extra = [
                steps[2] * unit + 1e-9 * unit,
                1e-10 * unit,
                steps[2] * unit + 1e-9 * unit,
            ];
            assert!(
                largest_excess(&out, &path, extra) <= 0.0,
                "{seq} degrees {degrees}"
            );
        }
    }
    println!("through the lock: off the path by {worst_path:.1e} rad at most outside it (1° away), at the lock frames the rotation kept within {worst_rotation:.1e} rad");
}

#[test]
fn inside_the_band_off_the_lock_the_rotation_moves_by_at_most_2_delta_sin() {
    // At a distance δ ≤ 1e-7 from the lock, holding the third angle costs
    // 2δ·|sin(Δ/2)| rad, Δ what moved from the third angle to the first.
    let mut rng = Rng(15);
    let mut worst = 0.0f64;
    for seq in EulerSequence::all() {
        for _ in 0..200 {
            let delta = rng.uniform(-1e-7, 1e-7);
            let lock = if seq.is_proper() { 0.0 } else { FRAC_PI_2 };
            let x = [rng.uniform(-3.0, 3.0), lock + delta, rng.uniform(-3.0, 3.0)];
            let p = [rng.uniform(-3.0, 3.0), lock, rng.uniform(-3.0, 3.0)];
            let y = nearest_euler(seq, x, p, false).unwrap();
            assert_eq!(y[2], p[2]);
            // What moved, from the solution nearer: within ±π/2 (mod π).
            let moved = (x[2] - y[2]) - PI * ((x[2] - y[2]) / PI).round();
            let bound = 2.0 * delta.abs() * (moved / 2.0).sin().abs();
            assert!(bound <= 2f64.sqrt() * 1e-7);
            let e = angle_between(from_euler(seq, x).unwrap(), from_euler(seq, y).unwrap());
            worst = worst.max(e - bound);
            assert!(e <= bound * (1.0 + 1e-6) + 2e-15, "{seq}: {e:e} > {bound:e}");
        }
    }
    println!("inside the band: the rotation within 2δ|sin(Δ/2)| + {worst:.1e} rad");
}

#[test]
fn refusals_zero_and_one_frames() {
    let zyx: EulerSequence = "ZYX".parse().unwrap();
    let mut none: [f64; 0] = [];
    assert_eq!(unwrap_euler(zyx, &mut none, false), Ok(()));
    let mut one = [4.0, -3.0, 100.0];
    unwrap_euler(zyx, &mut one, false).unwrap();
    assert_eq!(one, [4.0, -3.0, 100.0]);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut t = [0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, bad, 0.0];
        let before = t;
        let e = unwrap_euler(zyx, &mut t, true).unwrap_err();
        assert_eq!(
            e,
            BatchError {
                index: 3,
                error: Error::NonFinite { param: "angles" }
            }
        );
        assert!(
            e.to_string()
                .starts_with("item 3: angles: every component must be finite"),
            "{e}"
        );
        assert_eq!(
            t.map(f64::to_bits),
            before.map(f64::to_bits),
            "nothing changed on error"
        );
    }
    let mut short = [0.0; 7];
    let e = unwrap_euler(zyx, &mut short, false).unwrap_err();
    assert_eq!(e.index, usize::MAX);
    assert_eq!(
        e.error,
        Error::Length {
            param: "angles",
            len: 7,
            expected: 3,
            multiple: true
        }
    );
    assert_eq!(
        nearest_euler(zyx, [0.0; 3], [f64::NAN, 0.0, 0.0], false),
        Err(Error::NonFinite { param: "previous" })
    );
    assert_eq!(
        nearest_euler(zyx, [0.0, f64::INFINITY, 0.0], [0.0; 3], false),
        Err(Error::NonFinite { param: "angles" })
    );
    // Huge angles stay finite.
    let y = nearest_euler(zyx, [-1.7e308, 0.1, 1.7e308], [1.7e308, 0.2, -1.7e308], false).unwrap();
    assert!(y.iter().all(|v| v.is_finite()));
}

#[test]
fn frames_to_euler_flags_at_the_band_edge_are_held() {
    // At the −90° edge, to_euler decides on the distance before the middle
    // angle is rounded: frames it flagged, 5e-17 inside the band as it
    // measured, were not held here (the third angle jumped to 0).
    let mut rng = Rng(0x5eed_ed9e);
    let mut missed = 0;
    for seq in EulerSequence::all().filter(|s| !s.is_proper()) {
        for _ in 0..2000 {
            let b = -FRAC_PI_2 + GIMBAL_LOCK_TOLERANCE + rng.uniform(-2e-16, 2e-16);
            let r = from_euler(seq, [0.5, b, 0.301]).unwrap();
            let e = to_euler(r, seq);
            if !e.gimbal_lock {
                continue;
            }
            let out = nearest_euler(seq, e.angles, [0.5, b, 0.301], false).unwrap();
            if out[2] != 0.301 {
                missed += 1;
            }
        }
    }
    assert_eq!(missed, 0, "frames to_euler flags but the track does not hold");
}

#[test]
fn an_angle_is_not_moved_where_an_f64_no_longer_holds_its_rotation() {
    // Next to a previous angle of 1e17 rad, 5 rad came out as 1e17 (2.76 rad
    // off); 1e20° as 1e20 (280° where 5° was meant). Below 2^22 half turns it
    // still runs on.
    let zyx: EulerSequence = "ZYX".parse().unwrap();
    for (previous, degrees) in [(1e17, false), (1e12, false), (1e20, true), (1.797e308, true)] {
        let out = nearest_euler(zyx, [5.0, 0.0, 0.0], [previous, 0.0, 0.0], degrees).unwrap();
        assert_eq!(out, [5.0, 0.0, 0.0], "next to {previous}");
    }
    let out = nearest_euler(zyx, [5.0, 0.0, 0.0], [4e6 * PI, 0.0, 0.0], false).unwrap();
    assert!(angle_between(rot(zyx, out, false), rot(zyx, [5.0, 0.0, 0.0], false)) < 3e-9 && out[0] > 1e7);
}
