// Rotation sets (`rotkit/toolkit`'s Rotations) from JavaScript: built from
// every representation, checked against three.js and closed forms; the
// Array-like API behaves as Array's; broadcasting as SciPy's; every bad
// argument names itself.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import * as THREE from 'three';
import { seededNumbers } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation, Rotations, composeRotations } = require('../../pkg/node/toolkit/rotkit.cjs');

/** The rotation angle between quaternions a and b (q ≡ −q), atan2-based. */
function angleBetween(a, b) {
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = Math.sign(dot) || 1;
  const minus = Math.hypot(a[0] - s * b[0], a[1] - s * b[1], a[2] - s * b[2], a[3] - s * b[3]);
  const plus = Math.hypot(a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]);
  return 4 * Math.atan2(minus, plus);
}

test('fromEuler agrees with three.js setFromEuler for every three.js order', () => {
  const angles = seededNumbers(1, 3000).map((x) => 3 * x);
  for (const order of ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY']) {
    const set = Rotations.fromEuler(order, angles);
    assert.equal(set.length, 1000);
    const q = set.toQuaternions();
    let worst = 0;
    for (let i = 0; i < 1000; i++) {
      // three.js takes the angle about each axis by the axis's name; rotkit
      // takes them in sequence order.
      const about = (axis) => angles[3 * i + order.indexOf(axis)];
      const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(about('X'), about('Y'), about('Z'), order));
      worst = Math.max(worst, angleBetween(q.subarray(4 * i, 4 * i + 4), [t.x, t.y, t.z, t.w]));
    }
    assert.ok(worst < 1e-15, `${order}: ${worst}`);
  }
});

test('every representation in, every representation out, round trips', () => {
  const set = Rotations.random(500, { seed: 3 });
  const q = set.toQuaternions();
  const back = [
    Rotations.fromQuaternions(q),
    Rotations.fromQuaternions(set.toQuaternions({ scalarFirst: true }), { scalarFirst: true }),
    Rotations.fromEuler('zxz', set.toEuler('zxz').angles),
    Rotations.fromEuler('XYZ', set.toEuler('XYZ', { degrees: true }).angles, { degrees: true }),
    Rotations.fromMatrices(set.toMatrices()),
    Rotations.fromAxisAngles(set.toAxisAngles()),
    Rotations.fromRotationVectors(set.toRotationVectors({ degrees: true }), { degrees: true }),
    Rotations.fromRotations([...set]),
  ];
  for (const b of back) {
    const bq = b.toQuaternions();
    for (let i = 0; i < 500; i++) assert.ok(angleBetween(q.subarray(4 * i, 4 * i + 4), bq.subarray(4 * i, 4 * i + 4)) < 4e-15);
  }
  // Stored canonical: w ≥ 0, and the scalar-first form is the same numbers moved.
  for (let i = 0; i < 500; i++) assert.ok(q[4 * i + 3] >= 0);
  const first = set.toQuaternions({ scalarFirst: true });
  assert.deepEqual([...first.subarray(0, 4)], [q[3], q[0], q[1], q[2]]);
});

test('closed forms: quarter turns compose, inverses cancel, magnitudes are angles', () => {
  const h = Math.SQRT1_2;
  const quarter = Rotations.fromAxisAngles(new Float64Array([0, 0, 1, 90, 1, 0, 0, 90]), { degrees: true });
  assert.ok(angleBetween(quarter.at(0).toQuaternion(), [0, 0, h, h]) < 3e-16);
  // Two quarter turns about z: a half turn [0, 0, 1, 0].
  const half = quarter.slice(0, 1).multiply(quarter.at(0));
  assert.ok(angleBetween(half.at(0).toQuaternion(), [0, 0, 1, 0]) < 1e-15);
  // Rz(90°)·Rx(90°) = 120° about (1, 1, 1)/√3: the quaternion [½, ½, ½, ½].
  const product = quarter.slice(0, 1).multiply(quarter.slice(1));
  assert.ok(angleBetween(product.at(0).toQuaternion(), [0.5, 0.5, 0.5, 0.5]) < 1e-15);
  assert.deepEqual([...quarter.inverse().multiply(quarter).magnitude()], [0, 0]);
  const m = quarter.magnitude({ degrees: true });
  assert.ok(Math.abs(m[0] - 90) < 1e-13 && Math.abs(m[1] - 90) < 1e-13);
  assert.deepEqual([...Rotations.fromRotationVectors(new Float64Array([0, 0, 1e-12])).magnitude()], [1e-12]);
  // A half turn is its own inverse and stays canonical.
  assert.deepEqual([...Rotations.fromQuaternions(new Float64Array([0, -1, 0, 0])).inverse().toQuaternions()], [0, 1, 0, 0]);
});

test('multiply and apply broadcast as SciPy does, and agree with three.js', () => {
  const a = Rotations.random(200, { seed: 5 });
  const b = Rotations.random(200, { seed: 6 });
  const ab = a.multiply(b);
  const one = b.at(7);
  const aOne = a.multiply(one);
  const oneB = Rotations.of(one).multiply(b);
  for (let i = 0; i < 200; i++) {
    const [qa, qb] = [a.at(i).toQuaternion(), b.at(i).toQuaternion()];
    const t = new THREE.Quaternion(...qa).multiply(new THREE.Quaternion(...qb));
    assert.ok(angleBetween(ab.at(i).toQuaternion(), [t.x, t.y, t.z, t.w]) < 5e-16);
    assert.ok(aOne.at(i).angleTo(a.at(i).multiply(one)) === 0);
    assert.ok(oneB.at(i).angleTo(one.multiply(b.at(i))) === 0);
  }
  assert.deepEqual(ab.toQuaternions(), composeRotations(a.toQuaternions(), b.toQuaternions()));
  const v = seededNumbers(9, 600);
  const turned = a.apply(v);
  const single = a.apply(new Float64Array([1, 2, 3]));
  const byOne = Rotations.of(one).apply(v);
  for (let i = 0; i < 200; i++) {
    const q = a.at(i).toQuaternion();
    const t = new THREE.Vector3(v[3 * i], v[3 * i + 1], v[3 * i + 2]).applyQuaternion(new THREE.Quaternion(...q));
    for (const [k, c] of [t.x, t.y, t.z].entries()) assert.ok(Math.abs(turned[3 * i + k] - c) < 1e-15);
    assert.deepEqual([...single.subarray(3 * i, 3 * i + 3)], a.at(i).apply([1, 2, 3]));
    assert.deepEqual([...byOne.subarray(3 * i, 3 * i + 3)], one.apply([v[3 * i], v[3 * i + 1], v[3 * i + 2]]));
  }
  // Zero rotations pair with one, and one with zero.
  assert.equal(Rotations.identity(0).multiply(one).length, 0);
  assert.equal(Rotations.of(one).multiply(Rotations.identity(0)).length, 0);
  assert.equal(Rotations.identity(0).apply([1, 0, 0]).length, 0);
  assert.deepEqual([...Rotations.of(one).apply([1, 0, 0])], one.apply([1, 0, 0]));
});

test('indexing, slicing, concat and iteration behave as Array does', () => {
  const set = Rotations.random(5, { seed: 11 });
  const list = [...set];
  assert.equal(list.length, 5);
  const same = (r, s) => assert.deepEqual(r.toQuaternion(), s.toQuaternion());
  for (let i = -5; i < 5; i++) same(set.at(i), list.at(i));
  for (const [s, e] of [[undefined, undefined], [1, 3], [-2, undefined], [3, 1], [-10, 10], [2.7, 4.2], [0, -1], [NaN, 2], [1, NaN], [-Infinity, Infinity], [-0.5, 2]]) {
    const got = [...set.slice(s, e)];
    const want = list.slice(s, e);
    assert.equal(got.length, want.length, `${s}, ${e}`);
    got.forEach((r, i) => same(r, want[i]));
  }
  const joined = set.concat(set.slice(0, 2), list[4]);
  assert.equal(joined.length, 8);
  same(joined.at(5), list[0]);
  same(joined.at(7), list[4]);
  assert.equal(String(set), 'Rotations(5)');
  assert.deepEqual(JSON.parse(JSON.stringify(set.slice(0, 1))), [list[0].toJSON()]);
  assert.equal(Rotations.identity(3).toEuler('ZYX').angles.length, 9);
});

test('gimbal lock is flagged per rotation in toEuler', () => {
  const set = Rotations.fromEuler('ZYX', new Float64Array([10, 90, 0, 10, 45, 20, 0, -90, 0]), { degrees: true });
  const { angles, gimbalLock } = set.toEuler('ZYX', { degrees: true });
  assert.deepEqual([...gimbalLock], [1, 0, 1]);
  assert.ok(Math.abs(angles[1] - 90) < 1e-12 && angles[2] === 0);
});

test('bad arguments are refused, naming the parameter', () => {
  const set = Rotations.identity(2);
  const range = (f, message) => assert.throws(f, (e) => e instanceof RangeError && e.message === message);
  const type = (f, re) => assert.throws(f, (e) => e instanceof TypeError && re.test(e.message));
  type(() => new Rotations(), /^Rotations has no public constructor/);
  type(() => Rotations.fromQuaternions([0, 0, 0, 1]), /^q must be a Float64Array or Float32Array, got an array/);
  range(() => Rotations.fromQuaternions(new Float64Array(5)), 'q: length 5 is not a multiple of 4, the numbers per item');
  range(() => Rotations.fromQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0])), 'q item 1: q: is zero (norm 0), which gives no direction and no rotation');
  range(() => Rotations.fromEuler('ZYX', new Float64Array([0, 0, 0, NaN, 0, 0])), 'angles item 1: angles: every component must be finite (found NaN or ±Infinity)');
  range(() => Rotations.fromEuler('ZYY', new Float64Array(3)), "seq: 'ZYY' is not an Euler sequence (two neighbouring axes are equal); use three of x, y, z with no two neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase for extrinsic (e.g. 'xyz')");
  assert.throws(() => Rotations.fromMatrices(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, -1])), (e) => e instanceof RangeError && e.item === 0 && /^m item 0: m: not a rotation: its determinant is -1/.test(e.message));
  type(() => Rotations.fromEuler('ZYX', new Float64Array(3), { degree: true }), /^opts: unknown option 'degree'; did you mean 'degrees'\?/);
  type(() => Rotations.fromRotations([Rotation.identity(), {}]), /^rotations\[1\] must be a Rotation, got object/);
  type(() => Rotations.fromRotations('abc'), /^rotations must be an array of Rotation, got string/);
  type(() => set.multiply(42), /^other must be a Rotations or Rotation, got number$/);
  type(() => set.concat('x'), /^others\[0\] must be a Rotations or Rotation, got string$/);
  // A Rotation of the conversions' entry is another module's class: said so, not "got object".
  const other = require('../../pkg/node/rotkit.cjs').Rotation;
  const otherCopy = /must be a Rotation of this module, got another's \('rotkit' and 'rotkit\/toolkit' do not mix: import all from one\)$/;
  type(() => Rotations.of(other.identity()), new RegExp(`^rotations\\[0\\] ${otherCopy.source}`));
  type(() => Rotation.identity().multiply(other.identity()), new RegExp(`^other ${otherCopy.source}`));
  type(() => set.multiply(other.identity()), /^other must be a Rotations or Rotation of this module, got another's/);
  type(() => Rotations.fromRotations([{ constructor: other }]), /^rotations\[0\] must be a Rotation, got object$/);
  // A class of the same name that is no rotkit class (three.js's, a user's) gets the plain message.
  const { Quaternion } = require('../../pkg/node/toolkit/rotkit.cjs');
  type(() => Quaternion.fromArray([0, 0, 0, 1]).mul(new THREE.Quaternion()), /^o must be a Quaternion, got object$/);
  type(() => Rotation.identity().multiply(new (class Rotation {})()), /^other must be a Rotation, got object$/);
  range(() => set.at(2), 'index: 2 is not an index of these 2 rotations (a whole number from -2 to 1)');
  range(() => set.at(0.5), 'index: 0.5 is not an index of these 2 rotations (a whole number from -2 to 1)');
  range(() => Rotations.identity(0).at(0), 'index: 0 is not an index: this set holds no rotations');
  range(() => Rotations.identity(0).at(-0), 'index: 0 is not an index: this set holds no rotations');
  type(() => set.at('0'), /^index must be a number, got string/);
  range(() => set.multiply(Rotations.identity(3)), 'other: 3 rotations cannot pair with 2 rotations (the counts must be equal, or one of them 1)');
  range(() => set.apply(new Float64Array(9)), 'vectors: 3 vectors cannot pair with 2 rotations (the counts must be equal, or one of them 1)');
  range(() => set.apply(new Float64Array([1, 0, 0, NaN, 0, 0])), 'vectors item 1: v: every component must be finite (found NaN or ±Infinity)');
  type(() => set.multiply(Rotation), /^other must be a Rotations or Rotation, got function/);
  type(() => set.concat({}), /^others\[0\] must be a Rotations or Rotation, got object/);
  type(() => Rotations.prototype.inverse.call({}), /^this must be a Rotations, got object/);
  range(() => Rotations.identity(-1), 'n must be a whole number from 0 to 16777216, got -1');
  range(() => Rotations.random(1.5), 'n must be a whole number from 0 to 16777216, got 1.5');
});

test('hostile inputs: lying lengths, polluted prototypes, getters that call back', () => {
  const q = new Float64Array([0, 0, 0, 1, 0, 0, 1, 0]);
  Object.defineProperty(q, 'length', { value: 400 });
  assert.equal(Rotations.fromQuaternions(q).length, 2);
  Object.prototype.scalarFirst = true;
  try {
    assert.deepEqual([...Rotations.fromQuaternions(new Float64Array([0, 0, 0, 1])).toQuaternions({})], [0, 0, 0, 1]);
  } finally {
    delete Object.prototype.scalarFirst;
  }
  // An element getter that builds other sets while the list is read.
  const list = [Rotation.identity()];
  Object.defineProperty(list, 1, { get: () => Rotations.random(3000, { seed: 1 }).at(2), enumerable: true });
  const set = Rotations.fromRotations(list);
  assert.deepEqual(set.at(1).toQuaternion(), Rotations.random(3, { seed: 1 }).at(2).toQuaternion());
  // What the engine throws while reading (a revoked Proxy, a throwing
  // getter) is rotkit's TypeError naming the argument.
  const revoked = () => {
    const p = Proxy.revocable([], {});
    p.revoke();
    return p.proxy;
  };
  const throwing = new Proxy([Rotation.identity()], { get: (t, k) => (k === 'length' ? 1 : (() => { throw new Error('boom'); })()) });
  const boom = new Proxy([1, 0, 0], { get: (t, k) => (k === 'length' ? 3 : (() => { throw new Error('boom'); })()) });
  const unreadable = (f, param) => assert.throws(f, (e) => e instanceof TypeError && e.kind === 'unreadable' && e.message.startsWith(`${param} could not be read: `));
  unreadable(() => Rotations.fromRotations(revoked()), 'rotations');
  unreadable(() => Rotations.fromRotations(throwing), 'rotations');
  unreadable(() => Rotations.of(...[Rotation.identity()]).apply(revoked()), 'vectors');
  unreadable(() => Rotations.identity(1).apply(boom), 'vectors');
  unreadable(() => Rotations.identity(1).multiply(revoked()), 'other');
  unreadable(() => Rotations.identity(1).concat(Rotation.identity(), revoked()), 'others[1]');
  // An array of vectors is read by index, not by an iterator a page may replace.
  const listed = [1, 2, 3];
  listed[Symbol.iterator] = function* () { yield 7; yield 8; yield 9; };
  assert.deepEqual([...Rotations.identity(1).apply(listed)], [1, 2, 3]);
  // Called on anything else: refused, never 'Rotations(undefined)'.
  for (const other of [{}, undefined, Object.create(Rotations.prototype)]) {
    assert.throws(() => Rotations.prototype.toString.call(other), (e) => e instanceof TypeError && e.kind === 'instance' && /^this must be a Rotations, got /.test(e.message));
  }
  const freed = Rotation.identity();
  freed.free();
  assert.throws(() => Rotations.of(freed), (e) => e instanceof TypeError && /^rotations\[0\]: this Rotation was freed/.test(e.message));
});

test('the JSDoc examples give what they say', () => {
  const r = Rotations.fromEuler('ZYX', new Float64Array([90, 0, 0, 0, 90, 0]), { degrees: true });
  assert.equal(r.length, 2);
  assert.ok(angleBetween(r.at(0).toQuaternion(), [0, 0, Math.SQRT1_2, Math.SQRT1_2]) < 3e-16);
  assert.deepEqual([...r.inverse().multiply(r).magnitude()], [0, 0]);
  assert.equal(Rotations.fromQuaternions(new Float64Array([0, 0, 0, 2, 1, 0, 0, 0])).length, 2);
  assert.ok(angleBetween(Rotations.fromAxisAngles(new Float64Array([0, 0, 1, 180]), { degrees: true }).at(0).toQuaternion(), [0, 0, 1, 0]) < 3e-16);
  assert.equal(Rotations.fromMatrices(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1])).at(0).magnitude(), 0);
  assert.equal(Rotations.of(Rotation.identity(), Rotation.fromEuler('ZYX', [1, 0, 0])).length, 2);
  assert.equal(Rotations.identity(2).concat(Rotations.identity(1), Rotation.identity()).length, 4);
  assert.deepEqual([...Rotations.fromEuler('ZYX', new Float64Array([1, 0, 0])).inverse().toRotationVectors()], [0, 0, -1]);
  assert.equal(Rotations.identity(3).multiply(Rotation.fromEuler('ZYX', [1, 0, 0])).length, 3);
  const turned = Rotations.fromEuler('ZYX', new Float64Array([Math.PI / 2, 0, 0])).apply(new Float64Array([1, 0, 0]));
  assert.ok(Math.abs(turned[0]) < 3e-16 && Math.abs(turned[1] - 1) < 3e-16 && Math.abs(turned[2]) < 3e-16, String(turned));
  assert.deepEqual(Rotations.identity(2).toEuler('ZYX'), { angles: new Float64Array(6), gimbalLock: new Uint8Array(2) });
  assert.equal(Rotation.fromAxisAngle([0, 0, 1], 1e-12).magnitude(), 1e-12);
});

test('no set holds more than 2^24 rotations, whichever way it is built', () => {
  // From typed arrays the limit was not applied: 2^24 + 1 quaternions made a set.
  const over = 2 ** 24 + 1;
  assert.throws(() => Rotations.fromQuaternions(new Float32Array(4 * over)),
    (e) => e instanceof RangeError && e.param === 'q' && e.message === 'q: 16777217 rotations, more than a set holds (16777216)');
  assert.throws(() => Rotations.fromRotationVectors(new Float32Array(3 * over)), (e) => e instanceof RangeError && e.param === 'v');
  assert.throws(() => Rotations.identity(over), (e) => e instanceof RangeError && e.param === 'n');
});
