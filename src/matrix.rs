//! Rotation matrices: to and from rotations, and the nearest rotation of a
//! matrix that is not quite one.
//!
//! Matrices act on column vectors (`v' = R v`) and cross the API as 9
//! numbers in row-major order `[r11, r12, r13, r21, ..., r33]`.

use glam::{DMat3, DQuat};

use crate::double_double::{add_scaled, product3, DoubleDouble};
use crate::error::{ensure_finite, Error};
use crate::lanes::{build, each, Lanes, Wide};
use crate::quaternion::{norm2, norm_n};
use crate::rotation::{canonical_sign, Rotation};

/// How far from orthonormal a matrix may be, as `‖MᵀM − I‖_F`, and still be
/// read as a rotation (projected to the nearest one). 1e-2 accepts matrices
/// typed to 3 decimals (rounding errors up to 5e-4 per entry give at most
/// about 9e-3) and refuses anything that is really a scaling or a shear,
/// such as `diag(2, 1, 1)`. Pass `orthonormalize` to accept any matrix with
/// positive determinant.
pub const ORTHONORMALITY_TOLERANCE: f64 = 1e-2;

/// Up to this `‖MᵀM − I‖_F` a matrix counts as orthonormal to rounding: its
/// singular values are within a few ulps of 1. It is read as it is, unless
/// `orthonormalize` asks for its nearest rotation, which one Newton step
/// gives: as it is, Shepperd's method reads it up to 1.1e-15 rad from its
/// nearest rotation (the symmetric part of its error, a few ulps, goes
/// straight into the quaternion), about 4e-16 after the step (4.2e-16 the
/// worst measured); the step made
/// the batch 45% slower, so it is asked for, not taken always.
pub(crate) const ORTHONORMAL_TO_ROUNDING: f64 = 8.0 * f64::EPSILON;

/// Up to this `‖MᵀM − I‖_F` (a float32 matrix is about 1e-7 off) three
/// plain Newton steps reach the nearest rotation: each squares the distance
/// of every singular value from 1 (5e-4 → 1.3e-7 → 8e-15 → rounding).
/// Farther matrices take Higham's scaled iteration ([`nearest_rotation`]).
pub(crate) const NEWTON_LIMIT: f64 = 1e-3;

/// `‖MᵀM − I‖²_F` and `det M` of a row-major matrix, in plain arithmetic:
/// how [`from_matrix`] and the batch decide, identically, which matrices
/// are orthonormal to rounding or near enough for [`newton_polar`]. (For
/// the tolerance and the messages, [`measure`] computes both safely at any
/// scale.)
#[inline(always)]
pub(crate) fn orthonormality<L: Lanes>(m: &[L; 9]) -> (L, L) {
    let one = L::splat(1.0);
    // MᵀM − I, column dot products.
    let dot = |a: usize, b: usize| m[a] * m[b] + m[a + 3] * m[b + 3] + m[a + 6] * m[b + 6];
    let (d11, d22, d33) = (dot(0, 0) - one, dot(1, 1) - one, dot(2, 2) - one);
    let (d12, d13, d23) = (dot(0, 1), dot(0, 2), dot(1, 2));
    let error2 = d11 * d11 + d22 * d22 + d33 * d33 + L::splat(2.0) * (d12 * d12 + d13 * d13 + d23 * d23);
    let [r11, r12, r13, r21, r22, r23, r31, r32, r33] = *m;
    let det = r11 * (r22 * r33 - r23 * r32) - r12 * (r21 * r33 - r23 * r31) + r13 * (r21 * r32 - r22 * r31);
    (error2, det)
}

/// The nearest rotation of a row-major matrix within [`NEWTON_LIMIT`] of
/// orthonormal with positive determinant: Newton steps `X ← (X + X⁻ᵀ)/2`
/// (the polar iteration unscaled, which near the answer converges as fast
/// as Higham's scaled one), `X⁻ᵀ = cof(X)/det X`: three for the lanes in
/// `rough`, farther than [`ORTHONORMAL_TO_ROUNDING`]; for the others one
/// where `polish`, else none.
#[inline(always)]
pub(crate) fn newton_polar<L: Lanes>(m: [L; 9], rough: L::Mask, polish: bool) -> [L; 9] {
    // The two cases written out apart: one branch holding both measured
    // the batch 70% slower (28 against 16.5 ns a matrix).
    if !polish {
        if !L::any(rough) {
            return m;
        }
        let thrice = newton_step(newton_step(newton_step(m)));
        return build(|k| L::select(rough, thrice[k], m[k]));
    }
    let once = newton_step(m);
    if !L::any(rough) {
        return once;
    }
    let thrice = newton_step(newton_step(once));
    build(|k| L::select(rough, thrice[k], once[k]))
}

/// One step of [`newton_polar`]; not inlined, to keep the wasm small.
#[inline(never)]
fn newton_step<L: Lanes>(x: [L; 9]) -> [L; 9] {
    let half = L::splat(0.5);
    let [a, b, c, d, e, f, g, h, i] = x;
    // Cofactor rows: the cross products of the other two rows.
    let cof = [
        e * i - f * h,
        f * g - d * i,
        d * h - e * g,
        h * c - i * b,
        i * a - g * c,
        g * b - h * a,
        b * f - c * e,
        c * d - a * f,
        a * e - b * d,
    ];
    let k = half / (a * cof[0] + b * cof[1] + c * cof[2]);
    std::array::from_fn(|j| half * x[j] + k * cof[j])
}

/// Row-major 9 numbers → glam matrix (glam stores columns).
fn from_row_major(m: [f64; 9]) -> DMat3 {
    DMat3::from_cols_array(&m).transpose()
}

fn to_row_major(m: DMat3) -> [f64; 9] {
    m.transpose().to_cols_array()
}

/// The rotation matrix of `r`, 9 numbers row-major, for column vectors.
///
/// Row-major `[r11, r12, r13, r21, …, r33]`: the columns are the images of
/// the x, y and z axes. Entries are within about 4.4e-16 of the stored
/// quaternion's exact matrix; a quarter turn stored as equal components
/// (`[0, 0, 1, 1]` normalized) gives exact zeros and ±1, but one built from
/// the radian angle `FRAC_PI_2`, which is not exactly π/2, has `z` and `w`
/// an ulp apart and so `r11 = 2.2e-16` (within that bound of its exact
/// 6.1e-17).
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, to_matrix, Rotation};
/// // 90° about z: x goes to y, y to −x.
/// let z90 = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let m = to_matrix(z90);
/// let want = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// assert!(m.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-15));
/// assert!(m[0] != 0.0 && m[0].abs() < 4.4e-16);
/// // From the exact quarter-turn quaternion, the matrix is exact too.
/// let exact = Rotation::from_quaternion([0.0, 0.0, 1.0, 1.0], false).unwrap();
/// assert_eq!(to_matrix(exact), want);
/// assert_eq!(to_matrix(Rotation::IDENTITY), [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
/// ```
#[must_use]
pub fn to_matrix(r: Rotation) -> [f64; 9] {
    let DQuat { x, y, z, w } = r.quat();
    quaternion_to_matrix([x, y, z, w])
}

/// The matrix of unit quaternion lanes `[x, y, z, w]`, row-major: the
/// one kernel of [`to_matrix`] and the batch, so both give the same bits.
///
/// A stored unit quaternion is unit only to rounding, and the textbook
/// diagonal `1 − 2(y² + z²)` turns its norm error into a non-zero entry
/// where the exact one is 0 (the quarter turn `[0, 0, 1, 1]/√2`, one ulp
/// short of unit, gave `r11 = 2.2e-16`). Here the diagonal is
/// `w² + x² − y² − z²` (and its permutations), so every entry is the
/// homogeneous matrix of `q`, which is `|q|²` times the rotation's: zeros
/// stay exact. Multiplying by `1/|q|²` then removes that factor, which
/// would otherwise move the exact ±1 entries (`r33 = c² + s²` of every
/// rotation about z) an ulp off 1. Measured on 200,000 integer quaternions
/// against their exact rational matrices: largest entry error 7.8e-16 →
/// 4.4e-16, exact zeros given non-zero 17 → 4, exact ±1 entries missed
/// 17 → 0.
///
/// An off-diagonal zero of a quarter turn is a sum of products of zeros,
/// which is −0 where one factor is negative (`yz − wx` of `[0, 0, −s, s]`);
/// adding +0 makes it +0 and leaves every other value as it is, so that
/// `deepStrictEqual` and test runners' `toEqual`, which tell −0 from 0,
/// see the zeros they are compared with.
#[inline(always)]
pub(crate) fn quaternion_to_matrix<L: Lanes>(q: [L; 4]) -> [L; 9] {
    let [x, y, z, w] = q;
    let inv = L::splat(1.0) / norm2(&q);
    let two = inv + inv;
    let zero = L::splat(0.0);
    let (xx, yy, zz, ww) = (x * x, y * y, z * z, w * w);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    [
        ((ww + xx) - (yy + zz)) * inv,
        two * (xy - wz) + zero,
        two * (xz + wy) + zero,
        two * (xy + wz) + zero,
        ((ww + yy) - (xx + zz)) * inv,
        two * (yz - wx) + zero,
        two * (xz - wy) + zero,
        two * (yz + wx) + zero,
        ((ww + zz) - (xx + yy)) * inv,
    ]
}

/// What [`analyze_matrix`] finds out about a 3×3 matrix.
///
/// # Examples
///
/// ```
/// use rotkit::analyze_matrix;
/// let a = analyze_matrix([1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]).unwrap();
/// assert_eq!((a.determinant, a.orthonormality_error, a.distance), (1.0, 0.0, 0.0));
/// ```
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
/// Every number of the report is finite, but for the `distance` of a matrix
/// with `det M ≤ 0`, which is NaN: where one would overflow, the matrix is
/// refused instead of reported with an infinity.
///
/// # Errors
/// [`Error::NonFinite`] naming `m`; [`Error::Overflow`] naming `m` where a
/// number of the report does not fit in an f64 — the determinant (entries
/// around 1e103 and beyond: `1e200 · I` has `det = 1e600`), `‖MᵀM − I‖`
/// (entries around 1.3e154 and beyond, or a column that long), or, where
/// the polar iteration cannot run in f64, the distance. (A determinant too
/// small for f64 is reported as 0.) The distance is that of the singular
/// values, to the entries' rounding, also where the matrix is singular to
/// rounding and its nearest rotation therefore not determined.
///
/// # Examples
///
/// ```
/// use rotkit::{analyze_matrix, Error};
/// // A scaling: det 2, ‖MᵀM − I‖ = ‖diag(3, 0, 0)‖ = 3, nearest rotation I at distance 1.
/// let a = analyze_matrix([2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
/// assert!((a.determinant - 2.0).abs() < 1e-15);
/// assert!((a.orthonormality_error - 3.0).abs() < 1e-15);
/// assert!((a.distance - 1.0).abs() < 1e-15);
/// // A reflection: det −1, orthonormal, no nearest rotation (NaN).
/// let r = analyze_matrix([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
/// assert_eq!((r.determinant, r.orthonormality_error), (-1.0, 0.0));
/// assert!(r.distance.is_nan());
/// assert_eq!(analyze_matrix([f64::NAN; 9]), Err(Error::NonFinite { param: "m" }));
/// ```
pub fn analyze_matrix(m: [f64; 9]) -> Result<MatrixAnalysis, Error> {
    ensure_finite("m", &m)?;
    let overflow = Err(Error::Overflow { param: "m" });
    let mm = from_row_major(m);
    let measures = measure(mm);
    if !(measures.determinant.is_finite() && measures.orthonormality_error.is_finite()) {
        return overflow;
    }
    let distance = if measures.positive {
        match distance_from_singular_values(mm)
            .or_else(|| positive_polar_factor(mm).map(|r| frobenius(mm - r)))
        {
            Some(distance) => distance,
            None => return overflow,
        }
    } else {
        f64::NAN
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
/// determinant is. A matrix orthonormal to rounding (a few ulps, as any
/// computed in f64) is read as it is, within 1.1e-15 rad of its nearest
/// rotation; with `orthonormalize` it is projected too, to about 4e-16
/// rad (one Newton step, which the batch pays per item). The quaternion
/// then comes from Shepperd's method: of
/// `4w², 4x², 4y², 4z²` (each a sum of diagonal entries) build the column for
/// the largest, so nothing is divided by a small number — exact 180°
/// rotations (trace −1, where `w = 0`) included.
///
/// # Errors
/// [`Error::NonFinite`] and [`Error::NotRotation`] (a reflection or singular
/// matrix, `det ≤ 0`, always; too far from orthonormal unless
/// `orthonormalize`), naming `m`; a determinant within 2⁻⁹⁸ of the sum
/// of its six terms counts as 0 (singular to 30 digits, where neither the
/// nearest rotation nor whether it is a reflection is determined). Any
/// other matrix with positive determinant is taken with `orthonormalize`,
/// one singular to rounding or with entries 600 orders of magnitude apart
/// included (`R₁ · diag(1, 1, 1e-300) · R₂` gives `R₁R₂` where rounding to
/// f64 left its determinant positive, and is refused as a reflection where
/// it did not; `diag(1e300, 1e-300, 1)` gives `I`), but for
/// [`Error::Overflow`] naming `m` for some whose singular values lie more
/// than about 1e280 apart (`diag(1e300, 1e-300, 1e-300)`, `D R D` with
/// `D = diag(1e80, 1, 1e-80)`), whose polar factor the iteration cannot
/// form in f64.
///
/// # Examples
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
    // A matrix near orthonormal takes the batch's path, the same code.
    // Such a matrix has entries of order 1, so its plain sums are accurate
    // and it is a rotation whatever `orthonormalize` says: the careful
    // measures below are for the others.
    let (q, near) = decode_matrix(m.map(Wide::splat), orthonormalize);
    if Wide::all(near) {
        return Ok(rotation_of(q));
    }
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
    let nearest = to_row_major(positive_polar_factor(mm).ok_or(Error::Overflow { param: "m" })?);
    Ok(rotation_of(decode_matrix(nearest.map(Wide::splat), false).0))
}

/// The nearest rotation to `m`, whose determinant is positive: by
/// [`nearest_rotation`], and where `m` is singular to rounding, so that the
/// iteration cannot proceed in f64, once more from [`with_cofactors`]'s
/// matrix, which has the same polar factor. `None` where neither run can
/// form it in f64 (singular values more than about 1e280 apart).
fn positive_polar_factor(m: DMat3) -> Option<DMat3> {
    nearest_rotation(m).or_else(|| nearest_rotation(with_cofactors(m)))
}

/// `M + cof M` for `M = m/s`, `s` the largest absolute entry of `m`
/// (positive). With `M = U Σ Vᵀ`, `U` and `V` rotations, `cof M =
/// (det M) M⁻ᵀ = U (det Σ) Σ⁻¹ Vᵀ`: where `det m > 0` the sum has the same
/// polar factor `U Vᵀ` and singular values `σᵢ + σⱼσₖ`, the smallest
/// lifted to about the middle one. So a matrix singular to rounding whose
/// two largest singular values are not (`R₁ · diag(1, 1, 1e-300) · R₂`,
/// whose nearest rotation `R₁R₂` is as well determined as any) gets an
/// inverse the iteration can use. The cofactors are 2×2 minors of `M`,
/// computed to rounding of its entries, and what underflows in `m/s`
/// (entries over 1e308 times smaller than the largest) they carry back
/// where it matters: `diag(1e300, 1e-300, 1)` gives `diag(1, 1e-300,
/// 1e-300)`, whose polar factor, `I`, is that of the matrix.
fn with_cofactors(m: DMat3) -> DMat3 {
    let m = unit_scaled(m, max_entry(m));
    m + cofactors(m)
}

/// `m/s`, each entry divided (`1/s` may overflow).
fn unit_scaled(m: DMat3, s: f64) -> DMat3 {
    DMat3::from_cols_array(&m.to_cols_array().map(|e| e / s))
}

/// The distance `√Σ(σᵢ − 1)²` from `m` (`det m > 0`) to its nearest
/// rotation, from its singular values' sum `e₁ = Σσᵢ` as `√(‖m‖² − 2e₁ +
/// 3)`, where that subtraction keeps at least all but two bits (`None`
/// elsewhere: near a rotation, `‖m − R‖` of the polar factor `R` is
/// exact). With `e₂ = Σσᵢσⱼ`, `e₁² = ‖m‖² + 2e₂` and `e₂² = ‖cof m‖² +
/// 2e₁ det m`, a fixed point that each step comes at least 9 times closer
/// to (`det m/(e₁e₂) ≤ 1/9`); the cofactors are 2×2 minors, to rounding
/// of the entries, so `e₁` is too. The polar factor of a matrix singular
/// to rounding is not (by about `ε σ₁/(σ₂ + σ₃)` rad), and `‖m − R‖` with
/// it was 2.5e-5 off in the test's matrices, although the distance moves
/// no more than the entries.
fn distance_from_singular_values(m: DMat3) -> Option<f64> {
    let s = max_entry(m);
    let unit = unit_scaled(m, s);
    let p = frobenius(unit).powi(2);
    let c = frobenius(cofactors(unit)).powi(2);
    let det = determinant(unit).0;
    let mut e1 = 0.0;
    for _ in 0..20 {
        e1 = (p + 2.0 * (c + 2.0 * e1 * det).sqrt()).sqrt();
    }
    // √(s²p − 2se₁ + 3) = t·√(…/t²), t = max(s, 1), so that neither s² nor 3/s² overflows.
    let t = s.max(1.0);
    let (u, v) = (s / t, 1.0 / t);
    let whole = p * u * u + 3.0 * v * v;
    let square = whole - 2.0 * e1 * u * v;
    (square >= 0.25 * whole).then(|| t * square.sqrt())
}

/// The cofactor matrix `cof M = (det M) M⁻ᵀ`: its columns are the cross
/// products of `M`'s other two columns, with no determinant divided by.
#[inline(never)]
fn cofactors(m: DMat3) -> DMat3 {
    DMat3::from_cols(
        m.y_axis.cross(m.z_axis),
        m.z_axis.cross(m.x_axis),
        m.x_axis.cross(m.y_axis),
    )
}

/// The largest absolute entry.
fn max_entry(m: DMat3) -> f64 {
    m.to_cols_array().iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// Where the polar iteration keeps its matrix's largest absolute entry:
/// out of reach of overflow in its products and sums.
const POLAR_RANGE: std::ops::RangeInclusive<f64> = 1e-100..=1e100;

/// `m` times the positive factor that brings its largest absolute entry to
/// the nearer end of [`POLAR_RANGE`] (`m` itself where it is inside), or
/// `None` for the zero matrix. The polar factor ignores a positive scale;
/// scaling to the range's end rather than to 1 keeps entries up to 1e408
/// times smaller than the largest from underflowing to 0, which made
/// `diag(1e200, 1e-200, 1)` (det 1, nearest rotation I) look singular.
fn into_polar_range(m: DMat3) -> Option<DMat3> {
    let largest = max_entry(m);
    let scale = if largest > *POLAR_RANGE.end() {
        0.5 * POLAR_RANGE.end() / largest
    } else if largest < *POLAR_RANGE.start() {
        2.0 * POLAR_RANGE.start() / largest
    } else {
        return (largest > 0.0).then_some(m);
    };
    Some(m * scale)
}

/// What the checks need to know about a finite matrix.
struct Measures {
    /// Whether `det M > 0`, decided without overflow or underflow (see
    /// [`determinant`]), so that neither `1e-300 · I` nor
    /// `diag(1e308, 1, 1)` loses its sign.
    positive: bool,
    /// `det M` itself (it may round to 0 or ±∞; only reported).
    determinant: f64,
    /// `‖MᵀM − I‖_F`; +∞ where it overflows.
    orthonormality_error: f64,
}

/// `x = m · 2^e` with `0.5 ≤ |m| < 1` (or `(0, 0)`), for finite `x`. Not
/// inlined: [`determinant`] calls it 18 times, which inlined were 0.9 KB of
/// the conversions' wasm.
#[inline(never)]
fn split_exponent(x: f64) -> (f64, i32) {
    if x == 0.0 {
        return (0.0, 0);
    }
    // Subnormals first become normal: multiply by 2^64 exactly.
    let (x, bias) = if x.abs() < f64::MIN_POSITIVE {
        (x * 2f64.powi(64), -64)
    } else {
        (x, 0)
    };
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32 - 1022;
    let m = f64::from_bits((x.to_bits() & !(0x7ff << 52)) | (1022 << 52));
    (m, e + bias)
}

/// `m · 2^e` for any `e`, multiplied in two steps so that it rounds to ±∞
/// or 0 only when the result does (`2^e` alone may not be representable).
fn scale2(m: f64, e: i32) -> f64 {
    let half = e / 2;
    m * 2f64.powi(half) * 2f64.powi(e - half)
}

/// `(det M, det M > 0)`. The six products of the Leibniz formula are formed
/// with mantissas and exponents apart, each to 2⁻¹⁰⁴ in double-double, and
/// summed at a common exponent in double-double, so the value is within
/// rounding of the true one (or ±∞ or 0 where that does not fit in f64)
/// however the entries are scaled, and its sign is sure wherever it is
/// above what the products' rounding could make of a zero: 2⁻⁹⁸ of the
/// terms' sum. Below that, where the matrix is singular to 30 digits, the
/// determinant is taken as 0. In f64 the sum was only within about
/// 2⁻⁵² of the terms: a matrix singular to rounding (`R₁ · diag(1, 1,
/// 1e-10) · R₂`, det about 1e-18 after rounding) got either sign, so a
/// reflection could pass for a rotation and a rotation be refused. Not
/// inlined: the measures and the polar iteration share one copy.
#[inline(never)]
fn determinant(m: DMat3) -> (f64, bool) {
    let a = m.transpose().to_cols_array(); // row-major
    let terms = [
        (0, 4, 8, 1.0),
        (1, 5, 6, 1.0),
        (2, 3, 7, 1.0),
        (2, 4, 6, -1.0),
        (1, 3, 8, -1.0),
        (0, 5, 7, -1.0),
    ];
    let parts = terms.map(|(i, j, k, sign)| {
        let ((mi, ei), (mj, ej), (mk, ek)) =
            (split_exponent(a[i]), split_exponent(a[j]), split_exponent(a[k]));
        (product3(sign * mi, mj, mk), ei + ej + ek)
    });
    let Some(top) = parts
        .iter()
        .filter(|(p, _)| p.value() != 0.0)
        .map(|(_, e)| *e)
        .max()
    else {
        return (0.0, false);
    };
    // Terms more than 200 binary orders below the largest are below the
    // line drawn for the sign: they change neither.
    let (mut sum, mut size) = (DoubleDouble::ZERO, 0.0);
    for (p, e) in parts {
        if p.value() != 0.0 && top - e < 200 {
            let scale = 2f64.powi(e - top);
            sum = add_scaled(sum, p, scale);
            size += p.value().abs() * scale;
        }
    }
    let value = sum.value();
    if value.abs() <= size * 2f64.powi(-98) {
        return (0.0, false);
    }
    let (ms, es) = split_exponent(value);
    (scale2(ms, es + top), value > 0.0)
}

fn measure(m: DMat3) -> Measures {
    let (determinant, positive) = determinant(m);
    let error = frobenius(m.transpose() * m - DMat3::IDENTITY);
    Measures {
        positive,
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
    let mut x = into_polar_range(m)?;
    for _ in 0..100 {
        // Each step may grow or shrink the scale (X ← γX/2 + X⁻ᵀ/2γ); bring
        // it back before the determinant or inverse can overflow.
        if !POLAR_RANGE.contains(&max_entry(x)) {
            x = into_polar_range(x)?;
        }
        // X⁻ᵀ from the column-scaled Y = X D⁻¹ (D = diag of the columns'
        // largest entries c_j): X⁻ᵀ = Y⁻ᵀ D⁻¹ = cof(Y) D⁻¹ / det Y. It is
        // carried as κX⁻ᵀ with κ = min c_j, and Higham's Frobenius-norm
        // scaling γ = √(‖X⁻¹‖/‖X‖) only as γ and κγ, so that neither a
        // determinant like 1e-616 (diag(1, 1e-308, 1e-308)) nor 1/c_j
        // is ever formed.
        let cols = [x.x_axis, x.y_axis, x.z_axis];
        let c = cols.map(|col| col.abs().max_element());
        if c.iter().any(|v| v.is_nan() || *v <= 0.0) {
            return None;
        }
        let y = DMat3::from_cols(cols[0] / c[0], cols[1] / c[1], cols[2] / c[2]);
        // Its sign and value to 2⁻⁹⁸ (see `determinant`): glam's f64 one
        // gave either sign for a matrix singular to rounding, which ended
        // the iteration there.
        let (det_y, positive) = determinant(y);
        if !positive {
            return None;
        }
        let kappa = c[0].min(c[1]).min(c[2]);
        let k = [0, 1, 2].map(|j| kappa / c[j] / det_y);
        let cof = cofactors(y);
        let inv_t_k = DMat3::from_cols(cof.x_axis * k[0], cof.y_axis * k[1], cof.z_axis * k[2]);
        let ratio = (frobenius(inv_t_k) / frobenius(x)).sqrt();
        let root_kappa = kappa.sqrt();
        // Near convergence γ ≈ 1; dropping it there only saves rounding.
        let (gamma, kappa_gamma) = if (ratio / root_kappa - 1.0).abs() < 1e-3 {
            (1.0, kappa)
        } else {
            (ratio / root_kappa, ratio * root_kappa)
        };
        if !(gamma.is_finite() && kappa_gamma.is_finite() && kappa_gamma > 0.0) {
            return None;
        }
        let next = (x * gamma + inv_t_k * (1.0 / kappa_gamma)) * 0.5;
        let step = frobenius(next - x);
        x = next;
        if step <= 4.0 * f64::EPSILON {
            break;
        }
    }
    Some(x)
}

/// The unit quaternion `[x, y, z, w]` (its sign as it comes) of matrix
/// lanes within [`NEWTON_LIMIT`] of orthonormal with positive determinant,
/// and those lanes: [`newton_polar`] to the nearest rotation (those
/// orthonormal to rounding only where `polish`), then Shepperd's method
/// without branches (all four candidate columns are formed
/// and the one for the largest of 4w², 4x², 4y², 4z² is selected, w, then
/// x, then y first on ties), so that nothing is divided by a small number.
/// Not inlined: the one copy that [`from_matrix`] and the batch share, so
/// that they give the same bits.
#[inline(never)]
pub(crate) fn decode_matrix(m: [Wide; 9], polish: bool) -> ([Wide; 4], <Wide as Lanes>::Mask) {
    let one = Wide::splat(1.0);
    let (error2, det) = orthonormality(&m);
    let near = Wide::and(
        error2.le(Wide::splat(NEWTON_LIMIT * NEWTON_LIMIT)),
        Wide::splat(0.0).lt(det),
    );
    // Near but not orthonormal to rounding: these need three Newton steps.
    // Most data is orthonormal to rounding, so only a pair with such a
    // matrix in it pays for them.
    let rough = Wide::and(
        near,
        Wide::splat(ORTHONORMAL_TO_ROUNDING * ORTHONORMAL_TO_ROUNDING).lt(error2),
    );
    let [r11, r12, r13, r21, r22, r23, r31, r32, r33] = newton_polar(m, rough, polish);
    let t = [
        one + r11 + r22 + r33,
        one + r11 - r22 - r33,
        one - r11 + r22 - r33,
        one - r11 - r22 + r33,
    ];
    let (sx, sy, sz) = (r32 - r23, r13 - r31, r21 - r12);
    let (pxy, pxz, pyz) = (r12 + r21, r13 + r31, r23 + r32);
    // Each is 4·(that component)·q, as [x, y, z, w].
    let columns = [
        [sx, sy, sz, t[0]],
        [t[1], pxy, pxz, sx],
        [pxy, t[2], pyz, sy],
        [pxz, pyz, t[3], sz],
    ];
    let w_max = Wide::and(Wide::and(t[1].le(t[0]), t[2].le(t[0])), t[3].le(t[0]));
    let x_max = Wide::and(t[2].le(t[1]), t[3].le(t[1]));
    let y_max = t[3].le(t[2]);
    let q: [Wide; 4] = build(|k| {
        Wide::select(
            w_max,
            columns[0][k],
            Wide::select(
                x_max,
                columns[1][k],
                Wide::select(y_max, columns[2][k], columns[3][k]),
            ),
        )
    });
    // `near` bounds ‖MᵀM − I‖, which is NaN or ∞ unless every entry is finite.
    (unit_column(q), near)
}

/// The rotation of [`decode_matrix`]'s quaternion (lane 0).
fn rotation_of(q: [Wide; 4]) -> Rotation {
    // Its sign made canonical on the lanes it is in (through
    // `Rotation::from_unit`, out of them and back, a single `fromMatrix`
    // took 5 ns more).
    let [x, y, z, w] = canonical_sign(q).map(|c| c.lane(0));
    Rotation::from_canonical(DQuat::from_xyzw(x, y, z, w))
}

/// The unit quaternion of a Shepperd column `4·|q_max|·q` (never unit, and
/// far from zero for the matrices [`decode_matrix`] takes): one division by
/// its norm and four products. (Four divisions cost the batch 15%; the
/// reciprocal rounds by at most an ulp more.)
#[inline(always)]
fn unit_column<L: Lanes>(q: [L; 4]) -> [L; 4] {
    let inv = L::splat(1.0) / norm2(&q).sqrt();
    each(q, |c| c * inv)
}

/// The transpose of a row-major 3×3 (used by the DirectX layer).
pub(crate) fn transpose(m: [f64; 9]) -> [f64; 9] {
    to_row_major(from_row_major(m).transpose())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_steps_reach_the_nearest_rotation_up_to_their_limit() {
        // Rotations disturbed by up to `d` per entry, from rounding noise
        // to float32 data to the limit: three Newton steps give Higham's
        // converged polar factor, to rounding.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut worst: f64 = 0.0;
        for d in [1e-15, 1e-12, 1e-9, 6e-8, 1e-6, 1e-5, 1.5e-4] {
            for _ in 0..2000 {
                let q = [uniform(), uniform(), uniform(), uniform()];
                let r = to_matrix(Rotation::from_quaternion(q, false).unwrap());
                let m = r.map(|v| v + d * uniform());
                let (error2, det) = orthonormality(&m);
                if !(error2 <= NEWTON_LIMIT * NEWTON_LIMIT && det > 0.0) {
                    continue;
                }
                let newton = from_row_major(newton_polar(m, true, false));
                let higham = nearest_rotation(from_row_major(m)).unwrap();
                let diff = frobenius(newton - higham);
                let orth = frobenius(newton.transpose() * newton - DMat3::IDENTITY);
                assert!(
                    diff <= 4.0 * f64::EPSILON && orth <= 4.0 * f64::EPSILON,
                    "d {d}: {diff:e} {orth:e}"
                );
                worst = worst.max(diff);
            }
        }
        println!("Newton vs Higham: worst {worst:e}");
    }

    #[test]
    fn quarter_and_half_turns_have_exact_matrices() {
        // [x, y, z, w] (normalized by from_quaternion, so one ulp off unit)
        // and the exact matrix, row-major. The textbook diagonal gave
        // 2.2e-16 for the zeros of the quarter turns and 0.9999999999999998
        // for their ±1 entries.
        let cases: [([f64; 4], [f64; 9]); 8] = [
            (
                [0.0, 0.0, 1.0, 1.0],
                [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            ),
            (
                [0.0, 0.0, -1.0, 1.0],
                [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            ),
            (
                [1.0, 0.0, 0.0, 1.0],
                [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
            ),
            (
                [0.0, 1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
            ),
            (
                [0.0, 3.0, 0.0, -3.0],
                [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0],
            ),
            // 120° about (1, 1, 1): x → y → z → x.
            (
                [1.0, 1.0, 1.0, 1.0],
                [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            ),
            // 180° about (1, 1, 0): 2nnᵀ − I.
            (
                [1.0, 1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0],
            ),
            (
                [0.0, 0.0, 0.0, 1.0],
                [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            ),
        ];
        for (q, want) in cases {
            let r = Rotation::from_quaternion(q, false).unwrap();
            assert_eq!(to_matrix(r), want, "{q:?} (stored {:?})", r.to_quaternion(false));
        }
    }

    #[test]
    fn orthonormalize_takes_matrices_with_entries_far_apart() {
        let diag = |a: f64, b: f64, c: f64| [a, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, c];
        // det = 1, nearest rotation I: scaled to a largest entry of 1, the
        // 1e-200 underflowed and the matrix looked singular.
        let i = from_matrix(diag(1e200, 1e-200, 1.0), true).unwrap();
        assert_eq!(i.to_quaternion(false), [0.0, 0.0, 0.0, 1.0]);
        // R · diag(1e200, 1, 1e-200) has the polar factor R.
        let r = crate::from_euler(
            crate::EulerSequence::parse("seq", "ZYX").unwrap(),
            [0.3, -0.2, 0.1],
        )
        .unwrap();
        let m = to_matrix(r);
        let scaled: [f64; 9] = std::array::from_fn(|k| m[k] * [1e200, 1.0, 1e-200][k % 3]);
        assert!(from_matrix(scaled, true).unwrap().angle_to(r) <= 1e-15);
        // Entries 600 orders of magnitude apart: the nearest rotation of
        // a positive diagonal is I all the same.
        let far = from_matrix(diag(1e300, 1e-300, 1.0), true).unwrap();
        assert_eq!(far.to_quaternion(false), [0.0, 0.0, 0.0, 1.0]);
        // And with two entries subnormal.
        let tiny = from_matrix(diag(1.0, 1e-310, 1e-310), true).unwrap();
        assert_eq!(tiny.to_quaternion(false), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(
            analyze_matrix(diag(1e300, 1e-300, 1.0)),
            Err(Error::Overflow { param: "m" })
        );
    }

    #[test]
    fn orthonormalize_takes_matrices_singular_to_rounding() {
        // R₁ · diag(σ) · R₂ with the smallest σ below the rounding of the
        // others: the iteration's inverse lost its determinant's sign in
        // f64, and the matrix was refused as an overflow. Rounded, it has
        // either sign of determinant; where it is positive, its nearest
        // rotation is R₁R₂ to about 1/(σ₂ + σ₃) times the entries' rounding.
        let seq = crate::EulerSequence::parse("seq", "ZYX").unwrap();
        let r1 = crate::from_euler(seq, [0.3, -1.2, 2.1]).unwrap();
        let r2 = crate::from_euler(seq, [-2.5, 0.4, 0.9]).unwrap();
        let (m1, m2) = (from_row_major(to_matrix(r1)), from_row_major(to_matrix(r2)));
        let mut taken = 0;
        for sigma in [
            [1.0, 1.0, 1e-300],
            [1e150, 1e150, 1e-150],
            [1.0, 0.5, 0.0],
            [1.0, 1e-3, 1e-17],
            [3.0, 1.0, -1e-18],
        ] {
            for turn in 0..8 {
                let spin = crate::from_euler(seq, [0.1 * f64::from(turn), 0.0, 0.0]).unwrap();
                let m = to_row_major(
                    m1 * DMat3::from_diagonal(glam::DVec3::from_array(sigma))
                        * from_row_major(to_matrix(spin))
                        * m2,
                );
                let want = r1.multiply(spin).multiply(r2);
                match from_matrix(m, true) {
                    Ok(got) => {
                        let bound = 16.0 * f64::EPSILON * sigma[0] / (sigma[1] + sigma[2]);
                        assert!(
                            got.angle_to(want) <= bound,
                            "{sigma:?} {turn}: {:e} > {bound:e}",
                            got.angle_to(want)
                        );
                        taken += 1;
                    }
                    Err(e) => assert!(!measure(from_row_major(m)).positive, "{sigma:?} {turn}: {e:?}"),
                }
            }
        }
        assert!(taken >= 12, "{taken} of 40 had a positive determinant");
    }

    #[test]
    fn analyze_matrix_distance_is_that_of_the_singular_values() {
        // R₁·diag(σ)·R₂ over every conditioning, singular to rounding
        // included, where the polar factor is not determined but the
        // distance √Σ(σᵢ − 1)² is, to the entries' rounding (ε·σ₁).
        use crate::random::{random_rotation, SplitMix64};
        let mut g = SplitMix64::new(0x9e37_79b9_7f4a_7c15);
        let mut worst: f64 = 0.0;
        for k in 0..3000 {
            let r1 = from_row_major(to_matrix(random_rotation(&mut g)));
            let r2 = from_row_major(to_matrix(random_rotation(&mut g)));
            let s1 = 10f64.powf(4.0 * g.next_f64() - 2.0);
            let s2 = s1 * 10f64.powf(-20.0 * g.next_f64());
            let s3 = if k % 3 == 0 { s2 } else { s2 * g.next_f64() };
            let m = to_row_major(r1 * DMat3::from_diagonal(glam::DVec3::new(s1, s2, s3)) * r2);
            let Ok(a) = analyze_matrix(m) else { continue };
            if a.distance.is_nan() {
                continue;
            }
            let want = ((s1 - 1.0).powi(2) + (s2 - 1.0).powi(2) + (s3 - 1.0).powi(2)).sqrt();
            worst = worst.max((a.distance - want).abs() / (f64::EPSILON * s1.max(want)));
        }
        assert!(worst <= 8.0, "{worst} ε");
    }

    #[test]
    fn analyze_matrix_refuses_what_it_cannot_report() {
        let overflow = Err(Error::Overflow { param: "m" });
        let diag = |a: f64, b: f64, c: f64| [a, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, c];
        // 1e200·I: det = 1e600 and ‖MᵀM − I‖ ≈ √3·1e400 do not fit; both
        // were reported as +∞.
        assert_eq!(analyze_matrix(diag(1e200, 1e200, 1e200)), overflow);
        // The determinant alone (1e360; ‖MᵀM − I‖ = √3·1e240 fits), also
        // negative.
        assert_eq!(analyze_matrix(diag(1e120, 1e120, 1e120)), overflow);
        assert_eq!(analyze_matrix(diag(-1e120, 1e120, 1e120)), overflow);
        // ‖MᵀM − I‖ alone (1e320; det = 1).
        assert_eq!(analyze_matrix(diag(1e160, 1e-160, 1.0)), overflow);
        // Columns whose products overflow with opposite signs (∞ − ∞).
        assert_eq!(
            analyze_matrix([1e200, 1e200, 0.0, 1e200, -1e200, 0.0, 0.0, 0.0, 1.0]),
            overflow
        );
        // Up to the limits, the values themselves.
        let close = |got: f64, want: f64| (got - want).abs() <= 4.0 * f64::EPSILON * want.abs();
        let a = analyze_matrix(diag(1e100, 1e100, 1e100)).unwrap();
        assert!(close(a.determinant, 1e300), "{a:?}");
        assert!(close(a.orthonormality_error, 3f64.sqrt() * 1e200), "{a:?}");
        assert!(close(a.distance, 3f64.sqrt() * 1e100), "{a:?}");
        // A reflection: its documented NaN distance, finite measures.
        let r = analyze_matrix(diag(-1.0, 1.0, 1.0)).unwrap();
        assert!(r.determinant == -1.0 && r.orthonormality_error == 0.0 && r.distance.is_nan());
        // Tiny: the determinant underflows to 0, the rest is finite.
        let t = analyze_matrix(diag(1e-300, 1e-300, 1e-300)).unwrap();
        assert!(
            t.determinant == 0.0 && close(t.orthonormality_error, 3f64.sqrt()),
            "{t:?}"
        );
        assert!(close(t.distance, 3f64.sqrt()), "{t:?}");
    }

    #[test]
    fn determinant_keeps_sign_and_value_at_any_scale() {
        let diag = |a: f64, b: f64, c: f64| DMat3::from_diagonal(glam::DVec3::new(a, b, c));
        assert_eq!(determinant(diag(1e308, 1.0, 1.0)), (1e308, true));
        assert!(determinant(diag(1.0, 1e-308, 1e-308)).1);
        assert_eq!(determinant(diag(-1.0, 5e-324, 1.0)), (-5e-324, false));
        assert_eq!(determinant(diag(1e200, 1e200, 1.0)), (f64::INFINITY, true));
        assert_eq!(determinant(DMat3::ZERO), (0.0, false));
        // Singular to rounding: the sign of the exact (rational) determinant,
        // which an f64 sum of the six terms gave either way; within 2⁻⁹⁸ of
        // the terms, 0.
        let reflection = from_row_major([
            -0.0014765292335403475,
            0.09484350773098943,
            -0.7026417365231801,
            0.3831433261673012,
            -0.9137005229237803,
            0.011347962724089191,
            0.07281331044183002,
            -0.08111890103226074,
            -0.7096751612396296,
        ]);
        let (d, positive) = determinant(reflection);
        assert!(!positive && (d / -1.9768833e-18 - 1.0).abs() < 1e-6, "{d:e}");
        let rotation = from_row_major([
            0.02362000488943038,
            0.8611128540005092,
            0.01295008971263372,
            0.00264560883581502,
            0.09645077693446984,
            0.00145050226101061,
            0.013665469745894712,
            0.4982010713088102,
            0.007492338069617182,
        ]);
        let (d, positive) = determinant(rotation);
        assert!(positive && (d / 1e-20 - 1.0).abs() < 1e-6, "{d:e}");
        let rank1 = from_row_major([
            -0.1691610207520649,
            -0.5065500800337682,
            -0.49565520980993477,
            -0.03947038863911838,
            -0.11819347291249614,
            -0.11565136977315787,
            -0.1540399325030587,
            -0.46127021337962754,
            -0.4513492217324521,
        ]);
        assert_eq!(determinant(rank1), (0.0, false));
        // Ordinary matrices: the same value as glam's to rounding.
        let m = DMat3::from_cols_array(&[0.3, -1.2, 0.5, 2.0, 0.1, -0.7, 0.4, 0.9, 1.1]);
        let (d, positive) = determinant(m);
        assert!((d - m.determinant()).abs() <= 4.0 * f64::EPSILON * d.abs() && positive == (d > 0.0));
    }
}
