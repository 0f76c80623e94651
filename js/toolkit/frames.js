// Coordinate frames (src/frame.rs): the same rotation, or vector, written
// in another tool's axes. Frames are texts ('FLU', '+X-Z+Y') or preset ids
// ('unity': its world frame), parsed by the core once each and cached.

import { raw, whole, prototypes, inside, quoted, raise, refusal, ok, outArea, numbers, rotationParts, typeName, options, NO_OPTIONS, mapGet, mapSet, checkSpecies } from '../arguments.js';
import { typedNumbers, withBuffers, notWhole } from '../buffers.js';
import { nearestId, worldPresets, presets } from './presets.js';

/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {import('../rotkit_raw.js').QuaternionOptions} QuaternionOptions */
/** @typedef {readonly [number, number, number] | Float64Array | Float32Array} Vector3Input */

/**
 * A coordinate frame: where its x, y and z axes point, as three direction
 * letters (`'FLU'`, `'RUF'`, `'NED'`, `'ENU'`, `'RDF'`: F/B forward/back,
 * L/R left/right, U/D up/down, N/S/E/W the compass) or three signed axes of
 * a common reference (`'+X-Z+Y'`), case-insensitive, no whitespace; or the
 * id of a preset with a world frame (`'unity'` = `'RUF'`, `'ros'` =
 * `'FLU'`, `'three-js'`, `'gltf'`, `'godot'` = `'LUF'`, `'blender'` =
 * `'LBU'`, `'unreal-engine'` = `'FRU'`, `'aerospace'` = `'NED'`, …; see
 * `presets()`). The letters sit in the reference as F = +X, L = +Y, U = +Z,
 * N = F, E = R; any other placement gives the same results, as long as
 * both frames are written in the same one. (Typed as any string, with the
 * preset ids offered for completion.)
 * @typedef {import('../rotkit_raw.js').WorldPresetId | (string & {})} FrameName
 */

/** Frame texts already parsed, and their codes. @type {Map<string, number>} */
const codes = new Map();

/**
 * The core's code for frame `frame`: a TypeError for a non-string, a
 * RangeError naming `param` and quoting the text for anything that is not
 * a frame or a preset with a world frame.
 * @param {unknown} frame @param {string} param
 */
function code(frame, param) {
  if (typeof frame !== 'string') throw raise('string', { param, got: typeName(frame) });
  let c = mapGet(codes, frame);
  if (c === undefined) {
    outArea();
    checkSpecies(param);
    // A huge text is cut (it cannot be a frame or an id anyway), so it is
    // not copied whole into wasm memory.
    const status = raw.parse_frame(frame.length > 64 ? frame.slice(0, 65) : frame);
    if (status < 0) throw notAFrame(frame, param);
    c = status;
    mapSet(codes, frame, c);
  }
  return c;
}

/** The refusal of `text`, suggesting a preset id it is near. @param {string} text @param {string} param */
function notAFrame(text, param) {
  const near = nearestId(text, worldPresets());
  if (near === '' || presets().some((p) => p.id === text)) return refusal(undefined, text, param);
  const before = prototypes();
  const r = inside(raw.take_error);
  if (!whole(r, before)) return raise('intercepted', { param });
  return raise('frameNear', { param, value: quoted(text), reason: r === undefined ? '' : String(r.reason), near });
}

/** The last `from` and `to` and their codes: most code changes between two frames. */
const NONE = {};
/** @type {unknown} */ let lastFrom = NONE;
/** @type {unknown} */ let lastTo = NONE;
let fromCode = 0;
let toCode = 0;

/** Sets `fromCode` and `toCode`. @param {unknown} from @param {unknown} to */
function frames(from, to) {
  if (from !== lastFrom) {
    fromCode = code(from, 'from');
    lastFrom = from;
  }
  if (to !== lastTo) {
    toCode = code(to, 'to');
    lastTo = to;
  }
}

/** A rotation's quaternion, read before a raw call. */
const scratch = new Float64Array(4);

/**
 * The same physical rotation written in frame `to`'s coordinates instead
 * of `from`'s: with `P` the matrix taking `from` coordinates to `to`
 * coordinates, the result's matrix is `P R Pᵀ`. Between frames of the same
 * handedness the axis is carried over (`axis' = P axis`); across
 * handedness `P` is a reflection and the sense flips (`axis' = −P axis`,
 * same angle: a counter-clockwise turn in right-handed axes has, in
 * left-handed axes, the numbers of a clockwise one). Exact (a shuffle and
 * sign flips of the quaternion), so `changeFrame(changeFrame(r, a, b), b,
 * a)` is `r` bit for bit.
 *
 * For an orientation (a body's attitude, `v_world = R v_body`) this writes
 * the body and the world in the same frame, `from`, and gives both in `to`.
 * Where a convention's world and bodies have different axes, compose the
 * world's own turn on the left: REP 103 (ENU world, FLU bodies) from
 * aerospace (NED world, FRD body), as mavros converts an aircraft's
 * orientation, is `Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true
 * }).multiply(changeFrame(r, 'aerospace', 'ros'))` (NED and FRD are one
 * frame in these letters, N = F, and ENU's x, east, is a quarter turn about
 * up from north); `changeFrame(r, 'NED', 'ENU')` alone turns the body's
 * axes too, FRD to RFU. Unreal Engine's world (`'FRU'`, its actors') is not
 * its glTF importer's: meshes moved through that are `'LFU'`.
 *
 * Throws `TypeError` unless `r` is a live `Rotation` or for a non-string
 * frame, `RangeError` for a text that is not a frame (naming `from` or
 * `to` and quoting it, with the reason) or a preset without a world frame
 * (`'scipy'`).
 *
 * @example changeFrame(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true }), 'ros', 'unity').toQuaternion() // → [0, -0.7071, 0, 0.7071] // ROS's turn left (about up, +90°) is Unity's −90° about y
 * @param {Rotation} r
 * @param {FrameName} from
 * @param {FrameName} to
 * @returns {Rotation}
 */
export function changeFrame(r, from, to) {
  rotationParts.write(r, 'r', scratch, 0);
  frames(from, to);
  const area = outArea();
  raw.change_frame(scratch[0], scratch[1], scratch[2], scratch[3], fromCode, toCode);
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/**
 * The coordinates in frame `to` of the vector whose coordinates in `from`
 * are `v`: `P v`, exact (a shuffle and sign flips, so a zero can come out
 * as −0). A plain array.
 *
 * Throws as `changeFrame` does for the frames, `TypeError` unless `v` is 3
 * numbers, and `RangeError` for a NaN or infinite component (as
 * `changeFrameVectors` does).
 *
 * @example changeFrameVector([1, 2, 3], 'NED', 'ENU') // → [2, 1, -3] // 1 north, 2 east, 3 down
 * @example changeFrameVector([1, 2, 0], 'ros', 'unity') // → [-2, 0, 1] // forward and left, in Unity's axes
 * @param {Vector3Input} v
 * @param {FrameName} from
 * @param {FrameName} to
 * @returns {[number, number, number]}
 */
export function changeFrameVector(v, from, to) {
  const n = numbers(v, 3, 'v');
  const x = n[0], y = n[1], z = n[2];
  frames(from, to);
  const area = outArea();
  ok(raw.change_frame_vector(x, y, z, fromCode, toCode));
  return [area[0], area[1], area[2]];
}

/**
 * `changeFrame` over many quaternions, 4 numbers each (`[x, y, z, w]`, or
 * `[w, x, y, z]` with `{ scalarFirst: true }`), into a new Float64Array in
 * the same layout. The quaternions are mapped as they are, not normalized
 * and sign kept (`q` and `−q` are one rotation), by the exact map
 * `(v, w) → (±P v, w)`: a unit input gives a unit output of the same bits.
 *
 * Throws `TypeError` unless `q` is a Float64Array or Float32Array,
 * `RangeError` for a length that is not a multiple of 4, a NaN or
 * infinite component, a zero quaternion (naming its item), or a frame as
 * `changeFrame`.
 *
 * @example changeFrames(new Float64Array([0.5, 0.5, 0.5, 0.5]), 'FLU', 'RUF') // → new Float64Array([0.5, -0.5, -0.5, 0.5])
 * @param {Float64Array | Float32Array} q
 * @param {FrameName} from
 * @param {FrameName} to
 * @param {QuaternionOptions} [opts]
 * @returns {Float64Array}
 */
export function changeFrames(q, from, to, opts) {
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'QuaternionOptions');
  const { array, length: len } = typedNumbers(q, 'q');
  if (len % 4 !== 0) throw notWhole('q', len, 4);
  frames(from, to);
  const f = fromCode, t = toCode, scalarFirst = o.scalarFirst === true;
  return withBuffers([array], [len], len, undefined, undefined, 0, 'q', (b) => b.change_frames(len / 4, f, t, scalarFirst), 'q');
}

/**
 * `changeFrameVector` over many vectors, 3 numbers each, into a new
 * Float64Array.
 *
 * Throws `TypeError` unless `v` is a Float64Array or Float32Array,
 * `RangeError` for a length that is not a multiple of 3, a NaN or
 * infinite component, or a frame as `changeFrame`.
 *
 * @example changeFrameVectors(new Float64Array([1, 2, 3, 0.5, 0, 0]), 'FLU', 'RDF') // → new Float64Array([-2, -3, 1, -0, -0, 0.5])
 * @param {Float64Array | Float32Array} v
 * @param {FrameName} from
 * @param {FrameName} to
 * @returns {Float64Array}
 */
export function changeFrameVectors(v, from, to) {
  const { array, length: len } = typedNumbers(v, 'v');
  if (len % 3 !== 0) throw notWhole('v', len, 3);
  frames(from, to);
  const f = fromCode, t = toCode;
  return withBuffers([array], [len], len, undefined, undefined, 0, 'v', (b) => b.change_frame_vectors(len / 3, f, t), 'v');
}
