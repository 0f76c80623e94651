//! The one error type of the pure core.
//!
//! Every variant is a bad *value* (the JavaScript binding reports it as a
//! `RangeError`), or a slice of the wrong length ([`Error::Length`]); bad
//! *types* cannot reach the core, which takes typed Rust arguments. Each
//! error names the parameter it concerns, so the message a user sees says
//! which argument to fix (the names are the JavaScript API's where the
//! two differ: `maxAngle`, `gimbalLock`, `out`).

use std::fmt;

/// Why a conversion refused its input. `param` is the argument's name as the
/// caller knows it (`"q"`, `"seq"`, `"angles"`, `"m"`, `"axis"`, ...).
///
/// `Copy`, and free of allocations (the caller has the text of a refused
/// sequence), so that refusing costs nothing and the wasm build needs no
/// heap for it. `#[non_exhaustive]`: new refusals are added as variants,
/// so a `match` on it needs a `_` arm.
///
/// # Examples
///
/// ```
/// use rotkit::{Error, Rotation};
/// match Rotation::from_quaternion([0.0; 4], false) {
///     Err(Error::ZeroNorm { param }) => assert_eq!(param, "q"),
///     Err(_) => unreachable!("another refusal"),
///     Ok(_) => unreachable!("the zero quaternion is no rotation"),
/// }
/// let e = Rotation::from_quaternion([f64::NAN, 0.0, 0.0, 1.0], false).unwrap_err();
/// assert_eq!(e, Error::NonFinite { param: "q" });
/// assert!(e.to_string().starts_with("q: every component must be finite"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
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
    /// A matrix printed by a tool (the convention finder's `expected`) is
    /// farther from orthonormal than rounding its entries to the decimals
    /// given can explain: `‖MᵀM − I‖_F` is `orthonormality_error`, above
    /// `tolerance` (the finder's bound for those decimals).
    NotRotationWithinRounding {
        param: &'static str,
        orthonormality_error: f64,
        tolerance: f64,
    },
    /// Two consecutive axes of a Davenport sequence are not orthogonal: the
    /// cosine of the angle between axis `first` and axis `first + 1`
    /// (counted from 1) exceeds
    /// [`crate::davenport::AXES_ORTHOGONALITY_TOLERANCE`] in magnitude.
    AxesNotOrthogonal {
        param: &'static str,
        first: usize,
        cosine: f64,
    },
    /// Item `index` of a list that must be finite and strictly increasing
    /// (keyframe times) is NaN, ±Infinity, or not greater than the item
    /// before it (`finite` says which).
    NotIncreasing {
        param: &'static str,
        index: usize,
        finite: bool,
    },
    /// An iteration diverged: a `RotationSpline`'s solve for its angular
    /// rates over keyframe times too unevenly spaced, where SciPy's
    /// diverges too.
    Diverged { param: &'static str },
    /// Fewer than `min` items were given (`len` of them).
    TooFew {
        param: &'static str,
        len: usize,
        min: usize,
    },
    /// `value` lies outside `[low, high]`, both inclusive (a time outside
    /// the keyframes' range).
    OutOfRange {
        param: &'static str,
        value: f64,
        low: f64,
        high: f64,
    },
    /// The text is not a coordinate frame (see [`crate::frame::Frame`]);
    /// `reason` says why.
    InvalidFrame {
        param: &'static str,
        reason: &'static str,
    },
    /// A tool's convention (a [`crate::presets::Preset`]) has no such
    /// thing: `missing` is `"Euler angles"` (glTF, SciPy) or
    /// `"quaternion"`.
    NotInPreset {
        param: &'static str,
        missing: &'static str,
    },
    /// The forward and up body axes of a look-at frame
    /// ([`crate::look::LookAxes`]) are not perpendicular: the same axis or
    /// opposite ones, which leave the roll about forward undefined.
    AxesNotPerpendicular { param: &'static str },
    /// A number that must be ≥ 0 (or +∞) is negative or NaN (a step angle).
    NotNonNegative { param: &'static str },
    /// A list that needs at least one item is empty.
    Empty { param: &'static str },
    /// A weight is negative or NaN (or, where no weight may be infinite,
    /// ±Infinity).
    InvalidWeight { param: &'static str },
    /// Every weight is zero: nothing is left to average or align.
    ZeroWeights { param: &'static str },
    /// More than one weight is +Infinity (`align_vectors` allows one: the
    /// pair it matches exactly).
    InfiniteWeights { param: &'static str },
    /// A power `t` of a rotation by `θ` with `|t|·θ` (`turn`, radians)
    /// beyond [`crate::rotation::POW_TURN_LIMIT`], where the rounding of
    /// `θ` alone, `|t|` times over, moves the result by a radian or more
    /// ([`crate::Rotation::pow`]).
    NoDigits { param: &'static str, turn: f64 },
}

impl Error {
    /// The name of the argument that was refused.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Error};
    /// let e = from_axis_angle([0.0; 3], 1.0).unwrap_err();
    /// assert_eq!(e, Error::ZeroAxis { param: "axis" });
    /// assert_eq!(e.param(), "axis");
    /// ```
    #[must_use]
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
            | Error::NotRotation { param, .. }
            | Error::NotRotationWithinRounding { param, .. }
            | Error::AxesNotOrthogonal { param, .. }
            | Error::NotIncreasing { param, .. }
            | Error::TooFew { param, .. }
            | Error::Diverged { param }
            | Error::OutOfRange { param, .. }
            | Error::InvalidFrame { param, .. }
            | Error::NotInPreset { param, .. }
            | Error::AxesNotPerpendicular { param }
            | Error::NotNonNegative { param }
            | Error::Empty { param }
            | Error::InvalidWeight { param }
            | Error::ZeroWeights { param }
            | Error::InfiniteWeights { param }
            | Error::NoDigits { param, .. } => param,
        }
    }
}

impl Error {
    /// The id of this refusal's message in [`MESSAGES`].
    #[doc(hidden)]
    #[must_use]
    pub fn message_id(&self) -> &'static str {
        match self {
            Error::NonFinite { .. } => "nonFinite",
            Error::Length { multiple: true, .. } => "lengthMultiple",
            Error::Length { .. } => "length",
            Error::Overflow { .. } => "overflow",
            Error::ZeroNorm { .. } => "zeroNorm",
            Error::ZeroAxis { .. } => "zeroAxis",
            Error::InvalidSequence { .. } => "invalidSequence",
            Error::NotRotation {
                positive_determinant: false,
                ..
            } => "notRotationDeterminant",
            Error::NotRotation { .. } => "notRotationOrthonormality",
            Error::NotRotationWithinRounding { .. } => "notRotationRounding",
            Error::AxesNotOrthogonal { .. } => "axesNotOrthogonal",
            Error::NotIncreasing { finite: false, .. } => "notFiniteItem",
            Error::NotIncreasing { .. } => "notIncreasing",
            Error::TooFew { .. } => "tooFew",
            Error::Diverged { .. } => "diverged",
            Error::OutOfRange { .. } => "outOfRange",
            Error::InvalidFrame { .. } => "invalidFrame",
            Error::NotInPreset { .. } => "notInPreset",
            Error::AxesNotPerpendicular { .. } => "axesNotPerpendicular",
            Error::NotNonNegative { .. } => "notNonNegative",
            Error::Empty { .. } => "empty",
            Error::InvalidWeight { .. } => "invalidWeight",
            Error::ZeroWeights { .. } => "zeroWeights",
            Error::InfiniteWeights { .. } => "infiniteWeights",
            Error::NoDigits { .. } => "noDigits",
        }
    }

    /// Whether only the toolkit's functions give this error (beyond
    /// conversion: look-at, alignment, means, keyframes, frames, presets),
    /// as their messages are marked in [`MESSAGES`].
    #[doc(hidden)]
    #[must_use]
    pub fn is_toolkit(&self) -> bool {
        !matches!(
            self,
            Error::NonFinite { .. }
                | Error::Length { .. }
                | Error::Overflow { .. }
                | Error::ZeroNorm { .. }
                | Error::ZeroAxis { .. }
                | Error::InvalidSequence { .. }
                | Error::NotRotation { .. }
        )
    }

    /// The named fields of this error's message template besides `param`
    /// and `subject`: the one place they are derived from the variant, for
    /// [`Error::message`] here and for the JavaScript binding, which fills
    /// the same templates.
    #[doc(hidden)]
    #[must_use]
    pub fn fields(&self) -> [Option<(&'static str, Field)>; 4] {
        use Field::{Count, Number, Text};
        match *self {
            Error::Length { len, expected, .. } => [
                Some(("len", Count(len))),
                Some(("expected", Count(expected))),
                None,
                None,
            ],
            Error::InvalidSequence { reason, .. } => [Some(("reason", Text(reason))), None, None, None],
            Error::NotRotation {
                determinant,
                orthonormality_error,
                positive_determinant,
                ..
            } => [
                Some((
                    "value",
                    Number(if positive_determinant {
                        orthonormality_error
                    } else {
                        determinant
                    }),
                )),
                Some(("tolerance", Number(crate::matrix::ORTHONORMALITY_TOLERANCE))),
                None,
                None,
            ],
            Error::NotRotationWithinRounding {
                orthonormality_error,
                tolerance,
                ..
            } => [
                Some(("value", Number(orthonormality_error))),
                Some(("tolerance", Number(tolerance))),
                None,
                None,
            ],
            Error::AxesNotOrthogonal { first, cosine, .. } => [
                Some(("first", Count(first))),
                Some(("second", Count(first.saturating_add(1)))),
                Some(("value", Number(cosine))),
                Some((
                    "tolerance",
                    Number(crate::davenport::AXES_ORTHOGONALITY_TOLERANCE),
                )),
            ],
            Error::NotIncreasing { index, .. } => [
                Some(("index", Count(index))),
                Some(("previous", Count(index.saturating_sub(1)))),
                None,
                None,
            ],
            Error::TooFew { len, min, .. } => [
                Some(("len", Count(len))),
                Some(("expected", Count(min))),
                None,
                None,
            ],
            Error::OutOfRange { value, low, high, .. } => [
                Some(("value", Number(value))),
                Some(("low", Number(low))),
                Some(("high", Number(high))),
                // How far out: where four digits show the value as the end
                // of the range (2.0000000000000004 as 2), this still shows
                // that, and how far, it is outside.
                Some(("by", Number(if value < low { low - value } else { value - high }))),
            ],
            Error::InvalidFrame { reason, .. } => [Some(("reason", Text(reason))), None, None, None],
            Error::NotInPreset { missing, .. } => [Some(("reason", Text(missing))), None, None, None],
            Error::NoDigits { turn, .. } => [Some(("value", Number(turn))), None, None, None],
            Error::NonFinite { .. }
            | Error::Overflow { .. }
            | Error::ZeroNorm { .. }
            | Error::ZeroAxis { .. }
            | Error::AxesNotPerpendicular { .. }
            | Error::NotNonNegative { .. }
            | Error::Empty { .. }
            | Error::InvalidWeight { .. }
            | Error::ZeroWeights { .. }
            | Error::InfiniteWeights { .. }
            | Error::Diverged { .. } => [None; 4],
        }
    }

    /// The message a user sees, with `subject` (the refused text of an
    /// Euler sequence, when the caller has it) quoted in it. Built from
    /// [`MESSAGES`] without Rust's formatting machinery, which would add
    /// about 6 KB to the wasm build.
    ///
    /// The message starts with the parameter's name; `Display` gives the same
    /// message without a subject.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// let e = EulerSequence::parse("seq", "XXY").unwrap_err();
    /// assert!(e.message(None).starts_with("seq: not an Euler sequence (two neighbouring axes are equal)"));
    /// assert!(e.message(Some("XXY")).starts_with("seq: 'XXY' is not an Euler sequence"));
    /// assert_eq!(e.to_string(), e.message(None));
    /// ```
    #[must_use]
    pub fn message(&self, subject: Option<&str>) -> String {
        let fields = self.fields();
        let numbers = shown_numbers(fields.map(|f| match f {
            Some((_, Field::Count(n))) => Some(n as f64),
            Some((_, Field::Number(x))) => Some(x),
            _ => None,
        }));
        let shown = std::array::from_fn::<String, 4, _>(|i| match fields[i] {
            Some((_, Field::Text(t))) => t.into(),
            _ => numbers[i].clone(),
        });
        let quoted = match (self, subject) {
            (Error::InvalidSequence { .. } | Error::InvalidFrame { .. }, Some(text)) => quote(text) + " is ",
            _ => String::new(),
        };
        fill(template(self.message_id()), &|name| match name {
            "param" => self.param(),
            "subject" => &quoted,
            _ => fields
                .iter()
                .position(|f| f.is_some_and(|(n, _)| n == name))
                .map_or("", |i| &shown[i]),
        })
    }
}

/// A field of a refusal's message (see [`Error::fields`]): a count or a
/// number (both shown as the façade shows numbers: whole ones below 2^53
/// in full, others to 4 significant digits), or a text.
#[derive(Debug, Clone, Copy, PartialEq)]
#[doc(hidden)]
pub enum Field {
    Count(usize),
    Number(f64),
    Text(&'static str),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(None))
    }
}

impl std::error::Error for Error {}

/// The JavaScript class a message is thrown as: a wrong type or shape is a
/// `TypeError`, a wrong value a `RangeError`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[doc(hidden)]
pub enum ErrorClass {
    TypeError,
    RangeError,
}

impl ErrorClass {
    /// The class's JavaScript name.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            ErrorClass::TypeError => "TypeError",
            ErrorClass::RangeError => "RangeError",
        }
    }
}

/// One message of rotkit's: an id, its class, and a template whose
/// `{name}` fields are filled in by [`fill`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[doc(hidden)]
pub struct Message {
    pub id: &'static str,
    pub class: ErrorClass,
    pub template: &'static str,
    /// Only the toolkit's functions give it: the conversions' wasm build
    /// (without the `toolkit` feature) leaves it out of its tables.
    pub toolkit: bool,
}

const fn range(id: &'static str, template: &'static str) -> Message {
    Message {
        id,
        class: ErrorClass::RangeError,
        template,
        toolkit: false,
    }
}

const fn type_error(id: &'static str, template: &'static str) -> Message {
    Message {
        id,
        class: ErrorClass::TypeError,
        template,
        toolkit: false,
    }
}

/// `m`, marked as the toolkit's ([`Message::toolkit`]).
const fn toolkit(m: Message) -> Message {
    Message { toolkit: true, ..m }
}

/// Every message rotkit shows, the only copy of their text: [`Error`]'s
/// (`Display` and [`Error::message`]) and those of the JavaScript layer,
/// which gets this table from the wasm and fills the same templates.
#[doc(hidden)]
pub const MESSAGES: &[Message] = &[
    // The core's refusals (one per [`Error::message_id`]).
    range("nonFinite", "{param}: every component must be finite (found NaN or ±Infinity)"),
    range("length", "{param}: length must be {expected}, got {len}"),
    range(
        "lengthMultiple",
        "{param}: length {len} is not a multiple of {expected}, the numbers per item",
    ),
    range("overflow", "{param}: the result does not fit in an f64 (it overflows)"),
    range("zeroNorm", "{param}: is zero (norm 0), which gives no direction and no rotation"),
    range(
        "zeroAxis",
        "{param}: the axis is zero but the angle is not; a rotation needs a direction",
    ),
    range(
        "invalidSequence",
        "{param}: {subject}not an Euler sequence ({reason}); use three of x, y, z with no two \
         neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase for extrinsic (e.g. 'xyz')",
    ),
    range(
        "notRotationDeterminant",
        "{param}: not a rotation: its determinant is {value} (a rotation has +1; a value <= 0 means a \
         reflection or a singular matrix, which no rotation can represent)",
    ),
    range(
        "notRotationOrthonormality",
        "{param}: not a rotation: ‖MᵀM − I‖ = {value} exceeds the tolerance {tolerance}; fromMatrix, convert \
         and Batch take its nearest rotation with { orthonormalize: true }",
    ),
    toolkit(range(
        "notRotationRounding",
        "{param}: not a rotation, even allowing for its rounding: ‖MᵀM − I‖ = {value} exceeds {tolerance}, the most \
         that rounding its entries to the decimals given can cause; check that the nine numbers are one printed \
         rotation matrix, and that the decimals say how many the tool printed",
    )),
    toolkit(range(
        "notIncreasing",
        "{param}: must be strictly increasing, but {param}[{index}] is not greater than {param}[{previous}]",
    )),
    toolkit(range("notFiniteItem", "{param}[{index}]: must be finite (found NaN or ±Infinity)")),
    toolkit(range("tooFew", "{param}: at least {expected} are needed, got {len}")),
    toolkit(range(
        "diverged",
        "{param}: the spline's angular rates diverged (its iteration, SciPy's, does for times spaced this \
         unevenly, a short gap beside a long one); space the keyframes more evenly",
    )),
    toolkit(range(
        "outOfRange",
        "{param}: {value} is {by} outside the range [{low}, {high}] of the keyframe times (both inclusive)",
    )),
    toolkit(range(
        "invalidFrame",
        "{param}: {subject}not a coordinate frame ({reason}); write where the frame's x, y and z axes point, \
         as three signed axes of a common reference (e.g. '+X-Z+Y') or three letters of F/B, L/R, U/D, N/S, E/W \
         (e.g. 'FLU', 'NED', 'RUB'), where F = +X, L = +Y, U = +Z, N = F, E = R",
    )),
    toolkit(range(
        "notInPreset",
        "{param}: this tool's convention has no {reason} (its preset leaves it out); use one that it has",
    )),
    toolkit(range("empty", "{param}: is empty; at least one item is needed")),
    toolkit(range(
        "invalidWeight",
        "{param}: every weight must be a number ≥ 0 (found a negative value or NaN, or an Infinity where none is allowed)",
    )),
    toolkit(range("zeroWeights", "{param}: every weight is zero, which leaves nothing to use")),
    toolkit(range(
        "infiniteWeights",
        "{param}: at most one weight may be Infinity (the one pair matched exactly), found more",
    )),
    range("batchItem", "{param} item {item}: {message}"),
    toolkit(range(
        "axesNotOrthogonal",
        "{param}: axes {first} and {second} must be orthogonal (consecutive axes of a Davenport sequence), \
         but the cosine of the angle between them is {value}, beyond the tolerance {tolerance}",
    )),
    toolkit(range(
        "axesNotPerpendicular",
        "{param}: the forward and up body axes must be perpendicular (these are the same axis or opposite \
         ones, which leave the roll about forward undefined)",
    )),
    toolkit(range("notNonNegative", "{param}: must be a number ≥ 0 or +Infinity (got a negative number or NaN)")),
    toolkit(range(
        "noDigits",
        "{param}: turns the rotation by |{param}|·θ = {value} rad, beyond 2^51 (2.3e15), where the rounding of θ alone, \
         |{param}| times over, moves the result by a radian or more: no digit of it would be right",
    )),
    // The JavaScript layer's checks of types, shapes and options.
    type_error("number", "{param} must be a number, got {got}"),
    type_error("list", "{param} must be an array or typed array of {n} numbers, got {got}"),
    type_error("count", "{param} must have {n} numbers, got {got}"),
    type_error("matrix", "{param} must be 9 numbers (row-major) or 3 rows of 3 numbers, got {got}"),
    type_error("directxMatrix", "{param} must be 16 numbers (an XMMATRIX, row-major) or 9 (its upper 3×3), got {got}"),
    type_error("unreadable", "{param} could not be read: {reason}"),
    type_error("typedArray", "{param} must be a Float64Array or Float32Array, got {got}"),
    type_error("outArray", "{param} must be an Array, Float64Array or Float32Array of {n} numbers, got {got}"),
    type_error(
        "memoryView",
        "{param} must not be a view on rotkit's wasm memory (a Batch's buffers): this call may grow that memory and detach it",
    ),
    type_error(
        "overlap",
        "{param} shares memory with {other}: the results written to one would overwrite the other's",
    ),
    type_error("unwritable", "{param} could not be written: {reason}"),
    type_error(
        "readOnly",
        "{param}[{index}] could not be written: it is read-only (a frozen array, an element with a getter and \
         no setter, or a hole in an array that cannot grow: a sealed one)",
    ),
    type_error(
        "detached",
        "{param}: its ArrayBuffer is detached or too short for it (transferred, resized, or a Batch view from before \
         the wasm memory grew: get the view again)",
    ),
    type_error("thrown", "what was thrown ({got}) has no readable message"),
    type_error(
        "intercepted",
        "{param}: a property a page defined on Object.prototype or Array.prototype (a setter, or a read-only value \
         for a name or index rotkit uses), or a Symbol.species or constructor on Float64Array or Uint8Array, could \
         take or change part of what the core gave back, so none of it is used",
    ),
    type_error("string", "{param} must be a string, got {got}"),
    type_error("options", "{param} must be an object of options ({keys}), got {got}"),
    type_error("unknownOption", "{param}: unknown option '{key}'; the options here are {keys}"),
    type_error(
        "unknownOptionNear",
        "{param}: unknown option '{key}'; did you mean '{near}'? (the options here are {keys})",
    ),
    type_error("optionType", "{param}.{key} must be {type}, got {got}"),
    range("optionValue", "{param}.{key}: {value} is not one of {choices}"),
    type_error("optionRequired", "{param}.{key} is required: one of {choices}"),
    type_error("optionSequence", "{param}.seq (or {param}.{key}) is required for Euler angles"),
    type_error("optionUnused", "{param}.{key} does nothing here: {why}"),
    type_error("instance", "{param} must be a {class}, got {got}"),
    type_error(
        "otherCopy",
        "{param} must be a {class} of this module, got another's ('rotkit' and 'rotkit/toolkit' do not mix: import \
         all from one)",
    ),
    type_error("freed", "{param}: this {class} was freed by free() and cannot be used any more"),
    type_error(
        "noConstructor",
        "Rotation has no public constructor: use Rotation.identity(), fromQuaternion, fromEuler, fromMatrix, \
         fromAxisAngle, fromRotationVector, fromUnitVectors or random",
    ),
    type_error("namespace", "{class} is a namespace of static functions, not a class to construct"),
    range("wholeNumber", "{param} must be a whole number from 0 to {max}, got {got}"),
    toolkit(type_error(
        "noSetConstructor",
        "Rotations has no public constructor: use Rotations.fromQuaternions, fromEuler, fromMatrices, \
         fromAxisAngles, fromRotationVectors, of, identity or random",
    )),
    toolkit(type_error(
        "noKeyframedConstructor",
        "Slerp and RotationSpline share an internal base class, which has no public constructor: use \
         new Slerp(times, rotations) or new RotationSpline(times, rotations, opts)",
    )),
    toolkit(type_error(
        "replacedBase",
        "{class} cannot be constructed: its base class was replaced (Object.setPrototypeOf), and rotkit hands its \
         keyframes and internals to no other",
    )),
    toolkit(range(
        "setCounts",
        "{param}: {got} {what} cannot pair with {length} rotations (the counts must be equal, or one of them 1)",
    )),
    toolkit(range("setSize", "{param}: {got} rotations, more than a set holds ({max})")),
    toolkit(type_error("rotationList", "{param} must be an array of Rotation, got {got}")),
    toolkit(range(
        "index",
        "{param}: {got} is not an index of these {length} rotations (a whole number from -{length} to {last})",
    )),
    toolkit(range("noIndex", "{param}: {got} is not an index: this set holds no rotations")),
    range("tolerance", "{param} must be a number ≥ 0, got {got}"),
    toolkit(range("finiteNonNegative", "{param} must be a finite number ≥ 0, got {got}")),
    range("memory", "{param}: not enough wasm memory for {bytes} bytes"),
    range(
        "resultMemory",
        "{param}: cannot allocate a result of {bytes} bytes; pass opts.out, or convert in parts",
    ),
    range("emptyBatch", "{param}: runOne needs a batch of capacity 1 or more, and this one has 0"),
    type_error(
        "held",
        "{param}: a call on it ran out of stack inside wasm and never returned, which holds its memory for good: \
         make a new one",
    ),
    toolkit(type_error(
        "timeList",
        "{param} must be an array of numbers, a Float64Array or a Float32Array, got {got}",
    )),
    toolkit(type_error(
        "timeOrList",
        "{param} must be a number, or an array of numbers, a Float64Array or a Float32Array, got {got}",
    )),
    toolkit(type_error("keyframes", "{param} must be a Rotations or an array of Rotation, got {got}")),
    toolkit(type_error("davenportAxes", "{param} must be 3 axes: 3 arrays of 3 numbers, or 9 numbers, got {got}")),
    toolkit(range(
        "davenportOrder",
        "{param}: {value} is not 'intrinsic' ('i': about the body's axes) or 'extrinsic' ('e': the fixed axes)",
    )),
    toolkit(range("unknownPreset", "{param}: {value} is not a preset id; the presets are {ids}")),
    toolkit(range(
        "unknownPresetNear",
        "{param}: {value} is not a preset id; did you mean '{near}'? (the presets are {ids})",
    )),
    toolkit(range(
        "frameNear",
        "{param}: {value} is not a coordinate frame ({reason}), nor a preset id; did you mean '{near}'?",
    )),
    toolkit(type_error(
        "vectorList",
        "{param} must be an array of 3-vectors or a Float64Array (or Float32Array) of 3 numbers per vector, got {got}",
    )),
    toolkit(type_error(
        "meanInput",
        "{param} must be a Rotations set, an array of Rotation or a Float64Array (or Float32Array) of quaternions, got {got}",
    )),
    toolkit(range("listMemory", "{param}: too long to copy ({bytes} bytes)")),
    toolkit(type_error(
        "expectedShape",
        "{param} must be { quaternion: [4 numbers], order?: 'xyzw' | 'wxyz' } or { matrix: 9 numbers or 3 rows }, got {got}",
    )),
];

/// The template of message `id` (empty for an unknown id).
#[doc(hidden)]
#[must_use]
pub fn template(id: &str) -> &'static str {
    MESSAGES.iter().find(|m| m.id == id).map_or("", |m| m.template)
}

/// `template` with each `{name}` replaced by `value(name)`. A brace not
/// followed by a name and `}` is kept as it is. (Written without slicing
/// that could panic: the wasm build has no panic path.)
#[doc(hidden)]
pub fn fill<'a>(template: &str, value: &dyn Fn(&str) -> &'a str) -> String {
    let mut out = String::with_capacity(template.len() + 32);
    let mut pieces = template.split('{');
    if let Some(first) = pieces.next() {
        out.push_str(first);
    }
    for piece in pieces {
        match piece.split_once('}') {
            Some((name, rest)) if !name.is_empty() && name.bytes().all(|b| b.is_ascii_alphanumeric()) => {
                out.push_str(value(name));
                out.push_str(rest);
            }
            _ => {
                out.push('{');
                out.push_str(piece);
            }
        }
    }
    out
}

/// `text` in single quotes as a message shows it: at most 24 characters,
/// then an ellipsis, so that a huge argument is not echoed whole.
#[doc(hidden)]
#[must_use]
pub fn quote(text: &str) -> String {
    const SHOWN: usize = 24;
    let mut out = String::from("'");
    let mut chars = text.chars();
    out.extend(chars.by_ref().take(SHOWN));
    if chars.next().is_some() {
        out.push('…');
    }
    out.push('\'');
    out
}

/// Appends the decimal digits of `n`.
pub(crate) fn push_uint(out: &mut String, n: u64) {
    let mut scale = 1;
    while n / scale >= 10 {
        scale *= 10;
    }
    while scale > 0 {
        out.push(char::from(b'0' + (n / scale % 10) as u8));
        scale /= 10;
    }
}

/// A number as a message shows it: a whole number below 2^53 in full
/// (a count, an index), any other to 4 significant digits, written as
/// JavaScript writes `Number(x.toPrecision(4))` (the façade fills the same
/// templates that way): plain from 1e-6 to below 1e21, else `1.234e-9`,
/// `5e+21`. Integer arithmetic only, no float formatting machinery.
pub(crate) fn short(x: f64) -> String {
    shown(x, |a| {
        let mut exp = a.log10().floor() as i32;
        // Scaled in two steps below 1e-290, where 10^(exp - 3) would underflow.
        let scaled = if exp < -290 {
            a * 1e300 / 10f64.powi(exp + 300 - 3)
        } else {
            a / 10f64.powi(exp - 3)
        };
        let mut digits = scaled.round() as u32;
        if digits >= 10_000 {
            digits = (digits + 5) / 10;
            exp += 1;
        }
        let mut d = String::new();
        push_uint(&mut d, u64::from(digits));
        (d, exp)
    })
}

/// A number in full, as JavaScript's `String(x)` writes it: the shortest
/// digits that read back as `x`, laid out as [`short`] lays them out. For
/// a number that four digits would show equal to another of its message
/// (a value just past its tolerance); it uses Rust's float formatting,
/// which only the Rust API's messages reach (the wasm build's are filled
/// by the façade).
pub(crate) fn full(x: f64) -> String {
    shown(x, |a| {
        let e = format!("{a:e}");
        let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
        (mantissa.replace('.', ""), exp.parse().unwrap_or(0))
    })
}

/// `x` as [`short`] and [`full`] write it, from `digits(|x|)`: the
/// significant digits of a finite, non-zero, non-whole `|x|` and the
/// decimal exponent of the first.
fn shown(x: f64, digits: impl Fn(f64) -> (String, i32)) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    let mut out = String::from(if x < 0.0 { "-" } else { "" });
    let a = x.abs();
    if x.fract() == 0.0 && a < 9_007_199_254_740_992.0 {
        push_uint(&mut out, a as u64);
        return out;
    }
    if a.is_infinite() || a == 0.0 {
        out.push_str(if a == 0.0 { "0" } else { "Infinity" });
        return out;
    }
    let (d, exp) = digits(a);
    let d = d.trim_end_matches('0');
    let d = if d.is_empty() { "0" } else { d };
    if (-6..21).contains(&exp) {
        if exp < 0 {
            out.push_str("0.");
            out.extend(std::iter::repeat_n('0', (-exp - 1) as usize));
            out.push_str(d);
        } else {
            let int_digits = exp as usize + 1;
            out.push_str(&d[..int_digits.min(d.len())]);
            out.extend(std::iter::repeat_n('0', int_digits.saturating_sub(d.len())));
            if d.len() > int_digits {
                out.push('.');
                out.push_str(&d[int_digits..]);
            }
        }
    } else {
        out.push_str(&d[..1]);
        if d.len() > 1 {
            out.push('.');
            out.push_str(&d[1..]);
        }
        out.push('e');
        out.push(if exp < 0 { '-' } else { '+' });
        push_uint(&mut out, u64::from(exp.unsigned_abs()));
    }
    out
}

/// The numbers (counts included) of a message as it shows them: each to 4
/// significant digits ([`short`]), except those that would then read the
/// same as another of different value (`‖MᵀM − I‖ = 0.01 exceeds the tolerance
/// 0.01`), which are shown in [`full`]. The façade's `shownFields`
/// follows the same rule.
pub(crate) fn shown_numbers<const N: usize>(values: [Option<f64>; N]) -> [String; N] {
    let brief = values.map(|v| v.map_or_else(String::new, short));
    std::array::from_fn(|i| match values[i] {
        Some(x) if (0..N).any(|j| j != i && values[j].is_some_and(|y| y != x) && brief[j] == brief[i]) => {
            full(x)
        }
        _ => brief[i].clone(),
    })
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
    use super::*;

    #[test]
    fn every_error_has_a_message_and_every_id_is_unique() {
        let errors = [
            Error::NonFinite { param: "q" },
            Error::Length {
                param: "input",
                len: 7,
                expected: 4,
                multiple: true,
            },
            Error::Length {
                param: "out",
                len: 3,
                expected: 9,
                multiple: false,
            },
            Error::Overflow { param: "v" },
            Error::ZeroNorm { param: "q" },
            Error::ZeroAxis { param: "axis" },
            Error::InvalidSequence {
                param: "seq",
                reason: "two neighbouring axes are equal",
            },
            Error::NotRotation {
                param: "m",
                determinant: -1.0,
                orthonormality_error: 2.0,
                positive_determinant: false,
            },
            Error::NotRotation {
                param: "m",
                determinant: 8.0,
                orthonormality_error: 3.0,
                positive_determinant: true,
            },
            Error::NotRotationWithinRounding {
                param: "expected",
                orthonormality_error: 0.44,
                tolerance: 0.3225,
            },
            Error::AxesNotOrthogonal {
                param: "axes",
                first: 1,
                cosine: -0.25,
            },
            Error::NotIncreasing {
                param: "times",
                index: 3,
                finite: true,
            },
            Error::NotIncreasing {
                param: "times",
                index: 0,
                finite: false,
            },
            Error::TooFew {
                param: "rotations",
                len: 1,
                min: 2,
            },
            Error::OutOfRange {
                param: "t",
                value: 2.5,
                low: 0.0,
                high: 2.0,
            },
            Error::InvalidFrame {
                param: "frame",
                reason: "length: it must be 3 letters or 3 signed axes",
            },
            Error::NotInPreset {
                param: "preset",
                missing: "Euler angles",
            },
            Error::AxesNotPerpendicular { param: "axes" },
            Error::NotNonNegative { param: "maxAngle" },
            Error::Empty { param: "a" },
            Error::InvalidWeight { param: "weights" },
            Error::ZeroWeights { param: "weights" },
            Error::InfiniteWeights { param: "weights" },
            Error::NoDigits {
                param: "t",
                turn: 3.1415926535897932e16,
            },
        ];
        for e in &errors {
            let m = MESSAGES.iter().find(|m| m.id == e.message_id()).unwrap();
            assert_eq!(
                m.toolkit,
                e.is_toolkit(),
                "{} is the toolkit's in MESSAGES and in is_toolkit",
                m.id
            );
        }
        let texts: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
        assert_eq!(
            texts,
            [
                "q: every component must be finite (found NaN or ±Infinity)",
                "input: length 7 is not a multiple of 4, the numbers per item",
                "out: length must be 9, got 3",
                "v: the result does not fit in an f64 (it overflows)",
                "q: is zero (norm 0), which gives no direction and no rotation",
                "axis: the axis is zero but the angle is not; a rotation needs a direction",
                "seq: not an Euler sequence (two neighbouring axes are equal); use three of x, y, z with no two \
                 neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase for extrinsic (e.g. 'xyz')",
                "m: not a rotation: its determinant is -1 (a rotation has +1; a value <= 0 means a reflection or a \
                 singular matrix, which no rotation can represent)",
                "m: not a rotation: ‖MᵀM − I‖ = 3 exceeds the tolerance 0.01; fromMatrix, convert and Batch take \
                 its nearest rotation with { orthonormalize: true }",
                "expected: not a rotation, even allowing for its rounding: ‖MᵀM − I‖ = 0.44 exceeds 0.3225, the \
                 most that rounding its entries to the decimals given can cause; check that the nine numbers are \
                 one printed rotation matrix, and that the decimals say how many the tool printed",
                "axes: axes 1 and 2 must be orthogonal (consecutive axes of a Davenport sequence), but the cosine \
                 of the angle between them is -0.25, beyond the tolerance 1e-7",
                "times: must be strictly increasing, but times[3] is not greater than times[2]",
                "times[0]: must be finite (found NaN or ±Infinity)",
                "rotations: at least 2 are needed, got 1",
                "t: 2.5 is 0.5 outside the range [0, 2] of the keyframe times (both inclusive)",
                "frame: not a coordinate frame (length: it must be 3 letters or 3 signed axes); write where the \
                 frame's x, y and z axes point, as three signed axes of a common reference (e.g. '+X-Z+Y') or three \
                 letters of F/B, L/R, U/D, N/S, E/W (e.g. 'FLU', 'NED', 'RUB'), where F = +X, L = +Y, U = +Z, N = F, \
                 E = R",
                "preset: this tool's convention has no Euler angles (its preset leaves it out); use one that it has",
                "axes: the forward and up body axes must be perpendicular (these are the same axis or opposite \
                 ones, which leave the roll about forward undefined)",
                "maxAngle: must be a number ≥ 0 or +Infinity (got a negative number or NaN)",
                "a: is empty; at least one item is needed",
                "weights: every weight must be a number ≥ 0 (found a negative value or NaN, or an Infinity where none \
                 is allowed)",
                "weights: every weight is zero, which leaves nothing to use",
                "weights: at most one weight may be Infinity (the one pair matched exactly), found more",
                "t: turns the rotation by |t|·θ = 31420000000000000 rad, beyond 2^51 (2.3e15), where the rounding of θ \
                 alone, |t| times over, moves the result by a radian or more: no digit of it would be right",
            ]
        );
        assert!(errors[6]
            .message(Some("ZYY"))
            .starts_with("seq: 'ZYY' is not an Euler sequence"));
        let frame = errors
            .iter()
            .find(|e| matches!(e, Error::InvalidFrame { .. }))
            .unwrap();
        assert!(frame
            .message(Some("FLUB"))
            .starts_with("frame: 'FLUB' is not a coordinate frame"));
        for (i, m) in MESSAGES.iter().enumerate() {
            assert!(MESSAGES[..i].iter().all(|o| o.id != m.id), "{} twice", m.id);
        }
    }

    #[test]
    fn fill_and_quote() {
        let value = |name: &str| if name == "a" { "1" } else { "?" };
        assert_eq!(fill("{a} and {b}, { x } {", &value), "1 and ?, { x } {");
        assert_eq!(quote("ZYX"), "'ZYX'");
        assert_eq!(quote(&"x".repeat(1_000_000)), format!("'{}…'", "x".repeat(24)));
    }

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
            (123456.0, "123456"),
            (123456.5, "123500"),
            (9_007_199_254_740_991.0, "9007199254740991"),
            (9_007_199_254_740_992.0, "9007000000000000"),
            (-4096.0, "-4096"),
            (0.00012345, "0.0001235"),
            (0.0000012345, "0.000001235"),
            (1.5e-7, "1.5e-7"),
            (1e-20, "1e-20"),
            (1.2345e20, "123500000000000000000"),
            (1e21, "1e+21"),
            (-2.5e300, "-2.5e+300"),
            (9.99999, "10"),
            (f64::INFINITY, "Infinity"),
            (f64::NAN, "NaN"),
            (1.5e-300, "1.5e-300"),
            (1e-310, "1e-310"),
        ] {
            assert_eq!(short(x), s, "{x}");
        }
    }

    #[test]
    fn full_numbers_read_as_javascript_writes_them() {
        for (x, s) in [
            (0.010000099999999979, "0.010000099999999979"),
            (1.0000000000000002, "1.0000000000000002"),
            (-2.5e-7, "-2.5e-7"),
            (1.2345678901234566e25, "1.2345678901234566e+25"),
            (123456789.125, "123456789.125"),
            (1e21, "1e+21"),
            (0.000001, "0.000001"),
            (5e-324, "5e-324"),
            (4.0, "4"),
        ] {
            assert_eq!(full(x), s, "{x:e}");
        }
    }

    #[test]
    fn a_value_that_would_read_as_its_bound_is_shown_in_full() {
        let e = Error::NotRotation {
            param: "m",
            determinant: 1.0,
            orthonormality_error: 0.010000099999999979,
            positive_determinant: true,
        };
        assert!(
            e.to_string()
                .contains("= 0.010000099999999979 exceeds the tolerance 0.01;"),
            "{e}"
        );
        let e = Error::OutOfRange {
            param: "t",
            value: 1.0000000000000002,
            low: 0.0,
            high: 1.0,
        };
        assert_eq!(
            e.to_string(),
            "t: 1.0000000000000002 is 2.22e-16 outside the range [0, 1] of the keyframe times (both inclusive)"
        );
        assert_eq!(
            shown_numbers([Some(0.0100003), None, Some(0.01), Some(3.0)]),
            ["0.0100003", "", "0.01", "3"]
        );
    }
}
