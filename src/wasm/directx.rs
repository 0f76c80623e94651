//! Exports behind the façade's `directx` namespace (see [`crate::directx`]
//! for the conventions): quaternion results (4 numbers) and `XMMATRIX`
//! results (16, row-major) to the output area.

use wasm_bindgen::prelude::*;

use super::{fail, report, write};
use crate::directx as dx;

/// `XMQuaternionMultiply(q1, q2)`: `q1` followed by `q2`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn dx_quaternion_multiply(a: f64, b: f64, c: f64, d: f64, e: f64, f: f64, g: f64, h: f64) -> i32 {
    report(dx::quaternion_multiply([a, b, c, d], [e, f, g, h]))
}

/// `XMQuaternionRotationMatrix` of an `XMMATRIX`'s upper 3×3, row-major.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn dx_quaternion_rotation_matrix(
    m0: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    m8: f64,
) -> i32 {
    report(dx::quaternion_rotation_matrix([
        m0, m1, m2, m3, m4, m5, m6, m7, m8,
    ]))
}

/// `XMMatrixRotationQuaternion(q)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_quaternion(x: f64, y: f64, z: f64, w: f64) -> i32 {
    report(dx::matrix_rotation_quaternion([x, y, z, w]))
}

/// `XMQuaternionRotationRollPitchYaw(pitch, yaw, roll)`.
#[wasm_bindgen]
pub fn dx_quaternion_rotation_roll_pitch_yaw(pitch: f64, yaw: f64, roll: f64) -> i32 {
    report(dx::quaternion_rotation_roll_pitch_yaw(pitch, yaw, roll))
}

/// `XMMatrixRotationRollPitchYaw(pitch, yaw, roll)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_roll_pitch_yaw(pitch: f64, yaw: f64, roll: f64) -> i32 {
    report(dx::matrix_rotation_roll_pitch_yaw(pitch, yaw, roll))
}

/// `XMQuaternionToAxisAngle(q)`: axis (3 numbers) then angle.
#[wasm_bindgen]
pub fn dx_quaternion_to_axis_angle(x: f64, y: f64, z: f64, w: f64) -> i32 {
    match dx::quaternion_to_axis_angle([x, y, z, w]) {
        Ok(aa) => {
            let [ax, ay, az] = aa.axis;
            write(&[ax, ay, az, aa.angle]);
            0
        }
        Err(e) => fail(e, None),
    }
}

/// `XMMatrixRotationAxis(axis, angle)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_axis(x: f64, y: f64, z: f64, angle: f64) -> i32 {
    report(dx::matrix_rotation_axis([x, y, z], angle))
}

/// `XMMatrixRotationX(angle)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_x(angle: f64) -> i32 {
    report(dx::matrix_rotation_x(angle))
}

/// `XMMatrixRotationY(angle)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_y(angle: f64) -> i32 {
    report(dx::matrix_rotation_y(angle))
}

/// `XMMatrixRotationZ(angle)`.
#[wasm_bindgen]
pub fn dx_matrix_rotation_z(angle: f64) -> i32 {
    report(dx::matrix_rotation_z(angle))
}
