//! The mean of rotations: SciPy's `Rotation.mean`, the chordal L2 mean.

use crate::eigen::symmetric_eigen;
use crate::error::Error;
use crate::lanes::{Lanes, Wide};
use crate::rotation::Rotation;

/// The weighted chordal L2 mean of `rotations` (SciPy's `Rotation.mean`):
/// the rotation `M` minimizing `Σ wᵢ ‖Aᵢ − M‖²` over the rotation matrices
/// `Aᵢ` (Frobenius norm; Hartley et al., "Rotation Averaging", 2013). It is
/// the unit eigenvector of the largest eigenvalue of `Σ wᵢ qᵢ qᵢᵀ` over the
/// unit quaternions `qᵢ`, so the sign of each quaternion does not matter.
/// `weights` default to 1; the result is canonical (`w > 0`).
///
/// The mean of two rotations is their slerp midpoint; of a tight cluster,
/// close to its centre. **When the mean is not unique** — the two largest
/// eigenvalues equal, e.g. two rotations π apart (orthogonal quaternions),
/// or four mutually orthogonal ones — every unit quaternion of that
/// eigenspace is a mean; rotkit returns, deterministically, the one nearest
/// the identity (the normalized projection of the identity quaternion on
/// the eigenspace; where that projection is shorter than 1e-4, that of the
/// first of the x, y, z axes that projects longest). Eigenvalues within 64
/// ulps of the largest count as equal. SciPy returns whichever vector
/// LAPACK's `eigh` gives there.
///
/// # Errors
/// [`Error::Empty`] naming `rotations`; [`Error::Length`] naming
/// `weights` when it does not have one weight per rotation;
/// [`Error::InvalidWeight`] for a weight that is negative, NaN or ±∞;
/// [`Error::ZeroWeights`] when every weight is 0 (SciPy returns an
/// arbitrary eigenvector of the zero matrix).
///
/// # Examples
///
/// ```
/// use rotkit::{from_euler, mean::mean, to_euler, EulerSequence};
/// // SciPy's example: the mean of the identity and 1° about each axis.
/// let zyx: EulerSequence = "zyx".parse().unwrap();
/// let d = 1f64.to_radians();
/// let r: Vec<_> = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [0.0, d, 0.0], [0.0, 0.0, d]]
///     .iter()
///     .map(|&angles| from_euler(zyx, angles).unwrap())
///     .collect();
/// let m = to_euler(mean(&r, None).unwrap(), zyx).angles.map(f64::to_degrees);
/// let want = [0.24945696, 0.25054542, 0.24945696];
/// assert!(m.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-8));
/// ```
pub fn mean(rotations: &[Rotation], weights: Option<&[f64]>) -> Result<Rotation, Error> {
    if rotations.is_empty() {
        return Err(Error::Empty { param: "rotations" });
    }
    let scale = weight_scale(rotations.len(), weights)?;
    let mut sums = Sums::default();
    for (i, r) in rotations.iter().enumerate() {
        let q = r.quat();
        let w = weights.map_or(1.0, |w| w[i] * scale);
        sums.add([q.x, q.y, q.z, q.w], w);
    }
    sums.mean()
}

/// [`mean`] of a flat list of quaternions, 4 numbers each, `[x, y, z, w]`
/// or with `scalar_first` `[w, x, y, z]`, of any non-zero finite norm (each
/// is normalized; its sign does not matter): one pass that accumulates the
/// 10 distinct sums of `Σ wᵢ qᵢqᵢᵀ / ‖qᵢ‖²`, without allocating, two
/// items at a time in wasm SIMD lanes (two scalar sets of sums elsewhere,
/// the same operations in the same order: every build gives the same
/// bits). Where every `‖qᵢ‖²` of a run of items is within 2⁻²⁷ of 1 (as
/// for any quaternion normalized in f64), `1/‖qᵢ‖²` is taken as
/// `2 − ‖qᵢ‖²`, within 2⁻⁵² of it (about what a division rounds): the
/// division per item was a fifth of the pass's time. Weights are scaled by
/// a power of two so that the sums cannot overflow. The sums are
/// compensated: each run's are added into the totals with Knuth's two-sum
/// (see `QuaternionSums`), so their rounding grows with a run's length, not
/// the list's, and what is left is the f64 eigensolve's, about ε over the
/// relative gap of the two largest eigenvalues.
///
/// # Errors
/// [`Error::Empty`] naming `q`; [`Error::Length`] naming `q` when its
/// length is not a multiple of 4, or `weights` when it does not have one
/// weight per quaternion; [`Error::NonFinite`] or [`Error::ZeroNorm`]
/// naming `q`; [`Error::InvalidWeight`] and [`Error::ZeroWeights`] naming
/// `weights`, as [`mean`].
///
/// # Examples
///
/// ```
/// use rotkit::mean::mean_of_quaternions;
/// // 90° about z, and the same rotation given as −q at twice the length.
/// let h = 0.5f64.sqrt();
/// let m = mean_of_quaternions(&[0.0, 0.0, h, h, 0.0, 0.0, -2.0 * h, -2.0 * h], false, None).unwrap();
/// let [x, y, z, w] = m.to_quaternion(false);
/// assert!(x == 0.0 && y == 0.0 && (z - h).abs() < 2e-16 && (w - h).abs() < 2e-16);
/// ```
pub fn mean_of_quaternions(
    q: &[f64],
    scalar_first: bool,
    weights: Option<&[f64]>,
) -> Result<Rotation, Error> {
    let n = quaternion_count(q.len(), weights.map(<[f64]>::len))?;
    let mut sums = QuaternionSums::new(weight_scale(n, weights)?);
    sums.add(q, weights)?;
    sums.mean(scalar_first)
}

/// The number of quaternions in `len` numbers, with `weights` weights
/// where given: the refusals of [`mean_of_quaternions`] that the lengths
/// alone decide, in its order.
pub(crate) fn quaternion_count(len: usize, weights: Option<usize>) -> Result<usize, Error> {
    if len == 0 {
        return Err(Error::Empty { param: "q" });
    }
    if len % 4 != 0 {
        return Err(Error::Length {
            param: "q",
            len,
            expected: 4,
            multiple: true,
        });
    }
    let n = len / 4;
    weights.map_or(Ok(n), |nw| one_weight_each(n, nw).map(|()| n))
}

/// The running sums of [`mean_of_quaternions`] over items given a run at
/// a time, for a caller that streams a long list through a small buffer
/// (the wasm façade, so that no copy of the whole list is made): runs of a
/// multiple of 2·[`RUN`] items, but the last, give the same bits as one
/// run (the façade's chunks of 4096 items are).
pub(crate) struct QuaternionSums {
    /// The sums of the pairs of items, in lanes: each run summed on its
    /// own, the runs' sums added with their rounding errors kept in
    /// `errors` (Knuth's two-sum), so that the error grows with a run's
    /// length, not the list's (uniform rotations, whose mean is as
    /// sensitive as it gets: 1e5 of them came 2.0e-12 rad from the
    /// eigenvector of the exact sums, 1e6 1.2e-11; now 6.1e-14, 1.3e-14,
    /// and up to 7.9e-14 for other seeds of 1e6: about ε over the relative
    /// eigengap, 1e-3 there, which the f64 eigensolve leaves).
    pairs: [[Wide; 10]; SETS],
    errors: [[Wide; 10]; SETS],
    /// The sums of the odd items out of runs.
    rest: [f64; 10],
    /// What the weights are multiplied by ([`scale_for`]).
    scale: f64,
}

/// Pairs of items summed between checks of their norms: a run with a
/// quaternion not of unit norm is summed again, carefully.
const RUN: usize = 1024;

/// How far from 1 a norm² may be for `2 − ‖q‖²` to stand for `1/‖q‖²`.
const NEAR_ONE: f64 = 1.0 / (1u64 << 27) as f64;

impl QuaternionSums {
    /// No items yet; weights will be multiplied by `scale`.
    pub(crate) fn new(scale: f64) -> QuaternionSums {
        QuaternionSums {
            pairs: [[Wide::splat(0.0); 10]; SETS],
            errors: [[Wide::splat(0.0); 10]; SETS],
            rest: [0.0; 10],
            scale,
        }
    }

    /// Adds the items of `q` (4 numbers each, in their given order) with
    /// `weights`, at least one per item, already checked
    /// ([`largest_weight`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] naming `q`.
    pub(crate) fn add(&mut self, q: &[f64], weights: Option<&[f64]>) -> Result<(), Error> {
        let scale = self.scale;
        for (r, run) in q.chunks(8 * RUN).enumerate() {
            let w = weights.map(|w| &w[2 * RUN * r..]);
            let mut sums = [[Wide::splat(0.0); 10]; SETS];
            if !near_unit_pairs(&mut sums, run, w, scale) {
                sums = [[Wide::splat(0.0); 10]; SETS];
                careful_pairs(&mut sums, run, w, scale)?;
            }
            for (s, run_sums) in sums.iter().enumerate() {
                for (e, &x) in run_sums.iter().enumerate() {
                    let total = self.pairs[s][e];
                    let t = total + x;
                    let v = t - total;
                    self.errors[s][e] += (total - (t - v)) + (x - v);
                    self.pairs[s][e] = t;
                }
            }
        }
        if let [a, b, c, d] = *q.chunks_exact(8).remainder() {
            let w = weights.map_or(1.0, |w| w[q.len() / 4 - 1] * scale);
            let (v, k) = item_factor([a, b, c, d], w)?;
            add_lanes(&mut self.rest, v, k);
        }
        Ok(())
    }

    /// The mean of the items so far, given `[x, y, z, w]` or, with
    /// `scalar_first`, `[w, x, y, z]`.
    ///
    /// # Errors
    /// None that [`mean_of_quaternions`] documents: with no items, or
    /// every weight 0, the result is arbitrary.
    pub(crate) fn mean(&self, scalar_first: bool) -> Result<Rotation, Error> {
        let mut raw = [0.0; 10];
        for (e, t) in raw.iter_mut().enumerate() {
            for (sums, errors) in self.pairs.iter().zip(&self.errors) {
                for lane in 0..Wide::LANES {
                    *t += sums[e].lane(lane) + errors[e].lane(lane);
                }
            }
            *t += self.rest[e];
        }
        // Summed in the layout given, then reordered to [x, y, z, w].
        let o = if scalar_first { [1, 2, 3, 0] } else { [0, 1, 2, 3] };
        let at = |i: usize, j: usize| raw[index10(o[i].min(o[j]), o[i].max(o[j]))];
        Sums(std::array::from_fn(|e| {
            let (i, j) = PAIRS[e];
            at(i, j)
        }))
        .mean()
    }
}

/// The (row, column) of each of the 10 sums, upper triangle row by row.
const PAIRS: [(usize, usize); 10] = [
    (0, 0),
    (0, 1),
    (0, 2),
    (0, 3),
    (1, 1),
    (1, 2),
    (1, 3),
    (2, 2),
    (2, 3),
    (3, 3),
];

/// The position of entry (i, j), i ≤ j, in [`PAIRS`].
fn index10(i: usize, j: usize) -> usize {
    [0, 4, 7, 9][i] + j - i
}

/// Sets of `Wide` sums per pair of items: 1 of 2 lanes, or 2 of 1.
const SETS: usize = 2 / Wide::LANES;

/// `f(c, weights)` for each pair of items `c` of `run` (the item in lane
/// `l` of set `s` is number `s·LANES + l` of the pair), weights times
/// `scale` in the same lanes, until `f` fails.
#[inline(always)]
fn each_pair<E>(
    run: &[f64],
    weights: Option<&[f64]>,
    scale: f64,
    mut f: impl FnMut(&[f64; 8], [Wide; SETS]) -> Result<(), E>,
) -> Result<(), E> {
    match weights {
        None => {
            for c in run.chunks_exact(8) {
                if let Ok(c) = <&[f64; 8]>::try_from(c) {
                    f(c, [Wide::splat(1.0); SETS])?;
                }
            }
        }
        Some(w) => {
            for (c, w) in run.chunks_exact(8).zip(w.chunks_exact(2)) {
                if let (Ok(c), Ok(w)) = (<&[f64; 8]>::try_from(c), <&[f64; 2]>::try_from(w)) {
                    f(c, pair_weights(w, scale))?;
                }
            }
        }
    }
    Ok(())
}

/// The weights of a pair of items times `scale`, in the lanes of
/// [`components`].
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn pair_weights(w: &[f64; 2], scale: f64) -> [Wide; SETS] {
    [w[0] * scale, w[1] * scale]
}

/// The same from one 128-bit load: lanes built from two scalars cost V8
/// a lane insert each.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn pair_weights(w: &[f64; 2], scale: f64) -> [Wide; SETS] {
    use crate::lanes::F64x2;
    use std::arch::wasm32::{v128, v128_load};
    // SAFETY: w is 2 f64 (16 bytes), and v128_load allows unaligned addresses.
    let w = F64x2(unsafe { v128_load(w.as_ptr().cast::<v128>()) });
    [w * Wide::splat(scale)]
}

/// Adds the pairs of `run` to `acc` with `2 − ‖q‖²` for `1/‖q‖²`, without
/// a branch per item; false (and `acc` to be discarded) if any norm² was
/// not within [`NEAR_ONE`] of 1, or NaN.
#[inline(never)]
fn near_unit_pairs(acc: &mut [[Wide; 10]; SETS], run: &[f64], weights: Option<&[f64]>, scale: f64) -> bool {
    let (mut lo, mut hi) = (Wide::splat(1.0), Wide::splat(1.0));
    let two = Wide::splat(2.0);
    let _ = each_pair::<()>(run, weights, scale, |c, w| {
        for (set, (sums, weight)) in acc.iter_mut().zip(w).enumerate() {
            let v = components(c, set);
            let n2 = norm2(v);
            lo = lo.pmin(n2);
            hi = hi.pmax(n2);
            add_lanes(sums, v, weight * (two - n2));
        }
        Ok(())
    });
    // A NaN norm² escapes `pmin` and `pmax` but makes every product NaN.
    let finite = acc.iter().all(|sums| Wide::all(sums[0].eq(sums[0])));
    let near = Wide::and(
        Wide::splat(1.0 - NEAR_ONE).le(lo),
        hi.le(Wide::splat(1.0 + NEAR_ONE)),
    );
    finite && Wide::all(near)
}

/// Adds the pairs of `run` to `acc` dividing by each norm², and those whose
/// norm² is out of range normalized one by one; the first refusal.
#[cold]
#[inline(never)]
fn careful_pairs(
    acc: &mut [[Wide; 10]; SETS],
    run: &[f64],
    weights: Option<&[f64]>,
    scale: f64,
) -> Result<(), Error> {
    each_pair(run, weights, scale, |c, w| {
        for (set, (sums, weight)) in acc.iter_mut().zip(w).enumerate() {
            let v = components(c, set);
            let n2 = norm2(v);
            let ok = Wide::and(Wide::splat(1e-290).le(n2), n2.le(Wide::splat(1e290)));
            if Wide::all(ok) {
                add_lanes(sums, v, weight / n2);
            } else {
                let fixed: [([f64; 4], f64); Wide::LANES] = lanes_or_error(|lane| {
                    item_factor([0, 1, 2, 3].map(|k| v[k].lane(lane)), weight.lane(lane))
                })?;
                let v = [0, 1, 2, 3].map(|k| Wide::from_fn(|lane| fixed[lane].0[k]));
                add_lanes(sums, v, Wide::from_fn(|lane| fixed[lane].1));
            }
        }
        Ok(())
    })
}

/// `‖v‖²` on lanes.
#[inline(always)]
fn norm2(v: [Wide; 4]) -> Wide {
    v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]
}

/// Component k of the items of `set` in the pair `c`, in lanes:
/// `c[4·(set·LANES + lane) + k]`.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn components(c: &[f64; 8], set: usize) -> [Wide; 4] {
    let item = 4 * set;
    [c[item], c[item + 1], c[item + 2], c[item + 3]]
}

/// The same from four 128-bit loads and shuffles (a transpose): building
/// lanes from eight scalar loads cost V8 a lane insert each.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn components(c: &[f64; 8], _set: usize) -> [Wide; 4] {
    use crate::lanes::F64x2;
    use std::arch::wasm32::{i64x2_shuffle, v128, v128_load};
    // SAFETY: c is 8 f64 (64 bytes); each load reads 16 of them in bounds,
    // and v128_load allows unaligned addresses.
    let load = |i: usize| -> v128 { unsafe { v128_load(c.as_ptr().add(i).cast::<v128>()) } };
    let (xy0, zw0, xy1, zw1) = (load(0), load(2), load(4), load(6));
    [
        F64x2(i64x2_shuffle::<0, 2>(xy0, xy1)),
        F64x2(i64x2_shuffle::<1, 3>(xy0, xy1)),
        F64x2(i64x2_shuffle::<0, 2>(zw0, zw1)),
        F64x2(i64x2_shuffle::<1, 3>(zw0, zw1)),
    ]
}

/// `[f(0), f(1), …]` over the lanes of `Wide`, or the first error.
#[inline(always)]
fn lanes_or_error<T: Copy + Default, const N: usize>(
    f: impl Fn(usize) -> Result<T, Error>,
) -> Result<[T; N], Error> {
    let mut out = [T::default(); N];
    for (lane, o) in out.iter_mut().enumerate() {
        *o = f(lane)?;
    }
    Ok(out)
}

/// An item as the sums take it, `(v, k)` adding `k·v vᵀ`: itself and
/// `w/‖q‖²` where the norm's square is in range (as the fast path), else
/// `q/‖q‖` and `w`; the refusal of a non-finite or zero quaternion.
#[cold]
#[inline(never)]
fn item_factor(q: [f64; 4], w: f64) -> Result<([f64; 4], f64), Error> {
    let n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (1e-290..=1e290).contains(&n2) {
        Ok((q, w / n2))
    } else {
        Ok((rescaled(q)?, w))
    }
}

/// `sums += k·v vᵀ` (the 10 distinct entries), on lanes.
#[inline(always)]
fn add_lanes<L: Lanes>(sums: &mut [L; 10], v: [L; 4], k: L) {
    let [a, b, c, d] = v;
    let (ka, kb, kc, kd) = (k * a, k * b, k * c, k * d);
    let products = [
        ka * a,
        ka * b,
        ka * c,
        ka * d,
        kb * b,
        kb * c,
        kb * d,
        kc * c,
        kc * d,
        kd * d,
    ];
    for (s, p) in sums.iter_mut().zip(products) {
        *s = *s + p;
    }
}

/// Checks `weights` (one per item, each finite and ≥ 0, not all 0) and
/// returns the power of two that brings the largest to [1, 2), so that the
/// sums cannot overflow (1 without weights).
fn weight_scale(n: usize, weights: Option<&[f64]>) -> Result<f64, Error> {
    let Some(w) = weights else { return Ok(1.0) };
    one_weight_each(n, w.len())?;
    scale_for(largest_weight(w)?)
}

/// The refusal of `nw` weights for `n` items, unless equal.
fn one_weight_each(n: usize, nw: usize) -> Result<(), Error> {
    if nw != n {
        return Err(Error::Length {
            param: "weights",
            len: nw,
            expected: n,
            multiple: false,
        });
    }
    Ok(())
}

/// The largest of `w`, each checked to be finite and ≥ 0 (any number of
/// them: a long list may be checked a run at a time), two at a time in
/// lanes without a branch per weight (a scalar `f64::max` loop took 8 ns a
/// weight in wasm).
///
/// # Errors
/// [`Error::InvalidWeight`] naming `weights`.
pub(crate) fn largest_weight(w: &[f64]) -> Result<f64, Error> {
    let (zero, top) = (Wide::splat(0.0), Wide::splat(f64::MAX));
    let mut max = zero;
    let mut ok = zero.eq(zero);
    for pair in w.chunks_exact(2) {
        if let Ok(pair) = <&[f64; 2]>::try_from(pair) {
            for x in pair_weights(pair, 1.0) {
                // NaN fails both comparisons.
                ok = Wide::and(ok, Wide::and(zero.le(x), x.le(top)));
                max = max.pmax(x);
            }
        }
    }
    for &x in w.chunks_exact(2).remainder() {
        ok = Wide::and(ok, Wide::and(zero.le(Wide::splat(x)), Wide::splat(x).le(top)));
        max = max.pmax(Wide::splat(x));
    }
    if !Wide::all(ok) {
        return Err(Error::InvalidWeight { param: "weights" });
    }
    Ok((0..Wide::LANES).fold(0.0, |m: f64, lane| m.max(max.lane(lane))))
}

/// The power of two that brings the largest weight `max` to [1, 2), or,
/// for a subnormal `max`, the largest power of two there is (2^1023, which
/// brings it to at least 2^-51; a scale beyond would overflow to ∞).
///
/// # Errors
/// [`Error::ZeroWeights`] naming `weights` where `max` is 0.
pub(crate) fn scale_for(max: f64) -> Result<f64, Error> {
    if max == 0.0 {
        return Err(Error::ZeroWeights { param: "weights" });
    }
    // 2^-e for max = f·2^e (e ≥ -1074); down to the subnormal 2^-1023 for
    // the largest max (e = 1023), in two factors.
    let e = max.log2().floor() as i32;
    let first = (-e).clamp(-1022, 1023);
    let rest = (-e - first).clamp(-1022, 0);
    Ok(pow2(first) * pow2(rest))
}

fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// The 10 distinct entries of `Σ wᵢ qᵢqᵢᵀ` (upper triangle, row by row),
/// in the components' given order.
#[derive(Default)]
struct Sums([f64; 10]);

impl Sums {
    /// Adds the unit quaternion `q` with weight `w`.
    fn add(&mut self, q: [f64; 4], w: f64) {
        add_lanes(&mut self.0, q, w);
    }

    /// The mean: the top eigenvector, ties broken toward the identity
    /// (the sums are of quaternions in `[x, y, z, w]` order).
    fn mean(self) -> Result<Rotation, Error> {
        let s = self.0;
        let k = [
            [s[0], s[1], s[2], s[3]],
            [s[1], s[4], s[5], s[6]],
            [s[2], s[5], s[7], s[8]],
            [s[3], s[6], s[8], s[9]],
        ];
        let eig = symmetric_eigen(k);
        let v = eig.top_vector(64.0 * f64::EPSILON * eig.values[0].abs());
        Rotation::from_quaternion(v, false)
    }
}

/// `q / ‖q‖` for a quaternion whose norm's square is out of range, or the
/// refusal of a non-finite or zero one.
#[cold]
#[inline(never)]
fn rescaled(q: [f64; 4]) -> Result<[f64; 4], Error> {
    if !q.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite { param: "q" });
    }
    let m = q.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if m == 0.0 {
        return Err(Error::ZeroNorm { param: "q" });
    }
    // Dividing by the largest component first keeps everything in range.
    let u = q.map(|c| c / m);
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3]).sqrt();
    Ok(u.map(|c| c / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` quaternions `[x, y, z, w]` near one rotation, normalized in f64
    /// (norm² within a few ε of 1), from a fixed sequence.
    fn cloud(n: usize) -> Vec<f64> {
        let mut s = 7u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        (0..n)
            .flat_map(|_| {
                let v = [
                    0.2 + 0.3 * next(),
                    -0.4 + 0.3 * next(),
                    0.1 + 0.3 * next(),
                    0.9 + 0.3 * next(),
                ];
                let m = v.iter().map(|c| c * c).sum::<f64>().sqrt();
                v.map(|c| c / m)
            })
            .collect()
    }

    fn streamed(q: &[f64], w: Option<&[f64]>, chunk: usize) -> Result<[f64; 4], Error> {
        let scale = w.map_or(Ok(1.0), |w| scale_for(largest_weight(w)?))?;
        let mut sums = QuaternionSums::new(scale);
        for (i, c) in q.chunks(4 * chunk).enumerate() {
            sums.add(c, w.map(|w| &w[i * chunk..]))?;
        }
        Ok(sums.mean(false)?.to_quaternion(false))
    }

    #[test]
    fn even_chunks_give_the_bits_of_one_call() {
        let mut q = cloud(3 * RUN + 5);
        // One item far from unit norm: its run is summed carefully.
        q[4 * 1500..4 * 1501].iter_mut().for_each(|c| *c *= 3.0);
        let w: Vec<f64> = (0..q.len() / 4).map(|i| 1.0 + (i % 7) as f64).collect();
        for weights in [None, Some(&w[..])] {
            let whole = mean_of_quaternions(&q, false, weights)
                .unwrap()
                .to_quaternion(false);
            for chunk in [2 * RUN, 4096, 6 * RUN] {
                assert_eq!(streamed(&q, weights, chunk), Ok(whole), "{chunk}");
            }
        }
    }

    #[test]
    fn two_minus_the_norm_squared_stands_for_its_inverse() {
        // The same items through the near-unit sums and the careful ones.
        let q = cloud(2 * RUN);
        let mut fast = [[Wide::splat(0.0); 10]; SETS];
        let mut careful = fast;
        assert!(near_unit_pairs(&mut fast, &q, None, 1.0));
        careful_pairs(&mut careful, &q, None, 1.0).unwrap();
        for (f, c) in fast.iter().flatten().zip(careful.iter().flatten()) {
            for lane in 0..Wide::LANES {
                let (f, c) = (f.lane(lane), c.lane(lane));
                assert!((f - c).abs() <= 1e-13 * c.abs().max(1.0), "{f} {c}");
            }
        }
        // A norm² just out of reach, or NaN, is left to the careful sums.
        for bad in [1.0 + 2.0 * NEAR_ONE, f64::NAN, f64::INFINITY, 0.0] {
            let mut q = q.clone();
            q[4 * 777 + 3] = bad;
            let mut acc = [[Wide::splat(0.0); 10]; SETS];
            assert!(!near_unit_pairs(&mut acc, &q, None, 1.0), "{bad}");
        }
    }

    #[test]
    fn a_refusal_deep_in_a_stream_names_q() {
        let mut q = cloud(5000);
        q[4 * 4321 + 1] = f64::NAN;
        assert_eq!(streamed(&q, None, 4096), Err(Error::NonFinite { param: "q" }));
        q[4 * 4321..4 * 4322].fill(0.0);
        assert_eq!(streamed(&q, None, 4096), Err(Error::ZeroNorm { param: "q" }));
    }
}
