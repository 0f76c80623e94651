//! Double-double arithmetic: a value carried as an unevaluated sum
//! `hi + lo` of two f64, about 106 bits, for the few sums whose digits a
//! plain f64 would cancel away (the reduction of huge angles, the torque
//! that refines [`crate::align::align_vectors`]). Without fused
//! multiply-add, which wasm has no instruction for: products are Dekker's,
//! from Veltkamp's split.

/// `x` split into high and low halves whose products are exact (Veltkamp).
#[inline(always)]
fn split(x: f64) -> (f64, f64) {
    const FACTOR: f64 = 134_217_729.0; // 2^27 + 1
    let t = FACTOR * x;
    let hi = t - (t - x);
    (hi, x - hi)
}

/// `x·y` as an unevaluated sum `p + e`, exact (Dekker's two-product) for
/// products and parts that neither overflow nor underflow.
#[inline(always)]
pub(crate) fn two_product(x: f64, y: f64) -> (f64, f64) {
    let p = x * y;
    let (xh, xl) = split(x);
    let (yh, yl) = split(y);
    let e = ((xh * yh - p) + xh * yl + xl * yh) + xl * yl;
    (p, e)
}

/// `x + y` as an unevaluated sum `s + e`, exact (Knuth's two-sum).
#[inline(always)]
fn two_sum(x: f64, y: f64) -> (f64, f64) {
    let s = x + y;
    let v = s - x;
    (s, (x - (s - v)) + (y - v))
}

/// A double-double value `hi + lo` with `|lo| ≤ ulp(hi)/2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DoubleDouble {
    hi: f64,
    lo: f64,
}

impl DoubleDouble {
    pub(crate) const ZERO: DoubleDouble = DoubleDouble { hi: 0.0, lo: 0.0 };

    /// `x`, exactly.
    #[inline(always)]
    pub(crate) fn from_f64(x: f64) -> DoubleDouble {
        DoubleDouble { hi: x, lo: 0.0 }
    }

    /// `x·y`, exactly.
    #[inline(always)]
    pub(crate) fn product(x: f64, y: f64) -> DoubleDouble {
        let (hi, lo) = two_product(x, y);
        DoubleDouble { hi, lo }
    }

    /// `self + other`, to about 2⁻¹⁰⁴ relative.
    #[inline(always)]
    pub(crate) fn add(self, other: DoubleDouble) -> DoubleDouble {
        let (s, e) = two_sum(self.hi, other.hi);
        let (hi, lo) = two_sum(s, e + self.lo + other.lo);
        DoubleDouble { hi, lo }
    }

    /// `self − other`.
    #[inline(always)]
    pub(crate) fn sub(self, other: DoubleDouble) -> DoubleDouble {
        self.add(DoubleDouble {
            hi: -other.hi,
            lo: -other.lo,
        })
    }

    /// `self·s` for an f64 `s`, to about 2⁻¹⁰⁴ relative.
    #[inline(always)]
    pub(crate) fn times(self, s: f64) -> DoubleDouble {
        let (p, e) = two_product(self.hi, s);
        let (hi, lo) = two_sum(p, e + self.lo * s);
        DoubleDouble { hi, lo }
    }

    /// `self·other`, to about 2⁻¹⁰⁴ relative.
    #[inline(always)]
    pub(crate) fn mul(self, other: DoubleDouble) -> DoubleDouble {
        let (p, e) = two_product(self.hi, other.hi);
        let (hi, lo) = two_sum(p, e + (self.hi * other.lo + self.lo * other.hi));
        DoubleDouble { hi, lo }
    }

    /// The nearest f64 (to rounding).
    #[inline(always)]
    pub(crate) fn value(self) -> f64 {
        self.hi + self.lo
    }
}

/// `a·b·c` in double-double. Not inlined, as [`add_scaled`]: six copies of
/// each were 0.3 KB of wasm (the determinant's sign, the relative
/// rotation's `w` share one).
#[inline(never)]
pub(crate) fn product3(a: f64, b: f64, c: f64) -> DoubleDouble {
    DoubleDouble::product(a, b).times(c)
}

/// `sum + p·scale` in double-double (`scale` a power of two).
#[inline(never)]
pub(crate) fn add_scaled(sum: DoubleDouble, p: DoubleDouble, scale: f64) -> DoubleDouble {
    sum.add(p.times(scale))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_digits_plain_f64_cancels() {
        // (1 + 2⁻⁴⁰)(1 − 2⁻⁴⁰) − 1 = −2⁻⁸⁰: in f64 the product rounds to 1.
        let (a, b) = (1.0 + 2f64.powi(-40), 1.0 - 2f64.powi(-40));
        let d = DoubleDouble::product(a, b).sub(DoubleDouble::product(1.0, 1.0));
        assert_eq!(d.value(), -(2f64.powi(-80)));
        // 0.1·3 carried exactly, then times 2⁻³ and back: the low part
        // survives the scaling.
        let p = DoubleDouble::product(0.1, 3.0);
        assert_eq!(p.times(0.125).times(8.0), p);
        assert_eq!(p.add(DoubleDouble::ZERO), p);
        // 1 + 2⁻⁶⁰ − 1 is 2⁻⁶⁰, which f64 loses.
        let tiny = DoubleDouble::product(2f64.powi(-60), 1.0);
        let one = DoubleDouble::product(1.0, 1.0);
        assert_eq!(one.add(tiny).sub(one).value(), 2f64.powi(-60));
        // The product of two double-doubles keeps the low parts' terms.
        let small = DoubleDouble::product(2f64.powi(-30), 1.0);
        let (x, y) = (one.add(small), one.sub(small));
        assert_eq!(x.mul(y).sub(one).value(), -(2f64.powi(-60)));
        let x = one.add(tiny);
        assert_eq!(x.mul(x).sub(one).value(), 2f64.powi(-59));
    }
}
