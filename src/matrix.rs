//! Rotation matrices: to and from rotations, and the nearest rotation of a
//! matrix that is not quite one.
//!
//! Matrices act on column vectors (`v' = R v`) and cross the API as 9
//! numbers in row-major order `[r11, r12, r13, r21, ..., r33]`.

use glam::{DMat3, DQuat};

use crate::error::{ensure_finite, Error};
use crate::lanes::Lanes;
use crate::quaternion::{norm_n, normalize4};
use crate::rotation::Rotation;

/// How far from orthonormal a matrix may be, as `‖MᵀM − I‖_F`, and still be
/// read as a rotation (projected to the nearest one). 1e-2 accepts matrices
/// typed to 3 decimals (rounding errors up to 5e-4 per entry give at most
/// about 9e-3) and refuses anything that is really a scaling or a shear,
/// such as `diag(2, 1, 1)`. Pass `orthonormalize` to accept any matrix with
/// positive determinant.
pub const ORTHONORMALITY_TOLERANCE: f64 = 1e-2;

/// Row-major 9 numbers → glam matrix (glam stores columns).
fn from_row_major(m: [f64; 9]) -> DMat3 {
    DMat3::from_cols_array(&m).transpose()
}

fn to_row_major(m: DMat3) -> [f64; 9] {
    m.transpose().to_cols_array()
}

/// The rotation matrix of `r`, 9 numbers row-major, for column vectors.
pub fn to_matrix(r: Rotation) -> [f64; 9] {
    let DQuat { x, y, z, w } = r.quat();
    quaternion_to_matrix([x, y, z, w])
}

/// The matrix of unit quaternion lanes `[x, y, z, w]`, row-major.
#[inline(always)]
pub(crate) fn quaternion_to_matrix<L: Lanes>(q: [L; 4]) -> [L; 9] {
    let [x, y, z, w] = q;
    let (one, two) = (L::splat(1.0), L::splat(2.0));
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    [
        one - two * (yy + zz),
        two * (xy - wz),
        two * (xz + wy),
        two * (xy + wz),
        one - two * (xx + zz),
        two * (yz - wx),
        two * (xz - wy),
        two * (yz + wx),
        one - two * (xx + yy),
    ]
}

/// What [`analyze_matrix`] finds out about a 3×3 matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixAnalysis {
    /// `det M`; +1 for a rotation, −1 for a reflection.
    pub determinant: f64,
    /// `‖MᵀM − I‖_F`: 0 for an orthonormal matrix.
    pub orthonormality_error: f64,
    /// Frobenius distance from `M` to the nearest rotation; NaN when
    /// `det M ≤ 0` (no rotation is nearest in a useful sense).
    pub distance: f64,
}

/// Measures how far `m` (row-major) is from a rotation, without converting.
///
/// # Errors
/// [`Error::NonFinite`] naming `m`.
pub fn analyze_matrix(m: [f64; 9]) -> Result<MatrixAnalysis, Error> {
    ensure_finite("m", &m)?;
    let mm = from_row_major(m);
    let measures = measure(mm);
    let distance = match nearest_rotation(mm) {
        Some(r) => frobenius(mm - r),
        None => f64::NAN,
    };
    Ok(MatrixAnalysis {
        determinant: measures.determinant,
        orthonormality_error: measures.orthonormality_error,
        distance,
    })
}

/// The rotation of matrix `m` (row-major, column vectors).
///
/// A matrix within [`ORTHONORMALITY_TOLERANCE`] of orthonormal is projected
/// to its nearest rotation (the orthogonal polar factor, which minimizes the
/// Frobenius distance); with `orthonormalize`, any matrix with positive
/// determinant is. The quaternion then comes from Shepperd's method: of
/// `4w², 4x², 4y², 4z²` (each a sum of diagonal entries) build the column for
/// the largest, so nothing is divided by a small number — exact 180°
/// rotations (trace −1, where `w = 0`) included.
///
/// # Errors
/// [`Error::NonFinite`] and [`Error::NotRotation`] (a reflection or singular
/// matrix, `det ≤ 0`, always; too far from orthonormal unless
/// `orthonormalize`), naming `m`.
///
/// ```
/// use rotkit::{from_matrix, to_matrix};
/// // 90° about x.
/// let r = from_matrix([1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0], false).unwrap();
/// let [x, _, _, w] = r.to_quaternion(false);
/// assert!((x - 0.5f64.sqrt()).abs() < 2e-16 && (w - 0.5f64.sqrt()).abs() < 2e-16);
/// assert!(from_matrix([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], false).is_err());
/// ```
pub fn from_matrix(m: [f64; 9], orthonormalize: bool) -> Result<Rotation, Error> {
    ensure_finite("m", &m)?;
    let mm = from_row_major(m);
    let Measures {
        positive,
        determinant,
        orthonormality_error,
    } = measure(mm);
    let refuse = Error::NotRotation {
        param: "m",
        determinant,
        orthonormality_error,
        positive_determinant: positive,
    };
    if !positive || (!orthonormalize && orthonormality_error > ORTHONORMALITY_TOLERANCE) {
        return Err(refuse);
    }
    // Exactly orthonormal input (to rounding) needs no projection, and
    // skipping it keeps such matrices to the last bit.
    let rotation = if orthonormality_error <= 8.0 * f64::EPSILON {
        mm
    } else {
        nearest_rotation(mm).ok_or(refuse)?
    };
    shepperd(rotation)
}

/// The largest absolute entry.
fn max_entry(m: DMat3) -> f64 {
    m.to_cols_array().iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// `m` divided by its largest absolute entry (`None` for the zero matrix).
/// Rotation-related properties that ignore a positive scale — the sign of
/// the determinant, the polar factor — are computed on it, out of reach of
/// overflow and underflow.
fn unit_scaled(m: DMat3) -> Option<DMat3> {
    let scale = max_entry(m);
    (scale > 0.0).then(|| DMat3::from_cols_array(&m.to_cols_array().map(|v| v / scale)))
}

/// What the checks need to know about a finite matrix.
struct Measures {
    /// Whether `det M > 0`, decided on the scaled matrix so that neither
    /// `1e-300 · I` nor `1e300 · I` loses its sign.
    positive: bool,
    /// `det M` itself (it may round to 0 or ±∞; only reported).
    determinant: f64,
    /// `‖MᵀM − I‖_F`; +∞ where it overflows.
    orthonormality_error: f64,
}

fn measure(m: DMat3) -> Measures {
    let scale = max_entry(m);
    let scaled_det = unit_scaled(m).map_or(0.0, |u| u.determinant());
    let determinant = if scaled_det == 0.0 {
        0.0
    } else {
        scaled_det * scale * scale * scale
    };
    let error = frobenius(m.transpose() * m - DMat3::IDENTITY);
    Measures {
        positive: scaled_det > 0.0,
        determinant,
        orthonormality_error: if error.is_nan() { f64::INFINITY } else { error },
    }
}

/// Frobenius norm, without overflow or underflow.
fn frobenius(m: DMat3) -> f64 {
    norm_n(&m.to_cols_array())
}

/// The orthogonal polar factor of `m` — the rotation nearest to it in the
/// Frobenius norm — by Higham's scaled Newton iteration
/// `X ← (γX + (γX)⁻ᵀ)/2`, which converges quadratically for any nonsingular
/// matrix. `None` where `det m ≤ 0` (then the polar factor is no rotation).
fn nearest_rotation(m: DMat3) -> Option<DMat3> {
    // The polar factor does not depend on a positive scale.
    let mut x = unit_scaled(m)?;
    if x.determinant().is_nan() || x.determinant() <= 0.0 {
        return None;
    }
    for _ in 0..100 {
        let det = x.determinant();
        if !det.is_finite() || det <= 0.0 {
            return None;
        }
        let inv_t = x.inverse().transpose();
        // Higham's Frobenius-norm scaling, dropped near convergence where it
        // is ≈ 1 and would only add rounding.
        let gamma = (frobenius(inv_t) / frobenius(x)).sqrt();
        let gamma = if (gamma - 1.0).abs() < 1e-3 { 1.0 } else { gamma };
        let next = (x * gamma + inv_t * (1.0 / gamma)) * 0.5;
        let step = frobenius(next - x);
        x = next;
        if step <= 4.0 * f64::EPSILON {
            break;
        }
    }
    Some(x)
}

/// Shepperd's matrix → quaternion for an orthonormal matrix (glam columns).
fn shepperd(m: DMat3) -> Result<Rotation, Error> {
    // Row-major names: rRC = row R, column C.
    let [r11, r21, r31, r12, r22, r32, r13, r23, r33] = m.to_cols_array();
    let four_w2: f64 = 1.0 + r11 + r22 + r33;
    let four_x2 = 1.0 + r11 - r22 - r33;
    let four_y2 = 1.0 - r11 + r22 - r33;
    let four_z2 = 1.0 - r11 - r22 + r33;
    let largest = four_w2.max(four_x2).max(four_y2).max(four_z2);
    // Each line is 4·(that component)·q, as [x, y, z, w].
    let q = if largest == four_w2 {
        [r32 - r23, r13 - r31, r21 - r12, four_w2]
    } else if largest == four_x2 {
        [four_x2, r12 + r21, r13 + r31, r32 - r23]
    } else if largest == four_y2 {
        [r12 + r21, four_y2, r23 + r32, r13 - r31]
    } else {
        [r13 + r31, r23 + r32, four_z2, r21 - r12]
    };
    let [x, y, z, w] = normalize4("m", q)?;
    Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
}

/// The transpose of a row-major 3×3 (used by the DirectX layer).
pub(crate) fn transpose(m: [f64; 9]) -> [f64; 9] {
    to_row_major(from_row_major(m).transpose())
}
