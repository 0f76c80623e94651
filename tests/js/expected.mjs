// What the README's and the declarations' examples say they give, checked
// against what they do (tests/js/readme.test.mjs, tests/js/examples.test.mjs),
// and the declarations' @examples themselves (also type-checked by
// tests/js/declarations.test.mjs). One rule for both, so that a value
// written the same way means the same in either: each number to the
// decimals it is written with.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

/** Leaves of a value in its own order (an object's keys as written): numbers, booleans, strings. */
export function leaves(value, path = '') {
  if (ArrayBuffer.isView(value)) value = Array.from(value);
  if (Array.isArray(value)) return value.flatMap((v, i) => leaves(v, `${path}[${i}]`));
  if (value !== null && typeof value === 'object') {
    return Object.keys(value).flatMap((k) => leaves(value[k], `${path}.${k}`));
  }
  return [{ path, value }];
}

/** The typed arrays in a value, by path: where the expectation writes `new Float64Array(…)`, the result must be one. */
function typedArrays(value, path = '', found = []) {
  if (ArrayBuffer.isView(value)) found.push({ path, kind: value.constructor.name });
  else if (Array.isArray(value)) value.forEach((v, i) => typedArrays(v, `${path}[${i}]`, found));
  else if (value !== null && typeof value === 'object') for (const k of Object.keys(value).sort()) typedArrays(value[k], `${path}.${k}`, found);
  return found;
}

/** What sits at `path` (as `leaves` writes paths) in `value`. */
function at(value, path) {
  for (const [, key, index] of path.matchAll(/\.(\w+)|\[(\d+)\]/g)) value = value?.[key ?? Number(index)];
  return value;
}

/**
 * The tolerance of each number literal in `text`, in written order: half a
 * unit of its last written decimal (`0.7071`: 5e-5; `1e-12`: 5e-13,
 * relative to its exponent), with 1e-12 more on a fixed-point number for its
 * decimal rounding; a whole number written without decimals (`90`, `0`) is
 * what it says to 1e-9 of its size (it was ±0.5, which took
 * [0.4, -0.3, 0.2, 0.6] for [0, 0, 0, 1]).
 */
export function tolerances(text) {
  return [...text.matchAll(/-?\d+(?:\.(\d+))?(?:e([-+]?\d+))?/g)].map((m) => {
    if (m[1] === undefined && m[2] === undefined) return 1e-9 * Math.max(1, Math.abs(Number(m[0])));
    const places = m[1] ? m[1].length : 0;
    return m[2] === undefined ? 0.5 * 10 ** -places + 1e-12 : 0.5 * 10 ** (Number(m[2]) - places) * (1 + 1e-9);
  });
}

/**
 * Asserts that `actual` is the value `expectedText` writes (a JavaScript
 * expression: numbers, strings, booleans, NaN, arrays, objects,
 * `new Float64Array([…])`), each number to the decimals written.
 */
export function checkExpected(actual, expectedText, where) {
  const expected = (0, eval)(`(${expectedText})`);
  // The expectation's leaves in written order, which is the order of the
  // tolerances; the result's looked up by path (its keys may come in
  // another order: sorting both gave `angle` the tolerance of `axis[0]`).
  const want = leaves(expected);
  const sortedPaths = (ls) => ls.map((l) => l.path).sort();
  assert.deepEqual(sortedPaths(leaves(actual)), sortedPaths(want), `${where}: shape of ${expectedText}`);
  const got = want.map((l) => ({ value: at(actual, l.path) }));
  for (const { path, kind } of typedArrays(expected)) {
    assert.equal(at(actual, path)?.constructor?.name, kind, `${where}: ${path || 'the result'} is a ${kind}`);
  }
  // Numbers only: strings, keys, NaN and `new Float64Array` hold none.
  const numbersOnly = expectedText.replace(/'(?:[^'\\]|\\.)*'|"(?:[^"\\]|\\.)*"/g, "''").replace(/[a-zA-Z_]\w*(?=\s*:)|NaN|Float(32|64)Array|U?Int(8|16|32)Array/g, '');
  const tol = tolerances(numbersOnly);
  let n = 0;
  for (const [i, w] of want.entries()) {
    const g = got[i].value;
    if (typeof w.value === 'number' && Number.isNaN(w.value)) {
      assert.ok(Number.isNaN(g), `${where}: ${w.path} is ${g}, expected NaN`);
    } else if (typeof w.value === 'number') {
      const t = tol[n++];
      assert.ok(typeof g === 'number' && Math.abs(g - w.value) <= t, `${where}: ${w.path || 'the result'} is ${g}, expected ${w.value} (±${t})`);
    } else {
      assert.equal(g, w.value, `${where}: ${w.path || 'the result'}`);
    }
  }
}

/**
 * The `@example`s of every declaration file under `dir` (recursively), in
 * file order: `{ file, index, code }`, `file` relative to `dir`, `code`
 * the example's lines without the comment's ` * `.
 */
export function declarationExamples(dir) {
  const files = readdirSync(dir, { recursive: true }).map(String).filter((f) => f.endsWith('.d.ts')).sort();
  const found = [];
  for (const file of files) {
    for (const [, comment] of readFileSync(join(dir, file), 'utf8').matchAll(/\/\*\*([\s\S]*?)\*\//g)) {
      let example = null;
      for (const line of [...comment.split('\n').map((l) => l.replace(/^\s*\* ?/, '')), '@end']) {
        if (line.startsWith('@')) {
          if (example !== null) found.push({ file, index: found.length + 1, code: example.join('\n').trim() });
          example = line.startsWith('@example') ? [line.slice('@example'.length)] : null;
        } else if (example !== null) {
          example.push(line);
        }
      }
    }
  }
  return found;
}
