// The rotation conventions of real tools (src/presets.rs): the table of
// presets, read from the core once, and conversions through a preset —
// angles as the tool shows them, quaternions in its component order.

import { raw, built, append, quoted, raise, refusal, outArea, numbers, rotationParts, typeName, distance, mapGet, mapSet } from '../arguments.js';

/** @typedef {import('../rotkit_raw.js').EulerSequenceName} EulerSequenceName */
/** @typedef {import('../rotkit_raw.js').PresetId} PresetId */
/** @typedef {import('../rotkit_raw.js').EulerPresetId} EulerPresetId */
/** @typedef {import('../rotkit_raw.js').QuaternionPresetId} QuaternionPresetId */
/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {readonly [number, number, number] | Float64Array | Float32Array} ShownAnglesInput */
/** @typedef {readonly [number, number, number, number] | Float64Array | Float32Array} QuaternionInput */

/**
 * One tool's rotation conventions. Frozen.
 *
 * - `id`: what the functions here take (`'unity'`, `'three-js'`, …).
 * - `handedness`: `'right'` where the tool's x × y = z, else `'left'`.
 * - `world`: its world axes in direction letters, for its x, y, z in
 *   turn: F/B forward/back, L/R left/right, U/D up/down (`'RUF'` for
 *   Unity: x right, y up, z forward), as `changeFrame` reads them; forward
 *   is the way a model at rest faces, but for Unreal Engine (`'FRU'`, its
 *   actors'; meshes through its glTF importer face +Y, `'LFU'`) and ROS
 *   (`'FLU'`, REP 103's body frame; its world frames are ENU, a quarter turn
 *   about up: see `changeFrame`). Aerospace's NED shows as `'FRD'`
 *   (north = forward, east = right). `null` for a library with no world
 *   (SciPy, MATLAB, Eigen, ADAMS, V-REP).
 * - `quaternionOrder`: `'xyzw'` or `'wxyz'`, the order of its quaternion
 *   components; `null` where it has no quaternion (ADAMS).
 * - `eulerCall`: the call or field its Euler angles are for
 *   (`'Quaternion.Euler(x, y, z)'`); `eulerSequence`: the rotkit sequence
 *   giving its numbers (`'YXZ'`); `shownOrder`: for each angle the tool
 *   shows, in its order, the sign and the axis of the sequence's turn it is
 *   (`'+X+Y+Z'` for Unity's YXZ; `'-Y+Z-X'` for Unreal's FRotator(Pitch,
 *   Yaw, Roll) in sequence ZYX; a proper sequence's repeated axis keeps its
 *   order); `angleUnit`: `'radians'` or `'degrees'`. All four `null` where
 *   it has no Euler angles (glTF, SciPy).
 * - `matrixCall`: the rotation matrix the tool prints (its call or field,
 *   with which 9 numbers); `matrixLayout`: how those 9, in the order it
 *   prints them, read, in `findConventions`' layout names: `'matrix'` for
 *   rotkit's (column vectors, row by row: Unity, Blender, ROS's tf2, MATLAB's
 *   eul2rotm, SciPy, Eigen, CoppeliaSim) or `'matrixTransposed'` for its
 *   transpose (row vectors: DirectXMath, Babylon.js, Unreal; printed by
 *   columns: three.js's `elements`, Godot 4's Basis, glTF; MATLAB's
 *   angle2dcm, a frame transformation). Both `null` where none was checked
 *   (ADAMS).
 * - `passive`: `false` for every tool here (their quaternions have rotkit's
 *   numbers).
 * - `source`: the documentation page its facts come from (for ADAMS, a
 *   note that there is none).
 *
 * @typedef {import('../rotkit_raw.js').PresetFacts & { readonly name: string, readonly handedness: 'right' | 'left',
 *   readonly passive: boolean, readonly source: string }} Preset
 */

/** @type {readonly Preset[] | null} */
let table = null;
/** @type {Map<string, number>} */
const places = new Map();
/** The ids, for messages. */
let ids = '';

const hasOwn = Object.prototype.hasOwnProperty;

/** The table, read from the core at the first call. */
function all() {
  if (table === null) {
    outArea();
    /** @type {Preset[]} */
    const list = [];
    for (let i = 0; ; i++) {
      const o = built(() => raw.preset_info(i), 'presets');
      if (o === undefined) break;
      // Own fields only: a polluted Object.prototype fills no missing one.
      /** @param {string} key */
      const field = (key) => (hasOwn.call(o, key) ? o[key] : null);
      append(list, Object.freeze({
        id: o.id, name: o.name, handedness: o.handedness, world: field('world'),
        quaternionOrder: field('quaternionOrder'), eulerCall: field('eulerCall'), eulerSequence: field('eulerSequence'),
        shownOrder: field('shownOrder'), angleUnit: field('angleUnit'), matrixCall: field('matrixCall'),
        matrixLayout: field('matrixLayout'), passive: o.passive === true, source: o.source,
      }));
      mapSet(places, o.id, i);
    }
    ids = list.map((p) => `'${p.id}'`).join(', ');
    table = Object.freeze(list);
  }
  return table;
}

/**
 * The id among `candidates` nearest to `text` (ignoring case), if near
 * enough to suggest (an edit or two away, or a prefix of it), else ''.
 * @param {string} text @param {readonly Preset[]} candidates
 */
export function nearestId(text, candidates) {
  const lower = text.toLowerCase();
  // As for option keys (two edits, more in long texts), but one in a text of 3, which is more likely a frame.
  const limit = lower.length <= 3 ? 1 : Math.max(2, Math.floor(lower.length / 3));
  let near = '';
  let best = Infinity;
  for (let i = 0; i < candidates.length; i++) {
    const p = candidates[i];
    // Too long or short to be near: not compared (a huge text would take seconds).
    if (Math.abs(p.id.length - lower.length) > limit) continue;
    const d = distance(p.id, lower);
    if (d < best) {
      best = d;
      near = p.id;
    }
  }
  if (best <= limit) return near;
  // A prefix of an id, or an id with more after it: 'unreal', 'babylon', 'unity3d'.
  if (lower.length < 3) return '';
  return candidates.find((p) => p.id.startsWith(lower) || lower.startsWith(p.id))?.id ?? '';
}

/**
 * The place of preset `id` in the table; a TypeError for a non-string, a
 * RangeError naming `param` for an unknown id.
 * @param {unknown} id @param {string} param
 */
function place(id, param) {
  const list = all();
  if (typeof id !== 'string') throw raise('string', { param, got: typeName(id) });
  const i = mapGet(places, id);
  if (i !== undefined) return i;
  const near = nearestId(id, list);
  if (near !== '') throw raise('unknownPresetNear', { param, value: quoted(id), near, ids });
  throw raise('unknownPreset', { param, value: quoted(id), ids });
}

/**
 * Every preset, one frozen object per tool (see `Preset`), in a frozen
 * array: three.js, Babylon.js, Unity, Unreal Engine, Godot, Blender, glTF,
 * ROS, MATLAB, SciPy, Eigen, DirectXMath, aerospace (NED), MSC ADAMS and
 * V-REP / CoppeliaSim. The same array at every call.
 *
 * @example presets().map((p) => p.id).includes('unity') // → true
 * @example preset('blender').quaternionOrder // → 'wxyz'
 * @returns {readonly Preset[]}
 */
export function presets() {
  return all();
}

/**
 * The preset with this id (exact, kebab-case: `'unity'`, `'three-js'`,
 * `'unreal-engine'`, `'directx-math'`, …; see `presets()`).
 *
 * Throws `TypeError` for a non-string, `RangeError` for an unknown id,
 * naming the known ids and the nearest one (`'threejs'`: did you mean
 * `'three-js'`?).
 *
 * @example
 * const { id, name, handedness, world, quaternionOrder, eulerCall, eulerSequence, shownOrder, angleUnit, passive } = preset('unity');
 * ({ id, name, handedness, world, quaternionOrder, eulerCall, eulerSequence, shownOrder, angleUnit, passive }) // → { id: 'unity', name: 'Unity', handedness: 'left', world: 'RUF', quaternionOrder: 'xyzw', eulerCall: 'Quaternion.Euler(x, y, z)', eulerSequence: 'YXZ', shownOrder: '+X+Y+Z', angleUnit: 'degrees', passive: false }
 * preset('unity').source // → 'https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html'
 * @param {PresetId} id
 * @returns {Preset}
 */
export function preset(id) {
  return all()[place(id, 'id')];
}

/**
 * The rotation a tool makes of the Euler angles it shows, `angles` in its
 * order and unit (see the preset's `eulerCall`, `shownOrder` and
 * `angleUnit`: Unity's `Quaternion.Euler(x, y, z)` in degrees, three.js's
 * `new THREE.Euler(x, y, z)` in radians, Unreal's `FRotator(Pitch, Yaw,
 * Roll)` in degrees). The result has the tool's numbers in the tool's own
 * axes — what it stores and what `writeQuaternion` gives back; for a
 * left-handed tool these turn by the left-hand rule in its world. To
 * compare with another tool, move it with `changeFrame(r, fromId, toId)`.
 *
 * Throws `TypeError` for a non-string id or unless `angles` is 3 numbers;
 * `RangeError` for an unknown id, a preset without Euler angles (glTF,
 * SciPy), or a NaN or infinite angle.
 *
 * @example fromShownAngles('unity', [0, 90, 0]).toQuaternion() // → [0, 0.7071, 0, 0.7071]
 * @example fromShownAngles('matlab', [0, Math.PI / 2, 0]).toQuaternion({ scalarFirst: true }) // → [0.7071, 0, 0.7071, 0]
 * @param {EulerPresetId} presetId
 * @param {ShownAnglesInput} angles
 * @returns {Rotation}
 */
export function fromShownAngles(presetId, angles) {
  const p = place(presetId, 'presetId');
  const a = numbers(angles, 3, 'angles');
  const x = a[0], y = a[1], z = a[2];
  const area = outArea();
  if (raw.preset_from_shown_angles(p, x, y, z) < 0) throw refused(p, 'eulerSequence');
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/**
 * The Euler angles a tool shows for `r` (its numbers in the tool's axes),
 * in the tool's order and unit: rotkit's `toEuler` in the preset's
 * sequence, reordered and signed. The ranges are rotkit's (first and third
 * turn in [-π, π], the middle in [-π/2, π/2], or [0, π] for a proper
 * sequence), which can differ from a tool's own (Unity's `eulerAngles` in
 * [0, 360), Eigen's first angle in [0, π]) while making the same rotation;
 * `gimbalLock` is `toEuler`'s flag.
 *
 * Throws `TypeError` for a non-string id or unless `r` is a live
 * `Rotation`, `RangeError` for an unknown id or a preset without Euler
 * angles.
 *
 * @example toShownAngles('unity', fromShownAngles('unity', [30, 45, 60])) // → { angles: [29.999999999999993, 45, 59.99999999999999], gimbalLock: false }
 * @param {EulerPresetId} presetId
 * @param {Rotation} r
 * @returns {{ angles: [number, number, number], gimbalLock: boolean }}
 */
export function toShownAngles(presetId, r) {
  const p = place(presetId, 'presetId');
  rotationParts.write(r, 'r', scratch, 0);
  const area = outArea();
  const status = raw.preset_to_shown_angles(p, scratch[0], scratch[1], scratch[2], scratch[3]);
  if (status < 0) throw refused(p, 'eulerSequence');
  return { angles: [area[0], area[1], area[2]], gimbalLock: status === 1 };
}

/**
 * The rotation of a quaternion written in a tool's component order (the
 * preset's `quaternionOrder`: `[w, x, y, z]` for Blender, MATLAB, Eigen's
 * constructor and aerospace; `[x, y, z, w]` for the others), normalized as
 * `Rotation.fromQuaternion` does.
 *
 * Throws `TypeError` for a non-string id or unless `q` is 4 numbers;
 * `RangeError` for an unknown id, a preset without a quaternion (ADAMS),
 * or a zero, NaN or infinite quaternion.
 *
 * @example readQuaternion('blender', [0, 0, 0, 1]).toQuaternion() // → [0, 0, 1, 0] // 180° about z
 * @param {QuaternionPresetId} presetId
 * @param {QuaternionInput} q
 * @returns {Rotation}
 */
export function readQuaternion(presetId, q) {
  const p = place(presetId, 'presetId');
  const n = numbers(q, 4, 'q');
  const a = n[0], b = n[1], c = n[2], d = n[3];
  const area = outArea();
  if (raw.preset_read_quaternion(p, a, b, c, d) < 0) throw refused(p, 'quaternionOrder');
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/**
 * `r`'s canonical quaternion (w ≥ 0) in a tool's component order (see
 * `readQuaternion`), a plain array of 4 numbers.
 *
 * Throws `TypeError` for a non-string id or unless `r` is a live
 * `Rotation`, `RangeError` for an unknown id or a preset without a
 * quaternion.
 *
 * @example writeQuaternion('blender', Rotation.identity()) // → [1, 0, 0, 0]
 * @param {QuaternionPresetId} presetId
 * @param {Rotation} r
 * @returns {[number, number, number, number]}
 */
export function writeQuaternion(presetId, r) {
  const p = place(presetId, 'presetId');
  rotationParts.write(r, 'r', scratch, 0);
  const area = outArea();
  if (raw.preset_write_quaternion(p, scratch[0], scratch[1], scratch[2], scratch[3]) < 0) throw refused(p, 'quaternionOrder');
  return [area[0], area[1], area[2], area[3]];
}

/** A rotation's quaternion, read before a raw call. */
const scratch = new Float64Array(4);

/**
 * The core's refusal for preset `p`: about the preset itself (naming
 * `presetId`) where it lacks `part`, else about the numbers (naming them).
 * @param {number} p @param {'eulerSequence' | 'quaternionOrder'} part
 */
function refused(p, part) {
  return refusal(undefined, undefined, all()[p][part] === null ? 'presetId' : undefined);
}

/** The presets with a world frame, for `changeFrame`'s suggestions. */
export function worldPresets() {
  const list = all();
  /** @type {Preset[]} */
  const world = [];
  for (let i = 0; i < list.length; i++) if (list[i].world !== null) append(world, list[i]);
  return world;
}
