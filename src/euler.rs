//! Euler angles in all 24 conventions, to and from rotations.
//!
//! A sequence is written as in SciPy: three letters from `x`, `y`, `z`, no
//! two neighbours equal. UPPERCASE is intrinsic (each rotation about the
//! body's axes as already rotated), lowercase is extrinsic (about the fixed
//! axes). That gives 6 Tait-Bryan sequences (`XYZ`, `ZYX`, ...: three
//! different axes) and 6 proper ones (`ZXZ`, `YXY`, ...: first axis = last)
//! in each frame. Angles are always in sequence order: `ZYX` takes
//! `[yaw, pitch, roll]`. Intrinsic `ABC` with `[a, b, c]` equals extrinsic
//! `cba` with `[c, b, a]`: the same three turns, described from the other
//! frame.
//!
//! Quaternion → Euler is Bernardes & Viollet (2022), "Quaternion to Euler
//! angles conversion: a direct, general and computationally efficient
//! method", PLoS ONE 17(11) e0276302: one formula for all 24 conventions,
//! working on the quaternion directly, with every angle from `atan2` of
//! well-conditioned quantities (no `asin`/`acos`, whose slope is infinite at
//! gimbal lock), so it is accurate to machine precision right up to the lock.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;
use std::str::FromStr;

use glam::DQuat;

use crate::error::{ensure_finite, Error};
use crate::kernels;
use crate::lanes::{pick, Lanes, Wide};
use crate::quaternion::{hamilton, unit_canonical};
use crate::rotation::Rotation;

/// Where the middle angle is within this many radians of its singular value
/// (±π/2 for Tait-Bryan, 0 or π for proper sequences), [`to_euler`] reports
/// gimbal lock, sets the third angle to 0 and puts the whole remaining
/// rotation into the first. This is SciPy's rule; the round-trip error it
/// costs is below 4e-7 rad.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 1e-7;

/// The 12 axis patterns (0 = x, 1 = y, 2 = z); each exists intrinsic and
/// extrinsic. Tait-Bryan first, then proper.
pub(crate) const AXIS_PATTERNS: [[usize; 3]; 12] = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
    [0, 1, 0],
    [0, 2, 0],
    [1, 0, 1],
    [1, 2, 1],
    [2, 0, 2],
    [2, 1, 2],
];

/// One of the 24 Euler-angle conventions: three axes and whether they are
/// the body's (intrinsic) or the fixed frame's (extrinsic).
///
/// Parsed from SciPy's syntax ([`EulerSequence::parse`], or `str::parse`
/// naming the parameter `seq`) and shown the same way (`Display`,
/// [`EulerSequence::name`]).
///
/// # Examples
///
/// ```
/// use rotkit::{from_euler, EulerSequence};
/// let zyx: EulerSequence = "ZYX".parse().unwrap();
/// assert_eq!(zyx.to_string(), "ZYX");
/// assert_eq!(zyx.axes(), [2, 1, 0]);
/// assert!("ZZY".parse::<EulerSequence>().is_err());
/// // Intrinsic: the later turns are about the body's axes as already turned.
/// // Yaw 90° then pitch 90° about the new y (which is the old −x) takes x to −z.
/// let r = from_euler(zyx, [std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2, 0.0]).unwrap();
/// let v = r.apply([1.0, 0.0, 0.0]).unwrap();
/// assert!(v[0].abs() < 1e-15 && v[1].abs() < 1e-15 && (v[2] + 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [usize; 3],
    intrinsic: bool,
}

impl EulerSequence {
    /// All 24 sequences: the 12 intrinsic ones, then the 12 extrinsic ones,
    /// Tait-Bryan before proper in each.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// let all: Vec<String> = EulerSequence::all().map(|s| s.name()).collect();
    /// assert_eq!(all.len(), 24);
    /// assert_eq!((all[0].as_str(), all[6].as_str(), all[12].as_str()), ("XYZ", "XYX", "xyz"));
    /// assert_eq!(EulerSequence::all().filter(|s| s.is_intrinsic()).count(), 12);
    /// assert_eq!(EulerSequence::all().filter(|s| s.is_proper()).count(), 12);
    /// ```
    pub fn all() -> impl Iterator<Item = EulerSequence> {
        [true, false].into_iter().flat_map(|intrinsic| {
            AXIS_PATTERNS
                .into_iter()
                .map(move |axes| EulerSequence { axes, intrinsic })
        })
    }

    /// Reads a sequence such as `"ZYX"` (intrinsic) or `"zxz"` (extrinsic).
    ///
    /// # Errors
    /// [`Error::InvalidSequence`] naming `param` for anything else, with the
    /// first of these reasons that applies: a character other than x, y or z
    /// (`"ZY1"`), a wrong length, mixed case (`"XyZ"`), or two equal
    /// neighbours (`"XXY"`).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// let s = EulerSequence::parse("seq", "ZYX").unwrap();
    /// assert!(s.is_intrinsic() && !s.is_proper());
    /// assert!(EulerSequence::parse("seq", "XyZ").is_err());
    /// ```
    pub fn parse(param: &'static str, text: &str) -> Result<Self, Error> {
        Self::parse_bytes(param, text.as_bytes())
    }

    /// [`EulerSequence::parse`] of UTF-8 bytes (which need not be valid
    /// UTF-8: anything but the six ASCII letters is refused anyway).
    pub(crate) fn parse_bytes(param: &'static str, bytes: &[u8]) -> Result<Self, Error> {
        let invalid = |reason| Error::InvalidSequence { param, reason };
        // The letters first: "ZY1" and "ZYé" have a wrong letter, not a
        // wrong case or (counted in bytes) a wrong length.
        if !bytes.iter().all(|b| b"xyzXYZ".contains(b)) {
            return Err(invalid("letters must be x, y or z"));
        }
        if bytes.len() != 3 {
            return Err(invalid("it must have exactly 3 letters"));
        }
        let upper = bytes.iter().all(|b| b.is_ascii_uppercase());
        if !upper && !bytes.iter().all(|b| b.is_ascii_lowercase()) {
            return Err(invalid(
                "mixed case: all uppercase is intrinsic, all lowercase extrinsic",
            ));
        }
        // x, y and z of either case as 0, 1 and 2.
        let axes = [0, 1, 2].map(|i| usize::from((bytes[i] | 0x20) - b'x'));
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(invalid("two neighbouring axes are equal"));
        }
        Ok(EulerSequence {
            axes,
            intrinsic: upper,
        })
    }

    /// The sequence's place in [`EulerSequence::all`], 0 to 23: a compact
    /// code for it (the JavaScript binding passes sequences this way).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// for (i, s) in EulerSequence::all().enumerate() {
    ///     assert_eq!(s.index(), i);
    ///     assert_eq!(EulerSequence::from_index(i), Some(s));
    /// }
    /// assert_eq!("zyx".parse::<EulerSequence>().unwrap().index(), 17);
    /// ```
    #[must_use]
    pub fn index(self) -> usize {
        let pattern = AXIS_PATTERNS.iter().position(|&p| p == self.axes).unwrap_or(0);
        pattern + if self.intrinsic { 0 } else { AXIS_PATTERNS.len() }
    }

    /// The sequence with [`EulerSequence::index`] `i`, or `None` beyond 23.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// assert_eq!(EulerSequence::from_index(0).unwrap().name(), "XYZ");
    /// assert_eq!(EulerSequence::from_index(23).unwrap().name(), "zyz");
    /// assert_eq!(EulerSequence::from_index(24), None);
    /// ```
    #[must_use]
    pub fn from_index(i: usize) -> Option<Self> {
        let axes = *AXIS_PATTERNS.get(i % AXIS_PATTERNS.len())?;
        (i < 2 * AXIS_PATTERNS.len()).then_some(EulerSequence {
            axes,
            intrinsic: i < AXIS_PATTERNS.len(),
        })
    }

    /// For sequences fixed in the code; `axes` must be a valid pattern.
    pub(crate) const fn from_valid_axes(axes: [usize; 3], intrinsic: bool) -> Self {
        EulerSequence { axes, intrinsic }
    }

    /// The axes in sequence order, 0 = x, 1 = y, 2 = z.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// assert_eq!("zxz".parse::<EulerSequence>().unwrap().axes(), [2, 0, 2]);
    /// ```
    #[must_use]
    pub fn axes(self) -> [usize; 3] {
        self.axes
    }

    /// Whether the rotations are about the body's own (moving) axes.
    ///
    /// Uppercase names are intrinsic, lowercase extrinsic (about the fixed
    /// axes).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// assert!("ZYX".parse::<EulerSequence>().unwrap().is_intrinsic());
    /// assert!(!"zyx".parse::<EulerSequence>().unwrap().is_intrinsic());
    /// ```
    #[must_use]
    pub fn is_intrinsic(self) -> bool {
        self.intrinsic
    }

    /// Whether the first and last axes are the same (`ZXZ`), as opposed to
    /// Tait-Bryan (three different axes, `ZYX`).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// assert!("ZXZ".parse::<EulerSequence>().unwrap().is_proper());
    /// assert!(!"ZYX".parse::<EulerSequence>().unwrap().is_proper());
    /// ```
    #[must_use]
    pub fn is_proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The same three turns described from the other frame: intrinsic `ABC`
    /// with `[a, b, c]` is extrinsic `cba` with `[c, b, a]`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::{from_euler, EulerSequence};
    /// let zyx: EulerSequence = "ZYX".parse().unwrap();
    /// assert_eq!(zyx.reversed().name(), "xyz");
    /// assert_eq!(zyx.reversed().reversed(), zyx);
    /// let a = from_euler(zyx, [0.1, 0.2, 0.3]).unwrap();
    /// let b = from_euler(zyx.reversed(), [0.3, 0.2, 0.1]).unwrap();
    /// assert!(a.approx_eq(b, 1e-15));
    /// ```
    #[must_use]
    pub fn reversed(self) -> Self {
        let [i, j, k] = self.axes;
        EulerSequence {
            axes: [k, j, i],
            intrinsic: !self.intrinsic,
        }
    }
}

impl EulerSequence {
    /// The sequence's name, `"ZYX"` or `"zxz"` (without the formatting
    /// machinery, for the wasm build).
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::EulerSequence;
    /// let s = EulerSequence::parse("seq", "zxz").unwrap();
    /// assert_eq!(s.name(), "zxz");
    /// assert_eq!(s.name(), s.to_string());
    /// ```
    #[must_use]
    pub fn name(self) -> String {
        let letters = if self.intrinsic { "XYZ" } else { "xyz" };
        self.axes.iter().filter_map(|&a| letters.get(a..a + 1)).collect()
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for EulerSequence {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        EulerSequence::parse("seq", s)
    }
}

/// Angles from [`to_euler`], or as a tool shows them
/// ([`crate::presets::Preset::shown_angles`]).
///
/// # Examples
///
/// ```
/// use rotkit::{from_euler, to_euler, EulerSequence};
/// let xyz: EulerSequence = "XYZ".parse().unwrap();
/// let e = to_euler(from_euler(xyz, [0.1, -0.2, 3.0]).unwrap(), xyz);
/// assert!(!e.gimbal_lock);
/// assert!(e.angles.iter().zip([0.1, -0.2, 3.0]).all(|(a, b)| (a - b).abs() < 1e-15));
/// // At pitch 90° only the sum of the other two is determined: the third is 0.
/// let e = to_euler(from_euler(xyz, [0.1, std::f64::consts::FRAC_PI_2, 0.3]).unwrap(), xyz);
/// assert!(e.gimbal_lock && e.angles[2] == 0.0 && (e.angles[0] - 0.4).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngles {
    /// From [`to_euler`]: in sequence order, radians, the first and third in
    /// `[-π, π]`, the middle in `[-π/2, π/2]` (Tait-Bryan) or `[0, π]`
    /// (proper). From a preset's `shown_angles`: in the tool's order,
    /// signs and unit (see that function).
    pub angles: [f64; 3],
    /// True where the middle angle is within [`GIMBAL_LOCK_TOLERANCE`] of its
    /// singular value; the third angle is then 0.
    pub gimbal_lock: bool,
}

/// What the kernels need to know about a sequence, worked out once per
/// sequence rather than once per rotation (a batch converts millions with
/// one plan).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Plan {
    /// The axes in sequence order.
    axes: [usize; 3],
    intrinsic: bool,
    /// Bernardes–Viollet's axes for the equivalent extrinsic sequence:
    /// `i` first, `j` middle, `k` the third axis (for proper sequences the
    /// one not used).
    i: usize,
    j: usize,
    k: usize,
    proper: bool,
    /// +1 for an even permutation (i, j, k) of (x, y, z), −1 for odd.
    sign: f64,
}

impl Plan {
    /// The plan of the sequence of `axes`, intrinsic or extrinsic.
    const fn of(axes: [usize; 3], intrinsic: bool) -> Plan {
        // The method is stated for extrinsic sequences; an intrinsic one is
        // the reversed extrinsic sequence with the angles reversed.
        let [i, j, k0] = if intrinsic {
            [axes[2], axes[1], axes[0]]
        } else {
            axes
        };
        let proper = i == k0;
        let k = if proper { 3 - i - j } else { k0 };
        let sign = ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32) / 2) as f64;
        Plan {
            axes,
            intrinsic,
            i,
            j,
            k,
            proper,
            sign,
        }
    }
}

/// The plans of the 24 sequences, in the order of [`EulerSequence::index`],
/// worked out at compile time: a single conversion looks its plan up by the
/// sequence's code (working it out was 5 of a `to_euler` export's ~55 ns).
const PLANS: [Plan; 24] = {
    let mut plans = [Plan::of(AXIS_PATTERNS[0], true); 24];
    let mut i = 0;
    while i < plans.len() {
        plans[i] = Plan::of(AXIS_PATTERNS[i % AXIS_PATTERNS.len()], i < AXIS_PATTERNS.len());
        i += 1;
    }
    plans
};

impl EulerSequence {
    pub(crate) fn plan(self) -> Plan {
        *Plan::of_index(self.index())
    }
}

impl Plan {
    /// The plan of the sequence with [`EulerSequence::index`] `i`, or that of
    /// `XYZ` (index 0) beyond 23.
    pub(crate) fn of_index(i: usize) -> &'static Plan {
        PLANS.get(i).unwrap_or(&PLANS[0])
    }
}

/// The rotation given by Euler angles `angles` (radians, in sequence order)
/// in convention `seq`: intrinsic `ABC` is `R_A(a) R_B(b) R_C(c)`, extrinsic
/// `abc` is `R_C(c) R_B(b) R_A(a)`. Any finite angles are accepted.
///
/// # Errors
/// [`Error::NonFinite`] naming `angles`.
///
/// # Examples
///
/// ```
/// use rotkit::{from_euler, EulerSequence};
/// let zyx: EulerSequence = "ZYX".parse().unwrap();
/// let r = from_euler(zyx, [45f64.to_radians(), 90f64.to_radians(), 0.0]).unwrap();
/// let [w, x, y, z] = r.to_quaternion(true);
/// assert!((w - 0.6532814824381883).abs() < 1e-15 && (x + 0.2705980500730985).abs() < 1e-15);
/// assert!((y - 0.6532814824381883).abs() < 1e-15 && (z - 0.2705980500730985).abs() < 1e-15);
/// ```
pub fn from_euler(seq: EulerSequence, angles: [f64; 3]) -> Result<Rotation, Error> {
    from_euler_in(&seq.plan(), angles, false)
}

/// [`from_euler`] of angles in radians, or in degrees where `degrees` (see
/// [`kernels::half_sin_cos3`]: whole turns off exactly, quarter turns
/// exact).
#[inline(never)]
pub(crate) fn from_euler_in(plan: &Plan, angles: [f64; 3], degrees: bool) -> Result<Rotation, Error> {
    let q = euler_product(plan, angles, degrees)?;
    let [x, y, z, w] = unit_canonical(q);
    Ok(Rotation::from_canonical(DQuat::from_xyzw(x, y, z, w)))
}

/// The quaternion product of the three elemental rotations, as computed
/// (unit to rounding, sign not made canonical), `[x, y, z, w]`; the angles
/// in radians, or in degrees where `degrees`.
///
/// # Errors
/// [`Error::NonFinite`] naming `angles`.
pub(crate) fn euler_product(plan: &Plan, angles: [f64; 3], degrees: bool) -> Result<[f64; 4], Error> {
    ensure_finite("angles", &angles)?;
    Ok(elementals_product(plan, kernels::half_sin_cos3(angles, degrees)))
}

/// `q_A · q_B · q_C` (intrinsic) or `q_C · q_B · q_A` (extrinsic) from the
/// sines and cosines of the half angles, `[x, y, z, w]`.
#[inline(always)]
pub(crate) fn elementals_product<L: Lanes>(plan: &Plan, half: [(L, L); 3]) -> [L; 4] {
    let zero = L::splat(0.0);
    let elemental = |n: usize| {
        let (s, c) = half[n];
        match plan.axes[n] {
            0 => [s, zero, zero, c],
            1 => [zero, s, zero, c],
            _ => [zero, zero, s, c],
        }
    };
    let [a, b, c] = [elemental(0), elemental(1), elemental(2)];
    if plan.intrinsic {
        hamilton(hamilton(a, b), c)
    } else {
        hamilton(hamilton(c, b), a)
    }
}

/// The Euler angles of `r` in convention `seq` (radians, sequence order),
/// by Bernardes & Viollet's method. Ranges: first and third in `[-π, π]`,
/// middle in `[-π/2, π/2]` for Tait-Bryan and `[0, π]` for proper sequences.
/// At gimbal lock (see [`GIMBAL_LOCK_TOLERANCE`]) the third angle is 0 and
/// `gimbal_lock` is true.
///
/// # Examples
///
/// ```
/// use rotkit::{to_euler, EulerSequence, Rotation};
/// // The seed's quaternion typed to 3 decimals is exactly at pitch = 90°.
/// let r = Rotation::from_quaternion([0.653, -0.271, 0.653, 0.271], true).unwrap();
/// let e = to_euler(r, "ZYX".parse().unwrap());
/// assert!(e.gimbal_lock);
/// let [yaw, pitch, roll] = e.angles.map(f64::to_degrees);
/// assert_eq!((format!("{yaw:.3}"), pitch, roll), ("45.078".to_string(), 90.0, 0.0));
/// ```
#[must_use]
pub fn to_euler(r: Rotation, seq: EulerSequence) -> EulerAngles {
    let q = r.quat();
    let (angles, gimbal_lock) = one_to_euler(&seq.plan(), [q.x, q.y, q.z, q.w]);
    EulerAngles { angles, gimbal_lock }
}

/// Bernardes & Viollet's algorithm on `[x, y, z, w]` lanes. The method is
/// invariant to scale, so the quaternions need not be normalized, only
/// non-zero with components within 1e±150 (so that squares stay finite and
/// normal).
#[inline(always)]
pub(crate) fn quaternion_to_euler<L: Lanes>(p: &Plan, q: [L; 4]) -> ([L; 3], L::Mask) {
    let [a, b, c, d] = proper_quaternion(p, q);
    let middle = L::splat(2.0) * kernels::atan2_in_range(kernels::hypot(c, d), kernels::hypot(a, b));
    euler_angles(
        p,
        middle,
        kernels::atan2_in_range(b, a),
        kernels::atan2_in_range(d, c),
    )
}

/// The quaternion `[a, b, c, d]` whose angles Bernardes & Viollet read off
/// for the plan's (proper, extrinsic) sequence.
#[inline(always)]
fn proper_quaternion<L: Lanes>(p: &Plan, q: [L; 4]) -> [L; 4] {
    let w = q[3];
    let (qi, qj) = (pick(&q, p.i), pick(&q, p.j));
    let qk = pick(&q, p.k) * L::splat(p.sign);
    if p.proper {
        [w, qi, qj, qk]
    } else {
        // Tait-Bryan: rotate the quaternion by 45° about axis j, which turns
        // the sequence into a proper one (the common factor 1/√2 cancels).
        [w - qj, qi + qk, qj + w, qk - qi]
    }
}

/// [`quaternion_to_euler`] for one rotation: its three `atan2` run as two
/// on the widest lanes (the half sum and half difference side by side),
/// since a single conversion waits on them (in wasm, 67 → 55 ns a call);
/// branch-free, which matters too (V8 compiles a scalar `select` to a
/// branch, which random rotations mispredict).
pub(crate) fn one_to_euler(p: &Plan, q: [f64; 4]) -> ([f64; 3], bool) {
    if Wide::LANES < 2 {
        return quaternion_to_euler(p, q);
    }
    let [a, b, c, d] = proper_quaternion(p, q);
    let pair = |x: f64, y: f64| Wide::from_fn(|lane| if lane == 0 { x } else { y });
    let halves = kernels::atan2_in_range(pair(b, d), pair(a, c));
    let h = pair(c * c + d * d, a * a + b * b).sqrt();
    let (cd, ab) = (Wide::splat(h.lane(0)), Wide::splat(h.lane(Wide::LANES - 1)));
    let middle = Wide::splat(2.0) * kernels::atan2_in_range(cd, ab);
    let (angles, lock) = euler_angles(
        p,
        middle,
        Wide::splat(halves.lane(0)),
        Wide::splat(halves.lane(Wide::LANES - 1)),
    );
    (angles.map(|a| a.lane(0)), Wide::any(lock))
}

/// The angles in sequence order from Bernardes & Viollet's middle angle and
/// half sum and difference of the outer ones, and the gimbal-lock lanes.
#[inline(always)]
fn euler_angles<L: Lanes>(p: &Plan, middle: L, half_sum: L, half_diff: L) -> ([L; 3], L::Mask) {
    let tait_bryan = (!p.proper).then(|| (p.sign, L::splat(FRAC_PI_2)));
    angles_from_halves(p.intrinsic, tait_bryan, middle, half_sum, half_diff)
}

/// The angles in sequence order from the (unshifted) middle angle in
/// `[0, π]` and the half sum and difference of the outer ones, for a
/// sequence whose extrinsic form was analysed; `shift = Some((sign, λ))`
/// multiplies the last angle of that extrinsic form by `sign` and subtracts
/// `λ` from the middle one (Tait-Bryan: the sequence's parity and π/2;
/// Davenport angles: 1 and the angle between the first and third axes). At
/// gimbal lock (middle within [`GIMBAL_LOCK_TOLERANCE`] of 0 or π) the third
/// angle is 0. Also the gimbal-lock lanes.
#[inline(always)]
pub(crate) fn angles_from_halves<L: Lanes>(
    intrinsic: bool,
    shift: Option<(f64, L)>,
    middle: L,
    half_sum: L,
    half_diff: L,
) -> ([L; 3], L::Mask) {
    let two = L::splat(2.0);
    let tol = L::splat(GIMBAL_LOCK_TOLERANCE);
    let near_zero = middle.abs().le(tol);
    let near_pi = (middle - L::splat(PI)).abs().le(tol);
    let lock = L::or(near_zero, near_pi);
    // At the lock only the sum (middle ≈ 0) or the difference (middle ≈ π)
    // of first and last is determined. The angle returned third is set to
    // 0; in the extrinsic frame that is `last` for extrinsic sequences and
    // `first` for intrinsic ones (which are swapped back below).
    let free = wrap(L::select(near_zero, two * half_sum, two * half_diff));
    let zero = L::splat(0.0);
    let (lock_first, lock_last) = if intrinsic {
        (zero, free)
    } else {
        (L::select(near_zero, free, -free), zero)
    };
    let first = L::select(lock, lock_first, wrap(half_sum - half_diff));
    let mut last = L::select(lock, lock_last, wrap(half_sum + half_diff));
    let mut middle = middle;
    if let Some((sign, offset)) = shift {
        last = last * L::splat(sign);
        middle = middle - offset;
    }
    let (first, last) = if intrinsic { (last, first) } else { (first, last) };
    // `+ 0` turns a −0 (from `0 · sign`) into +0.
    ([first + zero, middle + zero, last + zero], lock)
}

/// Brings an angle from `[-2π, 2π]` into `[-π, π]`.
#[inline(always)]
fn wrap<L: Lanes>(a: L) -> L {
    let (pi, two_pi) = (L::splat(PI), L::splat(2.0 * PI));
    L::select(pi.lt(a), a - two_pi, L::select(a.lt(-pi), a + two_pi, a))
}
