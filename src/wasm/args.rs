//! Reading JavaScript arguments into Rust values, with errors that name the
//! parameter: `TypeError` for a wrong type or length, `RangeError` for a
//! value the core refuses.

use js_sys::{Array, ArrayBuffer, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use crate::Error;

pub(crate) fn type_error(message: String) -> JsValue {
    js_sys::TypeError::new(&message).into()
}

pub(crate) fn range_error(message: String) -> JsValue {
    js_sys::RangeError::new(&message).into()
}

/// A core error as the `RangeError` JavaScript users see.
pub(crate) fn core_error(e: Error) -> JsValue {
    range_error(e.to_string())
}

/// How JavaScript would describe a value's type in a message.
fn type_name(v: &JsValue) -> String {
    if v.is_null() {
        "null".into()
    } else if Array::is_array(v) {
        "an array".into()
    } else {
        v.js_typeof().as_string().unwrap_or_else(|| "unknown".into())
    }
}

/// A number argument (not a numeric string, not a BigInt).
pub(crate) fn number(v: &JsValue, param: &str) -> Result<f64, JsValue> {
    v.as_f64()
        .ok_or_else(|| type_error(format!("{param} must be a number, got {}", type_name(v))))
}

/// A string argument.
pub(crate) fn string(v: &JsValue, param: &str) -> Result<String, JsValue> {
    v.as_string()
        .ok_or_else(|| type_error(format!("{param} must be a string, got {}", type_name(v))))
}

/// The elements of an array or typed array (ArrayBuffer view other than a
/// DataView), or `None` for anything else.
fn elements(v: &JsValue) -> Option<Vec<JsValue>> {
    if Array::is_array(v) {
        return Some(v.unchecked_ref::<Array>().to_vec());
    }
    if ArrayBuffer::is_view(v) && !v.is_instance_of::<js_sys::DataView>() {
        let len = Reflect::get(v, &"length".into()).ok()?.as_f64()? as u32;
        return Some((0..len).filter_map(|i| Reflect::get_u32(v, i).ok()).collect());
    }
    None
}

/// Exactly `N` numbers from an array or typed array.
pub(crate) fn numbers<const N: usize>(v: &JsValue, param: &str) -> Result<[f64; N], JsValue> {
    let items = elements(v).ok_or_else(|| {
        type_error(format!(
            "{param} must be an array or typed array of {N} numbers, got {}",
            type_name(v)
        ))
    })?;
    if items.len() != N {
        return Err(type_error(format!(
            "{param} must have {N} numbers, got {}",
            items.len()
        )));
    }
    let mut out = [0.0; N];
    for (i, (slot, item)) in out.iter_mut().zip(&items).enumerate() {
        *slot = number(item, &format!("{param}[{i}]"))?;
    }
    Ok(out)
}

/// A 3×3 matrix as 9 numbers row-major, or as 3 rows of 3 numbers.
pub(crate) fn matrix3(v: &JsValue, param: &str) -> Result<[f64; 9], JsValue> {
    let rows = elements(v).unwrap_or_default();
    if rows.len() == 3 && rows.iter().all(|r| elements(r).is_some()) {
        let mut out = [0.0; 9];
        for (i, row) in rows.iter().enumerate() {
            let r: [f64; 3] = numbers(row, &format!("{param}[{i}]"))?;
            out[3 * i..3 * i + 3].copy_from_slice(&r);
        }
        return Ok(out);
    }
    numbers(v, param).map_err(|_| {
        type_error(format!(
            "{param} must be 9 numbers (row-major) or 3 rows of 3 numbers, got {}",
            match elements(v) {
                Some(items) => format!("{} items", items.len()),
                None => type_name(v),
            }
        ))
    })
}

/// `opts[key]`, or `None` where it is absent. `opts` may be undefined or
/// null (every option absent) or an object; anything else is a TypeError.
pub(crate) fn option(opts: &JsValue, key: &str) -> Result<Option<JsValue>, JsValue> {
    if opts.is_undefined() || opts.is_null() {
        return Ok(None);
    }
    if !opts.is_object() || Array::is_array(opts) {
        return Err(type_error(format!(
            "opts must be an object such as {{ {key}: … }}, got {}",
            type_name(opts)
        )));
    }
    let value = Reflect::get(opts, &key.into()).unwrap_or(JsValue::UNDEFINED);
    Ok((!value.is_undefined()).then_some(value))
}

/// A boolean option `opts[key]`; absent is `false`.
pub(crate) fn flag(opts: &JsValue, key: &str) -> Result<bool, JsValue> {
    match option(opts, key)? {
        None => Ok(false),
        Some(value) => value
            .as_bool()
            .ok_or_else(|| type_error(format!("opts.{key} must be a boolean, got {}", type_name(&value)))),
    }
}

/// An optional number: `default` when undefined.
pub(crate) fn optional_number(v: &JsValue, param: &str, default: f64) -> Result<f64, JsValue> {
    if v.is_undefined() {
        Ok(default)
    } else {
        number(v, param)
    }
}

/// Converts degrees to radians when `degrees` is set.
pub(crate) fn to_radians(x: f64, degrees: bool) -> f64 {
    if degrees {
        x.to_radians()
    } else {
        x
    }
}

/// Converts radians to degrees when `degrees` is set.
pub(crate) fn from_radians(x: f64, degrees: bool) -> f64 {
    if degrees {
        x.to_degrees()
    } else {
        x
    }
}

/// A plain JavaScript object with the given fields. (Built by hand rather
/// than with serde-wasm-bindgen, which adds a string cache and a hash map to
/// the wasm for three small result shapes.)
pub(crate) fn object(fields: &[(&str, JsValue)]) -> JsValue {
    let o = js_sys::Object::new();
    for (key, value) in fields {
        // Setting a data property on a fresh plain object cannot fail.
        let _ = Reflect::set(&o, &JsValue::from_str(key), value);
    }
    o.into()
}

/// A JavaScript array of numbers.
pub(crate) fn array(values: &[f64]) -> JsValue {
    values
        .iter()
        .map(|v| JsValue::from_f64(*v))
        .collect::<Array>()
        .into()
}
