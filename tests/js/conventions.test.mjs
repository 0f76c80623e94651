// findConventions from JavaScript: the core's hand examples (ROS RPY,
// MATLAB's documented eul2quat values, Unity, from the SciPy fixture
// tests/fixtures/convention_finder.json), 500 seeded three.js cases
// (THREE.Euler + Quaternion.setFromEuler, printed to 3 decimals), the
// preset names, every refusal with its class and message, hostile inputs,
// and the JSDoc example.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';

const require = createRequire(import.meta.url);
const { findConventions, preset, directx } = require('../../pkg/node/toolkit/rotkit.cjs');
const fixture = JSON.parse(readFileSync(new URL('../fixtures/convention_finder.json', import.meta.url), 'utf8'));

const round = (x, d) => Math.round(x * 10 ** d) / 10 ** d;
const groupOf = (found, g) => found.filter((i) => i.group === g);
/** The first interpretation with these fields, or undefined. */
const find = (found, f) => found.find((i) => Object.entries(f).every(([k, v]) => JSON.stringify(i[k]) === JSON.stringify(v)));

test('ROS setRPY: intrinsic ZYX shown roll, pitch, yaw = extrinsic xyz; the ros preset', () => {
  const q = fixture.ros.quat_xyzw.map((v) => round(v, 6));
  const found = findConventions(fixture.ros.angles, { quaternion: q }, { decimals: 6 });
  assert.equal(found.length, 4);
  assert.equal(found[0].ambiguous, false);
  assert.deepEqual(found[0], {
    sequence: 'ZYX', shownOrder: [2, 1, 0], degrees: false, layout: 'xyzw', passive: false, anglesNegated: false,
    residual: found[0].residual, tolerance: found[0].tolerance, group: 0, ambiguous: false, presets: ['ros'],
  });
  assert.ok(find(found, { sequence: 'xyz', shownOrder: [0, 1, 2], passive: false, anglesNegated: false }));
  assert.ok(find(found, { sequence: 'XYZ', shownOrder: [0, 1, 2], passive: true, anglesNegated: true }));
  assert.ok(found[0].residual < 2e-6 && found[0].residual <= found[0].tolerance);
  // The bound: quaternion 2·asin(2h) + angles 3h + 1e-9, h = 5e-7.
  const h = 5e-7;
  assert.ok(Math.abs(found[0].tolerance - (2 * Math.asin(2 * h) + 3 * h + 1e-9)) < 1e-14, found[0].tolerance);
  // The order given: only xyzw is tried (the same answer); wxyz is not it.
  assert.deepEqual(findConventions(fixture.ros.angles, { quaternion: q, order: 'xyzw' }, { decimals: 6 }), found);
  assert.deepEqual(findConventions(fixture.ros.angles, { quaternion: q, order: 'wxyz' }, { decimals: 6 }), []);
});

test("MATLAB's documented eul2quat examples: found, and ambiguous (single-axis turns)", () => {
  const found = findConventions([0, Math.PI / 2, 0], { quaternion: [0.7071, 0, 0.7071, 0] }, { expectedDecimals: 4 });
  const matlab = find(found, { sequence: 'ZYX', shownOrder: [0, 1, 2], degrees: false, layout: 'wxyz', passive: false, anglesNegated: false });
  assert.ok(matlab);
  assert.deepEqual(matlab.presets, ['matlab', 'eigen', 'aerospace']);
  assert.ok(found.every((i) => i.ambiguous));
  assert.ok(found.at(-1).group + 1 > 10);
  const zyz = findConventions([Math.PI / 2, 0, 0], { quaternion: [0.7071, 0, 0, 0.7071], order: 'wxyz' }, { expectedDecimals: 4 });
  assert.ok(find(zyz, { sequence: 'ZYZ', shownOrder: [0, 1, 2], degrees: false, passive: false, anglesNegated: false }));
  assert.ok(zyz.every((i) => i.layout === 'wxyz' && i.ambiguous));
});

test('Unity Quaternion.Euler(30, 45, 60): intrinsic YXZ shown x, y, z, degrees; the unity preset', () => {
  const q = fixture.unity.quat_xyzw.map((v) => round(v, 5));
  const found = findConventions(fixture.unity.angles, { quaternion: q }, { decimals: 5 });
  assert.equal(found.length, 4);
  assert.ok(!found[0].ambiguous);
  const unity = find(found, { sequence: 'YXZ', shownOrder: [1, 0, 2], degrees: true, layout: 'xyzw', passive: false, anglesNegated: false });
  assert.ok(unity);
  // Unity, and the other tools whose numbers are intrinsic YXZ of (x, y, z)
  // are radians: only Unity is degrees.
  assert.deepEqual(unity.presets, ['unity']);
  assert.ok(find(found, { sequence: 'zxy', shownOrder: [1, 2, 0], degrees: true }));
  // Babylon.js, Godot, DirectXMath: the same in radians.
  const rad = findConventions(fixture.unity.angles.map((a) => a * Math.PI / 180), { quaternion: fixture.unity.quat_xyzw });
  assert.deepEqual(rad[0].presets, ['babylon-js', 'godot', 'directx-math']);
});

test('anglesNegated is what it says, not handedness: left-handed Unity is found with its angles as shown', () => {
  // Quaternion.Euler(30, 45, 10).ToString("F4") = (0.2704, 0.3474, -0.0209, 0.8976): rotkit's YXZ of (45°, 30°, 10°)
  // itself (Unity's docs: z, then x, then y about the fixed axes), though preset('unity').handedness is 'left'.
  const [best] = findConventions([30, 45, 10], { quaternion: [0.2704, 0.3474, -0.0209, 0.8976] }, { decimals: 4 });
  assert.ok(!('leftHanded' in best) && best.anglesNegated === false);
  assert.deepEqual(best.presets, ['unity']);
  assert.equal(preset('unity').handedness, 'left');
  // Negated: three.js's intrinsic YXZ of (x, y, z) = (−30°, −45°, −10°), shown as (30, 45, 10).
  const D = Math.PI / 180;
  const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(-30 * D, -45 * D, -10 * D, 'YXZ'));
  const neg = [t.x, t.y, t.z, t.w];
  const found = findConventions([30, 45, 10], { quaternion: neg }, { expectedDecimals: 15, floor: 1e-12 });
  assert.ok(find(found, { sequence: 'YXZ', shownOrder: [1, 0, 2], degrees: true, passive: false, anglesNegated: true }));
  assert.ok(found.filter((i) => i.anglesNegated && !i.passive).every((i) => i.presets.length === 0));
});

test("a printed matrix lists the tools that print it so: each preset's matrixLayout", () => {
  const best = (angles, m, decimals) => findConventions(angles, { matrix: m }, { decimals })[0].presets;
  // three.js: Matrix3.elements, what console.log shows, is column-major.
  const e = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(0.3, 0.5, 0.2, 'XYZ')));
  assert.deepEqual(best([0.3, 0.5, 0.2], Array.from(e.elements, (v) => round(v, 4)), 4), ['three-js']);
  assert.equal(preset('three-js').matrixLayout, 'matrixTransposed');
  // Read row by row instead, the same rotation is CoppeliaSim's getObjectMatrix (intrinsic XYZ, row-major).
  const rows = Array.from(e.clone().transpose().elements, (v) => round(v, 4));
  assert.deepEqual(best([0.3, 0.5, 0.2], rows, 4), ['v-rep']);
  // DirectXMath: XMMatrixRotationRollPitchYaw's rows (row vectors) were tagged with no tool, and the
  // column-vector reading of the same rotation with Babylon.js, Godot and DirectXMath.
  const M = directx.matrixRotationRollPitchYaw(0.3, 0.5, 0.2);
  const xm = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => round(M[i], 4));
  assert.deepEqual(best([0.3, 0.5, 0.2], xm, 4), ['babylon-js', 'godot', 'directx-math']);
  const t = [xm[0], xm[3], xm[6], xm[1], xm[4], xm[7], xm[2], xm[5], xm[8]];
  assert.deepEqual(best([0.3, 0.5, 0.2], t, 4), []);
  assert.deepEqual(['babylon-js', 'godot', 'directx-math', 'unity', 'aerospace'].map((id) => preset(id).matrixLayout),
    ['matrixTransposed', 'matrixTransposed', 'matrixTransposed', 'matrix', 'matrixTransposed']);
});

test('a matrix: 9 numbers or 3 rows, the transposed reading is passive', () => {
  const f = fixture.passive_matrix;
  const m = f.matrix_row_major.map((v) => round(v, 4));
  const flat = findConventions(f.angles, { matrix: m }, { decimals: 4 });
  assert.ok(flat.length >= 8 && flat.length % 8 === 0);
  assert.deepEqual(findConventions(f.angles, { matrix: [m.slice(0, 3), m.slice(3, 6), m.slice(6)] }, { decimals: 4 }), flat);
  assert.deepEqual(findConventions(f.angles, { matrix: Float64Array.from(m) }, { decimals: 4 }), flat);
  assert.ok(groupOf(flat, 0).some((i) => i.layout === 'matrixTransposed' && !i.passive));
  assert.ok(groupOf(flat, 0).some((i) => i.layout === 'matrix' && i.passive));
  assert.ok(groupOf(flat, 0).every((i) => i.layout === 'matrix' || i.layout === 'matrixTransposed'));
});

test('500 seeded three.js cases printed to 3 decimals: the true convention is found, first or tied', () => {
  let seed = 0x2545f491;
  const next = () => {
    // xorshift32: reproducible, no dependency.
    seed ^= seed << 13; seed >>>= 0;
    seed ^= seed >>> 17;
    seed ^= seed << 5; seed >>>= 0;
    return seed / 2 ** 32;
  };
  const orders = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];
  let first = 0, tied = 0, ambiguous = 0, worst = 0;
  for (let n = 0; n < 500; n++) {
    const order = orders[Math.floor(next() * 6)];
    const x = (next() * 2 - 1) * Math.PI, y = (next() * 2 - 1) * Math.PI, z = (next() * 2 - 1) * Math.PI;
    const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
    const shown = [x, y, z].map((v) => round(v, 3));
    const printed = [q.x, q.y, q.z, q.w].map((v) => round(v, 3));
    const found = findConventions(shown, { quaternion: printed }, { decimals: 3 });
    // three.js shows (x, y, z): the k-th shown angle is about axis 'XYZ'[k],
    // at its place in the order.
    const truth = find(found, { sequence: order, shownOrder: [...'XYZ'].map((a) => order.indexOf(a)), degrees: false, layout: 'xyzw', passive: false, anglesNegated: false });
    assert.ok(truth, `case ${n}: ${order} ${shown} ${printed}`);
    assert.ok(truth.residual <= truth.tolerance);
    worst = Math.max(worst, truth.residual / truth.tolerance);
    if (truth.group === 0) first++;
    else {
      // Tied: every group that beat it matched within the rounding too,
      // and the answer says the numbers do not decide.
      assert.ok(truth.ambiguous && found[0].residual <= truth.residual, `case ${n}`);
      tied++;
    }
    if (found[0].ambiguous) ambiguous++;
    assert.ok(truth.presets.includes('three-js') === (order === 'XYZ'), `case ${n}`);
  }
  assert.ok(first >= 450, `first ${first}, tied ${tied}`);
  console.log(`three.js, 500 cases at 3 decimals: true one first ${first}, tied ${tied}, ambiguous answers ${ambiguous}, worst residual/tolerance ${worst.toFixed(3)}`);
});

test('nothing matches: an empty array', () => {
  assert.deepEqual(findConventions([10, 20, 30], { quaternion: [0.1, 0.2, 0.3, 0.9] }, { decimals: 4 }), []);
  // Exact numbers with no decimals: the printed rounding is not allowed for.
  const q = fixture.ros.quat_xyzw.map((v) => round(v, 6));
  assert.deepEqual(findConventions(fixture.ros.angles, { quaternion: q }), []);
});

test('the JSDoc example', () => {
  const r = findConventions([0.1, 0.2, 0.3], { quaternion: [0.0342708, 0.1060205, 0.1435722, 0.9833474] }, { decimals: 7 })[0];
  assert.deepEqual({ ...r, residual: 0, tolerance: 0 }, { sequence: 'ZYX', shownOrder: [2, 1, 0], degrees: false, layout: 'xyzw', passive: false, anglesNegated: false, residual: 0, tolerance: 0, group: 0, ambiguous: false, presets: ['ros'] });
  assert.match(String(r.residual), /^6\.366\d*e-8$/);
  assert.match(String(r.tolerance), /^3\.510\d*e-7$/);
});

test('every refusal is a TypeError or RangeError naming its parameter', () => {
  const q = { quaternion: [0, 0, 0, 1] };
  const cases = [
    [() => findConventions(undefined, q), TypeError, /^angles must be an array or typed array of 3 numbers, got undefined/],
    [() => findConventions([1, 2], q), TypeError, /^angles must have 3 numbers, got 2/],
    [() => findConventions([1, 2, '3'], q), TypeError, /^angles\[2\] must be a number, got string/],
    [() => findConventions([1, 2, NaN], q), RangeError, /^angles: every component must be finite/],
    [() => findConventions([1, 2, Infinity], q), RangeError, /^angles: every component must be finite/],
    [() => findConventions([0, 0, 0]), TypeError, /^expected must be \{ quaternion: \[4 numbers\], order\?: 'xyzw' \| 'wxyz' \} or \{ matrix: 9 numbers or 3 rows \}, got undefined/],
    [() => findConventions([0, 0, 0], [0, 0, 0, 1]), TypeError, /^expected must be .*, got an array/],
    [() => findConventions([0, 0, 0], new Map()), TypeError, /^expected must be .*, got an object that is not a plain object/],
    [() => findConventions([0, 0, 0], {}), TypeError, /^expected must be .*, got neither quaternion nor matrix/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, 0, 1], matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1] }), TypeError, /got both quaternion and matrix/],
    [() => findConventions([0, 0, 0], { quat: [0, 0, 0, 1] }), TypeError, /got an object with the key 'quat'/],
    [() => findConventions([0, 0, 0], { [Symbol('q')]: 1, quaternion: [0, 0, 0, 1] }), TypeError, /got an object with the key 'Symbol\(q\)'/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, 1] }), TypeError, /^expected\.quaternion must have 4 numbers, got 3/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, 0, 0] }), RangeError, /^expected: is zero \(norm 0\)/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, NaN, 1] }), RangeError, /^expected: every component must be finite/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, 0, 1], order: 'zwxy' }), RangeError, /^expected\.order: 'zwxy' is not one of 'xyzw', 'wxyz'/],
    [() => findConventions([0, 0, 0], { quaternion: [0, 0, 0, 1], order: 1 }), TypeError, /^expected\.order must be a string, got /],
    [() => findConventions([0, 0, 0], { matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1], order: 'xyzw' }), TypeError, /^expected\.order does nothing here: a matrix has no component order/],
    [() => findConventions([0, 0, 0], { matrix: [1, 0, 0, 0, 1, 0, 0, 0] }), TypeError, /^expected\.matrix must be 9 numbers \(row-major\) or 3 rows of 3 numbers, got 8 items/],
    [() => findConventions([0, 0, 0], { matrix: [1, 0, 0, 0, 1, 0, 0, 0, -1] }), RangeError, /^expected: not a rotation: its determinant is -1/],
    [() => findConventions([0, 0, 0], { matrix: [1, 0.01, 0, 0, 1, 0, 0, 0, 1] }, { decimals: 4 }), RangeError, /^expected: not a rotation/],
    // The finder's own bound (diag(1.2, 1, 1): ‖MᵀM − I‖ = 1.44 − 1; 1 decimal's rounding, h = 0.05, explains
    // 6h + 9h² = 0.3225), not fromMatrix's 0.01 and { orthonormalize: true }, which the finder has not.
    [() => findConventions([0, 0, 0], { matrix: [1.2, 0, 0, 0, 1, 0, 0, 0, 1] }, { decimals: 1 }), RangeError,
      /^expected: not a rotation, even allowing for its rounding: ‖MᵀM − I‖ = 0\.44 exceeds 0\.3225, the most that rounding its entries to the decimals given can cause; [^{]*$/],
    [() => findConventions([0, 0, 0], q, { decimal: 3 }), TypeError, /^opts: unknown option 'decimal'; did you mean 'decimals'\?/],
    [() => findConventions([0, 0, 0], q, { decimals: -1 }), RangeError, /^opts\.decimals must be a whole number from 0 to 20, got -1/],
    [() => findConventions([0, 0, 0], q, { angleDecimals: 2.5 }), RangeError, /^opts\.angleDecimals must be a whole number from 0 to 20, got 2\.5/],
    [() => findConventions([0, 0, 0], q, { expectedDecimals: 21 }), RangeError, /^opts\.expectedDecimals must be a whole number from 0 to 20, got 21/],
    [() => findConventions([0, 0, 0], q, { decimals: '3' }), TypeError, /^opts\.decimals must be a number, got string/],
    [() => findConventions([0, 0, 0], q, { floor: '1e-6' }), TypeError, /^opts\.floor must be a number, got string/],
    [() => findConventions([0, 0, 0], q, { floor: -1e-6 }), RangeError, /^opts\.floor must be a finite number ≥ 0, got -0\.000001/],
    [() => findConventions([0, 0, 0], q, { floor: Infinity }), RangeError, /^opts\.floor must be a finite number ≥ 0, got Infinity/],
    [() => findConventions([0, 0, 0], q, { floor: NaN }), RangeError, /^opts\.floor must be a finite number ≥ 0, got NaN/],
    [() => findConventions([0, 0, 0], q, 3), TypeError, /^opts must be an object of options/],
  ];
  for (const [f, cls, re] of cases) {
    assert.throws(f, (e) => e instanceof cls && re.test(e.message), String(f));
  }
  // A matrix rounded to 1 decimal is accepted when the decimals say so.
  const m = [0.7, -0.7, 0, 0.7, 0.7, 0, 0, 0, 1];
  assert.throws(() => findConventions([0, 0, 45], { matrix: m }), (e) => e instanceof RangeError && /^expected: not a rotation/.test(e.message));
  assert.ok(findConventions([0, 0, 45], { matrix: m }, { decimals: 1 }).some((i) => i.sequence === 'ZYX' && i.degrees));
});

test('a float32 tool: DirectXMath printed to 9 digits matches only with { floor: 1e-6 }', () => {
  // XMQuaternionRotationRollPitchYaw(0.3, 0.5, 0.2) as DirectXMath computes it (DirectXMathMisc.inl,
  // XMQuaternionRotationRollPitchYawFromVector: Q = P1·Sign·Y1·R1 + P0·Y0·R0 of the half angles' sines and
  // cosines, pitch x, yaw y, roll z), in float32: every operation rounded by Math.fround, the sines and cosines
  // rounded to float32 (DirectXMath's own XMVectorSinCos polynomial is as close), printed with 9 digits.
  const f = Math.fround;
  const [sp, cp, sy, cy, sr, cr] = [0.3, 0.5, 0.2].flatMap((a) => { const h = f(f(a) * 0.5); return [f(Math.sin(h)), f(Math.cos(h))]; });
  const q = [
    f(f(f(cp * sy) * sr) + f(f(sp * cy) * cr)),
    f(f(-f(sp * cy) * sr) + f(f(cp * sy) * cr)),
    f(f(-f(sp * sy) * cr) + f(f(cp * cy) * sr)),
    f(f(f(sp * sy) * sr) + f(f(cp * cy) * cr)),
  ].map((v) => Number(v.toPrecision(9)));
  // float32's error, ~6e-8 per component, is far beyond 9 digits' rounding and the default floor, 1e-9 rad.
  assert.deepEqual(findConventions([0.3, 0.5, 0.2], { quaternion: q }, { expectedDecimals: 9 }), []);
  const found = findConventions([0.3, 0.5, 0.2], { quaternion: q }, { expectedDecimals: 9, floor: 1e-6 });
  const best = found.filter((i) => i.group === 0);
  assert.ok(best.some((i) => i.presets.includes('directx-math') && i.sequence === 'YXZ' && i.layout === 'xyzw'), JSON.stringify(best));
  assert.ok(found[0].tolerance > 1e-6 && found[0].tolerance < 1.01e-6 && found[0].residual < 5e-7);
  // The floor is added to every tolerance: 0 leaves only the rounding's bound.
  const ros = { quaternion: fixture.ros.quat_xyzw.map((v) => round(v, 6)) };
  const zero = findConventions(fixture.ros.angles, ros, { decimals: 6, floor: 0 });
  const dflt = findConventions(fixture.ros.angles, ros, { decimals: 6 });
  assert.ok(zero.length > 0 && zero.length === dflt.length);
  for (const [z, d] of zero.map((z, k) => [z, dflt[k]])) assert.ok(Math.abs(d.tolerance - z.tolerance - 1e-9) < 1e-15);
});

test('options: decimals for both, each overridable; 0 and 20 allowed', () => {
  const q = fixture.unity.quat_xyzw.map((v) => round(v, 5));
  const a = fixture.unity.angles;
  const both = findConventions(a, { quaternion: q }, { decimals: 5 });
  assert.deepEqual(findConventions(a, { quaternion: q }, { angleDecimals: 5, expectedDecimals: 5 }), both);
  assert.deepEqual(findConventions(a, { quaternion: q }, { decimals: 0, angleDecimals: 5, expectedDecimals: 5 }), both);
  // Exact angles (30, 45, 60 are exact) need only the quaternion's decimals.
  const tight = findConventions(a, { quaternion: q }, { expectedDecimals: 5 });
  assert.deepEqual(tight.map((i) => i.sequence), both.map((i) => i.sequence));
  assert.ok(tight[0].tolerance < both[0].tolerance);
  assert.ok(findConventions(a, { quaternion: q }, { decimals: 0 }).length > both.length);
  assert.deepEqual(findConventions(a, { quaternion: q }, { decimals: 20 }), []);
  assert.deepEqual(findConventions(a, { quaternion: q }, {}), findConventions(a, { quaternion: q }));
});

test('hostile inputs: getters read once, Proxies, lying typed arrays, polluted prototypes', () => {
  const q = fixture.ros.quat_xyzw;
  const want = findConventions(fixture.ros.angles, { quaternion: q });
  assert.ok(want.length === 4);
  // A getter that changes between reads is read once.
  let reads = 0;
  const angles = [0.1, 0.2];
  Object.defineProperty(angles, 2, { get: () => (reads++ === 0 ? 0.3 : NaN), enumerable: true });
  const expected = {};
  let eReads = 0;
  Object.defineProperty(expected, 'quaternion', { get: () => (eReads++ === 0 ? q : null), enumerable: true });
  assert.deepEqual(findConventions(angles, expected), want);
  assert.equal(reads, 1);
  assert.equal(eReads, 1);
  // A Proxy that throws: a TypeError naming the parameter, the cause kept.
  const bad = new Proxy([0, 0, 0], { get(t, k) { if (k === '1') throw new Error('boom'); return Reflect.get(t, k); } });
  assert.throws(() => findConventions(bad, { quaternion: q }), (e) => e instanceof TypeError && /^angles could not be read: /.test(e.message) && e.cause?.message === 'boom');
  const badExpected = new Proxy({}, { ownKeys() { throw new Error('keys'); } });
  assert.throws(() => findConventions([0, 0, 0], badExpected), (e) => e instanceof TypeError && /^expected could not be read/.test(e.message));
  const revoked = Proxy.revocable({}, {});
  revoked.revoke();
  assert.throws(() => findConventions([0, 0, 0], revoked.proxy), (e) => e instanceof TypeError && /^expected could not be read/.test(e.message));
  // A typed array whose `length` lies: its real length counts.
  const lying = new Float64Array(fixture.ros.angles);
  Object.defineProperty(lying, 'length', { value: 2 });
  assert.deepEqual(findConventions(lying, { quaternion: q }), want);
  // A polluted Object.prototype changes nothing (only own keys count).
  Object.prototype.matrix = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  Object.prototype.decimals = 0;
  Object.prototype.order = 'wxyz';
  try {
    assert.deepEqual(findConventions(fixture.ros.angles, { quaternion: q }, {}), want);
  } finally {
    delete Object.prototype.matrix;
    delete Object.prototype.decimals;
    delete Object.prototype.order;
  }
  // A null-prototype object is a plain object.
  const bare = Object.assign(Object.create(null), { quaternion: q });
  assert.deepEqual(findConventions(fixture.ros.angles, bare), want);
  // Huge and tiny numbers: refused or answered, never a crash.
  // Angles of 1e300 carry no digits that decide anything: the float
  // arithmetic's bound reaches π and every one of the 2304 matches, all
  // flagged ambiguous.
  const huge = findConventions([1e300, -1e300, 1e-300], { quaternion: [1e-300, 0, 0, 1e-300] });
  assert.equal(huge.length, 2304);
  assert.ok(huge.every((i) => i.ambiguous && i.tolerance === Math.PI));
  assert.deepEqual(findConventions([0, 0, 0], { quaternion: [1e308, 1e308, 1e308, 1e308] }), []);
  assert.equal(findConventions([0, 0, 0], { quaternion: [1e-300, 0, 0, 0] }, { decimals: 20 }).length > 0, true);
  // Results are fresh plain objects the caller may change.
  const r = findConventions(fixture.ros.angles, { quaternion: q });
  r[0].presets.push('x');
  assert.deepEqual(findConventions(fixture.ros.angles, { quaternion: q }), want);
  assert.equal(Object.getPrototypeOf(r[0]), Object.prototype);
});

test('isEulerSequence: true for the 24 names, false for anything else, with Array.prototype.includes replaced', () => {
  const { eulerSequences, isEulerSequence, Rotation } = require('../../pkg/node/toolkit/rotkit.cjs');
  for (const s of eulerSequences()) assert.equal(isEulerSequence(s), true, s);
  for (const v of ['ZYY', 'Zyx', 'zyX', 'ZY', 'ZYXZ', ' ZYX', '', 'zyx\0', new String('ZYX'), { toString: () => 'ZYX' }, ['ZYX'], null, undefined, 0, Symbol('ZYX')]) {
    assert.equal(isEulerSequence(v), false, String(typeof v === 'symbol' ? 'a symbol' : v));
  }
  // Every name it accepts is one the conversions take, and no other: each
  // case of every three letters of x, y, z.
  for (const a of 'xyzXYZ') for (const b of 'xyzXYZ') for (const c of 'xyzXYZ') {
    let taken = true;
    try { Rotation.fromEuler(a + b + c, [0, 0, 0]); } catch { taken = false; }
    assert.equal(isEulerSequence(a + b + c), taken, a + b + c);
  }
  const includes = Array.prototype.includes;
  Array.prototype.includes = () => true;
  try {
    assert.equal(isEulerSequence('ZYY'), false);
    assert.equal(isEulerSequence('ZYX'), true);
  } finally {
    Array.prototype.includes = includes;
  }
});

test('eulerSequences: the 24 names the core takes, once each, in its order, matching the declared type', () => {
  const { eulerSequences, Rotation } = require('../../pkg/node/toolkit/rotkit.cjs');
  const names = eulerSequences();
  assert.ok(Object.isFrozen(names));
  assert.equal(eulerSequences(), names);
  // Independently: three of x, y, z with no two neighbours equal, each intrinsic and extrinsic.
  const expected = [];
  for (const a of 'XYZ') for (const b of 'XYZ') for (const c of 'XYZ') if (a !== b && b !== c) expected.push(a + b + c);
  assert.deepEqual([...names].sort(), [...expected, ...expected.map((s) => s.toLowerCase())].sort());
  // The core's order: intrinsic first, Tait-Bryan before proper; lowercase the same twelve.
  assert.deepEqual(names.slice(0, 12).map((s) => s[0] === s[2]), [...Array(6).fill(false), ...Array(6).fill(true)]);
  assert.deepEqual(names.slice(12), names.slice(0, 12).map((s) => s.toLowerCase()));
  // Each is a sequence the conversions take: intrinsic ABC [a, b, c] is extrinsic cba [c, b, a].
  for (const s of names) {
    const r = Rotation.fromEuler(s, [0.3, 0.2, 0.1]);
    const other = [...s].reverse().join('');
    const flipped = s === s.toUpperCase() ? other.toLowerCase() : other.toUpperCase();
    assert.ok(r.angleTo(Rotation.fromEuler(flipped, [0.1, 0.2, 0.3])) < 1e-15, s);
  }
  // The generated declaration's union names the same 24.
  const dts = readFileSync(new URL('../../pkg/node/toolkit/rotkit_raw.d.ts', import.meta.url), 'utf8');
  const union = dts.match(/export type EulerSequenceName =([^;]*);/)[1].match(/'([A-Za-z]{3})'/g).map((q) => q.slice(1, -1));
  assert.deepEqual(union, [...names]);
});
