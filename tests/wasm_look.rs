//! The toolkit's look and MRP exports (`src/wasm/toolkit/look.rs`,
//! `src/wasm/toolkit/mrp.rs`), called inside wasm as the façade
//! (`js/toolkit/look.js`, `js/toolkit/mrp.js`) calls them
//! (`wasm-pack test --node -- --features toolkit`): the names table the
//! façade reads, results bit for bit the pure core's, refusals naming the
//! façade's parameters, and no code or value that panics.
#![cfg(all(target_arch = "wasm32", feature = "toolkit"))]

use js_sys::Reflect;
use rotkit::look::{look_at as core_look_at, rotate_towards as core_rotate_towards, LookAxes, SignedAxis};
use rotkit::mrp;
use rotkit::wasm::rotation::from_quaternion;
use rotkit::wasm::toolkit::look::{look_at, look_axes_names, rotate_towards, AXES, PRESETS};
use rotkit::wasm::toolkit::mrp::{from_mrp, rotation_pow, to_mrp};
use rotkit::wasm::{take_error, FAILED};
use rotkit::Rotation;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{out, refusal, same};

/// The canonical quaternion of `q`, as a façade's Rotation holds it.
fn held(q: [f64; 4]) -> [f64; 4] {
    assert_eq!(from_quaternion(q[0], q[1], q[2], q[3], false), 0);
    out()
}

fn code(a: SignedAxis) -> u32 {
    AXES.iter().position(|&(_, b)| b == a).unwrap() as u32
}

#[test]
fn the_names_table_is_the_codes_of_the_rust_tables() {
    let axes = look_axes_names(false);
    let keys: Vec<String> = js_sys::Object::keys(&axes.clone().into())
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    assert_eq!(keys, ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]);
    for (i, (name, a)) in AXES.iter().enumerate() {
        let c = Reflect::get(&axes, &JsValue::from_str(name))
            .unwrap()
            .as_f64()
            .unwrap();
        assert_eq!(c, i as f64, "{name}");
        let v = a.vector();
        assert_eq!(v[a.index()], a.sign());
        assert_eq!(name.starts_with('+'), a.sign() > 0.0);
        assert_eq!(&name[1..], ["X", "Y", "Z"][a.index()]);
    }
    let presets = look_axes_names(true);
    let keys: Vec<String> = js_sys::Object::keys(&presets.clone().into())
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    assert_eq!(keys, ["object", "camera", "ros", "unity"]);
    for (name, a) in PRESETS {
        let c = Reflect::get(&presets, &JsValue::from_str(name))
            .unwrap()
            .as_f64()
            .unwrap();
        assert_eq!(c, f64::from(6 * code(a.forward()) + code(a.up())), "{name}");
    }
    assert_eq!(PRESETS[0].1, LookAxes::default());
}

#[test]
fn look_at_is_the_cores_for_every_pair_and_default() {
    let (f, u) = ([0.3, -1.2, 2.5], [0.1, 0.9, -0.4]);
    let mut pairs = 0;
    for (_, fa) in AXES {
        for (_, ua) in AXES {
            let status = look_at(f[0], f[1], f[2], u[0], u[1], u[2], code(fa), code(ua), false);
            match LookAxes::new(fa, ua).and_then(|axes| core_look_at(f, u, axes).map(|r| (axes, r))) {
                Ok((axes, r)) => {
                    assert_eq!(status, 0);
                    same(&out::<4>(), &r.to_quaternion(false), "look_at");
                    pairs += 1;
                    // The default up is the body's up axis.
                    assert_eq!(
                        look_at(f[0], f[1], f[2], 7.0, 7.0, 7.0, code(fa), code(ua), true),
                        0
                    );
                    let d = core_look_at(f, ua.vector(), axes).unwrap();
                    same(&out::<4>(), &d.to_quaternion(false), "default up");
                }
                Err(_) => {
                    assert_eq!(status, FAILED);
                    refusal("axesNotPerpendicular", "opts.axes");
                }
            }
        }
    }
    assert_eq!(pairs, 24);
    // Code 6 and beyond: the default axes; an unknown up code is +Z.
    for forward in [6, 7, u32::MAX] {
        assert_eq!(look_at(f[0], f[1], f[2], u[0], u[1], u[2], forward, 99, false), 0);
        same(
            &out::<4>(),
            &core_look_at(f, u, LookAxes::OBJECT).unwrap().to_quaternion(false),
            "default axes",
        );
    }
    assert_eq!(look_at(f[0], f[1], f[2], 0.0, 0.0, 0.0, 6, 0, true), 0);
    same(
        &out::<4>(),
        &core_look_at(f, [0.0, 1.0, 0.0], LookAxes::OBJECT)
            .unwrap()
            .to_quaternion(false),
        "all default",
    );
    assert_eq!(look_at(0.0, 5.0, 0.0, 0.0, 1.0, 0.0, 6, 0, false), 0);
    same(
        &out::<4>(),
        &rotkit::from_unit_vectors([0.0, 0.0, 1.0], [0.0, 1.0, 0.0])
            .unwrap()
            .to_quaternion(false),
        "parallel",
    );
}

#[test]
fn look_at_refusals_name_the_facades_parameters() {
    let nan = f64::NAN;
    for (f, u, kind, param) in [
        ([0.0; 3], [0.0, 1.0, 0.0], "zeroNorm", "forward"),
        ([nan, 0.0, 0.0], [0.0, 1.0, 0.0], "nonFinite", "forward"),
        ([1.0, 0.0, 0.0], [0.0; 3], "zeroNorm", "up"),
        ([1.0, 0.0, 0.0], [0.0, f64::INFINITY, 0.0], "nonFinite", "up"),
    ] {
        assert_eq!(look_at(f[0], f[1], f[2], u[0], u[1], u[2], 6, 0, false), FAILED);
        refusal(kind, param);
    }
    let z = code(SignedAxis::PlusZ);
    assert_eq!(
        look_at(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, z, code(SignedAxis::MinusZ), false),
        FAILED
    );
    refusal("axesNotPerpendicular", "opts.axes");
    // Huge and tiny values never panic or give NaN.
    for v in [1e308, -1e308, 1e-308, 5e-324, f64::MAX] {
        let s = look_at(v, 1.0, v, -v, v, 1.0, 6, 0, false);
        if s == 0 {
            assert!(out::<4>().iter().all(|x| x.is_finite()));
        } else {
            take_error();
        }
    }
}

#[test]
fn rotate_towards_is_the_cores() {
    let a = held([0.1, -0.7, 0.3, 0.6]);
    let b = held([-0.5, 0.2, 0.9, -0.1]);
    let (ra, rb) = (
        Rotation::from_quaternion(a, false).unwrap(),
        Rotation::from_quaternion(b, false).unwrap(),
    );
    for step in [0.0, 1e-9, 0.25, 1.0, 3.0, f64::INFINITY] {
        assert_eq!(
            rotate_towards(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], step),
            0
        );
        same(
            &out::<4>(),
            &core_rotate_towards(ra, rb, step).unwrap().to_quaternion(false),
            "rotate_towards",
        );
    }
    assert_eq!(
        rotate_towards(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], f64::INFINITY),
        0
    );
    same(&out::<4>(), &b, "within reach: to itself");
    for bad in [-1.0, f64::NAN, f64::NEG_INFINITY, -1e-300] {
        assert_eq!(
            rotate_towards(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], bad),
            FAILED
        );
        refusal("notNonNegative", "maxAngle");
    }
    // Quaternions the façade never passes: no panic.
    let s = rotate_towards(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5);
    if s != 0 {
        take_error();
    }
}

#[test]
fn mrp_and_pow_are_the_cores() {
    for p in [
        [0.1, -0.2, 0.3],
        [3.0, 4.0, -12.0],
        [1e300, 1e300, -1e300],
        [1e-300, 0.0, 0.0],
        [0.0, -1.0, 0.0],
    ] {
        assert_eq!(from_mrp(p[0], p[1], p[2]), 0);
        let r = mrp::from_mrp(p).unwrap();
        same(&out::<4>(), &r.to_quaternion(false), "from_mrp");
        let [x, y, z, w] = r.to_quaternion(false);
        to_mrp(x, y, z, w);
        same(&out::<3>(), &mrp::to_mrp(r), "to_mrp");
    }
    assert_eq!(from_mrp(f64::NAN, 0.0, 0.0), FAILED);
    refusal("nonFinite", "p");
    let q = held([0.2, 0.4, -0.1, 0.8]);
    let r = Rotation::from_quaternion(q, false).unwrap();
    for t in [0.0, 1.0, -1.0, 0.5, -2.5, 1e6] {
        assert_eq!(rotation_pow(q[0], q[1], q[2], q[3], t), 0);
        same(&out::<4>(), &r.pow(t).unwrap().to_quaternion(false), "pow");
    }
    // Past |t|·θ = 2^51 no digit of the result would be right.
    for (t, kind) in [
        (f64::NAN, "nonFinite"),
        (f64::INFINITY, "nonFinite"),
        (f64::MAX, "noDigits"),
        (-1e16, "noDigits"),
    ] {
        assert_eq!(rotation_pow(q[0], q[1], q[2], q[3], t), FAILED);
        refusal(kind, "t");
    }
}
