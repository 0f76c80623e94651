//! Exports behind the façade's `Rotation` class and `analyzeMatrix`.
//!
//! A JavaScript `Rotation` holds the canonical unit quaternion `[x, y, z, w]`
//! these functions write to the output area; methods pass it back as the
//! arguments `x, y, z, w` (and a second rotation as `bx, by, bz, bw`).

use glam::DQuat;
use wasm_bindgen::prelude::*;

use super::object::{object, Value};
use super::{degrees_of, fail, plan, report, write};
use crate::lanes::to_scalar_last;
use crate::quaternion::canonical_unit_in_range;
use crate::random::{random_rotation as random, SplitMix64};
use crate::{align, axis_angle, euler, matrix, Rotation};

/// The rotation whose canonical quaternion is `[x, y, z, w]` (the façade
/// passes only quaternions these functions returned).
pub(crate) fn held(x: f64, y: f64, z: f64, w: f64) -> Rotation {
    Rotation::from_canonical(DQuat::from_xyzw(x, y, z, w))
}

/// Writes `r`'s canonical quaternion to the output area; status 0.
pub(crate) fn give(r: Rotation) -> i32 {
    write(&r.to_quaternion(false));
    0
}

/// A rotation's quaternion to the output area, or the refusal.
pub(crate) fn rotation(result: Result<Rotation, crate::Error>) -> i32 {
    report(result.map(|r| r.to_quaternion(false)))
}

/// Any non-zero finite quaternion `[x, y, z, w]` (`[w, x, y, z]` where
/// `scalar_first`: the arguments in the order given) → the canonical unit
/// quaternion of its rotation.
#[wasm_bindgen]
pub fn from_quaternion(a: f64, b: f64, c: f64, d: f64, scalar_first: bool) -> i32 {
    if let Some(q) = canonical_unit_in_range(to_scalar_last([a, b, c, d], scalar_first)) {
        write(&q);
        return 0;
    }
    rotation(Rotation::from_quaternion([a, b, c, d], scalar_first))
}

/// Angles in the order of sequence `seq` (a [`super::parse_sequence`]
/// code) → rotation.
#[wasm_bindgen]
pub fn from_euler(seq: u32, a: f64, b: f64, c: f64, degrees: bool) -> i32 {
    rotation(euler::from_euler_in(plan(seq), [a, b, c], degrees))
}

/// A row-major 3×3 matrix → rotation.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn from_matrix(
    m0: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    m8: f64,
    orthonormalize: bool,
) -> i32 {
    rotation(matrix::from_matrix(
        [m0, m1, m2, m3, m4, m5, m6, m7, m8],
        orthonormalize,
    ))
}

/// Axis and angle → rotation.
#[wasm_bindgen]
pub fn from_axis_angle(x: f64, y: f64, z: f64, angle: f64, degrees: bool) -> i32 {
    rotation(axis_angle::from_axis_angle_in([x, y, z], angle, degrees))
}

/// A rotation vector (axis × angle) → rotation.
#[wasm_bindgen]
pub fn from_rotation_vector(x: f64, y: f64, z: f64, degrees: bool) -> i32 {
    rotation(axis_angle::from_rotation_vector_in([x, y, z], degrees))
}

/// The smallest rotation taking the direction of `a` to that of `b` (see
/// [`align::from_unit_vectors`]).
#[wasm_bindgen]
pub fn from_unit_vectors(ax: f64, ay: f64, az: f64, bx: f64, by: f64, bz: f64) -> i32 {
    rotation(align::from_unit_vectors([ax, ay, az], [bx, by, bz]))
}

/// A uniform random rotation from the generator seeded with `seed` (a
/// whole number below 2^53, which the façade checks), to the output area.
#[wasm_bindgen]
pub fn random_rotation(seed: f64) {
    give(random(&mut SplitMix64::new(seed as u64)));
}

/// Euler angles in sequence `seq` to the output area; returns the
/// gimbal-lock flag (0 or 1).
#[wasm_bindgen]
pub fn to_euler(seq: u32, x: f64, y: f64, z: f64, w: f64, degrees: bool) -> i32 {
    // The core's `to_euler` of `held(x, y, z, w)`, with the plan looked up.
    let (angles, gimbal_lock) = euler::one_to_euler(plan(seq), [x, y, z, w]);
    write(&angles.map(|a| degrees_of(a, degrees)));
    i32::from(gimbal_lock)
}

/// The row-major matrix, 9 numbers, to the output area.
#[wasm_bindgen]
pub fn to_matrix(x: f64, y: f64, z: f64, w: f64) {
    write(&matrix::to_matrix(held(x, y, z, w)));
}

/// Axis (3 numbers) then angle, to the output area.
#[wasm_bindgen]
pub fn to_axis_angle(x: f64, y: f64, z: f64, w: f64, degrees: bool) {
    let aa = axis_angle::to_axis_angle(held(x, y, z, w));
    let [ax, ay, az] = aa.axis;
    write(&[ax, ay, az, degrees_of(aa.angle, degrees)]);
}

/// The rotation vector, 3 numbers, to the output area.
#[wasm_bindgen]
pub fn to_rotation_vector(x: f64, y: f64, z: f64, w: f64, degrees: bool) {
    write(&axis_angle::to_rotation_vector_in(held(x, y, z, w), degrees));
}

/// `a · b` (b applied first), to the output area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn multiply(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64) {
    give(held(x, y, z, w).multiply(held(bx, by, bz, bw)));
}

/// The inverse, to the output area.
#[wasm_bindgen]
pub fn inverse(x: f64, y: f64, z: f64, w: f64) {
    give(held(x, y, z, w).inverse());
}

/// The vector `v` rotated, 3 numbers, to the output area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn apply(x: f64, y: f64, z: f64, w: f64, vx: f64, vy: f64, vz: f64) -> i32 {
    report(held(x, y, z, w).apply([vx, vy, vz]))
}

/// The angle, in `[0, π]` radians (or degrees where `degrees`), of the
/// rotation from `a` to `b`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn angle_to(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64, degrees: bool) -> f64 {
    degrees_of(held(x, y, z, w).angle_to(held(bx, by, bz, bw)), degrees)
}

/// Slerp from `a` to `b` by `t`, to the output area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn slerp(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64, t: f64) -> i32 {
    match held(x, y, z, w).slerp(held(bx, by, bz, bw), t) {
        Ok(r) => give(r),
        Err(e) => fail(e, None),
    }
}

/// Whether `a` and `b` are within `tol` radians of each other.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn approx_eq(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64, tol: f64) -> bool {
    held(x, y, z, w).approx_eq(held(bx, by, bz, bw), tol)
}

/// The analysis of a row-major 3×3 matrix as `{ determinant,
/// orthonormalityError, distance }`, or `null` when the core refused it
/// (then see [`super::take_error`]).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn analyze_matrix(
    m0: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    m8: f64,
) -> JsValue {
    match matrix::analyze_matrix([m0, m1, m2, m3, m4, m5, m6, m7, m8]) {
        Ok(a) => object(&[
            ("determinant", Value::Number(a.determinant)),
            ("orthonormalityError", Value::Number(a.orthonormality_error)),
            ("distance", Value::Number(a.distance)),
            // The line the conversions draw, for a caller that explains a
            // refusal in its own words (the calculator does).
            ("tolerance", Value::Number(matrix::ORTHONORMALITY_TOLERANCE)),
        ]),
        Err(e) => {
            fail(e, None);
            JsValue::NULL
        }
    }
}
