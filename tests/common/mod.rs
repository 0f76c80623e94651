//! Shared by the integration tests: the SciPy fixtures they compare with
//! (native only: reading them needs the file system and serde_json); what
//! the wasm tests read back from the binding (in wasm only); for an
//! independent high-precision reference, double-double arithmetic (about
//! 106 bits), in which the textbook formulas keep far more digits than an
//! f64 holds, even where they cancel; quaternion products written out; and a
//! seeded generators, so that every run tests the same cases. Each test uses
//! only some of it.
#![allow(dead_code)]

use std::f64::consts::PI;

use rotkit::Rotation;

// A test that takes nothing from a re-export would warn (dead_code does not
// cover imports).
#[cfg(not(target_arch = "wasm32"))]
mod fixtures;
#[cfg(not(target_arch = "wasm32"))]
#[allow(unused_imports)]
pub use fixtures::*;

#[cfg(target_arch = "wasm32")]
mod wasm;
#[cfg(target_arch = "wasm32")]
#[allow(unused_imports)]
pub use wasm::*;

/// A double-double number `hi + lo`.
#[derive(Clone, Copy, Debug)]
pub struct Dd(pub f64, pub f64);

/// `a + b` exactly, as a double-double (Knuth's two-sum).
pub fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let v = s - a;
    Dd(s, (a - (s - v)) + (b - v))
}

/// `a · b` exactly, as a double-double (with a fused multiply-add).
pub fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd(p, a.mul_add(b, -p))
}

impl Dd {
    pub fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = two_sum(self.1, o.1);
        let u = two_sum(s.0, s.1 + t.0);
        two_sum(u.0, u.1 + t.1)
    }
    pub fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    pub fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    pub fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.0, o.0);
        two_sum(p.0, p.1 + (self.0 * o.1 + self.1 * o.0))
    }
    pub fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd(q1, 0.0)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd(q2, 0.0)));
        let q3 = r.0 / o.0;
        two_sum(q1, q2).add(Dd(q3, 0.0))
    }
    /// The square root (0 for a non-positive number).
    pub fn sqrt(self) -> Dd {
        if self.0 <= 0.0 {
            return Dd(0.0, 0.0);
        }
        let x = self.0.sqrt();
        let r = self.sub(two_prod(x, x));
        two_sum(x, r.0 / (2.0 * x))
    }
}

/// The dot product of double-double 3-vectors.
pub fn dd_dot(a: [Dd; 3], b: [Dd; 3]) -> Dd {
    a[0].mul(b[0]).add(a[1].mul(b[1])).add(a[2].mul(b[2]))
}

/// The cross product of double-double 3-vectors.
pub fn dd_cross(a: [Dd; 3], b: [Dd; 3]) -> [Dd; 3] {
    [
        a[1].mul(b[2]).sub(a[2].mul(b[1])),
        a[2].mul(b[0]).sub(a[0].mul(b[2])),
        a[0].mul(b[1]).sub(a[1].mul(b[0])),
    ]
}

/// A double-double 3-vector divided by its length.
pub fn dd_unit(a: [Dd; 3]) -> [Dd; 3] {
    let n = dd_dot(a, a).sqrt();
    a.map(|c| c.div(n))
}

/// `v` times a power of two (exactly, in steps that never overflow) that
/// brings its largest component near 1, as double-doubles: a direction
/// whose squares neither overflow nor underflow.
pub fn near_one(v: [f64; 3]) -> [Dd; 3] {
    let m = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let mut k = -(m.log2().floor() as i32);
    let mut v = v;
    while k != 0 {
        let step = k.clamp(-500, 500);
        v = v.map(|c| c * 2f64.powi(step));
        k -= step;
    }
    v.map(|c| Dd(c, 0.0))
}

/// The cross product of f64 3-vectors.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The Hamilton product of quaternions `[w, x, y, z]`.
pub fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

/// The turn by `t` radians about coordinate axis `axis` (0, 1, 2 for x, y,
/// z) as a quaternion `[w, x, y, z]`.
pub fn elemental_q(axis: usize, t: f64) -> [f64; 4] {
    let mut q = [(t / 2.0).cos(), 0.0, 0.0, 0.0];
    q[axis + 1] = (t / 2.0).sin();
    q
}

/// A 64-bit linear congruential generator (Knuth's MMIX constants), the one
/// some tests drew their cases with; its low bits are poor, so only the top
/// 53 are used.
pub struct Lcg(pub u64);

impl Lcg {
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Uniform in [−1, 1).
    pub fn signed(&mut self) -> f64 {
        self.uniform(-1.0, 1.0)
    }
}

/// SplitMix64: a tiny seeded generator, so every run tests the same cases.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Uniform in [−1, 1).
    pub fn signed(&mut self) -> f64 {
        self.uniform(-1.0, 1.0)
    }
    /// Uniform in the cube [−1, 1)³.
    pub fn vector(&mut self) -> [f64; 3] {
        [self.signed(), self.signed(), self.signed()]
    }
    /// The rotation of a quaternion uniform in [−1, 1)⁴ (not uniform over
    /// SO(3), but reaching all of it).
    pub fn rotation_from_cube(&mut self) -> Rotation {
        Rotation::from_quaternion(
            [self.signed(), self.signed(), self.signed(), self.signed()],
            false,
        )
        .unwrap()
    }
    /// A rotation uniformly distributed over SO(3) (normalized Gaussian-ish
    /// 4-vector from the Box–Muller transform).
    pub fn rotation(&mut self) -> Rotation {
        let mut g = || {
            let (u, v) = (self.uniform(1e-300, 1.0), self.uniform(0.0, 2.0 * PI));
            (-2.0 * u.ln()).sqrt() * v.cos()
        };
        Rotation::from_quaternion([g(), g(), g(), g()], false).unwrap()
    }
}
