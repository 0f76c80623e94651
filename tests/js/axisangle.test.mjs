// Axis-angle and rotation vector: known values, canonical output (angle in
// [0, π]), degrees, zero axis, tiny angles with full relative precision.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import {
  PI, DEG, mulberry32, uniform, qx, qy, qz, qFromAxisAngle, rotErr, randomQuat, randomUnit,
  vscale, assertClose, assertArrayClose,
} from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation } = require('../../pkg');

const q = (r) => Array.from(r.toQuaternion());

test('fromAxisAngle: known values; the axis need not be unit', () => {
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, 0, 1], PI / 2)), qz(PI / 2)) <= 4.5e-16);
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, 0, 2], PI / 2)), qz(PI / 2)) <= 4.5e-16, 'non-unit axis');
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, 0, 1e-200], PI / 2)), qz(PI / 2)) <= 4.5e-16, 'tiny axis');
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, 0, 1e200], PI / 2)), qz(PI / 2)) <= 4.5e-16, 'huge axis');
  assert.ok(rotErr(q(Rotation.fromAxisAngle([5, 0, 0], 1)), qx(1)) <= 4.5e-16);
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, -1, 0], 1)), qy(-1)) <= 4.5e-16, 'negative axis');
  assertArrayClose(Rotation.fromAxisAngle([0, 0, 3], PI / 2).apply([1, 0, 0]), [0, 1, 0], 1e-15);
  assert.ok(rotErr(q(Rotation.fromAxisAngle(new Float64Array([1, 1, 1]), 2)), qFromAxisAngle([1, 1, 1], 2)) <= 4.5e-16);
  const rand = mulberry32(41);
  for (let i = 0; i < 300; i++) {
    const axis = [uniform(rand, -3, 3), uniform(rand, -3, 3), uniform(rand, -3, 3)];
    const angle = uniform(rand, -10, 10);
    assert.ok(rotErr(q(Rotation.fromAxisAngle(axis, angle)), qFromAxisAngle(axis, angle)) <= 1e-15, `[${axis}] ${angle}`);
  }
});

test('fromAxisAngle: zero axis with angle 0 is the identity', () => {
  assert.deepEqual(q(Rotation.fromAxisAngle([0, 0, 0], 0)), [0, 0, 0, 1]);
  assert.deepEqual(q(Rotation.fromAxisAngle([0, 0, 0], 0, { degrees: true })), [0, 0, 0, 1]);
  // any axis with angle 0 is the identity
  assert.ok(rotErr(q(Rotation.fromAxisAngle([1, 2, 3], 0)), [0, 0, 0, 1]) === 0);
});

test('toAxisAngle: unit axis, angle in [0, π]; identity -> axis [1,0,0], angle 0', () => {
  const id = Rotation.identity().toAxisAngle();
  assert.deepEqual(Array.from(id.axis), [1, 0, 0]);
  assert.equal(id.angle, 0);
  const idDeg = Rotation.identity().toAxisAngle({ degrees: true });
  assert.deepEqual(Array.from(idDeg.axis), [1, 0, 0]);
  assert.equal(idDeg.angle, 0);

  const a = Rotation.fromAxisAngle([0, 0, 1], -PI / 2).toAxisAngle();
  assertArrayClose(a.axis, [0, 0, -1], 2.3e-16, 'negative angle flips the axis');
  assertClose(a.angle, PI / 2, 1e-15);
  const b = Rotation.fromAxisAngle([1, 0, 0], 3 * PI / 2).toAxisAngle();
  assertArrayClose(b.axis, [-1, 0, 0], 2.3e-16, '270° is 90° about the opposite axis');
  assertClose(b.angle, PI / 2, 1e-15);
  const c = Rotation.fromAxisAngle([0, 2, 0], PI).toAxisAngle();
  assertArrayClose(c.axis, [0, 1, 0], 2.3e-16, '180°');
  assertClose(c.angle, PI, 1e-15);
  // near π: the angle keeps full precision
  for (const eps of [1e-4, 1e-8, 1e-12, 1e-15]) {
    const out = Rotation.fromAxisAngle([1, 2, 2], PI - eps).toAxisAngle();
    assertClose(out.angle, PI - eps, 1e-15, `π − ${eps}`);
    assertArrayClose(out.axis, [1 / 3, 2 / 3, 2 / 3], 1e-15, `axis at π − ${eps}`);
  }
  const d = Rotation.fromQuaternion([0, -1, 0, 0]).toAxisAngle();
  assertArrayClose(d.axis, [0, 1, 0], 0, '180° given as −q: canonical axis');
  assert.equal(d.angle, PI);

  const rand = mulberry32(42);
  for (let i = 0; i < 500; i++) {
    const n = randomUnit(rand), angle = uniform(rand, 1e-3, PI - 1e-3);
    const out = Rotation.fromAxisAngle(n, angle).toAxisAngle();
    assert.ok(Array.isArray(out.axis) || ArrayBuffer.isView(out.axis));
    assert.equal(out.axis.length, 3);
    assertClose(Math.hypot(...out.axis), 1, 4.5e-16, 'unit axis');
    assertClose(out.angle, angle, 1e-15, 'angle');
    assertArrayClose(out.axis, n, 1e-15, 'axis');
    // the same rotation, negated angle and axis
    const out2 = Rotation.fromAxisAngle(vscale(n, -1), -angle).toAxisAngle();
    assertArrayClose(out2.axis, n, 1e-15);
    assertClose(out2.angle, angle, 1e-15);
  }
  for (let i = 0; i < 500; i++) {
    const out = Rotation.fromQuaternion(randomQuat(rand)).toAxisAngle();
    assert.ok(out.angle >= 0 && out.angle <= PI, `angle ${out.angle}`);
  }
});

test('toAxisAngle: tiny angles keep full relative precision', () => {
  for (const angle of [1e-5, 1e-8, 2e-8, 1e-10, 1e-15, 1e-20, 1e-100, 1e-300]) {
    const out = Rotation.fromAxisAngle([0, 0, 1], angle).toAxisAngle();
    assertClose(out.angle, angle, angle * 1e-15, `angle ${angle}`);
    assertArrayClose(out.axis, [0, 0, 1], 1e-15, `axis at angle ${angle}`);
    const n = [1 / 3, -2 / 3, 2 / 3];
    const o2 = Rotation.fromAxisAngle(n, angle).toAxisAngle();
    assertClose(o2.angle, angle, angle * 1e-15, `angle ${angle} (oblique axis)`);
    assertArrayClose(o2.axis, n, 1e-15);
  }
});

test('axis-angle with { degrees: true }', () => {
  assert.ok(rotErr(q(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true })), qz(PI / 2)) <= 4.5e-16);
  assert.ok(rotErr(q(Rotation.fromAxisAngle([1, 0, 0], -30, { degrees: true })), qx(-30 * DEG)) <= 4.5e-16);
  const out = Rotation.fromAxisAngle([0, 1, 0], 135, { degrees: true }).toAxisAngle({ degrees: true });
  assertArrayClose(out.axis, [0, 1, 0], 2.3e-16);
  assertClose(out.angle, 135, 1e-12);
  const half = Rotation.fromAxisAngle([0, 0, 1], 180, { degrees: true }).toAxisAngle({ degrees: true });
  assertClose(half.angle, 180, 1e-12);
  assert.ok(Rotation.fromAxisAngle([1, 1, 0], 1, { degrees: false }).equals(Rotation.fromAxisAngle([1, 1, 0], 1)));
});

test('fromRotationVector: known values', () => {
  assert.ok(rotErr(q(Rotation.fromRotationVector([PI / 2, 0, 0])), qx(PI / 2)) <= 4.5e-16, '[π/2,0,0] is 90° about x');
  // (±Math.PI differ by 2·(π − Math.PI) ≈ 2.4e-16 rad: compare with −π)
  assert.ok(rotErr(q(Rotation.fromRotationVector([0, -PI, 0])), qy(-PI)) <= 4.5e-16);
  assert.ok(rotErr(q(Rotation.fromRotationVector([0, 0, 3 * PI / 2])), qz(-PI / 2)) <= 1e-15);
  assert.deepEqual(q(Rotation.fromRotationVector([0, 0, 0])), [0, 0, 0, 1]);
  assert.ok(rotErr(q(Rotation.fromRotationVector(new Float64Array([0, 0, 1]))), qz(1)) <= 4.5e-16);
  const rand = mulberry32(43);
  for (let i = 0; i < 300; i++) {
    const v = [uniform(rand, -4, 4), uniform(rand, -4, 4), uniform(rand, -4, 4)];
    const n = Math.hypot(...v);
    // |v| up to 6.9 rad: the rounding of |v| alone (½ ulp ≈ 4.4e-16) moves either computation
    // by ~5e-16 rad (checked against 40-digit arithmetic), so two of them can differ by ~2e-15
    assert.ok(rotErr(q(Rotation.fromRotationVector(v)), qFromAxisAngle(v, n)) <= 3e-15, `[${v}]`);
  }
});

test('toRotationVector: norm in [0, π], round trip, identity', () => {
  const id = Rotation.identity().toRotationVector();
  assert.ok(Array.isArray(id), "small results are plain arrays");
  assert.deepEqual(Array.from(id), [0, 0, 0]);
  assertArrayClose(Rotation.fromRotationVector([3 * PI / 2, 0, 0]).toRotationVector(), [-PI / 2, 0, 0], 1e-15);
  assertArrayClose(Rotation.fromAxisAngle([0, 0, 1], PI / 2).toRotationVector(), [0, 0, PI / 2], 1e-15);
  const rand = mulberry32(44);
  for (let i = 0; i < 500; i++) {
    const n = randomUnit(rand), ang = uniform(rand, 0, PI - 1e-6);
    const v = vscale(n, ang);
    const out = Rotation.fromRotationVector(v).toRotationVector();
    assert.equal(out.length, 3);
    assertArrayClose(out, v, 2e-15, `[${v}]`);
  }
  for (let i = 0; i < 500; i++) {
    const out = Rotation.fromQuaternion(randomQuat(rand)).toRotationVector();
    assert.ok(Math.hypot(...out) <= PI + 1e-15);
  }
  // at and near π
  assertArrayClose(Rotation.fromRotationVector([PI, 0, 0]).toRotationVector(), [PI, 0, 0], 1e-15);
  assertArrayClose(Rotation.fromRotationVector([0, 0, PI - 1e-9]).toRotationVector(), [0, 0, PI - 1e-9], 1e-15);
  assertArrayClose(Rotation.fromRotationVector([0, 0, -(PI - 1e-9)]).toRotationVector(), [0, 0, -(PI - 1e-9)], 1e-15);
  // just past π it wraps to the other side
  assertArrayClose(Rotation.fromRotationVector([0, PI + 1e-9, 0]).toRotationVector(), [0, -(PI - 1e-9), 0], 1e-15);
});

test('rotation vector: tiny angles keep full relative precision', () => {
  const out = Rotation.fromRotationVector([1e-10, 0, 0]).toRotationVector();
  assertArrayClose(out, [1e-10, 0, 0], 1e-25, '[1e-10, 0, 0]');
  const v = [1e-10, -2e-10, 3e-10];
  const o2 = Rotation.fromRotationVector(v).toRotationVector();
  for (let k = 0; k < 3; k++) assertClose(o2[k], v[k], Math.abs(v[k]) * 2e-15, `component ${k}`);
  for (const s of [1e-5, 1e-8, 1e-12, 1e-20, 1e-200, 1e-300]) {
    const w = [s, 2 * s, -2 * s];
    const o = Rotation.fromRotationVector(w).toRotationVector();
    for (let k = 0; k < 3; k++) assertClose(o[k], w[k], Math.abs(w[k]) * 2e-15, `scale ${s} component ${k}`);
  }
  // and the quaternion of a tiny rotation vector is exact: (v/2, 1)
  const qq = q(Rotation.fromRotationVector([0, 0, 2e-12]));
  assertClose(qq[2], 1e-12, 1e-27);
  assert.equal(qq[3], 1);
});

test('rotation vector with { degrees: true }', () => {
  assert.ok(rotErr(q(Rotation.fromRotationVector([90, 0, 0], { degrees: true })), qx(PI / 2)) <= 4.5e-16);
  assertArrayClose(Rotation.fromRotationVector([90, 0, 0], { degrees: true }).toRotationVector({ degrees: true }), [90, 0, 0], 1e-12);
  assertArrayClose(Rotation.fromRotationVector([0, 0, PI / 4]).toRotationVector({ degrees: true }), [0, 0, 45], 1e-12);
  assertArrayClose(Rotation.fromRotationVector([0, 270, 0], { degrees: true }).toRotationVector({ degrees: true }), [0, -90, 0], 1e-12);
});

test('rotation vector in degrees: the length is an angle, its whole turns off exactly; quarter turns exact', () => {
  // Before, the components went to radians first, which rounded in
  // proportion to the length: 1e10° was 1.1e-8 rad off, 1e15° 8.5e-4, 1e20° arbitrary.
  const { convert, Batch } = require('../../pkg');
  // Vectors whose length is exact in f64 (along an axis, or 13·2^k along
  // (3, 4, 12)): one ulp of a length of 1e5° is already 2.5e-13 rad.
  const vectors = [1e5, 1e10, 1e15, 1e20, 1e300, 3600 + 1e-9, 720 * 1e12 + 90].map((len) => [0, 0, len]);
  for (const k of [10, 40, 60, 200, 1000]) vectors.push(vscale([3, 4, 12], 2 ** k));
  vectors.push([-(2 ** 30) * 3, 2 ** 30 * 4, -(2 ** 30) * 12]);
  for (const v of vectors) {
    const len = Math.hypot(...v);
    // The same rotation as an axis and an angle, whose degrees are reduced exactly.
    const r = Rotation.fromRotationVector(v, { degrees: true });
    const want = Rotation.fromAxisAngle(v, len, { degrees: true });
    assert.ok(r.angleTo(want) <= 4.5e-16, `|v| = ${len}: ${r.angleTo(want)} rad`);
    // convert and Batch give the same bits.
    const batch = convert(new Float64Array(v), { from: 'rotationVector', to: 'quaternion', degrees: true });
    assert.deepEqual(Array.from(batch), r.toQuaternion(), `convert, |v| = ${len}`);
    const b = new Batch(1, { from: 'rotationVector', to: 'quaternion', degrees: true });
    b.input.set(v);
    b.runOne();
    assert.deepEqual(Array.from(b.output), r.toQuaternion(), `Batch, |v| = ${len}`);
    b.free();
  }
  // Tiny lengths, whose radians are subnormal: the same bits on every path.
  for (const v of [[1e-310, 0, 0], [0, 3e-320, 4e-320], [1e-300, 0, 0]]) {
    const single = Rotation.fromRotationVector(v, { degrees: true }).toQuaternion();
    assert.deepEqual(Array.from(convert(new Float64Array(v), { from: 'rotationVector', to: 'quaternion', degrees: true })), single, `${v}`);
    const aa = [1, 0, 0, v[0] + v[1] + v[2]];
    const one = Rotation.fromAxisAngle(aa.slice(0, 3), aa[3], { degrees: true }).toQuaternion();
    assert.deepEqual(Array.from(convert(new Float64Array(aa), { from: 'axisAngle', to: 'quaternion', degrees: true })), one, `axis-angle ${aa}`);
  }
  // Quarter turns about an axis give the integer matrix, as fromAxisAngle does.
  assert.deepEqual(Rotation.fromRotationVector([0, 0, 90], { degrees: true }).toMatrix(), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  assert.deepEqual(Rotation.fromRotationVector([0, -180, 0], { degrees: true }).toQuaternion(), [0, 1, 0, 0]);
  // And out: a turn about a coordinate axis is its angle, to the bit.
  for (const [axis, angle] of [[[0, 0, 1], 90], [[1, 0, 0], 45], [[0, 1, 0], 180], [[0, 0, -1], 30]]) {
    const r = Rotation.fromAxisAngle(axis, angle, { degrees: true });
    const angleDeg = r.toAxisAngle({ degrees: true }).angle;
    const rv = r.toRotationVector({ degrees: true });
    const fromAxis = r.toAxisAngle({ degrees: true }).axis.map((c) => c * angleDeg);
    assert.deepEqual(rv, fromAxis, `${angle}° about ${axis}`);
    assert.deepEqual(Array.from(convert(new Float64Array(r.toQuaternion()), { from: 'quaternion', to: 'rotationVector', degrees: true })), rv);
  }
  assert.deepEqual(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true }).toRotationVector({ degrees: true }), [0, 0, 90]);
});

test('axis-angle and rotation vector agree', () => {
  const rand = mulberry32(45);
  for (let i = 0; i < 200; i++) {
    const r = Rotation.fromQuaternion(randomQuat(rand));
    const { axis, angle } = r.toAxisAngle();
    assertArrayClose(r.toRotationVector(), vscale(axis, angle), 2e-15);
  }
});
