//! `from_unit_vectors` against an independent reference: the half-vector
//! formula `q = [â × h, â·h]`, `h = â + b̂`, evaluated in double-double
//! arithmetic (about 106 bits), where its cancellation near antiparallel
//! still leaves far more digits than an f64 holds. Errors are the rotation
//! angle between rotkit's result and the reference (atan2-based).
#![cfg(not(target_arch = "wasm32"))]

use rotkit::{from_unit_vectors, Rotation};

mod common;
use common::{cross, dd_cross, dd_dot, dd_unit, near_one, Rng};

/// The reference rotation, by the half-vector formula in double-double.
fn reference(a: [f64; 3], b: [f64; 3]) -> Rotation {
    let (ua, ub) = (dd_unit(near_one(a)), dd_unit(near_one(b)));
    let h = [ua[0].add(ub[0]), ua[1].add(ub[1]), ua[2].add(ub[2])];
    let c = dd_cross(ua, h);
    let w = dd_dot(ua, h);
    let n = dd_dot(c, c).add(w.mul(w)).sqrt();
    let q = [c[0].div(n).0, c[1].div(n).0, c[2].div(n).0, w.div(n).0];
    Rotation::from_quaternion(q, false).unwrap()
}

/// The worst error over `cases`.
fn worst(cases: impl Iterator<Item = ([f64; 3], [f64; 3])>) -> f64 {
    cases
        .map(|(a, b)| from_unit_vectors(a, b).unwrap().angle_to(reference(a, b)))
        .fold(0.0, f64::max)
}

#[test]
fn random_pairs_within_1e_15_rad() {
    let mut r = Rng(1);
    let e = worst((0..20000).map(|_| (r.vector(), r.vector())));
    eprintln!("from_unit_vectors, 20000 random pairs: worst {e:.1e} rad");
    assert!(e <= 1e-15, "worst {e:e}");
}

#[test]
fn near_antiparallel_and_parallel_within_2e_15_rad() {
    let mut r = Rng(2);
    for phi in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-15] {
        let mut cases = Vec::new();
        for _ in 0..2000 {
            let a = r.vector();
            let k = cross(a, r.vector());
            let s = [r.signed() * 3.0 + 4.0, r.signed() * 3.0 + 4.0];
            let near = |sign: f64| [0, 1, 2].map(|i| s[0] * (sign * a[i] + phi * k[i]));
            cases.push((a.map(|c| c * s[1]), near(-1.0)));
            cases.push((a.map(|c| c * s[1]), near(1.0)));
        }
        let e = worst(cases.into_iter());
        eprintln!("from_unit_vectors, 4000 pairs {phi:.0e} rad from (anti)parallel: worst {e:.1e} rad");
        assert!(e <= 2e-15, "φ = {phi:e}: worst {e:e}");
    }
}

#[test]
fn huge_tiny_and_subnormal_lengths() {
    let mut r = Rng(3);
    for (sa, sb) in [
        (1e300, 1e-300),
        (1e-310, 1e308),
        (1e-318, 1.0),
        (f64::MAX, f64::MAX),
    ] {
        let e = worst((0..500).map(|_| {
            let (a, b) = (r.vector(), r.vector());
            (a.map(|c| c * sa), b.map(|c| c * sb))
        }));
        assert!(e <= 1e-15, "{sa:e}, {sb:e}: worst {e:e}");
    }
}

#[test]
fn power_of_two_scales_change_no_bit() {
    // Ordinary lengths are taken as they are and others scaled first: both
    // paths must give the same bits.
    let mut r = Rng(4);
    for _ in 0..2000 {
        let (a, b) = (r.vector(), r.vector());
        let want = from_unit_vectors(a, b).unwrap().to_quaternion(false);
        for (ka, kb) in [(-1000, 0), (0, 1000), (-99, 99), (-120, 7), (300, -300), (1, -1)] {
            let scale = |v: [f64; 3], k: i32| v.map(|c| c * 2f64.powi(k));
            let got = from_unit_vectors(scale(a, ka), scale(b, kb)).unwrap();
            assert_eq!(got.to_quaternion(false), want, "{a:?} · 2^{ka}, {b:?} · 2^{kb}");
        }
    }
}

#[test]
fn parallel_is_the_identity_and_antiparallel_a_documented_half_turn() {
    for a in [[1.0, 2.0, 3.0], [0.0, 0.0, 5e-324], [-1e300, 1e300, 0.0]] {
        assert_eq!(
            from_unit_vectors(a, a.map(|c| c * 4.0))
                .unwrap()
                .to_quaternion(false),
            [0.0, 0.0, 0.0, 1.0]
        );
        let half = from_unit_vectors(a, a.map(|c| -c)).unwrap();
        let [x, y, z, w] = half.to_quaternion(false);
        assert_eq!(w, 0.0, "{a:?}: a half turn");
        // The axis is perpendicular to a and a × e for a's least aligned axis e.
        assert!(
            (x * a[0] + y * a[1] + z * a[2]).abs() <= 1e-15 * a.iter().fold(0.0f64, |m, c| m.max(c.abs()))
        );
        let back = half.apply(a).unwrap();
        assert!(
            (0..3).all(|i| (back[i] + a[i]).abs() <= 4e-16 * a.iter().fold(0.0f64, |m, c| m.max(c.abs()))),
            "{back:?}"
        );
    }
    assert_eq!(
        from_unit_vectors([0.0, 0.0, 1.0], [0.0, 0.0, -1.0])
            .unwrap()
            .to_quaternion(false),
        [0.0, 1.0, 0.0, 0.0]
    );
    // A tie: x is taken, so the axis is (1, 1, 1) × x = (0, 1, −1), normalized.
    let [x, y, z, w] = from_unit_vectors([1.0, 1.0, 1.0], [-1.0, -1.0, -1.0])
        .unwrap()
        .to_quaternion(false);
    assert!(x == 0.0 && w == 0.0 && (y - 0.5f64.sqrt()).abs() <= 2e-16 && (z + 0.5f64.sqrt()).abs() <= 2e-16);
}

/// Within 1e-154 of antiparallel, |a × b|² underflows: b = (−1, 0, t) read
/// as antiparallel for t = 1e-200 (the half turn about z, π from the
/// smallest rotation, about −y) and gave a quaternion of norm 0.71 for
/// t = 1.6e-162. The smallest rotation is [0, −cos(t/2), 0, sin(t/2)].
#[test]
fn a_cross_product_too_small_to_square_still_gives_the_smallest_rotation() {
    for t in [
        1e-150,
        1e-154,
        1.586305994855124e-162,
        1e-200,
        3e-266,
        1e-300,
        1e-310,
        5e-324,
    ] {
        // sin(t/2) ≈ t/2, to 2 ulps, or to the last bit of a subnormal.
        let near = |w: f64, k: f64| (w - t / 2.0).abs() <= k * f64::EPSILON * (t / 2.0) + 5e-324;
        let q = from_unit_vectors([1.0, 0.0, 0.0], [-1.0, 0.0, t])
            .unwrap()
            .to_quaternion(false);
        assert_eq!([q[0], q[1], q[2]], [0.0, -1.0, 0.0], "t = {t:e}: {q:?}");
        assert!(near(q[3], 2.0), "t = {t:e}: {q:?}");
        // And scaled, or along another axis.
        let q2 = from_unit_vectors([0.0, 3e-20, 0.0], [0.0, -5e40, t * 5e40])
            .unwrap()
            .to_quaternion(false);
        assert_eq!([q2[0], q2[1], q2[2]], [1.0, 0.0, 0.0], "t = {t:e}: {q2:?}");
        // Scaled by powers of two: the same w, where it was taken from the
        // cross product before its rescale (3e-266: 1.4999e-266, or 0).
        assert!(near(q2[3], 4.0), "t = {t:e}: {q2:?}");
        for k in [-100, -90, 90] {
            let s = 2f64.powi(k);
            let scaled = from_unit_vectors([s, 0.0, 0.0], [-s, 0.0, t * s]).unwrap();
            if (t * s).is_normal() {
                assert_eq!(scaled.to_quaternion(false), q, "t = {t:e}, scale 2^{k}");
            }
        }
    }
}

#[test]
fn bad_vectors_are_refused_by_name() {
    use rotkit::Error;
    assert_eq!(
        from_unit_vectors([0.0; 3], [1.0, 0.0, 0.0]),
        Err(Error::ZeroNorm { param: "a" })
    );
    assert_eq!(
        from_unit_vectors([1.0, 0.0, 0.0], [0.0; 3]),
        Err(Error::ZeroNorm { param: "b" })
    );
    assert_eq!(
        from_unit_vectors([f64::NAN, 0.0, 0.0], [1.0; 3]),
        Err(Error::NonFinite { param: "a" })
    );
    assert_eq!(
        from_unit_vectors([1.0; 3], [0.0, f64::INFINITY, 0.0]),
        Err(Error::NonFinite { param: "b" })
    );
}
