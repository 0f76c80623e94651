//! Modified Rodrigues parameters (MRP), as SciPy's `Rotation.from_mrp` and
//! `Rotation.as_mrp`: the vector `p = axis · tan(θ/4)`.
//!
//! Every rotation has two MRPs: `p`, and its *shadow* `−p/|p|²`, for the
//! same rotation by `θ − 2π` about the same axis. `|p| ≤ 1` exactly for
//! angles `θ ≤ π`; [`to_mrp`] returns that one. In quaternion terms (unit
//! `q = [v, w]`): `p = v / (1 + w)`, and `q = [2p, 1 − |p|²] / (1 + |p|²)`.

use glam::DQuat;

use crate::error::{ensure_finite, Error};
use crate::quaternion::norm_n;
use crate::rotation::Rotation;

/// The rotation of the modified Rodrigues parameters `p`
/// (`axis · tan(θ/4)`), for any finite `p`: `|p| ≤ 1` (angles up to π),
/// the shadow set `|p| > 1` (angles up to 2π: the same rotation as
/// `−p/|p|²`), and huge `|p|`, which tends to the full turn (the
/// identity) without overflowing: beyond `|p| = 1` the quaternion is
/// formed from `p/|p|` and `1/|p|`, never `|p|²`. Tiny `p` keep their
/// relative precision (the quaternion's vector part is `2p/(1 + |p|²)`).
///
/// # Errors
/// [`Error::NonFinite`] naming `p`.
///
/// # Examples
///
/// ```
/// use rotkit::mrp::{from_mrp, to_mrp};
/// // A quarter turn about z: tan(π/8) along z.
/// let t = (std::f64::consts::PI / 8.0).tan();
/// let r = from_mrp([0.0, 0.0, t]).unwrap();
/// assert!((r.magnitude() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// // Its shadow −p/|p|² is the same rotation.
/// assert!(r.approx_eq(from_mrp([0.0, 0.0, -1.0 / t]).unwrap(), 1e-15));
/// assert!((to_mrp(r)[2] - t).abs() < 1e-16);
/// ```
pub fn from_mrp(p: [f64; 3]) -> Result<Rotation, Error> {
    ensure_finite("p", &p)?;
    let n = norm_n(&p);
    let q = if n <= 1.0 {
        // [2p, 1 − |p|²], proportional to the unit quaternion (by 1 + |p|²).
        let n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        [2.0 * p[0], 2.0 * p[1], 2.0 * p[2], 1.0 - n2]
    } else {
        // The same divided by |p|²: [2 (p/|p|) (1/|p|), 1/|p|² − 1], with
        // p/|p| formed first: 2/|p|² itself underflows beyond |p| = 1e154.
        let t = 1.0 / n;
        let [x, y, z] = p.map(|c| c / n * (2.0 * t));
        [x, y, z, t * t - 1.0]
    };
    Rotation::from_quaternion(q, false)
}

/// The modified Rodrigues parameters of `r` with `|p| ≤ 1` (angle in
/// `[0, π]`), as SciPy's `as_mrp`: `v / (1 + w)` of the canonical
/// quaternion (`w ≥ 0`, so the denominator is in `[1, 2]` and nothing
/// cancels, near the identity or near a half turn). At exactly π (`w = 0`)
/// the two MRPs `±axis` both have norm 1; the one returned is the
/// canonical quaternion's vector part, whose first non-zero component is
/// positive. (SciPy returns the vector part of the quaternion as it stores
/// it there, which may have either sign.)
///
/// # Examples
///
/// ```
/// use rotkit::{mrp::to_mrp, Rotation};
/// // The half turn about −y is the half turn about +y: [0, ±1, 0, 0].
/// let half = Rotation::from_quaternion([0.0, -1.0, 0.0, 0.0], false).unwrap();
/// assert_eq!(to_mrp(half), [0.0, 1.0, 0.0]);
/// ```
#[must_use]
pub fn to_mrp(r: Rotation) -> [f64; 3] {
    let DQuat { x, y, z, w } = r.quat();
    let d = 1.0 + w;
    [x / d, y / d, z / d]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_tiny_and_refused() {
        let r = from_mrp([1e308, -1e308, 1e308]).unwrap();
        assert!(r.magnitude() < 1e-300, "{r:?}");
        let r = from_mrp([1e-300, 0.0, 0.0]).unwrap();
        assert_eq!(to_mrp(r), [1e-300, 0.0, 0.0]);
        assert_eq!(from_mrp([0.0; 3]).unwrap(), Rotation::IDENTITY);
        assert_eq!(
            from_mrp([f64::NAN, 0.0, 0.0]),
            Err(Error::NonFinite { param: "p" })
        );
    }
}
