//! Davenport angles against independent references: SciPy 1.17.1's
//! `from_davenport`/`as_davenport` (tests/fixtures/davenport.json, made by
//! scripts/fixtures/davenport.py), products of elemental rotation matrices
//! (Rodrigues' formula, multiplied here), round trips over random rotations
//! and random axis triples, and rotkit's Euler angles for coordinate axes.
//! Errors between rotations are `Rotation::angle_to` (atan2-based).
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use rotkit::{
    from_davenport, from_euler, from_matrix, to_davenport, to_euler, DavenportOrder, Error, EulerSequence,
    Rotation, AXES_ORTHOGONALITY_TOLERANCE, GIMBAL_LOCK_TOLERANCE,
};
use serde_json::Value;

use DavenportOrder::{Extrinsic, Intrinsic};

mod common;
use common::Rng;

/// Random axis triples for the round trips.
impl Rng {
    /// Axes `n1, n2` orthonormal (the first two columns of a random
    /// rotation's matrix), `n3` at the angle `lambda` from `n1` about `n2`,
    /// each scaled by a random length.
    fn axes(&mut self, lambda: f64) -> [[f64; 3]; 3] {
        let m = rotkit::to_matrix(self.rotation());
        let n1 = [m[0], m[3], m[6]];
        let n2 = [m[1], m[4], m[7]];
        let c = cross(n2, n1);
        let (s, co) = lambda.sin_cos();
        let n3: [f64; 3] = std::array::from_fn(|i| co * n1[i] + s * c[i]);
        let mut scaled = [n1, n2, n3];
        for a in scaled.iter_mut() {
            let k = self.uniform(0.2, 5.0);
            *a = a.map(|v| k * v);
        }
        scaled
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|v| v / n)
}

type M3 = [[f64; 3]; 3];

/// Rodrigues: `I + sin a K + (1 − cos a) K²`, `K` the cross-product matrix of
/// the unit axis.
fn elemental_matrix(axis: [f64; 3], a: f64) -> M3 {
    let [x, y, z] = unit(axis);
    let k = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]];
    let k2 = mul(k, k);
    let (s, c) = a.sin_cos();
    std::array::from_fn(|i| {
        std::array::from_fn(|j| f64::from(u8::from(i == j)) + s * k[i][j] + (1.0 - c) * k2[i][j])
    })
}

fn mul(a: M3, b: M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The reference rotation: the product of the three elemental matrices,
/// intrinsic `R1 R2 R3`, extrinsic `R3 R2 R1`.
fn reference(axes: [[f64; 3]; 3], order: DavenportOrder, angles: [f64; 3]) -> Rotation {
    let [r1, r2, r3] = std::array::from_fn(|i| elemental_matrix(axes[i], angles[i]));
    let m = match order {
        Intrinsic => mul(mul(r1, r2), r3),
        Extrinsic => mul(mul(r3, r2), r1),
    };
    from_matrix(m.concat().try_into().unwrap(), false).unwrap()
}

/// λ as `to_davenport` documents it, of the sequence in its extrinsic
/// form: the signed angle about the second axis from the third to the
/// first, exactly 0 or π where `sin λ` is at rounding level (≤ 4ε).
fn lambda(axes: [[f64; 3]; 3], order: DavenportOrder) -> f64 {
    let [a1, n2, a3] = axes.map(unit);
    let (n1, n3) = if order == Intrinsic { (a3, a1) } else { (a1, a3) };
    let c = cross(n1, n2);
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let sin = dot(n3, c);
    let sin = if sin.abs() <= 4.0 * f64::EPSILON { 0.0 } else { sin };
    sin.atan2(dot(n3, n1))
}

/// How far the sequence is from gimbal lock: the distance of θ, the turn
/// that takes the first axis to the third (0 or π at the lock), from 0 and
/// π, computed from the middle angle (θ = m + λ, or −(m + λ) for λ < 0). The
/// outer angles are conditioned as 1/sin θ: near the lock an error of
/// rounding size in the rotation moves them by about ε/θ.
fn lock_distance(middle: f64, axes: [[f64; 3]; 3], order: DavenportOrder) -> f64 {
    let l = lambda(axes, order);
    let theta = if l >= 0.0 { middle + l } else { -(middle + l) };
    theta.abs().min((PI - theta).abs())
}

/// Checks the documented ranges.
fn assert_in_range(angles: [f64; 3], axes: [[f64; 3]; 3], order: DavenportOrder) {
    let l = lambda(axes, order);
    let (lo, hi) = if l >= 0.0 { (-l, PI - l) } else { (-l - PI, -l) };
    let slack = 1e-15;
    assert!(angles[0].abs() <= PI && angles[2].abs() <= PI, "{angles:?}");
    assert!(
        lo - slack <= angles[1] && angles[1] <= hi + slack,
        "{angles:?} not in [{lo}, {hi}]"
    );
}

fn axes_of(v: &Value) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| v[i][j].as_f64().unwrap()))
}

fn nums<const N: usize>(v: &Value) -> [f64; N] {
    std::array::from_fn(|i| v[i].as_f64().unwrap())
}

fn fixtures() -> Value {
    let v = common::fixture("davenport");
    assert_eq!(v["scipy"], "1.17.1");
    v
}

fn order_of(v: &Value) -> DavenportOrder {
    match v.as_str().unwrap() {
        "i" => Intrinsic,
        "e" => Extrinsic,
        other => panic!("order {other}"),
    }
}

/// SciPy's angles, or where its middle angle is outside the range
/// `to_davenport` documents the other solution `(α + π, −β, γ + π)`, at
/// the lock `(α, −β, 0)`: for first and third axes the same or opposite
/// to rounding SciPy picks the range by the sign of that rounding (see
/// `same_or_opposite_outer_axes_keep_the_range_whatever_the_rounding`).
fn in_documented_range(scipy: [f64; 3], lock: bool, axes: [[f64; 3]; 3], order: DavenportOrder) -> [f64; 3] {
    let l = lambda(axes, order);
    let (lo, hi) = if l >= 0.0 { (-l, PI - l) } else { (-l - PI, -l) };
    if lo - 1e-15 <= scipy[1] && scipy[1] <= hi + 1e-15 {
        return scipy;
    }
    assert!(l == 0.0 || l == PI, "{axes:?} {order:?} {scipy:?}");
    if lock {
        return [scipy[0], -scipy[1], 0.0];
    }
    let wrap = |a: f64| if a > PI { a - 2.0 * PI } else { a };
    [wrap(scipy[0] + PI), -scipy[1], wrap(scipy[2] + PI)]
}

#[test]
fn scipy_as_davenport() {
    let (mut worst_angle, mut worst_rot, mut worst_lock_rot, mut compared, mut locks) =
        (0.0f64, 0.0f64, 0.0f64, 0, 0);
    let mut worst_near = 0.0f64;
    for case in fixtures()["cases"].as_array().unwrap() {
        let axes = axes_of(&case["axes"]);
        let order = order_of(&case["order"]);
        for c in case["as"].as_array().unwrap() {
            let r = Rotation::from_quaternion(nums(&c["q"]), false).unwrap();
            let scipy = in_documented_range(nums(&c["angles"]), c["lock"].as_bool().unwrap(), axes, order);
            let ours = to_davenport(r, axes, order).unwrap();
            assert_eq!(
                ours.gimbal_lock,
                c["lock"].as_bool().unwrap(),
                "{axes:?} {order:?} {scipy:?}"
            );
            assert_in_range(ours.angles, axes, order);
            // As rotations: ours and SciPy's angles give the same rotation.
            let (a, b) = (reference(axes, order, ours.angles), reference(axes, order, scipy));
            if ours.gimbal_lock {
                locks += 1;
                // SciPy too sets the third angle to 0 and puts the free sum
                // or difference into the first: the same angles.
                assert_eq!((ours.angles[2], scipy[2]), (0.0, 0.0));
                for (x, y) in ours.angles.iter().zip(scipy) {
                    let d = (x - y).abs();
                    // SciPy's range is [-π, π), rotkit's [-π, π].
                    assert!(
                        d.min((2.0 * PI - d).abs()) <= 1e-12,
                        "{axes:?} {order:?} {scipy:?} {ours:?}"
                    );
                }
                worst_lock_rot = worst_lock_rot.max(a.angle_to(b));
                // Within the band the angles miss r by at most about the
                // band's width.
                assert!(a.angle_to(r) <= 4.0 * GIMBAL_LOCK_TOLERANCE);
            } else {
                compared += 1;
                worst_rot = worst_rot.max(a.angle_to(b)).max(a.angle_to(r));
                // Equal angles, to 1e-12 far from the lock and within the
                // outer angles' conditioning near it.
                let dist = lock_distance(ours.angles[1], axes, order);
                for (x, y) in ours.angles.iter().zip(scipy) {
                    let d = (x - y).abs();
                    assert!(
                        d <= 1e-12 + 1e-15 / dist,
                        "{axes:?} {order:?} {scipy:?} {:?}",
                        ours.angles
                    );
                    if dist > 0.1 {
                        worst_angle = worst_angle.max(d);
                    }
                    worst_near = worst_near.max(d * dist);
                }
            }
        }
    }
    println!(
        "as_davenport vs SciPy: {compared} compared, worst angle {worst_angle:e} (θ over 0.1 from the lock; worst \
         difference × distance {worst_near:e}), as rotations {worst_rot:e}; {locks} at lock, as rotations \
         {worst_lock_rot:e}"
    );
    assert!(compared > 700 && locks > 300);
    assert!(worst_angle <= 1e-12 && worst_rot <= 1e-12 && worst_lock_rot <= 1e-12);
}

#[test]
fn scipy_from_davenport() {
    let (mut worst, mut worst_ref, mut n) = (0.0f64, 0.0f64, 0);
    for case in fixtures()["cases"].as_array().unwrap() {
        let axes = axes_of(&case["axes"]);
        let order = order_of(&case["order"]);
        for c in case["from"].as_array().unwrap() {
            let angles = nums(&c["angles"]);
            let ours = from_davenport(axes, order, angles).unwrap();
            let scipy = Rotation::from_quaternion(nums(&c["q"]), false).unwrap();
            worst = worst.max(ours.angle_to(scipy));
            worst_ref = worst_ref.max(ours.angle_to(reference(axes, order, angles)));
            n += 1;
        }
    }
    println!("from_davenport: {n} cases, worst vs SciPy {worst:e}, vs matrix product {worst_ref:e}");
    assert!(n > 500 && worst <= 1e-12 && worst_ref <= 1e-14);
}

#[test]
fn from_davenport_is_the_elemental_product() {
    let mut rng = Rng(7);
    let mut worst = 0.0f64;
    for i in 0..3000 {
        let lambda = match i % 4 {
            0 => 0.0,
            1 => PI,
            _ => rng.uniform(-PI, PI),
        };
        let axes = rng.axes(lambda);
        let angles = [(); 3].map(|_| rng.uniform(-7.0, 7.0));
        for order in [Intrinsic, Extrinsic] {
            let r = from_davenport(axes, order, angles).unwrap();
            worst = worst.max(r.angle_to(reference(axes, order, angles)));
            // Canonical sign.
            assert!(r.to_quaternion(false)[3] >= 0.0);
        }
    }
    println!("from_davenport vs matrix products: worst {worst:e} rad");
    assert!(worst <= 4e-15);
    // Intrinsic with [a, b, c] is extrinsic about the reversed axes with
    // [c, b, a]; a single non-zero angle is one elemental turn.
    let axes = rng.axes(1.0);
    let a = from_davenport(axes, Intrinsic, [0.1, 0.2, 0.3]).unwrap();
    let b = from_davenport([axes[2], axes[1], axes[0]], Extrinsic, [0.3, 0.2, 0.1]).unwrap();
    assert!(a.angle_to(b) <= 1e-16);
    let one = from_davenport(axes, Extrinsic, [0.0, 0.7, 0.0]).unwrap();
    let [x, y, z] = unit(axes[1]).map(|v| v * 0.35f64.sin());
    assert!(one.angle_to(Rotation::from_quaternion([x, y, z, 0.35f64.cos()], false).unwrap()) <= 1e-16);
}

#[test]
fn round_trips_within_4e_15_rad_outside_the_lock_band() {
    let mut rng = Rng(2026);
    let (mut worst, mut worst_lock, mut n, mut locks) = (0.0f64, 0.0f64, 0, 0);
    let mut worst_by_kind = [0.0f64; 4];
    for i in 0..40_000 {
        let kind = i % 4;
        let lambda = match kind {
            0 => 0.0,
            1 => PI,
            2 => PI / 2.0,
            _ => rng.uniform(-PI, PI),
        };
        let axes = rng.axes(lambda);
        let order = if i % 8 < 4 { Intrinsic } else { Extrinsic };
        // Every 16th rotation is put within 1e-5 of the lock.
        let r = if i % 16 == 15 {
            let l = self::lambda(axes, order);
            let base = if rng.uniform(0.0, 1.0) < 0.5 { 0.0 } else { PI };
            let off = rng.uniform(-1e-5, 1e-5);
            let m = if l >= 0.0 { base - l + off } else { -base - l + off };
            from_davenport(axes, order, [rng.uniform(-PI, PI), m, rng.uniform(-PI, PI)]).unwrap()
        } else {
            rng.rotation()
        };
        let d = to_davenport(r, axes, order).unwrap();
        assert_in_range(d.angles, axes, order);
        let err = r.angle_to(from_davenport(axes, order, d.angles).unwrap());
        if d.gimbal_lock {
            locks += 1;
            assert_eq!(d.angles[2], 0.0);
            worst_lock = worst_lock.max(err);
        } else {
            n += 1;
            worst = worst.max(err);
            worst_by_kind[kind] = worst_by_kind[kind].max(err);
        }
    }
    println!(
        "round trips: {n} outside the band, worst {worst:e} rad (λ = 0, π, π/2, random: {worst_by_kind:?}); \
         {locks} at lock, worst {worst_lock:e}"
    );
    assert!(worst <= 4e-15, "{worst:e}");
    assert!(worst_lock <= 4e-7);
}

/// The middle angle's range as `to_davenport` documents it, sampled: λ the
/// signed angle about the middle axis that takes the third axis of the
/// extrinsic form onto the first (checked by turning it, not by λ's
/// formula); SciPy 1.17's `as_davenport` of 20,000 random rotations about
/// these axes gives middle angles in [-44.3°, 133.5°] extrinsic and
/// [-134.4°, 43.7°] intrinsic. (The docs had λ the other way round, from the
/// first axis to the third, which puts the range at [-135°, 45°] extrinsic.)
#[test]
fn middle_angle_range_is_set_by_the_turn_from_the_third_axis_to_the_first() {
    let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];
    let mut rng = Rng(155);
    for (order, l, lo, hi) in [(Extrinsic, 45.0, -45.0, 135.0), (Intrinsic, -45.0, -135.0, 45.0)] {
        let [a1, n2, a3] = axes.map(unit);
        let (n1, n3) = if order == Intrinsic { (a3, a1) } else { (a1, a3) };
        let turned =
            elemental_matrix(n2, f64::to_radians(l)).map(|row| (0..3).map(|k| row[k] * n3[k]).sum::<f64>());
        assert!(
            (0..3).all(|i| (turned[i] - n1[i]).abs() < 1e-15),
            "{order:?}: {turned:?}"
        );
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..20_000 {
            let m = to_davenport(rng.rotation(), axes, order).unwrap().angles[1].to_degrees();
            (min, max) = (min.min(m), max.max(m));
        }
        assert!(
            lo - 1e-12 <= min && min < lo + 2.0 && hi - 2.0 < max && max <= hi + 1e-12,
            "{order:?}: [{min}, {max}]"
        );
    }
    // The round trip: a middle angle outside the range comes back as the other solution.
    let r = from_davenport(
        axes,
        Extrinsic,
        [10f64.to_radians(), -100f64.to_radians(), 20f64.to_radians()],
    )
    .unwrap();
    let back = to_davenport(r, axes, Extrinsic)
        .unwrap()
        .angles
        .map(f64::to_degrees);
    assert!(
        back.iter()
            .zip([-170.0, 10.0, -160.0])
            .all(|(a, b)| (a - b).abs() < 1e-12),
        "{back:?}"
    );
}

/// Same and opposite outer axes that are not coordinate axes: the middle
/// angle in [0, π] and [−π, 0], whatever the rounding of `(n₁ × n₂)·n₃`
/// (zero in exact arithmetic), whose sign chose the range before: with the
/// issue's axes `[a, b, a]` the middle angle was negative for every
/// rotation (SciPy 1.17 gives it positive there), and for random
/// orthonormal `(a, b)` in about a third of the cases, `[a, b, −a]` split
/// between the ranges. Outer axes of different lengths (`a`, `2.7a`) are
/// the same axis too. Round trips stay within 4e-15 rad.
#[test]
fn same_or_opposite_outer_axes_keep_the_range_whatever_the_rounding() {
    let a = [0.12475946311071158, -0.8899401802915512, 0.43868160648352705];
    let b = [0.8432345773530339, -0.13789569762502962, -0.5195577197316548];
    let mut rng = Rng(404);
    let mut pairs = vec![(a, b)];
    for _ in 0..200 {
        let m = rotkit::to_matrix(rng.rotation());
        pairs.push(([m[0], m[3], m[6]], [m[1], m[4], m[7]]));
    }
    let (mut worst, mut n) = (0.0f64, 0);
    for (i, &(a, b)) in pairs.iter().enumerate() {
        let k = [1.0, 2.7, 0.3][i % 3];
        let a3 = a.map(|v| k * v);
        for (third, lo, hi) in [(a3, 0.0, PI), (a3.map(|v| -v), -PI, 0.0)] {
            for order in [Intrinsic, Extrinsic] {
                for _ in 0..10 {
                    let r = rng.rotation();
                    let d = to_davenport(r, [a, b, third], order).unwrap();
                    let m = d.angles[1];
                    assert!(lo <= m && m <= hi, "{a:?} {b:?} {third:?} {order:?}: {m}");
                    if !d.gimbal_lock {
                        n += 1;
                        worst =
                            worst.max(r.angle_to(from_davenport([a, b, third], order, d.angles).unwrap()));
                    }
                }
            }
        }
    }
    println!("same/opposite outer axes: {n} round trips, worst {worst:e} rad");
    assert!(worst <= 4e-15, "{worst:e}");
}

#[test]
fn lock_band_is_the_euler_tolerance() {
    // θ, the turn that lines the first axis up with the third, at 0.9 and
    // 1.1 times the tolerance from 0 and π.
    let mut rng = Rng(5);
    for order in [Intrinsic, Extrinsic] {
        let axes = rng.axes(0.8);
        let l = lambda(axes, order);
        for (base, off, lock) in [
            (0.0, 0.9, true),
            (0.0, 1.1, false),
            (PI, -0.9, true),
            (PI, -1.1, false),
        ] {
            // The middle angle at θ = base + δ (θ = m + λ, or −(m + λ) for
            // λ < 0, where the analysis runs on the negated second axis).
            let delta = off * GIMBAL_LOCK_TOLERANCE;
            let m = if l >= 0.0 {
                base - l + delta
            } else {
                -base - l - delta
            };
            let r = from_davenport(axes, order, [0.4, m, -1.2]).unwrap();
            let d = to_davenport(r, axes, order).unwrap();
            assert_eq!(d.gimbal_lock, lock, "{order:?} {base} {off}");
            if lock {
                assert_eq!(d.angles[2], 0.0);
                // Only the outer angles' sum (θ = 0) or difference (θ = π)
                // is determined; the first takes all of it.
                let outer = if base == 0.0 { 0.4 - 1.2 } else { 0.4 + 1.2 };
                assert!((d.angles[0] - outer).abs() <= 2e-7, "{d:?}");
            } else {
                let want = [0.4, m, -1.2];
                assert!(
                    d.angles.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-8),
                    "{d:?} {want:?}"
                );
            }
        }
    }
}

#[test]
fn coordinate_axes_give_rotkit_s_euler_angles_for_all_24_sequences() {
    let e = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut rng = Rng(99);
    let (mut worst, mut worst_near) = (0.0f64, 0.0f64);
    for seq in EulerSequence::all() {
        let axes = seq.axes().map(|a| e[a]);
        let order = if seq.is_intrinsic() { Intrinsic } else { Extrinsic };
        let singular = if seq.is_proper() {
            [0.0, PI]
        } else {
            [PI / 2.0, -PI / 2.0]
        };
        for i in 0..2000 {
            let r = match i % 10 {
                // At and near the lock (inside and outside the band).
                9 => {
                    let off = [0.0, 3e-8, -3e-8, 3e-7, -3e-7][(i / 10) % 5];
                    let mid = singular[(i / 50) % 2] + off;
                    from_euler(seq, [rng.uniform(-PI, PI), mid, rng.uniform(-PI, PI)]).unwrap()
                }
                _ => rng.rotation(),
            };
            let eu = to_euler(r, seq);
            let da = to_davenport(r, axes, order).unwrap();
            assert_eq!(da.gimbal_lock, eu.gimbal_lock, "{seq} {r:?}");
            // Equal to rounding at the lock; elsewhere within the outer
            // angles' conditioning.
            let dist = if da.gimbal_lock {
                1.0
            } else {
                lock_distance(da.angles[1], axes, order)
            };
            for (a, b) in da.angles.iter().zip(eu.angles) {
                let d = (a - b).abs();
                // ±π are the same turn.
                let d = if d > PI { 2.0 * PI - d } else { d };
                assert!(d <= 2e-15 + 1e-15 / dist, "{seq} {r:?}: {da:?} {eu:?}");
                if dist > 0.1 {
                    worst = worst.max(d);
                }
                worst_near = worst_near.max(d * dist);
            }
            assert!(
                from_davenport(axes, order, eu.angles)
                    .unwrap()
                    .angle_to(from_euler(seq, eu.angles).unwrap())
                    <= 1e-16
            );
        }
    }
    println!(
        "to_davenport vs to_euler on coordinate axes: worst angle difference {worst:e} rad where θ is over 0.1 \
         from the lock (or at it); worst difference × distance {worst_near:e}"
    );
    assert!(worst <= 4e-15, "{worst:e}");
}

#[test]
fn axis_lengths_do_not_matter() {
    let mut rng = Rng(11);
    let axes = rng.axes(2.0);
    let r = rng.rotation();
    let base = to_davenport(r, axes, Extrinsic).unwrap();
    for k in [1e-300, 1e-160, 3.0, 1e160, 1e300] {
        let scaled = axes.map(|a| a.map(|v| v * k));
        let d = to_davenport(r, scaled, Extrinsic).unwrap();
        assert!(
            d.angles
                .iter()
                .zip(base.angles)
                .all(|(a, b)| (a - b).abs() <= 4e-16),
            "{k}: {d:?}"
        );
        let q = from_davenport(scaled, Extrinsic, base.angles).unwrap();
        assert!(q.angle_to(r) <= 4e-15);
    }
    // Huge angles are reduced exactly (std's sin and cos, which the
    // reference uses, reduce huge arguments correctly too).
    let angles = [1e300, -1e300, 3e17];
    let big = from_davenport(axes, Intrinsic, angles).unwrap();
    assert!(big.angle_to(reference(axes, Intrinsic, angles)) <= 4e-15);
}

#[test]
fn refusals_name_the_argument() {
    let good = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let r = Rotation::from_quaternion([0.0, 0.0, 0.0, 1.0], false).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut axes = good;
            axes[i][1] = bad;
            assert_eq!(
                from_davenport(axes, Intrinsic, [0.0; 3]),
                Err(Error::NonFinite { param: "axes" })
            );
            assert_eq!(
                to_davenport(r, axes, Extrinsic),
                Err(Error::NonFinite { param: "axes" })
            );
        }
        let mut angles = [0.1, 0.2, 0.3];
        angles[1] = bad;
        assert_eq!(
            from_davenport(good, Extrinsic, angles),
            Err(Error::NonFinite { param: "angles" })
        );
    }
    for i in 0..3 {
        let mut axes = good;
        axes[i] = [0.0, -0.0, 0.0];
        assert_eq!(
            from_davenport(axes, Extrinsic, [0.0; 3]),
            Err(Error::ZeroNorm { param: "axes" })
        );
        assert_eq!(
            to_davenport(r, axes, Intrinsic),
            Err(Error::ZeroNorm { param: "axes" })
        );
    }
    // SciPy's tolerance on the cosine of normalized axes: 1e-7 passes,
    // just above it is refused (both signs, unlike SciPy's as_davenport,
    // which lets any negative cosine through).
    let tilted = |c: f64| [[1.0, 0.0, 0.0], [c, (1.0 - c * c).sqrt(), 0.0], [0.0, 0.0, 1.0]];
    assert!(from_davenport(tilted(AXES_ORTHOGONALITY_TOLERANCE), Extrinsic, [0.1; 3]).is_ok());
    assert!(to_davenport(r, tilted(-AXES_ORTHOGONALITY_TOLERANCE), Extrinsic).is_ok());
    for c in [1.0001e-7, -1.0001e-7, -0.6, 1.0] {
        let e = Error::AxesNotOrthogonal {
            param: "axes",
            first: 1,
            cosine: tilted(c)[1][0],
        };
        assert_eq!(from_davenport(tilted(c), Extrinsic, [0.0; 3]), Err(e));
        assert_eq!(to_davenport(r, tilted(c), Intrinsic), Err(e));
    }
    let second = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 1.0]];
    let e = to_davenport(r, second, Extrinsic).unwrap_err();
    assert!(
        matches!(e, Error::AxesNotOrthogonal { param: "axes", first: 2, cosine } if (cosine - 0.5f64.sqrt()).abs() < 1e-15)
    );
    assert_eq!(
        e.to_string(),
        "axes: axes 2 and 3 must be orthogonal (consecutive axes of a Davenport sequence), but the cosine of the \
         angle between them is 0.7071, beyond the tolerance 1e-7"
    );
    // First = third and first = −third are Davenport sequences.
    assert!(to_davenport(r, [good[0], good[1], good[0]], Extrinsic).is_ok());
    assert!(to_davenport(r, [good[0], good[1], [-1.0, 0.0, 0.0]], Intrinsic).is_ok());
}

#[test]
fn nearly_orthogonal_axes_cost_about_their_cosine() {
    // Axes accepted at a cosine ε up to the tolerance do not reach every
    // rotation: the round trip misses by a few ε (as documented), and
    // nothing worse.
    let mut rng = Rng(31);
    for eps in [1e-12, 1e-9, 0.9 * AXES_ORTHOGONALITY_TOLERANCE] {
        let mut worst = 0.0f64;
        for i in 0..2000 {
            let lambda = rng.uniform(-PI, PI);
            let mut axes = rng.axes(lambda);
            // Tilt the second axis towards the first (or the third) by ε.
            let t = unit(axes[if i % 2 == 0 { 0 } else { 2 }]);
            let n2 = unit(axes[1]);
            axes[1] = std::array::from_fn(|j| n2[j] + eps * t[j]);
            let order = if i % 4 < 2 { Intrinsic } else { Extrinsic };
            let r = rng.rotation();
            let d = to_davenport(r, axes, order).unwrap();
            if !d.gimbal_lock {
                worst = worst.max(r.angle_to(from_davenport(axes, order, d.angles).unwrap()));
            }
        }
        println!("cosine {eps:e}: worst round trip {worst:e} rad");
        assert!(worst <= 5.0 * eps + 4e-15, "{eps:e}: {worst:e}");
    }
}
