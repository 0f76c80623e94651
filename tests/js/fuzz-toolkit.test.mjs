// Seeded fuzzing of rotkit/toolkit's JavaScript API, as tests/js/fuzz.test.mjs
// fuzzes the conversions: every toolkit function, constructor and method of
// a set or an interpolator, called with valid arguments of which some are
// swapped for hostile ones (NaN, ±Infinity, huge and subnormal numbers, wrong
// lengths, integer and byte typed arrays, Proxies whose length changes,
// getters that call rotkit and throw, non-objects, misspelt options).
//
// Every call must EITHER return a well-formed result (rotations unit and
// canonical, no NaN in any number it returns) OR throw rotkit's own
// TypeError or RangeError (it has a `kind`). Anything else (above all a
// WebAssembly.RuntimeError, a Rust panic, or an engine error such as
// "x is not iterable") is a violation; the module must still convert
// afterwards. Violations are gathered, one per kind, with the call's name
// and arguments.
//
// ROTKIT_FUZZ_SEED=<n> and ROTKIT_FUZZ_CALLS=<n> override the defaults.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { mulberry32 } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const k = require('../../pkg/toolkit');
const { Rotation, Rotations, Slerp, RotationSpline, DavenportAxes } = k;

const SEED = Number(process.env.ROTKIT_FUZZ_SEED ?? 0x70017) >>> 0;
const CALLS = Number(process.env.ROTKIT_FUZZ_CALLS ?? 30_000);
const rand = mulberry32(SEED);
const pick = (a) => a[Math.floor(rand() * a.length)];
const signed = () => 2 * rand() - 1;

// ---- values --------------------------------------------------------------------

const HOSTILE_NUMBERS = [NaN, Infinity, -Infinity, -0, 0, 1e308, -1e308, 5e-324, 1e-300, 2 ** 24, 2 ** 32 + 1, 1e6];
const numbers = (n) => Array.from({ length: n }, signed);
const unitQuaternions = (n) => {
  const q = new Float64Array(4 * n);
  for (let i = 0; i < q.length; i++) q[i] = signed() || 0.5;
  return q;
};
const rotation = () => Rotation.fromQuaternion([signed(), signed(), signed(), signed() || 1]);
const set = (n = 1 + Math.floor(rand() * 4)) => Rotations.fromQuaternions(unitQuaternions(n));
const times = (n) => Array.from({ length: n }, (_, i) => i + 0.5 * rand());

/** A getter that calls rotkit and then throws, on element 1 of an array of `n` numbers. */
function throwingGetter(n) {
  const a = numbers(n);
  Object.defineProperty(a, 1, {
    get() {
      Rotation.fromEuler('ZYX', [1, 2, 3]).toMatrix();
      throw new Error('a getter of the caller');
    },
  });
  return a;
}

/** Something that should not be where `good` is, of a like shape where possible. */
function hostile(good) {
  const n = typeof good === 'object' && good !== null && 'length' in good ? good.length : 3;
  switch (Math.floor(rand() * 14)) {
    case 0: return pick(HOSTILE_NUMBERS);
    case 1: return Array.from({ length: n }, () => pick(HOSTILE_NUMBERS));
    case 2: return numbers(Math.max(0, n + pick([-1, 1, 2])));
    case 3: return new (pick([Int32Array, Uint8Array, Uint8ClampedArray, BigInt64Array]))(n);
    case 4: return new Float32Array(numbers(n).map((x) => x * pick([1, 1e-40, 3e38])));
    case 5: return new Proxy(numbers(n), { get: (t, p) => (p === 'length' ? pick([n, 1e7, -1, NaN]) : t[p]) });
    case 6: return throwingGetter(Math.max(2, n));
    case 7: return pick([null, undefined, true, 'ZYX', 'x'.repeat(1e5), {}, [], () => 1, Symbol('s'), 10n]);
    case 8: return numbers(n).map((x) => x * 1e-200);
    case 9: return numbers(n).map((x) => x * 1e200);
    case 10: return pick([rotation(), set(), set(0)]);
    case 11: return { degree: true, weights: [1], seed: -1, decimals: 99, axes: 'nope', boundary: 'x' };
    case 12: return [numbers(3), numbers(2), 'a'];
    default: return Object.freeze(numbers(n));
  }
}

// ---- the calls --------------------------------------------------------------------
// Each: a name, the valid arguments, and how to call with them (methods
// through their prototype, so that a hostile `this` reaches them too).

const seq = () => pick(['ZYX', 'xyz', 'ZXZ', 'yzy', 'XYZ']);
const frame = () => pick(['FLU', 'RUF', 'ENU', 'NED', 'RDF', 'FRD']);
const presetId = () => pick(k.presets().map((p) => p.id));
const options = (o) => (rand() < 0.5 ? o : undefined);

const CASES = [
  ['alignVectors', () => [numbers(6), numbers(6), options({ weights: [1, 2] })], (a, b, o) => k.alignVectors(a, b, o)],
  ['alignVectors (vectors)', () => [[numbers(3), numbers(3)], [numbers(3), numbers(3)], options({ weights: [Infinity, 1] })], (a, b, o) => k.alignVectors(a, b, o)],
  ['mean', () => [unitQuaternions(3), options({ weights: [1, 2, 3] })], (q, o) => k.mean(q, o)],
  ['mean (Rotations)', () => [[rotation(), rotation()]], (r) => k.mean(r)],
  ['Slerp', () => [times(3), set(3)], (t, r) => new Slerp(t, r)],
  ['Slerp.at', () => [rand() * 2], (t) => new Slerp([0, 1, 2], set(3)).at(t)],
  ['Slerp.atTimes', () => [times(4).map((x) => x / 2)], (t) => new Slerp([0, 1, 2], set(3)).atTimes(t)],
  ['RotationSpline', () => [times(4), set(4)], (t, r) => new RotationSpline(t, r)],
  ['RotationSpline.at', () => [rand() * 3], (t) => new RotationSpline([0, 1, 2, 3], set(4)).at(t)],
  ['RotationSpline.angularRate', () => [rand() * 3], (t) => new RotationSpline([0, 1, 2, 3], set(4)).angularRate(t)],
  ['RotationSpline.angularAcceleration', () => [[0.5, 1.5]], (t) => new RotationSpline([0, 1, 2, 3], set(4)).angularAcceleration(t)],
  ['fromDavenport', () => [[[0, 0, 1], [0, 1, 0], [1, 0, 0]], pick(['i', 'e', 'intrinsic']), numbers(3), options({ degrees: true })], (a, o, t, p) => k.fromDavenport(a, o, t, p)],
  ['toDavenport', () => [rotation(), [[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e', options({ degrees: true })], (r, a, o, p) => k.toDavenport(r, a, o, p)],
  ['DavenportAxes.quaternionsFromAngles', () => [new Float64Array(numbers(6))], (t) => new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'e').quaternionsFromAngles(t)],
  ['DavenportAxes.anglesFromQuaternions', () => [unitQuaternions(2)], (q) => new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i').anglesFromQuaternions(q)],
  ['changeFrame', () => [rotation(), frame(), frame()], (r, a, b) => k.changeFrame(r, a, b)],
  ['changeFrameVector', () => [numbers(3), frame(), frame()], (v, a, b) => k.changeFrameVector(v, a, b)],
  ['changeFrames', () => [unitQuaternions(2), frame(), frame()], (q, a, b) => k.changeFrames(q, a, b)],
  ['changeFrameVectors', () => [new Float64Array(numbers(6)), frame(), frame()], (v, a, b) => k.changeFrameVectors(v, a, b)],
  ['fromShownAngles', () => [presetId(), numbers(3)], (p, a) => k.fromShownAngles(p, a)],
  ['toShownAngles', () => [presetId(), rotation()], (p, r) => k.toShownAngles(p, r)],
  ['readQuaternion', () => [presetId(), numbers(4)], (p, q) => k.readQuaternion(p, q)],
  ['writeQuaternion', () => [presetId(), rotation()], (p, r) => k.writeQuaternion(p, r)],
  ['lookAt', () => [numbers(3), options(numbers(3)), options({ axes: pick(['ros', 'opengl', 'unity']) })], (f, u, o) => k.lookAt(f, u, o)],
  ['rotateTowards', () => [rotation(), rotation(), rand() * 4], (a, b, t) => k.rotateTowards(a, b, t)],
  ['fromMrp', () => [numbers(3)], (p) => k.fromMrp(p)],
  ['toMrp', () => [rotation()], (r) => k.toMrp(r)],
  ['pow', () => [rotation(), 4 * signed()], (r, t) => k.pow(r, t)],
  ['findConventions', () => [numbers(3), { quaternion: numbers(4) }, options({ decimals: 3 })], (a, e, o) => k.findConventions(a, e, o)],
  ['Rotations.fromQuaternions', () => [unitQuaternions(2), options({ scalarFirst: true })], (q, o) => Rotations.fromQuaternions(q, o)],
  ['Rotations.fromEuler', () => [seq(), new Float64Array(numbers(6)), options({ degrees: true })], (s, a, o) => Rotations.fromEuler(s, a, o)],
  ['Rotations.fromMatrices', () => [new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1])], (m) => Rotations.fromMatrices(m)],
  ['Rotations.fromAxisAngles', () => [new Float64Array(numbers(8))], (v) => Rotations.fromAxisAngles(v)],
  ['Rotations.fromRotationVectors', () => [new Float64Array(numbers(6))], (v) => Rotations.fromRotationVectors(v)],
  ['Rotations.random', () => [Math.floor(rand() * 5), options({ seed: 7 })], (n, o) => Rotations.random(n, o)],
  ['Rotations.fromRotations', () => [[rotation(), rotation()]], (r) => Rotations.fromRotations(r)],
  ['Rotations#at', () => [set(), Math.floor(rand() * 6) - 3], (s, i) => Rotations.prototype.at.call(s, i)],
  ['Rotations#slice', () => [set(), 1, 3], (s, a, b) => Rotations.prototype.slice.call(s, a, b)],
  ['Rotations#concat', () => [set(), set(), rotation()], (s, a, b) => Rotations.prototype.concat.call(s, a, b)],
  ['Rotations#multiply', () => [set(), pick([rotation(), set(1)])], (s, o) => Rotations.prototype.multiply.call(s, o)],
  ['Rotations#apply', () => [set(1), new Float64Array(numbers(6))], (s, v) => Rotations.prototype.apply.call(s, v)],
  ['Rotations#magnitude', () => [set(), options({ degrees: true })], (s, o) => Rotations.prototype.magnitude.call(s, o)],
  ['Rotations#mean', () => [set(), options({ weights: [1, 1, 1, 1].slice(0, 1) })], (s, o) => Rotations.prototype.mean.call(s, o)],
  ['Rotations#toEuler', () => [set(), seq(), options({ degrees: true })], (s, q, o) => Rotations.prototype.toEuler.call(s, q, o)],
  ['Rotation#magnitude', () => [rotation(), options({ degrees: true })], (r, o) => Rotation.prototype.magnitude.call(r, o)],
  ['Rotation#equals', () => [rotation(), rotation(), rand()], (r, s, t) => Rotation.prototype.equals.call(r, s, t)],
];

// ---- checking -----------------------------------------------------------------------

const unit = (q, at) => {
  const [x, y, z, w] = [q[at], q[at + 1], q[at + 2], q[at + 3]];
  return Math.abs(Math.hypot(x, y, z, w) - 1) < 1e-12 && w >= 0;
};

/** Why `v` is malformed, or '' (rotations unit and canonical, no NaN anywhere). */
function malformed(v, depth = 0) {
  if (typeof v === 'number') return Number.isNaN(v) ? 'a NaN' : '';
  if (v instanceof Rotation) return unit(v.toQuaternion(), 0) ? '' : 'a Rotation that is not a canonical unit quaternion';
  if (v instanceof Rotations) {
    const q = v.toQuaternions();
    for (let i = 0; i < q.length; i += 4) if (!unit(q, i)) return 'a Rotations item that is not a canonical unit quaternion';
    return '';
  }
  if (ArrayBuffer.isView(v)) return Array.prototype.some.call(v, Number.isNaN) ? 'a NaN in a typed array' : '';
  if (v === null || typeof v !== 'object' || depth > 3) return '';
  for (const x of Object.values(v)) {
    const why = malformed(x, depth + 1);
    if (why) return why;
  }
  return '';
}

/** An argument for a message. */
function shown(a) {
  try {
    if (typeof a === 'string') return JSON.stringify(a.length > 24 ? `${a.slice(0, 24)}…` : a);
    if (ArrayBuffer.isView(a)) return `${a.constructor.name}(${a.length})`;
    return String(a).slice(0, 60);
  } catch {
    return '(unprintable)';
  }
}

test(`${CALLS} seeded toolkit calls (seed ${SEED}) return well-formed results or throw rotkit's own errors`, () => {
  const violations = new Map();
  for (let i = 0; i < CALLS; i++) {
    const [name, make, call] = pick(CASES);
    const args = make().map((a) => (rand() < 0.3 ? hostile(a) : a));
    let why;
    try {
      why = malformed(call(...args));
      if (why) why = `malformed result: ${why}`;
    } catch (e) {
      const ours = (e instanceof TypeError || e instanceof RangeError) && Object.hasOwn(e, 'kind') && e.message.length > 0;
      if (!ours) why = `${e?.constructor?.name}: ${String(e?.message).slice(0, 120)}`;
    }
    if (why && !violations.has(`${name}: ${why}`)) violations.set(`${name}: ${why}`, `${name}(${args.map(shown).join(', ')})`);
  }
  // The module still converts after all of that.
  assert.deepEqual(Rotation.fromEuler('ZYX', [0, 0, Math.PI / 2]).toQuaternion(), Rotation.fromAxisAngle([1, 0, 0], Math.PI / 2).toQuaternion());
  assert.deepEqual([...violations].map(([kind, call]) => `${kind}\n    ${call}`), []);
});
