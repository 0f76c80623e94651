//! [`RotationSpline`]: rotations through keyframes with continuous angular
//! rate and acceleration, as SciPy's
//! `scipy.spatial.transform.RotationSpline`.
//!
//! Between keyframes `k` and `k + 1` the rotation is `R_k · exp(v(t))`,
//! where the rotation vector `v` is a cubic in `t − t_k` with `v(t_k) = 0`
//! and `v(t_{k+1})` the rotation vector of `R_k⁻¹ R_{k+1}` (angle in
//! `[0, π]`, the shorter way round, as [`crate::keyframes::Slerp`]). The
//! cubics' slopes are chosen, as SciPy does (Kozlov's "Smooth attitude
//! interpolation"), so that the angular rate and the angular acceleration
//! are continuous at every keyframe; at the first and last keyframes the
//! rate is that of the first and last steps taken at a constant rate
//! (`v_0/Δt_0` and `v_{n−1}/Δt_{n−1}`). The acceleration condition is
//! not linear in the rates: like SciPy, rotkit solves the linearized
//! block-tridiagonal system again with the nonlinear term from the
//! previous rates, at most 10 times, until no rate changes by more than
//! `1e-9 · (1 + |rate|)`, rates in radians per longest gap between
//! keyframes. SciPy takes them per unit of time, which makes its test
//! absolute for small rates: with times in ms or ns its iteration stops
//! after one solve, its acceleration jumping at keyframes (by 3e-2 of its
//! size for keyframes 1e9 units apart). In units of the longest gap the
//! spline does not depend on the unit of time, and the test bounds what
//! the last change of rates moves a rotation to about 1e-9 rad (a change
//! `δ` of a rate moves the segments beside it by at most `4/27 · δ · Δt`);
//! where the longest gap is 1 it is SciPy's.
//!
//! Angular rates and accelerations are in the **body frame** (SciPy's
//! convention too): `ω` with `R⁻¹ Ṙ = [ω]×`, so `R(t + h) ≈ R(t) ·
//! exp(h ω)`; the world-frame rate is `R ω`.
//!
//! Times outside the keyframes' range extrapolate, as SciPy's (its
//! `PPoly` extrapolates): before the first keyframe the first cubic is
//! continued, after the last the last one.
//!
//! Where SciPy's formulas lose digits, rotkit's do not: the coefficients
//! of the nonlinear term, `(2(1 − cos θ) − θ sin θ)/θ⁴` and
//! `(3 sin θ − θ cos θ − 2θ)/θ⁵`, cancel almost all their digits for
//! `θ` between 1e-4 and 1e-2, where SciPy evaluates them as written (it
//! switches to series only below 1e-4, and its series has `θ²/12604`
//! for `θ²/1260`); rotkit uses series up to `θ = 1`. Elsewhere results
//! agree with SciPy to rounding.

use glam::{DMat3, DVec3};

use crate::batch::BatchError;
use crate::error::Error;
use crate::from_rotation_vector;
use crate::kernels::sin_cos_f64;
use crate::keyframes::{check_keyframes, segment};
use crate::rotation::Rotation;
use crate::to_rotation_vector;

/// SciPy's `RotationSpline.MAX_ITER` and `TOL`.
const MAX_ITER: usize = 10;
const TOL: f64 = 1e-9;

/// `Σ c_i x^i` (Horner), for the series in `θ²`.
fn series(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// The two coefficients of the rate matrix [`rate_matrix`], from `θ²`
/// (series below `θ = 1`, closed forms above). The series tables below hold
/// Taylor coefficients in `θ²`, up to the first below 1e-19 of the leading
/// one (the next is below 1e-19 of it at `θ = 1`).
#[derive(Debug, Clone, Copy)]
struct Coefficients {
    /// `(1 − cos θ)/θ²`.
    cos_term: f64,
    /// `(θ − sin θ)/θ³`.
    sin_term: f64,
}

impl Coefficients {
    fn of(theta2: f64) -> Self {
        if theta2 < 1.0 {
            return Coefficients {
                cos_term: series(COS_TERM, theta2),
                sin_term: series(SIN_TERM, theta2),
            };
        }
        let theta = theta2.sqrt();
        let (s, c) = sin_cos_f64(0.5 * theta);
        Coefficients {
            cos_term: 2.0 * s * s / theta2,
            sin_term: (theta - 2.0 * s * c) / (theta2 * theta),
        }
    }
}

const COS_TERM: &[f64] = &[
    0.5,
    -0.041666666666666664,
    0.001388888888888889,
    -2.48015873015873e-05,
    2.755731922398589e-07,
    -2.08767569878681e-09,
    1.1470745597729725e-11,
    -4.779477332387385e-14,
    1.5619206968586225e-16,
    -4.110317623312165e-19,
];
const SIN_TERM: &[f64] = &[
    0.16666666666666666,
    -0.008333333333333333,
    0.0001984126984126984,
    -2.7557319223985893e-06,
    2.505210838544172e-08,
    -1.6059043836821613e-10,
    7.647163731819816e-13,
    -2.8114572543455206e-15,
    8.22063524662433e-18,
    -1.9572941063391263e-20,
];
/// `(2(1 − cos θ) − θ sin θ)/θ⁴`.
const ACC_COS: &[f64] = &[
    0.08333333333333333,
    -0.005555555555555556,
    0.00014880952380952382,
    -2.204585537918871e-06,
    2.08767569878681e-08,
    -1.376489471727567e-10,
    6.691268265342339e-13,
    -2.499073114973796e-15,
    7.398571721961897e-18,
    -1.7793582784901146e-20,
];
/// `(3 sin θ − θ cos θ − 2θ)/θ⁵`.
const ACC_SIN: &[f64] = &[
    -0.016666666666666666,
    0.0007936507936507937,
    -1.6534391534391536e-05,
    2.0041686708353376e-07,
    -1.6059043836821615e-09,
    9.17659647818378e-12,
    -3.936040156083729e-14,
    1.3153016394598927e-16,
    -3.523129391410427e-19,
];
/// `(1 − (θ/2) cot(θ/2))/θ²`.
const RATE_TO_DOT: &[f64] = &[
    0.08333333333333333,
    0.001388888888888889,
    3.306878306878307e-05,
    8.267195767195768e-07,
    2.08767569878681e-08,
    5.284190138687493e-10,
    1.3382536530684679e-11,
    3.3896802963225827e-13,
    8.586062056277845e-15,
    2.174868698558062e-16,
    5.5090028283602295e-18,
    1.3954464685812522e-19,
];

fn skew(v: DVec3) -> DMat3 {
    // Columns of [v]×.
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// SciPy's `_rotvec_dot_to_angular_rate_matrix`: `ω = J(v) v̇` (the right
/// Jacobian of `exp`), `J = I − k₁[v]× + k₂[v]×²`.
fn rate_matrix(v: DVec3) -> DMat3 {
    let k = Coefficients::of(v.length_squared());
    let s = skew(v);
    DMat3::IDENTITY - s * k.cos_term + s * s * k.sin_term
}

/// SciPy's `_angular_rate_to_rotvec_dot_matrix`: `v̇ = J(v)⁻¹ ω`,
/// `J⁻¹ = I + [v]×/2 + k[v]×²`. Used at steps' rotation vectors only
/// (`θ ≤ π`, where `tan(θ/2)` is finite or, at π, huge).
fn dot_matrix(v: DVec3) -> DMat3 {
    let theta2 = v.length_squared();
    let k = if theta2 < 1.0 {
        series(RATE_TO_DOT, theta2)
    } else {
        let theta = theta2.sqrt();
        let (s, c) = sin_cos_f64(0.5 * theta);
        (1.0 - 0.5 * theta * c / s) / theta2
    };
    let s = skew(v);
    DMat3::IDENTITY + s * 0.5 + s * s * k
}

/// SciPy's `_angular_acceleration_nonlinear_term`: the part of the angular
/// acceleration quadratic in `v̇`.
fn nonlinear(v: DVec3, v_dot: DVec3) -> DVec3 {
    let theta2 = v.length_squared();
    let (k1, k2, k3) = if theta2 < 1.0 {
        (
            series(ACC_COS, theta2),
            series(ACC_SIN, theta2),
            series(SIN_TERM, theta2),
        )
    } else {
        let theta = theta2.sqrt();
        let (s, c) = sin_cos_f64(0.5 * theta);
        let (sin, cos) = (2.0 * s * c, 1.0 - 2.0 * s * s);
        let theta4 = theta2 * theta2;
        (
            (4.0 * s * s - theta * sin) / theta4,
            (3.0 * sin - theta * cos - 2.0 * theta) / (theta4 * theta),
            (theta - sin) / (theta2 * theta),
        )
    };
    let dp = v.dot(v_dot);
    let cp = v.cross(v_dot);
    let ccp = v.cross(cp);
    let dccp = v_dot.cross(cp);
    dp * (k1 * cp + k2 * ccp) + k3 * dccp
}

/// Solves the block-tridiagonal system with blocks `lower[r]` (left of the
/// diagonal, row `r ≥ 1`), `diag[r]·I` and `upper[r]` (right, row
/// `r < n − 1`), by block elimination without pivoting (block Thomas).
/// SciPy's matrix is block diagonally dominant (`‖J‖ ≤ 1`,
/// `‖J⁻¹‖ ≤ π/2 < 2`), so elimination without pivoting is stable. The
/// factorization, done once, is kept for the repeated right-hand sides.
struct BlockTridiagonal {
    lower: Vec<DMat3>,
    /// `(diag − lower·C_{r−1})⁻¹` of each row.
    pivots: Vec<DMat3>,
    /// `C_r = pivot_r · upper_r`.
    c: Vec<DMat3>,
}

impl BlockTridiagonal {
    fn new(lower: Vec<DMat3>, diag: &[f64], upper: &[DMat3]) -> Self {
        let n = diag.len();
        let mut pivots = Vec::with_capacity(n);
        let mut c: Vec<DMat3> = Vec::with_capacity(n);
        for r in 0..n {
            let mut m = DMat3::from_diagonal(DVec3::splat(diag[r]));
            if r > 0 {
                m -= lower[r] * c[r - 1];
            }
            let pivot = m.inverse();
            c.push(if r + 1 < n { pivot * upper[r] } else { DMat3::ZERO });
            pivots.push(pivot);
        }
        BlockTridiagonal { lower, pivots, c }
    }

    fn solve(&self, b: &[DVec3]) -> Vec<DVec3> {
        let n = b.len();
        let mut d: Vec<DVec3> = Vec::with_capacity(n);
        for r in 0..n {
            let rhs = if r > 0 {
                b[r] - self.lower[r] * d[r - 1]
            } else {
                b[r]
            };
            d.push(self.pivots[r] * rhs);
        }
        for r in (0..n.saturating_sub(1)).rev() {
            d[r] = d[r] - self.c[r] * d[r + 1];
        }
        d
    }
}

/// A cubic of one segment in its own unit of time, the gap `h`:
/// `v = ((a s + b) s + c) s`, `s = (t − t_k)/h`. Its coefficients are
/// angles (`c = h · v̇(t_k)`), in f64 for any gap, where those in `t − t_k`
/// (`a/h³`) are not: `h³` overflows above gaps of 1e102 and underflows
/// below 1e-103.
#[derive(Debug, Clone, Copy)]
struct Cubic {
    a: DVec3,
    b: DVec3,
    c: DVec3,
    h: f64,
}

/// An interpolator of rotations with continuous angular rate and
/// acceleration (SciPy's `RotationSpline`; the module docs give the
/// method, frames and ranges).
///
/// Exact at keyframes: at `t = t_k` the rotation is keyframe `k`'s, bit
/// for bit. Two keyframes give a constant-rate turn, as [`crate::keyframes::Slerp`].
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, spline::RotationSpline, Rotation};
/// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
/// let spline = RotationSpline::new(&[0.0, 1.0, 2.0, 3.0], &[z(0.0), z(0.5), z(1.0), z(1.5)]).unwrap();
/// assert!(spline.at(1.5).unwrap().angle_to(z(0.75)) < 1e-15);
/// let w = spline.angular_rate(0.7).unwrap();
/// assert!(w[0].abs() < 1e-15 && w[1].abs() < 1e-15 && (w[2] - 0.5).abs() < 1e-15);
/// assert!(spline.angular_acceleration(2.2).unwrap()[2].abs() < 1e-14);
/// ```
#[derive(Debug, Clone)]
pub struct RotationSpline {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
    cubics: Vec<Cubic>,
    converged: bool,
}

impl RotationSpline {
    /// The spline through `rotations[i]` at `times[i]`.
    ///
    /// # Errors
    /// [`Error::TooFew`] naming `rotations` for fewer than 2;
    /// [`Error::Length`] naming `times` when it is not as long as
    /// `rotations`; [`Error::NotIncreasing`] naming `times` with the index
    /// of the first time that is NaN or ±Infinity (`finite: false`) or not
    /// greater than the one before; [`Error::Overflow`] naming `times` when
    /// gaps are so uneven that the solve's terms overflow (a step's angle
    /// over its gap squared, in units of the longest gap: a radian over a
    /// gap 1e-154 of the longest); [`Error::Diverged`] naming `times` when
    /// its iteration's rates pass f64, for gaps so uneven (1e-3 next to
    /// 1e3) that it diverges, where SciPy's fails too. Evenly spaced times
    /// are never refused, however close or far apart (the spline is the
    /// same in any unit of time).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline, Error, Rotation};
    /// let keys = [Rotation::IDENTITY, from_axis_angle([1.0, 0.0, 0.0], 1.0).unwrap()];
    /// assert!(RotationSpline::new(&[0.0, 1.0], &keys).is_ok());
    /// assert_eq!(
    ///     RotationSpline::new(&[0.0, f64::NAN], &keys).unwrap_err(),
    ///     Error::NotIncreasing { param: "times", index: 1, finite: false }
    /// );
    /// assert!(matches!(RotationSpline::new(&[0.0, 1.0, 2.0], &keys), Err(Error::Length { .. })));
    /// ```
    pub fn new(times: &[f64], rotations: &[Rotation]) -> Result<RotationSpline, Error> {
        Self::with_max_iterations(times, rotations, MAX_ITER)
    }

    /// [`RotationSpline::new`] with up to `max_iterations` solves instead
    /// of SciPy's 10, for keyframes whose iteration converges slowly.
    /// SciPy's 10 are often too few for large steps: for random rotations
    /// 0.3 to 3 time units apart its acceleration jumps by about 1e-4 of
    /// its size at keyframes (and [`RotationSpline::converged`] is false),
    /// where 30 iterations meet the tolerance and leave it continuous. The
    /// result then differs from SciPy's by about that much. Steps close to
    /// a half turn may not converge at all (SciPy's neither).
    ///
    /// # Errors
    /// As [`RotationSpline::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline};
    /// let keys: Vec<_> = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0]]
    ///     .iter()
    ///     .map(|axis| from_axis_angle(*axis, 2.5).unwrap())
    ///     .collect();
    /// let times = [0.0, 1.0, 2.0, 3.0];
    /// let scipy = RotationSpline::new(&times, &keys).unwrap();
    /// let converged = RotationSpline::with_max_iterations(&times, &keys, 100).unwrap();
    /// assert!(converged.converged());
    /// assert!(!scipy.converged());
    /// ```
    pub fn with_max_iterations(
        times: &[f64],
        rotations: &[Rotation],
        max_iterations: usize,
    ) -> Result<RotationSpline, Error> {
        check_keyframes(times, rotations.len())?;
        let steps = rotations.len() - 1;
        let dt: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        // The solve runs in units of the longest gap, so that its
        // convergence test is the same whatever the caller's unit of time
        // (see [`RotationSpline::converged`]) and its terms (`1/Δt²`) stay
        // in f64 for any spacing, only its unevenness limited.
        let unit = dt.iter().fold(0.0, |m: f64, &d| m.max(d));
        let u: Vec<f64> = dt.iter().map(|d| d / unit).collect();
        let rv: Vec<DVec3> = rotations
            .windows(2)
            .map(|w| DVec3::from_array(to_rotation_vector(w[0].inverse().multiply(w[1]))))
            .collect();
        // rates[j]: the rate at keyframe j + 1 (SciPy's indexing), in
        // radians per longest gap; the last stays v/Δt of the last step,
        // the first keyframe's is v_0/Δt_0.
        let mut rates: Vec<DVec3> = rv.iter().zip(&u).map(|(v, u)| *v / *u).collect();
        let first = rates[0];
        let dot: Vec<DMat3> = rv.iter().map(|v| dot_matrix(*v)).collect();
        let mut converged = true;
        if steps >= 2 {
            converged = false;
            let inner = steps - 1;
            let rate: Vec<DMat3> = rv.iter().map(|v| rate_matrix(*v)).collect();
            let lower: Vec<DMat3> = (0..inner).map(|r| rate[r] * (2.0 / u[r])).collect();
            let upper: Vec<DMat3> = (0..inner).map(|r| dot[r + 1] * (2.0 / u[r + 1])).collect();
            let diag: Vec<f64> = (0..inner).map(|r| 4.0 * (1.0 / u[r] + 1.0 / u[r + 1])).collect();
            let system = BlockTridiagonal::new(lower, &diag, &upper);
            // (v/u)/u: u² alone underflows (a gap 1e-160 of the longest)
            // where v/u² does not.
            let mut b0: Vec<DVec3> = (0..inner)
                .map(|r| 6.0 * (rv[r] / u[r] / u[r] + rv[r + 1] / u[r + 1] / u[r + 1]))
                .collect();
            b0[0] -= 2.0 / u[0] * (rate[0] * first);
            b0[inner - 1] -= 2.0 / u[steps - 1] * (dot[steps - 1] * rates[steps - 1]);
            // A term past f64 (`v/u²` for a gap 1e-300 of the longest): the
            // spline's accelerations, in units of the longest gap, overflow.
            if !(b0.iter().all(|b| b.is_finite()) && diag.iter().all(|d| d.is_finite())) {
                return Err(Error::Overflow { param: "times" });
            }
            for _ in 0..max_iterations {
                let b: Vec<DVec3> = (0..inner)
                    .map(|j| b0[j] - nonlinear(rv[j], dot[j] * rates[j]))
                    .collect();
                let new = system.solve(&b);
                // From finite terms the rates pass f64 only as the
                // iteration diverges: no later iteration brings them back,
                // and NaN would never pass the test below, so the loop
                // would run all of `max_iterations` (usize::MAX: for ever).
                if !new.iter().all(|r| r.is_finite()) {
                    return Err(Error::Diverged { param: "times" });
                }
                let mut done = true;
                for (old, new) in rates.iter_mut().zip(&new) {
                    let delta = (*new - *old).abs();
                    done &= delta.cmplt(TOL * (DVec3::ONE + new.abs())).all();
                    *old = *new;
                }
                if done {
                    converged = true;
                    break;
                }
            }
        }
        let mut cubics = Vec::with_capacity(steps);
        for j in 0..steps {
            // Rates times the gap: the angles of the Hermite form.
            let start = u[j] * if j == 0 { first } else { rates[j - 1] };
            let end = u[j] * (dot[j] * rates[j]);
            let v = rv[j];
            let cubic = Cubic {
                a: -2.0 * v + start + end,
                b: 3.0 * v - 2.0 * start - end,
                c: start,
                h: dt[j],
            };
            if !(cubic.a.is_finite() && cubic.b.is_finite() && cubic.c.is_finite()) {
                // Past f64 after an iteration that did not converge: it
                // was diverging (its rates grown on the way, not yet
                // past f64 themselves).
                return Err(if converged {
                    Error::Overflow { param: "times" }
                } else {
                    Error::Diverged { param: "times" }
                });
            }
            cubics.push(cubic);
        }
        Ok(RotationSpline {
            times: times.to_vec(),
            rotations: rotations.to_vec(),
            cubics,
            converged,
        })
    }

    /// The keyframe times.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{spline::RotationSpline, Rotation};
    /// let spline = RotationSpline::new(&[0.0, 2.0], &[Rotation::IDENTITY; 2]).unwrap();
    /// assert_eq!(spline.times(), [0.0, 2.0]);
    /// assert_eq!(spline.rotations(), [Rotation::IDENTITY; 2]);
    /// assert!(spline.converged());
    /// ```
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The keyframe rotations.
    ///
    /// See [`RotationSpline::times`] for an example.
    #[must_use]
    pub fn rotations(&self) -> &[Rotation] {
        &self.rotations
    }

    /// Whether the rates met SciPy's tolerance, no rate changing by more
    /// than `1e-9 · (1 + |rate|)` in the last iteration, rates in radians
    /// per longest gap between keyframes (the module docs say why; SciPy's
    /// where that gap is 1), within the iterations allowed (true for two
    /// keyframes, which need none). The same for any unit of time. When
    /// false, as with SciPy's spline then, the spline still passes through
    /// every keyframe with a continuous rate, but its acceleration jumps at
    /// keyframes; [`RotationSpline::with_max_iterations`] can iterate
    /// further.
    ///
    /// See [`RotationSpline::with_max_iterations`] for an example.
    #[must_use]
    pub fn converged(&self) -> bool {
        self.converged
    }

    /// The segment of `t`, `x = t − t_k` and `v, v̇, v̈` there.
    fn local(&self, t: f64, hint: usize) -> Result<(usize, DVec3, DVec3, DVec3), Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite { param: "t" });
        }
        let k = segment(&self.times, t, hint);
        let (t_k, Cubic { a, b, c, h }) = (self.times[k], self.cubics[k]);
        let x = t - t_k;
        // x passes f64 only far outside the range (t = −1e308 with times
        // near 1e308), where s = x/h, in gaps, may not.
        let s = if x.is_finite() { x / h } else { t / h - t_k / h };
        let v = ((a * s + b) * s + c) * s;
        // Divided by h last (and twice rather than by h²): they pass f64,
        // or round to 0, only where the rate and acceleration do.
        let v_dot = ((3.0 * a * s + 2.0 * b) * s + c) / h;
        let v_ddot = (6.0 * a * s + 2.0 * b) / h / h;
        Ok((k, v, v_dot, v_ddot))
    }

    fn rotation_from(&self, t: f64, hint: usize) -> Result<(Rotation, usize), Error> {
        let (k, v, _, _) = self.local(t, hint)?;
        if t == self.times[k] {
            return Ok((self.rotations[k], k));
        }
        if t == self.times[k + 1] {
            return Ok((self.rotations[k + 1], k));
        }
        if !v.is_finite() {
            return Err(Error::Overflow { param: "t" });
        }
        let step = from_rotation_vector(v.to_array()).map_err(|e| e.renamed("t"))?;
        Ok((self.rotations[k].multiply(step), k))
    }

    fn rate_from(&self, t: f64, hint: usize) -> Result<([f64; 3], usize), Error> {
        let (k, v, v_dot, _) = self.local(t, hint)?;
        finite(rate_matrix(v) * v_dot, k)
    }

    fn acceleration_from(&self, t: f64, hint: usize) -> Result<([f64; 3], usize), Error> {
        let (k, v, v_dot, v_ddot) = self.local(t, hint)?;
        finite(rate_matrix(v) * v_ddot + nonlinear(v, v_dot), k)
    }

    /// The rotation at time `t` (any finite time; outside the keyframes'
    /// range the end cubics extrapolate, as SciPy).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `t`; [`Error::Overflow`] naming `t` for a
    /// time so far outside the range that the rotation vector overflows.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline};
    /// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    /// let keys = [z(0.0), z(1.0), z(1.5)];
    /// let spline = RotationSpline::new(&[0.0, 1.0, 2.0], &keys).unwrap();
    /// // Exact at keyframes, bit for bit.
    /// assert_eq!(spline.at(1.0).unwrap(), keys[1]);
    /// // Two keyframes turn at a constant rate, before and after them too.
    /// let line = RotationSpline::new(&[0.0, 1.0], &keys[..2]).unwrap();
    /// assert!(line.at(0.25).unwrap().angle_to(z(0.25)) < 1e-15);
    /// assert!(line.at(-1.0).unwrap().angle_to(z(-1.0)) < 1e-15);
    /// assert!(line.at(f64::INFINITY).is_err());
    /// ```
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        self.rotation_from(t, 0).map(|(r, _)| r)
    }

    /// The angular rate at time `t`, in the body frame, radians per unit of
    /// time (SciPy's `spline(t, 1)`).
    ///
    /// # Errors
    /// As [`RotationSpline::at`], and [`Error::Overflow`] naming `t` where
    /// the rate itself passes f64 (keyframes a radian and 1e-309 apart).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline};
    /// use std::f64::consts::FRAC_PI_2;
    /// // From 90° about x, a turn of 1 rad about the body's z in 1 time unit.
    /// let start = from_axis_angle([1.0, 0.0, 0.0], FRAC_PI_2).unwrap();
    /// let end = start.multiply(from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap());
    /// let spline = RotationSpline::new(&[0.0, 1.0], &[start, end]).unwrap();
    /// let w = spline.angular_rate(0.5).unwrap();
    /// // In the body frame [0, 0, 1]; in the fixed frame it would be [0, −1, 0].
    /// assert!(w[0].abs() < 1e-15 && w[1].abs() < 1e-15 && (w[2] - 1.0).abs() < 1e-15);
    /// ```
    pub fn angular_rate(&self, t: f64) -> Result<[f64; 3], Error> {
        self.rate_from(t, 0).map(|(w, _)| w)
    }

    /// The angular acceleration at time `t`, in the body frame, radians per
    /// unit of time squared (SciPy's `spline(t, 2)`).
    ///
    /// # Errors
    /// As [`RotationSpline::at`], and [`Error::Overflow`] naming `t` where
    /// the acceleration itself passes f64 (keyframes a radian and 1e-155
    /// apart); below f64's smallest it rounds to 0 (1e162 apart).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline};
    /// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    /// let spline = RotationSpline::new(&[0.0, 1.0, 2.0], &[z(0.0), z(1.0), z(3.0)]).unwrap();
    /// // About one axis the acceleration is the derivative of the rate.
    /// let (t, h) = (0.6, 1e-5);
    /// let rate = |t| spline.angular_rate(t).unwrap()[2];
    /// let a = spline.angular_acceleration(t).unwrap();
    /// assert!(a[0].abs() < 1e-12 && a[1].abs() < 1e-12);
    /// assert!((a[2] - (rate(t + h) - rate(t - h)) / (2.0 * h)).abs() < 1e-6);
    /// // About one axis this is the cubic spline through 0, 1, 3 rad with the
    /// // end steps' rates, 1 and 2, as end slopes: slope 1.5 at t = 1
    /// // (1 + 4·1.5 + 2 = 3·(3 − 0)), second derivative 0.8 at t = 0.6.
    /// assert!((rate(1.0) - 1.5).abs() < 1e-15);
    /// assert!((a[2] - 0.8).abs() < 1e-14);
    /// ```
    pub fn angular_acceleration(&self, t: f64) -> Result<[f64; 3], Error> {
        self.acceleration_from(t, 0).map(|(a, _)| a)
    }

    /// [`RotationSpline::at`] for many times: the canonical quaternion
    /// `[x, y, z, w]` of `ts[i]` in `out[4i..4i + 4]`. Sorted times take
    /// O(1) each, others a binary search.
    ///
    /// # Errors
    /// [`Error::Length`] naming `out` (index [`usize::MAX`]) when `out` is
    /// not `4 · ts.len()` long; otherwise the first time refused, with its
    /// index and the error naming `t` (the item, as [`RotationSpline::at`]
    /// names it). Items before it are written.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline, Rotation};
    /// let keys = [Rotation::IDENTITY, from_axis_angle([1.0, 0.0, 0.0], 2.0).unwrap()];
    /// let spline = RotationSpline::new(&[0.0, 1.0], &keys).unwrap();
    /// let (mut q, mut w) = ([0.0; 8], [0.0; 6]);
    /// spline.at_many(&[0.0, 0.5], &mut q).unwrap();
    /// spline.angular_rate_many(&[0.0, 0.5], &mut w).unwrap();
    /// assert!((q[4] - 0.5f64.sin()).abs() < 1e-15 && (q[7] - 0.5f64.cos()).abs() < 1e-15);
    /// assert!((w[3] - 2.0).abs() < 1e-15);
    /// ```
    pub fn at_many(&self, ts: &[f64], out: &mut [f64]) -> Result<(), BatchError> {
        many(ts, out, |t, hint| {
            self.rotation_from(t, hint)
                .map(|(r, k)| (r.to_quaternion(false), k))
        })
    }

    /// [`RotationSpline::angular_rate`] for many times: the body-frame rate
    /// of time `ts[i]`, radians per unit of time, in `out[3i..3i + 3]`.
    /// Sorted times take O(1) each, others a binary search. See
    /// [`RotationSpline::at_many`] for an example.
    ///
    /// # Errors
    /// [`Error::Length`] naming `out` (index [`usize::MAX`]) when `out` is
    /// not `3 · ts.len()` long; otherwise the first time refused by
    /// [`RotationSpline::angular_rate`], with its index and the error
    /// naming `t`. Items before it are written.
    pub fn angular_rate_many(&self, ts: &[f64], out: &mut [f64]) -> Result<(), BatchError> {
        many(ts, out, |t, hint| self.rate_from(t, hint))
    }

    /// [`RotationSpline::angular_acceleration`] for many times: the
    /// body-frame acceleration of time `ts[i]`, radians per unit of time
    /// squared, in `out[3i..3i + 3]`.
    ///
    /// # Errors
    /// [`Error::Length`] naming `out` (index [`usize::MAX`]) when `out` is
    /// not `3 · ts.len()` long; otherwise the first time refused by
    /// [`RotationSpline::angular_acceleration`], with its index and the
    /// error naming `t`. Items before it are written.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, spline::RotationSpline};
    /// let z = |a: f64| from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
    /// let spline = RotationSpline::new(&[0.0, 1.0, 2.0], &[z(0.0), z(1.0), z(3.0)]).unwrap();
    /// let mut out = [0.0; 6];
    /// spline.angular_acceleration_many(&[0.25, 1.5], &mut out).unwrap();
    /// assert_eq!(out[..3], spline.angular_acceleration(0.25).unwrap());
    /// assert_eq!(out[3..], spline.angular_acceleration(1.5).unwrap());
    /// assert_eq!(spline.angular_acceleration_many(&[0.25], &mut out).unwrap_err().index, usize::MAX);
    /// ```
    pub fn angular_acceleration_many(&self, ts: &[f64], out: &mut [f64]) -> Result<(), BatchError> {
        many(ts, out, |t, hint| self.acceleration_from(t, hint))
    }
}

fn finite(w: DVec3, k: usize) -> Result<([f64; 3], usize), Error> {
    if w.is_finite() {
        Ok((w.to_array(), k))
    } else {
        Err(Error::Overflow { param: "t" })
    }
}

/// Runs `f` (a time and the previous segment, to its result and segment)
/// over `ts`, writing `N` numbers per time into `out`.
fn many<const N: usize>(
    ts: &[f64],
    out: &mut [f64],
    f: impl Fn(f64, usize) -> Result<([f64; N], usize), Error>,
) -> Result<(), BatchError> {
    let expected = ts.len().saturating_mul(N);
    if out.len() != expected {
        return Err(BatchError {
            index: usize::MAX,
            error: Error::Length {
                param: "out",
                len: out.len(),
                expected,
                multiple: false,
            },
        });
    }
    let mut hint = 0;
    for (index, (&t, item)) in ts.iter().zip(out.chunks_exact_mut(N)).enumerate() {
        let (value, k) = f(t, hint).map_err(|error| BatchError {
            index,
            error: error.renamed("t"),
        })?;
        hint = k;
        item.copy_from_slice(&value);
    }
    Ok(())
}
