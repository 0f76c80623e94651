//! The JavaScript binding, tested inside wasm (`wasm-pack test --node`):
//! the same calls a JavaScript user makes, with JavaScript values, checking
//! results and that every bad argument becomes a TypeError or RangeError
//! naming the parameter — never a panic.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float32Array, Float64Array, Object, Reflect};
use rotkit::wasm::{analyze_matrix_js, JsQuaternion, JsRotation};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn arr(values: &[f64]) -> JsValue {
    values
        .iter()
        .map(|v| JsValue::from_f64(*v))
        .collect::<Array>()
        .into()
}

fn opts(key: &str, value: JsValue) -> JsValue {
    let o = Object::new();
    Reflect::set(&o, &key.into(), &value).unwrap();
    o.into()
}

fn none() -> JsValue {
    JsValue::UNDEFINED
}

/// The error's class name and message.
fn error_of(e: JsValue) -> (String, String) {
    let e: js_sys::Error = e.dyn_into().expect("an Error object");
    (e.name().into(), e.message().into())
}

fn assert_type_error<T>(r: Result<T, JsValue>, param: &str) {
    let (name, message) = error_of(r.err().expect("an error"));
    assert_eq!(name, "TypeError", "{message}");
    assert!(message.starts_with(param), "{message:?} should name {param}");
}

fn assert_range_error<T>(r: Result<T, JsValue>, param: &str) {
    let (name, message) = error_of(r.err().expect("an error"));
    assert_eq!(name, "RangeError", "{message}");
    assert!(message.starts_with(param), "{message:?} should name {param}");
}

#[wasm_bindgen_test]
fn seed_quaternion_to_zyx_degrees() {
    let r = JsRotation::from_quaternion(
        &arr(&[0.653, -0.271, 0.653, 0.271]),
        &opts("scalarFirst", true.into()),
    )
    .unwrap();
    let e = r.to_euler(&"ZYX".into(), &opts("degrees", true.into())).unwrap();
    let angles: Vec<f64> = Array::from(&Reflect::get(&e, &"angles".into()).unwrap())
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(format!("{:.3}", angles[0]), "45.078");
    assert_eq!(angles[1], 90.0);
    assert_eq!(angles[2], 0.0);
    assert_eq!(Reflect::get(&e, &"gimbalLock".into()).unwrap(), JsValue::TRUE);
}

#[wasm_bindgen_test]
fn typed_arrays_and_nested_rows_are_accepted() {
    let q = Float32Array::new_with_length(4);
    q.set_index(3, 1.0);
    let r = JsRotation::from_quaternion(&q.into(), &none()).unwrap();
    assert_eq!(r.to_quaternion(&none()).unwrap(), vec![0.0, 0.0, 0.0, 1.0]);
    let rows: JsValue = [
        arr(&[1.0, 0.0, 0.0]),
        arr(&[0.0, 0.0, -1.0]),
        arr(&[0.0, 1.0, 0.0]),
    ]
    .into_iter()
    .collect::<Array>()
    .into();
    let r = JsRotation::from_matrix(&rows, &none()).unwrap();
    let flat = Float64Array::from(&[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0][..]);
    let r2 = JsRotation::from_matrix(&flat.into(), &none()).unwrap();
    assert!(r.angle_to(&r2) < 1e-16);
    let [x, _, _, w] = <[f64; 4]>::try_from(r.to_quaternion(&none()).unwrap()).unwrap();
    assert!((x - 0.5f64.sqrt()).abs() < 2e-16 && (w - 0.5f64.sqrt()).abs() < 2e-16);
}

#[wasm_bindgen_test]
fn wrong_types_and_lengths_are_type_errors() {
    assert_type_error(JsRotation::from_quaternion(&arr(&[1.0, 2.0, 3.0]), &none()), "q");
    assert_type_error(JsRotation::from_quaternion(&JsValue::NULL, &none()), "q");
    assert_type_error(JsRotation::from_quaternion(&"1,2,3,4".into(), &none()), "q");
    let mixed: JsValue = [
        JsValue::from(1),
        JsValue::from("2"),
        JsValue::from(3),
        JsValue::from(4),
    ]
    .into_iter()
    .collect::<Array>()
    .into();
    assert_type_error(JsRotation::from_quaternion(&mixed, &none()), "q[1]");
    assert_type_error(
        JsRotation::from_quaternion(&arr(&[0.0, 0.0, 0.0, 1.0]), &"yes".into()),
        "opts",
    );
    assert_type_error(
        JsRotation::from_quaternion(&arr(&[0.0, 0.0, 0.0, 1.0]), &opts("scalarFirst", 1.into())),
        "opts.scalarFirst",
    );
    assert_type_error(JsRotation::from_euler(&5.into(), &arr(&[0.0; 3]), &none()), "seq");
    assert_type_error(
        JsRotation::from_euler(&"ZYX".into(), &arr(&[0.0; 2]), &none()),
        "angles",
    );
    assert_type_error(JsRotation::from_matrix(&arr(&[1.0; 8]), &none()), "m");
    assert_type_error(
        JsRotation::from_axis_angle(&arr(&[0.0, 0.0, 1.0]), &"1".into(), &none()),
        "angle",
    );
    assert_type_error(
        JsRotation::from_rotation_vector(&JsValue::UNDEFINED, &none()),
        "v",
    );
    assert_type_error(
        JsQuaternion::new(&1.into(), &2.into(), &JsValue::NULL, &4.into()),
        "z",
    );
}

#[wasm_bindgen_test]
fn bad_values_are_range_errors() {
    assert_range_error(JsRotation::from_quaternion(&arr(&[0.0; 4]), &none()), "q");
    assert_range_error(
        JsRotation::from_quaternion(&arr(&[f64::NAN, 0.0, 0.0, 1.0]), &none()),
        "q",
    );
    assert_range_error(
        JsRotation::from_quaternion(&arr(&[f64::INFINITY, 0.0, 0.0, 1.0]), &none()),
        "q",
    );
    for seq in ["XyZ", "XXY", "abc", "", "ZYXZ"] {
        assert_range_error(
            JsRotation::from_euler(&seq.into(), &arr(&[0.0; 3]), &none()),
            "seq",
        );
    }
    assert_range_error(
        JsRotation::from_euler(&"ZYX".into(), &arr(&[0.0, f64::NAN, 0.0]), &none()),
        "angles",
    );
    assert_range_error(
        JsRotation::from_axis_angle(&arr(&[0.0; 3]), &1.into(), &none()),
        "axis",
    );
    let reflection = arr(&[-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_range_error(JsRotation::from_matrix(&reflection, &none()), "m");
    assert_range_error(
        JsRotation::from_matrix(&reflection, &opts("orthonormalize", true.into())),
        "m",
    );
    let scaling = arr(&[2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_range_error(JsRotation::from_matrix(&scaling, &none()), "m");
    let r = JsRotation::from_matrix(&scaling, &opts("orthonormalize", true.into())).unwrap();
    assert!(r.angle_to(&JsRotation::identity()) == 0.0);
    assert_range_error(
        JsQuaternion::new(&0.into(), &0.into(), &0.into(), &0.into())
            .unwrap()
            .normalize(),
        "q",
    );
    let big = JsQuaternion::new(&1e308.into(), &0.into(), &0.into(), &0.into()).unwrap();
    assert_range_error(big.add(&big), "add");
    // The module keeps working after every error.
    let r = JsRotation::from_euler(&"zxz".into(), &arr(&[0.1, 0.2, 0.3]), &none()).unwrap();
    assert!(r.angle_to(&JsRotation::identity()) > 0.0);
}

#[wasm_bindgen_test]
fn analyze_matrix_reports_distance() {
    let report = analyze_matrix_js(&arr(&[2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])).unwrap();
    let get = |k: &str| Reflect::get(&report, &k.into()).unwrap().as_f64().unwrap();
    assert_eq!(get("determinant"), 2.0);
    assert_eq!(get("orthonormalityError"), 3.0);
    assert!((get("distance") - 1.0).abs() < 1e-15);
}
