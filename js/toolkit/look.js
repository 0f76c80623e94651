// Orienting things: `lookAt` (the rotation that makes a body look along a
// direction, three.js `Object3D.lookAt`, Unity `Quaternion.LookRotation`)
// and `rotateTowards` (a bounded step, three.js
// `Quaternion.rotateTowards`), over src/look.rs. The names of the body
// axes and their presets are the wasm's (src/wasm/toolkit/look.rs).

import { numbers, number, options, NO_OPTIONS, raise, ok, outArea, raw, built, rotationParts, toolkitOptionTypes, typeName, quoted, mapGet, mapSet } from '../arguments.js';

/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {import('../index.js').Vector3Input} Vector3Input */
/** @typedef {import('../rotkit_raw.js').LookAtOptions} LookAtOptions */
/** @typedef {import('../rotkit_raw.js').LookAxesPair} LookAxesPair */
/** @typedef {import('../rotkit_raw.js').LookAxesName} LookAxesName */
/** @typedef {import('../rotkit_raw.js').SignedAxisName} SignedAxisName */

/** @type {Map<string, number> | null} The signed axes' codes by name. */
let axisCodes = null;
/** @type {Map<string, number>} The presets' codes (6 · forward + up) by name. */
let presetCodes = new Map();

/** The name → code object `o` as a Map, by index (`new Map(entries)` would call an iterator a page may replace). @param {Record<string, number>} o */
function codeMap(o) {
  const m = new Map();
  const keys = Object.keys(o);
  for (let i = 0; i < keys.length; i++) mapSet(m, keys[i], o[keys[i]]);
  return m;
}

/** Reads the wasm's tables of names once. */
function names() {
  if (axisCodes === null) {
    outArea();
    presetCodes = codeMap(built(() => raw.look_axes_names(true), 'lookAt'));
    axisCodes = codeMap(built(() => raw.look_axes_names(false), 'lookAt'));
  }
  return axisCodes;
}

/** The names of `m`, quoted, for a message. @param {Map<string, number>} m */
const listed = (m) => [...m.keys()].map((k) => `'${k}'`).join(', ');

/** What `opts.axes` takes, for messages. */
const presetChoices = () => `${listed((names(), presetCodes))} or { forward, up }`;

// `opts.axes.forward` / `.up`: a signed axis name → its code.
toolkitOptionTypes.signedAxis = {
  check(v, key, param) {
    const codes = names();
    if (typeof v !== 'string') throw raise('optionType', { param, key, type: `one of ${listed(codes)}`, got: typeName(v) });
    const c = mapGet(codes, v);
    if (c === undefined) throw raise('optionValue', { param, key, value: quoted(v), choices: listed(codes) });
    return c;
  },
  choices: () => listed(names()),
};

/** The axes `lookAt` takes without `opts.axes` (6: see src/wasm/toolkit/look.rs). */
const DEFAULT_AXES = Object.freeze({ forward: 6, up: 0 });

// `opts.axes`: a preset name or a `{ forward, up }` pair → their codes, `{ forward, up }`.
toolkitOptionTypes.lookAxes = {
  check(v, key, param) {
    const choices = presetChoices();
    if (typeof v === 'string') {
      const c = mapGet(presetCodes, v);
      if (c === undefined) throw raise('optionValue', { param, key, value: quoted(v), choices });
      return { forward: Math.floor(c / 6), up: c % 6 };
    }
    if (typeof v !== 'object' || v === null) throw raise('optionType', { param, key, type: `one of ${choices}`, got: typeName(v) });
    const pair = options(v, 'LookAxesPair', `${param}.${key}`);
    return { forward: pair.forward, up: pair.up };
  },
  choices: presetChoices,
};

/**
 * The rotation that makes a body look along `forward`: it turns the
 * body's forward axis to point exactly along `forward` and its up axis as
 * close as possible to `up` (into the plane of `forward` and `up`, on
 * `up`'s side). Only directions matter (any non-zero finite lengths).
 *
 * Which body axes are forward and up is `opts.axes`:
 * - `'object'` (default): +Z forward, +Y up. three.js `Object3D.lookAt`
 *   for meshes and groups, the front of a glTF asset.
 * - `'camera'`: −Z forward, +Y up. three.js cameras and lights, glTF
 *   cameras, OpenGL `gluLookAt` (whose view matrix is this rotation's
 *   inverse).
 * - `'ros'`: +X forward, +Z up (REP 103).
 * - `'unity'`: `Quaternion.LookRotation(forward, upwards)`: the same
 *   numbers as `'object'` (feed it Unity's own components; converting
 *   Unity data to a right-handed frame is a separate step).
 * - `{ forward: '+X', up: '-Z' }`: any two perpendicular signed axes
 *   (`'+X'`, `'-X'`, `'+Y'`, `'-Y'`, `'+Z'`, `'-Z'`).
 *
 * `up` defaults to the body's own up axis as a world direction: `[0, 1, 0]`
 * for `'object'`, `'camera'` and `'unity'` (three.js's `Object3D.DEFAULT_UP`),
 * `[0, 0, 1]` for `'ros'`. Pass `undefined` to keep it when giving `opts`.
 *
 * From three.js: an object at `position` with an untransformed parent,
 * after `obj.lookAt(target)`, has `obj.quaternion` =
 * `lookAt(target − position, obj.up)`; for a camera,
 * `lookAt(target − position, camera.up, { axes: 'camera' })`.
 *
 * Where `up` is parallel or antiparallel to `forward` (their cross
 * product is exactly zero) the roll is undefined: the result is then the
 * smallest rotation taking the forward axis to `forward`
 * (`Rotation.fromUnitVectors`), and the body still looks exactly along
 * `forward`. (three.js nudges the direction by 1e-4 there, so it looks
 * about 1e-4 rad off.) A nearly parallel `up` keeps its roll: every digit
 * of it is used, at any scales (an `up` off `forward` by 1e-300 of its
 * length too).
 *
 * Throws `TypeError` unless `forward` and `up` are 3 numbers or `opts` has
 * only `axes`, or for an `opts.axes` of the wrong type; `RangeError` for a
 * zero or non-finite `forward` or `up` (naming it), an unknown preset or
 * axis name, or axes that are not perpendicular (naming `opts.axes`).
 *
 * @example lookAt([1, 0, 0]).toQuaternion() // → [0, 0.7071, 0, 0.7071] // +Z turned to +X
 * @example lookAt([0, 0, -5], undefined, { axes: 'camera' }).toQuaternion() // → [0, 0, 0, 1]
 * @example lookAt([0, 1, 0], undefined, { axes: 'ros' }).toQuaternion() // → [0, 0, 0.7071, 0.7071]
 * @example lookAt([0, 1, 0]).apply([0, 0, 1]) // → [0, 1, 0] // straight up, the smallest turn
 * @param {Vector3Input} forward
 * @param {Vector3Input} [up]
 * @param {LookAtOptions} [opts]
 * @returns {Rotation}
 */
export function lookAt(forward, up, opts) {
  const f = numbers(forward, 3, 'forward');
  const fx = f[0], fy = f[1], fz = f[2];
  let ux = 0, uy = 0, uz = 0;
  if (up !== undefined) {
    const u = numbers(up, 3, 'up');
    ux = u[0]; uy = u[1]; uz = u[2];
  }
  const o = opts === undefined ? NO_OPTIONS : options(opts, 'LookAtOptions');
  const { forward: fa, up: ua } = /** @type {{ forward: number, up: number }} */ (o.axes ?? DEFAULT_AXES);
  const area = outArea();
  ok(raw.look_at(fx, fy, fz, ux, uy, uz, fa, ua, up === undefined));
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}

/** The two rotations' quaternions, read from the rotations (no user code runs). */
const pair = new Float64Array(8);

/**
 * A step from `from` towards `to` along the shortest arc, turning by at
 * most `maxAngle` radians (three.js `Quaternion.rotateTowards`): where `to`
 * is within `maxAngle` (`Infinity` included) the result is `to`, bit for bit;
 * otherwise the rotation `maxAngle` from `from` on the way to `to`. The
 * distance is `from.angleTo(to)` (atan2-based, exact for tiny angles,
 * where three.js's `2·acos(|a·b|)` has no digits left below about 1e-8
 * rad).
 *
 * Throws `TypeError` unless `from` and `to` are `Rotation`s and `maxAngle`
 * a number; `RangeError` for a negative or NaN `maxAngle` (three.js
 * slerps away from `to` for a negative step, a different operation).
 *
 * @example rotateTowards(Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1), 0.25).magnitude() // → 0.25
 * @example rotateTowards(Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1), Infinity).toAxisAngle() // → { axis: [0, 0, 1], angle: 1 }
 * @param {Rotation} from
 * @param {Rotation} to
 * @param {number} maxAngle radians, ≥ 0
 * @returns {Rotation}
 */
export function rotateTowards(from, to, maxAngle) {
  rotationParts.write(from, 'from', pair, 0);
  rotationParts.write(to, 'to', pair, 4);
  const m = number(maxAngle, 'maxAngle');
  const area = outArea();
  ok(raw.rotate_towards(pair[0], pair[1], pair[2], pair[3], pair[4], pair[5], pair[6], pair[7], m));
  return rotationParts.make(area[0], area[1], area[2], area[3]);
}
