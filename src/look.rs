//! Orienting things: the rotation that makes a body look along a direction
//! with a given up ([`look_at`]), and a bounded step from one rotation
//! towards another ([`rotate_towards`]).
//!
//! A body's own frame says which of its axes is "forward" and which is
//! "up" ([`LookAxes`]); conventions differ between tools, and the named
//! constants say which tool uses which.

use glam::DQuat;

use crate::align::{cross_direction, from_unit_vectors};
use crate::error::Error;
use crate::kernels;
use crate::matrix::from_matrix;
use crate::quaternion::normalize_n;
use crate::rotation::{relative, Rotation};

/// A coordinate axis of the body frame with a sign: `PlusZ` is `[0, 0, 1]`,
/// `MinusZ` is `[0, 0, −1]`.
///
/// # Examples
///
/// ```
/// use rotkit::look::SignedAxis;
/// assert_eq!(SignedAxis::MinusY.vector(), [0.0, -1.0, 0.0]);
/// assert_eq!((SignedAxis::MinusY.index(), SignedAxis::MinusY.sign()), (1, -1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignedAxis {
    PlusX,
    MinusX,
    PlusY,
    MinusY,
    PlusZ,
    MinusZ,
}

impl SignedAxis {
    /// The coordinate index: 0 for x, 1 for y, 2 for z.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::SignedAxis;
    /// assert_eq!(SignedAxis::PlusX.index(), 0);
    /// assert_eq!(SignedAxis::MinusZ.index(), 2);
    /// ```
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            SignedAxis::PlusX | SignedAxis::MinusX => 0,
            SignedAxis::PlusY | SignedAxis::MinusY => 1,
            SignedAxis::PlusZ | SignedAxis::MinusZ => 2,
        }
    }

    /// `1.0` for the `Plus` axes, `−1.0` for the `Minus` ones.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::SignedAxis;
    /// assert_eq!(SignedAxis::PlusY.sign(), 1.0);
    /// assert_eq!(SignedAxis::MinusY.sign(), -1.0);
    /// ```
    #[must_use]
    pub const fn sign(self) -> f64 {
        match self {
            SignedAxis::PlusX | SignedAxis::PlusY | SignedAxis::PlusZ => 1.0,
            _ => -1.0,
        }
    }

    /// The unit vector along the axis.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::SignedAxis;
    /// assert_eq!(SignedAxis::PlusZ.vector(), [0.0, 0.0, 1.0]);
    /// assert_eq!(SignedAxis::MinusX.vector(), [-1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub const fn vector(self) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.index()] = self.sign();
        v
    }
}

/// Which body axis [`look_at`] points along the look direction (`forward`)
/// and which it turns towards the up direction (`up`). They must be
/// perpendicular (different coordinate axes); the third body axis follows
/// from the right-handed frame (`forward × up`). Made by [`LookAxes::new`]
/// (or one of the constants), so never two along one axis.
///
/// # Examples
///
/// ```
/// use rotkit::look::{look_at, LookAxes, SignedAxis};
/// assert_eq!(LookAxes::default(), LookAxes::OBJECT);
/// assert_eq!((LookAxes::CAMERA.forward(), LookAxes::CAMERA.up()), (SignedAxis::MinusZ, SignedAxis::PlusY));
/// // A camera looking down −z with +y up is not turned at all.
/// let r = look_at([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], LookAxes::CAMERA).unwrap();
/// assert_eq!(r.to_quaternion(false), [0.0, 0.0, 0.0, 1.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LookAxes {
    forward: SignedAxis,
    up: SignedAxis,
}

impl Default for LookAxes {
    /// [`LookAxes::OBJECT`].
    fn default() -> Self {
        LookAxes::OBJECT
    }
}

impl LookAxes {
    /// +Z forward, +Y up: three.js `Object3D.lookAt` for every object that
    /// is not a camera or light (it turns the object's local +Z towards the
    /// target, `Matrix4.lookAt(target, position, up)`), and the forward
    /// of a glTF asset ("glTF defines +Y as up, +Z as forward, and -X as
    /// right; the front of a glTF asset faces +Z", glTF 2.0 §3.4). The
    /// default.
    pub const OBJECT: LookAxes = LookAxes {
        forward: SignedAxis::PlusZ,
        up: SignedAxis::PlusY,
    };

    /// −Z forward, +Y up: cameras of three.js (`Object3D.lookAt` on a
    /// camera or light is `Matrix4.lookAt(position, target, up)`, whose +Z
    /// column is `eye − target`), of glTF ("the lens looks towards the
    /// local −Z axis, and the top of the camera is aligned with the local
    /// +Y axis", glTF 2.0 §3.10 Cameras) and of OpenGL's `gluLookAt`
    /// (whose view matrix is the inverse of this rotation).
    pub const CAMERA: LookAxes = LookAxes {
        forward: SignedAxis::MinusZ,
        up: SignedAxis::PlusY,
    };

    /// +X forward, +Z up: ROS body frames (REP 103, "x forward, y left,
    /// z up").
    pub const ROS: LookAxes = LookAxes {
        forward: SignedAxis::PlusX,
        up: SignedAxis::PlusZ,
    };

    /// +Z forward, +Y up: Unity's `Quaternion.LookRotation(forward,
    /// upwards)`. Unity's world is left-handed (x right, y up, z forward),
    /// but its cross product and quaternion ↔ matrix formulas are the same
    /// component formulas as right-handed ones, so for the same numbers
    /// in (Unity's `(x, y, z)` components) `LookRotation` gives the same
    /// quaternion numbers `(x, y, z, w)` as this constant does: the
    /// numbers agree, only their drawing differs (a positive angle turns
    /// clockwise seen from the tip of the axis in Unity). What does *not*
    /// carry over is data: a vector or quaternion taken from Unity into a
    /// right-handed frame must be converted first (for example mirroring
    /// z: vectors `(x, y, −z)`, quaternions `(−x, −y, z, w)`), and then
    /// the look rotation is that of the converted vectors. Numerically the
    /// same as [`LookAxes::OBJECT`].
    pub const UNITY: LookAxes = LookAxes {
        forward: SignedAxis::PlusZ,
        up: SignedAxis::PlusY,
    };

    /// The axes, checked.
    ///
    /// # Errors
    /// [`Error::AxesNotPerpendicular`] naming `axes` when `forward` and
    /// `up` are the same coordinate axis (equal or opposite).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::{LookAxes, SignedAxis};
    /// assert_eq!(LookAxes::new(SignedAxis::PlusX, SignedAxis::PlusZ), Ok(LookAxes::ROS));
    /// assert!(LookAxes::new(SignedAxis::PlusZ, SignedAxis::MinusZ).is_err());
    /// ```
    pub const fn new(forward: SignedAxis, up: SignedAxis) -> Result<LookAxes, Error> {
        if forward.index() == up.index() {
            return Err(Error::AxesNotPerpendicular { param: "axes" });
        }
        Ok(LookAxes { forward, up })
    }

    /// The body axis that ends up along the look direction.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::{LookAxes, SignedAxis};
    /// assert_eq!(LookAxes::ROS.forward(), SignedAxis::PlusX);
    /// assert_eq!(LookAxes::OBJECT.forward(), SignedAxis::PlusZ);
    /// ```
    #[must_use]
    pub const fn forward(self) -> SignedAxis {
        self.forward
    }

    /// The body axis that ends up as close as possible to the up direction.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::look::{LookAxes, SignedAxis};
    /// assert_eq!(LookAxes::ROS.up(), SignedAxis::PlusZ);
    /// assert_eq!(LookAxes::CAMERA.up(), SignedAxis::PlusY);
    /// ```
    #[must_use]
    pub const fn up(self) -> SignedAxis {
        self.up
    }
}

/// The rotation that turns the body axis `axes.forward` to point along
/// `forward` and the body axis `axes.up` as close as possible to `up`: to
/// the unit vector in the plane of `forward` and `up`, perpendicular to
/// `forward`, on the side of `up`. Any non-zero finite lengths; only the
/// directions matter. Applied to the body axes the rotation gives
/// `R·axes.forward = f̂`, `R·axes.up = û`, `R·(axes.forward × axes.up) =
/// f̂ × û`.
///
/// The basis is built as `ŝ = normalize(forward × up)` (with exact
/// products whose exponents are kept apart, so near-parallel inputs keep
/// every digit of that small cross product at any scales: an `up` off
/// `forward` by 1e-300 of its length too), `f̂ = normalize(forward)`,
/// `û = ŝ × f̂`; the quaternion comes
/// from that orthonormal matrix by [`crate::from_matrix`] (Shepperd's
/// method). Measured within 5.4e-16 rad of a double-double Gram–Schmidt
/// reference for random inputs in all 24 body frames, and within 5.1e-16
/// rad with `up` 1e-2 … 1e-14 rad from ±forward (tests/look.rs), where the
/// textbook `up − (up·f̂) f̂` loses as many digits as the angle has
/// (8.6e-6 rad at 1e-10 rad). The roll that a nearly parallel `up`
/// defines is honoured however close it is: its digits are in the input.
///
/// **`up` parallel or antiparallel to `forward`** (their cross product
/// exactly zero), the roll about forward is undefined. Then the
/// result is the smallest rotation taking the body forward axis to
/// `forward`, [`crate::from_unit_vectors`]`(axes.forward, forward)`:
/// deterministic, never NaN, and the forward axis still points exactly
/// along `forward`. (three.js `Matrix4.lookAt`, since PR #11543, adds
/// 1e-4 to the look direction's z there — its x where `|up.z| = 1` —
/// and rebuilds the basis: the object then looks about 1e-4 rad away
/// from where it was told, and where that nudge is along the look
/// direction itself (looking along z with an `up` such as `(0, 0, 2)`,
/// not of unit length) the cross product stays zero and the matrix has
/// two zero columns, which is no rotation at all. gl-matrix's `lookAt`
/// gives a degenerate matrix there too.)
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `forward` or `up`.
///
/// # Examples
///
/// ```
/// use rotkit::look::{look_at, LookAxes};
/// // three.js: an object at the origin, lookAt(1, 0, 0): +Z turns to +X,
/// // a quarter turn about +Y.
/// let r = look_at([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], LookAxes::OBJECT).unwrap();
/// let [x, y, z, w] = r.to_quaternion(false);
/// let h = 0.5f64.sqrt();
/// assert!(x.abs() < 1e-16 && (y - h).abs() < 2e-16 && z.abs() < 1e-16 && (w - h).abs() < 2e-16);
/// // Looking straight up: the smallest rotation taking +Z to +Y.
/// let up = look_at([0.0, 5.0, 0.0], [0.0, 1.0, 0.0], LookAxes::OBJECT).unwrap();
/// let v = up.apply([0.0, 0.0, 1.0]).unwrap();
/// assert!(v[0].abs() < 1e-16 && (v[1] - 1.0).abs() < 1e-15 && v[2].abs() < 1e-16);
/// ```
pub fn look_at(forward: [f64; 3], up: [f64; 3], axes: LookAxes) -> Result<Rotation, Error> {
    let fh = normalize_n("forward", forward)?;
    normalize_n("up", up)?;
    // Never below the normal range, whatever the inputs' scales: a small
    // cross product there had lost its digits, its direction was not
    // perpendicular to forward, and the matrix was refused or projected
    // off it.
    let c = cross_direction(forward, up);
    if c == [0.0; 3] {
        return from_unit_vectors(axes.forward.vector(), forward);
    }
    let s = normalize_n("up", c)?;
    let uh = [
        s[1] * fh[2] - s[2] * fh[1],
        s[2] * fh[0] - s[0] * fh[2],
        s[0] * fh[1] - s[1] * fh[0],
    ];
    // Columns of R: R e_i. The body's side axis forward × up is ±e_k, + when
    // (forward, up) are in cyclic order x → y → z.
    let (i, j) = (axes.forward.index(), axes.up.index());
    let k = 3 - i - j;
    let cyclic = if j == (i + 1) % 3 { 1.0 } else { -1.0 };
    let side_sign = axes.forward.sign() * axes.up.sign() * cyclic;
    let mut cols = [[0.0; 3]; 3];
    cols[i] = fh.map(|v| v * axes.forward.sign());
    cols[j] = uh.map(|v| v * axes.up.sign());
    cols[k] = s.map(|v| v * side_sign);
    let m = std::array::from_fn(|e| cols[e % 3][e / 3]);
    from_matrix(m, false)
}

/// A step from `from` towards `to` along the shortest arc, by at most
/// `max_angle` radians, as three.js `Quaternion.rotateTowards`: the
/// rotation at the angle `min(max_angle, from.angle_to(to))` from `from`
/// on the geodesic to `to`. Where `to` is within `max_angle`
/// (`+∞` included, and `max_angle = 0` with `from = to`) the result is
/// `to` itself, bit for bit; otherwise `from` followed by the turn of
/// `max_angle` about the axis of `from⁻¹·to` (canonical, `w ≥ 0`: the
/// shorter way; where `to` is exactly a half turn away, both ways are
/// equally short and the canonical sign picks one).
///
/// Unlike three.js, which measures the distance as `2·acos(|a·b|)` (no
/// digits left below about 1e-8 rad) and for a negative step slerps
/// *away* from `to`, the distance here is [`Rotation::angle_to`]'s
/// (atan2-based) and a negative step is refused.
///
/// # Errors
/// [`Error::NotNonNegative`] naming `maxAngle` for a negative or NaN
/// `max_angle`.
///
/// # Examples
///
/// ```
/// use rotkit::{look::rotate_towards, from_axis_angle, Rotation};
/// let to = from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap();
/// let step = rotate_towards(Rotation::IDENTITY, to, 0.25).unwrap();
/// assert!((Rotation::IDENTITY.angle_to(step) - 0.25).abs() < 1e-15);
/// assert_eq!(rotate_towards(step, to, 1.0).unwrap(), to);
/// assert!(rotate_towards(step, to, -1.0).is_err());
/// ```
pub fn rotate_towards(from: Rotation, to: Rotation, max_angle: f64) -> Result<Rotation, Error> {
    if max_angle.is_nan() || max_angle < 0.0 {
        return Err(Error::NotNonNegative { param: "maxAngle" });
    }
    let angle = from.angle_to(to);
    if angle <= max_angle {
        return Ok(to);
    }
    let d = relative(from.quat(), to.quat());
    if d.x == 0.0 && d.y == 0.0 && d.z == 0.0 {
        // Apart by less than the rounding of the product: no direction.
        return Ok(to);
    }
    let axis = normalize_n("to", [d.x, d.y, d.z])?;
    let (sin, cos) = kernels::sin_cos_f64(0.5 * max_angle);
    let step = DQuat::from_xyzw(axis[0] * sin, axis[1] * sin, axis[2] * sin, cos);
    Ok(from.multiply(Rotation::from_unit(step)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_axes() {
        assert_eq!(SignedAxis::MinusY.vector(), [0.0, -1.0, 0.0]);
        assert_eq!(SignedAxis::PlusZ.vector(), [0.0, 0.0, 1.0]);
        assert_eq!(LookAxes::default(), LookAxes::OBJECT);
        assert_eq!(
            LookAxes::new(SignedAxis::PlusX, SignedAxis::MinusX),
            Err(Error::AxesNotPerpendicular { param: "axes" })
        );
    }

    #[test]
    fn refusals_name_their_argument() {
        let o = LookAxes::OBJECT;
        assert_eq!(
            look_at([0.0; 3], [0.0, 1.0, 0.0], o).unwrap_err().param(),
            "forward"
        );
        assert_eq!(look_at([1.0, 0.0, 0.0], [0.0; 3], o).unwrap_err().param(), "up");
        assert_eq!(
            look_at([f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], o)
                .unwrap_err()
                .param(),
            "forward"
        );
        assert_eq!(
            look_at([1.0, 0.0, 0.0], [0.0, f64::INFINITY, 0.0], o)
                .unwrap_err()
                .param(),
            "up"
        );
        let r = Rotation::IDENTITY;
        for bad in [-1.0, f64::NAN, f64::NEG_INFINITY, -0.0 - 1e-300] {
            assert_eq!(
                rotate_towards(r, r, bad),
                Err(Error::NotNonNegative { param: "maxAngle" })
            );
        }
    }
}
