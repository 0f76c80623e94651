//! Uniformly distributed (Haar) random rotations, reproducible from a seed.
//!
//! The generator is SplitMix64 (Steele, Lea and Flood 2014, the generator
//! xoshiro's authors recommend for seeding), written out here so that a
//! seed gives the same rotations on every platform and in every later
//! version: its output is part of the API.

use std::f64::consts::{PI, TAU};

use crate::kernels::{sin_cos, sin_cos_f64};
use crate::lanes::{Lanes, Wide};
use crate::rotation::canonical;
use crate::Rotation;
use glam::DQuat;

/// The SplitMix64 generator: 64 bits of state, advanced by the golden-ratio
/// increment and mixed by two xor-shift-multiply rounds.
///
/// # Examples
///
/// ```
/// use rotkit::random::SplitMix64;
/// let mut g = SplitMix64::new(0);
/// assert_eq!(g.next_u64(), 0xe220a8397b1dcdaf); // the reference implementation's first output
/// ```
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator seeded with `seed`.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::random::SplitMix64;
    /// let (mut a, mut b) = (SplitMix64::new(7), SplitMix64::new(7));
    /// assert_eq!(a.next_u64(), b.next_u64());
    /// assert_ne!(SplitMix64::new(7).next_u64(), SplitMix64::new(8).next_u64());
    /// ```
    #[must_use]
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::random::SplitMix64;
    /// // The reference implementation's first outputs for seed 0.
    /// let mut g = SplitMix64::new(0);
    /// assert_eq!(g.next_u64(), 0xe220a8397b1dcdaf);
    /// assert_eq!(g.next_u64(), 0x6e789e6aa1b965f4);
    /// ```
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform f64 in [0, 1): the top 53 bits of [`SplitMix64::next_u64`].
    ///
    /// # Examples
    ///
    /// ```
    /// use rotkit::random::SplitMix64;
    /// let mut g = SplitMix64::new(0);
    /// let x = g.next_f64();
    /// assert_eq!(x, (0xe220a8397b1dcdafu64 >> 11) as f64 / 2f64.powi(53));
    /// assert!((0.0..1.0).contains(&x));
    /// ```
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// A uniform random rotation (Haar measure on SO(3)), from three uniforms by
/// Shoemake's method (Graphics Gems III, 1992), drawn directly in the
/// canonical hemisphere: with `u1, u2, u3` in [0, 1), `θ2 = 2πu2` and
/// `θ3 = π(u3 − ½)`, the quaternion `[√(1−u1) sin θ2, √(1−u1) cos θ2,
/// √u1 sin θ3, √u1 cos θ3]` is uniform on the half of the unit 3-sphere with
/// `w ≥ 0`, one of each pair `q`, `−q`, and so its rotation is uniform on
/// SO(3). (Shoemake's `θ3` in [0, 2π) would need a sign flip for half of
/// the draws, a branch random data mispredicts.)
///
/// # Examples
///
/// ```
/// use rotkit::random::{random_rotation, SplitMix64};
/// let mut g = SplitMix64::new(42);
/// let r = random_rotation(&mut g);
/// assert_eq!(r, random_rotation(&mut SplitMix64::new(42)));
/// let [x, y, z, w] = r.to_quaternion(false);
/// assert!(w > 0.0 && ((x * x + y * y + z * z + w * w) - 1.0).abs() < 4e-16);
/// ```
pub fn random_rotation(g: &mut SplitMix64) -> Rotation {
    Rotation::from_unit(random_pair(g, false)[0])
}

/// Fills `out` with `out.len() / 4` random rotations as canonical unit
/// quaternions `[x, y, z, w]` (see [`random_rotation`]), drawn in order
/// from `g`, so that `n` of them are the first `n` [`random_rotation`]s of
/// the same seed. The last `out.len() % 4` numbers are left as they are.
///
/// # Examples
///
/// ```
/// use rotkit::random::{random_quaternions, random_rotation, SplitMix64};
/// let mut out = [0.0; 12];
/// random_quaternions(&mut SplitMix64::new(5), &mut out);
/// let mut g = SplitMix64::new(5);
/// for q in out.chunks(4) {
///     assert_eq!(q, random_rotation(&mut g).to_quaternion(false));
/// }
/// ```
pub fn random_quaternions(g: &mut SplitMix64, out: &mut [f64]) {
    let mut pairs = out.chunks_exact_mut(8);
    for item in &mut pairs {
        let [a, b] = random_pair(g, true);
        item.copy_from_slice(&[a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w]);
    }
    if let [x, y, z, w, ..] = pairs.into_remainder() {
        let [a, _] = random_pair(g, false);
        [*x, *y, *z, *w] = [a.x, a.y, a.z, a.w];
    }
}

/// Shoemake's quaternion, canonical: one drawn from `g`, and where `two` a
/// second after it (otherwise the second is of no use, and nothing is
/// drawn for it). Two at once because each is a chain of dependent
/// operations (the sine and cosine polynomials) that alone leaves the CPU
/// waiting; two independent chains side by side run in nearly the time of
/// one. Out of line: the single and the batch form share one copy.
#[inline(never)]
fn random_pair(g: &mut SplitMix64, two: bool) -> [DQuat; 2] {
    let mut draw = || (g.next_f64(), g.next_f64(), g.next_f64());
    let first = draw();
    let second = if two { draw() } else { (0.0, 0.0, 0.0) };
    [first, second].map(|(u1, u2, u3)| {
        let (r1, r2) = ((1.0 - u1).sqrt(), u1.sqrt());
        let ((s2, c2), (s3, c3)) = sin_cos_both(TAU * u2, PI * (u3 - 0.5));
        let q = DQuat::from_xyzw(r1 * s2, r1 * c2, r2 * s3, r2 * c3);
        // w > 0 is already canonical (and then no component is −0: see
        // the tests); w = 0, where u1 = 0, needs the sign rule.
        if q.w > 0.0 {
            q
        } else {
            rare_canonical(q)
        }
    })
}

/// [`canonical`] out of line, for the draws that need it (one in 2^53).
#[inline(never)]
fn rare_canonical(q: DQuat) -> DQuat {
    canonical(q)
}

/// `(sin, cos)` of `a` and of `b` (both in [−π, 2π)), side by side on the
/// SIMD lanes where there are two: the same arithmetic lane for lane as
/// [`sin_cos_f64`], so every platform gives the same bits.
#[inline(never)]
fn sin_cos_both(a: f64, b: f64) -> ((f64, f64), (f64, f64)) {
    if Wide::LANES >= 2 {
        let (s, c) = sin_cos(Wide::from_fn(|i| if i == 0 { a } else { b }));
        ((s.lane(0), c.lane(0)), (s.lane(1), c.lane(1)))
    } else {
        (sin_cos_f64(a), sin_cos_f64(b))
    }
}
