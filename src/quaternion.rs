//! General quaternions (not only unit ones) and their algebra.
//!
//! Components are stored scalar-last, `(x, y, z, w)` = `w + x i + y j + z k`,
//! in a glam [`DQuat`], which provides the Hamilton product. Norms,
//! normalization and inverses are computed here, on components scaled by a
//! power of two (exactly) where their squares would overflow or underflow,
//! so that `[1e300, 0, 0, 1e300]`, `[1e308; 4]` and `[1e-300, 0, 0, 0]` are
//! as accurate as `[1, 0, 0, 1]` (glam's `length`/`normalize` overflow and
//! underflow).

use glam::{DQuat, DVec3};

use crate::error::{ensure_finite, Error};
use crate::kernels;
use crate::lanes::{each, Lanes};
use crate::rotation::canonical_sign;

/// A quaternion `w + x i + y j + z k` with f64 components.
///
/// Components are stored scalar-last, as [`Quaternion::new`] takes them.
/// `*` is the Hamilton product (`p * q` as a rotation: `q` first, then `p`),
/// `+`, `-` and `* f64` act component-wise. Unlike [`crate::Rotation`], a
/// quaternion is not normalized and keeps its sign.
///
/// # Examples
///
/// ```
/// use rotkit::{Quaternion, Rotation};
/// let (i, j, k) = (
///     Quaternion::new(1.0, 0.0, 0.0, 0.0),
///     Quaternion::new(0.0, 1.0, 0.0, 0.0),
///     Quaternion::new(0.0, 0.0, 1.0, 0.0),
/// );
/// assert_eq!(i * j, k);
/// assert_eq!(j * i, k * -1.0);
/// assert_eq!((i + j - k).to_array(false), [1.0, 1.0, -1.0, 0.0]);
/// // q and −q differ as quaternions but are one rotation.
/// let q = Quaternion::new(0.1, 0.2, 0.3, 0.9);
/// assert_ne!(q, q * -1.0);
/// let r = |q: Quaternion| Rotation::from_quaternion(q.to_array(false), false).unwrap();
/// assert_eq!(r(q), r(q * -1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion(pub DQuat);

impl Quaternion {
    /// Builds `w + x i + y j + z k`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.to_array(true), [4.0, 1.0, 2.0, 3.0]);
    /// assert_eq!((q.vector().to_array(), q.scalar()), ([1.0, 2.0, 3.0], 4.0));
    /// ```
    #[must_use]
    pub const fn new(x: f64, y: f64, z: f64, w: f64) -> Self {
        Quaternion(DQuat::from_xyzw(x, y, z, w))
    }

    /// From `[x, y, z, w]`, or `[w, x, y, z]` when `scalar_first`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(Quaternion::from_array([1.0, 2.0, 3.0, 4.0], false), q);
    /// assert_eq!(Quaternion::from_array([4.0, 1.0, 2.0, 3.0], true), q);
    /// ```
    #[must_use]
    pub fn from_array(a: [f64; 4], scalar_first: bool) -> Self {
        if scalar_first {
            Self::new(a[1], a[2], a[3], a[0])
        } else {
            Self::new(a[0], a[1], a[2], a[3])
        }
    }

    /// `[x, y, z, w]`, or `[w, x, y, z]` when `scalar_first`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.to_array(false), [1.0, 2.0, 3.0, 4.0]);
    /// assert_eq!(q.to_array(true), [4.0, 1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn to_array(self, scalar_first: bool) -> [f64; 4] {
        let q = self.0;
        if scalar_first {
            [q.w, q.x, q.y, q.z]
        } else {
            [q.x, q.y, q.z, q.w]
        }
    }

    /// The vector part `(x, y, z)`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert_eq!(Quaternion::new(1.0, 2.0, 3.0, 4.0).vector().to_array(), [1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn vector(self) -> DVec3 {
        DVec3::new(self.0.x, self.0.y, self.0.z)
    }

    /// The scalar part `w`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert_eq!(Quaternion::new(1.0, 2.0, 3.0, 4.0).scalar(), 4.0);
    /// ```
    #[must_use]
    pub fn scalar(self) -> f64 {
        self.0.w
    }

    /// Euclidean norm `√(x² + y² + z² + w²)`, without overflow or underflow
    /// on the way: +∞ only where the norm itself exceeds f64::MAX (four
    /// components of 1e308).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert_eq!(Quaternion::new(1.0, 2.0, 2.0, 4.0).norm(), 5.0);
    /// // The squares of 3e200 and 4e200 overflow; the norm does not.
    /// let n = Quaternion::new(0.0, 3e200, 0.0, 4e200).norm();
    /// assert!((n / 5e200 - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn norm(self) -> f64 {
        norm4(self.to_array(false))
    }

    /// The same rotation direction at unit norm.
    ///
    /// The result is a unit quaternion with the sign kept (not made
    /// canonical: `-q` stays `-q`).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for the zero quaternion, [`Error::NonFinite`] when a
    /// component is NaN or infinite; both name `param`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{Error, Quaternion};
    /// let u = Quaternion::new(0.0, 0.0, -3.0, -4.0).normalize("q").unwrap();
    /// let [x, y, z, w] = u.to_array(false);
    /// assert!(x == 0.0 && y == 0.0 && (z + 0.6).abs() < 1e-16 && (w + 0.8).abs() < 1e-16);
    /// assert_eq!(Quaternion::new(0.0, 0.0, 0.0, 0.0).normalize("q"), Err(Error::ZeroNorm { param: "q" }));
    /// ```
    pub fn normalize(self, param: &'static str) -> Result<Self, Error> {
        let a = normalize4(param, self.to_array(false))?;
        Ok(Self::from_array(a, false))
    }

    /// `w − x i − y j − z k`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.conjugate().to_array(false), [-1.0, -2.0, -3.0, 4.0]);
    /// // q q* = |q|², a real number.
    /// assert_eq!((q * q.conjugate()).to_array(false), [0.0, 0.0, 0.0, 30.0]);
    /// ```
    #[must_use]
    pub fn conjugate(self) -> Self {
        Quaternion(self.0.conjugate())
    }

    /// Four-dimensional dot product.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let (p, q) = (Quaternion::new(1.0, 2.0, 3.0, 4.0), Quaternion::new(5.0, 6.0, 7.0, 8.0));
    /// assert_eq!(p.dot(q), 70.0);
    /// ```
    #[must_use]
    pub fn dot(self, o: Self) -> f64 {
        self.0.dot(o.0)
    }

    /// Multiplicative inverse `q* / |q|²`: one correctly rounded division
    /// per component (by the rounded `|q|²`). Where `|q|²` would overflow or
    /// underflow, that is done on `u = q · s`, scaled exactly by the power
    /// of two that brings its largest component to [2, 4), and
    /// `q⁻¹ = s · u⁻¹`: as accurate wherever the inverse is
    /// representable (`[1e308; 4]` has `[-2.5e-309, …, 2.5e-309]`, where
    /// `|q|²` alone is +∞).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for zero, [`Error::NonFinite`] for NaN or
    /// infinite, [`Error::Overflow`] where a component of the inverse
    /// exceeds f64::MAX (quaternions shorter than about 5.6e-309, as
    /// `[5e-324, 0, 0, 0]`); all name `param`. (No inverse underflows to
    /// zero: its largest component is at least `1/(4·max|q_i|)`.)
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{Error, Quaternion};
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// let inv = q.inverse("q").unwrap();
    /// let want = [-1.0 / 30.0, -2.0 / 30.0, -3.0 / 30.0, 4.0 / 30.0];
    /// assert!(inv.to_array(false).iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-17));
    /// let one = (q * inv).to_array(false);
    /// assert!(one.iter().zip([0.0, 0.0, 0.0, 1.0]).all(|(a, b)| (a - b).abs() < 1e-15));
    /// assert_eq!(Quaternion::new(0.0, 0.0, 0.0, 0.0).inverse("q"), Err(Error::ZeroNorm { param: "q" }));
    /// ```
    pub fn inverse(self, param: &'static str) -> Result<Self, Error> {
        let a = self.to_array(false);
        ensure_finite(param, &a)?;
        let n2 = self.0.dot(self.0);
        if (1e-300..1e300).contains(&n2) {
            return Ok(Quaternion(self.0.conjugate() / n2));
        }
        let m = max_abs(&a);
        if m == 0.0 {
            return Err(Error::ZeroNorm { param });
        }
        // q = u / s, so q⁻¹ = s · u⁻¹.
        let s = range_scale(m);
        let u = self.0 * s;
        let inverse = u.conjugate() / u.dot(u) * s;
        if inverse.is_finite() {
            Ok(Quaternion(inverse))
        } else {
            Err(Error::Overflow { param })
        }
    }

    /// Exponential `e^w (cos|v| + v̂ sin|v|)`; `v̂ sin|v|` is computed as
    /// `v · sin|v|/|v|` with a series near zero, so small vectors keep full
    /// relative precision. `|v|` is rounded to f64 as any length is, so a
    /// long vector's angle is off by about `|v|·ε`, as a rotation vector's
    /// (`[1e6, 2e6, 0, 0]`: 1.4e-10).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `param` for a NaN or infinite component
    /// (`w = −∞` gave the zero quaternion); [`Error::Overflow`] naming
    /// `param` where `e^w` exceeds f64::MAX (`w` above about 709.78; a
    /// component `e^w cos|v|` could still fit up to 710.13, but is refused),
    /// or `|v|` does (its angle then has no value in f64). Both came out as
    /// NaN before.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// // exp(θ/2 · k) is the unit quaternion of the rotation by θ about z.
    /// let e = Quaternion::new(0.0, 0.0, 0.25, 0.0).exp("q").unwrap();
    /// let [x, y, z, w] = e.to_array(false);
    /// assert!(x == 0.0 && y == 0.0 && (z - 0.25f64.sin()).abs() < 1e-16 && (w - 0.25f64.cos()).abs() < 1e-16);
    /// // The real part scales by e^w.
    /// let e = Quaternion::new(0.0, 0.0, 0.0, 1.0).exp("q").unwrap();
    /// assert!((e.scalar() - std::f64::consts::E).abs() < 1e-15);
    /// assert!(Quaternion::new(0.0, 0.0, 0.0, 1000.0).exp("q").is_err());
    /// ```
    pub fn exp(self, param: &'static str) -> Result<Self, Error> {
        if !self.0.is_finite() {
            return Err(Error::NonFinite { param });
        }
        let v = self.vector();
        let t = norm3(v);
        if t.is_infinite() {
            return Err(Error::Overflow { param });
        }
        let ew = self.0.w.exp();
        let (sin_t, cos_t) = kernels::sin_cos_f64(t);
        // v·sin(t)/t as v·sinc(t) with its Taylor series where the quotient
        // would lose precision (and at t = 0, where it is 0/0), and as
        // (v/t)·sin(t) elsewhere: sin(t)/t underflowed to a subnormal for
        // |v| near f64::MAX (6e-14 off).
        let (v, s) = if t < 1e-4 {
            let t2 = t * t;
            (v, 1.0 - t2 / 6.0 + t2 * t2 / 120.0)
        } else {
            (v / t, sin_t)
        };
        // e^w first where it is large, last where it is small: either way
        // no partial product underflows or overflows where the result does not.
        let v = if ew < 1.0 { v * s * ew } else { v * (ew * s) };
        let e = Self::new(v.x, v.y, v.z, ew * cos_t);
        if e.to_array(false).iter().all(|c| c.is_finite()) {
            Ok(e)
        } else {
            Err(Error::Overflow { param })
        }
    }

    /// Natural logarithm `ln|q| + v̂ atan2(|v|, w)`. For a real negative `q`
    /// (vector part zero, `w < 0`) the vector part is chosen as `π i`.
    /// `ln|q|` is within about 1e-16 of the exact value, not relative to it:
    /// near `|q| = 1`, where it is itself that small, it is the rounding of
    /// the norm (ln|[0.6, 0.8, 0, 0]| of the doubles is 2.2e-17; this gives
    /// 5.6e-17).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for zero (its logarithm is −∞), [`Error::NonFinite`]
    /// for NaN or infinite components.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// // A unit quaternion's logarithm is its half angle times its axis.
    /// let q = Quaternion::new(0.0, 0.6, 0.0, 0.8);
    /// let l = q.log("q").unwrap();
    /// assert!(l.scalar().abs() < 1e-16 && (l.vector().y - 0.6f64.atan2(0.8)).abs() < 1e-16);
    /// // exp undoes it.
    /// let back = l.exp("q").unwrap().to_array(false);
    /// assert!(back.iter().zip(q.to_array(false)).all(|(a, b)| (a - b).abs() < 1e-15));
    /// // A negative real: ln 2 + π i.
    /// let l = Quaternion::new(0.0, 0.0, 0.0, -2.0).log("q").unwrap();
    /// assert_eq!(l.to_array(false), [std::f64::consts::PI, 0.0, 0.0, 2f64.ln()]);
    /// ```
    pub fn log(self, param: &'static str) -> Result<Self, Error> {
        let a = self.to_array(false);
        ensure_finite(param, &a)?;
        let m = max_abs(&a);
        if m == 0.0 {
            return Err(Error::ZeroNorm { param });
        }
        // ln|q| as ln(m) + ln|q/m|, so that it stays finite where |q| itself
        // overflows (four components of 1e308).
        let ln_norm = m.ln() + norm_n(&a.map(|c| c / m)).ln();
        let (dir, s) = unit3_lanes([a[0], a[1], a[2]]);
        let v = if s == 0.0 {
            if self.0.w < 0.0 {
                [std::f64::consts::PI, 0.0, 0.0]
            } else {
                [0.0; 3]
            }
        } else {
            // The angle of |v| and w, both scaled where v is tiny or huge
            // (atan2 needs only their ratio). |v| of subnormal components
            // rounds to a subnormal, which lost most of its bits (an angle 8%
            // off): scaled by the power of two that brings v's largest
            // component to [2, 4), or a smaller one where w would then pass
            // 2^1002. |v| of components near f64::MAX overflows (atan2(∞, w)
            // is π/2 whatever w): scaled as the whole quaternion.
            let large = max_abs(&a[..3]);
            let k = if large < 1e-150 {
                range_scale(large).min(range_scale(self.0.w.abs()) * TWO_1000)
            } else if large > 1e150 {
                range_scale(m)
            } else {
                1.0
            };
            let s = if k == 1.0 {
                s
            } else {
                unit3_lanes([a[0] * k, a[1] * k, a[2] * k]).1
            };
            dir.map(|d| d * kernels::atan2_f64(s, self.0.w * k))
        };
        Ok(Self::new(v[0], v[1], v[2], ln_norm))
    }
}

impl std::ops::Add for Quaternion {
    type Output = Quaternion;
    /// Component-wise sum.
    fn add(self, o: Self) -> Self {
        Quaternion(self.0 + o.0)
    }
}

impl std::ops::Sub for Quaternion {
    type Output = Quaternion;
    /// Component-wise difference.
    fn sub(self, o: Self) -> Self {
        Quaternion(self.0 - o.0)
    }
}

impl std::ops::Mul for Quaternion {
    type Output = Quaternion;
    /// Hamilton product `self · o` (as a rotation: `o` first, then `self`).
    fn mul(self, o: Self) -> Self {
        Quaternion(self.0.mul_quat(o.0))
    }
}

impl std::ops::Mul<f64> for Quaternion {
    type Output = Quaternion;
    /// Every component times `s`.
    fn mul(self, s: f64) -> Self {
        Quaternion(self.0 * s)
    }
}

/// 2^1000.
const TWO_1000: f64 = 1.0715086071862673e301;

/// Largest absolute value of the components.
fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// The power of two that brings a largest magnitude `m` (finite, non-zero)
/// to [2, 4), or a subnormal one by 2^600 to [2^-474, 2^-422), where squares
/// are finite and normal, and a vector scaled by it is never taken for one
/// already unit ([`unit_lanes`]; [1, 2) would take `1 + 2⁻⁵²` for one).
/// Multiplying by it is exact wherever the products are normal: scaling by
/// a fixed 2^∓600 made subnormal (or zero) components that were normal
/// numbers 1e300 times smaller than the largest.
fn range_scale(m: f64) -> f64 {
    if m < f64::MIN_POSITIVE {
        return kernels::TWO_600;
    }
    // For m = f · 2^e, f in [1, 2), 2^(1−e) has the exponent field 2047
    // less m's: normal for every normal m.
    const EXPONENT: u64 = 0x7ff << 52;
    f64::from_bits((2047 << 52) - (m.to_bits() & EXPONENT))
}

/// Euclidean norm of any short vector, never overflowing or underflowing on
/// the way: outside 1e±150 it is computed on the vector scaled by
/// [`range_scale`] and scaled back, so `norm(v · 2^k) = norm(v) · 2^k` to
/// the bit wherever both are normal. NaN in, NaN out.
pub(crate) fn norm_n(a: &[f64]) -> f64 {
    if a.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    let m = max_abs(a);
    if m == 0.0 || m.is_infinite() {
        return m;
    }
    // Inside this range the squares neither overflow nor underflow to zero.
    if (1e-150..1e150).contains(&m) {
        return a.iter().map(|v| v * v).sum::<f64>().sqrt();
    }
    let s = range_scale(m);
    a.iter().map(|v| (v * s) * (v * s)).sum::<f64>().sqrt() / s
}

pub(crate) fn norm3(v: DVec3) -> f64 {
    norm_n(&[v.x, v.y, v.z])
}

/// Hamilton product of `[x, y, z, w]` quaternions.
#[inline(always)]
pub(crate) fn hamilton<L: Lanes>(p: [L; 4], q: [L; 4]) -> [L; 4] {
    let [px, py, pz, pw] = p;
    let [qx, qy, qz, qw] = q;
    [
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
        pw * qw - px * qx - py * qy - pz * qz,
    ]
}

/// `|a|²`, summed in component order (every caller sums it so, for the
/// same bits).
#[inline(always)]
pub(crate) fn norm2<L: Lanes, const N: usize>(a: &[L; N]) -> L {
    a[1..].iter().fold(a[0] * a[0], |s, v| s + *v * *v)
}

/// Lanes where `|a|² = n2` is unit to rounding: within 4 ulp of 1 (never
/// for a non-finite component).
#[inline(always)]
fn unit_norm2<L: Lanes>(n2: L) -> L::Mask {
    (n2 - L::splat(1.0)).abs().le(L::splat(4.0 * f64::EPSILON))
}

/// Lanes where `a` is unit to rounding (see [`unit_norm2`]).
#[inline(always)]
pub(crate) fn is_unit<L: Lanes, const N: usize>(a: &[L; N]) -> L::Mask {
    unit_norm2(norm2(a))
}

/// Lanes whose components the kernels take as they are: within 1e±150, so
/// that squares stay finite and normal. The sum of magnitudes is NaN or ∞
/// for a non-finite component and within a factor N of the largest one
/// otherwise (a sum, not a maximum, whose comparisons would be branches).
#[inline(always)]
pub(crate) fn in_range<L: Lanes, const N: usize>(a: &[L; N]) -> L::Mask {
    let s = a[1..].iter().fold(a[0].abs(), |s, v| s + v.abs());
    L::and(L::splat(1e-150).le(s), s.lt(L::splat(1e150)))
}

/// `a / |a|` for lanes within 1e±150, except that a vector already unit to
/// rounding ([`is_unit`]) is returned unchanged: dividing it by its norm
/// would only move it by an ulp, so normalizing a normalized quaternion
/// would not give it back.
#[inline(always)]
pub(crate) fn unit_lanes<L: Lanes, const N: usize>(a: [L; N]) -> [L; N] {
    let n2 = norm2(&a);
    let unit = unit_norm2(n2);
    // Most data is unit already: skipping the square root and divisions
    // when every lane is made a batch of quaternions → matrices 1.2× faster.
    if L::all(unit) {
        return a;
    }
    let n = n2.sqrt();
    each(a, |v| L::select(unit, v, v / n))
}

/// `(v / |v|, |v|)` of 3-vector lanes: plain where every lane is within
/// 1e±150 (as [`norm_n`] computes it), scaled by the largest component
/// otherwise — and there the direction, too, is taken from the scaled
/// vector, since dividing subnormal components by their subnormal norm is
/// not accurate. (There [`norm_n`] scales by a power of two instead, and
/// may differ by an ulp.) A zero vector gives NaN directions.
#[inline(always)]
pub(crate) fn unit3_lanes<L: Lanes>(v: [L; 3]) -> ([L; 3], L) {
    let [x, y, z] = v;
    let plain = (x * x + y * y + z * z).sqrt();
    let m = L::select(x.abs().lt(y.abs()), y.abs(), x.abs());
    let m = L::select(m.lt(z.abs()), z.abs(), m);
    let out_of_range = L::and(
        L::splat(0.0).lt(m),
        L::or(m.lt(L::splat(1e-150)), L::splat(1e150).le(m)),
    );
    if !L::any(out_of_range) {
        return ([x / plain, y / plain, z / plain], plain);
    }
    let u = [x / m, y / m, z / m];
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let pick = |scaled: L, direct: L| L::select(out_of_range, scaled, direct);
    (
        [
            pick(u[0] / n, x / plain),
            pick(u[1] / n, y / plain),
            pick(u[2] / n, z / plain),
        ],
        pick(m * n, plain),
    )
}

/// `|v|` of 3-vector lanes (see [`unit3_lanes`]).
#[inline(always)]
pub(crate) fn norm3_lanes<L: Lanes>(v: [L; 3]) -> L {
    unit3_lanes(v).1
}

pub(crate) fn norm4(a: [f64; 4]) -> f64 {
    norm_n(&a)
}

/// Divides `a` by its norm: as the batch kernels do it where the
/// components are within 1e±150, and outside on `a` scaled into that range
/// by a power of two ([`range_scale`]), which changes no bit of the result:
/// `normalize(v · 2^k) = normalize(v)` (for `v` not already unit).
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroNorm`], naming `param`.
pub(crate) fn normalize_n<const N: usize>(param: &'static str, a: [f64; N]) -> Result<[f64; N], Error> {
    normalized(param, a, unit_lanes)
}

/// The canonical unit quaternion of `[x, y, z, w]`: [`normalize_n`], then
/// [`canonical_sign`] ([`unit_canonical`]).
///
/// # Errors
/// As [`normalize_n`].
pub(crate) fn canonical_unit(param: &'static str, q: [f64; 4]) -> Result<[f64; 4], Error> {
    normalized(param, q, unit_canonical)
}

/// [`canonical_unit`] of `q` where its components are within 1e±150, the
/// common case, else `None`; inline, for the export that takes one
/// quaternion (about a fifth faster than through the out-of-line
/// [`crate::Rotation::from_quaternion`], whose result comes back through
/// memory).
#[cfg(target_arch = "wasm32")]
#[inline(always)]
pub(crate) fn canonical_unit_in_range(q: [f64; 4]) -> Option<[f64; 4]> {
    in_range(&q).then(|| unit_canonical(q))
}

/// Lanes within 1e±150 ([`in_range`]) normalized ([`unit_lanes`]) with
/// their sign made canonical ([`canonical_sign`]; −0 becomes +0).
#[inline(always)]
pub(crate) fn unit_canonical<L: Lanes>(q: [L; 4]) -> [L; 4] {
    canonical_sign(unit_lanes(q))
}

/// [`normalize_n`] with `unit` in place of [`unit_lanes`].
#[inline(always)]
fn normalized<const N: usize>(
    param: &'static str,
    a: [f64; N],
    unit: impl Fn([f64; N]) -> [f64; N],
) -> Result<[f64; N], Error> {
    ensure_finite(param, &a)?;
    if in_range(&a) {
        return Ok(unit(a));
    }
    let m = max_abs(&a);
    if m == 0.0 {
        return Err(Error::ZeroNorm { param });
    }
    // The scaled largest component lies in [2, 4), or for a subnormal one
    // in [2^-474, 2^-422): in range.
    let s = range_scale(m);
    Ok(unit(a.map(|v| v * s)))
}

pub(crate) fn normalize4(param: &'static str, a: [f64; 4]) -> Result<[f64; 4], Error> {
    normalize_n(param, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_mathematica_product() {
        // Quaternion[2,1,1,3] ** Quaternion[2,1,1,0] ** Quaternion[1,1,1,1] = Quaternion[-12,4,14,2]
        let p = Quaternion::from_array([2.0, 1.0, 1.0, 3.0], true)
            * Quaternion::from_array([2.0, 1.0, 1.0, 0.0], true)
            * Quaternion::from_array([1.0, 1.0, 1.0, 1.0], true);
        assert_eq!(p.to_array(true), [-12.0, 4.0, 14.0, 2.0]);
    }

    #[test]
    fn norm_neither_overflows_nor_underflows() {
        assert_eq!(
            Quaternion::new(1e300, 0.0, 0.0, 1e300).norm(),
            1e300 * 2f64.sqrt()
        );
        assert_eq!(Quaternion::new(1e-300, 0.0, 0.0, 0.0).norm(), 1e-300);
        assert_eq!(Quaternion::new(5e-324, 0.0, 0.0, 0.0).norm(), 5e-324);
        let n = Quaternion::new(1e300, 0.0, 0.0, 1e300).normalize("q").unwrap();
        assert!((n.0.x - std::f64::consts::FRAC_1_SQRT_2).abs() < 2e-16);
        assert_eq!(
            Quaternion::new(5e-324, 0.0, 0.0, 0.0)
                .normalize("q")
                .unwrap()
                .to_array(false),
            [1.0, 0.0, 0.0, 0.0]
        );
    }

    /// Within `ulps` units in the last place of `want` (a normal number).
    fn close(got: f64, want: f64, ulps: f64) -> bool {
        (got - want).abs() <= ulps * f64::EPSILON * want.abs()
    }

    #[test]
    fn components_far_apart_keep_the_small_ones() {
        // Exact references: the normalized small component is the ratio,
        // atan2 of a tiny ratio is the ratio, e^w scales exp's vector part.
        // The fixed 2^∓600 scales these had went below the subnormals (0) or
        // into them (digits lost); exp underflowed e^w · sin|v|/|v| first.
        let n = |q: [f64; 4]| {
            Quaternion::from_array(q, false)
                .normalize("q")
                .unwrap()
                .to_array(false)
        };
        assert!(
            close(n([1e-150, 0.0, 0.0, 1e150])[0], 1e-300, 2.0),
            "{:?}",
            n([1e-150, 0.0, 0.0, 1e150])
        );
        assert!(close(n([1e-140, 0.0, 0.0, 1e160])[0], 1e-300, 2.0));
        assert!(close(n([1e160, 0.0, 0.0, 1e-130])[3], 1e-290, 2.0));
        assert!(close(n([1e-300, 0.0, 0.0, 1e-150])[0], 1e-150, 2.0));
        let log = Quaternion::new(1e-160, 0.0, 0.0, 1e140).log("q").unwrap();
        assert!(close(log.0.x, 1e-300, 2.0), "{log:?}");
        // A vector part whose norm overflows: the angle from the scaled ratio
        // (each component 0.58301873…, by 60-digit mpmath).
        let log = Quaternion::new(1.3e308, 1.3e308, 0.0, 1.7e308).log("q").unwrap();
        assert!(close(log.0.x, 0.583_018_738_924_656_2, 4.0), "{log:?}");
        let log = Quaternion::new(1.5e308, 1.5e308, 0.0, -1e308).log("q").unwrap();
        assert!(close(log.0.y, 1.422_208_811_535_195_9, 4.0), "{log:?}");
        // A subnormal angle beside a w of ordinary size: w scaled no further than 2^1002.
        let log = Quaternion::new(0.0, 0.0, f64::MIN_POSITIVE, 58.0)
            .log("q")
            .unwrap();
        let want = f64::MIN_POSITIVE / 58.0;
        assert!((log.0.z - want).abs() <= 5e-324, "{log:?} against {want:e}");
        // Scaled to [1, 2), a largest component of 1 + 2⁻⁵² times a power of two
        // passed for unit and came back undivided.
        for k in [-700, -400, 400, 700] {
            let q = [0.0, 0.0, 0.0, (1.0 + f64::EPSILON) * 2f64.powi(k)];
            assert_eq!(n(q), [0.0, 0.0, 0.0, 1.0], "2^{k}");
        }
        for (v, w) in [(1e300, -690.0), (1e10, -705.0), (3.0, -700.0)] {
            let tiny = Quaternion::new(v, 0.0, 0.0, w).exp("q").unwrap();
            let unit = Quaternion::new(v, 0.0, 0.0, 0.0).exp("q").unwrap();
            assert!(
                close(tiny.0.x, unit.0.x * w.exp(), 4.0),
                "e^({w} + {v} i): {tiny:?}"
            );
        }
        let r = crate::Rotation::IDENTITY;
        assert_eq!(
            r.apply([1.7e308, 1e-300, 2e-300]).unwrap(),
            [1.7e308, 1e-300, 2e-300]
        );
        assert_eq!(r.apply([1e301, 1e-140, 0.0]).unwrap(), [1e301, 1e-140, 0.0]);
    }

    /// `x · 2^k` where that is exact (no rounding in the subnormals, no
    /// overflow), for `|k| ≤ 1000`.
    fn scaled_exactly(x: f64, k: i32) -> Option<f64> {
        let y = x * 2f64.powi(k);
        (y.is_finite() && y * 2f64.powi(-k) == x).then_some(y)
    }

    #[test]
    fn huge_and_tiny_quaternions_keep_every_bit() {
        // q = c · 2^k, exactly, for ordinary c: the norm is norm(c) · 2^k,
        // the unit quaternion that of c, and the inverse c⁻¹ · 2^-k, to the
        // bit, wherever those are exact. Dividing by the largest component
        // instead rounded the scaled components: the norm differed for 37%
        // of these, the unit quaternion for 83%, the inverse for 92%.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
        };
        let mut compared = [0; 3];
        for _ in 0..5000 {
            let c = [uniform(), uniform(), uniform(), uniform()];
            let qc = Quaternion::from_array(c, false);
            let (norm, unit, inverse) = (qc.norm(), qc.normalize("q").unwrap(), qc.inverse("q").unwrap());
            for k in [-1000, -800, -600, 600, 800, 1000] {
                let Some(q) = c
                    .iter()
                    .map(|v| scaled_exactly(*v, k))
                    .collect::<Option<Vec<_>>>()
                else {
                    continue;
                };
                let q = Quaternion::new(q[0], q[1], q[2], q[3]);
                if let Some(want) = scaled_exactly(norm, k) {
                    assert_eq!(q.norm(), want, "{c:?} · 2^{k}");
                    compared[0] += 1;
                }
                assert_eq!(q.normalize("q").unwrap(), unit, "{c:?} · 2^{k}");
                compared[1] += 1;
                let got = q.inverse("q").unwrap().to_array(false);
                let want = inverse.to_array(false).map(|v| scaled_exactly(v, -k));
                if want.iter().all(|v| v.is_some()) {
                    assert_eq!(got, want.map(Option::unwrap), "{c:?} · 2^{k}");
                    compared[2] += 1;
                }
            }
        }
        assert!(compared.iter().all(|n| *n > 20_000), "{compared:?}");
    }

    #[test]
    fn inverse_of_huge_and_tiny_quaternions() {
        // [1e308; 4]: |q|² = 4e616 is +∞, but q⁻¹ = q*/4e616 is 2.5e-309
        // per component (it was the zero quaternion, and q·q⁻¹ = 0).
        let q = Quaternion::new(1e308, 1e308, 1e308, 1e308);
        let inv = q.inverse("q").unwrap().to_array(false);
        let c = 0.25 / 1e308;
        for (got, want) in inv.iter().zip([-c, -c, -c, c]) {
            assert!((got - want).abs() <= 5e-324, "{inv:?}");
        }
        let p = (q * q.inverse("q").unwrap()).to_array(false);
        assert!(
            (p[3] - 1.0).abs() <= 1e-14 && p[..3].iter().all(|v| v.abs() <= 1e-14),
            "{p:?}"
        );
        assert_eq!(q.norm(), f64::INFINITY, "2e308 does not fit in f64");
        assert_eq!(q.normalize("q").unwrap().to_array(false), [0.5; 4]);
        // Tiny but with a representable inverse: |q|² underflows to 0.
        let q = Quaternion::new(3e-309, 0.0, 0.0, 4e-309);
        let p = (q * q.inverse("q").unwrap()).to_array(false);
        assert!(
            (p[3] - 1.0).abs() <= 1e-15 && p[..3].iter().all(|v| *v == 0.0),
            "{p:?}"
        );
        assert_eq!(
            Quaternion::new(1e-300, 0.0, 0.0, 0.0)
                .inverse("q")
                .unwrap()
                .to_array(false),
            [-1e300, 0.0, 0.0, 0.0]
        );
        // Tiny with an inverse beyond f64::MAX (1/5e-324 = 2e323): refused,
        // where it was infinite components.
        for q in [[5e-324, 0.0, 0.0, 0.0], [1e-310, 2e-310, 3e-310, 4e-310]] {
            assert_eq!(
                Quaternion::from_array(q, false).inverse("q"),
                Err(Error::Overflow { param: "q" }),
                "{q:?}"
            );
        }
        // Subnormal components: norm and unit quaternion exact.
        let q = Quaternion::new(3e-320, 0.0, 0.0, 4e-320);
        assert_eq!(q.norm(), 5e-320);
        assert_eq!(q.normalize("q").unwrap().to_array(false), [0.6, 0.0, 0.0, 0.8]);
    }

    #[test]
    fn zero_and_nan_are_errors() {
        assert_eq!(
            Quaternion::new(0.0, 0.0, 0.0, 0.0).normalize("q"),
            Err(Error::ZeroNorm { param: "q" })
        );
        assert_eq!(
            Quaternion::new(f64::NAN, 0.0, 0.0, 1.0).normalize("q"),
            Err(Error::NonFinite { param: "q" })
        );
        assert!(Quaternion::new(0.0, 0.0, 0.0, 0.0).inverse("q").is_err());
        assert!(Quaternion::new(0.0, 0.0, 0.0, 0.0).log("q").is_err());
    }

    #[test]
    fn inverse_of_general_quaternion() {
        let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
        let p = q * q.inverse("q").unwrap();
        for (a, b) in p.to_array(false).iter().zip([0.0, 0.0, 0.0, 1.0]) {
            assert!((a - b).abs() < 1e-15, "{p:?}");
        }
    }

    #[test]
    fn exp_log_inverse_pair() {
        let q = Quaternion::new(0.3, -0.2, 0.5, 1.7);
        let back = q.log("q").unwrap().exp("q").unwrap();
        for (a, b) in back.to_array(false).iter().zip(q.to_array(false)) {
            assert!((a - b).abs() < 1e-15, "{back:?}");
        }
        // exp(θ/2 · i) is the rotation by θ about x.
        let e = Quaternion::new(0.25, 0.0, 0.0, 0.0).exp("q").unwrap();
        assert!((e.0.x - 0.25f64.sin()).abs() < 1e-17 && (e.0.w - 0.25f64.cos()).abs() < 1e-17);
        // Tiny vector parts keep relative precision.
        let t = Quaternion::new(1e-20, 0.0, 0.0, 1.0).log("q").unwrap();
        assert_eq!(t.0.x, 1e-20);
        assert_eq!(
            Quaternion::new(0.0, 0.0, 0.0, -2.0).log("q").unwrap().0.x,
            std::f64::consts::PI
        );
    }

    #[test]
    fn exp_refuses_what_does_not_fit() {
        // A component NaN or infinite: NaN was "overflow", w = −∞ the zero quaternion.
        for q in [
            [f64::NAN, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, f64::NEG_INFINITY],
            [1.0, 0.0, 0.0, f64::NEG_INFINITY],
        ] {
            assert_eq!(
                Quaternion::new(q[0], q[1], q[2], q[3]).exp("q"),
                Err(Error::NonFinite { param: "q" })
            );
        }
        let over = Err(Error::Overflow { param: "q" });
        // |v| beyond f64::MAX, and e^w beyond it: were NaN.
        assert_eq!(Quaternion::new(1.7e308, 1.7e308, 1.7e308, 0.0).exp("q"), over);
        assert_eq!(Quaternion::new(0.0, 0.0, 0.0, 1000.0).exp("q"), over);
        assert_eq!(Quaternion::new(1.0, 0.0, 0.0, 1000.0).exp("q"), over);
        let e = Quaternion::new(1.7e308, 0.0, 0.0, 0.0).exp("q").unwrap();
        assert!(e.to_array(false).iter().all(|c| c.is_finite()) && (e.norm() - 1.0).abs() < 1e-15);
        assert!(Quaternion::new(0.0, 0.0, 0.0, 709.0)
            .exp("q")
            .unwrap()
            .0
            .w
            .is_finite());
    }

    #[test]
    fn log_of_subnormal_quaternions_keeps_the_angle() {
        // References: mpmath, 50 digits, of the exact doubles. The vector
        // part was 8% off ([0.26296…, 0.52593…]): |v| rounded to a subnormal.
        let l = Quaternion::new(5e-324, 1e-323, 0.0, 1.5e-323).log("q").unwrap();
        let want = [0.28645028645131376, 0.5729005729026275, 0.0, -743.1205432565737];
        for (got, want) in l.to_array(false).iter().zip(want) {
            assert!(
                (got - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
                "{got} vs {want}"
            );
        }
        // Only the vector part subnormal: the angle is |v|/w, x = vx/w.
        let l = Quaternion::new(5e-324, 1e-323, 0.0, 1e-140).log("q").unwrap();
        let want = 5e-324 / 1e-140;
        assert!(
            (l.0.x - want).abs() <= 4.0 * f64::EPSILON * want,
            "{} vs {want}",
            l.0.x
        );
        let l = Quaternion::new(2.5e-320, 2.5e-320, 2.5e-320, 2.5e-320)
            .log("q")
            .unwrap();
        // atan2(√3, 1)/√3 = π/(3√3) for each component.
        let want = std::f64::consts::PI / (3.0 * 3f64.sqrt());
        assert!(
            (l.0.x - want).abs() <= 4.0 * f64::EPSILON * want,
            "{} vs {want}",
            l.0.x
        );
    }
}
