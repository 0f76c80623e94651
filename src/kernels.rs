//! Polynomial `atan2`, `hypot` and `sin_cos`, written once over [`Lanes`] so
//! that one rotation and two SIMD lanes of a batch get bit-identical results,
//! on every platform (no libm underneath, no fused multiply-add).
//!
//! - `atan2`: Cephes' arctangent (Moshier): reduction of `|y|/|x|` to
//!   `[0, 0.66]` with one division taken directly from `x` and `y`, then
//!   `t + t³P(t²)/Q(t²)` (degree 4/5 minimax, 2.6e-18 relative), then the
//!   quadrant. Measured against std within 2 ulp (tests below).
//! - `sin_cos`: Cody–Waite reduction by π/2 in three parts (exact for
//!   `|x| ≤` [`SIN_COS_LIMIT`], plus a fourth tail), then fdlibm's degree-13/14 kernels on
//!   `[-π/4, π/4]`. Measured against std within 2 ulp (tests below).
//! - `hypot`: `√(a² + b²)` for arguments the callers keep within 1e150.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, FRAC_PI_4, PI};

use crate::double_double::two_product;
use crate::lanes::{Lanes, Wide};

/// Largest `|x|` for which [`sin_cos`]'s reduction is exact (2^19 quadrants).
pub(crate) const SIN_COS_LIMIT: f64 = 8.2e5;

/// π − f64(π), to recover the bits that f64(π) rounds away.
const PI_LO: f64 = 1.2246467991473532e-16;
/// π/2 − f64(π/2).
const FRAC_PI_2_LO: f64 = 6.123233995736766e-17;
const TAN_3PI_8: f64 = 2.414_213_562_373_095;
/// 2^600.
pub(crate) const TWO_600: f64 = 4.149515568880993e180;

/// Cephes atan numerator and denominator (leading 1 implicit).
const ATAN_P: [f64; 5] = [
    -0.8750608600031904,
    -16.15753718733365,
    -75.00855792314705,
    -122.88666844901363,
    -64.85021904942025,
];
const ATAN_Q: [f64; 5] = [
    24.858464901423062,
    165.02700983169885,
    432.8810604912903,
    485.3903996359137,
    194.5506571482614,
];

/// `atan2(y, x)` for finite `x`, `y`, with std's signed-zero conventions
/// (`atan2(±0, −0) = ±π`, `atan2(±0, +0) = ±0`).
///
/// Written for latency, since a single rotation's Euler angles wait on it:
/// the polynomials are evaluated by Estrin's scheme (depth 3 instead of 5)
/// and the quadrant of `x < 0` is folded into the constants added at the
/// end.
#[inline(always)]
pub(crate) fn atan2<L: Lanes>(y: L, x: L) -> L {
    // Only the ratio matters: where the threshold products of
    // [`atan2_in_range`] would round in the subnormal range or overflow near
    // f64::MAX, scale both by a power of two (exactly) first.
    let m = L::select(x.abs().lt(y.abs()), y.abs(), x.abs());
    let scale = L::select(
        m.lt(L::splat(1e-290)),
        L::splat(TWO_600),
        L::select(L::splat(1e300).lt(m), L::splat(1.0 / TWO_600), L::splat(1.0)),
    );
    atan2_in_range(y * scale, x * scale)
}

/// [`atan2`] for arguments whose larger magnitude lies within 1e-290 and
/// 1e300 (or both zero), where no rescaling is needed: Bernardes–Viollet's
/// arguments, from quaternions within 1e±150, whose rescaling would be on a
/// single conversion's critical path. (Smaller ones only make its choice
/// between reductions round, which costs no accuracy the tiny arguments
/// still had.)
#[inline(always)]
pub(crate) fn atan2_in_range<L: Lanes>(y: L, x: L) -> L {
    let (ay, ax) = (y.abs(), x.abs());
    // atan(ay/ax) in [0, π/2]: big ratios via π/2 − atan(ax/ay), middle ones
    // via π/4 + atan((ay − ax)/(ay + ax)); each branch divides only once.
    let big = (L::splat(TAN_3PI_8) * ax).lt(ay);
    let mid = (L::splat(0.66) * ax).lt(ay);
    let num = L::select(big, -ax, L::select(mid, ay - ax, ay));
    let den = L::select(big, ay, L::select(mid, ay + ax, ax));
    let zero = L::splat(0.0);
    let t = L::select(den.eq(zero), zero, num / den);
    // For x < 0 the angle is π − atan(ay/ax): the constants become π − base
    // (exact for base 0, π/4 and π/2) and the low part π_lo − more.
    let negative = x.sign_negative();
    let base = L::select(
        big,
        L::splat(FRAC_PI_2),
        L::select(mid, L::splat(FRAC_PI_4), zero),
    );
    let more = L::select(
        big,
        L::splat(FRAC_PI_2_LO),
        L::select(mid, L::splat(0.5 * FRAC_PI_2_LO), zero),
    );
    let base = L::select(negative, L::splat(PI) - base, base);
    let more = L::select(negative, L::splat(PI_LO) - more, more);
    let st = L::select(negative, -t, t);
    let z = t * t;
    let (z2, c) = (z * z, |k: f64| L::splat(k));
    let z4 = z2 * z2;
    let [p0, p1, p2, p3, p4] = ATAN_P;
    let [q0, q1, q2, q3, q4] = ATAN_Q;
    let p = (c(p4) + c(p3) * z) + z2 * (c(p2) + c(p1) * z) + z4 * c(p0);
    let q = (c(q4) + c(q3) * z) + z2 * (c(q2) + c(q1) * z) + z4 * (c(q0) + z);
    let r = z * p / q;
    (base + (st + (st * r + more))).copysign(y)
}

/// `√(a² + b²)`; callers keep `|a|, |b| ≤ 1e150` so nothing overflows.
#[inline(always)]
pub(crate) fn hypot<L: Lanes>(a: L, b: L) -> L {
    (a * a + b * b).sqrt()
}

const S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
const C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];
/// π/2 in three pieces of 33 bits, so that `n · piece` is exact for
/// `|n| < 2^20`.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487111665e-21;
/// π/2 − (PIO2_1 + PIO2_2 + PIO2_3), so results near a zero of sin or cos
/// (x ≈ kπ/2) keep their relative precision.
const PIO2_3T: f64 = 8.4784276603689e-32;

/// `(sin x, cos x)` for finite `|x| ≤` [`SIN_COS_LIMIT`].
#[inline(always)]
pub(crate) fn sin_cos<L: Lanes>(x: L) -> (L, L) {
    let n = (x * L::splat(FRAC_2_PI)).round_even();
    let r =
        (((x - n * L::splat(PIO2_1)) - n * L::splat(PIO2_2)) - n * L::splat(PIO2_3)) - n * L::splat(PIO2_3T);
    let z = r * r;
    let w = z * z;
    // fdlibm __kernel_sin and __kernel_cos (with no tail term).
    let sr = L::splat(S[1])
        + z * (L::splat(S[2]) + z * L::splat(S[3]))
        + z * w * (L::splat(S[4]) + z * L::splat(S[5]));
    let sin_r = r + z * r * (L::splat(S[0]) + z * sr);
    let cr = z * (L::splat(C[0]) + z * (L::splat(C[1]) + z * L::splat(C[2])))
        + w * w * (L::splat(C[3]) + z * (L::splat(C[4]) + z * L::splat(C[5])));
    let hz = L::splat(0.5) * z;
    let one_minus_hz = L::splat(1.0) - hz;
    let cos_r = one_minus_hz + (((L::splat(1.0) - one_minus_hz) - hz) + z * cr);
    // Quadrant n mod 4 (exact in f64).
    let q = n - L::splat(4.0) * (n * L::splat(0.25)).floor();
    let one = L::splat(1.0);
    let odd = L::or(q.eq(one), q.eq(L::splat(3.0)));
    let (s, c) = (L::select(odd, cos_r, sin_r), L::select(odd, sin_r, cos_r));
    let sin_neg = L::splat(2.0).le(q);
    let cos_neg = L::or(q.eq(one), q.eq(L::splat(2.0)));
    (L::select(sin_neg, -s, s), L::select(cos_neg, -c, c))
}

/// [`atan2`] on one f64, through the out-of-line [`atan2_pair`]: for the
/// single-rotation functions off the hot paths (angles between rotations,
/// slerp, logarithms).
pub(crate) fn atan2_f64(y: f64, x: f64) -> f64 {
    atan2_pair(Wide::splat(y), Wide::splat(x)).lane(0)
}

/// [`atan2`] on the widest lanes, not inlined: the one copy that every
/// caller off the hot paths shares ([`atan2_f64`], and the axis-angle and
/// rotation-vector encoders of single rotations and batches), so that the
/// wasm stays small. In wasm it is branch-free, which matters for one
/// rotation: V8 compiles a scalar `select` to a branch, and random
/// rotations mispredict it.
#[inline(never)]
pub(crate) fn atan2_pair(y: Wide, x: Wide) -> Wide {
    atan2(y, x)
}

/// [`sin_cos`] on the widest lanes, not inlined: the copy that single
/// rotations and the batch loops of axis-angles and rotation vectors share
/// (branch-free, as [`atan2_pair`]).
#[inline(never)]
pub(crate) fn sin_cos_pair(x: Wide) -> (Wide, Wide) {
    sin_cos(x)
}

/// 2^53: from here on every f64 is a whole number.
const TWO_53: f64 = 9_007_199_254_740_992.0;

/// `x` less its whole turns of 360 (`x − 360·k`, `k` the whole number
/// nearest `x/360`), exactly for `|x| < 2^53`, where `360·k` and the
/// difference are representable: within ±180 (an ulp beyond where `x/360`
/// rounds to a half).
#[inline(always)]
pub(crate) fn whole_turns_off<L: Lanes>(x: L) -> L {
    let turn = L::splat(360.0);
    x - turn * (x / turn).round_even()
}

/// An angle of `x` degrees in radians, its whole turns taken off first,
/// exactly, at any size, so that the conversion rounds as that of an angle
/// within ±180°: `x.to_radians()` (`x · π/180`) rounds in proportion to `x`
/// (1e6° comes out 1.3e-12 rad off, 3600° 6e-15). The angles in degrees that
/// rotkit takes (`{ degrees: true }`, [`crate::batch::BatchOptions`]) are
/// converted so, a rotation vector's length (its angle) included. NaN for
/// NaN and ±∞.
///
/// # Examples
///
/// ```
/// use rotkit::degrees_to_radians;
/// // 1e6° is 2778 turns less 80°: the angle of −80°, to the bit.
/// assert_eq!(degrees_to_radians(1e6), (-80f64).to_radians());
/// assert_eq!(degrees_to_radians(-3600.0), 0.0);
/// assert!(degrees_to_radians(f64::NAN).is_nan());
/// ```
#[must_use]
pub fn degrees_to_radians(x: f64) -> f64 {
    turns_off_degrees(x).to_radians()
}

/// `x` degrees less its whole turns, exactly, at any size: within ±180.
#[inline(never)]
fn turns_off_degrees(x: f64) -> f64 {
    let mut r = x;
    // 2^s ≤ |r|/2^53 keeps the quotient below 2^46, so that 360·2^s·k and
    // the difference are exact; each step takes 44 or more binary orders off.
    while r.abs() >= TWO_53 {
        let turns = 360.0 * f64::from_bits((r / TWO_53).to_bits() & (0x7ff << 52));
        r -= turns * (r / turns).round_ties_even();
    }
    whole_turns_off(r)
}

/// The angle `x` in radians: converted from degrees where `degrees` is set
/// ([`degrees_to_radians`]), else as it is.
pub(crate) fn radians(x: f64, degrees: bool) -> f64 {
    if degrees {
        degrees_to_radians(x)
    } else {
        x
    }
}

/// `(sin, cos)` of half of each angle of `x`, in radians or, where
/// `degrees`, in degrees (their whole turns taken off exactly first, as
/// [`degrees_to_radians`] does, and their quarter turns exact: see
/// [`quarter_turns_exact`]). Through [`sin_cos3`].
pub(crate) fn half_sin_cos3(x: [f64; 3], degrees: bool) -> [(f64, f64); 3] {
    let d = x.map(|a| if degrees { turns_off_degrees(a) } else { a });
    let sc = sin_cos3(d.map(|a| 0.5 * if degrees { a.to_radians() } else { a }));
    if !degrees {
        return sc;
    }
    std::array::from_fn(|i| quarter_turns_exact(d[i], sc[i]))
}

/// [`half_sin_cos3`] of one angle.
pub(crate) fn half_sin_cos(x: f64, degrees: bool) -> (f64, f64) {
    let d = if degrees { turns_off_degrees(x) } else { x };
    let sc = sin_cos_f64(0.5 * if degrees { d.to_radians() } else { d });
    if degrees {
        quarter_turns_exact(d, sc)
    } else {
        sc
    }
}

/// The sine and cosine `(s, c)` of half of the angle `d` in degrees (within
/// ±180, its whole turns off), as computed from its radians, made exact
/// where `d` is a quarter turn: ±90° gives `±√½, √½` (computed, the rounded
/// π/4 put them an ulp apart, so a quarter turn's matrix had 2.2e-16 for
/// its zeros) and ±180° a cosine of 0 (not 6.1e-17). The sines of 0 and
/// ±90° (half of ±180°) are exact as computed.
#[inline(always)]
pub(crate) fn quarter_turns_exact<L: Lanes>(d: L, (s, c): (L, L)) -> (L, L) {
    let a = d.abs();
    let quarter = a.eq(L::splat(90.0));
    let half = a.eq(L::splat(180.0));
    if !L::any(L::or(quarter, half)) {
        return (s, c);
    }
    let root = L::splat(std::f64::consts::FRAC_1_SQRT_2);
    (
        L::select(quarter, root.copysign(d), s),
        L::select(quarter, root, L::select(half, L::splat(0.0), c)),
    )
}

/// `(sin x, cos x)` for one f64 of any size: the kernel where its
/// reduction is exact, a Payne–Hanek reduction ([`reduce_large`]) beyond;
/// NaNs for NaN and ±∞.
pub(crate) fn sin_cos_f64(x: f64) -> (f64, f64) {
    let kernel = |x: f64| {
        let (s, c) = sin_cos_pair(Wide::splat(x));
        (s.lane(0), c.lane(0))
    };
    if x.abs() <= SIN_COS_LIMIT {
        return kernel(x);
    }
    if !x.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    let (n, r) = reduce_large(x.abs());
    let (s, c) = kernel(r);
    let (s, c) = match n {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    };
    (if x < 0.0 { -s } else { s }, c)
}

/// [`sin_cos_f64`] of three numbers, in two kernel calls on the widest
/// lanes rather than three (a single Euler conversion waits on them: 67 →
/// 47 ns a call in wasm), lane for lane the same results.
pub(crate) fn sin_cos3(x: [f64; 3]) -> [(f64, f64); 3] {
    if Wide::LANES < 2 || !x.iter().all(|v| v.abs() <= SIN_COS_LIMIT) {
        return x.map(sin_cos_f64);
    }
    let (s, c) = sin_cos_pair(Wide::from_fn(|lane| if lane == 0 { x[0] } else { x[1] }));
    let (s2, c2) = sin_cos_pair(Wide::splat(x[2]));
    [
        (s.lane(0), c.lane(0)),
        (s.lane(1), c.lane(1)),
        (s2.lane(0), c2.lane(0)),
    ]
}

/// 2/π to 1216 bits: bit `i` of the fraction (`2/π = Σ b_i 2^-i`) is bit
/// `63 − (i − 1) % 64` of word `(i − 1) / 64`. (Computed with Machin's
/// formula in exact integer arithmetic; fdlibm's table starts the same.)
const TWO_OVER_PI: [u64; 19] = [
    0xa2f9836e4e441529,
    0xfc2757d1f534ddc0,
    0xdb6295993c439041,
    0xfe5163abdebbc561,
    0xb7246e3a424dd2e0,
    0x06492eea09d1921c,
    0xfe1deb1cb129a73e,
    0xe88235f52ebb4484,
    0xe99c7026b45f7e41,
    0x3991d639835339f4,
    0x9c845f8bbdf9283b,
    0x1ff897ffde05980f,
    0xef2f118b5a0a6d1f,
    0x6d367ecf27cb09b7,
    0x4f463f669e5fea2d,
    0x7527bac7ebe5f17b,
    0x3d0739f78a5292ea,
    0x6bfb5fb11f8d5d08,
    0x56033046fc7b6bab,
];

/// Payne–Hanek reduction of a finite `x > SIN_COS_LIMIT`: the quadrant
/// `n mod 4` and `r = x − n·π/2` in `[−π/4, π/4]`, `r` correct to about
/// 2⁻¹⁰⁰ relative before its final rounding.
///
/// With `x = m·2^e` (`m` the 53-bit significand), `x·2/π mod 4` only
/// depends on the bits of 2/π from `e − 1` on (the earlier ones give
/// multiples of 4): 192 of them, times `m`, give two integer bits and at
/// least 126 bits of fraction, more than the 61 leading zeros of the worst
/// case among all doubles (Muller, "Elementary Functions", ch. 11) plus a
/// full significand.
fn reduce_large(x: f64) -> (u32, f64) {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32 - 1075;
    let m = u128::from((bits & ((1 << 52) - 1)) | (1 << 52));
    // The window of 2/π: bits first .. first + 192 (1-based), and where
    // x·2/π's binary point falls in m·window.
    let first = (e - 1).max(1) as usize;
    let point = (first as i32 + 191 - e) as usize;
    let word = |k: usize| TWO_OVER_PI.get(k).copied().unwrap_or(0);
    let (k, sh) = ((first - 1) / 64, (first - 1) % 64);
    let at = |k: usize| {
        if sh == 0 {
            word(k)
        } else {
            (word(k) << sh) | (word(k + 1) >> (64 - sh))
        }
    };
    let (w0, w1, w2) = (u128::from(at(k)), u128::from(at(k + 1)), u128::from(at(k + 2)));
    // m · (w0, w1, w2): 256 bits as hi·2^128 + lo.
    let mut acc = m * w2;
    let p3 = acc as u64;
    acc = (acc >> 64) + m * w1;
    let p2 = acc as u64;
    acc = (acc >> 64) + m * w0;
    let (hi, lo) = (acc, (u128::from(p2) << 64) | u128::from(p3));
    // 128 bits from bit point − 126: 2 integer bits, 126 of fraction.
    let s0 = point - 126;
    let window = (hi << (128 - s0)) | (lo >> s0);
    let mut n = (window >> 126) as u32;
    let mut f = (window & ((1 << 126) - 1)) as i128;
    if f >= 1 << 125 {
        f -= 1 << 126;
        n += 1;
    }
    // f·2^-126 as a double-double, times π/2 as a double-double.
    let f_hi = f as f64;
    let f_lo = (f - f_hi as i128) as f64;
    let scale = 2f64.powi(-126);
    let (f_hi, f_lo) = (f_hi * scale, f_lo * scale);
    let (p, e) = two_product(f_hi, FRAC_PI_2);
    let r = p + (e + (f_hi * FRAC_PI_2_LO + f_lo * FRAC_PI_2));
    (n & 3, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The integer matrix (row-major) of a quarter-turn count `k` about axis `axis`.
    fn quarter_turn_matrix(axis: usize, k: i64) -> [i64; 9] {
        let (c, s) = [(1, 0), (0, 1), (-1, 0), (0, -1)][k.rem_euclid(4) as usize];
        match axis {
            0 => [1, 0, 0, 0, c, -s, 0, s, c],
            1 => [c, 0, s, 0, 1, 0, -s, 0, c],
            _ => [c, -s, 0, s, c, 0, 0, 0, 1],
        }
    }

    fn product(a: [i64; 9], b: [i64; 9]) -> [i64; 9] {
        std::array::from_fn(|k| (0..3).map(|j| a[3 * (k / 3) + j] * b[3 * j + k % 3]).sum())
    }

    #[test]
    fn quarter_turns_in_degrees_are_exact() {
        // Every sequence, every triple of multiples of 90° from −270° to
        // 450°: the matrix is the integer product of the elemental ones,
        // exactly (computed from the radians, 90° had w an ulp from z, and
        // the zeros came out as 2.2e-16).
        let angles: Vec<i64> = (-3..=5).collect();
        let mut checked = 0;
        for code in 0..24 {
            let seq = crate::EulerSequence::from_index(code).unwrap();
            let axes = seq.axes();
            for &a in &angles {
                for &b in &angles {
                    for &c in &angles {
                        let k = [a, b, c];
                        let r = crate::euler::from_euler_in(&seq.plan(), k.map(|k| 90.0 * k as f64), true)
                            .unwrap();
                        let m: [i64; 9] = {
                            let e = |i: usize| quarter_turn_matrix(axes[i], k[i]);
                            if seq.is_intrinsic() {
                                product(product(e(0), e(1)), e(2))
                            } else {
                                product(product(e(2), e(1)), e(0))
                            }
                        };
                        assert_eq!(crate::to_matrix(r), m.map(|v| v as f64), "{seq} {k:?}");
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 24 * 9 * 9 * 9);
        // One axis: the quaternion's equal components are √½ rounded.
        let r = crate::axis_angle::from_axis_angle_in([0.0, 0.0, 2.0], 90.0, true).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(r.to_quaternion(false), [0.0, 0.0, h, h]);
        assert_eq!(r.apply([1.0, 0.0, 0.0]).unwrap(), [0.0, 1.0, 0.0]);
        let r = crate::axis_angle::from_axis_angle_in([0.0, 0.0, 1.0], -180.0, true).unwrap();
        assert_eq!(r.to_quaternion(false), [0.0, 0.0, 1.0, 0.0]);
        // Not in radians, where fl(π/2) is no quarter turn.
        let r = crate::axis_angle::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
        assert_ne!(r.to_quaternion(false)[2], r.to_quaternion(false)[3]);
    }

    /// Distance in units in the last place, relative to the reference.
    fn ulps(got: f64, want: f64) -> f64 {
        if got == want {
            return 0.0;
        }
        let ulp = f64::from_bits(want.abs().to_bits() + 1) - want.abs();
        // Near zero (results below 1e-300) count absolute error in ulps of 1e-300.
        (got - want).abs() / ulp.max(1e-300 * f64::EPSILON)
    }

    struct Rng(u64);
    impl Rng {
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
        }
    }

    #[test]
    fn atan2_within_2_ulp_of_std() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let mut worst: f64 = 0.0;
        let mut check = |y: f64, x: f64| {
            let (got, want) = (atan2(y, x), y.atan2(x));
            let e = ulps(got, want);
            assert!(e <= 2.0, "atan2({y:e}, {x:e}) = {got:e}, std {want:e}: {e} ulp");
            worst = worst.max(e);
        };
        for _ in 0..1_000_000 {
            check(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        }
        // Ratios across every reduction boundary and far beyond.
        for k in -300..=300 {
            let r = 10f64.powf(k as f64 / 10.0);
            for s in [1.0, -1.0] {
                check(s * r, 1.0);
                check(s * r, -1.0);
                check(1.0, s * r);
                check(-1.0, s * r);
            }
        }
        for t in [0.66, TAN_3PI_8, 1.0, 0.4142135623730951] {
            for d in [-1e-15, 0.0, 1e-15] {
                check(t + d, 1.0);
                check(-(t + d), -1.0);
            }
        }
        // Signed zeros, subnormals, the largest finite values.
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (5e-324, 1.0),
            (1.0, 5e-324),
            (5e-324, -5e-324),
            (1e308, 1e-308),
            (f64::MAX, f64::MAX),
        ] {
            check(y, x);
        }
        println!("atan2: worst {worst} ulp");
    }

    #[test]
    fn sin_cos_within_2_ulp_of_std() {
        let mut rng = Rng(0x0fed_cba9_8765_4321);
        let mut worst: f64 = 0.0;
        let mut check = |x: f64| {
            let (s, c) = sin_cos(x);
            let (ws, wc) = x.sin_cos();
            let (es, ec) = (ulps(s, ws), ulps(c, wc));
            assert!(
                es <= 2.0 && ec <= 2.0,
                "sin_cos({x:e}) = ({s:e}, {c:e}), std ({ws:e}, {wc:e}): {es}, {ec} ulp"
            );
            worst = worst.max(es).max(ec);
        };
        for _ in 0..1_000_000 {
            check(rng.uniform(-4.0 * PI, 4.0 * PI));
        }
        for _ in 0..100_000 {
            check(rng.uniform(-SIN_COS_LIMIT, SIN_COS_LIMIT));
        }
        for k in -40..=40 {
            for d in [-1e-12, -1e-15, 0.0, 1e-15, 1e-12] {
                check(k as f64 * FRAC_PI_4 + d);
            }
        }
        for x in [
            0.0,
            -0.0,
            5e-324,
            1e-300,
            1e-8,
            FRAC_PI_2,
            PI,
            SIN_COS_LIMIT,
            -SIN_COS_LIMIT,
        ] {
            check(x);
        }
        println!("sin_cos: worst {worst} ulp");
    }

    #[test]
    fn sin_cos_beyond_the_kernel_within_2_ulp_of_std() {
        let mut rng = Rng(0x5eed_1234_abcd_0042);
        let mut worst: f64 = 0.0;
        let mut check = |x: f64| {
            let (s, c) = sin_cos_f64(x);
            let (ws, wc) = x.sin_cos();
            let (es, ec) = (ulps(s, ws), ulps(c, wc));
            assert!(
                es <= 2.0 && ec <= 2.0,
                "sin_cos_f64({x:e}) = ({s:e}, {c:e}), std ({ws:e}, {wc:e}): {es}, {ec} ulp"
            );
            worst = worst.max(es).max(ec);
        };
        // Every binade from the kernel's limit to f64::MAX, both signs.
        for binade in 19..1024 {
            for _ in 0..300 {
                let x = rng.uniform(1.0, 2.0) * 2f64.powi(binade);
                check(x);
                check(-x);
            }
        }
        // Just past the limit, and the largest doubles.
        for x in [
            SIN_COS_LIMIT * (1.0 + f64::EPSILON),
            8.3e5,
            1e6,
            1e22,
            f64::MAX,
            -f64::MAX,
        ] {
            check(x);
        }
        println!("sin_cos_f64 beyond the kernel: worst {worst} ulp");
        // The double closest to a multiple of π/2 (Muller, "Elementary
        // Functions", table 11.1): x = 6381956970095103·2^797 is within
        // 4.687e-19 of an odd multiple, so cos x = −sin r. r from a 500-digit
        // decimal reduction: 4.6871659242546276111e-19 (glibc's cos is 8 ulp
        // off here; V8's Math.cos agrees with this).
        let (s, c) = sin_cos_f64(6381956970095103.0 * 2f64.powi(797));
        assert_eq!((s, c), (1.0, -4.687165924254628e-19));
    }
}
