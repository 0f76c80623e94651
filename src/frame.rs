//! Coordinate frames as axis strings, and the same rotation expressed in
//! another tool's axes.
//!
//! A [`Frame`] says, for its x, y and z axes in turn, which direction of one
//! common *reference basis* each points along. Two spellings are read:
//!
//! - **signed axes** of the reference basis: `"+X+Y+Z"`, `"+X-Z+Y"`,
//!   `"-Y+X+Z"` (the frame's x points along reference +X, its y along −Z,
//!   its z along +Y, in the second);
//! - **direction letters**: `"FLU"`, `"RUB"`, `"NED"`, `"ENU"`, `"RDF"`, …
//!   with F/B (forward/back), L/R (left/right), U/D (up/down), and the
//!   compass N/S/E/W.
//!
//! ## The embedding of the letters
//! The letters are placed in the reference basis as ROS REP 103's body
//! frame FLU: **F = +X, L = +Y, U = +Z** (so B = −X, R = −Y, D = −Z), and the
//! compass as **N ≡ F, E ≡ R, S ≡ B, W ≡ L** (north ahead, east to the
//! right: "NED" is the aircraft body frame "FRD", "ENU" is
//! `"-Y+X+Z"`).
//!
//! Why this choice does not matter: write each frame's axes as the columns
//! of a signed permutation matrix `A` (frame coordinates → reference
//! coordinates). The matrix that takes coordinates in frame `a` to
//! coordinates in frame `b` is `P = Bᵀ A`. Another embedding is an
//! orthogonal `Q` applied to every frame (`A → QA`, `B → QB`), and
//! `(QB)ᵀ(QA) = Bᵀ QᵀQ A = Bᵀ A`: [`change_frame`] and
//! [`change_frame_vector`] give the same results for any embedding, as long
//! as both frames are written in the same one (do not mix a frame written
//! for "north = forward" with one written for "east = forward").
//!
//! ## Text rules
//! Exactly 3 letters or 6 characters (sign, axis, three times). Letters and
//! axis names are read without regard to case (`"flu"`, `"+x-z+y"` are
//! accepted); the sign must be `+` or `-` (ASCII). No whitespace is
//! accepted anywhere: trim before parsing. The two spellings do not mix.
//!
//! # Examples
//!
//! ```
//! use rotkit::frame::{change_frame_vector, Frame};
//! let flu: Frame = "FLU".parse().unwrap();
//! let unity: Frame = "RUF".parse().unwrap(); // x right, y up, z forward
//! assert!(flu.is_right_handed() && !unity.is_right_handed());
//! // One metre forward and two to the left, in Unity's axes:
//! assert_eq!(change_frame_vector([1.0, 2.0, 0.0], flu, unity), Ok([-2.0, 0.0, 1.0]));
//! ```

use std::str::FromStr;

use glam::DQuat;

use crate::error::{ensure_finite, Error};
use crate::rotation::Rotation;

/// A right- or left-handed orthonormal frame whose axes lie along the
/// reference axes: a signed permutation. See the [module docs](self) for
/// the text it is read from.
///
/// # Examples
///
/// ```
/// use rotkit::frame::Frame;
/// let ned = Frame::parse("frame", "NED").unwrap();
/// assert_eq!(ned.name(), "+X-Y-Z");
/// assert!(ned.is_right_handed());
/// assert_eq!(Frame::REFERENCE, Frame::parse("frame", "FLU").unwrap());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Frame {
    /// For the frame's x, y, z: the reference axis (0 = X, 1 = Y, 2 = Z).
    axes: [u8; 3],
    /// For the frame's x, y, z: whether it points along the negative axis.
    negative: [bool; 3],
}

/// The reasons [`Error::InvalidFrame`] gives, each a fixed text.
const LENGTH: &str = "length: it must be 3 letters or 3 signed axes";
const WHITESPACE: &str = "whitespace: trim the text first";
const UNKNOWN_LETTER: &str = "unknown letter: the letters are F/B, L/R, U/D, N/S, E/W";
const BAD_SIGN: &str = "bad sign: each axis needs + or - before it";
const UNKNOWN_AXIS: &str = "unknown axis: after each sign comes X, Y or Z";
const MISSING: [&str; 3] = [
    "repeated axis: two point along one line and none along X (F/B, N/S)",
    "repeated axis: two point along one line and none along Y (L/R, W/E)",
    "repeated axis: two point along one line and none along Z (U/D)",
];

/// A letter's reference direction: (axis, negative).
const fn letter(b: u8) -> Option<(u8, bool)> {
    match b.to_ascii_uppercase() {
        b'F' | b'N' => Some((0, false)),
        b'B' | b'S' => Some((0, true)),
        b'L' | b'W' => Some((1, false)),
        b'R' | b'E' => Some((1, true)),
        b'U' => Some((2, false)),
        b'D' => Some((2, true)),
        _ => None,
    }
}

impl Frame {
    /// The reference frame itself, `"+X+Y+Z"` (= `"FLU"`).
    pub const REFERENCE: Frame = Frame {
        axes: [0, 1, 2],
        negative: [false; 3],
    };

    /// Reads a frame such as `"FLU"`, `"NED"` or `"+X-Z+Y"` (the rules are
    /// in the [module docs](self)); `param` names the argument in the
    /// error. A `const fn`, so tables of frames are checked when compiled.
    ///
    /// # Errors
    /// [`Error::InvalidFrame`] naming `param`, with the reason: `length`,
    /// `whitespace`, `unknown letter`, `bad sign`, `unknown axis`, or
    /// `repeated axis` (which also says which axis is then missing), as in
    /// `"+X+X+Z"`, `"FFU"`, `"NSU"`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// let ned = Frame::parse("frame", "NED").unwrap();
    /// assert_eq!(ned, Frame::parse("frame", "+x-y-z").unwrap());
    /// let e = Frame::parse("frame", "NSU").unwrap_err();
    /// assert!(e.to_string().contains("repeated axis"));
    /// ```
    pub const fn parse(param: &'static str, text: &str) -> Result<Frame, Error> {
        const fn invalid(param: &'static str, reason: &'static str) -> Error {
            Error::InvalidFrame { param, reason }
        }
        let bytes = text.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            if bytes[i].is_ascii_whitespace() {
                return Err(invalid(param, WHITESPACE));
            }
            i += 1;
        }
        let mut axes = [0u8; 3];
        let mut negative = [false; 3];
        match bytes.len() {
            3 => {
                let mut k = 0;
                while k < 3 {
                    match letter(bytes[k]) {
                        Some((axis, neg)) => {
                            axes[k] = axis;
                            negative[k] = neg;
                        }
                        None => return Err(invalid(param, UNKNOWN_LETTER)),
                    }
                    k += 1;
                }
            }
            6 => {
                let mut k = 0;
                while k < 3 {
                    negative[k] = match bytes[2 * k] {
                        b'+' => false,
                        b'-' => true,
                        _ => return Err(invalid(param, BAD_SIGN)),
                    };
                    axes[k] = match bytes[2 * k + 1].to_ascii_uppercase() {
                        b'X' => 0,
                        b'Y' => 1,
                        b'Z' => 2,
                        _ => return Err(invalid(param, UNKNOWN_AXIS)),
                    };
                    k += 1;
                }
            }
            _ => return Err(invalid(param, LENGTH)),
        }
        let mut seen = [false; 3];
        let mut k = 0;
        while k < 3 {
            seen[axes[k] as usize] = true;
            k += 1;
        }
        let mut axis = 0;
        while axis < 3 {
            if !seen[axis] {
                return Err(invalid(param, MISSING[axis]));
            }
            axis += 1;
        }
        Ok(Frame { axes, negative })
    }

    /// For the frame's x, y, z axes: the reference direction each points
    /// along, as `±1` (X), `±2` (Y), `±3` (Z).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// assert_eq!(Frame::parse("f", "RUB").unwrap().signed_axes(), [-2, 3, -1]);
    /// ```
    #[must_use]
    pub const fn signed_axes(self) -> [i8; 3] {
        let mut out = [0i8; 3];
        let mut k = 0;
        while k < 3 {
            let a = self.axes[k] as i8 + 1;
            out[k] = if self.negative[k] { -a } else { a };
            k += 1;
        }
        out
    }

    /// The frame's axes as columns in the reference basis: 9 numbers
    /// row-major, each 0 or ±1 (the matrix taking this frame's coordinates
    /// to the reference's).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// // RUB: x = right (−Y), y = up (+Z), z = back (−X), as columns.
    /// let m = Frame::parse("f", "RUB").unwrap().matrix();
    /// assert_eq!(m, [0.0, 0.0, -1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn matrix(self) -> [f64; 9] {
        let mut m = [0.0; 9];
        for k in 0..3 {
            m[3 * self.axes[k] as usize + k] = self.sign(k);
        }
        m
    }

    /// `+1` for a right-handed frame (x × y = z), `−1` for a left-handed
    /// one: the determinant of [`Frame::matrix`].
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// assert_eq!(Frame::parse("f", "RUB").unwrap().determinant(), 1.0);
    /// assert_eq!(Frame::parse("f", "RUF").unwrap().determinant(), -1.0);
    /// ```
    #[must_use]
    pub const fn determinant(self) -> f64 {
        // The parity of the permutation: one transposition flips it.
        let [a, b, c] = self.axes;
        let mut odd = (a > b) as u8 + (a > c) as u8 + (b > c) as u8;
        let mut k = 0;
        while k < 3 {
            odd += self.negative[k] as u8;
            k += 1;
        }
        if odd % 2 == 0 {
            1.0
        } else {
            -1.0
        }
    }

    /// Whether x × y = z (`"FLU"`, `"NED"`, `"ENU"`, `"RUB"`, `"RDF"`), as
    /// opposed to x × y = −z (`"RUF"`, Unity's and DirectX's; `"FRU"`,
    /// Unreal's).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// assert!(Frame::parse("f", "ENU").unwrap().is_right_handed());
    /// assert!(!Frame::parse("f", "FRU").unwrap().is_right_handed());
    /// ```
    #[must_use]
    pub const fn is_right_handed(self) -> bool {
        self.determinant() > 0.0
    }

    /// The frame in signed-axis spelling, `"+X-Z+Y"`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::frame::Frame;
    /// assert_eq!(Frame::parse("f", "FLU").unwrap().name(), "+X+Y+Z");
    /// assert_eq!(Frame::parse("f", "RDF").unwrap().name(), "-Y-Z+X");
    /// ```
    #[must_use]
    pub fn name(self) -> String {
        let mut s = String::with_capacity(6);
        for k in 0..3 {
            s.push(if self.negative[k] { '-' } else { '+' });
            s.push(char::from(b'X' + self.axes[k]));
        }
        s
    }

    fn sign(self, k: usize) -> f64 {
        if self.negative[k] {
            -1.0
        } else {
            1.0
        }
    }
}

impl FromStr for Frame {
    type Err = Error;
    /// [`Frame::parse`] naming the argument `"frame"`.
    fn from_str(s: &str) -> Result<Self, Error> {
        Frame::parse("frame", s)
    }
}

/// The change of coordinates `P` from `from` to `to`, as, for each of
/// `to`'s axes, the `from` axis it reads and the sign: `(P v)[j] =
/// sign[j] · v[source[j]]`. Every entry of `P` is 0 or ±1, so applying it
/// is exact.
#[derive(Clone, Copy)]
struct Change {
    source: [usize; 3],
    sign: [f64; 3],
    det: f64,
}

fn change(from: Frame, to: Frame) -> Change {
    let mut source = [0; 3];
    let mut sign = [1.0; 3];
    for j in 0..3 {
        // P = Bᵀ A: row j of P is to's axis j read in from's axes; the only
        // non-zero entry is the from axis on the same reference line.
        let i = from.axes.iter().position(|&a| a == to.axes[j]).unwrap_or(0);
        source[j] = i;
        sign[j] = from.sign(i) * to.sign(j);
    }
    Change {
        source,
        sign,
        det: from.determinant() * to.determinant(),
    }
}

impl Change {
    fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        // `% 3`: every source is below 3 already; saying so lets the
        // compiler drop the bounds check, a panic path in wasm.
        std::array::from_fn(|j| self.sign[j] * v[self.source[j] % 3])
    }
}

/// The same physical rotation expressed in `to`'s coordinates: with `P` the
/// matrix taking `from` coordinates to `to` coordinates, the matrix of the
/// result is `P R Pᵀ`.
///
/// For an orientation (a body's attitude, `v_world = R v_body`) that
/// writes the body and the world in the same frame, `from`, and gives the
/// attitude with both in `to`. A convention whose world and bodies have
/// different axes — REP 103 (ENU world, FLU bodies), aerospace (NED world,
/// FRD body) — needs more than one frame change: with `P_b` the change of
/// the body's axes and `P_w` the world's, the attitude is `P_w R P_bᵀ =
/// (P_w P_bᵀ) · change_frame(R, body_from, body_to)`, the world's own turn
/// composed on the left. mavros's NED/FRD → ENU/FLU is `Rz(+90°) ·
/// change_frame(R, NED, FLU)`: NED and FRD are one frame in these letters
/// (N ≡ F), and ENU's x, east, is a quarter turn about up from north. (One
/// `change_frame(R, NED, ENU)` turns the body's axes too, FRD to RFU.)
///
/// Between frames of the same handedness (`det P = +1`) the axis is carried
/// over, `axis' = P·axis`. Between frames of opposite handedness `P` is a
/// reflection and the rotation's sense flips: `axis' = det(P)·P·axis =
/// −P·axis`, same angle — the turn that looked counter-clockwise about the
/// axis in a right-handed frame has, written in left-handed coordinates,
/// the same numbers as a clockwise one.
///
/// Computed on the quaternion: `w` is kept and `(x, y, z)` shuffled and
/// sign-flipped by `det(P)·P`, so the result is exact (no rounding), and
/// `change_frame(change_frame(r, a, b), b, a) == r` bit for bit.
///
/// # Examples
///
/// ```
/// use rotkit::frame::{change_frame, Frame};
/// use rotkit::Rotation;
/// let (flu, unity): (Frame, Frame) = ("FLU".parse().unwrap(), "RUF".parse().unwrap());
/// // 90° to the left about up (a right-handed +90° about ROS z):
/// let s = 0.5f64.sqrt();
/// let left = Rotation::from_quaternion([0.0, 0.0, s, s], false).unwrap();
/// // In Unity's axes: about y (up) by −90°, Unity's "turn left".
/// let q = change_frame(left, flu, unity).to_quaternion(false);
/// assert_eq!(q, [0.0, -s, 0.0, s]);
///
/// // Aerospace (NED world, FRD body) to REP 103 (ENU world, FLU body): an
/// // aircraft heading 30° east of north heads 60° north of east.
/// let ned: Frame = "NED".parse().unwrap();
/// let heading = rotkit::from_euler("ZYX".parse().unwrap(), [30f64.to_radians(), 0.0, 0.0]).unwrap();
/// let up = rotkit::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let enu = up.multiply(change_frame(heading, ned, flu));
/// let yaw = rotkit::to_euler(enu, "ZYX".parse().unwrap()).angles[0];
/// assert!((yaw - 60f64.to_radians()).abs() < 1e-15);
/// ```
#[must_use]
pub fn change_frame(r: Rotation, from: Frame, to: Frame) -> Rotation {
    let c = change(from, to);
    let q = r.quat();
    let [x, y, z] = c.apply([q.x, q.y, q.z]).map(|v| c.det * v);
    Rotation::from_unit(DQuat::from_xyzw(x, y, z, q.w))
}

/// The coordinates in `to` of the vector whose coordinates in `from` are
/// `v`: `P v`, exact (a shuffle and sign flips).
///
/// # Errors
/// [`Error::NonFinite`] naming `v` for a NaN or infinite component, as
/// [`change_frame_vectors`] refuses one.
///
/// # Examples
///
/// ```
/// use rotkit::frame::{change_frame_vector, Frame};
/// let (ned, enu): (Frame, Frame) = ("NED".parse().unwrap(), "ENU".parse().unwrap());
/// // 1 north, 2 east, 3 down is 2 east, 1 north, −3 up.
/// assert_eq!(change_frame_vector([1.0, 2.0, 3.0], ned, enu), Ok([2.0, 1.0, -3.0]));
/// assert!(change_frame_vector([f64::NAN, 0.0, 0.0], ned, enu).is_err());
/// ```
pub fn change_frame_vector(v: [f64; 3], from: Frame, to: Frame) -> Result<[f64; 3], Error> {
    ensure_finite("v", &v)?;
    Ok(change(from, to).apply(v))
}

/// Checks a flat batch: `input` whole items of `stride`, `out` as long.
fn check_batch(input: &[f64], out: &[f64], stride: usize, param: &'static str) -> Result<(), Error> {
    if input.len() % stride != 0 {
        return Err(Error::Length {
            param,
            len: input.len(),
            expected: stride,
            multiple: true,
        });
    }
    if out.len() != input.len() {
        return Err(Error::Length {
            param: "out",
            len: out.len(),
            expected: input.len(),
            multiple: false,
        });
    }
    ensure_finite(param, input)
}

/// [`change_frame`] over a flat batch of quaternions, 4 numbers each,
/// `[x, y, z, w]` or with `scalar_first` `[w, x, y, z]`, written to `out`
/// in the same layout.
///
/// The quaternions are transformed as they are — not normalized, sign
/// kept — by the exact map `(v, w) → (det(P)·P·v, w)`, so a unit input
/// gives a unit output with the same bits, and a non-canonical one stays
/// non-canonical (`q` and `−q` are one rotation either way). A zero
/// quaternion, which is no rotation, is refused as everywhere else. Nothing
/// is written when an error is returned.
///
/// # Errors
/// [`Error::Length`] naming `q` (not a multiple of 4) or `out` (not as long
/// as `q`); [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `q`.
///
/// # Examples
///
/// ```
/// use rotkit::frame::{change_frame_quaternions, Frame};
/// let (flu, unity): (Frame, Frame) = ("FLU".parse().unwrap(), "RUF".parse().unwrap());
/// let mut out = [0.0; 4];
/// change_frame_quaternions(&[0.0, 0.0, 0.6, 0.8], false, flu, unity, &mut out).unwrap();
/// assert_eq!(out, [0.0, -0.6, 0.0, 0.8]);
/// ```
pub fn change_frame_quaternions(
    q: &[f64],
    scalar_first: bool,
    from: Frame,
    to: Frame,
    out: &mut [f64],
) -> Result<(), Error> {
    check_batch(q, out, 4, "q")?;
    if q.chunks_exact(4).any(|item| item.iter().all(|v| *v == 0.0)) {
        return Err(Error::ZeroNorm { param: "q" });
    }
    let c = change(from, to);
    let (v0, w_at) = if scalar_first { (1, 0) } else { (0, 3) };
    for (src, dst) in q.chunks_exact(4).zip(out.chunks_exact_mut(4)) {
        let v = c.apply([src[v0], src[v0 + 1], src[v0 + 2]]);
        dst[w_at] = src[w_at];
        for (k, value) in v.iter().enumerate() {
            dst[v0 + k] = c.det * value;
        }
    }
    Ok(())
}

/// [`change_frame_vector`] over a flat batch of vectors, 3 numbers each,
/// written to `out`. Nothing is written when an error is returned.
///
/// # Errors
/// [`Error::Length`] naming `v` (not a multiple of 3) or `out` (not as long
/// as `v`); [`Error::NonFinite`] naming `v`.
///
/// # Examples
///
/// ```
/// use rotkit::frame::{change_frame_vectors, Frame};
/// let (flu, rdf): (Frame, Frame) = ("FLU".parse().unwrap(), "RDF".parse().unwrap());
/// let mut out = [0.0; 6];
/// change_frame_vectors(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0], flu, rdf, &mut out).unwrap();
/// assert_eq!(out, [0.0, 0.0, 1.0, -1.0, 0.0, 0.0]); // forward is camera z, left is −x
/// ```
pub fn change_frame_vectors(v: &[f64], from: Frame, to: Frame, out: &mut [f64]) -> Result<(), Error> {
    check_batch(v, out, 3, "v")?;
    let c = change(from, to);
    for (src, dst) in v.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
        dst.copy_from_slice(&c.apply([src[0], src[1], src[2]]));
    }
    Ok(())
}
