//! The JavaScript `Rotation` class and `analyzeMatrix`.

use wasm_bindgen::prelude::*;

use super::args::{
    array, core_error, flag, from_radians, matrix3, number, numbers, object, optional_number, string,
    to_radians,
};
use crate::euler::EulerSequence;
use crate::{
    analyze_matrix, from_axis_angle, from_euler, from_matrix, from_rotation_vector, to_axis_angle, to_euler,
    to_matrix, to_rotation_vector, Rotation,
};

/// A 3D rotation. Immutable: every method returns a new object. Call
/// `free()` when done with many of them (a FinalizationRegistry frees
/// forgotten ones eventually).
///
/// Conventions: active, right-handed rotations; quaternions `[x, y, z, w]`
/// (`{ scalarFirst: true }` for `[w, x, y, z]`); matrices for column
/// vectors (`v' = R v`), 9 numbers row-major; radians unless
/// `{ degrees: true }`.
#[wasm_bindgen(js_name = Rotation)]
pub struct JsRotation(pub(crate) Rotation);

fn sequence(seq: &JsValue) -> Result<EulerSequence, JsValue> {
    EulerSequence::parse("seq", &string(seq, "seq")?).map_err(core_error)
}

#[wasm_bindgen(js_class = Rotation)]
impl JsRotation {
    /// The rotation that changes nothing.
    pub fn identity() -> JsRotation {
        JsRotation(Rotation::IDENTITY)
    }

    /// From a quaternion `[x, y, z, w]` (or `[w, x, y, z]` with
    /// `{ scalarFirst: true }`), normalized first: any non-zero finite
    /// quaternion is accepted, `[1e300, 0, 0, 1e300]` and `[1e-300, 0, 0, 0]`
    /// included.
    ///
    /// Throws `TypeError` unless `q` is 4 numbers, `RangeError` for a zero,
    /// NaN or infinite quaternion.
    ///
    /// @example Rotation.fromQuaternion([0, 0, Math.SQRT1_2, Math.SQRT1_2]) // 90° about z
    #[wasm_bindgen(js_name = fromQuaternion)]
    pub fn from_quaternion(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ scalarFirst?: boolean }")] opts: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let scalar_first = flag(opts, "scalarFirst")?;
        let q = numbers::<4>(q, "q")?;
        Rotation::from_quaternion(q, scalar_first)
            .map(JsRotation)
            .map_err(core_error)
    }

    /// From Euler angles in sequence order. `seq` is three of x, y, z with
    /// no two neighbours equal: UPPERCASE intrinsic (`'ZYX'` =
    /// yaw-pitch-roll about the body's axes), lowercase extrinsic (`'xyz'`,
    /// fixed axes); proper sequences like `'ZXZ'` too. Intrinsic `'ZYX'`
    /// `[a, b, c]` equals extrinsic `'xyz'` `[c, b, a]`.
    ///
    /// Throws `TypeError` for a non-string `seq` or `angles` not 3 numbers,
    /// `RangeError` for an unknown or mixed-case sequence or a non-finite
    /// angle.
    ///
    /// @example Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true })
    #[wasm_bindgen(js_name = fromEuler)]
    pub fn from_euler(
        #[wasm_bindgen(unchecked_param_type = "string")] seq: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let degrees = flag(opts, "degrees")?;
        let seq = sequence(seq)?;
        let angles = numbers::<3>(angles, "angles")?.map(|a| to_radians(a, degrees));
        from_euler(seq, angles).map(JsRotation).map_err(core_error)
    }

    /// From a rotation matrix for column vectors: 9 numbers row-major or 3
    /// rows of 3. A matrix within 1e-2 of orthonormal (‖MᵀM − I‖_F) is
    /// projected to the nearest rotation; `{ orthonormalize: true }` accepts
    /// any matrix with positive determinant and returns its nearest
    /// rotation.
    ///
    /// Throws `TypeError` for a wrong shape, `RangeError` for non-finite
    /// entries, a reflection or singular matrix (det ≤ 0), or a matrix too
    /// far from a rotation.
    ///
    /// @example Rotation.fromMatrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]]) // 90° about x
    #[wasm_bindgen(js_name = fromMatrix)]
    pub fn from_matrix(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number> | ArrayLike<number>[]")] m: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ orthonormalize?: boolean }")] opts: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let orthonormalize = flag(opts, "orthonormalize")?;
        from_matrix(matrix3(m, "m")?, orthonormalize)
            .map(JsRotation)
            .map_err(core_error)
    }

    /// From an axis (any non-zero length) and an angle, right-handed. A
    /// zero axis is allowed only with angle 0.
    ///
    /// Throws `TypeError` unless `axis` is 3 numbers and `angle` a number,
    /// `RangeError` for non-finite values or a zero axis with a non-zero
    /// angle.
    ///
    /// @example Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true })
    #[wasm_bindgen(js_name = fromAxisAngle)]
    pub fn from_axis_angle(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] axis: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] angle: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let degrees = flag(opts, "degrees")?;
        let axis = numbers::<3>(axis, "axis")?;
        let angle = to_radians(number(angle, "angle")?, degrees);
        from_axis_angle(axis, angle).map(JsRotation).map_err(core_error)
    }

    /// From a rotation vector: direction = axis, length = angle (radians,
    /// or degrees with `{ degrees: true }`). Tiny vectors keep full
    /// relative precision.
    ///
    /// Throws `TypeError` unless `v` is 3 numbers, `RangeError` for
    /// non-finite values.
    ///
    /// @example Rotation.fromRotationVector([Math.PI / 2, 0, 0]) // 90° about x
    #[wasm_bindgen(js_name = fromRotationVector)]
    pub fn from_rotation_vector(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let degrees = flag(opts, "degrees")?;
        let v = numbers::<3>(v, "v")?.map(|c| to_radians(c, degrees));
        from_rotation_vector(v).map(JsRotation).map_err(core_error)
    }

    /// The canonical unit quaternion `[x, y, z, w]` (`[w, x, y, z]` with
    /// `{ scalarFirst: true }`): w > 0, or where w = 0 the first non-zero
    /// of x, y, z positive.
    #[wasm_bindgen(js_name = toQuaternion)]
    pub fn to_quaternion(
        &self,
        #[wasm_bindgen(unchecked_param_type = "{ scalarFirst?: boolean }")] opts: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(self.0.to_quaternion(flag(opts, "scalarFirst")?).to_vec())
    }

    /// Euler angles in sequence `seq` (see `fromEuler`), in sequence order.
    /// First and third in [-π, π], middle in [-π/2, π/2] (Tait-Bryan) or
    /// [0, π] (proper). Within 1e-7 rad of gimbal lock the third angle is
    /// set to 0, the whole remaining rotation goes into the first, and
    /// `gimbalLock` is true. Computed directly from the quaternion
    /// (Bernardes & Viollet 2022), accurate to ~1e-15 rad up to the lock.
    ///
    /// Throws `TypeError` for a non-string `seq`, `RangeError` for an
    /// unknown or mixed-case sequence.
    ///
    /// @example Rotation.fromQuaternion([-0.271, 0.653, 0.271, 0.653]).toEuler('ZYX', { degrees: true })
    /// // { angles: [45.078…, 90, 0], gimbalLock: true }
    #[wasm_bindgen(js_name = toEuler, unchecked_return_type = "{ angles: [number, number, number], gimbalLock: boolean }")]
    pub fn to_euler(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] seq: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<JsValue, JsValue> {
        let degrees = flag(opts, "degrees")?;
        let e = to_euler(self.0, sequence(seq)?);
        Ok(object(&[
            ("angles", array(&e.angles.map(|a| from_radians(a, degrees)))),
            ("gimbalLock", e.gimbal_lock.into()),
        ]))
    }

    /// The rotation matrix for column vectors, 9 numbers row-major.
    #[wasm_bindgen(js_name = toMatrix)]
    pub fn to_matrix(&self) -> Vec<f64> {
        to_matrix(self.0).to_vec()
    }

    /// Unit axis and angle in [0, π]; the identity gives axis [1, 0, 0],
    /// angle 0.
    #[wasm_bindgen(js_name = toAxisAngle, unchecked_return_type = "{ axis: [number, number, number], angle: number }")]
    pub fn to_axis_angle(
        &self,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<JsValue, JsValue> {
        let degrees = flag(opts, "degrees")?;
        let aa = to_axis_angle(self.0);
        Ok(object(&[
            ("axis", array(&aa.axis)),
            ("angle", from_radians(aa.angle, degrees).into()),
        ]))
    }

    /// Axis times angle (angle in [0, π]), radians or `{ degrees: true }`.
    #[wasm_bindgen(js_name = toRotationVector)]
    pub fn to_rotation_vector(
        &self,
        #[wasm_bindgen(unchecked_param_type = "{ degrees?: boolean }")] opts: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let degrees = flag(opts, "degrees")?;
        Ok(to_rotation_vector(self.0)
            .map(|c| from_radians(c, degrees))
            .to_vec())
    }

    /// `this · other`: applies `other` first, then `this` (the matrix
    /// product `R_this R_other`).
    pub fn multiply(&self, other: &JsRotation) -> JsRotation {
        JsRotation(self.0.multiply(other.0))
    }

    /// The rotation that undoes this one.
    pub fn inverse(&self) -> JsRotation {
        JsRotation(self.0.inverse())
    }

    /// Rotates the vector `v` (`R v`).
    ///
    /// Throws `TypeError` unless `v` is 3 numbers, `RangeError` for
    /// non-finite values.
    ///
    /// @example Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2).apply([1, 0, 0]) // ≈ [0, 1, 0]
    pub fn apply(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let v = numbers::<3>(v, "v")?;
        Ok(self.0.apply(v).map_err(core_error)?.to_vec())
    }

    /// The angle of the rotation taking `this` to `other`, in [0, π]
    /// radians (atan2-based: exact for tiny angles).
    #[wasm_bindgen(js_name = angleTo)]
    pub fn angle_to(&self, other: &JsRotation) -> f64 {
        self.0.angle_to(other.0)
    }

    /// Spherical linear interpolation along the shorter arc: `t = 0` gives
    /// `this`, `t = 1` gives `other`.
    ///
    /// Throws `TypeError` for a non-number `t`, `RangeError` for a
    /// non-finite one.
    pub fn slerp(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<JsRotation, JsValue> {
        let t = number(t, "t")?;
        self.0.slerp(other.0, t).map(JsRotation).map_err(core_error)
    }

    /// Whether `other` is within `tol` radians (default 1e-12) of this
    /// rotation; `q` and `−q` are the same rotation.
    ///
    /// Throws `TypeError` for a non-number `tol`, `RangeError` for a
    /// negative or NaN one.
    pub fn equals(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_param_type = "number")] tol: &JsValue,
    ) -> Result<bool, JsValue> {
        let tol = optional_number(tol, "tol", 1e-12)?;
        if tol.is_nan() || tol < 0.0 {
            return Err(super::args::range_error(format!(
                "tol must be a number ≥ 0, got {}",
                crate::error::short(tol)
            )));
        }
        Ok(self.0.approx_eq(other.0, tol))
    }
}

/// How far a 3×3 matrix (9 numbers row-major or 3 rows) is from a
/// rotation: `determinant` (+1 for a rotation, −1 for a reflection),
/// `orthonormalityError` = ‖MᵀM − I‖_F, and `distance`, the Frobenius
/// distance to the nearest rotation (NaN when det ≤ 0).
///
/// Throws `TypeError` for a wrong shape, `RangeError` for non-finite
/// entries.
///
/// @example analyzeMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]) // { determinant: 2, orthonormalityError: 3, distance: 1 }
#[wasm_bindgen(js_name = analyzeMatrix, unchecked_return_type = "{ determinant: number, orthonormalityError: number, distance: number }")]
pub fn analyze_matrix_js(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number> | ArrayLike<number>[]")] m: &JsValue,
) -> Result<JsValue, JsValue> {
    let a = analyze_matrix(matrix3(m, "m")?).map_err(core_error)?;
    Ok(object(&[
        ("determinant", a.determinant.into()),
        ("orthonormalityError", a.orthonormality_error.into()),
        ("distance", a.distance.into()),
    ]))
}
