// alignVectors: the rotation that best aligns two sets of vectors
// (Wahba's problem, SciPy's `Rotation.align_vectors`), over the core's
// `align_vectors` (src/align.rs).

import { options, NO_OPTIONS, outArea, rotationParts, plainSlice } from '../arguments.js';
import { withBuffers } from '../buffers.js';
import { vectorsOf, weightsOf, unchanged, NO_WEIGHTS } from './lists.js';

/** @typedef {import('../rotkit_raw.js').AlignOptions} AlignOptions */
/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {readonly (Readonly<[number, number, number]> | Float64Array | Float32Array)[] | Float64Array | Float32Array} VectorsInput */

/**
 * What `alignVectors` found.
 * @typedef {object} Alignment
 * @property {Rotation} rotation The rotation `R` that best takes the `b` vectors to the `a` vectors (`aᵢ ≈ R bᵢ`).
 * @property {number} rssd The root *sum* of squared distances, `√(Σ wᵢ ‖aᵢ − R bᵢ‖²)` (the infinitely weighted
 *   pair left out). SciPy ≥ 1.11 `rssd`; before 1.11 SciPy called it `rmsd`, though it is not a mean.
 *   `Infinity` where it exceeds the largest number (vectors near 1e300 with weights of 1e100, say); the
 *   rotation is unaffected.
 * @property {import('../index.js').Matrix9 | null} sensitivity SciPy's sensitivity matrix, 9 numbers row-major (symmetric): the
 *   covariance of the rotation's error as a small rotation vector in frame A, per unit of observation variance.
 *   `null` for one pair, an infinite weight, or a rotation that is not unique (where SciPy raises or warns), and
 *   where an entry does not fit in an f64 (vectors around 1e-155 and shorter: it grows as the inverse of their
 *   lengths squared).
 * @property {boolean} unique Whether the data determine the rotation to f64 precision: false below SciPy's line
 *   for "not uniquely or poorly defined", `s₂ + s₃ < 1e-16 s₁` for the singular values of `B = Σ wᵢ aᵢ bᵢᵀ`
 *   (pairs within about 1e-8 of collinear). `rotation` is then still the best one for the data as given, to
 *   what they resolve, except for data collinear to rounding (`s₂ + s₃` under 2⁻⁹⁶ `s₁`): then it is the
 *   smallest of the best ones.
 */

/**
 * The rotation `R` that best aligns the vectors `b` to the vectors `a`:
 * it minimizes `Σ wᵢ ‖aᵢ − R bᵢ‖²` (Wahba's problem), so `aᵢ ≈ R bᵢ`.
 * SciPy's `Rotation.align_vectors(a, b, weights, return_sensitivity=True)`
 * (1.17), with its `rssd` (SciPy before 1.11: `rmsd`, the same number).
 *
 * `a` and `b` are arrays of 3-vectors, or Float64Arrays (Float32Arrays) of
 * 3 numbers per vector, with as many vectors each. The vectors' lengths
 * act as weights too (normalize them to weigh directions only); zero
 * vectors count for nothing. `opts.weights`: one per pair, each ≥ 0
 * (default 1); at most one may be `Infinity`: that pair is then matched
 * exactly in direction and the others fix the rotation about it.
 *
 * - One pair: `Rotation.fromUnitVectors(b[0], a[0])` (the smallest
 *   rotation), `rssd` the difference of their lengths (times √w).
 * - Otherwise Davenport's q-method, then Newton steps on the objective
 *   in double-double: within a few 1e-16 rad of the best rotation of the
 *   data as given (checked against an 80-digit SVD) where it is `unique`,
 *   and below that within about 2⁻¹⁰⁴ `s₁/(s₂ + s₃)` rad, what the data
 *   resolve (1e-11 rad for pairs 1e-10 apart). `B` is summed in
 *   double-double for that: the q-method alone, like an SVD of `B` formed
 *   in f64, lost ε/d² for pairs `d` apart (6e-9 rad at `d` = 1e-4, and
 *   any angle about their direction below `d` ≈ 3e-7). Where the data leave the
 *   rotation about one direction free (all pairs on one line, to
 *   rounding), `unique` is false and the rotation is the smallest of the
 *   best ones, deterministically (SciPy gives an SVD-dependent one and
 *   warns).
 *
 * Throws `TypeError` for an `a` or `b` that is not such a list, a vector
 * that is not 3 numbers, weights that are not numbers, or an unknown
 * option; `RangeError` for no pairs (naming `a`), `b` or `opts.weights`
 * of another length, non-finite components, a negative or NaN weight,
 * two infinite weights, all weights 0, or a zero vector where it must
 * give a direction (the single pair, or the infinitely weighted one).
 *
 * @example
 * // SciPy's example: b rotated onto a, with noise in two pairs.
 * const fit = alignVectors([[0, 1, 0], [0, 1, 1], [0, 1, 1]], [[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]]);
 * fit.rotation.toMatrix(); // → [0, 0, 1, 1, 0, 0, 0, 1, 0]
 * fit.rssd;                // → 0.1414 // √0.02
 * fit.sensitivity;         // → [0.2, 0, 0, 0, 1.5, 1, 0, 1, 1]
 * fit.unique;              // → true
 * @example
 * // The first pair matched exactly, the second fixing the roll about it.
 * alignVectors([[0, 0, 1], [1, 0, 0]], [[1, 0, 0], [0, 1, 0]], { weights: [Infinity, 1] }).rotation.toMatrix(); // → [0, 1, 0, 0, 0, 1, 1, 0, 0]
 * @param {VectorsInput} a
 * @param {VectorsInput} b
 * @param {AlignOptions} [opts]
 * @returns {Alignment}
 */
export function alignVectors(a, b, opts) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'AlignOptions');
  const { array: av, count: na } = vectorsOf(a, 'a');
  const { array: bv, count: nb } = vectorsOf(b, 'b');
  const { array: w, count: nw } = o.weights === undefined ? NO_WEIGHTS : weightsOf(o.weights, 'opts.weights');
  unchanged(av, 3 * na, 'a');
  unchanged(bv, 3 * nb, 'b');
  let status = 0;
  // One copy of each list into wasm memory, one raw call; the copies read
  // the typed arrays' real contents (not a `length` they claim).
  withBuffers(w === undefined ? [av, bv] : [av, bv, w], [3 * na, 3 * nb, nw], 0, undefined, undefined, 0, 'alignVectors',
    (buffers) => (status = buffers.align_vectors(na, nb, nw, w !== undefined)), 'a');
  const area = outArea();
  const rssd = area[4];
  const sensitivity = (status & 2) !== 0 ? /** @type {import('../index.js').Matrix9} */ (plainSlice(area, 5, 14)) : null;
  return { rotation: rotationParts.make(area[0], area[1], area[2], area[3]), rssd, sensitivity, unique: (status & 1) !== 0 };
}
