//! What the wasm tests read back from the binding: the output area, and the
//! refusal `take_error` records, as the façade reads them.

use js_sys::Reflect;
use rotkit::wasm::{out_len, out_ptr, take_error, OUT_LEN};
use wasm_bindgen::JsValue;

/// The first `N` numbers of the output area.
pub fn out<const N: usize>() -> [f64; N] {
    assert_eq!(out_len(), OUT_LEN);
    assert!(N <= OUT_LEN);
    // SAFETY: the output area holds `out_len()` f64s, and this test thread
    // is its only user.
    let area = unsafe { std::slice::from_raw_parts(out_ptr(), out_len()) };
    area[..N].try_into().unwrap()
}

/// The bits of each number, to compare results bit for bit.
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Asserts that two lists of numbers are equal bit for bit.
pub fn same(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(bits(got), bits(want), "{what}: {got:?} vs {want:?}");
}

/// A property of a JavaScript object.
pub fn field(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

pub fn text(o: &JsValue, key: &str) -> String {
    field(o, key)
        .as_string()
        .unwrap_or_else(|| panic!("{key} is not a string: {o:?}"))
}

pub fn number(o: &JsValue, key: &str) -> f64 {
    field(o, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number: {o:?}"))
}

/// Takes the last refusal, checks its kind and parameter, and returns it
/// for its other fields; afterwards there is none.
pub fn refusal(kind: &str, param: &str) -> JsValue {
    let error = take_error();
    assert!(error.is_object(), "no refusal recorded: {error:?}");
    assert_eq!(
        (text(&error, "kind").as_str(), text(&error, "param").as_str()),
        (kind, param)
    );
    assert!(take_error().is_undefined(), "take_error forgets the refusal");
    error
}
