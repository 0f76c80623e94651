// Seeded inputs shared by every contender, and the small math helpers the
// benchmark's checks use (rotation distance, percentiles).

/** A seeded generator of doubles in [0, 1) with 53 random bits (sfc32 twice). */
export function rng(seed) {
  let a = 0x9e3779b9, b = 0x243f6a88, c = 0xb7e15162, d = seed >>> 0;
  const u32 = () => {
    a >>>= 0; b >>>= 0; c >>>= 0; d >>>= 0;
    let t = (a + b) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    d = (d + 1) | 0;
    t = (t + d) | 0;
    c = (c + t) | 0;
    return t >>> 0;
  };
  for (let i = 0; i < 16; i++) u32();
  return () => ((u32() >>> 5) * 67108864 + (u32() >>> 6)) / 9007199254740992;
}

/** n uniformly distributed unit quaternions [x, y, z, w] (Shoemake). */
export function randomQuaternions(n, seed) {
  const r = rng(seed);
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const u1 = r(), u2 = 2 * Math.PI * r(), u3 = 2 * Math.PI * r();
    const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
    q[4 * i] = a * Math.sin(u2);
    q[4 * i + 1] = a * Math.cos(u2);
    q[4 * i + 2] = b * Math.sin(u3);
    q[4 * i + 3] = b * Math.cos(u3);
  }
  return q;
}

/** n ZYX Euler triples [yaw, pitch, roll]: yaw, roll in (−π, π), pitch in (−π/2, π/2). */
export function randomEuler(n, seed) {
  const r = rng(seed);
  const e = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    e[3 * i] = (2 * r() - 1) * Math.PI;
    e[3 * i + 1] = (r() - 0.5) * Math.PI;
    e[3 * i + 2] = (2 * r() - 1) * Math.PI;
  }
  return e;
}

/** The quaternion of intrinsic ZYX [yaw, pitch, roll] (half-angle product). */
export function zyxQuaternion(yaw, pitch, roll, out, o) {
  const cy = Math.cos(yaw / 2), sy = Math.sin(yaw / 2);
  const cp = Math.cos(pitch / 2), sp = Math.sin(pitch / 2);
  const cr = Math.cos(roll / 2), sr = Math.sin(roll / 2);
  out[o] = sr * cp * cy - cr * sp * sy;
  out[o + 1] = cr * sp * cy + sr * cp * sy;
  out[o + 2] = cr * cp * sy - sr * sp * cy;
  out[o + 3] = cr * cp * cy + sr * sp * sy;
}

/**
 * n unit quaternions whose ZYX pitch is ±(π/2 − d), d = 10^−U(6, 12) rad
 * (so within 1e-6 rad of gimbal lock, log-uniformly down to 1e-12), sign
 * random, yaw and roll uniform in (−π, π). Also returns d per item.
 */
export function gimbalQuaternions(n, seed) {
  const r = rng(seed);
  const q = new Float64Array(4 * n);
  const dist = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const d = Math.pow(10, -(6 + 6 * r()));
    const s = r() < 0.5 ? -1 : 1;
    const yaw = (2 * r() - 1) * Math.PI, roll = (2 * r() - 1) * Math.PI;
    zyxQuaternion(yaw, s * (Math.PI / 2 - d), roll, q, 4 * i);
    normalize4(q, 4 * i);
    dist[i] = d;
  }
  return { q, dist };
}

/** n unit quaternions of rotations by π − d, d = 10^−U(6, 12), random axes (trace ≈ −1). */
export function nearPiQuaternions(n, seed) {
  const r = rng(seed);
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const d = Math.pow(10, -(6 + 6 * r()));
    const z = 2 * r() - 1, phi = 2 * Math.PI * r(), s = Math.sqrt(1 - z * z);
    const h = (Math.PI - d) / 2, sh = Math.sin(h);
    q[4 * i] = sh * s * Math.cos(phi);
    q[4 * i + 1] = sh * s * Math.sin(phi);
    q[4 * i + 2] = sh * z;
    q[4 * i + 3] = Math.cos(h);
    normalize4(q, 4 * i);
  }
  return q;
}

function normalize4(q, o) {
  const n = Math.hypot(q[o], q[o + 1], q[o + 2], q[o + 3]);
  for (let k = 0; k < 4; k++) q[o + k] /= n;
}

/** Row-major matrices (column vectors) of unit quaternions, textbook formula. */
export function matricesOf(q) {
  const n = q.length / 4;
  const m = new Float64Array(9 * n);
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3];
    const o = 9 * i;
    m[o] = 1 - 2 * (y * y + z * z);
    m[o + 1] = 2 * (x * y - w * z);
    m[o + 2] = 2 * (x * z + w * y);
    m[o + 3] = 2 * (x * y + w * z);
    m[o + 4] = 1 - 2 * (x * x + z * z);
    m[o + 5] = 2 * (y * z - w * x);
    m[o + 6] = 2 * (x * z - w * y);
    m[o + 7] = 2 * (y * z + w * x);
    m[o + 8] = 1 - 2 * (x * x + y * y);
  }
  return m;
}

/**
 * The angle of the rotation between quaternions a[4i..] and b[4j..]:
 * 2·atan2(|vec(a* b)|, |w(a* b)|). Scale- and sign-invariant, exact for tiny angles.
 */
export function quatAngle(a, i, b, j) {
  const ax = a[i], ay = a[i + 1], az = a[i + 2], aw = a[i + 3];
  const bx = b[j], by = b[j + 1], bz = b[j + 2], bw = b[j + 3];
  // conj(a) · b
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const x = aw * bx - ax * bw - ay * bz + az * by;
  const y = aw * by + ax * bz - ay * bw - az * bx;
  const z = aw * bz - ax * by + ay * bx - az * bw;
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}

/** max and the 99.9th percentile (nearest rank) of the values, NaN counted as +Infinity. */
export function stats(values) {
  const v = Float64Array.from(values, (x) => (Number.isNaN(x) ? Infinity : x));
  v.sort();
  if (v.length === 0) return { n: 0, max: NaN, p999: NaN, median: NaN };
  const rank = (p) => v[Math.min(v.length - 1, Math.max(0, Math.ceil(p * v.length) - 1))];
  return { n: v.length, max: v[v.length - 1], p999: rank(0.999), median: rank(0.5) };
}

export function median(xs) {
  const v = [...xs].sort((a, b) => a - b);
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

/** a − b wrapped to (−π, π]. */
export function angleDiff(a, b) {
  let d = a - b;
  d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
  return d;
}
