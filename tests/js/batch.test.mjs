// The batch API as Node users call it: convert, applyRotations,
// composeRotations and Batch, against the single-rotation API, with every
// option and every refusal.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { mulberry32 as rng } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const { Rotation, convert, applyRotations, composeRotations, Batch } = require('../../pkg');


function randomQuaternions(n, seed) {
  const r = rng(seed);
  const q = new Float64Array(4 * n);
  for (let i = 0; i < 4 * n; i++) q[i] = 2 * r() - 1;
  return q;
}

const angleBetween = (a, b) => a.angleTo(b);
const rot = (q, i) => Rotation.fromQuaternion(q.subarray(4 * i, 4 * i + 4));

test('convert: quaternion → every representation → quaternion matches the single API', () => {
  const n = 101;
  const q = randomQuaternions(n, 1);
  const targets = [
    { to: 'euler', seq: 'ZYX' },
    { to: 'euler', seq: 'zxz' },
    { to: 'matrix' },
    { to: 'axisAngle' },
    { to: 'rotationVector' },
    { to: 'quaternion' },
  ];
  for (const t of targets) {
    for (const degrees of [false, true]) {
      const out = convert(q, { from: 'quaternion', degrees, ...t });
      const back = convert(out, { from: t.to, to: 'quaternion', seq: t.seq, degrees });
      for (let i = 0; i < n; i++) {
        const r = rot(q, i);
        assert.ok(angleBetween(r, rot(back, i)) <= 4e-15, `${t.to} ${t.seq ?? ''} item ${i}`);
      }
      if (t.to === 'euler') {
        const single = rot(q, 7).toEuler(t.seq, { degrees }).angles;
        for (let k = 0; k < 3; k++) assert.ok(Math.abs(out[21 + k] - single[k]) <= 1e-13, `${t.seq} angle ${k}`);
      }
    }
  }
});

test('convert from axisAngle gives the single API\'s bits, for axes of any length (1.3e308 components included)', () => {
  const M = Number.MAX_VALUE;
  const r = rng(9);
  const items = [[M, M, M, 1], [1.3e308, 1.3e308, 0, 1], [1e-300, 0, 1e-300, 2], [5e-324, 0, 0, 3], [0, 0, 0, 0]];
  for (let i = 0; i < 64; i++) items.push([2 * r() - 1, 2 * r() - 1, 2 * r() - 1, 8 * r() - 4]);
  const input = new Float64Array(items.flat());
  for (const degrees of [false, true]) {
    const out = convert(input, { from: 'axisAngle', to: 'quaternion', degrees });
    items.forEach(([x, y, z, angle], i) => {
      const single = Rotation.fromAxisAngle([x, y, z], angle, { degrees }).toQuaternion();
      assert.deepEqual([...out.subarray(4 * i, 4 * i + 4)], single, `item ${i}, degrees ${degrees}`);
    });
  }
});

test('convert: Float32Array input, scalarFirst, out and gimbalLock options', () => {
  const q32 = new Float32Array([0.653, -0.271, 0.653, 0.271, 1, 0, 0, 0]);
  const flags = new Uint8Array(2);
  const out = new Float64Array(6);
  const got = convert(q32, { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true, scalarFirst: true, out, gimbalLock: flags });
  assert.equal(got, out);
  assert.deepEqual(Array.from(flags), [1, 0]);
  assert.equal(out[1], 90);
  assert.equal(out[2], 0);
  assert.deepEqual(Array.from(out.subarray(3)), [0, 0, 0]);
  const wxyz = convert(new Float64Array([1, 0, 0, 1]), { from: 'quaternion', to: 'quaternion', scalarFirst: true });
  assert.ok(Math.abs(wxyz[0] - Math.SQRT1_2) < 2e-16 && Math.abs(wxyz[3] - Math.SQRT1_2) < 2e-16 && wxyz[1] === 0);
});

test('convert: out and gimbalLock in one buffer: refused where they overlap, filled where they do not', () => {
  const q = new Float64Array([-0.271, 0.653, 0.271, 0.653, 0, 0, 0, 1]);
  const opts = { from: 'quaternion', to: 'euler', seq: 'ZYX' };
  const wantLock = new Uint8Array(2);
  const want = convert(q, { ...opts, gimbalLock: wantLock });
  assert.deepEqual([...wantLock], [1, 0], 'the first item is at gimbal lock');
  const buf = new ArrayBuffer(56);
  for (const at of [0, 7, 46]) {
    assert.throws(() => convert(q, { ...opts, out: new Float64Array(buf, 0, 6), gimbalLock: new Uint8Array(buf, at, 2) }),
      (e) => e instanceof TypeError && e.kind === 'overlap' && e.param === 'opts.gimbalLock' && /opts\.out/.test(e.message), `flags at byte ${at}`);
  }
  const out = new Float64Array(buf, 0, 6), lock = new Uint8Array(buf, 48, 2);
  convert(q, { ...opts, out, gimbalLock: lock });
  assert.deepEqual([...out], [...want]);
  assert.deepEqual([...lock], [...wantLock]);
});

test('convert: Euler to Euler between sequences, and matrices with orthonormalize', () => {
  const angles = new Float64Array([30, 20, 10]);
  const xyz = convert(angles, { from: 'euler', to: 'euler', fromSeq: 'ZYX', toSeq: 'xyz', degrees: true });
  assert.ok(Math.abs(xyz[0] - 10) < 1e-12 && Math.abs(xyz[1] - 20) < 1e-12 && Math.abs(xyz[2] - 30) < 1e-12, `${xyz}`);
  const scaled = new Float64Array([2, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.throws(() => convert(scaled, { from: 'matrix', to: 'quaternion' }), (e) => e instanceof RangeError && /input item 0: m:/.test(e.message));
  assert.deepEqual(Array.from(convert(scaled, { from: 'matrix', to: 'quaternion', orthonormalize: true })), [0, 0, 0, 1]);
});

test('convert: bad items name their index; invalid: "nan" marks them instead', () => {
  const q = randomQuaternions(5, 2);
  q.set([0, 0, 0, 0], 8);
  q[16] = Infinity;
  assert.throws(() => convert(q, { from: 'quaternion', to: 'matrix' }),
    (e) => e instanceof RangeError && /^input item 2: q:/.test(e.message) && e.param === 'input' && e.item === 2 && e.kind === 'zeroNorm');
  const m = convert(q, { from: 'quaternion', to: 'matrix', invalid: 'nan' });
  for (let i = 0; i < 5; i++) {
    const bad = i === 2 || i === 4;
    assert.equal(m.subarray(9 * i, 9 * i + 9).every(Number.isNaN), bad, `item ${i}`);
  }
  // Rotations after a bad item still convert (the module is intact).
  assert.equal(convert(new Float64Array([0, 0, 0, 1]), { from: 'quaternion', to: 'matrix' })[0], 1);
});

test('Batch: a refused item is NaNs in the output whether or not the refusal is raised, in every representation', () => {
  const cases = [['euler', { seq: 'ZYX' }, 3], ['matrix', {}, 9], ['axisAngle', {}, 4], ['rotationVector', {}, 3], ['quaternion', {}, 4]];
  for (const [to, extra, k] of cases) {
    for (const invalid of ['throw', 'nan']) {
      const b = new Batch(3, { from: 'quaternion', to, invalid, ...extra });
      b.output.fill(777);
      b.input.set([0, 0, 0, 1, 0, 0, 0, 0, 0, 0, Math.SQRT1_2, Math.SQRT1_2]);
      if (invalid === 'throw') assert.throws(() => b.run(), (e) => e instanceof RangeError && e.item === 1, to);
      else b.run();
      const out = b.output;
      // The Euler angles of a zero quaternion come out of the SIMD pass finite (0, −90°, 0).
      assert.ok(out.subarray(k, 2 * k).every(Number.isNaN), `${to}, ${invalid}: ${Array.from(out.subarray(k, 2 * k))}`);
      assert.ok(out.subarray(0, k).every(Number.isFinite), `${to}, ${invalid}: the item before`);
      const one = new Batch(1, { from: 'quaternion', to, invalid, ...extra });
      one.output.fill(777);
      one.input.set([0, 0, 0, 0]);
      if (invalid === 'throw') assert.throws(() => one.runOne(), RangeError);
      else one.runOne();
      assert.ok(one.output.every(Number.isNaN), `${to}, ${invalid}: runOne`);
      b.free();
      one.free();
    }
  }
});

test('convert: wrong types and lengths', () => {
  const q = new Float64Array([0, 0, 0, 1]);
  const cases = [
    [() => convert([0, 0, 0, 1], { from: 'quaternion', to: 'matrix' }), TypeError, /^input/],
    [() => convert(new Int32Array(4), { from: 'quaternion', to: 'matrix' }), TypeError, /^input/],
    [() => convert(q), TypeError, /opts\.from/],
    [() => convert(q, 'quaternion'), TypeError, /^opts/],
    [() => convert(q, { from: 'quaternion' }), TypeError, /opts\.to/],
    [() => convert(q, { from: 'quat', to: 'matrix' }), RangeError, /opts\.from/],
    [() => convert(q, { from: 'quaternion', to: 'euler' }), TypeError, /opts\.seq/],
    [() => convert(q, { from: 'quaternion', to: 'euler', seq: 'XyZ' }), RangeError, /^opts\.seq: 'XyZ' is not an Euler sequence/],
    [() => convert(q, { from: 'quaternion', to: 'matrix', degrees: 'yes' }), TypeError, /opts\.degrees/],
    [() => convert(q, { from: 'quaternion', to: 'matrix', invalid: 'skip' }), RangeError, /opts\.invalid/],
    [() => convert(new Float64Array(5), { from: 'quaternion', to: 'matrix' }), RangeError, /^input: length 5 is not a multiple of 4/],
    [() => convert(q, { from: 'quaternion', to: 'matrix', out: new Float64Array(8) }), RangeError, /opts\.out/],
    [() => convert(q, { from: 'quaternion', to: 'matrix', out: [] }), TypeError, /opts\.out/],
    [() => convert(q, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: new Uint8Array(2) }), RangeError, /gimbalLock/],
    // seq with every Euler side's own sequence given does nothing: refused, not ignored.
    [() => convert(new Float64Array(3), { from: 'euler', to: 'euler', seq: 'ZYX', fromSeq: 'ZYX', toSeq: 'xyz' }), TypeError,
      /^opts\.seq does nothing here: opts\.fromSeq and opts\.toSeq are both given$/],
    [() => convert(q, { from: 'quaternion', to: 'euler', seq: 'ZYX', toSeq: 'xyz' }), TypeError, /^opts\.seq does nothing here: opts\.toSeq is given$/],
    [() => new Batch(1, { from: 'euler', to: 'matrix', seq: 'ZYX', fromSeq: 'xyz' }), TypeError, /^opts\.seq does nothing here: opts\.fromSeq is given$/],
    [() => applyRotations(new Float64Array(8), new Float64Array(9)), RangeError, /quaternions/],
    [() => composeRotations(new Float64Array([0, 0, 0, 0]), q), RangeError, /item 0/],
  ];
  for (const [f, Kind, message] of cases) {
    assert.throws(f, (e) => e instanceof Kind && message.test(e.message), String(f));
  }
});

test('applyRotations and composeRotations match Rotation.apply and multiply', () => {
  const q = randomQuaternions(10, 3);
  const r = rng(4);
  const v = new Float64Array(30).map(() => 10 * r() - 5);
  const rotated = applyRotations(q, v);
  const composed = composeRotations(q, q.subarray(0, 4));
  for (let i = 0; i < 10; i++) {
    const want = rot(q, i).apply(v.subarray(3 * i, 3 * i + 3));
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(rotated[3 * i + k] - want[k]) < 1e-14);
    assert.ok(rot(composed, i).angleTo(rot(q, i).multiply(rot(q, 0))) <= 1e-15);
  }
  // One vector rotated by every quaternion (SciPy broadcasts so; it was refused), bit for bit
  // Rotation.apply, as are one quaternion against zero vectors and zero quaternions against one.
  const one = v.subarray(3, 6);
  const each = applyRotations(q, one);
  assert.equal(each.length, 30);
  for (let i = 0; i < 10; i++) assert.deepEqual(Array.from(each.subarray(3 * i, 3 * i + 3)), rot(q, i).apply(one));
  assert.equal(applyRotations(new Float64Array(0), one).length, 0);
  assert.equal(applyRotations(q.subarray(0, 4), new Float64Array(0)).length, 0);
  assert.throws(() => applyRotations(q.subarray(0, 8), v.subarray(0, 9)), /^RangeError: quaternions: length must be 12, got 8/);
  const out = new Float64Array(30);
  assert.equal(applyRotations(q, one, { out }), out);
  assert.deepEqual(Array.from(out), Array.from(each));
});

test('Batch: zero-copy views, partial runs, capacity 1 as the single-call path', () => {
  const n = 1000;
  const q = randomQuaternions(n, 5);
  const b = new Batch(n, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
  assert.equal(b.capacity, n);
  assert.equal(b.input.length, 4 * n);
  assert.equal(b.output.length, 3 * n);
  b.input.set(q);
  b.run();
  const copied = convert(q, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
  assert.deepEqual(Array.from(b.output), Array.from(copied));
  // Partial runs leave the rest of the output alone.
  const before = b.output[3 * 10];
  b.input.set([0, 0, 0, 1]);
  b.run(1);
  assert.deepEqual(Array.from(b.output.subarray(0, 3)), [0, 0, 0]);
  assert.equal(b.output[3 * 10], before);
  b.free();
  // One rotation at a time through a capacity-1 batch.
  const one = new Batch(1, { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true });
  const input = one.input;
  const output = one.output;
  input.set([-0.271, 0.653, 0.271, 0.653]);
  one.run(1);
  assert.equal(output[1], 90);
  assert.equal(one.gimbalLock[0], 1);
  one.free();
  assert.throws(() => new Batch(1.5, { from: 'quaternion', to: 'matrix' }), RangeError);
  assert.throws(() => new Batch('10', { from: 'quaternion', to: 'matrix' }), TypeError);
  const small = new Batch(2, { from: 'quaternion', to: 'matrix' });
  assert.throws(() => small.run(3), RangeError);
  small.input.set([0, 0, 0, 0, 0, 0, 0, 1]);
  assert.throws(() => small.run(), (e) => e instanceof RangeError && /input item 0/.test(e.message));
  small.free();
  assert.throws(() => small.run(), TypeError);
});

test('convert reads a Batch view as input correctly even when it grows the wasm memory; refuses one as out', () => {
  // A fresh instance, whose first convert() allocates its chunk buffers
  // (later calls reuse them and allocate nothing in wasm).
  for (const key of Object.keys(require.cache)) if (key.includes(`${path.sep}pkg${path.sep}`)) delete require.cache[key];
  const { Batch, convert } = require('../../pkg');
  const n = 300000;
  const b = new Batch(n, { from: 'quaternion', to: 'quaternion' });
  const view = b.input;
  for (let i = 0; i < n; i++) view[4 * i + 3] = 1;
  view.set([0, 0, 3, 3], 4);
  const before = view.buffer.byteLength;
  // convert's buffers do not fit in the memory the batch left: it grows.
  const out = convert(view, { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true });
  assert.ok(b.input.buffer.byteLength > before, 'the memory grew during the call');
  assert.equal(view.length, 0, 'the old view is detached');
  assert.equal(out.length, 3 * n);
  assert.deepEqual(Array.from(out.subarray(0, 6)).map((x) => Math.round(x * 1e9) / 1e9), [0, 0, 0, 90, 0, 0]);
  assert.ok(out.subarray(6).every((x) => x === 0), 'identities give zero angles');
  assert.throws(() => convert(new Float64Array([0, 0, 0, 1]), { from: 'quaternion', to: 'quaternion', out: b.output.subarray(0, 4) }),
    (e) => e instanceof TypeError && /^opts\.out must not be a view/.test(e.message));
  b.free();
});

test('convert works through chunks: a refusal names its index in the whole input, flags land at their items', () => {
  const n = 10000; // more than one of convert's chunks
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) q[4 * i + 3] = 1;
  q.set([0, 0, 0, 0], 4 * 9000);
  assert.throws(() => convert(q, { from: 'quaternion', to: 'matrix' }),
    (e) => e instanceof RangeError && e.item === 9000 && /^input item 9000: q: is zero/.test(e.message));
  const nan = convert(q, { from: 'quaternion', to: 'matrix', invalid: 'nan' });
  assert.ok(nan.subarray(9 * 9000, 9 * 9001).every(Number.isNaN) && nan[9 * 8999] === 1 && nan[9 * 9001] === 1);
  // ZYX pitch 90° (gimbal lock) at items 1 and 8193, in two different chunks.
  const e = new Float64Array(3 * n);
  for (const i of [1, 8193]) e[3 * i + 1] = Math.PI / 2;
  const flags = new Uint8Array(n);
  const back = convert(convert(e, { from: 'euler', to: 'quaternion', seq: 'ZYX' }), { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: flags });
  assert.deepEqual([...flags.keys()].filter((i) => flags[i]), [1, 8193]);
  assert.equal(back[3 * 8193 + 1], Math.PI / 2);
});
