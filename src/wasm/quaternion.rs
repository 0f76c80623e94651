//! Exports behind JavaScript's `Quaternion` class: general quaternions
//! `[x, y, z, w]` in scratch slots 0–3 (a second one in 4–7), results to
//! slots 0–3 (or slot 0 for a number).

use super::{fail, fail_internal, read, report, scratch};
use crate::error::{ensure_finite, Error};
use crate::{Quaternion, Rotation};

/// What [`rk_quaternion`] computes.
#[derive(Clone, Copy)]
enum Op {
    /// Checks that `x, y, z, w` are finite, naming the one that is not.
    New,
    /// Checks that the four components of the array `a` are finite.
    FromArray,
    Add,
    Sub,
    Mul,
    /// Times the number given as `s`.
    Scale,
    Inverse,
    Norm,
    Normalize,
    Dot,
    Exp,
    Log,
    /// The canonical unit quaternion of its rotation.
    ToRotation,
}

const OPS: [Op; 13] = [
    Op::New,
    Op::FromArray,
    Op::Add,
    Op::Sub,
    Op::Mul,
    Op::Scale,
    Op::Inverse,
    Op::Norm,
    Op::Normalize,
    Op::Dot,
    Op::Exp,
    Op::Log,
    Op::ToRotation,
];

/// Results of the algebra can overflow f64 (`1e308 + 1e308`); that is an
/// error rather than an infinite quaternion.
fn finite<const N: usize>(values: [f64; N], op: &'static str) -> Result<[f64; N], Error> {
    if values.iter().all(|c| c.is_finite()) {
        Ok(values)
    } else {
        Err(Error::Overflow { param: op })
    }
}

fn quaternion_at(at: usize) -> Quaternion {
    Quaternion::from_array(read(at), false)
}

/// Runs operation `op` (the order of the JavaScript layer's table, which
/// is [`Op`]'s) on the quaternion in slots 0–3, the second operand in 4–7
/// and the number `s`.
#[no_mangle]
pub extern "C" fn rk_quaternion(op: u32, s: f64) -> i32 {
    let Some(&op) = OPS.get(op as usize) else {
        return fail_internal("rk_quaternion: unknown operation");
    };
    let (a, b) = (quaternion_at(0), quaternion_at(4));
    let q = |r: Quaternion| r.to_array(false);
    match op {
        Op::New => {
            for (i, name) in ["x", "y", "z", "w"].into_iter().enumerate() {
                if let Err(e) = ensure_finite(name, &scratch()[i..i + 1]) {
                    return fail(&e, None);
                }
            }
            0
        }
        Op::FromArray => report(ensure_finite("a", &q(a)).map(|()| q(a))),
        Op::Add => report(finite(q(a + b), "add")),
        Op::Sub => report(finite(q(a - b), "sub")),
        Op::Mul => report(finite(q(a * b), "mul")),
        Op::Scale => report(ensure_finite("s", &[s]).and_then(|()| finite(q(a * s), "scale"))),
        Op::Inverse => report(a.inverse("q").and_then(|r| finite(q(r), "inverse"))),
        Op::Norm => report(finite([a.norm()], "norm")),
        Op::Normalize => report(a.normalize("q").map(q)),
        Op::Dot => report(finite([a.dot(b)], "dot")),
        Op::Exp => report(finite(q(a.exp()), "exp")),
        Op::Log => report(a.log("q").map(q)),
        Op::ToRotation => report(Rotation::from_quaternion(q(a), false).map(|r| r.to_quaternion(false))),
    }
}
