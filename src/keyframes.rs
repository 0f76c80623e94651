//! [`Slerp`]: rotations at any time between keyframes, each step between
//! two keyframes a rotation about a fixed axis at a constant rate, as
//! SciPy's `scipy.spatial.transform.Slerp`.
//!
//! Conventions, shared with [`crate::spline`]: keyframe times are finite
//! and strictly increasing (any unit, any origin); at least two keyframes;
//! a time `t` between keyframes `k` and `k + 1` gives the rotation
//! `R_k · exp(α·v_k)` with `α = (t − t_k)/(t_{k+1} − t_k)` and `v_k` the
//! rotation vector of `R_k⁻¹ R_{k+1}` (angle in `[0, π]`, so each step
//! takes the shorter way round).

use glam::DQuat;

use crate::batch::BatchError;
use crate::error::Error;
use crate::kernels;
use crate::quaternion::norm3;
use crate::rotation::{relative, Rotation};

/// Checks keyframe times against the number of rotations: at least 2
/// rotations, as many times, each finite and greater than the one before,
/// and no gap that overflows.
pub(crate) fn check_keyframes(times: &[f64], rotations: usize) -> Result<(), Error> {
    if rotations < 2 {
        return Err(Error::TooFew {
            param: "rotations",
            len: rotations,
            min: 2,
        });
    }
    if times.len() != rotations {
        return Err(Error::Length {
            param: "times",
            len: times.len(),
            expected: rotations,
            multiple: false,
        });
    }
    let mut previous = f64::NEG_INFINITY;
    for (index, &t) in times.iter().enumerate() {
        if !t.is_finite() {
            return Err(Error::NotIncreasing {
                param: "times",
                index,
                finite: false,
            });
        }
        if t <= previous {
            return Err(Error::NotIncreasing {
                param: "times",
                index,
                finite: true,
            });
        }
        if (t - previous).is_infinite() && index > 0 {
            return Err(Error::Overflow { param: "times" });
        }
        previous = t;
    }
    Ok(())
}

/// The segment `k` (keyframes `k`, `k + 1`) that holds `t`: the last `k`
/// with `times[k] <= t`, clamped to the first and last segments (so the
/// last keyframe's time, and later ones, fall in the last segment).
/// `hint`, the segment of the previous call, makes a sorted walk O(1) per
/// time; otherwise a binary search.
pub(crate) fn segment(times: &[f64], t: f64, hint: usize) -> usize {
    let last = times.len().saturating_sub(2);
    let inside = |k: usize| k <= last && times[k] <= t && (k == last || t < times[k + 1]);
    if inside(hint) {
        return hint;
    }
    if inside(hint + 1) {
        return hint + 1;
    }
    times.partition_point(|&x| x <= t).saturating_sub(1).min(last)
}

/// One step between keyframes: the vector part `v` of the canonical
/// quaternion of `R_k⁻¹ R_{k+1}`, its length and the half angle.
#[derive(Debug, Clone, Copy)]
struct Step {
    v: glam::DVec3,
    s: f64,
    half: f64,
}

/// Spherical linear interpolation between keyframe rotations (SciPy's
/// `Slerp`): between consecutive keyframes the rotation turns about a fixed
/// axis at a constant rate, the shorter way round.
///
/// Between keyframes `k` and `k + 1` the step is the rotation vector of
/// `R_k⁻¹ R_{k+1}`, angle in `[0, π]`, exactly as SciPy's
/// `(rotations[:-1].inv() * rotations[1:]).as_rotvec()`: a step of more
/// than half a turn goes the other way round. At exactly half a turn both
/// ways are equally short; rotkit takes the axis of its canonical
/// quaternion (first non-zero component positive), SciPy the one its
/// stored quaternion signs give, so there alone the two may differ.
///
/// Exact at keyframes: at `t = t_k` the result is keyframe `k`'s rotation,
/// bit for bit (SciPy's `R_{k−1} · exp(v_{k−1})` is within an ulp or so).
///
/// # Examples
///
/// ```
/// use rotkit::{from_axis_angle, keyframes::Slerp, Rotation};
/// let keys = [Rotation::IDENTITY, from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap()];
/// let slerp = Slerp::new(&[0.0, 2.0], &keys).unwrap();
/// let half = slerp.at(1.0).unwrap();
/// assert!(half.angle_to(from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap()) < 1e-15);
/// assert_eq!(slerp.at(2.0).unwrap(), keys[1]);
/// assert!(slerp.at(2.5).is_err());
/// ```
#[derive(Debug, Clone)]
pub struct Slerp {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
    steps: Vec<Step>,
}

impl Slerp {
    /// The interpolator through `rotations[i]` at `times[i]`.
    ///
    /// # Errors
    /// [`Error::TooFew`] naming `rotations` for fewer than 2;
    /// [`Error::Length`] naming `times` when it is not as long as
    /// `rotations`; [`Error::NotIncreasing`] naming `times` with the index
    /// of the first time that is NaN or ±Infinity (`finite: false`) or not
    /// greater than the one before; [`Error::Overflow`] naming `times` when
    /// a gap between times exceeds f64::MAX. (SciPy accepts NaN times and
    /// fails later; rotkit refuses them here.)
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, keyframes::Slerp, Error, Rotation};
    /// let keys = [Rotation::IDENTITY, from_axis_angle([1.0, 0.0, 0.0], 1.0).unwrap()];
    /// assert!(Slerp::new(&[0.0, 1.0], &keys).is_ok());
    /// assert_eq!(
    ///     Slerp::new(&[1.0, 1.0], &keys).unwrap_err(),
    ///     Error::NotIncreasing { param: "times", index: 1, finite: true }
    /// );
    /// assert!(matches!(Slerp::new(&[0.0], &keys[..1]), Err(Error::TooFew { .. })));
    /// ```
    pub fn new(times: &[f64], rotations: &[Rotation]) -> Result<Slerp, Error> {
        check_keyframes(times, rotations.len())?;
        let steps = rotations
            .windows(2)
            .map(|pair| {
                let d = relative(pair[0].quat(), pair[1].quat());
                let v = glam::DVec3::new(d.x, d.y, d.z);
                let s = norm3(v);
                Step {
                    v,
                    s,
                    half: kernels::atan2_f64(s, d.w),
                }
            })
            .collect();
        Ok(Slerp {
            times: times.to_vec(),
            rotations: rotations.to_vec(),
            steps,
        })
    }

    /// The keyframe times.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{keyframes::Slerp, Rotation};
    /// let slerp = Slerp::new(&[0.0, 2.0], &[Rotation::IDENTITY; 2]).unwrap();
    /// assert_eq!(slerp.times(), [0.0, 2.0]);
    /// assert_eq!(slerp.rotations(), [Rotation::IDENTITY; 2]);
    /// ```
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The keyframe rotations.
    ///
    /// See [`Slerp::times`] for an example.
    #[must_use]
    pub fn rotations(&self) -> &[Rotation] {
        &self.rotations
    }

    /// The rotation at time `t`, which must lie within `[t₀, tₙ]`, both
    /// inclusive (SciPy: "Interpolation times must be within the range").
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `t`; [`Error::OutOfRange`] naming `t`
    /// outside the keyframes' times.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, keyframes::Slerp, Error};
    /// let z = from_axis_angle([0.0, 0.0, 1.0], 1.0).unwrap();
    /// let x = |a: f64| from_axis_angle([1.0, 0.0, 0.0], a).unwrap();
    /// let keys = [x(0.0), z, z.multiply(x(1.0))];
    /// let slerp = Slerp::new(&[0.0, 1.0, 3.0], &keys).unwrap();
    /// // Halfway through the second segment: half of its step, about the body's x.
    /// assert!(slerp.at(2.0).unwrap().angle_to(z.multiply(x(0.5))) < 1e-15);
    /// assert_eq!(slerp.at(1.0).unwrap(), z);
    /// assert_eq!(
    ///     slerp.at(3.5).unwrap_err(),
    ///     Error::OutOfRange { param: "t", value: 3.5, low: 0.0, high: 3.0 }
    /// );
    /// ```
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        self.at_from(t, 0).map(|(r, _)| r)
    }

    fn at_from(&self, t: f64, hint: usize) -> Result<(Rotation, usize), Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite { param: "t" });
        }
        let (low, high) = (self.times[0], self.times[self.times.len() - 1]);
        if !(low..=high).contains(&t) {
            return Err(Error::OutOfRange {
                param: "t",
                value: t,
                low,
                high,
            });
        }
        let k = segment(&self.times, t, hint);
        // SciPy's alpha, (t − t_k)/Δt_k; in [0, 1] since rounding is monotone.
        let alpha = ((t - self.times[k]) / (self.times[k + 1] - self.times[k])).clamp(0.0, 1.0);
        Ok((self.between(k, alpha), k))
    }

    /// `R_k · exp(α v_k)`, from the nearer end (as [`Rotation::slerp`]) so
    /// that both keyframes are reached exactly.
    fn between(&self, k: usize, alpha: f64) -> Rotation {
        let step = self.steps[k];
        if alpha == 0.0 || step.s == 0.0 {
            return self.rotations[k];
        }
        if alpha == 1.0 {
            return self.rotations[k + 1];
        }
        let (from, v, fraction) = if alpha <= 0.5 {
            (self.rotations[k], step.v, alpha)
        } else {
            (self.rotations[k + 1], -step.v, 1.0 - alpha)
        };
        let (sin, cos) = kernels::sin_cos_f64(step.half * fraction);
        let u = v * (sin / step.s);
        from.multiply(Rotation::from_unit(DQuat::from_xyzw(u.x, u.y, u.z, cos)))
    }

    /// [`Slerp::at`] for many times: the canonical quaternion `[x, y, z, w]`
    /// of time `ts[i]` in `out[4i..4i + 4]`. Sorted times take O(1) each
    /// (a walk along the keyframes), others a binary search.
    ///
    /// # Errors
    /// [`Error::Length`] naming `out` (index [`usize::MAX`]) when `out` is
    /// not `4 · ts.len()` long; otherwise the first time refused by
    /// [`Slerp::at`], with its index and the error naming `t` (as [`Slerp::at`]
    /// does: the item, as a batch's errors name their items). Items before
    /// it are written.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_axis_angle, keyframes::Slerp, Rotation};
    /// let keys = [Rotation::IDENTITY, from_axis_angle([1.0, 0.0, 0.0], 2.0).unwrap()];
    /// let slerp = Slerp::new(&[0.0, 1.0], &keys).unwrap();
    /// let mut out = [0.0; 8];
    /// slerp.at_many(&[0.0, 0.5], &mut out).unwrap();
    /// assert_eq!(out[..4], [0.0, 0.0, 0.0, 1.0]);
    /// assert!((out[4] - 0.5f64.sin()).abs() < 1e-15 && (out[7] - 0.5f64.cos()).abs() < 1e-15);
    /// ```
    pub fn at_many(&self, ts: &[f64], out: &mut [f64]) -> Result<(), BatchError> {
        if out.len() != ts.len().saturating_mul(4) {
            return Err(BatchError {
                index: usize::MAX,
                error: Error::Length {
                    param: "out",
                    len: out.len(),
                    expected: ts.len().saturating_mul(4),
                    multiple: false,
                },
            });
        }
        let mut hint = 0;
        for (index, (&t, item)) in ts.iter().zip(out.chunks_exact_mut(4)).enumerate() {
            let (r, k) = self.at_from(t, hint).map_err(|error| BatchError {
                index,
                error: error.renamed("t"),
            })?;
            hint = k;
            item.copy_from_slice(&r.to_quaternion(false));
        }
        Ok(())
    }
}
