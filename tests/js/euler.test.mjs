// Euler angles in all 24 conventions (SciPy syntax): composition against an
// independent reference, round trips on random angles and on sweeps toward
// gimbal lock, returned ranges, the gimbal-lock rule, degrees.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import {
  PI, DEG, mulberry32, uniform, refEuler, rotErr, qmul, qx, qy, qz, qneg,
  ALL_SEQS, isProper, assertClose, assertArrayClose, randomQuat,
} from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation } = require('../../pkg');

const ROUND_TRIP_TOL = 4e-15; // spec: round-trip rotation error outside the 1e-7 band
const LOCK_BAND_TOL = 4e-7; // spec: inside the 1e-7 band
const COMPOSE_TOL = 1e-14;

const q = (r) => Array.from(r.toQuaternion());

/** Singular middle angles: ±π/2 (Tait-Bryan), 0 and π (proper). */
const poles = (seq) => (isProper(seq) ? [0, PI] : [PI / 2, -PI / 2]);

function randomAngles(rand, seq) {
  const mid = isProper(seq) ? uniform(rand, 0, PI) : uniform(rand, -PI / 2, PI / 2);
  return [uniform(rand, -PI, PI), mid, uniform(rand, -PI, PI)];
}

function assertRanges(seq, angles, label) {
  assert.equal(angles.length, 3, label);
  const [a, b, c] = angles;
  for (const v of angles) assert.ok(Number.isFinite(v), `${label}: non-finite angle ${angles}`);
  assert.ok(a >= -PI && a <= PI, `${label}: first angle ${a} outside [-π, π]`);
  assert.ok(c >= -PI && c <= PI, `${label}: third angle ${c} outside [-π, π]`);
  if (isProper(seq)) assert.ok(b >= 0 && b <= PI, `${label}: middle angle ${b} outside [0, π]`);
  else assert.ok(b >= -PI / 2 && b <= PI / 2, `${label}: middle angle ${b} outside [-π/2, π/2]`);
}

/** Distance of the middle angle from its nearest singular value. */
const lockDistance = (seq, mid) =>
  Math.min(...poles(seq).map((p) => Math.abs(Math.atan2(Math.sin(mid - p), Math.cos(mid - p)))));

test('the reference composition rules, spelled out for ZYX and xyz', () => {
  const [a, b, c] = [0.3, -0.7, 1.9];
  const r1 = Rotation.fromEuler('ZYX', [a, b, c]);
  assert.ok(rotErr(q(r1), qmul(qmul(qz(a), qy(b)), qx(c))) <= COMPOSE_TOL, 'ZYX = qz(a)·qy(b)·qx(c)');
  const r2 = Rotation.fromEuler('xyz', [a, b, c]);
  assert.ok(rotErr(q(r2), qmul(qmul(qz(c), qy(b)), qx(a))) <= COMPOSE_TOL, 'xyz = qz(c)·qy(b)·qx(a)');
  // intrinsic ZYX (yaw, pitch, roll) == extrinsic xyz with the angles reversed
  const r3 = Rotation.fromEuler('xyz', [c, b, a]);
  assert.ok(rotErr(q(r1), q(r3)) <= COMPOSE_TOL);
  assert.ok(r1.equals(r3));
});

test('fromEuler equals the product of elemental rotations for all 24 sequences (random angles)', () => {
  const rand = mulberry32(0xe1e1);
  let worst = 0;
  for (const seq of ALL_SEQS) {
    for (let i = 0; i < 200; i++) {
      // any angles are accepted as input, not only canonical ranges
      const angles = [uniform(rand, -4, 4), uniform(rand, -4, 4), uniform(rand, -4, 4)];
      const got = q(Rotation.fromEuler(seq, angles));
      const e = rotErr(got, refEuler(seq, angles));
      worst = Math.max(worst, e);
      assert.ok(e <= COMPOSE_TOL, `${seq} [${angles}]: error ${e} rad`);
    }
  }
  assert.ok(worst <= COMPOSE_TOL);
});

test('fromEuler: each single-axis sequence angle rotates about the stated axis', () => {
  // extrinsic and intrinsic agree when only one angle is non-zero
  for (const seq of ALL_SEQS) {
    for (let k = 0; k < 3; k++) {
      const angles = [0, 0, 0];
      angles[k] = 0.7;
      const expected = ({ x: qx, y: qy, z: qz })[seq[k].toLowerCase()](0.7);
      assert.ok(rotErr(q(Rotation.fromEuler(seq, angles)), expected) <= 1e-15, `${seq} angle ${k}`);
    }
  }
});

test('fromEuler with { degrees: true } matches radians', () => {
  const rand = mulberry32(7);
  for (const seq of ALL_SEQS) {
    const deg = [uniform(rand, -180, 180), uniform(rand, -90, 90), uniform(rand, -180, 180)];
    const a = q(Rotation.fromEuler(seq, deg, { degrees: true }));
    const b = refEuler(seq, deg.map((d) => d * DEG));
    assert.ok(rotErr(a, b) <= COMPOSE_TOL, seq);
  }
  // explicit degrees: false is radians
  const r = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3], { degrees: false });
  assert.ok(rotErr(q(r), refEuler('ZYX', [0.1, 0.2, 0.3])) <= COMPOSE_TOL);
});

test('degrees lose their whole turns exactly: x° is the rotation of x mod 360° at any size (Euler, axis-angle)', () => {
  // JS's % is exact; the conversion to radians then rounds as for an angle
  // within ±180°. (x · π/180 rounded in proportion to x: 3600° was 6e-15
  // rad off, 1e6° 1.3e-12.) A rotation vector's components are no angles:
  // [300, 300, 0]° is 300√2° about (1, 1, 0), not [−60, −60, 0]°.
  const reduce = (x) => {
    const r = x % 360;
    return r > 180 ? r - 360 : r < -180 ? r + 360 : r;
  };
  const rand = mulberry32(11);
  const sizes = [400.5, -3600.25, 1e6, -123456789.123, 2 ** 53 + 2, -1e17, 7.5e200, Number.MAX_VALUE];
  for (let k = 3; k < 16; k++) for (let i = 0; i < 3; i++) sizes.push(uniform(rand, -(10 ** k), 10 ** k));
  for (const seq of ['ZYX', 'zxz', 'YXY']) {
    for (const x of sizes) {
      const angles = [x, uniform(rand, -1e4, 1e4), sizes[Math.floor(uniform(rand, 0, sizes.length))]];
      const got = q(Rotation.fromEuler(seq, angles, { degrees: true }));
      const want = q(Rotation.fromEuler(seq, angles.map(reduce), { degrees: true }));
      assert.ok(rotErr(got, want) <= 2e-16, `${seq} [${angles}]: ${rotErr(got, want)} rad`);
    }
  }
  for (const x of sizes) {
    const got = q(Rotation.fromAxisAngle([0.3, -0.5, 0.8], x, { degrees: true }));
    const want = q(Rotation.fromAxisAngle([0.3, -0.5, 0.8], reduce(x), { degrees: true }));
    assert.ok(rotErr(got, want) <= 2e-16, `axis-angle ${x}: ${rotErr(got, want)} rad`);
  }
  const vector = q(Rotation.fromRotationVector([300, 300, 0], { degrees: true }));
  assert.ok(rotErr(vector, q(Rotation.fromAxisAngle([1, 1, 0], 300 * Math.SQRT2, { degrees: true }))) <= 1e-15);
});

test('fromEuler accepts Float64Array and other array-likes', () => {
  const angles = [0.1, -0.2, 0.3];
  const a = q(Rotation.fromEuler('XYZ', angles));
  assertArrayClose(q(Rotation.fromEuler('XYZ', new Float64Array(angles))), a, 0);
  assertArrayClose(q(Rotation.fromEuler('XYZ', new Float32Array([0.5, 0.25, -0.125]))),
    q(Rotation.fromEuler('XYZ', [0.5, 0.25, -0.125])), 0);
});

test('round trip toEuler(fromEuler) for all 24 sequences on random angles: error ≤ 4e-15 rad, ranges, no lock', () => {
  const rand = mulberry32(0xbeef);
  for (const seq of ALL_SEQS) {
    let worst = 0;
    for (let i = 0; i < 300; i++) {
      const angles = randomAngles(rand, seq);
      const ref = refEuler(seq, angles);
      const out = Rotation.fromEuler(seq, angles).toEuler(seq);
      assert.equal(typeof out.gimbalLock, 'boolean');
      assert.ok(Array.isArray(out.angles) || ArrayBuffer.isView(out.angles));
      assertRanges(seq, out.angles, `${seq} [${angles}]`);
      const e = rotErr(refEuler(seq, out.angles), ref);
      worst = Math.max(worst, e);
      assert.ok(e <= ROUND_TRIP_TOL, `${seq} [${angles}] -> [${out.angles}]: error ${e} rad`);
      if (lockDistance(seq, angles[1]) > 1e-6) assert.equal(out.gimbalLock, false, `${seq} [${angles}]`);
    }
  }
});

test('toEuler returns the canonical angles themselves (away from lock and from ±π)', () => {
  const rand = mulberry32(99);
  for (const seq of ALL_SEQS) {
    for (let i = 0; i < 100; i++) {
      const angles = randomAngles(rand, seq);
      if (lockDistance(seq, angles[1]) < 0.05) continue;
      if (Math.abs(Math.abs(angles[0]) - PI) < 1e-3 || Math.abs(Math.abs(angles[2]) - PI) < 1e-3) continue;
      const out = Rotation.fromEuler(seq, angles).toEuler(seq).angles;
      assertArrayClose(out, angles, 1e-13, `${seq}`);
    }
  }
});

test('toEuler of random rotations (from quaternions) for all 24 sequences: ranges and round trip', () => {
  const rand = mulberry32(0x5eed);
  for (const seq of ALL_SEQS) {
    for (let i = 0; i < 200; i++) {
      const qq = randomQuat(rand);
      const out = Rotation.fromQuaternion(qq).toEuler(seq);
      assertRanges(seq, out.angles, seq);
      const e = rotErr(refEuler(seq, out.angles), qq);
      assert.ok(e <= ROUND_TRIP_TOL, `${seq} q=[${qq}]: error ${e} rad`);
    }
  }
});

test('round trip near gimbal lock, outside the 1e-7 band (singular ± 10^-k, k = 1..6, ± 2e-7, ± 1.1e-7): ≤ 4e-15 rad, no lock', () => {
  const rand = mulberry32(0x10c4);
  const offsets = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 2e-7, 1.1e-7];
  for (const seq of ALL_SEQS) {
    for (const pole of poles(seq)) {
      for (const d of offsets) {
        for (const sign of [1, -1]) {
          for (let i = 0; i < 10; i++) {
            const angles = [uniform(rand, -PI, PI), pole + sign * d, uniform(rand, -PI, PI)];
            const ref = refEuler(seq, angles);
            const out = Rotation.fromEuler(seq, angles).toEuler(seq);
            const label = `${seq} middle = ${pole} ${sign > 0 ? '+' : '-'} ${d}, [${angles}] -> [${out.angles}]`;
            assertRanges(seq, out.angles, label);
            const e = rotErr(refEuler(seq, out.angles), ref);
            assert.ok(e <= ROUND_TRIP_TOL, `${label}: error ${e} rad`);
            assert.equal(out.gimbalLock, false, `${label}: gimbalLock should be false`);
            // the middle angle is at the same distance from the pole
            assertClose(lockDistance(seq, out.angles[1]), d, 1e-15 + d * 1e-9, `${label}: middle angle`);
          }
        }
      }
    }
  }
});

test('inside the 1e-7 band (and exactly at lock): gimbalLock true, third angle exactly 0, error ≤ 4e-7 rad', () => {
  const rand = mulberry32(0x6b1);
  const offsets = [0, 9e-8, 5e-8, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15, 1e-16];
  for (const seq of ALL_SEQS) {
    for (const pole of poles(seq)) {
      for (const d of offsets) {
        for (const sign of d === 0 ? [1] : [1, -1]) {
          for (let i = 0; i < 6; i++) {
            const angles = [uniform(rand, -PI, PI), pole + sign * d, uniform(rand, -PI, PI)];
            const ref = refEuler(seq, angles);
            const out = Rotation.fromEuler(seq, angles).toEuler(seq);
            const label = `${seq} middle = ${pole} ${sign > 0 ? '+' : '-'} ${d}, [${angles}] -> [${out.angles}]`;
            assertRanges(seq, out.angles, label);
            assert.equal(out.gimbalLock, true, `${label}: gimbalLock should be true`);
            assert.ok(out.angles[2] === 0, `${label}: third angle must be exactly 0`);
            const e = rotErr(refEuler(seq, out.angles), ref);
            assert.ok(e <= LOCK_BAND_TOL, `${label}: error ${e} rad`);
            assert.ok(lockDistance(seq, out.angles[1]) <= 1e-7 + 1e-15, `${label}: middle angle not at the pole`);
          }
        }
      }
    }
  }
});

test('exactly at lock the whole rotation goes into the first angle (ZYX: yaw − roll at +90°, yaw + roll at −90°)', () => {
  const cases = [
    [[0.5, PI / 2, 0.2], 0.3],
    [[0.5, -PI / 2, 0.2], 0.7],
    [[-3, PI / 2, 1], -4 + 2 * PI],
  ];
  for (const [angles, first] of cases) {
    const out = Rotation.fromEuler('ZYX', angles).toEuler('ZYX');
    assert.equal(out.gimbalLock, true);
    assertClose(out.angles[0], first, 1e-14, `[${angles}] first`);
    assertClose(out.angles[1], angles[1], 1e-15, `[${angles}] middle`);
    assert.ok(out.angles[2] === 0, `third angle ${out.angles[2]} must be exactly 0 (±0)`);
  }
  // proper sequence ZXZ at middle 0: R = Rz(a + c)
  const zxz = Rotation.fromEuler('ZXZ', [0.4, 0, 0.5]).toEuler('ZXZ');
  assert.equal(zxz.gimbalLock, true);
  assertArrayClose(zxz.angles, [0.9, 0, 0], 1e-15);
  // ... and at middle π: R = Rz(a − c)·Rx(π)
  const zxzPi = Rotation.fromEuler('ZXZ', [0.4, PI, 0.5]).toEuler('ZXZ');
  assert.equal(zxzPi.gimbalLock, true);
  assertArrayClose(zxzPi.angles, [-0.1, PI, 0], 1e-15);
});

test('identity and elemental rotations convert to the obvious angles', () => {
  for (const seq of ALL_SEQS) {
    const out = Rotation.identity().toEuler(seq);
    assertRanges(seq, out.angles, seq);
    assert.ok(rotErr(refEuler(seq, out.angles), [0, 0, 0, 1]) <= 1e-15, seq);
    if (!isProper(seq)) {
      assert.equal(out.gimbalLock, false, seq);
      assertArrayClose(out.angles, [0, 0, 0], 0, seq);
    } else {
      assert.equal(out.gimbalLock, true, `${seq}: identity has middle angle 0 -> lock`);
      assert.ok(out.angles[2] === 0, `third angle ${out.angles[2]} must be exactly 0 (±0)`);
    }
  }
  // 90° about z in intrinsic ZYX
  const out = Rotation.fromQuaternion(qz(PI / 2)).toEuler('ZYX');
  assertArrayClose(out.angles, [PI / 2, 0, 0], 1e-15);
  // 180° about x in ZYX: roll π (or −π)
  const roll = Rotation.fromQuaternion([1, 0, 0, 0]).toEuler('ZYX');
  assert.ok(rotErr(refEuler('ZYX', roll.angles), [1, 0, 0, 0]) <= 1e-15);
  assertRanges('ZYX', roll.angles, '180° x');
});

test('toEuler with { degrees: true } is the radian result scaled', () => {
  const rand = mulberry32(1234);
  for (const seq of ALL_SEQS) {
    const r = Rotation.fromQuaternion(randomQuat(rand));
    const rad = r.toEuler(seq);
    const deg = r.toEuler(seq, { degrees: true });
    assert.equal(deg.gimbalLock, rad.gimbalLock);
    assertArrayClose(deg.angles, rad.angles.map((a) => a / DEG), 1e-12, seq);
    for (const a of deg.angles) assert.ok(Math.abs(a) <= 180);
  }
});

test('toEuler is scale-invariant and sign-invariant in the input quaternion', () => {
  const rand = mulberry32(4321);
  for (const seq of ALL_SEQS) {
    const qq = randomQuat(rand);
    const base = Rotation.fromQuaternion(qq).toEuler(seq).angles;
    const neg = Rotation.fromQuaternion(qneg(qq)).toEuler(seq).angles;
    const big = Rotation.fromQuaternion(qq.map((v) => v * 1e200)).toEuler(seq).angles;
    assertArrayClose(neg, base, 1e-15, `${seq} -q`);
    assertArrayClose(big, base, 1e-14, `${seq} 1e200·q`);
  }
});

test('intrinsic seq with angles [a,b,c] equals extrinsic reversed seq with [c,b,a] (all 12 pairs)', () => {
  const rand = mulberry32(555);
  for (const seq of ALL_SEQS.filter((s) => s === s.toUpperCase())) {
    const rev = seq.toLowerCase().split('').reverse().join('');
    for (let i = 0; i < 20; i++) {
      const [a, b, c] = randomAngles(rand, seq);
      const A = q(Rotation.fromEuler(seq, [a, b, c]));
      const B = q(Rotation.fromEuler(rev, [c, b, a]));
      assert.ok(rotErr(A, B) <= COMPOSE_TOL, `${seq} vs ${rev}`);
    }
  }
});

test('quarter turns in degrees are exact, single and batch, in every sequence', () => {
  // Computed from the radians, 90° had w an ulp from z: the matrix had
  // 2.2e-16 for its zeros, and apply([1, 0, 0]) gave [2.2e-16, 1, 0].
  const { convert, applyRotations } = require('../../pkg');
  const toolkit = require('../../pkg/toolkit');
  const seqs = toolkit.eulerSequences();
  const steps = [-270, -180, -90, 0, 90, 180, 270, 360, 450];
  const integral = (m) => Array.from(m).every((v) => v === 0 || v === 1 || v === -1);
  for (const seq of seqs) {
    const angles = [];
    for (const a of steps) for (const b of steps) for (const c of steps) angles.push(a, b, c);
    const batch = convert(new Float64Array(angles), { from: 'euler', to: 'matrix', seq, degrees: true });
    const set = toolkit.Rotations.fromEuler(seq, new Float64Array(angles), { degrees: true }).toMatrices();
    for (let i = 0; i < angles.length / 3; i++) {
      const e = angles.slice(3 * i, 3 * i + 3);
      const single = Rotation.fromEuler(seq, e, { degrees: true }).toMatrix();
      assert.ok(integral(single), `${seq} ${e}: ${single}`);
      assert.deepEqual(Array.from(batch.subarray(9 * i, 9 * i + 9)), single, `${seq} ${e} batch`);
      assert.deepEqual(Array.from(set.subarray(9 * i, 9 * i + 9)), single, `${seq} ${e} Rotations`);
    }
  }
  const h = Math.SQRT1_2;
  const z90 = Rotation.fromAxisAngle([0, 0, 5], 90, { degrees: true });
  assert.deepEqual(z90.toQuaternion(), [0, 0, h, h]);
  assert.deepEqual(z90.toMatrix(), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  assert.deepEqual(z90.apply([1, 0, 0]), [0, 1, 0]);
  assert.deepEqual(Array.from(applyRotations(new Float64Array(z90.toQuaternion()), new Float64Array([1, 0, 0]))), [0, 1, 0]);
  assert.deepEqual(Array.from(convert(new Float64Array([0, 0, 1, 90]), { from: 'axisAngle', to: 'quaternion', degrees: true })), [0, 0, h, h]);
  assert.deepEqual(Rotation.fromEuler('ZYX', [180, 0, 0], { degrees: true }).toQuaternion(), [0, 0, 1, 0]);
  assert.deepEqual(toolkit.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic', [90, 0, 0], { degrees: true }).toQuaternion(), [0, 0, h, h]);
  // In radians Math.PI / 2 is not a quarter turn: its sine and cosine of a half stay as rounded.
  const q = Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2).toQuaternion();
  assert.notEqual(q[2], q[3]);
});
