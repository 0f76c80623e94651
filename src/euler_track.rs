//! Continuous Euler angles along a motion track: what Blender and Maya call
//! an *Euler filter*.
//!
//! [`crate::to_euler`] gives each rotation on its own, in the canonical
//! ranges (first and third angle in `[-π, π]`, the middle in `[-π/2, π/2]`
//! for Tait-Bryan and `[0, π]` for proper sequences). Along a track an outer
//! angle passing ±π then jumps by 2π, and a Tait-Bryan middle angle that
//! would pass ±π/2 comes back as the other solution of the same rotation
//! (intrinsic ZXY `[19.18°, 100.06°, 10°]` as `[-160.82°, 79.94°, -170°]`).
//! [`unwrap_euler`] rewrites each frame as the triple of the same rotation
//! that is closest to the frame before it.
//!
//! The triples of one rotation (away from gimbal lock) are exactly
//! - `(a + 2πk₁, b + 2πk₂, c + 2πk₃)`, and
//! - `(a + π + 2πk₁, π − b + 2πk₂, c + π + 2πk₃)` for Tait-Bryan sequences,
//!   `(a + π + 2πk₁, −b + 2πk₂, c + π + 2πk₃)` for proper ones,
//!
//! for whole `k`, intrinsic or extrinsic. (For intrinsic Tait-Bryan
//! `R_i(a) R_j(b) R_k(c)`: `R_i(π) R_j(π − b) R_k(π) = R_i(π) R_j(π) ·
//! R_j(−b) · R_k(π) = R_k(π) R_j(−b) R_k(π)⁻¹ = R_j(b)`, since two half
//! turns about perpendicular axes make the half turn about the third, and a
//! half turn about `k` reverses `j`. For proper `R_i(a) R_j(b) R_i(c)`:
//! `R_i(π) R_j(−b) R_i(π)⁻¹ = R_j(b)`. The extrinsic sequence `abc` with
//! `[a, b, c]` is the intrinsic `CBA` with `[c, b, a]`, and both forms
//! treat `a` and `c` alike.)
//!
//! At gimbal lock only one combination of the outer angles is determined:
//! `a + ρc` (mod 2π), with, for a Tait-Bryan sequence whose axes as written
//! are an even (`xyz`, `yzx`, `zxy`) or odd permutation `s = ±1`,
//! `ρ = s · sign(sin b)` intrinsic and `ρ = −s · sign(sin b)` extrinsic
//! (intrinsic: `R_j(±π/2) e_k = ±s e_i`, so `R_i(a) R_j(±π/2) R_k(c) =
//! R_i(a ± s c) R_j(±π/2)`), and for a proper sequence `ρ = sign(cos b)`
//! (`a + c` at `b = 0`, `a − c` at `b = π`). Intrinsic ZYX at pitch +90°:
//! `yaw − roll`.

// Every function here is `#[inline]`, so that it is compiled only where it
// is used: compiled into the crate as a whole, they changed how LLVM inlined
// other functions of the conversions' wasm build, which uses none of them,
// and made it 5 bytes bigger (gzip), against its size cap
// (tests/js/size.test.mjs).

use std::f64::consts::PI;

use crate::batch::BatchError;
use crate::error::Error;
use crate::euler::{EulerSequence, GIMBAL_LOCK_TOLERANCE};
use crate::kernels;

/// π − `PI`: `PI` plus this is π to about 1e-32, so that adding `k`
/// half turns does not drift by `k` times `PI`'s rounding.
const PI_LO: f64 = 1.2246467991473532e-16;

/// How far an angle is unwrapped: 2²² half turns (1.3e7 rad, 7.5e8°),
/// below which an f64 holds it to 2⁻³⁰ of a half turn (3e-9 rad).
const MOST_HALF_TURNS: f64 = 4_194_304.0;

/// What one step needs to know about the sequence and the unit.
#[derive(Clone, Copy)]
struct Track {
    proper: bool,
    /// `ρ`'s factor besides the middle angle's sign (see the module doc):
    /// `±1` for Tait-Bryan sequences, 1 for proper ones.
    parity: f64,
    /// A half turn in the unit (π or 180), and what `half` misses of it.
    half: f64,
    half_lo: f64,
    /// Radians per unit.
    to_radians: f64,
}

impl Track {
    #[inline]
    fn new(seq: EulerSequence, degrees: bool) -> Track {
        let [i, j, _] = seq.axes();
        // An even permutation goes x → y → z → x: j follows i.
        let even = (i + 1) % 3 == j;
        let s = if even { 1.0 } else { -1.0 };
        let parity = if seq.is_proper() {
            1.0
        } else if seq.is_intrinsic() {
            s
        } else {
            -s
        };
        let (half, half_lo, to_radians) = if degrees {
            (180.0, 0.0, PI / 180.0)
        } else {
            (PI, PI_LO, 1.0)
        };
        Track {
            proper: seq.is_proper(),
            parity,
            half,
            half_lo,
            to_radians,
        }
    }

    /// `v` plus the whole number of half turns `k`, odd where `odd`, that
    /// brings it closest to `p`; `v` itself where `k` is 0, and where the
    /// sum would reach [`MOST_HALF_TURNS`] half turns, where an f64 no
    /// longer holds the angle to 2⁻³⁰ of a half turn (next to a previous
    /// angle of 1e17 rad, 5 rad came out 2.76 rad off).
    #[inline]
    fn near(self, v: f64, p: f64, odd: bool) -> f64 {
        // In half turns, divided first so that nothing overflows.
        let t = p / self.half - v / self.half;
        let k = if odd {
            2.0 * ((t - 1.0) / 2.0).round_ties_even() + 1.0
        } else {
            2.0 * (t / 2.0).round_ties_even()
        };
        if k == 0.0 {
            return v;
        }
        let out = v + k * self.half + k * self.half_lo;
        if out.abs() < MOST_HALF_TURNS * self.half {
            out
        } else {
            v
        }
    }

    /// Whether the middle angle `b` is within [`GIMBAL_LOCK_TOLERANCE`] of
    /// gimbal lock: an odd multiple of π/2 (Tait-Bryan) or a multiple of π
    /// (proper). In half turns from the nearest lock, which is exact enough
    /// for any `b` with digits left for the band (|b| below about 1e8 rad),
    /// and a few ulps wider than the band: [`crate::to_euler`] decides on
    /// the distance before `b` is rounded, so at its −90° edge it flagged
    /// frames this test, 5e-17 narrower there, did not hold.
    #[inline]
    fn locked(self, b: f64) -> bool {
        let lock = if self.proper { 0.0 } else { 0.5 };
        let t = b / self.half - lock;
        (t - t.round_ties_even()).abs() * PI <= GIMBAL_LOCK_TOLERANCE * (1.0 + 1e-8)
    }

    /// `ρ` of the module doc at middle angle `b` (at gimbal lock): the sign
    /// of sin b (Tait-Bryan) or cos b (proper), times the parity factor;
    /// both are ±1 there, far from where the sign changes.
    #[inline]
    fn rho(self, b: f64) -> f64 {
        let (sin, cos) = kernels::sin_cos_f64(b * self.to_radians);
        let positive = if self.proper { cos > 0.0 } else { sin > 0.0 };
        if positive {
            self.parity
        } else {
            -self.parity
        }
    }

    /// The triple of `x`'s rotation closest to `p` (see [`nearest_euler`]).
    #[inline]
    fn step(self, x: [f64; 3], p: [f64; 3]) -> [f64; 3] {
        let [a, b, c] = x;
        if self.locked(b) {
            // a + ρc is what the rotation determines (the same for both
            // solutions, mod 2π): the third angle stays where it was, the
            // first takes the rest. Of the two solutions, the one whose
            // third angle is already nearer (within π/2) moves least, so
            // that off the lock itself the rotation moves least.
            let (same, other) = (self.near(c, p[2], false), self.near(c, p[2], true));
            let flip = (other - p[2]).abs() < (same - p[2]).abs();
            let moved = if flip { other } else { same } - p[2];
            let first = self.near(a, p[0], flip) + self.rho(b) * moved;
            let middle = if flip {
                self.near(-b, p[1], !self.proper)
            } else {
                self.near(b, p[1], false)
            };
            return [self.near(first, p[0], false), middle, p[2]];
        }
        let candidate = |flip: bool| {
            let middle = if flip {
                self.near(-b, p[1], !self.proper)
            } else {
                self.near(b, p[1], false)
            };
            let out = [self.near(a, p[0], flip), middle, self.near(c, p[2], flip)];
            let cost: f64 = out.iter().zip(&p).map(|(o, q)| (o - q) * (o - q)).sum();
            (out, cost)
        };
        let (same, cost) = candidate(false);
        let (other, other_cost) = candidate(true);
        if other_cost < cost {
            other
        } else {
            same
        }
    }
}

/// Euler angles `angles` (sequence `seq`, in sequence order, radians or,
/// where `degrees`, degrees) rewritten as the triple of the same rotation
/// closest to `previous`: the smallest sum of squared differences of the
/// three angles, among the triples the module doc lists (whole turns added
/// to each angle, and the other solution). Blender's
/// `Matrix.to_euler(order, euler_compat)` in rotkit's terms.
///
/// Where the middle angle is within [`GIMBAL_LOCK_TOLERANCE`] rad of gimbal
/// lock, only a combination of the outer angles is determined (see the
/// module doc): the third angle is `previous[2]`, exactly, and the first
/// takes the rest, starting from whichever of the two solutions has its
/// third angle nearer `previous[2]` (so that at most π/2 moves; the middle
/// angle, `b` or its other solution, is that solution's, the two within
/// 2e-7 rad of each other there). At the lock itself that is the same
/// rotation; at a distance δ ≤ 1e-7 rad from it, moving `t` from one outer
/// angle to the other turns the rotation by `2δ·|sin(t/2)|` ≤ √2·δ ≤
/// 1.5e-7 rad ([`crate::to_euler`]'s own rule, the third angle set to 0,
/// costs up to 2e-7).
/// Elsewhere the result is `angles`' rotation to rounding: each angle is
/// changed only by adding a whole number of half turns (π in two parts, so
/// many turns do not drift; 180 exactly in degrees), and left as it is,
/// bit for bit, where that number is 0. An angle is not moved to 2²² half
/// turns or beyond (1.3e7 rad, 7.5e8°: an f64 would hold it to less than
/// 2⁻³⁰ of a half turn), so a track past that restarts from its input's
/// angles.
///
/// # Errors
/// [`Error::NonFinite`] naming `angles` or `previous`.
///
/// # Examples
///
/// ```
/// use rotkit::euler_track::nearest_euler;
/// let zyx = "ZYX".parse().unwrap();
/// // Yaw 179° then −179°: 181° is 2° on, not 358° back.
/// let next = nearest_euler(zyx, [-179.0, 10.0, 20.0], [179.0, 10.0, 20.0], true).unwrap();
/// assert_eq!(next, [181.0, 10.0, 20.0]);
/// ```
#[inline]
pub fn nearest_euler(
    seq: EulerSequence,
    angles: [f64; 3],
    previous: [f64; 3],
    degrees: bool,
) -> Result<[f64; 3], Error> {
    for (param, values) in [("angles", angles), ("previous", previous)] {
        if values.iter().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { param });
        }
    }
    Ok(Track::new(seq, degrees).step(angles, previous))
}

/// Rewrites a track of Euler angles in place so that it is continuous (an
/// *Euler filter*): `angles` holds one triple per frame (sequence `seq`,
/// sequence order, radians or, where `degrees`, degrees), and each frame
/// after the first becomes [`nearest_euler`] of itself and the frame before
/// it as rewritten: the same rotation, in the triple closest to the
/// previous output frame (the smallest sum of squared differences; only
/// whole turns added and the other solution, see the module doc). The
/// first frame is kept as it is (canonical, if it came from
/// [`crate::to_euler`]), so the track continues from where it started (to
/// start on the other solution, rewrite the first frame before, with
/// [`nearest_euler`] against the triple you want it near); zero and one
/// frames are left as they are.
///
/// At gimbal lock (the middle angle within [`GIMBAL_LOCK_TOLERANCE`] rad of
/// ±π/2 for Tait-Bryan, of 0 or π for proper sequences, as
/// [`crate::to_euler`] flags it) the third angle is held at the previous
/// frame's value and the first takes what the rotation determines, so the
/// track does not jump to [`crate::to_euler`]'s third angle 0 there (see
/// [`nearest_euler`] for what that costs off the lock itself: at most
/// 1.5e-7 rad, below [`crate::to_euler`]'s own 2e-7).
///
/// To continue a track given in pieces, start each piece with the last
/// frame of the one before, as rewritten.
///
/// # Errors
/// Nothing is changed on error. [`Error::Length`] (with index
/// [`usize::MAX`]) where the length is not a multiple of 3;
/// [`Error::NonFinite`] naming `angles` at the first frame with a NaN or
/// infinite angle (its index: frame k is `angles[3k..3k + 3]`).
///
/// # Examples
///
/// ```
/// use rotkit::euler_track::unwrap_euler;
/// use rotkit::{from_euler, to_euler, EulerSequence};
/// let zxy: EulerSequence = "ZXY".parse().unwrap();
/// // A hip whose flexion X goes through 90°, sampled, converted frame by
/// // frame: the canonical angles flip to the other solution past 90°.
/// let path = [[19.0, 89.0, 10.0], [19.18, 100.06, 10.0]];
/// let mut track = Vec::new();
/// for p in path {
///     let r = from_euler(zxy, p.map(f64::to_radians)).unwrap();
///     track.extend(to_euler(r, zxy).angles.map(f64::to_degrees));
/// }
/// assert!((track[3] + 160.82).abs() < 1e-12 && (track[4] - 79.94).abs() < 1e-12);
/// unwrap_euler(zxy, &mut track, true).unwrap();
/// for (got, want) in track.iter().zip(path.iter().flatten()) {
///     assert!((got - want).abs() < 1e-12, "{got} vs {want}");
/// }
/// // A yaw passing 180° keeps going instead of jumping by 360°.
/// let mut yaw = [170.0, 0.0, 0.0, -175.0, 0.0, 0.0, -160.0, 0.0, 0.0];
/// unwrap_euler("ZYX".parse().unwrap(), &mut yaw, true).unwrap();
/// assert_eq!(yaw, [170.0, 0.0, 0.0, 185.0, 0.0, 0.0, 200.0, 0.0, 0.0]);
/// ```
#[inline]
pub fn unwrap_euler(seq: EulerSequence, angles: &mut [f64], degrees: bool) -> Result<(), BatchError> {
    if angles.len() % 3 != 0 {
        return Err(BatchError {
            index: usize::MAX,
            error: Error::Length {
                param: "angles",
                len: angles.len(),
                expected: 3,
                multiple: true,
            },
        });
    }
    if let Some(index) = angles
        .chunks_exact(3)
        .position(|f| f.iter().any(|x| !x.is_finite()))
    {
        return Err(BatchError {
            index,
            error: Error::NonFinite { param: "angles" },
        });
    }
    let track = Track::new(seq, degrees);
    let mut frames = angles.chunks_exact_mut(3);
    let Some(first) = frames.next() else {
        return Ok(());
    };
    let mut previous = [first[0], first[1], first[2]];
    for frame in frames {
        previous = track.step([frame[0], frame[1], frame[2]], previous);
        frame.copy_from_slice(&previous);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lock_band_and_rho() {
        let zyx: EulerSequence = "ZYX".parse().unwrap();
        let t = Track::new(zyx, true);
        assert!(t.locked(90.0) && t.locked(-90.0) && t.locked(270.0) && t.locked(90.000001));
        assert!(!t.locked(89.9999) && !t.locked(0.0) && !t.locked(180.0));
        // ZYX is odd and intrinsic: yaw − roll at +90°, yaw + roll at −90°.
        assert_eq!((t.rho(90.0), t.rho(-90.0), t.rho(450.0)), (-1.0, 1.0, -1.0));
        let zxz = Track::new("ZXZ".parse().unwrap(), false);
        assert!(zxz.locked(0.0) && zxz.locked(PI) && zxz.locked(-PI) && !zxz.locked(PI / 2.0));
        assert_eq!((zxz.rho(0.0), zxz.rho(PI), zxz.rho(2.0 * PI)), (1.0, -1.0, 1.0));
    }

    #[test]
    fn near_keeps_bits_and_never_overflows() {
        let t = Track::new("XYZ".parse().unwrap(), false);
        assert_eq!(t.near(0.1, 0.2, false).to_bits(), 0.1f64.to_bits());
        assert!(t.near(-1.7e308, 1.7e308, false).is_finite());
        assert!(t.near(1.7e308, -1.7e308, true).is_finite());
    }
}
