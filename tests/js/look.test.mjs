// The toolkit's lookAt and rotateTowards (js/toolkit/look.js over
// src/look.rs) from JavaScript, against three.js 0.187 (a devDependency):
// `Object3D.lookAt` for objects (+Z forward) and cameras (−Z forward),
// `Quaternion.rotateTowards`; where three.js nudges or loses digits the
// tests show by how much, and that rotkit does not. Then every refusal with
// its class and text, hostile arguments (getters, Proxies, lying typed
// arrays, bad opts.axes, a polluted Object.prototype) and the JSDoc
// examples. Seeded (mulberry32), no timing.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import * as THREE from 'three';
import { mulberry32 } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation, lookAt, rotateTowards, fromMrp } = require('../../pkg/node/toolkit/rotkit.cjs');

const rng = mulberry32(20261216);
const normal = () => Math.sqrt(-2 * Math.log(1 - rng())) * Math.cos(2 * Math.PI * rng());
const vec = () => [normal(), normal(), normal()];
const norm = (v) => Math.hypot(...v);
const angleBetween = (a, b) => {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return Math.atan2(norm(c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
};
/** three.js's quaternion as a rotkit Rotation (normalized). */
const fromThree = (q) => Rotation.fromQuaternion([q.x, q.y, q.z, q.w]);
const randomRotation = () => Rotation.random({ seed: Math.floor(rng() * 2 ** 53) });

/** What three.js's Object3D.lookAt gives for an object (or camera) at `position` looking at `target`, with `up`. */
function threeLookAt(object, position, target, up) {
  object.position.set(...position);
  object.up.set(...up);
  object.lookAt(...target);
  return fromThree(object.quaternion);
}

test('objects: three.js Object3D.lookAt(target) is lookAt(target − position, up), within 1e-14 rad', () => {
  const obj = new THREE.Object3D();
  let worst = 0;
  let worstMatrix = 0;
  for (let i = 0; i < 2000; i++) {
    const p = vec().map((x) => 10 * x);
    const t = vec().map((x) => 10 * x);
    const up = vec();
    const ours = lookAt([t[0] - p[0], t[1] - p[1], t[2] - p[2]], up);
    worst = Math.max(worst, ours.angleTo(threeLookAt(obj, p, t, up)));
    // three.js's basis (Matrix4.lookAt: normalized cross products, columns
    // x, y, z) is ours to the last bits; the rest of the difference is its
    // matrix → quaternion step (setFromRotationMatrix).
    const e = new THREE.Matrix4().lookAt(new THREE.Vector3(...t), new THREE.Vector3(...p), new THREE.Vector3(...up)).elements;
    const m = ours.toMatrix();
    // Its cross products are textbook ones: they lose digits as 1/sin(forward, up).
    const sin = Math.sin(angleBetween([t[0] - p[0], t[1] - p[1], t[2] - p[2]], up));
    for (let row = 0; row < 3; row++) {
      for (let col = 0; col < 3; col++) worstMatrix = Math.max(worstMatrix, Math.abs(m[3 * row + col] - e[4 * col + row]) * sin);
    }
  }
  console.log(`# Object3D.lookAt vs lookAt: worst ${worst.toExponential(1)} rad; Matrix4.lookAt's basis vs ours: ${worstMatrix.toExponential(1)} × 1/sin(forward, up)`);
  // (rotkit is within 5.4e-16 rad of a double-double reference: tests/look.rs.)
  assert.ok(worst <= 1e-14, `${worst}`);
  assert.ok(worstMatrix <= 1e-15, `${worstMatrix}`);
  // The default up is three.js's Object3D.DEFAULT_UP.
  assert.deepEqual(THREE.Object3D.DEFAULT_UP.toArray(), [0, 1, 0]);
  const d = [3, -1, 2];
  assert.deepEqual(lookAt(d).toQuaternion(), lookAt(d, [0, 1, 0]).toQuaternion());
  assert.deepEqual(lookAt(d, undefined, { axes: 'object' }).toQuaternion(), lookAt(d).toQuaternion());
  assert.ok(lookAt(d).angleTo(threeLookAt(new THREE.Object3D(), [0, 0, 0], d, [0, 1, 0])) <= 1e-15);
});

test("cameras: three.js PerspectiveCamera.lookAt is lookAt(target − position, up, { axes: 'camera' })", () => {
  const camera = new THREE.PerspectiveCamera();
  let worst = 0;
  for (let i = 0; i < 2000; i++) {
    const p = vec();
    const t = vec();
    const up = vec();
    const ours = lookAt([t[0] - p[0], t[1] - p[1], t[2] - p[2]], up, { axes: 'camera' });
    worst = Math.max(worst, ours.angleTo(threeLookAt(camera, p, t, up)));
    // The camera looks down its −Z.
    const f = ours.apply([0, 0, -1]);
    assert.ok(angleBetween(f, [t[0] - p[0], t[1] - p[1], t[2] - p[2]]) <= 1e-15);
  }
  console.log(`# PerspectiveCamera.lookAt vs lookAt(…, { axes: 'camera' }): worst ${worst.toExponential(1)} rad`);
  assert.ok(worst <= 1e-14, `${worst}`);
  // A camera differs from an object by the half turn about its up axis.
  const d = vec();
  const up = vec();
  const halfY = Rotation.fromAxisAngle([0, 1, 0], Math.PI);
  assert.ok(lookAt(d, up, { axes: 'camera' }).angleTo(lookAt(d, up).multiply(halfY)) <= 1e-15);
});

test('every preset and explicit pair: forward exactly along forward, up towards up, a right-handed frame', () => {
  const axes = { '+X': [1, 0, 0], '-X': [-1, 0, 0], '+Y': [0, 1, 0], '-Y': [0, -1, 0], '+Z': [0, 0, 1], '-Z': [0, 0, -1] };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  let pairs = 0;
  for (const [fName, fa] of Object.entries(axes)) {
    for (const [uName, ua] of Object.entries(axes)) {
      if (fa.findIndex((x) => x !== 0) === ua.findIndex((x) => x !== 0)) continue;
      pairs++;
      for (let i = 0; i < 50; i++) {
        const f = vec();
        const u = vec();
        const r = lookAt(f, u, { axes: { forward: fName, up: uName } });
        assert.ok(angleBetween(r.apply(fa), f) <= 8e-16);
        // Up is in the plane of f and u, on u's side, perpendicular to f.
        const rU = r.apply(ua);
        const fn = f.map((x) => x / norm(f));
        const perp = u.map((x, k) => x - (u[0] * fn[0] + u[1] * fn[1] + u[2] * fn[2]) * fn[k]);
        // (The textbook u − (u·f̂)f̂ of this check loses digits as 1/sin(f, u).)
        const sin = Math.sin(angleBetween(f, u));
        assert.ok(angleBetween(rU, perp) <= 1e-15 / sin, `${angleBetween(rU, perp)} at sin ${sin}`);
        assert.ok(angleBetween(r.apply(cross(fa, ua)), cross(f, u)) <= 1e-15 / sin);
      }
      // The default up is the body's own up axis: at the identity when looking along the forward axis.
      assert.ok(lookAt(fa, undefined, { axes: { forward: fName, up: uName } }).angleTo(Rotation.identity()) === 0);
    }
  }
  assert.equal(pairs, 24);
  // The presets are these pairs.
  const f = vec();
  const u = vec();
  const same = (a, b) => assert.deepEqual(lookAt(f, u, { axes: a }).toQuaternion(), lookAt(f, u, { axes: b }).toQuaternion());
  same('object', { forward: '+Z', up: '+Y' });
  same('camera', { forward: '-Z', up: '+Y' });
  same('ros', { forward: '+X', up: '+Z' });
  same('unity', { forward: '+Z', up: '+Y' });
  // ROS's default up is +Z: looking along +Y is a quarter turn about z.
  assert.ok(lookAt([0, 1, 0], undefined, { axes: 'ros' }).angleTo(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)) <= 2e-16);
});

test('up parallel to forward: three.js nudges the direction by 1e-4, rotkit looks exactly along it', () => {
  const obj = new THREE.Object3D();
  for (const d of [[0, 5, 0], [0, -2, 0], [0, 1e-3, 0]]) {
    const three = threeLookAt(obj, [0, 0, 0], d, [0, 1, 0]);
    const ours = lookAt(d);
    const threeOff = angleBetween(three.apply([0, 0, 1]), d);
    const oursOff = angleBetween(ours.apply([0, 0, 1]), d);
    console.log(`# looking along ${d} with up +Y: three.js ${threeOff.toExponential(2)} rad off, rotkit ${oursOff.toExponential(1)}`);
    assert.ok(threeOff > 0.9e-4 && threeOff < 1.1e-4, `${threeOff}`);
    assert.ok(oursOff <= 1e-16);
    // rotkit's answer is the smallest turn of +Z onto d (fromUnitVectors).
    assert.ok(ours.angleTo(Rotation.fromUnitVectors([0, 0, 1], d)) <= 1e-16);
  }
  // Where three.js's nudge is along the look direction itself (up (0, 0, 2)
  // is not unit length, so it nudges z), its basis collapses: not a
  // rotation at all. rotkit gives the identity (+Z already looks along +Z).
  obj.position.set(0, 0, 0);
  obj.up.set(0, 0, 2);
  obj.lookAt(0, 0, 5);
  const q = obj.quaternion;
  const m = new THREE.Matrix4().lookAt(new THREE.Vector3(0, 0, 5), new THREE.Vector3(), new THREE.Vector3(0, 0, 2)).elements;
  assert.deepEqual([m[0], m[1], m[2], m[4], m[5], m[6]], [0, 0, 0, 0, 0, 0]);
  console.log(`# three.js with up (0, 0, 2) looking along +Z: matrix columns x, y zero; quaternion ${[q.x, q.y, q.z, q.w]}`);
  assert.deepEqual(lookAt([0, 0, 5], [0, 0, 2]).toQuaternion(), [0, 0, 0, 1]);
  // A nearly parallel up keeps its roll: 1e-12 rad off +Y towards +X turns
  // the body's up (+Y) to +X, exactly as for a far-off up there.
  const r = lookAt([0, 1, 0], [1e-12, 1, 0]);
  assert.deepEqual(r.toQuaternion(), lookAt([0, 1, 0], [1, 0, 0]).toQuaternion());
  assert.ok(angleBetween(r.apply([0, 1, 0]), [1, 0, 0]) <= 1e-16);
  const threeR = threeLookAt(obj, [0, 0, 0], [0, 1, 0], [1e-12, 1, 0]);
  console.log(`# up 1e-12 rad from forward: three.js ${threeR.angleTo(r).toExponential(1)} rad from rotkit`);
});

test('rotateTowards: three.js Quaternion.rotateTowards within 1e-12 rad for steps ≥ 1e-6 rad', () => {
  let worst = 0;
  let n = 0;
  for (let i = 0; i < 3000; i++) {
    const from = randomRotation();
    const to = randomRotation();
    const angle = from.angleTo(to);
    const step = i % 3 === 0 ? 10 ** (-6 + 6 * rng()) : angle * rng() * 1.2;
    if (step < 1e-6) continue;
    const [x, y, z, w] = from.toQuaternion();
    const [tx, ty, tz, tw] = to.toQuaternion();
    const q = new THREE.Quaternion(x, y, z, w).rotateTowards(new THREE.Quaternion(tx, ty, tz, tw), step);
    const ours = rotateTowards(from, to, step);
    worst = Math.max(worst, ours.angleTo(fromThree(q)));
    // The step is exact: min(step, angle) from `from`, the rest to `to`.
    const done = Math.min(step, angle);
    assert.ok(Math.abs(from.angleTo(ours) - done) <= 2e-15, `${from.angleTo(ours)} vs ${done}`);
    assert.ok(Math.abs(ours.angleTo(to) - (angle - done)) <= 4e-15);
    n++;
  }
  console.log(`# rotateTowards vs three.js (${n} cases): worst ${worst.toExponential(1)} rad`);
  assert.ok(worst <= 1e-12, `${worst}`);
});

test("rotateTowards where three.js's acos loses digits: rotations closer than ~1e-4 rad", () => {
  // three.js measures the distance as 2·acos(|a·b|): a·b = cos(θ/2) has an
  // absolute rounding of ~1e-16, so the angle is off by ~1e-16/θ, and the
  // step t = step/angle with it: relative error ~1e-16/θ² of the step. Below
  // θ ≈ 3e-8 its slerp falls back to a normalized lerp.
  const axis = [2, -3, 6].map((x) => x / 7);
  const from = Rotation.fromAxisAngle([1, 0, 0], 0.3);
  for (const theta of [1e-3, 1e-5, 1e-7]) {
    const to = from.multiply(Rotation.fromAxisAngle(axis, theta));
    const step = theta / 4;
    const [x, y, z, w] = from.toQuaternion();
    const [tx, ty, tz, tw] = to.toQuaternion();
    const three = fromThree(new THREE.Quaternion(x, y, z, w).rotateTowards(new THREE.Quaternion(tx, ty, tz, tw), step));
    const ours = rotateTowards(from, to, step);
    const want = from.multiply(Rotation.fromAxisAngle(axis, step));
    const threeErr = three.angleTo(want) / step;
    const oursErr = ours.angleTo(want) / step;
    console.log(`# θ = ${theta}, step θ/4: three.js ${threeErr.toExponential(1)}, rotkit ${oursErr.toExponential(1)} of the step`);
    assert.ok(oursErr <= 1e-9 * (1e-7 / theta) + 1e-14, `${oursErr}`);
    if (theta <= 1e-5) assert.ok(threeErr > 100 * oursErr, `${threeErr} vs ${oursErr}`);
  }
  // Identities three.js has as well: to itself within reach, bit for bit.
  const a = randomRotation();
  const b = randomRotation();
  assert.deepEqual(rotateTowards(a, b, Infinity).toQuaternion(), b.toQuaternion());
  assert.deepEqual(rotateTowards(a, b, a.angleTo(b)).toQuaternion(), b.toQuaternion());
  assert.deepEqual(rotateTowards(a, a, 0).toQuaternion(), a.toQuaternion());
  assert.deepEqual(rotateTowards(a, b, 0).toQuaternion(), a.multiply(Rotation.identity()).toQuaternion());
  // Half a turn apart, both ways are as short: the result is still that far along.
  const half = rotateTowards(Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], Math.PI), 1);
  assert.ok(Math.abs(half.magnitude() - 1) <= 1e-15);
});

test('every refusal: its class, message and param', () => {
  const r = Rotation.identity();
  const cases = [
    [() => lookAt([0, 0, 0]), RangeError, 'forward: is zero (norm 0), which gives no direction and no rotation', 'forward'],
    [() => lookAt([1, 0, NaN]), RangeError, 'forward: every component must be finite (found NaN or ±Infinity)', 'forward'],
    [() => lookAt([1, 0, 0], [0, 0, 0]), RangeError, 'up: is zero (norm 0), which gives no direction and no rotation', 'up'],
    [() => lookAt([1, 0, 0], [Infinity, 0, 0]), RangeError, 'up: every component must be finite (found NaN or ±Infinity)', 'up'],
    [() => lookAt([1, 0]), TypeError, 'forward must have 3 numbers, got 2', 'forward'],
    [() => lookAt('xyz'), TypeError, 'forward must be an array or typed array of 3 numbers, got string', 'forward'],
    [() => lookAt([1, 0, 0], [0, '1', 0]), TypeError, 'up[1] must be a number, got string', 'up[1]'],
    [() => lookAt([1, 0, 0], null), TypeError, 'up must be an array or typed array of 3 numbers, got null', 'up'],
    [() => lookAt([1, 0, 0], undefined, 5), TypeError, 'opts must be an object of options (axes), got number', 'opts'],
    [() => lookAt([1, 0, 0], undefined, { axis: 'ros' }), TypeError, "opts: unknown option 'axis'; did you mean 'axes'? (the options here are axes)", 'opts'],
    [() => lookAt([1, 0, 0], undefined, { degrees: true }), TypeError, "opts: unknown option 'degrees'; the options here are axes", 'opts'],
    [() => lookAt([1, 0, 0], undefined, { axes: 'Camera' }), RangeError, "opts.axes: 'Camera' is not one of 'object', 'camera', 'ros', 'unity' or { forward, up }", 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: 3 }), TypeError, "opts.axes must be one of 'object', 'camera', 'ros', 'unity' or { forward, up }, got number", 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: null }), TypeError, "opts.axes must be one of 'object', 'camera', 'ros', 'unity' or { forward, up }, got null", 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: ['+Z', '+Y'] }), TypeError, 'opts.axes must be an object of options (forward, up), got an array', 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: new Map() }), TypeError, 'opts.axes must be an object of options (forward, up), got an object that is not a plain object', 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: {} }), TypeError, "opts.axes.forward is required: one of '+X', '-X', '+Y', '-Y', '+Z', '-Z'", 'opts.axes.forward'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+Z' } }), TypeError, "opts.axes.up is required: one of '+X', '-X', '+Y', '-Y', '+Z', '-Z'", 'opts.axes.up'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+z', up: '+Y' } }), RangeError, "opts.axes.forward: '+z' is not one of '+X', '-X', '+Y', '-Y', '+Z', '-Z'", 'opts.axes.forward'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+Z', up: 2 } }), TypeError, "opts.axes.up must be one of '+X', '-X', '+Y', '-Y', '+Z', '-Z', got number", 'opts.axes.up'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+Z', up: '+Y', roll: 0 } }), TypeError, "opts.axes: unknown option 'roll'; the options here are forward, up", 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+Z', up: '-Z' } }), RangeError, 'opts.axes: the forward and up body axes must be perpendicular (these are the same axis or opposite ones, which leave the roll about forward undefined)', 'opts.axes'],
    [() => lookAt([1, 0, 0], undefined, { axes: { forward: '+X', up: '+X' } }), RangeError, undefined, 'opts.axes'],
    [() => rotateTowards(r, r, -1), RangeError, 'maxAngle: must be a number ≥ 0 or +Infinity (got a negative number or NaN)', 'maxAngle'],
    [() => rotateTowards(r, r, NaN), RangeError, 'maxAngle: must be a number ≥ 0 or +Infinity (got a negative number or NaN)', 'maxAngle'],
    [() => rotateTowards(r, r, -Infinity), RangeError, undefined, 'maxAngle'],
    [() => rotateTowards(r, r, '1'), TypeError, 'maxAngle must be a number, got string', 'maxAngle'],
    [() => rotateTowards(r, r, 1n), TypeError, 'maxAngle must be a number, got bigint', 'maxAngle'],
    [() => rotateTowards(r, r), TypeError, 'maxAngle must be a number, got undefined', 'maxAngle'],
    [() => rotateTowards([0, 0, 0, 1], r, 1), TypeError, 'from must be a Rotation, got an array', 'from'],
    [() => rotateTowards(r, {}, 1), TypeError, 'to must be a Rotation, got object', 'to'],
    [() => rotateTowards(r, Object.create(Rotation.prototype), 1), TypeError, 'to must be a Rotation, got object', 'to'],
  ];
  for (const [f, cls, message, param] of cases) {
    assert.throws(f, (e) => {
      assert.equal(e.constructor, cls, `${e.message}`);
      if (message !== undefined) assert.equal(e.message, message);
      assert.equal(e.param, param, e.message);
      return true;
    });
  }
  const freed = Rotation.identity();
  freed.free();
  assert.throws(() => rotateTowards(freed, r, 1), { name: 'TypeError', message: 'from: this Rotation was freed by free() and cannot be used any more' });
});

test('hostile arguments: getters read once, Proxies, lying typed arrays, a polluted prototype', () => {
  // Elements and opts.axes read once each, even when a getter changes them.
  let reads = 0;
  const f = [1, 0, 0];
  Object.defineProperty(f, 1, { get: () => (reads++ === 0 ? 0 : 1e9) });
  const opts = { get axes() { reads++; return reads < 3 ? 'camera' : 'object'; } };
  const r = lookAt(f, undefined, opts);
  assert.equal(reads, 2);
  assert.ok(r.angleTo(lookAt([1, 0, 0], [0, 1, 0], { axes: 'camera' })) === 0);

  // A getter that calls rotkit while rotkit reads: the outer result is unchanged, bit for bit.
  const want = lookAt([1, 2, 3], [0, 0, 1], { axes: 'ros' }).toQuaternion();
  const reentrant = [1, 2, 3];
  Object.defineProperty(reentrant, 2, { get: () => (lookAt([0, 1, 0], undefined, { axes: 'camera' }), rotateTowards(Rotation.identity(), fromMrp([1, 2, 3]), 0.1), 3) });
  const axesPair = { get forward() { lookAt([5, 5, 5]); return '+X'; }, up: '+Z' };
  assert.deepEqual(lookAt(reentrant, [0, 0, 1], { axes: axesPair }).toQuaternion(), want);

  // Proxies: counted traps, each element and key read once.
  const gets = [];
  const proxy = new Proxy([0, 0, 1], { get: (t, k, rcv) => (gets.push(String(k)), Reflect.get(t, k, rcv)) });
  assert.deepEqual(lookAt(proxy).toQuaternion(), [0, 0, 0, 1]);
  assert.deepEqual(gets, ['length', '0', '1', '2']);
  const keys = [];
  const pairProxy = new Proxy({ forward: '-Z', up: '+Y' }, { get: (t, k, rcv) => (keys.push(String(k)), Reflect.get(t, k, rcv)) });
  assert.deepEqual(lookAt([0, 0, -1], undefined, { axes: pairProxy }).toQuaternion(), [0, 0, 0, 1]);
  assert.deepEqual(keys, ['forward', 'up']);
  const { proxy: revoked, revoke } = Proxy.revocable({}, {});
  revoke();
  assert.throws(() => lookAt([1, 0, 0], undefined, { axes: revoked }), { name: 'TypeError', message: /^opts\.axes/ });
  assert.throws(() => lookAt(revoked), { name: 'TypeError', message: /^forward/ });
  assert.throws(() => lookAt([1, 0, 0], undefined, { axes: { get forward() { throw new Error('boom'); }, up: '+Y' } }), {
    name: 'TypeError',
    message: 'opts.axes.forward could not be read: boom',
  });

  // Typed arrays: their real length, whatever `length` they claim.
  const t = new Float64Array([0, 0, 1]);
  Object.defineProperty(t, 'length', { value: 2 });
  assert.deepEqual(lookAt(t).toQuaternion(), [0, 0, 0, 1]);
  const long = new Float32Array([0, 0, 1, 0]);
  Object.defineProperty(long, 'length', { value: 3 });
  assert.throws(() => lookAt(long), { name: 'TypeError', message: 'forward must have 3 numbers, got 4' });
  class Liar extends Float64Array { get length() { return 3; } }
  assert.throws(() => lookAt([1, 0, 0], new Liar(5)), { name: 'TypeError', message: 'up must have 3 numbers, got 5' });
  // An array-like that is not an array is refused, not read.
  assert.throws(() => lookAt({ length: 3, 0: 1, 1: 0, 2: 0 }), { name: 'TypeError', message: /^forward must be an array/ });

  // A polluted Object.prototype changes nothing: only own keys count.
  Object.prototype.axes = 'camera';
  Object.prototype.up = '-Y';
  try {
    assert.deepEqual(lookAt([0, 0, 1], undefined, {}).toQuaternion(), [0, 0, 0, 1]);
    assert.throws(() => lookAt([1, 0, 0], undefined, { axes: { forward: '+Z' } }), { message: /opts\.axes\.up is required/ });
  } finally {
    delete Object.prototype.axes;
    delete Object.prototype.up;
  }
  // Symbol keys and non-plain objects are refused.
  assert.throws(() => lookAt([1, 0, 0], undefined, { [Symbol('axes')]: 'ros' }), { name: 'TypeError', message: /unknown option 'Symbol\(axes\)'/ });
  assert.throws(() => lookAt([1, 0, 0], undefined, { axes: new (class { forward = '+Z'; up = '+Y'; })() }), { name: 'TypeError', message: /not a plain object/ });
  // A huge string is shown short.
  assert.throws(() => lookAt([1, 0, 0], undefined, { axes: 'x'.repeat(1e6) }), (e) => e.message.length < 200);
  // An object without prototype is a plain object.
  const bare = Object.assign(Object.create(null), { forward: '+X', up: '+Z' });
  assert.deepEqual(lookAt([1, 0, 0], undefined, { axes: bare }).toQuaternion(), [0, 0, 0, 1]);
});

test('huge, tiny and near-parallel inputs: never NaN', () => {
  for (const [f, u] of [
    [[1e300, 0, 0], [0, 1e300, 0]],
    [[1e-300, 0, 0], [0, 1e-300, 0]],
    [[1e-300, 0, 0], [0, 1e300, 0]],
    [[1, 1e-300, 0], [1, 0, 0]],
    [[1, 0, 0], [1, 1e-17, 0]],
    [[0, 1, 0], [0, -1, 0]],
  ]) {
    const q = lookAt(f, u).toQuaternion();
    assert.ok(q.every(Number.isFinite) && Math.abs(norm(q) - 1) < 1e-15, `${f} ${u}: ${q}`);
    assert.ok(angleBetween(lookAt(f, u).apply([0, 0, 1]), f) <= 1e-15);
  }
});

test('the JSDoc examples', () => {
  const h = Math.SQRT1_2;
  const close = (got, want, tol = 1e-15) => assert.ok(got.every((x, i) => Math.abs(x - want[i]) <= tol), `${got} vs ${want}`);
  close(lookAt([1, 0, 0]).toQuaternion(), [0, h, 0, h]);
  assert.deepEqual(lookAt([0, 0, -5], undefined, { axes: 'camera' }).toQuaternion(), [0, 0, 0, 1]);
  close(lookAt([0, 1, 0], undefined, { axes: 'ros' }).toQuaternion(), [0, 0, h, h]);
  close(lookAt([0, 1, 0]).apply([0, 0, 1]), [0, 1, 0]);
  assert.equal(rotateTowards(Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1), 0.25).magnitude(), 0.25);
  assert.deepEqual(rotateTowards(Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1), Infinity).toAxisAngle(), { axis: [0, 0, 1], angle: 1 });
});
