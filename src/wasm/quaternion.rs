//! Exports behind the façade's `Quaternion` class: general quaternions
//! `[x, y, z, w]` as the arguments `x, y, z, w` (a second one as
//! `bx, by, bz, bw`), quaternion results to the output area, number
//! results returned.

use wasm_bindgen::prelude::*;

use super::{fail, report};
use crate::error::{ensure_finite, Error};
use crate::Quaternion;

/// Results of the algebra can overflow f64 (`1e308 + 1e308`); that is an
/// error naming the operation rather than an infinite quaternion.
fn finite(q: Quaternion, op: &'static str) -> i32 {
    let values = q.to_array(false);
    if values.iter().all(|c| c.is_finite()) {
        report(Ok(values))
    } else {
        fail(Error::Overflow { param: op }, None)
    }
}

fn quaternion(x: f64, y: f64, z: f64, w: f64) -> Quaternion {
    Quaternion::new(x, y, z, w)
}

/// Checks that the components are finite, naming the first that is not
/// (`x`, `y`, `z`, `w`, or `a` for all four read from an array).
#[wasm_bindgen]
pub fn quaternion_check(x: f64, y: f64, z: f64, w: f64, from_array: bool) -> i32 {
    let names = if from_array {
        ["a"; 4]
    } else {
        ["x", "y", "z", "w"]
    };
    for (name, c) in names.into_iter().zip([x, y, z, w]) {
        if let Err(e) = ensure_finite(name, &[c]) {
            return fail(e, None);
        }
    }
    0
}

/// `a + b`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn quaternion_add(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64) -> i32 {
    finite(quaternion(x, y, z, w) + quaternion(bx, by, bz, bw), "add")
}

/// `a − b`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn quaternion_sub(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64) -> i32 {
    finite(quaternion(x, y, z, w) - quaternion(bx, by, bz, bw), "sub")
}

/// The Hamilton product `a · b`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn quaternion_mul(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64) -> i32 {
    finite(quaternion(x, y, z, w) * quaternion(bx, by, bz, bw), "mul")
}

/// `a · s` for the number `s`.
#[wasm_bindgen]
pub fn quaternion_scale(x: f64, y: f64, z: f64, w: f64, s: f64) -> i32 {
    match ensure_finite("s", &[s]) {
        Ok(()) => finite(quaternion(x, y, z, w) * s, "scale"),
        Err(e) => fail(e, None),
    }
}

/// `a⁻¹ = a* / |a|²`.
#[wasm_bindgen]
pub fn quaternion_inverse(x: f64, y: f64, z: f64, w: f64) -> i32 {
    // Named as the other operations' refusals are (`mul`, `exp`): the
    // quaternion is the method's `this`, no parameter.
    match quaternion(x, y, z, w).inverse("inverse") {
        Ok(r) => finite(r, "inverse"),
        Err(e) => fail(e, None),
    }
}

/// `|a|`, or NaN where it overflows (then see [`super::take_error`]).
#[wasm_bindgen]
pub fn quaternion_norm(x: f64, y: f64, z: f64, w: f64) -> f64 {
    let n = quaternion(x, y, z, w).norm();
    if n.is_finite() {
        n
    } else {
        fail(Error::Overflow { param: "norm" }, None);
        f64::NAN
    }
}

/// `a / |a|`.
#[wasm_bindgen]
pub fn quaternion_normalize(x: f64, y: f64, z: f64, w: f64) -> i32 {
    // Named as `inverse` is: the quaternion is the method's `this`.
    report(
        quaternion(x, y, z, w)
            .normalize("normalize")
            .map(|q| q.to_array(false)),
    )
}

/// The 4D dot product `a · b`, or NaN where it overflows.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn quaternion_dot(x: f64, y: f64, z: f64, w: f64, bx: f64, by: f64, bz: f64, bw: f64) -> f64 {
    let d = quaternion(x, y, z, w).dot(quaternion(bx, by, bz, bw));
    if d.is_finite() {
        d
    } else {
        fail(Error::Overflow { param: "dot" }, None);
        f64::NAN
    }
}

/// The quaternion exponential.
#[wasm_bindgen]
pub fn quaternion_exp(x: f64, y: f64, z: f64, w: f64) -> i32 {
    report(quaternion(x, y, z, w).exp("exp").map(|q| q.to_array(false)))
}

/// The quaternion logarithm.
#[wasm_bindgen]
pub fn quaternion_log(x: f64, y: f64, z: f64, w: f64) -> i32 {
    report(quaternion(x, y, z, w).log("log").map(|q| q.to_array(false)))
}
