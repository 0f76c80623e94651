// Interpolation between keyframe rotations: `Slerp` and `RotationSpline`,
// SciPy's classes of the same names over the core's src/keyframes.rs and
// src/spline.rs. Each holds a raw object in wasm memory (the core's
// interpolator), released by `free()` or, for one forgotten, once it is
// garbage-collected. Times are read once into a Float64Array of our own
// before any raw call, so no getter of the caller's runs while wasm works.

import { raw, number, options, NO_OPTIONS, raise, refusal, ok, outArea, reading, typedSet, typedSubarray, instanceError, ownClass, rotationParts, INSPECT, DISPOSE, INTERNAL, freeRaw } from '../arguments.js';
import { allocate, chunks, CHUNK, typedNumbers } from '../buffers.js';
import { numberList } from './lists.js';
import { Rotations, rotationsParts, quaternionsOfList, bitsHash } from './rotations.js';

/** @typedef {import('../rotkit_raw.js').SplineOptions} SplineOptions */
/** @typedef {import('../index.js').Rotation} Rotation */
/** @typedef {import('../rotkit_raw.js').Buffers} Buffers */
/** @typedef {readonly number[] | Float64Array | Float32Array} Times */

/** Either interpolator class (`held` then checks only that it is one). */
const ANY = 'Slerp or RotationSpline';

/** The most times (and keyframes) one call takes: 2^24, the largest `Rotations`. */
const MAX_TIMES = 2 ** 24;

/** Releases the raw objects of interpolators that were never freed. */
const gone = new FinalizationRegistry(freeRaw);
const getPrototypeOf = Object.getPrototypeOf;

/**
 * Refuses to go on unless `C`'s base class is still `Keyframed`: `super()`
 * calls whatever `C`'s prototype is when it runs (V8 looks it up after the
 * arguments, whose glue calls can run a page's replaced `Object.create`),
 * and would hand a replacement the module's token (which forges any
 * Rotation) and the raw interpolator. Called right before a `super()` whose
 * arguments are values already made, so no page code runs in between.
 * @param {Function} C @param {string} cls @param {{ free(): void }} r the raw interpolator, freed if refused
 */
function intactBase(C, cls, r) {
  if (getPrototypeOf(C) !== Keyframed) {
    freeRaw(r);
    throw raise('replacedBase', { class: cls });
  }
}

/**
 * `v`, an array of numbers, Float64Array or Float32Array, as a new
 * Float64Array: its length and each element read once, by index.
 * @param {unknown} v @param {string} param @param {string} [id] the message for a `v` that is no list
 * @returns {Float64Array}
 */
function timeList(v, param, id = 'timeList') {
  return reading(param, () => {
    if (Array.isArray(v)) return numberList(v, param, MAX_TIMES);
    const { array, length } = typedNumbers(v, param, id);
    if (length > MAX_TIMES) throw raise('wholeNumber', { param: `${param}.length`, max: MAX_TIMES, got: length });
    // The real contents, whatever `length` or elements the array claims.
    const out = new Float64Array(length);
    typedSet(out, array);
    return out;
  });
}

/**
 * The keyframes' times and canonical quaternions (4 numbers each), read
 * once: `rotations` is a `Rotations` or an array of live `Rotation`s.
 * @param {unknown} times @param {unknown} rotations
 */
function keyframes(times, rotations) {
  const t = timeList(times, 'times');
  const q = rotationsParts.quaternions(rotations) ?? quaternionsOfList(rotations, 'keyframes');
  return { t, q };
}

/**
 * The raw interpolator `make` builds from the keyframes, copied into new
 * raw buffers (times, then quaternions); the core's refusal thrown (a
 * time's as an item of `times`).
 * @template T
 * @param {Float64Array} t @param {Float64Array} q @param {boolean} spline
 * @param {(b: Buffers, times: number, rotations: number) => T | undefined} make
 * @returns {T}
 */
function build(t, q, spline, make) {
  const b = allocate(t.length + q.length, 0, 0, 'rotations');
  try {
    const keys = Math.max(t.length, q.length / 4);
    // The core's allocations cannot fail softly: check that they fit first.
    if (!raw.interpolation_room(keys, spline)) throw raise('memory', { param: 'rotations', bytes: keys * (spline ? 1024 : 256) });
    const input = b.input();
    typedSet(input, t, 0);
    typedSet(input, q, t.length);
    const r = make(b, t.length, q.length / 4);
    if (r === undefined) throw refusal('times');
    return r;
  } finally {
    b.free();
  }
}

/**
 * `call(buffers, k)` over the times `ts`, a chunk of `k` at a time through
 * the shared chunk buffers, `stride` results per time into a new
 * Float64Array; a refused time thrown as `param item i: …`.
 * @param {Float64Array} ts @param {number} stride @param {(b: Buffers, k: number) => number} call
 * @param {string} param the caller's name for the times
 */
function many(ts, stride, call, param) {
  const n = ts.length;
  const result = new Float64Array(stride * n);
  const b = chunks();
  const input = b.input();
  const output = b.output();
  for (let first = 0; first < n; first += CHUNK) {
    const k = Math.min(CHUNK, n - first);
    typedSet(input, typedSubarray(ts, first, first + k));
    if (call(b, k) < 0) throw refusal(param, undefined, undefined, first);
    typedSet(result, typedSubarray(output, 0, stride * k), stride * first);
  }
  return result;
}

/** The rotation the core wrote to the output area. @param {Float64Array} area */
const rotationAt = (area) => rotationParts.make(area[0], area[1], area[2], area[3]);

/**
 * The raw object of `s`, checking that it is a live interpolator of class
 * `cls` (filled in by `Keyframed`, which owns the fields).
 * @type {(s: unknown, cls: string) => any}
 */
let held;

/**
 * The `Symbol.toStringTag` of `s` (filled in by `Keyframed`): `cls` for
 * anything but a live or freed interpolator of that class.
 * @type {(s: unknown, cls: string) => string}
 */
let tag;

/**
 * What `Slerp` and `RotationSpline` share: the keyframes, the core's object
 * made of them, and its release (by `free()`, or once garbage-collected).
 * Reachable as `Object.getPrototypeOf(Slerp)`, so it takes the module's
 * token: a raw object and keyframes of the caller's would be trusted.
 */
class Keyframed {
  /** The core's interpolator; null after `free()`. @type {{ free(): void } | null} */
  #raw = null;
  /** @type {Float64Array} */
  #times;
  /** @type {Float64Array} */
  #q;
  /** The class, for messages and for telling the two apart. @type {string} */
  #cls;
  /** The spline's `maxIterations` (undefined for a Slerp), which its results depend on. @type {number | undefined} */
  #iterations;

  /**
   * @param {symbol} token @param {{ free(): void }} r @param {Float64Array} t @param {Float64Array} q
   * @param {string} cls @param {number} [iterations]
   * @protected
   */
  constructor(token, r, t, q, cls, iterations) {
    if (token !== INTERNAL) throw raise('noKeyframedConstructor', {});
    this.#raw = r;
    this.#times = t;
    this.#q = q;
    this.#cls = cls;
    this.#iterations = iterations;
    gone.register(this, r, this);
  }

  static {
    held = (s, cls) => {
      if (typeof s !== 'object' || s === null || !(#raw in s) || (cls !== ANY && s.#cls !== cls)) throw instanceError(s, 'this', cls);
      if (s.#raw === null) throw raise('freed', { param: 'this', class: s.#cls });
      return s.#raw;
    };
    tag = (s, cls) => {
      if (typeof s !== 'object' || s === null || !(#raw in s) || s.#cls !== cls) return cls;
      if (s.#raw === null) return `${cls}(freed)`;
      const iterations = s.#iterations === undefined ? '' : `maxIterations ${s.#iterations}, `;
      return `${cls}(${s.#times.length} keyframes, ${iterations}${bitsHash(s.#times, s.#q)})`;
    };
  }

  /** The keyframe times (a copy). @returns {Float64Array} */
  get times() {
    held(this, ANY);
    return new Float64Array(this.#times);
  }

  /** The keyframe rotations. @returns {Rotations} */
  get rotations() {
    held(this, ANY);
    return rotationsParts.make(new Float64Array(this.#q));
  }

  /** Releases the wasm memory; the interpolator cannot be used afterwards. */
  free() {
    if (typeof this !== 'object' || this === null || !(#raw in this) || this.#raw === null) return;
    gone.unregister(this);
    freeRaw(this.#raw);
    this.#raw = null;
  }

  /** Same as `free()`, for `using s = …`. */
  [DISPOSE]() {
    // Like free(), a no-op for anything else (free.call(null) is one too).
    if (typeof this === 'object' && this !== null && #raw in this) this.free();
  }

  /** `Slerp(n keyframes)` or `RotationSpline(n keyframes)`; `Slerp(freed)` after `free()`. */
  toString() {
    if (typeof this !== 'object' || this === null || !(#raw in this)) throw instanceError(this, 'this', ANY);
    return `${this.#cls}(${this.#raw === null ? 'freed' : `${this.#times.length} keyframes`})`;
  }

  /** Node's `util.inspect` (and `console.log`) form: `toString()`. */
  [INSPECT]() {
    return Keyframed.prototype.toString.call(this);
  }
}

/**
 * Spherical linear interpolation between keyframe rotations, SciPy's
 * `Slerp`: between consecutive keyframes the rotation turns about a fixed
 * axis at a constant rate, the shorter way round (a step of more than half
 * a turn goes the other way).
 *
 * Keyframe times are finite and strictly increasing, any unit and origin,
 * and span at most the largest f64 (1.8e308: `[-1.7e308, 1.7e308]` is a
 * `RangeError`, their difference overflowing); at least two keyframes.
 * Evaluation times must lie within the keyframes' range, both ends
 * included (as SciPy). At a keyframe's time the result is that keyframe's
 * rotation exactly.
 *
 * Holds wasm memory: call `free()` (or `using s = new Slerp(…)`) when done;
 * one that is forgotten is released once garbage-collected.
 *
 * @example
 * const s = new Slerp([0, 2], [Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)]);
 * s.at(1).toAxisAngle();                         // → { axis: [0, 0, 1], angle: 0.7853982 } // π/4
 * s.atTimes(new Float64Array([0, 0.5, 2])).length; // → 3
 * s.free();
 */
export class Slerp extends Keyframed {
  static {
    ownClass(this);
  }

  /**
   * The interpolator through `rotations[i]` at `times[i]`.
   *
   * Throws `TypeError` unless `times` is an array of numbers, Float64Array
   * or Float32Array and `rotations` a `Rotations` or an array of live
   * `Rotation`s; `RangeError` for fewer than 2 rotations, as many times as
   * rotations not given, or times that are NaN, ±Infinity or not strictly
   * increasing (naming the first as a batch item: `times item 2: …`, its
   * `param` `'times'` and `item` 2).
   *
   * @example new Slerp(new Float64Array([0, 1, 3]), Rotations.random(3, { seed: 1 })).times // → new Float64Array([0, 1, 3])
   * @param {Times} times
   * @param {Rotations | readonly Rotation[]} rotations
   */
  constructor(times, rotations) {
    const { t, q } = keyframes(times, rotations);
    const r = build(t, q, false, (b, nt, nq) => raw.SlerpInterpolator.build(b, nt, nq));
    intactBase(Slerp, 'Slerp', r);
    super(INTERNAL, r, t, q, 'Slerp');
  }

  /**
   * `Slerp(n keyframes, h)`, `h` a 64-bit hash of the times' and the
   * keyframe quaternions' bits; `Slerp(freed)` after `free()`; `'Slerp'`
   * for anything else: what deep-equality checks compare (see
   * `Rotation`'s), so two are deep-equal only when built from the same
   * times and rotations (or, at odds of 2⁻⁶⁴, their hashes collide).
   */
  get [Symbol.toStringTag]() {
    return tag(this, 'Slerp');
  }

  /**
   * The rotation at time `t`, within `[times[0], times[n − 1]]`.
   *
   * Throws `TypeError` for a non-number, `RangeError` for NaN, ±Infinity
   * or a time outside the range.
   *
   * @example new Slerp([0, 1], Rotations.fromRotationVectors(new Float64Array([0, 0, 0, 0, 0, 1]))).at(0.25).toRotationVector() // → [0, 0, 0.25]
   * @param {number} t
   * @returns {Rotation}
   */
  at(t) {
    const r = held(this, 'Slerp');
    const x = number(t, 't');
    const area = outArea();
    ok(r.at(x));
    return rotationAt(area);
  }

  /**
   * The rotations at times `ts` (any order; sorted times are fastest), as
   * a `Rotations`. Throws as `at` does, a refused time naming its index
   * (`ts item 3: …`).
   *
   * @example new Slerp([0, 1], [Rotation.identity(), Rotation.fromAxisAngle([1, 0, 0], 2)]).atTimes([0, 0.5, 1]).magnitude() // → new Float64Array([0, 1, 2])
   * @param {Times} ts
   * @returns {Rotations}
   */
  atTimes(ts) {
    held(this, 'Slerp');
    const times = timeList(ts, 'ts');
    // Live again: reading `ts` may have run a getter that freed this.
    const r = held(this, 'Slerp');
    outArea();
    return rotationsParts.make(many(times, 4, (b, k) => r.at_many(b, k), 'ts'));
  }
}

/**
 * Rotations through keyframes with continuous angular rate and angular
 * acceleration, SciPy's `RotationSpline` (Kozlov's method: between
 * keyframes `R_k · exp(v(t))` with `v` a cubic, the shorter way round).
 *
 * Keyframes as for `Slerp`. Any finite time may be evaluated: outside the
 * keyframes' range the first and last cubics extrapolate (as SciPy).
 * Angular rates and accelerations are in the **body frame** (as SciPy's):
 * `R(t + h) ≈ R(t) · exp(h ω)`; the world-frame rate is `R(t).apply(ω)`.
 * Radians per unit of time (squared).
 *
 * The rates are solved for iteratively, 10 times at most (SciPy's
 * `MAX_ITER`); `converged` says whether they met SciPy's tolerance, and
 * `{ maxIterations }` allows more.
 *
 * Holds wasm memory: call `free()` (or `using s = …`) when done; one that
 * is forgotten is released once garbage-collected.
 *
 * @example
 * const s = new RotationSpline([0, 1, 2, 3], [0, 0.5, 1, 1.5].map((a) => Rotation.fromAxisAngle([0, 0, 1], a)));
 * s.at(1.5).toAxisAngle().angle;  // → 0.75
 * s.angularRate(0.7);             // → [0, 0, 0.5]
 * s.angularAcceleration(2.2);     // → [0, 0, 0]
 * s.converged;                    // → true
 * s.free();
 */
export class RotationSpline extends Keyframed {
  static {
    ownClass(this);
  }

  /**
   * The spline through `rotations[i]` at `times[i]`.
   *
   * Throws as `new Slerp` does; `TypeError` for an unknown option or one
   * of the wrong type, `RangeError` for `maxIterations` that is not a whole
   * number from 0 to 1000, or times so uneven that the spline's iteration
   * diverges, as SciPy's does (times `[0, 1e-3, 1, 1e3]`, a short gap
   * between longer ones, for most rotations) or its terms overflow (a gap
   * below about 1e-154 of the longest); evenly spaced times never are.
   *
   * @example new RotationSpline([0, 1, 2], Rotations.random(3, { seed: 2 }), { maxIterations: 100 }).converged // → true
   * @example new RotationSpline([0, 1e-3, 1, 1e3], Rotations.random(4, { seed: 1 })) // → throws RangeError: times: the spline's angular rates diverged
   * @param {Times} times
   * @param {Rotations | readonly Rotation[]} rotations
   * @param {SplineOptions} [opts]
   */
  constructor(times, rotations, opts) {
    const o = opts === undefined ? NO_OPTIONS : options(opts, 'SplineOptions');
    const iterations = o.maxIterations ?? 10;
    const { t, q } = keyframes(times, rotations);
    const r = build(t, q, true, (b, nt, nq) => raw.SplineInterpolator.build(b, nt, nq, iterations));
    intactBase(RotationSpline, 'RotationSpline', r);
    super(INTERNAL, r, t, q, 'RotationSpline', iterations);
  }

  /**
   * `RotationSpline(n keyframes, maxIterations m, h)`, `h` as for a
   * `Slerp`: what deep-equality checks compare, so two splines are
   * deep-equal only when built from the same times, rotations and
   * `maxIterations`.
   */
  get [Symbol.toStringTag]() {
    return tag(this, 'RotationSpline');
  }

  /**
   * SciPy's `spline(t, order)` for a number or a list of times: order 0
   * the rotations, 1 the angular rates, 2 the accelerations; `t` is one
   * time where `one`, else a list of them.
   * @param {unknown} s @param {unknown} t @param {number} order @param {boolean} one
   */
  static #evaluate(s, t, order, one) {
    let r = held(s, 'RotationSpline');
    const stride = order === 0 ? 4 : 3;
    if (one) {
      const area = outArea();
      ok(r.evaluate(/** @type {number} */ (t), order));
      return order === 0 ? rotationAt(area) : [area[0], area[1], area[2]];
    }
    const param = order === 0 ? 'ts' : 't';
    const times = timeList(t, param, order === 0 ? 'timeList' : 'timeOrList');
    // Live again: reading the times may have run a getter that freed it.
    r = held(s, 'RotationSpline');
    outArea();
    const out = many(times, stride, (b, k) => r.evaluate_many(b, k, order), param);
    return order === 0 ? rotationsParts.make(out) : out;
  }

  /**
   * Whether the rates met SciPy's tolerance (no rate changing by more than
   * `1e-9 · (1 + |rate|)` in the last iteration, rates in radians per
   * longest gap between keyframes, so that it is the same for any unit of
   * time; SciPy's where that gap is 1) within the iterations allowed;
   * always true for two keyframes. When false, as for SciPy's
   * spline then, the spline still passes through every keyframe with a
   * continuous rate, but its acceleration jumps at keyframes: pass a larger
   * `maxIterations`. `TypeError` once the spline is freed.
   *
   * @example
   * const rotations = Rotations.random(4, { seed: 3 });
   * new RotationSpline([0, 1, 2, 3], rotations).converged                          // → false
   * new RotationSpline([0, 1, 2, 3], rotations, { maxIterations: 100 }).converged // → true
   * @returns {boolean}
   */
  get converged() {
    return held(this, 'RotationSpline').converged();
  }

  /**
   * The rotation at time `t` (any finite time).
   *
   * Throws `TypeError` for a non-number, `RangeError` for NaN, ±Infinity,
   * or a time so far outside the range that the result overflows.
   *
   * @example new RotationSpline([0, 1], [Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], 1)]).at(2).toRotationVector() // → [0, 0, 2] // extrapolated
   * @param {number} t
   * @returns {Rotation}
   */
  at(t) {
    return /** @type {Rotation} */ (RotationSpline.#evaluate(this, number(t, 't'), 0, true));
  }

  /**
   * The rotations at times `ts` (any order; sorted times are fastest), as a
   * `Rotations`; throws as `at` does, a refused time naming its index.
   *
   * @example new RotationSpline([0, 1], Rotations.identity(2)).atTimes(new Float64Array(5)).length // → 5
   * @param {Times} ts
   * @returns {Rotations}
   */
  atTimes(ts) {
    return /** @type {Rotations} */ (RotationSpline.#evaluate(this, ts, 0, false));
  }

  /**
   * The angular rate (body frame, radians per unit of time): `[x, y, z]`
   * for a number `t`; for a list of times a Float64Array of 3 numbers per
   * time. Throws as `at` / `atTimes` do, and `RangeError` where the rate
   * itself overflows (keyframes a radian and 1e-309 apart).
   *
   * @example new RotationSpline([0, 2], [Rotation.identity(), Rotation.fromAxisAngle([1, 0, 0], 1)]).angularRate(1) // → [0.5, 0, 0]
   * @overload
   * @param {number} t
   * @returns {[number, number, number]}
   */
  /**
   * @overload
   * @param {Times} t
   * @returns {Float64Array}
   */
  /**
   * @overload
   * @param {number | Times} t
   * @returns {[number, number, number] | Float64Array}
   */
  /**
   * @param {number | Times} t
   * @returns {[number, number, number] | Float64Array}
   */
  angularRate(t) {
    return /** @type {[number, number, number] | Float64Array} */ (RotationSpline.#evaluate(this, t, 1, typeof t === 'number'));
  }

  /**
   * The angular acceleration (body frame, radians per unit of time
   * squared): `[x, y, z]` for a number `t`, for a list of times a
   * Float64Array of 3 numbers per time. Throws as `angularRate` does
   * (where the acceleration overflows: keyframes a radian and 1e-155
   * apart); below f64's smallest it rounds to 0 (1e162 apart).
   *
   * @example new RotationSpline([0, 2], [Rotation.identity(), Rotation.fromAxisAngle([1, 0, 0], 1)]).angularAcceleration([0, 1]) // → new Float64Array([0, 0, 0, 0, 0, 0])
   * @overload
   * @param {number} t
   * @returns {[number, number, number]}
   */
  /**
   * @overload
   * @param {Times} t
   * @returns {Float64Array}
   */
  /**
   * @overload
   * @param {number | Times} t
   * @returns {[number, number, number] | Float64Array}
   */
  /**
   * @param {number | Times} t
   * @returns {[number, number, number] | Float64Array}
   */
  angularAcceleration(t) {
    return /** @type {[number, number, number] | Float64Array} */ (RotationSpline.#evaluate(this, t, 2, typeof t === 'number'));
  }
}
