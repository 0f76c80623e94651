//! Converting many rotations at once, over flat `f64` slices: motion-capture
//! tracks, IMU logs, point clouds.
//!
//! Every conversion goes through the same two steps per item, *decode* the
//! input representation into a unit quaternion and *encode* that into the
//! output one, using the same kernels as the single-rotation functions (so
//! a batch gives the results [`crate::Rotation`] gives, to the last ulp or
//! so). In wasm with SIMD the common cases run two items per instruction;
//! items the fast path cannot take — non-finite or zero values, quaternions
//! outside 1e±150, angles beyond the kernels' range, all matrices (whose
//! checks branch) — go one at a time through the exact single-rotation code,
//! with its errors.
//!
//! ```
//! use rotkit::batch::{convert, BatchOptions, Representation};
//! use rotkit::EulerSequence;
//! let quats = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5f64.sqrt(), 0.5f64.sqrt()];
//! let mut angles = [0.0; 6];
//! let zyx = Representation::Euler("ZYX".parse::<EulerSequence>().unwrap());
//! convert(Representation::Quaternion, zyx, &quats, &mut angles, None, BatchOptions::default()).unwrap();
//! assert!((angles[3] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! ```

use std::fmt;

use crate::axis_angle::{
    axis_angle_to_quaternion, quaternion_to_axis_angle, quaternion_to_rotation_vector,
    rotation_vector_to_quaternion,
};
use crate::error::Error;
use crate::euler::{elementals_product, quaternion_to_euler, EulerSequence, Plan};
use crate::kernels::{self, SIN_COS_LIMIT};
use crate::lanes::Lanes;
use crate::matrix::quaternion_to_matrix;
use crate::quaternion::{norm3_lanes, unit_lanes};
use crate::rotation::Rotation;
use crate::{
    from_axis_angle, from_euler, from_matrix, from_rotation_vector, to_axis_angle, to_euler, to_matrix,
    to_rotation_vector,
};

/// A rotation representation and how many numbers one item takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Representation {
    /// `[x, y, z, w]` (or `[w, x, y, z]` with `scalar_first`), 4 numbers;
    /// input need not be normalized.
    Quaternion,
    /// Three angles in sequence order, 3 numbers.
    Euler(EulerSequence),
    /// Row-major matrix for column vectors, 9 numbers.
    Matrix,
    /// Axis `x, y, z` then angle, 4 numbers; output axis is unit, angle in
    /// `[0, π]`.
    AxisAngle,
    /// Axis × angle, 3 numbers.
    RotationVector,
}

impl Representation {
    /// Numbers per item.
    pub fn stride(self) -> usize {
        match self {
            Representation::Quaternion | Representation::AxisAngle => 4,
            Representation::Euler(_) | Representation::RotationVector => 3,
            Representation::Matrix => 9,
        }
    }
}

/// Options shared by every batch conversion.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BatchOptions {
    /// Euler angles, axis-angle angles and rotation vectors in degrees.
    pub degrees: bool,
    /// Quaternions (in and out) as `[w, x, y, z]`.
    pub scalar_first: bool,
    /// Accept any matrix with positive determinant (its nearest rotation).
    pub orthonormalize: bool,
    /// An item that cannot be converted gives NaNs (and gimbal-lock flag 0)
    /// instead of stopping the batch with an error.
    pub invalid_as_nan: bool,
}

/// An item of a batch that could not be converted.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchError {
    /// Which item (not which number): item `index` starts at number
    /// `index · stride`.
    pub index: usize,
    /// Why.
    pub error: Error,
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "item {}: {}", self.index, self.error)
    }
}

impl std::error::Error for BatchError {}

/// Converts every item of `input` from `from` to `to`, writing `output`.
/// `gimbal_lock`, if given, receives 1 for each Euler output item at gimbal
/// lock and 0 otherwise (for other outputs, 0).
///
/// # Errors
/// [`Error::Length`] (with `index` [`usize::MAX`]) when `input` is not a
/// whole number of items or `output` / `gimbal_lock` do not fit it;
/// otherwise the first item that cannot be converted (unless
/// `invalid_as_nan`), with the single-rotation function's error.
pub fn convert(
    from: Representation,
    to: Representation,
    input: &[f64],
    output: &mut [f64],
    mut gimbal_lock: Option<&mut [u8]>,
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let n = items(input, from.stride(), "input")?;
    fits(output.len(), n * to.stride(), "out")?;
    if let Some(flags) = gimbal_lock.as_deref() {
        fits(flags.len(), n, "gimbalLock")?;
    }
    let job = Job::new(from, to, opts);
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        use crate::lanes::F64x2;
        let mut i = 0;
        while i + 2 <= n {
            job.run::<F64x2>(i, input, output, &mut gimbal_lock)?;
            i += 2;
        }
        if i < n {
            // The last odd item runs as a pair with a copy of itself, so the
            // wasm build carries one instance of the pipeline, not two.
            let (si, so) = (from.stride(), to.stride());
            let mut pair_in = [0.0; 18];
            pair_in[..si].copy_from_slice(&input[i * si..]);
            pair_in[si..2 * si].copy_from_slice(&input[i * si..]);
            let mut pair_out = [0.0; 18];
            let mut pair_flags = [0u8; 2];
            let mut flags = gimbal_lock.is_some().then_some(&mut pair_flags[..]);
            job.run::<F64x2>(0, &pair_in[..2 * si], &mut pair_out[..2 * so], &mut flags)
                .map_err(|e| BatchError { index: i, ..e })?;
            output[i * so..].copy_from_slice(&pair_out[..so]);
            if let Some(all) = gimbal_lock {
                all[i] = pair_flags[0];
            }
        }
    }
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    for i in 0..n {
        job.run::<f64>(i, input, output, &mut gimbal_lock)?;
    }
    Ok(())
}

/// An error about the whole batch rather than one item.
fn whole(error: Error) -> BatchError {
    BatchError {
        index: usize::MAX,
        error,
    }
}

/// How many items of `stride` numbers `data` holds.
fn items(data: &[f64], stride: usize, param: &'static str) -> Result<usize, BatchError> {
    if data.len() % stride == 0 {
        Ok(data.len() / stride)
    } else {
        Err(whole(Error::Length {
            param,
            len: data.len(),
            expected: stride,
            multiple: true,
        }))
    }
}

fn fits(len: usize, expected: usize, param: &'static str) -> Result<(), BatchError> {
    if len == expected {
        Ok(())
    } else {
        Err(whole(Error::Length {
            param,
            len,
            expected,
            multiple: false,
        }))
    }
}

/// A conversion with everything that does not depend on the item worked
/// out once.
struct Job {
    from: Representation,
    to: Representation,
    from_plan: Option<Plan>,
    to_plan: Option<Plan>,
    opts: BatchOptions,
    /// Multiplier from input angles to radians, and from radians to output
    /// angles (the constants of `f64::to_radians` / `to_degrees`).
    to_radians: f64,
    from_radians: f64,
}

/// Where quaternion component `k` (0..4 = x, y, z, w) sits in an item.
fn quaternion_slot(k: usize, scalar_first: bool) -> usize {
    if scalar_first {
        (k + 1) % 4
    } else {
        k
    }
}

/// Lanes that are finite (NaN and ±∞ fail `x · 0 == 0`).
#[inline(always)]
fn finite<L: Lanes>(values: &[L]) -> L::Mask {
    let zero = L::splat(0.0);
    values[1..].iter().fold((values[0] * zero).eq(zero), |m, v| {
        L::and(m, (*v * zero).eq(zero))
    })
}

impl Job {
    fn new(from: Representation, to: Representation, opts: BatchOptions) -> Self {
        let plan = |r| match r {
            Representation::Euler(seq) => Some(seq.plan()),
            _ => None,
        };
        let (to_radians, from_radians) = if opts.degrees {
            (1f64.to_radians(), 1f64.to_degrees())
        } else {
            (1.0, 1.0)
        };
        Job {
            from,
            to,
            from_plan: plan(from),
            to_plan: plan(to),
            opts,
            to_radians,
            from_radians,
        }
    }

    /// Converts the `L::LANES` items starting at item `i`.
    #[inline(always)]
    fn run<L: Lanes>(
        &self,
        i: usize,
        input: &[f64],
        output: &mut [f64],
        flags: &mut Option<&mut [u8]>,
    ) -> Result<(), BatchError> {
        let (si, so) = (self.from.stride(), self.to.stride());
        let at = |k: usize| L::from_fn(|lane| input[(i + lane) * si + k]);
        let Some(q) = self.decode::<L>(&at) else {
            for lane in 0..L::LANES {
                self.exact(i + lane, input, output, flags)?;
            }
            return Ok(());
        };
        let (values, lock) = self.encode(q);
        for lane in 0..L::LANES {
            let item = &mut output[(i + lane) * so..(i + lane + 1) * so];
            for (slot, v) in item.iter_mut().zip(&values) {
                *slot = v.lane(lane);
            }
            if let Some(flags) = flags.as_deref_mut() {
                flags[i + lane] = u8::from(lock.lane(lane) != 0.0);
            }
        }
        Ok(())
    }

    /// The item's unit quaternion `[x, y, z, w]` (any sign), or `None` where
    /// a lane needs the exact single-rotation path.
    #[inline(always)]
    fn decode<L: Lanes>(&self, at: &impl Fn(usize) -> L) -> Option<[L; 4]> {
        let limit = L::splat(SIN_COS_LIMIT);
        let rad = L::splat(self.to_radians);
        let half = L::splat(0.5);
        match self.from {
            Representation::Quaternion => {
                let q = [0, 1, 2, 3].map(|k| at(quaternion_slot(k, self.opts.scalar_first)));
                let m = q[1..]
                    .iter()
                    .fold(q[0].abs(), |m, c| L::select(m.lt(c.abs()), c.abs(), m));
                let in_range = L::and(L::splat(1e-150).le(m), m.lt(L::splat(1e150)));
                if !L::all(L::and(finite(&q), in_range)) {
                    return None;
                }
                // Euler angles are invariant to scale: no need to normalize.
                Some(if matches!(self.to, Representation::Euler(_)) {
                    q
                } else {
                    unit_lanes(q)
                })
            }
            Representation::Euler(_) => {
                let h = [0, 1, 2].map(|k| at(k) * rad * half);
                let small = h
                    .iter()
                    .fold(L::splat(0.0).le(limit), |m, a| L::and(m, a.abs().le(limit)));
                if !L::all(L::and(finite(&h), small)) {
                    return None;
                }
                let plan = self.from_plan.as_ref()?;
                Some(unit_lanes(elementals_product(plan, h.map(kernels::sin_cos))))
            }
            Representation::AxisAngle => {
                let axis = [at(0), at(1), at(2)];
                let h = at(3) * rad * half;
                let len = norm3_lanes(axis);
                let ok = L::and(
                    L::and(finite(&[axis[0], axis[1], axis[2], h]), L::splat(0.0).lt(len)),
                    h.abs().le(limit),
                );
                if !L::all(ok) {
                    return None;
                }
                let q = axis_angle_to_quaternion(axis.map(|c| c / len), kernels::sin_cos(h));
                Some(q)
            }
            Representation::RotationVector => {
                let v = [at(0), at(1), at(2)].map(|c| c * rad);
                let theta = norm3_lanes(v);
                if !L::all(L::and(finite(&v), (theta * half).le(limit))) {
                    return None;
                }
                Some(unit_lanes(rotation_vector_to_quaternion(
                    v,
                    theta,
                    kernels::sin_cos(theta * half),
                )))
            }
            Representation::Matrix => None,
        }
    }

    /// The output numbers for unit quaternion lanes, and 1/0 lanes for
    /// gimbal lock.
    #[inline(always)]
    fn encode<L: Lanes>(&self, q: [L; 4]) -> ([L; 9], L) {
        let zero = L::splat(0.0);
        let mut out = [zero; 9];
        let mut lock = zero;
        let deg = L::splat(self.from_radians);
        match self.to {
            Representation::Quaternion => {
                let c = crate::rotation::canonical_sign(q);
                for (k, v) in c.into_iter().enumerate() {
                    out[quaternion_slot(k, self.opts.scalar_first)] = v;
                }
            }
            Representation::Euler(_) => {
                if let Some(plan) = self.to_plan.as_ref() {
                    let (angles, locked) = quaternion_to_euler(plan, q);
                    for (slot, a) in out.iter_mut().zip(angles) {
                        *slot = a * deg;
                    }
                    lock = L::select(locked, L::splat(1.0), zero);
                }
            }
            Representation::Matrix => out = quaternion_to_matrix(q),
            Representation::AxisAngle => {
                let (axis, angle) = quaternion_to_axis_angle(q);
                out[..3].copy_from_slice(&axis);
                out[3] = angle * deg;
            }
            Representation::RotationVector => {
                let v = quaternion_to_rotation_vector(q);
                for (slot, c) in out.iter_mut().zip(v) {
                    *slot = c * deg;
                }
            }
        }
        (out, lock)
    }

    /// Item `index` through the single-rotation functions, with their
    /// checks and errors.
    fn exact(
        &self,
        index: usize,
        input: &[f64],
        output: &mut [f64],
        flags: &mut Option<&mut [u8]>,
    ) -> Result<(), BatchError> {
        let (si, so) = (self.from.stride(), self.to.stride());
        let item = &input[index * si..(index + 1) * si];
        let out = &mut output[index * so..(index + 1) * so];
        let rad = |x: f64| x * self.to_radians;
        let rotation = match self.from {
            Representation::Quaternion => {
                Rotation::from_quaternion([item[0], item[1], item[2], item[3]], self.opts.scalar_first)
            }
            Representation::Euler(seq) => from_euler(seq, [rad(item[0]), rad(item[1]), rad(item[2])]),
            Representation::Matrix => from_matrix(
                [
                    item[0], item[1], item[2], item[3], item[4], item[5], item[6], item[7], item[8],
                ],
                self.opts.orthonormalize,
            ),
            Representation::AxisAngle => from_axis_angle([item[0], item[1], item[2]], rad(item[3])),
            Representation::RotationVector => {
                from_rotation_vector([rad(item[0]), rad(item[1]), rad(item[2])])
            }
        };
        let r = match rotation {
            Ok(r) => r,
            Err(error) if !self.opts.invalid_as_nan => return Err(BatchError { index, error }),
            Err(_) => {
                out.fill(f64::NAN);
                if let Some(flags) = flags.as_deref_mut() {
                    flags[index] = 0;
                }
                return Ok(());
            }
        };
        let deg = |x: f64| x * self.from_radians;
        let mut locked = false;
        match self.to {
            Representation::Quaternion => out.copy_from_slice(&r.to_quaternion(self.opts.scalar_first)),
            Representation::Euler(seq) => {
                let e = to_euler(r, seq);
                out.copy_from_slice(&e.angles.map(deg));
                locked = e.gimbal_lock;
            }
            Representation::Matrix => out.copy_from_slice(&to_matrix(r)),
            Representation::AxisAngle => {
                let aa = to_axis_angle(r);
                out[..3].copy_from_slice(&aa.axis);
                out[3] = deg(aa.angle);
            }
            Representation::RotationVector => out.copy_from_slice(&to_rotation_vector(r).map(deg)),
        }
        if let Some(flags) = flags.as_deref_mut() {
            flags[index] = u8::from(locked);
        }
        Ok(())
    }
}

/// Rotates each 3-vector of `vectors` by the quaternion at the same index
/// of `quaternions` (or by its only quaternion, if it holds one), writing
/// `output`.
///
/// # Errors
/// [`Error::Length`] as in [`convert`] (`quaternions` must hold 1 or as
/// many items as `vectors`); a zero or non-finite quaternion or a
/// non-finite vector at `index` (unless `invalid_as_nan`).
pub fn apply_rotations(
    quaternions: &[f64],
    vectors: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let nq = items(quaternions, 4, "quaternions")?;
    let n = items(vectors, 3, "vectors")?;
    if nq != 1 {
        fits(nq, n, "quaternions")?;
    }
    fits(output.len(), 3 * n, "out")?;
    let q_at = |i: usize| if nq == 1 { 0 } else { i };
    for i in 0..n {
        let qi = &quaternions[4 * q_at(i)..4 * q_at(i) + 4];
        let result =
            Rotation::from_quaternion([qi[0], qi[1], qi[2], qi[3]], opts.scalar_first).and_then(|r| {
                r.apply([vectors[3 * i], vectors[3 * i + 1], vectors[3 * i + 2]])
                    .map_err(|_| Error::NonFinite { param: "vectors" })
            });
        match result {
            Ok(v) => output[3 * i..3 * i + 3].copy_from_slice(&v),
            Err(error) if !opts.invalid_as_nan => return Err(BatchError { index: i, error }),
            Err(_) => output[3 * i..3 * i + 3].fill(f64::NAN),
        }
    }
    Ok(())
}

/// The products `a[i] · b[i]` (b applied first) of two arrays of
/// quaternions (either may hold a single one), canonical unit quaternions.
///
/// # Errors
/// [`Error::Length`] as in [`convert`]; a zero or non-finite quaternion at
/// `index` (unless `invalid_as_nan`).
pub fn compose_rotations(
    a: &[f64],
    b: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let (na, nb) = (items(a, 4, "a")?, items(b, 4, "b")?);
    let n = na.max(nb);
    if na != 1 {
        fits(na, n, "a")?;
    }
    if nb != 1 {
        fits(nb, n, "b")?;
    }
    fits(output.len(), 4 * n, "out")?;
    let quat = |data: &[f64], count: usize, i: usize, param: &'static str| {
        let j = if count == 1 { 0 } else { i };
        Rotation::from_quaternion(
            [data[4 * j], data[4 * j + 1], data[4 * j + 2], data[4 * j + 3]],
            opts.scalar_first,
        )
        .map_err(|_| Error::ZeroNorm { param })
    };
    for i in 0..n {
        let product = quat(a, na, i, "a").and_then(|ra| quat(b, nb, i, "b").map(|rb| ra.multiply(rb)));
        match product {
            Ok(r) => output[4 * i..4 * i + 4].copy_from_slice(&r.to_quaternion(opts.scalar_first)),
            Err(error) if !opts.invalid_as_nan => return Err(BatchError { index: i, error }),
            Err(_) => output[4 * i..4 * i + 4].fill(f64::NAN),
        }
    }
    Ok(())
}
