//! Exports behind JavaScript's `directx` namespace (see [`crate::directx`]
//! for the conventions). Inputs from scratch slot 0, results to slot 0:
//! quaternions 4 numbers, `XMMATRIX` results 16, `quaternionToAxisAngle`
//! axis then angle.

use super::{read, report, write};
use crate::directx as dx;

/// Which DirectXMath function [`rk_directx`] runs and what it reads.
#[derive(Clone, Copy)]
enum Function {
    /// q1 in slots 0–3, q2 in 4–7.
    QuaternionMultiply,
    /// The upper 3×3 of an `XMMATRIX`, row-major, in slots 0–8.
    QuaternionRotationMatrix,
    /// q in slots 0–3.
    MatrixRotationQuaternion,
    /// pitch, yaw, roll in slots 0–2.
    QuaternionRotationRollPitchYaw,
    MatrixRotationRollPitchYaw,
    /// q in slots 0–3.
    QuaternionToAxisAngle,
    /// Axis in slots 0–2, angle in 3.
    MatrixRotationAxis,
    /// The angle in slot 0.
    MatrixRotationX,
    MatrixRotationY,
    MatrixRotationZ,
}

const FUNCTIONS: [Function; 10] = [
    Function::QuaternionMultiply,
    Function::QuaternionRotationMatrix,
    Function::MatrixRotationQuaternion,
    Function::QuaternionRotationRollPitchYaw,
    Function::MatrixRotationRollPitchYaw,
    Function::QuaternionToAxisAngle,
    Function::MatrixRotationAxis,
    Function::MatrixRotationX,
    Function::MatrixRotationY,
    Function::MatrixRotationZ,
];

/// Runs DirectXMath function number `f` (the order of the JavaScript
/// layer's table, which is [`Function`]'s).
#[no_mangle]
pub extern "C" fn rk_directx(f: u32) -> i32 {
    let Some(&f) = FUNCTIONS.get(f as usize) else {
        return super::fail_internal("rk_directx: unknown function");
    };
    let [a, b, c, d] = read::<4>(0);
    match f {
        Function::QuaternionMultiply => report(dx::quaternion_multiply(read(0), read(4))),
        Function::QuaternionRotationMatrix => report(dx::quaternion_rotation_matrix(read(0))),
        Function::MatrixRotationQuaternion => report(dx::matrix_rotation_quaternion(read(0))),
        Function::QuaternionRotationRollPitchYaw => report(dx::quaternion_rotation_roll_pitch_yaw(a, b, c)),
        Function::MatrixRotationRollPitchYaw => report(dx::matrix_rotation_roll_pitch_yaw(a, b, c)),
        Function::QuaternionToAxisAngle => match dx::quaternion_to_axis_angle(read(0)) {
            Ok(aa) => {
                let [x, y, z] = aa.axis;
                write(&[x, y, z, aa.angle]);
                0
            }
            Err(e) => super::fail(&e, None),
        },
        Function::MatrixRotationAxis => report(dx::matrix_rotation_axis([a, b, c], d)),
        Function::MatrixRotationX => report(dx::matrix_rotation_x(a)),
        Function::MatrixRotationY => report(dx::matrix_rotation_y(a)),
        Function::MatrixRotationZ => report(dx::matrix_rotation_z(a)),
    }
}
