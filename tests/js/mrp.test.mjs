// The toolkit's fromMrp, toMrp and pow (js/toolkit/mrp.js over src/mrp.rs
// and Rotation::pow) from JavaScript, against SciPy 1.17.1's as_mrp,
// from_mrp, magnitude and `r ** t` (tests/fixtures/mrp.json, written by
// scripts/fixtures/mrp.py, with 200-bit values where SciPy rounds), with
// the bounds tests/mrp.rs holds the Rust API to: the façade passes the
// core's numbers through. Then the shadow-set rule, exact identities,
// every refusal, hostile arguments and the JSDoc examples.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const require = createRequire(import.meta.url);
const { Rotation, fromMrp, toMrp, pow } = require('../../pkg/node/toolkit/rotkit.cjs');
const core = require('../../pkg');

const fixture = JSON.parse(readFileSync(new URL('../fixtures/mrp.json', import.meta.url), 'utf8'));
const norm = (v) => Math.hypot(...v);
const rot = (q) => Rotation.fromQuaternion(q);

test('SciPy as_mrp: within 4e-16 relative, |p| ≤ 1', () => {
  assert.equal(fixture.scipy, '1.17.1');
  let worst = 0;
  for (const { q, mrp } of fixture.as_mrp) {
    const p = toMrp(rot(q));
    assert.ok(norm(p) <= 1 + 1e-16);
    const e = norm(p.map((x, i) => x - mrp[i])) / norm(mrp);
    worst = Math.max(worst, e);
    assert.ok(e <= 4e-16, `${q}: ${p} vs SciPy ${mrp}`);
  }
  console.log(`# toMrp vs SciPy as_mrp (${fixture.as_mrp.length}): worst relative ${worst.toExponential(1)}`);
});

test('SciPy from_mrp (shadow set, tiny, huge): within 6e-16 rad, relative for tiny angles', () => {
  let worst = 0;
  let shadows = 0;
  for (const { p, q } of fixture.from_mrp) {
    const want = rot(q);
    const e = fromMrp(p).angleTo(want);
    const m = want.magnitude();
    const bound = m < 1e-3 ? 4e-16 * m + 1e-30 : 6e-16;
    worst = Math.max(worst, e);
    assert.ok(e <= bound, `${p}: ${e} rad from SciPy (angle ${m})`);
    if (norm(p) > 1) shadows++;
  }
  assert.ok(shadows > 20, `${shadows} shadow-set records`);
  console.log(`# fromMrp vs SciPy from_mrp (${fixture.from_mrp.length}, ${shadows} with |p| > 1): worst ${worst.toExponential(1)} rad`);
});

// Rotation.magnitude() of the conversions' entry is angleTo(identity), a
// formula other than Rust's Rotation::magnitude: 4.0e-16 where Rust's is
// held to 4e-16.
test('SciPy magnitude through the JS API: within 4.5e-16 of the 200-bit value', () => {
  let worst = 0;
  for (const { q, magnitude, exact } of fixture.magnitude) {
    const got = rot(q).magnitude();
    const rel = (v) => Math.abs(v - exact) / Math.max(exact, 1);
    worst = Math.max(worst, rel(got));
    assert.ok(rel(got) <= 4.5e-16, `${q}: ${got} vs ${exact}`);
    assert.ok(Math.abs(got - magnitude) / Math.max(exact, 1) <= 5e-16);
  }
  console.log(`# magnitude: worst relative ${worst.toExponential(1)} from the 200-bit value`);
});

test('SciPy r ** t: pow(r, t) within 5e-16 × min(θ, 1)·(1 + |t|) of the 200-bit value', () => {
  let worst = 0;
  let apart = 0;
  for (const { q, t, q_pow, exact } of fixture.pow) {
    const r = rot(q);
    const got = pow(r, t);
    const scale = Math.min(Math.max(r.magnitude(), 1e-300), 1) * (1 + Math.abs(t));
    const e = got.angleTo(rot(exact)) / scale;
    const ea = got.angleTo(rot(q_pow)) / scale;
    worst = Math.max(worst, e);
    apart = Math.max(apart, ea);
    assert.ok(e <= 5e-16, `${q} ** ${t}: ${e}`);
    assert.ok(ea <= 1e-15, `${q} ** ${t}: ${ea} from SciPy`);
  }
  console.log(`# pow vs 200-bit (${fixture.pow.length}): worst ${worst.toExponential(1)}, ${apart.toExponential(1)} from SciPy (relative)`);
});

test('the shadow set, half turns and exact identities', () => {
  const axis = [2, -3, 6].map((x) => x / 7);
  for (const theta of [1e-12, 0.3, 2, Math.PI - 1e-9]) {
    const p = axis.map((x) => x * Math.tan(theta / 4));
    const shadow = p.map((x) => -x / (norm(p) ** 2));
    assert.ok(fromMrp(shadow).angleTo(fromMrp(p)) <= 1.2e-15);
    // toMrp gives the one of norm ≤ 1.
    const back = toMrp(fromMrp(shadow));
    assert.ok(norm(back.map((x, i) => x - p[i])) <= 4e-16 * Math.max(norm(p), 1e-300) + 2e-16 * theta);
  }
  // At exactly π: the canonical sign (first non-zero component positive).
  assert.deepEqual(toMrp(rot([0, -1, 0, 0])), [0, 1, 0]);
  assert.deepEqual(toMrp(rot([-3, 4, 0, 0])), [0.6, -0.8, 0]);
  assert.deepEqual(fromMrp([0, -1, 0]).toQuaternion(), [0, 1, 0, 0]);
  // Huge |p| tends to the identity without overflow; tiny p keep their digits.
  assert.ok(fromMrp([1e308, -1e308, 1e308]).magnitude() < 1e-300);
  assert.deepEqual(toMrp(fromMrp([1e-300, 0, 0])), [1e-300, 0, 0]);
  assert.deepEqual(fromMrp([0, -0, 0]).toQuaternion(), [0, 0, 0, 1]);
  // pow: t = 0, 1, −1 exactly; a square root; turning more than once.
  const r = Rotation.fromAxisAngle(axis, 0.9);
  assert.deepEqual(pow(r, 0).toQuaternion(), [0, 0, 0, 1]);
  assert.deepEqual(pow(r, 1).toQuaternion(), r.toQuaternion());
  assert.deepEqual(pow(r, -1).toQuaternion(), r.inverse().toQuaternion());
  const root = pow(r, 0.5);
  assert.ok(root.multiply(root).angleTo(r) <= 4e-16);
  assert.ok(pow(r, 5).angleTo(Rotation.fromAxisAngle(axis, 4.5)) <= 4e-15);
  assert.ok(pow(Rotation.fromAxisAngle(axis, 1e-200), 9).magnitude() - 9e-200 <= 1e-15 * 9e-200);
  assert.ok(pow(rot([0, 0, 1, 0]), 0.5).angleTo(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)) <= 2e-16);
  assert.deepEqual(pow(Rotation.identity(), 1e308).toQuaternion(), [0, 0, 0, 1]);
  // pow lives in the toolkit: the capped conversions' entry has no Rotation.prototype.pow.
  assert.equal(typeof core.Rotation.prototype.pow, 'undefined');
  assert.equal(typeof core.pow, 'undefined');
  // Rotations of the core entry are not the toolkit's (separate modules).
  assert.throws(() => toMrp(core.Rotation.identity()), { name: 'TypeError', message: "r must be a Rotation of this module, got another's ('rotkit' and 'rotkit/toolkit' do not mix: import all from one)" });
});

test('every refusal: its class, message and param', () => {
  const r = Rotation.fromAxisAngle([0, 0, 1], 3);
  const cases = [
    [() => fromMrp([NaN, 0, 0]), RangeError, 'p: every component must be finite (found NaN or ±Infinity)', 'p'],
    [() => fromMrp([0, Infinity, 0]), RangeError, 'p: every component must be finite (found NaN or ±Infinity)', 'p'],
    [() => fromMrp([0, 0]), TypeError, 'p must have 3 numbers, got 2', 'p'],
    [() => fromMrp(new Float64Array(4)), TypeError, 'p must have 3 numbers, got 4', 'p'],
    [() => fromMrp([0, 0, '1']), TypeError, 'p[2] must be a number, got string', 'p[2]'],
    [() => fromMrp(), TypeError, 'p must be an array or typed array of 3 numbers, got undefined', 'p'],
    [() => toMrp([0, 0, 0, 1]), TypeError, 'r must be a Rotation, got an array', 'r'],
    [() => toMrp(), TypeError, 'r must be a Rotation, got undefined', 'r'],
    [() => pow(r, NaN), RangeError, 't: every component must be finite (found NaN or ±Infinity)', 't'],
    [() => pow(r, Infinity), RangeError, 't: every component must be finite (found NaN or ±Infinity)', 't'],
    [() => pow(r, Number.MAX_VALUE), RangeError, 't: turns the rotation by |t|·θ = Infinity rad, beyond 2^51 (2.3e15), where the rounding of θ alone, |t| times over, moves the result by a radian or more: no digit of it would be right', 't'],
    [() => pow(rot([0, 0, 1, 0]), 1e16), RangeError, 't: turns the rotation by |t|·θ = 31420000000000000 rad, beyond 2^51 (2.3e15), where the rounding of θ alone, |t| times over, moves the result by a radian or more: no digit of it would be right', 't'],
    [() => pow(r, '2'), TypeError, 't must be a number, got string', 't'],
    [() => pow(r), TypeError, 't must be a number, got undefined', 't'],
    [() => pow({}, 2), TypeError, 'r must be a Rotation, got object', 'r'],
  ];
  for (const [f, cls, message, param] of cases) {
    assert.throws(f, (e) => {
      assert.equal(e.constructor, cls, e.message);
      assert.equal(e.message, message);
      assert.equal(e.param, param);
      return true;
    });
  }
  const freed = Rotation.identity();
  freed.free();
  assert.throws(() => pow(freed, 2), { name: 'TypeError', message: 'r: this Rotation was freed by free() and cannot be used any more' });
  assert.throws(() => toMrp(freed), { name: 'TypeError', message: 'r: this Rotation was freed by free() and cannot be used any more' });
});

test('hostile arguments: getters read once, Proxies, lying typed arrays', () => {
  let reads = 0;
  const p = [0.1, 0.2, 0.3];
  Object.defineProperty(p, 0, { get: () => (reads++ === 0 ? 0.1 : NaN) });
  assert.ok(fromMrp(p).angleTo(fromMrp([0.1, 0.2, 0.3])) === 0);
  assert.equal(reads, 1);
  // A getter that calls rotkit while rotkit reads: the outer result is unchanged.
  const want = fromMrp([0.5, -0.25, 2]).toQuaternion();
  const reentrant = [0.5, -0.25, 2];
  Object.defineProperty(reentrant, 1, { get: () => (pow(fromMrp([3, 3, 3]), 0.7), toMrp(Rotation.random({ seed: 1 })), -0.25) });
  assert.deepEqual(fromMrp(reentrant).toQuaternion(), want);
  const gets = [];
  const proxy = new Proxy([0, 0, 1], { get: (t, k, rcv) => (gets.push(String(k)), Reflect.get(t, k, rcv)) });
  assert.deepEqual(fromMrp(proxy).toQuaternion(), [0, 0, 1, 0]);
  assert.deepEqual(gets, ['length', '0', '1', '2']);
  const t = new Float64Array([0, 0, 1]);
  Object.defineProperty(t, 'length', { value: 2 });
  assert.deepEqual(fromMrp(t).toQuaternion(), [0, 0, 1, 0]);
  const { proxy: revoked, revoke } = Proxy.revocable([], {});
  revoke();
  assert.throws(() => fromMrp(revoked), { name: 'TypeError', message: /^p / });
  // A fake Rotation (its prototype, or a Proxy of a real one) is refused.
  assert.throws(() => pow(Object.create(Rotation.prototype), 2), { name: 'TypeError', message: 'r must be a Rotation, got object' });
  assert.throws(() => toMrp(new Proxy(Rotation.identity(), {})), { name: 'TypeError', message: 'r must be a Rotation, got object' });
  // t as an object with valueOf is not a number (no coercion runs).
  let coerced = false;
  assert.throws(() => pow(Rotation.identity(), { valueOf: () => ((coerced = true), 2) }), { name: 'TypeError' });
  assert.equal(coerced, false);
});

test('the JSDoc examples', () => {
  const t8 = Math.tan(Math.PI / 8);
  assert.deepEqual(fromMrp([0, 0, t8]).toAxisAngle({ degrees: true }), { axis: [0, 0, 1], angle: 90 });
  assert.equal(fromMrp([0, 0, -1 / t8]).equals(fromMrp([0, 0, t8])), true);
  const p = toMrp(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2));
  assert.deepEqual(p.slice(0, 2), [0, 0]);
  assert.ok(Math.abs(p[2] - t8) <= 1e-16 && p[2].toFixed(4) === '0.4142');
  const a = pow(Rotation.fromAxisAngle([0, 0, 1], 0.6), 3).toAxisAngle();
  assert.deepEqual(a.axis, [0, 0, 1]);
  assert.ok(Math.abs(a.angle - 1.8) <= 1e-15);
  const v = pow(Rotation.fromAxisAngle([1, 0, 0], 1), -0.5).toRotationVector();
  assert.ok(Math.abs(v[0] + 0.5) <= 2e-16 && v[1] === 0 && v[2] === 0, `${v}`);
});
