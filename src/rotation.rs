//! [`Rotation`]: a 3D rotation stored as a canonical unit quaternion, and
//! the operations on rotations (composition, inverse, applying to vectors,
//! distance, interpolation, comparison).
//!
//! Conventions, shared by every module: rotations are active and
//! right-handed; as a matrix a rotation acts on column vectors (`v' = R v`);
//! quaternions are `[x, y, z, w]` unless `scalar_first`.

use glam::{DQuat, DVec3};

use crate::double_double::{add_scaled, product3, DoubleDouble};
use crate::error::{ensure_finite, Error};
use crate::kernels;
use crate::lanes::{each, Lanes};
use crate::quaternion::{canonical_unit, hamilton, norm3, norm_n, unit_lanes, Quaternion};

/// A rotation of 3D space. Always holds a unit quaternion in canonical form:
/// `w > 0`, or where `w = 0`, the first non-zero of `x, y, z` positive, so
/// each rotation has exactly one stored form.
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, Rotation};
/// // q and −q are one rotation, stored once: in canonical form (w > 0).
/// let a = Rotation::from_quaternion([0.0, 0.0, 0.6, 0.8], false).unwrap();
/// let b = Rotation::from_quaternion([0.0, 0.0, -0.6, -0.8], false).unwrap();
/// assert_eq!(a, b);
/// assert_eq!(b.to_quaternion(false), [0.0, 0.0, 0.6, 0.8]);
/// // Compose, invert, rotate vectors.
/// let z90 = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let v = z90.multiply(z90).apply([1.0, 0.0, 0.0]).unwrap();
/// assert!((v[0] + 1.0).abs() < 1e-15 && v[1].abs() < 1e-15);
/// assert!(z90.multiply(z90.inverse()).approx_eq(Rotation::IDENTITY, 1e-15));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    q: DQuat,
}

impl Default for Rotation {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Rotation {
    /// The rotation that changes nothing.
    pub const IDENTITY: Rotation = Rotation { q: DQuat::IDENTITY };

    /// From a unit quaternion the caller guarantees is normalized; only the
    /// sign is made canonical.
    pub(crate) fn from_unit(q: DQuat) -> Self {
        Rotation { q: canonical(q) }
    }

    /// From a quaternion the caller guarantees is canonical and unit: one
    /// this crate returned earlier (the JavaScript layer holds those), or
    /// one built so.
    pub(crate) fn from_canonical(q: DQuat) -> Self {
        Rotation { q }
    }

    /// From any non-zero finite quaternion, `[x, y, z, w]` or, with
    /// `scalar_first`, `[w, x, y, z]`; it is normalized without overflow or
    /// underflow, so `[1e300, 0, 0, 1e300]` and `[1e-300, 0, 0, 0]` are fine.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `q`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Rotation;
    /// let r = Rotation::from_quaternion([0.0, 0.0, 2.0, 2.0], false).unwrap();
    /// let [x, y, z, w] = r.to_quaternion(false);
    /// assert!((z - 0.5f64.sqrt()).abs() < 2e-16 && (w - 0.5f64.sqrt()).abs() < 2e-16);
    /// assert_eq!((x, y), (0.0, 0.0));
    /// ```
    // One copy for every caller: inlined where it was called (the export,
    // the batch's exact path, the toolkit), it cost the conversions' wasm
    // 0.9 KB of gzip, and the export was no faster for it.
    #[inline(never)]
    pub fn from_quaternion(q: [f64; 4], scalar_first: bool) -> Result<Self, Error> {
        let [x, y, z, w] = Quaternion::from_array(q, scalar_first).to_array(false);
        let [x, y, z, w] = canonical_unit("q", [x, y, z, w])?;
        Ok(Self::from_canonical(DQuat::from_xyzw(x, y, z, w)))
    }

    /// The canonical unit quaternion, `[x, y, z, w]` or, with
    /// `scalar_first`, `[w, x, y, z]`.
    ///
    /// Scalar-last is the default; `q` and `−q` being one rotation, the sign
    /// is that of the canonical form (`w > 0`, or where `w = 0` the first
    /// non-zero of `x, y, z` positive).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let h = 0.5f64.sqrt();
    /// let r = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
    /// let [x, y, z, w] = r.to_quaternion(false);
    /// assert!(x == 0.0 && y == 0.0 && (z - h).abs() < 2e-16 && (w - h).abs() < 2e-16);
    /// let [w1, _, _, z1] = r.to_quaternion(true);
    /// assert_eq!((w1, z1), (w, z));
    /// // −q comes back as q.
    /// let minus = Rotation::from_quaternion([-0.0, -0.0, -0.6, -0.8], false).unwrap();
    /// assert_eq!(minus.to_quaternion(false), [0.0, 0.0, 0.6, 0.8]);
    /// // A half turn (w = 0): the first non-zero of x, y, z is made positive.
    /// let half = Rotation::from_quaternion([0.0, -1.0, 0.0, 0.0], false).unwrap();
    /// assert_eq!(half.to_quaternion(true), [0.0, 0.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn to_quaternion(self, scalar_first: bool) -> [f64; 4] {
        Quaternion(self.q).to_array(scalar_first)
    }

    /// The canonical unit quaternion as a glam `DQuat`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::Rotation;
    /// let r = Rotation::from_quaternion([0.0, 0.0, 3.0, 4.0], false).unwrap();
    /// let q = r.quat();
    /// assert_eq!([q.x, q.y, q.z, q.w], r.to_quaternion(false));
    /// assert_eq!([q.x, q.y, q.z, q.w], [0.0, 0.0, 0.6, 0.8]);
    /// ```
    #[must_use]
    pub fn quat(self) -> DQuat {
        self.q
    }

    /// `self · other`: the rotation that applies `other` first, then `self`
    /// (the matrix product `R_self R_other`).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, to_matrix};
    /// use std::f64::consts::FRAC_PI_2;
    /// let z90 = from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2).unwrap();
    /// let x90 = from_axis_angle([1.0, 0.0, 0.0], FRAC_PI_2).unwrap();
    /// // x90 first takes +z to −y, then z90 takes −y to +x.
    /// let v = z90.multiply(x90).apply([0.0, 0.0, 1.0]).unwrap();
    /// assert!((v[0] - 1.0).abs() < 1e-15 && v[1].abs() < 1e-15 && v[2].abs() < 1e-15);
    /// // The other order: z90 leaves +z alone, then x90 takes it to −y.
    /// let u = x90.multiply(z90).apply([0.0, 0.0, 1.0]).unwrap();
    /// assert!(u[0].abs() < 1e-15 && (u[1] + 1.0).abs() < 1e-15 && u[2].abs() < 1e-15);
    /// // As matrices: R_self · R_other.
    /// let (a, b, ab) = (to_matrix(z90), to_matrix(x90), to_matrix(z90.multiply(x90)));
    /// for i in 0..3 {
    ///     for j in 0..3 {
    ///         let p: f64 = (0..3).map(|k| a[3 * i + k] * b[3 * k + j]).sum();
    ///         assert!((p - ab[3 * i + j]).abs() < 1e-15);
    ///     }
    /// }
    /// ```
    #[must_use]
    pub fn multiply(self, other: Rotation) -> Rotation {
        // A product of unit quaternions drifts from unit norm by a few ulps;
        // renormalizing keeps long chains of products exact.
        let q = |r: Rotation| [r.q.x, r.q.y, r.q.z, r.q.w];
        let u = unit_lanes(hamilton(q(self), q(other)));
        // A product with one non-zero component (two quarter turns about
        // one axis: a half turn) is ±1 there, exactly: its norm is within
        // rounding of 1, which `unit_lanes` leaves as it is, and
        // [0, 0, 1.0000000000000002, 0] would be shown.
        let [x, y, z, w] = if u.iter().filter(|c| **c == 0.0).count() == 3 {
            u.map(|c| if c == 0.0 { c } else { 1f64.copysign(c) })
        } else {
            u
        };
        Rotation::from_unit(DQuat::from_xyzw(x, y, z, w))
    }

    /// The rotation that undoes this one.
    ///
    /// The conjugate quaternion, made canonical: a half turn (`w = 0`) is its
    /// own inverse.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let r = from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap();
    /// let [x, y, z, w] = r.inverse().to_quaternion(false);
    /// assert!(x == 0.0 && y == 0.0 && (z + 0.25f64.sin()).abs() < 1e-16 && (w - 0.25f64.cos()).abs() < 1e-16);
    /// assert!(r.inverse().approx_eq(from_axis_angle([0.0, 0.0, 1.0], -0.5).unwrap(), 1e-16));
    /// let s = from_axis_angle([1.0, 2.0, 3.0], 2.0).unwrap();
    /// assert!(s.multiply(s.inverse()).angle_to(Rotation::IDENTITY) < 1e-15);
    /// let half = Rotation::from_quaternion([1.0, 0.0, 0.0, 0.0], false).unwrap();
    /// assert_eq!(half.inverse(), half);
    /// ```
    #[must_use]
    pub fn inverse(self) -> Rotation {
        Rotation::from_unit(self.q.conjugate())
    }

    /// Rotates the vector `v` (`R v`), by the rotation matrix: exact where
    /// the matrix is (a quarter turn takes `[1, 0, 0]` to `[0, 1, 0]`, not
    /// to `[0, 1.0000000000000002, 0]` as the quaternion sandwich did).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `v`; [`Error::Overflow`] when a component
    /// of the result exceeds f64::MAX.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Error, Rotation};
    /// // A quarter turn about z, exactly: [1, 0, 0] goes to [0, 1, 0].
    /// let z90 = Rotation::from_quaternion([0.0, 0.0, 1.0, 1.0], false).unwrap();
    /// assert_eq!(z90.apply([1.0, 0.0, 0.0]).unwrap(), [0.0, 1.0, 0.0]);
    /// // Lengths are kept.
    /// let r = from_axis_angle([1.0, 1.0, 0.0], 1.0).unwrap();
    /// let v = r.apply([3.0, 0.0, 4.0]).unwrap();
    /// assert!(((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 5.0).abs() < 1e-14);
    /// assert_eq!(r.apply([f64::NAN, 0.0, 0.0]), Err(Error::NonFinite { param: "v" }));
    /// ```
    pub fn apply(self, v: [f64; 3]) -> Result<[f64; 3], Error> {
        ensure_finite("v", &v)?;
        // Rotating keeps the length, but the sums of three products of a
        // vector near f64::MAX overflow: rotate it scaled down by 4 (exactly,
        // but for subnormal components, and no further, so that its small
        // normal components keep their bits) and scale back.
        let big = v.iter().any(|c| c.abs() > 1e300);
        let scale = if big { 0.25 } else { 1.0 };
        let m = crate::matrix::to_matrix(self);
        let [x, y, z] = v.map(|c| c * scale);
        let row = |k: usize| m[k] * x + m[k + 1] * y + m[k + 2] * z;
        let r = DVec3::new(row(0), row(3), row(6)) / scale;
        if r.is_finite() {
            Ok(r.to_array())
        } else {
            Err(Error::Overflow { param: "v" })
        }
    }

    /// The angle of the rotation `self⁻¹ · other`, in `[0, π]`: exactly 0
    /// for the same rotation, and within a few ulps for tiny angles and
    /// angles near π alike.
    ///
    /// Two unit quaternions `a`, `b` at the 4D angle `φ` have
    /// `|a − b| = 2 sin(φ/2)` and `|a + b| = 2 cos(φ/2)`, and their
    /// rotations differ by `2φ`: the angle is `4·atan2(|a − b|, |a + b|)`,
    /// with `−b` for `b` where that is nearer (`q` and `−q` are one
    /// rotation). The differences of nearly equal components are exact, so
    /// nothing cancels, as it did in the product `a⁻¹b` (which left up to
    /// 1.6e-16 rad in `angle_to(r, r)`, and a relative error of 1e-6 at
    /// 1e-10 rad). Stored quaternions are unit only to rounding, though,
    /// and `a − b` also holds the difference of their norms, along the
    /// bisector `a + b`; that part, `(|a|² − |b|²)/|a + b|`, is removed,
    /// or it would add a relative error of up to 1e-12 at 1e-10 rad.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    /// assert!((z(0.2).angle_to(z(0.9)) - 0.7).abs() < 1e-15);
    /// assert_eq!(z(0.2).angle_to(z(0.2)), 0.0);
    /// // The shorter way round: 4 rad one way is 2π − 4 the other.
    /// assert!((z(-2.0).angle_to(z(2.0)) - (2.0 * std::f64::consts::PI - 4.0)).abs() < 1e-15);
    /// // q and −q are the same rotation.
    /// let q = Rotation::from_quaternion([0.1, 0.2, 0.3, 0.9], false).unwrap();
    /// let minus_q = Rotation::from_quaternion([-0.1, -0.2, -0.3, -0.9], false).unwrap();
    /// assert_eq!(q.angle_to(minus_q), 0.0);
    /// ```
    #[must_use]
    pub fn angle_to(self, other: Rotation) -> f64 {
        // To the identity it is the magnitude, whose formula is exact about
        // a coordinate axis (this one gave 90.00000000000003° for 90°).
        if other == Rotation::IDENTITY {
            return self.magnitude();
        }
        if self == Rotation::IDENTITY {
            return other.magnitude();
        }
        let (a, b) = (self.q.to_array(), other.q.to_array());
        let minus: [f64; 4] = std::array::from_fn(|i| a[i] - b[i]);
        let plus: [f64; 4] = std::array::from_fn(|i| a[i] + b[i]);
        let (n_minus, n_plus) = (norm_n(&minus), norm_n(&plus));
        let (d, s, n_s) = if n_minus <= n_plus {
            (minus, plus, n_plus)
        } else {
            (plus, minus, n_minus)
        };
        // d scaled to a largest component of 1, so that its squares
        // neither underflow nor lose digits.
        let k = d.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if k == 0.0 {
            return 0.0;
        }
        let u = d.map(|v| v / k);
        let along = u.iter().zip(s).map(|(u, s)| u * s).sum::<f64>() / n_s;
        let across = (u.iter().map(|u| u * u).sum::<f64>() - along * along)
            .max(0.0)
            .sqrt();
        (4.0 * kernels::atan2_f64(k * across, n_s)).min(std::f64::consts::PI)
    }

    /// The rotation a fraction `t` of the way from `self` to `other` along
    /// the shorter great arc (`t = 0` gives `self` and `t = 1` gives
    /// `other`, exactly, bit for bit; other `t` extrapolate). Computed as
    /// `self · (self⁻¹ other)^t` through the axis and angle of the relative
    /// rotation, which stays accurate for nearly equal rotations where the
    /// textbook `sin((1−t)θ)/sin θ` form divides by almost zero; for
    /// `t > 0.5` from the other end, `other · (other⁻¹ self)^(1−t)`, so
    /// that neither end is approached by a long step whose rounding would
    /// remain at the end. (Where the two arcs are equally short, a
    /// relative half turn, both ends take the same one.) Which arc is
    /// shorter comes from `self⁻¹ other` in f64: for rotations within about
    /// 1e-16 rad of a half turn apart, whose arcs differ by that much, it
    /// may take the other one (the toolkit's `Slerp` and `rotate_towards`
    /// decide it in double-double).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `t`; [`Error::Overflow`] for a `t` so
    /// large that the angle overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    /// let (a, b) = (z(0.2), z(1.0));
    /// assert!(a.slerp(b, 0.25).unwrap().angle_to(z(0.4)) < 1e-15);
    /// assert_eq!(a.slerp(b, 0.0).unwrap(), a);
    /// assert_eq!(a.slerp(b, 1.0).unwrap(), b);
    /// // Beyond [0, 1] it extrapolates.
    /// assert!(a.slerp(b, 2.0).unwrap().angle_to(z(1.8)) < 1e-15);
    /// // The shorter arc: from 3 rad to −3 rad is 2π − 6 through π, not 6 through 0.
    /// let mid = z(3.0).slerp(z(-3.0), 0.5).unwrap();
    /// assert!(mid.angle_to(z(std::f64::consts::PI)) < 1e-15);
    /// assert!(a.slerp(b, f64::NAN).is_err());
    /// ```
    pub fn slerp(self, other: Rotation, t: f64) -> Result<Rotation, Error> {
        ensure_finite("t", &[t])?;
        if t == 0.0 {
            return Ok(self);
        }
        if t == 1.0 {
            return Ok(other);
        }
        let d = canonical(self.q.conjugate().mul_quat(other.q));
        let v = DVec3::new(d.x, d.y, d.z);
        let s = norm3(v);
        if s == 0.0 {
            return Ok(self);
        }
        // other⁻¹ self is d⁻¹ = (−v, w): the same arc walked back.
        let (from, axis, fraction) = if t <= 0.5 {
            (self, v, t)
        } else {
            (other, -v, 1.0 - t)
        };
        let half = kernels::atan2_f64(s, d.w) * fraction;
        if !half.is_finite() {
            return Err(Error::Overflow { param: "t" });
        }
        let (sin, cos) = kernels::sin_cos_f64(half);
        let step = axis * (sin / s);
        let step = DQuat::from_xyzw(step.x, step.y, step.z, cos);
        Ok(from.multiply(Rotation::from_unit(step)))
    }

    /// The rotation angle, in `[0, π]`: `2·atan2(|v|, w)` of the canonical
    /// quaternion `[v, w]` (`w ≥ 0`), as SciPy's `Rotation.magnitude`.
    /// Exact to the last bits for tiny angles (`2·acos(w)` would lose half
    /// the digits there) and near π alike.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// assert_eq!(Rotation::IDENTITY.magnitude(), 0.0);
    /// let r = from_axis_angle([1.0, 2.0, 3.0], 1e-9).unwrap();
    /// assert!((r.magnitude() - 1e-9).abs() < 1e-24);
    /// ```
    #[must_use]
    pub fn magnitude(self) -> f64 {
        let v = [self.q.x, self.q.y, self.q.z];
        // About a coordinate axis, |v| is that component's size exactly:
        // √(h²) of h = √½ rounded is an ulp above h, and a quarter turn came
        // out 90.00000000000003°.
        let s = match v.iter().filter(|c| **c != 0.0).count() {
            0 | 1 => v[0].abs().max(v[1].abs()).max(v[2].abs()),
            _ => norm3(DVec3::from_array(v)),
        };
        2.0 * kernels::atan2_f64(s, self.q.w)
    }

    /// `self^t`, as SciPy's `Rotation.__pow__`: the rotation about the same
    /// axis by `t` times the angle, `exp(t · log r)`, taken along the
    /// shortest path (the axis and angle in `[0, π]` of the canonical
    /// quaternion, as [`crate::to_rotation_vector`]). `t` is any finite
    /// real: `t = 0` gives the identity, `t = 1` `self` and `t = −1` its
    /// inverse, exactly (as SciPy special-cases them); `t = 0.5` the
    /// square root; negative `t` turn the other way, and `|t| > 1` turn
    /// more than once (so `(r^t)^(1/t)` is `r` only while `|t|·θ ≤ π`).
    /// At an angle of exactly π the two shortest paths are equally short:
    /// the axis is the canonical quaternion's (first non-zero of `x, y, z`
    /// positive), so `r^0.5` turns by π/2 about that axis. (SciPy takes
    /// the sign of the quaternion as it stored it there.)
    ///
    /// θ is rounded to f64 before it is multiplied by `t` (as SciPy's), so
    /// the result is within about `2.4·2^-53·|t|·θ` rad of the exact power
    /// (measured against mpmath; plus one rounding): 1e-10 rad at
    /// `|t|·θ = 4e5`, a radian at [`POW_TURN_LIMIT`] = 2^51.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `t`; [`Error::NoDigits`] naming `t`
    /// where `|t|·θ` exceeds [`POW_TURN_LIMIT`] (no digit of the result
    /// would be right; SciPy returns it, and NaN for `t = 1e300`).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let r = from_axis_angle([0.0, 0.0, 1.0], 0.6).unwrap();
    /// let r3 = r.pow(3.0).unwrap();
    /// assert!(r3.approx_eq(from_axis_angle([0.0, 0.0, 1.0], 1.8).unwrap(), 1e-15));
    /// assert!(r.pow(-0.5).unwrap().approx_eq(from_axis_angle([0.0, 0.0, 1.0], -0.3).unwrap(), 1e-15));
    /// assert!(r.pow(f64::NAN).is_err());
    /// ```
    pub fn pow(self, t: f64) -> Result<Rotation, Error> {
        ensure_finite("t", &[t])?;
        if t == 0.0 {
            return Ok(Rotation::IDENTITY);
        }
        if t == 1.0 {
            return Ok(self);
        }
        if t == -1.0 {
            return Ok(self.inverse());
        }
        let v = DVec3::new(self.q.x, self.q.y, self.q.z);
        let s = norm3(v);
        if s == 0.0 {
            return Ok(Rotation::IDENTITY);
        }
        let half = kernels::atan2_f64(s, self.q.w) * t;
        // θ's rounding, |t| times over, moves the result by about
        // 2.4·2^-53·|t|·θ (measured): a radian at |t|·θ = 2^51.
        if half.abs() > 0.5 * POW_TURN_LIMIT {
            return Err(Error::NoDigits {
                param: "t",
                turn: 2.0 * half.abs(),
            });
        }
        let (sin, cos) = kernels::sin_cos_f64(half);
        let a = v * (sin / s);
        let [x, y, z, w] = unit_lanes([a.x, a.y, a.z, cos]);
        Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
    }

    /// Whether the two rotations differ by at most `tol` radians
    /// ([`Rotation::angle_to`]); `q` and `−q` are the same rotation.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, Rotation};
    /// let a = from_axis_angle([0.0, 1.0, 0.0], 0.3).unwrap();
    /// let b = from_axis_angle([0.0, 1.0, 0.0], 0.3 + 1e-10).unwrap();
    /// assert!(a.approx_eq(b, 1e-9));
    /// assert!(!a.approx_eq(b, 1e-11));
    /// // q and −q: equal.
    /// let q = Rotation::from_quaternion([0.0, 0.6, 0.0, 0.8], false).unwrap();
    /// let minus_q = Rotation::from_quaternion([0.0, -0.6, 0.0, -0.8], false).unwrap();
    /// assert!(q.approx_eq(minus_q, 0.0));
    /// ```
    #[must_use]
    pub fn approx_eq(self, other: Rotation, tol: f64) -> bool {
        self.angle_to(other) <= tol
    }
}

/// The largest `|t|·θ` (radians) that [`Rotation::pow`] takes: 2^51
/// (about 2.3e15), where the rounding of the angle `θ`, `|t|` times over,
/// moves the result by about a radian.
pub const POW_TURN_LIMIT: f64 = 2_251_799_813_685_248.0;

/// `a⁻¹ b` with its sign made canonical ([`canonical`]), its `w` — the dot
/// product `a·b`, whose sign picks the shorter way round — summed in
/// double-double from exact products: within about 1e-16 of a half turn
/// the f64 product's rounding exceeds `a·b` (a [`crate::Slerp`] between
/// rotations that far from π apart went the long way, π off at its
/// midpoint).
#[inline(never)]
pub(crate) fn relative(a: DQuat, b: DQuat) -> DQuat {
    let mut d = a.conjugate().mul_quat(b);
    let (a, b) = (a.to_array(), b.to_array());
    let w = (0..4).fold(DoubleDouble::ZERO, |s, i| {
        add_scaled(s, product3(a[i], b[i], 1.0), 1.0)
    });
    d.w = w.value();
    canonical(d)
}

/// Makes the sign unique: `w > 0`, or where `w = 0` the first non-zero of
/// `x, y, z` positive. Also turns `-0.0` components into `+0.0`.
#[inline(never)]
pub(crate) fn canonical(q: DQuat) -> DQuat {
    let [x, y, z, w] = canonical_sign([q.x, q.y, q.z, q.w]);
    DQuat::from_xyzw(x, y, z, w)
}

/// [`canonical`] on `[x, y, z, w]` lanes of finite components.
///
/// Branch-free where it matters, on one f64 too: the sign is applied by
/// multiplying with `±1` from `copysign`, not chosen by a `select` (V8
/// compiles a scalar f64 `select` to a branch, which the signs of random
/// rotations mispredict); the selects left pick which component decides,
/// and only an exact `w = 0` takes them the other way. On one f64 this is
/// also what lets the single-rotation functions stay off the SIMD lanes,
/// whose round trips through memory cost them more than the mispredictions
/// (measured in wasm, side by side: `inverse` and `multiply` 5–20% and a
/// normalizing `fromQuaternion` 10–25% faster than on the lanes).
#[inline(always)]
pub(crate) fn canonical_sign<L: Lanes>(q: [L; 4]) -> [L; 4] {
    let [x, y, z, w] = q;
    let zero = L::splat(0.0);
    let first_non_zero = |v: L, rest: L| L::select(v.eq(zero), rest, v);
    let key = first_non_zero(w, first_non_zero(x, first_non_zero(y, z)));
    let sign = L::splat(1.0).copysign(key);
    each(q, |c| c * sign + zero)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_sign() {
        let r = Rotation::from_quaternion([0.0, 0.0, 0.0, -1.0], false).unwrap();
        assert_eq!(r.to_quaternion(false), [0.0, 0.0, 0.0, 1.0]);
        assert!(r.to_quaternion(false)[0].is_sign_positive());
        let r = Rotation::from_quaternion([0.0, -1.0, 0.0, 0.0], false).unwrap();
        assert_eq!(r.to_quaternion(false), [0.0, 1.0, 0.0, 0.0]);
        let r = Rotation::from_quaternion([-0.0, 0.0, -3.0, 4.0], false).unwrap();
        assert_eq!(r.to_quaternion(true), [0.8, 0.0, 0.0, -0.6]);
        // w = ±0: the first non-zero of x, y, z decides; every zero is +0.
        for (q, want) in [
            ([-0.0, -0.6, 0.8, -0.0], [0.0, 0.6, -0.8, 0.0]),
            ([0.0, 0.0, -1.0, -0.0], [0.0, 0.0, 1.0, 0.0]),
            ([-0.6, 0.8, 0.0, 0.0], [0.6, -0.8, 0.0, 0.0]),
        ] {
            let got = Rotation::from_quaternion(q, false).unwrap().to_quaternion(false);
            assert_eq!(got, want);
            assert!(got.iter().all(|c| c.is_sign_positive() || *c < 0.0), "{got:?}");
        }
    }

    #[test]
    fn multiply_applies_other_first() {
        let z90 = Rotation::from_quaternion([0.0, 0.0, 1.0, 1.0], false).unwrap();
        let x90 = Rotation::from_quaternion([1.0, 0.0, 0.0, 1.0], false).unwrap();
        // x90 takes y to z; then z90 takes z to z. x90 takes z to -y; z90 takes -y to x.
        let v = z90.multiply(x90).apply([0.0, 0.0, 1.0]).unwrap();
        assert!(
            (v[0] - 1.0).abs() < 1e-15 && v[1].abs() < 1e-15 && v[2].abs() < 1e-15,
            "{v:?}"
        );
    }

    #[test]
    fn quarter_turns_about_one_axis_compose_exactly() {
        for axis in 0..3 {
            let mut q = [0.0; 4];
            q[axis] = std::f64::consts::FRAC_1_SQRT_2;
            q[3] = std::f64::consts::FRAC_1_SQRT_2;
            let quarter = Rotation::from_quaternion(q, false).unwrap();
            let mut half = [0.0; 4];
            half[axis] = 1.0;
            // Was 1.0000000000000002 where the product is 2·(√½)² in f64.
            assert_eq!(quarter.multiply(quarter).to_quaternion(false), half);
            assert_eq!(
                quarter.inverse().multiply(quarter.inverse()).to_quaternion(false),
                half
            );
            assert_eq!(
                quarter.multiply(quarter.inverse()).to_quaternion(false),
                [0.0, 0.0, 0.0, 1.0]
            );
        }
    }

    #[test]
    fn angle_to_is_exact_for_tiny_angles() {
        let a = Rotation::IDENTITY;
        let b = Rotation::from_quaternion([1e-12, 0.0, 0.0, 1.0], false).unwrap();
        assert!((a.angle_to(b) - 2e-12).abs() < 1e-27);
        assert_eq!(a.angle_to(a), 0.0);
        let flip = Rotation::from_quaternion([1.0, 0.0, 0.0, 0.0], false).unwrap();
        assert!((a.angle_to(flip) - std::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn magnitude_and_pow() {
        let tiny = Rotation::from_quaternion([0.0, 3e-20, 0.0, 1.0], false).unwrap();
        assert_eq!(tiny.magnitude(), 6e-20);
        let half = Rotation::from_quaternion([0.0, 0.0, -1.0, 0.0], false).unwrap();
        assert_eq!(half.magnitude(), std::f64::consts::PI);
        // The canonical axis of a half turn is +z: its square root turns
        // by π/2 about +z, [0, 0, √½, √½].
        let [x, y, z, w] = half.pow(0.5).unwrap().to_quaternion(false);
        let h = 0.5f64.sqrt();
        assert!(x == 0.0 && y == 0.0 && (z - h).abs() < 2e-16 && (w - h).abs() < 2e-16);
        assert_eq!(
            tiny.pow(-2.0).unwrap().to_quaternion(false),
            [0.0, -6e-20, 0.0, 1.0]
        );
        assert_eq!(half.pow(f64::NAN), Err(Error::NonFinite { param: "t" }));
        assert!(matches!(
            half.pow(f64::MAX),
            Err(Error::NoDigits { param: "t", .. })
        ));
        assert_eq!(Rotation::IDENTITY.pow(f64::MAX), Ok(Rotation::IDENTITY));
    }

    #[test]
    fn slerp_endpoints_and_midpoint() {
        let a = Rotation::IDENTITY;
        let b = Rotation::from_quaternion([0.0, 0.0, 1.0, 1.0], false).unwrap();
        assert!(a.slerp(b, 0.0).unwrap().angle_to(a) < 1e-16);
        assert!(a.slerp(b, 1.0).unwrap().angle_to(b) < 1e-15);
        let mid = a.slerp(b, 0.5).unwrap();
        assert!((a.angle_to(mid) - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert!((b.angle_to(mid) - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert!(a.slerp(b, f64::NAN).is_err());
    }
}
