// One-time correctness check of a contender's output against rotkit's, after
// convention mapping, so that a wrong mapping cannot produce meaningless
// timings. Quaternions are compared up to sign (q and −q are one rotation).
import { angleDiff, quatAngle, zyxQuaternion } from './data.mjs';

export const TOL = 1e-12;
/** Below this cos(pitch), ZYX angles are ill-conditioned: compare rotations instead. */
const ILL = 1e-3;
/** Rotation tolerance for those: catches a wrong mapping (errors of order 1), not lock handling. */
const ILL_TOL = 1e-3;

/**
 * { ok, maxDiff, bad, note }: maxDiff is the largest difference seen on
 * well-conditioned items, bad the number of items outside tolerance.
 */
export function check(conv, got, ref, n) {
  const so = { q2e: 3, e2q: 4, q2m: 9, m2q: 4 }[conv];
  if (!got || got.length < n * so) return { ok: false, maxDiff: NaN, bad: n, note: `output too short (${got ? got.length : 'none'})` };
  let maxDiff = 0, bad = 0, firstBad = -1, ill = 0, illMax = 0;
  const flag = (i, d) => {
    if (!(d <= TOL)) { bad++; if (firstBad < 0) firstBad = i; }
    if (d > maxDiff || Number.isNaN(d)) maxDiff = Number.isNaN(d) ? NaN : Math.max(maxDiff, d);
  };
  const qa = new Float64Array(4), qb = new Float64Array(4);
  for (let i = 0; i < n; i++) {
    if (conv === 'q2e') {
      const o = 3 * i;
      if (Math.cos(ref[o + 1]) > ILL) {
        flag(i, Math.max(Math.abs(angleDiff(got[o], ref[o])), Math.abs(angleDiff(got[o + 1], ref[o + 1])),
          Math.abs(angleDiff(got[o + 2], ref[o + 2]))));
      } else {
        ill++;
        zyxQuaternion(got[o], got[o + 1], got[o + 2], qa, 0);
        zyxQuaternion(ref[o], ref[o + 1], ref[o + 2], qb, 0);
        const d = quatAngle(qa, 0, qb, 0);
        illMax = Math.max(illMax, d);
        if (!(d <= ILL_TOL)) { bad++; if (firstBad < 0) firstBad = i; }
      }
    } else if (conv === 'q2m') {
      let d = 0;
      for (let k = 0; k < 9; k++) d = Math.max(d, Math.abs(got[9 * i + k] - ref[9 * i + k]));
      if (Number.isNaN(got[9 * i])) d = NaN;
      flag(i, d);
    } else {
      let plus = 0, minus = 0;
      for (let k = 0; k < 4; k++) {
        const a = got[4 * i + k], b = ref[4 * i + k];
        plus = Math.max(plus, Math.abs(a - b));
        minus = Math.max(minus, Math.abs(a + b));
      }
      flag(i, Number.isNaN(got[4 * i]) ? NaN : Math.min(plus, minus));
    }
  }
  let note = `max abs. difference ${fmtE(maxDiff)} on ${n - ill} items`;
  if (ill) note += `; ${ill} items with cos(pitch) ≤ ${ILL} compared as rotations: max ${fmtE(illMax)} rad`;
  if (bad) note += `; ${bad} items out of tolerance (first: item ${firstBad})`;
  return { ok: bad === 0, maxDiff, bad, note };
}

export function fmtE(x) {
  if (Number.isNaN(x)) return 'NaN';
  if (x === 0) return '0';
  if (!Number.isFinite(x)) return String(x);
  return x.toExponential(1);
}
