//! Modified Rodrigues parameters, `Rotation::magnitude` and `Rotation::pow`
//! against SciPy 1.17.1 (`from_mrp`, `as_mrp`, `magnitude`, `r ** t`;
//! tests/fixtures/mrp.json from scripts/fixtures/mrp.py) and against closed
//! forms (`p = axis·tan(θ/4)`, the shadow `−p/|p|²`, powers about one axis).
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use rotkit::{from_axis_angle, from_mrp, to_axis_angle, to_mrp, Error, Rotation, POW_TURN_LIMIT};
use serde_json::Value;

mod common;
use common::Rng;

fn fixture() -> Value {
    common::fixture("mrp")
}

fn numbers<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| a[i].as_f64().unwrap())
}

fn records<'a>(f: &'a Value, key: &str) -> &'a Vec<Value> {
    let r = f[key].as_array().unwrap();
    assert!(r.len() > 100, "{key}: {} records", r.len());
    r
}

fn rot(q: [f64; 4]) -> Rotation {
    Rotation::from_quaternion(q, false).unwrap()
}

fn norm(v: [f64; 3]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

#[test]
fn scipy_as_mrp() {
    let f = fixture();
    assert_eq!(f["scipy"], "1.17.1");
    let mut worst = 0.0f64;
    for r in records(&f, "as_mrp") {
        let q: [f64; 4] = numbers(&r["q"]);
        let expected: [f64; 3] = numbers(&r["mrp"]);
        let p = to_mrp(rot(q));
        assert!(norm(p) <= 1.0 + 1e-16);
        // Relative to |p|: tiny rotations keep their digits.
        let e = norm([0, 1, 2].map(|i| p[i] - expected[i])) / norm(expected);
        worst = worst.max(e);
        assert!(e <= 4e-16, "{q:?}: {p:?} vs SciPy {expected:?}");
    }
    eprintln!("to_mrp vs SciPy as_mrp: worst relative {worst:.1e}");
}

#[test]
fn scipy_from_mrp() {
    let f = fixture();
    let mut worst = 0.0f64;
    for r in records(&f, "from_mrp") {
        let p: [f64; 3] = numbers(&r["p"]);
        let expected = rot(numbers(&r["q"]));
        let got = from_mrp(p).unwrap();
        let e = got.angle_to(expected);
        // Tiny rotations: relative to the angle too.
        let m = expected.magnitude();
        let bound = if m < 1e-3 { 4e-16 * m + 1e-30 } else { 6e-16 };
        worst = worst.max(e);
        assert!(e <= bound, "{p:?}: {e:e} rad from SciPy (angle {m:e})");
    }
    eprintln!("from_mrp vs SciPy: worst {worst:.1e} rad");
}

#[test]
fn scipy_magnitude() {
    let f = fixture();
    let (mut worst, mut worst_scipy, mut apart) = (0.0f64, 0.0f64, 0.0f64);
    for r in records(&f, "magnitude") {
        let q: [f64; 4] = numbers(&r["q"]);
        let scipy = r["magnitude"].as_f64().unwrap();
        let exact = r["exact"].as_f64().unwrap();
        let got = rot(q).magnitude();
        assert!((0.0..=PI).contains(&got));
        // Relative for tiny angles, absolute near π.
        let rel = |v: f64| (v - exact).abs() / exact.max(1.0);
        worst = worst.max(rel(got));
        worst_scipy = worst_scipy.max(rel(scipy));
        apart = apart.max((got - scipy).abs() / exact.max(1.0));
        assert!(rel(got) <= 4e-16, "{q:?}: {got} vs exact {exact}");
        assert!(
            (got - scipy).abs() / exact.max(1.0) <= 5e-16,
            "{q:?}: {got} vs SciPy {scipy}"
        );
    }
    eprintln!(
        "magnitude: worst relative {worst:.1e} from the 200-bit value (SciPy's {worst_scipy:.1e}); {apart:.1e} from SciPy"
    );
}

#[test]
fn scipy_pow() {
    let f = fixture();
    let (mut worst, mut worst_scipy, mut apart) = (0.0f64, 0.0f64, 0.0f64);
    for r in records(&f, "pow") {
        let q: [f64; 4] = numbers(&r["q"]);
        let t = r["t"].as_f64().unwrap();
        let scipy = rot(numbers(&r["q_pow"]));
        let exact = rot(numbers(&r["exact"]));
        let got = rot(q).pow(t).unwrap();
        let m = rot(q).magnitude();
        // Relative for tiny angles; an error δ in the angle of the stored
        // (normalized) quaternion becomes |t|·δ.
        let scale = m.clamp(1e-300, 1.0) * (1.0 + t.abs());
        let (e, es, ea) = (
            got.angle_to(exact) / scale,
            scipy.angle_to(exact) / scale,
            got.angle_to(scipy) / scale,
        );
        worst = worst.max(e);
        worst_scipy = worst_scipy.max(es);
        apart = apart.max(ea);
        assert!(
            e <= 5e-16,
            "{q:?} ** {t}: {e:e} (relative) from the 200-bit value"
        );
        assert!(ea <= 1e-15, "{q:?} ** {t}: {ea:e} (relative) from SciPy");
    }
    eprintln!(
        "pow: worst {worst:.1e} × min(θ, 1)·(1 + |t|) rad from the 200-bit value (SciPy's {worst_scipy:.1e}); \
         {apart:.1e} from SciPy"
    );
}

impl Rng {
    /// A unit vector (of one uniform in the cube [−1, 1)³).
    fn unit(&mut self) -> [f64; 3] {
        let v = self.vector();
        let n = norm(v);
        v.map(|c| c / n)
    }
}

#[test]
fn closed_forms_near_zero_and_pi_and_the_shadow_set() {
    let mut rng = Rng(21);
    let mut worst = 0.0f64;
    for k in 0..=15 {
        for theta in [10f64.powi(-k), PI - 10f64.powi(-k), 1.0 + k as f64 / 8.0] {
            for _ in 0..50 {
                let axis = rng.unit();
                let expected = from_axis_angle(axis, theta).unwrap();
                let t = (theta / 4.0).tan();
                let p = axis.map(|c| c * t);
                let e = from_mrp(p).unwrap().angle_to(expected);
                // The shadow: the same rotation by θ − 2π, p/|p|² reversed.
                let shadow = axis.map(|c| -c / t);
                let es = from_mrp(shadow).unwrap().angle_to(expected);
                worst = worst.max(e).max(es);
                let bound = if theta < 1e-3 { 4e-16 * theta } else { 8e-16 };
                assert!(e <= bound, "θ {theta}: {e:e}");
                assert!(es <= 1.2e-15, "θ {theta}, shadow: {es:e}");
                // Out: norm ≤ 1, the direction and tan(θ/4) of this rotation.
                let back = to_mrp(expected);
                let n = norm(back);
                assert!(
                    n <= 1.0 && (n - t).abs() <= 8e-16 * t,
                    "θ {theta}: |p| {n} vs tan(θ/4) {t}"
                );
            }
        }
    }
    eprintln!("from_mrp vs axis·tan(θ/4): worst {worst:.1e} rad");
}

#[test]
fn round_trips_within_4e_15_rad() {
    let mut rng = Rng(22);
    let mut worst = 0.0f64;
    for i in 0..20000 {
        let theta = match i % 3 {
            0 => (rng.signed() + 1.0) * PI / 2.0,
            1 => 10f64.powi(-(i % 16)),
            _ => PI - 10f64.powi(-(i % 16)),
        };
        let r = from_axis_angle(rng.unit(), theta).unwrap();
        let p = to_mrp(r);
        let back = from_mrp(p).unwrap();
        let e = r.angle_to(back);
        worst = worst.max(e);
        assert!(e <= 4e-15, "{r:?}: {e:e}");
        // And p → r → p.
        let p2 = to_mrp(back);
        assert!(norm([0, 1, 2].map(|j| p2[j] - p[j])) <= 4e-16 * norm(p).max(1e-300) + 1e-300);
    }
    eprintln!("MRP round trips: worst {worst:.1e} rad");
}

#[test]
fn at_exactly_pi_the_canonical_sign() {
    // [0, −1, 0, 0] and [0, 1, 0, 0] are one half turn; its MRPs ±(0, 1, 0)
    // both have norm 1; the canonical quaternion's is returned.
    assert_eq!(to_mrp(rot([0.0, -1.0, 0.0, 0.0])), [0.0, 1.0, 0.0]);
    assert_eq!(to_mrp(rot([-3.0, 4.0, 0.0, 0.0])), [0.6, -0.8, 0.0]);
    // from_mrp of either is that half turn.
    for p in [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]] {
        assert_eq!(from_mrp(p).unwrap().to_quaternion(false), [0.0, 1.0, 0.0, 0.0]);
    }
}

#[test]
fn huge_tiny_and_refused() {
    // Huge |p| is nearly a full turn: about 4/|p| rad from the identity.
    for n in [1e10, 1e100, 1e200, 1e300, f64::MAX] {
        let r = from_mrp([n, 0.0, 0.0]).unwrap();
        let a = r.magnitude();
        assert!((a - 4.0 / n).abs() <= 1e-15 * (4.0 / n) + 1e-320, "{n:e}: {a:e}");
        let r = from_mrp([n, -n, n]).unwrap();
        assert!(r.magnitude() <= 4.0 / n * 1.0001, "{n:e}");
    }
    let r = from_mrp([3e-310, 0.0, -1e-300]).unwrap();
    let a = to_axis_angle(r);
    assert!((a.angle - 4e-300).abs() <= 4e-315, "{}", a.angle);
    assert_eq!(from_mrp([0.0, -0.0, 0.0]), Ok(Rotation::IDENTITY));
    for bad in [[f64::NAN, 0.0, 0.0], [0.0, f64::INFINITY, 0.0]] {
        assert_eq!(from_mrp(bad), Err(Error::NonFinite { param: "p" }));
    }
}

#[test]
fn pow_closed_forms() {
    let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    let r = z(0.6);
    for (t, expected) in [
        (2.0, 1.2),
        (-2.5, -1.5),
        (0.5, 0.3),
        (1.0 / 3.0, 0.2),
        (7.0, 4.2), // past π: the same rotation as −(2π − 4.2)
        (-10.0, -6.0),
        (1e-12, 6e-13),
    ] {
        let e = r.pow(t).unwrap().angle_to(z(expected));
        assert!(e <= 1e-15 * expected.abs().min(1.0) + 1e-30, "t = {t}: {e:e}");
    }
    // Exactly: 0, 1 and −1.
    assert_eq!(r.pow(0.0).unwrap(), Rotation::IDENTITY);
    assert_eq!(r.pow(1.0).unwrap(), r);
    assert_eq!(r.pow(-1.0).unwrap(), r.inverse());
    // Tiny angles keep their digits.
    let tiny = from_axis_angle([1.0, 2.0, 2.0], 3e-200).unwrap();
    let got = tiny.pow(3.0).unwrap().magnitude();
    assert!((got - 9e-200).abs() <= 1e-15 * 9e-200, "{got:e}");
    // A half turn: the canonical axis, +y here (stored [0, 1, 0, 0]).
    let half = rot([0.0, -1.0, 0.0, 0.0]);
    let root = half.pow(0.5).unwrap();
    assert!(root.angle_to(from_axis_angle([0.0, 1.0, 0.0], PI / 2.0).unwrap()) <= 2e-16);
    // r^t r^s = r^(t+s) about one axis.
    let mut rng = Rng(23);
    for _ in 0..1000 {
        let r = from_axis_angle(rng.unit(), (rng.signed() + 1.0) * 1.5).unwrap();
        let (t, s) = (rng.signed() * 3.0, rng.signed() * 3.0);
        let e = r
            .pow(t)
            .unwrap()
            .multiply(r.pow(s).unwrap())
            .angle_to(r.pow(t + s).unwrap());
        assert!(e <= 4e-15, "{e:e}");
    }
    assert_eq!(r.pow(f64::NAN), Err(Error::NonFinite { param: "t" }));
    assert_eq!(r.pow(f64::INFINITY), Err(Error::NonFinite { param: "t" }));
    assert!(matches!(
        z(3.0).pow(f64::MAX),
        Err(Error::NoDigits { param: "t", .. })
    ));
}

/// Large `|t|`: θ is rounded before it is multiplied, so the result is off
/// by about 2.4·2⁻⁵³·|t|·θ (measured against mpmath), and past
/// |t|·θ = 2⁵¹ that is a radian or more. A half turn (θ = π exactly,
/// stored exactly) to an even power is the identity: at t = 1e10 the
/// result is 2.24e-6 rad off (within the bound, 8.4e-6); t = 1e16 gave a
/// rotation 0.38 rad off, 4e17 2.2 rad, 1e300 one of no meaning, all
/// without an error (SciPy's are the same, and NaN for 1e300): these are
/// refused.
#[test]
fn pow_refuses_where_no_digit_would_be_right() {
    let half = rot([0.0, 0.0, 1.0, 0.0]);
    let bound = |t: f64| 2.4 * f64::EPSILON / 2.0 * t.abs() * PI + f64::EPSILON;
    for t in [2.0, 1e6, 1e10, 7e14] {
        let e = half.pow(t).unwrap().magnitude();
        assert!(e <= bound(t), "t = {t:e}: {e:e} > {:e}", bound(t));
    }
    // The line: |t|·θ = 2^51.
    let t = POW_TURN_LIMIT / PI;
    assert!(half.pow(t).is_ok() && half.pow(-t).is_ok());
    for t in [t * (1.0 + 4.0 * f64::EPSILON), 1e16, -4e17, 1e300, f64::MAX] {
        match half.pow(t) {
            Err(Error::NoDigits { param: "t", turn }) => {
                assert!(turn == (t * PI).abs() || (turn - (t * PI).abs()).abs() <= 1e-15 * turn)
            }
            other => panic!("t = {t:e}: {other:?}"),
        }
    }
    // Small angles take large t: θ = 1e-10 to 1e20, a turn of 1e10 rad.
    let small = from_axis_angle([0.0, 0.0, 1.0], 1e-10).unwrap();
    assert!(small.pow(1e20).is_ok());
    assert_eq!(POW_TURN_LIMIT, 2f64.powi(51));
}

#[test]
fn magnitude_closed_forms() {
    assert_eq!(Rotation::IDENTITY.magnitude(), 0.0);
    assert_eq!(rot([0.0, 0.0, 1.0, 0.0]).magnitude(), PI);
    let mut rng = Rng(24);
    for k in 0..=15 {
        for theta in [10f64.powi(-k), PI - 10f64.powi(-k)] {
            let m = from_axis_angle(rng.unit(), theta).unwrap().magnitude();
            assert!((m - theta).abs() <= 4e-16 * theta.min(1.0), "θ {theta}: {m}");
        }
    }
}
