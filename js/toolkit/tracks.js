// Continuous Euler angles along a motion track (an "Euler filter", as
// Blender and Maya call it), over src/euler_track.rs: each frame rewritten
// as the triple of the same rotation closest to the frame before.

import { options, NO_OPTIONS, sequence, reading } from '../arguments.js';
import { typedNumbers, notWhole, outOption, withBuffers } from '../buffers.js';
import { numberList } from './lists.js';

/** @typedef {import('../rotkit_raw.js').UnwrapEulerOptions} UnwrapEulerOptions */
/** @typedef {import('../rotkit_raw.js').EulerSequenceName} EulerSequenceName */

/**
 * `v`, a Float64Array or Float32Array as it is, or an array of numbers
 * read (its length and each element once) into a new Float64Array.
 * @param {unknown} v @param {string} param
 * @returns {{ array: Float64Array | Float32Array, length: number }}
 */
function numbersOf(v, param) {
  if (Array.isArray(v)) {
    const array = reading(param, () => numberList(/** @type {unknown[]} */ (v), param));
    return { array, length: array.length };
  }
  return typedNumbers(v, param, 'timeList');
}

/**
 * `angles` (3 numbers per frame, sequence `seq`) unwrapped into `out` or a
 * new Float64Array: the core's refusal of a frame names it as an item of
 * `angles`. Internal, shared with `Rotations.prototype.toEuler`.
 * @param {number} seq the sequence's code @param {Float64Array | Float32Array} array @param {number} len
 * @param {boolean} degrees @param {Float64Array | undefined} out
 * @returns {Float64Array}
 */
export function unwrapped(seq, array, len, degrees, out) {
  return withBuffers([array], [len], len, out, undefined, 0, 'angles', (b) => b.unwrap_euler(seq, len / 3, degrees), 'angles');
}

/**
 * Euler angles along a motion track made continuous (what Blender and
 * Maya call an Euler filter): `angles` holds 3 numbers per frame
 * (sequence `seq`, sequence order, radians or, with `{ degrees: true }`,
 * degrees), as `Rotations.prototype.toEuler` or `convert` give them, each
 * frame in its canonical ranges, so that an outer angle passing ±180°
 * jumps by 360° and a Tait-Bryan middle angle that would pass ±90° comes
 * back as the other solution. Each frame after the first becomes the triple
 * of the **same rotation** closest to the frame before it as rewritten (the
 * smallest sum of squared differences of the three angles), using only
 * whole turns on each angle and the other solution (`a + 180°, 180° − b,
 * c + 180°` for Tait-Bryan sequences, `a + 180°, −b, c + 180°` for proper
 * ones), so every frame keeps its rotation to rounding, and an angle that
 * needs no change keeps its bits, and no angle is moved to 2²² half turns
 * (7.5e8°, 1.3e7 rad) or past, where an f64 no longer holds it to 3e-9 rad
 * (the track restarts from the input's angles there). The first frame is
 * kept as given (to start on the other solution, give it so); zero or one
 * frame is returned as is. One track per call: a BVH's frame-major
 * channels, joint after joint in each frame, are split into one per joint
 * first.
 *
 * Where the middle angle is within 1e-7 rad of gimbal lock (as `toEuler`
 * flags it), only a combination of the outer angles is determined: the
 * third angle is held at the previous frame's value and the first takes
 * the rest, so the track does not jump to `toEuler`'s third angle 0 there
 * (exact at the lock itself; within the band, off it by δ, the rotation
 * moves by at most 2δ·sin(45°), 1.5e-7 rad, below `toEuler`'s own 2e-7).
 *
 * A long track can be unwrapped in pieces: start each piece with the last
 * frame of the one before, as returned. `opts.out`, a Float64Array of the
 * same length, receives the result instead of a new array; it may be
 * `angles` itself where that is a Float64Array (nothing is written there if
 * the call throws). Blender's
 * `Euler.make_compatible` only adds whole turns; its
 * `Quaternion.to_euler(order, compat)` also tries the other solution (in
 * float32, the closer by the sum of absolute differences); neither holds
 * the third angle at gimbal lock.
 *
 * Throws `TypeError` for an unknown sequence's type, `angles` that is not
 * an array of numbers, Float64Array or Float32Array, or an unknown or
 * wrong-typed option; `RangeError` for an invalid sequence, a length that
 * is not a multiple of 3, `opts.out` of another length, or a NaN or
 * infinite angle (naming its frame: `angles item 2: …`).
 *
 * @example unwrapEuler('ZYX', [170, 0, 0, -175, 0, 0, -160, 0, 0], { degrees: true }) // → new Float64Array([170, 0, 0, 185, 0, 0, 200, 0, 0])
 * @example unwrapEuler('ZXY', [19, 89, 10, -160.82, 79.94, -170], { degrees: true }) // → new Float64Array([19, 89, 10, 19.18, 100.06, 10]) // the hip's flexion X goes on past 90°
 * @example unwrapEuler('ZYX', [40, 80, 20, 45, 90, 0], { degrees: true }) // → new Float64Array([40, 80, 20, 65, 90, 20]) // at pitch 90° only yaw − roll (45°) is known: roll held
 * @example unwrapEuler('ZYX', [0, 0, 0, NaN, 0, 0]) // → throws RangeError: angles item 1: angles: every component must be finite
 * @param {EulerSequenceName} seq
 * @param {readonly number[] | Float64Array | Float32Array} angles
 * @param {UnwrapEulerOptions} [opts]
 * @returns {Float64Array}
 */
export function unwrapEuler(seq, angles, opts) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'UnwrapEulerOptions');
  const s = sequence(seq, 'seq');
  const { array, length: len } = numbersOf(angles, 'angles');
  if (len % 3 !== 0) throw notWhole('angles', len, 3);
  const out = outOption(/** @type {Float64Array | undefined} */ (o.out), len, 'opts.out');
  return unwrapped(s, array, len, o.degrees === true, out);
}
