// alignVectors (`rotkit/toolkit`) from JavaScript: SciPy 1.17's
// align_vectors (tests/fixtures/align_vectors.json, from
// scripts/fixtures/align_vectors.py), noise-free recovery of known
// rotations, one pair = Rotation.fromUnitVectors, an infinite weight by
// its closed form, every refusal with its class and message, hostile
// arguments, and the JSDoc examples.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { thrown, refuses, seededNumbers } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation, alignVectors } = require('../../pkg/node/toolkit/rotkit.cjs');

const FIXTURES = JSON.parse(readFileSync(new URL('../fixtures/align_vectors.json', import.meta.url), 'utf8'));
const weightsOf = (w) => (w === null ? undefined : w.map((x) => (x === 'inf' ? Infinity : x)));

/** R v with R's matrix (row-major), by another path than the core's quaternion product. */
function applyMatrix(m, v) {
  return [0, 1, 2].map((r) => m[3 * r] * v[0] + m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2]);
}

function close(got, want, tol, what) {
  assert.equal(got.length, want.length, what);
  for (let i = 0; i < want.length; i++) assert.ok(Math.abs(got[i] - want[i]) <= tol, `${what}[${i}]: ${got[i]} vs ${want[i]}`);
}

test('alignVectors matches SciPy 1.17 on every fixture (rotation, rssd, sensitivity)', () => {
  let worst = 0, worstRssd = 0, worstSens = 0, counted = 0;
  for (const c of FIXTURES.cases) {
    const w = weightsOf(c.weights);
    const fit = alignVectors(c.a, c.b, w === undefined ? undefined : { weights: w });
    if (c.kind === 'collinear') {
      // Not unique: rotkit gives the smallest best rotation, SciPy an SVD-dependent one; both take b's line to a's.
      assert.equal(fit.unique, false);
      assert.equal(fit.sensitivity, null);
      const m = fit.rotation.toMatrix();
      const ra = applyMatrix(m, c.b[0]);
      const dir = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };
      const cos = dir(ra).reduce((s, x, i) => s + x * dir(c.a[0])[i], 0);
      assert.ok(cos > 1 - 1e-15, `collinear: ${cos}`);
      assert.ok(Math.abs(fit.rssd - c.rssd_direct) < 1e-12 * Math.max(1, c.rssd_direct));
      continue;
    }
    const scipy = Rotation.fromQuaternion(c.quat);
    const angle = fit.rotation.angleTo(scipy);
    assert.ok(angle < 1e-10, `${c.kind}: ${angle} rad from SciPy`);
    worst = Math.max(worst, angle);
    const rel = Math.abs(fit.rssd - c.rssd_direct) / Math.max(1, c.rssd_direct);
    assert.ok(rel < 1e-10, `${c.kind}: rssd ${fit.rssd} vs ${c.rssd_direct}`);
    worstRssd = Math.max(worstRssd, rel);
    if (c.sensitivity === null) {
      assert.equal(fit.sensitivity, null, c.kind);
    } else {
      assert.ok(Array.isArray(fit.sensitivity) && fit.sensitivity.length === 9);
      const scale = Math.max(...c.sensitivity.map(Math.abs));
      for (let i = 0; i < 9; i++) {
        const e = Math.abs(fit.sensitivity[i] - c.sensitivity[i]) / scale;
        assert.ok(e < 1e-10, `${c.kind}: sensitivity ${fit.sensitivity} vs ${c.sensitivity}`);
        worstSens = Math.max(worstSens, e);
      }
    }
    assert.equal(fit.unique, true, c.kind);
    counted++;
  }
  assert.ok(counted >= 25);
  console.log(`alignVectors vs SciPy: worst angle ${worst.toExponential(2)} rad, rssd ${worstRssd.toExponential(2)} (relative), sensitivity ${worstSens.toExponential(2)} (relative to its largest entry), ${counted} cases`);
});

test('alignVectors recovers a known rotation from noise-free pairs to 1e-12 rad, in every input form', () => {
  let worst = 0;
  for (let k = 0; k < 50; k++) {
    const r = Rotation.fromRotationVector([...seededNumbers(k + 1, 3)].map((x) => 3 * x));
    const n = 3 + (k % 5);
    const flatB = seededNumbers(1000 + k, 3 * n).map((x) => 10 * x);
    const b = [], a = [];
    for (let i = 0; i < n; i++) {
      b.push([flatB[3 * i], flatB[3 * i + 1], flatB[3 * i + 2]]);
      a.push(r.apply(b[i]));
    }
    for (const [av, bv] of [[a, b], [new Float64Array(a.flat()), flatB], [a.map((v) => new Float64Array(v)), b]]) {
      const fit = alignVectors(av, bv);
      const angle = fit.rotation.angleTo(r);
      assert.ok(angle <= 1e-12, `case ${k}: ${angle} rad`);
      worst = Math.max(worst, angle);
      assert.ok(fit.rssd < 1e-12 * 10 * n, `rssd ${fit.rssd}`);
      assert.equal(fit.unique, true);
      assert.equal(fit.sensitivity.length, 9);
    }
  }
  console.log(`alignVectors noise-free recovery: worst ${worst.toExponential(2)} rad`);
});

test('one pair is Rotation.fromUnitVectors(b, a), with rssd the difference of lengths', () => {
  for (let k = 0; k < 20; k++) {
    const v = seededNumbers(50 + k, 6);
    const a = [v[0], v[1], v[2]], b = [v[3], v[4], v[5]];
    const fit = alignVectors([a], [b]);
    assert.deepEqual(fit.rotation.toQuaternion(), Rotation.fromUnitVectors(b, a).toQuaternion());
    assert.ok(Math.abs(fit.rssd - Math.abs(Math.hypot(...a) - Math.hypot(...b))) < 1e-15);
    assert.equal(fit.sensitivity, null);
    assert.equal(fit.unique, true);
  }
  // Antiparallel: the half turn of fromUnitVectors' rule.
  assert.deepEqual(alignVectors([[0, 0, -3]], [[0, 0, 1]]).rotation.toQuaternion(), Rotation.fromUnitVectors([0, 0, 1], [0, 0, -3]).toQuaternion());
  // Weight 4: rssd = √4 · |‖a‖ − ‖b‖| (to the rounding of the quaternion's √½).
  assert.ok(Math.abs(alignVectors([[2, 0, 0]], [[0, 1, 0]], { weights: [4] }).rssd - 2) < 1e-15);
});

test('an infinite weight matches its pair exactly and fixes the rest about it', () => {
  // The JSDoc example: x → z exactly, then y → x.
  const fit = alignVectors([[0, 0, 1], [1, 0, 0]], [[1, 0, 0], [0, 1, 0]], { weights: [Infinity, 1] });
  close(fit.rotation.toMatrix(), [0, 1, 0, 0, 0, 1, 1, 0, 0], 1e-15, 'matrix');
  assert.equal(fit.sensitivity, null);
  assert.equal(fit.unique, true);
  assert.ok(fit.rssd < 1e-15);
  // The primary pair is matched exactly in direction, whatever the others say.
  const r = Rotation.fromRotationVector([0.3, -1.2, 0.8]);
  const b = [[1, 2, 3], [-1, 0.5, 2], [0.3, -2, 1]];
  const a = b.map((v, i) => r.apply(v).map((x, j) => x + (i === 0 ? 0 : 0.05 * Math.sin(3 * i + j))));
  for (const p of [0, 1, 2]) {
    const w = [1, 1, 1];
    w[p] = Infinity;
    const f = alignVectors(a, b, { weights: new Float64Array(w) });
    const rb = f.rotation.apply(b[p]);
    const cos = rb.reduce((s, x, i) => s + x * a[p][i], 0) / (Math.hypot(...rb) * Math.hypot(...a[p]));
    assert.ok(1 - cos < 1e-15, `pair ${p}: cos ${cos}`);
    // The rssd leaves the infinite pair out.
    const rest = [0, 1, 2].filter((i) => i !== p).reduce((s, i) => {
      const d = applyMatrix(f.rotation.toMatrix(), b[i]).map((x, j) => a[i][j] - x);
      return s + d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }, 0);
    assert.ok(Math.abs(f.rssd - Math.sqrt(rest)) < 1e-14, `${f.rssd} vs ${Math.sqrt(rest)}`);
  }
  // Every other pair along the primary one: the angle about it is free.
  const free = alignVectors([[0, 0, 1], [0, 0, 2]], [[1, 0, 0], [2, 0, 0]], { weights: [Infinity, 1] });
  assert.equal(free.unique, false);
  assert.deepEqual(free.rotation.toQuaternion(), Rotation.fromUnitVectors([1, 0, 0], [0, 0, 1]).toQuaternion());
});

test('the JSDoc example (SciPy\'s) gives what it says', () => {
  const fit = alignVectors([[0, 1, 0], [0, 1, 1], [0, 1, 1]], [[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]]);
  close(fit.rotation.toMatrix(), [0, 0, 1, 1, 0, 0, 0, 1, 0], 1e-15, 'matrix');
  assert.ok(Math.abs(fit.rssd - Math.sqrt(0.02)) < 1e-15);
  close(fit.sensitivity, [0.2, 0, 0, 0, 1.5, 1, 0, 1, 1], 1e-14, 'sensitivity');
  assert.equal(fit.unique, true);
  assert.deepEqual(Object.keys(fit), ['rotation', 'rssd', 'sensitivity', 'unique']);
});

test('every refusal names its argument, with its class and message', () => {
  const a = [[1, 0, 0], [0, 1, 0]], b = [[0, 1, 0], [1, 0, 0]];
  refuses(() => alignVectors([], []), RangeError, 'a: is empty; at least one item is needed', 'empty');
  refuses(() => alignVectors(new Float64Array(0), new Float64Array(0)), RangeError, 'a: is empty; at least one item is needed', 'empty');
  refuses(() => alignVectors(a, [b[0]]), RangeError, 'b: length must be 2, got 1', 'length');
  refuses(() => alignVectors(a, b, { weights: [1] }), RangeError, 'opts.weights: length must be 2, got 1', 'length');
  refuses(() => alignVectors(a, b, { weights: new Float64Array(3) }), RangeError, 'opts.weights: length must be 2, got 3', 'length');
  const invalid = 'opts.weights: every weight must be a number ≥ 0 (found a negative value or NaN, or an Infinity where none is allowed)';
  for (const w of [[-1, 1], [NaN, 1], [-Infinity, 1]]) refuses(() => alignVectors(a, b, { weights: w }), RangeError, invalid, 'invalidWeight');
  refuses(() => alignVectors(a, b, { weights: [Infinity, Infinity] }), RangeError,
    'opts.weights: at most one weight may be Infinity (the one pair matched exactly), found more', 'infiniteWeights');
  refuses(() => alignVectors(a, b, { weights: [0, 0] }), RangeError, 'opts.weights: every weight is zero, which leaves nothing to use', 'zeroWeights');
  refuses(() => alignVectors([[0, 0, 0]], [[1, 0, 0]]), RangeError, 'a: is zero (norm 0), which gives no direction and no rotation', 'zeroNorm');
  refuses(() => alignVectors([[1, 0, 0]], [[0, 0, 0]]), RangeError, 'b: is zero (norm 0), which gives no direction and no rotation', 'zeroNorm');
  refuses(() => alignVectors([[0, 0, 0], [1, 0, 0]], [[1, 0, 0], [0, 1, 0]], { weights: [Infinity, 1] }), RangeError,
    'a: is zero (norm 0), which gives no direction and no rotation', 'zeroNorm');
  // Zero vectors elsewhere count for nothing (as in SciPy).
  assert.ok(alignVectors([[0, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [1, 0, 0], [0, 1, 0]]).unique);
  refuses(() => alignVectors([[NaN, 0, 0]], [[1, 0, 0]]), RangeError, 'a: every component must be finite (found NaN or ±Infinity)', 'nonFinite');
  refuses(() => alignVectors(a, [[1, 0, 0], [0, Infinity, 0]]), RangeError, 'b: every component must be finite (found NaN or ±Infinity)', 'nonFinite');
  // b = −a for three axes: the best rotation leaves one axis reversed, a residual of 2e308: rssd Infinity,
  // the rotation a half turn (it was refused as an overflow of a).
  const M = 1e308;
  const far = alignVectors([[M, 0, 0], [0, M, 0], [0, 0, M]], [[-M, 0, 0], [0, -M, 0], [0, 0, -M]]);
  assert.equal(far.rssd, Infinity);
  assert.ok(Math.abs(far.rotation.magnitude() - Math.PI) <= 1e-15);
  // Shapes and types.
  const list = (p, got) => `${p} must be an array of 3-vectors or a Float64Array (or Float32Array) of 3 numbers per vector, got ${got}`;
  refuses(() => alignVectors('abc', b), TypeError, list('a', 'string'), 'vectorList');
  refuses(() => alignVectors(a, null), TypeError, list('b', 'null'), 'vectorList');
  refuses(() => alignVectors(new Int32Array(3), b), TypeError, list('a', 'an Int32Array'), 'vectorList');
  refuses(() => alignVectors(new Float64Array(4), b), RangeError, 'a: length 4 is not a multiple of 3, the numbers per item', 'lengthMultiple');
  refuses(() => alignVectors([1, 0, 0], [0, 1, 0]), TypeError, 'a[0] must be an array or typed array of 3 numbers, got number', 'list');
  refuses(() => alignVectors([[1, 0]], [[1, 0, 0]]), TypeError, 'a[0] must have 3 numbers, got 2', 'count');
  refuses(() => alignVectors([[1, 0, '0']], [[1, 0, 0]]), TypeError, 'a[0][2] must be a number, got string', 'number');
  refuses(() => alignVectors(a, b, { weights: [1, '1'] }), TypeError, 'opts.weights[1] must be a number, got string', 'number');
  refuses(() => alignVectors(a, b, { weights: 1 }), TypeError, 'opts.weights must be an array of numbers, a Float64Array or a Float32Array, got number', 'optionType');
  refuses(() => alignVectors(a, b, { weight: [1, 1] }), TypeError, "opts: unknown option 'weight'; did you mean 'weights'? (the options here are weights)", 'unknownOptionNear');
  refuses(() => alignVectors(a, b, [1, 1]), TypeError, 'opts must be an object of options (weights), got an array', 'options');
});

test('hostile arguments: getters, lying lengths, Proxies, polluted prototypes', () => {
  const b = [[1, 0, 0], [0, 1, 0]];
  const want = alignVectors([[0, 1, 0], [-1, 0, 0]], b).rotation.toQuaternion();
  // A getter runs once per element, and changing the array afterwards changes nothing.
  let reads = 0;
  const v0 = [0, 1, 0];
  const a = [v0, [-1, 0, 0]];
  Object.defineProperty(a, 0, { get() { reads++; return v0; } });
  assert.deepEqual(alignVectors(a, b).rotation.toQuaternion(), want);
  assert.equal(reads, 1);
  // A getter that calls rotkit in the middle (overwriting the output area and growing memory) changes nothing.
  const nested = [[0, 1, 0], [-1, 0, 0]];
  Object.defineProperty(nested, 1, { get() { alignVectors([[5, 1, 2], [1, 0, 0]], [[1, 1, 1], [0, 0, 1]]); Rotation.random(); return [-1, 0, 0]; } });
  assert.deepEqual(alignVectors(nested, b).rotation.toQuaternion(), want);
  // A getter that throws is a TypeError naming the argument.
  const bad = [[0, 1, 0]];
  Object.defineProperty(bad, 0, { get() { throw new Error('boom'); } });
  refuses(() => alignVectors(bad, [[1, 0, 0]]), TypeError, 'a could not be read: boom', 'unreadable');
  const w = [1, 1];
  Object.defineProperty(w, 1, { get() { throw new Error('no'); } });
  refuses(() => alignVectors([[0, 1, 0], [-1, 0, 0]], b, { weights: w }), TypeError, 'opts.weights could not be read: no', 'unreadable');
  // Typed arrays whose `length` lies: their real contents count.
  const flatA = new Float64Array([0, 1, 0, -1, 0, 0]);
  Object.defineProperty(flatA, 'length', { value: 3 });
  const flatB = new Float64Array([1, 0, 0, 0, 1, 0]);
  Object.defineProperty(flatB, 'length', { value: 300 });
  assert.deepEqual(alignVectors(flatA, flatB).rotation.toQuaternion(), want);
  class Liar extends Float64Array { get length() { return 1; } }
  const fit = alignVectors([[0, 1, 0], [-1, 0, 0]], b, { weights: new Liar([1, 1]) });
  assert.deepEqual(fit.rotation.toQuaternion(), want);
  // Proxies: of the list, of a vector, and of the options.
  const px = new Proxy([[0, 1, 0], [-1, 0, 0]], {});
  assert.deepEqual(alignVectors(px, new Proxy(b, {})).rotation.toQuaternion(), want);
  assert.deepEqual(alignVectors([new Proxy([0, 1, 0], {}), [-1, 0, 0]], b, new Proxy({ weights: [1, 1] }, {})).rotation.toQuaternion(), want);
  const { proxy, revoke } = Proxy.revocable([], {});
  revoke();
  const e = thrown(() => alignVectors(proxy, b));
  assert.ok(e instanceof TypeError && e.param === 'a' && e.kind === 'unreadable' && /^a could not be read: /.test(e.message), e.message);
  // A getter that detaches or shrinks another argument's buffer after it was measured.
  const shrinking = new Float64Array(new ArrayBuffer(48, { maxByteLength: 48 }));
  shrinking.set([1, 0, 0, 0, 1, 0]);
  const a2 = [[0, 1, 0], [-1, 0, 0]];
  const w2 = [1, 1];
  Object.defineProperty(w2, 0, { get() { shrinking.buffer.resize(24); return 1; } });
  refuses(() => alignVectors(a2, shrinking, { weights: w2 }), TypeError,
    'b could not be read: its length changed from 6 to 3 while the other arguments were read', 'unreadable');
  // A polluted Object.prototype.weights is not an option.
  Object.prototype.weights = [0, 0];
  try {
    assert.deepEqual(alignVectors([[0, 1, 0], [-1, 0, 0]], b, {}).rotation.toQuaternion(), want);
    assert.deepEqual(alignVectors([[0, 1, 0], [-1, 0, 0]], b).rotation.toQuaternion(), want);
  } finally {
    delete Object.prototype.weights;
  }
  // Float32Arrays are read as the numbers they hold.
  assert.ok(alignVectors(new Float32Array([0, 1, 0, -1, 0, 0]), new Float32Array([1, 0, 0, 0, 1, 0]), { weights: new Float32Array([1, 2]) }).rotation.angleTo(Rotation.fromQuaternion(want)) < 1e-15);
});

test('nearly collinear pairs: the best rotation of the data as given, not the eigenvector\'s ε/d² error', () => {
  // Two pairs 1e-4 apart: the q-method alone gave 6.4e-9 rad here (unique: true). The data's own
  // rounding moves the answer by about ε/d; rotkit's result is within a few 1e-16 of its optimum.
  const T = Rotation.fromAxisAngle([1, 2, 3], 0.8);
  for (const d of [1e-2, 1e-4, 1e-6]) {
    const b = [[1, 0, 0], [1, d, 0]];
    const fit = alignVectors(b.map((v) => T.apply(v)), b);
    assert.ok(fit.unique, `d ${d}`);
    assert.ok(fit.rotation.angleTo(T) <= 4e-16 / d + 2e-15, `d ${d}: ${fit.rotation.angleTo(T)} rad`);
  }
});
