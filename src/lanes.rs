//! Arithmetic on one f64 or on two at once (wasm SIMD `f64x2`), behind one
//! trait, so that every kernel is written once and runs identically — same
//! operations, same rounding, no fused multiply-add — whether it converts a
//! single rotation or two lanes of a batch.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// One or more f64 lanes with IEEE arithmetic and lane-wise selection.
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// A lane-wise boolean.
    type Mask: Copy;
    /// How many f64 lanes.
    const LANES: usize;
    fn splat(x: f64) -> Self;
    /// Lane `i` from `f(i)`.
    fn from_fn(f: impl Fn(usize) -> f64) -> Self;
    /// The value of lane `i`.
    fn lane(self, i: usize) -> f64;
    /// Whether any lane of the mask is set.
    fn any(m: Self::Mask) -> bool;
    /// Whether every lane of the mask is set.
    fn all(m: Self::Mask) -> bool;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn floor(self) -> Self;
    /// Round to the nearest integer, ties to even.
    fn round_even(self) -> Self;
    /// `o` where it is less than `self`, else `self` (wasm's `pmin`, one
    /// instruction: a NaN in `o` leaves `self`).
    fn pmin(self, o: Self) -> Self;
    /// `o` where it is greater than `self`, else `self` (wasm's `pmax`).
    fn pmax(self, o: Self) -> Self;
    fn lt(self, o: Self) -> Self::Mask;
    fn le(self, o: Self) -> Self::Mask;
    fn eq(self, o: Self) -> Self::Mask;
    /// Lanes whose sign bit is set (−0 included).
    fn sign_negative(self) -> Self::Mask;
    /// `self` with the sign bit of `sign`.
    fn copysign(self, sign: Self) -> Self;
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Lane-wise `m ? a : b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
}

/// `[f(a[0]), f(a[1]), …]`, always inlined: `<[T; N]>::map` on SIMD lanes
/// is left as an out-of-line call in the wasm build, which cost a third of
/// a batch conversion's time.
#[inline(always)]
pub(crate) fn each<L: Copy, const N: usize>(mut a: [L; N], f: impl Fn(L) -> L) -> [L; N] {
    for v in a.iter_mut() {
        *v = f(*v);
    }
    a
}

/// `v[i]` for an index known only at run time, without indexing: an array
/// of SIMD lanes indexed dynamically is spilled to linear memory in wasm,
/// which made the batch loops several times slower.
#[inline(always)]
pub(crate) fn pick<L: Copy>(v: &[L; 4], i: usize) -> L {
    match i {
        0 => v[0],
        1 => v[1],
        2 => v[2],
        _ => v[3],
    }
}

/// `[x, y, z, w]` from an item stored `[x, y, z, w]`, or `[w, x, y, z]`
/// when `scalar_first`.
#[inline(always)]
pub(crate) fn to_scalar_last<L: Copy>(a: [L; 4], scalar_first: bool) -> [L; 4] {
    if scalar_first {
        [a[1], a[2], a[3], a[0]]
    } else {
        a
    }
}

/// `f` on `a` in every lane of the widest lanes, and lane 0 of what it
/// gives: how a single rotation runs a kernel that has many `select`s
/// branch-free (in wasm, V8 compiles a scalar f64 `select` to a branch,
/// which random rotations mispredict). The splat and the lane read go
/// through memory, so where a kernel has few selects, plain f64 is faster
/// (see [`crate::rotation::canonical_sign`]).
#[inline(always)]
pub(crate) fn on_wide<const N: usize, const M: usize>(
    a: [f64; N],
    f: impl Fn([Wide; N]) -> [Wide; M],
) -> [f64; M] {
    let out = f(build(|k| Wide::splat(a[k])));
    std::array::from_fn(|k| out[k].lane(0))
}

/// `[f(0), f(1), …, f(N − 1)]`, always inlined (see [`each`]).
#[inline(always)]
pub(crate) fn build<L: Lanes, const N: usize>(f: impl Fn(usize) -> L) -> [L; N] {
    let mut a = [L::splat(0.0); N];
    for (k, v) in a.iter_mut().enumerate() {
        *v = f(k);
    }
    a
}

impl Lanes for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn all(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn floor(self) -> Self {
        f64::floor(self)
    }
    #[inline(always)]
    fn round_even(self) -> Self {
        f64::round_ties_even(self)
    }
    #[inline(always)]
    fn pmin(self, o: Self) -> Self {
        if o < self {
            o
        } else {
            self
        }
    }
    #[inline(always)]
    fn pmax(self, o: Self) -> Self {
        if o > self {
            o
        } else {
            self
        }
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: Self) -> bool {
        self <= o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn sign_negative(self) -> bool {
        self.is_sign_negative()
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a | b
    }
    #[inline(always)]
    fn select(m: bool, a: Self, b: Self) -> Self {
        if m {
            a
        } else {
            b
        }
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) use simd::F64x2;

/// The widest lanes this build has: two f64 per wasm SIMD instruction, or
/// one.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) type Wide = F64x2;
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
pub(crate) type Wide = f64;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use std::arch::wasm32::*;
    use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

    use super::Lanes;

    /// Two f64 lanes in one wasm `v128`.
    #[derive(Clone, Copy)]
    pub(crate) struct F64x2(pub v128);

    impl Add for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            F64x2(f64x2_add(self.0, o.0))
        }
    }
    impl AddAssign for F64x2 {
        #[inline(always)]
        fn add_assign(&mut self, o: Self) {
            *self = *self + o;
        }
    }
    impl Sub for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            F64x2(f64x2_sub(self.0, o.0))
        }
    }
    impl Mul for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            F64x2(f64x2_mul(self.0, o.0))
        }
    }
    impl Div for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn div(self, o: Self) -> Self {
            F64x2(f64x2_div(self.0, o.0))
        }
    }
    impl Neg for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            F64x2(f64x2_neg(self.0))
        }
    }

    impl Lanes for F64x2 {
        type Mask = v128;
        const LANES: usize = 2;
        #[inline(always)]
        fn splat(x: f64) -> Self {
            F64x2(f64x2_splat(x))
        }
        #[inline(always)]
        fn from_fn(f: impl Fn(usize) -> f64) -> Self {
            F64x2(f64x2(f(0), f(1)))
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f64 {
            if i == 0 {
                f64x2_extract_lane::<0>(self.0)
            } else {
                f64x2_extract_lane::<1>(self.0)
            }
        }
        #[inline(always)]
        fn any(m: v128) -> bool {
            v128_any_true(m)
        }
        #[inline(always)]
        fn all(m: v128) -> bool {
            i64x2_all_true(m)
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            F64x2(f64x2_sqrt(self.0))
        }
        #[inline(always)]
        fn abs(self) -> Self {
            F64x2(f64x2_abs(self.0))
        }
        #[inline(always)]
        fn floor(self) -> Self {
            F64x2(f64x2_floor(self.0))
        }
        #[inline(always)]
        fn round_even(self) -> Self {
            F64x2(f64x2_nearest(self.0))
        }
        #[inline(always)]
        fn pmin(self, o: Self) -> Self {
            F64x2(f64x2_pmin(self.0, o.0))
        }
        #[inline(always)]
        fn pmax(self, o: Self) -> Self {
            F64x2(f64x2_pmax(self.0, o.0))
        }
        #[inline(always)]
        fn lt(self, o: Self) -> v128 {
            f64x2_lt(self.0, o.0)
        }
        #[inline(always)]
        fn le(self, o: Self) -> v128 {
            f64x2_le(self.0, o.0)
        }
        #[inline(always)]
        fn eq(self, o: Self) -> v128 {
            f64x2_eq(self.0, o.0)
        }
        #[inline(always)]
        fn sign_negative(self) -> v128 {
            i64x2_lt(self.0, i64x2_splat(0))
        }
        #[inline(always)]
        fn copysign(self, sign: Self) -> Self {
            let bit = i64x2_splat(i64::MIN);
            F64x2(v128_bitselect(sign.0, self.0, bit))
        }
        #[inline(always)]
        fn and(a: v128, b: v128) -> v128 {
            v128_and(a, b)
        }
        #[inline(always)]
        fn or(a: v128, b: v128) -> v128 {
            v128_or(a, b)
        }
        #[inline(always)]
        fn select(m: v128, a: Self, b: Self) -> Self {
            F64x2(v128_bitselect(a.0, b.0, m))
        }
    }
}
