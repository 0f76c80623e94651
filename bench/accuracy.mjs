// Accuracy in the same run: round-trip errors as rotation angles
// (2·atan2(|vec(q1⁻¹ q2)|, |w|), never acos).
import { factories, rotkit } from './contenders.mjs';
import { quatAngle, stats } from './data.mjs';

const { convert } = rotkit;

/** Runs contender factory `make` over the first n items of input and returns its output. */
function runOver(make, input, n) {
  const c = make(n);
  try {
    c.load(input, n);
    c.exec(n);
    return c.result(n);
  } finally {
    c.free();
  }
}

/** Per-item errors between the quaternions a and b. */
function errors(a, b, n) {
  const e = new Float64Array(n);
  for (let i = 0; i < n; i++) e[i] = quatAngle(a, 4 * i, b, 4 * i);
  return e;
}

function select(e, mask, want) {
  const out = [];
  for (let i = 0; i < e.length; i++) if (mask[i] === want) out.push(e[i]);
  return out;
}

/** quaternion → ZYX Euler → quaternion, per contender. */
export const ROUND_TRIP = [
  { name: 'rotkit Batch (SIMD kernels)', q2e: factories.rkBatch('q2e'), e2q: factories.rkBatch('e2q') },
  { name: 'rotkit Rotation (single-rotation core)', q2e: factories.rkObjects('q2e'), e2q: factories.rkObjects('e2q') },
  { name: 'three.js', q2e: factories.three('q2e'), e2q: factories.three('e2q') },
  { name: 'plain JS textbook', q2e: factories.plain('q2e'), e2q: factories.plain('e2q') },
];

export const FROM_MATRIX = [
  { name: 'rotkit Batch', m2q: factories.rkBatch('m2q') },
  { name: 'rotkit Rotation (single-rotation core)', m2q: factories.rkObjects('m2q') },
  { name: 'three.js', m2q: factories.three('m2q') },
  { name: 'gl-matrix', m2q: factories.gl('m2q') },
  { name: 'plain JS textbook', m2q: factories.plain('m2q') },
];

/**
 * sets: { random: q (1e6), gimbal: { q, dist } (1e5), nearPi: q }, matrices
 * of each built from them. Returns rows for the report.
 */
export function accuracy(sets, log) {
  const nr = sets.random.length / 4, ng = sets.gimbal.q.length / 4;
  // rotkit's own lock flag splits the gimbal set into the band (third angle
  // set to 0 by design) and the rest.
  const flags = new Uint8Array(ng);
  convert(sets.gimbal.q, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: flags });
  const inBand = flags.reduce((a, b) => a + b, 0);

  const roundTrip = [];
  for (const c of ROUND_TRIP) {
    const row = { name: c.name };
    try {
      const n = Math.min(nr, c.maxN ?? Infinity);
      const e = runOver(c.q2e, sets.random, n);
      const back = runOver(c.e2q, e, n);
      row.random = stats(errors(sets.random, back, n));
      const eg = runOver(c.q2e, sets.gimbal.q, ng);
      const backg = runOver(c.e2q, eg, ng);
      const errg = errors(sets.gimbal.q, backg, ng);
      row.gimbal = stats(errg);
      row.band = stats(select(errg, flags, 1));
      row.outside = stats(select(errg, flags, 0));
    } catch (err) {
      row.error = String(err && err.message ? err.message : err);
    }
    log(`  round trip: ${c.name}${row.error ? ' ERROR ' + row.error : ''}`);
    roundTrip.push(row);
  }

  const fromMatrix = [];
  for (const c of FROM_MATRIX) {
    const row = { name: c.name };
    try {
      const n = Math.min(nr, c.maxN ?? Infinity);
      const q = runOver(c.m2q, sets.randomM, n);
      row.random = stats(errors(sets.random, q, n));
      row.gimbal = stats(errors(sets.gimbal.q, runOver(c.m2q, sets.gimbalM, ng), ng));
      const np = sets.nearPi.length / 4;
      row.nearPi = stats(errors(sets.nearPi, runOver(c.m2q, sets.nearPiM, np), np));
    } catch (err) {
      row.error = String(err && err.message ? err.message : err);
    }
    log(`  matrix → quaternion: ${c.name}${row.error ? ' ERROR ' + row.error : ''}`);
    fromMatrix.push(row);
  }
  return { roundTrip, fromMatrix, inBand, ng, nr };
}
