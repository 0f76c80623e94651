//! The wasm binding's exports (`src/wasm/`), called inside wasm as the
//! JavaScript façade (`js/index.js`) calls them (`wasm-pack test --node`):
//! plain numbers in, results in the output area (`out_ptr`, `out_len`), a
//! status (`>= 0`, or `FAILED` with the refusal from `take_error` as
//! `{ kind, param, item?, …fields }`, the fields of `Error::fields`),
//! sequence and representation codes, and batch `Buffers` seen through
//! typed-array views. The values are checked against the pure core, bit for
//! bit where the binding only passes them through, so that the façade's
//! numbers are the Rust API's; and no code, size or value may panic (a
//! panic is an opaque "RuntimeError: unreachable" in JavaScript) or abort.
//! (The façade itself, which checks types and writes the messages, is
//! tested from Node in tests/js.)
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use rotkit::directx as dx;
use rotkit::wasm::batch::Buffers;
use rotkit::wasm::directx::{
    dx_matrix_rotation_quaternion, dx_matrix_rotation_x, dx_quaternion_to_axis_angle,
};
use rotkit::wasm::quaternion::{
    quaternion_add, quaternion_check, quaternion_dot, quaternion_exp, quaternion_inverse, quaternion_mul,
    quaternion_norm, quaternion_scale, quaternion_sub,
};
use rotkit::wasm::rotation::{
    analyze_matrix, angle_to, apply, approx_eq, from_axis_angle, from_euler, from_matrix, from_quaternion,
    from_rotation_vector, inverse, multiply, slerp, to_axis_angle, to_euler, to_matrix, to_rotation_vector,
};
use rotkit::wasm::tables::REPRESENTATIONS;
use rotkit::wasm::{parse_sequence, take_error, FAILED};
use rotkit::{EulerSequence, Rotation};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::{field, number, out, refusal, same, text};

fn close(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    assert!(
        got.iter().zip(want).all(|(a, b)| (a - b).abs() <= tol),
        "{what}: {got:?} vs {want:?}"
    );
}

/// The code of sequence `name`.
fn code(name: &str) -> u32 {
    let c = parse_sequence(name);
    assert!(c >= 0, "{name}");
    c as u32
}

/// A representation's code: its place in `REPRESENTATIONS`.
fn rep(name: &str) -> u32 {
    REPRESENTATIONS.iter().position(|&r| r == name).unwrap() as u32
}

// `Buffers::convert`'s options, as flags to combine with `|`
// (orthonormalize is never on here).
const DEGREES: u8 = 1;
const SCALAR_FIRST: u8 = 2;
const INVALID_AS_NAN: u8 = 4;

/// The `degrees`, `scalar_first` and `invalid_as_nan` of `opts`.
fn options(opts: u8) -> [bool; 3] {
    [DEGREES, SCALAR_FIRST, INVALID_AS_NAN].map(|f| opts & f != 0)
}

/// `Buffers::convert` of `count` items with gimbal-lock flags, the
/// representations by name, each with its sequence code (0 if none).
fn convert(
    b: &mut Buffers,
    (from, from_seq): (&str, u32),
    (to, to_seq): (&str, u32),
    opts: u8,
    count: usize,
) -> i32 {
    let [degrees, scalar_first, invalid_as_nan] = options(opts);
    b.convert(
        rep(from),
        from_seq,
        rep(to),
        to_seq,
        degrees,
        scalar_first,
        false,
        invalid_as_nan,
        count,
        true,
    )
}

/// `Buffers::convert_one`, as [`convert`] takes its arguments.
fn convert_one(b: &mut Buffers, (from, from_seq): (&str, u32), (to, to_seq): (&str, u32), opts: u8) -> i32 {
    let [degrees, scalar_first, invalid_as_nan] = options(opts);
    b.convert_one(
        rep(from),
        from_seq,
        rep(to),
        to_seq,
        degrees,
        scalar_first,
        false,
        invalid_as_nan,
    )
}

/// The canonical quaternion that `from_quaternion` writes for `q`.
fn held(q: [f64; 4]) -> [f64; 4] {
    assert_eq!(from_quaternion(q[0], q[1], q[2], q[3], false), 0, "{q:?}");
    out()
}

/// Reads a view of `len` numbers (the view is made after the vector is
/// allocated, so no memory growth can detach it in between).
fn read(len: usize, view: impl FnOnce() -> js_sys::Float64Array) -> Vec<f64> {
    let mut v = vec![0.0; len];
    view().copy_to(&mut v);
    v
}

fn read_bytes(len: usize, view: impl FnOnce() -> js_sys::Uint8Array) -> Vec<u8> {
    let mut v = vec![0; len];
    view().copy_to(&mut v);
    v
}

#[test]
fn sequence_codes_are_the_index_in_all() {
    for (i, seq) in EulerSequence::all().enumerate() {
        assert_eq!(parse_sequence(&seq.name()), i as i32, "{seq}");
    }
    for (bad, reason) in [
        ("XyZ", "mixed case"),
        ("XY", "exactly 3 letters"),
        ("XXY", "neighbouring axes"),
        ("abc", "x, y or z"),
        ("", "exactly 3 letters"),
        // A wrong character before a wrong case or a length in bytes.
        ("ZY1", "x, y or z"),
        ("ZYé", "x, y or z"),
        ("ZYXé", "x, y or z"),
    ] {
        assert_eq!(parse_sequence(bad), FAILED, "{bad}");
        let error = refusal("invalidSequence", "seq");
        assert!(text(&error, "reason").contains(reason), "{bad}: {error:?}");
        assert!(field(&error, "item").is_undefined(), "not a batch item");
    }
    assert!(take_error().is_undefined(), "nothing refused since");
}

#[test]
fn from_quaternion_writes_the_canonical_unit_quaternion() {
    // √½ as the core rounds it (2 / √8: one ulp below `0.5f64.sqrt()`).
    let half = Rotation::from_quaternion([0.0, 0.0, 2.0, 2.0], false)
        .unwrap()
        .to_quaternion(false)[3];
    assert!((half - 0.5f64.sqrt()).abs() <= f64::EPSILON / 2.0, "{half}");
    assert_eq!(from_quaternion(0.0, 0.0, 2.0, 2.0, false), 0);
    same(&out::<4>(), &[0.0, 0.0, half, half], "[0, 0, 2, 2]");
    // [w, x, y, z] in, [x, y, z, w] out; the sign made canonical (w >= 0).
    assert_eq!(from_quaternion(-2.0, 0.0, 0.0, -2.0, true), 0);
    same(&out::<4>(), &[0.0, 0.0, half, half], "scalar first, negated");
    // Extremes are normalized without overflow or underflow.
    assert_eq!(from_quaternion(0.0, 0.0, 1e300, 1e300, false), 0);
    same(&out::<4>(), &[0.0, 0.0, half, half], "1e300");
    assert_eq!(from_quaternion(0.0, 0.0, 1e-300, -1e-300, false), 0);
    let core = Rotation::from_quaternion([0.0, 0.0, 1e-300, -1e-300], false).unwrap();
    same(&out::<4>(), &core.to_quaternion(false), "1e-300");
    close(&out::<4>(), &[0.0, 0.0, -half, half], f64::EPSILON, "1e-300");
    for q in [
        [0.653, -0.271, 0.653, 0.271],
        [1e-300, 0.0, 0.0, 0.0],
        [0.1, -0.2, 0.3, -0.9],
    ] {
        let core = Rotation::from_quaternion(q, false).unwrap().to_quaternion(false);
        same(&held(q), &core, "as the core");
    }
    assert_eq!(from_quaternion(0.0, 0.0, 0.0, 0.0, false), FAILED);
    refusal("zeroNorm", "q");
    assert_eq!(from_quaternion(0.0, f64::NAN, 0.0, 1.0, false), FAILED);
    refusal("nonFinite", "q");
}

#[test]
fn euler_angles_by_code_in_degrees_and_radians() {
    let half = 0.5f64.sqrt();
    let zyx = code("ZYX");
    assert_eq!(from_euler(zyx, 90.0, 0.0, 0.0, true), 0);
    close(&out::<4>(), &[0.0, 0.0, half, half], f64::EPSILON, "90° about z");
    for seq in EulerSequence::all() {
        let angles = [0.3, 1.2, -2.5];
        assert_eq!(
            from_euler(seq.index() as u32, angles[0], angles[1], angles[2], false),
            0
        );
        let q = out::<4>();
        let core = rotkit::from_euler(seq, angles).unwrap();
        same(&q, &core.to_quaternion(false), &seq.name());
        // And back, in degrees.
        assert_eq!(
            to_euler(seq.index() as u32, q[0], q[1], q[2], q[3], true),
            0,
            "{seq}: no lock"
        );
        let want = rotkit::to_euler(core, seq).angles.map(f64::to_degrees);
        same(&out::<3>(), &want, &seq.name());
    }
    // Degrees are radians converted, as the core converts them.
    assert_eq!(from_euler(zyx, 10.0, -20.0, 30.0, true), 0);
    let core = rotkit::from_euler("ZYX".parse().unwrap(), [10f64, -20.0, 30.0].map(f64::to_radians)).unwrap();
    same(&out::<4>(), &core.to_quaternion(false), "degrees");
    assert_eq!(from_euler(zyx, 0.0, f64::INFINITY, 0.0, false), FAILED);
    refusal("nonFinite", "angles");
}

#[test]
fn to_euler_returns_the_gimbal_lock_flag() {
    let zyx = code("ZYX");
    assert_eq!(from_euler(zyx, 30.0, 90.0, 0.0, true), 0);
    let [x, y, z, w] = out::<4>();
    assert_eq!(to_euler(zyx, x, y, z, w, true), 1, "pitch 90° locks ZYX");
    let a = out::<3>();
    assert!(
        (a[1] - 90.0).abs() < 1e-9 && (a[0] - 30.0).abs() < 1e-6 && a[2] == 0.0,
        "{a:?}"
    );
    // The seed quaternion [w, x, y, z] from the README: yaw 45.078°,
    // pitch 90°.
    assert_eq!(from_quaternion(0.653, -0.271, 0.653, 0.271, true), 0);
    let [x, y, z, w] = out::<4>();
    assert_eq!(to_euler(zyx, x, y, z, w, true), 1);
    let a = out::<3>();
    assert!(
        (a[0] - 45.078).abs() < 5e-4 && a[1] == 90.0 && a[2] == 0.0,
        "{a:?}"
    );
    // Off the lock, flag 0; radians.
    assert_eq!(from_euler(zyx, 0.1, 0.2, 0.3, false), 0);
    let [x, y, z, w] = out::<4>();
    assert_eq!(to_euler(zyx, x, y, z, w, false), 0);
    close(&out::<3>(), &[0.1, 0.2, 0.3], 1e-15, "round trip");
}

#[test]
fn matrices_axis_angles_and_rotation_vectors() {
    let seq: EulerSequence = "zxz".parse().unwrap();
    let core = rotkit::from_euler(seq, [0.3, 1.2, -2.5]).unwrap();
    let [x, y, z, w] = core.to_quaternion(false);
    to_matrix(x, y, z, w);
    let m = out::<9>();
    same(&m, &rotkit::to_matrix(core), "to_matrix");
    assert_eq!(
        from_matrix(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], false),
        0
    );
    let core_back = rotkit::from_matrix(m, false).unwrap();
    same(&out::<4>(), &core_back.to_quaternion(false), "from_matrix");
    assert!(core_back.angle_to(core) < 1e-15);

    to_axis_angle(x, y, z, w, true);
    let aa = rotkit::to_axis_angle(core);
    let [ax, ay, az] = aa.axis;
    same(&out::<4>(), &[ax, ay, az, aa.angle.to_degrees()], "to_axis_angle");
    assert_eq!(from_axis_angle(ax, ay, az, aa.angle, false), 0);
    same(
        &out::<4>(),
        &rotkit::from_axis_angle(aa.axis, aa.angle)
            .unwrap()
            .to_quaternion(false),
        "from_axis_angle",
    );
    assert_eq!(from_axis_angle(0.0, 0.0, 0.0, 1.0, false), FAILED);
    refusal("zeroAxis", "axis");

    to_rotation_vector(x, y, z, w, false);
    let v = out::<3>();
    same(&v, &rotkit::to_rotation_vector(core), "to_rotation_vector");
    assert_eq!(from_rotation_vector(v[0], v[1], v[2], false), 0);
    same(
        &out::<4>(),
        &rotkit::from_rotation_vector(v).unwrap().to_quaternion(false),
        "from_rotation_vector",
    );
    assert_eq!(from_rotation_vector(0.0, 0.0, 90.0, true), 0);
    let half = 0.5f64.sqrt();
    close(
        &out::<4>(),
        &[0.0, 0.0, half, half],
        f64::EPSILON,
        "90° rotation vector",
    );
}

#[test]
fn matrices_that_are_not_rotations_are_refused_with_their_numbers() {
    // A reflection: determinant −1, refused even with orthonormalize.
    for orthonormalize in [false, true] {
        assert_eq!(
            from_matrix(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, orthonormalize),
            FAILED
        );
        let error = refusal("notRotationDeterminant", "m");
        assert_eq!(number(&error, "value"), -1.0, "the determinant");
        assert_eq!(number(&error, "tolerance"), rotkit::ORTHONORMALITY_TOLERANCE);
        assert!(field(&error, "item").is_undefined());
    }
    // Positive determinant, far from orthonormal: refused, unless asked to
    // use the nearest rotation.
    assert_eq!(
        from_matrix(2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, false),
        FAILED
    );
    let error = refusal("notRotationOrthonormality", "m");
    assert!(
        number(&error, "value") > rotkit::ORTHONORMALITY_TOLERANCE,
        "{error:?}"
    );
    assert_eq!(from_matrix(2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, true), 0);
    same(
        &out::<4>(),
        &[0.0, 0.0, 0.0, 1.0],
        "nearest rotation of diag(2, 1, 1)",
    );

    let analysis = analyze_matrix(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert_eq!(number(&analysis, "determinant"), -1.0);
    assert_eq!(number(&analysis, "orthonormalityError"), 0.0);
    let core = rotkit::analyze_matrix([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
    assert_eq!(
        number(&analysis, "distance").to_bits(),
        core.distance.to_bits(),
        "{analysis:?}"
    );
    assert!(analyze_matrix(f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0).is_null());
    refusal("nonFinite", "m");
}

#[test]
fn products_inverses_vectors_and_interpolation() {
    let half = 0.5f64.sqrt();
    let (a, b) = ([0.0, 0.0, half, half], [half, 0.0, 0.0, half]);
    let (ra, rb) = (
        Rotation::from_quaternion(a, false).unwrap(),
        Rotation::from_quaternion(b, false).unwrap(),
    );
    multiply(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    let ab = out::<4>();
    same(&ab, &ra.multiply(rb).to_quaternion(false), "multiply");
    close(&ab, &[0.5, 0.5, 0.5, 0.5], 2.3e-16, "90° x then 90° z");
    inverse(a[0], a[1], a[2], a[3]);
    same(&out::<4>(), &ra.inverse().to_quaternion(false), "inverse");

    assert_eq!(apply(a[0], a[1], a[2], a[3], 1.0, 0.0, 0.0), 0);
    let v = out::<3>();
    same(&v, &ra.apply([1.0, 0.0, 0.0]).unwrap(), "apply");
    close(&v, &[0.0, 1.0, 0.0], 1e-15, "x turned to y");
    // A quarter turn takes (MAX, MAX, 0) to (−MAX, MAX, 0), exactly; an
    // eighth of a turn takes it to (0, √2·MAX, 0), which overflows.
    assert_eq!(apply(a[0], a[1], a[2], a[3], f64::MAX, f64::MAX, 0.0), 0);
    same(
        &out::<3>(),
        &[-f64::MAX, f64::MAX, 0.0],
        "a quarter turn of (MAX, MAX, 0)",
    );
    let eighth = [
        0.0,
        0.0,
        (std::f64::consts::PI / 8.0).sin(),
        (std::f64::consts::PI / 8.0).cos(),
    ];
    assert_eq!(
        apply(
            eighth[0],
            eighth[1],
            eighth[2],
            eighth[3],
            f64::MAX,
            f64::MAX,
            0.0
        ),
        FAILED
    );
    refusal("overflow", "v");

    assert_eq!(
        angle_to(a[0], a[1], a[2], a[3], a[0], a[1], a[2], a[3], false),
        0.0
    );
    assert_eq!(
        angle_to(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], false),
        ra.angle_to(rb)
    );
    assert_eq!(
        angle_to(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], true),
        ra.angle_to(rb).to_degrees()
    );
    assert!(approx_eq(a[0], a[1], a[2], a[3], a[0], a[1], a[2], a[3], 0.0));
    assert!(!approx_eq(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 1e-3));

    assert_eq!(slerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 0.0), 0);
    same(&out::<4>(), &a, "t = 0 gives a");
    assert_eq!(slerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 1.0), 0);
    same(&out::<4>(), &b, "t = 1 gives b");
    assert_eq!(slerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 0.25), 0);
    same(
        &out::<4>(),
        &ra.slerp(rb, 0.25).unwrap().to_quaternion(false),
        "t = 0.25",
    );
    assert_eq!(
        slerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], f64::NAN),
        FAILED
    );
    refusal("nonFinite", "t");
}

#[test]
fn quaternion_algebra_refuses_overflow() {
    // i · j = k.
    assert_eq!(quaternion_mul(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0), 0);
    same(&out::<4>(), &[0.0, 0.0, 1.0, 0.0], "i j = k");
    assert_eq!(quaternion_add(1.0, 2.0, 3.0, 4.0, 0.5, 0.5, 0.5, 0.5), 0);
    same(&out::<4>(), &[1.5, 2.5, 3.5, 4.5], "add");
    assert_eq!(quaternion_inverse(0.0, 0.0, 0.0, 2.0), 0);
    same(
        &out::<4>(),
        &[-0.0, -0.0, -0.0, 0.5],
        "inverse: the conjugate's signed zeros",
    );
    assert_eq!(quaternion_inverse(1.0, -2.0, 3.0, 4.0), 0);
    let core = rotkit::Quaternion::new(1.0, -2.0, 3.0, 4.0)
        .inverse("q")
        .unwrap()
        .to_array(false);
    same(&out::<4>(), &core, "inverse as the core");
    assert_eq!(
        quaternion_norm(3e300, 4e300, 0.0, 0.0),
        5e300,
        "no overflow inside the norm"
    );

    type Call = fn() -> i32;
    let overflows: [(Call, &str); 5] = [
        (
            || quaternion_add(1e308, 0.0, 0.0, 0.0, 1e308, 0.0, 0.0, 0.0),
            "add",
        ),
        (
            || quaternion_sub(-1e308, 0.0, 0.0, 0.0, 1e308, 0.0, 0.0, 0.0),
            "sub",
        ),
        (
            || quaternion_mul(0.0, 0.0, 0.0, 1e200, 0.0, 0.0, 0.0, 1e200),
            "mul",
        ),
        (|| quaternion_scale(0.0, 0.0, 0.0, 1e300, 1e10), "scale"),
        (|| quaternion_exp(0.0, 0.0, 0.0, 1000.0), "exp"),
    ];
    for (call, op) in overflows {
        assert_eq!(call(), FAILED, "{op}");
        refusal("overflow", op);
    }
    assert!(quaternion_norm(f64::MAX, f64::MAX, 0.0, 0.0).is_nan());
    refusal("overflow", "norm");
    assert!(quaternion_dot(1e200, 0.0, 0.0, 0.0, 1e200, 0.0, 0.0, 0.0).is_nan());
    refusal("overflow", "dot");

    assert_eq!(quaternion_scale(1.0, 0.0, 0.0, 0.0, f64::NAN), FAILED);
    refusal("nonFinite", "s");
    assert_eq!(quaternion_inverse(0.0, 0.0, 0.0, 0.0), FAILED);
    refusal("zeroNorm", "inverse");
    assert_eq!(quaternion_inverse(1e-310, 0.0, 0.0, 0.0), FAILED);
    refusal("overflow", "inverse");
    assert_eq!(quaternion_check(1.0, 2.0, 3.0, 4.0, false), 0);
    assert_eq!(quaternion_check(1.0, f64::NAN, 3.0, f64::INFINITY, false), FAILED);
    refusal("nonFinite", "y");
    assert_eq!(quaternion_check(1.0, 2.0, 3.0, f64::NEG_INFINITY, true), FAILED);
    refusal("nonFinite", "a");
}

#[test]
fn directx_results_fill_the_output_area() {
    assert_eq!(dx_matrix_rotation_x(std::f64::consts::FRAC_PI_2), 0);
    same(
        &out::<16>(),
        &dx::matrix_rotation_x(std::f64::consts::FRAC_PI_2).unwrap(),
        "XMMatrixRotationX",
    );
    let half = 0.5f64.sqrt();
    assert_eq!(dx_matrix_rotation_quaternion(0.0, 0.0, half, half), 0);
    same(
        &out::<16>(),
        &dx::matrix_rotation_quaternion([0.0, 0.0, half, half]).unwrap(),
        "XMMatrixRotationQuaternion",
    );
    assert_eq!(out::<16>()[15], 1.0);
    assert_eq!(dx_quaternion_to_axis_angle(0.0, 0.0, half, half), 0);
    let aa = dx::quaternion_to_axis_angle([0.0, 0.0, half, half]).unwrap();
    same(
        &out::<4>(),
        &[aa.axis[0], aa.axis[1], aa.axis[2], aa.angle],
        "XMQuaternionToAxisAngle",
    );
    assert_eq!(dx_matrix_rotation_x(f64::NAN), FAILED);
    assert!(take_error().is_object());
}

#[test]
fn unknown_codes_fall_back_without_a_panic() {
    let xyz = code("XYZ");
    let q = held([0.1, -0.2, 0.3, 0.9]);
    let [x, y, z, w] = q;
    let flag = to_euler(xyz, x, y, z, w, false);
    let want = out::<3>();
    for bad in [24, 999, u32::MAX] {
        assert_eq!(to_euler(bad, x, y, z, w, false), flag, "{bad}");
        same(&out::<3>(), &want, "to_euler falls back to XYZ");
        assert_eq!(from_euler(bad, 0.1, 0.2, 0.3, false), 0, "{bad}");
        let got = out::<4>();
        assert_eq!(from_euler(xyz, 0.1, 0.2, 0.3, false), 0);
        same(&got, &out::<4>(), "from_euler falls back to XYZ");
    }
    // Batch representations and sequences: unknown codes are quaternions
    // and XYZ.
    let mut b = Buffers::allocate(4, 4, 1).unwrap();
    b.input().copy_from(&q);
    assert_eq!(
        b.convert(99, 0, u32::MAX, 0, false, false, false, false, 1, true),
        0
    );
    same(
        &read(4, || b.output()),
        &q,
        "unknown → unknown: quaternion → quaternion",
    );
    assert_eq!(b.convert_one(5, 0, 1, 77, false, false, false, false), flag);
    let got = read(4, || b.output());
    same(&got[..3], &want, "unknown sequence: XYZ");
    assert!(take_error().is_undefined(), "nothing was refused");
}

/// Quaternions of `n` rotations, not unit, some at ZYX gimbal lock.
fn sample_quaternions(n: usize) -> Vec<f64> {
    let zyx: EulerSequence = "ZYX".parse().unwrap();
    (0..n)
        .flat_map(|i| {
            let t = i as f64;
            let q = if i % 5 == 2 {
                rotkit::from_euler(zyx, [0.3 * t, std::f64::consts::FRAC_PI_2, 0.0])
                    .unwrap()
                    .to_quaternion(false)
            } else {
                [0.1 * t - 0.7, 0.2 + 0.01 * t, -0.3, 0.9 - 0.05 * t]
            };
            q.map(|c| c * (1.0 + t))
        })
        .collect()
}

/// The canonical quaternions of `quats`, as a JavaScript `Rotation` holds
/// them.
fn canonical(quats: &[f64]) -> Vec<f64> {
    quats
        .chunks(4)
        .flat_map(|q| held(q.try_into().unwrap()))
        .collect()
}

/// The pure core's batch conversion of `input`, with flags.
fn core_convert(
    from: rotkit::batch::Representation,
    to: rotkit::batch::Representation,
    input: &[f64],
    degrees: bool,
    scalar_first: bool,
) -> (Vec<f64>, Vec<u8>) {
    let n = input.len() / from.stride();
    let (mut output, mut flags) = (vec![0.0; n * to.stride()], vec![0; n]);
    let opts = rotkit::batch::BatchOptions {
        degrees,
        scalar_first,
        ..Default::default()
    };
    rotkit::batch::convert(from, to, input, &mut output, Some(&mut flags), opts).unwrap();
    (output, flags)
}

#[test]
fn batch_conversions_match_the_single_rotation_functions_bit_for_bit() {
    use rotkit::batch::Representation as R;
    // 19 items: the SIMD chunks (pairs) and an odd one at the end.
    let n = 19;
    let quats = sample_quaternions(n);
    let units = canonical(&quats);
    let zyx_seq: EulerSequence = "ZYX".parse().unwrap();
    let zyx = code("ZYX");
    let mut b = Buffers::allocate(4 * n, 9 * n, n).unwrap();

    // Canonical quaternions → ZYX degrees, with gimbal-lock flags: what
    // `Rotation.toEuler` gives, bit for bit.
    b.input().copy_from(&units);
    assert_eq!(convert(&mut b, ("quaternion", 0), ("euler", zyx), DEGREES, n), 0);
    let angles = read(3 * n, || b.output().subarray(0, 3 * n as u32));
    let flags = read_bytes(n, || b.lock());
    for i in 0..n {
        let [x, y, z, w] = units[4 * i..4 * i + 4].try_into().unwrap();
        let flag = to_euler(zyx, x, y, z, w, true);
        assert_eq!(i32::from(flags[i]), flag, "item {i}: flag");
        same(
            &angles[3 * i..3 * i + 3],
            &out::<3>(),
            &format!("item {i}: quaternion → ZYX"),
        );
    }
    assert_eq!(flags.iter().filter(|&&f| f == 1).count(), 4, "{flags:?}");

    // Quaternions that are not unit go to the Euler kernel unnormalized
    // (the angles do not depend on the scale): the core's batch bit for
    // bit, the single-rotation angles to rounding.
    b.input().copy_from(&quats);
    assert_eq!(convert(&mut b, ("quaternion", 0), ("euler", zyx), 0, n), 0);
    let angles = read(3 * n, || b.output().subarray(0, 3 * n as u32));
    let (want, want_flags) = core_convert(R::Quaternion, R::Euler(zyx_seq), &quats, false, false);
    same(&angles, &want, "as the core's batch");
    assert_eq!(read_bytes(n, || b.lock()), want_flags);
    assert_eq!(want_flags, flags);
    for i in 0..n {
        let [x, y, z, w] = units[4 * i..4 * i + 4].try_into().unwrap();
        to_euler(zyx, x, y, z, w, false);
        close(
            &angles[3 * i..3 * i + 3],
            &out::<3>(),
            4.0 * f64::EPSILON,
            &format!("item {i}: unnormalized"),
        );
    }

    // Quaternion → matrix, axis-angle (degrees), rotation vector: through
    // the canonical quaternion, bit for bit even when not unit.
    for (to, stride) in [("matrix", 9), ("axisAngle", 4), ("rotationVector", 3)] {
        b.input().copy_from(&quats);
        b.lock().fill(7, 0, n as u32);
        assert_eq!(convert(&mut b, ("quaternion", 0), (to, 0), DEGREES, n), 0);
        let got = read(stride * n, || b.output().subarray(0, (stride * n) as u32));
        assert!(
            read_bytes(n, || b.lock()).iter().all(|&f| f == 0),
            "{to}: no flags"
        );
        for i in 0..n {
            let [x, y, z, w] = units[4 * i..4 * i + 4].try_into().unwrap();
            let single: Vec<f64> = match to {
                "matrix" => {
                    to_matrix(x, y, z, w);
                    out::<9>().to_vec()
                }
                "axisAngle" => {
                    to_axis_angle(x, y, z, w, true);
                    out::<4>().to_vec()
                }
                _ => {
                    to_rotation_vector(x, y, z, w, true);
                    out::<3>().to_vec()
                }
            };
            same(
                &got[stride * i..stride * (i + 1)],
                &single,
                &format!("item {i}: quaternion → {to}"),
            );
        }
    }

    // Quaternion → quaternion, scalar first in and out: canonical.
    let wxyz: Vec<f64> = quats.chunks(4).flat_map(|q| [q[3], q[0], q[1], q[2]]).collect();
    b.input().copy_from(&wxyz);
    assert_eq!(
        convert(&mut b, ("quaternion", 0), ("quaternion", 0), SCALAR_FIRST, n),
        0
    );
    let got = read(4 * n, || b.output().subarray(0, 4 * n as u32));
    for i in 0..n {
        let u = &units[4 * i..4 * i + 4];
        same(
            &got[4 * i..4 * i + 4],
            &[u[3], u[0], u[1], u[2]],
            &format!("item {i}: quaternion → quaternion"),
        );
    }

    // Matrix → quaternion.
    convert(&mut b, ("quaternion", 0), ("matrix", 0), 0, n);
    let matrices = read(9 * n, || b.output());
    let mut m = Buffers::allocate(9 * n, 4 * n, 0).unwrap();
    m.input().copy_from(&matrices);
    assert_eq!(convert(&mut m, ("matrix", 0), ("quaternion", 0), 0, n), 0);
    let back = read(4 * n, || m.output());
    for i in 0..n {
        let e = &matrices[9 * i..9 * i + 9];
        assert_eq!(
            from_matrix(e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], false),
            0
        );
        same(
            &back[4 * i..4 * i + 4],
            &out::<4>(),
            &format!("item {i}: matrix → quaternion"),
        );
    }

    // Euler (zxz, degrees) → quaternion, scalar first.
    let zxz = code("zxz");
    let eulers: Vec<f64> = (0..n)
        .flat_map(|i| [10.0 * i as f64 - 90.0, 5.0 + 7.0 * i as f64, -33.0])
        .collect();
    let mut e = Buffers::allocate(3 * n, 4 * n, 0).unwrap();
    e.input().copy_from(&eulers);
    assert_eq!(
        convert(
            &mut e,
            ("euler", zxz),
            ("quaternion", 0),
            DEGREES | SCALAR_FIRST,
            n
        ),
        0
    );
    let got = read(4 * n, || e.output());
    for i in 0..n {
        let a = &eulers[3 * i..3 * i + 3];
        assert_eq!(from_euler(zxz, a[0], a[1], a[2], true), 0);
        let [x, y, z, w] = out::<4>();
        same(
            &got[4 * i..4 * i + 4],
            &[w, x, y, z],
            &format!("item {i}: zxz → quaternion"),
        );
    }

    // Euler (zxz) → Euler (XYZ), degrees: both sequence codes.
    assert_eq!(
        convert(&mut e, ("euler", zxz), ("euler", code("XYZ")), DEGREES, n),
        0
    );
    let got = read(3 * n, || e.output().subarray(0, 3 * n as u32));
    for i in 0..n {
        let a = &eulers[3 * i..3 * i + 3];
        from_euler(zxz, a[0], a[1], a[2], true);
        let [x, y, z, w] = out::<4>();
        to_euler(code("XYZ"), x, y, z, w, true);
        same(
            &got[3 * i..3 * i + 3],
            &out::<3>(),
            &format!("item {i}: zxz → XYZ"),
        );
    }

    // Axis-angle → rotation vector, degrees.
    let axis_angles: Vec<f64> = (0..n)
        .flat_map(|i| [1.0, -2.0 + i as f64, 0.5, 20.0 * i as f64])
        .collect();
    let mut r = Buffers::allocate(4 * n, 3 * n, 0).unwrap();
    r.input().copy_from(&axis_angles);
    assert_eq!(
        convert(&mut r, ("axisAngle", 0), ("rotationVector", 0), DEGREES, n),
        0
    );
    let got = read(3 * n, || r.output());
    for i in 0..n {
        let a = &axis_angles[4 * i..4 * i + 4];
        assert_eq!(from_axis_angle(a[0], a[1], a[2], a[3], true), 0);
        let [x, y, z, w] = out::<4>();
        to_rotation_vector(x, y, z, w, true);
        same(
            &got[3 * i..3 * i + 3],
            &out::<3>(),
            &format!("item {i}: axis-angle → rotation vector"),
        );
    }

    // One item at a time: convert_one returns the flag and sets the first
    // lock byte.
    for i in 0..n {
        let u = &units[4 * i..4 * i + 4];
        b.input().subarray(0, 4).copy_from(u);
        let flag = convert_one(&mut b, ("quaternion", 0), ("euler", zyx), DEGREES);
        let got = read(3, || b.output().subarray(0, 3));
        assert_eq!(
            flag,
            to_euler(zyx, u[0], u[1], u[2], u[3], true),
            "item {i}: flag"
        );
        assert_eq!(i32::from(read_bytes(1, || b.lock().subarray(0, 1))[0]), flag);
        same(&got, &out::<3>(), &format!("item {i}: convert_one"));
        let flag = convert_one(&mut b, ("quaternion", 0), ("matrix", 0), 0);
        assert_eq!(flag, 0);
        to_matrix(u[0], u[1], u[2], u[3]);
        same(
            &read(9, || b.output().subarray(0, 9)),
            &out::<9>(),
            &format!("item {i}: convert_one matrix"),
        );
    }
}

#[test]
fn a_refused_batch_item_reports_its_index() {
    let n = 6;
    let mut quats = sample_quaternions(n);
    quats[12..16].fill(0.0);
    let zyx = code("ZYX");
    let mut b = Buffers::allocate(4 * n, 3 * n, n).unwrap();
    b.input().copy_from(&quats);
    assert_eq!(convert(&mut b, ("quaternion", 0), ("euler", zyx), 0, n), FAILED);
    let error = refusal("zeroNorm", "q");
    assert_eq!(number(&error, "item"), 3.0, "item 3 is zero");

    // With invalid: 'nan', NaNs and flag 0 for it, the others converted.
    b.lock().fill(7, 0, n as u32);
    assert_eq!(
        convert(&mut b, ("quaternion", 0), ("euler", zyx), INVALID_AS_NAN, n),
        0
    );
    let angles = read(3 * n, || b.output());
    let flags = read_bytes(n, || b.lock());
    assert!(
        angles[9..12].iter().all(|a| a.is_nan()) && flags[3] == 0,
        "{angles:?} {flags:?}"
    );
    assert!(angles
        .iter()
        .enumerate()
        .all(|(k, a)| (9..12).contains(&k) || a.is_finite()));
    assert!(flags.iter().all(|&f| f <= 1), "{flags:?}");
    assert!(take_error().is_undefined());

    // convert_one: item 0.
    b.input().subarray(0, 4).fill(f64::NAN, 0, 4);
    assert_eq!(convert_one(&mut b, ("quaternion", 0), ("matrix", 0), 0), FAILED);
    assert_eq!(number(&refusal("nonFinite", "q"), "item"), 0.0);

    // A count beyond a buffer is a length refusal naming that buffer, not
    // an out-of-bounds access.
    let mut short_input = Buffers::allocate(4 * n, 3 * (n + 1), n + 1).unwrap();
    let status = convert(&mut short_input, ("quaternion", 0), ("euler", zyx), 0, n + 1);
    assert_eq!(status, FAILED);
    let error = refusal("length", "input");
    assert!(field(&error, "item").is_undefined(), "about the whole batch");
    let count = |key| number(&error, key) as usize;
    assert_eq!(
        (count("len"), count("expected")),
        (4 * n, 4 * (n + 1)),
        "{error:?}"
    );
    assert_eq!(convert(&mut b, ("quaternion", 0), ("matrix", 0), 0, n), FAILED);
    refusal("length", "out");
    let mut no_room = Buffers::allocate(4 * n, 3 * n, 1).unwrap();
    assert_eq!(
        convert(&mut no_room, ("quaternion", 0), ("euler", zyx), 0, n),
        FAILED
    );
    refusal("length", "gimbalLock");
    let mut small = Buffers::allocate(3, 4, 0).unwrap();
    assert_eq!(
        convert_one(&mut small, ("quaternion", 0), ("quaternion", 0), 0),
        FAILED
    );
    refusal("length", "input");
    // A count whose numbers overflow usize: refused too.
    assert_eq!(
        convert(&mut b, ("quaternion", 0), ("euler", zyx), 0, usize::MAX),
        FAILED
    );
    let error = take_error();
    assert_eq!(text(&error, "kind"), "length", "{error:?}");
}

#[test]
fn apply_and_compose_rotations_over_buffers() {
    let n = 5;
    let quats = sample_quaternions(n);
    let vectors: Vec<f64> = (0..n).flat_map(|i| [1.0, i as f64, -2.0]).collect();

    // One quaternion per vector.
    let mut b = Buffers::allocate(4 * n + 3 * n, 3 * n, 0).unwrap();
    b.input().subarray(0, 4 * n as u32).copy_from(&quats);
    b.input().subarray(4 * n as u32, 7 * n as u32).copy_from(&vectors);
    assert_eq!(b.apply_rotations(4 * n, false, false), 0);
    let got = read(3 * n, || b.output());
    for i in 0..n {
        let [x, y, z, w] = held(quats[4 * i..4 * i + 4].try_into().unwrap());
        let v = &vectors[3 * i..3 * i + 3];
        assert_eq!(apply(x, y, z, w, v[0], v[1], v[2]), 0);
        same(&got[3 * i..3 * i + 3], &out::<3>(), &format!("vector {i}"));
    }
    // More quaternion numbers than the input holds.
    assert_eq!(b.apply_rotations(8 * n, false, false), FAILED);
    refusal("overflow", "quaternions");
    // A vector that overflows, by item.
    b.input()
        .subarray(4 * n as u32 + 6, 4 * n as u32 + 9)
        .copy_from(&[f64::MAX, f64::MAX, f64::MAX]);
    assert_eq!(b.apply_rotations(4 * n, false, false), FAILED);
    assert_eq!(number(&refusal("overflow", "vectors"), "item"), 2.0);

    // a[i] · b[i], scalar first.
    let to_wxyz = |q: &[f64]| [q[3], q[0], q[1], q[2]];
    let a_items: Vec<f64> = quats.chunks(4).flat_map(to_wxyz).collect();
    let b_items: Vec<f64> = quats.chunks(4).rev().flat_map(to_wxyz).collect();
    let mut c = Buffers::allocate(8 * n, 4 * n, 0).unwrap();
    c.input().subarray(0, 4 * n as u32).copy_from(&a_items);
    c.input().subarray(4 * n as u32, 8 * n as u32).copy_from(&b_items);
    assert_eq!(c.compose_rotations(4 * n, true, false), 0);
    let got = read(4 * n, || c.output());
    for i in 0..n {
        let qa = held(quats[4 * i..4 * i + 4].try_into().unwrap());
        let j = n - 1 - i;
        let qb = held(quats[4 * j..4 * j + 4].try_into().unwrap());
        multiply(qa[0], qa[1], qa[2], qa[3], qb[0], qb[1], qb[2], qb[3]);
        same(
            &got[4 * i..4 * i + 4],
            &to_wxyz(&out::<4>()),
            &format!("product {i}"),
        );
    }
    // A zero item of b, by index.
    c.input()
        .subarray(4 * n as u32 + 4, 4 * n as u32 + 8)
        .fill(0.0, 0, 4);
    assert_eq!(c.compose_rotations(4 * n, true, false), FAILED);
    assert_eq!(number(&refusal("zeroNorm", "b"), "item"), 1.0);
    assert_eq!(c.compose_rotations(4 * n, true, true), 0);
    let got = read(4 * n, || c.output());
    assert!(got[4..8].iter().all(|x| x.is_nan()) && got[8..].iter().all(|x| x.is_finite()));
    // Lengths that are not whole quaternions.
    assert_eq!(c.compose_rotations(7, false, false), FAILED);
    let error = refusal("lengthMultiple", "a");
    assert_eq!((number(&error, "len"), number(&error, "expected")), (7.0, 4.0));
    assert!(field(&error, "item").is_undefined());
    assert_eq!(c.compose_rotations(usize::MAX, false, false), FAILED);
    refusal("overflow", "a");
}

#[test]
fn huge_buffers_are_refused_not_aborted() {
    let huge = usize::MAX / 2;
    assert!(Buffers::allocate(huge, 0, 0).is_none(), "input");
    assert!(Buffers::allocate(4, huge, 0).is_none(), "output");
    assert!(Buffers::allocate(4, 4, usize::MAX).is_none(), "lock");
    assert!(Buffers::allocate(usize::MAX, usize::MAX, usize::MAX).is_none());
    // And the allocator still works.
    let mut b = Buffers::allocate(4, 4, 1).unwrap();
    b.input().copy_from(&[0.0, 0.0, 2.0, 2.0]);
    assert_eq!(b.convert(0, 0, 0, 0, false, false, false, false, 1, true), 0);
    let want = Rotation::from_quaternion([0.0, 0.0, 2.0, 2.0], false)
        .unwrap()
        .to_quaternion(false);
    same(&read(4, || b.output()), &want, "after the refusals");
    // Empty buffers are fine and convert nothing.
    let mut empty = Buffers::allocate(0, 0, 0).unwrap();
    assert_eq!(empty.convert(0, 0, 2, 0, false, false, false, false, 0, true), 0);
    assert_eq!(empty.input().length(), 0);
}

/// The tables' JSON, rendered at compile time, is valid JSON and holds the
/// Rust tables, entry for entry.
#[test]
fn tables_json_holds_the_rust_tables() {
    use rotkit::error::MESSAGES;
    use rotkit::wasm::tables::{tables, OPTION_SETS};
    let text = tables().as_string().expect("tables() is a string");
    let parsed = js_sys::JSON::parse(&text).expect("valid JSON");
    let at = |a: &JsValue, i: u32| Reflect::get_u32(a, i).unwrap();
    let reps = field(&parsed, "representations");
    let seq: EulerSequence = "XYZ".parse().unwrap();
    for (i, name) in REPRESENTATIONS.iter().enumerate() {
        let row = at(&reps, i as u32);
        assert_eq!(at(&row, 0).as_string().as_deref(), Some(*name));
        let stride = rotkit::wasm::tables::representation(i as u32, seq)
            .unwrap()
            .stride();
        assert_eq!(at(&row, 1).as_f64(), Some(stride as f64));
    }
    let sets = field(&parsed, "optionSets");
    for (i, set) in OPTION_SETS.iter().enumerate() {
        let row = at(&sets, i as u32);
        assert_eq!(at(&row, 0).as_string().as_deref(), Some(set.name));
        for (k, opt) in set.options.iter().enumerate() {
            let o = at(&at(&row, 1), k as u32);
            assert_eq!(at(&o, 0).as_string().as_deref(), Some(opt.key));
            assert_eq!(at(&o, 2).as_bool(), Some(opt.required));
        }
    }
    let messages = field(&parsed, "messages");
    // The conversions' build (no `toolkit` feature) leaves the toolkit's out.
    let built: Vec<_> = MESSAGES
        .iter()
        .filter(|m| cfg!(feature = "toolkit") || !m.toolkit)
        .collect();
    assert_eq!(js_sys::Array::from(&messages).length() as usize, built.len());
    for (i, m) in built.iter().enumerate() {
        let row = at(&messages, i as u32);
        assert_eq!(at(&row, 0).as_string().as_deref(), Some(m.id));
        assert_eq!(at(&row, 1).as_string().as_deref(), Some(m.class.name()));
        assert_eq!(at(&row, 2).as_string().as_deref(), Some(m.template));
    }
}

/// `from_unit_vectors` through the raw export: the core's rotation, or its
/// refusal naming the vector.
#[test]
fn from_unit_vectors_export() {
    use rotkit::wasm::rotation::from_unit_vectors;
    assert_eq!(from_unit_vectors(1.0, 0.0, 0.0, 0.0, 2.0, 0.0), 0);
    let want = rotkit::from_unit_vectors([1.0, 0.0, 0.0], [0.0, 2.0, 0.0])
        .unwrap()
        .to_quaternion(false);
    assert_eq!(out::<4>(), want);
    assert_eq!(from_unit_vectors(0.0, 0.0, 1.0, 0.0, 0.0, -1.0), 0);
    assert_eq!(out::<4>(), [0.0, 1.0, 0.0, 0.0]);
    assert_eq!(from_unit_vectors(1.0, 0.0, 0.0, 0.0, 0.0, 0.0), FAILED);
    let e = take_error();
    assert_eq!(field(&e, "kind").as_string().as_deref(), Some("zeroNorm"));
    assert_eq!(field(&e, "param").as_string().as_deref(), Some("b"));
}
