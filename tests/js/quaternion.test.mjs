// Quaternion: general (not only unit) quaternion algebra.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import {
  PI, mulberry32, uniform, qmul, qconj, qnorm, qx, qz, rotErr, randomQuat,
  assertClose, assertArrayClose,
} from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Quaternion, Rotation } = require('../../pkg');

const arr = (Q) => Array.from(Q.toArray());
const randomGeneral = (rand) => [uniform(rand, -3, 3), uniform(rand, -3, 3), uniform(rand, -3, 3), uniform(rand, -3, 3)];
const Q = (a) => new Quaternion(a[0], a[1], a[2], a[3]);

test('constructor (x, y, z, w), getters, toArray, fromArray', () => {
  const p = new Quaternion(1, 2, 3, 4);
  assert.equal(p.x, 1);
  assert.equal(p.y, 2);
  assert.equal(p.z, 3);
  assert.equal(p.w, 4);
  const a = p.toArray();
  assert.ok(Array.isArray(a), "small results are plain arrays");
  assert.deepEqual(Array.from(a), [1, 2, 3, 4]);
  assert.deepEqual(Array.from(p.toArray({ scalarFirst: true })), [4, 1, 2, 3]);
  assert.deepEqual(Array.from(p.toArray({ scalarFirst: false })), [1, 2, 3, 4]);
  assert.deepEqual(arr(Quaternion.fromArray([1, 2, 3, 4])), [1, 2, 3, 4]);
  assert.deepEqual(arr(Quaternion.fromArray([4, 1, 2, 3], { scalarFirst: true })), [1, 2, 3, 4]);
  assert.deepEqual(arr(Quaternion.fromArray(new Float64Array([1, 2, 3, 4]))), [1, 2, 3, 4]);
  // general: not normalized, sign kept, zero allowed
  assert.deepEqual(arr(new Quaternion(0, 0, 0, -7)), [0, 0, 0, -7]);
  assert.deepEqual(arr(new Quaternion(0, 0, 0, 0)), [0, 0, 0, 0]);
  assert.deepEqual(arr(new Quaternion(1e300, -1e-300, 0, 5)), [1e300, -1e-300, 0, 5]);
});

test('getters are read-only', () => {
  const p = new Quaternion(1, 2, 3, 4);
  for (const k of ['x', 'y', 'z', 'w']) {
    const before = p[k];
    try { p[k] = 99; } catch (e) { assert.ok(e instanceof TypeError); }
    assert.equal(p[k], before, `${k} must not change`);
  }
});

test('add, sub, scale', () => {
  const a = new Quaternion(1, 2, 3, 4), b = new Quaternion(0.5, -1, 2, -3);
  assert.deepEqual(arr(a.add(b)), [1.5, 1, 5, 1]);
  assert.deepEqual(arr(a.sub(b)), [0.5, 3, 1, 7]);
  assert.deepEqual(arr(a.scale(2)), [2, 4, 6, 8]);
  assert.deepEqual(arr(a.scale(-0.5)), [-0.5, -1, -1.5, -2]);
  assert.deepEqual(arr(a.scale(0)), [0, 0, 0, 0]);
  // operands unchanged
  assert.deepEqual(arr(a), [1, 2, 3, 4]);
  assert.deepEqual(arr(b), [0.5, -1, 2, -3]);
});

test('mul is the Hamilton product (i·j = k, …) and matches the reference', () => {
  const i = new Quaternion(1, 0, 0, 0), j = new Quaternion(0, 1, 0, 0), k = new Quaternion(0, 0, 1, 0);
  assert.deepEqual(arr(i.mul(j)), [0, 0, 1, 0], 'i·j = k');
  assert.deepEqual(arr(j.mul(i)), [0, 0, -1, 0], 'j·i = −k');
  assert.deepEqual(arr(j.mul(k)), [1, 0, 0, 0], 'j·k = i');
  assert.deepEqual(arr(k.mul(i)), [0, 1, 0, 0], 'k·i = j');
  assert.deepEqual(arr(i.mul(i)), [0, 0, 0, -1], 'i² = −1');
  assert.deepEqual(arr(i.mul(j).mul(k)), [0, 0, 0, -1], 'ijk = −1');
  const rand = mulberry32(51);
  for (let n = 0; n < 300; n++) {
    const a = randomGeneral(rand), b = randomGeneral(rand);
    assertArrayClose(arr(Q(a).mul(Q(b))), qmul(a, b), 1e-14);
  }
});

test('conjugate, norm, dot', () => {
  const a = new Quaternion(1, 2, 3, 4);
  assert.deepEqual(arr(a.conjugate()), [-1, -2, -3, 4]);
  assertClose(a.norm(), Math.sqrt(30), 1e-15);
  assert.equal(new Quaternion(3, 0, 0, 4).norm(), 5);
  assert.equal(new Quaternion(0, 0, 0, 0).norm(), 0);
  assert.equal(a.dot(new Quaternion(5, 6, 7, 8)), 5 + 12 + 21 + 32);
  assert.equal(a.dot(a), 30);
  // norm does not overflow or underflow
  assertClose(new Quaternion(1e300, 0, 0, 1e300).norm(), Math.SQRT2 * 1e300, 1e285);
  assertClose(new Quaternion(3e-300, 0, 4e-300, 0).norm(), 5e-300, 1e-314);
  const rand = mulberry32(52);
  for (let n = 0; n < 100; n++) {
    const p = randomGeneral(rand), r = randomGeneral(rand);
    assertClose(Q(p).norm(), qnorm(p), 1e-15);
    // |p·r| = |p|·|r|
    assertClose(Q(p).mul(Q(r)).norm(), qnorm(p) * qnorm(r), 1e-13);
    assertArrayClose(arr(Q(p).mul(Q(p).conjugate())), [0, 0, 0, qnorm(p) ** 2], 1e-13);
  }
});

test('inverse: q·q⁻¹ = q⁻¹·q = 1 for general quaternions', () => {
  assertArrayClose(arr(new Quaternion(0, 0, 0, 2).inverse()), [0, 0, 0, 0.5], 0); // (−0 allowed)
  assertArrayClose(arr(new Quaternion(1, 2, 3, 4).inverse()), [-1 / 30, -2 / 30, -3 / 30, 4 / 30], 2.8e-17);
  const rand = mulberry32(53);
  for (let n = 0; n < 200; n++) {
    const p = Q(randomGeneral(rand));
    assertArrayClose(arr(p.mul(p.inverse())), [0, 0, 0, 1], 1e-14);
    assertArrayClose(arr(p.inverse().mul(p)), [0, 0, 0, 1], 1e-14);
  }
  // huge and tiny do not overflow to 0 / Infinity
  const big = new Quaternion(0, 0, 0, 1e200).inverse();
  assertArrayClose(arr(big), [0, 0, 0, 1e-200], 1e-215);
  const tiny = new Quaternion(1e-200, 0, 0, 0).inverse();
  assertArrayClose(arr(tiny), [-1e200, 0, 0, 0], 1e185);
});

test('normalize: unit, sign kept, no overflow or underflow', () => {
  assertArrayClose(arr(new Quaternion(3, 0, 0, -4).normalize()), [0.6, 0, 0, -0.8], 2.3e-16);
  assertArrayClose(arr(new Quaternion(1e300, 0, 0, 1e300).normalize()), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2.3e-16);
  assertArrayClose(arr(new Quaternion(1e-300, 0, 0, 0).normalize()), [1, 0, 0, 0], 0);
  assertArrayClose(arr(new Quaternion(0, 0, Number.MIN_VALUE, 0).normalize()), [0, 0, 1, 0], 0);
  const rand = mulberry32(54);
  for (let n = 0; n < 100; n++) {
    const p = randomGeneral(rand);
    const u = arr(Q(p).normalize());
    assertClose(Math.hypot(...u), 1, 2.3e-16);
    assertArrayClose(u, p.map((v) => v / qnorm(p)), 4.5e-16);
  }
});

test('exp and log', () => {
  // exp(0) = 1, log(1) = 0
  assertArrayClose(arr(new Quaternion(0, 0, 0, 0).exp()), [0, 0, 0, 1], 0);
  assertArrayClose(arr(new Quaternion(0, 0, 0, 1).log()), [0, 0, 0, 0], 0);
  // real quaternions: ordinary exp/log
  assertArrayClose(arr(new Quaternion(0, 0, 0, 2).exp()), [0, 0, 0, Math.exp(2)], 1e-15);
  assertArrayClose(arr(new Quaternion(0, 0, 0, 5).log()), [0, 0, 0, Math.log(5)], 1e-15);
  // exp(θ·n) = cos θ + n sin θ (pure quaternion)
  assertArrayClose(arr(new Quaternion(0, 0, PI / 4, 0).exp()), qz(PI / 2), 2.3e-16);
  assertArrayClose(arr(new Quaternion(PI / 2, 0, 0, 0).exp()), [1, 0, 0, Math.cos(PI / 2)], 2.3e-16);
  // exp(w + v) = e^w (cos|v| + v̂ sin|v|)
  const e = arr(new Quaternion(0, 3, 4, 1).exp());
  assertArrayClose(e, [0, Math.E * Math.sin(5) * 0.6, Math.E * Math.sin(5) * 0.8, Math.E * Math.cos(5)], 1e-14);
  // log of a unit quaternion is pure: θ/2·n
  const unit = Quaternion.fromArray(Rotation.fromAxisAngle([0, 1, 0], 1.2).toQuaternion());
  assertArrayClose(arr(unit.log()), [0, 0.6, 0, 0], 2.3e-16);
  // log(q) = ln|q| + v̂·acos(w/|q|)
  const l = arr(new Quaternion(1, 2, 2, 4).log()); // |q| = 5, |v| = 3
  const ang = Math.atan2(3, 4);
  assertArrayClose(l, [ang / 3, 2 * ang / 3, 2 * ang / 3, Math.log(5)], 1e-15);
  // tiny vector part keeps relative precision
  const t = arr(new Quaternion(1e-12, 0, 0, 0).exp());
  assertClose(t[0], 1e-12, 1e-27);
  const lt = arr(new Quaternion(1e-12, 0, 0, 1).log());
  assertClose(lt[0], 1e-12, 1e-27);
  // A vector part near f64's largest: sin|v|/|v| underflowed to a subnormal (6.3e-14 off);
  // the references are mpmath's sin and cos of the doubles, at 60 digits.
  for (const [t, sin, cos] of [[Number.MAX_VALUE, 0.004961954789184062, -0.9999876894265599], [1e308, 0.4533964905016491, -0.8913089376870335]]) {
    const [x, y, z, w] = arr(new Quaternion(t, 0, 0, 0).exp());
    assert.ok(Math.abs(x - sin) <= 2.3e-16 * Math.abs(sin) && y === 0 && z === 0 && Math.abs(w - cos) <= 1.2e-16, `exp of [${t}, 0, 0, 0]: ${[x, y, z, w]}`);
  }
  // exp(log(q)) = q, and log(exp(q)) = q for |vec| < π
  const rand = mulberry32(55);
  for (let n = 0; n < 200; n++) {
    const p = randomGeneral(rand);
    assertArrayClose(arr(Q(p).log().exp()), p, 1e-14, `exp(log([${p}]))`);
    const small = [uniform(rand, -1, 1), uniform(rand, -1, 1), uniform(rand, -1, 1), uniform(rand, -2, 2)];
    assertArrayClose(arr(Q(small).exp().log()), small, 1e-14, `log(exp([${small}]))`);
  }
});

test('toRotation normalizes; Rotation ↔ Quaternion agree', () => {
  const r = new Quaternion(0, 0, 2, 2).toRotation();
  assert.ok(r instanceof Rotation);
  assertArrayClose(r.toQuaternion(), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 2.3e-16);
  // sign is canonicalized by the rotation
  assertArrayClose(new Quaternion(-1, 0, 0, -1).toRotation().toQuaternion(), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2.3e-16);
  const rand = mulberry32(56);
  for (let n = 0; n < 100; n++) {
    const a = randomQuat(rand), b = randomQuat(rand);
    // Quaternion product and Rotation product describe the same rotation
    const viaQ = Q(a).mul(Q(b)).toRotation();
    const viaR = Rotation.fromQuaternion(a).multiply(Rotation.fromQuaternion(b));
    assert.ok(rotErr(Array.from(viaQ.toQuaternion()), Array.from(viaR.toQuaternion())) <= 1e-15);
    assert.ok(rotErr(Array.from(Q(a).conjugate().toRotation().toQuaternion()), qconj(a)) <= 4.5e-16);
  }
  assert.ok(rotErr(Array.from(new Quaternion(...qx(0.3)).toRotation().toQuaternion()), qx(0.3)) <= 4.5e-16);
});
