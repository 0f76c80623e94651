// The seed article's own numbers (/work/shared/reference/seed-article.txt),
// each as a test: the ZYX gimbal-lock example, the quaternions.online
// example, the quaternion product and the DirectXMath program's output.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import {
  PI, DEG, qmul, refEuler, rotErr, assertClose, assertArrayClose,
} from './reference.test.mjs';

const require = createRequire(import.meta.url);
const rotkit = require('../../pkg');
const { Rotation, Quaternion, directx } = rotkit;

test('seed: intrinsic ZYX (45°, 90°, 0°) -> quaternion (w,x,y,z) = (0.6533, -0.2706, 0.6533, 0.2706)', () => {
  const r = Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true });
  const wxyz = r.toQuaternion({ scalarFirst: true });
  assertArrayClose(wxyz, [0.6533, -0.2706, 0.6533, 0.2706], 5e-5, 'scalarFirst');
  // and the exact value, from the reference product qz(45°)·qy(90°)
  const exact = refEuler('ZYX', [45 * DEG, 90 * DEG, 0]);
  assertArrayClose(r.toQuaternion(), exact, 1e-15, 'xyzw exact');
});

test('seed: quaternion (0.6533, -0.2706, 0.6533, 0.2706) (w,x,y,z) -> ZYX (45°, 90°, 0°), gimbalLock true', () => {
  const r = Rotation.fromQuaternion([0.6533, -0.2706, 0.6533, 0.2706], { scalarFirst: true });
  const e = r.toEuler('ZYX', { degrees: true });
  assert.equal(e.gimbalLock, true);
  // typed to 4 decimals, this quaternion is still exactly singular (wy − xz = |q|²/2)
  assertClose(e.angles[1], 90, 1e-12, 'pitch');
  assert.ok(e.angles[2] === 0, 'roll is set to exactly 0 at gimbal lock');
  assertClose(e.angles[0], 2 * Math.atan2(0.2706, 0.6533) / DEG, 1e-9, 'yaw');
  assertClose(e.angles[0], 45, 5e-3, 'yaw ≈ 45°');
});

test('seed: the exact ZYX (45°, 90°, 0°) rotation converts back with gimbalLock true', () => {
  const r = Rotation.fromEuler('ZYX', [45 * DEG, PI / 2, 0]);
  const e = r.toEuler('ZYX', { degrees: true });
  assert.equal(e.gimbalLock, true);
  assertArrayClose(e.angles, [45, 90, 0], 1e-12);
  assert.ok(e.angles[2] === 0, `third angle ${e.angles[2]} must be exactly 0 (±0)`);
});

test('seed (quaternions.online): (w,x,y,z) = (0.653, -0.271, 0.653, 0.271) -> ZYX (45.078°, 90°, 0°), gimbalLock true', () => {
  const r = Rotation.fromQuaternion([0.653, -0.271, 0.653, 0.271], { scalarFirst: true });
  const e = r.toEuler('ZYX', { degrees: true });
  assert.equal(e.gimbalLock, true, 'exactly singular: wy − xz = 0.653² + 0.271² = |q|²/2');
  assert.equal(e.angles.length, 3);
  assert.equal(e.angles[0].toFixed(3), '45.078');
  assertClose(e.angles[0], 2 * Math.atan2(0.271, 0.653) / DEG, 1e-9, 'yaw = 2·atan2(0.271, 0.653)');
  assertClose(e.angles[1], 90, 1e-12, 'pitch exactly 90');
  assert.ok(e.angles[2] === 0, 'roll exactly 0');
  // the same quaternion given scalar-last
  const r2 = Rotation.fromQuaternion([-0.271, 0.653, 0.271, 0.653]);
  assert.deepEqual(Array.from(r2.toEuler('ZYX', { degrees: true }).angles), Array.from(e.angles));
  // and the 3-decimal result reproduces the rotation to within the 1e-7 band's cost
  const back = refEuler('ZYX', e.angles.map((a) => a * DEG));
  assert.ok(rotErr(back, [-0.271, 0.653, 0.271, 0.653]) <= 4e-7);
});

test('seed: Quaternion (w,x,y,z) (2,1,1,3)·(2,1,1,0)·(1,1,1,1) = (-12, 4, 14, 2)', () => {
  const q1 = new Quaternion(1, 1, 3, 2); // constructor is (x, y, z, w)
  const q2 = new Quaternion(1, 1, 0, 2);
  const q3 = new Quaternion(1, 1, 1, 1);
  const p = q1.mul(q2).mul(q3);
  assert.deepEqual([p.w, p.x, p.y, p.z], [-12, 4, 14, 2]);
  assert.deepEqual(Array.from(p.toArray({ scalarFirst: true })), [-12, 4, 14, 2]);
  assert.deepEqual(Array.from(p.toArray()), [4, 14, 2, -12]);
  // associativity: q1·(q2·q3) gives the same integers
  const p2 = q1.mul(q2.mul(q3));
  assert.deepEqual(Array.from(p2.toArray()), [4, 14, 2, -12]);
  // from (w,x,y,z) arrays
  const a = Quaternion.fromArray([2, 1, 1, 3], { scalarFirst: true });
  const b = Quaternion.fromArray([2, 1, 1, 0], { scalarFirst: true });
  const c = Quaternion.fromArray([1, 1, 1, 1], { scalarFirst: true });
  assert.deepEqual(Array.from(a.mul(b).mul(c).toArray({ scalarFirst: true })), [-12, 4, 14, 2]);
  // independent check of the expected value
  assert.deepEqual(qmul(qmul([1, 1, 3, 2], [1, 1, 0, 2]), [1, 1, 1, 1]), [4, 14, 2, -12]);
});

test('seed (DirectXMath): XMQuaternionMultiply(XMQuaternionMultiply(q3, q2), q1) prints 4,14,2', () => {
  const q1 = [1, 1, 3, 2], q2 = [1, 1, 0, 2], q3 = [1, 1, 1, 1];
  const r = directx.quaternionMultiply(directx.quaternionMultiply(q3, q2), q1);
  assert.ok(Array.isArray(r), "small results are plain arrays");
  assert.equal(r.length, 4);
  assert.deepEqual(Array.from(r.slice(0, 3)), [4, 14, 2]);
  assert.equal(r[3], -12);
});

test('seed (DirectXMath): RPY/Euler angles to Quaternion: pitch 90° -> 0.707107, 0, 0, 0.707107', () => {
  const q = directx.quaternionRotationRollPitchYaw(PI / 2, 0, 0);
  assert.equal(q.length, 4);
  assert.deepEqual(Array.from(q, (v) => Number(v.toFixed(6))), [0.707107, 0, 0, 0.707107]);
  assertArrayClose(q, [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-15);
});

test('seed (DirectXMath): Matrix to Quaternion: {1,0,0,0, 0,0,1,0, 0,-1,0,0, 0,0,0,1} -> 0.707107, 0, 0, 0.707107', () => {
  const m = [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1];
  const q = directx.quaternionRotationMatrix(m);
  assert.equal(q.length, 4);
  const s = q[3] < 0 ? -1 : 1; // DirectXMath's sign; the seed printed w > 0
  assertArrayClose(Array.from(q, (v) => s * v), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-15);
  assert.deepEqual(Array.from(q, (v) => Number(v.toFixed(6))), [0.707107, 0, 0, 0.707107]);
});

test('seed (DirectXMath): Quaternion to Matrix: upper 3x3 [[1,0,0],[0,0,1],[0,-1,0]]', () => {
  const q = directx.quaternionRotationRollPitchYaw(PI / 2, 0, 0);
  const m = directx.matrixRotationQuaternion(q);
  assert.equal(m.length, 16);
  const upper = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  assertArrayClose(upper, [1, 0, 0, 0, 0, 1, 0, -1, 0], 1e-15);
  assertArrayClose([m[3], m[7], m[11], m[12], m[13], m[14], m[15]], [0, 0, 0, 0, 0, 0, 1], 0);
});

test('seed (DirectXMath): Quaternion to Axis-Angle: axis (1,0,0) (after XMVector3Normalize), angle 90°', () => {
  const q = directx.quaternionRotationRollPitchYaw(PI / 2, 0, 0);
  const { axis, angle } = directx.quaternionToAxisAngle(q);
  assert.equal(axis.length, 3);
  const n = Math.hypot(...axis);
  assertArrayClose(axis.map((v) => v / n), [1, 0, 0], 1e-15);
  assertClose(angle, PI / 2, 1e-12);
  assertClose(angle / DEG, 90, 1e-10);
});

test('seed (DirectXMath): Axis-Angle, RPY and RotationX to Matrix: upper 3x3 [[1,0,0],[0,0,1],[0,-1,0]]', () => {
  const expected = [1, 0, 0, 0, 0, 1, 0, -1, 0];
  const upper = (m) => [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  const a = directx.matrixRotationAxis([1, 0, 0], PI / 2);
  const b = directx.matrixRotationRollPitchYaw(PI / 2, 0, 0);
  const c = directx.matrixRotationX(PI / 2);
  for (const [name, m] of [['matrixRotationAxis', a], ['matrixRotationRollPitchYaw', b], ['matrixRotationX', c]]) {
    assert.equal(m.length, 16, name);
    assertArrayClose(upper(m), expected, 1e-15, name);
    assertArrayClose([m[3], m[7], m[11], m[12], m[13], m[14], m[15]], [0, 0, 0, 0, 0, 0, 1], 0, name);
  }
});

test('seed: the article\'s C++ program (q = qz45·qx45 etc.) agrees with rotkit fromEuler', () => {
  // q = qz90 * qx90 is "X->Y->Z": extrinsic x then z, i.e. intrinsic ZYX (90°, 0°, 90°)
  const qz90 = [0, 0, Math.sin(PI / 4), Math.cos(PI / 4)], qx90 = [Math.sin(PI / 4), 0, 0, Math.cos(PI / 4)];
  const q = qmul(qz90, qx90);
  const r = Rotation.fromEuler('ZYX', [90, 0, 90], { degrees: true });
  assert.ok(rotErr(Array.from(r.toQuaternion()), q) <= 1e-15);
  const e = Rotation.fromQuaternion(q).toEuler('ZYX', { degrees: true });
  assertArrayClose(e.angles, [90, 0, 90], 1e-12);
  assert.equal(e.gimbalLock, false);
});
