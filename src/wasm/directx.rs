//! `directx`: the DirectXMath functions the seed program calls, as static
//! methods (see [`crate::directx`] for their conventions).

use wasm_bindgen::prelude::*;

use super::args::{array, core_error, number, numbers, object, type_error};
use crate::directx as dx;

/// DirectXMath's rotation functions with DirectXMath's conventions:
/// quaternions `[x, y, z, w]`; matrices are `XMMATRIX`, 16 numbers
/// row-major acting on row vectors (`v' = v M`, the transpose of rotkit's);
/// `quaternionMultiply(q1, q2)` returns `q2 · q1`; roll-pitch-yaw takes
/// pitch (about x), yaw (about y), roll (about z), applying roll, then
/// pitch, then yaw. Radians.
#[wasm_bindgen(js_name = directx)]
pub struct DirectX;

/// The upper-left 3×3 of an `XMMATRIX` (16 numbers) or 9 numbers.
fn xm_matrix(m: &JsValue) -> Result<[f64; 9], JsValue> {
    if let Ok(full) = numbers::<16>(m, "m") {
        return Ok([
            full[0], full[1], full[2], full[4], full[5], full[6], full[8], full[9], full[10],
        ]);
    }
    numbers::<9>(m, "m")
        .map_err(|_| type_error("m must be 16 numbers (an XMMATRIX, row-major) or 9 (its upper 3×3)".into()))
}

fn angles(pitch: &JsValue, yaw: &JsValue, roll: &JsValue) -> Result<(f64, f64, f64), JsValue> {
    Ok((
        number(pitch, "pitch")?,
        number(yaw, "yaw")?,
        number(roll, "roll")?,
    ))
}

#[wasm_bindgen(js_class = directx)]
impl DirectX {
    /// `XMQuaternionMultiply(q1, q2)` = `q2 · q1`: `q1` applied first.
    ///
    /// @example directx.quaternionMultiply(directx.quaternionMultiply(q3, q2), q1) // q1·q2·q3
    #[wasm_bindgen(js_name = quaternionMultiply)]
    pub fn quaternion_multiply(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q1: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q2: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let r = dx::quaternion_multiply(numbers(q1, "q1")?, numbers(q2, "q2")?).map_err(core_error)?;
        Ok(r.to_vec())
    }

    /// `XMQuaternionRotationMatrix(m)`: unit quaternion of an `XMMATRIX` (16
    /// numbers, only the upper 3×3 is used) or of its 3×3 (9 numbers).
    /// Refuses matrices that are not rotations (`RangeError`).
    #[wasm_bindgen(js_name = quaternionRotationMatrix)]
    pub fn quaternion_rotation_matrix(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] m: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(dx::quaternion_rotation_matrix(xm_matrix(m)?)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMMatrixRotationQuaternion(q)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationQuaternion)]
    pub fn matrix_rotation_quaternion(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(dx::matrix_rotation_quaternion(numbers(q, "q")?)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMQuaternionRotationRollPitchYaw(pitch, yaw, roll)`.
    ///
    /// @example directx.quaternionRotationRollPitchYaw(Math.PI / 2, 0, 0) // [0.7071…, 0, 0, 0.7071…]
    #[wasm_bindgen(js_name = quaternionRotationRollPitchYaw)]
    pub fn quaternion_rotation_roll_pitch_yaw(
        #[wasm_bindgen(unchecked_param_type = "number")] pitch: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] yaw: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] roll: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let (p, y, r) = angles(pitch, yaw, roll)?;
        Ok(dx::quaternion_rotation_roll_pitch_yaw(p, y, r)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMMatrixRotationRollPitchYaw(pitch, yaw, roll)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationRollPitchYaw)]
    pub fn matrix_rotation_roll_pitch_yaw(
        #[wasm_bindgen(unchecked_param_type = "number")] pitch: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] yaw: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] roll: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let (p, y, r) = angles(pitch, yaw, roll)?;
        Ok(dx::matrix_rotation_roll_pitch_yaw(p, y, r)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMQuaternionToAxisAngle(q)`, with the axis normalized and the angle
    /// in [0, π] computed accurately.
    #[wasm_bindgen(js_name = quaternionToAxisAngle, unchecked_return_type = "{ axis: [number, number, number], angle: number }")]
    pub fn quaternion_to_axis_angle(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &JsValue,
    ) -> Result<JsValue, JsValue> {
        let aa = dx::quaternion_to_axis_angle(numbers(q, "q")?).map_err(core_error)?;
        Ok(object(&[("axis", array(&aa.axis)), ("angle", aa.angle.into())]))
    }

    /// `XMMatrixRotationAxis(axis, angle)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationAxis)]
    pub fn matrix_rotation_axis(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] axis: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] angle: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        let m =
            dx::matrix_rotation_axis(numbers(axis, "axis")?, number(angle, "angle")?).map_err(core_error)?;
        Ok(m.to_vec())
    }

    /// `XMMatrixRotationX(angle)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationX)]
    pub fn matrix_rotation_x(
        #[wasm_bindgen(unchecked_param_type = "number")] angle: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(dx::matrix_rotation_x(number(angle, "angle")?)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMMatrixRotationY(angle)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationY)]
    pub fn matrix_rotation_y(
        #[wasm_bindgen(unchecked_param_type = "number")] angle: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(dx::matrix_rotation_y(number(angle, "angle")?)
            .map_err(core_error)?
            .to_vec())
    }

    /// `XMMatrixRotationZ(angle)`: 16 numbers.
    #[wasm_bindgen(js_name = matrixRotationZ)]
    pub fn matrix_rotation_z(
        #[wasm_bindgen(unchecked_param_type = "number")] angle: &JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        Ok(dx::matrix_rotation_z(number(angle, "angle")?)
            .map_err(core_error)?
            .to_vec())
    }
}
