// Davenport angles from JavaScript (rotkit/toolkit: fromDavenport,
// toDavenport, DavenportAxes): SciPy 1.17.1's from_davenport / as_davenport
// (tests/fixtures/davenport.json, made by scripts/fixtures/davenport.py)
// through the JS API, agreement with Rotation.toEuler on coordinate axes,
// the prepared and batch forms against the single calls bit for bit, every
// error with its class and message, hostile inputs, and the JSDoc examples.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { Rotation, Batch, fromDavenport, toDavenport, DavenportAxes } = require('../../pkg/node/toolkit/rotkit.cjs');

const fixtures = JSON.parse(readFileSync(new URL('../fixtures/davenport.json', import.meta.url), 'utf8'));
const PI = Math.PI;

const close = (got, want, tol = 1e-12) => {
  assert.equal(got.length, want.length);
  for (let i = 0; i < want.length; i++) assert.ok(Math.abs(got[i] - want[i]) <= tol, `${got} vs ${want}`);
};

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.hypot(...a));

/** The ends of the middle angle's range, where the lock is (SciPy's rule: see toDavenport's doc; λ exactly 0 or π where its sine is at rounding level). */
function lockEnds(axes, intrinsic) {
  let [n1, n2, n3] = axes.map(unit);
  if (intrinsic) [n1, n3] = [n3, n1];
  const sin = dot(n3, cross(n1, n2));
  const lambda = Math.atan2(Math.abs(sin) <= 4 * Number.EPSILON ? 0 : sin, dot(n3, n1));
  const low = lambda >= 0 ? -lambda : -lambda - PI;
  return [low, low + PI];
}

/**
 * SciPy's angles, or where its middle angle is outside the documented range the other solution
 * (α + π, −β, γ + π), at the lock (α, −β, 0): for first and third axes the same or opposite to
 * rounding, SciPy picks the range by the sign of that rounding.
 */
function inDocumentedRange(angles, lock, axes, intrinsic) {
  const [low, high] = lockEnds(axes, intrinsic);
  if (low - 1e-15 <= angles[1] && angles[1] <= high + 1e-15) return angles;
  assert.ok(low === 0 || low === -PI, `${JSON.stringify(axes)}: ${angles}`);
  if (lock) return [angles[0], -angles[1], 0];
  const wrap = (a) => (a > PI ? a - 2 * PI : a);
  return [wrap(angles[0] + PI), -angles[1], wrap(angles[2] + PI)];
}

/** How far the middle angle is from the ends of its range. */
function lockDistance(middle, axes, intrinsic) {
  const [low, high] = lockEnds(axes, intrinsic);
  return Math.min(Math.abs(middle - low), Math.abs(middle - high));
}

/** The difference of two angles, ±π being the same turn. */
const turnDiff = (a, b) => {
  const d = Math.abs(a - b);
  return Math.min(d, Math.abs(2 * PI - d));
};

test("SciPy's as_davenport and from_davenport, through the JS API", () => {
  let worstAngle = 0, worstRot = 0, worstLock = 0, worstFrom = 0, compared = 0, locks = 0;
  for (const [k, c] of fixtures.cases.entries()) {
    const intrinsic = c.order === 'i';
    // SciPy's short spelling and the long one, alternately.
    const order = k % 4 < 2 ? c.order : intrinsic ? 'intrinsic' : 'extrinsic';
    for (const given of c.as) {
      const item = { ...given, angles: inDocumentedRange(given.angles, given.lock, c.axes, intrinsic) };
      const r = Rotation.fromQuaternion(item.q);
      const ours = toDavenport(r, c.axes, order);
      assert.equal(ours.gimbalLock, item.lock, `${JSON.stringify(c.axes)} ${order} ${item.q}`);
      const a = fromDavenport(c.axes, order, ours.angles);
      const b = fromDavenport(c.axes, order, item.angles);
      worstRot = Math.max(worstRot, a.angleTo(b));
      if (ours.gimbalLock) {
        locks++;
        // Within the band the angles miss r by at most about its width.
        worstLock = Math.max(worstLock, a.angleTo(r));
        assert.equal(ours.angles[2], 0);
        assert.equal(item.angles[2], 0);
        for (let i = 0; i < 3; i++) assert.ok(turnDiff(ours.angles[i], item.angles[i]) <= 1e-12, `${ours.angles} ${item.angles}`);
      } else {
        compared++;
        worstRot = Math.max(worstRot, a.angleTo(r));
        const dist = lockDistance(ours.angles[1], c.axes, intrinsic);
        for (let i = 0; i < 3; i++) {
          const d = Math.abs(ours.angles[i] - item.angles[i]);
          assert.ok(d <= 1e-12 + 1e-15 / dist, `${JSON.stringify(c.axes)} ${order}: ${ours.angles} vs ${item.angles}`);
          if (dist > 0.1) worstAngle = Math.max(worstAngle, d);
        }
      }
    }
    for (const item of c.from) {
      const ours = fromDavenport(c.axes, order, item.angles);
      worstFrom = Math.max(worstFrom, ours.angleTo(Rotation.fromQuaternion(item.q)));
    }
  }
  console.log(`vs SciPy: ${compared} away from the lock, worst angle ${worstAngle.toExponential(2)} rad; ${locks} at lock; as rotations ${worstRot.toExponential(2)} (at lock, from r: ${worstLock.toExponential(2)}); from_davenport ${worstFrom.toExponential(2)}`);
  assert.ok(compared > 700 && locks > 300);
  assert.ok(worstAngle <= 1e-12 && worstRot <= 1e-12 && worstFrom <= 1e-12 && worstLock <= 4e-7);
});

const E = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

test('coordinate axes give Rotation.toEuler and fromEuler for all 24 sequences', () => {
  const seqs = [];
  for (const a of 'xyz') for (const b of 'xyz') for (const c of 'xyz') if (a !== b && b !== c) seqs.push(a + b + c);
  assert.equal(seqs.length, 12);
  let worst = 0, n = 0, lockSeen = 0;
  for (const s of [...seqs, ...seqs.map((q) => q.toUpperCase())]) {
    const intrinsic = s === s.toUpperCase();
    const axes = [...s.toLowerCase()].map((l) => E[l]);
    const d = new DavenportAxes(axes, intrinsic ? 'intrinsic' : 'extrinsic');
    const proper = s[0].toLowerCase() === s[2].toLowerCase();
    for (let i = 0; i < 300; i++) {
      let r = Rotation.random({ seed: 1000 * n + i });
      if (i % 10 === 9) {
        // At the lock and either side of its band.
        const mid = (proper ? [0, PI] : [PI / 2, -PI / 2])[i % 20 < 10 ? 0 : 1] + [0, 3e-8, -3e-8, 3e-7, -3e-7][(i / 10 | 0) % 5];
        r = Rotation.fromEuler(s, [1.1, mid, -2.3]);
      }
      const eu = r.toEuler(s);
      const da = toDavenport(r, axes, intrinsic ? 'i' : 'e');
      assert.equal(da.gimbalLock, eu.gimbalLock, `${s} ${r}`);
      lockSeen += da.gimbalLock ? 1 : 0;
      const dist = da.gimbalLock ? 1 : lockDistance(da.angles[1], axes, intrinsic);
      for (let k = 0; k < 3; k++) {
        const diff = turnDiff(da.angles[k], eu.angles[k]);
        assert.ok(diff <= 2e-15 + 1e-15 / dist, `${s}: ${da.angles} vs ${eu.angles}`);
        if (dist > 0.1) worst = Math.max(worst, diff);
      }
      assert.deepEqual(d.toAngles(r), da);
      assert.ok(fromDavenport(axes, intrinsic ? 'intrinsic' : 'extrinsic', eu.angles).angleTo(Rotation.fromEuler(s, eu.angles)) <= 1e-16);
    }
    n++;
  }
  console.log(`vs toEuler: worst ${worst.toExponential(2)} rad (θ over 0.1 from the lock), ${lockSeen} at lock`);
  assert.ok(worst <= 4e-15 && lockSeen >= 24 * 18);
});

test('degrees are the radians converted, and axis lengths do not matter', () => {
  const axes = [[0.3, -1.2, 0.5], [0, 0.5, 1.2], [2, 0.24, -0.1]];
  const r = Rotation.random({ seed: 5 });
  const rad = toDavenport(r, axes, 'e');
  const deg = toDavenport(r, axes, 'e', { degrees: true });
  assert.deepEqual(deg.angles, rad.angles.map((a) => (a * 180) / PI));
  assert.ok(fromDavenport(axes, 'e', deg.angles, { degrees: true }).angleTo(r) < 1e-15);
  const scaled = axes.map((a, i) => a.map((x) => x * [1e-300, 7, 1e300][i]));
  const s = toDavenport(r, scaled, 'e');
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(s.angles[i] - rad.angles[i]) < 1e-15);
  // 9 numbers and typed arrays are the same axes.
  assert.deepEqual(toDavenport(r, axes.flat(), 'e'), rad);
  assert.deepEqual(toDavenport(r, new Float64Array(axes.flat()), 'e'), rad);
  assert.deepEqual(toDavenport(r, axes.map((a) => new Float64Array(a)), 'e'), rad);
  assert.deepEqual(fromDavenport(axes, 'e', new Float32Array([0.5, 0.25, 2])).toQuaternion(), fromDavenport(axes, 'e', [0.5, 0.25, 2]).toQuaternion());
});

test('DavenportAxes and its batch forms are the single calls, bit for bit', () => {
  const axes = [[1, 2, 0], [0, 0, 3], [Math.cos(1), -Math.sin(1), 0]];
  for (const order of ['intrinsic', 'extrinsic']) {
    const d = new DavenportAxes(axes, order === 'intrinsic' ? 'i' : 'e');
    const [low, high] = lockEnds(axes, order === 'intrinsic');
    assert.equal(d.order, order);
    assert.deepEqual(d.axes, axes);
    assert.notEqual(d.axes, d.axes, 'a new array each time');
    // Two chunks and a bit, with lock cases and both ends of the range.
    const n = 2 * 4096 + 7;
    const angles = new Float64Array(3 * n);
    for (let i = 0; i < n; i++) {
      angles[3 * i] = Math.sin(i) * 3;
      angles[3 * i + 1] = i % 50 === 0 ? [low, high, low + 1e-8, high - 1e-8, low + 1e-6, high - 1e-6][(i / 50) % 6] : Math.cos(i * 1.3) * 3;
      angles[3 * i + 2] = Math.sin(i * 0.7) * 3;
    }
    for (const [degrees, scalarFirst] of [[false, false], [true, true]]) {
      const given = degrees ? angles.map((a) => (a * 180) / PI) : angles;
      const q = d.quaternionsFromAngles(given, { degrees, scalarFirst });
      assert.equal(q.length, 4 * n);
      const back = d.anglesFromQuaternions(q, { degrees, scalarFirst });
      assert.equal(back.angles.length, 3 * n);
      assert.equal(back.gimbalLock.length, n);
      let locks = 0;
      for (let i = 0; i < n; i++) {
        const t = Array.from(given.subarray(3 * i, 3 * i + 3));
        const r = d.fromAngles(t, { degrees });
        assert.deepEqual(r.toQuaternion({ scalarFirst }), Array.from(q.subarray(4 * i, 4 * i + 4)), `item ${i}`);
        assert.deepEqual(fromDavenport(axes, order, t, { degrees }).toQuaternion(), r.toQuaternion());
        const one = d.toAngles(r, { degrees });
        assert.deepEqual(Array.from(back.angles.subarray(3 * i, 3 * i + 3)), one.angles, `item ${i}`);
        assert.equal(back.gimbalLock[i], one.gimbalLock ? 1 : 0);
        locks += back.gimbalLock[i];
      }
      assert.ok(locks >= 2 * 20, `${locks} at lock`);
    }
    // Float32Array input, non-unit quaternions, empty input.
    const f = new Float32Array([0, 0, 2, 2, 1, 0, 0, 0]);
    const got = d.anglesFromQuaternions(f);
    assert.deepEqual(Array.from(got.angles.subarray(0, 3)), d.toAngles(Rotation.fromQuaternion([0, 0, 2, 2])).angles);
    assert.deepEqual(d.quaternionsFromAngles(new Float64Array(0)), new Float64Array(0));
    assert.deepEqual(d.anglesFromQuaternions(new Float32Array(0)), { angles: new Float64Array(0), gimbalLock: new Uint8Array(0) });
  }
});

test('batch input that is a view of rotkit\'s own memory is copied first', () => {
  const b = new Batch(3, { from: 'quaternion', to: 'matrix' });
  const view = b.input;
  view.set([0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 0, 1]);
  const d = new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i');
  const got = d.anglesFromQuaternions(view);
  close(got.angles, [0, 0, 0, PI / 2, 0, 0, 0, 0, PI / 2], 1e-15);
  b.free();
});

/** Asserts that `f` throws `Kind` with exactly `message` (a string) or matching it (a RegExp). */
function throwsExactly(f, Kind, message, what = String(f)) {
  let error;
  try {
    f();
  } catch (e) {
    error = e;
  }
  assert.ok(error !== undefined, `${what}: did not throw`);
  assert.ok(error instanceof Kind, `${what}: ${error?.constructor?.name} ${error?.message}`);
  if (typeof message === 'string') assert.equal(error.message, message, what);
  else assert.match(error.message, message, what);
  return error;
}

const ORDER_TAIL = "is not 'intrinsic' ('i': about the body's axes) or 'extrinsic' ('e': the fixed axes)";
const AXES_SHAPE = 'must be 3 axes: 3 arrays of 3 numbers, or 9 numbers, got';
const ZYX = [[0, 0, 1], [0, 1, 0], [1, 0, 0]];

test('every error, with its class and message', () => {
  const r = Rotation.identity();
  const d = new DavenportAxes(ZYX, 'e');
  // Not orthogonal: the message names both axes and the cosine.
  const bent = [[1, 0, 0], [0, 1, 0], [0, 0.6, 0.8]];
  const bentMessage = 'axes: axes 2 and 3 must be orthogonal (consecutive axes of a Davenport sequence), but the cosine of the angle between them is 0.6, beyond the tolerance 1e-7';
  for (const f of [() => fromDavenport(bent, 'i', [0, 0, 0]), () => toDavenport(r, bent, 'e'), () => new DavenportAxes(bent, 'intrinsic')]) {
    const e = throwsExactly(f, RangeError, bentMessage);
    assert.equal(e.kind, 'axesNotOrthogonal');
    assert.equal(e.param, 'axes');
  }
  throwsExactly(() => fromDavenport([[1, 0, 0], [1, 1, 0], [0, 0, 1]], 'i', [0, 0, 0]), RangeError, /^axes: axes 1 and 2 must be orthogonal .* is 0\.7071, beyond the tolerance 1e-7$/);
  throwsExactly(() => fromDavenport([[1, 0, 0], [-2e-7, 1, 0], [0, 0, 1]], 'i', [0, 0, 0]), RangeError, /between them is -2e-7, beyond/);
  // Within SciPy's 1e-7: accepted.
  fromDavenport([[1, 0, 0], [0.9e-7, 1, 0], [0, 0, 1]], 'i', [0, 0, 0]);
  const zero = throwsExactly(() => new DavenportAxes([[1, 0, 0], [0, 0, 0], [0, 0, 1]], 'e'), RangeError, 'axes: is zero (norm 0), which gives no direction and no rotation');
  assert.equal(zero.kind, 'zeroNorm');
  for (const bad of [NaN, Infinity, -Infinity]) {
    throwsExactly(() => toDavenport(r, [[1, 0, 0], [0, 1, bad], [0, 0, 1]], 'e'), RangeError, 'axes: every component must be finite (found NaN or ±Infinity)');
    throwsExactly(() => fromDavenport(ZYX, 'e', [0, bad, 0]), RangeError, 'angles: every component must be finite (found NaN or ±Infinity)');
    throwsExactly(() => d.fromAngles([bad, 0, 0]), RangeError, /^angles: every component must be finite/);
  }
  // Shapes.
  throwsExactly(() => fromDavenport([[1, 0, 0], [0, 1, 0]], 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} an array of 2`);
  throwsExactly(() => fromDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0]], 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} an array of 4`);
  throwsExactly(() => fromDavenport([1, 0, 0, 0, 1, 0, 0, 0], 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} an array of 8`);
  throwsExactly(() => fromDavenport(new Float64Array(3), 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} 3 numbers`);
  throwsExactly(() => fromDavenport('xyz', 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} string`);
  throwsExactly(() => fromDavenport(undefined, 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} undefined`);
  throwsExactly(() => fromDavenport({ 0: [1, 0, 0], 1: [0, 1, 0], 2: [0, 0, 1], length: 3 }, 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} object`);
  throwsExactly(() => fromDavenport([[1, 0, 0], 'y', [0, 0, 1]], 'e', [0, 0, 0]), TypeError, `axes ${AXES_SHAPE} an axis (axes[1]) that is string`);
  throwsExactly(() => fromDavenport([[1, 0, 0], [0, 1], [0, 0, 1]], 'e', [0, 0, 0]), TypeError, 'axes[1] must have 3 numbers, got 2');
  throwsExactly(() => fromDavenport([[1, 0, 0], [0, 1, '0'], [0, 0, 1]], 'e', [0, 0, 0]), TypeError, 'axes[1][2] must be a number, got string');
  throwsExactly(() => fromDavenport([1, 0, 0, 0, 1, 0, 0, 0, 1n], 'e', [0, 0, 0]), TypeError, 'axes[8] must be a number, got bigint');
  throwsExactly(() => fromDavenport(ZYX, 'e', [0, 0]), TypeError, 'angles must have 3 numbers, got 2');
  throwsExactly(() => fromDavenport(ZYX, 'e', 0), TypeError, 'angles must be an array or typed array of 3 numbers, got number');
  // Orders: SciPy's four spellings, case-sensitive as in SciPy.
  for (const bad of ['E', 'Intrinsic', 'ext', 'i ', '', 'xyz']) {
    const e = throwsExactly(() => fromDavenport(ZYX, bad, [0, 0, 0]), RangeError, `order: '${bad}' ${ORDER_TAIL}`);
    assert.equal(e.kind, 'davenportOrder');
    assert.equal(e.param, 'order');
  }
  throwsExactly(() => toDavenport(r, ZYX, 'x'.repeat(1e6)), RangeError, `order: '${'x'.repeat(24)}…' ${ORDER_TAIL}`);
  for (const [bad, got] of [[undefined, 'undefined'], [1, 'number'], [true, 'boolean'], [new String('e'), 'object'], [['e'], 'an array'], [null, 'null']]) {
    throwsExactly(() => new DavenportAxes(ZYX, bad), TypeError, `order must be a string, got ${got}`);
  }
  // Rotations, receivers and options.
  throwsExactly(() => toDavenport({}, ZYX, 'e'), TypeError, 'r must be a Rotation, got object');
  throwsExactly(() => toDavenport([0, 0, 0, 1], ZYX, 'e'), TypeError, /^r must be a Rotation/);
  throwsExactly(() => d.toAngles(undefined), TypeError, /^r must be a Rotation/);
  throwsExactly(() => DavenportAxes.prototype.fromAngles.call({}, [0, 0, 0]), TypeError, 'this must be a DavenportAxes, got object');
  throwsExactly(() => Object.getOwnPropertyDescriptor(DavenportAxes.prototype, 'axes').get.call(null), TypeError, /^this must be a DavenportAxes/);
  throwsExactly(() => DavenportAxes(ZYX, 'e'), TypeError, /constructor|without 'new'/);
  throwsExactly(() => fromDavenport(ZYX, 'e', [0, 0, 0], { degree: true }), TypeError, /^opts: unknown option 'degree'; did you mean 'degrees'\?/);
  throwsExactly(() => toDavenport(r, ZYX, 'e', { degrees: 1 }), TypeError, 'opts.degrees must be a boolean, got number');
  throwsExactly(() => d.quaternionsFromAngles(new Float64Array(3), { scalarfirst: true }), TypeError, /did you mean 'scalarFirst'/);
  throwsExactly(() => d.toAngles(r, { scalarFirst: true }), TypeError, /^opts: unknown option 'scalarFirst'/);
  // Batches.
  throwsExactly(() => d.quaternionsFromAngles([0, 0, 0]), TypeError, 'angles must be a Float64Array or Float32Array, got an array');
  throwsExactly(() => d.anglesFromQuaternions(new Int32Array(4)), TypeError, 'quaternions must be a Float64Array or Float32Array, got an Int32Array');
  throwsExactly(() => d.quaternionsFromAngles(new Float64Array(4)), RangeError, 'angles: length 4 is not a multiple of 3, the numbers per item');
  throwsExactly(() => d.anglesFromQuaternions(new Float64Array(6)), RangeError, 'quaternions: length 6 is not a multiple of 4, the numbers per item');
  const n = 4096 + 10;
  const angles = new Float64Array(3 * n);
  angles[3 * 4100 + 1] = NaN;
  const item = throwsExactly(() => d.quaternionsFromAngles(angles), RangeError, 'angles item 4100: angles: every component must be finite (found NaN or ±Infinity)');
  assert.equal(item.item, 4100);
  const q = new Float64Array(4 * n).fill(1);
  q.fill(0, 4 * 4099, 4 * 4100);
  const zq = throwsExactly(() => d.anglesFromQuaternions(q), RangeError, 'quaternions item 4099: q: is zero (norm 0), which gives no direction and no rotation');
  assert.equal(zq.item, 4099);
  q[4 * 7 + 2] = Infinity;
  throwsExactly(() => d.anglesFromQuaternions(q), RangeError, /^quaternions item 7: q: every component must be finite/);
});

test('hostile inputs: each element read once, proxies, lying lengths, getters that call back', () => {
  const r = Rotation.random({ seed: 3 });
  const want = toDavenport(r, ZYX, 'i');
  // Every length and element is read once, through a Proxy.
  const reads = new Map();
  const counted = (target, name) =>
    new Proxy(target, {
      get(t, k, rcv) {
        const key = `${name}.${String(k)}`;
        reads.set(key, (reads.get(key) ?? 0) + 1);
        return Reflect.get(t, k, rcv);
      },
    });
  const axes = counted(ZYX.map((a, i) => counted(a, `a${i}`)), 'axes');
  assert.deepEqual(toDavenport(r, axes, 'i'), want);
  for (const [key, count] of reads) assert.equal(count, 1, key);
  assert.equal(reads.get('axes.length'), 1);
  assert.equal(reads.get('a2.2'), 1);
  // A getter that answers differently each time is read once: no mix of two answers.
  let flips = 0;
  const flipping = [[0, 0, 1], [0, 1, 0], [1, 0, 0]];
  Object.defineProperty(flipping, 1, { get: () => (flips++ === 0 ? [0, 1, 0] : [1, 1, 1]) });
  assert.deepEqual(toDavenport(r, flipping, 'i'), want);
  assert.equal(flips, 1);
  // A typed array's own `length` is not believed.
  const lying = new Float64Array(ZYX.flat());
  Object.defineProperty(lying, 'length', { value: 3 });
  assert.deepEqual(toDavenport(r, lying, 'i'), want);
  class Sub extends Float64Array {
    get length() {
      return 4;
    }
  }
  assert.deepEqual(toDavenport(r, new Sub(ZYX.flat()), 'i'), want);
  // Detached buffers, revoked Proxies, throwing getters: TypeErrors naming the argument.
  const detached = new Float64Array(9);
  structuredClone(detached.buffer, { transfer: [detached.buffer] });
  throwsExactly(() => toDavenport(r, detached, 'i'), TypeError, /^axes: its ArrayBuffer is detached/);
  const { proxy, revoke } = Proxy.revocable([], {});
  revoke();
  throwsExactly(() => toDavenport(r, proxy, 'i'), TypeError, /^axes/);
  throwsExactly(() => toDavenport(r, [ZYX[0], proxy, ZYX[2]], 'i'), TypeError, /^axes/);
  const boom = [[0, 0, 1], [0, 1, 0], [1, 0, 0]];
  Object.defineProperty(boom[2], 0, { get: () => { throw new Error('boom'); } });
  const e = throwsExactly(() => fromDavenport(boom, 'i', [0, 0, 0]), TypeError, 'axes could not be read: boom');
  assert.equal(e.cause.message, 'boom');
  const detachedAngles = new Float64Array(3);
  structuredClone(detachedAngles.buffer, { transfer: [detachedAngles.buffer] });
  const d = new DavenportAxes(ZYX, 'i');
  throwsExactly(() => d.quaternionsFromAngles(detachedAngles), TypeError, /^angles: its ArrayBuffer is detached/);
  // Getters that call rotkit while their own call reads its arguments.
  const reentrant = [[0, 0, 1], [0, 1, 0], [1, 0, 0]];
  Object.defineProperty(reentrant, 0, { get: () => (toDavenport(Rotation.random({ seed: 9 }), [[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e'), [0, 0, 1]) });
  assert.deepEqual(toDavenport(r, reentrant, 'i'), want);
  const angles = [0.1, 0.2, 0.3];
  Object.defineProperty(angles, 1, { get: () => (fromDavenport(ZYX, 'e', [1, 2, 3]), 0.2) });
  assert.deepEqual(fromDavenport(ZYX, 'i', angles).toQuaternion(), fromDavenport(ZYX, 'i', [0.1, 0.2, 0.3]).toQuaternion());
  const opts = { get degrees() { toDavenport(Rotation.random({ seed: 1 }), ZYX, 'e'); return false; } };
  assert.deepEqual(toDavenport(r, ZYX, 'i', opts), want);
  // A polluted Object.prototype changes nothing.
  Object.prototype.degrees = true;
  Object.prototype.scalarFirst = true;
  try {
    assert.deepEqual(toDavenport(r, ZYX, 'i', {}), want);
    assert.deepEqual(d.toAngles(r), want);
    const q = d.quaternionsFromAngles(new Float64Array(want.angles), {});
    assert.ok(Rotation.fromQuaternion(q).angleTo(r) < 1e-15);
  } finally {
    delete Object.prototype.degrees;
    delete Object.prototype.scalarFirst;
  }
  // A DavenportAxes keeps its own copy of the axes.
  const mine = ZYX.map((a) => a.slice());
  const kept = new DavenportAxes(mine, 'i');
  mine[0][0] = 5;
  assert.deepEqual(kept.toAngles(r), want);
  // Extreme angles are accepted, tiny ones kept.
  assert.ok(fromDavenport(ZYX, 'i', [1e300, -1e300, 1e-300]) instanceof Rotation);
  const tiny = toDavenport(fromDavenport(ZYX, 'i', [1e-300, 0, 0]), ZYX, 'i').angles;
  assert.equal(tiny[0], 1e-300);
  close(tiny, [1e-300, 0, 0], 1e-315);
});

test('printing', () => {
  const d = new DavenportAxes([[2, 0, 0], [0, 1, 0], [1, 0, 1]], 'e');
  assert.equal(String(d), "DavenportAxes([[2,0,0],[0,1,0],[1,0,1]], 'extrinsic')");
  assert.equal(JSON.stringify(d), '{"axes":[[2,0,0],[0,1,0],[1,0,1]],"order":"extrinsic"}');
  // Called on anything else: refused, never 'DavenportAxes(undefined, …)'.
  for (const method of ['toString', 'toJSON']) {
    for (const other of [{}, undefined, Object.create(DavenportAxes.prototype)]) {
      assert.throws(() => DavenportAxes.prototype[method].call(other), (e) => e instanceof TypeError && e.kind === 'instance' && /^this must be a DavenportAxes, got /.test(e.message));
    }
  }
});

test('the JSDoc examples run and give what they say', () => {
  close(fromDavenport([[2, 0, 0], [0, 1, 0], [1, 0, 1]], 'extrinsic', [90, 45, 30], { degrees: true }).toQuaternion(), [0.701057, 0.430459, -0.092296, 0.560986], 1e-6);
  const t = toDavenport(Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true }), [[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic', { degrees: true });
  close(t.angles, [30, 20, 10]);
  assert.equal(t.gimbalLock, false);
  const yawPitchRoll = new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic');
  close(yawPitchRoll.toAngles(yawPitchRoll.fromAngles([0.3, 0.2, 0.1])).angles, [0.3, 0.2, 0.1], 1e-15);
  const aa = new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e').fromAngles([0, 90, 0], { degrees: true }).toAxisAngle({ degrees: true });
  close(aa.axis, [0, 1, 0], 0);
  close([aa.angle], [90]);
  assert.deepEqual(new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'e').toAngles(Rotation.identity()), { angles: [0, 0, 0], gimbalLock: true });
  const q = new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i').quaternionsFromAngles(new Float64Array([0, 0, 180, 180, 0, 0]), { degrees: true });
  close(q, [1, 0, 0, 0, 0, 0, 1, 0], 1e-16);
  const back = new DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'i').anglesFromQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, 1, 1]));
  close(back.angles, [0, 0, 0, PI / 2, 0, 0], 1e-15);
  assert.deepEqual(back.gimbalLock, new Uint8Array([0, 0]));
  // toDavenport's ranges for these axes, sampled: the middle angle in [-45°, 135°] extrinsic and
  // [-135°, 45°] intrinsic (the docs had them the other way round).
  const { randomQuaternions } = require('../../pkg/node/toolkit/rotkit.cjs');
  const many = randomQuaternions(20000, { seed: 155 });
  for (const [order, lo, hi] of [['e', -45, 135], ['i', -135, 45]]) {
    const { angles } = new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 1]], order).anglesFromQuaternions(many, { degrees: true });
    const middle = angles.filter((_, i) => i % 3 === 1);
    const [min, max] = [Math.min(...middle), Math.max(...middle)];
    assert.ok(lo - 1e-12 <= min && min < lo + 2 && hi - 2 < max && max <= hi + 1e-12, `${order}: [${min}, ${max}]`);
  }
});

test("quaternionsFromAngles and anglesFromQuaternions never run the input's species (it gave other numbers)", () => {
  const axes = new DavenportAxes([[1, 0, 0], [0, 1, 0], [1, 0, 0]], 'extrinsic');
  let calls = 0;
  /** A species that counts its calls and gives other numbers. */
  function Other(buffer, offset, length) {
    calls += 1;
    return new Float64Array(length).fill(0.5);
  }
  const angles = new Float64Array(3 * 5000).map((_, i) => Math.sin(i));
  const quaternions = axes.quaternionsFromAngles(angles);
  const want = axes.anglesFromQuaternions(quaternions);
  const own = angles.slice();
  own.constructor = { [Symbol.species]: Other };
  class Sub extends Float64Array {
    static get [Symbol.species]() {
      return Other;
    }
  }
  assert.deepEqual(axes.quaternionsFromAngles(own), quaternions);
  assert.deepEqual(axes.quaternionsFromAngles(new Sub(angles)), quaternions);
  const q = quaternions.slice();
  q.constructor = { [Symbol.species]: Other };
  assert.deepEqual(axes.anglesFromQuaternions(q), want);
  assert.deepEqual(axes.anglesFromQuaternions(new Sub(quaternions)), want);
  assert.equal(calls, 0, 'the species was called');
});
