// Independent plain-JavaScript reference math for the rotkit tests.
//
// Nothing here calls rotkit: every expected value in the other test files is
// computed from these few formulas (Hamilton product, elemental rotations,
// quaternion -> matrix), so a bug in rotkit cannot hide behind itself.
//
// Quaternions are arrays [x, y, z, w] (scalar last), matching rotkit's default.
// Matrices are 9 numbers, row-major, acting on column vectors (v' = R v).
//
// This file is imported by the other tests; run directly (as `node --test`
// does) it also tests the reference itself against hand-checked values.

import test from 'node:test';
import assert from 'node:assert/strict';
import { pathToFileURL } from 'node:url';

export const PI = Math.PI;
export const DEG = PI / 180;

// ---------------------------------------------------------------- PRNG ----
/** mulberry32: tiny deterministic PRNG returning floats in [0, 1). */
export function mulberry32(seed) {
  let a = seed >>> 0;
  return function next() {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
/** Uniform float in [lo, hi). */
export const uniform = (rand, lo, hi) => lo + (hi - lo) * rand();

/** `n` seeded numbers in [-1, 1), from a 64-bit LCG (Knuth's MMIX constants), as a Float64Array. */
export function seededNumbers(seed, n) {
  let s = BigInt(seed);
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    s = (s * 6364136223846793005n + 1442695040888963407n) & 0xffffffffffffffffn;
    out[i] = Number(s >> 11n) / 2 ** 53 * 2 - 1;
  }
  return out;
}

// ---------------------------------------------------------- quaternions ----
/** Hamilton product a·b, both [x, y, z, w]. */
export function qmul(a, b) {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}
export const qconj = (q) => [-q[0], -q[1], -q[2], q[3]];
export const qneg = (q) => [-q[0], -q[1], -q[2], -q[3]];
export const qnorm = (q) => Math.hypot(q[0], q[1], q[2], q[3]);
export const qnormalize = (q) => {
  const n = qnorm(q);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
};
/** Elemental rotation quaternions (active, right-handed). */
export const qx = (a) => [Math.sin(a / 2), 0, 0, Math.cos(a / 2)];
export const qy = (a) => [0, Math.sin(a / 2), 0, Math.cos(a / 2)];
export const qz = (a) => [0, 0, Math.sin(a / 2), Math.cos(a / 2)];
export const qaxis = (letter, a) => ({ x: qx, y: qy, z: qz })[letter.toLowerCase()](a);

/** Rotation quaternion for axis n (any length) and angle a. */
export function qFromAxisAngle(n, a) {
  const len = Math.hypot(n[0], n[1], n[2]);
  const s = Math.sin(a / 2) / len;
  return [n[0] * s, n[1] * s, n[2] * s, Math.cos(a / 2)];
}

/**
 * Reference Euler composition in SciPy's convention.
 * Intrinsic (UPPERCASE) 'ABC', [a, b, c]: q = qA(a)·qB(b)·qC(c) (product in sequence order).
 * Extrinsic (lowercase) 'abc', [a, b, c]: q = qC(c)·qB(b)·qA(a) (reverse order).
 */
export function refEuler(seq, angles) {
  const [a, b, c] = angles;
  const q1 = qaxis(seq[0], a), q2 = qaxis(seq[1], b), q3 = qaxis(seq[2], c);
  return seq === seq.toUpperCase()
    ? qmul(qmul(q1, q2), q3)
    : qmul(qmul(q3, q2), q1);
}

/**
 * Rotation distance: the angle of q1⁻¹·q2, computed with atan2 (accurate for
 * tiny angles, unlike acos), taking q ≡ −q into account. Scale-invariant, so
 * q1 and q2 need not be unit.
 */
export function rotErr(q1, q2) {
  const d = qmul(qconj(q1), q2);
  return 2 * Math.atan2(Math.hypot(d[0], d[1], d[2]), Math.abs(d[3]));
}

/** Random unit quaternion, uniform on SO(3) (Shoemake). */
export function randomQuat(rand) {
  const u1 = rand(), u2 = 2 * PI * rand(), u3 = 2 * PI * rand();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  return [a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3)];
}
/** Random unit 3-vector. */
export function randomUnit(rand) {
  const z = uniform(rand, -1, 1), t = uniform(rand, -PI, PI), r = Math.sqrt(1 - z * z);
  return [r * Math.cos(t), r * Math.sin(t), z];
}

// ------------------------------------------------------------- matrices ----
/** Row-major 3x3 rotation matrix of unit quaternion [x, y, z, w]. */
export function quatToMatrix(q) {
  const [x, y, z, w] = q;
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
    2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
  ];
}
export const matMul = (A, B) => {
  const C = new Array(9).fill(0);
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      for (let k = 0; k < 3; k++) C[3 * i + j] += A[3 * i + k] * B[3 * k + j];
  return C;
};
export const matT = (A) => [A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]];
export const matVec = (A, v) => [
  A[0] * v[0] + A[1] * v[1] + A[2] * v[2],
  A[3] * v[0] + A[4] * v[1] + A[5] * v[2],
  A[6] * v[0] + A[7] * v[1] + A[8] * v[2],
];
export const det3 = (A) =>
  A[0] * (A[4] * A[8] - A[5] * A[7]) -
  A[1] * (A[3] * A[8] - A[5] * A[6]) +
  A[2] * (A[3] * A[7] - A[4] * A[6]);
export const frob = (A) => Math.hypot(...A);
export const matSub = (A, B) => A.map((a, i) => a - B[i]);
export const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
/** ‖MᵀM − I‖_F */
export const orthoError = (M) => frob(matSub(matMul(matT(M), M), I3));
export const diag = (a, b, c) => [a, 0, 0, 0, b, 0, 0, 0, c];
/** 180° rotation about unit axis n: 2nnᵀ − I. */
export const halfTurn = (n) => [
  2 * n[0] * n[0] - 1, 2 * n[0] * n[1], 2 * n[0] * n[2],
  2 * n[1] * n[0], 2 * n[1] * n[1] - 1, 2 * n[1] * n[2],
  2 * n[2] * n[0], 2 * n[2] * n[1], 2 * n[2] * n[2] - 1,
];

// -------------------------------------------------------------- vectors ----
export const vnorm = (v) => Math.hypot(v[0], v[1], v[2]);
export const vscale = (v, s) => [v[0] * s, v[1] * s, v[2] * s];
export const vdist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
export const maxAbsDiff = (a, b) => {
  assert.equal(a.length, b.length, `length ${a.length} != ${b.length}`);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};

// ---------------------------------------------------------- sequences ------
export const TAIT_BRYAN = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
export const PROPER = ['xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
/** All 24 sequences: 12 letter sequences, extrinsic (lower) and intrinsic (UPPER). */
export const ALL_SEQS = [...TAIT_BRYAN, ...PROPER].flatMap((s) => [s, s.toUpperCase()]);
export const isProper = (seq) => seq[0].toLowerCase() === seq[2].toLowerCase();

/** Wrap an angle into [-π, π]. */
export const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

// ------------------------------------------------------------- asserts -----
export function assertClose(actual, expected, tol, msg = '') {
  const d = Math.abs(actual - expected);
  assert.ok(d <= tol, `${msg} expected ${expected}, got ${actual} (|diff| ${d} > ${tol})`);
}
export function assertArrayClose(actual, expected, tol, msg = '') {
  assert.equal(actual.length, expected.length, `${msg} length`);
  const d = maxAbsDiff(Array.from(actual), expected);
  assert.ok(d <= tol,
    `${msg} expected [${expected}], got [${Array.from(actual)}] (max |diff| ${d} > ${tol})`);
}
export function assertRotClose(actualQ, expectedQ, tol, msg = '') {
  const e = rotErr(Array.from(actualQ), expectedQ);
  assert.ok(e <= tol, `${msg} rotation error ${e} rad > ${tol}: got [${Array.from(actualQ)}], expected [${expectedQ}]`);
  return e;
}

/**
 * Assert that fn throws an instance of Class (TypeError / RangeError), never a
 * WebAssembly.RuntimeError, with a message matching re (the parameter's name).
 */
export function assertThrowsKind(fn, Class, re, label = '') {
  let threw = false, err;
  try { fn(); } catch (e) { threw = true; err = e; }
  assert.ok(threw, `${label}: expected ${Class.name}, but nothing was thrown`);
  assert.ok(!(err instanceof WebAssembly.RuntimeError),
    `${label}: threw WebAssembly.RuntimeError (a Rust panic): ${err && err.message}`);
  assert.ok(err instanceof Class,
    `${label}: expected ${Class.name}, got ${err && err.constructor && err.constructor.name}: ${err && err.message ? err.message : String(err)}`);
  if (re) assert.match(String(err.message), re, `${label}: message should name the parameter`);
  return err;
}

/** What f throws, for a test to read its fields; fails the test if f throws nothing. */
export function thrown(f) {
  try {
    f();
  } catch (e) {
    return e;
  }
  assert.fail(`${f} did not throw`);
}

/** Asserts that f throws a `cls` with exactly `message` (and error kind `kind`, where given); returns it. */
export function refuses(f, cls, message, kind) {
  const e = thrown(f);
  assert.ok(e instanceof cls, `${e}`);
  assert.equal(e.message, message);
  if (kind !== undefined) assert.equal(e.kind, kind);
  return e;
}

// ---------------------------------------------------- self-tests -----------
const runDirectly = process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href;
if (runDirectly) {
  test('reference: Hamilton product matches the seed (2,1,1,3)·(2,1,1,0)·(1,1,1,1) = (-12,4,14,2) (w,x,y,z)', () => {
    // [x,y,z,w] layout
    assert.deepEqual(qmul(qmul([1, 1, 3, 2], [1, 1, 0, 2]), [1, 1, 1, 1]), [4, 14, 2, -12]);
    // i·j = k, j·k = i, k·i = j, i·i = -1
    assert.deepEqual(qmul([1, 0, 0, 0], [0, 1, 0, 0]), [0, 0, 1, 0]);
    assert.deepEqual(qmul([0, 1, 0, 0], [0, 0, 1, 0]), [1, 0, 0, 0]);
    assert.deepEqual(qmul([0, 0, 1, 0], [1, 0, 0, 0]), [0, 1, 0, 0]);
    assert.deepEqual(qmul([1, 0, 0, 0], [1, 0, 0, 0]), [0, 0, 0, -1]);
  });

  test('reference: elemental matrices are the right-handed active ones', () => {
    const a = 0.3, c = Math.cos(a), s = Math.sin(a);
    assertArrayClose(quatToMatrix(qx(a)), [1, 0, 0, 0, c, -s, 0, s, c], 1e-15, 'Rx');
    assertArrayClose(quatToMatrix(qy(a)), [c, 0, s, 0, 1, 0, -s, 0, c], 1e-15, 'Ry');
    assertArrayClose(quatToMatrix(qz(a)), [c, -s, 0, s, c, 0, 0, 0, 1], 1e-15, 'Rz');
    // 90° about z maps x to y
    assertArrayClose(matVec(quatToMatrix(qz(PI / 2)), [1, 0, 0]), [0, 1, 0], 4e-16);
  });

  test('reference: intrinsic ZYX(a,b,c) == extrinsic xyz(c,b,a); matrix of a product is the product of matrices', () => {
    const rand = mulberry32(1);
    for (let i = 0; i < 50; i++) {
      const a = uniform(rand, -PI, PI), b = uniform(rand, -PI / 2, PI / 2), c = uniform(rand, -PI, PI);
      assert.ok(rotErr(refEuler('ZYX', [a, b, c]), refEuler('xyz', [c, b, a])) < 1e-15);
      const p = randomQuat(rand), q = randomQuat(rand);
      assertArrayClose(quatToMatrix(qmul(p, q)), matMul(quatToMatrix(p), quatToMatrix(q)), 1e-15);
    }
  });

  test('reference: rotErr is exact for tiny angles and ignores sign', () => {
    assertClose(rotErr([0, 0, 0, 1], qx(1e-10)), 1e-10, 1e-25);
    assertClose(rotErr([0, 0, 0, 1], qneg(qx(0.5))), 0.5, 1e-16);
    assertClose(rotErr(qz(0.1), qz(0.4)), 0.3, 1e-15);
  });

  test('reference: seed quaternion of intrinsic ZYX (45°, 90°, 0°)', () => {
    const q = refEuler('ZYX', [45 * DEG, 90 * DEG, 0]);
    assertArrayClose([q[3], q[0], q[1], q[2]], [0.6533, -0.2706, 0.6533, 0.2706], 5e-5);
  });

  test('reference: mulberry32 is deterministic and in [0,1)', () => {
    const r1 = mulberry32(42), r2 = mulberry32(42);
    for (let i = 0; i < 1000; i++) {
      const v = r1();
      assert.equal(v, r2());
      assert.ok(v >= 0 && v < 1);
    }
  });
}
