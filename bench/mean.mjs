// The mean of 1e6 rotations: rotkit/toolkit's `mean` (one copy into wasm
// memory, one raw call) against a plain-JS loop of the same formula, as a
// user would write it: the 10 distinct sums of Σ qqᵀ, then the top
// eigenvector of that 4×4 by cyclic Jacobi. Interleaved rounds, medians.
// Used by bench.mjs; `node --expose-gc bench/mean.mjs` runs it alone.
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { median, randomQuaternions } from './data.mjs';

const require = createRequire(import.meta.url);

/** The plain-JS mean of the n unit quaternions [x, y, z, w] of q: [x, y, z, w], w ≥ 0. */
export function plainMean(q) {
  let xx = 0, xy = 0, xz = 0, xw = 0, yy = 0, yz = 0, yw = 0, zz = 0, zw = 0, ww = 0;
  for (let i = 0; i < q.length; i += 4) {
    const x = q[i], y = q[i + 1], z = q[i + 2], w = q[i + 3];
    xx += x * x; xy += x * y; xz += x * z; xw += x * w;
    yy += y * y; yz += y * z; yw += y * w;
    zz += z * z; zw += z * w;
    ww += w * w;
  }
  const a = [[xx, xy, xz, xw], [xy, yy, yz, yw], [xz, yz, zz, zw], [xw, yw, zw, ww]];
  const v = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0;
    for (let i = 0; i < 4; i++) for (let j = i + 1; j < 4; j++) off += a[i][j] * a[i][j];
    if (off < 1e-300) break;
    for (let p = 0; p < 3; p++) {
      for (let r = p + 1; r < 4; r++) {
        if (a[p][r] === 0) continue;
        const theta = (a[r][r] - a[p][p]) / (2 * a[p][r]);
        const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1), s = t * c;
        for (let k = 0; k < 4; k++) {
          const akp = a[k][p], akr = a[k][r];
          a[k][p] = c * akp - s * akr;
          a[k][r] = s * akp + c * akr;
        }
        for (let k = 0; k < 4; k++) {
          const apk = a[p][k], ark = a[r][k];
          a[p][k] = c * apk - s * ark;
          a[r][k] = s * apk + c * ark;
        }
        for (let k = 0; k < 4; k++) {
          const vkp = v[k][p], vkr = v[k][r];
          v[k][p] = c * vkp - s * vkr;
          v[k][r] = s * vkp + c * vkr;
        }
      }
    }
  }
  let top = 0;
  for (let i = 1; i < 4; i++) if (a[i][i] > a[top][top]) top = i;
  const m = [v[0][top], v[1][top], v[2][top], v[3][top]];
  const n = Math.hypot(...m) * (m[3] < 0 ? -1 : 1);
  return m.map((x) => x / n);
}

/**
 * Times `mean` over n random quaternions (a Float64Array, and the same as a
 * `Rotations` set) against `plainMean`; Mops/s medians, and the angle
 * between the two results (on a concentrated cloud, where the mean is well
 * defined, so that the comparison means something).
 */
export function meanBenchmark(toolkit, n = 1e6, rounds = 9) {
  const { mean, Rotations, Rotation } = toolkit;
  // A cloud around one rotation (uniform ones have no well-defined mean).
  const raw = randomQuaternions(n, 11);
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    // q = normalize(c + 0.3·u): a cluster around c = [0.2, -0.4, 0.1, 0.89...].
    const c = [0.2, -0.4, 0.1, Math.sqrt(1 - 0.21)];
    const v = c.map((x, k) => x + 0.3 * raw[4 * i + k]);
    const s = Math.hypot(...v);
    for (let k = 0; k < 4; k++) q[4 * i + k] = v[k] / s;
  }
  const set = Rotations.fromQuaternions(q);
  const copy = new Float64Array(q.length);
  let sink = 0;
  const contenders = {
    ours: () => { sink += mean(q).toQuaternion()[3]; },
    set: () => { sink += set.mean().toQuaternion()[3]; },
    plain: () => { sink += plainMean(q)[3]; },
    // Bounds, not contenders: what copying the quaternions (as into wasm
    // memory) costs alone, and what reading each number once does.
    copy: () => { copy.set(q); sink += copy[q.length - 1]; },
    read: () => {
      let a = 0, b = 0, c = 0, d = 0;
      for (let i = 0; i < q.length; i += 4) { a += q[i]; b += q[i + 1]; c += q[i + 2]; d += q[i + 3]; }
      sink += a + b + c + d;
    },
  };
  const angle = mean(q).angleTo(Rotation.fromQuaternion(plainMean(q)));
  const times = Object.fromEntries(Object.keys(contenders).map((k) => [k, []]));
  for (const f of Object.values(contenders)) { f(); f(); }
  for (let r = 0; r < rounds; r++) {
    for (const [k, f] of Object.entries(contenders)) {
      globalThis.gc?.();
      const t0 = performance.now(); f(); times[k].push(performance.now() - t0);
    }
  }
  const mops = (k) => n / median(times[k]) / 1e3;
  return { n, ours: mops('ours'), set: mops('set'), plain: mops('plain'), copy: mops('copy'), read: mops('read'), angle, sink };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const r = meanBenchmark(require('../pkg/node/toolkit/rotkit.cjs'), Number(process.env.BENCH_N ?? 1e6));
  console.log(`mean over ${r.n}: Float64Array ${r.ours.toFixed(1)} Mops/s, Rotations ${r.set.toFixed(1)}, plain JS ${r.plain.toFixed(1)}: ${(r.ours / r.plain).toFixed(2)}× (set ${(r.set / r.plain).toFixed(2)}×); results ${r.angle.toExponential(1)} rad apart; copying the data alone ${r.copy.toFixed(1)} Mops/s, reading it once ${r.read.toFixed(1)}`);
}
