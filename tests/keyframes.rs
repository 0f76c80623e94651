//! `Slerp` against SciPy 1.17 (`tests/fixtures/interpolation.json`, written
//! by `scripts/fixtures/interpolation.py`) and against closed forms: a turn
//! about one axis at a constant rate, the shorter way round past a half
//! turn, keyframes reproduced bit for bit, and its refusals.
#![cfg(not(target_arch = "wasm32"))]

use rotkit::error::Error;
use rotkit::look::rotate_towards;
use rotkit::{from_axis_angle, Rotation, Slerp};
use serde_json::Value;

mod common;
use common::{numbers, quats};

fn fixture() -> Value {
    common::fixture("interpolation")
}

fn z(angle: f64) -> Rotation {
    from_axis_angle([0.0, 0.0, 1.0], angle).unwrap()
}

#[test]
fn agrees_with_scipy() {
    let data = fixture();
    assert_eq!(data["scipy"], "1.17.1");
    let mut worst = 0.0f64;
    let mut count = 0;
    for case in data["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let times = numbers(&case["times"]);
        let keys = quats(&case["quats"]);
        let slerp = Slerp::new(&times, &keys).unwrap();
        let ts = numbers(&case["slerp_t"]);
        let expected = quats(&case["slerp_q"]);
        let mut out = vec![0.0; 4 * ts.len()];
        slerp.at_many(&ts, &mut out).unwrap();
        for (i, (&t, want)) in ts.iter().zip(&expected).enumerate() {
            let got = slerp.at(t).unwrap();
            let err = got.angle_to(*want);
            assert!(err <= 1e-12, "{name}: t = {t}: {err:e} rad from SciPy");
            worst = worst.max(err);
            count += 1;
            // The batch form gives the same quaternions, bit for bit.
            assert_eq!(out[4 * i..4 * i + 4], got.to_quaternion(false), "{name}: t = {t}");
        }
    }
    assert!(count > 400);
    println!("Slerp vs SciPy: {count} times, worst {worst:e} rad");
}

#[test]
fn exact_at_keyframes_and_unsorted_batches() {
    let data = fixture();
    for case in data["cases"].as_array().unwrap() {
        let times = numbers(&case["times"]);
        let keys = quats(&case["quats"]);
        let slerp = Slerp::new(&times, &keys).unwrap();
        for (t, key) in times.iter().zip(&keys) {
            assert_eq!(slerp.at(*t).unwrap(), *key);
        }
        // Unsorted times (binary searches) give what single calls give.
        let mut ts = numbers(&case["slerp_t"]);
        ts.reverse();
        let third = ts.len() / 3;
        ts.rotate_left(third);
        let mut out = vec![0.0; 4 * ts.len()];
        slerp.at_many(&ts, &mut out).unwrap();
        for (i, t) in ts.iter().enumerate() {
            assert_eq!(out[4 * i..4 * i + 4], slerp.at(*t).unwrap().to_quaternion(false));
        }
    }
}

#[test]
fn constant_rate_about_one_axis() {
    // Keyframes of a turn at 1.3 rad per unit time, uneven times, steps
    // below π: every time in between is the closed form.
    let times = [-0.5, 0.1, 0.35, 1.9, 2.0, 4.2];
    let rate = 1.3;
    let keys: Vec<Rotation> = times.iter().map(|t| z(rate * t)).collect();
    let slerp = Slerp::new(&times, &keys).unwrap();
    let mut worst = 0.0f64;
    for i in 0..=1000 {
        let t = -0.5 + 4.7 * i as f64 / 1000.0;
        let t = t.min(4.2);
        let err = slerp.at(t).unwrap().angle_to(z(rate * t));
        worst = worst.max(err);
    }
    assert!(worst < 4e-16 * 8.0, "{worst:e}");
    println!("constant rate: worst {worst:e} rad");
}

#[test]
fn angle_grows_linearly_within_each_step() {
    let data = fixture();
    let case = &data["cases"][2];
    let times = numbers(&case["times"]);
    let keys = quats(&case["quats"]);
    let slerp = Slerp::new(&times, &keys).unwrap();
    for k in 0..keys.len() - 1 {
        let whole = keys[k].angle_to(keys[k + 1]);
        for f in [0.1, 0.25, 0.5, 0.75, 0.9] {
            let t = times[k] + f * (times[k + 1] - times[k]);
            let alpha = (t - times[k]) / (times[k + 1] - times[k]);
            let r = slerp.at(t).unwrap();
            assert!((keys[k].angle_to(r) - alpha * whole).abs() < 1e-14);
            assert!((r.angle_to(keys[k + 1]) - (1.0 - alpha) * whole).abs() < 1e-14);
        }
    }
}

#[test]
fn shorter_way_round_past_a_half_turn() {
    use std::f64::consts::PI;
    for excess in [1e-9, 1e-3, 0.5] {
        // A step of π + excess about z is π − excess about −z.
        let slerp = Slerp::new(&[0.0, 1.0], &[Rotation::IDENTITY, z(PI + excess)]).unwrap();
        for f in [0.1, 0.5, 0.9] {
            let err = slerp.at(f).unwrap().angle_to(z(-(PI - excess) * f));
            assert!(err < 1e-15, "{excess}: {f}: {err:e}");
        }
        let before = Slerp::new(&[0.0, 1.0], &[Rotation::IDENTITY, z(PI - excess)]).unwrap();
        assert!(before.at(0.5).unwrap().angle_to(z((PI - excess) / 2.0)) < 1e-15);
    }
    // Exactly a half turn: one of the two equally short ways, the same for
    // every time and from both ends (the midpoint is a quarter turn from
    // each end).
    let slerp = Slerp::new(&[0.0, 1.0], &[Rotation::IDENTITY, z(PI)]).unwrap();
    let mid = slerp.at(0.5).unwrap();
    assert!((Rotation::IDENTITY.angle_to(mid) - PI / 2.0).abs() < 1e-15);
    assert!(mid.angle_to(z(PI / 2.0)) < 1e-15);
    assert!(slerp.at(0.25).unwrap().angle_to(z(PI / 4.0)) < 1e-15);
    assert!(slerp.at(0.75).unwrap().angle_to(z(3.0 * PI / 4.0)) < 1e-15);
}

/// Rotations within about 1e-16 of a half turn apart: the sign of `a·b`
/// (the `w` of `a⁻¹b`) picks the shorter way, and the f64 product's
/// rounding exceeded it (0 or the wrong sign here): Slerp went the long
/// way, π off the short arc's midpoint, and `rotate_towards` stepped
/// 1e-10 the other way (2e-10 off). Rows [a, b, the short arc's midpoint
/// normalize(a ± b), a 1e-10 rad step from a towards b]: the exact sign
/// from rational arithmetic, the rest from mpmath at 60 digits
/// (scripts/fixtures/near_half_turn.py).
#[test]
fn steps_within_1e_16_of_a_half_turn_take_the_shorter_way() {
    #[rustfmt::skip]
    let cases: [[[f64; 4]; 4]; 4] = [
    [[0.3125732991353199, -0.2387996267699633, 0.48218654895868207, 0.7827955051771213], [0.4032854319835443, 0.5581644982180065, -0.6132361130026633, 0.38698155380879795], [-0.06414316427287443, -0.5635387371413967, 0.7745807925382865, 0.27988272910078377], [0.31257329911515563, -0.23879962679787153, 0.4821865489893439, 0.7827955051577722]],  // a·b = -2.80e-18, f64 0.0e+00
    [[-0.08916017393664478, -0.6414954878243627, -0.08453679485293464, 0.7572235685717679], [-0.49151662534320717, 0.39847745587119454, 0.6874381563569454, 0.35644902210303425], [0.28450897524373586, -0.7353719207376641, -0.5458687229066603, 0.28339039953500467], [-0.08916017391206896, -0.6414954878442866, -0.08453679488730655, 0.7572235685539455]],  // a·b = -3.14e-17, f64 6.9e-18
    [[0.26777781086079794, -0.23114665371102355, 0.3509416701890276, 0.8670099264793517], [0.1660909292763082, 0.8037402567610028, -0.4540548926646416, 0.3467701794001184], [0.30679152829581174, 0.4048848195806785, -0.07291205884250378, 0.8582721437366989], [0.26777781086910246, -0.23114665367083653, 0.3509416701663249, 0.8670099264966902]],  // a·b = 1.71e-17, f64 -2.8e-17
    [[-0.6178987435871701, 0.3193384810404611, 0.5077275810338178, 0.5083667776888217], [0.7417158906514508, 0.23800247002234945, 0.61077349499284, 0.1420144345924626], [-0.9613927276705964, 0.05751324494557048, -0.0728644645339901, 0.25905022610701617], [-0.6178987436242559, 0.31933848102856094, 0.5077275810032791, 0.5083667776817209]],  // a·b = -2.34e-18, f64 5.6e-17
    ];
    for [a, b, mid, step] in cases {
        let (ra, rb) = (q(a), q(b));
        // Stored as given, so the exact sign is the one of these numbers.
        assert_eq!((ra.to_quaternion(false), rb.to_quaternion(false)), (a, b));
        let mid = q(mid);
        let e = Slerp::new(&[0.0, 1.0], &[ra, rb])
            .unwrap()
            .at(0.5)
            .unwrap()
            .angle_to(mid);
        assert!(e <= 4e-16, "Slerp {a:?} {b:?}: {e:e}");
        let e = rotate_towards(ra, rb, 1e-10).unwrap().angle_to(q(step));
        assert!(e <= 4e-16, "rotate_towards {a:?} {b:?}: {e:e}");
    }
}

fn q(v: [f64; 4]) -> Rotation {
    Rotation::from_quaternion(v, false).unwrap()
}

#[test]
fn refusals() {
    let r = [Rotation::IDENTITY, z(1.0), z(2.0)];
    assert_eq!(
        Slerp::new(&[0.0], &r[..1]).unwrap_err(),
        Error::TooFew {
            param: "rotations",
            len: 1,
            min: 2
        }
    );
    assert_eq!(
        Slerp::new(&[], &[]).unwrap_err(),
        Error::TooFew {
            param: "rotations",
            len: 0,
            min: 2
        }
    );
    assert_eq!(
        Slerp::new(&[0.0, 1.0], &r).unwrap_err(),
        Error::Length {
            param: "times",
            len: 2,
            expected: 3,
            multiple: false
        }
    );
    for (times, index, finite) in [
        ([0.0, 1.0, 1.0], 2, true),
        ([0.0, 2.0, 1.0], 2, true),
        ([1.0, 0.0, 2.0], 1, true),
        ([0.0, f64::NAN, 2.0], 1, false),
        ([f64::NEG_INFINITY, 0.0, 2.0], 0, false),
        ([0.0, 1.0, f64::INFINITY], 2, false),
    ] {
        assert_eq!(
            Slerp::new(&times, &r).unwrap_err(),
            Error::NotIncreasing {
                param: "times",
                index,
                finite
            },
            "{times:?}"
        );
    }
    assert_eq!(
        Slerp::new(&[-1e308, 1e308], &r[..2]).unwrap_err(),
        Error::Overflow { param: "times" }
    );
    let slerp = Slerp::new(&[0.0, 1.0, 2.0], &r).unwrap();
    assert_eq!(slerp.at(f64::NAN).unwrap_err(), Error::NonFinite { param: "t" });
    for t in [-1e-300, 2.0000000000000004, f64::INFINITY] {
        assert!(matches!(
            slerp.at(t),
            Err(Error::NonFinite { .. } | Error::OutOfRange { param: "t", .. })
        ));
    }
    assert_eq!(
        slerp.at(2.5).unwrap_err(),
        Error::OutOfRange {
            param: "t",
            value: 2.5,
            low: 0.0,
            high: 2.0
        }
    );
    assert_eq!(
        slerp.at(2.5).unwrap_err().to_string(),
        "t: 2.5 is 0.5 outside the range [0, 2] of the keyframe times (both inclusive)"
    );
    let mut out = [0.0; 8];
    let e = slerp.at_many(&[0.0, 1.0], &mut out[..7]).unwrap_err();
    assert_eq!(
        (e.index, e.error),
        (
            usize::MAX,
            Error::Length {
                param: "out",
                len: 7,
                expected: 8,
                multiple: false
            }
        )
    );
    let e = slerp.at_many(&[0.5, 3.0], &mut out).unwrap_err();
    assert_eq!(e.index, 1);
    assert_eq!(e.error.param(), "t");
    assert!(slerp.at_many(&[], &mut []).is_ok());
}
