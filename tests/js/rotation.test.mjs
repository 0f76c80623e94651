// Rotation: quaternion input/output (normalization, scalarFirst, canonical
// sign), composition order, inverse, apply, angleTo, slerp, equals.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import {
  PI, DEG, mulberry32, uniform, qmul, qconj, qneg, qx, qy, qz, qnormalize, qFromAxisAngle,
  rotErr, randomQuat, randomUnit, quatToMatrix, matVec, assertClose, assertArrayClose,
} from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation } = require('../../pkg');

const q = (r) => Array.from(r.toQuaternion());

/** rotkit's canonical sign: w > 0; if w == 0 the first non-zero of x, y, z is positive. */
function assertCanonical(qq, label = '') {
  const [x, y, z, w] = qq;
  if (w !== 0) {
    assert.ok(w > 0, `${label}: w = ${w} must be > 0 in [${qq}]`);
  } else {
    const first = [x, y, z].find((v) => v !== 0);
    assert.ok(first > 0, `${label}: w == 0 and the first non-zero of x,y,z must be positive in [${qq}]`);
  }
}

test('identity', () => {
  const r = Rotation.identity();
  const out = r.toQuaternion();
  assert.ok(Array.isArray(out), 'toQuaternion returns a plain array');
  assert.deepEqual(Array.from(out), [0, 0, 0, 1]);
  assert.deepEqual(Array.from(r.toQuaternion({ scalarFirst: true })), [1, 0, 0, 0]);
  assert.deepEqual(Array.from(r.toMatrix()), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.deepEqual(Array.from(r.apply([1, 2, 3])), [1, 2, 3]);
});

test('fromQuaternion normalizes; toQuaternion is unit and canonical (random, any scale and sign)', () => {
  const rand = mulberry32(11);
  for (let i = 0; i < 500; i++) {
    const qq = randomQuat(rand);
    const scale = Math.exp(uniform(rand, -50, 50)) * (rand() < 0.5 ? -1 : 1);
    const out = q(Rotation.fromQuaternion(qq.map((v) => v * scale)));
    assertClose(Math.hypot(...out), 1, 2.3e-16, 'unit norm');
    assertCanonical(out, `[${qq}]·${scale}`);
    const expected = qq[3] < 0 ? qneg(qq) : qq;
    assertArrayClose(out, qnormalize(expected), 4.5e-16, `[${qq}]·${scale}`);
  }
});

test('quaternion normalization never overflows or underflows', () => {
  const cases = [
    [[1e300, 0, 0, 1e300], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
    [[1e-300, 0, 0, 0], [1, 0, 0, 0]],
    [[0, 0, 0, 1e-300], [0, 0, 0, 1]],
    [[1e-300, 1e-300, 1e-300, 1e-300], [0.5, 0.5, 0.5, 0.5]],
    [[Number.MAX_VALUE, Number.MAX_VALUE, Number.MAX_VALUE, Number.MAX_VALUE], [0.5, 0.5, 0.5, 0.5]],
    [[0, Number.MAX_VALUE, 0, 0], [0, 1, 0, 0]],
    [[0, 0, Number.MIN_VALUE, 0], [0, 0, 1, 0]], // smallest subnormal
    // subnormal inputs: the expected value from exact power-of-two scaling
    [[3e-320, 0, 0, 4e-320], (() => {
      const a = 3e-320 * 2 ** 1000, b = 4e-320 * 2 ** 1000, h = Math.hypot(a, b);
      return [a / h, 0, 0, b / h];
    })()],
    [[3e200, 0, 0, 4e200], [0.6, 0, 0, 0.8]],
  ];
  for (const [input, expected] of cases) {
    const out = q(Rotation.fromQuaternion(input));
    for (const v of out) assert.ok(Number.isFinite(v), `[${input}] -> [${out}]`);
    assertArrayClose(out, expected, 4.5e-16, `[${input}]`);
  }
});

test('canonical sign of the output quaternion', () => {
  const cases = [
    [[0, 0, 0, -1], [0, 0, 0, 1]],
    [[-1, 0, 0, 0], [1, 0, 0, 0]],
    [[0, -1, 0, 0], [0, 1, 0, 0]],
    [[0, 0, -1, 0], [0, 0, 1, 0]],
    [[0, -1, 1, 0], [0, -Math.SQRT1_2, Math.SQRT1_2, 0].map((v) => -v)],
    [[0, 0, -3, 4], [0, 0, -0.6, 0.8]],
    [[-0.5, 0.5, 0.5, -0.5], [0.5, -0.5, -0.5, 0.5]],
    [[1, -1, 0, 0], [Math.SQRT1_2, -Math.SQRT1_2, 0, 0]],
    [[-1, 1, 0, 0], [Math.SQRT1_2, -Math.SQRT1_2, 0, 0]],
  ];
  for (const [input, expected] of cases) {
    const out = q(Rotation.fromQuaternion(input));
    assertCanonical(out, `[${input}]`);
    assertArrayClose(out, expected, 2.3e-16, `[${input}]`);
  }
  // w == -0 counts as zero: the first non-zero of x, y, z decides
  const out = q(Rotation.fromQuaternion([-1, 0, 0, -0]));
  assert.equal(out[0], 1);
  assertCanonical(out, '[-1, 0, 0, -0]');
});

test('scalarFirst reads and writes [w, x, y, z]', () => {
  const r = Rotation.fromQuaternion([1, 2, 3, 4], { scalarFirst: true }); // w=1, x=2, y=3, z=4
  const n = Math.sqrt(30);
  assertArrayClose(r.toQuaternion(), [2 / n, 3 / n, 4 / n, 1 / n], 2.3e-16, 'xyzw');
  assertArrayClose(r.toQuaternion({ scalarFirst: true }), [1 / n, 2 / n, 3 / n, 4 / n], 2.3e-16, 'wxyz');
  assertArrayClose(r.toQuaternion({ scalarFirst: false }), [2 / n, 3 / n, 4 / n, 1 / n], 2.3e-16, 'explicit false');
  const r2 = Rotation.fromQuaternion([1, 2, 3, 4], { scalarFirst: false });
  assertArrayClose(r2.toQuaternion(), [1 / n, 2 / n, 3 / n, 4 / n], 2.3e-16);
  // empty / undefined options mean the default
  assertArrayClose(Rotation.fromQuaternion([1, 2, 3, 4], {}).toQuaternion(), [1 / n, 2 / n, 3 / n, 4 / n], 2.3e-16);
  assertArrayClose(Rotation.fromQuaternion([1, 2, 3, 4], undefined).toQuaternion(undefined), [1 / n, 2 / n, 3 / n, 4 / n], 2.3e-16);
  // array-likes
  assertArrayClose(Rotation.fromQuaternion(new Float64Array([0, 0, 1, 1])).toQuaternion(), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 2.3e-16);
  assertArrayClose(Rotation.fromQuaternion(new Float32Array([0, 0, 1, 1])).toQuaternion(), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 2.3e-16);
});

test('returned arrays are copies (mutating them does not change the rotation)', () => {
  const r = Rotation.fromQuaternion(qz(0.5));
  const a = r.toQuaternion();
  a[0] = 42; a[3] = -7;
  assertArrayClose(r.toQuaternion(), qz(0.5), 2.3e-16);
  const m = r.toMatrix();
  m[0] = 42;
  assert.notEqual(r.toMatrix()[0], 42);
});

test('toMatrix(out) fills out (any array or typed array of 9) with the same numbers and returns it', () => {
  const r = Rotation.fromEuler('zxz', [0.3, 1.1, -2.2]);
  const want = Array.from(r.toMatrix());
  for (const out of [new Float64Array(9), new Array(9).fill(0)]) {
    assert.equal(r.toMatrix(out), out);
    assert.deepEqual(Array.from(out), want);
  }
  const f32 = r.toMatrix(new Float32Array(9));
  assert.deepEqual(Array.from(f32), Array.from(Float32Array.from(want)));
  for (const bad of [new Float64Array(8), [], {}, null, 'm', new Float64Array(16)]) {
    assert.throws(() => r.toMatrix(bad), (e) => e instanceof TypeError && /^out must be/.test(e.message), String(bad));
  }
});

test('multiply is this·other: other is applied first', () => {
  const a = Rotation.fromAxisAngle([0, 0, 1], PI / 2); // 90° about z
  const b = Rotation.fromAxisAngle([1, 0, 0], PI / 2); // 90° about x
  const ab = a.multiply(b);
  // b first: y -> z, then a: z -> z
  assertArrayClose(ab.apply([0, 1, 0]), [0, 0, 1], 1e-15, 'a·b applied to y');
  // a first: y -> -x, then b: -x -> -x
  assertArrayClose(b.multiply(a).apply([0, 1, 0]), [-1, 0, 0], 1e-15, 'b·a applied to y');
  const rand = mulberry32(21);
  for (let i = 0; i < 200; i++) {
    const p = randomQuat(rand), r = randomQuat(rand), v = [uniform(rand, -2, 2), uniform(rand, -2, 2), uniform(rand, -2, 2)];
    const P = Rotation.fromQuaternion(p), R = Rotation.fromQuaternion(r);
    const PR = P.multiply(R);
    assert.ok(rotErr(q(PR), qmul(p, r)) <= 1e-15, 'quaternion product p·r');
    assertArrayClose(PR.apply(v), P.apply(R.apply(v)), 1e-14, 'apply(P·R, v) = P(R v)');
  }
  // inputs are not modified
  assertArrayClose(a.toQuaternion(), qz(PI / 2), 2.3e-16);
  assertArrayClose(b.toQuaternion(), qx(PI / 2), 2.3e-16);
});

test('apply rotates vectors (column-vector convention)', () => {
  const rz = Rotation.fromAxisAngle([0, 0, 1], PI / 2);
  const out = rz.apply([1, 0, 0]);
  assert.ok(Array.isArray(out));
  assert.equal(out.length, 3);
  assertArrayClose(out, [0, 1, 0], 1e-15, '90° about z maps x to y');
  assertArrayClose(Rotation.fromAxisAngle([1, 0, 0], PI / 2).apply([0, 1, 0]), [0, 0, 1], 1e-15, '90° about x maps y to z');
  assertArrayClose(Rotation.fromAxisAngle([0, 1, 0], PI / 2).apply([0, 0, 1]), [1, 0, 0], 1e-15, '90° about y maps z to x');
  const rand = mulberry32(22);
  for (let i = 0; i < 200; i++) {
    const qq = randomQuat(rand), v = [uniform(rand, -5, 5), uniform(rand, -5, 5), uniform(rand, -5, 5)];
    const got = Rotation.fromQuaternion(qq).apply(v);
    assertArrayClose(got, matVec(quatToMatrix(qq), v), 1e-14);
    // the vector's length is preserved
    assertClose(Math.hypot(...got), Math.hypot(...v), 1e-14);
  }
  // large and tiny vectors scale
  assertArrayClose(rz.apply([1e300, 0, 0]), [0, 1e300, 0], 1e285);
  assertArrayClose(rz.apply(new Float64Array([2, 0, 0])), [0, 2, 0], 1e-15);
});

test('inverse', () => {
  const rand = mulberry32(23);
  for (let i = 0; i < 200; i++) {
    const qq = randomQuat(rand);
    const r = Rotation.fromQuaternion(qq);
    const inv = r.inverse();
    assert.ok(rotErr(q(inv), qconj(qq)) <= 4.5e-16);
    assertCanonical(q(inv), 'inverse');
    assert.ok(rotErr(q(r.multiply(inv)), [0, 0, 0, 1]) <= 1e-15);
    assert.ok(rotErr(q(inv.multiply(r)), [0, 0, 0, 1]) <= 1e-15);
    const v = [1, -2, 0.5];
    assertArrayClose(inv.apply(r.apply(v)), v, 1e-14);
  }
  assert.ok(rotErr(q(Rotation.identity().inverse()), [0, 0, 0, 1]) === 0);
});

test('angleTo is the rotation distance in [0, π]', () => {
  const id = Rotation.identity();
  assertClose(id.angleTo(Rotation.fromAxisAngle([0, 0, 1], PI / 2)), PI / 2, 1e-15);
  assertClose(id.angleTo(Rotation.fromAxisAngle([1, 0, 0], PI)), PI, 1e-15);
  assertClose(id.angleTo(Rotation.fromAxisAngle([1, 0, 0], 3 * PI / 2)), PI / 2, 1e-15, '270° is 90° away');
  assert.equal(id.angleTo(id), 0);
  // In degrees, as magnitude() takes it; a misspelt option is refused (it was ignored: radians).
  assert.equal(id.angleTo(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true }), { degrees: true }), 90);
  assert.equal(id.angleTo(Rotation.fromAxisAngle([1, 0, 0], PI), { degrees: false }), PI);
  assert.throws(() => id.angleTo(id, { degree: true }), (e) => e instanceof TypeError && /^opts: unknown option 'degree'/.test(e.message));
  // near π: full precision, and never above π
  assertClose(id.angleTo(Rotation.fromAxisAngle([0, 1, 1], PI - 1e-10)), PI - 1e-10, 1e-15);
  assertClose(id.angleTo(Rotation.fromQuaternion([0, 0, 1, 0])), PI, 0);
  // tiny angles keep their relative precision (atan2, not acos)
  assertClose(id.angleTo(Rotation.fromAxisAngle([0, 1, 0], 1e-10)), 1e-10, 1e-24);
  // (0.3 + 1e-9) − 0.3 is 1.0000000272e-9 in floating point; the rounded quaternions allow ~1e-16
  assertClose(Rotation.fromQuaternion(qz(0.3)).angleTo(Rotation.fromQuaternion(qz(0.3 + 1e-9))), (0.3 + 1e-9) - 0.3, 2e-16);
  // q ≡ −q
  const rand = mulberry32(24);
  for (let i = 0; i < 200; i++) {
    const p = randomQuat(rand), r = randomQuat(rand);
    const P = Rotation.fromQuaternion(p), R = Rotation.fromQuaternion(r);
    const a = P.angleTo(R);
    assert.ok(a >= 0 && a <= PI);
    assertClose(a, rotErr(p, r), 1e-15);
    assertClose(R.angleTo(P), a, 1e-15, 'symmetric');
    assertClose(P.angleTo(Rotation.fromQuaternion(qneg(r))), a, 1e-15, 'q ≡ −q');
  }
});

test('slerp: endpoints, midpoint, fractions, shortest path', () => {
  const id = Rotation.identity();
  const rz = Rotation.fromAxisAngle([0, 0, 1], PI / 2);
  assert.ok(rotErr(q(id.slerp(rz, 0)), [0, 0, 0, 1]) <= 4.5e-16);
  assert.ok(rotErr(q(id.slerp(rz, 1)), qz(PI / 2)) <= 1e-15);
  assert.ok(rotErr(q(id.slerp(rz, 0.5)), qz(PI / 4)) <= 1e-15, 'midpoint is 45° about z');
  assert.ok(rotErr(q(id.slerp(rz, 0.25)), qz(PI / 8)) <= 1e-15);
  // the same rotation given as −q: slerp still takes the short way
  const rzNeg = Rotation.fromQuaternion(qneg(qz(PI / 2)));
  assert.ok(rotErr(q(id.slerp(rzNeg, 0.5)), qz(PI / 4)) <= 1e-15, 'shortest path with −q');
  // 270° about z is 90° about −z: the midpoint is 45° about −z
  const r270 = Rotation.fromAxisAngle([0, 0, 1], 3 * PI / 2);
  assert.ok(rotErr(q(id.slerp(r270, 0.5)), qz(-PI / 4)) <= 1e-15);
  // general: slerp(p, r, t) = p·(p⁻¹r)^t; the angle from p is t·angleTo
  const rand = mulberry32(25);
  for (let i = 0; i < 100; i++) {
    const p = randomQuat(rand), r = randomQuat(rand), t = rand();
    const P = Rotation.fromQuaternion(p), R = Rotation.fromQuaternion(r);
    const S = P.slerp(R, t);
    const total = P.angleTo(R);
    assertClose(P.angleTo(S), t * total, 1e-14, 'angle from start');
    assertClose(S.angleTo(R), (1 - t) * total, 1e-14, 'angle to end');
    // on the geodesic: the relative rotation about the same axis
    const d = qmul(qconj(p), r);
    const dn = d[3] < 0 ? qneg(d) : d;
    const ang = 2 * Math.atan2(Math.hypot(dn[0], dn[1], dn[2]), dn[3]);
    const expected = qmul(p, qFromAxisAngle([dn[0], dn[1], dn[2]], t * ang));
    assert.ok(rotErr(q(S), expected) <= 1e-14, 'slerp on the geodesic');
  }
  // exactly 180° apart: the midpoint is the 90° rotation about the same axis
  assert.ok(rotErr(q(id.slerp(Rotation.fromQuaternion([1, 0, 0, 0]), 0.5)), qx(PI / 2)) <= 1e-15, '180° apart');
  assert.ok(rotErr(q(Rotation.fromQuaternion(qy(0.3)).slerp(Rotation.fromQuaternion(qmul(qy(0.3), qz(PI))), 0.25)),
    qmul(qy(0.3), qz(PI / 4))) <= 1e-15, '180° apart, general');
  // slerp of a rotation with itself
  const r = Rotation.fromQuaternion(qx(1));
  assert.ok(rotErr(q(r.slerp(r, 0.3)), qx(1)) <= 1e-15);
  // tiny separation
  const a = Rotation.fromQuaternion(qy(0.2)), b = Rotation.fromQuaternion(qy(0.2 + 1e-12));
  assert.ok(rotErr(q(a.slerp(b, 0.5)), qy(0.2 + 0.5e-12)) <= 4e-16);
});

test('equals: q and −q are equal; tolerance', () => {
  const rand = mulberry32(26);
  for (let i = 0; i < 50; i++) {
    const qq = randomQuat(rand);
    const a = Rotation.fromQuaternion(qq), b = Rotation.fromQuaternion(qneg(qq));
    assert.equal(a.equals(b), true, 'q ≡ −q');
    assert.equal(b.equals(a), true);
    assert.equal(a.equals(a), true);
    // a rotation built another way
    assert.equal(a.equals(Rotation.fromMatrix(a.toMatrix())), true);
  }
  const a = Rotation.fromQuaternion(qz(0.5));
  const b = Rotation.fromQuaternion(qz(0.5 + 1e-3));
  assert.equal(a.equals(b), false, '1e-3 rad apart are not equal by default');
  assert.equal(a.equals(b, 1e-2), true, 'within tol 1e-2');
  assert.equal(a.equals(b, 1e-5), false, 'not within tol 1e-5');
  assert.equal(Rotation.identity().equals(Rotation.fromQuaternion(qx(PI))), false);
  // fromEuler ZYX == xyz reversed (the seed's identity) by equals
  assert.equal(Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]).equals(Rotation.fromEuler('xyz', [0.3, 0.2, 0.1])), true);
});

test('degrees option round-trips consistently through every representation', () => {
  const r = Rotation.fromEuler('ZYX', [30, 45, 60], { degrees: true });
  const viaRad = Rotation.fromEuler('ZYX', [30 * DEG, 45 * DEG, 60 * DEG]);
  assert.ok(r.equals(viaRad));
  const aa = r.toAxisAngle({ degrees: true });
  assert.ok(Rotation.fromAxisAngle(aa.axis, aa.angle, { degrees: true }).equals(r));
  const rv = r.toRotationVector({ degrees: true });
  assert.ok(Rotation.fromRotationVector(rv, { degrees: true }).equals(r));
});

test('objects can be freed; other objects keep working', () => {
  const a = Rotation.fromQuaternion(qx(0.3));
  const b = Rotation.fromQuaternion(qy(0.3));
  a.free();
  assert.ok(rotErr(q(b), qy(0.3)) <= 4.5e-16);
  const c = Rotation.fromEuler('XYZ', [0.1, 0.2, 0.3]);
  assert.ok(rotErr(q(c), qmul(qmul(qx(0.1), qy(0.2)), qz(0.3))) <= 1e-15);
  // many short-lived objects
  for (let i = 0; i < 10000; i++) Rotation.fromAxisAngle(randomUnit(mulberry32(i)), 0.1).free();
});

test('sequence lookups are cached without letting a bad sequence through after a good one', () => {
  const r = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]);
  for (const bad of ['', 'XyZ', 'ZYZY']) {
    r.toEuler('ZYX');
    assert.throws(() => r.toEuler(bad), RangeError, JSON.stringify(bad));
  }
  for (const bad of [null, undefined, {}]) {
    r.toEuler('ZYX');
    assert.throws(() => r.toEuler(bad), TypeError, String(bad));
  }
  assert.deepEqual(r.toEuler('ZYX').angles.map((a) => Number(a.toFixed(12))), [0.1, 0.2, 0.3]);
});

test('magnitude: radians, or degrees with { degrees: true } (it ignored the option), and its options checked', () => {
  const rand = mulberry32(0x3a9);
  for (let i = 0; i < 200; i++) {
    const angle = uniform(rand, 0, PI);
    const r = Rotation.fromAxisAngle(randomUnit(rand), angle);
    const rad = r.magnitude();
    assert.ok(Math.abs(rad - angle) <= 4e-16 * Math.max(angle, 1), `${angle}: ${rad}`);
    // The same number in degrees, converted as every other angle output is.
    assert.equal(r.magnitude({ degrees: true }), rad * (180 / PI));
    assert.equal(r.magnitude({ degrees: false }), rad);
  }
  assert.ok(Math.abs(Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true }).magnitude({ degrees: true }) - 90) <= 1.5e-14);
  assert.throws(() => Rotation.identity().magnitude({ degree: true }), { name: 'TypeError', message: /unknown option 'degree'; did you mean 'degrees'\?/ });
});

test('deep equality tells rotations apart: node:assert and the checkers that compare Object.prototype.toString', () => {
  // Their state is in private fields, which deep equality does not see: any
  // two rotations were deepStrictEqual (and toEqual in Jest and Vitest).
  const { Quaternion } = require('../../pkg');
  const { Rotations, DavenportAxes } = require('../../pkg/toolkit');
  const a = Rotation.fromEuler('ZYX', [90, 0, 0], { degrees: true });
  assert.notDeepStrictEqual(a, Rotation.identity());
  assert.notDeepStrictEqual([a], [Rotation.identity()]);
  assert.deepStrictEqual(a, Rotation.fromQuaternion(q(a)));
  assert.equal(Object.prototype.toString.call(a), `[object ${String(a)}]`);
  assert.notDeepStrictEqual(new Quaternion(1, 2, 3, 4), new Quaternion(1, 2, 3, 5));
  assert.deepStrictEqual(new Quaternion(1, 2, 3, 4), new Quaternion(1, 2, 3, 4));
  const set = Rotations.random(5, { seed: 1 });
  assert.deepStrictEqual(set, Rotations.random(5, { seed: 1 }));
  assert.notDeepStrictEqual(set, Rotations.random(5, { seed: 2 }));
  assert.notDeepStrictEqual(set, set.slice(0, 4));
  // Signs flipped in pairs: a hash whose top bits stay to themselves (FNV) gave both the same tag.
  const flipped = (signs) => Rotations.fromQuaternions(new Float64Array([0.5, 0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.9].map((v, i) => v * signs[i])));
  assert.notDeepStrictEqual(flipped([1, 1, 1, 1, 1, 1, 1, 1]), flipped([-1, -1, 1, 1, 1, 1, 1, 1]));
  assert.notDeepStrictEqual(flipped([1, 1, 1, 1, 1, 1, 1, 1]), flipped([1, -1, 1, 1, 1, -1, 1, 1]));
  // One component of one quaternion apart.
  const changed = set.toQuaternions();
  changed[13] += 1e-9;
  assert.notDeepStrictEqual(set, Rotations.fromQuaternions(changed));
  assert.deepStrictEqual(new DavenportAxes([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'e'), new DavenportAxes([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'e'));
  assert.notDeepStrictEqual(new DavenportAxes([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'e'), new DavenportAxes([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'i'));
  // Anything else of the class (its prototype) is tagged with the class's name, and the tag never throws.
  assert.equal(Object.prototype.toString.call(Rotation.prototype), '[object Rotation]');
  assert.equal(Object.prototype.toString.call(Rotations.prototype), '[object Rotations]');
  const freed = Rotation.identity();
  freed.free();
  assert.equal(Object.prototype.toString.call(freed), '[object Rotation(freed)]');
});
