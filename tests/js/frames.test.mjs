// Coordinate frames from JavaScript (the toolkit's changeFrame family):
// the JSDoc examples, bit-exact round trips over all 48 frames, agreement
// with three.js's matrix products (P R Pᵀ), the handedness flip, preset ids
// as their tools' world frames, every error with its message and class,
// and hostile inputs.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import * as THREE from 'three';
import { thrown } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation, changeFrame, changeFrameVector, changeFrames, changeFrameVectors, presets, randomQuaternions } = require('../../pkg/node/toolkit/rotkit.cjs');

const S = Math.SQRT1_2;
const near = (a, b, tol, what) => {
  assert.equal(a.length, b.length, what);
  for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= tol, `${what}: [${a}] vs [${b}]`);
};
const bits = (v) => Array.from(new Float64Array(v), (x) => new BigUint64Array(new Float64Array([x]).buffer)[0]);

/** The 48 frames in signed-axis spelling, and some in letters. */
const FRAMES = [];
for (const p of [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]]) {
  for (let mask = 0; mask < 8; mask++) FRAMES.push(p.map((a, k) => `${mask >> k & 1 ? '-' : '+'}${'XYZ'[a]}`).join(''));
}
const LETTERS = ['FLU', 'RUF', 'NED', 'ENU', 'RDF', 'RUB', 'FRU', 'LUF', 'LBU', 'frd', 'Enu'];

/** The frame's axes as matrix columns in the reference (frame → reference coordinates), row-major. */
function basis(frame) {
  const m = new Array(9).fill(0);
  for (let k = 0; k < 3; k++) {
    const sign = frame[2 * k] === '-' ? -1 : 1;
    m[3 * 'XYZ'.indexOf(frame[2 * k + 1].toUpperCase()) + k] = sign;
  }
  return m;
}
const three3 = (rowMajor) => new THREE.Matrix3().set(...rowMajor);
const rows = (m) => { const e = m.elements; return [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]; };

test('the JSDoc examples give what they say', () => {
  const left = changeFrame(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true }), 'ros', 'unity').toQuaternion();
  near(left, [0, -S, 0, S], 2.3e-16, 'changeFrame');
  assert.deepEqual(changeFrameVector([1, 2, 3], 'NED', 'ENU'), [2, 1, -3]);
  assert.deepEqual(changeFrameVector([1, 2, 0], 'ros', 'unity'), [-2, 0, 1]);
  assert.deepEqual(changeFrames(new Float64Array([0.5, 0.5, 0.5, 0.5]), 'FLU', 'RUF'), new Float64Array([0.5, -0.5, -0.5, 0.5]));
  assert.deepEqual(changeFrameVectors(new Float64Array([1, 2, 3, 0.5, 0, 0]), 'FLU', 'RDF'), new Float64Array([-2, -3, 1, -0, -0, 0.5]));
  // The sign flips are exact, zeros included.
  assert.deepEqual(changeFrames(new Float64Array([0, 0, 0.6, 0.8]), 'FLU', 'RUF'), new Float64Array([0, -0.6, -0, 0.8]));
});

test('P R Pᵀ as three.js multiplies it, over every pair of frames; vectors are P v', () => {
  let worst = 0;
  const q = randomQuaternions(48 * 48, { seed: 5 });
  for (let i = 0; i < 48; i++) {
    for (let j = 0; j < 48; j++) {
      const at = 4 * (48 * i + j);
      const r = Rotation.fromQuaternion(q.subarray(at, at + 4));
      const [a, b] = [FRAMES[i], FRAMES[j]];
      // P = Bᵀ A: from a's coordinates to b's.
      const P = three3(basis(b)).transpose().multiply(three3(basis(a)));
      const want = rows(P.clone().multiply(three3(r.toMatrix())).multiply(P.clone().transpose()));
      const got = changeFrame(r, a, b).toMatrix();
      for (let k = 0; k < 9; k++) worst = Math.max(worst, Math.abs(got[k] - want[k]));
      const v = [0.25, -3, 7e-300];
      const pv = new THREE.Vector3(...v).applyMatrix3(P);
      assert.deepEqual(changeFrameVector(v, a, b), [pv.x, pv.y, pv.z], `${a} → ${b}`);
    }
  }
  // The matrices themselves round (rotkit's toMatrix against itself permuted: a few ulps).
  assert.ok(worst < 1e-15, `worst ${worst}`);
});

test('round trips are bit-exact, single and batch, letters and presets included', () => {
  const names = [...FRAMES, ...LETTERS, ...presets().filter((p) => p.world !== null).map((p) => p.id)];
  const q = randomQuaternions(200, { seed: 8 });
  for (let i = 0; i < 200; i++) {
    const r = Rotation.fromQuaternion(q.subarray(4 * i, 4 * i + 4));
    const a = names[i % names.length], b = names[(7 * i + 3) % names.length];
    const there = changeFrame(r, a, b);
    assert.deepEqual(bits(changeFrame(there, b, a).toQuaternion()), bits(r.toQuaternion()), `${a} → ${b} → ${a}`);
    const v = [q[4 * i] * 1e300, q[4 * i + 1], q[4 * i + 2] * 1e-300];
    assert.deepEqual(bits(changeFrameVector(changeFrameVector(v, a, b), b, a)), bits(v));
  }
  // Batches map the numbers as given (not unit, either sign) and come back exactly.
  const raw = new Float64Array(400).map((_, i) => Math.sin(i * 1.7) * 10 ** ((i % 7) - 3));
  for (const [a, b] of [['FLU', 'RUF'], ['NED', 'ENU'], ['unity', 'blender'], ['+Z-X-Y', 'aerospace']]) {
    for (const scalarFirst of [false, true]) {
      const there = changeFrames(raw, a, b, { scalarFirst });
      assert.deepEqual(changeFrames(there, b, a, { scalarFirst }), raw, `${a} ⇄ ${b}`);
    }
    assert.deepEqual(changeFrameVectors(changeFrameVectors(raw.subarray(0, 399), a, b), b, a), raw.subarray(0, 399));
  }
});

test('the batch is the single form, item by item; scalarFirst moves w; Float32Array is read as f64', () => {
  const q = randomQuaternions(300, { seed: 2 });
  const qf = randomQuaternions(300, { seed: 2, scalarFirst: true });
  const out = changeFrames(q, 'FLU', 'unreal-engine');
  const outFirst = changeFrames(qf, 'FLU', 'unreal-engine', { scalarFirst: true });
  for (let i = 0; i < 300; i++) {
    const one = changeFrame(Rotation.fromQuaternion(q.subarray(4 * i, 4 * i + 4)), 'FLU', 'unreal-engine').toQuaternion();
    assert.deepEqual(Array.from(out.subarray(4 * i, 4 * i + 4)), one);
    assert.deepEqual(Array.from(outFirst.subarray(4 * i, 4 * i + 4)), [one[3], one[0], one[1], one[2]]);
  }
  const v = new Float32Array([1.1, 2.2, 3.3]);
  assert.deepEqual(changeFrameVectors(v, 'FLU', 'RUF'), new Float64Array([-v[1], v[2], v[0]]));
  assert.deepEqual(changeFrameVector(v, 'FLU', 'RUF'), [-v[1], v[2], v[0]]);
  assert.deepEqual(changeFrames(new Float64Array(0), 'FLU', 'RUF'), new Float64Array(0));
  assert.deepEqual(changeFrameVectors(new Float32Array(0), 'FLU', 'RUF'), new Float64Array(0));
});

test('across handedness the sense flips: axis −P·axis, same angle; same handedness carries the axis', () => {
  const r = Rotation.fromAxisAngle([0.6, 0, 0.8], 50, { degrees: true });
  const lh = changeFrame(r, 'FLU', 'RUF').toAxisAngle({ degrees: true });
  // P(0.6, 0, 0.8) in RUF = (−0, 0.8, 0.6); the left-handed result turns about its negation.
  near(lh.axis, [0, -0.8, -0.6], 1e-15, 'axis');
  assert.ok(Math.abs(lh.angle - 50) < 1e-12);
  const rh = changeFrame(r, 'FLU', 'ENU').toAxisAngle({ degrees: true });
  near(rh.axis, [0, 0.6, 0.8], 1e-15, 'axis');
  // Physically: Unity's Quaternion.Euler(0, 90, 0) turns forward to the right; in three.js's
  // axes (x left, y up, z forward) that is forward to −x, a right-handed −90° about up.
  const yaw = Rotation.fromAxisAngle([0, 1, 0], 90, { degrees: true });
  assert.deepEqual(yaw.apply([0, 0, 1]).map(Math.round), [1, 0, 0]);
  const inThree = changeFrame(yaw, 'unity', 'three-js');
  near(inThree.apply([0, 0, 1]), [-1, 0, 0], 1e-15, 'forward → right');
  near(inThree.toQuaternion(), [0, -S, 0, S], 2.3e-16, 'about y by −90°');
  // Identity and a frame to itself change nothing.
  for (const f of ['FLU', 'RUF', 'unity', '-Z+X-Y']) assert.deepEqual(changeFrame(r, f, f).toQuaternion(), r.toQuaternion());
});

test('preset ids are their world frames; spellings of one frame agree', () => {
  const r = Rotation.fromEuler('XYZ', [0.3, -0.2, 1.1]);
  for (const p of presets()) {
    if (p.world === null) continue;
    assert.deepEqual(changeFrame(r, 'FLU', p.id).toQuaternion(), changeFrame(r, 'FLU', p.world).toQuaternion(), p.id);
  }
  assert.deepEqual(changeFrame(r, 'ros', 'aerospace').toQuaternion(), changeFrame(r, '+X+Y+Z', 'frd').toQuaternion());
  assert.deepEqual(changeFrameVector([1, 2, 3], 'NED', 'FRD'), [1, 2, 3]);
  assert.deepEqual(changeFrameVector([1, 2, 3], 'enu', '-Y+X+Z'), [1, 2, 3]);
});

const FRAME_TAIL = "write where the frame's x, y and z axes point, as three signed axes of a common reference (e.g. '+X-Z+Y') or three letters of F/B, L/R, U/D, N/S, E/W (e.g. 'FLU', 'NED', 'RUB'), where F = +X, L = +Y, U = +Z, N = F, E = R";

test('every error names its parameter, quotes the text, and has the right class', () => {
  const r = Rotation.identity();
  const cases = [
    [() => changeFrame(r, 'FLX', 'RUF'), RangeError, 'invalidFrame', 'from', `from: 'FLX' is not a coordinate frame (unknown letter: the letters are F/B, L/R, U/D, N/S, E/W); ${FRAME_TAIL}`],
    [() => changeFrame(r, 'FLU', 'NSU'), RangeError, 'invalidFrame', 'to', `to: 'NSU' is not a coordinate frame (repeated axis: two point along one line and none along Y (L/R, W/E)); ${FRAME_TAIL}`],
    [() => changeFrame(r, 'FLU', ' FLU'), RangeError, 'invalidFrame', 'to', `to: ' FLU' is not a coordinate frame (whitespace: trim the text first); ${FRAME_TAIL}`],
    [() => changeFrame(r, '+X+Y*Z', 'FLU'), RangeError, 'invalidFrame', 'from', /^from: '\+X\+Y\*Z' is not a coordinate frame \(bad sign/],
    [() => changeFrame(r, '+X+Y+Q', 'FLU'), RangeError, 'invalidFrame', 'from', /\(unknown axis/],
    [() => changeFrame(r, '', 'FLU'), RangeError, 'invalidFrame', 'from', /^from: '' is not a coordinate frame \(length: it must be 3 letters or 3 signed axes\)/],
    [() => changeFrame(r, 'FLU', 'scipy'), RangeError, 'invalidFrame', 'to', `to: 'scipy' is not a coordinate frame (a preset without world axes, as math libraries have none); ${FRAME_TAIL}`],
    [() => changeFrame(r, 'Unity', 'FLU'), RangeError, 'frameNear', 'from', "from: 'Unity' is not a coordinate frame (length: it must be 3 letters or 3 signed axes), nor a preset id; did you mean 'unity'?"],
    [() => changeFrame(r, 'FLU', 'threejs'), RangeError, 'frameNear', 'to', /^to: 'threejs' is not a coordinate frame \(length: .*\), nor a preset id; did you mean 'three-js'\?$/],
    [() => changeFrame(r, 'ROS', 'FLU'), RangeError, 'frameNear', 'from', /unknown letter.*did you mean 'ros'\?$/],
    [() => changeFrame(r, 'FRS', 'FLU'), RangeError, 'invalidFrame', 'from', /^from: 'FRS' is not a coordinate frame \(repeated axis/],
    [() => changeFrame(r, 'FLU', 'unreal'), RangeError, 'frameNear', 'to', /did you mean 'unreal-engine'\?$/],
    [() => changeFrame(r, 'FLU', 'matlab'), RangeError, 'invalidFrame', 'to', /^to: 'matlab' is not a coordinate frame \(a preset without world axes/],
    [() => changeFrame(r, 'x'.repeat(1e6), 'FLU'), RangeError, 'invalidFrame', 'from', /^from: 'x{24}…' is not a coordinate frame \(length/],
    [() => changeFrame(r, 42, 'FLU'), TypeError, 'string', 'from', 'from must be a string, got number'],
    [() => changeFrame(r, 'FLU', new String('FLU')), TypeError, 'string', 'to', 'to must be a string, got object'],
    [() => changeFrame(r, 'FLU'), TypeError, 'string', 'to', 'to must be a string, got undefined'],
    [() => changeFrame([0, 0, 0, 1], 'FLU', 'RUF'), TypeError, 'instance', 'r', 'r must be a Rotation, got an array'],
    [() => changeFrameVector([1, 2], 'FLU', 'RUF'), TypeError, 'count', 'v', 'v must have 3 numbers, got 2'],
    [() => changeFrameVector([1, 2, '3'], 'FLU', 'RUF'), TypeError, 'number', 'v[2]', 'v[2] must be a number, got string'],
    [() => changeFrameVector([1, NaN, 3], 'FLU', 'RUF'), RangeError, 'nonFinite', 'v', 'v: every component must be finite (found NaN or ±Infinity)'],
    [() => changeFrameVector([-Infinity, 2, 3], 'ENU', 'NED'), RangeError, 'nonFinite', 'v', 'v: every component must be finite (found NaN or ±Infinity)'],
    [() => changeFrameVector([1, 2, 3], 'FLU', 'XYZ'), RangeError, 'invalidFrame', 'to', /^to: 'XYZ' is not a coordinate frame \(unknown letter/],
    [() => changeFrames([0, 0, 0, 1], 'FLU', 'RUF'), TypeError, 'typedArray', 'q', 'q must be a Float64Array or Float32Array, got an array'],
    [() => changeFrames(new Float64Array(5), 'FLU', 'RUF'), RangeError, 'lengthMultiple', 'q', 'q: length 5 is not a multiple of 4, the numbers per item'],
    [() => changeFrames(new Float64Array([0, 0, 0, 1, 0, 0, NaN, 1]), 'FLU', 'RUF'), RangeError, 'nonFinite', 'q', 'q item 1: q: every component must be finite (found NaN or ±Infinity)'],
    [() => changeFrames(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0]), 'FLU', 'RUF'), RangeError, 'zeroNorm', 'q', 'q item 1: q: is zero (norm 0), which gives no direction and no rotation'],
    [() => changeFrameVectors(new Float64Array([1, 2, 3, 4, 5, 6, Infinity, 0, 0]), 'FLU', 'RUF'), RangeError, 'nonFinite', 'v', 'v item 2: v: every component must be finite (found NaN or ±Infinity)'],
    [() => changeFrames(new Float64Array(4), 'FLU', 'RUF', { scalarfirst: true }), TypeError, 'unknownOptionNear', 'opts', "opts: unknown option 'scalarfirst'; did you mean 'scalarFirst'? (the options here are scalarFirst)"],
    [() => changeFrames(new Float64Array(4), 'FLU', 'RUF', { scalarFirst: 1 }), TypeError, 'optionType', 'opts.scalarFirst', 'opts.scalarFirst must be a boolean, got number'],
    [() => changeFrames(new Float64Array(4), 'FLU', 'RUF', new Map()), TypeError, 'options', 'opts', /^opts must be an object of options/],
    [() => changeFrames(new Float64Array(4), 'FLU', 'FLV'), RangeError, 'invalidFrame', 'to', /^to: 'FLV'/],
    [() => changeFrameVectors(new Float64Array(4), 'FLU', 'RUF'), RangeError, 'lengthMultiple', 'v', 'v: length 4 is not a multiple of 3, the numbers per item'],
    [() => changeFrameVectors(new Float64Array([1, Infinity, 0]), 'FLU', 'RUF'), RangeError, 'nonFinite', 'v', 'v item 0: v: every component must be finite (found NaN or ±Infinity)'],
    [() => changeFrameVectors(new Int32Array(3), 'FLU', 'RUF'), TypeError, 'typedArray', 'v', 'v must be a Float64Array or Float32Array, got an Int32Array'],
  ];
  for (const [f, Kind, kind, param, message] of cases) {
    const e = thrown(f);
    assert.ok(e instanceof Kind, `${f}: ${e}`);
    assert.equal(e.kind, kind, String(f));
    assert.equal(e.param, param, String(f));
    if (typeof message === 'string') assert.equal(e.message, message);
    else assert.match(e.message, message);
  }
  // A refused frame is not cached: the next good call works, and the error is not left behind.
  assert.deepEqual(changeFrameVector([1, 0, 0], 'FLU', 'RUF'), [-0, 0, 1]);
});

test('hostile inputs: lying lengths, getters, Proxies, polluted prototypes, freed rotations', () => {
  // A typed array that claims another length is read by its real one.
  const liar = new Float64Array([1, 2, 3, 4, 5, 6]);
  Object.defineProperty(liar, 'length', { value: 3 });
  assert.equal(changeFrameVectors(liar, 'FLU', 'FLU').length, 6);
  class Sub extends Float64Array { get length() { return 1; } }
  assert.deepEqual(changeFrameVectors(Sub.from([1, 2, 3]), 'FLU', 'RUF'), new Float64Array([-2, 3, 1]));
  // A getter that changes between reads is read once.
  let reads = 0;
  const v = [1, 2, 0];
  Object.defineProperty(v, 0, { get: () => ++reads });
  assert.deepEqual(changeFrameVector(v, 'FLU', 'RUF'), [-2, 0, 1]);
  assert.equal(reads, 1);
  // A Proxy is an array; a throwing one is a TypeError naming v.
  assert.deepEqual(changeFrameVector(new Proxy([1, 2, 3], {}), 'FLU', 'FLU'), [1, 2, 3]);
  const e = thrown(() => changeFrameVector(new Proxy([1, 2, 3], { get() { throw new Error('boom'); } }), 'FLU', 'FLU'));
  assert.ok(e instanceof TypeError && e.param === 'v' && /boom/.test(e.message), String(e));
  // A getter that calls rotkit (the output area) changes nothing.
  const sneaky = [0, 0, 0];
  Object.defineProperty(sneaky, 2, { get: () => { changeFrameVector([9, 9, 9], 'FLU', 'RUF'); return 5; } });
  assert.deepEqual(changeFrameVector(sneaky, 'FLU', 'RUF'), [-0, 5, 0]);
  // Polluted Object.prototype: the options and frames do not see it.
  Object.prototype.scalarFirst = true;
  try {
    assert.deepEqual(changeFrames(new Float64Array([1, 0, 0, 0]), 'FLU', 'RUF', {}), new Float64Array([0, -0, -1, 0]));
  } finally {
    delete Object.prototype.scalarFirst;
  }
  // A freed rotation is refused.
  const r = Rotation.identity();
  r.free?.();
  if (typeof r.free === 'function') {
    const f = thrown(() => changeFrame(r, 'FLU', 'RUF'));
    assert.ok(f instanceof TypeError && f.param === 'r');
  }
  // The caches of the last from/to do not confuse alternating or odd frames.
  const q = Rotation.fromEuler('xyz', [0.1, 0.2, 0.3]);
  const once = changeFrame(q, 'FLU', 'RUF').toQuaternion();
  for (let i = 0; i < 3; i++) {
    assert.deepEqual(changeFrame(q, 'FLU', 'RUF').toQuaternion(), once);
    assert.notDeepEqual(changeFrame(q, 'RUF', 'FLU').toQuaternion(), once);
    assert.throws(() => changeFrame(q, undefined, 'RUF'), TypeError);
    assert.throws(() => changeFrame(q, null, 'RUF'), TypeError);
    assert.throws(() => changeFrame(q, {}, 'RUF'), TypeError);
  }
});
