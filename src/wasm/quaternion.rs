//! The JavaScript `Quaternion` class: general quaternions and their algebra.

use wasm_bindgen::prelude::*;

use super::args::{core_error, flag, number, numbers, range_error};
use super::rotation::JsRotation;
use crate::{Quaternion, Rotation};

/// A general quaternion `w + x i + y j + z k` (not necessarily unit).
/// Immutable: every method returns a new object.
#[wasm_bindgen(js_name = Quaternion)]
pub struct JsQuaternion(Quaternion);

/// Results of the algebra can overflow f64 (`1e308 + 1e308`); that is a
/// `RangeError` rather than an infinite quaternion.
fn finite(q: Quaternion, op: &str) -> Result<JsQuaternion, JsValue> {
    if q.to_array(false).iter().all(|c| c.is_finite()) {
        Ok(JsQuaternion(q))
    } else {
        Err(range_error(format!(
            "{op}: the result overflows the range of f64"
        )))
    }
}

fn checked(values: [f64; 4], param: &'static str) -> Result<Quaternion, JsValue> {
    crate::error::ensure_finite(param, &values).map_err(core_error)?;
    Ok(Quaternion::from_array(values, false))
}

#[wasm_bindgen(js_class = Quaternion)]
impl JsQuaternion {
    /// `w + x i + y j + z k` from four finite numbers.
    ///
    /// Throws `TypeError` for a non-number, `RangeError` for NaN or ±Infinity.
    ///
    /// @example new Quaternion(1, 1, 3, 2) // 2 + i + j + 3k
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "number")] x: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] z: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] w: &JsValue,
    ) -> Result<JsQuaternion, JsValue> {
        let mut values = [0.0; 4];
        for (slot, (v, name)) in values.iter_mut().zip([(x, "x"), (y, "y"), (z, "z"), (w, "w")]) {
            *slot = number(v, name)?;
            crate::error::ensure_finite(name, &[*slot]).map_err(core_error)?;
        }
        Ok(JsQuaternion(Quaternion::from_array(values, false)))
    }

    /// From `[x, y, z, w]`, or `[w, x, y, z]` with `{ scalarFirst: true }`.
    ///
    /// Throws `TypeError` unless `a` is 4 numbers, `RangeError` for NaN or
    /// ±Infinity.
    #[wasm_bindgen(js_name = fromArray)]
    pub fn from_array(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ scalarFirst?: boolean }")] opts: &JsValue,
    ) -> Result<JsQuaternion, JsValue> {
        let scalar_first = flag(opts, "scalarFirst")?;
        let a = checked(numbers::<4>(a, "a")?, "a")?.to_array(false);
        Ok(JsQuaternion(Quaternion::from_array(a, scalar_first)))
    }

    /// The i component.
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f64 {
        self.0 .0.x
    }
    /// The j component.
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f64 {
        self.0 .0.y
    }
    /// The k component.
    #[wasm_bindgen(getter)]
    pub fn z(&self) -> f64 {
        self.0 .0.z
    }
    /// The scalar (real) part.
    #[wasm_bindgen(getter)]
    pub fn w(&self) -> f64 {
        self.0 .0.w
    }

    /// Component-wise sum.
    pub fn add(&self, o: &JsQuaternion) -> Result<JsQuaternion, JsValue> {
        finite(self.0 + o.0, "add")
    }

    /// Component-wise difference.
    pub fn sub(&self, o: &JsQuaternion) -> Result<JsQuaternion, JsValue> {
        finite(self.0 - o.0, "sub")
    }

    /// Hamilton product `this · o`.
    ///
    /// @example new Quaternion(1, 1, 3, 2).mul(new Quaternion(1, 1, 0, 2)).mul(new Quaternion(1, 1, 1, 1)) // (w, x, y, z) = (-12, 4, 14, 2)
    pub fn mul(&self, o: &JsQuaternion) -> Result<JsQuaternion, JsValue> {
        finite(self.0 * o.0, "mul")
    }

    /// Every component times `s`.
    pub fn scale(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] s: &JsValue,
    ) -> Result<JsQuaternion, JsValue> {
        let s = number(s, "s")?;
        crate::error::ensure_finite("s", &[s]).map_err(core_error)?;
        finite(self.0 * s, "scale")
    }

    /// `w − x i − y j − z k`.
    pub fn conjugate(&self) -> JsQuaternion {
        JsQuaternion(self.0.conjugate())
    }

    /// `q* / |q|²`. Throws `RangeError` for the zero quaternion.
    pub fn inverse(&self) -> Result<JsQuaternion, JsValue> {
        let q = self.0.inverse("q").map_err(core_error)?;
        finite(q, "inverse")
    }

    /// Euclidean norm, without overflow or underflow.
    ///
    /// Throws `RangeError` where the norm exceeds f64::MAX.
    pub fn norm(&self) -> Result<f64, JsValue> {
        let n = self.0.norm();
        if n.is_finite() {
            Ok(n)
        } else {
            Err(range_error("norm: the result overflows the range of f64".into()))
        }
    }

    /// This quaternion scaled to norm 1. Throws `RangeError` for zero.
    pub fn normalize(&self) -> Result<JsQuaternion, JsValue> {
        self.0.normalize("q").map(JsQuaternion).map_err(core_error)
    }

    /// Four-dimensional dot product.
    pub fn dot(&self, o: &JsQuaternion) -> Result<f64, JsValue> {
        let d = self.0.dot(o.0);
        if d.is_finite() {
            Ok(d)
        } else {
            Err(range_error("dot: the result overflows the range of f64".into()))
        }
    }

    /// Exponential `e^w (cos|v| + v̂ sin|v|)`. Throws `RangeError` if the
    /// result overflows.
    pub fn exp(&self) -> Result<JsQuaternion, JsValue> {
        finite(self.0.exp(), "exp")
    }

    /// Natural logarithm `ln|q| + v̂ atan2(|v|, w)`. Throws `RangeError`
    /// for zero.
    pub fn log(&self) -> Result<JsQuaternion, JsValue> {
        self.0.log("q").map(JsQuaternion).map_err(core_error)
    }

    /// `[x, y, z, w]`, or `[w, x, y, z]` with `{ scalarFirst: true }`.
    #[wasm_bindgen(js_name = toArray)]
    pub fn to_array(
        &self,
        #[wasm_bindgen(unchecked_param_type = "{ scalarFirst?: boolean }")] opts: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(self.0.to_array(flag(opts, "scalarFirst")?).to_vec())
    }

    /// The rotation this quaternion represents (normalized first). Throws
    /// `RangeError` for zero.
    #[wasm_bindgen(js_name = toRotation)]
    pub fn to_rotation(&self) -> Result<JsRotation, JsValue> {
        Rotation::from_quaternion(self.0.to_array(false), false)
            .map(JsRotation)
            .map_err(core_error)
    }
}
