// Slerp and RotationSpline from JavaScript (the toolkit entry): SciPy
// 1.17's values (tests/fixtures/interpolation.json, written by
// scripts/fixtures/interpolation.py) through the public API, one time at a
// time and in batches; closed forms; every refusal with its class and
// message; hostile inputs (getters that change between reads or call back
// into rotkit, Proxies, typed arrays whose `length` lies); free(),
// `using` and the garbage collector; and the JSDoc examples.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';

const require = createRequire(import.meta.url);
const { Rotation, Rotations, Slerp, RotationSpline } = require('../../pkg/node/toolkit/rotkit.cjs');

const fixture = JSON.parse(readFileSync(new URL('../fixtures/interpolation.json', import.meta.url), 'utf8'));
const z = (a) => Rotation.fromAxisAngle([0, 0, 1], a);
const keys = (c) => Rotations.fromQuaternions(new Float64Array(c.quats.flat()));
const norm = (v) => Math.hypot(v[0], v[1], v[2]);
const rel = (a, b) => norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]]) / (1 + norm(b));

function throwsLike(f, Kind, message) {
  assert.throws(f, (e) => {
    assert.ok(e instanceof Kind, `${f}: ${e}`);
    if (typeof message === 'string') assert.equal(e.message, message, String(f));
    else assert.match(e.message, message, String(f));
    return true;
  }, String(f));
}

test('fixture: SciPy 1.17.1', () => {
  assert.equal(fixture.scipy, '1.17.1');
  assert.equal(fixture.cases.length, 8);
});

test('Slerp agrees with SciPy within 1e-12 rad, one time and in batches', () => {
  let worst = 0;
  let count = 0;
  for (const c of fixture.cases) {
    // Keyframes as a Rotations and as an array of Rotations, times as an array and a Float64Array.
    const set = keys(c);
    const a = new Slerp(c.times, set);
    const b = new Slerp(new Float64Array(c.times), [...set]);
    const batch = a.atTimes(c.slerp_t);
    assert.equal(batch.length, c.slerp_t.length);
    assert.deepEqual(b.atTimes(new Float64Array(c.slerp_t)).toQuaternions(), batch.toQuaternions());
    c.slerp_t.forEach((t, i) => {
      const got = a.at(t);
      const err = got.angleTo(Rotation.fromQuaternion(c.slerp_q[i]));
      assert.ok(err <= 1e-12, `${c.name}: t = ${t}: ${err} rad from SciPy`);
      assert.deepEqual(batch.at(i).toQuaternion(), got.toQuaternion(), 'batch = single, bit for bit');
      worst = Math.max(worst, err);
      count++;
    });
    // Exact at the keyframes.
    c.times.forEach((t, k) => assert.deepEqual(a.at(t).toQuaternion(), set.at(k).toQuaternion(), `${c.name} keyframe ${k}`));
    assert.deepEqual(a.times, new Float64Array(c.times));
    assert.deepEqual(a.rotations.toQuaternions(), set.toQuaternions());
    a.free();
    b.free();
  }
  assert.ok(count > 300);
  console.log(`Slerp vs SciPy: ${count} times, worst ${worst.toExponential(2)} rad`);
});

test('RotationSpline agrees with SciPy: rotations within 1e-12 rad, rates and accelerations 1e-10 relative', () => {
  const worst = [0, 0, 0];
  let count = 0;
  for (const c of fixture.cases) {
    const s = new RotationSpline(c.times, keys(c));
    const ts = new Float64Array(c.spline_t);
    const q = s.atTimes(ts);
    const w = s.angularRate(ts);
    const acc = s.angularAcceleration(c.spline_t);
    assert.ok(w instanceof Float64Array && w.length === 3 * ts.length && acc.length === 3 * ts.length);
    c.spline_t.forEach((t, i) => {
      const r = s.at(t);
      const e = [r.angleTo(Rotation.fromQuaternion(c.spline_q[i])), rel(s.angularRate(t), c.spline_rate[i]), rel(s.angularAcceleration(t), c.spline_acc[i])];
      assert.ok(e[0] <= 1e-12, `${c.name}: t = ${t}: rotation ${e[0]}`);
      assert.ok(e[1] <= 1e-10, `${c.name}: t = ${t}: rate ${e[1]}`);
      assert.ok(e[2] <= 1e-10, `${c.name}: t = ${t}: acceleration ${e[2]}`);
      e.forEach((x, k) => (worst[k] = Math.max(worst[k], x)));
      assert.deepEqual(q.at(i).toQuaternion(), r.toQuaternion());
      assert.deepEqual(Array.from(w.subarray(3 * i, 3 * i + 3)), s.angularRate(t));
      assert.deepEqual(Array.from(acc.subarray(3 * i, 3 * i + 3)), s.angularAcceleration(t));
      count++;
    });
    c.times.forEach((t, k) => assert.deepEqual(s.at(t).toQuaternion(), keys(c).at(k).toQuaternion()));
    s.free();
  }
  assert.ok(count > 400);
  console.log(`RotationSpline vs SciPy: ${count} times, worst rotation ${worst[0].toExponential(2)} rad, rate ${worst[1].toExponential(2)}, acceleration ${worst[2].toExponential(2)}`);
});

test('closed forms: a constant-rate turn; the rates are in the body frame', () => {
  const s = new RotationSpline([0, 1, 2, 3], [z(0), z(0.5), z(1), z(1.5)]);
  assert.ok(s.at(1.5).angleTo(z(0.75)) < 1e-15);
  const w = s.angularRate(0.7);
  assert.ok(Array.isArray(w) && w.length === 3);
  assert.ok(Math.abs(w[0]) < 1e-15 && Math.abs(w[1]) < 1e-15 && Math.abs(w[2] - 0.5) < 1e-15);
  assert.ok(norm(s.angularAcceleration(2.2)) < 1e-14);
  assert.equal(s.converged, true);
  // Body frame: a turn about the body's x after a quarter turn about z is
  // about the world's y; the body rate stays [1, 0, 0].
  const base = z(Math.PI / 2);
  const b = new RotationSpline([0, 1], [base, base.multiply(Rotation.fromAxisAngle([1, 0, 0], 1))]);
  const r = b.angularRate(0.5);
  assert.ok(rel(r, [1, 0, 0]) < 1e-15, String(r));
  const world = b.at(0.5).apply(r);
  assert.ok(rel(world, [0, 1, 0]) < 1e-15, String(world));
  // Slerp the shorter way round: 3π/2 about z is −π/2.
  const sl = new Slerp([0, 1], [z(0), z(1.5 * Math.PI)]);
  assert.ok(sl.at(0.5).angleTo(z(-Math.PI / 4)) < 1e-15);
  for (const o of [s, b, sl]) o.free();
});

test('maxIterations: more iterations converge where SciPy\'s 10 do not', () => {
  let helped = 0;
  for (const c of fixture.cases) {
    const scipy = new RotationSpline(c.times, keys(c));
    const same = new RotationSpline(c.times, keys(c), { maxIterations: 10 });
    const more = new RotationSpline(c.times, keys(c), { maxIterations: 200 });
    assert.deepEqual(scipy.angularAcceleration(c.spline_t), same.angularAcceleration(c.spline_t), 'the default is 10');
    if (!scipy.converged && more.converged) helped++;
    if (c.times.length === 2) assert.equal(new RotationSpline(c.times, keys(c), { maxIterations: 0 }).converged, true);
    else assert.equal(new RotationSpline(c.times, keys(c), { maxIterations: 0 }).converged, false);
  }
  assert.ok(helped >= 1, 'some fixture case needs more than 10 iterations');
});

test('the unit of time does not matter: times in ns, or 1e-300 and 1e300 apart', () => {
  // SciPy's test of convergence, absolute for small rates, stopped after one
  // solve for times in ns (the acceleration jumping by 3e-2 of its size, the
  // spline 4.5e-3 rad off), and gaps above 1e102 made Δt³ overflow (0.9 rad off
  // at 1e103, from 1e104 refused as uneven).
  const rs = [z(0), Rotation.fromAxisAngle([1, 0, 0], 1), Rotation.fromAxisAngle([0, 1, 0], 1), z(1)];
  const unit = new RotationSpline([0, 1, 2, 3], rs, { maxIterations: 1000 });
  for (const s of [1e-300, 1e-9, 1e-3, 1e6, 1e9, 1e103, 1e300]) {
    const sp = new RotationSpline([0, s, 2 * s, 3 * s], rs, { maxIterations: 1000 });
    assert.equal(sp.converged, unit.converged, String(s));
    for (const f of [-0.5, 0.25, 1.5, 2.3, 2.75, 3.5]) {
      assert.ok(sp.at(f * s).angleTo(unit.at(f)) < 1e-14, `${s}: ${f}`);
      assert.ok(rel(sp.angularRate(f * s).map((c) => c * s), unit.angularRate(f)) < 1e-13, `${s}: ${f}`);
    }
    sp.free();
  }
  // Accelerations of 1e600 rad/unit² are past f64, those of 1e-600 round to 0.
  const tiny = new RotationSpline([0, 1e-300, 2e-300, 3e-300], rs);
  assert.throws(() => tiny.angularAcceleration(1e-300), { name: 'RangeError', message: 't: the result does not fit in an f64 (it overflows)' });
  const huge = new RotationSpline([0, 1e300, 2e300, 3e300], rs);
  assert.deepEqual(huge.angularAcceleration(1.5e300).map(Math.abs), [0, 0, 0]);
  for (const o of [unit, tiny, huge]) o.free();
});

test('every refusal: TypeError or RangeError, with its message', () => {
  const two = [z(0), z(1)];
  const s = new Slerp([0, 2], two);
  const sp = new RotationSpline([0, 1, 2], [z(0), z(1), z(0)]);
  const cases = [
    // Times.
    [() => new Slerp([0, 0], two), RangeError, 'times item 1: times: must be strictly increasing, but times[1] is not greater than times[0]'],
    [() => new Slerp([1, 0], two), RangeError, /^times item 1: .*times\[1\] is not greater than times\[0\]/],
    [() => new RotationSpline([0, 1, 1], [z(0), z(1), z(2)]), RangeError, /^times item 2: .*times\[2\] is not greater than times\[1\]/],
    [() => new Slerp([0, NaN], two), RangeError, 'times item 1: times[1]: must be finite (found NaN or ±Infinity)'],
    [() => new RotationSpline(new Float64Array([-Infinity, 0]), two), RangeError, 'times item 0: times[0]: must be finite (found NaN or ±Infinity)'],
    [() => new Slerp([-Number.MAX_VALUE, Number.MAX_VALUE], two), RangeError, 'times: the result does not fit in an f64 (it overflows)'],
    // A radian over a gap 1e-160 of the one beside it: accelerations of 1e320 rad/unit².
    [() => new RotationSpline([0, 1e-160, 1], [z(0), z(1), z(2)]), RangeError, 'times: the result does not fit in an f64 (it overflows)'],
    // SciPy's iteration diverges for these times too; it was reported as an overflow.
    [() => new RotationSpline([0, 0.1, 0.5, 2, 2.0001, 7], Rotations.random(6, { seed: 3 })), RangeError,
      "times: the spline's angular rates diverged (its iteration, SciPy's, does for times spaced this unevenly, a short gap beside a long one); space the keyframes more evenly"],
    // The same diverging iteration stopped at 9 steps, its rates still in f64, its coefficients not.
    [() => new RotationSpline([0, 0.1, 0.5, 2, 2.0001, 7], Rotations.random(6, { seed: 3 }), { maxIterations: 9 }), RangeError, /^times: the spline's angular rates diverged/],
    [() => new Slerp([0, '1'], two), TypeError, 'times[1] must be a number, got string'],
    [() => new Slerp([0, , 2], [z(0), z(1), z(2)]), TypeError, 'times[1] must be a number, got undefined'],
    [() => new Slerp('01', two), TypeError, 'times must be an array of numbers, a Float64Array or a Float32Array, got string'],
    [() => new Slerp(new Int32Array(2), two), TypeError, /^times must be an array of numbers.*got an Int32Array$/],
    [() => new Slerp(undefined, two), TypeError, /^times must be an array/],
    // Keyframes.
    [() => new Slerp([0], [z(0)]), RangeError, 'rotations: at least 2 are needed, got 1'],
    [() => new RotationSpline([], []), RangeError, 'rotations: at least 2 are needed, got 0'],
    [() => new Slerp([], Rotations.identity(0)), RangeError, 'rotations: at least 2 are needed, got 0'],
    [() => new Slerp([0, 1, 2], two), RangeError, 'times: length must be 2, got 3'],
    [() => new RotationSpline([0, 1], Rotations.identity(3)), RangeError, 'times: length must be 3, got 2'],
    [() => new Slerp([0, 1], [z(0), [0, 0, 0, 1]]), TypeError, 'rotations[1] must be a Rotation, got an array'],
    [() => new Slerp([0, 1], new Float64Array(8)), TypeError, 'rotations must be a Rotations or an array of Rotation, got a Float64Array'],
    [() => new Slerp([0, 1]), TypeError, 'rotations must be a Rotations or an array of Rotation, got undefined'],
    [() => { const r = z(1); r.free(); return new Slerp([0, 1], [z(0), r]); }, TypeError, 'rotations[1]: this Rotation was freed by free() and cannot be used any more'],
    // Options.
    [() => new RotationSpline([0, 1], two, { maxIterations: -1 }), RangeError, 'opts.maxIterations must be a whole number from 0 to 1000, got -1'],
    [() => new RotationSpline([0, 1], two, { maxIterations: 1.5 }), RangeError, /^opts\.maxIterations must be a whole number/],
    [() => new RotationSpline([0, 1], two, { maxIterations: 1001 }), RangeError, /^opts\.maxIterations must be a whole number from 0 to 1000/],
    [() => new RotationSpline([0, 1], two, { maxIterations: NaN }), RangeError, /^opts\.maxIterations/],
    [() => new RotationSpline([0, 1], two, { maxIterations: '20' }), TypeError, 'opts.maxIterations must be a number, got string'],
    [() => new RotationSpline([0, 1], two, { maxIteration: 20 }), TypeError, /unknown option 'maxIteration'; did you mean 'maxIterations'/],
    [() => new RotationSpline([0, 1], two, { maxIter: 20 }), TypeError, /unknown option 'maxIter'; did you mean 'maxIterations'/],
    [() => new RotationSpline([0, 1], two, { degrees: true }), TypeError, /unknown option 'degrees'/],
    [() => new RotationSpline([0, 1], two, new Map()), TypeError, /^opts must be an object of options \(maxIterations\)/],
    // Evaluation.
    // Four digits cannot tell 2.0000000000000004 from the end of the range: how far out it is can.
    [() => s.at(2.0000000000000004), RangeError, 't: 2.0000000000000004 is 4.441e-16 outside the range [0, 2] of the keyframe times (both inclusive)'],
    [() => s.at(-1e-300), RangeError, /^t: -1e-300 is 1e-300 outside the range \[0, 2\]/],
    [() => s.at(NaN), RangeError, 't: every component must be finite (found NaN or ±Infinity)'],
    [() => s.at('1'), TypeError, 't must be a number, got string'],
    [() => s.at([1]), TypeError, 't must be a number, got an array'],
    [() => s.atTimes([0, 1, 3]), RangeError, 'ts item 2: t: 3 is 1 outside the range [0, 2] of the keyframe times (both inclusive)'],
    [() => s.atTimes(1), TypeError, 'ts must be an array of numbers, a Float64Array or a Float32Array, got number'],
    [() => s.atTimes([0, null]), TypeError, 'ts[1] must be a number, got null'],
    [() => sp.at(Infinity), RangeError, 't: every component must be finite (found NaN or ±Infinity)'],
    [() => sp.at(1e300), RangeError, 't: the result does not fit in an f64 (it overflows)'],
    [() => sp.angularRate('1'), TypeError, 't must be a number, or an array of numbers, a Float64Array or a Float32Array, got string'],
    [() => sp.angularAcceleration(null), TypeError, /^t must be a number, or an array/],
    [() => sp.atTimes(0.5), TypeError, /^ts must be an array of numbers/],
    [() => sp.angularRate(new Float64Array([0, NaN])), RangeError, 't item 1: t: every component must be finite (found NaN or ±Infinity)'],
    // Not an interpolator.
    [() => Slerp.prototype.at.call({}, 0), TypeError, 'this must be a Slerp, got object'],
    [() => Slerp.prototype.atTimes.call(sp, [0]), TypeError, 'this must be a Slerp, got object'],
    [() => RotationSpline.prototype.angularRate.call(s, 0), TypeError, 'this must be a RotationSpline, got object'],
    [() => Object.getOwnPropertyDescriptor(RotationSpline.prototype, 'converged').get.call(null), TypeError, 'this must be a RotationSpline, got null'],
    [() => Slerp(), TypeError, /cannot be invoked without 'new'/],
  ];
  for (const [f, Kind, message] of cases) throwsLike(f, Kind, message);
  // A keyframe time's refusal is shaped as a batch item's: `param` the list, `item` the index (it
  // was `param: 'times'` with no `item`, the index only in the text).
  const item = (f) => { try { f(); } catch (e) { return [e.param, e.item, e.kind]; } };
  assert.deepEqual(item(() => new Slerp([0, NaN], two)), ['times', 1, 'notFiniteItem']);
  assert.deepEqual(item(() => new Slerp([0, 1, 1], [z(0), z(1), z(2)])), ['times', 2, 'notIncreasing']);
  assert.deepEqual(item(() => new RotationSpline(new Float64Array([0, 2, 1, 3]), Rotations.identity(4))), ['times', 2, 'notIncreasing']);
  assert.deepEqual(item(() => new RotationSpline([0, 1], [z(0)])), ['rotations', undefined, 'tooFew']);
  // A batch refusal names the item across chunks (4096 times per chunk).
  const ts = new Float64Array(10000).fill(1);
  ts[9000] = 5;
  assert.throws(() => s.atTimes(ts), (e) => e instanceof RangeError && e.item === 9000 && /^ts item 9000: /.test(e.message));
  // The refusals leave the interpolators working.
  assert.ok(s.at(1).angleTo(z(0.5)) < 1e-15);
  s.free();
  sp.free();
});

test('use after free(), using, and free() twice', () => {
  const s = new Slerp([0, 1], [z(0), z(1)]);
  const sp = new RotationSpline([0, 1], [z(0), z(1)]);
  assert.equal(String(s), 'Slerp(2 keyframes)');
  assert.equal(String(sp), 'RotationSpline(2 keyframes)');
  s.free();
  sp[Symbol.dispose]();
  s.free();
  sp.free();
  Slerp.prototype.free.call(null);
  RotationSpline.prototype[Symbol.dispose].call({});
  assert.equal(String(s), 'Slerp(freed)');
  const freed = (cls) => `this: this ${cls} was freed by free() and cannot be used any more`;
  for (const f of [() => s.at(0), () => s.atTimes([0]), () => s.times, () => s.rotations]) throwsLike(f, TypeError, freed('Slerp'));
  for (const f of [() => sp.at(0), () => sp.atTimes([0]), () => sp.angularRate(0), () => sp.angularAcceleration([0]), () => sp.converged, () => sp.times]) {
    throwsLike(f, TypeError, freed('RotationSpline'));
  }
  // What `using u = …` calls at the end of its block (Node 20 has no `using` syntax).
  const u = new RotationSpline([0, 1], [z(0), z(1)]);
  assert.ok(u.at(0.5).angleTo(z(0.5)) < 1e-15);
  u[Symbol.dispose]();
  throwsLike(() => u.at(0.5), TypeError, freed('RotationSpline'));
});

test('deep equality sees the keyframes (and the spline\'s maxIterations), not only the class', () => {
  // Their state is in private fields, which deep equality does not see: any two Slerps were
  // deepStrictEqual, a 1-rad turn against the identity over other times.
  const I = Rotation.identity();
  assert.notDeepStrictEqual(new Slerp([0, 1], [I, z(1)]), new Slerp([0, 2], [I, I]));
  for (const [Cls, opts] of [[Slerp, undefined], [RotationSpline, undefined], [RotationSpline, { maxIterations: 3 }]]) {
    const make = (times, rotations) => new Cls(times, rotations, opts);
    const a = make([0, 1, 3], [I, z(1), z(2)]);
    // Equal data, however given (an array or Float64Array, Rotations or Rotation[]).
    assert.deepStrictEqual(a, make(new Float64Array([0, 1, 3]), Rotations.of(I, z(1), z(2))));
    assert.deepStrictEqual([a], [make([0, 1, 3], [I, z(1), z(2)])]);
    // Any one time or rotation apart, even by an ulp; or a keyframe fewer.
    assert.notDeepStrictEqual(a, make([0, 1, 4], [I, z(1), z(2)]));
    assert.notDeepStrictEqual(a, make([0, 1 + 2 ** -52, 3], [I, z(1), z(2)]));
    assert.notDeepStrictEqual(a, make([-0.5, 1, 3], [I, z(1), z(2)]));
    assert.notDeepStrictEqual(a, make([0, 1, 3], [I, z(1), z(2 + 1e-15)]));
    assert.notDeepStrictEqual(a, make([0, 1, 3], [z(1), I, z(2)]));
    assert.notDeepStrictEqual(a, make([0, 1], [I, z(1)]));
    assert.match(Object.prototype.toString.call(a), /^\[object (Slerp|RotationSpline)\(3 keyframes, (maxIterations \d+, )?[0-9a-f]{16}\)\]$/);
  }
  // The class matters, and so does the spline's maxIterations (which changes its rates where
  // SciPy's 10 iterations do not converge).
  const times = [0, 0.1, 0.5, 2, 2.2, 7];
  const keys = Rotations.random(6, { seed: 4 });
  assert.notDeepStrictEqual(new Slerp(times, keys), new RotationSpline(times, keys));
  assert.deepStrictEqual(new RotationSpline(times, keys), new RotationSpline(times, keys, { maxIterations: 10 }));
  assert.notDeepStrictEqual(new RotationSpline(times, keys), new RotationSpline(times, keys, { maxIterations: 100 }));
  // A freed interpolator says so; anything else of the class (its prototype) is tagged with its name.
  const freed = new Slerp([0, 1], [I, z(1)]);
  freed.free();
  assert.equal(Object.prototype.toString.call(freed), '[object Slerp(freed)]');
  assert.notDeepStrictEqual(freed, new Slerp([0, 1], [I, z(1)]));
  assert.equal(Object.prototype.toString.call(Slerp.prototype), '[object Slerp]');
  assert.equal(Object.prototype.toString.call(RotationSpline.prototype), '[object RotationSpline]');
});

test('the shared base class cannot be constructed: no interpolator of forged keyframes or raw object', () => {
  // Object.getPrototypeOf(Slerp) is the internal base; it took any raw object and keyframes.
  const Base = Object.getPrototypeOf(Slerp);
  assert.notEqual(Base, Function.prototype);
  let calls = 0;
  const fake = { free() {}, at() { calls++; return 0; }, at_many() { calls++; return 0; } };
  const forged = [
    () => new Base(fake, new Float64Array([0, 1]), new Float64Array([3, 4, 0, 0, 0, 0, 0, 1]), 'Slerp'),
    () => Reflect.construct(Base, [fake, new Float64Array(2), new Float64Array(8), 'RotationSpline'], Slerp),
    () => new (class extends Base {})(fake, new Float64Array(2), new Float64Array(8), 'Slerp'),
  ];
  for (const f of forged) {
    throwsLike(f, TypeError, 'Slerp and RotationSpline share an internal base class, which has no public constructor: use new Slerp(times, rotations) or new RotationSpline(times, rotations, opts)');
  }
  assert.equal(calls, 0);
});

test('hostile inputs: getters, Proxies, lying typed arrays, callbacks into rotkit', () => {
  // A time whose getter gives a different value at each read: read once.
  let reads = 0;
  const times = [0, 0, 2];
  Object.defineProperty(times, 1, { get: () => (++reads === 1 ? 1 : 5) });
  const keyframes = [z(0), z(1), z(2)];
  const s = new Slerp(times, keyframes);
  assert.equal(reads, 1);
  assert.deepEqual(s.times, new Float64Array([0, 1, 2]));
  // A length that changes between reads (a Proxy): read once.
  const growing = () => {
    let lengths = 0;
    return new Proxy([0, 1], { get: (t, k) => (k === 'length' ? (++lengths === 1 ? 2 : 1e9) : Reflect.get(t, k)) });
  };
  assert.equal(new Slerp(growing(), [z(0), z(1)]).atTimes(growing()).length, 2);
  // A getter that calls back into rotkit (the output area, batch buffers
  // and another interpolator) while its times are read.
  const other = new RotationSpline([0, 1], [z(0), z(3)]);
  const calling = [0, 0.5, 1];
  Object.defineProperty(calling, 1, {
    get: () => {
      other.atTimes(new Float64Array(5000));
      other.angularRate(0.3);
      Rotations.random(10).inverse();
      new Slerp([0, 1], [z(0), z(1)]).free();
      return 0.5;
    },
  });
  const q = s.atTimes(calling);
  assert.ok(q.at(1).angleTo(z(0.5)) < 1e-15 && q.at(2).angleTo(z(1)) < 1e-15);
  const sp = new RotationSpline(calling, keyframes);
  assert.ok(sp.at(0.5).angleTo(z(1)) < 1e-15);
  const w = sp.angularRate(calling);
  assert.equal(w.length, 9);
  // A getter that frees the interpolator while its times are read.
  const freeing = [0];
  Object.defineProperty(freeing, 0, { get: () => (sp.free(), 0.25) });
  throwsLike(() => sp.angularRate(freeing), TypeError, /^this: this RotationSpline was freed/);
  const victim = new Slerp([0, 1], [z(0), z(1)]);
  const freeing2 = [];
  Object.defineProperty(freeing2, 0, { get: () => (victim.free(), 0.25) });
  throwsLike(() => victim.atTimes(freeing2), TypeError, /^this: this Slerp was freed/);
  // Typed arrays whose `length` lies (own property, subclass): the real contents count.
  const lying = new Float64Array([0, 0.5, 1]);
  Object.defineProperty(lying, 'length', { value: 1e9 });
  assert.equal(s.atTimes(lying).length, 3);
  class Short extends Float64Array {
    get length() {
      return 1;
    }
  }
  assert.equal(s.atTimes(new Short([0, 1, 2])).length, 3);
  assert.deepEqual(new Slerp(new Short([0, 1]), [z(0), z(1)]).times, new Float64Array([0, 1]));
  // Float32Array times are widened.
  assert.ok(s.atTimes(new Float32Array([0.25])).at(0).angleTo(z(0.25)) < 1e-15);
  // A detached buffer is refused, not read as empty.
  const detached = new Float64Array(2);
  structuredClone(detached.buffer, { transfer: [detached.buffer] });
  throwsLike(() => s.atTimes(detached), TypeError, /^ts: its ArrayBuffer is detached/);
  // A throwing getter and a revoked Proxy name the parameter.
  const throwing = [0];
  Object.defineProperty(throwing, 0, { get: () => { throw new Error('boom'); } });
  throwsLike(() => s.atTimes(throwing), TypeError, 'ts could not be read: boom');
  const { proxy, revoke } = Proxy.revocable([0, 1], {});
  revoke();
  throwsLike(() => new Slerp(proxy, [z(0), z(1)]), TypeError, /^times could not be read/);
  throwsLike(() => new Slerp([0, 1], proxy), TypeError, /^rotations could not be read/);
  // A rotations array whose element getter changes between reads.
  let r = 0;
  const flip = [z(0), z(1)];
  Object.defineProperty(flip, 1, { get: () => (++r === 1 ? z(1) : z(2)) });
  const f = new Slerp([0, 1], flip);
  assert.equal(r, 1);
  assert.ok(f.at(1).angleTo(z(1)) < 1e-15);
  // A polluted Object.prototype changes no option.
  const bent = [z(0), Rotation.fromAxisAngle([1, 0, 0], 1), z(0.5)];
  const plain = new RotationSpline([0, 1, 2], bent).angularAcceleration([0.5, 1.5]);
  assert.notDeepEqual(new RotationSpline([0, 1, 2], bent, { maxIterations: 0 }).angularAcceleration([0.5, 1.5]), plain);
  Object.prototype.maxIterations = 0;
  try {
    assert.deepEqual(new RotationSpline([0, 1, 2], bent, {}).angularAcceleration([0.5, 1.5]), plain);
  } finally {
    delete Object.prototype.maxIterations;
  }
  // The result sets are independent of the interpolator's state.
  const keysSet = s.rotations;
  s.free();
  assert.equal(keysSet.length, 3);
  other.free();
});

test('forgotten interpolators are released by the garbage collector', () => {
  // In a child with --expose-gc: 60 splines of 20000 keyframes (tens of MB
  // of wasm memory each) never freed; leaked, they would not fit in wasm32.
  const script = `
    const { Rotations, RotationSpline, Slerp } = require(${JSON.stringify(require.resolve('../../pkg/node/toolkit/rotkit.cjs'))});
    const raw = require(${JSON.stringify(require.resolve('../../pkg/node/toolkit/rotkit_raw.js'))});
    const n = 20000;
    const times = Float64Array.from({ length: n }, (_, i) => i);
    const keys = Rotations.random(n, { seed: 3 });
    (async () => {
      for (let i = 0; i < 60; i++) {
        new RotationSpline(times, keys);
        new Slerp(times, keys);
        globalThis.gc();
        await new Promise((r) => setTimeout(r, 0));
      }
      process.stdout.write(String(raw.wasm_memory().buffer.byteLength));
    })();
  `;
  const bytes = Number(execFileSync(process.execPath, ['--expose-gc', '-e', script], { encoding: 'utf8' }));
  assert.ok(bytes < 400e6, `wasm memory grew to ${bytes} bytes`);
  console.log(`60 forgotten splines of ${20000} keyframes: wasm memory ${(bytes / 1e6).toFixed(0)} MB`);
});

test('JSDoc examples', () => {
  {
    const s = new Slerp([0, 2], [Rotation.identity(), Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)]);
    const aa = s.at(1).toAxisAngle();
    assert.deepEqual(aa.axis, [0, 0, 1]);
    assert.ok(Math.abs(aa.angle - Math.PI / 4) < 1e-15);
    assert.equal(s.atTimes(new Float64Array([0, 0.5, 2])).length, 3);
    s.free();
  }
  assert.deepEqual(new Slerp(new Float64Array([0, 1, 3]), Rotations.random(3, { seed: 1 })).times, new Float64Array([0, 1, 3]));
  const rv = new Slerp([0, 1], Rotations.fromRotationVectors(new Float64Array([0, 0, 0, 0, 0, 1]))).at(0.25).toRotationVector();
  assert.ok(rel(rv, [0, 0, 0.25]) < 1e-15, String(rv));
  const m = new Slerp([0, 1], [Rotation.identity(), Rotation.fromAxisAngle([1, 0, 0], 2)]).atTimes([0, 0.5, 1]).magnitude();
  assert.ok([0, 1, 2].every((x, i) => Math.abs(m[i] - x) < 1e-15), String(m));
  {
    const s = new RotationSpline([0, 1, 2, 3], [0, 0.5, 1, 1.5].map((a) => Rotation.fromAxisAngle([0, 0, 1], a)));
    assert.ok(Math.abs(s.at(1.5).toAxisAngle().angle - 0.75) < 1e-15);
    assert.ok(rel(s.angularRate(0.7), [0, 0, 0.5]) < 1e-15);
    assert.ok(norm(s.angularAcceleration(2.2)) < 1e-14);
    assert.equal(s.converged, true);
    s.free();
  }
  assert.equal(new RotationSpline([0, 1, 2], Rotations.random(3, { seed: 2 }), { maxIterations: 100 }).converged, true);
  const ex = new RotationSpline([0, 1], [Rotation.identity(), z(1)]).at(2).toRotationVector();
  assert.ok(rel(ex, [0, 0, 2]) < 1e-15, String(ex));
  assert.equal(new RotationSpline([0, 1], Rotations.identity(2)).atTimes(new Float64Array(5)).length, 5);
  const x = (a) => Rotation.fromAxisAngle([1, 0, 0], a);
  assert.ok(rel(new RotationSpline([0, 2], [Rotation.identity(), x(1)]).angularRate(1), [0.5, 0, 0]) < 1e-15);
  const acc = new RotationSpline([0, 2], [Rotation.identity(), x(1)]).angularAcceleration([0, 1]);
  assert.ok(acc instanceof Float64Array && acc.length === 6 && acc.every((v) => Math.abs(v) < 1e-15), String(acc));
});
