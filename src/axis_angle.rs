//! Axis-angle pairs and rotation vectors (axis × angle), to and from
//! rotations.
//!
//! Going out, the angle is `2·atan2(|v|, w)` of the canonical quaternion
//! (`w ≥ 0`), so it lies in `[0, π]` and is exact for tiny rotations, where
//! `2·acos(w)` would lose half the digits (and glam's `to_axis_angle` drops
//! angles below 2e-8 altogether).

use glam::{DQuat, DVec3};

use crate::error::{ensure_finite, Error};
use crate::quaternion::{norm3, normalize_n};
use crate::rotation::Rotation;

/// An axis (unit length) and an angle in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngle {
    /// Unit vector; `[1, 0, 0]` for the identity, whose axis is arbitrary.
    pub axis: [f64; 3],
    /// In `[0, π]`.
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
/// ```
/// use rotkit::from_axis_angle;
/// let r = from_axis_angle([0.0, 0.0, 2.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let v = r.apply([1.0, 0.0, 0.0]).unwrap();
/// assert!(v[0].abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
/// ```
pub fn from_axis_angle(axis: [f64; 3], angle: f64) -> Result<Rotation, Error> {
    ensure_finite("axis", &axis)?;
    ensure_finite("angle", &[angle])?;
    if axis == [0.0; 3] {
        return if angle == 0.0 {
            Ok(Rotation::IDENTITY)
        } else {
            Err(Error::ZeroAxis { param: "axis" })
        };
    }
    let n = normalize_n("axis", axis)?;
    let (s, c) = (0.5 * angle).sin_cos();
    Ok(Rotation::from_unit(DQuat::from_xyzw(
        n[0] * s,
        n[1] * s,
        n[2] * s,
        c,
    )))
}

/// The axis and angle of `r`, angle in `[0, π]`. At exactly π the axis is
/// the one whose first non-zero component is positive.
pub fn to_axis_angle(r: Rotation) -> AxisAngle {
    let q = r.quat();
    let v = DVec3::new(q.x, q.y, q.z);
    let s = norm3(v);
    if s == 0.0 {
        return AxisAngle {
            axis: [1.0, 0.0, 0.0],
            angle: 0.0,
        };
    }
    AxisAngle {
        axis: (v / s).to_array(),
        angle: 2.0 * s.atan2(q.w),
    }
}

/// `sin(θ/2)/θ`, with its series `1/2 − θ²/48 + θ⁴/3840` near zero, where the
/// quotient is 0/0.
fn half_sin_over(theta: f64) -> f64 {
    if theta < 1e-4 {
        let t2 = theta * theta;
        0.5 - t2 / 48.0 + t2 * t2 / 3840.0
    } else {
        (0.5 * theta).sin() / theta
    }
}

/// `θ / sin(θ/2)` from `s = sin(θ/2)` and `w = cos(θ/2)`: the factor that
/// turns a quaternion's vector part into the rotation vector. `2·atan2(s, w)/s`
/// keeps full relative precision for every `s > 0` (atan2 does), so only
/// `s = 0` needs its limit, 2 (w = 1 there).
fn angle_over_half_sin(s: f64, w: f64) -> f64 {
    if s == 0.0 {
        2.0
    } else {
        2.0 * s.atan2(w) / s
    }
}

/// The rotation whose axis is the direction of `v` and whose angle is `|v|`
/// radians. Tiny vectors keep full relative precision (series expansion).
///
/// # Errors
/// [`Error::NonFinite`] naming `v`.
///
/// ```
/// use rotkit::{from_rotation_vector, to_rotation_vector};
/// let r = from_rotation_vector([1e-10, 0.0, 0.0]).unwrap();
/// assert_eq!(to_rotation_vector(r), [1e-10, 0.0, 0.0]);
/// ```
pub fn from_rotation_vector(v: [f64; 3]) -> Result<Rotation, Error> {
    ensure_finite("v", &v)?;
    let theta = norm3(DVec3::from_array(v));
    let k = half_sin_over(theta);
    let q = DQuat::from_xyzw(v[0] * k, v[1] * k, v[2] * k, (0.5 * theta).cos());
    // sin and cos are each correctly rounded to within an ulp; one
    // normalization makes the pair exactly unit again.
    Ok(Rotation::from_unit(q.normalize()))
}

/// The rotation vector of `r`: unit axis times angle, the angle in `[0, π]`.
pub fn to_rotation_vector(r: Rotation) -> [f64; 3] {
    let q = r.quat();
    let v = DVec3::new(q.x, q.y, q.z);
    (v * angle_over_half_sin(norm3(v), q.w)).to_array()
}
