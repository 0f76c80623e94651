//! The DirectXMath functions the seed program calls, with DirectXMath's own
//! conventions, for porting and checking code written against it.
//!
//! DirectXMath differs from the rest of rotkit in two ways:
//! - matrices are 4×4 (`XMMATRIX`, 16 numbers row-major) and act on *row*
//!   vectors (`v' = v M`), so their upper 3×3 is the transpose of rotkit's
//!   matrix for the same rotation;
//! - `XMQuaternionMultiply(q1, q2)` returns `q2 · q1` (q1 applied first).
//!
//! The rotations themselves are the same: `XMMatrixRotationX(θ)` is
//! rotkit's rotation by θ about x. (DirectX calls this "clockwise looking
//! along the axis toward the origin": from the axis's positive end, the
//! right-hand rule's own view, these numbers turn clockwise in DirectX's
//! left-handed axes.) Quaternions are `[x, y, z, w]`, and their sign is
//! DirectXMath's, not made canonical: `quaternion_rotation_roll_pitch_yaw`
//! returns its formula's product, `quaternion_rotation_matrix` makes the
//! component its branch picks positive. Values are f64-accurate, not
//! DirectXMath's float32: the seed prints `5.96046e-08` for cos 90°, rotkit
//! 6.1e-17.
//!
//! # Examples
//!
//! A row vector times the matrix: row `k` of `XMMatrixRotationZ(90°)` is
//! where axis `k` goes, and the upper 3×3 is rotkit's matrix transposed.
//!
//! ```
//! use rotkit::directx::{matrix_rotation_z, quaternion_multiply};
//! use rotkit::{from_axis_angle, to_matrix};
//! use std::f64::consts::FRAC_PI_2;
//! let m = matrix_rotation_z(FRAC_PI_2).unwrap();
//! // x (row 0) goes to y; the fourth row and column are those of the identity.
//! assert!(m[0].abs() < 1e-16 && m[1] == 1.0 && m[2] == 0.0 && m[3] == 0.0);
//! assert_eq!(m[12..], [0.0, 0.0, 0.0, 1.0]);
//! let r = to_matrix(from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2).unwrap());
//! for i in 0..3 {
//!     for j in 0..3 {
//!         assert!((m[4 * i + j] - r[3 * j + i]).abs() < 1e-15);
//!     }
//! }
//! // XMQuaternionMultiply(q1, q2) is q2 · q1: i then j gives j·i = −k.
//! let p = quaternion_multiply([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]).unwrap();
//! assert_eq!(p, [0.0, 0.0, -1.0, 0.0]);
//! ```

use crate::axis_angle::{from_axis_angle, AxisAngle};
use crate::error::{ensure_finite, Error};
use crate::euler::{euler_product, EulerSequence};
use crate::kernels::{atan2_f64, sin_cos_f64};
use crate::matrix::{from_matrix, to_matrix, transpose};
use crate::quaternion::{unit3_lanes, Quaternion};
use crate::rotation::Rotation;

/// DirectX's roll-pitch-yaw: roll (z) first, then pitch (x), then yaw (y),
/// about fixed axes — rotkit's intrinsic `YXZ` with `[yaw, pitch, roll]`.
const ROLL_PITCH_YAW: EulerSequence = EulerSequence::from_valid_axes([1, 0, 2], true);

/// A 3×3 rotkit matrix (column vectors) as DirectX's 4×4 for row vectors.
fn to_xm_matrix(m: [f64; 9]) -> [f64; 16] {
    let t = transpose(m);
    [
        t[0], t[1], t[2], 0.0, t[3], t[4], t[5], 0.0, t[6], t[7], t[8], 0.0, 0.0, 0.0, 0.0, 1.0,
    ]
}

/// `XMQuaternionMultiply(q1, q2)`: the Hamilton product `q2 · q1`, the
/// rotation `q1` followed by `q2`. General quaternions, no normalization.
///
/// # Errors
/// [`Error::NonFinite`] naming `q1` or `q2`; [`Error::Overflow`] naming the
/// operation, `quaternionMultiply`, when the product does not fit in f64
/// (no one argument is at fault: as the JavaScript `Quaternion#mul` does).
///
/// # Examples
///
/// ```
/// use rotkit::directx::quaternion_multiply;
/// use rotkit::{from_axis_angle, Rotation};
/// let x90 = from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let z90 = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// // x90 first, then z90: rotkit's z90 · x90.
/// let p = quaternion_multiply(x90.to_quaternion(false), z90.to_quaternion(false)).unwrap();
/// assert!(Rotation::from_quaternion(p, false).unwrap().approx_eq(z90.multiply(x90), 1e-15));
/// // Not normalized: |q1 q2| = |q1| |q2|.
/// assert_eq!(quaternion_multiply([0.0, 0.0, 0.0, 2.0], [0.0, 0.0, 0.0, 3.0]).unwrap(), [0.0, 0.0, 0.0, 6.0]);
/// ```
pub fn quaternion_multiply(q1: [f64; 4], q2: [f64; 4]) -> Result<[f64; 4], Error> {
    ensure_finite("q1", &q1)?;
    ensure_finite("q2", &q2)?;
    let (a, b) = (
        Quaternion::from_array(q1, false),
        Quaternion::from_array(q2, false),
    );
    let p = (b * a).to_array(false);
    if p.iter().all(|c| c.is_finite()) {
        Ok(p)
    } else {
        Err(Error::Overflow {
            param: "quaternionMultiply",
        })
    }
}

/// `XMQuaternionRotationMatrix(m)`: the unit quaternion of a DirectX matrix,
/// given as its upper-left 3×3 (9 numbers row-major, row-vector layout; the
/// binding also takes all 16 of an `XMMATRIX`). Unlike DirectXMath the
/// result is normalized, and a matrix that is no rotation is refused rather
/// than turned into garbage.
///
/// The sign is DirectXMath's: its branches on the diagonal pick x
/// (`r33 ≤ 0`, `r22 ≤ r11`), y (`r33 ≤ 0`, `r22 > r11`), z (`r33 > 0`,
/// `r11 + r22 ≤ 0`) or w, and that component comes out positive (it is at
/// least 1/2 in magnitude, so the choice is well conditioned). Zeros are
/// +0, as DirectXMath's sums give them (negated, they were −0, which
/// `deepStrictEqual` and test runners tell from 0).
///
/// # Errors
/// As [`crate::from_matrix`], naming `m`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::quaternion_rotation_matrix;
/// let h = 0.5f64.sqrt();
/// // −90° about z in DirectX's layout (rows are the axes' images: x goes to −y).
/// let q = quaternion_rotation_matrix([0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
/// // r33 > 0 and r11 + r22 ≤ 0: z is made positive, so w < 0 (rotkit's
/// // canonical form would be [0, 0, −√½, √½]).
/// assert!(q[0] == 0.0 && q[1] == 0.0 && (q[2] - h).abs() < 2e-16 && (q[3] + h).abs() < 2e-16);
/// // A reflection is refused.
/// assert!(quaternion_rotation_matrix([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_err());
/// ```
pub fn quaternion_rotation_matrix(m: [f64; 9]) -> Result<[f64; 4], Error> {
    let q = from_matrix(transpose(m), false)?.to_quaternion(false);
    let (r11, r22, r33) = (m[0], m[4], m[8]);
    let picked = if r33 <= 0.0 {
        if r22 - r11 <= 0.0 {
            0
        } else {
            1
        }
    } else if r22 + r11 <= 0.0 {
        2
    } else {
        3
    };
    Ok(if q[picked] < 0.0 { q.map(|c| 0.0 - c) } else { q })
}

/// `XMMatrixRotationQuaternion(q)`: the 4×4 row-vector matrix of a rotation
/// quaternion (normalized first).
///
/// # Errors
/// As [`Rotation::from_quaternion`], naming `q`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::matrix_rotation_quaternion;
/// // 90° about z (exact quaternion, not normalized): x goes to y, y to −x.
/// let m = matrix_rotation_quaternion([0.0, 0.0, 1.0, 1.0]).unwrap();
/// assert_eq!(m, [
///     0.0, 1.0, 0.0, 0.0,
///     -1.0, 0.0, 0.0, 0.0,
///     0.0, 0.0, 1.0, 0.0,
///     0.0, 0.0, 0.0, 1.0,
/// ]);
/// ```
pub fn matrix_rotation_quaternion(q: [f64; 4]) -> Result<[f64; 16], Error> {
    Ok(to_xm_matrix(to_matrix(Rotation::from_quaternion(q, false)?)))
}

/// `XMQuaternionRotationRollPitchYaw(pitch, yaw, roll)`: pitch about x, yaw
/// about y, roll about z, applied roll first, then pitch, then yaw. The
/// product `q_yaw · q_pitch · q_roll` exactly as DirectXMath's formula
/// computes it, sign included (`w` is negative for pitch = 3π/2).
///
/// # Errors
/// [`Error::NonFinite`] naming `pitch`, `yaw` or `roll`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::quaternion_rotation_roll_pitch_yaw;
/// use rotkit::{from_euler, Rotation};
/// let (pitch, yaw, roll) = (0.1, 0.2, 0.3);
/// let q = quaternion_rotation_roll_pitch_yaw(pitch, yaw, roll).unwrap();
/// // rotkit's intrinsic YXZ with [yaw, pitch, roll].
/// let r = from_euler("YXZ".parse().unwrap(), [yaw, pitch, roll]).unwrap();
/// assert!(Rotation::from_quaternion(q, false).unwrap().approx_eq(r, 1e-15));
/// // The sign is the formula's: pitch 3π/2 gives w < 0.
/// let q = quaternion_rotation_roll_pitch_yaw(1.5 * std::f64::consts::PI, 0.0, 0.0).unwrap();
/// assert!(q[3] < 0.0);
/// ```
pub fn quaternion_rotation_roll_pitch_yaw(pitch: f64, yaw: f64, roll: f64) -> Result<[f64; 4], Error> {
    euler_product(
        &ROLL_PITCH_YAW.plan(),
        roll_pitch_yaw_angles(pitch, yaw, roll)?,
        false,
    )
}

/// `[yaw, pitch, roll]` for intrinsic YXZ, each checked under its own name.
fn roll_pitch_yaw_angles(pitch: f64, yaw: f64, roll: f64) -> Result<[f64; 3], Error> {
    ensure_finite("pitch", &[pitch])?;
    ensure_finite("yaw", &[yaw])?;
    ensure_finite("roll", &[roll])?;
    Ok([yaw, pitch, roll])
}

/// `XMMatrixRotationRollPitchYaw(pitch, yaw, roll)` as a 4×4 row-vector
/// matrix; see [`quaternion_rotation_roll_pitch_yaw`].
///
/// # Errors
/// [`Error::NonFinite`] naming `pitch`, `yaw` or `roll`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::{matrix_rotation_quaternion, matrix_rotation_roll_pitch_yaw, quaternion_rotation_roll_pitch_yaw};
/// let m = matrix_rotation_roll_pitch_yaw(0.1, 0.2, 0.3).unwrap();
/// let q = quaternion_rotation_roll_pitch_yaw(0.1, 0.2, 0.3).unwrap();
/// let n = matrix_rotation_quaternion(q).unwrap();
/// assert!(m.iter().zip(n).all(|(a, b)| (a - b).abs() < 1e-15));
/// // Yaw alone is about y: z (row 2) goes to x at 90°.
/// let m = matrix_rotation_roll_pitch_yaw(0.0, std::f64::consts::FRAC_PI_2, 0.0).unwrap();
/// assert!((m[8] - 1.0).abs() < 1e-15 && m[9].abs() < 1e-15 && m[10].abs() < 1e-15);
/// ```
pub fn matrix_rotation_roll_pitch_yaw(pitch: f64, yaw: f64, roll: f64) -> Result<[f64; 16], Error> {
    let q = quaternion_rotation_roll_pitch_yaw(pitch, yaw, roll)?;
    Ok(to_xm_matrix(to_matrix(Rotation::from_quaternion(q, false)?)))
}

/// `XMQuaternionToAxisAngle(q)`: axis and angle of a quaternion, without
/// changing its sign, so the angle is DirectXMath's `2·acos(w)` in
/// `[0, 2π]` — computed as `2·atan2(|v|, w)`, which is accurate where acos
/// is not and needs no normalization. DirectXMath returns the raw vector
/// part as the axis; rotkit returns it normalized (what the seed program
/// does next with `XMVector3Normalize`), `[1, 0, 0]` where it is zero.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroNorm`], naming `q`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::quaternion_to_axis_angle;
/// // 4 rad about z with its sign kept (w = cos 2 < 0): angle 4, not 2π − 4.
/// let aa = quaternion_to_axis_angle([0.0, 0.0, 2f64.sin(), 2f64.cos()]).unwrap();
/// assert!((aa.angle - 4.0).abs() < 1e-15 && aa.axis == [0.0, 0.0, 1.0]);
/// // −q: the other axis, 2π − 4.
/// let aa = quaternion_to_axis_angle([0.0, 0.0, -2f64.sin(), -2f64.cos()]).unwrap();
/// assert!((aa.angle - (2.0 * std::f64::consts::PI - 4.0)).abs() < 1e-15 && aa.axis == [0.0, 0.0, -1.0]);
/// ```
pub fn quaternion_to_axis_angle(q: [f64; 4]) -> Result<AxisAngle, Error> {
    let q = Quaternion::from_array(q, false).normalize("q")?;
    let v = q.vector();
    let (dir, s) = unit3_lanes([v.x, v.y, v.z]);
    let axis = if s == 0.0 { [1.0, 0.0, 0.0] } else { dir };
    Ok(AxisAngle {
        axis,
        angle: 2.0 * atan2_f64(s, q.scalar()),
    })
}

/// `XMMatrixRotationAxis(axis, angle)` as a 4×4 row-vector matrix.
///
/// # Errors
/// As [`crate::from_axis_angle`].
///
/// # Examples
///
/// ```
/// use rotkit::directx::{matrix_rotation_axis, matrix_rotation_z};
/// let a = matrix_rotation_axis([0.0, 0.0, 2.0], 0.7).unwrap();
/// let z = matrix_rotation_z(0.7).unwrap();
/// assert!(a.iter().zip(z).all(|(p, q)| (p - q).abs() < 1e-15));
/// assert!(matrix_rotation_axis([0.0; 3], 0.7).is_err());
/// ```
pub fn matrix_rotation_axis(axis: [f64; 3], angle: f64) -> Result<[f64; 16], Error> {
    Ok(to_xm_matrix(to_matrix(from_axis_angle(axis, angle)?)))
}

/// The elemental rotation about coordinate axis `axis` straight from
/// `sin` and `cos` (so cos 90° is 6.1e-17, not a rounding residue of a
/// quaternion product), as a DirectX matrix.
fn elemental(axis: usize, angle: f64) -> Result<[f64; 16], Error> {
    ensure_finite("angle", &[angle])?;
    let (s, c) = sin_cos_f64(angle);
    // Column-vector matrix rows for x, y, z; to_xm_matrix transposes.
    let m = match axis {
        0 => [1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c],
        1 => [c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c],
        _ => [c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0],
    };
    Ok(to_xm_matrix(m))
}

/// `XMMatrixRotationX(angle)`: `[[1, 0, 0], [0, c, s], [0, −s, c]]` in
/// DirectX's layout (y goes to z at 90°; see the
/// [module example](crate::directx#examples)).
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::matrix_rotation_x;
/// let (s, c) = 0.3f64.sin_cos();
/// let m = matrix_rotation_x(0.3).unwrap();
/// assert_eq!(m[4..7], [0.0, c, s]);
/// assert_eq!(m[8..11], [0.0, -s, c]);
/// ```
pub fn matrix_rotation_x(angle: f64) -> Result<[f64; 16], Error> {
    elemental(0, angle)
}

/// `XMMatrixRotationY(angle)`: `[[c, 0, −s], [0, 1, 0], [s, 0, c]]` in
/// DirectX's layout (z goes to x at 90°; see the
/// [module example](crate::directx#examples)).
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::matrix_rotation_y;
/// let (s, c) = 0.3f64.sin_cos();
/// let m = matrix_rotation_y(0.3).unwrap();
/// assert_eq!(m[..3], [c, 0.0, -s]);
/// assert_eq!(m[8..11], [s, 0.0, c]);
/// ```
pub fn matrix_rotation_y(angle: f64) -> Result<[f64; 16], Error> {
    elemental(1, angle)
}

/// `XMMatrixRotationZ(angle)`: `[[c, s, 0], [−s, c, 0], [0, 0, 1]]` in
/// DirectX's layout (x goes to y at 90°; see the
/// [module example](crate::directx#examples)).
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
///
/// # Examples
///
/// ```
/// use rotkit::directx::matrix_rotation_z;
/// let (s, c) = 0.3f64.sin_cos();
/// let m = matrix_rotation_z(0.3).unwrap();
/// assert_eq!(m[..3], [c, s, 0.0]);
/// assert_eq!(m[4..7], [-s, c, 0.0]);
/// ```
pub fn matrix_rotation_z(angle: f64) -> Result<[f64; 16], Error> {
    elemental(2, angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    /// The seed's DirectXMath program and its printed output.
    #[test]
    fn seed_program_output() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let pitch = 90f64.to_radians();
        let q = quaternion_rotation_roll_pitch_yaw(pitch, 0.0, 0.0).unwrap();
        assert!(close(&q, &[h, 0.0, 0.0, h], 2e-16), "{q:?}");
        let from_m = quaternion_rotation_matrix([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0]).unwrap();
        assert!(close(&from_m, &[h, 0.0, 0.0, h], 2e-16), "{from_m:?}");
        let expected = [
            1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        assert!(close(
            &matrix_rotation_quaternion(from_m).unwrap(),
            &expected,
            1e-15
        ));
        let aa = quaternion_to_axis_angle(from_m).unwrap();
        assert!(close(&aa.axis, &[1.0, 0.0, 0.0], 1e-16));
        assert!((aa.angle.to_degrees() - 90.0).abs() < 1e-13);
        assert!(close(
            &matrix_rotation_axis(aa.axis, pitch).unwrap(),
            &expected,
            1e-15
        ));
        assert!(close(
            &matrix_rotation_roll_pitch_yaw(pitch, 0.0, 0.0).unwrap(),
            &expected,
            1e-15
        ));
        assert!(close(&matrix_rotation_x(pitch).unwrap(), &expected, 1e-15));
    }

    #[test]
    fn signs_are_directxmaths() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let three_halves = 1.5 * std::f64::consts::PI;
        // 270° about x: DirectXMath's formula gives (sin 135°, 0, 0, cos 135°).
        let q = quaternion_rotation_roll_pitch_yaw(three_halves, 0.0, 0.0).unwrap();
        assert!(close(&q, &[h, 0.0, 0.0, -h], 2e-16), "{q:?}");
        // Its matrix picks x (r33 = cos 270° ≤ 0, r22 ≤ r11) and makes it positive.
        let m = matrix_rotation_x(three_halves).unwrap();
        let upper = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
        let q = quaternion_rotation_matrix(upper).unwrap();
        assert!(close(&q, &[h, 0.0, 0.0, -h], 2e-16), "{q:?}");
        // And the axis-angle keeps the angle past π.
        let aa = quaternion_to_axis_angle([h, 0.0, 0.0, -h]).unwrap();
        assert_eq!(aa.axis, [1.0, 0.0, 0.0]);
        assert!((aa.angle - three_halves).abs() < 1e-15);
    }

    #[test]
    fn multiply_is_reversed_hamilton_product() {
        // XMQuaternionMultiply(XMQuaternionMultiply(q3, q2), q1) = q1 q2 q3 =
        // (w, x, y, z) (-12, 4, 14, 2), as in the seed's Mathematica example.
        let (q1, q2, q3) = ([1.0, 1.0, 3.0, 2.0], [1.0, 1.0, 0.0, 2.0], [1.0; 4]);
        let r = quaternion_multiply(quaternion_multiply(q3, q2).unwrap(), q1).unwrap();
        assert_eq!(r, [4.0, 14.0, 2.0, -12.0]);
    }
}
