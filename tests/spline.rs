//! `RotationSpline` against SciPy 1.17 (`tests/fixtures/interpolation.json`,
//! written by `scripts/fixtures/interpolation.py`) and against properties
//! that do not need SciPy: keyframes reproduced bit for bit; the angular
//! rate is the derivative of the rotation (body frame) and the
//! acceleration that of the rate (central differences); both continuous
//! across keyframes (their one-sided jumps shrink with the step); a turn at
//! constant rate about one axis reproduced; two keyframes give Slerp; and
//! the refusals.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::error::Error;
use rotkit::{from_axis_angle, to_rotation_vector, Rotation, RotationSpline, Slerp};
use serde_json::Value;

mod common;
use common::{numbers, quats};

fn fixture() -> Value {
    common::fixture("interpolation")
}

fn triples(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| {
            let x = numbers(x);
            [x[0], x[1], x[2]]
        })
        .collect()
}

/// Each fixture case's spline, SciPy's (10 iterations at most) or, with
/// `iterations`, iterated further.
fn splines_with(iterations: Option<usize>) -> Vec<(String, Vec<f64>, Vec<Rotation>, RotationSpline)> {
    let data = fixture();
    data["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|case| {
            let times = numbers(&case["times"]);
            let keys = quats(&case["quats"]);
            let spline = match iterations {
                None => RotationSpline::new(&times, &keys),
                Some(n) => RotationSpline::with_max_iterations(&times, &keys, n),
            }
            .unwrap();
            (case["name"].as_str().unwrap().to_string(), times, keys, spline)
        })
        .collect()
}

fn splines() -> Vec<(String, Vec<f64>, Vec<Rotation>, RotationSpline)> {
    splines_with(None)
}

/// The fixture splines iterated to convergence; those near half turns, whose
/// iteration does not converge (nor does SciPy's), are left out.
fn converged_splines() -> Vec<(String, Vec<f64>, Vec<Rotation>, RotationSpline)> {
    let all = splines_with(Some(200));
    let (done, not): (Vec<_>, Vec<_>) = all.into_iter().partition(|s| s.3.converged());
    let names: Vec<&str> = not.iter().map(|s| s.0.as_str()).collect();
    assert_eq!(names, ["near half turns"]);
    done
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn z(angle: f64) -> Rotation {
    from_axis_angle([0.0, 0.0, 1.0], angle).unwrap()
}

#[test]
fn agrees_with_scipy() {
    let data = fixture();
    assert_eq!(data["scipy"], "1.17.1");
    let (mut worst_q, mut worst_w, mut worst_a) = (0.0f64, 0.0f64, 0.0f64);
    let mut count = 0;
    for (case, (name, _, _, spline)) in data["cases"].as_array().unwrap().iter().zip(splines()) {
        let ts = numbers(&case["spline_t"]);
        let qs = quats(&case["spline_q"]);
        let rates = triples(&case["spline_rate"]);
        let accs = triples(&case["spline_acc"]);
        let (mut q_many, mut w_many, mut a_many) = (
            vec![0.0; 4 * ts.len()],
            vec![0.0; 3 * ts.len()],
            vec![0.0; 3 * ts.len()],
        );
        spline.at_many(&ts, &mut q_many).unwrap();
        spline.angular_rate_many(&ts, &mut w_many).unwrap();
        spline.angular_acceleration_many(&ts, &mut a_many).unwrap();
        for (i, &t) in ts.iter().enumerate() {
            let r = spline.at(t).unwrap();
            let err = r.angle_to(qs[i]);
            assert!(err <= 1e-12, "{name}: t = {t}: rotation {err:e} rad from SciPy");
            let w = spline.angular_rate(t).unwrap();
            let err_w = norm(sub(w, rates[i])) / (1.0 + norm(rates[i]));
            assert!(
                err_w <= 1e-10,
                "{name}: t = {t}: rate {w:?} vs {:?} ({err_w:e})",
                rates[i]
            );
            let a = spline.angular_acceleration(t).unwrap();
            let err_a = norm(sub(a, accs[i])) / (1.0 + norm(accs[i]));
            assert!(
                err_a <= 1e-10,
                "{name}: t = {t}: acceleration {a:?} vs {:?} ({err_a:e})",
                accs[i]
            );
            worst_q = worst_q.max(err);
            worst_w = worst_w.max(err_w);
            worst_a = worst_a.max(err_a);
            count += 1;
            assert_eq!(q_many[4 * i..4 * i + 4], r.to_quaternion(false));
            assert_eq!(w_many[3 * i..3 * i + 3], w);
            assert_eq!(a_many[3 * i..3 * i + 3], a);
        }
    }
    assert!(count > 400);
    println!(
        "RotationSpline vs SciPy: {count} times; worst rotation {worst_q:e} rad, rate {worst_w:e}, acceleration {worst_a:e} (relative to 1 + |SciPy's|)"
    );
}

#[test]
fn exact_at_keyframes() {
    for (name, times, keys, spline) in splines() {
        for (t, key) in times.iter().zip(&keys) {
            assert_eq!(spline.at(*t).unwrap(), *key, "{name}: {t}");
        }
    }
}

#[test]
fn rate_and_acceleration_are_the_derivatives() {
    // Central differences: the rotation vector of R(t − h)⁻¹ R(t + h) over
    // 2h is the body-frame rate (to O(h²)); the rate's difference quotient
    // is the acceleration.
    let mut worst = (0.0f64, 0.0f64);
    for (name, times, _, spline) in converged_splines() {
        if name == "small steps" {
            continue; // rates of 1e-4, where h² terms are relatively larger
        }
        for k in 0..times.len() - 1 {
            for f in [0.2, 0.5, 0.8] {
                let t = times[k] + f * (times[k + 1] - times[k]);
                let h = 1e-4 * (times[k + 1] - times[k]);
                let step = spline
                    .at(t - h)
                    .unwrap()
                    .inverse()
                    .multiply(spline.at(t + h).unwrap());
                let fd = to_rotation_vector(step).map(|c| c / (2.0 * h));
                let w = spline.angular_rate(t).unwrap();
                let err = norm(sub(fd, w)) / (1.0 + norm(w));
                assert!(err < 1e-6, "{name}: {t}: rate {w:?}, differences {fd:?}");
                let (wp, wm) = (
                    spline.angular_rate(t + h).unwrap(),
                    spline.angular_rate(t - h).unwrap(),
                );
                let fd = sub(wp, wm).map(|c| c / (2.0 * h));
                let a = spline.angular_acceleration(t).unwrap();
                let err_a = norm(sub(fd, a)) / (1.0 + norm(a));
                assert!(
                    err_a < 1e-6,
                    "{name}: {t}: acceleration {a:?}, differences {fd:?}"
                );
                worst = (worst.0.max(err), worst.1.max(err_a));
            }
        }
    }
    println!(
        "finite differences: rate {:e}, acceleration {:e}",
        worst.0, worst.1
    );
}

#[test]
fn rate_and_acceleration_continuous_across_keyframes() {
    // A jump at a keyframe would stay as h shrinks; a continuous function's
    // one-sided difference shrinks in proportion to h.
    for (name, times, _, spline) in converged_splines() {
        for &t in &times[1..times.len() - 1] {
            let jump = |f: &dyn Fn(f64) -> [f64; 3], h: f64| norm(sub(f(t + h), f(t - h)));
            let rate = |t: f64| spline.angular_rate(t).unwrap();
            let acc = |t: f64| spline.angular_acceleration(t).unwrap();
            let scale = 1.0 + norm(acc(t));
            for f in [&rate as &dyn Fn(f64) -> [f64; 3], &acc] {
                let (big, small) = (jump(f, 1e-5), jump(f, 1e-7));
                assert!(
                    small <= 0.02 * big + 1e-9 * scale,
                    "{name}: at {t}: jumps {big:e}, {small:e}"
                );
            }
            // And the rate at the keyframe is both sides' limit.
            assert!(norm(sub(rate(t), rate(t - 1e-9))) < 1e-6 * scale, "{name}: {t}");
        }
    }
}

#[test]
fn scipy_iterations_are_often_too_few() {
    // SciPy's 10 iterations leave the acceleration of random keyframes
    // jumping at keyframes (SciPy 1.17.1 measured 2.5e-3 at one of
    // "random 10"'s, of accelerations up to 22); the spline says so, and
    // iterating further removes the jump.
    let scipy = splines();
    let names: Vec<(&str, bool)> = scipy.iter().map(|s| (s.0.as_str(), s.3.converged())).collect();
    assert_eq!(
        names,
        [
            ("random 2", true),
            ("random 3", false),
            ("random 10", false),
            ("random 25", false),
            ("near half turns", false),
            ("near half turns 2", true),
            ("small steps", true),
            ("wide times", false),
        ]
    );
    let (_, times, keys, spline) = &scipy[2];
    let better = RotationSpline::with_max_iterations(times, keys, 30).unwrap();
    assert!(better.converged());
    let jump = |s: &RotationSpline, t: f64| {
        norm(sub(
            s.angular_acceleration(t + 1e-9).unwrap(),
            s.angular_acceleration(t - 1e-9).unwrap(),
        ))
    };
    let worst = |s: &RotationSpline| {
        times[1..times.len() - 1]
            .iter()
            .map(|&t| jump(s, t))
            .fold(0.0, f64::max)
    };
    let (before, after) = (worst(spline), worst(&better));
    assert!(before > 1e-3 && after < 1e-6, "{before:e} {after:e}");
    println!("acceleration jumps at keyframes: SciPy's 10 iterations {before:e}, 30 iterations {after:e}");
}

#[test]
fn constant_rate_about_one_axis() {
    let times = [-0.5, 0.1, 0.35, 1.9, 2.0, 4.2, 4.3];
    let rate = 1.3;
    let keys: Vec<Rotation> = times.iter().map(|t| z(rate * t)).collect();
    let spline = RotationSpline::new(&times, &keys).unwrap();
    let (mut worst_r, mut worst_w, mut worst_a) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..=1000 {
        let t = -0.5 + 4.8 * i as f64 / 1000.0;
        worst_r = worst_r.max(spline.at(t).unwrap().angle_to(z(rate * t)));
        worst_w = worst_w.max(norm(sub(spline.angular_rate(t).unwrap(), [0.0, 0.0, rate])));
        worst_a = worst_a.max(norm(spline.angular_acceleration(t).unwrap()));
    }
    assert!(
        worst_r < 4e-15 && worst_w < 1e-14 && worst_a < 1e-13,
        "{worst_r:e} {worst_w:e} {worst_a:e}"
    );
    println!("constant rate: rotation {worst_r:e} rad, rate {worst_w:e}, acceleration {worst_a:e}");
}

#[test]
fn two_keyframes_are_slerp() {
    let keys = [z(0.3), from_axis_angle([1.0, 2.0, -0.5], 2.5).unwrap()];
    let times = [1.0, 3.5];
    let spline = RotationSpline::new(&times, &keys).unwrap();
    let slerp = Slerp::new(&times, &keys).unwrap();
    let w0 = spline.angular_rate(1.0).unwrap();
    for i in 0..=50 {
        let t = 1.0 + 2.5 * i as f64 / 50.0;
        assert!(spline.at(t).unwrap().angle_to(slerp.at(t).unwrap()) < 2e-15);
        assert!(norm(sub(spline.angular_rate(t).unwrap(), w0)) < 1e-15);
        assert!(norm(spline.angular_acceleration(t).unwrap()) < 1e-15);
    }
    // The rate is the step's rotation vector over the time.
    let v = to_rotation_vector(keys[0].inverse().multiply(keys[1]));
    assert!(norm(sub(w0, v.map(|c| c / 2.5))) < 1e-15);
}

#[test]
fn refusals() {
    let r = [Rotation::IDENTITY, z(1.0), z(2.0)];
    assert_eq!(
        RotationSpline::new(&[0.0], &r[..1]).unwrap_err(),
        Error::TooFew {
            param: "rotations",
            len: 1,
            min: 2
        }
    );
    assert_eq!(
        RotationSpline::new(&[0.0, 1.0, 2.0, 3.0], &r).unwrap_err(),
        Error::Length {
            param: "times",
            len: 4,
            expected: 3,
            multiple: false
        }
    );
    for (times, index, finite) in [
        ([0.0, 1.0, 1.0], 2, true),
        ([0.0, -1.0, 1.0], 1, true),
        ([0.0, f64::NAN, 1.0], 1, false),
        ([f64::INFINITY, 0.0, 1.0], 0, false),
    ] {
        assert_eq!(
            RotationSpline::new(&times, &r).unwrap_err(),
            Error::NotIncreasing {
                param: "times",
                index,
                finite
            }
        );
    }
    // 1/Δt³ overflows; an iteration diverges (SciPy's fails there too).
    assert_eq!(
        RotationSpline::new(&[0.0, 1e-300, 1.0], &r).unwrap_err(),
        Error::Overflow { param: "times" }
    );
    let keys: Vec<Rotation> = (0..6)
        .map(|i| from_axis_angle([1.0, i as f64, 2.0], 1.0 + i as f64).unwrap())
        .collect();
    assert_eq!(
        RotationSpline::new(&[-1e3, -999.0, 0.0, 1e-3, 2.0, 5e3], &keys).unwrap_err(),
        Error::Diverged { param: "times" }
    );
    let spline = RotationSpline::new(&[0.0, 1.0, 2.0], &[r[0], r[2], r[1]]).unwrap();
    assert_eq!(spline.at(f64::NAN).unwrap_err(), Error::NonFinite { param: "t" });
    assert_eq!(
        spline.angular_rate(f64::INFINITY).unwrap_err(),
        Error::NonFinite { param: "t" }
    );
    // Extrapolation as SciPy; so far out that the rotation vector overflows.
    assert!(spline.at(-5.0).is_ok() && spline.angular_acceleration(7.0).is_ok());
    for t in [1e300, -1e120] {
        assert_eq!(spline.at(t).unwrap_err(), Error::Overflow { param: "t" });
        assert_eq!(
            spline.angular_rate(t).unwrap_err(),
            Error::Overflow { param: "t" }
        );
        assert_eq!(
            spline.angular_acceleration(t).unwrap_err(),
            Error::Overflow { param: "t" }
        );
    }
    let mut out = [0.0; 6];
    let e = spline.angular_rate_many(&[0.0, 1.0], &mut out[..5]).unwrap_err();
    assert_eq!(
        (e.index, e.error),
        (
            usize::MAX,
            Error::Length {
                param: "out",
                len: 5,
                expected: 6,
                multiple: false
            }
        )
    );
    let e = spline
        .angular_acceleration_many(&[0.0, f64::NAN], &mut out)
        .unwrap_err();
    assert_eq!((e.index, e.error), (1, Error::NonFinite { param: "t" }));
    assert!(spline.at_many(&[], &mut []).is_ok());
}

#[test]
fn hostile_inputs_never_panic() {
    // Every combination of awkward times gives a spline or an error, and
    // every awkward query a value or an error: no panic, no non-finite
    // number returned.
    let awkward = [
        0.0,
        -0.0,
        1e-300,
        -1e-300,
        1e-320,
        1.0,
        1e300,
        -1e300,
        f64::MAX,
        f64::NAN,
        f64::INFINITY,
    ];
    let keys = [
        z(0.0),
        from_axis_angle([1.0, 1.0, 0.0], std::f64::consts::PI - 1e-9).unwrap(),
        z(-2.0),
    ];
    for a in awkward {
        for b in awkward {
            let times = [a.min(0.0) - 1.0, a, b];
            for spline in [
                RotationSpline::new(&times, &keys),
                RotationSpline::new(&times[1..], &keys[1..]),
            ]
            .into_iter()
            .flatten()
            {
                for t in awkward.iter().chain(&times) {
                    if let Ok(w) = spline.angular_rate(*t) {
                        assert!(w.iter().all(|c| c.is_finite()));
                    }
                    if let Ok(a) = spline.angular_acceleration(*t) {
                        assert!(a.iter().all(|c| c.is_finite()));
                    }
                    if let Ok(r) = spline.at(*t) {
                        assert!(r.to_quaternion(false).iter().all(|c| c.is_finite()));
                    }
                }
            }
            if let Ok(slerp) = Slerp::new(&times, &keys) {
                for t in awkward.iter().chain(&times) {
                    if let Ok(r) = slerp.at(*t) {
                        assert!(r.to_quaternion(false).iter().all(|c| c.is_finite()));
                    }
                }
            }
        }
    }
}

/// Uneven gaps and near-half-turn steps whose iteration diverges: the
/// rates are NaN after a few solves, which no convergence test passes, so
/// the loop ran all of `max_iterations` before reporting the overflow
/// (with `usize::MAX`, for ever). It stops at the first non-finite rate.
#[test]
fn a_diverging_iteration_stops_at_once() {
    let times = [
        935.9653998247251,
        935.9665451593653,
        2117.6715185399535,
        2683.63171168553,
    ];
    let q = [
        [0.0, 0.0, 0.0, 1.0],
        [
            0.46011044665355577,
            0.8817305634943601,
            -0.10416112968571141,
            0.0002221323485865299,
        ],
        [
            -0.1297197330018859,
            0.08220861675290592,
            0.12635131184141177,
            0.9800254487499026,
        ],
        [
            0.9454789378228131,
            -0.13196932811498813,
            0.2803434874704691,
            0.10030555120839026,
        ],
    ];
    let keys: Vec<Rotation> = q
        .iter()
        .map(|q| Rotation::from_quaternion(*q, false).unwrap())
        .collect();
    assert_eq!(
        RotationSpline::with_max_iterations(&times, &keys, 10).unwrap_err(),
        Error::Diverged { param: "times" }
    );
    // Returns (with the same refusal) rather than iterating for ever.
    assert_eq!(
        RotationSpline::with_max_iterations(&times, &keys, usize::MAX).unwrap_err(),
        Error::Diverged { param: "times" }
    );
}

/// The spline does not depend on the unit of time: keyframe times × `s`
/// give the same iterations (so the same `converged`) and the same
/// rotations at the same scaled times, rates ÷ `s` and accelerations ÷
/// `s²`: bit for bit for `s` a power of two, 2^±900 (which scale every
/// step of the arithmetic exactly), and to the rounding of the scaled
/// times for powers of ten, 1e-300 to 1e300. Its convergence test once
/// compared rate changes with `1e-9 · (1 + |rate|)` in the caller's unit,
/// absolute for the small rates of times in ms or ns, so that it stopped
/// after one solve and said converged; and gaps above 1e102 made `Δt³`
/// overflow and the cubics' leading coefficients 0 (0.9 rad off at 1e103,
/// converged), those from 1e104 refused as diverging.
#[test]
fn the_unit_of_time_does_not_matter() {
    let keys = [
        Rotation::IDENTITY,
        from_axis_angle([1.0, 0.0, 0.0], 1.0).unwrap(),
        from_axis_angle([0.0, 1.0, 0.0], 1.0).unwrap(),
        from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap(),
    ];
    let mut cases = vec![("axes".to_string(), vec![0.0, 1.0, 2.0, 3.0], keys.to_vec())];
    cases.extend(
        splines()
            .into_iter()
            .map(|(name, times, keys, _)| (name, times, keys)),
    );
    let twos = [
        -900, -500, -340, -100, -40, -20, -10, -1, 1, 10, 20, 30, 40, 100, 340, 345, 500, 900,
    ];
    let tens = [
        1e-300, 1e-200, 1e-150, 1e-100, 1e-12, 1e-9, 1e-6, 1e-3, 0.37, 1e3, 1e6, 1e9, 1e12, 1e50, 1e102,
        1e103, 1e104, 1e150, 1e200, 1e300,
    ];
    let scales = twos
        .iter()
        .map(|&k| (2f64.powi(k), true))
        .chain(tens.iter().map(|&s| (s, false)));
    let (mut worst_q, mut worst_w, mut worst_a) = (0.0f64, 0.0f64, 0.0f64);
    for (name, times, keys) in &cases {
        let (t0, t1) = (times[0], times[times.len() - 1]);
        let queries: Vec<f64> = (0..=40)
            .map(|i| t0 - 0.1 + (t1 - t0 + 0.2) * i as f64 / 40.0)
            .collect();
        for iterations in [10, 1000] {
            let unit = RotationSpline::with_max_iterations(times, keys, iterations).unwrap();
            for (s, exact) in scales.clone() {
                let scaled: Vec<f64> = times.iter().map(|t| t * s).collect();
                let spline = RotationSpline::with_max_iterations(&scaled, keys, iterations).unwrap();
                let at = format!("{name}, {iterations} iterations, times × {s:e}");
                assert_eq!(spline.converged(), unit.converged(), "{at}");
                for &u in &queries {
                    let (r, r_s) = (unit.at(u).unwrap(), spline.at(u * s).unwrap());
                    let w = unit.angular_rate(u).unwrap();
                    let w_s = spline.angular_rate(u * s).unwrap().map(|c| c * s);
                    let a = unit.angular_acceleration(u).unwrap();
                    let a_s = spline.angular_acceleration(u * s);
                    // Accelerations past f64 overflow; those below it round
                    // to 0, or to subnormals, which hold fewer digits.
                    let expected = a.map(|c| c / s / s);
                    let a_s = if expected.iter().any(|c| c.is_infinite()) {
                        assert_eq!(a_s.unwrap_err(), Error::Overflow { param: "t" }, "{at}: t = {u}");
                        None
                    } else if expected.iter().zip(a).any(|(e, a)| a != 0.0 && e.abs() < 1e-290) {
                        assert!(a_s.unwrap().iter().all(|c| c.abs() < 1e-280), "{at}: t = {u}");
                        None
                    } else {
                        Some(a_s.unwrap().map(|c| c * s * s))
                    };
                    if exact {
                        assert_eq!(r_s, r, "{at}: t = {u}");
                        assert_eq!(w_s, w, "{at}: t = {u}");
                        if let Some(a_s) = a_s {
                            assert_eq!(a_s, a, "{at}: t = {u}");
                        }
                        continue;
                    }
                    // Times t·s round to t·s(1 ± ε/2): the keyframes' move the
                    // spline, the query's moves along it, by |ω t| ε or so (up
                    // to 2e-13 rad here, times up to 34).
                    let err = r_s.angle_to(r);
                    let ratio = err / (f64::EPSILON * (1.0 + u.abs()) * (1.0 + norm(w)));
                    assert!(ratio < 32.0, "{at}: t = {u}: {err:e} rad, {ratio} ε");
                    worst_q = worst_q.max(ratio);
                    let err = norm(sub(w_s, w)) / (1.0 + norm(w));
                    assert!(err < 1e-12, "{at}: t = {u}: rate {w_s:?} vs {w:?}");
                    worst_w = worst_w.max(err);
                    if let Some(a_s) = a_s {
                        let err = norm(sub(a_s, a)) / (1.0 + norm(a));
                        assert!(err < 1e-11, "{at}: t = {u}: acceleration {a_s:?} vs {a:?}");
                        worst_a = worst_a.max(err);
                    }
                }
            }
        }
    }
    println!(
        "times × 2^k: bit for bit; × 1e-300 … 1e300: rotation {worst_q:.1} ε (1 + |t|)(1 + |ω|), rate {worst_w:e}, acceleration {worst_a:e}"
    );
}

/// Far outside the range of times near f64::MAX, `t − t_k` passes f64
/// where the time in gaps, and the rotation, do not: the spline there is
/// that of the times ÷ 16 (exactly scaled) at `t` ÷ 16.
#[test]
fn extrapolation_beyond_f64_differences_of_times() {
    let keys = [z(0.0), from_axis_angle([1.0, 0.0, 0.0], 1.0).unwrap(), z(0.5)];
    let times = [1e308, 1.5e308, 1.7e308];
    let spline = RotationSpline::new(&times, &keys).unwrap();
    let reference = RotationSpline::new(&times.map(|t| t / 16.0), &keys).unwrap();
    for t in [-1.7e308, -f64::MAX] {
        let (w, w_ref) = (
            spline.angular_rate(t).unwrap(),
            reference.angular_rate(t / 16.0).unwrap(),
        );
        // Rounding t − t_k (in gaps) by ε moves the rotation by ε |ω| |t − t_k|.
        let x = t / 16.0 - 1e308 / 16.0;
        let bound = 4.0 * f64::EPSILON * norm(w_ref.map(|c| c * x));
        let err = spline.at(t).unwrap().angle_to(reference.at(t / 16.0).unwrap());
        assert!(err < bound, "{t:e}: {err:e} rad, more than {bound:e}");
        let (w, w_ref) = (w.map(|c| c * 16e300), w_ref.map(|c| c * 1e300));
        let err = norm(sub(w, w_ref)) / norm(w_ref);
        assert!(err < 1e-13, "{t:e}: rate × 16e300 {w:?} vs × 1e300 {w_ref:?}");
    }
}

/// `converged` means what it says: the acceleration's jump at inner
/// keyframes (its size just after less just before) is below 1e-6 of its
/// size whenever the spline says it converged, in any unit of time.
#[test]
fn converged_means_a_continuous_acceleration() {
    let mut cases: Vec<(String, Vec<f64>, Vec<Rotation>)> = splines()
        .into_iter()
        .map(|(name, times, keys, _)| (name, times, keys))
        .collect();
    cases.push((
        "axes".into(),
        vec![0.0, 1.0, 2.0, 3.0],
        vec![
            Rotation::IDENTITY,
            from_axis_angle([1.0, 0.0, 0.0], 1.0).unwrap(),
            from_axis_angle([0.0, 1.0, 0.0], 1.0).unwrap(),
            from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap(),
        ],
    ));
    let mut worst = 0.0f64;
    let mut checked = 0;
    for (name, times, keys) in &cases {
        for s in [1e-9, 1e-3, 1.0, 1e3, 1e6, 1e9, 1e12] {
            let scaled: Vec<f64> = times.iter().map(|t| t * s).collect();
            let spline = RotationSpline::with_max_iterations(&scaled, keys, 1000).unwrap();
            if !spline.converged() {
                continue;
            }
            for k in 1..scaled.len() - 1 {
                let d = 1e-9 * (scaled[k + 1] - scaled[k - 1]);
                let after = spline.angular_acceleration(scaled[k] + d).unwrap();
                let before = spline.angular_acceleration(scaled[k] - d).unwrap();
                let jump = norm(sub(after, before)) / norm(after).max(norm(before));
                assert!(jump < 1e-6, "{name}, times × {s:e}, keyframe {k}: jump {jump:e}");
                worst = worst.max(jump);
                checked += 1;
            }
        }
    }
    assert!(checked > 100);
    println!("acceleration jumps where converged: at most {worst:e} of its size");
}
