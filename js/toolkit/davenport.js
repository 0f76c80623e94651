// Davenport angles: three turns about any three axes whose consecutive
// members are orthogonal (SciPy's `Rotation.from_davenport` /
// `as_davenport`). The free functions take the axes and the order at every
// call; `DavenportAxes` reads and checks them once, for code that converts
// many rotations about the same axes, and has the batch forms over typed
// arrays.

import { raw, raise, quoted, reading, listLength, readInto, typedKind, typeName, numbers, options, NO_OPTIONS, ok, refusal, outArea, rotationParts, instanceError, ownClass, INSPECT, typedSet, typedSubarray } from '../arguments.js';
import { typedNumbers, notWhole, chunks, CHUNK, outsideWasm } from '../buffers.js';

/** @typedef {import('../rotkit_raw.js').AngleOptions} AngleOptions */
/** @typedef {import('../rotkit_raw.js').DavenportArrayOptions} DavenportArrayOptions */
/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {[number, number, number]} Vector3 */
/**
 * Whether the turns are about the body's axes as already rotated
 * (`'intrinsic'`, SciPy's `'i'`) or about the fixed axes (`'extrinsic'`,
 * `'e'`).
 * @typedef {'intrinsic' | 'extrinsic' | 'i' | 'e'} DavenportOrder
 */
/**
 * Three axes: an array of three 3-vectors, or 9 numbers (the axes one
 * after another).
 * @typedef {readonly [Readonly<Vector3> | Float64Array | Float32Array, Readonly<Vector3> | Float64Array | Float32Array, Readonly<Vector3> | Float64Array | Float32Array]
 *   | Readonly<import('../index.js').Matrix9> | Float64Array | Float32Array} DavenportAxesInput
 */
/** @typedef {Readonly<Vector3> | Float64Array | Float32Array} AnglesInput */

/**
 * The axes `v` as 9 numbers, every length and element read once.
 * @param {unknown} v @param {string} param
 * @returns {Float64Array}
 */
function readAxes(v, param) {
  return reading(param, () => {
    const array = Array.isArray(v);
    if (!array && typedKind(v) === undefined) throw raise('davenportAxes', { param, got: typeName(v) });
    const len = listLength(v, 9, param);
    const out = new Float64Array(9);
    if (len === 9) {
      readInto(/** @type {ArrayLike<unknown>} */ (v), 9, param, out, 0);
      return out;
    }
    if (len !== 3 || !array) throw raise('davenportAxes', { param, got: array ? `an array of ${len}` : `${len} numbers` });
    for (let i = 0; i < 3; i++) {
      const axis = /** @type {unknown[]} */ (v)[i];
      const name = `${param}[${i}]`;
      if (!Array.isArray(axis) && typedKind(axis) === undefined) {
        throw raise('davenportAxes', { param, got: `an axis (${name}) that is ${typeName(axis)}` });
      }
      const n = listLength(axis, 3, name);
      if (n !== 3) throw raise('count', { param: name, n: 3, got: n });
      readInto(/** @type {ArrayLike<unknown>} */ (axis), 3, name, out, 3 * i);
    }
    return out;
  });
}

/**
 * Whether `order` is intrinsic: SciPy's four spellings, case-sensitive as
 * in SciPy.
 * @param {unknown} order @param {string} param
 */
function intrinsicOf(order, param) {
  if (order === 'intrinsic' || order === 'i') return true;
  if (order === 'extrinsic' || order === 'e') return false;
  if (typeof order !== 'string') throw raise('string', { param, got: typeName(order) });
  throw raise('davenportOrder', { param, value: quoted(order) });
}

/** A rotation's quaternion, read out of the `Rotation` (which runs no code of the caller's). */
const held = new Float64Array(4);

/**
 * The rotation of Davenport angles `angles` (SciPy's
 * `Rotation.from_davenport`): turns by `angles[i]` about `axes[i]`, the
 * angles always in axis order; intrinsic (`'intrinsic'` or `'i'`: about the
 * body's axes as already rotated, `R = R₁(a₁) R₂(a₂) R₃(a₃)`) or extrinsic
 * (`'extrinsic'` or `'e'`: about the fixed axes, `R = R₃(a₃) R₂(a₂) R₁(a₁)`).
 * The axes may have any finite non-zero length (each is normalized); the
 * second must be orthogonal to the first and to the third (|cos| ≤ 1e-7,
 * SciPy's tolerance), the first and third may make any angle. Coordinate
 * axes give Euler angles: `fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]],
 * 'intrinsic', a)` is `Rotation.fromEuler('ZYX', a)`. Any finite angles,
 * radians or, with `{ degrees: true }`, degrees.
 *
 * Throws `TypeError` for `axes` not three 3-vectors (or 9 numbers),
 * `angles` not 3 numbers or a non-string `order`; `RangeError` for an
 * unknown order, non-finite numbers, a zero axis, or consecutive axes
 * that are not orthogonal (the message names the two axes and the cosine
 * of their angle).
 *
 * @example fromDavenport([[2, 0, 0], [0, 1, 0], [1, 0, 1]], 'extrinsic', [90, 45, 30], { degrees: true }).toQuaternion() // → [0.701057, 0.430459, -0.092296, 0.560986] // SciPy's docstring example
 * @param {DavenportAxesInput} axes
 * @param {DavenportOrder} order
 * @param {AnglesInput} angles
 * @param {AngleOptions} [opts]
 * @returns {Rotation}
 */
export function fromDavenport(axes, order, angles, opts) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
  const a = readAxes(axes, 'axes');
  const intrinsic = intrinsicOf(order, 'order');
  return make(a, intrinsic, angles, o.degrees === true);
}

/**
 * @param {ArrayLike<number>} a @param {boolean} intrinsic @param {unknown} angles @param {boolean} degrees
 * @returns {Rotation}
 */
function make(a, intrinsic, angles, degrees) {
  const t = numbers(angles, 3, 'angles');
  const t0 = t[0], t1 = t[1], t2 = t[2];
  const area = outArea();
  ok(raw.from_davenport(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], intrinsic, t0, t1, t2, degrees));
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/**
 * The Davenport angles of `r` about `axes` in `order` (SciPy's
 * `Rotation.as_davenport`; see `fromDavenport`), in axis order, radians
 * or, with `{ degrees: true }`, degrees, with SciPy's ranges: the first
 * and third in [-π, π], the middle in an interval of length π set by the
 * axes — [-π/2, π/2] for three mutually orthogonal axes, [0, π] where the
 * first and third are the same axis and [-π, 0] where they are opposite
 * (to rounding, any lengths: `a` and `2.7a`; SciPy decides these by the
 * sign of rounding errors), and in general [-λ, π - λ] where λ ≥ 0
 * is the signed angle (right-handed) about the middle axis from the third
 * (for `'intrinsic'`: the first) axis to the other outer one (SciPy's rule;
 * for λ < 0, [-λ - π, -λ]): for `[[1, 0, 0], [0, 1, 0], [1, 0, 1]]`, λ is
 * 45° extrinsic, the middle angle in [-45°, 135°], and -45° intrinsic, the
 * middle angle in [-135°, 45°]. For coordinate axes the angles are those of
 * `Rotation.toEuler` for the same sequence.
 *
 * Within 1e-7 rad of gimbal lock (the middle turn lining the first axis up
 * with the third) only the sum or difference of the outer angles is
 * determined: the third is set to 0, the first takes the whole of it, and
 * `gimbalLock` is true (SciPy does the same and warns).
 *
 * Throws as `fromDavenport` does for `axes` and `order`, and `TypeError`
 * unless `r` is a `Rotation`.
 *
 * @example toDavenport(Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true }), [[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic', { degrees: true }) // → { angles: [30, 20, 10], gimbalLock: false }
 * @param {Rotation} r
 * @param {DavenportAxesInput} axes
 * @param {DavenportOrder} order
 * @param {AngleOptions} [opts]
 * @returns {{ angles: Vector3, gimbalLock: boolean }}
 */
export function toDavenport(r, axes, order, opts) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
  const a = readAxes(axes, 'axes');
  const intrinsic = intrinsicOf(order, 'order');
  return anglesOf(a, intrinsic, r, o.degrees === true);
}

/**
 * @param {ArrayLike<number>} a @param {boolean} intrinsic @param {unknown} r @param {boolean} degrees
 * @returns {{ angles: Vector3, gimbalLock: boolean }}
 */
function anglesOf(a, intrinsic, r, degrees) {
  rotationParts.write(r, 'r', held, 0);
  const x = held[0], y = held[1], z = held[2], w = held[3];
  const area = outArea();
  const lock = ok(raw.to_davenport(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], intrinsic, x, y, z, w, degrees));
  return { angles: [area[0], area[1], area[2]], gimbalLock: lock === 1 };
}

/**
 * Davenport axes and an order, read and checked once: `fromAngles` and
 * `toAngles` are `fromDavenport` and `toDavenport` about them, and
 * `quaternionsFromAngles` / `anglesFromQuaternions` their batch forms over
 * typed arrays (the same numbers, bit for bit). A plain JavaScript object:
 * it holds no wasm memory and needs no `free()`.
 *
 * Throws as `fromDavenport` does for `axes` and `order`.
 *
 * @example const yawPitchRoll = new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic');
 * yawPitchRoll.toAngles(yawPitchRoll.fromAngles([0.3, 0.2, 0.1])).angles // → [0.3, 0.2, 0.1]
 */
export class DavenportAxes {
  static {
    ownClass(this);
  }

  /** The 9 numbers of the axes as given. @type {Float64Array} */
  #axes;
  /** @type {boolean} */
  #intrinsic;

  /**
   * Axes and order as `fromDavenport` takes them: three axes of any finite
   * non-zero length (kept as given, normalized where used), the second
   * orthogonal to the first and the third (|cos| ≤ 1e-7); `'intrinsic'` /
   * `'i'` or `'extrinsic'` / `'e'`.
   *
   * Throws `TypeError` for `axes` not three 3-vectors (or 9 numbers) or a
   * non-string `order`; `RangeError` for an unknown order, non-finite
   * numbers, a zero axis, or consecutive axes that are not orthogonal.
   *
   * @example
   * new DavenportAxes([[0, 0, 2], [0, 1, 0], [1, 0, 0]], 'i').axes // → [[0, 0, 2], [0, 1, 0], [1, 0, 0]]
   * new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'e').order // → 'extrinsic'
   * new DavenportAxes([[0, 0, 1], [1, 1, 0], [1, 0, 0]], 'i')       // → throws RangeError: axes 2 and 3 must be orthogonal
   * @param {DavenportAxesInput} axes
   * @param {DavenportOrder} order
   */
  constructor(axes, order) {
    const a = readAxes(axes, 'axes');
    const intrinsic = intrinsicOf(order, 'order');
    outArea();
    ok(raw.davenport_axes_check(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]));
    this.#axes = a;
    this.#intrinsic = intrinsic;
  }

  /**
   * `d`, checked to be a DavenportAxes.
   * @param {unknown} d @param {string} param
   * @returns {DavenportAxes}
   */
  static #live(d, param) {
    if (typeof d !== 'object' || d === null || !(#axes in d)) throw instanceError(d, param, 'DavenportAxes');
    return d;
  }

  /** The axes as given (not normalized), three new arrays. @returns {[Vector3, Vector3, Vector3]} */
  get axes() {
    const a = DavenportAxes.#live(this, 'this').#axes;
    return [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]];
  }

  /** `'intrinsic'` or `'extrinsic'` (SciPy's `'i'` and `'e'` are read as these). @returns {'intrinsic' | 'extrinsic'} */
  get order() {
    return DavenportAxes.#live(this, 'this').#intrinsic ? 'intrinsic' : 'extrinsic';
  }

  /**
   * The rotation of Davenport angles `angles` about these axes (see
   * `fromDavenport`).
   *
   * Throws `TypeError` unless `angles` is 3 numbers, `RangeError` for a
   * non-finite angle.
   *
   * @example new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e').fromAngles([0, 90, 0], { degrees: true }).toAxisAngle({ degrees: true }) // → { axis: [0, 1, 0], angle: 90 }
   * @param {AnglesInput} angles
   * @param {AngleOptions} [opts]
   * @returns {Rotation}
   */
  fromAngles(angles, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const d = DavenportAxes.#live(this, 'this');
    return make(d.#axes, d.#intrinsic, angles, o.degrees === true);
  }

  /**
   * The Davenport angles of `r` about these axes, with the ranges and
   * gimbal-lock rule of `toDavenport`.
   *
   * Throws `TypeError` unless `r` is a `Rotation`.
   *
   * @example new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e').toAngles(Rotation.identity()) // → { angles: [0, 0, 0], gimbalLock: true }
   * @param {Rotation} r
   * @param {AngleOptions} [opts]
   * @returns {{ angles: Vector3, gimbalLock: boolean }}
   */
  toAngles(r, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'AngleOptions');
    const d = DavenportAxes.#live(this, 'this');
    return anglesOf(d.#axes, d.#intrinsic, r, o.degrees === true);
  }

  /**
   * The quaternions of many triples of Davenport angles (3 numbers each,
   * axis order): a new Float64Array of 4 numbers each, canonical,
   * `[x, y, z, w]` or, with `{ scalarFirst: true }`, `[w, x, y, z]`; item i
   * is `fromAngles` of triple i, bit for bit.
   *
   * Throws `TypeError` unless `angles` is a Float64Array or Float32Array,
   * `RangeError` for a length that is not a multiple of 3 or a non-finite
   * angle (naming its item: `angles item 3: …`).
   *
   * @example new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i').quaternionsFromAngles(new Float64Array([0, 0, 180, 180, 0, 0]), { degrees: true }) // → new Float64Array([1, 0, 0, 0, 0, 0, 1, 0])
   * @param {Float64Array | Float32Array} angles
   * @param {DavenportArrayOptions} [opts]
   * @returns {Float64Array}
   */
  quaternionsFromAngles(angles, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'DavenportArrayOptions');
    const d = DavenportAxes.#live(this, 'this');
    const { array, length: len } = typedNumbers(angles, 'angles');
    if (len % 3 !== 0) throw notWhole('angles', len, 3);
    const n = len / 3;
    const result = new Float64Array(4 * n);
    const source = outsideWasm(array);
    const b = chunks();
    const input = b.input();
    const output = b.output();
    typedSet(input, d.#axes, 0);
    for (let first = 0; first < n; first += CHUNK) {
      const k = Math.min(CHUNK, n - first);
      typedSet(input, typedSubarray(source, 3 * first, 3 * (first + k)), 9);
      const status = b.davenport_quaternions(d.#intrinsic, k, o.degrees === true, o.scalarFirst === true);
      if (status < 0) throw refusal('angles', undefined, undefined, first);
      typedSet(result, typedSubarray(output, 0, 4 * k), 4 * first);
    }
    return result;
  }

  /**
   * The Davenport angles of many quaternions (4 numbers each, `[x, y, z, w]`
   * or, with `{ scalarFirst: true }`, `[w, x, y, z]`; any non-zero length):
   * `angles`, a new Float64Array of 3 numbers each, and `gimbalLock`, one
   * byte each, 1 where the item is at gimbal lock; item i is `toAngles` of
   * `Rotation.fromQuaternion` of quaternion i, bit for bit.
   *
   * Throws `TypeError` unless `quaternions` is a Float64Array or
   * Float32Array, `RangeError` for a length that is not a multiple of 4 or
   * a zero or non-finite quaternion (naming its item).
   *
   * @example new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i').anglesFromQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, 1, 1])) // → { angles: new Float64Array([0, 0, 0, 1.5707963, 0, 0]), gimbalLock: new Uint8Array([0, 0]) }
   * @param {Float64Array | Float32Array} quaternions
   * @param {DavenportArrayOptions} [opts]
   * @returns {{ angles: Float64Array, gimbalLock: Uint8Array }}
   */
  anglesFromQuaternions(quaternions, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'DavenportArrayOptions');
    const d = DavenportAxes.#live(this, 'this');
    const { array, length: len } = typedNumbers(quaternions, 'quaternions');
    if (len % 4 !== 0) throw notWhole('quaternions', len, 4);
    const n = len / 4;
    const angles = new Float64Array(3 * n);
    const gimbalLock = new Uint8Array(n);
    const source = outsideWasm(array);
    const b = chunks();
    const input = b.input();
    const output = b.output();
    typedSet(input, d.#axes, 0);
    for (let first = 0; first < n; first += CHUNK) {
      const k = Math.min(CHUNK, n - first);
      typedSet(input, typedSubarray(source, 4 * first, 4 * (first + k)), 9);
      const status = b.davenport_angles(d.#intrinsic, k, o.degrees === true, o.scalarFirst === true);
      // The item's own name stays the core's (`q`), as convert's does.
      if (status < 0) throw refusal('quaternions', undefined, undefined, first);
      typedSet(angles, typedSubarray(output, 0, 3 * k), 3 * first);
      // The flags follow the angles, as 0 and 1.
      typedSet(gimbalLock, typedSubarray(output, 3 * k, 4 * k), first);
    }
    return { angles, gimbalLock };
  }

  /** `DavenportAxes([[…], […], […]], 'intrinsic')`. */
  toString() {
    const d = DavenportAxes.#live(this, 'this');
    return `DavenportAxes(${JSON.stringify(d.axes)}, '${d.order}')`;
  }

  /** `{ axes, order }`, for `JSON.stringify`. */
  toJSON() {
    const d = DavenportAxes.#live(this, 'this');
    return { axes: d.axes, order: d.order };
  }

  /** Node's `util.inspect` (and `console.log`) form, as `toString`. */
  [INSPECT]() {
    return DavenportAxes.prototype.toString.call(this);
  }

  /** `toString()` (`'DavenportAxes'` for anything else), which deep-equality checks compare: see `Rotation`'s. */
  get [Symbol.toStringTag]() {
    return typeof this === 'object' && this !== null && #axes in this ? DavenportAxes.prototype.toString.call(this) : 'DavenportAxes';
  }
}
