//! Exports behind JavaScript's `Rotation` class and `analyzeMatrix`.
//!
//! A JavaScript `Rotation` holds the canonical unit quaternion `[x, y, z, w]`
//! these functions return; methods pass it back in scratch slots 0–3 (and
//! a second rotation in 4–7). Flags are 0 or 1.

use glam::DQuat;

use super::{degrees_of, fail, radians, read, report, scratch, sequence, write};
use crate::{
    analyze_matrix, from_axis_angle, from_euler, from_matrix, from_rotation_vector, to_axis_angle, to_euler,
    to_matrix, to_rotation_vector, Rotation,
};

/// The rotation whose canonical quaternion is in slots `at..at + 4` (the
/// JavaScript layer passes only quaternions these functions returned).
fn rotation_at(at: usize) -> Rotation {
    let [x, y, z, w] = read::<4>(at);
    Rotation::from_canonical(DQuat::from_xyzw(x, y, z, w))
}

/// Writes `r`'s canonical quaternion to slots 0–3; status 0.
fn give(r: Rotation) -> i32 {
    write(&r.to_quaternion(false));
    0
}

/// Any non-zero finite quaternion in slots 0–3 (`[w, x, y, z]` where
/// `scalar_first`) → its rotation.
#[no_mangle]
pub extern "C" fn rk_from_quaternion(scalar_first: u32) -> i32 {
    report(Rotation::from_quaternion(read(0), scalar_first != 0).map(|r| r.to_quaternion(false)))
}

/// Angles in slots 0–2, in the order of sequence `seq` → rotation.
#[no_mangle]
pub extern "C" fn rk_from_euler(seq: u32, degrees: u32) -> i32 {
    let angles = read::<3>(0).map(|a| radians(a, degrees));
    report(from_euler(sequence(seq), angles).map(|r| r.to_quaternion(false)))
}

/// A row-major 3×3 matrix in slots 0–8 → rotation.
#[no_mangle]
pub extern "C" fn rk_from_matrix(orthonormalize: u32) -> i32 {
    report(from_matrix(read(0), orthonormalize != 0).map(|r| r.to_quaternion(false)))
}

/// Axis in slots 0–2, angle in slot 3 → rotation.
#[no_mangle]
pub extern "C" fn rk_from_axis_angle(degrees: u32) -> i32 {
    let [x, y, z, angle] = read::<4>(0);
    report(from_axis_angle([x, y, z], radians(angle, degrees)).map(|r| r.to_quaternion(false)))
}

/// A rotation vector in slots 0–2 → rotation.
#[no_mangle]
pub extern "C" fn rk_from_rotation_vector(degrees: u32) -> i32 {
    let v = read::<3>(0).map(|c| radians(c, degrees));
    report(from_rotation_vector(v).map(|r| r.to_quaternion(false)))
}

/// Euler angles of the rotation in slots 0–3, written to slots 0–2;
/// returns the gimbal-lock flag.
#[no_mangle]
pub extern "C" fn rk_to_euler(seq: u32, degrees: u32) -> i32 {
    let e = to_euler(rotation_at(0), sequence(seq));
    write(&e.angles.map(|a| degrees_of(a, degrees)));
    i32::from(e.gimbal_lock)
}

/// The row-major matrix of the rotation in slots 0–3, to slots 0–8.
#[no_mangle]
pub extern "C" fn rk_to_matrix() -> i32 {
    write(&to_matrix(rotation_at(0)));
    0
}

/// Axis (slots 0–2) and angle (slot 3) of the rotation in slots 0–3.
#[no_mangle]
pub extern "C" fn rk_to_axis_angle(degrees: u32) -> i32 {
    let aa = to_axis_angle(rotation_at(0));
    let [x, y, z] = aa.axis;
    write(&[x, y, z, degrees_of(aa.angle, degrees)]);
    0
}

/// The rotation vector of the rotation in slots 0–3, to slots 0–2.
#[no_mangle]
pub extern "C" fn rk_to_rotation_vector(degrees: u32) -> i32 {
    write(&to_rotation_vector(rotation_at(0)).map(|c| degrees_of(c, degrees)));
    0
}

/// `a · b` for `a` in slots 0–3 and `b` in 4–7.
#[no_mangle]
pub extern "C" fn rk_multiply() -> i32 {
    give(rotation_at(0).multiply(rotation_at(4)))
}

/// The inverse of the rotation in slots 0–3.
#[no_mangle]
pub extern "C" fn rk_inverse() -> i32 {
    give(rotation_at(0).inverse())
}

/// The rotation in slots 0–3 applied to the vector in 4–6, to slots 0–2.
#[no_mangle]
pub extern "C" fn rk_apply() -> i32 {
    let v = read::<3>(4);
    report(rotation_at(0).apply(v))
}

/// The angle from the rotation in slots 0–3 to the one in 4–7, to slot 0.
#[no_mangle]
pub extern "C" fn rk_angle_to() -> i32 {
    scratch()[0] = rotation_at(0).angle_to(rotation_at(4));
    0
}

/// Slerp from slots 0–3 to 4–7 by `t`.
#[no_mangle]
pub extern "C" fn rk_slerp(t: f64) -> i32 {
    match rotation_at(0).slerp(rotation_at(4), t) {
        Ok(r) => give(r),
        Err(e) => fail(&e, None),
    }
}

/// Whether slots 0–3 and 4–7 are within `tol` radians: 1 or 0.
#[no_mangle]
pub extern "C" fn rk_equals(tol: f64) -> i32 {
    i32::from(rotation_at(0).approx_eq(rotation_at(4), tol))
}

/// Determinant, orthonormality error and distance to the nearest rotation
/// of the row-major matrix in slots 0–8, to slots 0–2.
#[no_mangle]
pub extern "C" fn rk_analyze_matrix() -> i32 {
    report(analyze_matrix(read(0)).map(|a| [a.determinant, a.orthonormality_error, a.distance]))
}
