//! Axis-angle pairs and rotation vectors (axis × angle), to and from
//! rotations.
//!
//! Going out, the angle is `2·atan2(|v|, w)` of the canonical quaternion
//! (`w ≥ 0`), so it lies in `[0, π]` and is exact for tiny rotations, where
//! `2·acos(w)` would lose half the digits (and glam's `to_axis_angle` drops
//! angles below 2e-8 altogether).

use glam::DQuat;

use crate::error::{ensure_finite, Error};
use crate::kernels::{self, sin_cos_f64};
use crate::lanes::{on_wide, Lanes, Wide};
use crate::quaternion::{norm3_lanes, normalize_n, unit3_lanes, unit_lanes};
use crate::rotation::{canonical_sign, Rotation};

/// An axis (unit length) and an angle in radians.
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, to_axis_angle};
/// let aa = to_axis_angle(from_axis_angle([0.0, 3.0, 4.0], 1.0).unwrap());
/// assert!((aa.axis[1] - 0.6).abs() < 1e-15 && (aa.axis[2] - 0.8).abs() < 1e-15);
/// assert!((aa.angle - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngle {
    /// Unit vector; `[1, 0, 0]` for the identity, whose axis is arbitrary.
    pub axis: [f64; 3],
    /// In `[0, π]` from [`to_axis_angle`]; DirectXMath's
    /// [`crate::directx::quaternion_to_axis_angle`] gives `[0, 2π)`, as
    /// DirectXMath does.
    pub angle: f64,
}

/// The rotation by `angle` radians about `axis` (right-handed: counter-
/// clockwise when the axis points at the viewer). The axis need not be unit
/// length; it is normalized without overflow or underflow. A zero axis is
/// accepted only with a zero angle (the identity).
///
/// # Errors
/// [`Error::NonFinite`] naming `axis` or `angle`; [`Error::ZeroAxis`] naming
/// `axis` for a zero axis with a non-zero angle.
///
/// # Examples
///
/// ```
/// use rotkit::from_axis_angle;
/// let r = from_axis_angle([0.0, 0.0, 2.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let v = r.apply([1.0, 0.0, 0.0]).unwrap();
/// assert!(v[0].abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
/// ```
pub fn from_axis_angle(axis: [f64; 3], angle: f64) -> Result<Rotation, Error> {
    from_axis_angle_in(axis, angle, false)
}

/// [`from_axis_angle`] of an angle in radians, or in degrees where
/// `degrees` (see [`kernels::half_sin_cos`]: whole turns off exactly,
/// quarter turns exact; a zero axis takes any whole number of turns).
#[inline(never)]
pub(crate) fn from_axis_angle_in(axis: [f64; 3], angle: f64, degrees: bool) -> Result<Rotation, Error> {
    ensure_finite("axis", &axis)?;
    ensure_finite("angle", &[angle])?;
    if axis == [0.0; 3] {
        return if kernels::radians(angle, degrees) == 0.0 {
            Ok(Rotation::IDENTITY)
        } else {
            Err(Error::ZeroAxis { param: "axis" })
        };
    }
    let n = normalize_n("axis", axis)?;
    let [x, y, z, w] = axis_angle_to_quaternion(n, kernels::half_sin_cos(angle, degrees));
    Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
}

/// The quaternion of a unit axis and the sine and cosine of half the angle.
#[inline(always)]
pub(crate) fn axis_angle_to_quaternion<L: Lanes>(axis: [L; 3], half: (L, L)) -> [L; 4] {
    let (s, c) = half;
    [axis[0] * s, axis[1] * s, axis[2] * s, c]
}

/// The axis and angle of `r`, angle in `[0, π]`. At exactly π the axis is
/// the one whose first non-zero component is positive.
///
/// A rotation by more than π comes back as the shorter one the other way
/// round (axis negated, angle `2π − θ`); the identity has axis `[1, 0, 0]`
/// and angle 0.
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, to_axis_angle, Rotation};
/// use std::f64::consts::PI;
/// let aa = to_axis_angle(from_axis_angle([0.0, 0.0, 2.0], 0.5).unwrap());
/// assert!(aa.axis[0] == 0.0 && aa.axis[1] == 0.0 && (aa.axis[2] - 1.0).abs() < 1e-16);
/// assert!((aa.angle - 0.5).abs() < 1e-16);
/// // 4 rad about +z is 2π − 4 about −z.
/// let aa = to_axis_angle(from_axis_angle([0.0, 0.0, 1.0], 4.0).unwrap());
/// assert!((aa.axis[2] + 1.0).abs() < 1e-16 && (aa.angle - (2.0 * PI - 4.0)).abs() < 1e-15);
/// let id = to_axis_angle(Rotation::IDENTITY);
/// assert_eq!((id.axis, id.angle), ([1.0, 0.0, 0.0], 0.0));
/// ```
#[must_use]
pub fn to_axis_angle(r: Rotation) -> AxisAngle {
    let q = r.quat();
    let (axis, angle) = wide_axis_angle([q.x, q.y, q.z, q.w].map(Wide::splat));
    AxisAngle {
        axis: axis.map(|c| c.lane(0)),
        angle: angle.lane(0),
    }
}

/// Axis and angle of unit quaternion lanes `[x, y, z, w]` (any sign), out
/// of line: one copy for batches and single rotations, branch-free for
/// both (as [`crate::lanes::on_wide`] explains).
#[inline(never)]
pub(crate) fn wide_axis_angle(q: [Wide; 4]) -> ([Wide; 3], Wide) {
    let [x, y, z, w] = canonical_sign(q);
    let (dir, s) = unit3_lanes([x, y, z]);
    let zero = Wide::splat(0.0);
    let none = s.eq(zero);
    let angle = Wide::splat(2.0) * kernels::atan2_pair(s, w);
    let axis = [
        Wide::select(none, Wide::splat(1.0), dir[0]),
        Wide::select(none, zero, dir[1]),
        Wide::select(none, zero, dir[2]),
    ];
    (axis, angle)
}

/// The rotation whose axis is the direction of `v` and whose angle is `|v|`
/// radians. Tiny vectors keep full relative precision (series expansion).
/// The angle is `|v|` rounded to f64 (exact along an axis, else with a
/// relative error of about 1e-16), so a vector many turns long is off by
/// about `|v|`·1e-16 rad.
///
/// # Errors
/// [`Error::NonFinite`] naming `v`; [`Error::Overflow`] when `|v|` exceeds
/// f64::MAX.
///
/// # Examples
///
/// ```
/// use rotkit::{from_rotation_vector, to_rotation_vector};
/// let r = from_rotation_vector([1e-10, 0.0, 0.0]).unwrap();
/// assert_eq!(to_rotation_vector(r), [1e-10, 0.0, 0.0]);
/// ```
pub fn from_rotation_vector(v: [f64; 3]) -> Result<Rotation, Error> {
    from_rotation_vector_in(v, false)
}

/// [`from_rotation_vector`] of a vector in radians, or in degrees where
/// `degrees`: then its length is an angle in degrees, whose whole turns are
/// taken off exactly and whose quarter turns are exact, as for every angle
/// in degrees (see [`kernels::half_sin_cos`]); converting the components
/// to radians first rounded in proportion to the length (1e10° came out
/// 1.1e-8 rad off). [`Error::Overflow`] when that length exceeds f64::MAX.
pub(crate) fn from_rotation_vector_in(v: [f64; 3], degrees: bool) -> Result<Rotation, Error> {
    ensure_finite("v", &v)?;
    let theta = norm3_lanes(v);
    if theta.is_infinite() {
        return Err(Error::Overflow { param: "v" });
    }
    let q = if degrees {
        degrees_vector_to_quaternion(v, theta, kernels::half_sin_cos(theta, true))
    } else {
        rotation_vector_to_quaternion(v, theta, sin_cos_f64(0.5 * theta))
    };
    let [x, y, z, w] = unit_lanes(q);
    Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
}

/// The quaternion (unit to rounding) of rotation vector lanes `v` with
/// length `theta` and `half = (sin θ/2, cos θ/2)`. The vector part is
/// `v · sin(θ/2)/θ`, with the series `1/2 − θ²/48 + θ⁴/3840` below 1e-4,
/// where the quotient is 0/0 or loses precision.
#[inline(always)]
pub(crate) fn rotation_vector_to_quaternion<L: Lanes>(v: [L; 3], theta: L, half: (L, L)) -> [L; 4] {
    let (s, c) = half;
    let t2 = theta * theta;
    let series = L::splat(0.5) - t2 / L::splat(48.0) + t2 * t2 / L::splat(3840.0);
    let k = L::select(theta.lt(L::splat(1e-4)), series, s / theta);
    [v[0] * k, v[1] * k, v[2] * k, c]
}

/// The quaternion (unit to rounding) of rotation vector lanes `v` in
/// degrees, with length `theta` degrees and `half` the sine and cosine of
/// half that angle: the vector part is `v · sin(θ/2)/θ`, 0 where `θ` is
/// (no series is needed: `θ` and the sine keep their relative precision).
#[inline(always)]
pub(crate) fn degrees_vector_to_quaternion<L: Lanes>(v: [L; 3], theta: L, half: (L, L)) -> [L; 4] {
    let (s, c) = half;
    let zero = L::splat(0.0);
    let k = L::select(theta.eq(zero), zero, s / theta);
    [v[0] * k, v[1] * k, v[2] * k, c]
}

/// The rotation vector of `r`: unit axis times angle, the angle in `[0, π]`.
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, to_rotation_vector, Rotation};
/// use std::f64::consts::PI;
/// let v = to_rotation_vector(from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap());
/// assert!(v[0] == 0.0 && v[1] == 0.0 && (v[2] - 0.5).abs() < 1e-16);
/// // 3π/2 about +x is π/2 about −x.
/// let v = to_rotation_vector(from_axis_angle([1.0, 0.0, 0.0], 1.5 * PI).unwrap());
/// assert!((v[0] + PI / 2.0).abs() < 1e-15 && v[1] == 0.0 && v[2] == 0.0);
/// assert_eq!(to_rotation_vector(Rotation::IDENTITY), [0.0, 0.0, 0.0]);
/// ```
#[must_use]
pub fn to_rotation_vector(r: Rotation) -> [f64; 3] {
    to_rotation_vector_in(r, false)
}

/// [`to_rotation_vector`] in radians, or in degrees where `degrees`.
pub(crate) fn to_rotation_vector_in(r: Rotation, degrees: bool) -> [f64; 3] {
    let q = r.quat();
    let unit = Wide::splat(if degrees { 1f64.to_degrees() } else { 1.0 });
    on_wide([q.x, q.y, q.z, q.w], |q| wide_rotation_vector(q, unit))
}

/// The rotation vector of unit quaternion lanes (any sign), its angle
/// times `unit` (1, or 180/π for degrees): the unit axis `v/s` times the
/// angle `2·atan2(s, w)`, which keeps full relative precision for every
/// `s > 0` (atan2 does), so that a turn about a coordinate axis comes out
/// as its angle, to the bit (90° as 90, where `v · (angle/s)` gave
/// 90.00000000000001); at `s = 0` the limit `2v`. Out of line, as
/// [`wide_axis_angle`].
#[inline(never)]
pub(crate) fn wide_rotation_vector(q: [Wide; 4], unit: Wide) -> [Wide; 3] {
    let [x, y, z, w] = canonical_sign(q);
    let s = norm3_lanes([x, y, z]);
    let none = s.eq(Wide::splat(0.0));
    let angle = Wide::splat(2.0) * kernels::atan2_pair(s, w) * unit;
    let limit = Wide::splat(2.0) * unit;
    [x, y, z].map(|c| Wide::select(none, c * limit, c / s * angle))
}
