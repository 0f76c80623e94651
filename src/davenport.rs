//! Davenport angles: three turns about any three axes whose consecutive
//! members are orthogonal, as SciPy's `Rotation.from_davenport` and
//! `Rotation.as_davenport`.
//!
//! Euler angles are the special case of coordinate axes; Davenport
//! (Shuster & Markley 2003, "Generalization of the Euler angles") keeps
//! only the requirement that the second axis be orthogonal to the first and
//! to the third, so the first and third axes may make any angle `λ`
//! (`λ = 0`: proper-Euler-like, `λ = π/2`: Tait-Bryan-like). The axes need
//! not be unit: each is normalized. The order is intrinsic (each turn about
//! the body's axes as already rotated, SciPy's `'i'`) or extrinsic (about
//! the fixed axes, `'e'`); angles are always in axis order.
//!
//! Rotation → angles is Bernardes & Viollet's method (see [`crate::euler`])
//! in SciPy's generalization: the rotation is first turned by `λ` about the
//! second axis, which makes the first and third axes coincide, and the
//! angles are then read off as for a proper Euler sequence, every one from
//! `atan2` of well-conditioned quantities.

use glam::DVec3;

use crate::error::{ensure_finite, Error};
use crate::euler::angles_from_halves;
use crate::kernels;
use crate::quaternion::{hamilton, normalize_n, unit_canonical};
use crate::rotation::Rotation;

/// How far from orthogonal two consecutive axes may be: the largest
/// `|cos|` of the angle between them (after normalization) that
/// [`from_davenport`] and [`to_davenport`] accept, SciPy's 1e-7. The
/// angles are exact for the axes as given only where the axes are
/// orthogonal to rounding: such nearly orthogonal axes do not reach every
/// rotation, and at a cosine `ε` the round trip
/// `from_davenport(to_davenport(r))` misses `r` by up to about `4ε` radians
/// (measured).
pub const AXES_ORTHOGONALITY_TOLERANCE: f64 = 1e-7;

/// Whether the three turns are about the body's axes or the fixed ones.
///
/// # Examples
///
/// ```
/// use rotkit::{from_davenport, from_euler, DavenportOrder};
/// let axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]];
/// // With coordinate axes, Davenport angles are Euler angles: ZYX and zyx.
/// let i = from_davenport(axes, DavenportOrder::Intrinsic, [0.1, 0.2, 0.3]).unwrap();
/// let e = from_davenport(axes, DavenportOrder::Extrinsic, [0.1, 0.2, 0.3]).unwrap();
/// assert!(i.approx_eq(from_euler("ZYX".parse().unwrap(), [0.1, 0.2, 0.3]).unwrap(), 1e-15));
/// assert!(e.approx_eq(from_euler("zyx".parse().unwrap(), [0.1, 0.2, 0.3]).unwrap(), 1e-15));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DavenportOrder {
    /// About the body's own axes as already rotated (SciPy's `'i'`,
    /// `'intrinsic'`): `R₁(a₁) R₂(a₂) R₃(a₃)`.
    Intrinsic,
    /// About the fixed axes (SciPy's `'e'`, `'extrinsic'`):
    /// `R₃(a₃) R₂(a₂) R₁(a₁)`.
    Extrinsic,
}

/// Angles from [`to_davenport`].
///
/// # Examples
///
/// ```
/// use rotkit::{from_davenport, to_davenport, DavenportOrder};
/// let axes = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
/// let r = from_davenport(axes, DavenportOrder::Intrinsic, [0.4, 1.0, -0.5]).unwrap();
/// let d = to_davenport(r, axes, DavenportOrder::Intrinsic).unwrap();
/// assert!(!d.gimbal_lock);
/// assert!(d.angles.iter().zip([0.4, 1.0, -0.5]).all(|(a, b)| (a - b).abs() < 1e-14));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DavenportAngles {
    /// In axis order, radians. First and third in `[-π, π]`; the middle in
    /// an interval of length π set by the axes (see [`to_davenport`]).
    pub angles: [f64; 3],
    /// True where the middle turn is within
    /// [`crate::GIMBAL_LOCK_TOLERANCE`] of lining the first and third axes
    /// up; the third angle is then 0.
    pub gimbal_lock: bool,
}

/// The largest `|(n₁ × n₂)·n₃|` (`sin λ`, see [`to_davenport`]) taken for
/// the first and third axes parallel or antiparallel: 4ε.
const PARALLEL: f64 = 4.0 * f64::EPSILON;

fn dot(a: DVec3, b: DVec3) -> f64 {
    // Summed in component order, as SciPy's `vecdot` does: the same
    // rounding.
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// The axes normalized, after checking that they are finite, non-zero and
/// consecutively orthogonal.
///
/// # Errors
/// [`Error::NonFinite`], [`Error::ZeroNorm`] or [`Error::AxesNotOrthogonal`]
/// naming `axes`.
fn unit_axes(axes: [[f64; 3]; 3]) -> Result<[DVec3; 3], Error> {
    let mut unit = [DVec3::ZERO; 3];
    for (u, a) in unit.iter_mut().zip(axes) {
        *u = DVec3::from_array(normalize_n("axes", a)?);
    }
    for first in 0..2 {
        let cosine = dot(unit[first], unit[first + 1]);
        if cosine.abs() > AXES_ORTHOGONALITY_TOLERANCE {
            return Err(Error::AxesNotOrthogonal {
                param: "axes",
                first: first + 1,
                cosine,
            });
        }
    }
    Ok(unit)
}

/// `[sin(a/2) n, cos(a/2)]`, the quaternion `[x, y, z, w]` of the turn by
/// `a` about the unit axis `n`, from `(sin(a/2), cos(a/2))`.
fn elemental(n: DVec3, (s, c): (f64, f64)) -> [f64; 4] {
    [s * n.x, s * n.y, s * n.z, c]
}

/// The rotation given by Davenport angles: turns by `angles[i]` (radians)
/// about `axes[i]`, intrinsic `R₁(a₁) R₂(a₂) R₃(a₃)` or extrinsic
/// `R₃(a₃) R₂(a₂) R₁(a₁)` — the product of the three elemental quaternions
/// `[sin(aᵢ/2) nᵢ, cos(aᵢ/2)]`, with `nᵢ` the normalized axes. Any finite
/// angles are accepted; the axes may have any finite non-zero length, and
/// the second must be orthogonal to the first and to the third (to within
/// [`AXES_ORTHOGONALITY_TOLERANCE`], as in SciPy).
///
/// # Errors
/// [`Error::NonFinite`] naming `axes` or `angles`; [`Error::ZeroNorm`]
/// naming `axes` for a zero axis; [`Error::AxesNotOrthogonal`] naming
/// `axes`.
///
/// # Examples
///
/// ```
/// use rotkit::{from_davenport, DavenportOrder};
/// // SciPy's example: axes [2, 0, 0], [0, 1, 0], [1, 0, 1], extrinsic,
/// // angles 90°, 45°, 30°.
/// let axes = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];
/// let angles = [90f64, 45.0, 30.0].map(f64::to_radians);
/// let r = from_davenport(axes, DavenportOrder::Extrinsic, angles).unwrap();
/// let q = r.to_quaternion(false);
/// let scipy = [0.701057, 0.430459, -0.092296, 0.560986];
/// assert!(q.iter().zip(scipy).all(|(a, b)| (a - b).abs() < 1e-6));
/// assert!(from_davenport([[1.0, 0.0, 0.0]; 3], DavenportOrder::Extrinsic, angles).is_err());
/// ```
pub fn from_davenport(
    axes: [[f64; 3]; 3],
    order: DavenportOrder,
    angles: [f64; 3],
) -> Result<Rotation, Error> {
    from_davenport_in(axes, order, angles, false)
}

/// [`from_davenport`] of angles in radians, or in degrees where `degrees`
/// (see [`kernels::half_sin_cos3`]: whole turns off exactly, quarter turns
/// exact).
pub(crate) fn from_davenport_in(
    axes: [[f64; 3]; 3],
    order: DavenportOrder,
    angles: [f64; 3],
    degrees: bool,
) -> Result<Rotation, Error> {
    let [n1, n2, n3] = unit_axes(axes)?;
    ensure_finite("angles", &angles)?;
    let [h1, h2, h3] = kernels::half_sin_cos3(angles, degrees);
    let [e1, e2, e3] = [elemental(n1, h1), elemental(n2, h2), elemental(n3, h3)];
    let q = match order {
        DavenportOrder::Intrinsic => hamilton(hamilton(e1, e2), e3),
        DavenportOrder::Extrinsic => hamilton(hamilton(e3, e2), e1),
    };
    let [x, y, z, w] = unit_canonical(q);
    Ok(Rotation::from_unit(glam::DQuat::from_xyzw(x, y, z, w)))
}

/// The Davenport angles of `r` about `axes` in `order` (radians, axis
/// order), by SciPy's generalization of Bernardes & Viollet's method, with
/// SciPy's ranges: first and third in `[-π, π]`, the middle in an interval
/// of length π. Write `n₁, n₂, n₃` for the normalized axes taken in the
/// extrinsic order (for [`DavenportOrder::Intrinsic`], `n₁` is the third
/// axis given and `n₃` the first) and `λ = atan2((n₁ × n₂)·n₃, n₁·n₃)`, the
/// signed angle from `n₃` to `n₁` about `n₂` (the turn about `n₂` by `λ`
/// takes `n₃` onto `n₁`): the middle angle lies in `[-λ, π - λ]` for
/// `λ ≥ 0` and in `[-λ - π, -λ]` for `λ < 0` (Tait-Bryan axes:
/// `[-π/2, π/2]`), as SciPy's. Where the first and third axes are the same
/// or opposite to rounding (`|(n₁ × n₂)·n₃| ≤ 4ε`, e.g. `a` and `2.7a`),
/// λ is exactly 0 or π: the middle angle lies in `[0, π]` for the same
/// axis and in `[-π, 0]` for opposite ones (SciPy decides these by the
/// sign of that rounding; axes less than 4ε rad from parallel are taken
/// as parallel, which moves the round trip by at most about 1e-15 rad). For
/// coordinate axes the angles are those of [`crate::to_euler`] for the
/// same sequence.
///
/// Where the middle turn is within [`crate::GIMBAL_LOCK_TOLERANCE`] of
/// lining the first axis up with the third (gimbal lock), only the sum or
/// difference of the outer angles is determined: the third angle is set to
/// 0 and the first takes the whole of it, and `gimbal_lock` is true (SciPy
/// does the same and warns).
///
/// # Errors
/// [`Error::NonFinite`] naming `axes`; [`Error::ZeroNorm`] naming `axes`
/// for a zero axis; [`Error::AxesNotOrthogonal`] naming `axes`.
///
/// # Examples
///
/// ```
/// use rotkit::{from_davenport, to_davenport, DavenportOrder};
/// // The first and third axes 60° apart: the middle angle lies in
/// // [-60°, 120°].
/// let (s, c) = 60f64.to_radians().sin_cos();
/// let axes = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [c, s, 0.0]];
/// let angles = [0.3, 1.9, -2.5];
/// let r = from_davenport(axes, DavenportOrder::Intrinsic, angles).unwrap();
/// let back = to_davenport(r, axes, DavenportOrder::Intrinsic).unwrap();
/// assert!(back.angles.iter().zip(angles).all(|(a, b)| (a - b).abs() < 1e-14));
/// assert!(!back.gimbal_lock);
/// ```
pub fn to_davenport(
    r: Rotation,
    axes: [[f64; 3]; 3],
    order: DavenportOrder,
) -> Result<DavenportAngles, Error> {
    let [a1, n2, a3] = unit_axes(axes)?;
    // The method is stated for extrinsic sequences; an intrinsic one is the
    // reversed extrinsic sequence with the angles reversed.
    let intrinsic = order == DavenportOrder::Intrinsic;
    let (n1, n3) = if intrinsic { (a3, a1) } else { (a1, a3) };
    let cross = n1.cross(n2);
    // With n₃ = ±n₁ (to rounding) sin λ is rounding noise, up to 1.5ε
    // measured for unit axes, whose sign chose between the two ranges:
    // there λ is 0 or π exactly.
    let sin = dot(n3, cross);
    let sin = if sin.abs() <= PARALLEL { 0.0 } else { sin };
    let lambda = kernels::atan2_f64(sin, dot(n3, n1));
    // For λ < 0 the analysis runs on −n₂ (a turn by −θ about n₂), which
    // makes λ positive; the middle angle is negated back at the end. (The
    // same choice as SciPy's, for its ranges.)
    let flip = lambda < 0.0;
    let (n2, cross, lambda) = if flip {
        (-n2, -cross, -lambda)
    } else {
        (n2, cross, lambda)
    };
    // Turning the rotation by λ about n₂ takes n₃ onto n₁: what is left is
    // a proper sequence n₁, n₂, n₁, whose angles Bernardes & Viollet read
    // off the quaternion's components along w, n₁, n₂ and n₁ × n₂.
    let q = r.quat();
    let t = hamilton(
        elemental(n2, kernels::sin_cos_f64(0.5 * lambda)),
        [q.x, q.y, q.z, q.w],
    );
    let v = DVec3::new(t[0], t[1], t[2]);
    let (a, b, c, d) = (t[3], dot(v, n1), dot(v, n2), dot(v, cross));
    let middle = 2.0 * kernels::atan2_in_range(kernels::hypot(c, d), kernels::hypot(a, b));
    let (mut angles, gimbal_lock) = angles_from_halves(
        intrinsic,
        Some((1.0, lambda)),
        middle,
        kernels::atan2_in_range(b, a),
        kernels::atan2_in_range(d, c),
    );
    if flip {
        // `+ 0` keeps a zero +0.
        angles[1] = -angles[1] + 0.0;
    }
    Ok(DavenportAngles { angles, gimbal_lock })
}
