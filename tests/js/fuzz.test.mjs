// Seeded fuzzing of the whole JavaScript API (issue 5, "Hardened against bad
// input"): well over 100,000 calls of every exported function, constructor,
// method and getter with malformed and edge arguments mixed with valid ones.
//
// Every call must EITHER return a well-formed result (finite numbers, unit
// quaternions, orthonormal matrices with det +1, Euler angles in their
// ranges, ...; NaN only where the API documents it: analyzeMatrix's
// `distance` for det <= 0 and the items of an `invalid: 'nan'` batch) OR
// throw a TypeError or RangeError with a non-empty message. Any other error
// (above all WebAssembly.RuntimeError, a Rust panic), a malformed result or a
// call taking more than a second is a violation. After every call a
// known-good conversion checks that the module still works. All violations
// are gathered and reported at the end with a reproduction, one per kind.
//
// ROTKIT_FUZZ_SEED=<n> and ROTKIT_FUZZ_CALLS=<n> override the defaults.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
// The module under test. If a call breaks it for good (a violation that is
// reported), the fuzz loads a fresh instance and carries on, so one run
// finds every kind of violation; `original` is the instance loaded first,
// which the after-the-run test checks.
let rotkit, Rotation, Quaternion, Batch, directx, convert;
function load(fresh) {
  if (fresh) delete require.cache[require.resolve('../../pkg')];
  rotkit = require('../../pkg');
  ({ Rotation, Quaternion, Batch, directx, convert } = rotkit);
  return rotkit;
}
const original = load(false);

const SEED = Number(process.env.ROTKIT_FUZZ_SEED ?? 0x5eed2024) >>> 0;
const CALLS = Number(process.env.ROTKIT_FUZZ_CALLS ?? 120_000);
const SLOW_MS = 1000; // a single call slower than this counts as a hang
const PI = Math.PI;
const TOL = 1e-12;

// ------------------------------------------------------------- PRNG ----
/** xoshiro128** seeded through splitmix32: deterministic floats in [0, 1). */
function makeRng(seed) {
  let z = seed >>> 0;
  const split = () => {
    z = (z + 0x9e3779b9) >>> 0;
    let t = z;
    t = Math.imul(t ^ (t >>> 16), 0x85ebca6b);
    t = Math.imul(t ^ (t >>> 13), 0xc2b2ae35);
    return (t ^ (t >>> 16)) >>> 0;
  };
  let a = split(), b = split(), c = split(), d = split();
  return () => {
    const r = Math.imul(Math.imul(b, 5) << 7 | Math.imul(b, 5) >>> 25, 9) >>> 0;
    const t = b << 9;
    c ^= a; d ^= b; b ^= c; a ^= d; c ^= t;
    d = d << 11 | d >>> 21;
    return r / 4294967296;
  };
}
const rand = makeRng(SEED);
const int = (n) => Math.floor(rand() * n);
const pick = (a) => a[int(a.length)];
const chance = (p) => rand() < p;
const uniform = (lo, hi) => lo + (hi - lo) * rand();

// ------------------------------------------------- describing values ----
// Each object rotkit returns is remembered with a JavaScript expression that
// rebuilds it, so a violation is reported as a runnable line.
const recipes = new WeakMap();
const freed = new WeakSet();
const husks = new WeakSet(); // Object.create(X.prototype), new Rotation(): no wasm object

function describe(v, depth = 0) {
  if (depth > 4) return '…';
  if (v === undefined) return 'undefined';
  if (v === null) return 'null';
  switch (typeof v) {
    case 'number':
      return Object.is(v, -0) ? '-0' : String(v);
    case 'bigint':
      return `${v}n`;
    case 'string':
      return v.length > 40 ? `${JSON.stringify(v.slice(0, 12))}.repeat(…${v.length} chars)` : JSON.stringify(v);
    case 'boolean':
      return String(v);
    case 'symbol':
      return `Symbol(${JSON.stringify(v.description ?? '')})`;
    case 'function':
      return v.name ? `function ${v.name}() {}` : '() => {}';
    default:
  }
  if (recipes.has(v)) {
    const r = recipes.get(v);
    return freed.has(v) ? `((o) => (o.free(), o))(${r})` : r;
  }
  if (ArrayBuffer.isView(v) && !(v instanceof DataView)) {
    const items = Array.from(v, (x) => describe(x));
    const body = items.length > 24 ? `${items.slice(0, 24).join(', ')}, …${items.length} items` : items.join(', ');
    return `new ${v.constructor.name}([${body}])`;
  }
  if (v instanceof DataView) return `new DataView(new ArrayBuffer(${v.byteLength}))`;
  if (v instanceof ArrayBuffer) return `new ArrayBuffer(${v.byteLength})`;
  if (Array.isArray(v)) {
    const parts = [];
    for (let i = 0; i < Math.min(v.length, 24); i++) parts.push(i in v ? describe(v[i], depth + 1) : '');
    if (v.length > 24) parts.push(`…${v.length} items`);
    return `[${parts.join(', ')}${v.length && !((v.length - 1) in v) && v.length <= 24 ? ',' : ''}]`;
  }
  if (v instanceof Map) return 'new Map()';
  if (v instanceof Set) return 'new Set()';
  if (v instanceof Date) return `new Date(${v.getTime()})`;
  if (v instanceof Number) return `new Number(${v.valueOf()})`;
  if (v instanceof String) return `new String(${JSON.stringify(v.valueOf())})`;
  if (v instanceof Boolean) return `new Boolean(${v.valueOf()})`;
  const proto = Object.getPrototypeOf(v);
  const keys = Reflect.ownKeys(v);
  const body = keys.map((k) => {
    const d = Object.getOwnPropertyDescriptor(v, k);
    const key = typeof k === 'symbol' ? `[${describe(k)}]` : /^[A-Za-z_$][\w$]*$/.test(k) ? k : JSON.stringify(k);
    return d.get ? `get ${key}() { return ${describe(d.get.call(v), depth + 1)}; }` : `${key}: ${describe(d.value, depth + 1)}`;
  }).join(', ');
  if (proto === null) return `Object.assign(Object.create(null), { ${body} })`;
  if (proto !== Object.prototype) {
    const name = proto.constructor?.name ?? 'Object';
    return body ? `Object.assign(Object.create(${name}.prototype), { ${body} })` : `Object.create(${name}.prototype)`;
  }
  return body ? `{ ${body} }` : '{}';
}

// ---------------------------------------------------- random inputs ----
const SPECIAL = [
  NaN, Infinity, -Infinity, -0, 0, 1e308, -1e308, 5e-324, -5e-324, 1e-300, -1e-300, 1e300, -1e300,
  Number.MAX_VALUE, -Number.MAX_VALUE, 2.2250738585072014e-308, Number.EPSILON, 1, -1, 2, 0.5,
  PI, -PI, PI / 2, -PI / 2, PI / 2 + 1e-9, PI / 2 - 1e-8, 90, -90, 180, -180, 360, 720, 1e16, -1e16,
  2 ** 53 + 2, 1e-8, 1e-7, 1e-15, 1 - 1e-16, 1 + 1e-15, Math.SQRT1_2, -Math.SQRT1_2,
];
const WRONG = [
  () => '1', () => '', () => 'abc', () => '1e3', () => '  2 ', () => ({}), () => null, () => undefined,
  () => 1n, () => -5n, () => 0n, () => Symbol('s'), () => function f() { return 1; }, () => [], () => [1],
  () => [[1]], () => true, () => false, () => new Number(1), () => new String('1'), () => new Date(0),
  () => ({ valueOf: () => 1 }), () => ({ [Symbol.toPrimitive]: () => 2 }), () => new Float64Array(1),
  () => new Map(), () => Object.create(null),
];

/** A number drawn so that all scales and the awkward values show up. */
function goodNumber() {
  const r = rand();
  if (r < 0.55) return uniform(-4, 4);
  if (r < 0.7) return uniform(-400, 400);
  if (r < 0.8) return (chance(0.5) ? -1 : 1) * 10 ** uniform(-320, 308);
  return pick(SPECIAL);
}
/** A number argument: mostly numbers, sometimes another type. */
function anyNumber(pWrong = 0.12) {
  return chance(pWrong) ? pick(WRONG)() : goodNumber();
}
/** A component inside a vector: usually tame, so that many calls succeed. */
function component() {
  const r = rand();
  if (r < 0.82) return uniform(-2, 2);
  if (r < 0.96) return pick(SPECIAL);
  if (r < 0.98) return (chance(0.5) ? -1 : 1) * 10 ** uniform(-320, 308);
  return pick(WRONG)();
}

const TYPED = [
  Float64Array, Float32Array, Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array,
  Int32Array, Uint32Array, BigInt64Array, BigUint64Array,
];
/** `values` in a container: an array mostly, else a typed array of any kind. */
function container(values) {
  const r = rand();
  if (r < 0.7) return values;
  if (r < 0.85) return chance(0.6) ? Float64Array.from(values, num0) : Float32Array.from(values, num0);
  const T = pick(TYPED);
  if (T === BigInt64Array || T === BigUint64Array) {
    return T.from(values, (x) => BigInt.asIntN(64, BigInt(Math.trunc(Number.isFinite(num0(x)) ? num0(x) : 0))));
  }
  return T.from(values, num0);
}
/** What a numeric typed array would hold for an element drawn by component(). */
const toNum = (x) => (typeof x === 'number' ? x : typeof x === 'bigint' ? Number(x) : NaN);
const scaled = (x, k) => (typeof x === 'number' ? x * k : x);
function num0(x) {
  return typeof x === 'number' ? x : 0;
}
/** Something that is not a plain list of `n` numbers. */
function malformedList(n) {
  const r = int(19);
  const good = () => Array.from({ length: n }, () => uniform(-1, 1));
  switch (r) {
    case 0: return Array.from({ length: Math.max(0, n - 1 - int(2)) }, component);
    case 1: return Array.from({ length: n + 1 + int(3) }, component);
    case 2: return [];
    case 3: return [good()];
    case 4: return good().map((x) => [x]);
    case 5: { const a = good(); delete a[int(n)]; return a; } // a hole
    case 6: { const a = good(); const o = { length: n }; a.forEach((x, i) => { o[i] = x; }); return o; }
    case 7: return good().join(',');
    case 8: return new ArrayBuffer(8 * n);
    case 9: return new DataView(new ArrayBuffer(8 * n));
    case 10: return new Set(good());
    case 11: return { length: 2 ** 32 - 1 };
    case 12: return new Array(chance(0.5) ? 1000 : n); // holes only
    case 13: return Float64Array.from({ length: chance(0.2) ? 4096 : n + 5 }, () => uniform(-1, 1));
    case 14: return new Proxy(good(), {});
    case 15: { const a = good(); a[int(n)] = pick(WRONG)(); return a; }
    case 16: return Object.freeze(good().map(String));
    case 17: return new (class Vec extends Array {})(...good(), 0).slice(0, n);
    default: return pick(WRONG)();
  }
}
/** A list of n numbers (as the API takes them), or something malformed. */
function list(n, pBad = 0.2, elem = component) {
  if (chance(pBad)) return malformedList(n);
  return container(Array.from({ length: n }, elem));
}

// Unit quaternions and the representations of random rotations, computed in
// plain JavaScript (independently of rotkit).
function randomUnitQuat() {
  let x, y, z, w, s;
  do {
    x = uniform(-1, 1); y = uniform(-1, 1); z = uniform(-1, 1); w = uniform(-1, 1);
    s = x * x + y * y + z * z + w * w;
  } while (s < 1e-6 || s > 1);
  s = Math.sqrt(s);
  return [x / s, y / s, z / s, w / s];
}
function quatToMatrix([x, y, z, w]) {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
    2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
  ];
}
function quatToAxisAngle([x, y, z, w]) {
  const s = Math.hypot(x, y, z);
  if (s === 0) return [1, 0, 0, 0];
  return [x / s, y / s, z / s, 2 * Math.atan2(s, w)];
}
/** A quaternion argument: unit, scaled huge or tiny, zero, special, or malformed. */
function quatValues() {
  const q = randomUnitQuat();
  const r = rand();
  if (r < 0.5) return q;
  if (r < 0.62) { const k = 10 ** uniform(-320, 308); return q.map((c) => c * k); }
  if (r < 0.66) return [0, 0, 0, 0];
  if (r < 0.7) return pick([[1e308, 0, 0, 1e308], [1e308, 1e308, 1e308, 1e308], [5e-324, 0, 0, 0],
    [-1e308, 1e308, -1e308, 1e308], [5e-324, 5e-324, 5e-324, 5e-324], [-0, -0, -0, -1], [0, 0, 0, -0]]);
  if (r < 0.75) { q[int(4)] = pick(SPECIAL); return q; }
  return Array.from({ length: 4 }, component);
}
const quatArg = () => (chance(0.15) ? malformedList(4) : container(quatValues()));

function matrixValues() {
  const m = quatToMatrix(randomUnitQuat());
  const r = rand();
  if (r < 0.4) return m;
  if (r < 0.5) return m.map((c) => c + uniform(-1e-3, 1e-3)); // near a rotation
  if (r < 0.55) return m.map((c) => c + uniform(-0.2, 0.2)); // far from one
  if (r < 0.6) return m.map((c) => -c); // a reflection
  if (r < 0.64) return m.map((c) => c * pick([2, 1e-300, 1e300, 1e308, 5e-324, -1]));
  if (r < 0.68) return [0, 0, 0, 0, 0, 0, 0, 0, 0];
  if (r < 0.72) return [1, 0, 0, 0, 1, 0, 0, 0, 0];
  if (r < 0.76) {
    const d = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    d[pick([0, 4, 8])] = pick([2, 1e155, 1e200, 1e308, Number.MAX_VALUE, 1e-155, 1e-300, 5e-324, -1]);
    return d;
  }
  if (r < 0.8) { m[int(9)] = pick(SPECIAL); return m; }
  return Array.from({ length: 9 }, () => (chance(0.7) ? uniform(-2, 2) : component()));
}
function matrixArg() {
  const r = rand();
  if (r < 0.15) return malformedList(9);
  const m = matrixValues();
  if (r < 0.55) return container(m);
  if (r < 0.85) return [container(m.slice(0, 3)), container(m.slice(3, 6)), container(m.slice(6, 9))];
  if (r < 0.9) return [m.slice(0, 3), m.slice(3, 6)]; // two rows
  if (r < 0.95) return [m.slice(0, 3), m.slice(3, 6), m.slice(6, 8)]; // short row
  return [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9), [0, 0, 1]]; // four rows
}
/** An XMMATRIX (16) or its 3×3 (9), sometimes neither. */
function xmMatrixArg() {
  const m = matrixValues();
  const r = rand();
  if (r < 0.45) {
    const full = [m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1];
    if (chance(0.2)) full[pick([3, 7, 11, 12, 13, 14, 15])] = goodNumber();
    return container(full);
  }
  if (r < 0.8) return container(m);
  if (r < 0.9) return [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
  return malformedList(chance(0.5) ? 16 : 9);
}

const TAIT = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const PROPER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const VALID_SEQS = [...TAIT, ...PROPER].flatMap((s) => [s, s.toLowerCase()]);
const BAD_SEQS = [
  'ZyX', 'zYX', 'Zyx', 'xYz', 'XXY', 'XYY', 'xxy', 'ZZZ', 'ZYXZ', 'ZY', 'Z', '', 'abc', 'ZYX ', ' ZYX',
  'Z\u0000X', 'ＺＹＸ', 'ẞYX', 'rzyx', 'sxyz', 'XYZex', 'ZYX'.repeat(2000), '😀😀😀', 'zyx\n', 'Zyx',
  'XYW', 'ABC', '123', 'xyzxyz', 'İYX', 'ǅYX',
];
function seqArg() {
  const r = rand();
  if (r < 0.75) return pick(VALID_SEQS);
  if (r < 0.92) return pick(BAD_SEQS);
  if (r < 0.95) return new String(pick(VALID_SEQS));
  return pick(WRONG)();
}
const isValidSeq = (s) => typeof s === 'string' && VALID_SEQS.includes(s);
const isProper = (s) => s[0].toLowerCase() === s[2].toLowerCase();

function eulerAngles() {
  const r = rand();
  const a = [uniform(-PI, PI), uniform(-PI, PI), uniform(-PI, PI)];
  if (r < 0.5) return a;
  if (r < 0.65) { a[1] = pick([PI / 2, -PI / 2, PI / 2 - 1e-9, -PI / 2 + 1e-8, 0, PI, -0, 90, -90, 180]); return a; }
  if (r < 0.75) return a.map((x) => x * 180 / PI);
  if (r < 0.85) return a.map((x) => x * pick([1e3, 1e10, 1e300, 1e-300]));
  return Array.from({ length: 3 }, component);
}

/** Option objects (and things that are not option objects). */
function optsArg(keys) {
  const r = rand();
  if (r < 0.25) return undefined;
  if (r < 0.3) return null;
  if (r < 0.62) {
    const o = {};
    for (const k of keys) if (chance(0.6)) o[k] = chance(0.5);
    return o;
  }
  if (r < 0.68) return {};
  if (r < 0.8) {
    return pick([
      () => pick(keys), () => 5, () => 0, () => [], () => [true], () => true, () => false, () => 1n,
      () => Symbol('opts'), () => function opts() {}, () => NaN, () => '',
    ])();
  }
  if (r < 0.92) {
    const o = {};
    o[pick(keys)] = pick([
      'true', 'false', 1, 0, -0, null, NaN, new Boolean(true), {}, [], [true], 1n, Symbol('b'), 'yes', ' ',
    ]);
    return o;
  }
  const k = pick(keys);
  const b = chance(0.5);
  return pick([
    () => ({ [k]: b, extra: 1, degree: true, ScalarFirst: true }),
    () => Object.create({ [k]: b }),
    () => Object.assign(Object.create(null), { [k]: b }),
    () => ({ get [k]() { return b; } }),
    () => ({ [k]: undefined }),
    () => new Map([[k, b]]),
    () => new Date(0),
    () => Object.freeze({ [k]: b }),
    () => new Proxy({ [k]: b }, {}),
  ])();
}
/** The boolean flag the API reads from opts (only meaningful if the call succeeded): its own keys only. */
const flagOf = (opts, key) => opts !== null && typeof opts === 'object' && Object.hasOwn(opts, key) && opts[key] === true;

// -------------------------------------------------- result validators ----
const isNum = (x) => typeof x === 'number';
function finiteList(a, n, what) {
  if (a === null || typeof a !== 'object' || typeof a.length !== 'number') return `${what}: not array-like (${describe(a)})`;
  if (a.length !== n) return `${what}: length ${a.length}, expected ${n}`;
  for (let i = 0; i < n; i++) {
    if (!isNum(a[i]) || !Number.isFinite(a[i])) return `${what}: non-finite or non-number element [${i}] = ${describe(a[i])}`;
  }
  return null;
}
function unitQuatProblem(q, what, canonical = false, scalarFirst = false) {
  const p = finiteList(q, 4, what);
  if (p) return p;
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(Math.abs(n - 1) <= TOL)) return `${what}: not a unit quaternion (norm ${n})`;
  if (canonical) {
    const [x, y, z, w] = scalarFirst ? [q[1], q[2], q[3], q[0]] : [q[0], q[1], q[2], q[3]];
    const lead = w !== 0 ? w : x !== 0 ? x : y !== 0 ? y : z;
    if (!(lead > 0)) return `${what}: not canonical (w > 0, or first non-zero of x, y, z positive)`;
  }
  return null;
}
function rotationMatrixProblem(m, what) {
  const p = finiteList(m, 9, what);
  if (p) return p;
  let err = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += m[3 * k + i] * m[3 * k + j];
      err += (s - (i === j ? 1 : 0)) ** 2;
    }
  }
  err = Math.sqrt(err);
  if (!(err <= TOL)) return `${what}: not orthonormal (‖MᵀM − I‖ = ${err})`;
  const det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(Math.abs(det - 1) <= TOL)) return `${what}: det ${det}, not +1`;
  return null;
}
function xmMatrixProblem(m, what) {
  const p = finiteList(m, 16, what);
  if (p) return p;
  for (const i of [3, 7, 11, 12, 13, 14]) if (m[i] !== 0) return `${what}: XMMATRIX entry ${i} is ${m[i]}, not 0`;
  if (m[15] !== 1) return `${what}: XMMATRIX entry 15 is ${m[15]}, not 1`;
  return rotationMatrixProblem([m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]], `${what} (upper 3×3)`);
}
const within = (x, lo, hi) => x >= lo - TOL * Math.max(1, Math.abs(lo)) && x <= hi + TOL * Math.max(1, Math.abs(hi));
function eulerAnglesProblem(a, seq, degrees, locked, what) {
  const p = finiteList(a, 3, what);
  if (p) return p;
  const k = degrees ? 180 / PI : 1;
  if (!within(a[0], -PI * k, PI * k)) return `${what}: first angle ${a[0]} outside [-π, π]`;
  if (!within(a[2], -PI * k, PI * k)) return `${what}: third angle ${a[2]} outside [-π, π]`;
  if (isProper(seq)) {
    if (!within(a[1], 0, PI * k)) return `${what}: middle angle ${a[1]} outside [0, π] (proper ${seq})`;
  } else if (!within(a[1], -PI / 2 * k, PI / 2 * k)) return `${what}: middle angle ${a[1]} outside [-π/2, π/2] (${seq})`;
  if (locked === true && a[2] !== 0) return `${what}: gimbal lock reported but third angle is ${a[2]}, not 0`;
  return null;
}
function eulerResultProblem(res, seq, degrees) {
  if (res === null || typeof res !== 'object') return `toEuler: result is ${describe(res)}`;
  if (typeof res.gimbalLock !== 'boolean') return `toEuler: gimbalLock is ${describe(res.gimbalLock)}`;
  return eulerAnglesProblem(res.angles, seq, degrees, res.gimbalLock, 'toEuler angles');
}
function axisAngleProblem(axis, angle, degrees, what) {
  const p = finiteList(axis, 3, `${what} axis`);
  if (p) return p;
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(Math.abs(n - 1) <= TOL)) return `${what}: axis not unit (norm ${n})`;
  if (!isNum(angle) || !within(angle, 0, degrees ? 180 : PI)) return `${what}: angle ${describe(angle)} outside [0, π]`;
  return null;
}
function axisAngleResultProblem(res, degrees, what) {
  if (res === null || typeof res !== 'object') return `${what}: result is ${describe(res)}`;
  return axisAngleProblem(res.axis, res.angle, degrees, what);
}
function rotationVectorProblem(v, degrees, what) {
  const p = finiteList(v, 3, what);
  if (p) return p;
  const n = Math.hypot(v[0], v[1], v[2]);
  if (!within(n, 0, degrees ? 180 : PI)) return `${what}: length ${n} outside [0, π]`;
  return null;
}
/** Length of a 3-vector without overflow or underflow. */
function norm3(v) {
  const s = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (s === 0 || !Number.isFinite(s)) return s;
  return s * Math.hypot(v[0] / s, v[1] / s, v[2] / s);
}
function rotatedVectorProblem(out, input, what) {
  const p = finiteList(out, 3, what);
  if (p) return p;
  // Halved (exactly) so that a length near Number.MAX_VALUE stays finite.
  const half = (v) => Array.from(v, (c) => c / 2);
  const a = norm3(half(input)), b = norm3(half(out));
  if (!(Math.abs(a - b) <= 1e-12 * a + 1e-320)) return `${what}: rotation changed the length from ${2 * a} to ${2 * b}`;
  return null;
}
function rotationProblem(r, what) {
  if (!(r instanceof Rotation)) return `${what}: not a Rotation (${describe(r)})`;
  return unitQuatProblem(r.toQuaternion(), `${what}.toQuaternion()`, true);
}
function quaternionProblem(q, what) {
  if (!(q instanceof Quaternion)) return `${what}: not a Quaternion (${describe(q)})`;
  return finiteList([q.x, q.y, q.z, q.w], 4, `${what} components`);
}
const numberProblem = (x, what, lo = -Infinity, hi = Infinity) => (
  isNum(x) && Number.isFinite(x) && x >= lo && x <= hi ? null : `${what}: ${describe(x)} is not a finite number in [${lo}, ${hi}]`);

/** The 9 numbers of an accepted matrix argument (flat or 3 rows). */
function matrixValuesOf(m) {
  const a = listValues(m);
  if (a === null) return null;
  if (a.length === 3) return a.flatMap((row) => listValues(row) ?? []);
  return a;
}
/**
 * det of a 3×3 matrix computed without overflow (rows scaled to max 1), and
 * the Hadamard-type bound of its rounding error scale.
 */
function referenceDeterminant(m) {
  if (!m || m.length !== 9 || !m.every((x) => typeof x === 'number' && Number.isFinite(x))) return null;
  const rows = [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
  const s = rows.map((r) => Math.max(...r.map(Math.abs)));
  if (s.some((x) => x === 0)) return { det: 0, scale: 0 };
  const [a, b, c] = rows.map((r, i) => r.map((x) => x / s[i]));
  const d = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  const k = s[0] * s[1] * s[2];
  return { det: d * k, scale: 6 * k };
}
/** The values rotkit reads from a list argument, to tell what it accepted. */
function listValues(v) {
  if (Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView))) return Array.from(v);
  return null;
}
const hasNonFinite = (v) => {
  const a = listValues(v);
  return a !== null && a.some((x) => typeof x === 'number' && !Number.isFinite(x));
};
const nonFiniteAccepted = (what) => `${what}: a non-finite input was accepted (documented as a RangeError)`;

// ------------------------------------------------------ object pools ----
const pools = { rot: [], quat: [], batch: [] };
const POOL_MAX = { rot: 48, quat: 48, batch: 6 };
const batchConfig = new WeakMap();

function remember(obj, recipe) {
  recipes.set(obj, recipe);
  return obj;
}
function rotationRecipe(r) {
  return `Rotation.fromQuaternion([${Array.from(r.toQuaternion(), (x) => describe(x)).join(', ')}])`;
}
function quaternionRecipe(q) {
  return `new Quaternion(${[q.x, q.y, q.z, q.w].map((x) => describe(x)).join(', ')})`;
}
// Every wasm-backed object the fuzz gets back stays referenced until the
// process exits: a call that breaks the module (a violation, reported) would
// otherwise make the FinalizationRegistry callbacks of its forgotten objects
// throw RuntimeErrors later, outside any test. Freeing through the
// FinalizationRegistry is memory.test.mjs's subject.
const keepAlive = [];
const keep = (o) => {
  keepAlive.push(o);
  return o;
};
function adopt(kind, obj, recipe) {
  keepAlive.push(obj);
  remember(obj, recipe);
  const pool = pools[kind];
  if (pool.length < POOL_MAX[kind]) {
    pool.push(obj);
  } else {
    const i = int(pool.length);
    const old = pool[i];
    pool[i] = obj;
    // Evicted objects are freed explicitly or left to the FinalizationRegistry.
    if (chance(0.5) && !freed.has(old) && !husks.has(old)) {
      try { old.free(); } catch { /* a husk or already freed: fine */ }
      freed.add(old);
    }
  }
  return obj;
}
function seedPools() {
  for (let i = 0; i < 8; i++) {
    const q = randomUnitQuat();
    adopt('rot', Rotation.fromQuaternion(q), `Rotation.fromQuaternion([${q.join(', ')}])`);
    adopt('quat', new Quaternion(...q.map((c) => c * 3)), `new Quaternion(${q.map((c) => c * 3).join(', ')})`);
  }
  const b = new Batch(4, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
  batchConfig.set(b, { from: 'quaternion', to: 'euler', toSeq: 'ZYX', fromSeq: 'ZYX', degrees: false, capacity: 4, nan: false });
  adopt('batch', b, `new Batch(4, { from: 'quaternion', to: 'euler', seq: 'ZYX' })`);
}

function husk(Klass) {
  const h = Object.create(Klass.prototype);
  husks.add(h);
  recipes.set(h, `Object.create(${Klass.name}.prototype)`);
  return h;
}
function freedObject(kind) {
  let o;
  if (kind === 'rot') o = Rotation.fromEuler('zyx', [0.1, 0.2, 0.3]);
  else if (kind === 'quat') o = new Quaternion(1, 2, 3, 4);
  else o = new Batch(1, { from: 'matrix', to: 'quaternion' });
  recipes.set(o, kind === 'rot' ? "Rotation.fromEuler('zyx', [0.1, 0.2, 0.3])"
    : kind === 'quat' ? 'new Quaternion(1, 2, 3, 4)' : "new Batch(1, { from: 'matrix', to: 'quaternion' })");
  o.free();
  freed.add(o);
  return o;
}
/** A `this` for a method of `kind`: usually live, sometimes freed or a husk. */
function selfOf(kind) {
  const r = rand();
  const pool = pools[kind];
  if (r < 0.9 && pool.length) return pool[int(pool.length)];
  if (r < 0.95) return freedObject(kind);
  return husk({ rot: Rotation, quat: Quaternion, batch: Batch }[kind]);
}
/** An `other` argument of class `kind`, or anything else. */
function otherOf(kind) {
  const r = rand();
  if (r < 0.75) return selfOf(kind);
  if (r < 0.83) return selfOf(kind === 'rot' ? 'quat' : 'rot'); // the other class
  if (r < 0.86) return selfOf('batch');
  if (r < 0.88) return kind === 'rot' ? [0, 0, 0, 1] : [1, 2, 3, 4];
  if (r < 0.9) return { __wbg_ptr: 8 };
  if (r < 0.92) return Object.create(directx.prototype);
  return pick(WRONG)();
}

// ----------------------------------------------------- batch inputs ----
const REPS = ['quaternion', 'euler', 'matrix', 'axisAngle', 'rotationVector'];
const STRIDE = { quaternion: 4, euler: 3, matrix: 9, axisAngle: 4, rotationVector: 3 };

function repItem(rep) {
  const q = randomUnitQuat();
  let v;
  switch (rep) {
    case 'quaternion': v = chance(0.2) ? quatValues() : q; break;
    case 'euler': v = eulerAngles(); break;
    case 'matrix': v = chance(0.3) ? matrixValues() : quatToMatrix(q); break;
    case 'axisAngle': {
      const aa = quatToAxisAngle(q);
      v = chance(0.15) ? [0, 0, 0, pick([0, -0, 1])] : chance(0.15) ? aa.map((c) => c * pick([1e300, 1e-300, 5e-324, 1e308])) : aa;
      break;
    }
    default: {
      const aa = quatToAxisAngle(q);
      v = aa.slice(0, 3).map((c) => c * aa[3] * (chance(0.1) ? pick([1e-300, 5e-324, 1e10, 1e308]) : 1));
    }
  }
  if (chance(0.04)) v[int(v.length)] = pick(SPECIAL);
  return v.map(toNum);
}
function batchInput(rep, n) {
  const r = rand();
  const flat = [];
  for (let i = 0; i < n; i++) flat.push(...repItem(rep));
  if (r < 0.6) return Float64Array.from(flat, toNum);
  if (r < 0.75) return Float32Array.from(flat, toNum);
  if (r < 0.82) return Float64Array.from([...flat, ...Array.from({ length: 1 + int(STRIDE[rep] - 1 || 1) }, () => 0)], toNum);
  if (r < 0.86) return flat;
  if (r < 0.9) { const T = pick(TYPED.slice(2, 9)); return T.from(flat, toNum); }
  if (r < 0.92) return BigInt64Array.from(flat, (x) => (Number.isFinite(x) ? BigInt.asIntN(64, BigInt(Math.trunc(x))) : 0n));
  if (r < 0.94) return new DataView(new ArrayBuffer(8 * flat.length));
  return pick(WRONG)();
}
function repName() {
  return chance(0.9) ? pick(REPS) : pick(['Quaternion', 'quat', 'EULER', 'euler ', '', 'axis-angle', 'rotation_vector',
    5, null, {}, true, Symbol('rep'), 'matrix3', 'rotvec']);
}
/** Options of convert / Batch, often valid. */
function batchOpts(kind) {
  if (chance(0.06)) return pick([undefined, null, 'quaternion', 5, [], true, Symbol('o'), () => 1]);
  const o = {};
  if (chance(0.97)) o.from = repName();
  if (chance(0.97)) o.to = repName();
  if (chance(0.85)) o.seq = chance(0.9) ? pick(VALID_SEQS) : seqArg();
  if (chance(0.15)) o.fromSeq = chance(0.8) ? pick(VALID_SEQS) : seqArg();
  if (chance(0.15)) o.toSeq = chance(0.8) ? pick(VALID_SEQS) : seqArg();
  for (const k of ['degrees', 'scalarFirst', 'orthonormalize']) {
    if (chance(0.35)) o[k] = chance(0.92) ? chance(0.5) : pick(['true', 1, 0, null, new Boolean(true)]);
  }
  if (chance(0.3)) o.invalid = chance(0.85) ? pick(['throw', 'nan']) : pick(['NaN', 'ignore', true, 1, null, '']);
  if (kind === 'convert') {
    if (chance(0.2)) o.out = 'auto'; // replaced once the input length is known
    if (chance(0.2)) o.gimbalLock = 'auto';
  }
  return o;
}
/** `opts.out` / `opts.gimbalLock` given the expected lengths. */
function fillOutputs(o, outLen, n) {
  if (o === null || typeof o !== 'object') return;
  if (o.out === 'auto') {
    o.out = pick([
      () => new Float64Array(outLen), () => new Float64Array(outLen), () => new Float64Array(outLen + 1),
      () => new Float64Array(Math.max(0, outLen - 1)), () => new Float32Array(outLen), () => new Array(outLen).fill(0),
      () => new Float64Array(new ArrayBuffer(8 * outLen + 16), 16, outLen), () => null, () => 'out',
    ])();
  }
  if (o.gimbalLock === 'auto') {
    o.gimbalLock = pick([
      () => new Uint8Array(n), () => new Uint8Array(n), () => new Uint8Array(n + 1), () => new Int8Array(n),
      () => new Uint8ClampedArray(n), () => new Array(n).fill(0), () => new Uint8Array(Math.max(0, n - 1)),
    ])();
  }
}
/** What convert() / Batch read from `opts`, when the call succeeded. */
function conversionOf(o) {
  return {
    from: o.from,
    to: o.to,
    fromSeq: o.fromSeq ?? o.seq,
    toSeq: o.toSeq ?? o.seq,
    degrees: o.degrees === true,
    scalarFirst: o.scalarFirst === true,
    nan: o.invalid === 'nan',
  };
}
/** Items of a batch output: each well-formed, or all-NaN where 'nan' allows it. */
function batchOutputProblem(out, n, c, flags, what) {
  const s = STRIDE[c.to];
  if (!(out instanceof Float64Array)) return `${what}: result is not a Float64Array (${describe(out)})`;
  if (out.length < n * s) return `${what}: output length ${out.length}, expected ${n * s}`;
  for (let i = 0; i < n; i++) {
    const item = Array.from(out.subarray(i * s, i * s + s));
    if (item.every(Number.isNaN)) {
      if (c.nan) continue;
      return `${what}: item ${i} is NaN without invalid: 'nan'`;
    }
    const w = `${what} item ${i}`;
    let p;
    switch (c.to) {
      case 'quaternion': p = unitQuatProblem(item, w); break;
      case 'euler': p = eulerAnglesProblem(item, c.toSeq, c.degrees, flags ? flags[i] === 1 : undefined, w); break;
      case 'matrix': p = rotationMatrixProblem(item, w); break;
      case 'axisAngle': p = axisAngleProblem(item.slice(0, 3), item[3], c.degrees, w); break;
      default: p = rotationVectorProblem(item, c.degrees, w);
    }
    if (p) return p;
    if (flags && flags[i] !== 0 && flags[i] !== 1) return `${what}: gimbalLock[${i}] = ${flags[i]}`;
    if (flags && c.to !== 'euler' && flags[i] !== 0) return `${what}: gimbalLock[${i}] set for a ${c.to} result`;
  }
  return null;
}
function checkSeqsAccepted(c, what) {
  if (c.from === 'euler' && !isValidSeq(c.fromSeq)) return `${what}: accepted the Euler sequence ${describe(c.fromSeq)}`;
  if (c.to === 'euler' && !isValidSeq(c.toSeq)) return `${what}: accepted the Euler sequence ${describe(c.toSeq)}`;
  if (!REPS.includes(c.from) || !REPS.includes(c.to)) return `${what}: accepted from ${describe(c.from)} / to ${describe(c.to)}`;
  return null;
}

// ------------------------------------------------------- operations ----
// Each operation draws its arguments and returns { self, name, args, invoke,
// validate(result) -> problem string or null }.
const M = (self, name, args, validate, invoke) => ({
  self, name, args, validate, invoke: invoke ?? (() => self[name](...args)),
});
/** Sometimes drop trailing arguments or add extra ones. */
function arity(args) {
  const r = rand();
  if (r < 0.06 && args.length) return args.slice(0, int(args.length));
  if (r < 0.12) return [...args, ...Array.from({ length: 1 + int(3) }, () => pick([0, 'x', {}, null, undefined, 1n]))];
  return args;
}
const rotResult = (what) => (r) => {
  const p = rotationProblem(r, what);
  if (!p) adopt('rot', r, rotationRecipe(r));
  return p;
};
const quatResult = (what) => (q) => {
  const p = quaternionProblem(q, what);
  if (!p) adopt('quat', q, quaternionRecipe(q));
  return p;
};

const OPS = [
  // ----- Rotation: constructors
  [3, () => { const a = arity([]); return M(Rotation, 'identity', a, rotResult('identity')); }],
  [6, () => {
    const q = quatArg(), opts = optsArg(['scalarFirst']);
    const a = arity([q, opts]);
    return M(Rotation, 'fromQuaternion', a, (r) => (hasNonFinite(a[0]) ? nonFiniteAccepted('fromQuaternion') : rotResult('fromQuaternion')(r)));
  }],
  [8, () => {
    const seq = seqArg(), angles = chance(0.2) ? malformedList(3) : container(eulerAngles()), opts = optsArg(['degrees']);
    const a = arity([seq, angles, opts]);
    return M(Rotation, 'fromEuler', a, (r) => {
      if (!isValidSeq(a[0])) return `fromEuler: accepted the sequence ${describe(a[0])}`;
      if (hasNonFinite(a[1])) return nonFiniteAccepted('fromEuler');
      return rotResult('fromEuler')(r);
    });
  }],
  [7, () => {
    const m = matrixArg(), opts = optsArg(['orthonormalize']);
    const a = arity([m, opts]);
    return M(Rotation, 'fromMatrix', a, rotResult('fromMatrix'));
  }],
  [6, () => {
    const axis = list(3, 0.2, () => (chance(0.1) ? pick([0, 1e308, 5e-324, -0]) : component()));
    const angle = anyNumber(), opts = optsArg(['degrees']);
    const a = arity([axis, angle, opts]);
    return M(Rotation, 'fromAxisAngle', a, (r) => (hasNonFinite(a[0]) || (isNum(a[1]) && !Number.isFinite(a[1]))
      ? nonFiniteAccepted('fromAxisAngle') : rotResult('fromAxisAngle')(r)));
  }],
  [6, () => {
    const v = list(3, 0.2, () => (chance(0.1) ? pick([1e308, -1e308, 5e-324, 1e-300, 1e300]) : scaled(component(), pick([1, 1, 10, 1000]))));
    const opts = optsArg(['degrees']);
    const a = arity([v, opts]);
    return M(Rotation, 'fromRotationVector', a, (r) => (hasNonFinite(a[0]) ? nonFiniteAccepted('fromRotationVector') : rotResult('fromRotationVector')(r)));
  }],
  [1, () => M(Rotation, 'new', [], (r) => {
    // A private constructor in TypeScript; from JavaScript it makes a husk
    // with no wasm object behind it, which must then refuse every use.
    if (r instanceof Rotation) { husks.add(r); recipes.set(r, 'new Rotation()'); }
    return null;
  }, () => new Rotation())],
  // ----- Rotation: methods
  [6, () => {
    const self = selfOf('rot'), opts = optsArg(['scalarFirst']);
    const a = arity([opts]);
    return M(self, 'toQuaternion', a, (q) => unitQuatProblem(q, 'toQuaternion', true, flagOf(a[0], 'scalarFirst')));
  }],
  [8, () => {
    const self = selfOf('rot'), seq = seqArg(), opts = optsArg(['degrees']);
    const a = arity([seq, opts]);
    return M(self, 'toEuler', a, (res) => (isValidSeq(a[0])
      ? eulerResultProblem(res, a[0], flagOf(a[1], 'degrees')) : `toEuler: accepted the sequence ${describe(a[0])}`));
  }],
  [4, () => M(selfOf('rot'), 'toMatrix', arity([]), (m) => rotationMatrixProblem(m, 'toMatrix'))],
  [4, () => {
    const self = selfOf('rot'), opts = optsArg(['degrees']);
    const a = arity([opts]);
    return M(self, 'toAxisAngle', a, (res) => axisAngleResultProblem(res, flagOf(a[0], 'degrees'), 'toAxisAngle'));
  }],
  [4, () => {
    const self = selfOf('rot'), opts = optsArg(['degrees']);
    const a = arity([opts]);
    return M(self, 'toRotationVector', a, (v) => rotationVectorProblem(v, flagOf(a[0], 'degrees'), 'toRotationVector'));
  }],
  [4, () => M(selfOf('rot'), 'multiply', arity([otherOf('rot')]), rotResult('multiply'))],
  [3, () => M(selfOf('rot'), 'inverse', arity([]), rotResult('inverse'))],
  [6, () => {
    const self = selfOf('rot');
    const v = list(3, 0.2, () => (chance(0.1) ? pick([1e308, -1e308, 5e-324, 1e-300, 1e300, Number.MAX_VALUE]) : scaled(component(), pick([1, 1, 1e5]))));
    const a = arity([v]);
    return M(self, 'apply', a, (out) => {
      if (hasNonFinite(a[0])) return nonFiniteAccepted('apply');
      return rotatedVectorProblem(out, listValues(a[0]), 'apply');
    });
  }],
  [3, () => M(selfOf('rot'), 'angleTo', arity([otherOf('rot')]), (x) => numberProblem(x, 'angleTo', 0, PI))],
  [4, () => {
    const a = arity([otherOf('rot'), chance(0.6) ? uniform(-1, 2) : anyNumber()]);
    return M(selfOf('rot'), 'slerp', a, (r) => (isNum(a[1]) && !Number.isFinite(a[1]) ? nonFiniteAccepted('slerp t') : rotResult('slerp')(r)));
  }],
  [3, () => {
    const a = arity([otherOf('rot'), chance(0.3) ? undefined : anyNumber()]);
    return M(selfOf('rot'), 'equals', a, (b) => (typeof b === 'boolean' ? null : `equals: returned ${describe(b)}`));
  }],
  [2, () => {
    const self = selfOf('rot');
    const name = chance(0.8) || !Symbol.dispose ? 'free' : Symbol.dispose;
    return M(self, name, arity([]), (x) => { freed.add(self); return x === undefined ? null : `free: returned ${describe(x)}`; });
  }],
  // ----- Quaternion
  [6, () => {
    const q = chance(0.85) ? quatValues() : Array.from({ length: 4 }, () => anyNumber(0.3));
    const a = arity(q.map((c) => (chance(0.05) ? pick(WRONG)() : c)));
    return M(Quaternion, 'new', a, (q2) => (a.slice(0, 4).some((c) => isNum(c) && !Number.isFinite(c))
      ? nonFiniteAccepted('new Quaternion') : quatResult('new Quaternion')(q2)), () => new Quaternion(...a));
  }],
  [1, () => M(Quaternion, 'call', [1, 2, 3, 4], () => 'Quaternion() without new returned', () => Quaternion(1, 2, 3, 4))],
  [4, () => {
    const a = arity([quatArg(), optsArg(['scalarFirst'])]);
    return M(Quaternion, 'fromArray', a, (q) => (hasNonFinite(a[0]) ? nonFiniteAccepted('fromArray') : quatResult('fromArray')(q)));
  }],
  [3, () => {
    const self = selfOf('quat'), g = pick(['x', 'y', 'z', 'w']);
    return M(self, `get ${g}`, [], (x) => numberProblem(x, `get ${g}`), () => self[g]);
  }],
  ...['add', 'sub', 'mul'].map((name) => [3, () => M(selfOf('quat'), name, arity([otherOf('quat')]), quatResult(name))]),
  [3, () => M(selfOf('quat'), 'dot', arity([otherOf('quat')]), (x) => numberProblem(x, 'dot'))],
  [3, () => {
    const a = arity([chance(0.5) ? uniform(-3, 3) : anyNumber()]);
    return M(selfOf('quat'), 'scale', a, (q) => (isNum(a[0]) && !Number.isFinite(a[0]) ? nonFiniteAccepted('scale') : quatResult('scale')(q)));
  }],
  [2, () => M(selfOf('quat'), 'conjugate', arity([]), quatResult('conjugate'))],
  [3, () => M(selfOf('quat'), 'inverse', arity([]), quatResult('inverse'))],
  [3, () => M(selfOf('quat'), 'norm', arity([]), (x) => numberProblem(x, 'norm', 0))],
  [3, () => M(selfOf('quat'), 'normalize', arity([]), (q) => quatResult('normalize')(q)
    ?? unitQuatProblem(q.toArray(), 'normalize().toArray()'))],
  [3, () => M(selfOf('quat'), 'exp', arity([]), quatResult('exp'))],
  [3, () => M(selfOf('quat'), 'log', arity([]), quatResult('log'))],
  [3, () => {
    const a = arity([optsArg(['scalarFirst'])]);
    return M(selfOf('quat'), 'toArray', a, (v) => finiteList(v, 4, 'toArray'));
  }],
  [3, () => M(selfOf('quat'), 'toRotation', arity([]), rotResult('toRotation'))],
  [2, () => {
    const self = selfOf('quat');
    return M(self, chance(0.8) || !Symbol.dispose ? 'free' : Symbol.dispose, arity([]), () => { freed.add(self); return null; });
  }],
  // ----- analyzeMatrix
  [5, () => {
    const a = arity([matrixArg()]);
    return M(rotkit, 'analyzeMatrix', a, (res) => {
      if (res === null || typeof res !== 'object') return `analyzeMatrix: result ${describe(res)}`;
      // Documented: a figure that would overflow f64 is a RangeError instead,
      // so every figure returned is finite.
      const overflowOk = (x, what, lo = -Infinity) => (isNum(x) && Number.isFinite(x) && x >= lo ? null : `${what}: ${describe(x)}`);
      const p = overflowOk(res.determinant, 'analyzeMatrix determinant') ?? overflowOk(res.orthonormalityError, 'analyzeMatrix orthonormalityError', 0);
      if (p) return p;
      const ref = referenceDeterminant(matrixValuesOf(a[0]));
      if (ref && Number.isFinite(ref.det) && !(Math.abs(res.determinant - ref.det) <= 1e-12 * ref.scale)) {
        return `analyzeMatrix: determinant ${res.determinant}, but it is ${ref.det}`;
      }
      if (res.determinant <= 0) return Number.isNaN(res.distance) ? null : `analyzeMatrix: distance ${res.distance} for det ${res.determinant} <= 0, documented NaN`;
      return numberProblem(res.distance, 'analyzeMatrix distance', 0);
    });
  }],
  // ----- directx
  // General quaternions, not normalized (XMQuaternionMultiply).
  [3, () => M(directx, 'quaternionMultiply', arity([quatArg(), quatArg()]), (q) => finiteList(q, 4, 'quaternionMultiply'))],
  [3, () => M(directx, 'quaternionRotationMatrix', arity([xmMatrixArg()]), (q) => unitQuatProblem(q, 'quaternionRotationMatrix'))],
  [3, () => M(directx, 'matrixRotationQuaternion', arity([quatArg()]), (m) => xmMatrixProblem(m, 'matrixRotationQuaternion'))],
  [3, () => M(directx, 'quaternionRotationRollPitchYaw', arity([anyNumber(), anyNumber(), anyNumber()]), (q) => unitQuatProblem(q, 'quaternionRotationRollPitchYaw'))],
  [3, () => M(directx, 'matrixRotationRollPitchYaw', arity([anyNumber(), anyNumber(), anyNumber()]), (m) => xmMatrixProblem(m, 'matrixRotationRollPitchYaw'))],
  // DirectXMath's angle 2·acos(w): in [0, 2π] (the sign of q is kept).
  [3, () => M(directx, 'quaternionToAxisAngle', arity([quatArg()]), (res) => (res === null || typeof res !== 'object'
    ? `quaternionToAxisAngle: result ${describe(res)}`
    : axisAngleProblem(res.axis, res.angle / 2, false, 'quaternionToAxisAngle (angle/2)')))],
  [3, () => M(directx, 'matrixRotationAxis', arity([list(3, 0.2), anyNumber()]), (m) => xmMatrixProblem(m, 'matrixRotationAxis'))],
  ...['matrixRotationX', 'matrixRotationY', 'matrixRotationZ'].map((name) => [2, () => M(directx, name, arity([anyNumber()]), (m) => xmMatrixProblem(m, name))]),
  // ----- convert
  [12, () => {
    const o = batchOpts('convert');
    const from = o && typeof o === 'object' && REPS.includes(o.from) ? o.from : pick(REPS);
    const n = chance(0.1) ? 0 : 1 + int(chance(0.1) ? 64 : 6);
    const input = batchInput(from, n);
    const len = input && typeof input.length === 'number' ? input.length : 0;
    const items = Math.floor(len / STRIDE[from]);
    const to = o && typeof o === 'object' && REPS.includes(o.to) ? o.to : 'quaternion';
    fillOutputs(o, items * STRIDE[to], items);
    const a = arity([input, o]);
    return M(rotkit, 'convert', a, (out) => {
      const c = conversionOf(a[1]);
      const p = checkSeqsAccepted(c, 'convert');
      if (p) return p;
      if (len % STRIDE[c.from] !== 0) return `convert: accepted an input of length ${len} for ${c.from} (stride ${STRIDE[c.from]})`;
      if (a[1].out !== undefined && out !== a[1].out) return 'convert: did not return opts.out';
      if (out.length !== items * STRIDE[c.to]) return `convert: output length ${out.length}, expected ${items * STRIDE[c.to]}`;
      const flags = a[1].gimbalLock instanceof Uint8Array ? a[1].gimbalLock : null;
      if (!c.nan && hasNonFinite(a[0])) return nonFiniteAccepted('convert');
      return batchOutputProblem(out, items, c, flags, 'convert');
    });
  }],
  // ----- applyRotations / composeRotations
  [6, () => {
    const n = chance(0.1) ? 0 : 1 + int(8);
    const nq = chance(0.4) ? 1 : chance(0.9) ? n : n + 1;
    const q = batchInput('quaternion', nq);
    const v = chance(0.9)
      ? Float64Array.from({ length: 3 * n + (chance(0.05) ? 1 : 0) }, () => (chance(0.95) ? uniform(-10, 10) : pick(SPECIAL)))
      : batchInput('rotationVector', n);
    const o = optsArg(['scalarFirst']);
    const opts = o && typeof o === 'object' && !Array.isArray(o) && Object.isExtensible(o) && chance(0.4)
      ? Object.assign(o, chance(0.5) ? { invalid: pick(['nan', 'throw', 'NaN', 3]) } : {},
        chance(0.3) ? { out: pick([new Float64Array(3 * n), new Float64Array(3 * n + 3), new Float32Array(3 * n), []]) } : {})
      : o;
    const a = arity([q, v, opts]);
    return M(rotkit, 'applyRotations', a, (out) => {
      const nan = a[2] !== null && typeof a[2] === 'object' && a[2].invalid === 'nan';
      if (!(out instanceof Float64Array)) return `applyRotations: result ${describe(out)}`;
      const vin = listValues(a[1]);
      if (vin.length % 3 !== 0) return `applyRotations: accepted ${vin.length} vector numbers`;
      // One vector is rotated by every quaternion.
      const one = vin.length === 3;
      const expected = one ? 3 * (listValues(a[0]).length / 4) : vin.length;
      if (out.length !== expected) return `applyRotations: output length ${out.length}, expected ${expected}`;
      if (a[2]?.out !== undefined && out !== a[2].out) return 'applyRotations: did not return opts.out';
      // (With no results the other side is not used at all.)
      if (!nan && out.length && (hasNonFinite(a[0]) || hasNonFinite(a[1]))) return nonFiniteAccepted('applyRotations');
      for (let i = 0; i < out.length / 3; i++) {
        const item = Array.from(out.subarray(3 * i, 3 * i + 3));
        if (nan && item.every(Number.isNaN)) continue;
        const p = rotatedVectorProblem(item, one ? vin : vin.slice(3 * i, 3 * i + 3), `applyRotations item ${i}`);
        if (p) return p;
      }
      return null;
    });
  }],
  [6, () => {
    const n = chance(0.1) ? 0 : 1 + int(8);
    const a0 = batchInput('quaternion', chance(0.3) ? 1 : n);
    const b0 = batchInput('quaternion', chance(0.3) ? 1 : chance(0.9) ? n : n + 2);
    const o = optsArg(['scalarFirst']);
    const opts = o && typeof o === 'object' && !Array.isArray(o) && Object.isExtensible(o) && chance(0.4)
      ? Object.assign(o, { invalid: pick(['nan', 'throw', 'nan', 'NaN']) }) : o;
    const a = arity([a0, b0, opts]);
    return M(rotkit, 'composeRotations', a, (out) => {
      const nan = a[2] !== null && typeof a[2] === 'object' && a[2].invalid === 'nan';
      if (!(out instanceof Float64Array)) return `composeRotations: result ${describe(out)}`;
      if (out.length % 4 !== 0) return `composeRotations: output length ${out.length}`;
      if (!nan && out.length && (hasNonFinite(a[0]) || hasNonFinite(a[1]))) return nonFiniteAccepted('composeRotations');
      for (let i = 0; i < out.length / 4; i++) {
        const item = Array.from(out.subarray(4 * i, 4 * i + 4));
        if (nan && item.every(Number.isNaN)) continue;
        const p = unitQuatProblem(item, `composeRotations item ${i}`, true, flagOf(a[2], 'scalarFirst'));
        if (p) return p;
      }
      return null;
    });
  }],
  // ----- Batch
  [4, () => {
    const cap = chance(0.8) ? int(9) : pick([-1, 1.5, NaN, Infinity, 2 ** 24 + 1, 1e308, -0, '4', 4n, null, undefined, {}, 2 ** 32 + 1]);
    const o = batchOpts('batch');
    const a = arity([cap, o]);
    return M(Batch, 'new', a, (b) => {
      if (!(b instanceof Batch)) return `new Batch: returned ${describe(b)}`;
      const c = conversionOf(a[1]);
      const p = checkSeqsAccepted(c, 'new Batch');
      if (p) return p;
      if (b.capacity !== a[0]) return `new Batch: capacity ${b.capacity}, asked for ${describe(a[0])}`;
      if (b.input.length !== a[0] * STRIDE[c.from]) return `new Batch: input length ${b.input.length}`;
      if (b.output.length !== a[0] * STRIDE[c.to]) return `new Batch: output length ${b.output.length}`;
      if (b.gimbalLock.length !== a[0]) return `new Batch: gimbalLock length ${b.gimbalLock.length}`;
      batchConfig.set(b, { ...c, capacity: a[0] });
      adopt('batch', b, `new Batch(${describe(a[0])}, ${describe(a[1])})`);
      return null;
    }, () => new Batch(...a));
  }],
  [6, () => {
    const self = selfOf('batch');
    const c = batchConfig.get(self);
    // Fill the input through the view (a fresh one: views detach when the
    // wasm memory grows).
    let filled = null;
    if (c && !freed.has(self)) {
      filled = [];
      for (let i = 0; i < c.capacity; i++) filled.push(...repItem(c.from));
      self.input.set(filled);
    }
    const cap = c ? c.capacity : 4;
    const count = chance(0.3) ? undefined : chance(0.8) ? int(cap + 1) : pick([cap + 1, -1, 0.5, NaN, Infinity, '1', 1n, null, {}, 2 ** 32]);
    const a = arity([count]);
    return {
      self, name: 'run', args: a,
      describeSelf: filled ? `((b) => (b.input.set(${describe(filled)}), b))(${describe(self)})` : null,
      invoke: () => self.run(...a),
      validate: (x) => {
        if (x !== undefined) return `run: returned ${describe(x)}`;
        if (!c) return null;
        const n = a[0] === undefined ? c.capacity : a[0];
        if (!c.nan && filled.slice(0, n * STRIDE[c.from]).some((v) => !Number.isFinite(v))) return nonFiniteAccepted('Batch.run');
        return batchOutputProblem(self.output, n, c, self.gimbalLock, 'Batch.run');
      },
    };
  }],
  [3, () => {
    const self = selfOf('batch'), g = pick(['input', 'output', 'gimbalLock', 'capacity']);
    return M(self, `get ${g}`, [], (v) => {
      const c = batchConfig.get(self);
      if (g === 'capacity') return numberProblem(v, 'capacity', 0, 2 ** 24);
      const T = g === 'gimbalLock' ? Uint8Array : Float64Array;
      if (!(v instanceof T)) return `get ${g}: ${describe(v)}`;
      if (c) {
        const expected = c.capacity * (g === 'input' ? STRIDE[c.from] : g === 'output' ? STRIDE[c.to] : 1);
        if (v.length !== expected) return `get ${g}: length ${v.length}, expected ${expected}`;
      }
      return null;
    }, () => self[g]);
  }],
  [1, () => {
    const self = selfOf('batch');
    return M(self, chance(0.8) || !Symbol.dispose ? 'free' : Symbol.dispose, arity([]), () => { freed.add(self); return null; });
  }],
];
const TOTAL_WEIGHT = OPS.reduce((s, [w]) => s + w, 0);
function drawOp() {
  let r = rand() * TOTAL_WEIGHT;
  for (const [w, make] of OPS) {
    r -= w;
    if (r < 0) return make();
  }
  return OPS[OPS.length - 1][1]();
}

function reproduction(call) {
  const self = call.describeSelf ?? (call.self === rotkit ? null : call.self === Rotation ? 'Rotation'
    : call.self === Quaternion ? 'Quaternion' : call.self === Batch ? 'Batch' : call.self === directx ? 'directx' : describe(call.self));
  const args = call.args.map((x) => describe(x)).join(', ');
  const name = typeof call.name === 'symbol' ? '[Symbol.dispose]' : call.name;
  if (name === 'new') return `new ${self}(${args})`;
  if (name === 'call') return `${self}(${args})`;
  if (name.startsWith('get ')) return `${self}.${name.slice(4)}`;
  if (self === null) return `${name}(${args})`;
  return `${self}.${name}(${args})`;
}

/** Runs one call; returns 'return' | 'TypeError' | 'RangeError' or a violation string. */
function runOne(call) {
  let result, error, threw = false;
  const t0 = performance.now();
  try {
    result = call.invoke();
  } catch (e) {
    threw = true;
    error = e;
  }
  const ms = performance.now() - t0;
  if (result !== null && typeof result === 'object') keepAlive.push(result);
  let outcome;
  if (threw) {
    const ok = (error instanceof TypeError || error instanceof RangeError)
      && typeof error.message === 'string' && error.message.trim().length > 0;
    if (ok) {
      outcome = error instanceof RangeError ? 'RangeError' : 'TypeError';
    } else {
      const kind = error?.constructor?.name ?? typeof error;
      const msg = error instanceof Error ? error.message : describe(error);
      outcome = { kind: `threw ${kind}`, detail: `threw ${kind}: ${JSON.stringify(msg)}` };
    }
  } else {
    let problem;
    try {
      problem = call.validate(result);
    } catch (e) {
      problem = `checking the result threw ${e?.constructor?.name}: ${e?.message}`;
    }
    outcome = problem ? { kind: problem.split(/[:(]/)[0].replace(/\d+/g, '#'), detail: problem } : 'return';
  }
  if (ms > SLOW_MS && typeof outcome === 'string') outcome = { kind: 'slow call', detail: `took ${ms.toFixed(0)} ms` };
  return outcome;
}

test(`fuzz: ${CALLS} seeded calls of the whole API (seed ${SEED}) return well-formed results or throw TypeError/RangeError`, { timeout: 300_000 }, (t) => {
  seedPools();
  const counts = { calls: 0, return: 0, TypeError: 0, RangeError: 0, violations: 0 };
  const perOp = new Map();
  const violations = new Map(); // kind -> { count, first repro }
  const t0 = performance.now();
  let previous = null;
  let reloads = 0;
  /** A known-good call: does the module still work? */
  const healthy = () => {
    try {
      const r = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]);
      const q = r.toQuaternion();
      r.free();
      const p = new Quaternion(1, 2, 3, 4); // four arguments
      const n = p.norm();
      p.free();
      if (n !== Math.sqrt(30)) return `new Quaternion(1, 2, 3, 4).norm() gave ${n}`;
      return Math.abs(Math.hypot(...q) - 1) < 1e-15 ? null : `a known-good conversion gave ${q}`;
    } catch (e) {
      return `a known-good call then threw ${e?.constructor?.name}: ${e?.message}`;
    }
  };
  const broken = (i, name, repro, detail) => {
    const key = `module broken after ${name}`;
    const v = violations.get(key);
    if (v) v.count++;
    else violations.set(key, { count: 1, detail: `the module stopped working: ${detail} (the damage may have built up over earlier calls)`, repro, index: i });
    counts.violations++;
    reloads++;
    load(true);
    for (const k of Object.keys(pools)) pools[k] = [];
    seedPools();
  };
  for (let i = 0; i < CALLS; i++) {
    let call;
    try {
      call = drawOp(); // may itself call rotkit (fresh objects to free, batch inputs)
    } catch (e) {
      broken(i, 'preparing a call', previous ?? '(none)', `preparing call ${i} threw ${e?.constructor?.name}: ${e?.message}`);
      continue;
    }
    const repro = reproduction(call); // before the call: it may free its objects
    previous = repro;
    const outcome = runOne(call);
    const name = `${call.self === rotkit ? '' : (call.self?.name ?? call.self?.constructor?.name ?? '?')}.${String(call.name)}`;
    const sick = healthy();
    if (sick) broken(i, name, repro, sick);
    counts.calls++;
    const op = perOp.get(name) ?? { calls: 0, returns: 0 };
    op.calls++;
    perOp.set(name, op);
    if (typeof outcome === 'string') {
      counts[outcome]++;
      if (outcome === 'return') op.returns++;
    } else {
      counts.violations++;
      const key = `${name}: ${outcome.kind}`;
      const v = violations.get(key);
      if (v) v.count++;
      else violations.set(key, { count: 1, detail: outcome.detail, repro, index: i });
    }
  }
  const seconds = (performance.now() - t0) / 1000;
  const summary = `fuzz summary (seed ${SEED}): ${counts.calls} calls in ${seconds.toFixed(1)} s: ${counts.return} returned, `
    + `${counts.TypeError} TypeErrors, ${counts.RangeError} RangeErrors, ${counts.violations} violations `
    + `(${violations.size} kinds); ${perOp.size} distinct functions/methods/getters; module reloaded ${reloads} times after breaking`;
  t.diagnostic(summary);

  // Every function, method and getter must have been exercised, and each
  // public one must have succeeded at least once (the fuzz is not all noise).
  const never = [...perOp].filter(([n, o]) => o.returns === 0 && !/Quaternion\.call|Rotation\.new/.test(n)).map(([n]) => n);
  const report = [...violations].map(([k, v]) => `  ${k} ×${v.count} (first at call ${v.index})\n    ${v.detail}\n    repro: ${v.repro}`);
  if (never.length) t.diagnostic(`never returned successfully: ${never.join(', ')}`);
  assert.ok(violations.size === 0, `${counts.violations} calls violated the contract (${violations.size} kinds):\n${report.join('\n')}`);
  assert.deepEqual(never, [], 'operations that never returned successfully');
  assert.ok(counts.calls >= 100_000 || process.env.ROTKIT_FUZZ_CALLS, 'at least 100,000 calls');
});

test('fuzz: the module still converts correctly after the whole run', () => {
  // The instance that went through the fuzz from the start.
  const { Rotation, Quaternion, Batch, directx, convert } = original;
  // The seed article's example: intrinsic ZYX (45°, 90°, 0°) is the
  // quaternion (w, x, y, z) = (0.6533, −0.2706, 0.6533, 0.2706), exactly
  // qz(45°)·qy(90°).
  let r, wxyz;
  try {
    r = keep(Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }));
    wxyz = Array.from(r.toQuaternion({ scalarFirst: true }));
  } catch (e) {
    assert.fail(`the module instance that went through the fuzz no longer works: Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }).toQuaternion({ scalarFirst: true }) threw ${e?.constructor?.name}: ${e?.message}`);
  }
  const c = Math.cos(PI / 8), s = Math.sin(PI / 8), h = Math.SQRT1_2;
  const exact = [c * h, -s * h, c * h, s * h];
  for (let i = 0; i < 4; i++) {
    assert.ok(Math.abs(wxyz[i] - [0.6533, -0.2706, 0.6533, 0.2706][i]) < 5e-5, `component ${i}: ${wxyz}`);
    assert.ok(Math.abs(wxyz[i] - exact[i]) <= 4e-16, `component ${i}: ${wxyz[i]} vs exact ${exact[i]}`);
  }
  const e = r.toEuler('ZYX', { degrees: true });
  assert.equal(e.gimbalLock, true);
  assert.ok(Math.abs(e.angles[0] - 45) < 1e-12 && Math.abs(e.angles[1] - 90) < 1e-12 && e.angles[2] === 0, `${e.angles}`);
  const p = keep(keep(keep(new Quaternion(1, 1, 3, 2)).mul(keep(new Quaternion(1, 1, 0, 2)))).mul(keep(new Quaternion(1, 1, 1, 1))));
  assert.deepEqual(Array.from(p.toArray({ scalarFirst: true })), [-12, 4, 14, 2]);
  const batch = convert(new Float64Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]), { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true });
  assert.ok(Math.abs(batch[3] - 90) < 1e-12 && batch.every((x, i) => i === 3 || Math.abs(x) < 1e-12), `${batch}`);
  const b = keep(new Batch(1, { from: 'euler', to: 'quaternion', seq: 'ZYX', degrees: true, scalarFirst: true }));
  b.input.set([45, 90, 0]);
  b.run(1);
  assert.ok(b.output.every((x, i) => Math.abs(x - exact[i]) <= 4e-16), `${b.output}`);
  b.free();
  const m = directx.matrixRotationX(PI / 2);
  assert.ok(Math.abs(m[6] - 1) < 1e-15, `${m}`);
});

// Calls on freed objects, many of them: each must be a TypeError and leave
// the module working (the fuzz above makes such calls at random; this is the
// same thing, deterministic and concentrated).
test('fuzz: 5,000 calls on freed objects each throw a TypeError and leave the module working', () => {
  load(true);
  const r = keep(Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]));
  const q = keep(new Quaternion(1, 2, 3, 4));
  const b = keep(new Batch(2, { from: 'quaternion', to: 'matrix' }));
  r.free();
  q.free();
  b.free();
  const calls = [
    ['rotation.toQuaternion()', () => r.toQuaternion()],
    ["rotation.toEuler('ZYX')", () => r.toEuler('ZYX')],
    ['rotation.toMatrix()', () => r.toMatrix()],
    ['rotation.apply([1, 2, 3])', () => r.apply([1, 2, 3])],
    ['quaternion.toArray()', () => q.toArray()],
    ['quaternion.scale(2)', () => q.scale(2)],
    ['batch.run(1)', () => b.run(1)],
    ['batch.input', () => b.input],
    ['Object.create(Rotation.prototype).toQuaternion()', () => Object.create(Rotation.prototype).toQuaternion()],
  ];
  const failures = [];
  for (let i = 0; i < 5000; i++) {
    const [what, call] = calls[i % calls.length];
    try {
      call();
      failures.push(`call ${i}: ${what} on a freed object returned`);
    } catch (e) {
      if (!(e instanceof TypeError) || !e.message) failures.push(`call ${i}: ${what} threw ${e?.constructor?.name}: ${e?.message}`);
    }
    if (i % 50 === 49) {
      try {
        const x = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]);
        x.toQuaternion();
        x.free();
      } catch (e) {
        failures.push(`after ${i + 1} calls on freed objects a known-good call threw ${e?.constructor?.name}: ${e?.message}`);
      }
    }
    if (failures.length) break;
  }
  assert.deepEqual(failures, []);
});

// Methods called with an object of another rotkit class as `this` (e.g.
// `Batch.prototype.run.call(rotation)`, a method detached from its object):
// each class's private fields reject a foreign object before anything
// reaches wasm. Checked separately and last, once the module is no longer
// needed, in case a confused call corrupted wasm memory.
test('fuzz: methods called on an object of another rotkit class throw a TypeError or return a well-formed result', () => {
  load(true);
  const make = {
    Rotation: () => keep(Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3])),
    Quaternion: () => keep(new Quaternion(1, 2, 3, 4)),
    Batch: () => keep(new Batch(2, { from: 'euler', to: 'quaternion', seq: 'ZYX' })),
    directx: () => Object.create(directx.prototype),
  };
  const recipe = {
    Rotation: "Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3])",
    Quaternion: 'new Quaternion(1, 2, 3, 4)',
    Batch: "new Batch(2, { from: 'euler', to: 'quaternion', seq: 'ZYX' })",
    directx: 'Object.create(directx.prototype)',
  };
  const methods = [
    ['Rotation', 'toQuaternion', [], (q) => unitQuatProblem(q, 'toQuaternion', true)],
    ['Rotation', 'toMatrix', [], (m) => rotationMatrixProblem(m, 'toMatrix')],
    ['Rotation', 'toEuler', ['ZYX'], (res) => eulerResultProblem(res, 'ZYX', false)],
    ['Rotation', 'toAxisAngle', [], (res) => axisAngleResultProblem(res, false, 'toAxisAngle')],
    ['Rotation', 'toRotationVector', [], (v) => rotationVectorProblem(v, false, 'toRotationVector')],
    ['Rotation', 'inverse', [], (r) => rotationProblem(r, 'inverse')],
    ['Rotation', 'apply', [[1, 2, 3]], (v) => rotatedVectorProblem(v, [1, 2, 3], 'apply')],
    ['Rotation', 'multiply', [remember(make.Rotation(), recipe.Rotation)], (r) => rotationProblem(r, 'multiply')],
    ['Quaternion', 'norm', [], (x) => numberProblem(x, 'norm', 0)],
    ['Quaternion', 'toArray', [], (v) => finiteList(v, 4, 'toArray')],
    ['Quaternion', 'normalize', [], (q) => quaternionProblem(q, 'normalize')],
    ['Quaternion', 'toRotation', [], (r) => rotationProblem(r, 'toRotation')],
    ['Quaternion', 'mul', [remember(make.Quaternion(), recipe.Quaternion)], (q) => quaternionProblem(q, 'mul')],
    ['Batch', 'run', [1], (x) => (x === undefined ? null : `run returned ${describe(x)}`)],
    ['Batch', 'get input', [], (v) => (v instanceof Float64Array ? null : 'input')],
    ['Batch', 'get capacity', [], (x) => numberProblem(x, 'capacity', 0, 2 ** 24)],
  ];
  const classes = { Rotation, Quaternion, Batch };
  const failures = [];
  for (const [cls, name, args, validate] of methods) {
    for (const other of Object.keys(make)) {
      if (other === cls) continue;
      const self = make[other]();
      const proto = classes[cls].prototype;
      const fn = name.startsWith('get ')
        ? Object.getOwnPropertyDescriptor(proto, name.slice(4)).get
        : proto[name];
      const repro = name.startsWith('get ')
        ? `Object.getOwnPropertyDescriptor(${cls}.prototype, '${name.slice(4)}').get.call(${recipe[other]})`
        : `${cls}.prototype.${name}.call(${recipe[other]}${args.length ? `, ${args.map((a) => describe(a)).join(', ')}` : ''})`;
      const outcome = runOne({ invoke: () => fn.apply(self, args), validate });
      if (typeof outcome !== 'string') failures.push(`${repro}: ${outcome.detail}`);
    }
  }
  assert.ok(failures.length === 0, `${failures.length} calls with a foreign this violated the contract:\n  ${failures.join('\n  ')}`);
});
