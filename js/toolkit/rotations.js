// Rotation sets: `Rotations` holds n rotations as canonical unit
// quaternions in one Float64Array and does everything through the batch
// path (SciPy's `Rotation` holding many, three.js has no counterpart).

import { append, hasOwn, position, number, options, NO_OPTIONS, sequence, representations, representationNames, raise, instanceError, ownClass, INSPECT, INTERNAL, rotationParts, reading, typedSet, typedSubarray, realLength, typedKind, typeName } from '../arguments.js';
import { typedNumbers, convertChunks, withBuffers, notWhole } from '../buffers.js';
import { Rotation, composeRotations, applyRotations, randomQuaternions } from '../index.js';
import { meanNamed } from './mean.js';
import { numberList, arrayLength } from './lists.js';
import { unwrapped } from './tracks.js';

/** @typedef {import('../rotkit_raw.js').QuaternionOptions} QuaternionOptions */
/** @typedef {import('../rotkit_raw.js').AngleOptions} AngleOptions */
/** @typedef {import('../rotkit_raw.js').RotationsEulerOptions} RotationsEulerOptions */
/** @typedef {import('../rotkit_raw.js').MatrixOptions} MatrixOptions */
/** @typedef {import('../rotkit_raw.js').RandomOptions} RandomOptions */
/** @typedef {import('../rotkit_raw.js').EulerSequenceName} EulerSequenceName */
/** @typedef {import('../rotkit_raw.js').RepresentationName} RepresentationName */

/**
 * What the toolkit's other modules need of a `Rotations`, whose quaternions
 * are private to its class (filled in by its static block):
 * `quaternions(s)` is set `s`'s canonical quaternions (not a copy: never
 * write to them), or undefined when `s` is not a set; `make(q)` is a new
 * set holding `q` (canonical unit quaternions, not copied).
 * @type {{ quaternions: (s: unknown) => Float64Array | undefined, make: (q: Float64Array) => Rotations }}
 */
export const rotationsParts = /** @type {any} */ ({});

/** The largest set: 2^24 rotations (the batch API's largest `Batch`). */
const MAX_LENGTH = 2 ** 24;

/** The code of representation `name` (src/wasm/tables.rs). @param {RepresentationName} name */
function code(name) {
  representations();
  return position(/** @type {string[]} */ (representationNames), name);
}

/**
 * Converts `n` items of `array` from `from` to `to` through the batch path,
 * refusals naming `param` and the item.
 * @param {Float64Array | Float32Array} array @param {number} n
 * @param {RepresentationName} from @param {RepresentationName} to
 * @param {{ seq?: number, degrees?: boolean, scalarFirst?: boolean, orthonormalize?: boolean }} how
 * @param {string} param @param {Uint8Array} [lock]
 */
function batch(array, n, from, to, how, param, lock) {
  // Only the keys the caller wrote: one it left out must not be read from
  // a page's Object.prototype.
  const own = (/** @type {string} */ key) => hasOwn.call(how, key);
  const seq = own('seq') ? (how.seq ?? 0) : 0;
  const c = {
    from: code(from),
    fromSeq: from === 'euler' ? seq : 0,
    to: code(to),
    toSeq: to === 'euler' ? seq : 0,
    degrees: own('degrees') && how.degrees === true,
    scalarFirst: own('scalarFirst') && how.scalarFirst === true,
    orthonormalize: own('orthonormalize') && how.orthonormalize === true,
    invalid: false,
  };
  return convertChunks(array, n, c, undefined, lock, param);
}

/**
 * Swaps each quaternion of `q` between `[w, x, y, z]` and `[x, y, z, w]`
 * order in place (`toFirst`: scalar last to scalar first).
 * @param {Float64Array} q @param {boolean} toFirst
 */
function reorder(q, toFirst) {
  for (let i = 0; i < q.length; i += 4) {
    const a = q[i], b = q[i + 1], c = q[i + 2], d = q[i + 3];
    if (toFirst) {
      q[i] = d; q[i + 1] = a; q[i + 2] = b; q[i + 3] = c;
    } else {
      q[i] = b; q[i + 1] = c; q[i + 2] = d; q[i + 3] = a;
    }
  }
  return q;
}

/**
 * `input` as a Float64Array or Float32Array of whole items of `stride`
 * numbers, at most a set's 2^24, and its item count.
 * @param {unknown} input @param {number} stride @param {string} param
 * @returns {{ array: Float64Array | Float32Array, count: number }}
 */
function items(input, stride, param) {
  const { array, length: len } = typedNumbers(input, param);
  if (len % stride !== 0) throw notWhole(param, len, stride);
  if (len / stride > MAX_LENGTH) throw raise('setSize', { param, got: len / stride, max: MAX_LENGTH });
  return { array, count: len / stride };
}

/**
 * A set of rotations: n rotations held as canonical unit quaternions
 * `[x, y, z, w]` in one Float64Array, built, converted and combined
 * through the batch path (so as fast as `convert` and `composeRotations`),
 * with SciPy's semantics for a `Rotation` holding many. Immutable: every
 * method returns a new set or new arrays. Zero rotations are allowed, and
 * at most 2^24 (16,777,216): a set built past that is a RangeError.
 *
 * Conventions are those of `Rotation`: active, right-handed; quaternions
 * `[x, y, z, w]` unless `{ scalarFirst: true }`; matrices for column
 * vectors, 9 numbers row-major each; Euler angles in sequence order.
 *
 * @example
 * const r = Rotations.fromEuler('ZYX', new Float64Array([90, 0, 0, 0, 90, 0]), { degrees: true });
 * r.length;                     // → 2
 * r.at(0).toQuaternion();       // → [0, 0, 0.7071, 0.7071]
 * r.inverse().multiply(r).magnitude(); // → new Float64Array([0, 0])
 */
export class Rotations {
  /** The canonical unit quaternions, 4 numbers each. @type {Float64Array} */
  #q;

  /**
   * Not public: use `Rotations.fromQuaternions`, `fromEuler`, … or `of`.
   * @param {symbol} token @param {Float64Array} q
   * @private
   */
  constructor(token, q) {
    if (token !== INTERNAL) throw raise('noSetConstructor', {});
    this.#q = q;
  }

  static {
    ownClass(this);
    rotationsParts.quaternions = (s) => (typeof s === 'object' && s !== null && #q in s ? s.#q : undefined);
    rotationsParts.make = (q) => new Rotations(INTERNAL, q);
  }

  /** The quaternions of set `s`, checking that it is one (else an error saying `cls` was wanted). @param {unknown} s @param {string} param @param {string} [cls] */
  static #quaternions(s, param, cls = 'Rotations') {
    if (typeof s !== 'object' || s === null || !(#q in s)) throw instanceError(s, param, cls);
    return /** @type {Rotations} */ (s).#q;
  }

  /**
   * From quaternions, 4 numbers each (`[x, y, z, w]`, or `[w, x, y, z]`
   * with `{ scalarFirst: true }`), each normalized as
   * `Rotation.fromQuaternion` does.
   *
   * Throws `TypeError` unless `q` is a Float64Array or Float32Array,
   * `RangeError` for a length that is not a multiple of 4 or a zero or
   * non-finite item (naming it: `q item 3: …`).
   *
   * @example Rotations.fromQuaternions(new Float64Array([0, 0, 0, 2, 1, 0, 0, 0])).length // → 2
   * @param {Float64Array | Float32Array} q
   * @param {QuaternionOptions} [opts]
   * @returns {Rotations}
   */
  static fromQuaternions(q, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'QuaternionOptions');
    const { array, count: n } = items(q, 4, 'q');
    const result = batch(array, n, 'quaternion', 'quaternion', { scalarFirst: o.scalarFirst }, 'q');
    return new Rotations(INTERNAL, o.scalarFirst === true ? reorder(result, false) : result);
  }

  /**
   * From Euler angles in sequence `seq` (see `Rotation.fromEuler`), 3
   * numbers each, in sequence order.
   *
   * Throws as `Rotation.fromEuler` does, and `RangeError` for a length
   * that is not a multiple of 3; an item's refusal names it.
   *
   * @example Rotations.fromEuler('xyz', new Float64Array([0, 0, 90]), { degrees: true }).at(0).toQuaternion() // → [0, 0, 0.7071, 0.7071]
   * @param {EulerSequenceName} seq
   * @param {Float64Array | Float32Array} angles
   * @param {AngleOptions} [opts]
   * @returns {Rotations}
   */
  static fromEuler(seq, angles, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const s = sequence(seq, 'seq');
    const { array, count: n } = items(angles, 3, 'angles');
    return new Rotations(INTERNAL, batch(array, n, 'euler', 'quaternion', { seq: s, degrees: o.degrees }, 'angles'));
  }

  /**
   * From rotation matrices, 9 numbers each (row-major, for column
   * vectors), checked as `Rotation.fromMatrix` checks them
   * (`{ orthonormalize: true }` takes the nearest rotation of each).
   *
   * Throws `TypeError` unless `m` is a Float64Array or Float32Array,
   * `RangeError` for a length that is not a multiple of 9 or a matrix
   * `Rotation.fromMatrix` refuses (naming it: `m item 1: …`).
   *
   * @example
   * Rotations.fromMatrices(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1])).at(0).magnitude() // → 0
   * Rotations.fromMatrices(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 0, 0, 2, 0, 0, 0, 2])) // → throws RangeError: m item 1: m: not a rotation
   * Rotations.fromMatrices(new Float64Array([2, 0, 0, 0, 2, 0, 0, 0, 2]), { orthonormalize: true }).toQuaternions() // → new Float64Array([0, 0, 0, 1])
   * @param {Float64Array | Float32Array} m
   * @param {MatrixOptions} [opts]
   * @returns {Rotations}
   */
  static fromMatrices(m, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'MatrixOptions');
    const { array, count: n } = items(m, 9, 'm');
    return new Rotations(INTERNAL, batch(array, n, 'matrix', 'quaternion', { orthonormalize: o.orthonormalize }, 'm'));
  }

  /**
   * From axis-angle pairs, 4 numbers each (the axis, any non-zero length,
   * then the angle, any finite one), as `Rotation.fromAxisAngle` reads
   * them (a zero axis only with a turn by nothing).
   *
   * Throws `TypeError` unless `axisAngles` is a Float64Array or
   * Float32Array, `RangeError` for a length that is not a multiple of 4, a
   * non-finite number or a zero axis with any other angle (naming the
   * item: `axisAngles item 1: …`).
   *
   * @example
   * Rotations.fromAxisAngles(new Float64Array([0, 0, 1, 180]), { degrees: true }).at(0).toQuaternion() // → [0, 0, 1, 0]
   * Rotations.fromAxisAngles(new Float64Array([0, 0, 1, 90, 0, 0, 0, 90]), { degrees: true }) // → throws RangeError: axisAngles item 1: axis: the axis is zero
   * @param {Float64Array | Float32Array} axisAngles
   * @param {AngleOptions} [opts]
   * @returns {Rotations}
   */
  static fromAxisAngles(axisAngles, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const { array, count: n } = items(axisAngles, 4, 'axisAngles');
    return new Rotations(INTERNAL, batch(array, n, 'axisAngle', 'quaternion', { degrees: o.degrees }, 'axisAngles'));
  }

  /**
   * From rotation vectors (axis × angle), 3 numbers each, as
   * `Rotation.fromRotationVector` reads them (any finite length).
   *
   * Throws `TypeError` unless `v` is a Float64Array or Float32Array,
   * `RangeError` for a length that is not a multiple of 3 or a non-finite
   * vector (naming the item: `v item 1: …`).
   *
   * @example
   * Rotations.fromRotationVectors(new Float64Array([0, 0, Math.PI / 2])).at(0).magnitude() // → 1.5707963 // π/2
   * Rotations.fromRotationVectors(new Float64Array([0, 0, 1, NaN, 0, 0])) // → throws RangeError: v item 1: v: every component must be finite
   * @param {Float64Array | Float32Array} v
   * @param {AngleOptions} [opts]
   * @returns {Rotations}
   */
  static fromRotationVectors(v, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const { array, count: n } = items(v, 3, 'v');
    return new Rotations(INTERNAL, batch(array, n, 'rotationVector', 'quaternion', { degrees: o.degrees }, 'v'));
  }

  /**
   * The set of the given `Rotation`s, in order.
   *
   * Throws `TypeError` naming the first argument that is not a live
   * `Rotation` (`rotations[2]`).
   *
   * @example Rotations.of(Rotation.identity(), Rotation.fromEuler('ZYX', [1, 0, 0])).length // → 2
   * @param {...Rotation} rotations
   * @returns {Rotations}
   */
  static of(...rotations) {
    return Rotations.fromRotations(rotations);
  }

  /**
   * The set of an array of `Rotation`s, read once each, in order.
   *
   * Throws `TypeError` for anything but an array, or naming the first item
   * that is not a live `Rotation` of this entry (`rotations[1]`; a
   * `rotkit` one is not).
   *
   * @example
   * Rotations.fromRotations([Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1)]).magnitude() // → new Float64Array([0, 1])
   * const gone = Rotation.identity();
   * gone.free();
   * Rotations.fromRotations([Rotation.identity(), gone]) // → throws TypeError: rotations[1]: this Rotation was freed
   * @param {readonly Rotation[]} rotations
   * @returns {Rotations}
   */
  static fromRotations(rotations) {
    return new Rotations(INTERNAL, quaternionsOfList(rotations, 'rotationList'));
  }

  /**
   * `n` identity rotations, `n` a whole number from 0 to 2^24
   * (`TypeError` for a non-number, `RangeError` for any other).
   * @example Rotations.identity(3).magnitude() // → new Float64Array([0, 0, 0])
   * @example Rotations.identity(-1) // → throws RangeError: n must be a whole number from 0 to 16777216
   * @param {number} n
   * @returns {Rotations}
   */
  static identity(n) {
    const q = new Float64Array(4 * count(n, 'n'));
    for (let i = 3; i < q.length; i += 4) q[i] = 1;
    return new Rotations(INTERNAL, q);
  }

  /**
   * `n` uniform random rotations: those of `randomQuaternions(n, opts)`
   * (reproducible with `{ seed }`, a whole number from 0 to 2^53 − 1).
   *
   * Throws `TypeError` for a non-number `n` or seed, `RangeError` for an
   * `n` that is not a whole number from 0 to 2^24 or a seed out of range.
   *
   * @example
   * Rotations.random(1000, { seed: 1 }).length // → 1000
   * Rotations.random(2, { seed: 1 }).at(0).equals(Rotation.random({ seed: 1 })) // → true
   * Rotations.random(1.5) // → throws RangeError: n must be a whole number
   * @param {number} n
   * @param {RandomOptions} [opts]
   * @returns {Rotations}
   */
  static random(n, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'RandomOptions');
    return new Rotations(INTERNAL, randomQuaternions(n, o.seed === undefined ? undefined : { seed: o.seed }));
  }

  /** How many rotations the set holds. */
  get length() {
    return Rotations.#quaternions(this, 'this').length / 4;
  }

  /**
   * Rotation `index` (negative counts from the end, as `Array.prototype.at`).
   *
   * Throws `TypeError` for a non-number, `RangeError` for an index outside
   * the set or not whole.
   *
   * @example
   * const r = Rotations.fromRotationVectors(new Float64Array([0, 0, 1, 0, 0, 2]));
   * r.at(-1).toRotationVector() // → [0, 0, 2]
   * r.at(2)                     // → throws RangeError: index: 2 is not an index of these 2 rotations
   * @param {number} index
   * @returns {Rotation}
   */
  at(index) {
    const q = Rotations.#quaternions(this, 'this');
    const n = q.length / 4;
    const i = number(index, 'index');
    if (!Number.isInteger(i) || i < -n || i >= n) throw notIndex('index', i, n);
    const at = 4 * (i < 0 ? i + n : i);
    return rotationParts.make(q[at], q[at + 1], q[at + 2], q[at + 3]);
  }

  /**
   * The rotations from `start` up to, not including, `end`, as a new set,
   * with `Array.prototype.slice`'s reading of numbers: negative counts
   * from the end, fractions are truncated, NaN is 0, bounds beyond the
   * ends are clamped. A bound that is not a number (`null`, `'1'`) is a
   * `TypeError`, as everywhere in rotkit.
   * @example Rotations.identity(5).slice(-2).length // → 2
   * @param {number} [start]
   * @param {number} [end]
   * @returns {Rotations}
   */
  slice(start, end) {
    const q = Rotations.#quaternions(this, 'this');
    const n = q.length / 4;
    /** @param {number | undefined} v @param {number} fallback @param {string} param */
    const bound = (v, fallback, param) => {
      if (v === undefined) return fallback;
      // ToIntegerOrInfinity, as Array.prototype.slice reads its bounds.
      const x = Math.trunc(number(v, param)) || 0;
      return x < 0 ? Math.max(0, x + n) : Math.min(x, n);
    };
    const from = bound(start, 0, 'start');
    const to = Math.max(from, bound(end, n, 'end'));
    return new Rotations(INTERNAL, new Float64Array(typedSubarray(q, 4 * from, 4 * to)));
  }

  /**
   * This set followed by the given sets and rotations, as a new set.
   *
   * Throws `TypeError` naming the first argument that is not a
   * `Rotations` or a live `Rotation` of this entry (`others[0]`; an array
   * of rotations is neither: spread it), `RangeError` where the result
   * would hold more than 2^24 rotations.
   *
   * @example
   * Rotations.identity(2).concat(Rotations.identity(1), Rotation.identity()).length // → 4
   * const gone = Rotation.identity();
   * gone.free();
   * Rotations.identity(2).concat(Rotations.identity(1), gone) // → throws TypeError: others[1]: this Rotation was freed
   * @param {...(Rotations | Rotation)} others
   * @returns {Rotations}
   */
  concat(...others) {
    const parts = [Rotations.#quaternions(this, 'this')];
    let total = parts[0].length;
    // By index: forEach and reduce may have been replaced by the page.
    for (let i = 0; i < others.length; i++) {
      const s = others[i], param = `others[${i}]`;
      let part;
      if (isRotation(s, param)) {
        part = new Float64Array(4);
        rotationParts.write(s, param, part, 0);
      } else {
        part = Rotations.#quaternions(s, param, 'Rotations or Rotation');
      }
      append(parts, part);
      total += part.length;
    }
    if (total > 4 * MAX_LENGTH) throw raise('setSize', { param: 'others', got: total / 4, max: MAX_LENGTH });
    const q = new Float64Array(total);
    let at = 0;
    for (let i = 0; i < parts.length; i++) {
      typedSet(q, parts[i], at);
      at += parts[i].length;
    }
    return new Rotations(INTERNAL, q);
  }

  /** The rotations in order, as `Rotation`s. @returns {IterableIterator<Rotation>} */
  *[Symbol.iterator]() {
    const q = Rotations.#quaternions(this, 'this');
    for (let i = 0; i < q.length; i += 4) yield rotationParts.make(q[i], q[i + 1], q[i + 2], q[i + 3]);
  }

  /**
   * The inverse of each rotation.
   * @example Rotations.fromEuler('ZYX', new Float64Array([1, 0, 0])).inverse().toRotationVectors() // → new Float64Array([0, 0, -1])
   * @returns {Rotations}
   */
  inverse() {
    const q = Rotations.#quaternions(this, 'this');
    const n = q.length / 4;
    return new Rotations(INTERNAL, withBuffers([q], [q.length], q.length, undefined, undefined, 0, 'inverse', (b) => b.invert_rotations(n, false), 'this'));
  }

  /**
   * The products `this[i] · other[i]` (`other` applied first), as a new
   * set. Broadcasts as SciPy does: a set of one rotation (or a
   * `Rotation`) pairs with every rotation of the other side, zero rotations
   * included; otherwise both sides must hold as many.
   *
   * Throws `TypeError` unless `other` is a `Rotations` or `Rotation`,
   * `RangeError` for counts that differ and neither is 1.
   *
   * @example Rotations.identity(3).multiply(Rotation.fromEuler('ZYX', [1, 0, 0])).length // → 3
   * @param {Rotations | Rotation} other
   * @returns {Rotations}
   */
  multiply(other) {
    const a = Rotations.#quaternions(this, 'this');
    let b;
    if (isRotation(other, 'other')) {
      b = new Float64Array(4);
      rotationParts.write(other, 'other', b, 0);
    } else {
      b = Rotations.#quaternions(other, 'other', 'Rotations or Rotation');
    }
    pairs(b.length / 4, a.length / 4, 'other', 'rotations');
    return new Rotations(INTERNAL, composeRotations(a, b));
  }

  /**
   * Rotates vectors (3 numbers each): rotation i turns vector i; one
   * rotation turns every vector, and every rotation turns a single vector
   * (SciPy's broadcasting). Returns a new Float64Array.
   *
   * Throws `TypeError` unless `vectors` is a Float64Array or Float32Array
   * (or an array of 3 numbers), `RangeError` for counts that differ and
   * neither is 1, or a non-finite vector (naming it).
   *
   * @example Rotations.fromEuler('ZYX', new Float64Array([Math.PI / 2, 0, 0])).apply(new Float64Array([1, 0, 0])) // → new Float64Array([0, 1, 0])
   * @param {Float64Array | Float32Array | readonly [number, number, number]} vectors
   * @returns {Float64Array}
   */
  apply(vectors) {
    const q = Rotations.#quaternions(this, 'this');
    const n = q.length / 4;
    const given = reading('vectors', () => (Array.isArray(vectors) ? numberList(vectors, 'vectors') : vectors));
    const kind = typedKind(given);
    if (kind !== 'Float64Array' && kind !== 'Float32Array') throw raise('typedArray', { param: 'vectors', got: typeName(vectors) });
    let v = /** @type {Float64Array | Float32Array} */ (given);
    const len = realLength(v, 'vectors');
    if (len % 3 !== 0) throw notWhole('vectors', len, 3);
    pairs(len / 3, n, 'vectors', 'vectors');
    if (len === 3 && n !== 1) {
      // Every rotation turns the one vector, read by index: a typed array's
      // elements run no code, where its subarray() would call its species.
      const x = v[0], y = v[1], z = v[2];
      const tiled = new Float64Array(3 * n);
      for (let i = 0; i < tiled.length; i += 3) {
        tiled[i] = x;
        tiled[i + 1] = y;
        tiled[i + 2] = z;
      }
      v = tiled;
    }
    return applyRotations(q, v);
  }

  /**
   * Each rotation's angle, in [0, π] radians (degrees with
   * `{ degrees: true }`), exact for tiny angles.
   * @example Rotations.fromRotationVectors(new Float64Array([0, 0, 1e-12])).magnitude() // → new Float64Array([1e-12])
   * @param {AngleOptions} [opts]
   * @returns {Float64Array}
   */
  magnitude(opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const q = Rotations.#quaternions(this, 'this');
    const n = q.length / 4;
    return withBuffers([q], [q.length], n, undefined, undefined, 0, 'magnitude', (b) => b.rotation_magnitudes(n, false, o.degrees === true), 'this');
  }

  /**
   * The weighted chordal mean of the set's rotations: `mean(this, opts)`
   * (SciPy's `Rotation.mean`), one pass over its quaternions.
   * @example Rotations.fromRotationVectors(new Float64Array([0, 0, 0.2, 0, 0, 0.4])).mean().toRotationVector() // → [0, 0, 0.3]
   * @param {Omit<import('../rotkit_raw.js').MeanOptions, 'scalarFirst'>} [opts] `weights`
   * @returns {Rotation}
   */
  mean(opts) {
    Rotations.#quaternions(this, 'this');
    return meanNamed(this, opts, 'this');
  }

  /**
   * The quaternions, 4 numbers each, canonical: `[x, y, z, w]` or, with
   * `{ scalarFirst: true }`, `[w, x, y, z]`. A new Float64Array.
   * @example Rotations.fromQuaternions(new Float64Array([0, 0, 0, -2, 0, 1, 0, 1])).toQuaternions({ scalarFirst: true }) // → new Float64Array([1, 0, 0, 0, 0.7071068, 0, 0.7071068, 0])
   * @param {QuaternionOptions} [opts]
   * @returns {Float64Array}
   */
  toQuaternions(opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'QuaternionOptions');
    const q = new Float64Array(Rotations.#quaternions(this, 'this'));
    return o.scalarFirst === true ? reorder(q, true) : q;
  }

  /**
   * Euler angles in sequence `seq`, 3 numbers each, with the ranges and
   * gimbal-lock rule of `Rotation.toEuler`; `gimbalLock[i]` is 1 where
   * rotation i is within 1e-7 rad of the lock (its third angle then 0).
   * With `{ continuous: true }` the set is read as a motion track and the
   * angles are unwrapped along it (`unwrapEuler` of them: the first
   * rotation's canonical angles, then each rotation's triple closest to the
   * one before, outer angles running on past ±180°, a Tait-Bryan middle
   * angle past ±90°, and at gimbal lock, where `gimbalLock` is still 1, the
   * third angle held instead of set to 0).
   * @example Rotations.identity(2).toEuler('ZYX') // → { angles: new Float64Array([0, 0, 0, 0, 0, 0]), gimbalLock: new Uint8Array([0, 0]) }
   * @example Rotations.fromEuler('ZYX', new Float64Array([170, 0, 0, 190, 0, 0]), { degrees: true }).toEuler('ZYX', { degrees: true, continuous: true }).angles // → new Float64Array([170, 0, 0, 190, 0, 0])
   * @param {EulerSequenceName} seq
   * @param {RotationsEulerOptions} [opts]
   * @returns {{ angles: Float64Array, gimbalLock: Uint8Array }}
   */
  toEuler(seq, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'RotationsEulerOptions');
    const s = sequence(seq, 'seq');
    const q = Rotations.#quaternions(this, 'this');
    const gimbalLock = new Uint8Array(q.length / 4);
    const degrees = o.degrees === true;
    const angles = batch(q, q.length / 4, 'quaternion', 'euler', { seq: s, degrees }, 'this', gimbalLock);
    return { angles: o.continuous === true ? unwrapped(s, angles, angles.length, degrees, angles) : angles, gimbalLock };
  }

  /**
   * Rotation matrices, 9 numbers each (row-major, for column vectors), in
   * a new Float64Array.
   * @example Rotations.fromEuler('ZYX', new Float64Array([90, 0, 0]), { degrees: true }).toMatrices() // → new Float64Array([0, -1, 0, 1, 0, 0, 0, 0, 1])
   * @returns {Float64Array}
   */
  toMatrices() {
    const q = Rotations.#quaternions(this, 'this');
    return batch(q, q.length / 4, 'quaternion', 'matrix', {}, 'this');
  }

  /**
   * Axis-angle pairs, 4 numbers each: the unit axis, then the angle in
   * [0, π] ([0, 180] with `{ degrees: true }`; see `Rotation.toAxisAngle`),
   * in a new Float64Array.
   * @example Rotations.fromEuler('ZYX', new Float64Array([-90, 0, 0, 0, 0, 0]), { degrees: true }).toAxisAngles({ degrees: true }) // → new Float64Array([0, 0, -1, 90, 1, 0, 0, 0])
   * @param {AngleOptions} [opts]
   * @returns {Float64Array}
   */
  toAxisAngles(opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const q = Rotations.#quaternions(this, 'this');
    return batch(q, q.length / 4, 'quaternion', 'axisAngle', { degrees: o.degrees }, 'this');
  }

  /**
   * Rotation vectors (axis × angle, angle in [0, π], or [0, 180] with
   * `{ degrees: true }`), 3 numbers each, in a new Float64Array.
   * @example Rotations.fromEuler('ZYX', new Float64Array([270, 0, 0]), { degrees: true }).toRotationVectors({ degrees: true }) // → new Float64Array([0, 0, -90])
   * @param {AngleOptions} [opts]
   * @returns {Float64Array}
   */
  toRotationVectors(opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const q = Rotations.#quaternions(this, 'this');
    return batch(q, q.length / 4, 'quaternion', 'rotationVector', { degrees: o.degrees }, 'this');
  }

  /** `Rotations(n)`. */
  toString() {
    return `Rotations(${Rotations.#quaternions(this, 'this').length / 4})`;
  }

  /**
   * The quaternions by name, for `JSON.stringify`.
   * @returns {{ x: number, y: number, z: number, w: number }[]}
   */
  toJSON() {
    const q = Rotations.#quaternions(this, 'this');
    /** @type {{ x: number, y: number, z: number, w: number }[]} */
    const out = [];
    for (let i = 0; i < q.length; i += 4) append(out, { x: q[i], y: q[i + 1], z: q[i + 2], w: q[i + 3] });
    return out;
  }

  /** Node's `util.inspect` (and `console.log`) form: `Rotations(n)`. */
  [INSPECT]() {
    return Rotations.prototype.toString.call(this);
  }

  /**
   * `Rotations(n, h)`, `h` the `bitsHash` of the quaternions (`'Rotations'`
   * for anything else): what deep-equality checks compare, as for a
   * `Rotation`, so two sets are deep-equal only when they hold the same
   * quaternions (or, at odds of 2⁻⁶⁴, collide).
   */
  get [Symbol.toStringTag]() {
    if (typeof this !== 'object' || this === null || !(#q in this)) return 'Rotations';
    return `Rotations(${this.#q.length / 4}, ${bitsHash(this.#q)})`;
  }
}

/**
 * A 64-bit hash of the bits of the numbers of `arrays`, in order, as 16 hex
 * digits: what the `Symbol.toStringTag` of a `Rotations`, `Slerp` or
 * `RotationSpline` carries, for deep-equality checks, which see no private
 * fields.
 * @param {...Float64Array} arrays
 */
export function bitsHash(...arrays) {
  // Two MurmurHash3 (x86, 32-bit) chains over the words, seeded apart. Its
  // rotations carry every bit into every other: a multiply alone (FNV)
  // leaves the top bit, a float's sign, to itself, so two signs flipped
  // gave the same hash.
  let a = 0x811c9dc5, b = 0x050c5d1f, count = 0;
  for (let j = 0; j < arrays.length; j++) {
    const q = arrays[j];
    const words = new Uint32Array(q.buffer, q.byteOffset, 2 * q.length);
    count += words.length;
    for (let i = 0; i < words.length; i++) {
      let k = Math.imul(words[i], 0xcc9e2d51);
      k = Math.imul((k << 15) | (k >>> 17), 0x1b873593);
      a ^= k;
      a = (Math.imul((a << 13) | (a >>> 19), 5) + 0xe6546b64) | 0;
      b ^= Math.imul(k, 0x85ebca6b);
      b = (Math.imul((b << 11) | (b >>> 21), 9) + 0x52dce729) | 0;
    }
  }
  const mix = (/** @type {number} */ h) => {
    h = Math.imul(h ^ (h >>> 16), 0x85ebca6b);
    h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
    return (h ^ (h >>> 16)) >>> 0;
  };
  return `${mix(a).toString(16).padStart(8, '0')}${mix(b ^ count).toString(16).padStart(8, '0')}`;
}

/**
 * The canonical quaternions of an array of live `Rotation`s, the argument
 * `rotations` (its elements read once each, in order, at most 2^24 of
 * them); `id` is the message for anything but an array.
 * @param {unknown} rotations @param {string} id
 * @returns {Float64Array}
 */
export function quaternionsOfList(rotations, id) {
  return reading('rotations', () => {
    if (!Array.isArray(rotations)) throw raise(id, { param: 'rotations', got: typeName(rotations) });
    const n = arrayLength(rotations, 'rotations', MAX_LENGTH);
    const q = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) rotationParts.write(rotations[i], `rotations[${i}]`, q, 4 * i);
    return q;
  });
}

/**
 * Whether `v` is a `Rotation` (by its prototype chain, as `instanceof`);
 * what a Proxy's trap throws meanwhile is a TypeError naming `param`.
 * @param {unknown} v @param {string} param
 * @returns {v is Rotation}
 */
function isRotation(v, param) {
  return reading(param, () => v instanceof Rotation);
}

/** The refusal of `got` as an index (`param`) into a set of `n` rotations. @param {string} param @param {number} got @param {number} n */
function notIndex(param, got, n) {
  return raise(n === 0 ? 'noIndex' : 'index', { param, got, length: n, last: n - 1 });
}

/** `n`, a whole number of rotations. @param {unknown} n @param {string} param */
function count(n, param) {
  const v = number(n, param);
  if (!(Number.isInteger(v) && v >= 0 && v <= MAX_LENGTH)) throw raise('wholeNumber', { param, max: MAX_LENGTH, got: v });
  return v;
}

/**
 * Checks that `got` items can pair with a set of `length` rotations (equal
 * counts, or one of them 1).
 * @param {number} got @param {number} length @param {string} param @param {string} what
 */
function pairs(got, length, param, what) {
  if (got !== length && got !== 1 && length !== 1) throw raise('setCounts', { param, got, what, length });
}
