//! Converting many rotations at once, over flat `f64` slices: motion-capture
//! tracks, IMU logs, point clouds.
//!
//! Every conversion goes through the same two steps per item, *decode* the
//! input representation into a unit quaternion and *encode* that into the
//! output one, using the same kernels as the single-rotation functions (so
//! a batch gives the results [`crate::Rotation`] gives, to the last ulp or
//! so). In wasm with SIMD the common cases run two items per instruction,
//! in one loop that does both steps; items the fast loops cannot take —
//! non-finite or zero values, quaternions outside 1e±150, angles beyond the
//! kernels' range, matrices farther than 1e-3 from orthonormal or not
//! rotations — go one at a time through the exact single-rotation code,
//! with its errors.
//!
//! # Examples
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

use crate::axis_angle::from_axis_angle_in;
use crate::axis_angle::{
    axis_angle_to_quaternion, degrees_vector_to_quaternion, from_rotation_vector_in,
    rotation_vector_to_quaternion, to_rotation_vector_in, wide_axis_angle, wide_rotation_vector,
};
use crate::error::Error;
use crate::euler::{
    elementals_product, from_euler_in, one_to_euler, quaternion_to_euler, EulerSequence, Plan,
};
use crate::kernels::{self, SIN_COS_LIMIT};
use crate::lanes::{build, each, to_scalar_last, Lanes, Wide};
use crate::matrix::{decode_matrix, quaternion_to_matrix};
use crate::quaternion::{in_range, is_unit, norm3_lanes, unit_lanes};
use crate::rotation::Rotation;
use crate::{from_matrix, to_axis_angle, to_euler, to_matrix};

/// A rotation representation and how many numbers one item takes.
///
/// # Examples
///
/// ```
/// use rotkit::batch::Representation;
/// let zyx = Representation::Euler("ZYX".parse().unwrap());
/// assert_eq!(zyx.stride(), 3);
/// assert_eq!(Representation::Matrix.stride(), 9);
/// ```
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
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::batch::Representation;
    /// assert_eq!(Representation::Quaternion.stride(), 4);
    /// assert_eq!(Representation::AxisAngle.stride(), 4);
    /// assert_eq!(Representation::RotationVector.stride(), 3);
    /// assert_eq!(Representation::Matrix.stride(), 9);
    /// ```
    #[must_use]
    pub const fn stride(self) -> usize {
        match self {
            Representation::Quaternion | Representation::AxisAngle => 4,
            Representation::Euler(_) | Representation::RotationVector => 3,
            Representation::Matrix => 9,
        }
    }
}

/// Options shared by every batch conversion.
///
/// The default is radians, scalar-last quaternions, matrices within
/// [`crate::ORTHONORMALITY_TOLERANCE`] of orthonormal, and an error for the
/// first item that cannot be converted.
///
/// # Examples
///
/// ```
/// use rotkit::batch::{convert, BatchOptions, Representation};
/// let xyz = Representation::Euler("xyz".parse().unwrap());
/// // Degrees in, scalar-first quaternions out; a zero quaternion gives NaNs.
/// let opts = BatchOptions { degrees: true, scalar_first: true, ..BatchOptions::default() };
/// let mut q = [0.0; 4];
/// convert(xyz, Representation::Quaternion, &[0.0, 0.0, 90.0], &mut q, None, opts).unwrap();
/// let h = 0.5f64.sqrt();
/// assert!((q[0] - h).abs() < 1e-16 && q[1] == 0.0 && q[2] == 0.0 && (q[3] - h).abs() < 1e-16);
/// let nan = BatchOptions { invalid_as_nan: true, ..BatchOptions::default() };
/// let mut v = [0.0; 6];
/// let quats = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
/// convert(Representation::Quaternion, Representation::RotationVector, &quats, &mut v, None, nan).unwrap();
/// assert_eq!(v[..3], [0.0, 0.0, 0.0]);
/// assert!(v[3..].iter().all(|x| x.is_nan()));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BatchOptions {
    /// Euler angles, axis-angle angles and rotation vectors in degrees.
    pub degrees: bool,
    /// Quaternions (in and out) as `[w, x, y, z]`.
    pub scalar_first: bool,
    /// Accept any matrix with positive determinant (its nearest rotation),
    /// and take matrices orthonormal to rounding to theirs exactly too
    /// ([`crate::from_matrix`]).
    pub orthonormalize: bool,
    /// An item that cannot be converted gives NaNs (and gimbal-lock flag 0)
    /// instead of stopping the batch with an error.
    pub invalid_as_nan: bool,
}

/// An item of a batch that could not be converted.
///
/// # Examples
///
/// ```
/// use rotkit::batch::{convert, BatchOptions, Representation};
/// use rotkit::Error;
/// let quats = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
/// let mut m = [0.0; 18];
/// let e = convert(Representation::Quaternion, Representation::Matrix, &quats, &mut m, None, BatchOptions::default())
///     .unwrap_err();
/// assert_eq!(e.index, 1);
/// assert!(matches!(e.error, Error::ZeroNorm { .. }));
/// assert!(e.to_string().starts_with("item 1: "));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BatchError {
    /// Which item (not which number): item `index` starts at number
    /// `index · stride`; [`usize::MAX`] where the refusal is the whole
    /// call's (a slice of the wrong length), which `Display` then shows
    /// without an item.
    pub index: usize,
    /// Why.
    pub error: Error,
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // usize::MAX: the whole call's refusal (a slice's length), no item's.
        if self.index == usize::MAX {
            write!(f, "{}", self.error)
        } else {
            write!(f, "item {}: {}", self.index, self.error)
        }
    }
}

impl std::error::Error for BatchError {}

/// Converts every item of `input` from `from` to `to`, writing `output`.
/// `gimbal_lock`, if given, receives 1 for each Euler output item at gimbal
/// lock and 0 otherwise (for other outputs, 0).
///
/// Items are laid out one after another, [`Representation::stride`]
/// numbers each: quaternions scalar-last unless `opts.scalar_first`,
/// Euler angles in sequence order, matrices row-major for column vectors,
/// axis-angle as `x, y, z, angle`; angles in radians unless
/// `opts.degrees`. Output quaternions are canonical unit quaternions and
/// Euler angles in the ranges of [`crate::to_euler`].
///
/// # Errors
/// [`Error::Length`] (with `index` [`usize::MAX`]) when `input` is not a
/// whole number of items or `output` / `gimbal_lock` do not fit it;
/// otherwise the first item that cannot be converted (unless
/// `invalid_as_nan`), with the single-rotation function's error.
///
/// # Examples
///
/// ```
/// use rotkit::batch::{convert, BatchOptions, Representation};
/// // Two row-major matrices: the identity and 90° about z.
/// let m = [
///     1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
///     0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
/// ];
/// let mut q = [0.0; 8];
/// convert(Representation::Matrix, Representation::Quaternion, &m, &mut q, None, BatchOptions::default()).unwrap();
/// let h = 0.5f64.sqrt();
/// assert_eq!(q[..4], [0.0, 0.0, 0.0, 1.0]);
/// assert!(q[4] == 0.0 && q[5] == 0.0 && (q[6] - h).abs() < 2e-16 && (q[7] - h).abs() < 2e-16);
/// // Back to ZYX angles, with gimbal-lock flags: the second is at pitch 90°.
/// let zyx = Representation::Euler("ZYX".parse().unwrap());
/// let q2 = [0.0, 0.0, 0.0, 1.0, 0.0, h, 0.0, h];
/// let (mut angles, mut lock) = ([0.0; 6], [9u8; 2]);
/// convert(Representation::Quaternion, zyx, &q2, &mut angles, Some(&mut lock), BatchOptions::default()).unwrap();
/// assert_eq!(lock, [0, 1]);
/// assert!((angles[4] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && angles[5] == 0.0);
/// // A length that is not a whole number of items is refused for the whole call.
/// let e = convert(Representation::Quaternion, zyx, &q2[..7], &mut angles, None, BatchOptions::default()).unwrap_err();
/// assert_eq!(e.index, usize::MAX);
/// ```
pub fn convert(
    from: Representation,
    to: Representation,
    input: &[f64],
    output: &mut [f64],
    gimbal_lock: Option<&mut [u8]>,
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let n = items(input, from.stride(), "input")?;
    fits(output.len(), n * to.stride(), "out")?;
    if let Some(flags) = gimbal_lock.as_deref() {
        fits(flags.len(), n, "gimbalLock")?;
    }
    let job = Job::new(from, to, opts);
    // Small batches (one rotation at a time, above all) should not pay for
    // clearing chunk-sized scratch arrays.
    if n <= 8 {
        job.chunks::<8>(input, output, gimbal_lock)
    } else {
        job.chunks::<CHUNK>(input, output, gimbal_lock)
    }
}

/// Converts the single item `input` (one item's numbers) into `output`,
/// the cheapest path for one rotation at a time: quaternion → Euler angles
/// straight to the Euler kernel, other conversions through the batch loops
/// (the item paired with itself), and what those cannot take through the
/// single-rotation functions. Returns the gimbal-lock flag.
///
/// # Errors
/// As [`convert`] for its one item (index 0).
///
/// # Examples
///
/// ```
/// use rotkit::batch::{convert_one, BatchOptions, Representation};
/// let zyx = Representation::Euler("ZYX".parse().unwrap());
/// let h = 0.5f64.sqrt();
/// let mut angles = [0.0; 3];
/// // 90° about y: ZYX pitch 90°, at gimbal lock.
/// let locked = convert_one(Representation::Quaternion, zyx, &[0.0, h, 0.0, h], &mut angles, BatchOptions::default()).unwrap();
/// assert!(locked);
/// assert!(angles[0].abs() < 1e-15 && (angles[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && angles[2] == 0.0);
/// // A rotation vector in degrees to axis-angle.
/// let opts = BatchOptions { degrees: true, ..BatchOptions::default() };
/// let mut aa = [0.0; 4];
/// let locked = convert_one(Representation::RotationVector, Representation::AxisAngle, &[0.0, 0.0, -30.0], &mut aa, opts).unwrap();
/// assert!(!locked);
/// assert!(aa[2] == -1.0 && (aa[3] - 30.0).abs() < 1e-13);
/// ```
pub fn convert_one(
    from: Representation,
    to: Representation,
    input: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<bool, BatchError> {
    fits(input.len(), from.stride(), "input")?;
    fits(output.len(), to.stride(), "out")?;
    let job = Job::new(from, to, opts);
    if let (Representation::Quaternion, Representation::Euler(seq)) = (from, to) {
        // The commonest single conversion, and its angles are invariant to
        // the quaternion's scale and sign: it goes to the kernel as it is.
        let q = to_scalar_last(read(input, 0), opts.scalar_first);
        if in_range(&q) {
            let (angles, locked) = one_to_euler(&seq.plan(), q);
            write(output, 0, &angles.map(|a| a * job.from_radians));
            return Ok(locked);
        }
    }
    let (mut q, mut decoded, mut status) = ([0.0; 4], [CONVERTED], [CONVERTED]);
    job.fast(input, output, &mut q, &mut decoded, &mut status);
    if status[0] != EXACT {
        return Ok(status[0] == LOCKED);
    }
    let mut flag = 0;
    job.exact(0, read(input, 0), output, 0, Some(&mut flag))?;
    Ok(flag == 1)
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

/// The `N` numbers of `data` from index `at` (zeros past its end, which the
/// callers have ruled out by checking lengths). Copies without indexing, so
/// that no path can panic: a panic would put Rust's formatting machinery
/// into the wasm (a few KB) and be an opaque "unreachable" in JavaScript.
/// The whole-array copy comes first: a copy of a length known only at run
/// time is a `memory.copy`, which V8 runs out of line (a tenth of a single
/// conversion's time).
#[inline(always)]
pub(crate) fn read<const N: usize>(data: &[f64], at: usize) -> [f64; N] {
    if let Some(whole) = data.get(at..).and_then(|d| d.first_chunk::<N>()) {
        return *whole;
    }
    let mut out = [0.0; N];
    for (o, v) in out.iter_mut().zip(data.iter().skip(at)) {
        *o = *v;
    }
    out
}

/// Writes `values` into `data` from index `at`, as [`read`].
#[inline(always)]
pub(crate) fn write(data: &mut [f64], at: usize, values: &[f64]) {
    if let Some(whole) = data.get_mut(at..).and_then(|d| d.get_mut(..values.len())) {
        for (d, v) in whole.iter_mut().zip(values) {
            *d = *v;
        }
        return;
    }
    for (d, v) in data.iter_mut().skip(at).zip(values) {
        *d = *v;
    }
}

/// Items per chunk: the quaternions in between stay in L1 cache.
const CHUNK: usize = 256;

/// The lanes the fast loops run on.
type Lane = Wide;

/// Item status from the fast loops: the exact path must take the item.
const EXACT: u8 = 0;
/// Item status: converted (what the status arrays hold unless a loop says
/// otherwise).
const CONVERTED: u8 = 1;
/// Item status: converted, at gimbal lock.
const LOCKED: u8 = 2;

/// Runs `f` over the items of `input` (`I` numbers each), `Lane::LANES` at
/// a time (any items beyond a whole number of those are left), writing
/// `O` numbers per item to `output`. `f` returns the output lanes and a
/// status lane per item: [`EXACT`] (0), [`CONVERTED`] (1) or [`LOCKED`]
/// (2). Statuses other than `CONVERTED`, which `status` must hold already,
/// are written to it, and the return value says whether there were any:
/// writing every item's status cost the loops 8–35% of their time. Fixed-
/// size chunks, so the loads and stores need no bounds checks.
#[inline(never)]
fn each_item<const I: usize, const O: usize, F>(
    input: &[f64],
    output: &mut [f64],
    status: &mut [u8],
    f: F,
) -> bool
where
    F: Fn([Lane; I]) -> ([Lane; O], Lane),
{
    const L: usize = Lane::LANES;
    let mut special = false;
    let items = input.chunks_exact(L * I).zip(output.chunks_exact_mut(L * O));
    for ((src, dst), statuses) in items.zip(status.chunks_exact_mut(L)) {
        let (values, done) = f(build(|k| Lane::from_fn(|lane| src[lane * I + k])));
        for lane in 0..L {
            for k in 0..O {
                dst[lane * O + k] = values[k].lane(lane);
            }
        }
        if !Lane::all(done.eq(Lane::splat(1.0))) {
            special = true;
            for (lane, status) in statuses.iter_mut().enumerate() {
                // Comparisons, not `as u8`, whose saturating conversion V8
                // compiles to some twenty instructions.
                let d = done.lane(lane);
                *status = u8::from(d > 0.0) + u8::from(d > 1.0);
            }
        }
    }
    special
}

/// 1 where every value is finite and `ok` holds, else 0.
#[inline(always)]
fn valid(values: &[Lane], ok: <Lane as Lanes>::Mask) -> Lane {
    accepted(Lane::and(finite(values), ok))
}

/// 1 where `ok` holds, else 0: for checks that already fail on NaN and ±∞.
#[inline(always)]
fn accepted(ok: <Lane as Lanes>::Mask) -> Lane {
    Lane::select(ok, Lane::splat(1.0), Lane::splat(0.0))
}

#[inline(always)]
fn decode_quaternion(q: [Lane; 4], unit: bool) -> ([Lane; 4], Lane) {
    // Unit to rounding is also finite and in range: the common case needs
    // no more checks.
    if unit && Lane::all(is_unit(&q)) {
        return (q, Lane::splat(1.0));
    }
    (if unit { unit_lanes(q) } else { q }, accepted(in_range(&q)))
}

#[inline(always)]
fn decode_euler(plan: &Plan, a: [Lane; 3], to_radians: f64, degrees: bool) -> ([Lane; 4], Lane) {
    let (rad, half, limit) = (
        Lane::splat(to_radians),
        Lane::splat(0.5),
        Lane::splat(SIN_COS_LIMIT),
    );
    let h = each(a, |x| x * rad * half);
    let small = Lane::and(
        Lane::and(h[0].abs().le(limit), h[1].abs().le(limit)),
        h[2].abs().le(limit),
    );
    // Degrees lose their whole turns first, as in `degrees_to_radians`
    // (exactly: `small` holds them below 9.4e7), and their quarter turns
    // are exact, as in `kernels::half_sin_cos3`.
    let d = if degrees {
        each(a, kernels::whole_turns_off)
    } else {
        a
    };
    let h = if degrees { each(d, |x| x * rad * half) } else { h };
    let sc = [
        kernels::sin_cos(h[0]),
        kernels::sin_cos(h[1]),
        kernels::sin_cos(h[2]),
    ];
    let sc = if degrees {
        let one = |k: usize| kernels::quarter_turns_exact(d[k], sc[k]);
        [one(0), one(1), one(2)]
    } else {
        sc
    };
    // `small` bounds every angle, so it fails on NaN and ±∞.
    (unit_lanes(elementals_product(plan, sc)), accepted(small))
}

#[inline(always)]
fn decode_axis_angle(a: [Lane; 4], to_radians: f64, degrees: bool) -> ([Lane; 4], Lane) {
    let axis = [a[0], a[1], a[2]];
    // Radians, then halved, as the single call rounds them (`(π/180)·0.5`
    // as one factor rounded differently once the product was subnormal).
    let (rad, half) = (Lane::splat(to_radians), Lane::splat(0.5));
    let h = a[3] * rad * half;
    // The axis as the single call normalizes it (`normalize_n`): here only
    // where it is within 1e±150; the exact path takes the rest, zero axes
    // included (a division by the norm made an axis of 1.3e308 components,
    // whose norm overflows, a zero one).
    let ok = Lane::and(in_range(&axis), h.abs().le(Lane::splat(SIN_COS_LIMIT)));
    // As in `decode_euler`.
    let d = if degrees {
        kernels::whole_turns_off(a[3])
    } else {
        a[3]
    };
    let sc = kernels::sin_cos_pair(if degrees { d * rad * half } else { h });
    let sc = if degrees {
        kernels::quarter_turns_exact(d, sc)
    } else {
        sc
    };
    (axis_angle_to_quaternion(unit_lanes(axis), sc), valid(&a, ok))
}

#[inline(always)]
fn decode_rotation_vector(a: [Lane; 3], to_radians: f64, degrees: bool) -> ([Lane; 4], Lane) {
    let theta = norm3_lanes(a);
    if degrees {
        // As the single call (`from_rotation_vector_in`): the length's
        // whole turns off, as in `decode_axis_angle`; the exact path takes
        // lengths whose radians pass the reduction's limit.
        let (rad, half) = (Lane::splat(to_radians), Lane::splat(0.5));
        let ok = (theta * rad * half).le(Lane::splat(SIN_COS_LIMIT));
        let d = kernels::whole_turns_off(theta);
        let sc = kernels::quarter_turns_exact(d, kernels::sin_cos_pair(d * rad * half));
        return (
            unit_lanes(degrees_vector_to_quaternion(a, theta, sc)),
            valid(&a, ok),
        );
    }
    let half = theta * Lane::splat(0.5);
    let ok = half.le(Lane::splat(SIN_COS_LIMIT));
    (
        unit_lanes(rotation_vector_to_quaternion(
            a,
            theta,
            kernels::sin_cos_pair(half),
        )),
        valid(&a, ok),
    )
}

/// A conversion with everything that does not depend on the item worked
/// out once.
struct Job {
    from: Representation,
    to: Representation,
    opts: BatchOptions,
    /// Multiplier from input angles to radians, and from radians to output
    /// angles (the constants of `f64::to_radians` / `to_degrees`).
    to_radians: f64,
    from_radians: f64,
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
        let (to_radians, from_radians) = if opts.degrees {
            (1f64.to_radians(), 1f64.to_degrees())
        } else {
            (1.0, 1.0)
        };
        Job {
            from,
            to,
            opts,
            to_radians,
            from_radians,
        }
    }

    /// Converts all items, `C` at a time. Each fast loop is made for one
    /// representation and has the quaternion on its other side: one decodes
    /// into (canonical) quaternions, the other encodes quaternions. A
    /// conversion to or from quaternions is one loop over input and output;
    /// any other goes through a chunk of quaternions. (Decoding and encoding
    /// quaternions in passes of their own measured 1.3–2.3× slower on 1e6
    /// matrices, its loads and stores apart.)
    fn chunks<const C: usize>(
        &self,
        input: &[f64],
        output: &mut [f64],
        mut gimbal_lock: Option<&mut [u8]>,
    ) -> Result<(), BatchError> {
        let (si, so) = (self.from.stride(), self.to.stride());
        let mut quaternions = [[0.0; 4]; C];
        let (mut decoded, mut encoded) = ([CONVERTED; C], [CONVERTED; C]);
        let chunks = input.chunks(C * si).zip(output.chunks_mut(C * so));
        for (c, (items, outs)) in chunks.enumerate() {
            let m = (items.len() / si).min(C);
            let (q, dec, enc) = (
                &mut quaternions.as_flattened_mut()[..4 * m],
                &mut decoded[..m],
                &mut encoded[..m],
            );
            let special = self.fast(items, outs, q, dec, enc);
            if let Some(flags) = gimbal_lock.as_deref_mut().and_then(|f| f.chunks_mut(C).nth(c)) {
                for (f, e) in flags.iter_mut().zip(enc.iter()) {
                    *f = u8::from(*e == LOCKED);
                }
            }
            if special {
                // Items the fast loops cannot take go one by one through the
                // exact single-rotation functions, with their checks and
                // errors.
                for (k, _) in enc.iter().enumerate().filter(|(_, e)| **e == EXACT) {
                    let flag = gimbal_lock.as_deref_mut().and_then(|f| f.get_mut(c * C + k));
                    self.exact(c * C + k, read::<9>(items, k * si), outs, k * so, flag)?;
                }
                dec.fill(CONVERTED);
                enc.fill(CONVERTED);
            }
        }
        Ok(())
    }

    /// The fast loops over `input` into `output`, with the statuses other
    /// than [`CONVERTED`] in `status`, and whether there were any (as
    /// [`each_item`]; `q` and `decoded` hold as many items, for the first of
    /// two loops).
    fn fast(
        &self,
        input: &[f64],
        output: &mut [f64],
        q: &mut [f64],
        decoded: &mut [u8],
        status: &mut [u8],
    ) -> bool {
        const L: usize = Lane::LANES;
        let (si, so) = (self.from.stride(), self.to.stride());
        let whole = status.len() / L * L;
        let (Some((input, tail_in)), Some((output, tail_out)), Some((status, tail_status))) = (
            input.split_at_checked(whole * si),
            output.split_at_mut_checked(whole * so),
            status.split_at_mut_checked(whole),
        ) else {
            return false;
        };
        let mut special = self.pairs(input, output, q, decoded, status);
        // An odd last item runs as a pair with a copy of itself, through
        // the same loops, so each kernel is compiled once.
        if let [last] = tail_status {
            let mut item = [0.0; L * 9];
            for lane in 0..L {
                write(&mut item, lane * si, tail_in);
            }
            let (mut out, mut q, mut decoded, mut statuses) =
                ([0.0; L * 9], [0.0; L * 4], [CONVERTED; L], [CONVERTED; L]);
            if let (Some((item, _)), Some((out, _))) =
                (item.split_at_checked(L * si), out.split_at_mut_checked(L * so))
            {
                self.pairs(item, out, &mut q, &mut decoded, &mut statuses);
                write(tail_out, 0, out);
            }
            *last = statuses[0];
            special |= *last != CONVERTED;
        }
        special
    }

    /// [`Job::fast`] over a whole number of `Lane::LANES` items.
    fn pairs(
        &self,
        input: &[f64],
        output: &mut [f64],
        q: &mut [f64],
        decoded: &mut [u8],
        status: &mut [u8],
    ) -> bool {
        // The loops take and give quaternions `[x, y, z, w]`; `[w, x, y, z]`
        // ones are turned around before and after them (a select in every
        // pair made a quaternion → matrix batch 6% slower).
        let sf = self.opts.scalar_first;
        let special = match (self.from, self.to) {
            (Representation::Quaternion, _) if sf => {
                for (d, s) in q.chunks_exact_mut(4).zip(input.chunks_exact(4)) {
                    let [w, x, y, z] = read::<4>(s, 0);
                    write(d, 0, &[x, y, z, w]);
                }
                let Some((q, _)) = q.split_at_checked(input.len()) else {
                    return false;
                };
                self.encode(q, output, status)
            }
            (Representation::Quaternion, _) => self.encode(input, output, status),
            (_, Representation::Quaternion) => self.decode(input, output, status),
            _ => {
                let refused = self.decode(input, q, decoded);
                let special = self.encode(q, output, status);
                if refused {
                    for (e, d) in status.iter_mut().zip(decoded.iter()) {
                        *e = if *d == EXACT { EXACT } else { *e };
                    }
                }
                refused || special
            }
        };
        if sf && self.to == Representation::Quaternion {
            for d in output.chunks_exact_mut(4) {
                let [x, y, z, w] = read::<4>(d, 0);
                write(d, 0, &[w, x, y, z]);
            }
        }
        special
    }

    /// Decodes the items of `input` (not quaternions: [`Job::encode`] takes
    /// those) into canonical unit quaternions `[x, y, z, w]` in `q`, with
    /// statuses as [`each_item`] writes them.
    fn decode(&self, input: &[f64], q: &mut [f64], status: &mut [u8]) -> bool {
        let rad = self.to_radians;
        let quaternion = |(q, ok): ([Lane; 4], Lane)| (crate::rotation::canonical_sign(q), ok);
        match self.from {
            Representation::Quaternion => self.canonical_quaternions(input, q, status),
            Representation::Euler(seq) => {
                let plan = seq.plan();
                each_item::<3, 4, _>(input, q, status, |a: [Lane; 3]| {
                    quaternion(decode_euler(&plan, a, rad, self.opts.degrees))
                })
            }
            Representation::AxisAngle => each_item::<4, 4, _>(input, q, status, |a: [Lane; 4]| {
                quaternion(decode_axis_angle(a, rad, self.opts.degrees))
            }),
            Representation::RotationVector => each_item::<3, 4, _>(input, q, status, |a: [Lane; 3]| {
                quaternion(decode_rotation_vector(a, rad, self.opts.degrees))
            }),
            Representation::Matrix => each_item::<9, 4, _>(input, q, status, |a: [Lane; 9]| {
                let (q, ok) = decode_matrix(a, self.opts.orthonormalize);
                quaternion((q, accepted(ok)))
            }),
        }
    }

    /// The quaternions `q` (`[x, y, z, w]`, any norm) as canonical unit
    /// quaternions in `output`, with statuses as [`each_item`] writes them.
    fn canonical_quaternions(&self, q: &[f64], output: &mut [f64], status: &mut [u8]) -> bool {
        each_item::<4, 4, _>(q, output, status, |a: [Lane; 4]| {
            let (q, ok) = decode_quaternion(a, true);
            (crate::rotation::canonical_sign(q), ok)
        })
    }

    /// Encodes the quaternions `q` (`[x, y, z, w]`, any norm) into `output`
    /// (quaternions `[x, y, z, w]`), with statuses as [`each_item`] writes
    /// them.
    fn encode(&self, q: &[f64], output: &mut [f64], status: &mut [u8]) -> bool {
        let deg = Lane::splat(self.from_radians);
        let decode = |a: [Lane; 4]| decode_quaternion(a, true);
        match self.to {
            Representation::Quaternion => self.canonical_quaternions(q, output, status),
            Representation::Euler(seq) => {
                let plan = seq.plan();
                let locked = Lane::splat(f64::from(LOCKED));
                each_item::<4, 3, _>(q, output, status, |a: [Lane; 4]| {
                    // Euler angles are invariant to scale: no need to normalize.
                    let (q, ok) = decode_quaternion(a, false);
                    let (angles, lock) = quaternion_to_euler(&plan, q);
                    (each(angles, |x| x * deg), Lane::select(lock, ok * locked, ok))
                })
            }
            Representation::Matrix => each_item::<4, 9, _>(q, output, status, |a: [Lane; 4]| {
                let (q, ok) = decode(a);
                (quaternion_to_matrix(q), ok)
            }),
            Representation::AxisAngle => each_item::<4, 4, _>(q, output, status, |a: [Lane; 4]| {
                let (q, ok) = decode(a);
                let (axis, angle) = wide_axis_angle(q);
                ([axis[0], axis[1], axis[2], angle * deg], ok)
            }),
            Representation::RotationVector => each_item::<4, 3, _>(q, output, status, |a: [Lane; 4]| {
                let (q, ok) = decode(a);
                (wide_rotation_vector(q, deg), ok)
            }),
        }
    }

    /// Item `index` (its numbers `item`) through the single-rotation
    /// functions, with their checks and errors, into `output` from `at`.
    fn exact(
        &self,
        index: usize,
        item: [f64; 9],
        output: &mut [f64],
        at: usize,
        flag: Option<&mut u8>,
    ) -> Result<(), BatchError> {
        let so = self.to.stride();
        let [a, b, c, d, ..] = item;
        let rotation = match self.from {
            Representation::Quaternion => Rotation::from_quaternion([a, b, c, d], self.opts.scalar_first),
            Representation::Euler(seq) => from_euler_in(&seq.plan(), [a, b, c], self.opts.degrees),
            Representation::Matrix => from_matrix(item, self.opts.orthonormalize),
            Representation::AxisAngle => from_axis_angle_in([a, b, c], d, self.opts.degrees),
            Representation::RotationVector => from_rotation_vector_in([a, b, c], self.opts.degrees),
        };
        // A refused item is NaNs whether or not the refusal is raised: its
        // slot keeps nothing of what the SIMD pass made of it (the Euler
        // angles of a zero quaternion are finite).
        let (values, locked, refused) = match rotation {
            Ok(r) => {
                let (values, locked) = self.outputs(r);
                (values, locked, None)
            }
            Err(error) => ([f64::NAN; 9], false, (!self.opts.invalid_as_nan).then_some(error)),
        };
        write(output, at, &values[..so]);
        if let Some(flag) = flag {
            *flag = u8::from(locked);
        }
        refused.map_or(Ok(()), |error| Err(BatchError { index, error }))
    }

    /// `r` in the output representation (the first `stride` numbers), and
    /// its gimbal-lock flag.
    fn outputs(&self, r: Rotation) -> ([f64; 9], bool) {
        let deg = |x: f64| x * self.from_radians;
        let mut out = [0.0; 9];
        let mut locked = false;
        match self.to {
            Representation::Quaternion => write(&mut out, 0, &r.to_quaternion(self.opts.scalar_first)),
            Representation::Euler(seq) => {
                let e = to_euler(r, seq);
                write(&mut out, 0, &e.angles.map(deg));
                locked = e.gimbal_lock;
            }
            Representation::Matrix => out = to_matrix(r),
            Representation::AxisAngle => {
                let aa = to_axis_angle(r);
                let [x, y, z] = aa.axis;
                write(&mut out, 0, &[x, y, z, deg(aa.angle)]);
            }
            Representation::RotationVector => {
                write(&mut out, 0, &to_rotation_vector_in(r, self.opts.degrees))
            }
        }
        (out, locked)
    }
}

/// The rotation of each whole quaternion of `quaternions` (4 numbers per
/// item, `[x, y, z, w]`, or `[w, x, y, z]` where `opts.scalar_first`),
/// read as [`Rotation::from_quaternion`] does, or the error for the first
/// that is not one (unless `invalid_as_nan`, which gives `None` for it).
fn each_rotation(
    quaternions: &[f64],
    opts: BatchOptions,
    mut f: impl FnMut(usize, Option<Rotation>),
) -> Result<(), BatchError> {
    for i in 0..quaternions.len() / 4 {
        match Rotation::from_quaternion(read(quaternions, 4 * i), opts.scalar_first) {
            Ok(r) => f(i, Some(r)),
            Err(error) if !opts.invalid_as_nan => {
                return Err(BatchError {
                    index: i,
                    error: error.renamed("quaternions"),
                })
            }
            Err(_) => f(i, None),
        }
    }
    Ok(())
}

/// The inverse of each rotation of `quaternions` (see [`convert`] for the
/// layout and `opts.scalar_first`), written to `output` as canonical unit
/// quaternions in the same layout: the conjugate, made canonical (a half
/// turn, `w = 0`, is its own inverse and comes back unchanged).
///
/// # Errors
/// [`Error::Length`] for a length that is not a multiple of 4 or an
/// `output` of another length; a zero or non-finite quaternion at `index`
/// (unless `invalid_as_nan`, which writes NaNs for it).
///
/// # Examples
///
/// ```
/// use rotkit::batch::{invert_rotations, BatchOptions};
/// let q = [0.0, 0.0, 0.6, 0.8, 0.0, 0.0, 0.0, 2.0];
/// let mut inv = [0.0; 8];
/// invert_rotations(&q, &mut inv, BatchOptions::default()).unwrap();
/// assert_eq!(inv, [0.0, 0.0, -0.6, 0.8, 0.0, 0.0, 0.0, 1.0]);
/// ```
pub fn invert_rotations(
    quaternions: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    fits(output.len(), 4 * items(quaternions, 4, "quaternions")?, "out")?;
    each_rotation(quaternions, opts, |i, r| match r {
        Some(r) => write(output, 4 * i, &r.inverse().to_quaternion(opts.scalar_first)),
        None => write(output, 4 * i, &[f64::NAN; 4]),
    })
}

/// The angle of each rotation of `quaternions` (see [`convert`] for the
/// layout), in radians in `[0, π]` (degrees where `opts.degrees`): one
/// number per item in `output`, exact for tiny angles
/// ([`Rotation::angle_to`] the identity).
///
/// # Errors
/// As [`invert_rotations`], `output` holding one number per item.
///
/// # Examples
///
/// ```
/// use rotkit::batch::{rotation_magnitudes, BatchOptions};
/// let h = 0.5f64.sqrt();
/// let q = [0.0, 0.0, h, h, 1.0, 0.0, 0.0, 0.0];
/// let mut deg = [0.0; 2];
/// rotation_magnitudes(&q, &mut deg, BatchOptions { degrees: true, ..BatchOptions::default() }).unwrap();
/// assert!((deg[0] - 90.0).abs() < 1e-13 && (deg[1] - 180.0).abs() < 1e-13);
/// ```
pub fn rotation_magnitudes(
    quaternions: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    fits(output.len(), items(quaternions, 4, "quaternions")?, "out")?;
    each_rotation(quaternions, opts, |i, r| {
        let angle = r.map_or(f64::NAN, |r| r.angle_to(Rotation::IDENTITY));
        write(
            output,
            i,
            &[if opts.degrees { angle.to_degrees() } else { angle }],
        );
    })
}

/// Rotates each 3-vector of `vectors` by the quaternion at the same index
/// of `quaternions`, writing `output`; where either holds a single item,
/// it is paired with every item of the other (one quaternion rotates every
/// vector; one vector is rotated by every quaternion, as SciPy's
/// `Rotation.apply` broadcasts), zero items included.
///
/// # Errors
/// [`Error::Length`] as in [`convert`] (different counts, neither 1, name
/// `quaternions`); a zero or non-finite quaternion or a non-finite vector
/// at `index` (unless `invalid_as_nan`).
///
/// # Examples
///
/// ```
/// use rotkit::batch::{apply_rotations, BatchOptions};
/// // One quarter turn about z (exact), applied to two vectors.
/// let q = [0.0, 0.0, 1.0, 1.0];
/// let v = [1.0, 0.0, 0.0, 0.0, 2.0, 3.0];
/// let mut out = [0.0; 6];
/// apply_rotations(&q, &v, &mut out, BatchOptions::default()).unwrap();
/// assert_eq!(out, [0.0, 1.0, 0.0, -2.0, 0.0, 3.0]);
/// // One quaternion per vector: the identity, then the half turn about x.
/// let qs = [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0];
/// apply_rotations(&qs, &v, &mut out, BatchOptions::default()).unwrap();
/// assert_eq!(out, [1.0, 0.0, 0.0, 0.0, -2.0, -3.0]);
/// // Both quaternions on one vector.
/// let mut two = [0.0; 6];
/// apply_rotations(&qs, &[0.0, 2.0, 3.0], &mut two, BatchOptions::default()).unwrap();
/// assert_eq!(two, [0.0, 2.0, 3.0, 0.0, -2.0, -3.0]);
/// ```
pub fn apply_rotations(
    quaternions: &[f64],
    vectors: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let nq = items(quaternions, 4, "quaternions")?;
    let nv = items(vectors, 3, "vectors")?;
    let n = if nv == 1 { nq } else { nv };
    // In numbers, as the message's "length" is everywhere.
    if nq != 1 && nv != 1 {
        fits(quaternions.len(), 4 * n, "quaternions")?;
    }
    fits(output.len(), 3 * n, "out")?;
    let at = |count: usize, i: usize| if count == 1 { 0 } else { i };
    for i in 0..n {
        let result = Rotation::from_quaternion(read(quaternions, 4 * at(nq, i)), opts.scalar_first)
            .map_err(|e| e.renamed("quaternions"))
            .and_then(|r| {
                r.apply(read(vectors, 3 * at(nv, i)))
                    .map_err(|e| e.renamed("vectors"))
            });
        match result {
            Ok(v) => write(output, 3 * i, &v),
            Err(error) if !opts.invalid_as_nan => return Err(BatchError { index: i, error }),
            Err(_) => write(output, 3 * i, &[f64::NAN; 3]),
        }
    }
    Ok(())
}

/// The products `a[i] · b[i]` (b applied first) of two arrays of
/// quaternions, canonical unit quaternions. The arrays hold as many items,
/// or one of them holds exactly one, which is paired with every item of the
/// other, however many, zero included: one rotation composed with an empty
/// array gives an empty array.
///
/// # Errors
/// [`Error::Length`] as in [`convert`] (different counts, neither 1,
/// name the array with the other count: `(2, 3)` names `a`); a zero or
/// non-finite quaternion at `index` (unless `invalid_as_nan`).
///
/// # Examples
///
/// ```
/// use rotkit::batch::{compose_rotations, BatchOptions};
/// use rotkit::{from_axis_angle, Rotation};
/// let z90 = from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let x90 = from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let a = z90.to_quaternion(false);
/// let b = [x90.to_quaternion(false), z90.to_quaternion(false)].concat();
/// // a (one item) with each of b: z90·x90 (x90 first), then z90·z90.
/// let mut out = [0.0; 8];
/// compose_rotations(&a, &b, &mut out, BatchOptions::default()).unwrap();
/// let first = Rotation::from_quaternion(out[..4].try_into().unwrap(), false).unwrap();
/// assert!(first.approx_eq(z90.multiply(x90), 1e-15));
/// let v = first.apply([0.0, 0.0, 1.0]).unwrap();
/// assert!((v[0] - 1.0).abs() < 1e-15);
/// // z90·z90 is the half turn about z, [0, 0, 1, 0].
/// assert!(out[4].abs() < 1e-16 && out[5].abs() < 1e-16 && (out[6] - 1.0).abs() < 1e-15 && out[7].abs() < 1e-15);
/// ```
pub fn compose_rotations(
    a: &[f64],
    b: &[f64],
    output: &mut [f64],
    opts: BatchOptions,
) -> Result<(), BatchError> {
    let (na, nb) = (items(a, 4, "a")?, items(b, 4, "b")?);
    // A single item broadcasts against the other array's count, 0 too.
    let n = match (na, nb) {
        (1, n) | (n, 1) => n,
        _ => na.max(nb),
    };
    if na != 1 {
        fits(a.len(), 4 * n, "a")?;
    }
    if nb != 1 {
        fits(b.len(), 4 * n, "b")?;
    }
    fits(output.len(), 4 * n, "out")?;
    let quat = |data: &[f64], count: usize, i: usize, param: &'static str| {
        let j = if count == 1 { 0 } else { i };
        Rotation::from_quaternion(read(data, 4 * j), opts.scalar_first).map_err(|e| e.renamed(param))
    };
    for i in 0..n {
        let product = quat(a, na, i, "a").and_then(|ra| quat(b, nb, i, "b").map(|rb| ra.multiply(rb)));
        match product {
            Ok(r) => write(output, 4 * i, &r.to_quaternion(opts.scalar_first)),
            Err(error) if !opts.invalid_as_nan => return Err(BatchError { index: i, error }),
            Err(_) => write(output, 4 * i, &[f64::NAN; 4]),
        }
    }
    Ok(())
}
