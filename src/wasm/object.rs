//! JavaScript objects with named fields, built by serde-wasm-bindgen from
//! a list of `(name, value)` pairs serialized as a map (maps as objects).
//!
//! serde-wasm-bindgen assigns each field and element (`object[key] =
//! value`), so a setter that a page defined on `Object.prototype` or
//! `Array.prototype` for one of the names or indices takes the value
//! instead, and the object comes out without it. Each value made here
//! therefore records how many entries it holds ([`built_entries`]), which
//! the façade checks the object's own entries against before it returns
//! anything.
//!
//! Why not `#[derive(Serialize)]` structs: serde-wasm-bindgen interns every
//! struct field name in a thread-local `HashMap` behind a `RefCell`, which
//! links std's panic and formatting machinery into the wasm; a map's keys
//! are plain strings. The objects are the same.

#[cfg(feature = "toolkit")]
use serde::ser::SerializeSeq;
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::Shared;

/// A field's value; `Absent` fields are left out of the object.
#[derive(Clone, Copy)]
pub enum Value<'a> {
    Text(&'a str),
    Number(f64),
    #[cfg(feature = "toolkit")]
    Bool(bool),
    /// An array of numbers.
    #[cfg(feature = "toolkit")]
    Numbers(&'a [f64]),
    /// An array of strings.
    #[cfg(feature = "toolkit")]
    Texts(&'a [&'a str]),
    Absent,
}

impl Value<'_> {
    /// The array elements this value makes (0 for a number, text or bool).
    fn entries(&self) -> usize {
        match *self {
            #[cfg(feature = "toolkit")]
            Value::Numbers(xs) => xs.len(),
            #[cfg(feature = "toolkit")]
            Value::Texts(ts) => ts.len(),
            _ => 0,
        }
    }
}

impl Serialize for Value<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            Value::Text(t) => s.serialize_str(t),
            Value::Number(x) => s.serialize_f64(x),
            #[cfg(feature = "toolkit")]
            Value::Bool(b) => s.serialize_bool(b),
            #[cfg(feature = "toolkit")]
            Value::Numbers(xs) => s.collect_seq(xs),
            #[cfg(feature = "toolkit")]
            Value::Texts(ts) => s.collect_seq(ts),
            Value::Absent => s.serialize_unit(),
        }
    }
}

/// The fields of one object.
struct Fields<'a>(&'a [(&'static str, Value<'a>)]);

impl<'a> Fields<'a> {
    /// The fields that are not `Absent`: those the object gets.
    fn present(&self) -> impl Iterator<Item = &'a (&'static str, Value<'a>)> {
        self.0.iter().filter(|(_, v)| !matches!(v, Value::Absent))
    }

    /// The object's fields and their values' elements.
    fn entries(&self) -> usize {
        self.present().map(|(_, v)| 1 + v.entries()).sum()
    }
}

impl Serialize for Fields<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.present().count()))?;
        for (name, value) in self.present() {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}

/// A list of objects, each of the same fields.
#[cfg(feature = "toolkit")]
struct List<'a, const N: usize>(&'a [[(&'static str, Value<'a>); N]]);

#[cfg(feature = "toolkit")]
impl<const N: usize> Serialize for List<'_, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for fields in self.0 {
            seq.serialize_element(&Fields(fields))?;
        }
        seq.end()
    }
}

/// The entries of the last value [`to_js`] made.
static BUILT: Shared<usize> = Shared(std::cell::UnsafeCell::new(0));

/// How many entries (fields and array elements, nested ones included) the
/// last object or array the raw layer built with serde-wasm-bindgen holds:
/// the façade counts that value's own entries and refuses it when they are
/// fewer (a setter on `Object.prototype` or `Array.prototype` took one).
#[wasm_bindgen]
pub fn built_entries() -> usize {
    // SAFETY: one thread; no reference to BUILT is held across a call.
    unsafe { *BUILT.0.get() }
}

/// `value` as a JavaScript value, its `entries` recorded for [`built_entries`].
fn to_js<T: Serialize>(value: &T, entries: usize) -> JsValue {
    // SAFETY: as in `built_entries`.
    unsafe { *BUILT.0.get() = entries };
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    value.serialize(&serializer).unwrap_or(JsValue::UNDEFINED)
}

/// The object `{ name: value, … }` of `fields` (absent ones left out).
pub fn object(fields: &[(&'static str, Value)]) -> JsValue {
    let fields = Fields(fields);
    to_js(&fields, fields.entries())
}

/// The array of the objects of `items` (as [`object`]), in order.
#[cfg(feature = "toolkit")]
pub fn objects<const N: usize>(items: &[[(&'static str, Value); N]]) -> JsValue {
    let entries = items.iter().map(|fields| 1 + Fields(fields).entries()).sum();
    to_js(&List(items), entries)
}
