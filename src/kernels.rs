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

use crate::lanes::Lanes;

/// Largest `|x|` for which [`sin_cos`]'s reduction is exact (2^19 quadrants).
pub(crate) const SIN_COS_LIMIT: f64 = 8.2e5;

/// π − f64(π), to recover the bits that f64(π) rounds away.
const PI_LO: f64 = 1.2246467991473532e-16;
/// π/2 − f64(π/2).
const FRAC_PI_2_LO: f64 = 6.123233995736766e-17;
const TAN_3PI_8: f64 = 2.414_213_562_373_095;
/// 2^600.
const TWO_600: f64 = 4.149515568880993e180;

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

#[inline(always)]
fn horner<L: Lanes>(z: L, c: &[f64]) -> L {
    c[1..]
        .iter()
        .fold(L::splat(c[0]), |acc, &k| acc * z + L::splat(k))
}

/// `atan2(y, x)` for finite `x`, `y`, with std's signed-zero conventions
/// (`atan2(±0, −0) = ±π`, `atan2(±0, +0) = ±0`).
#[inline(always)]
pub(crate) fn atan2<L: Lanes>(y: L, x: L) -> L {
    let (ay, ax) = (y.abs(), x.abs());
    // Only the ratio matters: scale by a power of two (exactly) so that the
    // threshold products below neither round in the subnormal range nor
    // overflow near f64::MAX.
    let m = L::select(ax.lt(ay), ay, ax);
    let scale = L::select(
        m.lt(L::splat(1e-290)),
        L::splat(TWO_600),
        L::select(L::splat(1e300).lt(m), L::splat(1.0 / TWO_600), L::splat(1.0)),
    );
    let (ay, ax) = (ay * scale, ax * scale);
    // atan(ay/ax) in [0, π/2]: big ratios via π/2 − atan(ax/ay), middle ones
    // via π/4 + atan((ay − ax)/(ay + ax)); each branch divides only once.
    let big = (L::splat(TAN_3PI_8) * ax).lt(ay);
    let mid = (L::splat(0.66) * ax).lt(ay);
    let num = L::select(big, -ax, L::select(mid, ay - ax, ay));
    let den = L::select(big, ay, L::select(mid, ay + ax, ax));
    let zero = L::splat(0.0);
    let t = L::select(den.eq(zero), zero, num / den);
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
    let z = t * t;
    let r =
        z * horner(z, &ATAN_P) / (horner(z, &[1.0, ATAN_Q[0], ATAN_Q[1], ATAN_Q[2], ATAN_Q[3], ATAN_Q[4]]));
    let a = base + (t + (t * r + more));
    let a = L::select(x.sign_negative(), (L::splat(PI) - a) + L::splat(PI_LO), a);
    a.copysign(y)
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

/// `(sin x, cos x)` for one finite f64 of any size: the kernel where its
/// reduction is exact, std's full Payne–Hanek reduction beyond.
pub(crate) fn sin_cos_f64(x: f64) -> (f64, f64) {
    if x.abs() <= SIN_COS_LIMIT {
        sin_cos(x)
    } else {
        x.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
