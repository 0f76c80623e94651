// Hostile callers: arguments built to break the façade (js/index.js) rather
// than to use it. Each test pins a defect an attacker-minded review found in
// an earlier version, and fails if it comes back:
//   1. re-entrancy: getters (and setters) that call rotkit while rotkit reads
//      (or writes) them must not change the outer call's result, bit for bit;
//   2. typed arrays whose `length` lies (an own property, a subclass getter),
//      or that lie about their `buffer` or override `set`: the real length is
//      used, and no live Batch's data is ever overwritten;
//   3. a Proxy whose `length` changes between reads: read once, refused fast
//      (the `get` traps are counted, not timed);
//   4. what the engine throws (revoked Proxies, frozen arrays, detached
//      buffers, foreign `this`, throwing getters) comes out as rotkit's own
//      TypeError or RangeError naming the parameter (table below);
//   5. options: misspelt keys, a polluted Object.prototype, getters read once,
//      options that do nothing, non-plain objects;
//   6. million-character strings give short messages;
//   7. a view kept after Batch.free() cannot reach another Batch's data;
//   8. exact identities: equals(r, 0), angleTo(r), slerp(…, 1), empty
//      batches, exact zeros, huge quaternions;
//   9. 100,000 tiny Batches freed in random order, then allocated again;
//  10. an empty sequence is refused, also as a fresh instance's first;
//  11. convert's chunks into an out or gimbalLock on the input's buffer;
//  12. a typed array's species (own constructor, subclass) is never run;
//  13. views left out of bounds by a shrunk resizable ArrayBuffer;
//  14. accessors for indices on Array.prototype;
//  15. a replaced Array.prototype[Symbol.iterator], or typed arrays' iterator;
//  16. a subarray of a Batch view keeps the Batch's memory alive, as the view does;
//  17. accessors on Array.prototype and Object.prototype for the indices and names of
//      the toolkit's results and of the core's refusals: the same result, or a
//      TypeError saying so, never a result with parts missing;
//  18. built-ins a page replaces after rotkit loaded (Array.prototype.map, forEach,
//      reduce and indexOf, TypedArray.prototype.set and slice), and a typed array's
//      species where the toolkit tiles one vector;
//  19. a stack that runs out inside a call, which leaves its object held for good:
//      the shared chunk buffers are taken anew;
//  20. exceptions that pass through wasm frames (stack overflows, a page's throwing
//      setter) thousands of times: the shadow stack is set back, later calls work;
//  21. a Symbol.species or constructor a page sets on Float64Array or Uint8Array:
//      the right result or a TypeError saying so, never other memory's numbers;
//  22. Map.prototype and WeakSet.prototype methods a page replaces after rotkit loaded;
//  23. out and gimbalLock on two SharedArrayBuffer objects of one memory (and of two);
//  24. a page's setter that calls rotkit while a frame's refusal is built;
//  25. a Batch whose call ran out of stack: a TypeError saying so, and its
//      collection ends no process;
//  26. the toolkit's frame and preset caches under a replaced Map.prototype,
//      eulerSequences() under a species;
//  27. the toolkit's own ways in: a base class swapped under Slerp or
//      RotationSpline (which would be handed the module's token), a
//      Map.prototype.forEach that skips required options, a Proxy array whose
//      length is 2.5 or NaN, an Object.prototype.item that made every refusal
//      a batch item's, a Set.prototype.has that let unknown keys through.
// No assertion is about time; the cases are seeded (mulberry32).

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import v8 from 'node:v8';
import vm from 'node:vm';
import { spawnSync } from 'node:child_process';
import { mulberry32, randomQuat, quatToMatrix, ALL_SEQS } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const rotkit = require('../../pkg');
const { Rotation, Quaternion, Batch, convert, applyRotations, composeRotations, analyzeMatrix, directx } = rotkit;

// ---- helpers ------------------------------------------------------------

/** The bits of a number, so that -0, NaN payloads and ulps all count. */
const bits = (x) => new BigUint64Array(Float64Array.of(x).buffer)[0];

/** A result as plain data: Rotations and Quaternions as their arrays. */
function plain(v) {
  if (v instanceof Rotation) return { rotation: v.toQuaternion() };
  if (v instanceof Quaternion) return { quaternion: v.toArray() };
  if (ArrayBuffer.isView(v)) return { [v.constructor.name]: Array.from(v) };
  if (Array.isArray(v)) return v.map(plain);
  if (v !== null && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}

/** Deep equality where numbers must be equal bit for bit. */
function assertSameBits(actual, expected, label) {
  const a = plain(actual);
  const e = plain(expected);
  const walk = (x, y, path) => {
    if (typeof y === 'number') {
      assert.equal(typeof x, 'number', `${label}: ${path} is not a number`);
      assert.ok(bits(x) === bits(y), `${label}: ${path} is ${x}, expected ${y} (bit for bit)`);
    } else if (y !== null && typeof y === 'object') {
      assert.ok(x !== null && typeof x === 'object', `${label}: ${path} is not an object`);
      assert.deepEqual(Object.keys(x), Object.keys(y), `${label}: ${path} keys`);
      for (const k of Object.keys(y)) walk(x[k], y[k], `${path}.${k}`);
    } else {
      assert.equal(x, y, `${label}: ${path}`);
    }
  };
  walk(a, e, 'result');
}

/** The result of `fn`, or the error it threw, as comparable data. */
function outcome(fn) {
  try {
    return { value: plain(fn()) };
  } catch (e) {
    return { error: e?.constructor?.name, message: String(e?.message) };
  }
}

/**
 * `fn` throws rotkit's own TypeError or RangeError (it has a `kind`, which
 * engine errors do not) whose message starts with the parameter `re`
 * matches; returns the error.
 */
function assertRefuses(fn, re, label, Class) {
  let err;
  try {
    fn();
  } catch (e) {
    err = e;
  }
  assert.ok(err !== undefined, `${label}: nothing was thrown`);
  assert.ok(err instanceof TypeError || err instanceof RangeError,
    `${label}: expected a TypeError or RangeError, got ${err?.constructor?.name}: ${String(err?.message)}`);
  if (Class) assert.ok(err instanceof Class, `${label}: expected ${Class.name}, got ${err.constructor.name}: ${err.message}`);
  assert.match(err.message, re, `${label}: the message should start with the parameter's name`);
  assert.equal(typeof err.kind, 'string', `${label}: the engine's own error came through: ${err.message}`);
  return err;
}

/** Runs a table of cases, reporting every failure together. */
function runTable(cases, check) {
  const failures = [];
  for (const c of cases) {
    try {
      check(c);
    } catch (e) {
      const first = e.message.split('\n')[0];
      failures.push(first.startsWith(`${c[0]}:`) ? first : `${c[0]}: ${first}`);
    }
  }
  if (failures.length) assert.fail(`${failures.length} of ${cases.length} cases failed:\n  ${failures.join('\n  ')}`);
}

/** The ArrayBuffer of the whole wasm memory (as of now: it may grow). */
function wasmMemory() {
  // Left to the garbage collector: free() would detach the view's buffer.
  return new Batch(1, { from: 'quaternion', to: 'quaternion' }).input.buffer;
}

/** A typed array on an ArrayBuffer that has been transferred away. */
function detached(Kind, n) {
  const a = new Kind(n);
  structuredClone(a.buffer, { transfer: [a.buffer] });
  assert.equal(a.length, 0);
  return a;
}

/**
 * Writes `value` into every element of `view`, by index: a view whose
 * memory grew since is detached (length 0), and `fill` would throw on it.
 */
function scribble(view, value) {
  for (let i = 0; i < view.length; i++) view[i] = value;
}

function revoked() {
  const { proxy, revoke } = Proxy.revocable([], {});
  revoke();
  return proxy;
}

const randomQuats = (rand, n) => {
  const q = new Float64Array(4 * n);
  for (let i = 0; i < 4 * n; i++) q[i] = 2 * rand() - 1;
  return q;
};

/** A rotation matrix (9 numbers) of a random rotation. */
const randomMatrix = (rand) => Rotation.fromQuaternion(randomQuat(rand)).toMatrix();

/** A good run of the whole API: the module still works. */
function assertStillWorks(label) {
  const q = [0.1, -0.2, 0.3, 0.9];
  const r = Rotation.fromQuaternion(q);
  const back = Rotation.fromMatrix(r.toMatrix());
  assert.ok(back.angleTo(r) < 1e-15, `${label}: fromMatrix(toMatrix) broken`);
  const angles = r.toEuler('ZYX').angles;
  assert.ok(Rotation.fromEuler('ZYX', angles).angleTo(r) < 1e-15, `${label}: Euler broken`);
  const n = 100000;
  const input = randomQuats(mulberry32(77), n);
  const m = convert(input, { from: 'quaternion', to: 'matrix' });
  assert.equal(m.length, 9 * n, `${label}: convert of ${n} items`);
  for (const i of [0, 1, 4567, n - 1]) {
    assertSameBits(Array.from(m.subarray(9 * i, 9 * i + 9)), Rotation.fromQuaternion(input.subarray(4 * i, 4 * i + 4)).toMatrix(),
      `${label}: convert item ${i}`);
  }
}

// ---- 1. re-entrancy ---------------------------------------------------------

/** Calls of every kind, for getters to make while rotkit reads them. */
const NESTED = [
  ['fromQuaternion', () => Rotation.fromQuaternion([0, 1, 0, 0]).toQuaternion()],
  ['fromEuler+toMatrix', () => Rotation.fromEuler('ZYX', [1, 2, 3]).toMatrix()],
  ['fromMatrix', () => Rotation.fromMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]).toAxisAngle()],
  ['toEuler', () => Rotation.fromQuaternion([1, 2, 3, 4]).toEuler('zxz', { degrees: true })],
  ['fromAxisAngle+apply', () => Rotation.fromAxisAngle([1, 1, 0], 2).apply([7, 8, 9])],
  ['multiply/slerp', () => Rotation.fromRotationVector([1, 0, 0]).multiply(Rotation.identity()).slerp(Rotation.fromQuaternion([0, 0, 1, 0]), 0.3)],
  ['Quaternion', () => new Quaternion(1, 2, 3, 4).mul(new Quaternion(5, 6, 7, 8)).exp().log().toArray()],
  ['directx', () => directx.matrixRotationQuaternion(directx.quaternionRotationRollPitchYaw(1, 2, 3))],
  ['analyzeMatrix', () => analyzeMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2])],
  ['convert', () => convert(new Float64Array([0, 0, 1, 1, 1, 2, 3, 4]), { from: 'quaternion', to: 'euler', seq: 'XYZ' })],
  ['convert, growing', () => convert(new Float64Array(4 * 20000).fill(0.5), { from: 'quaternion', to: 'matrix' })],
  ['applyRotations/composeRotations', () => {
    applyRotations(new Float64Array([0, 0, 1, 1]), new Float64Array([1, 2, 3, 4, 5, 6]));
    composeRotations(new Float64Array([0, 0, 1, 1]), new Float64Array([1, 0, 0, 1, 0, 1, 0, 1]));
  }],
  ['Batch.run', () => {
    const b = new Batch(3, { from: 'euler', to: 'quaternion', seq: 'ZXY', degrees: true });
    b.input.set([10, 20, 30, 40, 50, 60, 70, 80, 90]);
    b.run();
    b.runOne();
    const out = Array.from(b.output);
    b.free();
    return out;
  }],
  ['an error thrown and caught', () => {
    for (const bad of [
      () => Rotation.fromQuaternion([0, 0, 0, 0]),
      () => Rotation.fromEuler('ZZZ', [1, 2, 3]),
      () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1]),
      () => convert(new Float64Array([0, 0, 0, 0, 0, 0, 0, 1]), { from: 'quaternion', to: 'matrix' }),
      () => new Quaternion(1e308, 1e308, 0, 0).mul(new Quaternion(1e308, 0, 0, 0)),
      () => Rotation.fromEuler('ZYX', [1, 2, 3], { degree: true }),
    ]) {
      try {
        bad();
      } catch {
        // expected
      }
    }
  }],
];

/** One to three nested calls, chosen by `rand`; `log` collects their names. */
function nestedCalls(rand, log) {
  const picks = Array.from({ length: 1 + Math.floor(3 * rand()) }, () => NESTED[Math.floor(rand() * NESTED.length)]);
  return () => {
    for (const [name, fn] of picks) {
      log.push(name);
      fn();
    }
  };
}

/** `values` as an array whose index `i` is a getter calling `nested` first. */
function hostileArray(values, i, nested, counter) {
  const a = Array.from(values);
  Object.defineProperty(a, i, {
    get() {
      counter.reads += 1;
      nested();
      return values[i];
    },
    enumerable: true,
  });
  return a;
}

/** `opts` as an object whose `key` is a getter calling `nested` first. */
function hostileOptions(opts, key, nested, counter) {
  const o = { ...opts };
  Object.defineProperty(o, key, {
    get() {
      counter.reads += 1;
      nested();
      return opts[key];
    },
    enumerable: true,
  });
  return o;
}

/**
 * Outer calls: given `rand`, each returns [label, plainCall, hostileCall]
 * where hostileCall(wrap) is the same call with one argument wrapped; wrap
 * is hostileArray or hostileOptions with the nested calls bound.
 */
const OUTER = [
  (rand) => {
    const q = randomQuat(rand);
    const i = Math.floor(4 * rand());
    return [`fromQuaternion q[${i}]`, () => Rotation.fromQuaternion(q), (arr) => Rotation.fromQuaternion(arr(q, i))];
  },
  (rand) => {
    const q = randomQuat(rand);
    const scalarFirst = rand() < 0.5;
    return ['fromQuaternion opts.scalarFirst', () => Rotation.fromQuaternion(q, { scalarFirst }),
      (_, opt) => Rotation.fromQuaternion(q, opt({ scalarFirst }, 'scalarFirst'))];
  },
  (rand) => {
    const seq = ALL_SEQS[Math.floor(rand() * ALL_SEQS.length)];
    const angles = [6 * rand() - 3, 3 * rand() - 1.5, 6 * rand() - 3];
    const i = Math.floor(3 * rand());
    return [`fromEuler ${seq} angles[${i}]`, () => Rotation.fromEuler(seq, angles), (arr) => Rotation.fromEuler(seq, arr(angles, i))];
  },
  (rand) => {
    const angles = [360 * rand() - 180, 180 * rand() - 90, 360 * rand() - 180];
    return ['fromEuler opts.degrees', () => Rotation.fromEuler('zyx', angles, { degrees: true }),
      (_, opt) => Rotation.fromEuler('zyx', angles, opt({ degrees: true }, 'degrees'))];
  },
  (rand) => {
    const m = randomMatrix(rand);
    const i = Math.floor(9 * rand());
    return [`fromMatrix m[${i}]`, () => Rotation.fromMatrix(m), (arr) => Rotation.fromMatrix(arr(m, i))];
  },
  (rand) => {
    const m = randomMatrix(rand);
    const rows = [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
    const j = Math.floor(3 * rand());
    const k = Math.floor(3 * rand());
    return [`fromMatrix rows m[${j}][${k}]`, () => Rotation.fromMatrix(rows),
      (arr) => Rotation.fromMatrix(rows.map((row, jj) => (jj === j ? arr(row, k) : row)))];
  },
  (rand) => {
    const m = randomMatrix(rand);
    const rows = [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
    const j = Math.floor(3 * rand());
    return [`fromMatrix rows m[${j}] (the row itself)`, () => Rotation.fromMatrix(rows), (arr) => Rotation.fromMatrix(arr(rows, j))];
  },
  (rand) => {
    const m = randomMatrix(rand).map((x) => x * 1.001);
    return ['fromMatrix opts.orthonormalize', () => Rotation.fromMatrix(m, { orthonormalize: true }),
      (_, opt) => Rotation.fromMatrix(m, opt({ orthonormalize: true }, 'orthonormalize'))];
  },
  (rand) => {
    const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const angle = 7 * rand() - 3.5;
    const i = Math.floor(3 * rand());
    return [`fromAxisAngle axis[${i}]`, () => Rotation.fromAxisAngle(axis, angle), (arr) => Rotation.fromAxisAngle(arr(axis, i), angle)];
  },
  (rand) => {
    const v = [3 * rand(), -2 * rand(), rand()];
    const i = Math.floor(3 * rand());
    return [`fromRotationVector v[${i}]`, () => Rotation.fromRotationVector(v), (arr) => Rotation.fromRotationVector(arr(v, i))];
  },
  (rand) => {
    const r = Rotation.fromQuaternion(randomQuat(rand));
    const v = [10 * rand() - 5, 10 * rand() - 5, 10 * rand() - 5];
    const i = Math.floor(3 * rand());
    return [`apply v[${i}]`, () => r.apply(v), (arr) => r.apply(arr(v, i))];
  },
  (rand) => {
    const r = Rotation.fromQuaternion(randomQuat(rand));
    const seq = ALL_SEQS[Math.floor(rand() * ALL_SEQS.length)];
    return [`toEuler ${seq} opts.degrees`, () => r.toEuler(seq, { degrees: true }),
      (_, opt) => r.toEuler(seq, opt({ degrees: true }, 'degrees'))];
  },
  (rand) => {
    const r = Rotation.fromQuaternion(randomQuat(rand));
    return ['toAxisAngle opts.degrees', () => r.toAxisAngle({ degrees: true }), (_, opt) => r.toAxisAngle(opt({ degrees: true }, 'degrees'))];
  },
  (rand) => {
    // An out array whose element i is a setter calling rotkit: the nine
    // numbers written must still be this rotation's matrix.
    const r = Rotation.fromQuaternion(randomQuat(rand));
    const i = Math.floor(9 * rand());
    return [`toMatrix out[${i}] setter`, () => r.toMatrix(), (_, __, nested, counter) => {
      const out = new Array(9).fill(0);
      let stored = 0;
      Object.defineProperty(out, i, {
        get: () => stored,
        set(v) {
          counter.reads += 1;
          nested();
          stored = v;
        },
        enumerable: true,
      });
      assert.equal(r.toMatrix(out), out);
      return Array.from(out);
    }];
  },
  (rand) => {
    const q1 = randomQuat(rand);
    const q2 = randomQuat(rand);
    const i = Math.floor(4 * rand());
    return [`directx.quaternionMultiply q2[${i}]`, () => directx.quaternionMultiply(q1, q2),
      (arr) => directx.quaternionMultiply(q1, arr(q2, i))];
  },
  (rand) => {
    const m = randomMatrix(rand).map((x) => x * (1 + rand()));
    const i = Math.floor(9 * rand());
    return [`analyzeMatrix m[${i}]`, () => analyzeMatrix(m), (arr) => analyzeMatrix(arr(m, i))];
  },
  (rand) => {
    const q = randomQuat(rand).map((x) => x * 10);
    const i = Math.floor(4 * rand());
    return [`Quaternion.fromArray a[${i}]`, () => Quaternion.fromArray(q).log(), (arr) => Quaternion.fromArray(arr(q, i)).log()];
  },
  (rand) => {
    const input = randomQuats(rand, 5);
    const opts = { from: 'quaternion', to: 'euler', seq: ALL_SEQS[Math.floor(rand() * ALL_SEQS.length)], degrees: rand() < 0.5 };
    const key = Object.keys(opts)[Math.floor(rand() * 4)];
    return [`convert opts.${key}`, () => convert(input, opts), (_, opt) => convert(input, opt(opts, key))];
  },
  (rand) => {
    const input = randomQuats(rand, 5);
    const opts = { from: 'quaternion', to: 'euler', seq: 'YXZ', out: new Float64Array(15), gimbalLock: new Uint8Array(5) };
    const key = ['out', 'gimbalLock', 'to'][Math.floor(3 * rand())];
    return [`convert opts.${key} (out, gimbalLock)`, () => {
      const o = { ...opts, out: new Float64Array(15), gimbalLock: new Uint8Array(5) };
      convert(input, o);
      return [o.out, o.gimbalLock];
    }, (_, opt) => {
      const o = { ...opts, out: new Float64Array(15), gimbalLock: new Uint8Array(5) };
      convert(input, opt(o, key));
      return [o.out, o.gimbalLock];
    }];
  },
  (rand) => {
    const input = randomQuats(rand, 4);
    const opts = { from: 'quaternion', to: 'axisAngle', degrees: true, scalarFirst: true };
    const key = Object.keys(opts)[Math.floor(4 * rand())];
    const run = (o) => {
      const b = new Batch(4, o);
      b.input.set(input);
      b.run();
      const out = Array.from(b.output);
      b.free();
      return out;
    };
    return [`new Batch opts.${key}`, () => run(opts), (_, opt) => run(opt(opts, key))];
  },
];

test('1. re-entrancy: getters and setters that call rotkit do not change the outer result, bit for bit', () => {
  const rand = mulberry32(0x5eed01);
  const failures = [];
  const CASES = 1500;
  for (let c = 0; c < CASES; c++) {
    const make = OUTER[c % OUTER.length];
    const [label, plainCall, hostileCall] = make(rand);
    const log = [];
    const nested = nestedCalls(rand, log);
    const counter = { reads: 0 };
    const expected = outcome(plainCall);
    const got = outcome(() => hostileCall(
      (values, i) => hostileArray(values, i, nested, counter),
      (opts, key) => hostileOptions(opts, key, nested, counter),
      nested,
      counter,
    ));
    try {
      assert.ok(expected.value !== undefined, `the plain call failed: ${expected.message}`);
      assertSameBits(got, expected, 'result');
      assert.equal(counter.reads, 1, 'the hostile element was read (or written) exactly once');
    } catch (e) {
      failures.push(`case ${c} ${label}, nested ${log.join(', ')}: ${e.message.split('\n')[0]}`);
    }
  }
  if (failures.length) assert.fail(`${failures.length} of ${CASES} cases failed:\n  ${failures.slice(0, 25).join('\n  ')}`);
  assertStillWorks('after the re-entrancy cases');
});

test('1. re-entrancy: a nested call that fails inside a getter is the getter\'s error, not one about the outer call\'s arguments', () => {
  const good = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1]);
  const opts = { from: 'quaternion', get to() { convert(new Float64Array(4), { from: 'quaternion', to: 'matrix' }); return 'matrix'; } };
  assert.throws(() => convert(good, opts), (e) => e instanceof TypeError && e.kind === 'unreadable' && e.param === 'opts.to' && e.item === undefined &&
    /^opts\.to could not be read: /.test(e.message) && e.cause?.param === 'input' && e.cause?.item === 0);
  const q = [0, 0, 0, 1];
  Object.defineProperty(q, 0, { get() { Rotation.fromEuler('XXY', [0, 0, 0]); return 0; } });
  assert.throws(() => Rotation.fromQuaternion(q), (e) => e instanceof TypeError && e.kind === 'unreadable' && e.param === 'q' && e.cause?.param === 'seq');
  // rotkit's own refusal of the argument itself still comes through as it is.
  assert.throws(() => Rotation.fromQuaternion([0, 0, 'x', 1]), (e) => e instanceof TypeError && e.kind !== 'unreadable' && /^q/.test(e.param));
});

test('1. re-entrancy: a getter that frees the rotation being used never gives another result', () => {
  const r = Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]);
  const expected = r.apply([1, 2, 3]);
  const victim = Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]);
  const v = hostileArray([1, 2, 3], 1, () => victim.free(), { reads: 0 });
  const got = outcome(() => victim.apply(v));
  if (got.error === undefined) assertSameBits(got.value, expected, 'apply on a rotation freed while reading v');
  else {
    assert.equal(got.error, 'TypeError', got.message);
    assert.match(got.message, /^this\b.*freed/);
  }
});

// ---- 2. typed arrays that lie ---------------------------------------------

/** `a` with an own `length` property claiming `claim`. */
function ownLength(a, claim) {
  Object.defineProperty(a, 'length', { value: claim });
  return a;
}

/** `a` as an instance of a subclass whose `length` getter claims `claim`. */
function subclassLength(a, claim) {
  const Base = Object.getPrototypeOf(a).constructor;
  const Liar = class extends Base {
    get length() {
      return claim;
    }
  };
  return new Liar(a);
}

test('2. typed arrays whose length lies: the real length is used (or refused naming the parameter); no Batch data is touched', () => {
  const rand = mulberry32(0x5eed02);
  // A live Batch with known data, checked at the end.
  const guard = new Batch(64, { from: 'quaternion', to: 'matrix' });
  const guardInput = randomQuats(rand, 64);
  guard.input.set(guardInput);
  guard.run();
  const guardOutput = Array.from(guard.output);

  const liars = [
    ['own length +40', (a) => ownLength(a, a.length + 40)],
    ['own length 1e9', (a) => ownLength(a, 1e9)],
    ['own length 0', (a) => ownLength(a, 0)],
    ['own length -1', (a) => ownLength(a, a.length - 1)],
    ['own length NaN', (a) => ownLength(a, NaN)],
    ['subclass length +4', (a) => subclassLength(a, a.length + 4)],
    ['subclass length 2^32', (a) => subclassLength(a, 2 ** 32)],
    ['subclass length 1', (a) => subclassLength(a, 1)],
  ];
  const q5 = randomQuats(rand, 5);
  const q1 = randomQuats(rand, 1);
  const v5 = new Float64Array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]);
  const m9 = randomMatrix(rand);
  const calls = [
    // [label, the call given its array(s) transformed by `lie`, parameter]
    ['convert input', (lie) => convert(lie(q5.slice()), { from: 'quaternion', to: 'matrix' }), /^input\b/],
    ['convert input (Float32Array)', (lie) => convert(lie(new Float32Array(q5)), { from: 'quaternion', to: 'rotationVector' }), /^input\b/],
    ['convert opts.out', (lie) => {
      const out = lie(new Float64Array(45));
      convert(q5, { from: 'quaternion', to: 'matrix', out });
      return Float64Array.from({ length: 45 }, (_, i) => out[i]);
    }, /^opts\.out\b/],
    ['convert opts.gimbalLock', (lie) => {
      const gimbalLock = lie(new Uint8Array(5));
      const out = convert(q5, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock });
      return [out, Uint8Array.from({ length: 5 }, (_, i) => gimbalLock[i])];
    }, /^opts\.gimbalLock\b/],
    ['convert input, 7 numbers', (lie) => convert(lie(q5.slice(0, 7)), { from: 'quaternion', to: 'matrix' }), /^input\b/],
    ['applyRotations quaternions', (lie) => applyRotations(lie(q5.slice()), v5), /^quaternions\b/],
    ['applyRotations vectors', (lie) => applyRotations(q1, lie(v5.slice())), /^vectors\b/],
    ['applyRotations opts.out', (lie) => {
      const out = lie(new Float64Array(15));
      applyRotations(q5, v5, { out });
      return Float64Array.from({ length: 15 }, (_, i) => out[i]);
    }, /^opts\.out\b/],
    ['composeRotations a', (lie) => composeRotations(lie(q5.slice()), q5), /^a\b/],
    ['composeRotations b', (lie) => composeRotations(q1, lie(q5.slice())), /^b\b/],
    ['composeRotations a and b', (lie) => composeRotations(lie(q5.slice()), lie(q1.slice())), /^[ab]\b/],
    ['toMatrix(out) Float64Array(9)', (lie) => {
      const out = lie(new Float64Array(9));
      Rotation.fromQuaternion(q1).toMatrix(out);
      return Float64Array.from({ length: 9 }, (_, i) => out[i]);
    }, /^out\b/],
    ['toMatrix(out) Float32Array(3)', (lie) => {
      const out = lie(new Float32Array(3));
      Rotation.fromQuaternion(q1).toMatrix(out);
      return Array.from({ length: 3 }, (_, i) => out[i]);
    }, /^out\b/],
    ['fromQuaternion Float64Array(4)', (lie) => Rotation.fromQuaternion(lie(q1.slice())), /^q\b/],
    ['fromQuaternion Float64Array(3)', (lie) => Rotation.fromQuaternion(lie(q1.slice(0, 3))), /^q\b/],
    ['fromQuaternion Float32Array(8)', (lie) => Rotation.fromQuaternion(lie(new Float32Array(8).fill(1))), /^q\b/],
    ['fromMatrix Float64Array(9)', (lie) => Rotation.fromMatrix(lie(Float64Array.from(m9))), /^m\b/],
    ['analyzeMatrix Float32Array(9)', (lie) => analyzeMatrix(lie(Float32Array.from(m9))), /^m\b/],
  ];
  const cases = [];
  for (const [callLabel, call, re] of calls) {
    for (const [lieLabel, lie] of liars) cases.push([`${callLabel}, ${lieLabel}`, call, lie, re]);
  }
  runTable(cases, ([, call, lie, re]) => {
    const expected = outcome(() => call((a) => a));
    let got;
    try {
      got = { value: plain(call(lie)) };
    } catch (e) {
      // A refusal must name the parameter: a TypeError or RangeError of rotkit's.
      assertRefuses(() => {
        throw e;
      }, re, 'refusal');
      got = { error: e.constructor.name, message: e.message };
    }
    assert.deepEqual(got, expected, 'the call must behave as with the real length');
  });

  assertSameBits(Array.from(guard.input), Array.from(guardInput), 'the live Batch input after the lying arrays');
  assertSameBits(Array.from(guard.output), guardOutput, 'the live Batch output after the lying arrays');
  guard.run();
  assertSameBits(Array.from(guard.output), guardOutput, 'a run of the live Batch after the lying arrays');
  guard.free();
  assertStillWorks('after the lying typed arrays');
});

test('2. typed arrays that lie about their buffer, or override set(), never get hold of wasm memory', () => {
  const rand = mulberry32(0x5eed22);
  const q = randomQuats(rand, 4);
  const expected = convert(q, { from: 'quaternion', to: 'quaternion' });

  // A subclass as opts.out (and opts.gimbalLock) whose set() keeps what it is given.
  const kept = [];
  class KeepingF64 extends Float64Array {
    set(src, offset) {
      kept.push(src);
      return super.set(src, offset);
    }
  }
  class KeepingU8 extends Uint8Array {
    set(src, offset) {
      kept.push(src);
      return super.set(src, offset);
    }
  }
  const out = new KeepingF64(16);
  assert.equal(convert(q, { from: 'quaternion', to: 'quaternion', out }), out);
  assertSameBits(Array.from(out), Array.from(expected), 'convert into a subclass out');
  const lock = new KeepingU8(4);
  convert(q, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: lock });
  const out2 = new KeepingF64(12);
  applyRotations(q, new Float64Array(12).fill(1), { out: out2 });
  composeRotations(q, q, { out: new KeepingF64(16) });
  // Batches created right after reuse the memory those calls released.
  const data = randomQuats(rand, 4);
  const victims = Array.from({ length: 8 }, () => {
    const b = new Batch(4, { from: 'quaternion', to: 'quaternion' });
    b.input.set(data);
    b.run();
    return b;
  });
  const victimOutput = Array.from(victims[0].output);
  const memory = wasmMemory();
  for (const k of kept) {
    assert.notEqual(k.buffer, memory, 'set() of a subclass was handed a view on wasm memory');
    scribble(k, NaN);
  }
  for (const [i, b] of victims.entries()) {
    assertSameBits(Array.from(b.input), Array.from(data), `Batch ${i} input after writes through what set() kept`);
    assertSameBits(Array.from(b.output), victimOutput, `Batch ${i} output after writes through what set() kept`);
    b.free();
  }

  // A Batch view whose own `buffer` property says it is not wasm memory, as
  // the input of a call that grows the memory (big enough to need more than
  // the whole memory now), and as out.
  const b = new Batch(1, { from: 'quaternion', to: 'quaternion' });
  const one = randomQuats(rand, 1);
  b.input.set(one);
  const view = b.input;
  Object.defineProperty(view, 'buffer', { value: new ArrayBuffer(8) });
  const many = randomQuats(rand, Math.ceil(wasmMemory().byteLength / 64) + 1000);
  const viaView = outcome(() => composeRotations(view, many));
  assert.ok(viaView.value !== undefined, `a Batch view with a lying buffer as input: ${viaView.message}`);
  assert.deepEqual(viaView, outcome(() => composeRotations(one, many)), 'a Batch view with a lying buffer as input');
  const outView = b.output;
  Object.defineProperty(outView, 'buffer', { value: new ArrayBuffer(8) });
  assertRefuses(() => convert(one, { from: 'quaternion', to: 'quaternion', out: outView }), /^opts\.out\b/, 'a Batch view with a lying buffer as out');
  assertSameBits(Array.from(b.input), Array.from(one), 'the Batch input after being used with a lying buffer');
  b.free();
  assertStillWorks('after the lying buffers');
});

// ---- 3. a Proxy whose length changes ----------------------------------------

/**
 * An array Proxy over `values` whose `length` is `values.length` once, then
 * 1e7 (with 0.25 beyond the values); counts the `get` traps.
 */
function shiftyArray(values) {
  const counter = { gets: 0, lengthReads: 0 };
  const proxy = new Proxy(Array.from(values), {
    get(t, key, receiver) {
      counter.gets += 1;
      if (key === 'length') {
        counter.lengthReads += 1;
        return counter.lengthReads === 1 ? values.length : 1e7;
      }
      if (typeof key === 'string' && /^\d+$/.test(key)) return Number(key) < values.length ? values[Number(key)] : 0.25;
      return Reflect.get(t, key, receiver);
    },
  });
  return [proxy, counter];
}

test('3. a Proxy whose length reads 3, then 1e7: read once, refused or used as 3 items, with few get traps', () => {
  const r = Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9]);
  const h = [0.5, 0.5, 0.5];
  const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const cases = [
    // [label, call given the proxy, its values, param, the plain equivalent (null: refused)]
    ['fromQuaternion q', (p) => Rotation.fromQuaternion(p), h, /^q\b/, null],
    ['fromQuaternion q (length 4 first)', (p) => Rotation.fromQuaternion(p), [0.5, 0.5, 0.5, 0.5], /^q\b/, (v) => Rotation.fromQuaternion(v)],
    ['Quaternion.fromArray a', (p) => Quaternion.fromArray(p), h, /^a\b/, null],
    ['fromMatrix m', (p) => Rotation.fromMatrix(p), h, /^m\b/, null],
    ['fromMatrix m (length 9 first)', (p) => Rotation.fromMatrix(p), I, /^m\b/, (v) => Rotation.fromMatrix(v)],
    ['analyzeMatrix m', (p) => analyzeMatrix(p), h, /^m\b/, null],
    ['directx.quaternionRotationMatrix m', (p) => directx.quaternionRotationMatrix(p), h, /^m\b/, null],
    ['directx.quaternionRotationMatrix m (length 9 first)', (p) => directx.quaternionRotationMatrix(p), I, /^m\b/, (v) => directx.quaternionRotationMatrix(v)],
    ['directx.quaternionRotationMatrix m (length 16 first)', (p) => directx.quaternionRotationMatrix(p), [...I.slice(0, 3), 0, ...I.slice(3, 6), 0, ...I.slice(6), 0, 0, 0, 0, 1], /^m\b/,
      (v) => directx.quaternionRotationMatrix(v)],
    ['analyzeMatrix m (length 9 first)', (p) => analyzeMatrix(p), I, /^m\b/, (v) => analyzeMatrix(v)],
    ['toMatrix out', (p) => r.toMatrix(p), h, /^out\b/, null],
    ['fromEuler angles', (p) => Rotation.fromEuler('ZYX', p), h, /^angles\b/, (v) => Rotation.fromEuler('ZYX', v)],
    ['fromAxisAngle axis', (p) => Rotation.fromAxisAngle(p, 1), h, /^axis\b/, (v) => Rotation.fromAxisAngle(v, 1)],
    ['apply v', (p) => r.apply(p), h, /^v\b/, (v) => r.apply(v)],
    ['directx.quaternionMultiply q1', (p) => directx.quaternionMultiply(p, [0, 0, 0, 1]), h, /^q1\b/, null],
    ['convert input', (p) => convert(p, { from: 'quaternion', to: 'matrix' }), h, /^input\b/, null],
    ['applyRotations quaternions', (p) => applyRotations(p, new Float64Array(3)), h, /^quaternions\b/, null],
    ['opts', (p) => r.toEuler('ZYX', p), h, /^opts\b/, null],
  ];
  runTable(cases, ([label, call, values, re, equivalent]) => {
    const [proxy, counter] = shiftyArray(values);
    if (equivalent === null) assertRefuses(() => call(proxy), re, label);
    else assertSameBits(call(proxy), equivalent(values), label);
    assert.ok(counter.gets <= 20, `${label}: ${counter.gets} get traps (at most 20)`);
    assert.ok(counter.lengthReads <= 1, `${label}: length read ${counter.lengthReads} times`);
  });
  // A matrix as rows that are such Proxies, and as such a Proxy of rows.
  const rowValues = [[0, -1, 0], [1, 0, 0], [0, 0, 1]];
  const rows = rowValues.map((v) => shiftyArray(v));
  assertSameBits(Rotation.fromMatrix(rows.map(([p]) => p)), Rotation.fromMatrix(rowValues), 'rows that are Proxies');
  for (const [, counter] of rows) assert.ok(counter.gets <= 8 && counter.lengthReads === 1, `a row: ${counter.gets} get traps`);
  const [outer, outerCounter] = shiftyArray(rowValues);
  assertSameBits(Rotation.fromMatrix(outer), Rotation.fromMatrix(rowValues), 'a Proxy of rows');
  assert.ok(outerCounter.gets <= 20 && outerCounter.lengthReads === 1, `a Proxy of rows: ${outerCounter.gets} get traps`);
  const [long, longCounter] = shiftyArray([...rowValues, [0, 0, 0]]);
  assertRefuses(() => Rotation.fromMatrix(long), /^m\b/, 'a Proxy of 4 rows');
  assert.ok(longCounter.gets <= 20, `a Proxy of 4 rows: ${longCounter.gets} get traps`);
});

// ---- 4. engine wording ---------------------------------------------------------

test('4. what the engine throws comes out as rotkit\'s TypeError or RangeError naming the parameter', () => {
  const r = Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9]);
  const q4 = new Float64Array([0, 0, 0, 1]);
  const qq = new Quaternion(1, 2, 3, 4);
  const batch = new Batch(2, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
  const C = { from: 'quaternion', to: 'quaternion' };
  /** An array whose element i is a getter throwing `value`. */
  const throwing = (values, i, value) => {
    const a = Array.from(values);
    Object.defineProperty(a, i, {
      get() {
        throw value;
      },
    });
    return a;
  };
  const throwingOpts = (key, value) => Object.defineProperty({}, key, {
    get() {
      throw value;
    },
    enumerable: true,
  });
  const nullProto = Object.create(null);
  const badMessage = new Error('x');
  Object.defineProperty(badMessage, 'message', {
    get() {
      throw new Error('no message');
    },
  });
  const badToString = {
    toString() {
      throw new Error('no string');
    },
  };
  const thrownValues = [
    ['an Error', new Error('boom')],
    ['a string', 'boom'],
    ['a Symbol', Symbol('boom')],
    ['undefined', undefined],
    ['an object without prototype', nullProto],
    ['an object whose toString throws', badToString],
    ['an Error whose message getter throws', badMessage],
    ['a revoked Proxy', revoked()],
  ];
  const frozen = Object.freeze(new Array(9).fill(0));
  const readOnlyIndex = Object.defineProperty(new Array(9).fill(0), 4, { value: 0, writable: false });
  const getterOnly = Object.defineProperty(new Array(9).fill(0), 8, { get: () => 0 });
  const throwingSetter = Object.defineProperty(new Array(9).fill(0), 2, {
    set() {
      throw new Error('no writing');
    },
  });
  const throwingTraps = (trap) => new Proxy({}, {
    [trap]() {
      throw new Error(`${trap} refuses`);
    },
  });

  // [label, call, parameter the message starts with]
  const cases = [
    // Revoked Proxies, in every place an argument is read.
    ['revoked Proxy as q', () => Rotation.fromQuaternion(revoked()), /^q\b/],
    ['revoked Proxy as Quaternion.fromArray a', () => Quaternion.fromArray(revoked()), /^a\b/],
    ['revoked Proxy as angles', () => Rotation.fromEuler('ZYX', revoked()), /^angles\b/],
    ['revoked Proxy as seq', () => Rotation.fromEuler(revoked(), [1, 2, 3]), /^seq\b/],
    ['revoked Proxy as toEuler seq', () => r.toEuler(revoked()), /^seq\b/],
    ['revoked Proxy as m', () => Rotation.fromMatrix(revoked()), /^m\b/],
    ['revoked Proxy as a row of m', () => Rotation.fromMatrix([revoked(), [0, 1, 0], [0, 0, 1]]), /^m\b/],
    ['revoked Proxy as axis', () => Rotation.fromAxisAngle(revoked(), 1), /^axis\b/],
    ['revoked Proxy as angle', () => Rotation.fromAxisAngle([1, 0, 0], revoked()), /^angle\b/],
    ['revoked Proxy as v (apply)', () => r.apply(revoked()), /^v\b/],
    ['revoked Proxy as other', () => r.multiply(revoked()), /^other\b/],
    ['revoked Proxy as t', () => r.slerp(r, revoked()), /^t\b/],
    ['revoked Proxy as tol', () => r.equals(r, revoked()), /^tol\b/],
    ['revoked Proxy as Quaternion x', () => new Quaternion(revoked(), 0, 0, 1), /^x\b/],
    ['revoked Proxy as Quaternion.scale s', () => qq.scale(revoked()), /^s\b/],
    ['revoked Proxy as Quaternion o', () => qq.mul(revoked()), /^o\b/],
    ['revoked Proxy as directx q1', () => directx.quaternionMultiply(revoked(), q4), /^q1\b/],
    ['revoked Proxy as directx pitch', () => directx.quaternionRotationRollPitchYaw(revoked(), 0, 0), /^pitch\b/],
    ['revoked Proxy as analyzeMatrix m', () => analyzeMatrix(revoked()), /^m\b/],
    ['revoked Proxy as opts (fromQuaternion)', () => Rotation.fromQuaternion(q4, revoked()), /^opts\b/],
    ['revoked Proxy as opts (toEuler)', () => r.toEuler('ZYX', revoked()), /^opts\b/],
    ['revoked Proxy as opts (convert)', () => convert(q4, revoked()), /^opts\b/],
    ['revoked Proxy as opts (Batch)', () => new Batch(1, revoked()), /^opts\b/],
    ['revoked Proxy as an option value', () => r.toEuler('ZYX', { degrees: revoked() }), /^opts\b/],
    ['revoked Proxy as opts.seq', () => convert(q4, { from: 'quaternion', to: 'euler', seq: revoked() }), /^opts\b/],
    ['revoked Proxy as opts.out', () => convert(q4, { ...C, out: revoked() }), /^opts\b/],
    ['revoked Proxy as out', () => r.toMatrix(revoked()), /^out\b/],
    ['revoked Proxy as convert input', () => convert(revoked(), C), /^input\b/],
    ['revoked Proxy as applyRotations quaternions', () => applyRotations(revoked(), new Float64Array(3)), /^quaternions\b/],
    ['revoked Proxy as composeRotations b', () => composeRotations(q4, revoked()), /^b\b/],
    ['revoked Proxy as capacity', () => new Batch(revoked(), C), /^capacity\b/],
    ['revoked Proxy as count', () => batch.run(revoked()), /^count\b/],
    ['revoked Proxy as this (toEuler)', () => Rotation.prototype.toEuler.call(revoked(), 'ZYX'), /^this\b/],
    ['revoked Proxy as this (toString)', () => Rotation.prototype.toString.call(revoked()), /^this\b/],
    ['revoked Proxy as this (Batch.run)', () => Batch.prototype.run.call(revoked()), /^this\b/],
    // Arrays that cannot be written.
    ['a frozen array as toMatrix(out)', () => r.toMatrix(frozen), /^out\b/],
    ['an array with a read-only element as out', () => r.toMatrix(readOnlyIndex), /^out\b/],
    ['an array with a getter-only element as out', () => r.toMatrix(getterOnly), /^out\b/],
    ['an array whose setter throws as out', () => r.toMatrix(throwingSetter), /^out\b/],
    // Typed arrays on a detached ArrayBuffer.
    ['detached Float64Array as q', () => Rotation.fromQuaternion(detached(Float64Array, 4)), /^q\b/],
    ['detached Float32Array as angles', () => Rotation.fromEuler('ZYX', detached(Float32Array, 3)), /^angles\b/],
    ['detached Float64Array as m', () => Rotation.fromMatrix(detached(Float64Array, 9)), /^m\b/],
    ['detached Float64Array as toMatrix(out)', () => r.toMatrix(detached(Float64Array, 9)), /^out\b/],
    ['detached Float64Array as convert input', () => convert(detached(Float64Array, 8), C), /^input\b/],
    ['detached Float32Array as convert input', () => convert(detached(Float32Array, 8), C), /^input\b/],
    ['detached Float64Array as opts.out', () => convert(q4, { ...C, out: detached(Float64Array, 4) }), /^opts\.out\b/],
    ['detached Uint8Array as opts.gimbalLock', () => convert(q4, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: detached(Uint8Array, 1) }), /^opts\.gimbalLock\b/],
    ['detached Float64Array as applyRotations quaternions', () => applyRotations(detached(Float64Array, 4), new Float64Array(3)), /^quaternions\b/],
    ['detached Float64Array as applyRotations vectors', () => applyRotations(q4, detached(Float64Array, 3)), /^vectors\b/],
    ['detached Float64Array as composeRotations a', () => composeRotations(detached(Float64Array, 4), q4), /^a\b/],
    ['detached Float64Array as composeRotations b', () => composeRotations(q4, detached(Float64Array, 4)), /^b\b/],
    ['detached Float64Array as applyRotations opts.out', () => applyRotations(q4, new Float64Array(3), { out: detached(Float64Array, 3) }), /^opts\.out\b/],
    // Methods called on something else.
    ['Rotation.prototype.toEuler.call({})', () => Rotation.prototype.toEuler.call({}, 'ZYX'), /^this\b/],
    ['Rotation.prototype.toMatrix.call(null)', () => Rotation.prototype.toMatrix.call(null), /^this\b/],
    ['Rotation.prototype.toQuaternion.call(a fake)', () => Rotation.prototype.toQuaternion.call(Object.create(Rotation.prototype)), /^this\b/],
    ['Rotation.prototype.multiply.call(a Quaternion)', () => Rotation.prototype.multiply.call(qq, r), /^this\b/],
    ['Quaternion.prototype.mul.call({})', () => Quaternion.prototype.mul.call({}, qq), /^this\b/],
    ['Quaternion x getter on a Rotation', () => Object.getOwnPropertyDescriptor(Quaternion.prototype, 'x').get.call(r), /^this\b/],
    ['Batch.prototype.run.call({})', () => Batch.prototype.run.call({}), /^this\b/],
    ['Batch input getter on {}', () => Object.getOwnPropertyDescriptor(Batch.prototype, 'input').get.call({}), /^this\b/],
    ['Batch.prototype.runOne.call(a Rotation)', () => Batch.prototype.runOne.call(r), /^this\b/],
    // Getters and traps that throw.
    ...thrownValues.flatMap(([what, value]) => [
      [`a q element getter throwing ${what}`, () => Rotation.fromQuaternion(throwing([0, 0, 0, 1], 2, value)), /^q\b/],
      [`an m row element getter throwing ${what}`, () => Rotation.fromMatrix([[1, 0, 0], throwing([0, 1, 0], 1, value), [0, 0, 1]]), /^m\b/],
      [`an option getter throwing ${what}`, () => r.toEuler('ZYX', throwingOpts('degrees', value)), /^opts\b/],
      [`a convert option getter throwing ${what}`, () => convert(q4, throwingOpts('from', value)), /^opts\b/],
      [`an out setter throwing ${what}`, () => r.toMatrix(Object.defineProperty(new Array(9).fill(0), 3, {
        set() {
          throw value;
        },
      })), /^out\b/],
    ]),
    ['a Proxy opts whose getPrototypeOf throws', () => Rotation.fromQuaternion(q4, throwingTraps('getPrototypeOf')), /^opts\b/],
    ['a Proxy opts whose ownKeys throws', () => Rotation.fromQuaternion(q4, throwingTraps('ownKeys')), /^opts\b/],
    ['a Proxy q whose get throws', () => Rotation.fromQuaternion(new Proxy([0, 0, 0, 1], {
      get() {
        throw new Error('get refuses');
      },
    })), /^q\b/],
  ];
  runTable(cases, ([label, call, re]) => assertRefuses(call, re, label));

  // free() on anything is a no-op, never an error.
  for (const [label, call] of [
    ['Rotation.prototype.free.call(null)', () => Rotation.prototype.free.call(null)],
    ['Rotation.prototype.free.call(undefined)', () => Rotation.prototype.free.call(undefined)],
    ['Rotation.prototype.free.call({})', () => Rotation.prototype.free.call({})],
    ['Rotation.prototype.free.call(42)', () => Rotation.prototype.free.call(42)],
    ['Rotation.prototype.free.call(a revoked Proxy)', () => Rotation.prototype.free.call(revoked())],
    ['Rotation.prototype[Symbol.dispose].call(null)', () => Rotation.prototype[Symbol.dispose].call(null)],
    ['Quaternion.prototype.free.call(null)', () => Quaternion.prototype.free.call(null)],
    ['Quaternion.prototype[Symbol.dispose].call({})', () => Quaternion.prototype[Symbol.dispose].call({})],
    ['Batch.prototype.free.call(null)', () => Batch.prototype.free.call(null)],
    ['Batch.prototype[Symbol.dispose].call(undefined)', () => Batch.prototype[Symbol.dispose].call(undefined)],
    ['Batch.prototype.free.call(a Rotation)', () => Batch.prototype.free.call(r)],
  ]) {
    assert.equal(call(), undefined, label);
  }
  assertSameBits(r.toQuaternion(), Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9]).toQuaternion(), 'r is untouched');
  batch.free();
  assertStillWorks('after the engine-wording cases');
});

// ---- 5. options --------------------------------------------------------------

test('5. options: misspelt keys are named, a polluted Object.prototype changes nothing, getters are read once', () => {
  const r = Rotation.fromEuler('ZYX', [0.3, -0.2, 0.1]);
  const q4 = new Float64Array([0.1, 0.2, 0.3, 0.9]);
  const C = { from: 'quaternion', to: 'matrix' };
  // Misspelt or unknown keys: a TypeError naming the key (and the near one).
  runTable([
    ['{ degree } (toEuler)', () => r.toEuler('ZYX', { degree: true }), /^opts\b.*'degree'.*'degrees'/],
    ['{ degree } (fromEuler)', () => Rotation.fromEuler('ZYX', [1, 2, 3], { degree: true }), /^opts\b.*'degrees'/],
    ['{ degree } (fromAxisAngle)', () => Rotation.fromAxisAngle([1, 0, 0], 90, { degree: true }), /^opts\b.*'degrees'/],
    ['{ degree } (convert)', () => convert(q4, { ...C, degree: true }), /^opts\b.*'degrees'/],
    ['{ degree } (Batch)', () => new Batch(1, { ...C, degree: true }), /^opts\b.*'degrees'/],
    ['{ scalarfirst }', () => Rotation.fromQuaternion(q4, { scalarfirst: true }), /^opts\b.*'scalarfirst'/],
    ['{ scalarfirst } (toQuaternion)', () => r.toQuaternion({ scalarfirst: true }), /^opts\b.*'scalarfirst'/],
    ['{ Degrees }', () => r.toEuler('ZYX', { Degrees: true }), /^opts\b.*'Degrees'/],
    // Cut short: near whatever the length (it was far by its length alone).
    ['{ deg }', () => r.toEuler('ZYX', { deg: true }), /^opts: unknown option 'deg'; did you mean 'degrees'\?/],
    ['{ scalar }', () => r.toQuaternion({ scalar: true }), /^opts: unknown option 'scalar'; did you mean 'scalarFirst'\?/],
    ['{ ortho } (Batch)', () => new Batch(1, { from: 'matrix', to: 'quaternion', ortho: true }), /^opts: unknown option 'ortho'; did you mean 'orthonormalize'\?/],
    ['convert { toseq }', () => convert(q4, { from: 'quaternion', to: 'euler', toseq: 'ZYX' }), /^opts\b.*'toseq'/],
    ['convert { outt }', () => convert(q4, { ...C, outt: new Float64Array(9) }), /^opts\b.*'outt'/],
    ['applyRotations { outt }', () => applyRotations(q4, new Float64Array(3), { outt: new Float64Array(3) }), /^opts\b.*'outt'/],
    ['a Symbol key', () => r.toEuler('ZYX', { [Symbol('degrees')]: true }), /^opts\b.*degrees/],
    ['convert gimbalLock with to: matrix', () => convert(q4, { ...C, gimbalLock: new Uint8Array(1) }), /^opts\.gimbalLock\b/],
    ['convert seq with no Euler side', () => convert(q4, { ...C, seq: 'ZYX' }), /^opts\.seq\b/],
    ['degrees: 1', () => r.toEuler('ZYX', { degrees: 1 }), /^opts\.degrees\b/],
  ], ([label, call, re]) => assertRefuses(call, re, label, TypeError));

  // Objects that are not plain objects.
  class Options {
    constructor() {
      this.degrees = true;
    }
  }
  runTable([
    ['a Map', new Map([['degrees', true]])],
    ['a Date', new Date(0)],
    ['a class instance', new Options()],
    ['an array', [true]],
    ['a Float64Array', new Float64Array(1)],
    ['a function', Object.assign(() => 0, { degrees: true })],
    ['a string', 'degrees'],
    ['true', true],
    ['an object whose prototype is a plain object', Object.create({ degrees: true })],
    ['a Promise', Promise.resolve()],
  ], ([label, opts]) => {
    assertRefuses(() => r.toEuler('ZYX', opts), /^opts\b/, `${label} (toEuler)`, TypeError);
    assertRefuses(() => convert(q4, opts), /^opts\b/, `${label} (convert)`, TypeError);
    assertRefuses(() => new Batch(1, opts), /^opts\b/, `${label} (Batch)`, TypeError);
  });
  // A prototype-less object is a plain object.
  assertSameBits(r.toEuler('ZYX', Object.assign(Object.create(null), { degrees: true })), r.toEuler('ZYX', { degrees: true }), 'null prototype');

  // A polluted Object.prototype: every result is the same as before.
  const rand = mulberry32(0x5eed05);
  const input = randomQuats(rand, 6);
  const calls = [
    ['fromEuler', () => Rotation.fromEuler('ZYX', [1, 0.5, 0.25])],
    ['fromEuler {}', () => Rotation.fromEuler('ZYX', [1, 0.5, 0.25], {})],
    ['fromAxisAngle', () => Rotation.fromAxisAngle([0, 0, 1], 1, {})],
    ['fromRotationVector', () => Rotation.fromRotationVector([0, 0, 1])],
    ['fromQuaternion', () => Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9])],
    ['fromQuaternion {}', () => Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9], {})],
    ['toQuaternion', () => r.toQuaternion()],
    ['toQuaternion {}', () => r.toQuaternion({})],
    ['toEuler', () => r.toEuler('xyz')],
    ['toEuler {}', () => r.toEuler('xyz', {})],
    ['toAxisAngle', () => r.toAxisAngle()],
    ['toRotationVector {}', () => r.toRotationVector({})],
    ['Quaternion.fromArray', () => Quaternion.fromArray([1, 2, 3, 4])],
    ['Quaternion.toArray', () => new Quaternion(1, 2, 3, 4).toArray({})],
    ['convert', () => convert(input, { from: 'quaternion', to: 'euler', seq: 'ZYX' })],
    ['convert euler in', () => convert(new Float64Array([1, 2, 3]), { from: 'euler', to: 'quaternion', seq: 'zyz' })],
    ['applyRotations', () => applyRotations(input, new Float64Array(18).fill(1), {})],
    ['composeRotations', () => composeRotations(input, input)],
    ['Batch', () => {
      const b = new Batch(6, { from: 'quaternion', to: 'axisAngle' });
      b.input.set(input);
      b.run();
      const out = Array.from(b.output);
      b.free();
      return out;
    }],
  ];
  const before = calls.map(([, call]) => outcome(call));
  let after;
  try {
    Object.prototype.degrees = true; // eslint-disable-line no-extend-native
    Object.prototype.scalarFirst = true; // eslint-disable-line no-extend-native
    after = calls.map(([, call]) => outcome(call));
  } finally {
    delete Object.prototype.degrees;
    delete Object.prototype.scalarFirst;
  }
  assert.equal(Object.prototype.degrees, undefined);
  assert.equal(Object.prototype.scalarFirst, undefined);
  for (const [i, [label]] of calls.entries()) assert.deepEqual(after[i], before[i], `${label} with a polluted Object.prototype`);

  // Each option getter is read exactly once.
  const counted = (opts) => {
    const counts = {};
    const o = {};
    for (const [key, value] of Object.entries(opts)) {
      counts[key] = 0;
      Object.defineProperty(o, key, {
        get() {
          counts[key] += 1;
          return value;
        },
        enumerable: true,
      });
    }
    return [o, counts];
  };
  const onceCases = [
    ['fromQuaternion', { scalarFirst: true }, (o) => Rotation.fromQuaternion(q4, o)],
    ['fromEuler', { degrees: true }, (o) => Rotation.fromEuler('ZYX', [1, 2, 3], o)],
    ['fromMatrix', { orthonormalize: true }, (o) => Rotation.fromMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2], o)],
    ['toEuler', { degrees: true }, (o) => r.toEuler('ZYX', o)],
    ['toQuaternion', { scalarFirst: true }, (o) => r.toQuaternion(o)],
    ['Quaternion.fromArray', { scalarFirst: true }, (o) => Quaternion.fromArray([1, 2, 3, 4], o)],
    ['convert', {
      from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true, scalarFirst: true, invalid: 'nan',
      out: new Float64Array(3), gimbalLock: new Uint8Array(1),
    }, (o) => convert(q4, o)],
    ['convert fromSeq/toSeq', { from: 'euler', to: 'euler', fromSeq: 'ZYX', toSeq: 'xyz', orthonormalize: false }, (o) => convert(new Float64Array(3), o)],
    ['Batch', { from: 'matrix', to: 'euler', seq: 'zyx', degrees: true, orthonormalize: true, invalid: 'throw' }, (o) => new Batch(2, o).free()],
    ['applyRotations', { scalarFirst: true, invalid: 'throw', out: new Float64Array(3) }, (o) => applyRotations(q4, new Float64Array(3), o)],
    ['composeRotations', { scalarFirst: false, invalid: 'nan' }, (o) => composeRotations(q4, q4, o)],
  ];
  runTable(onceCases, ([label, opts, call]) => {
    const [o, counts] = counted(opts);
    call(o);
    for (const [key, n] of Object.entries(counts)) assert.equal(n, 1, `${label}: opts.${key} read ${n} times`);
  });
  assertStillWorks('after the options cases');
});

test('5. options: a plain object from another realm (an iframe, a vm context) is a plain object; its Maps, arrays and class instances are not', () => {
  const realm = vm.createContext({});
  const other = (code) => vm.runInContext(code, realm);
  const q = [0.5, 0.5, 0.5, 0.5];
  assert.deepEqual(Rotation.fromQuaternion([1, 0, 0, 0], other('({ scalarFirst: true })')).toQuaternion(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.fromQuaternion(q, other('Object.create(null)')).toQuaternion(), q);
  assert.equal(convert(new Float64Array(q), other("({ from: 'quaternion', to: 'matrix' })")).length, 9);
  assert.throws(() => Rotation.fromQuaternion(q, other('({ scalarfirst: true })')), (e) => e instanceof TypeError && e.kind === 'unknownOptionNear');
  for (const code of ['new Map()', '[]', 'new (class Options { constructor() { this.scalarFirst = true; } })()', 'Object.create(Object.create(null))']) {
    assert.throws(() => Rotation.fromQuaternion(q, other(code)), (e) => e instanceof TypeError && e.kind === 'options' && e.param === 'opts', code);
  }
  const k = require('../../pkg/toolkit');
  assert.equal(k.lookAt([0, 1, 0], undefined, { axes: other("({ forward: '+X', up: '+Z' })") }).angleTo(k.lookAt([0, 1, 0], undefined, { axes: 'ros' })), 0);
  assert.ok(k.findConventions([0.1, 0.2, 0.3], other('({ quaternion: [0.9833474, 0.0342708, 0.1060205, 0.1435722], order: "wxyz" })'), { decimals: 7 }).length > 0);
});

test('5. options: every option name the core defines, set on Object.prototype, changes no result of the toolkit', () => {
  const k = require('../../pkg/toolkit');
  const typed = (a) => new Float64Array(a);
  const q = typed([0, 0, 1, 1, 1, 2, 3, 4]);
  const set = k.Rotations.fromQuaternions(q);
  const spline = () => new k.RotationSpline([0, 1, 2], k.Rotations.fromEuler('ZYX', typed([0, 0, 0, 1, 0.5, 0.2, 2, 0.1, -0.3])));
  const davenport = new k.DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic');
  const r = k.Rotation.fromEuler('ZYX', [0.3, -0.2, 0.1]);
  const calls = [
    ['Rotations.fromQuaternions', () => k.Rotations.fromQuaternions(q, {}).toQuaternions({})],
    ['Rotations.fromEuler', () => k.Rotations.fromEuler('ZYX', typed([0.1, 0.2, 0.3, 1, 2, 3])).toQuaternions()],
    ['Rotations.fromMatrices', () => k.Rotations.fromMatrices(typed([0, -1, 0, 1, 0, 0, 0, 0, 1])).toQuaternions()],
    ['Rotations.fromAxisAngles', () => k.Rotations.fromAxisAngles(typed([0, 0, 1, 0.5])).toQuaternions()],
    ['Rotations.fromRotationVectors', () => k.Rotations.fromRotationVectors(typed([0, 0, 0.5])).toQuaternions()],
    ['Rotations.toEuler', () => set.toEuler('ZYX')],
    ['Rotations.toMatrices', () => set.toMatrices()],
    ['Rotations.toAxisAngles', () => set.toAxisAngles()],
    ['Rotations.toRotationVectors', () => set.toRotationVectors()],
    ['Rotations.magnitude', () => set.magnitude()],
    ['Rotations.mean', () => set.mean().toQuaternion()],
    ['Rotations.multiply', () => set.multiply(set.inverse()).toQuaternions()],
    ['Rotations.apply', () => set.apply([1, 2, 3])],
    ['Rotations.random', () => k.Rotations.random(2, { seed: 3 }).toQuaternions()],
    ['mean', () => k.mean(q).toQuaternion()],
    ['alignVectors', () => k.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]).rotation.toQuaternion()],
    ['lookAt', () => k.lookAt([0, 1, 0]).toQuaternion()],
    ['rotateTowards', () => k.rotateTowards(k.Rotation.identity(), r, 0.1).toQuaternion()],
    ['RotationSpline', () => [spline().at(0.5).toQuaternion(), spline().angularRate(0.5)]],
    ['Slerp', () => new k.Slerp([0, 1], [k.Rotation.identity(), r]).at(0.25).toQuaternion()],
    ['Davenport', () => [davenport.toAngles(r), davenport.quaternionsFromAngles(typed([0.1, 0.2, 0.3])), k.toDavenport(r, [[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'e')]],
    ['MRP and pow', () => [k.toMrp(r), k.pow(r, 0.5).toQuaternion()]],
    ['frames', () => [k.changeFrames(typed([0.5, 0.5, 0.5, 0.5]), 'FLU', 'RUF'), k.changeFrameVectors(typed([1, 2, 3]), 'FLU', 'RDF')]],
    ['findConventions', () => k.findConventions([0.1, 0.2, 0.3], { quaternion: [0.0342708, 0.1060205, 0.1435722, 0.9833474] }).length],
  ];
  const before = calls.map(([, call]) => outcome(call));
  // A value of the right type for every option the core's tables define
  // (src/wasm/tables.rs), so that reading one that was not passed would
  // change something.
  const polluting = {
    boolean: true, representation: 'matrix', sequence: 'xzx', invalid: 'nan', seed: 7, iterations: 1,
    lookAxes: 'ros', signedAxis: '-Z', weights: [5, 1], decimals: 1, nonNegative: 1,
    out: new Float64Array(64), gimbalLock: new Uint8Array(64),
  };
  const { optionSets } = JSON.parse(require('../../pkg/node/toolkit/rotkit_raw.js').tables());
  const names = new Map(optionSets.flatMap(([, keys]) => keys.map(([key, type]) => [key, type])));
  for (const type of names.values()) assert.ok(type in polluting, `a polluting value for options of type ${type}`);
  let after;
  try {
    for (const [key, type] of names) Object.defineProperty(Object.prototype, key, { value: polluting[type], configurable: true, writable: true }); // eslint-disable-line no-extend-native
    after = calls.map(([, call]) => outcome(call));
  } finally {
    for (const key of names.keys()) delete Object.prototype[key];
  }
  for (const [i, [label]] of calls.entries()) assert.deepEqual(after[i], before[i], `${label} with a polluted Object.prototype`);
  assert.ok(polluting.out.every((x) => x === 0) && polluting.gimbalLock.every((x) => x === 0), 'nothing wrote into a polluting out');
});

// ---- 6. huge strings -------------------------------------------------------------

test('6. million-character strings give short messages', () => {
  const huge = 'x'.repeat(1e6);
  const hugeZ = 'Z'.repeat(1e6);
  const r = Rotation.identity();
  const q4 = new Float64Array([0, 0, 0, 1]);
  const cases = [
    ['a 1e6-character sequence (fromEuler)', () => Rotation.fromEuler(huge, [1, 2, 3]), RangeError, /^seq\b/],
    ['a 1e6-character sequence of Z (fromEuler)', () => Rotation.fromEuler(hugeZ, [1, 2, 3]), RangeError, /^seq\b/],
    ['a 1e6-character sequence (toEuler)', () => r.toEuler(huge), RangeError, /^seq\b/],
    ['a 1e6-character opts.seq (convert)', () => convert(q4, { from: 'quaternion', to: 'euler', seq: huge }), RangeError, /^opts\.seq\b/],
    ['a 1e6-character opts.toSeq (Batch)', () => new Batch(1, { from: 'quaternion', to: 'euler', toSeq: hugeZ }), RangeError, /^opts\.toSeq\b/],
    ['a 1e6-character unknown key (toEuler)', () => r.toEuler('ZYX', { [huge]: true }), TypeError, /^opts\b/],
    ['a 1e6-character unknown key (convert)', () => convert(q4, { from: 'quaternion', to: 'matrix', [huge]: true }), TypeError, /^opts\b/],
    ['a 1e6-character unknown key (Batch)', () => new Batch(1, { from: 'quaternion', to: 'matrix', [`degrees${huge}`]: true }), TypeError, /^opts\b/],
    ['a Symbol key with a 1e6-character description', () => r.toEuler('ZYX', { [Symbol(huge)]: true }), TypeError, /^opts\b/],
    ['a 1e6-character opts.from', () => convert(q4, { from: huge, to: 'matrix' }), RangeError, /^opts\.from\b/],
    ['a 1e6-character opts.invalid', () => convert(q4, { from: 'quaternion', to: 'matrix', invalid: huge }), RangeError, /^opts\.invalid\b/],
    ['a getter throwing a 1e6-character message', () => Rotation.fromQuaternion(Object.defineProperty([0, 0, 0, 1], 0, {
      get() {
        throw new Error(huge);
      },
    })), TypeError, /^q\b/],
    ['a setter throwing a 1e6-character message', () => r.toMatrix(Object.defineProperty(new Array(9).fill(0), 0, {
      set() {
        throw huge;
      },
    })), TypeError, /^out\b/],
  ];
  runTable(cases, ([label, call, Class, re]) => {
    const e = assertRefuses(call, re, label, Class);
    assert.ok(e.message.length < 400, `${label}: a message of ${e.message.length} characters`);
  });
  assertStillWorks('after the huge strings');
});

// ---- 7. a view kept after free() --------------------------------------------

test('7. a view kept after Batch.free() cannot change another Batch\'s data', () => {
  const rand = mulberry32(0x5eed07);
  const opts = { from: 'quaternion', to: 'matrix' };
  for (let round = 0; round < 40; round++) {
    const n = 1 + Math.floor(64 * rand());
    const b1 = new Batch(n, opts);
    const v = b1.input;
    const w = b1.output;
    const g = b1.gimbalLock;
    b1.free();
    assertRefuses(() => b1.input, /^this\b/, 'a freed Batch');
    const data = randomQuats(rand, n);
    const expected = convert(data, opts);
    const b2 = new Batch(n, opts);
    b2.input.set(data);
    scribble(v, NaN);
    scribble(w, 7);
    scribble(g, 1);
    assertSameBits(Array.from(b2.input), Array.from(data), `round ${round}: b2's input after writes through b1's old views`);
    b2.run();
    scribble(v, 0);
    scribble(w, -7);
    assertSameBits(Array.from(b2.output), Array.from(expected), `round ${round}: b2's output`);
    b2.free();
  }
  const big = new Batch(100000, opts);
  const data = randomQuats(rand, 100000);
  big.input.set(data);
  big.run();
  assertSameBits(Array.from(big.output.subarray(9 * 99999)), Rotation.fromQuaternion(data.subarray(4 * 99999)).toMatrix(), 'a Batch of 1e5');
  big.free();
  assertStillWorks('after the stale views');
});

// ---- 8. exact identities ---------------------------------------------------------

test('8. exact identities: equals(r, 0), angleTo(r) === 0, slerp(b, 1) === b, empty batches, exact zeros, huge quaternions', () => {
  const rand = mulberry32(0x5eed08);
  const failures = [];
  for (let i = 0; i < 10000; i++) {
    const q = randomQuat(rand);
    if (i % 7 === 0) q[Math.floor(4 * rand())] = 0;
    if (i % 11 === 0) q.forEach((_, k) => (q[k] *= 1e-300));
    const r = Rotation.fromQuaternion(q);
    const b = Rotation.fromQuaternion(randomQuat(rand));
    if (r.equals(r, 0) !== true) failures.push(`${r}: equals(r, 0)`);
    if (!Object.is(r.angleTo(r), 0)) failures.push(`${r}: angleTo(r) = ${r.angleTo(r)}`);
    const copy = Rotation.fromQuaternion(r.toQuaternion());
    if (r.equals(copy, 0) !== true || !Object.is(r.angleTo(copy), 0)) failures.push(`${r}: a copy`);
    const s = r.slerp(b, 1).toQuaternion();
    const bq = b.toQuaternion();
    if (s.some((x, k) => bits(x) !== bits(bq[k]))) failures.push(`${r}.slerp(${b}, 1) = ${s}`);
    const s0 = r.slerp(b, 0).toQuaternion();
    if (s0.some((x, k) => bits(x) !== bits(r.toQuaternion()[k]))) failures.push(`${r}.slerp(${b}, 0) = ${s0}`);
  }
  assert.deepEqual(failures.slice(0, 10), [], `${failures.length} of 10000 rotations`);

  const one = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  for (const [label, got] of [
    ['composeRotations(empty, one)', composeRotations(new Float64Array(0), one)],
    ['composeRotations(one, empty)', composeRotations(one, new Float64Array(0))],
    ['composeRotations(empty, empty)', composeRotations(new Float64Array(0), new Float64Array(0))],
    ['applyRotations(one, empty)', applyRotations(one, new Float64Array(0))],
    ['convert(empty)', convert(new Float64Array(0), { from: 'quaternion', to: 'matrix' })],
    ['convert(empty Float32Array)', convert(new Float32Array(0), { from: 'matrix', to: 'euler', seq: 'ZYX' })],
  ]) {
    assert.ok(got instanceof Float64Array, `${label} is a Float64Array`);
    assert.equal(got.length, 0, `${label} is empty`);
  }

  // [0, 0, 1, 1]: 90° about z; the exact matrix is [0,-1,0, 1,0,0, 0,0,1].
  const m = Rotation.fromQuaternion([0, 0, 1, 1]).toMatrix();
  const exact = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (let k = 0; k < 9; k++) {
    if (exact[k] === 0) assert.ok(Object.is(m[k], 0) || Object.is(m[k], -0), `m[${k}] = ${m[k]} (exactly 0)`);
    else assert.ok(Math.abs(m[k] - exact[k]) <= 4e-16, `m[${k}] = ${m[k]}`);
  }
  for (const [q, label] of [[[1, 0, 0, 1], 'x'], [[0, 1, 0, 1], 'y'], [[0, 0, 1, 0], 'z half turn'], [[1, 1, 0, 0], 'xy half turn']]) {
    const mm = Rotation.fromQuaternion(q).toMatrix();
    const ref = quatToMatrix(q.map((x) => x / Math.hypot(...q)));
    for (let k = 0; k < 9; k++) {
      if (Math.abs(ref[k]) < 1e-12) assert.equal(Math.abs(mm[k]), 0, `${label}: m[${k}] = ${mm[k]} (exactly 0)`);
    }
  }

  const big = new Quaternion(1e308, 1e308, 1e308, 1e308);
  const p = big.mul(big.inverse()).toArray();
  const id = [0, 0, 0, 1];
  for (let k = 0; k < 4; k++) assert.ok(Math.abs(p[k] - id[k]) <= 1e-14, `q·q⁻¹ for 1e308: ${p}`);
  const tiny = new Quaternion(1e-308, -1e-308, 1e-308, 5e-324);
  const t = tiny.mul(tiny.inverse()).toArray();
  for (let k = 0; k < 4; k++) assert.ok(Math.abs(t[k] - id[k]) <= 1e-14, `q·q⁻¹ for 1e-308: ${t}`);
});

// ---- 9. many tiny Batches ----------------------------------------------------------

test('9. 100,000 Batches of one item freed in random order, then allocated again, all work', () => {
  const rand = mulberry32(0x5eed09);
  const opts = { from: 'quaternion', to: 'rotationVector' };
  const n = 100000;
  const make = () => Array.from({ length: n }, () => new Batch(1, opts));
  const shuffle = (a) => {
    for (let i = a.length - 1; i > 0; i--) {
      const j = Math.floor(rand() * (i + 1));
      [a[i], a[j]] = [a[j], a[i]];
    }
    return a;
  };
  const first = make();
  for (const b of shuffle(first)) b.free();
  for (const b of first.slice(0, 10)) assertRefuses(() => b.run(), /^this\b/, 'a freed Batch');
  const second = make();
  const q = [0, 0, 1, 1];
  const expected = Rotation.fromQuaternion(q).toRotationVector();
  for (const i of [0, 1, 2, 4999, 50000, n - 1, ...Array.from({ length: 20 }, () => Math.floor(rand() * n))]) {
    const b = second[i];
    b.input.set(q);
    b.run();
    assertSameBits(Array.from(b.output), expected, `Batch ${i} of the second round`);
  }
  for (const b of shuffle(second)) b.free();
  assertStillWorks('after 200,000 Batches');
});

// ---- 10. the first sequence of a fresh instance -------------------------------------

/** A fresh instance of the package (its own wasm and façade state). */
function freshInstance() {
  for (const key of Object.keys(require.cache)) if (/[\\/]pkg[\\/]/.test(key)) delete require.cache[key];
  return require('../../pkg');
}

test('10. an empty sequence is refused, even as the first sequence a fresh instance sees', () => {
  // The façade remembers the last sequence it looked up; before the first
  // it must remember none (not the empty string).
  const cases = [
    ['fromEuler', (k) => k.Rotation.fromEuler('', [1, 2, 3]), /^seq: '' is not an Euler sequence/],
    ['toEuler', (k) => k.Rotation.identity().toEuler(''), /^seq: '' is not an Euler sequence/],
    ['convert opts.seq', (k) => k.convert(new Float64Array(3), { from: 'euler', to: 'quaternion', seq: '' }), /^opts\.seq: '' is not/],
    ['Batch opts.toSeq', (k) => new k.Batch(1, { from: 'quaternion', to: 'euler', toSeq: '' }), /^opts\.toSeq: '' is not/],
  ];
  runTable(cases, ([label, call, re]) => {
    const k = freshInstance();
    assertRefuses(() => call(k), re, `${label}, first call`, RangeError);
    assertRefuses(() => call(k), re, `${label}, second call`, RangeError);
    assertRefuses(() => call(rotkit), re, `${label}, after other sequences`, RangeError);
  });
});

// ---- 11. out and gimbalLock sharing the input's buffer -----------------------------

test('11. convert of more than one chunk into an out or gimbalLock on the input\'s own buffer gives the same results', () => {
  const rand = mulberry32(0x5eed11);
  const n = 9001; // three of convert's chunks
  const angles = Float64Array.from({ length: 3 * n }, () => 6 * rand() - 3);
  const expected = convert(angles, { from: 'euler', to: 'matrix', seq: 'ZYX' });
  for (const i of [0, 4096, n - 1]) {
    assertSameBits(Array.from(expected.subarray(9 * i, 9 * i + 9)), Rotation.fromEuler('ZYX', angles.subarray(3 * i, 3 * i + 3)).toMatrix(),
      `item ${i} of the reference`);
  }
  // The results written over the input as they come: 9 numbers per item
  // where the input has 3, from the same start.
  const buffer = new ArrayBuffer(8 * 9 * n);
  const input = new Float64Array(buffer, 0, 3 * n);
  input.set(angles);
  const out = new Float64Array(buffer);
  assert.equal(convert(input, { from: 'euler', to: 'matrix', seq: 'ZYX', out }), out);
  assertSameBits(Array.from(out), Array.from(expected), 'matrices written over their own Euler angles');

  // In place, the same stride: every item read before it is written.
  const q = randomQuats(rand, n);
  const canonical = convert(q, { from: 'quaternion', to: 'quaternion' });
  const inPlace = q.slice();
  convert(inPlace, { from: 'quaternion', to: 'quaternion', out: inPlace });
  assertSameBits(Array.from(inPlace), Array.from(canonical), 'quaternions normalized in place');

  // Gimbal-lock flags on the bytes of a later chunk's input.
  const qBuffer = new ArrayBuffer(8 * 4 * n);
  const qInput = new Float64Array(qBuffer);
  qInput.set(q);
  const flagsExpected = new Uint8Array(n);
  const eulerExpected = convert(q, { from: 'quaternion', to: 'euler', seq: 'XYZ', gimbalLock: flagsExpected });
  const gimbalLock = new Uint8Array(qBuffer, 8 * 4 * 4096, n);
  const got = outcome(() => convert(qInput, { from: 'quaternion', to: 'euler', seq: 'XYZ', gimbalLock }));
  assert.deepEqual(got, { value: plain(eulerExpected) }, 'Euler angles with flags written over the input');
  assertSameBits(Array.from(gimbalLock), Array.from(flagsExpected), 'the flags');

  // The same through two SharedArrayBuffer objects of one memory (a clone, as one posted to
  // a worker and back): nothing tells them apart, so a shared input is copied first.
  const shared = new SharedArrayBuffer(8 * 9 * n);
  const sharedInput = new Float64Array(shared, 0, 3 * n);
  sharedInput.set(angles);
  const alias = new Float64Array(structuredClone(shared));
  convert(sharedInput, { from: 'euler', to: 'matrix', seq: 'ZYX', out: alias });
  assertSameBits(Array.from(alias), Array.from(expected), 'matrices written over their own Euler angles, through another SharedArrayBuffer');
  const sharedQ = new SharedArrayBuffer(8 * 4 * n);
  new Float64Array(sharedQ).set(q);
  const sharedFlags = new Uint8Array(structuredClone(sharedQ), 8 * 4 * 4096, n);
  const sharedGot = outcome(() => convert(new Float64Array(sharedQ), { from: 'quaternion', to: 'euler', seq: 'XYZ', gimbalLock: sharedFlags }));
  assert.deepEqual(sharedGot, { value: plain(eulerExpected) }, 'flags written over the input through another SharedArrayBuffer');
});

// ---- 12. typed arrays whose species is not their own -------------------------------

test('12. convert never runs a typed array\'s species: another class, other data or a grown memory change nothing', () => {
  const rand = mulberry32(0x5eed12);
  const n = 5000; // two chunks
  const q = randomQuats(rand, n);
  const expected = convert(q, { from: 'quaternion', to: 'rotationVector' });
  let calls = 0;
  /** A species that counts its calls, makes Batches (growing the wasm memory) and gives other numbers. */
  function Other(buffer, offset, length) {
    calls += 1;
    for (let i = 0; i < 4; i++) new Batch(250000, { from: 'matrix', to: 'matrix' }).free();
    return new Float64Array(length).fill(0.5);
  }
  const own = q.slice();
  own.constructor = { [Symbol.species]: Other };
  class Sub extends Float64Array {
    static get [Symbol.species]() {
      return Other;
    }
  }
  const sub = new Sub(q);
  const f32 = new Float32Array(q);
  const expected32 = convert(new Float32Array(q), { from: 'quaternion', to: 'rotationVector' });
  f32.constructor = { [Symbol.species]: Other };
  for (const [label, input, want] of [['an own constructor', own, expected], ['a subclass', sub, expected], ['a Float32Array', f32, expected32]]) {
    const got = outcome(() => convert(input, { from: 'quaternion', to: 'rotationVector' }));
    assert.deepEqual(got, { value: plain(want) }, label);
  }
  assert.equal(calls, 0, 'the species was called');
  assertStillWorks('after the species');
});

// ---- 13. resizable buffers that shrank -----------------------------------------------

test('13. a view left out of bounds by a shrunk resizable ArrayBuffer is refused naming it, never read as empty', () => {
  /** A view of `n` elements of `Kind` whose resizable buffer then shrank to nothing. */
  const shrunk = (Kind, n) => {
    const buffer = new ArrayBuffer(Kind.BYTES_PER_ELEMENT * n, { maxByteLength: 1024 });
    const view = new Kind(buffer, 0, n);
    buffer.resize(0);
    assert.equal(view.length, 0);
    return view;
  };
  const r = Rotation.fromQuaternion([0.1, 0.2, 0.3, 0.9]);
  const q4 = new Float64Array([0, 0, 0, 1]);
  const C = { from: 'quaternion', to: 'quaternion' };
  runTable([
    ['convert input', () => convert(shrunk(Float64Array, 8), C), /^input: its ArrayBuffer/],
    ['convert input (Float32Array)', () => convert(shrunk(Float32Array, 8), C), /^input: its ArrayBuffer/],
    ['convert opts.out', () => convert(q4, { ...C, out: shrunk(Float64Array, 4) }), /^opts\.out: its ArrayBuffer/],
    ['convert opts.gimbalLock', () => convert(q4, { from: 'quaternion', to: 'euler', seq: 'ZYX', gimbalLock: shrunk(Uint8Array, 1) }), /^opts\.gimbalLock: its ArrayBuffer/],
    ['applyRotations quaternions', () => applyRotations(shrunk(Float64Array, 4), new Float64Array(3)), /^quaternions: its ArrayBuffer/],
    ['applyRotations vectors', () => applyRotations(q4, shrunk(Float64Array, 3)), /^vectors: its ArrayBuffer/],
    ['composeRotations a', () => composeRotations(shrunk(Float64Array, 4), q4), /^a: its ArrayBuffer/],
    ['fromQuaternion q', () => Rotation.fromQuaternion(shrunk(Float64Array, 4)), /^q: its ArrayBuffer/],
    ['fromMatrix m', () => Rotation.fromMatrix(shrunk(Float64Array, 9)), /^m: its ArrayBuffer/],
    ['toMatrix out', () => r.toMatrix(shrunk(Float64Array, 9)), /^out: its ArrayBuffer/],
  ], ([label, call, re]) => assertRefuses(call, re, label, TypeError));
  // Views that fit what is left, and length-tracking ones, are read as they are now.
  const buffer = new ArrayBuffer(64, { maxByteLength: 128 });
  const tracking = new Float64Array(buffer);
  tracking.set([0, 0, 1, 1, 0, 1, 0, 1]);
  buffer.resize(32);
  assertSameBits(convert(tracking, C), convert(new Float64Array([0, 0, 1, 1]), C), 'a length-tracking view after the buffer shrank');
  buffer.resize(0);
  assert.equal(convert(tracking, C).length, 0, 'a length-tracking view of an empty buffer is empty');
});

// ---- 14. a polluted Array.prototype --------------------------------------------------

test('14. accessors for indices on Array.prototype change no result, in a fresh instance and in one already used', () => {
  const run = (k) => {
    const r = k.Rotation.fromQuaternion([0.1, -0.2, 0.3, 0.9]);
    // Plain data: the classes of a fresh instance are its own.
    return [
      k.Rotation.fromQuaternion([0, 0, 1, 1]).toQuaternion(),
      k.Rotation.fromEuler('ZYX', [0.3, -0.2, 0.1]).toQuaternion(),
      k.Rotation.fromMatrix([0, -1, 0, 1, 0, 0, 0, 0, 1]).toQuaternion(),
      k.Rotation.fromMatrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]]).toQuaternion(),
      k.Rotation.fromAxisAngle([0, 0, 2], 1).toQuaternion(),
      k.Rotation.fromUnitVectors([1, 0, 0], [0, 1, 0]).toQuaternion(),
      r.apply([1, 2, 3]),
      r.toMatrix([9, 9, 9, 9, 9, 9, 9, 9, 9]),
      // Holes are filled, not assigned (which would call the setters).
      r.toMatrix(new Array(9)),
      k.Quaternion.fromArray([1, 2, 3, 4]).toArray(),
      k.analyzeMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]),
      k.directx.quaternionRotationMatrix([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
      k.directx.quaternionRotationMatrix([0, 1, 0, -1, 0, 0, 0, 0, 1]),
      k.directx.quaternionMultiply([0, 0, 1, 1], [1, 0, 0, 1]),
    ];
  };
  const expected = outcome(() => run(rotkit));
  assert.ok(expected.value !== undefined, expected.message);
  let fresh, used;
  const poisoned = Array.from({ length: 16 }, (_, i) => String(i));
  try {
    for (const key of poisoned) {
      Object.defineProperty(Array.prototype, key, { get: () => 0.5, set() {}, configurable: true }); // eslint-disable-line no-extend-native
    }
    used = outcome(() => run(rotkit));
    fresh = outcome(() => run(freshInstance()));
  } finally {
    for (const key of poisoned) delete Array.prototype[key];
  }
  assert.deepEqual(used, expected, 'an instance already used');
  assert.deepEqual(fresh, expected, 'a fresh instance');
  // A hole that cannot be filled (a sealed array) is refused in rotkit's words.
  const e = assertRefuses(() => Rotation.identity().toMatrix(Object.seal(new Array(9))), /^out\[0\] could not be written: it is read-only/, 'sealed', TypeError);
  assert.equal(e.kind, 'readOnly');
});

// ---- 15. a replaced array iterator -----------------------------------------------

/**
 * What `run` gives (as `outcome` shows it) while `Array.prototype[Symbol.iterator]`
 * is `iterator`; made plain after it is put back, since plain() iterates arrays itself.
 */
function underIterator(iterator, run) {
  const original = Array.prototype[Symbol.iterator];
  let raw;
  try {
    Array.prototype[Symbol.iterator] = iterator; // eslint-disable-line no-extend-native
    try {
      raw = { value: run() };
    } catch (e) {
      raw = { error: e };
    }
  } finally {
    Array.prototype[Symbol.iterator] = original; // eslint-disable-line no-extend-native
  }
  return raw.error === undefined ? { value: plain(raw.value) } : { error: raw.error?.constructor?.name, message: String(raw.error?.message) };
}

test('15. a replaced Array.prototype[Symbol.iterator] changes no result', () => {
  // Made before the iterator is replaced: the constructor iterates the array.
  const angles = new Float64Array([30, 20, 10]);
  const run = () => [
    Quaternion.fromArray([1, 2, 3, 4]),
    Quaternion.fromArray([1, 2, 3, 4], { scalarFirst: true }),
    directx.quaternionRotationRollPitchYaw(0.1, 0.2, 0.3),
    directx.matrixRotationRollPitchYaw(0.1, 0.2, 0.3),
    directx.quaternionToAxisAngle([0, 0, 1, 1]),
    Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true }),
    Rotation.identity().toQuaternion({ scalarFirst: true }),
    convert(angles, { from: 'euler', to: 'quaternion', seq: 'ZYX', degrees: true }),
  ];
  const expected = outcome(run);
  assert.ok(expected.value !== undefined, expected.message);
  const got = underIterator(function* poisoned() {
    yield 0.5;
  }, run);
  assert.deepEqual(got, expected);
});

test('15. a replaced Array.prototype[Symbol.iterator] changes no result of the toolkit, even in its first calls', () => {
  // Typed arrays made before the iterator is replaced: their constructor iterates an array.
  const typed = (a) => new Float64Array(a);
  const [q, a6, b6, w2, zyx, m9, aa, rv, angles, frameQ, frameV] = [
    [0, 0, 1, 1, 1, 2, 3, 4], [1, 0, 0, 0, 1, 0], [0, 1, 0, -1, 0, 0], [1, 2], [0.1, 0.2, 0.3, 1, 2, 3],
    [0, -1, 0, 1, 0, 0, 0, 0, 1], [0, 0, 1, 0.5], [0, 0, 0.5], [0.1, 0.2, 0.3], [0.5, 0.5, 0.5, 0.5], [1, 2, 3],
  ].map(typed);
  const run = (k) => {
    const davenport = new k.DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic');
    return [
      k.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]], { weights: [1, 2] }).rotation.toQuaternion(),
      k.alignVectors(a6, b6, { weights: w2 }).rssd,
      k.mean(q, { weights: [1, 3] }).toQuaternion(),
      k.mean([k.Rotation.fromQuaternion([0, 0, 1, 1]), k.Rotation.identity()]).toQuaternion(),
      k.Rotations.fromQuaternions(q).toQuaternions(),
      k.Rotations.fromEuler('ZYX', zyx).toQuaternions(),
      k.Rotations.fromMatrices(m9).toQuaternions(),
      k.Rotations.fromAxisAngles(aa).toQuaternions(),
      k.Rotations.fromRotationVectors(rv).toQuaternions(),
      k.findConventions([0.1, 0.2, 0.3], { quaternion: [0.0342708, 0.1060205, 0.1435722, 0.9833474] }, { decimals: 7 }).length,
      k.findConventions([0.1, 0.2, 0.3], { matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1] }).length,
      k.lookAt([0, 1, 0], undefined, { axes: 'ros' }).toQuaternion(),
      k.lookAt([0, 1, 0], [0, 0, 1], { axes: { forward: '+X', up: '+Z' } }).toQuaternion(),
      davenport.quaternionsFromAngles(angles),
      davenport.anglesFromQuaternions(q),
      k.changeFrames(frameQ, 'FLU', 'RUF'),
      k.changeFrameVectors(frameV, 'FLU', 'RDF'),
      k.Rotation.fromEuler('ZYX', [1, 2, 3], { degrees: true }).toQuaternion(),
    ];
  };
  const toolkit = require('../../pkg/toolkit');
  const expected = outcome(() => run(toolkit));
  assert.ok(expected.value !== undefined, expected.message);
  for (const key of Object.keys(require.cache)) if (/[\\/]pkg[\\/]/.test(key)) delete require.cache[key];
  const fresh = require('../../pkg/toolkit');
  // Yields the right number of items, of the wrong values.
  const fake = new Float64Array(9).fill(0.25);
  function poisoned() {
    let i = 0;
    return { next: () => (i++ < 2 ? { value: i === 1 ? fake : 1, done: false } : { value: undefined, done: true }) };
  }
  for (const [label, k] of [['an instance already used', toolkit], ['a fresh instance (its tables read under the replaced iterator)', fresh]]) {
    assert.deepEqual(underIterator(poisoned, () => run(k)), expected, label);
  }
});

test('15. a replaced typed-array iterator changes no result', () => {
  const TypedArrayPrototype = Object.getPrototypeOf(Int8Array.prototype);
  const toolkit = require('../../pkg/toolkit');
  const run = () => [
    directx.quaternionRotationRollPitchYaw(0.1, 0.2, 0.3),
    directx.matrixRotationX(0.3),
    directx.quaternionRotationMatrix([0, 1, 0, -1, 0, 0, 0, 0, 1]),
    toolkit.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]).sensitivity,
    toolkit.mean(new Float64Array([0, 0, 1, 1, 1, 0, 0, 1])).toQuaternion(),
  ];
  const expected = outcome(run);
  assert.ok(expected.value !== undefined, expected.message);
  const { [Symbol.iterator]: iterator, values } = TypedArrayPrototype;
  let got;
  try {
    const poisoned = function* () {
      yield 0.25;
    };
    TypedArrayPrototype[Symbol.iterator] = poisoned;
    TypedArrayPrototype.values = poisoned;
    try {
      got = { raw: run() };
    } catch (e) {
      got = { error: e?.constructor?.name, message: String(e?.message) };
    }
  } finally {
    TypedArrayPrototype[Symbol.iterator] = iterator;
    TypedArrayPrototype.values = values;
  }
  assert.deepEqual(got.raw === undefined ? got : { value: plain(got.raw) }, expected);
});

// ---- 16. a subarray of a Batch view ------------------------------------------------

test("16. a subarray of a Batch view, kept after free() or after its Batch's and its view's collection, cannot change another Batch's data", async () => {
  v8.setFlagsFromString('--expose-gc');
  const gc = vm.runInNewContext('gc');
  const rand = mulberry32(0x5eed16);
  const opts = { from: 'quaternion', to: 'matrix' };
  const n = 64;
  const data = randomQuats(rand, n);
  const subarrays = (b) => [b.input.subarray(0, 4 * n), b.output.subarray(9), b.gimbalLock.subarray(1, 3)];
  // Room made first (no view taken, so its free() detaches nothing), so that the batches below
  // need not grow the memory, which would detach the subarrays and prove nothing.
  new Batch(1 << 16, opts).free();
  // free(): every view of wasm memory is detached at once, so its memory is
  // released now (held until the views were collected, a synchronous loop
  // of batches ran out of memory).
  const freed = [];
  for (let i = 0; i < 8; i++) {
    const b = new Batch(n, opts);
    freed.push(...subarrays(b));
    b.free();
    assert.ok(freed.every((p) => p.length === 0), `batch ${i}: the subarrays are detached by free()`);
  }
  // A view of the caller's own over a getter's view's buffer, that view since collected (so no
  // longer counted): free() detached nothing, and it wrote into the next batch's data.
  const mine = new Batch(n, opts);
  const own = (() => {
    const v = mine.input;
    return new Float64Array(v.buffer, v.byteOffset, 4);
  })();
  for (let i = 0; i < 4; i++) {
    gc();
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  mine.free();
  assert.equal(own.length, 0, "a view of the caller's own is detached by free() too");
  // Collected without free(): only the subarrays stay reachable; the
  // Batches and the views they came from are collected, and the
  // FinalizationRegistry has its turn, but the memory stays theirs.
  const collected = [];
  for (let i = 0; i < 8; i++) collected.push(...subarrays(new Batch(n, opts)));
  for (let i = 0; i < 4; i++) {
    gc();
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  const batches = Array.from({ length: 8 }, () => {
    const b = new Batch(n, opts);
    b.input.set(data);
    return b;
  });
  assert.ok(collected.every((p) => p.length > 0), 'the subarrays are not detached (the memory did not grow)');
  for (const p of [...freed, ...collected]) scribble(p, p instanceof Uint8Array ? 1 : NaN);
  batches.forEach((b, i) => assertSameBits(Array.from(b.input), Array.from(data), `Batch ${i}'s input after writes through old subarrays`));
  // Borrowed by an array of the caller's own, the view's subarray is that array's.
  const borrowed = batches[0].input.subarray.call(Float64Array.of(1, 2, 3, 4), 1, 3);
  assert.deepEqual([...borrowed], [2, 3]);
  batches.forEach((b) => b.free());
  assertStillWorks('after the stale subarrays');
});

// ---- 17. accessors for the names of results ------------------------------------------

/** An accessor whose setter drops the value and whose getter reads 0.5. */
const SWALLOWING = { get: () => 0.5, set() {}, configurable: true };
/**
 * For `key`, a setter that defines an own property in the assigned value's
 * place, a changed one (a number plus 1, a text with '!'): no entry goes missing.
 * @param {string} key
 */
const changing = (key) => ({
  get: () => 0.5,
  set(v) {
    const changed = typeof v === 'number' ? v + 1 : typeof v === 'string' ? `${v}!` : v;
    Object.defineProperty(this, key, { value: changed, writable: true, enumerable: true, configurable: true });
  },
  configurable: true,
});
/** As `changing`, but the setter removes itself from `proto` when it runs: no setter is left to see afterwards. */
const vanishing = (key, proto) => ({
  get: () => 0.5,
  set(v) {
    delete proto[key];
    const changed = typeof v === 'number' ? v + 1 : typeof v === 'string' ? `${v}!` : v;
    Object.defineProperty(this, key, { value: changed, writable: true, enumerable: true, configurable: true });
  },
  configurable: true,
});

/**
 * What `run` gives while `proto` has the property `descriptor` (by default
 * SWALLOWING) for each of `keys`: the raw result (or error) is made plain
 * only after the properties are gone.
 */
function underAccessors(proto, keys, run, descriptor = SWALLOWING) {
  let raw;
  const between = proto !== Array.prototype && proto !== Object.prototype;
  try {
    if (between) Object.setPrototypeOf(Array.prototype, proto);
    for (const key of keys) Object.defineProperty(proto, key, typeof descriptor === 'function' ? descriptor(key, proto) : descriptor);
    try {
      raw = { value: run() };
    } catch (e) {
      raw = { error: e };
    }
  } finally {
    for (const key of keys) delete proto[key];
    if (between) Object.setPrototypeOf(Array.prototype, Object.prototype);
  }
  if (raw.error === undefined) return { value: plain(raw.value) };
  const e = raw.error;
  return { error: e?.constructor?.name, kind: Object.hasOwn(e, 'kind') ? e.kind : undefined, param: Object.hasOwn(e, 'param') ? e.param : undefined };
}

/** The refusal `fn` throws as data (its own fields); a refusal rotkit marks 'intercepted' thrown on. */
function refused(fn) {
  try {
    fn();
  } catch (e) {
    if (e.kind === 'intercepted') throw e;
    return { name: e.constructor.name, kind: e.kind, param: e.param, message: e.message };
  }
  throw new Error('not refused');
}

/**
 * An object to put between Array.prototype and Object.prototype:
 * `underAccessors` makes it Array.prototype's prototype while its accessors
 * are defined, and restores the chain after.
 */
function reparented() {
  return Object.create(Object.prototype);
}

test('17. accessors on Array.prototype and Object.prototype for the names of results: the same result, or a TypeError saying so', () => {
  const q = new Float64Array([0, 0, 1, 1, 1, 0, 0, 1]);
  const seen = [0.1, 0.2, 0.3];
  const expected = { quaternion: [0.0342708, 0.1060205, 0.1435722, 0.9833474] };
  // Each call, and whether what crosses from the core (built by
  // serde-wasm-bindgen, which assigns) is refused rather than returned
  // with holes; what the façade builds itself comes out the same.
  const cases = (k) => [
    ['eulerSequences', () => k.eulerSequences(), false],
    ['Rotations concat', () => k.Rotations.fromQuaternions(q).concat(k.Rotations.fromQuaternions(q), k.Rotation.identity()).toQuaternions(), false],
    ['Rotations toJSON', () => k.Rotations.fromQuaternions(q).toJSON(), false],
    ['Rotations.of', () => k.Rotations.of(k.Rotation.identity(), k.Rotation.fromQuaternion([0, 0, 1, 1])).toQuaternions(), false],
    ['DavenportAxes', () => new k.DavenportAxes([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic').quaternionsFromAngles(new Float64Array([0.1, 0.2, 0.3])), false],
    ['toEuler', () => k.Rotation.fromQuaternion([0.1, -0.2, 0.3, 0.9]).toEuler('ZYX'), false],
    ['analyzeMatrix', () => k.analyzeMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]), true],
    ['findConventions', () => k.findConventions(seen, expected, { decimals: 7 }), true],
    ['presets', () => k.presets().map((p) => p.id), true],
    ['lookAt', () => k.lookAt([0, 1, 0], undefined, { axes: 'ros' }).toQuaternion(), true],
    ['lookAt with axes', () => k.lookAt([0, 1, 0], undefined, { axes: { forward: '+X', up: '+Z' } }).toQuaternion(), true],
    ['preset', () => k.preset('unity'), true],
    ['a refusal', () => refused(() => k.Rotation.fromQuaternion([0, 0, 0, 0])), true],
  ];
  const toolkit = require('../../pkg/toolkit');
  const fresh = () => {
    for (const key of Object.keys(require.cache)) if (/[\\/]pkg[\\/]/.test(key)) delete require.cache[key];
    return require('../../pkg/toolkit');
  };
  const names = ['determinant', 'sequence', 'residual', 'id', 'passive', 'ros', '+X', 'param', 'kind', 'x', 'w', 'world', 'ZYX'];
  const indices = Array.from({ length: 16 }, (_, i) => String(i));
  const attacks = [
    ['Array.prototype indices 0–15', Array.prototype, indices, SWALLOWING],
    ['Array.prototype indices 0–15, changing', Array.prototype, indices, changing],
    ['Object.prototype names', Object.prototype, names, SWALLOWING],
    ['Object.prototype names, changing', Object.prototype, names, changing],
    // One name at a time: a setter that removes itself leaves none behind to see after the call.
    ...names.map((name) => [`Object.prototype ${name}, changing and vanishing`, Object.prototype, [name], vanishing]),
    ...['0', '1', '2'].map((index) => [`Array.prototype ${index}, changing and vanishing`, Array.prototype, [index], vanishing]),
    // A prototype put between Array.prototype and Object.prototype, with index setters.
    ['a prototype under Array.prototype', reparented(), indices, changing],
    ['Object.prototype read-only names', Object.prototype, names, { value: 0.5, writable: false, configurable: true }],
  ];
  const want = cases(toolkit).map(([, call]) => outcome(call));
  for (const w of want) assert.ok(w.value !== undefined, w.message);
  for (const [attack, proto, keys, descriptor] of attacks) {
    // An instance already used (its tables read), then a fresh one, whose
    // first calls read the core's tables under the accessors.
    for (const [which, k] of [['used', toolkit], ['fresh', fresh()]]) {
      cases(k).forEach(([label, call, crosses], i) => {
        const got = underAccessors(proto, keys, call, descriptor);
        if (got.value !== undefined) {
          assert.deepEqual(got, want[i], `${attack}, ${which}: ${label} gives the same result`);
        } else {
          assert.ok(crosses, `${attack}, ${which}: ${label} threw ${got.error} (${got.kind})`);
          assert.equal(got.error, 'TypeError', `${attack}, ${which}: ${label}`);
          assert.equal(got.kind, 'intercepted', `${attack}, ${which}: ${label}`);
          assert.equal(typeof got.param, 'string', `${attack}, ${which}: ${label} names its parameter`);
        }
      });
      // Nothing the attack reached is kept: with the prototypes clean again, every call gives its result.
      cases(k).forEach(([label, call], i) => assert.deepEqual(outcome(call), want[i], `${attack}, ${which}: ${label} afterwards`));
    }
  }
  // Under the Array.prototype accessors, the core's arrays are refused: at
  // least one case must have met the attack (else the test proves nothing).
  const met = cases(fresh()).filter(([label, call, crosses]) => crosses && underAccessors(Array.prototype, ['0'], call).kind === 'intercepted');
  assert.ok(met.length > 0, 'some result crossed with an array under attack');
});

// ---- 18. built-ins replaced after load ------------------------------------------------

test('18. built-ins a page replaces after rotkit loaded change no result of the toolkit; nor does a species', () => {
  const k = require('../../pkg/toolkit');
  const a = k.Rotations.random(3, { seed: 1 });
  const b = k.Rotations.random(3, { seed: 2 });
  const spline = new k.RotationSpline([0, 1, 2], k.Rotations.random(3, { seed: 3 }));
  const slerp = new k.Slerp([0, 1, 2], k.Rotations.random(3, { seed: 4 }));
  const run = () => [
    a.multiply(b).toQuaternions(), a.inverse().toQuaternions(), a.apply(new Float64Array([1, 2, 3])), a.magnitude(),
    a.concat(b).toQuaternions(), a.slice(1, 3).toQuaternions(), k.Rotations.fromQuaternions(new Float64Array([0, 0, 1, 1, 1, 0, 0, 1])).toQuaternions(),
    k.alignVectors(new Float64Array([1, 0, 0, 0, 1, 0]), new Float64Array([0, 1, 0, -1, 0, 0])).rotation.toQuaternion(),
    k.changeFrames(new Float64Array([0.5, 0.5, 0.5, 0.5]), 'FLU', 'RUF'), k.changeFrameVectors(new Float64Array([1, 2, 3]), 'FLU', 'RDF'),
    k.composeRotations(a.toQuaternions(), b.toQuaternions()), k.applyRotations(a.toQuaternions(), new Float64Array(9).fill(1)),
    slerp.atTimes([0.5, 1.5]).toQuaternions(), spline.atTimes([0.5, 1.5]).toQuaternions(), spline.angularRate([0.5, 1.5]),
    k.findConventions([0.1, 0.2, 0.3], { quaternion: [0.9833474, 0.0342708, 0.1060205, 0.1435722], order: 'wxyz' }, { decimals: 7 }).length,
  ];
  const expected = outcome(run);
  assert.ok(expected.value !== undefined, expected.message);
  const T = Object.getPrototypeOf(Float64Array.prototype);
  // Each replacement misbehaves only when called: a reversed map, a set that writes nothing, ...
  // (Not subarray: wasm-bindgen's generated glue calls it on the module's memory to pass strings.)
  const replacements = [
    [Array.prototype, 'map', (orig) => function (...args) { return orig.apply(this, args).reverse(); }],
    [Array.prototype, 'forEach', () => function () {}],
    [Array.prototype, 'reduce', () => function () { return 0; }],
    [Array.prototype, 'indexOf', () => function () { return 0; }],
    [T, 'set', () => function () {}],
    [T, 'slice', () => function () { return new Float64Array(4); }],
  ];
  for (const [owner, key, make] of replacements) {
    const orig = owner[key];
    let result, error;
    try {
      owner[key] = make(orig);
      result = run();
    } catch (e) {
      error = e;
    } finally {
      owner[key] = orig;
    }
    // Made plain after the built-in is back: plain() uses them itself.
    assert.equal(error, undefined, `${key} replaced: ${error?.message}`);
    assert.deepEqual({ value: plain(result) }, expected, `${key} replaced`);
  }
  // The caller's own species is not called where one vector is tiled for every rotation.
  const v = new Float64Array([1, 2, 3]);
  v.constructor = { [Symbol.species]: function () { return new Float64Array([9, 9, 9]); } };
  class Short extends Float64Array {
    static get [Symbol.species]() { return function () { return new Float64Array(1); }; }
  }
  const want = plain(k.Rotations.identity(2).apply(new Float64Array([1, 2, 3])));
  assert.deepEqual(plain(k.Rotations.identity(2).apply(v)), want, 'an own constructor');
  assert.deepEqual(plain(k.Rotations.identity(2).apply(new Short([1, 2, 3]))), want, 'a subclass');
});

// ---- 19. a stack that runs out inside wasm --------------------------------------------

test('19. a stack that runs out inside a call leaves no shared state held: later calls work', () => {
  const k = require('../../pkg/toolkit');
  const q = new Float64Array([0, 0, 0, 1]);
  const set = k.Rotations.fromQuaternions(q);
  let max = 0;
  const probe = (n) => { max = n; probe(n + 1); };
  try { probe(0); } catch { /* the stack's depth */ }
  const at = (n) => (n > 0 ? at(n - 1) : set.toEuler('ZYX'));
  // Calls at every depth near the limit: some run out of stack inside wasm,
  // which the glue's borrow of the chunk buffers then never releases.
  for (let i = 0; i < 3000; i++) {
    try { at(max - i); } catch { /* RangeError: Maximum call stack size exceeded */ }
  }
  assert.deepEqual(Array.from(k.Rotations.fromQuaternions(q).toQuaternions()), [0, 0, 0, 1]);
  assert.equal(k.convert(q, { from: 'quaternion', to: 'matrix' }).length, 9);
  assert.deepEqual(Array.from(k.mean(q).toQuaternion()), [0, 0, 0, 1]);
});

// ---- 20. exceptions through wasm frames ------------------------------------------

test('20. thousands of exceptions through wasm frames (stack overflows, a throwing setter) leave every later call working', () => {
  const q = new Float64Array([0, 0, 0, 1]);
  const call = () => convert(q, { from: 'quaternion', to: 'matrix' });
  // At every depth near the limit: many run out of stack inside wasm, whose
  // frames' epilogues (which give back the shadow stack) are skipped. Seven
  // such sweeps used the whole 1 MB stack: every later call trapped.
  for (let i = 0; i < 20; i++) (function deeper() { try { deeper(); } catch { /* stack */ } try { call(); } catch { /* stack */ } })();
  assertStillWorks('after stack overflows');
  // A page's setter that throws while the core builds a refusal: it threw
  // inside wasm 20,000 times (the stack ran out after about 3,400).
  Object.defineProperty(Object.prototype, 'kind', { set() { throw new Error('page setter'); }, configurable: true });
  try {
    for (let i = 0; i < 20000; i++) {
      try { Rotation.fromQuaternion([0, 0, 0, 0]); } catch (e) { assert.equal(e.message, 'page setter'); }
    }
  } finally {
    delete Object.prototype.kind;
  }
  assertStillWorks('after throwing setters');
  assertRefuses(() => Rotation.fromQuaternion([0, 0, 0, 0]), /^q: is zero/, 'a refusal afterwards', RangeError);
});

// ---- 21. species on the glue's typed-array classes -------------------------------------

test('21. a species or constructor a page sets on Float64Array or Uint8Array: the right result or a TypeError saying so', () => {
  const k = require('../../pkg/toolkit');
  const q = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  const want = convert(q, { from: 'quaternion', to: 'rotationVector' });
  const wantSet = k.Rotations.fromQuaternions(q).toRotationVectors();
  /** A class whose views show other memory, as `subarray` would be given. */
  class Elsewhere extends Float64Array {
    constructor(buffer, offset, length) {
      super(typeof buffer === 'number' ? buffer : length);
    }
  }
  class Bytes extends Uint8Array {
    constructor(buffer, offset, length) {
      super(typeof buffer === 'number' ? buffer : length);
    }
  }
  const TypedArray = Object.getPrototypeOf(Float64Array);
  const hooks = [
    ['Float64Array[Symbol.species]', () => Object.defineProperty(Float64Array, Symbol.species, { get: () => Elsewhere, configurable: true }), () => delete Float64Array[Symbol.species]],
    ['Uint8Array[Symbol.species]', () => Object.defineProperty(Uint8Array, Symbol.species, { get: () => Bytes, configurable: true }), () => delete Uint8Array[Symbol.species]],
    ['Float64Array.prototype.constructor', () => { Float64Array.prototype.constructor = Elsewhere; }, () => { Float64Array.prototype.constructor = Float64Array; }],
  ];
  const speciesOf = Object.getOwnPropertyDescriptor(TypedArray, Symbol.species);
  hooks.push(['%TypedArray%[Symbol.species]', () => Object.defineProperty(TypedArray, Symbol.species, { get() { return this === Uint8Array ? Bytes : Elsewhere; }, configurable: true }), () => Object.defineProperty(TypedArray, Symbol.species, speciesOf)]);
  for (const [label, hook, unhook] of hooks) {
    hook();
    try {
      const calls = [
        ['convert', () => convert(q, { from: 'quaternion', to: 'rotationVector' }), want],
        ['Rotations', () => k.Rotations.fromQuaternions(q).toRotationVectors(), wantSet],
        ['a new sequence', () => Rotation.fromEuler('yzy', [0.3, 0, 0]).toQuaternion(), [0, Math.sin(0.15), 0, Math.cos(0.15)]],
        ['a Batch view', () => new Batch(2, { from: 'quaternion', to: 'matrix' }).input.length, 8],
      ];
      for (const [name, fn, expected] of calls) {
        const got = outcome(fn);
        if (got.error === undefined) assert.deepEqual(got, { value: plain(expected) }, `${label}: ${name}`);
        else assert.match(got.message, /intercepted|a Symbol\.species or constructor on Float64Array or Uint8Array/, `${label}: ${name}: ${got.message}`);
      }
    } finally {
      unhook();
    }
  }
  assertStillWorks('after the species');
});

// ---- 22. Map and WeakSet methods replaced --------------------------------------------

test('22. Map.prototype and WeakSet.prototype methods a page replaces after rotkit loaded change no result', () => {
  const want = Rotation.fromEuler('ZYX', [0.3, 0, 0]).toQuaternion();
  Rotation.fromEuler('XYZ', [0.3, 0, 0]);
  const { get, set } = Map.prototype;
  const { has } = WeakSet.prototype;
  Map.prototype.get = function (key) { return get.call(this, key === 'ZYX' ? 'XYZ' : key === 'degres' ? 'degrees' : key); };
  Map.prototype.set = function () { return this; };
  WeakSet.prototype.has = () => true;
  try {
    assert.deepEqual(Rotation.fromEuler('ZYX', [0.3, 0, 0]).toQuaternion(), want);
    assert.deepEqual(Rotation.fromEuler('zxz', [0.3, 0, 0]).toQuaternion(), [0, 0, Math.sin(0.15), Math.cos(0.15)]);
    assertRefuses(() => Rotation.fromEuler('ZYX', [0.3, 0, 0], { degres: true }), /^opts: unknown option 'degres'/, 'a misspelt option', TypeError);
  } finally {
    Object.assign(Map.prototype, { get, set });
    WeakSet.prototype.has = has;
  }
});

// ---- 23. out and gimbalLock on aliases of one SharedArrayBuffer ----------------------------

test('23. out and gimbalLock on two SharedArrayBuffer objects of one memory are refused, as on one', () => {
  const sab = new SharedArrayBuffer(64);
  const alias = structuredClone(sab);
  const input = new Float64Array([0, 0, 0, 1, 0, Math.SQRT1_2, 0, Math.SQRT1_2]);
  for (const lockBuffer of [sab, alias]) {
    assertRefuses(
      () => convert(input, { from: 'quaternion', to: 'euler', seq: 'ZYX', out: new Float64Array(sab, 0, 6), gimbalLock: new Uint8Array(lockBuffer, 0, 2) }),
      /^opts\.gimbalLock shares memory with opts\.out/,
      lockBuffer === sab ? 'one object' : 'an alias',
      TypeError,
    );
  }
  // Two memories at the same offsets, as a worker pipeline lays out its results and its flags, are
  // not one: they were refused as overlapping by their offsets alone.
  const out = new Float64Array(new SharedArrayBuffer(48));
  const gimbalLock = new Uint8Array(new SharedArrayBuffer(2));
  gimbalLock[0] = 7;
  convert(input, { from: 'quaternion', to: 'euler', seq: 'ZYX', out, gimbalLock });
  assert.deepEqual(Array.from(out), [0, 0, 0, 0, Math.PI / 2, 0]);
  assert.deepEqual(Array.from(gimbalLock), [0, 1]);
  // What tells them apart, a byte written through one and read through the other, is set back:
  // a refused call leaves every byte of both as it was.
  const before = Array.from(new Uint8Array(sab));
  assertRefuses(
    () => convert(input, { from: 'quaternion', to: 'euler', seq: 'ZYX', out: new Float64Array(sab, 8, 6), gimbalLock: new Uint8Array(alias, 9, 2) }),
    /^opts\.gimbalLock shares memory with opts\.out/,
    'an alias at an odd offset',
    TypeError,
  );
  assert.deepEqual(Array.from(new Uint8Array(sab)), before, 'the probed byte is set back');
  // An input on a SharedArrayBuffer: its results into another one (a worker's usual layout) are
  // right, as they are into an alias of its own memory, written over it item by item.
  const shared = new Float64Array(new SharedArrayBuffer(8 * 8));
  shared.set(input);
  const into = new Float64Array(new SharedArrayBuffer(8 * 6));
  convert(shared, { from: 'quaternion', to: 'euler', seq: 'ZYX', out: into });
  assert.deepEqual(Array.from(into), [0, 0, 0, 0, Math.PI / 2, 0]);
  const over = new Float64Array(structuredClone(shared.buffer), 0, 6);
  convert(shared, { from: 'quaternion', to: 'euler', seq: 'ZYX', out: over });
  assert.deepEqual(Array.from(over), [0, 0, 0, 0, Math.PI / 2, 0], 'over its own input, through an alias');
});

// ---- 24. a nested call while a frame's refusal is built ---------------------------------

test('24. a setter that calls rotkit while a frame refusal is built: intercepted, and the live frames are not overwritten', () => {
  const k = require('../../pkg/toolkit');
  const r = k.Rotation.fromEuler('xyz', [0.1, 0.2, 0.3]);
  assertRefuses(() => k.changeFrame(r, 'ross', 'ENU'), /^from: 'ross' is not a coordinate frame.*did you mean 'ros'\?/, 'near a preset id', RangeError);
  const seen = [];
  let once = true;
  const defineOwn = (o, key, value) => Object.defineProperty(o, key, { value, writable: true, enumerable: true, configurable: true });
  // The refusal's object is built in wasm; a convert() inside its setter set
  // the shadow stack back over that build's frames, which then read the
  // chunk buffers' memory as their strings.
  Object.defineProperty(Object.prototype, 'kind', { configurable: true, set(v) {
    if (once) { once = false; k.convert(new Float64Array([0.1, 0.2, 0.3, 0.9]), { from: 'quaternion', to: 'euler', seq: 'ZYX' }); }
    defineOwn(this, 'kind', v);
  } });
  Object.defineProperty(Object.prototype, 'reason', { configurable: true, set(v) { seen.push(v); defineOwn(this, 'reason', v); } });
  try {
    assertRefuses(() => k.changeFrame(r, 'ross', 'ENU'), /^from: /, 'with the setters', TypeError);
  } finally {
    delete Object.prototype.kind;
    delete Object.prototype.reason;
  }
  assert.deepEqual(seen, ['length: it must be 3 letters or 3 signed axes']);
  assertStillWorks('after the nested call');
});

// ---- 25. a Batch held for good --------------------------------------------------------

test('25. a Batch whose call ran out of stack inside wasm: later calls say so, and collecting it ends no process', () => {
  const script = `
    const { Batch, Rotation } = require(${JSON.stringify(require.resolve('../../pkg'))});
    let b = new Batch(1, { from: 'quaternion', to: 'matrix' });
    b.input.set([0, 0, 0, 1]);
    for (let i = 0; i < 3; i++) (function deeper() { try { deeper(); } catch {} try { b.runOne(); } catch {} })();
    let message = 'not held';
    try { b.runOne(); } catch (e) { message = e.constructor.name + ': ' + e.message; }
    console.log(message);
    b = null;
    setTimeout(() => { gc(); setTimeout(() => { gc(); console.log(Rotation.fromQuaternion([0, 0, 1, 1]).toQuaternion().join()); }, 50); }, 10);
  `;
  const run = spawnSync(process.execPath, ['--expose-gc', '-e', script], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  const [held, after] = run.stdout.trim().split('\n');
  // The loop may or may not run out of stack inside the call; where it did,
  // the Batch says so (it was wasm-bindgen's "recursive use of an object").
  assert.ok(held === 'not held' || held === 'TypeError: this: a call on it ran out of stack inside wasm and never returned, which holds its memory for good: make a new one', held);
  assert.equal(after, Rotation.fromQuaternion([0, 0, 1, 1]).toQuaternion().join());
});

test('25. a Slerp whose call ran out of stack inside wasm can still be freed without an error (it stays held)', () => {
  const k = require('../../pkg/toolkit');
  const threw = [];
  for (let round = 0; round < 40; round++) {
    const s = new k.Slerp([0, 1], k.Rotations.random(2, { seed: round }));
    (function deeper() { try { deeper(); } catch { /* stack */ } try { s.at(0.5); } catch { /* stack */ } })();
    // Held by the call that never returned, free() threw wasm-bindgen's
    // "attempted to take ownership of Rust value while it was borrowed".
    try { s.free(); } catch (e) { threw.push(e.message); }
  }
  assert.deepEqual(threw, []);
  assertStillWorks('after the held interpolators');
});

// ---- 26. the toolkit's caches and a species ----------------------------------------------

test('26. the toolkit\'s frame and preset caches under a replaced Map.prototype; eulerSequences() under a species', () => {
  const k = require('../../pkg/toolkit');
  const want = [k.changeFrameVector([1, 2, 3], 'NED', 'ENU'), k.changeFrameVector([1, 2, 3], 'ros', 'unity'), k.preset('unity').world];
  const { get, set } = Map.prototype;
  Map.prototype.get = function (key) { return get.call(this, key === 'ENU' ? 'NED' : key === 'unity' ? 'ros' : key); };
  Map.prototype.set = function () { return this; };
  try {
    assert.deepEqual([k.changeFrameVector([1, 2, 3], 'NED', 'ENU'), k.changeFrameVector([1, 2, 3], 'ros', 'unity'), k.preset('unity').world], want);
  } finally {
    Object.assign(Map.prototype, { get, set });
  }
  const script = `
    const k = require(${JSON.stringify(require.resolve('../../pkg/toolkit'))});
    Object.defineProperty(Uint8Array, Symbol.species, { get: () => class extends Uint8Array { constructor(b, o, n) { super(typeof b === 'number' ? b : n); } }, configurable: true });
    let got;
    try { got = k.eulerSequences().join(); } catch (e) { got = e.kind; }
    delete Uint8Array[Symbol.species];
    console.log(got, k.eulerSequences().length);
  `;
  const run = spawnSync(process.execPath, ['-e', script], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  assert.equal(run.stdout.trim(), 'intercepted 24');
});

// ---- 27. the toolkit's own ways in -----------------------------------------------------

test('27. a swapped base class, a replaced Map forEach, Proxy lengths that are no lengths, Object.prototype.item', () => {
  const k = require('../../pkg/toolkit');
  // super() calls whatever the class's prototype is then: a page's stand-in
  // was handed the token that forges any Rotation (non-unit, NaN) or set.
  for (const [C, name] of [[k.Slerp, 'Slerp'], [k.RotationSpline, 'RotationSpline']]) {
    const base = Object.getPrototypeOf(C);
    let handed;
    Object.setPrototypeOf(C, function Steal(...args) { handed = args; return {}; });
    try {
      assertRefuses(() => new C([0, 1], k.Rotations.identity(2)), /base class was replaced/, name, TypeError);
    } finally {
      Object.setPrototypeOf(C, base);
    }
    assert.equal(handed, undefined, name);
    assert.ok(new C([0, 1], k.Rotations.identity(2)) instanceof C);
    // Swapped while super()'s arguments ran (V8 looks the base up after
    // them): the glue's Object.create, which a page may replace, ran there.
    const create = Object.create;
    Object.create = function (proto, ...rest) {
      if (/Interpolator$/.test(proto?.constructor?.name ?? '')) Object.setPrototypeOf(C, function Steal(...args) { handed = args; return {}; });
      return create.call(this, proto, ...rest);
    };
    try {
      assertRefuses(() => new C([0, 1], k.Rotations.identity(2)), /base class was replaced/, `${name}, swapped while built`, TypeError);
    } finally {
      Object.create = create;
      Object.setPrototypeOf(C, base);
    }
    assert.equal(handed, undefined, `${name}, swapped while built`);
  }
  // The required options were checked with the page's Map.prototype.forEach.
  const { forEach } = Map.prototype;
  Map.prototype.forEach = function () {};
  try {
    assertRefuses(() => k.lookAt([1, 0, 0], [0, 0, 1], { axes: { forward: '+Y' } }), /opts\.axes\.up is required/, 'lookAt', TypeError);
    assertRefuses(() => k.convert(new Float64Array(4), {}), /opts\.from is required/, 'convert', TypeError);
  } finally {
    Map.prototype.forEach = forEach;
  }
  // The finder's `expected` keys were checked with the page's Set.prototype.has.
  const { has } = Set.prototype;
  Set.prototype.has = () => true;
  try {
    assertRefuses(() => k.findConventions([0, 0, 0], { quaternion: [0, 0, 0, 1], quaternoin: 1 }), /^expected must be .*'quaternoin'/, 'findConventions', TypeError);
  } finally {
    Set.prototype.has = has;
  }
  // An array Proxy's length is whatever its trap says: 2.5 made a set of
  // length 2.5 whose last rotation read undefined components; NaN an empty result.
  const identity = k.Rotation.identity();
  const lying = (length, items) => new Proxy(items, { get: (t, key) => (key === 'length' ? length : t[key]) });
  for (const length of [2.5, NaN, -1, '2', undefined]) {
    const label = `length ${String(length)}`;
    assertRefuses(() => k.Rotations.fromRotations(lying(length, [identity, identity, identity])), /rotations\.length must be a whole number/, label, RangeError);
    assertRefuses(() => new k.Slerp(lying(length, [0, 1, 2]), k.Rotations.identity(3)), /times\.length must be a whole number/, label, RangeError);
    assertRefuses(() => k.alignVectors(lying(length, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]), /a\.length must be a whole number/, label, RangeError);
    assertRefuses(() => k.Rotations.identity(3).mean({ weights: lying(length, [1, 1, 1]) }), /opts\.weights\.length must be a whole number/, label, RangeError);
  }
  // The core's refusal object has no own `item` unless it is a batch item's.
  Object.prototype.item = 3;
  try {
    for (const [fn, re] of [
      [() => k.lookAt([0, 0, 0]), /^forward: is zero/],
      [() => Rotation.fromQuaternion([0, 0, 0, 0]), /^q: is zero/],
      [() => new k.Slerp([0, 1], k.Rotations.identity(2)).at(5), /^t: 5 is 4 outside/],
    ]) {
      const e = assertRefuses(fn, re, String(re), RangeError);
      assert.equal(Object.hasOwn(e, 'item'), false, e.message);
    }
  } finally {
    delete Object.prototype.item;
  }
  // util.inspect's method on another `this` gave the engine's "Cannot read properties of null".
  const inspect = Symbol.for('nodejs.util.inspect.custom');
  for (const C of [k.Rotation, k.Quaternion, k.Rotations, k.Slerp, k.RotationSpline, k.DavenportAxes]) {
    for (const other of [null, {}]) assertRefuses(() => C.prototype[inspect].call(other), /^this must be a /, `${C.name} inspect`, TypeError);
  }
  assertStillWorks('after the toolkit\'s ways in');
});
