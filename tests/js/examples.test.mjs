// Every @example of the declarations runs, in Node against the built
// package, for each entry whose declarations show it (rotkit's own in both
// entries, the toolkit's in rotkit/toolkit), and gives what it says.
//
// The convention: a line `expression // → value` states a result, checked
// as the README's are (tests/js/expected.mjs: `value` is a literal, each
// number to the decimals it is written with, `new Float64Array([…])` for a
// typed array); `// → throws RangeError: words … more words` states an
// error, its class and the pieces of its message in order. Words after a
// second ` // ` on the line are a remark. Every example states at least
// one result, and is self-contained: it uses only the entry's exports
// (each in scope by its name, as `import { … } from 'rotkit'` gives them)
// and what it defines. An example that throws elsewhere, or a result
// written as a bare comment (`// true`, `// ≈ [0, 1, 0]`), fails. The
// examples are what users paste into .ts files (declarations.test.mjs
// type-checks them): their types are stripped by tsc before they run.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import { checkExpected, declarationExamples } from './expected.mjs';

const require = createRequire(import.meta.url);
const pkg = (f) => fileURLToPath(new URL(`../../pkg/${f}`, import.meta.url));
const AsyncFunction = (async () => {}).constructor;

const entries = [
  // rotkit's own declarations sit in node/ beside the toolkit's directory.
  { name: 'rotkit', module: require('../../pkg'), examples: declarationExamples(pkg('node/')).filter((e) => !e.file.startsWith('toolkit/')) },
  { name: 'rotkit/toolkit', module: require('../../pkg/toolkit'), examples: declarationExamples(pkg('node/toolkit/')) },
];

const ARROW = '// → ';
// A comment that reads like a result but is not marked as one: a value
// (`// true`, `// [0, 1, 0]: …`, `// 4000`), not prose (`// 90° about z`).
const UNMARKED = /\/\/\s*(≈|π|\[|\{|true\b|false\b|'|"|(Float(32|64)|Uint8)Array|throws\b|-?\d[\d.e+-]*\s*(:|$))/;

/**
 * `code` with each result line made a check: `{ body, expectations }`,
 * the body calling `__check(k, thunk)` for expectation `k`.
 */
function compile(code, where) {
  const expectations = [];
  const body = code.split('\n').map((line, i) => {
    const at = line.indexOf(ARROW);
    if (at < 0) {
      assert.doesNotMatch(line, UNMARKED, `${where} line ${i + 1}: a result without '→', so unchecked: ${line}`);
      return line;
    }
    const expression = line.slice(0, at).trim().replace(/;$/, '');
    assert.ok(expression !== '', `${where} line ${i + 1}: a result with no expression before it`);
    const stated = line.slice(at + ARROW.length).split(' // ')[0].trim();
    const throws = /^throws (\w+)(?::\s*(.*))?$/.exec(stated);
    expectations.push({
      line: i + 1,
      text: stated,
      throws: throws ? { name: throws[1], pieces: (throws[2] ?? '').split('…').map((s) => s.trim()).filter(Boolean) } : null,
    });
    return `${line.slice(0, line.length - line.trimStart().length)}await __check(${expectations.length - 1}, async () => (${expression}));`;
  });
  return { body: body.join('\n'), expectations };
}

/** Runs example `code` with `mod`'s exports in scope; returns how many results it checked. */
async function run(mod, code, where) {
  const { body, expectations } = compile(code, where);
  assert.ok(expectations.length > 0, `${where}: states no result (\`expression ${ARROW}value\`)`);
  const names = Object.keys(mod).filter((k) => k !== 'default' && k !== '__esModule');
  let checked = 0;
  const check = async (k, thunk) => {
    const e = expectations[k];
    const at = `${where} line ${e.line}`;
    let value, error, threw = false;
    try {
      value = await thunk();
    } catch (err) {
      threw = true;
      error = err;
    }
    if (e.throws) {
      assert.ok(threw, `${at}: gives ${String(value)}, not ${e.text}`);
      assert.equal(error?.constructor?.name, e.throws.name, `${at}: ${error}`);
      let from = 0;
      for (const piece of e.throws.pieces) {
        const found = String(error.message).indexOf(piece, from);
        assert.ok(found >= 0, `${at}: the message ${JSON.stringify(error.message)} lacks ${JSON.stringify(piece)}`);
        from = found + piece.length;
      }
    } else {
      if (threw) throw new Error(`${at}: throws ${error?.name}: ${error?.message}, not ${e.text}`, { cause: error });
      checkExpected(value, e.text, at);
    }
    checked++;
  };
  const js = ts.transpileModule(body, { compilerOptions: { target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.ESNext } }).outputText;
  await new AsyncFunction(...names, '__check', js)(...names.map((n) => mod[n]), check);
  assert.equal(checked, expectations.length, `${where}: every stated result is reached`);
  return checked;
}

let examples = 0;
let results = 0;
for (const { name, module, examples: list } of entries) {
  for (const { file, index, code } of list) {
    const where = `${name}: ${file} example ${index}`;
    test(`${where}: ${code.split('\n')[0].slice(0, 80)}`, async () => {
      results += await run(module, code, where);
      examples++;
    });
  }
}

test('the declarations have examples, and every one ran', () => {
  const counts = entries.map((e) => e.examples.length);
  assert.ok(counts[0] >= 60 && counts[1] >= 135, `${counts} examples`);
  assert.equal(examples, counts[0] + counts[1]);
  assert.ok(results >= examples);
});

test('a wrong stated result, an unexpected throw and an unmarked result each fail', async () => {
  const mod = entries[0].module;
  await assert.rejects(run(mod, 'Rotation.identity().toQuaternion() // → [0, 0, 0, 2]', 'wrong'), /expected 2/);
  await assert.rejects(run(mod, 'Rotation.fromQuaternion([0, 0, 0, 0]).toQuaternion() // → [0, 0, 0, 1]', 'throws'), /throws RangeError/);
  await assert.rejects(run(mod, 'Rotation.identity().toQuaternion() // → throws RangeError', 'no throw'), /not throws/);
  await assert.rejects(run(mod, 'Rotation.fromQuaternion([0, 0, 0, 0]) // → throws TypeError', 'other class'), /RangeError/);
  await assert.rejects(run(mod, 'Rotation.identity().toQuaternion() // [0, 0, 0, 1]', 'unmarked'), /without '→'/);
  await assert.rejects(run(mod, 'const q = Rotation.identity().toQuaternion();', 'nothing stated'), /states no result/);
  await assert.rejects(run(mod, 'Rotation.identity().magnitude() // → 1e-12', 'e-notation'), /is 0, expected 1e-12/);
  assert.equal(await run(mod, 'Rotation.identity().magnitude() // → 0 // a remark', 'remark'), 1);
  // A whole number is what it says, not ±0.5; an object's numbers take their own written decimals,
  // whatever order the result's keys come in.
  await assert.rejects(run(mod, 'Rotation.fromQuaternion([0.4, -0.3, 0.2, 0.6]).toQuaternion() // → [0, 0, 0, 1]', 'whole numbers'), /expected 0 \(±1e-9\)/);
  await assert.rejects(run(mod, 'Rotation.fromAxisAngle([0, 0, 1], 1.28).toAxisAngle() // → { axis: [0, 0, 1], angle: 0.7853982 }', 'keys'), /angle is 1\.28, expected 0\.7853982/);
  await assert.rejects(run(mod, '({ angle: 1.28, axis: [0, 0, 1] }) // → { axis: [0, 0, 1], angle: 0.7853982 }', 'keys in another order'), /angle is 1\.28/);
});
