// One source for every message: each refusal of the Rust core, triggered
// through the JavaScript API, must read exactly as the core's `Display`
// writes it (the strings below are the ones src/error.rs's test
// `every_error_has_a_message_and_every_id_is_unique` asserts for `Display`),
// and every message the façade throws must come from the core's template of
// its `kind` (src/error.rs MESSAGES, as src/wasm/tables.rs exports them).
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { thrown } from './reference.test.mjs';

const require = createRequire(import.meta.url);
const rotkit = require('../../pkg');
const raw = require('../../pkg/node/rotkit_raw.js');
const { Rotation, convert } = rotkit;

const SEQUENCE_TAIL =
  "use three of x, y, z with no two neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase for extrinsic (e.g. 'xyz')";

/** Every Error variant of the core (and both Length and NotRotation forms), with the text Rust's Display gives it. */
const CORE = [
  ['nonFinite', () => Rotation.fromQuaternion([NaN, 0, 0, 1]), 'q: every component must be finite (found NaN or ±Infinity)'],
  ['lengthMultiple', () => convert(new Float64Array(7), { from: 'quaternion', to: 'matrix' }), 'input: length 7 is not a multiple of 4, the numbers per item'],
  ['length', () => convert(new Float64Array(4), { from: 'quaternion', to: 'matrix', out: new Float64Array(3) }), 'opts.out: length must be 9, got 3'],
  ['overflow', () => Rotation.fromAxisAngle([0, 0, 1], Math.PI / 4).apply([Number.MAX_VALUE, Number.MAX_VALUE, 0]), 'v: the result does not fit in an f64 (it overflows)'],
  ['zeroNorm', () => Rotation.fromQuaternion([0, 0, 0, 0]), 'q: is zero (norm 0), which gives no direction and no rotation'],
  ['zeroAxis', () => Rotation.fromAxisAngle([0, 0, 0], 1), 'axis: the axis is zero but the angle is not; a rotation needs a direction'],
  ['invalidSequence', () => Rotation.fromEuler('ZYY', [0, 0, 0]), `seq: 'ZYY' is not an Euler sequence (two neighbouring axes are equal); ${SEQUENCE_TAIL}`],
  ['notRotationDeterminant', () => Rotation.fromMatrix([-1, 0, 0, 0, 1, 0, 0, 0, 1]),
    'm: not a rotation: its determinant is -1 (a rotation has +1; a value <= 0 means a reflection or a singular matrix, which no rotation can represent)'],
  ['notRotationOrthonormality', () => Rotation.fromMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1]),
    'm: not a rotation: ‖MᵀM − I‖ = 3 exceeds the tolerance 0.01; fromMatrix, convert and Batch take its nearest rotation with { orthonormalize: true }'],
];

test("every core refusal reads exactly as the core's Display writes it", () => {
  for (const [kind, f, text] of CORE) {
    const e = thrown(f);
    assert.ok(e instanceof RangeError, kind);
    assert.equal(e.kind, kind);
    assert.equal(e.message, text, kind);
  }
});

test('every message the façade throws is its kind\'s template from the core, filled in', () => {
  const { messages } = JSON.parse(raw.tables());
  const templates = new Map(messages.map(([id, cls, template]) => [id, [cls, template]]));
  const cases = [
    ...CORE.map(([, f]) => f),
    () => Rotation.fromQuaternion('q'),
    () => Rotation.fromQuaternion([0, 1]),
    () => Rotation.fromQuaternion([0, 0, 0, '1']),
    () => Rotation.fromEuler('ZYX', [0, 0, 0], { degree: true }),
    () => Rotation.fromEuler('ZYX', [0, 0, 0], { zzzz: true }),
    () => Rotation.fromEuler('ZYX', [0, 0, 0], { degrees: 1 }),
    () => Rotation.fromEuler('ZYX', [0, 0, 0], new Map()),
    () => convert(new Float64Array(4), { from: 'quat', to: 'matrix' }),
    () => convert(new Float64Array(4), { to: 'matrix' }),
    () => convert(new Float64Array(4), { from: 'quaternion', to: 'euler' }),
    () => convert(new Float64Array(4), { from: 'quaternion', to: 'matrix', seq: 'ZYX' }),
    () => convert([0, 0, 0, 1], { from: 'quaternion', to: 'matrix' }),
    () => Rotation.identity().multiply({}),
    () => Rotation.identity().toMatrix(new Int32Array(9)),
    () => Rotation.identity().toMatrix(Object.freeze([0, 0, 0, 0, 0, 0, 0, 0, 0])),
    () => Rotation.identity().equals(Rotation.identity(), -1),
    () => {
      const buf = new ArrayBuffer(80);
      return convert(new Float64Array(4), { from: 'quaternion', to: 'euler', seq: 'ZYX', out: new Float64Array(buf, 0, 3), gimbalLock: new Uint8Array(buf, 8, 1) });
    },
    () => new rotkit.Batch(-1, { from: 'quaternion', to: 'matrix' }),
    () => new Rotation(),
    () => {
      // A page's setter for a name of the report takes its value.
      Object.defineProperty(Object.prototype, 'determinant', { set() {}, configurable: true }); // eslint-disable-line no-extend-native
      try {
        return rotkit.analyzeMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1]);
      } finally {
        delete Object.prototype.determinant;
      }
    },
  ];
  const escape = (s) => s.replace(/[.*+?^$()|[\]\\]/g, '\\$&');
  for (const f of cases) {
    const e = thrown(f);
    assert.ok(templates.has(e.kind), `${f}: kind ${e.kind} is a core message id`);
    const [cls, template] = templates.get(e.kind);
    // The template with each {field} as "anything": the message must match it.
    const pattern = new RegExp(`^${template.split(/\{[A-Za-z0-9]+\}/).map(escape).join('[\\s\\S]*')}$`);
    assert.equal(e.constructor.name, cls, `${f}: class`);
    assert.match(e.message, pattern, `${f}`);
  }
});

test('a value that four digits would show as its bound is shown in full, as the core shows it', () => {
  // ‖MᵀM − I‖ of diag(s, 1, 1) is s² − 1, here just past the tolerance 0.01.
  const e = thrown(() => Rotation.fromMatrix([Math.sqrt(1.0100001), 0, 0, 0, 1, 0, 0, 0, 1]));
  const shown = /= (\S+) exceeds the tolerance 0\.01;/.exec(e.message)?.[1];
  assert.ok(shown !== undefined && shown !== '0.01', e.message);
  assert.ok(Number(shown) > 0.01 && Number(shown) < 0.0100002, e.message);
  // Far from the bound, four digits.
  assert.match(thrown(() => Rotation.fromMatrix([2, 0, 0, 0, 1, 0, 0, 0, 1])).message, /= 3 exceeds the tolerance 0\.01;/);
});

test("the declarations' ErrorKind is the union of the core's message ids, in each entry's build", () => {
  const declared = (dir) => {
    const m = readFileSync(new URL(`../../pkg/${dir}/rotkit_raw.d.ts`, import.meta.url), 'utf8').match(/export type ErrorKind =([^;]*);/);
    assert.ok(m, `${dir}: no ErrorKind`);
    return [...m[1].matchAll(/'([^']*)'/g)].map((k) => k[1]);
  };
  for (const entry of ['', '/toolkit']) {
    const ids = JSON.parse(require(`../../pkg/node${entry}/rotkit_raw.js`).tables()).messages.map(([id]) => id);
    assert.deepEqual(declared(`node${entry}`), ids, `node${entry}`);
    assert.deepEqual(declared(`web${entry}`), ids, `web${entry}`);
    assert.equal(ids.includes('setSize'), entry !== '', `the toolkit's kinds only in its build (${entry || 'rotkit'})`);
  }
});
