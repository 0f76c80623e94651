// Memory (issue 5, "Hardened against bad input"): a million
// create/convert/discard cycles keep the wasm memory under a stated bound,
// once calling free() on every object and once never calling it, relying on
// the FinalizationRegistry that frees a forgotten Batch's buffers.
//
// Rotation and Quaternion are plain JavaScript objects (their quaternion
// lives in JS); what lives in wasm memory is each Batch's buffers and, for
// the length of one call, convert()'s copies. So the child also checks that
// creating 50,000 Rotations does not grow the wasm memory at all.
//
// Each mode runs in its own child process (`node --expose-gc`), so that each
// starts from a fresh wasm instance (wasm memory never shrinks: it is a
// high-water mark) and the two run in parallel. The child measures the wasm
// memory through a Batch view: `batch.input.buffer` is the ArrayBuffer of the
// whole wasm memory.
//
// One cycle is one of: Rotation.fromEuler(...).multiply(...).toQuaternion()
// / toMatrix() / toEuler(); Quaternion algebra (mul, normalize, toRotation,
// toArray); a small Batch (capacity 4) created, filled, run and read; a
// convert() call.
//
// The bound, 32 MiB, for both modes: the memory starts near 1 MiB (5.5 MiB
// after calibration), and leaking the 250,000 Batches would take 250,000 ×
// their measured size (229 bytes) ≈ 55 MiB more; without free(), Batches
// waiting for the next GC took it to 14.7 MiB here. Two tighter checks catch smaller leaks: with
// free() the memory may not grow by more than 2 MiB at all; without it,
// after gc() has let the FinalizationRegistry free everything, live Batches
// filling 95% of what the run added must fit in the freed space (growing
// the memory by at most 3% of it + 1 MiB), since the memory itself is a
// high-water mark that never shrinks.

import test from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const CYCLES = Number(process.env.ROTKIT_MEMORY_CYCLES ?? 1_000_000);
const MiB = 1024 * 1024;
const BOUND = 32 * MiB;
// With free(), in a synchronous loop: free() detaches the views of wasm
// memory and releases a Batch's buffers at once (it kept them until the GC
// had collected the views, which a synchronous loop never lets happen:
// 1e4 Batches of 1e4 items ran out of wasm memory).
const FREE_GROWTH_BOUND = 2 * MiB;

// Runs in the child: node --expose-gc -e CHILD <package path> <mode> <cycles>.
const CHILD = String.raw`
const [pkgPath, mode, cyclesArg] = process.argv.slice(1);
const { Rotation, Quaternion, Batch, convert } = require(pkgPath);
const cycles = Number(cyclesArg);
const free = mode === 'free';
const probe = new Batch(1, { from: 'quaternion', to: 'quaternion' });
const memory = () => probe.input.buffer.byteLength; // the whole wasm memory
const yieldToEventLoop = () => new Promise((resolve) => setImmediate(resolve));
const seqs = ['ZYX', 'xyz', 'ZXZ', 'yzy'];
let check = 0;

function cycle(i) {
  const a = (i % 997) * 0.006 - 3, b = (i % 311) * 0.005 - 0.75, c = (i % 101) * 0.06 - 3;
  switch (i % 4) {
    case 0: {
      const r1 = Rotation.fromEuler(seqs[i % 16 >> 2], [a, b, c]);
      const r2 = Rotation.fromAxisAngle([1, 2, 3], a);
      const r3 = r1.multiply(r2);
      const q = r3.toQuaternion();
      const m = r3.toMatrix();
      const e = r3.toEuler('ZYX');
      check += q[3] + m[0] + e.angles[1];
      if (free) { r1.free(); r2.free(); r3.free(); }
      break;
    }
    case 1: {
      const p = new Quaternion(a, b, c, 1);
      const s = p.mul(p);
      const n = s.normalize();
      const r = n.toRotation();
      check += n.toArray()[0] + r.toRotationVector()[1];
      if (free) { p.free(); s.free(); n.free(); r.free(); }
      break;
    }
    case 2: {
      const batch = new Batch(4, { from: 'euler', to: 'quaternion', seq: 'ZYX' });
      batch.input.set([a, b, c, b, c, a, c, a, b, 0, 0, 0]);
      batch.run(4);
      check += batch.output[3] + batch.gimbalLock[0];
      if (free) batch.free();
      break;
    }
    default: {
      const out = convert(new Float64Array([a, b, c, 0.1, 0.2, 0.3]), { from: 'rotationVector', to: 'matrix' });
      check += out[4];
    }
  }
}

(async () => {
  const t0 = Date.now();
  const newBatch = () => new Batch(4, { from: 'euler', to: 'quaternion', seq: 'ZYX' });
  // Rotations take no wasm memory.
  const initial = memory();
  const rotations = [];
  for (let i = 0; i < 50000; i++) rotations.push(Rotation.fromEuler('ZYX', [i, 0, 0]));
  const rotationGrowth = memory() - initial;
  rotations.length = 0;
  // Calibration: the wasm memory one Batch(4) takes (its buffers with the
  // allocator's overhead), from 20,000 of them, freed again.
  const tmp = [];
  for (let i = 0; i < 20000; i++) tmp.push(newBatch());
  const perBatch = (memory() - initial) / 20000;
  for (const b of tmp) b.free();
  tmp.length = 0;

  const start = memory();
  let half = 0;
  for (let i = 0; i < cycles; i++) {
    cycle(i);
    // Without free(), give the FinalizationRegistry's cleanup tasks a turn,
    // as any program that returns to its event loop does; with it, the
    // loop is synchronous, as a script converting files in a loop is.
    if (!free && i % 1000 === 999) await yieldToEventLoop();
    if (i === (cycles >> 1) - 1) half = memory();
  }
  const end = memory();
  // A full GC, with the cleanup tasks run: every object of the cycles is
  // garbage now, so the FinalizationRegistry must have freed them all.
  for (let k = 0; k < 3; k++) {
    globalThis.gc();
    await yieldToEventLoop();
  }
  const afterGc = memory();
  // Proof that they were freed (the memory is a high-water mark and never
  // shrinks): live Batches filling 95% of what the run added must fit in
  // the freed space without growing the memory much.
  const refillCount = Math.floor(0.95 * Math.max(0, afterGc - start) / perBatch);
  const hold = [];
  for (let i = 0; i < refillCount; i++) hold.push(newBatch());
  const afterRefill = memory();
  for (const b of hold) b.free();
  hold.length = 0;
  // The module still converts correctly.
  const q = Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }).toQuaternion({ scalarFirst: true });
  console.log(JSON.stringify({
    mode, cycles, rotationGrowth, perBatch, initial, start, half, end, afterGc, refillCount, afterRefill,
    ms: Date.now() - t0, check, q: Array.from(q),
  }));
})().catch((e) => {
  console.error(e && e.stack || String(e));
  process.exit(1);
});
`;

function runChild(mode) {
  const pkgPath = require.resolve('../../pkg');
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, ['--expose-gc', '-e', CHILD, pkgPath, mode, String(CYCLES)], {
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '', err = '';
    child.stdout.on('data', (d) => { out += d; });
    child.stderr.on('data', (d) => { err += d; });
    child.on('error', reject);
    child.on('close', (code, signal) => {
      if (code !== 0) {
        reject(new Error(`child (${mode}) exited with ${code ?? signal}: ${err || out}`));
        return;
      }
      try {
        resolve(JSON.parse(out.trim().split('\n').pop()));
      } catch (e) {
        reject(new Error(`child (${mode}) printed no result: ${out} ${err}`));
      }
    });
  });
}

const mib = (b) => `${(b / MiB).toFixed(2)} MiB`;

// Both children start at once and run in parallel.
const runs = { free: runChild('free'), finalizer: runChild('finalizer') };
// Either may fail; the tests below report it (no unhandled rejection here).
for (const p of Object.values(runs)) p.catch(() => {});

for (const [mode, label] of [
  ['free', 'calling free() on every object'],
  ['finalizer', 'never calling free() (FinalizationRegistry)'],
]) {
  test(`memory: ${CYCLES} create/convert/discard cycles ${label} keep wasm memory under ${mib(BOUND)}`, { timeout: 180_000 }, async (t) => {
    const r = await runs[mode];
    const line = `memory (${label}): ${r.cycles} cycles in ${(r.ms / 1000).toFixed(1)} s; wasm memory `
      + `${mib(r.initial)} initially, ${mib(r.start)} at start (after calibration), ${mib(r.half)} at half, ${mib(r.end)} at the end, ${mib(r.afterGc)} after gc(); `
      + `${r.refillCount} live Batch(4)s (${r.perBatch.toFixed(1)} bytes each) then took it to ${mib(r.afterRefill)}; 50,000 Rotations grew it by ${r.rotationGrowth} bytes`;
    t.diagnostic(line);
    assert.equal(r.rotationGrowth, 0, 'creating Rotations grew the wasm memory');
    assert.ok(r.end <= BOUND && r.afterGc <= BOUND, `wasm memory ${mib(Math.max(r.end, r.afterGc))} exceeds ${mib(BOUND)}`);
    if (mode === 'free') {
      assert.ok(r.end - r.start <= FREE_GROWTH_BOUND,
        `with free() the wasm memory grew by ${mib(r.end - r.start)} (at most ${mib(FREE_GROWTH_BOUND)}): something is not freed`);
    }
    const grown = r.afterRefill - r.afterGc;
    assert.ok(grown <= 0.03 * (r.afterGc - r.start) + MiB,
      `the memory of the discarded objects was not freed: ${r.refillCount} Batches filling 95% of the `
      + `${mib(r.afterGc - r.start)} the run added grew the memory by ${mib(grown)}`);
    assert.ok(Number.isFinite(r.check), 'the cycles computed finite numbers');
    const expected = [0.6532814824381883, -0.2705980500730985, 0.6532814824381883, 0.2705980500730985];
    assert.ok(r.q.every((x, i) => Math.abs(x - expected[i]) < 1e-15), `the module converts wrongly afterwards: ${r.q}`);
  });
}
