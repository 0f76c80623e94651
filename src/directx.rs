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
//! along the axis toward the origin", which is the right-handed turn seen
//! from the other side.) Quaternions are `[x, y, z, w]`. Results are rotkit's
//! accurate ones, not DirectXMath's float32 ones: the seed prints
//! `5.96046e-08` where the exact value is 0.

use crate::axis_angle::{from_axis_angle, to_axis_angle, AxisAngle};
use crate::error::{ensure_finite, Error};
use crate::euler::{from_euler, EulerSequence};
use crate::matrix::{from_matrix, to_matrix, transpose};
use crate::quaternion::Quaternion;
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
/// [`Error::NonFinite`] naming `q1` or `q2`.
pub fn quaternion_multiply(q1: [f64; 4], q2: [f64; 4]) -> Result<[f64; 4], Error> {
    ensure_finite("q1", &q1)?;
    ensure_finite("q2", &q2)?;
    let (a, b) = (
        Quaternion::from_array(q1, false),
        Quaternion::from_array(q2, false),
    );
    Ok((b * a).to_array(false))
}

/// `XMQuaternionRotationMatrix(m)`: the unit quaternion of a DirectX matrix,
/// given as its upper-left 3×3 (9 numbers row-major, row-vector layout; the
/// binding also takes all 16 of an `XMMATRIX`). Unlike DirectXMath the
/// result is normalized and canonical, and a matrix that is no rotation is
/// refused rather than turned into garbage.
///
/// # Errors
/// As [`crate::from_matrix`], naming `m`.
pub fn quaternion_rotation_matrix(m: [f64; 9]) -> Result<[f64; 4], Error> {
    Ok(from_matrix(transpose(m), false)?.to_quaternion(false))
}

/// `XMMatrixRotationQuaternion(q)`: the 4×4 row-vector matrix of a rotation
/// quaternion (normalized first).
///
/// # Errors
/// As [`Rotation::from_quaternion`], naming `q`.
pub fn matrix_rotation_quaternion(q: [f64; 4]) -> Result<[f64; 16], Error> {
    Ok(to_xm_matrix(to_matrix(Rotation::from_quaternion(
        q, false,
    )?)))
}

/// `XMQuaternionRotationRollPitchYaw(pitch, yaw, roll)`: pitch about x, yaw
/// about y, roll about z, applied roll first, then pitch, then yaw.
///
/// # Errors
/// [`Error::NonFinite`] naming `angles` (pitch, yaw, roll).
pub fn quaternion_rotation_roll_pitch_yaw(
    pitch: f64,
    yaw: f64,
    roll: f64,
) -> Result<[f64; 4], Error> {
    Ok(from_euler(ROLL_PITCH_YAW, [yaw, pitch, roll])?.to_quaternion(false))
}

/// `XMMatrixRotationRollPitchYaw(pitch, yaw, roll)` as a 4×4 row-vector
/// matrix; see [`quaternion_rotation_roll_pitch_yaw`].
///
/// # Errors
/// [`Error::NonFinite`] naming `angles`.
pub fn matrix_rotation_roll_pitch_yaw(pitch: f64, yaw: f64, roll: f64) -> Result<[f64; 16], Error> {
    Ok(to_xm_matrix(to_matrix(from_euler(
        ROLL_PITCH_YAW,
        [yaw, pitch, roll],
    )?)))
}

/// `XMQuaternionToAxisAngle(q)`: axis and angle of a rotation quaternion.
/// DirectXMath returns the raw vector part as the axis and `2·acos(w)` as
/// the angle; rotkit returns the unit axis and the accurate angle in
/// `[0, π]` (what the seed program obtains after `XMVector3Normalize`).
///
/// # Errors
/// As [`Rotation::from_quaternion`], naming `q`.
pub fn quaternion_to_axis_angle(q: [f64; 4]) -> Result<AxisAngle, Error> {
    Ok(to_axis_angle(Rotation::from_quaternion(q, false)?))
}

/// `XMMatrixRotationAxis(axis, angle)` as a 4×4 row-vector matrix.
///
/// # Errors
/// As [`crate::from_axis_angle`].
pub fn matrix_rotation_axis(axis: [f64; 3], angle: f64) -> Result<[f64; 16], Error> {
    Ok(to_xm_matrix(to_matrix(from_axis_angle(axis, angle)?)))
}

/// `XMMatrixRotationX(angle)`.
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
pub fn matrix_rotation_x(angle: f64) -> Result<[f64; 16], Error> {
    matrix_rotation_axis([1.0, 0.0, 0.0], angle)
}

/// `XMMatrixRotationY(angle)`.
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
pub fn matrix_rotation_y(angle: f64) -> Result<[f64; 16], Error> {
    matrix_rotation_axis([0.0, 1.0, 0.0], angle)
}

/// `XMMatrixRotationZ(angle)`.
///
/// # Errors
/// [`Error::NonFinite`] naming `angle`.
pub fn matrix_rotation_z(angle: f64) -> Result<[f64; 16], Error> {
    matrix_rotation_axis([0.0, 0.0, 1.0], angle)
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
        let from_m =
            quaternion_rotation_matrix([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0]).unwrap();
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
    fn multiply_is_reversed_hamilton_product() {
        // XMQuaternionMultiply(XMQuaternionMultiply(q3, q2), q1) = q1 q2 q3 =
        // (w, x, y, z) (-12, 4, 14, 2), as in the seed's Mathematica example.
        let (q1, q2, q3) = ([1.0, 1.0, 3.0, 2.0], [1.0, 1.0, 0.0, 2.0], [1.0; 4]);
        let r = quaternion_multiply(quaternion_multiply(q3, q2).unwrap(), q1).unwrap();
        assert_eq!(r, [4.0, 14.0, 2.0, -12.0]);
    }
}
