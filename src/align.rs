//! Rotations that align directions: the smallest rotation taking one vector
//! to another ([`from_unit_vectors`]), and the rotation that best aligns two
//! sets of vectors ([`align_vectors`], Wahba's problem).

use crate::double_double::{two_product, DoubleDouble};
use crate::eigen::symmetric_eigen;
use crate::error::{ensure_finite, Error};
use crate::kernels::{atan2_f64, sin_cos_f64};
use crate::quaternion::norm3_lanes;
use crate::rotation::Rotation;
use glam::{DQuat, DVec3};

/// The smallest rotation taking the direction of `a` to the direction of
/// `b` (any non-zero finite lengths): the rotation about `a × b` by the angle
/// between them.
///
/// Exact where the answer is: `a` parallel to `b` gives the identity, and
/// `a` = −`b` (antiparallel) gives the half turn about a deterministic axis
/// perpendicular to `a`: `a × e`, normalized, for the coordinate axis `e`
/// least aligned with `a` (the first such one on a tie: x, then y, then z).
/// Accurate (to a few 1e-16 rad) everywhere else, including within 1e-8 rad
/// of antiparallel, where the textbook half-vector formula `normalize(a + b)`
/// and the form `[a × b, 1 + a·b]` lose their digits:
/// - a vector of length outside about 1e±30 is first scaled by a power of
///   two (exactly), so nothing overflows or underflows; such scales change
///   no bit of the result (short of subnormal components);
/// - within 30° of antiparallel, `a × b` is computed with exact products
///   (Veltkamp–Dekker), so its small components keep their relative
///   precision (elsewhere their rounding moves the result by about 1e-16
///   rad);
/// - the quaternion is `[a × b, |a||b| + a·b]` normalized, with the scalar
///   computed as `|a × b|² / (|a||b| − a·b)` when `a·b < 0`: the same number
///   without the cancellation (there `a × b` is taken from `a` and `b`
///   2^400 times longer, and divided by `|a × b|` rather than squared, so
///   that nothing underflows).
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `a` or `b`.
///
/// # Examples
///
/// ```
/// use rotkit::align::from_unit_vectors;
/// let r = from_unit_vectors([1.0, 0.0, 0.0], [0.0, 2.0, 0.0]).unwrap();
/// let [x, y, z, w] = r.to_quaternion(false);
/// assert!(x == 0.0 && y == 0.0 && (z - 0.5f64.sqrt()).abs() < 2e-16 && (w - 0.5f64.sqrt()).abs() < 2e-16);
/// // Antiparallel: the least aligned axis of z is x, and z × x = y.
/// let half = from_unit_vectors([0.0, 0.0, 1.0], [0.0, 0.0, -3.0]).unwrap();
/// assert_eq!(half.to_quaternion(false), [0.0, 1.0, 0.0, 0.0]);
/// ```
pub fn from_unit_vectors(a: [f64; 3], b: [f64; 3]) -> Result<Rotation, Error> {
    let mut v = [a, b];
    for (v, param) in v.iter_mut().zip(["a", "b"]) {
        if !ordinary(*v) {
            *v = scaled(param, *v)?;
        }
    }
    let [a, b] = v;
    let (aa, bb, d) = (dot(a, a), dot(b, b), dot(a, b));
    let r = (aa * bb).sqrt();
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let c2 = dot(c, c);
    // Near antiparallel the rotation's axis is the direction of the small
    // a × b, which the products' rounding (about ε|a||b|) would turn by
    // ε / sin θ: there (sin θ < ½) the products are made exact.
    if d < 0.0 && 4.0 * c2 < aa * bb {
        // The small a × b with exact products, scaled so that it is never
        // below the normal range (`ordinary` leaves a and b within 2^±100
        // of unit, as `scaled_cross` needs).
        let c = scaled_cross(a, b);
        if c == [0.0; 3] {
            // Antiparallel: the half turn about a × e.
            let e = least_aligned(a);
            let mut axis = [0.0; 3];
            axis[(e + 1) % 3] = a[(e + 2) % 3];
            axis[(e + 2) % 3] = -a[(e + 1) % 3];
            let [x, y, z] = axis;
            return Rotation::from_quaternion([x, y, z, 0.0], false);
        }
        // [a × b, |a × b|²/(r − d)] divided by |a × b|, which is not
        // squared (|a × b|² underflows below about 1e-154, where it made
        // a vector 1e-200 off antiparallel read as antiparallel, and one
        // 1.6e-162 off a quaternion of norm 0.71).
        let nc = norm3_lanes(c);
        let t = nc / ((r - d) * CROSS_SCALE);
        let n = (1.0 + t * t).sqrt();
        let [x, y, z] = c.map(|v| v / nc / n + 0.0);
        return Ok(Rotation::from_canonical(DQuat::from_xyzw(x, y, z, t / n)));
    }
    let w = if d >= 0.0 { r + d } else { c2 / (r - d) };
    // w > 0: the quaternion is canonical once a −0 is made +0.
    let n = (c2 + w * w).sqrt();
    let [x, y, z] = c.map(|v| v / n + 0.0);
    Ok(Rotation::from_canonical(DQuat::from_xyzw(x, y, z, w / n)))
}

/// The result of [`align_vectors`].
///
/// # Examples
///
/// ```
/// use rotkit::{align_vectors, from_axis_angle};
/// let r = from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap();
/// let b = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
/// let a = b.map(|v| r.apply(v).unwrap());
/// let fit = align_vectors(&a, &b, None).unwrap();
/// assert!(fit.rotation.approx_eq(r, 1e-15));
/// assert!(fit.rssd < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alignment {
    /// The rotation `R` that best takes `b` to `a` (`a ≈ R b`).
    pub rotation: Rotation,
    /// The *root sum* of squared distances, `√(Σ wᵢ ‖aᵢ − R bᵢ‖²)`, with
    /// the infinitely weighted pair left out (it is matched exactly in
    /// direction; a difference of lengths there is not counted). SciPy
    /// called this `rmsd` before 1.11 and renamed it `rssd`, because it is
    /// not a mean: it grows with the number of pairs and with the weights.
    /// Computed from the residuals themselves (SciPy subtracts `2 Σ sᵢ`
    /// from `Σ wᵢ(‖aᵢ‖² + ‖bᵢ‖²)`, which cancels to about `√ε` times the
    /// vectors' size when the fit is close: rotkit's is accurate to
    /// rounding down to 0). `+∞` where it exceeds f64::MAX (vectors near
    /// 1e300 with weights of 1e100, say); the rotation is unaffected.
    pub rssd: f64,
    /// SciPy's sensitivity matrix (3×3, row-major, symmetric): the
    /// covariance of the rotation estimate's error, as a small rotation
    /// vector in frame A, per unit of observation variance,
    /// `mean(w) / ζ · (κ I + B Bᵀ)` with `B = Σ wᵢ aᵢ bᵢᵀ`, its singular
    /// values `s₁ ≥ s₂ ≥ s₃` (`s₃` negated when `det B < 0`),
    /// `ζ = (s₁+s₂)(s₂+s₃)(s₃+s₁)` and `κ = s₁s₂ + s₂s₃ + s₃s₁` (Markley
    /// 1993). Multiply by the observations' (harmonic-mean) variance to get
    /// the covariance. `None` where it has no meaning or is infinite: one
    /// pair, an infinite weight (SciPy raises for both), or a rotation that
    /// is not unique (`unique == false`).
    pub sensitivity: Option<[f64; 9]>,
    /// Whether the data determine the best rotation to f64 precision. It is
    /// false where SciPy warns "Optimal rotation is not uniquely or poorly
    /// defined": `s₂ + s₃ < 1e-16 s₁` for the singular values of
    /// `B = Σ wᵢ aᵢ bᵢᵀ` (`s₃` signed by `det B`), computed from `B` in
    /// double-double, e.g. pairs within about 1e-8 of collinear; and where
    /// every secondary pair lies along the infinitely weighted one. The
    /// rotation is then still the best for the data as given, to what they
    /// resolve (about 2⁻¹⁰⁴ `s₁/(s₂ + s₃)` rad), except where the data
    /// leave a rotation free to rounding (`s₂ + s₃` under 2⁻⁹⁶ `s₁`: all
    /// pairs on one line): then it is the *smallest* of the best rotations
    /// (nearest the identity: for collinear sets, the [`from_unit_vectors`]
    /// rotation of their common direction), deterministically, where SciPy
    /// returns whichever one its SVD happens to give.
    pub unique: bool,
}

/// The rotation `R` that best aligns the vectors `b` to the vectors `a`:
/// it minimizes `½ Σ wᵢ ‖aᵢ − R bᵢ‖²` (Wahba's problem), so `aᵢ ≈ R bᵢ`.
/// SciPy's `Rotation.align_vectors(a, b, weights, return_sensitivity)`,
/// 1.17. The vectors' lengths act as weights too (normalize them to weigh
/// directions only). `weights` default to 1.
///
/// - **One pair**: the smallest rotation taking `b₀` to `a₀`, i.e.
///   `from_unit_vectors(b₀, a₀)` (as SciPy); `rssd = √(w₀ ‖a₀ − R b₀‖²)`,
///   which is `√w₀ · |‖a₀‖ − ‖b₀‖|` (0 for equal lengths), or 0 when `w₀` is
///   infinite; no sensitivity.
/// - **One weight +∞**: that pair is matched exactly in direction (the
///   smallest rotation between them), then the rotation about it that best
///   aligns the other pairs is added (the "align-constrain" solution, the
///   limit of the weight going to infinity), as SciPy does; no sensitivity.
///   If the other pairs leave that angle free (all along the primary pair,
///   or all of zero weight), the angle is 0 and `unique` is false.
/// - **Otherwise**: Davenport's q-method, the eigenvector of the largest
///   eigenvalue of the 4×4 matrix `K` built from `B = Σ wᵢ aᵢ bᵢᵀ`, by
///   Jacobi, refined by Newton steps computed in double-double (see
///   `refined`): within a few 1e-16 rad of the best rotation of the data
///   as given (tested against an 80-digit SVD), nearly collinear pairs
///   included, where the eigenvector alone (like SciPy's SVD of `B` formed
///   in f64) loses `ε/d²` for pairs `d` apart, and below `d` ≈ 3e-7 any
///   angle about their direction (then the angle comes from `B` in
///   double-double: see `about_soft_axis`). Collinear or otherwise
///   degenerate sets give the smallest of the best rotations with
///   `unique == false` (see [`Alignment::unique`]); SciPy there returns an
///   SVD-dependent one. Vectors of zero length are allowed
///   and count for nothing (as in SciPy); if nothing is left (`B = 0`), the
///   identity.
///
/// Vectors and weights are scaled by powers of two (exactly) before use,
/// so lengths from 1e-300 to 1e300 work; `rssd` and, with an infinite
/// weight, the angle about the primary pair take each pair at its own
/// scale, so a pair far shorter than the others (1e-300 beside 1e300)
/// still counts as its length says.
///
/// # Errors
/// - [`Error::Empty`] naming `a` when there are no pairs;
/// - [`Error::Length`] naming `b` (or `weights`) when its length is not
///   `a`'s (SciPy accepts any number of weights for one pair; rotkit wants
///   one);
/// - [`Error::NonFinite`] naming `a` or `b`;
/// - [`Error::InvalidWeight`] for a negative or NaN weight or −∞;
/// - [`Error::InfiniteWeights`] for two or more weights of +∞ (as SciPy);
/// - [`Error::ZeroWeights`] when every weight is 0 (SciPy returns the
///   identity, or for one pair the rotation as if weighted 1);
/// - [`Error::ZeroNorm`] naming `a` or `b` when the single pair's, or the
///   infinitely weighted pair's, vector is zero (SciPy: "Cannot align zero
///   length primary vectors").
///
/// # Examples
///
/// ```
/// use rotkit::align::align_vectors;
/// // SciPy's example: b rotated onto a, with noise in two pairs.
/// let a = [[0.0, 1.0, 0.0], [0.0, 1.0, 1.0], [0.0, 1.0, 1.0]];
/// let b = [[1.0, 0.0, 0.0], [1.0, 1.1, 0.0], [1.0, 0.9, 0.0]];
/// let fit = align_vectors(&a, &b, None).unwrap();
/// let m = rotkit::to_matrix(fit.rotation);
/// let want = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
/// assert!(m.iter().zip(want).all(|(x, y)| (x - y).abs() < 1e-15));
/// assert!((fit.rssd - 0.02f64.sqrt()).abs() < 1e-15);
/// let s = fit.sensitivity.unwrap();
/// let want = [0.2, 0.0, 0.0, 0.0, 1.5, 1.0, 0.0, 1.0, 1.0];
/// assert!(s.iter().zip(want).all(|(x, y)| (x - y).abs() < 1e-14));
/// assert!(fit.unique);
/// ```
pub fn align_vectors(a: &[[f64; 3]], b: &[[f64; 3]], weights: Option<&[f64]>) -> Result<Alignment, Error> {
    let n = a.len();
    if n == 0 {
        return Err(Error::Empty { param: "a" });
    }
    if b.len() != n {
        return Err(Error::Length {
            param: "b",
            len: b.len(),
            expected: n,
            multiple: false,
        });
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::Length {
                param: "weights",
                len: w.len(),
                expected: n,
                multiple: false,
            });
        }
    }
    let weight = |i: usize| weights.map_or(1.0, |w| w[i]);
    // Validation, and the largest components and finite weight for the
    // power-of-two scales.
    let (mut max_a, mut max_b, mut max_w) = (0.0f64, 0.0f64, 0.0f64);
    let mut infinite = None;
    for i in 0..n {
        ensure_finite("a", &a[i])?;
        ensure_finite("b", &b[i])?;
        max_a = a[i].iter().fold(max_a, |m, c| m.max(c.abs()));
        max_b = b[i].iter().fold(max_b, |m, c| m.max(c.abs()));
        let w = weight(i);
        if w.is_nan() || w < 0.0 {
            return Err(Error::InvalidWeight { param: "weights" });
        }
        if w == f64::INFINITY {
            if infinite.is_some() {
                return Err(Error::InfiniteWeights { param: "weights" });
            }
            infinite = Some(i);
        } else {
            max_w = max_w.max(w);
        }
    }
    if max_w == 0.0 && infinite.is_none() {
        return Err(Error::ZeroWeights { param: "weights" });
    }
    // a·2^-ea, b·2^-eb, w·2^-ew (ew even, so that √w scales exactly).
    let (ea, eb) = (exponent_or_zero(max_a), exponent_or_zero(max_b));
    let ew = exponent_or_zero(max_w) & !1;
    let sa = |v: [f64; 3]| v.map(|c| times_pow2(c, -ea));
    let sb = |v: [f64; 3]| v.map(|c| times_pow2(c, -eb));
    let sw = |w: f64| times_pow2(w, -ew);

    let (rotation, unique, sensitivity) = if n == 1 || infinite.is_some() {
        let p = infinite.unwrap_or(0);
        let (rotation, unique) = constrained(a, b, p, &weight)?;
        (rotation, unique, None)
    } else {
        wahba(a, b, &weight, &sa, &sb, &sw, ea + eb)?
    };

    // rssd from the residuals, each pair's at its own scale 2^e (aᵢ and
    // bᵢ alike) and summed at the largest `wᵢ 2^2e`, 2^top (top even, so
    // that the root scales exactly): from one common scale the residual of
    // a pair far below the largest vectors underflowed.
    let pair_scale = |i: usize| {
        let w = weight(i);
        let e = top_exponent(a[i]).max(top_exponent(b[i]))?;
        (w > 0.0 && w < f64::INFINITY).then(|| (e, 2 * e + exponent(w)))
    };
    let top = (0..n)
        .filter_map(|i| pair_scale(i).map(|(_, k)| k))
        .max()
        .map_or(0, |t| (t + 1) & !1);
    let q = rotation.quat();
    let mut sum = 0.0;
    for i in 0..n {
        let Some((e, _)) = pair_scale(i) else {
            continue;
        };
        let ai = DVec3::from_array(a[i].map(|c| times_pow2(c, -e)));
        let bi = DVec3::from_array(b[i].map(|c| times_pow2(c, -e)));
        sum += times_pow2(weight(i), 2 * e - top) * (ai - q.mul_vec3(bi)).length_squared();
    }
    // +∞ where it exceeds f64::MAX: the rotation is as good as ever.
    let rssd = times_pow2(sum.sqrt(), top / 2);
    Ok(Alignment {
        rotation,
        rssd,
        sensitivity,
        unique,
    })
}

/// The rotation for one pair, or with pair `p` infinitely weighted: the
/// smallest rotation taking `b[p]` to `a[p]`, then the best rotation about
/// `a[p]` for the other pairs. Returns it and whether that angle was
/// determined.
fn constrained(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    p: usize,
    weight: &dyn Fn(usize) -> f64,
) -> Result<(Rotation, bool), Error> {
    let primary =
        from_unit_vectors(b[p], a[p]).map_err(|e| e.renamed(if e.param() == "a" { "b" } else { "a" }))?;
    if a.len() == 1 {
        return Ok((primary, true));
    }
    let axis = DVec3::from_array(scaled("a", a[p])?).normalize();
    let q = primary.quat();
    // Each pair's terms are bilinear in aᵢ and bᵢ and linear in wᵢ: they
    // are computed with aᵢ·2^-eaᵢ and bᵢ·2^-ebᵢ (largest components in
    // [1, 2)) and added at the largest pair's scale 2^top of wᵢ 2^(eaᵢ+ebᵢ).
    // From one scale for all the vectors, a pair 1e-200 the size of the
    // primary underflowed and left the angle free.
    let scales = |i: usize| {
        let (ea, eb) = (top_exponent(a[i])?, top_exponent(b[i])?);
        (i != p && weight(i) > 0.0).then_some((ea, eb))
    };
    let Some(top) = (0..a.len())
        .filter_map(|i| scales(i).map(|(ea, eb)| ea + eb + exponent(weight(i))))
        .max()
    else {
        return Ok((primary, false));
    };
    let (mut sin, mut cos, mut size) = (0.0, 0.0, 0.0);
    for i in 0..a.len() {
        let Some((ea, eb)) = scales(i) else {
            continue;
        };
        let w = times_pow2(weight(i), ea + eb - top);
        let ai = DVec3::from_array(a[i].map(|c| times_pow2(c, -ea)));
        let ci = q.mul_vec3(DVec3::from_array(b[i].map(|c| times_pow2(c, -eb))));
        sin += w * ci.cross(ai).dot(axis);
        cos += w * (ci.dot(ai) - ci.dot(axis) * ai.dot(axis));
        size += w * ci.length() * ai.length();
    }
    // Both sums at rounding level: every other pair lies along the axis
    // (or weighs 0), and any angle about it is as good.
    if sin.hypot(cos) <= 64.0 * f64::EPSILON * size {
        return Ok((primary, false));
    }
    let (s, c) = sin_cos_f64(0.5 * atan2_f64(sin, cos));
    let about = DQuat::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c);
    Ok((Rotation::from_unit(about).multiply(primary), true))
}

/// Davenport's q-method: the rotation, whether it is unique, and the
/// sensitivity matrix. `scale_b` is the power of two that `B` was scaled
/// down by (`ea + eb`, with the weights' scale set apart).
fn wahba(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    weight: &dyn Fn(usize) -> f64,
    sa: &dyn Fn([f64; 3]) -> [f64; 3],
    sb: &dyn Fn([f64; 3]) -> [f64; 3],
    sw: &dyn Fn(f64) -> f64,
    scale_b: i32,
) -> Result<(Rotation, bool, Option<[f64; 9]>), Error> {
    // B in double-double, for the refinement's torque (see `refined`).
    let mut b_dd = [[DoubleDouble::ZERO; 3]; 3];
    let mut weight_sum = 0.0;
    for i in 0..a.len() {
        let w = sw(weight(i));
        weight_sum += w;
        let (ai, bi) = (sa(a[i]), sb(b[i]));
        for (row, &aj) in b_dd.iter_mut().zip(&ai) {
            for (cell, &bk) in row.iter_mut().zip(&bi) {
                *cell = cell.add(DoubleDouble::product(aj, bk).times(w));
            }
        }
    }
    let m = b_dd.map(|row| row.map(DoubleDouble::value));
    // K = [[S − σI, z], [zᵀ, σ]] for quaternions [x, y, z, w]: qᵀKq is
    // tr(R(q) Bᵀ) = Σ wᵢ aᵢ·R bᵢ.
    let sigma = m[0][0] + m[1][1] + m[2][2];
    let z = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let mut k = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            k[i][j] = m[i][j] + m[j][i];
        }
        k[i][i] -= sigma;
        k[i][3] = z[i];
        k[3][i] = z[i];
    }
    k[3][3] = sigma;
    let eig = symmetric_eigen(k);
    let l = eig.values;
    let size = l.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tie = 64.0 * f64::EPSILON * size;
    let [x, y, z, w] = eig.top_vector(tie);
    let smallest = Rotation::from_quaternion([x, y, z, w], false)?;
    // The singular values of B (the last signed by det B) from K's
    // eigenvalues λ₁ = s₁+s₂+s₃, λ₂ = s₁−s₂−s₃, λ₃ = −s₁+s₂−s₃,
    // λ₄ = −s₁−s₂+s₃ (s₂ + s₃, the curvature about the axis B leaves
    // softest, half the gap λ₁ − λ₂, is taken from B below).
    let s = [0.5 * (l[0] + l[1]), 0.5 * (l[0] + l[2]), 0.5 * (l[0] + l[3])];
    let rotation = if eig.gap() > tie {
        refined(smallest, &b_dd)
    } else {
        // A gap at f64's rounding of K: its eigenvector is any of the
        // rotations about that axis. The angle about it from B in
        // double-double instead (see `about_soft_axis`).
        match about_soft_axis(&eig, smallest, &b_dd, tie) {
            Some(best) => refined(best, &b_dd),
            None => return Ok((smallest, false, None)),
        }
    };
    // ζ = (s₁+s₂)(s₂+s₃)(s₃+s₁) is the determinant of the objective's
    // Hessian at the optimum (its eigenvalues are those sums), in
    // double-double from B; s₂ + s₃ follows. From K's f64 eigenvalues it
    // was good only to ε‖K‖: 4.9e-3 relative at (s₂+s₃)/s₁ = 2.5e-14, and
    // the sensitivity with it (SciPy's SVD, 3.7e-4).
    let zeta = adjugate(&hessian(&aligned(rotation.quat(), &b_dd))).1.value();
    let soft = zeta / ((s[0] + s[1]) * (s[2] + s[0]));
    // SciPy's line for "not uniquely or poorly defined".
    if soft < 1e-16 * s[0] {
        return Ok((rotation, false, None));
    }
    // s₁s₂ + s₂s₃ + s₃s₁, with s₂ + s₃ as accurate as it was found.
    let kappa = s[0] * soft + s[1] * s[2];
    let mean_w = weight_sum / a.len() as f64;
    let mut out = [0.0; 9];
    for i in 0..3 {
        for j in 0..3 {
            let bbt = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
            let v = if i == j { kappa + bbt } else { bbt };
            out[3 * i + j] = times_pow2(mean_w * (v / zeta), -scale_b);
        }
    }
    let sensitivity = out.iter().all(|v| v.is_finite()).then_some(out);
    Ok((rotation, true, sensitivity))
}

/// `P = |q|² R(q) Bᵀ = Σ wᵢ cᵢ aᵢᵀ` (`cᵢ = R bᵢ`) in double-double, from
/// `B` in double-double and the exact products of `q` (the factor `|q|²`,
/// 1 to rounding, scales what is computed from it alike).
fn aligned(q: DQuat, b: &[[DoubleDouble; 3]; 3]) -> [[DoubleDouble; 3]; 3] {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let dd = DoubleDouble::product;
    let (xx, yy, zz, ww) = (dd(x, x), dd(y, y), dd(z, z), dd(w, w));
    let twice = |p: DoubleDouble, m: DoubleDouble, sign: f64| p.add(m.times(sign)).times(2.0);
    let rot = [
        [
            ww.add(xx).sub(yy).sub(zz),
            twice(dd(x, y), dd(w, z), -1.0),
            twice(dd(x, z), dd(w, y), 1.0),
        ],
        [
            twice(dd(x, y), dd(w, z), 1.0),
            ww.sub(xx).add(yy).sub(zz),
            twice(dd(y, z), dd(w, x), -1.0),
        ],
        [
            twice(dd(x, z), dd(w, y), -1.0),
            twice(dd(y, z), dd(w, x), 1.0),
            ww.sub(xx).sub(yy).add(zz),
        ],
    ];
    std::array::from_fn(|l| {
        std::array::from_fn(|n| (0..3).fold(DoubleDouble::ZERO, |s, k| s.add(rot[l][k].mul(b[n][k]))))
    })
}

/// The torque `Σ wᵢ cᵢ × aᵢ` of `P` ([`aligned`]): `τⱼ = P_ln − P_nl`
/// (`j, l, n` cyclic), which vanishes at the optimum.
fn torque(p: &[[DoubleDouble; 3]; 3]) -> [DoubleDouble; 3] {
    std::array::from_fn(|j| {
        let (l, n) = ((j + 1) % 3, (j + 2) % 3);
        p[l][n].sub(p[n][l])
    })
}

/// The objective's negative Hessian `M = tr(P) I − sym(P)` of `P`
/// ([`aligned`]), whose eigenvalues at the optimum are `s₁+s₂`, `s₂+s₃`
/// and `s₃+s₁`.
fn hessian(p: &[[DoubleDouble; 3]; 3]) -> [[DoubleDouble; 3]; 3] {
    let trace = p[0][0].add(p[1][1]).add(p[2][2]);
    std::array::from_fn(|j| {
        std::array::from_fn(|l| {
            let half = p[j][l].add(p[l][j]).times(-0.5);
            if j == l {
                trace.add(half)
            } else {
                half
            }
        })
    })
}

/// `r` refined by Newton's method on Wahba's objective `f(R) = Σ wᵢ aᵢ·R bᵢ`
/// itself, in double-double from `B` in double-double.
///
/// The q-method's eigenvector carries the rounding of `B` and `K`, about
/// `ε‖K‖`, divided by the eigengap, which is the second and third singular
/// values of `B` together: for pairs nearly collinear (two pairs `d` apart,
/// gap `d²`) it lost `ε/d²`, 6e-9 rad at `d` = 1e-4, where the answer
/// itself moves only `ε/d` with the data. The torque ([`torque`]) is what
/// vanishes at the optimum, and the step is the rotation vector `M⁻¹τ` for
/// the objective's negative Hessian `M = tr(P) I − sym(P)`, both to about
/// 2⁻¹⁰⁴ of `‖B‖`: in f64, `M`'s smallest eigenvalue (that curvature, `d²`)
/// was itself rounding below `d` ≈ 1e-7, and the steps went astray. Each
/// step costs a few hundred operations, whatever the number of pairs.
/// Steps stop below 2⁻⁵⁵ rad, after four (the first is most of it), or
/// where `M` is singular.
fn refined(mut r: Rotation, b: &[[DoubleDouble; 3]; 3]) -> Rotation {
    for _ in 0..4 {
        let p = aligned(r.quat(), b);
        let m = hessian(&p);
        // A step as large as the q-method's own error can be (near its
        // tie, where `about_soft_axis` takes over) is no refinement.
        let Some(step) = solve_symmetric(m, torque(&p)).filter(|s| dot(*s, *s) < 1e-2) else {
            break;
        };
        let Ok(turn) = crate::axis_angle::from_rotation_vector(step) else {
            break;
        };
        r = turn.multiply(r);
        if dot(step, step) < 2f64.powi(-110) {
            break;
        }
    }
    r
}

/// Where `K`'s two largest eigenvalues tie to f64's rounding (the pairs
/// nearly collinear, to within about 1e-7): the best rotation of the data
/// as given, from `B` in double-double, or `None` where the data leave
/// that rotation free to rounding (collinear pairs) or the tie is of three
/// eigenvalues.
///
/// The tied eigenvectors `q₁`, `q₂` span the rotations `rot(u, θ)·q₁` about
/// one axis `u` (the half turn `q₂ q₁*` is about it), of which `smallest`
/// is one. Along them the objective is exactly `f₀ + C cos θ + S sin θ` for
/// `rot(u, θ)·smallest`, with `S = u·τ` and `C = tr(P) − uᵀPu` ([`aligned`],
/// [`torque`]): its best is at `θ = atan2(S, C)`, accurate where `K` in
/// f64 had rounded it away, and `√(S² + C²)` is the curvature `s₂ + s₃`,
/// which says whether the data resolve it.
fn about_soft_axis(
    eig: &crate::eigen::Eigen,
    smallest: Rotation,
    b: &[[DoubleDouble; 3]; 3],
    tie: f64,
) -> Option<Rotation> {
    if eig.values[1] - eig.values[2] <= tie {
        return None;
    }
    let [q1, q2] = [0, 1].map(|i| {
        let [x, y, z, w] = eig.vectors[i];
        DQuat::from_xyzw(x, y, z, w)
    });
    let u = (q2 * q1.conjugate()).xyz().try_normalize()?;
    let p = aligned(smallest.quat(), b);
    let t = torque(&p);
    let [u0, u1, u2] = u.to_array();
    let along = |v: [DoubleDouble; 3]| v[0].times(u0).add(v[1].times(u1)).add(v[2].times(u2));
    // C |u|²: `u` is a unit vector only to rounding, which `C` (a
    // difference of terms of size ‖B‖) would take on whole.
    let uu = along(u.to_array().map(DoubleDouble::from_f64));
    let sin = along(t).value();
    let cos = p[0][0]
        .add(p[1][1])
        .add(p[2][2])
        .mul(uu)
        .sub(along(std::array::from_fn(|j| along([p[0][j], p[1][j], p[2][j]]))))
        .value();
    let curvature = sin.hypot(cos);
    // Rounding of B in double-double: the data are collinear to it.
    if curvature <= 2f64.powi(-96) * eig.values[0] {
        return None;
    }
    let (s, c) = sin_cos_f64(0.5 * atan2_f64(sin, cos));
    let about = DQuat::from_xyzw(u.x * s, u.y * s, u.z * s, c);
    Some(Rotation::from_unit(about).multiply(smallest))
}

/// The adjugate and the determinant of a 3×3 `m`, in double-double.
fn adjugate(m: &[[DoubleDouble; 3]; 3]) -> ([[DoubleDouble; 3]; 3], DoubleDouble) {
    let cof = |j: usize, l: usize| {
        let (j1, j2, l1, l2) = ((j + 1) % 3, (j + 2) % 3, (l + 1) % 3, (l + 2) % 3);
        m[j1][l1].mul(m[j2][l2]).sub(m[j1][l2].mul(m[j2][l1]))
    };
    let adj: [[DoubleDouble; 3]; 3] = std::array::from_fn(|j| std::array::from_fn(|l| cof(l, j)));
    let det = (0..3).fold(DoubleDouble::ZERO, |s, k| s.add(m[0][k].mul(adj[k][0])));
    (adj, det)
}

/// `M⁻¹ t` for a symmetric 3×3 `M` (by its adjugate, in double-double), or
/// `None` where `M` is singular or the result not finite.
fn solve_symmetric(m: [[DoubleDouble; 3]; 3], t: [DoubleDouble; 3]) -> Option<[f64; 3]> {
    let (adj, det) = adjugate(&m);
    let det = det.value();
    let x = adj.map(|row| {
        (0..3)
            .fold(DoubleDouble::ZERO, |s, k| s.add(row[k].mul(t[k])))
            .value()
            / det
    });
    (det != 0.0 && x.iter().all(|c| c.is_finite())).then_some(x)
}

/// The factor [`scaled_cross`] multiplies `a × b` by: 2^800.
pub(crate) const CROSS_SCALE: f64 = 6.668014432879854e240;

/// `a × b` times [`CROSS_SCALE`], each component to about one rounding of
/// itself (see [`difference_of_products`]), where the products' rounding
/// would swamp a small one: from `a` and `b` 2^400 times longer, exactly,
/// so that a small cross product is never below the normal range, where
/// it lost its digits, or all of them. For vectors within 2^±100 of unit
/// (nothing overflows).
pub(crate) fn scaled_cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let (a, b) = (a.map(|v| v * 2f64.powi(400)), b.map(|v| v * 2f64.powi(400)));
    [
        difference_of_products(a[1], b[2], a[2], b[1]),
        difference_of_products(a[2], b[0], a[0], b[2]),
        difference_of_products(a[0], b[1], a[1], b[0]),
    ]
}

/// The direction of `a × b` for any finite `a`, `b`: `a × b` times a power
/// of two, its largest component in [1, 2), each component to about one
/// rounding of itself (or 0 where it is below 2⁻¹⁰⁷⁴ of the largest); zero
/// where `a × b` is exactly zero. Each product keeps its exponent apart
/// from its mantissas, so a cross product carried by components 2¹⁰²² and
/// more below the vectors' largest (`up` off `forward` by 1e-300 relative)
/// keeps its digits, where scaling each vector as a whole made them
/// subnormal or zero.
pub(crate) fn cross_direction(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    // x = m·2^e, m in [1, 2); a zero's exponent below any product's.
    let split = |x: f64| {
        if x == 0.0 {
            (0.0, i32::MIN / 4)
        } else {
            let e = exponent(x.abs());
            (times_pow2(x, -e), e)
        }
    };
    let (a, b) = (a.map(split), b.map(split));
    // a_i b_j − a_j b_i as (value, exponent), the smaller product shifted
    // to the larger's exponent.
    let component = |i: usize, j: usize| {
        let (p, q) = (a[i].1 + b[j].1, a[j].1 + b[i].1);
        let e = p.max(q);
        let d = difference_of_products(
            a[i].0,
            times_pow2(b[j].0, p - e),
            a[j].0,
            times_pow2(b[i].0, q - e),
        );
        (d, e)
    };
    let c = [component(1, 2), component(2, 0), component(0, 1)];
    let top = c
        .iter()
        .filter(|(d, _)| *d != 0.0)
        .map(|&(d, e)| e + exponent(d.abs()))
        .max();
    match top {
        Some(top) => c.map(|(d, e)| times_pow2(d, e - top)),
        None => [0.0; 3],
    }
}

/// The binary exponent of `v`'s largest component in magnitude, or `None`
/// for a zero vector.
fn top_exponent(v: [f64; 3]) -> Option<i32> {
    let m = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    (m > 0.0).then(|| exponent(m))
}

/// The binary exponent of `m ≥ 0` (0 for 0).
fn exponent_or_zero(m: f64) -> i32 {
    if m > 0.0 {
        exponent(m)
    } else {
        0
    }
}

/// `x·2^k` (exact unless the result over- or underflows), for any `k` in
/// ±3000, in steps that stay inside f64's exponent range.
fn times_pow2(mut x: f64, mut k: i32) -> f64 {
    while k != 0 && x != 0.0 && x.is_finite() {
        let step = k.clamp(-1000, 1000);
        x *= pow2(step);
        k -= step;
    }
    x
}

/// `v` scaled by a power of two (exactly) so that its largest component
/// lies in [1, 2); refusals name `param`.
#[inline(never)]
pub(crate) fn scaled(param: &'static str, v: [f64; 3]) -> Result<[f64; 3], Error> {
    ensure_finite(param, &v)?;
    let m = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if m == 0.0 {
        return Err(Error::ZeroNorm { param });
    }
    // 2^-e for m = f·2^e, f in [1, 2): from the exponent bits, in two
    // factors so that neither overflows (subnormal m has e down to -1074).
    let e = exponent(m);
    let half = e / 2;
    let (s1, s2) = (pow2(-half), pow2(half - e));
    Ok(v.map(|c| c * s1 * s2))
}

/// The binary exponent of a positive finite `x` (`x = f·2^e`, `f` in [1, 2)).
fn exponent(x: f64) -> i32 {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: the leading bit's position in the mantissa.
        -1023 - (bits << 12).leading_zeros() as i32
    } else {
        biased - 1023
    }
}

/// 2^k for k in [-1022, 1023].
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Whether `v` is finite and its components' magnitudes sum to within
/// 2^±100: then [`from_unit_vectors`]' squares and products of two such
/// vectors are normal, and it takes `v` as it is.
fn ordinary(v: [f64; 3]) -> bool {
    let s = v[0].abs() + v[1].abs() + v[2].abs();
    (ORDINARY_MIN..ORDINARY_MAX).contains(&s)
}

const ORDINARY_MIN: f64 = 7.888609052210118e-31; // 2^-100
const ORDINARY_MAX: f64 = 1.2676506002282294e30; // 2^100

fn dot(u: [f64; 3], v: [f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// The coordinate axis (0, 1, 2) least aligned with `v`: its smallest
/// component in magnitude, the first on a tie.
fn least_aligned(v: [f64; 3]) -> usize {
    let a = v.map(f64::abs);
    if a[0] <= a[1] && a[0] <= a[2] {
        0
    } else if a[1] <= a[2] {
        1
    } else {
        2
    }
}

/// `a·b − c·d` to about one rounding of the result (not of the products):
/// near-equal products keep the digits of their difference. Out of line:
/// three calls share one copy (this is not a hot path).
#[inline(never)]
pub(crate) fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let (p, e) = two_product(a, b);
    let (q, f) = two_product(c, d);
    (p - q) + (e - f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponent_and_scaling() {
        assert_eq!(CROSS_SCALE, 2f64.powi(800));
        for x in [
            1.0,
            1.5,
            2.0,
            3.0,
            0.75,
            1e300,
            1e-300,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
        ] {
            let e = exponent(x);
            let f = x / 2f64.powi(e.max(-1022)) / 2f64.powi((e + 1022).min(0));
            assert!((1.0..2.0).contains(&f), "{x}: e {e}, f {f}");
        }
        let v = scaled("a", [5e-324, 0.0, -5e-324]).unwrap();
        assert_eq!(v, [1.0, 0.0, -1.0]);
        let v = scaled("a", [f64::MAX, 0.0, 1.0]).unwrap();
        assert!((1.0..2.0).contains(&v[0]));
    }

    #[test]
    fn difference_of_products_keeps_the_digits() {
        // 1.000000001 · 0.999999999 − 1 = −1e-18 exactly in real numbers of
        // these floats: the plain expression gives 0 or an ulp of 1.
        let (a, b) = (1.0 + 2f64.powi(-40), 1.0 - 2f64.powi(-40));
        assert_eq!(difference_of_products(a, b, 1.0, 1.0), -(2f64.powi(-80)));
    }
}
