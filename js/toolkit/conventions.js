// Which convention printed these numbers: `findConventions` over the core's
// convention finder (src/convention_finder.rs), the matching tool presets
// (src/presets.rs) named by the core.

import { numbers, matrix, options, NO_OPTIONS, raise, refusal, outArea, raw, built, append, position, quoted, reading, typeName, typedKind, plainObject, checkSpecies } from '../arguments.js';

/** @typedef {import('../rotkit_raw.js').FindConventionsOptions} FindConventionsOptions */
/** @typedef {import('../rotkit_raw.js').EulerSequenceName} EulerSequenceName */

/**
 * What the tool printed: a quaternion (component order `'xyzw'` or
 * `'wxyz'`, or unknown when `order` is left out: both are tried), or a
 * rotation matrix (9 numbers row-major, or 3 rows of 3).
 * @typedef {{ readonly quaternion: import('../index.js').QuaternionInput, readonly order?: 'xyzw' | 'wxyz', readonly matrix?: undefined }
 *   | { readonly matrix: import('../index.js').MatrixInput, readonly quaternion?: undefined, readonly order?: undefined }} ExpectedRotation
 */

/**
 * One convention that explains the printed numbers.
 * @typedef {object} ConventionMatch
 * @property {EulerSequenceName} sequence The Euler sequence (uppercase intrinsic, lowercase extrinsic).
 * @property {[number, number, number]} shownOrder `shownOrder[k]` is the place in `sequence` (0, 1, 2) of the k-th angle shown: `[0, 1, 2]` in sequence order, `[2, 1, 0]` for ROS's roll, pitch, yaw of `'ZYX'`.
 * @property {boolean} degrees The angles are degrees (else radians).
 * @property {'xyzw' | 'wxyz' | 'matrix' | 'matrixTransposed'} layout How the expected numbers are read: the quaternion order, or the matrix for column vectors (`v' = R v`) or its transpose (row vectors).
 * @property {boolean} passive The tool's rotation is the inverse of the angles' (a frame transformation).
 * @property {boolean} anglesNegated The tool's numbers are rotkit's for all three angles negated. Not handedness: a left-handed tool (Unity, DirectXMath, Babylon.js) computes with the standard formulas on its own axes' numbers and is found with `false`; its left-hand sense is a matter of axes, for `changeFrame`.
 * @property {number} residual Radians between this convention's rotation and the printed one, in [0, π].
 * @property {number} tolerance The bound the residual was held to: what the rounding can cause, in radians.
 * @property {number} group Interpretations with the same `group` are the same function of the printed numbers for every input; groups are numbered 0, 1, … best first.
 * @property {boolean} ambiguous More than one group matches: the numbers do not decide between conventions that differ in general.
 * @property {import('../rotkit_raw.js').PresetId[]} presets Ids of the tool presets (`'unity'`, `'ros'`, `'matlab'`, …) whose convention is this one or an equivalent in its group.
 */

/** @type {readonly EulerSequenceName[] | null} */
let sequenceNames = null;

/**
 * The 24 Euler sequences' names, as every function here takes them, in
 * the core's order: the 12 intrinsic (UPPERCASE, about the body's axes;
 * Tait-Bryan `'XYZ'` … `'ZYX'`, then proper `'XYX'` … `'ZYZ'`), then the
 * same 12 extrinsic (lowercase, about fixed axes). Frozen; the same array
 * at every call. To check a name before use, `isEulerSequence`.
 *
 * @example eulerSequences().length // → 24
 * @example eulerSequences().includes('ZYX') // → true
 * @returns {readonly EulerSequenceName[]}
 */
export function eulerSequences() {
  if (sequenceNames === null) {
    outArea();
    checkSpecies('eulerSequences');
    /** @type {EulerSequenceName[]} */
    const names = [];
    for (let code = 0; ; code++) {
      const name = raw.euler_sequence_name(code);
      if (name === undefined) break;
      append(names, /** @type {EulerSequenceName} */ (name));
    }
    sequenceNames = Object.freeze(names);
  }
  return sequenceNames;
}

/**
 * Whether `name` is one of the 24 Euler sequence names (`eulerSequences()`),
 * case and all: `'zyx'` is extrinsic, `'Zyx'` none. In TypeScript it narrows
 * a string to `EulerSequenceName`, which `eulerSequences().includes(s)`
 * does not (and refuses a `string` argument).
 *
 * @example isEulerSequence('ZYX') // → true
 * @example isEulerSequence('ZYY') // → false
 * @example
 * const typed: string = 'zyx';
 * isEulerSequence(typed) // → true
 * if (isEulerSequence(typed)) Rotation.fromEuler(typed, [0.1, 0.2, 0.3]); // typed: EulerSequenceName here
 * @param {unknown} name
 * @returns {name is EulerSequenceName}
 */
export function isEulerSequence(name) {
  // By index: a page may have replaced Array.prototype.includes.
  const names = eulerSequences();
  for (let i = 0; i < names.length; i++) if (names[i] === name) return true;
  return false;
}

const ORDERS = ['xyzw', 'wxyz'];
const KEYS = ['quaternion', 'order', 'matrix'];

/**
 * `expected` read once: the numbers (4 or 9) and the finder's kind (0 a
 * quaternion of unknown order, 1 xyzw, 2 wxyz, 3 a matrix).
 * @param {unknown} expected
 * @returns {{ values: number[], kind: number }}
 */
function readExpected(expected) {
  const param = 'expected';
  if (!plainObject(expected, param) || Array.isArray(expected) || typedKind(expected) !== undefined) {
    const got = typeof expected === 'object' && expected !== null && !Array.isArray(expected) && typedKind(expected) === undefined ? 'an object that is not a plain object' : typeName(expected);
    throw raise('expectedShape', { param, got });
  }
  const e = /** @type {Record<string, unknown>} */ (expected);
  /** @type {Record<string, unknown>} */
  const values = Object.create(null);
  reading(param, () => {
    const keys = Reflect.ownKeys(e);
    for (let i = 0; i < keys.length; i++) {
      const key = keys[i];
      // `position`, not a Set's `has`, which a page may have replaced.
      if (typeof key !== 'string' || position(KEYS, key) < 0) throw raise('expectedShape', { param, got: `an object with the key '${String(key).slice(0, 40)}'` });
      values[key] = e[key];
    }
  });
  const q = values.quaternion, m = values.matrix, order = values.order;
  if ((q === undefined) === (m === undefined)) {
    throw raise('expectedShape', { param, got: q === undefined ? 'neither quaternion nor matrix' : 'both quaternion and matrix' });
  }
  if (m !== undefined) {
    if (order !== undefined) throw raise('optionUnused', { param, key: 'order', why: 'a matrix has no component order' });
    // A copy: reading the options next may run code that calls rotkit.
    const v = matrix(m, 'expected.matrix');
    return { values: [v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]], kind: 3 };
  }
  let kind = 0;
  if (order !== undefined) {
    if (typeof order !== 'string') throw raise('optionType', { param, key: 'order', type: 'a string', got: typeName(order) });
    kind = position(ORDERS, order) + 1;
    if (kind === 0) throw raise('optionValue', { param, key: 'order', value: quoted(order), choices: "'xyzw', 'wxyz'" });
  }
  const n = numbers(q, 4, 'expected.quaternion');
  return { values: [n[0], n[1], n[2], n[3], 0, 0, 0, 0, 0], kind };
}

/**
 * Which convention is this? Given three Euler angles as a tool printed
 * them (in the order and unit it shows them) and the quaternion or matrix
 * it printed for them, every convention that turns the one into the other
 * within what the rounding of the printed digits can explain, best first:
 * each of the 24 sequences × the 6 orders the angles may be shown in ×
 * degrees or radians × the quaternion order (or the matrix or its
 * transpose) × active or passive × the angles as shown or all negated.
 * Conventions that are the same function of the numbers for every input
 * (intrinsic ZYX with `[a, b, c]` is extrinsic xyz with `[c, b, a]`, …)
 * share a `group` and come together, the most natural first. An empty
 * array when none matches. A tool that negates some of its angles only, as Unreal Engine's `FRotator` does
 * (pitch and roll, not yaw), is outside the search and never found; read
 * its angles with `fromShownAngles('unreal-engine', angles)`.
 *
 * A convention matches when its `residual` is at most its `tolerance`:
 * the rounding bound of the angles (`3 · ½·10^−angleDecimals`, in
 * radians) plus that of the quaternion or matrix components, plus `floor`
 * (default 1e-9 rad) for the tool's own arithmetic. With exact numbers (no
 * decimals given) only that is allowed for: give the decimals the tool
 * printed. A tool that computes in float32 (DirectXMath, Unity, anything
 * in a Float32Array) is off by up to about 1e-7 rad before it prints: with
 * more than 6 or 7 decimals printed, pass `{ floor: 1e-6 }`, or nothing
 * matches. A small residual alone proves nothing for special rotations (a single-axis turn, gimbal lock,
 * a half turn) or few decimals: then several groups match and every
 * result has `ambiguous: true`.
 *
 * Throws `TypeError` for angles that are not 3 numbers, an `expected` that
 * is not `{ quaternion, order? }` or `{ matrix }`, or a bad option;
 * `RangeError` for non-finite numbers, a zero quaternion, a matrix that is
 * not a rotation (even allowing for its rounding), an `order` other than
 * `'xyzw'` / `'wxyz'`, decimals that are not whole numbers from 0 to 20,
 * or a `floor` that is not a finite number ≥ 0.
 *
 * @example
 * const [best] = findConventions([0.1, 0.2, 0.3], { quaternion: [0.0342708, 0.1060205, 0.1435722, 0.9833474] }, { decimals: 7 });
 * best // → { sequence: 'ZYX', shownOrder: [2, 1, 0], degrees: false, layout: 'xyzw', passive: false, anglesNegated: false, residual: 6.366e-8, tolerance: 3.510e-7, group: 0, ambiguous: false, presets: ['ros'] }
 * @param {import('../index.js').Vector3Input} angles the three angles, as shown
 * @param {ExpectedRotation} expected
 * @param {FindConventionsOptions} [opts]
 * @returns {ConventionMatch[]}
 */
export function findConventions(angles, expected, opts) {
  const a = numbers(angles, 3, 'angles');
  const a0 = a[0], a1 = a[1], a2 = a[2];
  const { values: e, kind } = readExpected(expected);
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'FindConventionsOptions');
  const both = o.decimals ?? -1;
  const angleDecimals = o.angleDecimals ?? both;
  const expectedDecimals = o.expectedDecimals ?? both;
  // Negative: the core's default floor.
  const floor = o.floor ?? -1;
  outArea();
  const found = built(() => raw.find_conventions(a0, a1, a2, e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], kind, angleDecimals, expectedDecimals, floor), 'findConventions');
  if (found === null) throw refusal();
  return found;
}
