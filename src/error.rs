//! The one error type of the pure core.
//!
//! Every variant is a bad *value* (the JavaScript binding reports it as a
//! `RangeError`); bad *types* and lengths cannot reach the core, which takes
//! typed Rust arguments. Each error names the parameter it concerns, so the
//! message a user sees says which argument to fix.

use std::fmt;

/// Why a conversion refused its input. `param` is the argument's name as the
/// caller knows it (`"q"`, `"seq"`, `"angles"`, `"m"`, `"axis"`, ...).
///
/// `Copy`, and free of allocations (the caller has the text of a refused
/// sequence), so that refusing costs nothing and the wasm build needs no
/// heap for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Error {
    /// A component is NaN or ±Infinity.
    NonFinite { param: &'static str },
    /// A flat array has the wrong length: not a whole number of items of
    /// `expected` numbers (`multiple`), or not exactly `expected` long.
    Length {
        param: &'static str,
        len: usize,
        expected: usize,
        multiple: bool,
    },
    /// Finite input whose result does not fit in an f64 (a rotation vector
    /// longer than 1.8e308 rad, a vector near f64::MAX rotated, a product of
    /// huge quaternions).
    Overflow { param: &'static str },
    /// A quaternion (or vector that must be normalized) is zero.
    ZeroNorm { param: &'static str },
    /// An axis of zero length was given with a non-zero angle.
    ZeroAxis { param: &'static str },
    /// The text is not one of the 24 Euler sequences; `reason` says why.
    InvalidSequence {
        param: &'static str,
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
        let mut copy = *self;
        copy.param_mut()
    }

    /// The same refusal about another parameter: a batch function reports
    /// the single-rotation function's error under its own argument's name.
    pub(crate) fn renamed(mut self, name: &'static str) -> Error {
        *self.param_mut() = name;
        self
    }

    fn param_mut(&mut self) -> &mut &'static str {
        match self {
            Error::NonFinite { param }
            | Error::Overflow { param }
            | Error::Length { param, .. }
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
            Error::Length {
                param,
                len,
                expected,
                multiple,
            } => {
                if *multiple {
                    write!(
                        f,
                        "{param}: length {len} is not a multiple of {expected}, the numbers per item"
                    )
                } else {
                    write!(f, "{param}: length must be {expected}, got {len}")
                }
            }
            Error::Overflow { param } => {
                write!(f, "{param}: the result does not fit in an f64 (it overflows)")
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
            Error::InvalidSequence { param, reason } => write!(
                f,
                "{param}: not an Euler sequence ({reason}); use three of x, y, z with no \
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

/// A number as a reader wants it in a message, to 4 significant digits:
/// plain where that is short, `1.234e-9` where it is very large or small.
/// Written with integer formatting only, because Rust's float formatting
/// adds about 15 KB to the wasm build.
pub(crate) fn short(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    let mut out = String::from(if x < 0.0 { "-" } else { "" });
    let a = x.abs();
    if a.is_infinite() || a == 0.0 {
        out.push_str(if a == 0.0 { "0" } else { "Infinity" });
        return out;
    }
    let mut exp = a.log10().floor() as i32;
    let mut digits = (a / 10f64.powi(exp - 3)).round() as u32;
    if digits >= 10_000 {
        digits = (digits + 5) / 10;
        exp += 1;
    }
    // The four significant digits, most significant first.
    let d =
        [digits / 1000, digits / 100 % 10, digits / 10 % 10, digits % 10].map(|v| char::from(b'0' + v as u8));
    let significant = d.iter().rposition(|c| *c != '0').unwrap_or(0) + 1;
    if (-4..6).contains(&exp) {
        if exp < 0 {
            out.push_str("0.");
            out.extend(std::iter::repeat_n('0', (-exp - 1) as usize));
            out.extend(&d[..significant]);
        } else {
            let int_digits = exp as usize + 1;
            out.extend(d.iter().take(int_digits));
            out.extend(std::iter::repeat_n('0', int_digits.saturating_sub(4)));
            if significant > int_digits {
                out.push('.');
                out.extend(&d[int_digits..significant]);
            }
        }
    } else {
        out.push(d[0]);
        if significant > 1 {
            out.push('.');
            out.extend(&d[1..significant]);
        }
        out.push('e');
        out.push_str(&exp.to_string());
    }
    out
}

/// Checks that every value is finite, naming `param` if not.
pub(crate) fn ensure_finite(param: &'static str, values: &[f64]) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { param })
    }
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn short_numbers() {
        for (x, s) in [
            (0.0, "0"),
            (-1.0, "-1"),
            (2.0, "2"),
            (3.0, "3"),
            (0.01, "0.01"),
            (0.999956, "1"),
            (0.99956, "0.9996"),
            (1234.5678, "1235"),
            (123456.0, "123500"),
            (0.00012345, "0.0001235"),
            (1e-20, "1e-20"),
            (-2.5e300, "-2.5e300"),
            (9.99999, "10"),
            (f64::INFINITY, "Infinity"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(short(x), s, "{x}");
        }
    }
}
