// mean: the chordal L2 mean of rotations (SciPy's `Rotation.mean`), over
// the core's `mean_of_quaternions` (src/mean.rs), for a `Rotations` set,
// an array of `Rotation`s or a Float64Array of quaternions.

import { ok, options, NO_OPTIONS, outArea, raise, raw, realLength, refusal, rotationParts, typedKind, typedSet, typedSubarray } from '../arguments.js';
import { CHUNK, chunks, notWhole, outsideWasm } from '../buffers.js';
import { weightsOf, unchanged, NO_WEIGHTS } from './lists.js';
import { rotationsParts, quaternionsOfList } from './rotations.js';

/** @typedef {import('../rotkit_raw.js').MeanOptions} MeanOptions */
/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {import('./rotations.js').Rotations} Rotations */

/**
 * The weighted chordal L2 mean of rotations (SciPy's `Rotation.mean`,
 * 1.17): the rotation `M` minimizing `Σ wᵢ ‖Aᵢ − M‖²` over their rotation
 * matrices `Aᵢ` (Frobenius norm), the unit eigenvector of the largest
 * eigenvalue of `Σ wᵢ qᵢ qᵢᵀ` (so each quaternion's sign does not
 * matter). The mean of two rotations is their slerp midpoint; of a tight
 * cluster, close to its centre.
 *
 * `rotations`: a `Rotations` set, an array of `Rotation`s, or a
 * Float64Array (Float32Array) of quaternions, 4 numbers each, any non-zero
 * finite norm (each is normalized), `[x, y, z, w]` or, with
 * `{ scalarFirst: true }` (only for these), `[w, x, y, z]`.
 * `opts.weights`: one per rotation, each finite and ≥ 0, not all 0
 * (default 1). A million rotations are one pass over their quaternions
 * (two at a time in SIMD lanes), streamed through a small reused wasm
 * buffer.
 *
 * Where the mean is not unique (the two largest eigenvalues equal, e.g.
 * two rotations π apart), the one nearest the identity is returned,
 * deterministically (SciPy: whichever eigenvector LAPACK gives).
 *
 * Throws `TypeError` for anything else as `rotations`, a non-Rotation
 * item, weights that are not numbers, or an option that does not apply;
 * `RangeError` for no rotations, a quaternion array whose length is not a
 * multiple of 4 or with a zero or non-finite quaternion, weights of
 * another length, a weight that is negative, NaN or infinite, or all
 * weights 0.
 *
 * @example
 * // SciPy's example: the identity and 1° about each axis.
 * const r = Rotations.fromEuler('zyx', new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]), { degrees: true });
 * mean(r).toEuler('zyx', { degrees: true }).angles; // → [0.24945696, 0.25054542, 0.24945696]
 * @example
 * // The mean of two rotations is their midpoint: 30° about z.
 * mean(new Float64Array([0, 0, 0, 1, 0, 0, Math.sin(Math.PI / 6), Math.cos(Math.PI / 6)])).toAxisAngle({ degrees: true }); // → { axis: [0, 0, 1], angle: 30 }
 * @overload
 * @param {Float64Array | Float32Array} rotations
 * @param {MeanOptions} [opts]
 * @returns {Rotation}
 */
/**
 * The mean of a `Rotations` or an array of `Rotation`s (`weights` only:
 * their quaternions have no component order to choose), or of any of
 * these where the type checker does not know which.
 * @overload
 * @param {Rotations | readonly Rotation[] | Float64Array | Float32Array} rotations
 * @param {Omit<MeanOptions, 'scalarFirst'>} [opts]
 * @returns {Rotation}
 */
/**
 * @param {Rotations | readonly Rotation[] | Float64Array | Float32Array} rotations
 * @param {MeanOptions} [opts]
 * @returns {Rotation}
 */
export function mean(rotations, opts) {
  return meanNamed(rotations, opts, 'rotations');
}

/**
 * `mean(rotations, opts)`, with the rotations named `name` in its refusals
 * of them: `Rotations.prototype.mean` passes `'this'`, the call having no
 * `rotations` argument.
 * @param {Rotations | readonly Rotation[] | Float64Array | Float32Array} rotations
 * @param {MeanOptions | undefined} opts @param {string} name
 * @returns {Rotation}
 */
export function meanNamed(rotations, opts, name) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'MeanOptions');
  /** @type {Float64Array | Float32Array} */
  let q;
  let n;
  let scalarFirst = false;
  const set = rotationsParts.quaternions(rotations);
  const kind = set === undefined ? typedKind(rotations) : undefined;
  if (set !== undefined || kind === undefined) {
    if (o.scalarFirst !== undefined) {
      throw raise('optionUnused', { param: 'opts', key: 'scalarFirst', why: 'rotations are not a Float64Array of quaternions' });
    }
  }
  if (set !== undefined) {
    q = set;
    n = q.length / 4;
  } else if (kind === 'Float64Array' || kind === 'Float32Array') {
    q = /** @type {Float64Array | Float32Array} */ (rotations);
    const len = realLength(q, 'rotations');
    if (len % 4 !== 0) throw notWhole('rotations', len, 4);
    n = len / 4;
    scalarFirst = o.scalarFirst === true;
  } else {
    q = quaternionsOfList(rotations, 'meanInput');
    n = q.length / 4;
  }
  const { array: w, count: nw } = o.weights === undefined ? NO_WEIGHTS : weightsOf(o.weights, 'opts.weights');
  unchanged(q, 4 * n, 'rotations');
  return meanOf(q, n, scalarFirst, w, nw, name);
}

/**
 * The mean of the `n` quaternions of `q` with the `nw` weights `w`: the
 * weights, then the quaternions with theirs, a chunk at a time through the
 * reused chunk buffers (no copy of the whole input: copying a million
 * quaternions into a fresh wasm buffer took longer than summing them).
 * @param {Float64Array | Float32Array} q @param {number} n @param {boolean} scalarFirst
 * @param {Float64Array | Float32Array | undefined} w @param {number} nw
 * @param {string} name the rotations' name in refusals (the core's is `rotations`)
 */
function meanOf(q, n, scalarFirst, w, nw, name) {
  const qs = outsideWasm(q);
  const ws = w === undefined ? undefined : outsideWasm(w);
  const b = chunks();
  const sums = raw.MeanSums.start(n, nw, ws !== undefined);
  // The counts' refusal: no rotations (named `name`), or weights of
  // another count (named `opts.weights`).
  if (sums === undefined) throw refusal('rotations', undefined, n === 0 ? name : undefined);
  try {
    const input = b.input();
    if (ws !== undefined) {
      for (let first = 0; first < nw; first += CHUNK) {
        const k = Math.min(CHUNK, nw - first);
        typedSet(input, typedSubarray(ws, first, first + k));
        ok(sums.weigh(b, k), 'rotations');
      }
      ok(sums.scale_weights(), 'rotations');
    }
    for (let first = 0; first < n; first += CHUNK) {
      const k = Math.min(CHUNK, n - first);
      typedSet(input, typedSubarray(qs, 4 * first, 4 * (first + k)));
      if (ws !== undefined) typedSet(input, typedSubarray(ws, first, first + k), 4 * k);
      if (sums.add(b, k) < 0) throw refusal('rotations', undefined, undefined, first);
    }
    ok(sums.mean(scalarFirst), 'rotations');
  } finally {
    sums.free();
  }
  const area = outArea();
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}
