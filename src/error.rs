//! The one error type of the pure core.
//!
//! Every variant is a bad *value* (the JavaScript binding reports it as a
//! `RangeError`); bad *types* and lengths cannot reach the core, which takes
//! typed Rust arguments. Each error names the parameter it concerns, so the
//! message a user sees says which argument to fix.

use std::fmt;

/// Why a conversion refused its input. `param` is the argument's name as the
/// caller knows it (`"q"`, `"seq"`, `"angles"`, `"m"`, `"axis"`, ...).
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A component is NaN or ±Infinity.
    NonFinite { param: &'static str },
    /// A quaternion (or vector that must be normalized) is zero.
    ZeroNorm { param: &'static str },
    /// An axis of zero length was given with a non-zero angle.
    ZeroAxis { param: &'static str },
    /// The text is not one of the 24 Euler sequences; `reason` says why.
    InvalidSequence {
        param: &'static str,
        seq: String,
        reason: &'static str,
    },
    /// The matrix is not a rotation: a reflection or singular matrix
    /// (`determinant <= 0`), or farther from a rotation than
    /// [`crate::matrix::ORTHONORMALITY_TOLERANCE`] allows.
    NotRotation {
        param: &'static str,
        determinant: f64,
        orthonormality_error: f64,
        /// The determinant's sign, decided on the matrix scaled to unit
        /// largest entry (`determinant` itself may round to 0 or ±∞).
        positive_determinant: bool,
    },
}

impl Error {
    /// The name of the argument that was refused.
    pub fn param(&self) -> &'static str {
        match self {
            Error::NonFinite { param }
            | Error::ZeroNorm { param }
            | Error::ZeroAxis { param }
            | Error::InvalidSequence { param, .. }
            | Error::NotRotation { param, .. } => param,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { param } => {
                write!(
                    f,
                    "{param}: every component must be finite (found NaN or ±Infinity)"
                )
            }
            Error::ZeroNorm { param } => {
                write!(
                    f,
                    "{param}: is zero (norm 0), which gives no direction and no rotation"
                )
            }
            Error::ZeroAxis { param } => write!(
                f,
                "{param}: the axis is zero but the angle is not; a rotation needs a direction"
            ),
            Error::InvalidSequence { param, seq, reason } => write!(
                f,
                "{param}: {seq:?} is not an Euler sequence ({reason}); use three of x, y, z with no \
                 two neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase \
                 for extrinsic (e.g. 'xyz')"
            ),
            Error::NotRotation {
                param,
                determinant,
                orthonormality_error,
                positive_determinant,
            } => {
                if !positive_determinant {
                    write!(
                        f,
                        "{param}: not a rotation: its determinant is {} (a rotation has +1; \
                         a value <= 0 means a reflection or a singular matrix, which no rotation can represent)",
                        short(*determinant)
                    )
                } else {
                    write!(
                        f,
                        "{param}: not a rotation: ‖MᵀM − I‖ = {} exceeds the tolerance {}; \
                         pass {{ orthonormalize: true }} to use the nearest rotation",
                        short(*orthonormality_error),
                        short(crate::matrix::ORTHONORMALITY_TOLERANCE)
                    )
                }
            }
        }
    }
}

impl std::error::Error for Error {}

/// A number as a reader wants it in a message: plain where that is short,
/// exponent notation where it is very large or small.
fn short(x: f64) -> String {
    if x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
        format!("{}", (x * 1e6).round() / 1e6)
    } else {
        format!("{x:.3e}")
    }
}

/// Checks that every value is finite, naming `param` if not.
pub(crate) fn ensure_finite(param: &'static str, values: &[f64]) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { param })
    }
}
