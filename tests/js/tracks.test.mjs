// The toolkit's unwrapEuler and Rotations.prototype.toEuler's
// { continuous: true } (js/toolkit/tracks.js over src/euler_track.rs) from
// JavaScript: every output frame keeps its input frame's rotation (all 24
// sequences, radians and degrees), tracks generated from known continuous
// angle paths come back as those paths (compared to the generating angles),
// consecutive frames move no more than the path does, and the refusals.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { Rotation, Rotations, unwrapEuler, eulerSequences } = require('../../pkg/node/toolkit/rotkit.cjs');

/** The angle between two rotations: 2·atan2(|v|, |w|) of q₁⁻¹q₂. */
function angleBetween(r1, r2) {
  const [ax, ay, az, aw] = r1.toQuaternion();
  const [bx, by, bz, bw] = r2.toQuaternion();
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const x = aw * bx - ax * bw - ay * bz + az * by;
  const y = aw * by + ax * bz - ay * bw - az * bx;
  const z = aw * bz - ax * by + ay * bx - az * bw;
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}

/** SplitMix64's top 53 bits, seeded: the same cases every run. */
function rng(seed) {
  let s = BigInt(seed);
  const M = (1n << 64n) - 1n;
  return () => {
    s = (s + 0x9e3779b97f4a7c15n) & M;
    let z = s;
    z = ((z ^ (z >> 30n)) * 0xbf58476d1ce4e5b9n) & M;
    z = ((z ^ (z >> 27n)) * 0x94d049bb133111ebn) & M;
    z ^= z >> 31n;
    return Number(z >> 11n) / 2 ** 53;
  };
}

const frame = (t, i) => [t[3 * i], t[3 * i + 1], t[3 * i + 2]];

test('every frame keeps its rotation: 24 sequences, radians and degrees, within 1e-14 · max(1, largest |angle|)', () => {
  const random = rng(5);
  let worst = 0;
  for (const seq of eulerSequences()) {
    for (const degrees of [false, true]) {
      const unit = degrees ? 180 / Math.PI : 1;
      // A random walk of angles, converted frame by frame, then moved by
      // whole turns and to the other solution at random.
      let x = [0, 0, 0].map(() => 6 * random() - 3);
      const path = [];
      for (let i = 0; i < 200; i++) {
        x = x.map((v) => v + 0.6 * random() - 0.3);
        path.push(...x.map((v) => v * unit));
      }
      const input = Rotations.fromEuler(seq, new Float64Array(path), { degrees }).toEuler(seq, { degrees }).angles;
      const half = degrees ? 180 : Math.PI;
      for (let i = 0; i < input.length / 3; i++) {
        if (random() < 0.5) {
          const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
          input[3 * i] += half;
          input[3 * i + 1] = proper ? -input[3 * i + 1] : half - input[3 * i + 1];
          input[3 * i + 2] += half;
        }
        for (let k = 0; k < 3; k++) input[3 * i + k] += 2 * half * Math.round(40 * random() - 20);
      }
      const out = unwrapEuler(seq, input, { degrees });
      assert.deepEqual(frame(out, 0), frame(input, 0), 'the first frame is kept');
      for (let i = 0; i < input.length / 3; i++) {
        const a = frame(input, i), b = frame(out, i);
        const largest = Math.max(1, ...a.map((v) => Math.abs(v / unit)), ...b.map((v) => Math.abs(v / unit)));
        const e = angleBetween(Rotation.fromEuler(seq, a, { degrees }), Rotation.fromEuler(seq, b, { degrees })) / largest;
        worst = Math.max(worst, e);
        assert.ok(e <= 1e-14, `${seq} ${degrees} frame ${i}: ${a} → ${b}: ${e}`);
      }
    }
  }
  console.log(`# unwrapEuler keeps each frame's rotation: worst ${worst.toExponential(1)} · max(1, largest |angle|) rad`);
});

/** The largest difference from the path (radians), and from the path's step between frames (the unit). */
function compare(out, path, unit) {
  let off = 0, excess = -Infinity;
  for (let i = 0; i < path.length / 3; i++) {
    for (let k = 0; k < 3; k++) {
      off = Math.max(off, Math.abs(out[3 * i + k] - path[3 * i + k]) / unit);
      if (i > 0) excess = Math.max(excess, Math.abs(out[3 * i + k] - out[3 * i + k - 3]) - Math.abs(path[3 * i + k] - path[3 * i + k - 3]));
    }
  }
  return { off, excess };
}

test('a yaw going 0 → 7500° comes back as that path, through toEuler({ continuous }) and unwrapEuler', () => {
  for (const degrees of [true, false]) {
    const unit = degrees ? 180 / Math.PI : 1;
    const path = [];
    for (let i = 0; i <= 1000; i++) path.push((7.5 * i) / (180 / Math.PI) * unit, (10 + 5 * Math.sin(i / 40)) / (180 / Math.PI) * unit, 3 * Math.cos(i / 25) / (180 / Math.PI) * unit);
    const set = Rotations.fromEuler('ZYX', new Float64Array(path), { degrees });
    const canonical = set.toEuler('ZYX', { degrees }).angles;
    assert.ok(Math.max(...canonical.map(Math.abs)) <= Math.PI * unit + 1e-12);
    const { angles, gimbalLock } = set.toEuler('ZYX', { degrees, continuous: true });
    assert.deepEqual(angles, unwrapEuler('ZYX', canonical, { degrees }));
    assert.deepEqual(gimbalLock, new Uint8Array(1001));
    const { off, excess } = compare(angles, path, unit);
    console.log(`# yaw to 7500° (degrees ${degrees}): off the path by ${off.toExponential(1)} rad at most`);
    assert.ok(off <= 1e-13, `${off}`);
    assert.ok(excess <= 1e-11 * unit, `${excess}`);
    assert.ok(Math.abs(angles[3000] - 7500 / (180 / Math.PI) * unit) < 1e-10 * unit);
  }
});

test("a ZXY hip whose X passes 100° comes back as that path (toEuler gave the other solution past 90°)", () => {
  const path = [];
  for (let i = 0; i <= 600; i++) {
    const t = i / 100;
    path.push(19.18 + 30 * Math.sin(t), 85 + 40 * Math.sin(1.3 * t), 10 - 20 * Math.cos(t));
  }
  const set = Rotations.fromEuler('ZXY', new Float64Array(path), { degrees: true });
  const canonical = set.toEuler('ZXY', { degrees: true }).angles;
  let flipped = 0;
  for (let i = 0; i < 601; i++) if (Math.abs(canonical[3 * i + 1] - path[3 * i + 1]) > 1e-6) flipped++;
  assert.ok(flipped > 100, `${flipped}`);
  const out = set.toEuler('ZXY', { degrees: true, continuous: true }).angles;
  const { off, excess } = compare(out, path, 180 / Math.PI);
  console.log(`# ZXY X up to 125°: ${flipped} frames flipped by toEuler; off the path by ${off.toExponential(1)} rad at most`);
  assert.ok(off <= 1e-12, `${off}`);
  assert.ok(excess <= 1e-10, `${excess}`);
  // The brief's frame: [19.18, 100.06, 10] comes back as [-160.82, 79.94, -170].
  const r = Rotation.fromEuler('ZXY', [19.18, 100.06, 10], { degrees: true });
  const c = r.toEuler('ZXY', { degrees: true }).angles;
  assert.deepEqual(c.map((v) => Math.round(v * 100) / 100), [-160.82, 79.94, -170]);
  const u = unwrapEuler('ZXY', [19, 89, 10, ...c], { degrees: true });
  assert.deepEqual([...u.slice(3)].map((v) => Math.round(v * 1e9) / 1e9), [19.18, 100.06, 10]);
});

test('through gimbal lock: the third angle held, the first takes yaw − roll, the same rotation', () => {
  // ZYX pitch 60° → 120°, exactly 90° at frame 30; yaw and roll move.
  const path = [];
  for (let i = 0; i <= 60; i++) path.push(30 + 0.5 * i, 60 + i, 20 + 0.25 * i);
  const set = Rotations.fromEuler('ZYX', new Float64Array(path), { degrees: true });
  const { angles, gimbalLock } = set.toEuler('ZYX', { degrees: true, continuous: true });
  assert.deepEqual([...gimbalLock.keys()].filter((i) => gimbalLock[i]), [30]);
  const lock = frame(angles, 30);
  assert.equal(lock[2], angles[3 * 29 + 2], 'roll held');
  assert.ok(Math.abs(lock[0] - (45 - 0.25)) < 1e-9 && Math.abs(lock[1] - 90) < 1e-12, `${lock}`);
  assert.ok(angleBetween(Rotation.fromEuler('ZYX', lock, { degrees: true }), set.at(30)) < 1e-15);
  for (let i = 0; i <= 60; i++) {
    if (i === 30) continue;
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(angles[3 * i + k] - path[3 * i + k]) < 1e-9, `frame ${i}`);
  }
  // Consecutive frames: the path's step, plus roll's 0.25° on yaw and roll next to the lock.
  const { excess } = compare(angles, path, 1);
  assert.ok(excess <= 0.25 + 1e-9, `${excess}`);
});

test('zero frames, one frame, arrays, Float32Array, out (also in place)', () => {
  assert.deepEqual(unwrapEuler('ZYX', new Float64Array(0)), new Float64Array(0));
  assert.deepEqual(unwrapEuler('ZYX', []), new Float64Array(0));
  assert.deepEqual(unwrapEuler('zxz', [400, 3, -700], { degrees: true }), new Float64Array([400, 3, -700]));
  // −3 + 2π, with π in two parts: 3.2831853071795867, the f64 nearest 2π − 3 (Math.PI's 2π gives …62).
  assert.deepEqual(unwrapEuler('ZYX', new Float32Array([3, 0, 0, -3, 0, 0])), new Float64Array([3, 0, 0, 3.2831853071795867, 0, 0]));
  const t = new Float64Array([170, 0, 0, -170, 0, 0]);
  const same = unwrapEuler('ZYX', t, { degrees: true, out: t });
  assert.equal(same, t);
  assert.deepEqual(t, new Float64Array([170, 0, 0, 190, 0, 0]));
  assert.deepEqual(Rotations.identity(0).toEuler('XYZ', { continuous: true }).angles, new Float64Array(0));
});

test('refusals: a NaN frame named as its item, lengths, options, types', () => {
  const t = new Float64Array([0, 0, 0, 1, 2, 3, 0, 0, 0, 0, Infinity, 0]);
  const kept = new Float64Array(12);
  assert.throws(() => unwrapEuler('ZYX', t, { out: kept }), (e) => e instanceof RangeError && e.item === 3 && e.param === 'angles' && e.message.startsWith('angles item 3: angles: every component must be finite'));
  assert.deepEqual(kept, new Float64Array(12), 'nothing written to out');
  assert.throws(() => unwrapEuler('ZYX', [0, 0, NaN]), (e) => e instanceof RangeError && e.item === 0);
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(4)), { name: 'RangeError', message: /^angles: length 4 is not a multiple of 3/ });
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(3), { out: new Float64Array(6) }), { name: 'RangeError', message: /^opts\.out: length must be 3, got 6/ });
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(3), { out: [0, 0, 0] }), { name: 'TypeError', message: /^opts\.out must be a Float64Array/ });
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(3), { degree: true }), { name: 'TypeError', message: /unknown option 'degree'; did you mean 'degrees'/ });
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(3), { continuous: true }), { name: 'TypeError', message: /unknown option 'continuous'/ });
  assert.throws(() => unwrapEuler('ZYX', new Float64Array(3), { degrees: 1 }), { name: 'TypeError', message: /^opts\.degrees must be a boolean/ });
  assert.throws(() => unwrapEuler('ZYX', 'abc'), { name: 'TypeError', message: /^angles must be an array of numbers, a Float64Array or a Float32Array, got string/ });
  assert.throws(() => unwrapEuler('ZYX', [0, '1', 0]), TypeError);
  assert.throws(() => unwrapEuler('ZYY', [0, 0, 0]), RangeError);
  assert.throws(() => Rotations.identity(1).toEuler('ZYX', { continous: true }), { name: 'TypeError', message: /did you mean 'continuous'/ });
  assert.throws(() => Rotations.identity(1).toEuler('ZYX', { continuous: 'yes' }), { name: 'TypeError', message: /^opts\.continuous must be a boolean/ });
});
