// The README's "coming from three.js / gl-matrix" mappings, proven against
// the peers themselves (installed from npm): quaternion order, Euler order
// spellings and angle order, matrix layout.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { mulberry32 as rng } from './reference.test.mjs';
import * as THREE from 'three';
import { quat, mat3, vec3 } from 'gl-matrix';

const require = createRequire(import.meta.url);
const { Rotation } = require('../../pkg');

const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
/** Angles given by axis (x, y, z) put in the order of `seq`'s letters. */
const bySequence = (seq, xyz) => [...seq.toLowerCase()].map((c) => xyz['xyz'.indexOf(c)]);
/** A 3×3 stored column-major (three.js, gl-matrix) read row-major. */
const rowMajor = (m, stride = 3) => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => m[c * stride + r]));

test('three.js: Quaternion(x, y, z, w) is fromQuaternion([x, y, z, w]); Euler(x, y, z, "ABC") is fromEuler("ABC", angles by axis)', () => {
  const r = rng(1);
  for (let i = 0; i < 200; i++) {
    const xyz = [r(), r(), r()].map((v) => (v - 0.5) * 2 * Math.PI);
    for (const order of ORDERS) {
      const tq = new THREE.Quaternion().setFromEuler(new THREE.Euler(...xyz, order));
      const ours = Rotation.fromEuler(order, bySequence(order, xyz));
      assert.ok(ours.angleTo(Rotation.fromQuaternion([tq.x, tq.y, tq.z, tq.w])) < 1e-14, order);
      // And back: three's setFromQuaternion agrees with toEuler away from the lock.
      const te = new THREE.Euler().setFromQuaternion(tq, order);
      const { angles, gimbalLock } = ours.toEuler(order);
      if (!gimbalLock && Math.abs(Math.abs(angles[1]) - Math.PI / 2) > 1e-3) {
        const back = bySequence(order, [te.x, te.y, te.z]);
        for (let k = 0; k < 3; k++) assert.ok(Math.abs(back[k] - angles[k]) < 1e-9, `${order} angle ${k}: ${back} vs ${angles}`);
      }
    }
  }
});

test("the README's accuracy claim: near gimbal lock three.js's ZYX round trip is off by up to 8.8e-4 rad, rotkit's by 1e-15", () => {
  // three.js 0.187 sets roll to 0 once |sin(pitch)| ≥ 0.9999999, about 4.47e-4 rad from ±90°:
  // just inside that, its round trip errs by twice the distance to the lock.
  const worst = (d) => {
    let three = 0, ours = 0;
    for (let i = 0; i < 200; i++) {
      const r = Rotation.fromEuler('ZYX', [Math.sin(i) * 3, Math.PI / 2 - d * (i % 2 ? 1 : -1), Math.cos(i * 1.7) * 3]);
      const tq = new THREE.Quaternion(...r.toQuaternion());
      const back = new THREE.Quaternion().setFromEuler(new THREE.Euler().setFromQuaternion(tq, 'ZYX'));
      three = Math.max(three, r.angleTo(Rotation.fromQuaternion([back.x, back.y, back.z, back.w])));
      ours = Math.max(ours, Rotation.fromEuler('ZYX', r.toEuler('ZYX').angles).angleTo(r));
    }
    return { three, ours };
  };
  const near = worst(4.4e-4);
  assert.ok(near.three > 8.7e-4 && near.three < 8.9e-4, `three.js at 4.4e-4 rad: ${near.three}`);
  assert.ok(near.ours < 2e-15, `rotkit at 4.4e-4 rad: ${near.ours}`);
  const far = worst(5e-4);
  assert.ok(far.three < 1e-11, `three.js at 5e-4 rad, before its lock branch: ${far.three}`);
});

test('three.js: Matrix4.elements is column-major, so its upper 3×3 read row-major is toMatrix()', () => {
  const r = rng(2);
  for (let i = 0; i < 100; i++) {
    const q = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const ours = Rotation.fromQuaternion(q);
    const [x, y, z, w] = ours.toQuaternion();
    const m = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(x, y, z, w));
    const mine = ours.toMatrix();
    rowMajor(m.elements, 4).forEach((v, k) => assert.ok(Math.abs(v - mine[k]) < 1e-15));
    const v = new THREE.Vector3(1, 2, 3).applyQuaternion(new THREE.Quaternion(x, y, z, w));
    const applied = ours.apply([1, 2, 3]);
    assert.ok(Math.abs(v.x - applied[0]) + Math.abs(v.y - applied[1]) + Math.abs(v.z - applied[2]) < 1e-14);
  }
});

test('gl-matrix: quat is [x, y, z, w]; fromEuler(x, y, z, "abc") (degrees) is fromEuler("ABC", angles by axis); mat3 is column-major', () => {
  const r = rng(3);
  for (let i = 0; i < 200; i++) {
    const xyz = [r(), r(), r()].map((v) => (v - 0.5) * 360);
    for (const order of ORDERS) {
      // gl-matrix allocates Float32Array by default; a Float64Array keeps f64 precision.
      const gq = quat.fromEuler(new Float64Array(4), ...xyz, order.toLowerCase());
      const ours = Rotation.fromEuler(order, bySequence(order, xyz), { degrees: true });
      assert.ok(ours.angleTo(Rotation.fromQuaternion(gq)) < 1e-14, order);
      const m = mat3.fromQuat(new Float64Array(9), ours.toQuaternion());
      const mine = ours.toMatrix();
      // Both sides round (rotkit's homogeneous diagonal, gl-matrix's 1 − 2(y² + z²)): 2e-15.
      rowMajor(m).forEach((v, k) => assert.ok(Math.abs(v - mine[k]) < 2e-15));
      const back = quat.fromMat3(new Float64Array(4), m);
      assert.ok(ours.angleTo(Rotation.fromQuaternion(back)) < 1e-14);
      const v = vec3.transformQuat(new Float64Array(3), [1, 2, 3], ours.toQuaternion());
      const applied = ours.apply([1, 2, 3]);
      v.forEach((c, k) => assert.ok(Math.abs(c - applied[k]) < 1e-14));
    }
  }
});

test('fromUnitVectors is three.js setFromUnitVectors and gl-matrix rotationTo where those are accurate, and exact where they are not', () => {
  const r = rng(5);
  const unit = () => {
    const v = [r() - 0.5, r() - 0.5, r() - 0.5];
    const n = Math.hypot(...v);
    return v.map((c) => c / n);
  };
  for (let i = 0; i < 2000; i++) {
    const a = unit();
    const b = unit();
    const ours = Rotation.fromUnitVectors(a, b);
    const three = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(...a), new THREE.Vector3(...b));
    assert.ok(ours.angleTo(Rotation.fromQuaternion([three.x, three.y, three.z, three.w])) < 1e-14, `three.js ${i}`);
    // gl-matrix computes rotationTo in its module's Float32Array temporaries.
    const gl = quat.rotationTo(new Float64Array(4), a, b);
    assert.ok(ours.angleTo(Rotation.fromQuaternion(gl)) < 1e-6, `gl-matrix ${i}`);
    // Any lengths: the same rotation, bit for bit where the scaling is exact.
    assert.deepEqual(Rotation.fromUnitVectors(a.map((c) => c * 2 ** 600), b.map((c) => c * 2 ** -600)).toQuaternion(), ours.toQuaternion());
  }
  // Near antiparallel: a = x, b at angle π − φ in the xy-plane. The exact
  // answer is the turn about z by θ = atan2(b_y, b_x), accurate for these
  // floats to an ulp; three.js, which takes anything this close for exactly
  // antiparallel, answers a half turn about another axis (π rad off).
  let threeWorst = 0;
  for (const phi of [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14]) {
    const b = [-Math.cos(phi), Math.sin(phi), 0];
    const theta = Math.atan2(b[1], b[0]);
    const exact = Rotation.fromQuaternion([0, 0, Math.sin(theta / 2), Math.cos(theta / 2)]);
    const ours = Rotation.fromUnitVectors([1, 0, 0], b);
    assert.ok(ours.angleTo(exact) <= 2e-15, `φ = ${phi}: ${ours.angleTo(exact)}`);
    const three = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(1, 0, 0), new THREE.Vector3(...b));
    threeWorst = Math.max(threeWorst, exact.angleTo(Rotation.fromQuaternion([three.x, three.y, three.z, three.w])));
  }
  assert.ok(threeWorst > 3, `three.js near antiparallel: ${threeWorst}`);
  // Exactly antiparallel: a documented half turn, the same for any lengths.
  assert.deepEqual(Rotation.fromUnitVectors([0, 0, 2], [0, 0, -5]).toQuaternion(), [0, 1, 0, 0]);
});
