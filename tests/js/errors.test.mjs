// Bad input: a TypeError (wrong type or length) or RangeError (bad value)
// whose message names the parameter; never a WebAssembly.RuntimeError (a
// Rust panic), never a silent NaN; the module keeps working afterwards.

import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { PI, qmul, qx, qy, qz, refEuler, rotErr, assertThrowsKind } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const rotkit = require('../../pkg');
const { Rotation, Quaternion, directx, analyzeMatrix, convert } = rotkit;

const I9 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const diag = (a, b, c) => [a, 0, 0, 0, b, 0, 0, 0, c];

/** A good conversion: proves the module still works after an error. */
function assertStillWorks(label) {
  const angles = [0.1, -0.2, 0.3];
  const qq = Array.from(Rotation.fromEuler('ZYX', angles).toQuaternion());
  assert.ok(rotErr(qq, refEuler('ZYX', angles)) <= 1e-15, `${label}: module broken after the error`);
  const p = new Quaternion(1, 1, 3, 2).mul(new Quaternion(1, 1, 0, 2));
  assert.deepEqual(Array.from(p.toArray()), Array.from(qmul([1, 1, 3, 2], [1, 1, 0, 2])), `${label}: Quaternion broken`);
  const m = directx.matrixRotationX(PI / 2);
  assert.ok(Math.abs(m[6] - 1) < 1e-15, `${label}: directx broken`);
}

/**
 * Run a table of [label, fn, Class, messageRegex] cases; every case runs, and
 * all failures are reported together.
 */
function runCases(cases) {
  const failures = [];
  for (const [label, fn, Class, re] of cases) {
    try {
      assertThrowsKind(fn, Class, re, label);
    } catch (e) {
      failures.push(e.message.split('\n')[0]);
    }
    assertStillWorks(label);
  }
  if (failures.length) assert.fail(`${failures.length} of ${cases.length} cases failed:\n  ${failures.join('\n  ')}`);
}

const r0 = () => Rotation.fromQuaternion(qz(0.4));

test('fromQuaternion: wrong type or length -> TypeError naming q', () => {
  const Q = /\bq\b/;
  runCases([
    ['[1,2,3]', () => Rotation.fromQuaternion([1, 2, 3]), TypeError, Q],
    ['[1,2,3,4,5]', () => Rotation.fromQuaternion([1, 2, 3, 4, 5]), TypeError, Q],
    ['[]', () => Rotation.fromQuaternion([]), TypeError, Q],
    ['Float64Array(3)', () => Rotation.fromQuaternion(new Float64Array(3)), TypeError, Q],
    ['null', () => Rotation.fromQuaternion(null), TypeError, Q],
    ['undefined', () => Rotation.fromQuaternion(undefined), TypeError, Q],
    ['no argument', () => Rotation.fromQuaternion(), TypeError, Q],
    ['a string', () => Rotation.fromQuaternion('abcd'), TypeError, Q],
    ['a number', () => Rotation.fromQuaternion(42), TypeError, Q],
    ['an object', () => Rotation.fromQuaternion({}), TypeError, Q],
    ['a boolean', () => Rotation.fromQuaternion(true), TypeError, Q],
    ['a string element', () => Rotation.fromQuaternion(['a', 0, 0, 1]), TypeError, Q],
    ['a numeric string element', () => Rotation.fromQuaternion([0, 0, 0, '1']), TypeError, Q],
    ['a null element', () => Rotation.fromQuaternion([null, 0, 0, 1]), TypeError, Q],
    ['an undefined element', () => Rotation.fromQuaternion([undefined, 0, 0, 1]), TypeError, Q],
    ['a hole', () => Rotation.fromQuaternion([0, , 0, 1]), TypeError, Q], // eslint-disable-line no-sparse-arrays
    ['nested arrays', () => Rotation.fromQuaternion([[0], [0], [0], [1]]), TypeError, Q],
    ['[1,2,3] with scalarFirst', () => Rotation.fromQuaternion([1, 2, 3], { scalarFirst: true }), TypeError, Q],
  ]);
});

test('fromQuaternion: zero or non-finite -> RangeError naming q', () => {
  const Q = /\bq\b/;
  runCases([
    ['zero', () => Rotation.fromQuaternion([0, 0, 0, 0]), RangeError, Q],
    ['-0 zero', () => Rotation.fromQuaternion([-0, -0, -0, -0]), RangeError, Q],
    ['zero, scalarFirst', () => Rotation.fromQuaternion(new Float64Array(4), { scalarFirst: true }), RangeError, Q],
    ['NaN', () => Rotation.fromQuaternion([NaN, 0, 0, 1]), RangeError, Q],
    ['NaN in w', () => Rotation.fromQuaternion([0, 0, 0, NaN]), RangeError, Q],
    ['Infinity', () => Rotation.fromQuaternion([0, Infinity, 0, 1]), RangeError, Q],
    ['-Infinity', () => Rotation.fromQuaternion([0, 0, -Infinity, 1]), RangeError, Q],
    ['all Infinity', () => Rotation.fromQuaternion([Infinity, Infinity, Infinity, Infinity]), RangeError, Q],
  ]);
});

test('fromEuler: bad seq -> RangeError (bad value) or TypeError (not a string), naming seq', () => {
  const S = /seq/;
  const badValues = ['XyZ', 'xYz', 'ZYx', 'XXY', 'xxy', 'XYY', 'ZZZ', 'abc', 'XY', 'X', 'XYZX', '', 'ZYX ', ' ZYX', 'XYW', 'xy1', 'X Y', 'ZÝX'];
  runCases(badValues.map((s) => [`seq '${s}'`, () => Rotation.fromEuler(s, [0, 0, 0]), RangeError, S]));
  runCases([
    ['seq number', () => Rotation.fromEuler(123, [0, 0, 0]), TypeError, S],
    ['seq null', () => Rotation.fromEuler(null, [0, 0, 0]), TypeError, S],
    ['seq undefined', () => Rotation.fromEuler(undefined, [0, 0, 0]), TypeError, S],
    ['seq array', () => Rotation.fromEuler(['Z', 'Y', 'X'], [0, 0, 0]), TypeError, S],
    ['seq object', () => Rotation.fromEuler({}, [0, 0, 0]), TypeError, S],
  ]);
});

test('fromEuler: bad angles -> TypeError / RangeError naming angles', () => {
  const A = /angles/;
  runCases([
    ['2 angles', () => Rotation.fromEuler('ZYX', [1, 2]), TypeError, A],
    ['4 angles', () => Rotation.fromEuler('ZYX', [1, 2, 3, 4]), TypeError, A],
    ['null', () => Rotation.fromEuler('ZYX', null), TypeError, A],
    ['undefined', () => Rotation.fromEuler('ZYX'), TypeError, A],
    ['a string', () => Rotation.fromEuler('ZYX', 'abc'), TypeError, A],
    ['a number', () => Rotation.fromEuler('ZYX', 5), TypeError, A],
    ['a string element', () => Rotation.fromEuler('ZYX', ['a', 0, 0]), TypeError, A],
    ['a numeric string element', () => Rotation.fromEuler('ZYX', [0, '1', 0]), TypeError, A],
    ['a null element', () => Rotation.fromEuler('ZYX', [0, 0, null]), TypeError, A],
    ['NaN', () => Rotation.fromEuler('ZYX', [NaN, 0, 0]), RangeError, A],
    ['Infinity', () => Rotation.fromEuler('ZYX', [0, Infinity, 0]), RangeError, A],
    ['-Infinity', () => Rotation.fromEuler('zyx', [0, 0, -Infinity]), RangeError, A],
    ['NaN in degrees', () => Rotation.fromEuler('ZXZ', [0, NaN, 0], { degrees: true }), RangeError, A],
    ['Infinity in degrees', () => Rotation.fromEuler('XYZ', [Infinity, 0, 0], { degrees: true }), RangeError, A],
  ]);
});

test('toEuler: bad seq -> RangeError / TypeError naming seq', () => {
  const S = /seq/;
  const r = r0();
  runCases([
    ["'XyZ'", () => r.toEuler('XyZ'), RangeError, S],
    ["'XXY'", () => r.toEuler('XXY'), RangeError, S],
    ["'abc'", () => r.toEuler('abc'), RangeError, S],
    ["''", () => r.toEuler(''), RangeError, S],
    ["'zyxz'", () => r.toEuler('zyxz'), RangeError, S],
    ['5', () => r.toEuler(5), TypeError, S],
    ['null', () => r.toEuler(null), TypeError, S],
    ['undefined', () => r.toEuler(), TypeError, S],
  ]);
});

test('fromMatrix: wrong shape -> TypeError naming m', () => {
  const M = /\bm\b/;
  runCases([
    ['8 numbers', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0]), TypeError, M],
    ['10 numbers', () => Rotation.fromMatrix([...I9, 0]), TypeError, M],
    ['16 numbers', () => Rotation.fromMatrix([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), TypeError, M],
    ['[]', () => Rotation.fromMatrix([]), TypeError, M],
    ['2 rows', () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0]]), TypeError, M],
    ['4 rows', () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]]), TypeError, M],
    ['short row', () => Rotation.fromMatrix([[1, 0, 0], [0, 1], [0, 0, 1]]), TypeError, M],
    ['long row', () => Rotation.fromMatrix([[1, 0, 0, 0], [0, 1, 0], [0, 0, 1]]), TypeError, M],
    ['rows mixed with numbers', () => Rotation.fromMatrix([[1, 0, 0], 0, [0, 0, 1]]), TypeError, M],
    ['null', () => Rotation.fromMatrix(null), TypeError, M],
    ['undefined', () => Rotation.fromMatrix(), TypeError, M],
    ['a string', () => Rotation.fromMatrix('m'), TypeError, M],
    ['a number', () => Rotation.fromMatrix(5), TypeError, M],
    ['a string entry', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, '1']), TypeError, M],
    ['a string entry in rows', () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 'x']]), TypeError, M],
    ['a null row', () => Rotation.fromMatrix([[1, 0, 0], null, [0, 0, 1]]), TypeError, M],
  ]);
});

test('fromMatrix: non-finite, reflection, non-rotation -> RangeError naming m', () => {
  const M = /\bm\b/;
  runCases([
    ['NaN entry', () => Rotation.fromMatrix([NaN, 0, 0, 0, 1, 0, 0, 0, 1]), RangeError, M],
    ['Infinity entry', () => Rotation.fromMatrix([1, 0, 0, 0, Infinity, 0, 0, 0, 1]), RangeError, M],
    ['NaN entry in rows', () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, NaN]]), RangeError, M],
    ['NaN entry with orthonormalize', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, NaN], { orthonormalize: true }), RangeError, M],
    ['-Infinity with orthonormalize', () => Rotation.fromMatrix([-Infinity, 0, 0, 0, 1, 0, 0, 0, 1], { orthonormalize: true }), RangeError, M],
    ['diag(-1,1,1)', () => Rotation.fromMatrix(diag(-1, 1, 1)), RangeError, M],
    ['diag(2,1,1)', () => Rotation.fromMatrix(diag(2, 1, 1)), RangeError, M],
    ['-I', () => Rotation.fromMatrix(diag(-1, -1, -1)), RangeError, M],
    ['zero matrix', () => Rotation.fromMatrix(new Array(9).fill(0)), RangeError, M],
    ['diag(-1,1,1) with orthonormalize', () => Rotation.fromMatrix(diag(-1, 1, 1), { orthonormalize: true }), RangeError, M],
    ['zero matrix with orthonormalize', () => Rotation.fromMatrix(new Array(9).fill(0), { orthonormalize: true }), RangeError, M],
    ['huge finite entries', () => Rotation.fromMatrix(diag(1e300, 1e300, 1e300)), RangeError, M],
  ]);
});

test('orthonormalize is scale-invariant: 1e300·I and 1e-300·I (det overflows / underflows) give I', () => {
  const huge = Rotation.fromMatrix(diag(1e300, 1e300, 1e300), { orthonormalize: true });
  assert.ok(rotErr(Array.from(huge.toQuaternion()), [0, 0, 0, 1]) <= 1e-15, 'orthonormalize of 1e300·I is I');
  const tiny = Rotation.fromMatrix(diag(1e-300, 1e-300, 1e-300), { orthonormalize: true });
  assert.ok(rotErr(Array.from(tiny.toQuaternion()), [0, 0, 0, 1]) <= 1e-15, 'orthonormalize of 1e-300·I is I');
});

test('fromAxisAngle: bad axis / angle', () => {
  const AX = /axis/, AN = /angle/;
  runCases([
    ['zero axis, angle 1', () => Rotation.fromAxisAngle([0, 0, 0], 1), RangeError, AX],
    ['zero axis, angle -1e-300', () => Rotation.fromAxisAngle([0, 0, 0], -1e-300), RangeError, AX],
    ['zero axis, angle 2π', () => Rotation.fromAxisAngle([0, 0, 0], 2 * PI), RangeError, AX],
    ['zero axis, 90 degrees', () => Rotation.fromAxisAngle([0, 0, 0], 90, { degrees: true }), RangeError, AX],
    ['-0 axis, angle 1', () => Rotation.fromAxisAngle([-0, 0, -0], 1), RangeError, AX],
    ['axis of 2', () => Rotation.fromAxisAngle([1, 0], 1), TypeError, AX],
    ['axis of 4', () => Rotation.fromAxisAngle([1, 0, 0, 0], 1), TypeError, AX],
    ['axis null', () => Rotation.fromAxisAngle(null, 1), TypeError, AX],
    ['axis undefined', () => Rotation.fromAxisAngle(undefined, 1), TypeError, AX],
    ['axis string', () => Rotation.fromAxisAngle('x', 1), TypeError, AX],
    ['axis string element', () => Rotation.fromAxisAngle(['1', 0, 0], 1), TypeError, AX],
    ['axis NaN', () => Rotation.fromAxisAngle([NaN, 0, 0], 1), RangeError, AX],
    ['axis Infinity', () => Rotation.fromAxisAngle([Infinity, 0, 0], 1), RangeError, AX],
    ['axis NaN, angle 0', () => Rotation.fromAxisAngle([0, NaN, 0], 0), RangeError, AX],
    ['angle NaN', () => Rotation.fromAxisAngle([1, 0, 0], NaN), RangeError, AN],
    ['angle Infinity', () => Rotation.fromAxisAngle([1, 0, 0], Infinity), RangeError, AN],
    ['angle -Infinity', () => Rotation.fromAxisAngle([1, 0, 0], -Infinity, { degrees: true }), RangeError, AN],
    ['angle string', () => Rotation.fromAxisAngle([1, 0, 0], 'x'), TypeError, AN],
    ['angle numeric string', () => Rotation.fromAxisAngle([1, 0, 0], '1'), TypeError, AN],
    ['angle null', () => Rotation.fromAxisAngle([1, 0, 0], null), TypeError, AN],
    ['angle undefined', () => Rotation.fromAxisAngle([1, 0, 0]), TypeError, AN],
    ['angle array', () => Rotation.fromAxisAngle([1, 0, 0], [1]), TypeError, AN],
    ['angle object', () => Rotation.fromAxisAngle([1, 0, 0], {}), TypeError, AN],
    ['angle boolean', () => Rotation.fromAxisAngle([1, 0, 0], true), TypeError, AN],
    ['angle bigint', () => Rotation.fromAxisAngle([1, 0, 0], 1n), TypeError, AN],
  ]);
});

test('fromRotationVector: bad v', () => {
  const V = /\bv\b/;
  runCases([
    ['2 numbers', () => Rotation.fromRotationVector([1, 2]), TypeError, V],
    ['4 numbers', () => Rotation.fromRotationVector([1, 2, 3, 4]), TypeError, V],
    ['null', () => Rotation.fromRotationVector(null), TypeError, V],
    ['undefined', () => Rotation.fromRotationVector(), TypeError, V],
    ['a number', () => Rotation.fromRotationVector(1), TypeError, V],
    ['a string element', () => Rotation.fromRotationVector(['a', 0, 0]), TypeError, V],
    ['NaN', () => Rotation.fromRotationVector([NaN, 0, 0]), RangeError, V],
    ['Infinity', () => Rotation.fromRotationVector([0, 0, Infinity]), RangeError, V],
    ['-Infinity, degrees', () => Rotation.fromRotationVector([0, -Infinity, 0], { degrees: true }), RangeError, V],
  ]);
});

test('apply: bad v', () => {
  const V = /\bv\b/;
  const r = r0();
  runCases([
    ['2 numbers', () => r.apply([1, 2]), TypeError, V],
    ['4 numbers', () => r.apply([1, 2, 3, 4]), TypeError, V],
    ['null', () => r.apply(null), TypeError, V],
    ['undefined', () => r.apply(), TypeError, V],
    ['a string', () => r.apply('abc'), TypeError, V],
    ['a string element', () => r.apply([0, 'b', 0]), TypeError, V],
    ['NaN', () => r.apply([NaN, 0, 0]), RangeError, V],
    ['Infinity', () => r.apply([0, Infinity, 0]), RangeError, V],
  ]);
});

test('a non-Rotation passed as other -> TypeError naming other', () => {
  const O = /other/;
  const r = r0();
  const notRotations = [
    ['{}', {}], ['null', null], ['undefined', undefined], ['5', 5], ["'r'", 'r'],
    ['[0,0,0,1]', [0, 0, 0, 1]], ['a Quaternion', new Quaternion(0, 0, 0, 1)],
    ['an object with __wbg_ptr', { __wbg_ptr: 8 }],
    ['Object.create(Rotation.prototype)', Object.create(Rotation.prototype)],
    ['a freed Rotation', (() => { const f = Rotation.identity(); f.free(); return f; })()],
  ];
  runCases(notRotations.flatMap(([name, o]) => [
    [`multiply(${name})`, () => r.multiply(o), TypeError, O],
    [`angleTo(${name})`, () => r.angleTo(o), TypeError, O],
    [`slerp(${name}, 0.5)`, () => r.slerp(o, 0.5), TypeError, O],
    [`equals(${name})`, () => r.equals(o), TypeError, O],
  ]));
});

test('slerp: bad t; equals: bad tol', () => {
  const r = r0(), s = Rotation.identity();
  runCases([
    ['t NaN', () => r.slerp(s, NaN), RangeError, /\bt\b/],
    ['t Infinity', () => r.slerp(s, Infinity), RangeError, /\bt\b/],
    ['t -Infinity', () => r.slerp(s, -Infinity), RangeError, /\bt\b/],
    ['t string', () => r.slerp(s, 'a'), TypeError, /\bt\b/],
    ['t undefined', () => r.slerp(s), TypeError, /\bt\b/],
    ['t null', () => r.slerp(s, null), TypeError, /\bt\b/],
    ['tol NaN', () => r.equals(s, NaN), RangeError, /tol/],
    ['tol string', () => r.equals(s, 'x'), TypeError, /tol/],
  ]);
});

test('Quaternion: bad constructor arguments name the component', () => {
  runCases([
    ["x 'a'", () => new Quaternion('a', 0, 0, 1), TypeError, /\bx\b/],
    ["y '1'", () => new Quaternion(0, '1', 0, 1), TypeError, /\by\b/],
    ['z null', () => new Quaternion(0, 0, null, 1), TypeError, /\bz\b/],
    ['w missing', () => new Quaternion(1, 2, 3), TypeError, /\bw\b/],
    ['x NaN', () => new Quaternion(NaN, 0, 0, 1), RangeError, /\bx\b/],
    ['w Infinity', () => new Quaternion(0, 0, 0, Infinity), RangeError, /\bw\b/],
    ['y -Infinity', () => new Quaternion(0, -Infinity, 0, 1), RangeError, /\by\b/],
  ]);
});

test('Quaternion: fromArray, operands, scale, and zero where it has no answer', () => {
  const p = new Quaternion(1, 2, 3, 4);
  const zero = new Quaternion(0, 0, 0, 0);
  const O = /\bo\b|other/;
  runCases([
    ['fromArray [1,2,3]', () => Quaternion.fromArray([1, 2, 3]), TypeError, null],
    ['fromArray null', () => Quaternion.fromArray(null), TypeError, null],
    ['fromArray string element', () => Quaternion.fromArray([1, 2, 'x', 4]), TypeError, null],
    ['fromArray NaN', () => Quaternion.fromArray([1, 2, NaN, 4]), RangeError, null],
    ['add({})', () => p.add({}), TypeError, O],
    ['sub(null)', () => p.sub(null), TypeError, O],
    ['mul([1,2,3,4])', () => p.mul([1, 2, 3, 4]), TypeError, O],
    ['mul(a Rotation)', () => p.mul(Rotation.identity()), TypeError, O],
    ['dot(undefined)', () => p.dot(), TypeError, O],
    ['scale(NaN)', () => p.scale(NaN), RangeError, /\bs\b/],
    ['scale(Infinity)', () => p.scale(Infinity), RangeError, /\bs\b/],
    ["scale('2')", () => p.scale('2'), TypeError, /\bs\b/],
    ['scale()', () => p.scale(), TypeError, /\bs\b/],
    ['zero.inverse()', () => zero.inverse(), RangeError, null],
    ['zero.normalize()', () => zero.normalize(), RangeError, null],
    ['zero.toRotation()', () => zero.toRotation(), RangeError, null],
    ['zero.log()', () => zero.log(), RangeError, null],
  ]);
});

test('directx: bad arguments name the parameter', () => {
  runCases([
    ['quaternionMultiply q1 of 3', () => directx.quaternionMultiply([1, 2, 3], [0, 0, 0, 1]), TypeError, /q1/],
    ['quaternionMultiply q2 null', () => directx.quaternionMultiply([0, 0, 0, 1], null), TypeError, /q2/],
    ['quaternionMultiply q2 NaN', () => directx.quaternionMultiply([0, 0, 0, 1], [NaN, 0, 0, 1]), RangeError, /q2/],
    ['quaternionRotationMatrix 10 numbers', () => directx.quaternionRotationMatrix(new Array(10).fill(0)), TypeError, /\bm\b/],
    ['quaternionRotationMatrix NaN', () => directx.quaternionRotationMatrix([NaN, 0, 0, 0, 1, 0, 0, 0, 1]), RangeError, /\bm\b/],
    ['matrixRotationQuaternion q of 3', () => directx.matrixRotationQuaternion([1, 2, 3]), TypeError, /\bq\b/],
    ['matrixRotationQuaternion zero q', () => directx.matrixRotationQuaternion([0, 0, 0, 0]), RangeError, /\bq\b/],
    ['quaternionToAxisAngle q of 2', () => directx.quaternionToAxisAngle([1, 2]), TypeError, /\bq\b/],
    ['quaternionToAxisAngle zero q', () => directx.quaternionToAxisAngle([0, 0, 0, 0]), RangeError, /\bq\b/],
    ["quaternionRotationRollPitchYaw pitch 'a'", () => directx.quaternionRotationRollPitchYaw('a', 0, 0), TypeError, /pitch/],
    ['quaternionRotationRollPitchYaw yaw NaN', () => directx.quaternionRotationRollPitchYaw(0, NaN, 0), RangeError, /yaw/],
    ['quaternionRotationRollPitchYaw roll Infinity', () => directx.quaternionRotationRollPitchYaw(0, 0, Infinity), RangeError, /roll/],
    ['matrixRotationRollPitchYaw pitch NaN', () => directx.matrixRotationRollPitchYaw(NaN, 0, 0), RangeError, /pitch/],
    ['matrixRotationRollPitchYaw roll missing', () => directx.matrixRotationRollPitchYaw(0, 0), TypeError, /roll/],
    ['matrixRotationAxis zero axis', () => directx.matrixRotationAxis([0, 0, 0], 1), RangeError, /axis/],
    ['matrixRotationAxis axis of 2', () => directx.matrixRotationAxis([1, 0], 1), TypeError, /axis/],
    ['matrixRotationAxis angle NaN', () => directx.matrixRotationAxis([1, 0, 0], NaN), RangeError, /angle/],
    ['matrixRotationX NaN', () => directx.matrixRotationX(NaN), RangeError, /angle/],
    ["matrixRotationY 'a'", () => directx.matrixRotationY('a'), TypeError, /angle/],
    ['matrixRotationZ undefined', () => directx.matrixRotationZ(), TypeError, /angle/],
  ]);
});

test('analyzeMatrix: bad m', () => {
  const M = /\bm\b/;
  runCases([
    ['8 numbers', () => analyzeMatrix([1, 0, 0, 0, 1, 0, 0, 0]), TypeError, M],
    ['null', () => analyzeMatrix(null), TypeError, M],
    ['2 rows', () => analyzeMatrix([[1, 0, 0], [0, 1, 0]]), TypeError, M],
    ['string entry', () => analyzeMatrix([1, 0, 0, 0, 1, 0, 0, 0, 'a']), TypeError, M],
    ['NaN entry', () => analyzeMatrix([1, 0, 0, 0, NaN, 0, 0, 0, 1]), RangeError, M],
    ['Infinity entry', () => analyzeMatrix([[1, 0, 0], [0, 1, 0], [0, 0, Infinity]]), RangeError, M],
  ]);
});

test('error messages say what was wrong, not only which parameter', () => {
  const msg = (fn) => { try { fn(); } catch (e) { return String(e.message); } return ''; };
  assert.match(msg(() => Rotation.fromQuaternion([1, 2, 3])), /4|four/i, 'q length: mentions 4');
  assert.match(msg(() => Rotation.fromEuler('XyZ', [0, 0, 0])), /XyZ|mixed|case/i, 'names the bad sequence or the mixed case');
  // The first reason that applies: a wrong character (they were 'mixed case', or for 'ZYé', 2 + 2
  // bytes, not 3 letters), shown escaped where it is a control character.
  for (const seq of ['ZY1', 'Z Y', 'ZYé', 'ＸYZ']) assert.match(msg(() => Rotation.fromEuler(seq, [0, 0, 0])), /\(letters must be x, y or z\)/, seq);
  assert.match(msg(() => Rotation.fromEuler('ZY\0', [0, 0, 0])), /^seq: 'ZY\\u0000' is not an Euler sequence \(letters must be x, y or z\)/);
  // Nor what shows as nothing or turns the text around it (C1 controls, DEL, bidi overrides, zero widths).
  for (const c of ['\u0085', '\u007f', '\u202e', '\u200b', '\ufeff']) {
    assert.ok(msg(() => Rotation.fromEuler(`ZY${c}`, [0, 0, 0])).startsWith(`seq: 'ZY\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}' is not`), c);
  }
  assert.ok(msg(() => Rotation.fromEuler('a"b', [0, 0, 0])).startsWith(`seq: 'a"b' is not`), 'a quote as it is');
  assert.match(msg(() => Rotation.fromMatrix(diag(-1, 1, 1))), /det|reflection/i, 'says reflection / determinant');
  assert.match(msg(() => Rotation.fromAxisAngle([0, 0, 0], 1)), /zero/i, 'says the axis is zero');
});

test('after many errors the module still works (no leak, no poisoned state)', () => {
  for (let i = 0; i < 2000; i++) {
    try { Rotation.fromQuaternion([0, 0, 0, 0]); } catch { /* expected */ }
    try { Rotation.fromEuler('XyZ', [0, 0, 0]); } catch { /* expected */ }
    try { Rotation.fromMatrix(diag(-1, 1, 1)); } catch { /* expected */ }
    try { r0().multiply({}); } catch { /* expected */ }
    try { new Quaternion(NaN, 0, 0, 0); } catch { /* expected */ }
  }
  assertStillWorks('after 10000 errors');
});

test('an error about one option names that option in param, as its message does', () => {
  const q = new Float64Array([0, 0, 0, 1]);
  const cases = [
    [() => r0().toEuler('ZYX', { degrees: 1 }), 'opts.degrees'],
    [() => Rotation.fromQuaternion([0, 0, 0, 1], { scalarFirst: 'yes' }), 'opts.scalarFirst'],
    [() => convert(q, { from: 'quaternion', to: 'matrix', out: new Float32Array(9) }), 'opts.out'],
    [() => convert(q, { from: 'quaternion', to: 'matrix', invalid: 'NaN' }), 'opts.invalid'],
    [() => convert(q, { from: 'Quaternion', to: 'matrix' }), 'opts.from'],
    [() => convert(q, { from: 'quaternion' }), 'opts.to'],
    [() => convert(q, { from: 'quaternion', to: 'matrix', gimbalLock: new Uint8Array(1) }), 'opts.gimbalLock'],
    [() => Rotation.random({ seed: '1' }), 'opts.seed'],
    [() => Rotation.random({ seed: -1 }), 'opts.seed'],
    // An unknown key is the options object's fault: it names opts.
    [() => r0().toEuler('ZYX', { degree: true }), 'opts'],
  ];
  for (const [f, param] of cases) assert.throws(f, (e) => (e instanceof TypeError || e instanceof RangeError) && e.param === param && e.message.startsWith(param), String(f));
});

test('refusals of a method name its operation (as mul and exp do) or this, never a parameter it does not have', () => {
  for (const q of [new Quaternion(1e-310, 0, 0, 0), new Quaternion(0, 0, 0, 0)]) {
    assert.throws(() => q.inverse(), (e) => e instanceof RangeError && e.param === 'inverse' && /^inverse: /.test(e.message), String(q));
  }
  const zero = new Quaternion(0, 0, 0, 0);
  for (const op of ['normalize', 'log', 'toRotation']) {
    assert.throws(() => zero[op](), (e) => e instanceof RangeError && e.param === op && e.message.startsWith(`${op}: is zero`), op);
  }
  assert.throws(() => directx.quaternionMultiply([1e200, 0, 0, 0], [1e200, 0, 0, 0]),
    (e) => e instanceof RangeError && e.param === 'quaternionMultiply' && /^quaternionMultiply: the result does not fit/.test(e.message));
  assert.throws(() => new rotkit.Batch(0, { from: 'quaternion', to: 'matrix' }).runOne(), (e) => e instanceof RangeError && e.param === 'this' && e.kind === 'emptyBatch');
});

test('a refused item of a batch of several inputs names the input that holds it, with the item', () => {
  const { applyRotations, composeRotations } = rotkit;
  const F = (...v) => new Float64Array(v);
  const cases = [
    [() => applyRotations(F(0, 0, 0, 1, 0, 0, 0, 0), F(1, 0, 0, 1, 0, 0)), 'quaternions', 1, 'quaternions item 1: q: is zero'],
    [() => applyRotations(F(0, 0, 0, 1), F(1, 0, 0, NaN, 0, 0)), 'vectors', 1, 'vectors item 1: v: every component must be finite'],
    [() => composeRotations(F(0, 0, 0, 1, 0, 0, 0, 0), F(0, 0, 0, 1, 0, 0, 0, 1)), 'a', 1, 'a item 1: q: is zero'],
    [() => composeRotations(F(0, 0, 0, 1), F(0, 0, 0, 1, NaN, 0, 0, 1)), 'b', 1, 'b item 1: q: every component must be finite'],
  ];
  for (const [call, param, item, start] of cases) {
    assert.throws(call, (e) => e instanceof RangeError && e.param === param && e.item === item && e.message.startsWith(start), start);
  }
});

test('freed objects: using one throws a JS error (not a RuntimeError); others keep working', () => {
  const a = Rotation.fromQuaternion(qx(0.3));
  const b = Rotation.fromQuaternion(qy(0.3));
  a.free();
  for (const [label, fn] of [
    ['method on freed', () => a.toQuaternion()],
    ['freed as other', () => b.multiply(a)],
  ]) {
    let err;
    try { fn(); } catch (e) { err = e; }
    assert.ok(err instanceof Error, `${label}: should throw`);
    assert.ok(!(err instanceof WebAssembly.RuntimeError), `${label}: RuntimeError ${err && err.message}`);
    assertStillWorks(label);
  }
  // double free is harmless
  let err;
  try { a.free(); } catch (e) { err = e; }
  assert.ok(!(err instanceof WebAssembly.RuntimeError), 'double free: RuntimeError');
  assertStillWorks('double free');
  assert.ok(rotErr(Array.from(b.toQuaternion()), qy(0.3)) <= 4.5e-16);
});

// ------------------------------------------------------------------------
// Fuzz: every entry point, every argument position, odd values. Each call
// either succeeds with no NaN anywhere in the result, or throws a TypeError
// or RangeError. Nothing else (no RuntimeError, no plain Error).

const ODD = [
  undefined, null, NaN, Infinity, -Infinity, 0, -0, 1, -1, 1e308, -1e308, 5e-324, 2 ** 53,
  '', '1', 'abc', 'XYZ', 'xyz', 'ZXZ', true, false, 10n, Symbol('s'), () => 1,
  [], [1], [1, 2], [1, 2, 3], [1, 2, 3, 4], [0, 0, 0, 0], [NaN, 0, 0], [1, 2, 3, 4, 5],
  new Array(9).fill(0), [1, 0, 0, 0, 1, 0, 0, 0, 1], [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 2, 3]],
  new Array(16).fill(1), new Float64Array(3), new Float32Array([1, 2, 3, 4]), new Int8Array(9),
  {}, { length: 3 }, { length: 4, 0: 1, 1: 0, 2: 0, 3: 0 }, { length: -1 }, { degrees: true },
  { scalarFirst: 1 }, { orthonormalize: 'yes' }, new Date(0), /re/,
];

function checkResult(x, label, depth = 0) {
  if (depth > 3) return;
  if (typeof x === 'number') {
    assert.ok(!Number.isNaN(x), `${label}: silent NaN in the result`);
  } else if (x instanceof Rotation) {
    checkResult(x.toQuaternion(), label, depth + 1);
  } else if (x instanceof Quaternion) {
    checkResult(x.toArray(), label, depth + 1);
  } else if (Array.isArray(x) || ArrayBuffer.isView(x)) {
    for (const v of x) checkResult(v, label, depth + 1);
  } else if (x && typeof x === 'object') {
    for (const v of Object.values(x)) checkResult(v, label, depth + 1);
  }
}

function fuzz(name, fn, baseline, check = checkResult) {
  for (let pos = 0; pos < baseline.length; pos++) {
    for (const odd of ODD) {
      const args = baseline.slice();
      args[pos] = odd;
      const label = `${name} with arg ${pos} = ${typeof odd === 'symbol' ? 'Symbol' : typeof odd === 'bigint' ? `${odd}n` : (() => { try { return JSON.stringify(odd) ?? String(odd); } catch { return String(odd); } })()}`;
      let result, err;
      try { result = fn(...args); } catch (e) { err = e; }
      if (err !== undefined) {
        assert.ok(!(err instanceof WebAssembly.RuntimeError), `${label}: WebAssembly.RuntimeError: ${err.message}`);
        assert.ok(err instanceof TypeError || err instanceof RangeError,
          `${label}: threw ${err && err.constructor && err.constructor.name}: ${err && err.message}`);
      } else {
        check(result, label);
      }
    }
  }
  assertStillWorks(name);
}

test('fuzz: Rotation static constructors', () => {
  fuzz('fromQuaternion', (a, b) => Rotation.fromQuaternion(a, b), [[0, 0, 0, 1], {}]);
  fuzz('fromEuler', (a, b, c) => Rotation.fromEuler(a, b, c), ['ZYX', [0.1, 0.2, 0.3], {}]);
  fuzz('fromMatrix', (a, b) => Rotation.fromMatrix(a, b), [I9, {}]);
  fuzz('fromAxisAngle', (a, b, c) => Rotation.fromAxisAngle(a, b, c), [[0, 0, 1], 0.5, {}]);
  fuzz('fromRotationVector', (a, b) => Rotation.fromRotationVector(a, b), [[0, 0, 1], {}]);
  // analyzeMatrix's distance is NaN by contract when det ≤ 0
  fuzz('analyzeMatrix', (a) => analyzeMatrix(a), [I9], (res, label) => {
    assert.ok(!Number.isNaN(res.determinant) && !Number.isNaN(res.orthonormalityError), `${label}: NaN`);
    if (res.determinant > 0) assert.ok(!Number.isNaN(res.distance), `${label}: NaN distance with det > 0`);
  });
});

test('fuzz: Rotation methods', () => {
  const r = Rotation.fromQuaternion(qx(1.2)), s = Rotation.fromQuaternion(qz(-0.4));
  fuzz('toQuaternion', (a) => r.toQuaternion(a), [{}]);
  fuzz('toEuler', (a, b) => r.toEuler(a, b), ['ZYX', {}]);
  fuzz('toAxisAngle', (a) => r.toAxisAngle(a), [{}]);
  fuzz('toRotationVector', (a) => r.toRotationVector(a), [{}]);
  fuzz('multiply', (a) => r.multiply(a), [s]);
  fuzz('apply', (a) => r.apply(a), [[1, 2, 3]]);
  fuzz('angleTo', (a) => r.angleTo(a), [s]);
  fuzz('slerp', (a, b) => r.slerp(a, b), [s, 0.5]);
  fuzz('equals', (a, b) => r.equals(a, b), [s, 1e-9]);
  // the receiver itself is still intact
  assert.ok(rotErr(Array.from(r.toQuaternion()), qx(1.2)) <= 4.5e-16);
});

test('fuzz: Quaternion', () => {
  const p = new Quaternion(1, 2, 3, 4), o = new Quaternion(-1, 0.5, 2, 1);
  fuzz('new Quaternion', (a, b, c, d) => new Quaternion(a, b, c, d), [1, 2, 3, 4]);
  fuzz('Quaternion.fromArray', (a, b) => Quaternion.fromArray(a, b), [[1, 2, 3, 4], {}]);
  fuzz('add', (a) => p.add(a), [o]);
  fuzz('sub', (a) => p.sub(a), [o]);
  fuzz('mul', (a) => p.mul(a), [o]);
  fuzz('dot', (a) => p.dot(a), [o]);
  fuzz('scale', (a) => p.scale(a), [2]);
  fuzz('toArray', (a) => p.toArray(a), [{}]);
});

test('fuzz: directx', () => {
  fuzz('quaternionMultiply', (a, b) => directx.quaternionMultiply(a, b), [[0, 0, 0, 1], [1, 0, 0, 0]]);
  fuzz('quaternionRotationMatrix', (a) => directx.quaternionRotationMatrix(a), [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]);
  fuzz('matrixRotationQuaternion', (a) => directx.matrixRotationQuaternion(a), [[0, 0, 0, 1]]);
  fuzz('quaternionRotationRollPitchYaw', (a, b, c) => directx.quaternionRotationRollPitchYaw(a, b, c), [0.1, 0.2, 0.3]);
  fuzz('quaternionToAxisAngle', (a) => directx.quaternionToAxisAngle(a), [[0, 0, 0, 1]]);
  fuzz('matrixRotationRollPitchYaw', (a, b, c) => directx.matrixRotationRollPitchYaw(a, b, c), [0.1, 0.2, 0.3]);
  fuzz('matrixRotationAxis', (a, b) => directx.matrixRotationAxis(a, b), [[0, 1, 0], 0.3]);
  fuzz('matrixRotationX', (a) => directx.matrixRotationX(a), [0.3]);
  fuzz('matrixRotationY', (a) => directx.matrixRotationY(a), [0.3]);
  fuzz('matrixRotationZ', (a) => directx.matrixRotationZ(a), [0.3]);
});

test('valid but extreme inputs give finite results', () => {
  const finite = (arr, label) => { for (const v of arr) assert.ok(Number.isFinite(v), `${label}: ${Array.from(arr)}`); };
  finite(Rotation.fromEuler('XYZ', [1e300, -1e300, 1e308]).toQuaternion(), 'huge Euler angles');
  finite(Rotation.fromEuler('XYZ', [1.7e308, 0, 0], { degrees: true }).toQuaternion(), 'huge degrees');
  finite(Rotation.fromAxisAngle([1e-300, 1e-300, 0], 1e300).toQuaternion(), 'tiny axis, huge angle');
  finite(Rotation.fromAxisAngle([1e300, 1e300, 1e300], 1).toQuaternion(), 'huge axis');
  finite(Rotation.fromRotationVector([1e300, 1e300, 1e300]).toQuaternion(), 'huge rotation vector');
  finite(Rotation.fromRotationVector([5e-324, 0, 0]).toQuaternion(), 'subnormal rotation vector');
  finite(Rotation.identity().apply([1e308, 1e308, 1e308]), 'huge vector, identity');
  finite(directx.matrixRotationAxis([1e-300, 0, 0], 1), 'tiny DirectX axis');
  finite(directx.quaternionRotationRollPitchYaw(1e300, 1e300, 1e300), 'huge roll-pitch-yaw');
});
