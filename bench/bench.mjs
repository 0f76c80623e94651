// rotkit benchmark: `npm run bench` (builds pkg/ first, then runs this).
//
// One Node process, the same seeded inputs for every contender, a checked
// warm-up, then several interleaved rounds; medians in Mops/s (million items
// per second), ratios of each rotkit variant to each peer, the goals of the
// spec, and round-trip accuracy, printed and written to bench/results.md.
// The numbers are information: nothing here fails because something is slow
// (the exit code is 1 only if a contender's output disagrees with rotkit's,
// i.e. the comparison itself would be meaningless, or a contender throws).
//
// Environment knobs (defaults in brackets): BENCH_N items [1e6],
// BENCH_ROUNDS timed rounds [11; 7 for contenders slower than 0.3 s a call],
// BENCH_OUT results file [bench/results.md].
import { createRequire } from 'node:module';
import { execSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';


import { check, fmtE, TOL } from './checks.mjs';
import { meanBenchmark } from './mean.mjs';
import { gimbalQuaternions, matricesOf, median, nearPiQuaternions, quatAngle, randomEuler, randomQuaternions } from './data.mjs';

const N = Number(process.env.BENCH_N ?? 1e6);
const ROUNDS = Math.max(7, Number(process.env.BENCH_ROUNDS ?? 11));
const SLOW_ROUNDS = 7;
const SLOW_CALL_MS = 300;
const N_GIMBAL = Math.min(100000, N);
const OUT = process.env.BENCH_OUT ?? fileURLToPath(new URL('./results.md', import.meta.url));
const started = performance.now();
const log = (s = '') => console.log(s);

let mod;
try {
  mod = await import('./contenders.mjs');
} catch (err) {
  console.error('bench: cannot load rotkit (pkg/), three or gl-matrix:', err);
  process.exit(1);
}
const { CONVERSIONS, contendersOf, factories, glOrder, glFromEuler, rotkit } = mod;
const { accuracy } = await import('./accuracy.mjs');

// ------------------------------------------------------------ environment ---

function git(cmd) {
  try {
    return execSync(`git ${cmd}`, { cwd: fileURLToPath(new URL('..', import.meta.url)), stdio: ['ignore', 'pipe', 'ignore'] })
      .toString().trim();
  } catch {
    return '';
  }
}
const env = {
  date: new Date().toISOString().replace(/\.\d+Z$/, 'Z'),
  node: process.version,
  v8: process.versions.v8,
  cpu: os.cpus()[0]?.model ?? 'unknown',
  cores: os.cpus().length,
  os: `${os.type()} ${os.release()} ${os.arch()}`,
  load0: os.loadavg().map((x) => x.toFixed(2)).join(' '),
  commit: git('rev-parse --short HEAD'),
  dirty: git('status --porcelain -- src Cargo.toml Cargo.lock') !== '',
  knobs: ['BENCH_N', 'BENCH_ROUNDS', 'BENCH_OUT'].filter((k) => process.env[k] !== undefined)
    .map((k) => `${k}=${process.env[k]}`).join(' '),
};
log(`rotkit benchmark — ${env.date}`);
log(`Node ${env.node} (V8 ${env.v8}), ${env.cpu}, ${env.cores} cores, ${env.os}, load ${env.load0}`);
log(`${N} items per conversion, ${ROUNDS} timed rounds (${SLOW_ROUNDS} for slow contenders)`);
log();

// ------------------------------------------- gl-matrix's Euler order strings ---
// gl-matrix 3.4.4: quat.fromEuler(out, x, y, z, order), degrees. Find which of
// its order strings is the rotation rotkit calls 'ZYX' (and, for the record,
// what each of them is in rotkit's notation).
const glOrders = {};
{
  const { Rotation } = rotkit;
  const seqs = [];
  for (const s of ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']) seqs.push(s, s.toLowerCase());
  const samples = [[0.3, -0.7, 1.1], [-2.5, 0.2, 0.9], [1.7, 1.2, -3.0], [0.05, -1.4, 2.2]];
  for (const order of ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx']) {
    glOrders[order] = [];
    for (const seq of seqs) {
      // gl's x, y, z angles are about x, y, z; give rotkit the same angle per axis.
      let worst = 0;
      for (const [ax, ay, az] of samples) {
        const g = glFromEuler(az, ay, ax, order); // (yaw=z, pitch=y, roll=x)
        const byAxis = { x: ax, y: ay, z: az };
        const angles = [...seq.toLowerCase()].map((a) => byAxis[a]);
        const r = Rotation.fromEuler(seq, angles);
        worst = Math.max(worst, quatAngle(g, 0, r.toQuaternion(), 0));
        r.free();
      }
      if (worst < 1e-12) glOrders[order].push(seq);
    }
    glOrders[order].sort((a, b) => (a === a.toUpperCase() ? 0 : 1) - (b === b.toUpperCase() ? 0 : 1));
  }
  const match = Object.keys(glOrders).filter((o) => glOrders[o].includes('ZYX'));
  if (match.length) glOrder.value = match[0];
  log(`gl-matrix quat.fromEuler orders in rotkit notation: ${Object.entries(glOrders)
    .map(([o, s]) => `'${o}' is ${s.map((x) => `'${x}'`).join(' ≡ ') || '?'}`).join(', ')}`);
  log(match.length ? `using gl-matrix order '${glOrder.value}' for rotkit 'ZYX'` : 'no gl-matrix order matches rotkit ZYX!');
  log();
}

// ------------------------------------------------------------------ data ---

const quats = randomQuaternions(N, 1);
const inputs = {
  q2e: quats,
  e2q: randomEuler(N, 2),
  q2m: quats,
  m2q: matricesOf(quats),
};

// ----------------------------------------------------------------- timing ---

function timeOnce(inst, n) {
  // Collect garbage first (node --expose-gc, as npm run bench runs it), so
  // that one contender's allocations are not charged to the next.
  globalThis.gc?.();
  const t0 = performance.now();
  inst.exec(n);
  return performance.now() - t0;
}

const results = {}; // conv -> [{ id, name, kind, n, times, mops, error, check }]
let failures = 0;

for (const conv of Object.keys(CONVERSIONS)) {
  const { title, opts } = CONVERSIONS[conv];
  log(`== ${title}`);
  const input = inputs[conv];
  const ref = rotkit.convert(input, opts);
  const rows = contendersOf(conv).map((c) => ({ ...c, n: Math.max(1, Math.round(N * (c.fewer ?? 1))), times: [] }));
  for (const c of rows) {
    try {
      c.inst = c.make(c.n);
      c.inst.load(input, c.n);
      const t = timeOnce(c.inst, c.n); // first call: checked, not counted
      const out = c.inst.result(c.n);
      if (out) {
        c.check = check(conv, out, ref, c.n);
        if (!c.check.ok) failures++;
      }
      const slow = t > SLOW_CALL_MS;
      for (let w = slow ? 1 : 2; w > 0; w--) timeOnce(c.inst, c.n);
      c.rounds = slow ? SLOW_ROUNDS : ROUNDS;
    } catch (err) {
      c.error = String(err && err.message ? err.message : err);
      failures++;
    }
  }
  // Interleaved rounds, starting at a different contender each round.
  const live = rows.filter((c) => !c.error);
  for (let r = 0; r < ROUNDS; r++) {
    for (let k = 0; k < live.length; k++) {
      const c = live[(k + r) % live.length];
      if (c.times.length >= c.rounds) continue;
      try {
        c.times.push(timeOnce(c.inst, c.n));
      } catch (err) {
        c.error = String(err && err.message ? err.message : err);
        failures++;
      }
    }
  }
  for (const c of rows) {
    try { c.inst?.free(); } catch { /* already gone */ }
    delete c.inst;
    if (c.times.length) {
      c.ms = median(c.times);
      c.mops = c.n / (c.ms * 1000);
      c.minMops = c.n / (Math.max(...c.times) * 1000);
      c.maxMops = c.n / (Math.min(...c.times) * 1000);
    }
    const status = c.error ? `ERROR ${c.error}` : c.check && !c.check.ok ? `CHECK FAILED: ${c.check.note}` : '';
    log(`  ${c.name.padEnd(40)} ${c.mops ? c.mops.toFixed(2).padStart(8) + ' Mops/s' : ''}${c.n !== N ? ` (${c.n} items a call)` : ''} ${status}`);
  }
  results[conv] = rows;
}

// From two vectors, per call: Rotation.fromUnitVectors against three.js's
// setFromUnitVectors into a reused Quaternion, on the same seeded unit
// vectors, interleaved rounds, medians in ns per call.
const twoVectors = {};
{
  const THREE = await import('three');
  const M = 200000;
  const seed = randomQuaternions(2 * M, 7); // 8·M numbers; their first 3 of each 4 as vectors
  const vs = new Float64Array(6 * M);
  for (let i = 0; i < 2 * M; i++) {
    const [x, y, z] = [seed[4 * i], seed[4 * i + 1], seed[4 * i + 2]];
    const n = Math.hypot(x, y, z);
    vs.set([x / n, y / n, z / n], 3 * i);
  }
  const a = [0, 0, 0], b = [0, 0, 0];
  let sink = 0;
  const ours = () => {
    for (let i = 0; i < M; i++) {
      const s = 6 * i;
      a[0] = vs[s]; a[1] = vs[s + 1]; a[2] = vs[s + 2]; b[0] = vs[s + 3]; b[1] = vs[s + 4]; b[2] = vs[s + 5];
      sink += rotkit.Rotation.fromUnitVectors(a, b).toQuaternion()[3];
    }
  };
  const q3 = new THREE.Quaternion(), va = new THREE.Vector3(), vb = new THREE.Vector3();
  const three = () => {
    for (let i = 0; i < M; i++) {
      const s = 6 * i;
      va.set(vs[s], vs[s + 1], vs[s + 2]); vb.set(vs[s + 3], vs[s + 4], vs[s + 5]);
      sink += q3.setFromUnitVectors(va, vb).w;
    }
  };
  const times = { ours: [], three: [] };
  ours(); three(); ours(); three();
  for (let r = 0; r < 9; r++) {
    for (const [k, f] of [['ours', ours], ['three', three]]) {
      globalThis.gc?.();
      const t0 = performance.now(); f(); times[k].push(performance.now() - t0);
    }
  }
  twoVectors.ours = (median(times.ours) * 1e6) / M;
  twoVectors.three = (median(times.three) * 1e6) / M;
  twoVectors.sink = sink;
}

// Random rotations, 1e6 at once: randomQuaternions against a plain-JS loop
// of the same formulas (Shoemake's method on Math.random), interleaved,
// medians in Mops/s.
const randomBench = {};
{
  const n = 1e6;
  const ours = () => rotkit.randomQuaternions(n, { seed: 1 });
  const plain = () => {
    const out = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) {
      const u1 = Math.random(), u2 = Math.random(), u3 = Math.random();
      const r1 = Math.sqrt(1 - u1), r2 = Math.sqrt(u1);
      const a = 2 * Math.PI * u2, b = 2 * Math.PI * u3;
      let x = r1 * Math.sin(a), y = r1 * Math.cos(a), z = r2 * Math.sin(b), w = r2 * Math.cos(b);
      if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
      out[4 * i] = x; out[4 * i + 1] = y; out[4 * i + 2] = z; out[4 * i + 3] = w;
    }
    return out;
  };
  const times = { ours: [], plain: [] };
  ours(); plain();
  for (let r = 0; r < 7; r++) {
    for (const [k, f] of [['ours', ours], ['plain', plain]]) {
      globalThis.gc?.();
      const t0 = performance.now(); f(); times[k].push(performance.now() - t0);
    }
  }
  randomBench.ours = n / median(times.ours) / 1e3;
  randomBench.plain = n / median(times.plain) / 1e3;
}

// Rotation sets (rotkit/toolkit's Rotations) against the batch calls they
// stand on, on the same 1e6 quaternions, interleaved, medians in Mops/s:
// the goal is that a set costs nothing over the batch API.
const sets = {};
{
  const toolkit = createRequire(import.meta.url)('../pkg/node/toolkit/rotkit.cjs');
  const q = toolkit.Rotations.fromQuaternions(quats).toQuaternions();
  const set = toolkit.Rotations.fromQuaternions(q);
  const other = toolkit.Rotations.random(N, { seed: 2 });
  const otherQ = other.toQuaternions();
  const angles = set.toEuler('ZYX').angles;
  const cases = {
    'toEuler(ZYX)': [() => set.toEuler('ZYX'), () => rotkit.convert(q, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: new Uint8Array(N) })],
    'fromEuler(ZYX)': [() => toolkit.Rotations.fromEuler('ZYX', angles), () => rotkit.convert(angles, { from: 'euler', seq: 'ZYX', to: 'quaternion' })],
    multiply: [() => set.multiply(other), () => rotkit.composeRotations(q, otherQ)],
  };
  for (const [name, [ours, batch]] of Object.entries(cases)) {
    const times = { ours: [], batch: [] };
    ours(); batch();
    for (let r = 0; r < 7; r++) {
      for (const [k, f] of [['ours', ours], ['batch', batch]]) {
        globalThis.gc?.();
        const t0 = performance.now(); f(); times[k].push(performance.now() - t0);
      }
    }
    sets[name] = { ours: N / median(times.ours) / 1e3, batch: N / median(times.batch) / 1e3 };
  }
}
// The mean of 1e6 rotations (rotkit/toolkit): mean() against a plain-JS
// loop of the same formula (bench/mean.mjs), interleaved, medians in Mops/s.
const meanBench = meanBenchmark(createRequire(import.meta.url)('../pkg/node/toolkit/rotkit.cjs'), 1e6, 9);

// Per-call overheads, for the "where the time goes" notes.
const overhead = {};
{
  const { Batch } = rotkit;
  const b = new Batch(1, CONVERSIONS.q2e.opts);
  const M = 1e6;
  const loopRun0 = () => { for (let i = 0; i < M; i++) b.run(0); };
  const loopRun1 = () => { for (let i = 0; i < M; i++) b.run(1); };
  const loopRunOne = () => { for (let i = 0; i < M; i++) b.runOne(); };
  let sink = 0;
  const loopGetter = () => { for (let i = 0; i < M; i++) sink += b.input.length; };
  const loopCapacity = () => { for (let i = 0; i < M; i++) sink += b.capacity; };
  const measure = (f) => {
    f(); f();
    const ts = [];
    for (let r = 0; r < 7; r++) { const t0 = performance.now(); f(); ts.push(performance.now() - t0); }
    return (median(ts) * 1e6) / M; // ns per call
  };
  try {
    b.input.set([0, 0, 0, 1]);
    overhead.run0 = measure(loopRun0);
    overhead.run1 = measure(loopRun1);
    overhead.runOne = measure(loopRunOne);
    overhead.getter = measure(loopGetter);
    overhead.capacity = measure(loopCapacity);
  } catch (err) {
    overhead.error = String(err);
  }
  b.free();
  // The batch pipeline's frame without a real conversion: quaternion →
  // quaternion (decode checks, normalize, canonical sign, store), against a
  // plain-JS normalize loop over the same data.
  try {
    const bq = new Batch(N, { from: 'quaternion', to: 'quaternion' });
    bq.input.set(quats);
    const dst = new Float64Array(4 * N);
    const plainNormalize = () => {
      for (let i = 0; i < N; i++) {
        const o = 4 * i;
        const x = quats[o], y = quats[o + 1], z = quats[o + 2], w = quats[o + 3];
        const k = (w < 0 ? -1 : 1) / Math.sqrt(x * x + y * y + z * z + w * w);
        dst[o] = x * k; dst[o + 1] = y * k; dst[o + 2] = z * k; dst[o + 3] = w * k;
      }
    };
    const perItem = (f) => {
      f(); f();
      const ts = [];
      for (let r = 0; r < 7; r++) { const t0 = performance.now(); f(); ts.push(performance.now() - t0); }
      return (median(ts) * 1e6) / N;
    };
    overhead.q2qBatch = perItem(() => bq.run(N));
    overhead.q2qPlain = perItem(plainNormalize);
    bq.free();
    // Matrix → quaternion on float32 data (motion capture, IMU logs): the
    // same matrices rounded to float32, about 1e-7 from orthonormal, which
    // rotkit projects to the nearest rotation first; three.js on the same.
    // Rounds interleaved, as in the main tables.
    const m32 = Float64Array.from(Float32Array.from(inputs.m2q));
    const bm = new Batch(N, { from: 'matrix', to: 'quaternion' });
    bm.input.set(m32);
    const t3 = factories.three('m2q')(N);
    t3.load(m32);
    const [tb, tt] = [[], []];
    for (let r = -2; r < ROUNDS; r++) {
      for (const [f, ts] of [[() => bm.run(N), tb], [() => t3.exec(N), tt]]) {
        const t0 = performance.now();
        f();
        if (r >= 0) ts.push(performance.now() - t0);
      }
    }
    overhead.m32Batch = (median(tb) * 1e6) / N;
    overhead.m32Three = (median(tt) * 1e6) / N;
    bm.free();
    t3.free();
  } catch (err) {
    overhead.error = String(err);
  }
  if (sink < 0) log(sink);
}

// --------------------------------------------------------------- accuracy ---

log();
log('== accuracy');
const gimbal = gimbalQuaternions(N_GIMBAL, 3);
const nearPi = nearPiQuaternions(N_GIMBAL, 4);
const acc = accuracy({
  random: quats, randomM: inputs.m2q,
  gimbal, gimbalM: matricesOf(gimbal.q),
  nearPi, nearPiM: matricesOf(nearPi),
}, log);
for (const r of [...acc.roundTrip, ...acc.fromMatrix]) if (r.error) failures++;

env.load1 = os.loadavg().map((x) => x.toFixed(2)).join(' ');
env.seconds = ((performance.now() - started) / 1000).toFixed(0);

// ----------------------------------------------------------------- report ---

const find = (conv, id) => results[conv]?.find((c) => c.id === id);
const mops = (conv, id) => find(conv, id)?.mops;
const ratio = (a, b) => (a && b ? a / b : undefined);
const fx = (x, d = 2) => (x === undefined || Number.isNaN(x) ? '—' : x.toFixed(d));
const fr = (x) => (x === undefined ? '—' : `${x.toFixed(2)}×`);
const nsPer = (m) => (m ? 1e3 / m : undefined);

const convIds = Object.keys(CONVERSIONS);
// Rows in contendersOf's order (the Euler → quaternion list has every contender).
const rowIds = [];
for (const conv of ['e2q', ...convIds]) for (const c of results[conv] ?? []) if (!rowIds.some((r) => r.id === c.id)) rowIds.push(c);

function mdTable(head, rows, align) {
  const a = align ?? head.map((_, i) => (i === 0 ? ':--' : '--:'));
  return [`| ${head.join(' | ')} |`, `| ${a.join(' | ')} |`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
}

function textTable(head, rows) {
  const w = head.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (r) => r.map((c, i) => (i === 0 ? String(c).padEnd(w[i]) : String(c).padStart(w[i]))).join('  ');
  return [line(head), w.map((x) => '-'.repeat(x)).join('  '), ...rows.map(line)].join('\n');
}

const cellName = (c) => c.name.replace(/^ {2}└ /, '↳ ');
const throughputHead = ['contender', ...convIds.map((k) => CONVERSIONS[k].title)];
const throughputRows = rowIds.map((c) => [
  cellName(c) + (c.fewer ? ` (${Math.round(N * c.fewer)} items a call)` : ''),
  ...convIds.map((conv) => {
    const x = find(conv, c.id);
    if (!x) return '—';
    if (x.error) return 'error';
    return fx(x.mops) + (x.check && !x.check.ok ? ' ✗' : '');
  }),
]);
const spreadRows = rowIds.map((c) => [
  cellName(c),
  ...convIds.map((conv) => {
    const x = find(conv, c.id);
    return x && x.times.length ? `${fx(x.minMops)}–${fx(x.maxMops)} (${x.times.length})` : '—';
  }),
]);

const rotkitIds = ['batch', 'convert', 'convertAlloc', 'single', 'objects'];
const peerIds = [['three', 'three.js'], ['gl', 'gl-matrix'], ['plain', 'plain JS']];
const ratioRows = [];
for (const conv of convIds) {
  for (const id of rotkitIds) {
    const c = find(conv, id);
    if (!c) continue;
    ratioRows.push([CONVERSIONS[conv].title, cellName(c), ...peerIds.map(([p]) => fr(ratio(c.mops, mops(conv, p))))]);
  }
}

const ROUND_TRIP_TOL = 4e-15;
const rtBatch = acc.roundTrip[0], rtCore = acc.roundTrip[1];
const goals = [
  ['batch quaternion → Euler ≥ 2× plain JS', ratio(mops('q2e', 'batch'), mops('q2e', 'plain')), 2, ratio(mops('q2e', 'convert'), mops('q2e', 'plain'))],
  ['batch Euler → quaternion ≥ 2× plain JS', ratio(mops('e2q', 'batch'), mops('e2q', 'plain')), 2, ratio(mops('e2q', 'convert'), mops('e2q', 'plain'))],
  ['batch quaternion → matrix ≥ 1.5× three.js', ratio(mops('q2m', 'batch'), mops('q2m', 'three')), 1.5, ratio(mops('q2m', 'convert'), mops('q2m', 'three'))],
  ['batch matrix → quaternion ≥ 1.5× three.js', ratio(mops('m2q', 'batch'), mops('m2q', 'three')), 1.5, ratio(mops('m2q', 'convert'), mops('m2q', 'three'))],
  ['single-call quaternion → Euler ≥ 1× three.js (the faster of Rotation objects and Batch(1).runOne)', ratio(Math.max(mops('q2e', 'single') ?? 0, mops('q2e', 'objects') ?? 0) || undefined, mops('q2e', 'three')), 1, undefined],
].map(([goal, r, need, conv]) => [goal, fr(r), conv === undefined ? '—' : fr(conv), r === undefined ? '?' : r >= need ? 'met' : 'not met']);
// Issue #10: the paths users write — a new Rotation per item, and convert()
// returning a new array — against the peers' reused-object paths.
const userGoals = [
  ['Rotation per item: fromQuaternion(q).toEuler(ZYX) ≥ 1× three.js', ratio(mops('q2e', 'objects'), mops('q2e', 'three')), 1],
  ['Rotation per item: fromEuler(ZYX, e).toQuaternion() ≥ 1× three.js', ratio(mops('e2q', 'objects'), mops('e2q', 'three')), 1],
  ['Rotation per item: fromQuaternion(q).toMatrix(out) ≥ 0.5× three.js', ratio(mops('q2m', 'objects'), mops('q2m', 'three')), 0.5],
  ['Rotation per item: fromMatrix(m).toQuaternion() ≥ 0.5× three.js', ratio(mops('m2q', 'objects'), mops('m2q', 'three')), 0.5],
  ['convert() new array: quaternion → ZYX ≥ 2× plain JS', ratio(mops('q2e', 'convertAlloc'), mops('q2e', 'plain')), 2],
  ['convert() new array: ZYX → quaternion ≥ 2× plain JS', ratio(mops('e2q', 'convertAlloc'), mops('e2q', 'plain')), 2],
  ['convert() new array: quaternion → matrix ≥ 1× three.js', ratio(mops('q2m', 'convertAlloc'), mops('q2m', 'three')), 1, 'q2m'],
].map(([goal, r, need, bound]) => [
  // Where the new array alone is slower than the peer, the goal is out of
  // reach of any kernel: say so with the measured allocation cost.
  bound && ratio(mops(bound, 'alloc'), mops(bound, 'three')) < need
    ? `${goal} (allocating the ${N}-item result alone: ${fx(mops(bound, 'alloc'), 1)} Mops/s, ${fr(ratio(mops(bound, 'alloc'), mops(bound, 'three')))})`
    : goal,
  fr(r), '—', r === undefined ? '?' : r >= need ? 'met' : 'not met']);
goals.push(...userGoals);
// Issue #11: from two vectors, per call (ns per call: lower is faster).
goals.push([
  'randomQuaternions(1e6) ≥ 2× a plain-JS loop of the same formulas',
  `${fr(randomBench.ours / randomBench.plain)} (${fx(randomBench.ours, 1)} vs ${fx(randomBench.plain, 1)} Mops/s)`,
  '—',
  randomBench.ours / randomBench.plain >= 2 ? 'met' : 'not met',
]);
for (const [name, r] of Object.entries(sets)) {
  goals.push([
    `Rotations.${name} ≥ 1× the batch call it stands on (no slower; noise ±5%)`,
    `${fr(r.ours / r.batch)} (${fx(r.ours, 1)} vs ${fx(r.batch, 1)} Mops/s)`,
    '—',
    r.ours / r.batch >= 0.95 ? 'met' : 'not met',
  ]);
}
goals.push([
  'mean of 1e6 rotations ≥ 2× a plain-JS loop of the same formula (10 sums, 4×4 Jacobi)',
  `${fr(meanBench.ours / meanBench.plain)} (${fx(meanBench.ours, 1)} vs ${fx(meanBench.plain, 1)} Mops/s; Rotations.mean ${fr(meanBench.set / meanBench.plain)}; results ${fmtE(meanBench.angle)} rad apart; bounds: copying the quaternions alone, as into wasm memory, ${fx(meanBench.copy, 1)} Mops/s, ${fr(meanBench.copy / meanBench.plain)} the plain loop's speed; reading each number once ${fx(meanBench.read, 1)})`,
  '—',
  meanBench.ours / meanBench.plain >= 2 ? 'met' : 'not met',
]);
goals.push([
  'Rotation.fromUnitVectors per call ≥ 1× three.js setFromUnitVectors',
  `${fr(twoVectors.three / twoVectors.ours)} (${fx(twoVectors.ours, 1)} vs ${fx(twoVectors.three, 1)} ns)`,
  '—',
  twoVectors.three / twoVectors.ours >= 1 ? 'met' : 'not met',
]);
{
  const outsideMax = Math.max(rtBatch.random?.max ?? NaN, rtBatch.outside?.max ?? NaN);
  const coreMax = Math.max(rtCore.random?.max ?? NaN, rtCore.outside?.max ?? NaN);
  goals.push([
    `round trip q → ZYX → q ≤ ${ROUND_TRIP_TOL} rad outside the lock band (batch kernels)`,
    `max ${fmtE(outsideMax)} rad (core ${fmtE(coreMax)})`,
    '—',
    Number.isNaN(outsideMax) ? '?' : outsideMax <= ROUND_TRIP_TOL ? 'met' : 'not met',
  ]);
}

const accHead = ['contender', 'random: max', 'random: p99.9', 'near lock, outside band: max', 'p99.9', 'in lock band: max', 'p99.9'];
const accRows = acc.roundTrip.map((r) => r.error ? [r.name, 'error: ' + r.error, '', '', '', '', ''] : [
  r.name + (r.random.n !== acc.nr ? ` (random: ${r.random.n})` : ''),
  fmtE(r.random.max), fmtE(r.random.p999), fmtE(r.outside.max), fmtE(r.outside.p999), fmtE(r.band.max), fmtE(r.band.p999),
]);
const mHead = ['contender', 'random: max', 'random: p99.9', 'near lock: max', 'p99.9', 'angle within 1e-6 of π: max', 'p99.9'];
const mRows = acc.fromMatrix.map((r) => r.error ? [r.name, 'error: ' + r.error, '', '', '', '', ''] : [
  r.name + (r.random.n !== acc.nr ? ` (random: ${r.random.n})` : ''),
  fmtE(r.random.max), fmtE(r.random.p999), fmtE(r.gimbal.max), fmtE(r.gimbal.p999), fmtE(r.nearPi.max), fmtE(r.nearPi.p999),
]);

// Where the time goes, per item, from the medians.
const where = [];
for (const conv of convIds) {
  const b = nsPer(mops(conv, 'batch')), cv = nsPer(mops(conv, 'convert')), ca = nsPer(mops(conv, 'convertAlloc'));
  const s = nsPer(mops(conv, 'single')), o = nsPer(mops(conv, 'objects'));
  const fill = nsPer(mops(conv, 'fill')), read = nsPer(mops(conv, 'read')), alloc = nsPer(mops(conv, 'alloc'));
  where.push([
    CONVERSIONS[conv].title, fx(b, 1), fx(fill, 1), fx(read, 1),
    fx(cv !== undefined && b !== undefined ? cv - b : undefined, 1),
    fx(ca !== undefined && b !== undefined ? ca - b : undefined, 1), fx(alloc, 1),
    fx(s !== undefined && b !== undefined ? s - b : undefined, 1),
    fx(o, 0),
  ]);
}
const whereHead = ['conversion', 'kernel (Batch.run)', 'fill view', 'read view', 'convert(out) − kernel', 'convert() − kernel', 'new result array alone', 'single-call − kernel', 'Rotation objects'];

const checkRows = [];
for (const conv of convIds) {
  for (const c of results[conv]) {
    if (c.kind === 'aux') continue;
    checkRows.push([CONVERSIONS[conv].title, cellName(c),
      c.error ? `error: ${c.error}` : c.check ? (c.check.ok ? 'ok' : '**FAILED**') : '—', c.check ? c.check.note : '']);
  }
}

const cmd = 'npm run bench';
let benchScript = 'node bench/bench.mjs';
try {
  benchScript = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')).scripts.bench ?? benchScript;
} catch { /* keep the default */ }
const md = `# rotkit benchmark results

Written by \`${cmd}\` (\`${benchScript}\`)${env.knobs ? ` with ${env.knobs}` : ''}.

- Date: ${env.date}
- Node ${env.node} (V8 ${env.v8}), ${env.os}
- Machine: ${env.cpu}, ${env.cores} cores; load average ${env.load0} at the start, ${env.load1} at the end (1, 5, 15 min)
- rotkit: git ${env.commit || '?'}${env.dirty ? ' with uncommitted changes in src/' : ''}, pkg/ built by the same command
- ${N} items per conversion, the same seeded inputs for every contender; each contender's first call is checked against rotkit's output, then warm-up calls, then ${ROUNDS} timed rounds interleaved across contenders (${SLOW_ROUNDS} for contenders slower than ${SLOW_CALL_MS} ms a call), ${globalThis.gc ? 'garbage collected before each timed call' : 'without --expose-gc, so garbage is not collected between timed calls'}; medians. Whole run: ${env.seconds} s.

Mops/s = million items per second (higher is better). One process, one thread, on a noisy 2-core machine: differences under ~10% are noise.

## Throughput (Mops/s, median)

${mdTable(throughputHead, throughputRows)}

What each row times:
- **Batch.run (zero-copy)**: \`batch.run(n)\` only, over a \`Batch(n)\` whose \`input\` view was filled once beforehand; outputs stay in wasm memory.
- **↳ fill** / **↳ read**: \`batch.input.set(data)\` and \`out.set(batch.output)\` alone (what a caller pays to get data into and out of the views).
- **↳ result allocation**: \`new Float64Array(n·k).fill(x)\` alone, what any function returning a new array of the results pays before computing anything. It depends on the size: V8 takes large buffers from the system allocator, and glibc maps one above its largest mmap threshold (32 MiB; the ${N} matrices here are ${fx((N * 72) / 1e6, 1)} MB) afresh each time, page faults included, while smaller ones reuse freed memory.
- **convert(…, { out })**: \`convert(data, { …, out })\` into a preallocated Float64Array, copies included; **convert(…) new array** lets it allocate the result.
- **single-call**: a JS loop over the items, each written into a capacity-1 Batch's \`input\` view, \`runOne()\`, and read back from \`output\` (views taken once per loop).
- **Rotation objects**: \`Rotation.fromQuaternion/fromEuler/fromMatrix(t)\` then \`toEuler('ZYX')/toQuaternion()/toMatrix(m9)\` per item (two calls into wasm and a JS object per item; \`toMatrix\` fills a reused Float64Array(9), since V8 allocates a new one off its heap at about 0.7 µs).
- **three.js**: one reused \`Quaternion\`, \`Euler\` (order 'ZYX', angles (roll, pitch, yaw)) and \`Matrix4\`; \`Euler.setFromQuaternion\`, \`Quaternion.setFromEuler\`, \`Matrix4.makeRotationFromQuaternion\` (9 of its 16 column-major elements read out), \`Quaternion.setFromRotationMatrix\` (the 3×3 written straight into \`elements\`); data read from and written to Float64Arrays.
- **gl-matrix**: reused Float64Array(4)/(9) scratch (its own \`create()\` gives Float32Array); \`quat.fromEuler(q, roll°, pitch°, yaw°, '${glOrder.value}')\` (it takes degrees: radians × 180/π inline), \`mat3.fromQuat\`, \`quat.fromMat3\` (column-major, transposed in and out). It has no quaternion → Euler.
- **plain JS**: a Float64Array loop of the textbook formula: atan2 / clamped asin / atan2; the half-angle product; the standard unit-quaternion matrix; the trace / largest-diagonal branch formula.

Spread over the timed rounds (slowest–fastest round, Mops/s, and the number of rounds):

${mdTable(['contender', ...convIds.map((k) => CONVERSIONS[k].title)], spreadRows)}

## Ratios: each rotkit variant ÷ each peer (medians, same run)

${mdTable(['conversion', 'rotkit variant', '÷ three.js', '÷ gl-matrix', '÷ plain JS'], ratioRows, [':--', ':--', '--:', '--:', '--:'])}

## Goals of the spec (issue 4), in this run

${mdTable(['goal', 'zero-copy Batch', 'convert({ out })', 'verdict'], goals, [':--', '--:', '--:', ':--'])}

## Where the time goes (ns per item, from the medians)

${mdTable(whereHead, where)}

Per-call costs of a capacity-1 quaternion → ZYX Batch (JS loop of 1e6 calls, median of 7): the \`capacity\` getter (a bare JS → wasm call) ${fx(overhead.capacity, 1)} ns, \`run(0)\` ${fx(overhead.run0, 1)} ns, \`run(1)\` ${fx(overhead.run1, 1)} ns, \`runOne()\` ${fx(overhead.runOne, 1)} ns, the \`input\` getter (creates a view) ${fx(overhead.getter, 1)} ns. The batch pipeline with no conversion in it, a quaternion → quaternion \`Batch.run\` (checks, normalization, canonical sign): ${fx(overhead.q2qBatch, 1)} ns per item, against ${fx(overhead.q2qPlain, 1)} ns for a plain-JS normalize loop. Matrix → quaternion on the same matrices rounded to float32 (about 1e-7 from orthonormal, projected to the nearest rotation first; ${ROUNDS} interleaved rounds, medians): rotkit \`Batch.run\` ${fx(1e3 / overhead.m32Batch, 2)} Mops/s, three.js ${fx(1e3 / overhead.m32Three, 2)} Mops/s.${overhead.error ? ` (Diagnostics error: ${overhead.error})` : ''}

## Accuracy (same run)

Errors are rotation angles in radians, 2·atan2(|vec(q1⁻¹ q2)|, |w|), between the input quaternion and what comes back.

**quaternion → ZYX Euler → quaternion**, each contender with its own two conversions: on ${acc.nr} random unit quaternions, and on ${acc.ng} quaternions whose ZYX pitch is ±(π/2 − d), d = 10^−U(6, 12) rad (within 1e-6 rad of gimbal lock, random sign, yaw and roll uniform). That set is split by rotkit's own lock flag: ${acc.inBand} items are in its lock band (within 1e-7 rad, where it sets the third angle to 0 by design: error there up to about 2e-7), ${acc.ng - acc.inBand} are outside. gl-matrix has no quaternion → Euler.

${mdTable(accHead, accRows)}

Why the peers differ near the lock: three.js 0.187 treats |sin(pitch)| ≥ 0.9999999 (within about 4.5e-4 rad of ±90°) as locked and sets roll to 0 there, so its round trip near the lock errs by about the distance to the lock, up to that threshold. The textbook formula has no lock branch: its pitch comes from asin of a number near ±1, and yaw and roll from atan2 of two numbers that both shrink with the distance d to the lock, so the error grows like ε/d as d shrinks.

**matrix → quaternion**, against the exact quaternion each matrix was built from (textbook formula, so the matrices carry their own rounding): the same random set, the near-lock set, and ${N_GIMBAL} rotations by π − d, d = 10^−U(6, 12) (trace near −1).

${mdTable(mHead, mRows)}

## Correctness check before timing

Each contender's first call is compared with rotkit's \`convert\` output on the same inputs after convention mapping (tolerance ${TOL}; quaternions up to sign; Euler angles modulo 2π, and where cos(pitch) ≤ 1e-3, where the angles are ill-conditioned, as rotations within 1e-3 rad, which catches a wrong mapping but not lock handling).

${mdTable(['conversion', 'contender', 'result', 'detail'], checkRows, [':--', ':--', ':--', ':--'])}

gl-matrix 3.4.4 \`quat.fromEuler(out, x, y, z, order)\` order strings, identified numerically against rotkit's sequences (uppercase intrinsic, lowercase extrinsic; each Tait–Bryan rotation has one name of each kind): ${Object.entries(glOrders).map(([o, s]) => `'${o}' is rotkit ${s.map((x) => `'${x}'`).join(' ≡ ') || 'nothing'}`).join('; ')}. The benchmark uses '${glOrder.value}' for rotkit 'ZYX'.
`;


writeFileSync(OUT, md);

log();
log(textTable(throughputHead.map((h, i) => (i === 0 ? 'Mops/s (median)' : h)), throughputRows));
log();
log(textTable(['conversion', 'rotkit variant', '÷ three.js', '÷ gl-matrix', '÷ plain JS'], ratioRows));
log();
log(textTable(['goal', 'zero-copy Batch', 'convert({ out })', 'verdict'], goals));
log();
log(textTable(whereHead, where));
log(`capacity-1 Batch per call: capacity getter ${fx(overhead.capacity, 1)} ns, run(0) ${fx(overhead.run0, 1)} ns, run(1) ${fx(overhead.run1, 1)} ns, runOne() ${fx(overhead.runOne, 1)} ns, input getter ${fx(overhead.getter, 1)} ns`);
log(`quaternion → quaternion Batch.run ${fx(overhead.q2qBatch, 1)} ns/item; plain-JS normalize ${fx(overhead.q2qPlain, 1)} ns/item`);
log(`float32-rounded matrices → quaternion: rotkit Batch.run ${fx(1e3 / overhead.m32Batch, 2)} Mops/s, three.js ${fx(1e3 / overhead.m32Three, 2)} Mops/s`);
log();
log('round trip q → ZYX → q (rad)');
log(textTable(accHead, accRows));
log();
log('matrix → quaternion (rad)');
log(textTable(mHead, mRows));
log();
log(`wrote ${OUT} (${env.seconds} s)`);
if (failures) {
  log(`${failures} contender(s) failed the correctness check or threw: see the tables`);
  process.exitCode = 1;
}
