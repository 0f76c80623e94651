// The generated declarations (tsc from js/'s JSDoc, wasm-bindgen's
// from the Rust doc comments) name exactly what the built package exports
// at run time: every export, and every static and instance member of every
// class (Symbol.dispose included), for the Node and the web builds of both
// entries, rotkit and rotkit/toolkit. A class's `#private` brand is no
// member; tsc also declares its static private members, as
// `static "__#private@#name"` (microsoft/TypeScript#52127), which
// scripts/assemble-package.mjs removes, so they count as members here.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import ts from 'typescript';
import { declarationExamples } from './expected.mjs';

const require = createRequire(import.meta.url);
const pkg = (f) => fileURLToPath(new URL(`../../pkg/${f}`, import.meta.url));

/** A TypeScript program of one declaration file, as a strict consumer compiles it (`dom`: with the DOM library). */
function programOf(file, { dom = true } = {}) {
  return ts.createProgram([file], {
    strict: true,
    noEmit: true,
    target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    lib: ['lib.es2022.d.ts', ...(dom ? ['lib.dom.d.ts'] : []), 'lib.esnext.disposable.d.ts'],
    // Without the DOM, no @types either (@types/node declares a few web globals).
    ...(dom ? {} : { types: [] }),
  });
}

/** `diagnostics` as messages, each with its file and line. */
const messages = (diagnostics) =>
  diagnostics.map((d) => {
    const at = d.file ? `${d.file.fileName.replace(/^.*\/pkg\//, '')}:${d.file.getLineAndCharacterOfPosition(d.start ?? 0).line + 1}: ` : '';
    return at + ts.flattenDiagnosticMessageText(d.messageText, '\n').split('\n')[0];
  });

/** Exports and class members a declaration file declares. */
function declared(file) {
  const program = programOf(file);
  const checker = program.getTypeChecker();
  const diagnostics = ts.getPreEmitDiagnostics(program).map((d) => ts.flattenDiagnosticMessageText(d.messageText, '\n'));
  assert.deepEqual(diagnostics, [], `${file} type-checks`);
  const resolve = (e) => (e.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(e) : e);
  // Values only: the type-only exports (option interfaces, tuples) have no run-time side.
  const exports = checker
    .getExportsOfModule(checker.getSymbolAtLocation(program.getSourceFile(file)))
    .filter((e) => resolve(e).flags & ts.SymbolFlags.Value);
  const members = {};
  const named = (symbols) =>
    symbols.map((s) => (s.escapedName.startsWith('__@dispose') ? 'Symbol.dispose' : s.name)).filter((n) => !n.startsWith('__@') && n !== 'prototype' && n !== '#private').sort();
  for (const e of exports) {
    const s = resolve(e);
    if (!(s.flags & ts.SymbolFlags.Class)) continue;
    const statics = checker.getTypeOfSymbolAtLocation(s, s.valueDeclaration);
    const instance = checker.getDeclaredTypeOfSymbol(s);
    members[e.name] = { statics: named(statics.getProperties()), instance: named(instance.getProperties()) };
  }
  return { names: exports.map((e) => e.name).sort(), members };
}

/** The same of a loaded module. */
function actual(mod) {
  const names = Object.keys(mod).filter((k) => k !== '__esModule').sort();
  const members = {};
  for (const [name, value] of Object.entries(mod)) {
    if (typeof value !== 'function' || !/^class\b/.test(Function.prototype.toString.call(value))) continue;
    // A class's own `length`, `name` and `prototype` are the function's;
    // on its prototype, only `constructor` is not a member. Members a class
    // inherits from a base class of the façade's count as its own, as the
    // declarations list them.
    const own = (o, not, root) => {
      const keys = new Set();
      for (let p = o; p !== null && p !== root; p = Object.getPrototypeOf(p)) for (const k of Reflect.ownKeys(p)) keys.add(k);
      return [...keys]
        .map((k) => (k === Symbol.dispose ? 'Symbol.dispose' : k))
        .filter((k) => typeof k === 'string' && !not.includes(k))
        .sort();
    };
    members[name] = { statics: own(value, ['length', 'name', 'prototype'], Function.prototype), instance: own(value.prototype, ['constructor'], Object.prototype) };
  }
  return { names, members };
}

test('the Node build exports what its declarations (node/rotkit.d.ts) declare, member for member', () => {
  assert.deepEqual(actual(require('../../pkg')), declared(pkg('node/rotkit.d.ts')));
});

test('the web build exports what its declarations (web/rotkit.d.ts) declare, member for member', async () => {
  assert.deepEqual(actual(await import('../../pkg/web/rotkit.js')), declared(pkg('web/rotkit.d.ts')));
});

test('the toolkit entry exports what its declarations declare, member for member, in both builds', async () => {
  assert.deepEqual(actual(require('../../pkg/node/toolkit/rotkit.cjs')), declared(pkg('node/toolkit/rotkit.d.ts')));
  assert.deepEqual(actual(await import('../../pkg/web/toolkit/rotkit.js')), declared(pkg('web/toolkit/rotkit.d.ts')));
});

test('the toolkit entry is the conversions and more: every export of rotkit, and Rotations', () => {
  const core = Object.keys(require('../../pkg')).sort();
  const toolkit = Object.keys(require('../../pkg/node/toolkit/rotkit.cjs'));
  assert.deepEqual(core.filter((n) => !toolkit.includes(n)), []);
  assert.ok(toolkit.includes('Rotations'));
  assert.ok(!core.includes('Rotations'));
});

test('no declaration names a private member (tsc writes static ones as "__#private@…")', () => {
  const dir = fileURLToPath(new URL('../../pkg/', import.meta.url));
  const files = readdirSync(dir, { recursive: true }).map(String).filter((f) => f.endsWith('.d.ts'));
  assert.ok(files.length >= 8, `${files.length} declaration files`);
  for (const f of files) assert.doesNotMatch(readFileSync(join(dir, f), 'utf8'), /__#private@/, f);
});

// The README's TypeScript floor is 5.2, the first with the esnext.disposable
// lib the declarations reference (checked by hand: tsc 5.2, 5.3, 5.4 and 5.6
// accept them, Node and bundler resolution, skipLibCheck off; 5.0 and 5.1
// refuse the lib reference). The repository's own tsc
// is newer: this catches the types it can write that older ones lack. With
// no `@returns`, tsc 5.7+ wrote the Batch views as `Float64Array<ArrayBufferLike>`,
// which tsc 5.6 and older refuse (TS2315 "Type 'Float64Array' is not generic")
// and, under skipLibCheck, turn into `any`.
test('the declarations use no type newer than TypeScript 5.2 (the README\'s floor)', () => {
  const newer = [
    [/\b(Float(32|64)|U?Int(8|16|32)|Uint8Clamped|Big(Ui|I)nt64)Array</, 'a generic typed array (TypeScript 5.7)'],
    [/\b(IteratorObject|BuiltinIteratorReturn|ArrayIterator|MapIterator|SetIterator|StringIterator)\b/, 'an iterator type of TypeScript 5.6'],
    [/\bNoInfer</, 'NoInfer (TypeScript 5.4)'],
    [/\/\/\/ <reference lib="(?!esnext\.disposable")/, 'a lib reference other than esnext.disposable (TypeScript 5.2)'],
  ];
  const dir = fileURLToPath(new URL('../../pkg/', import.meta.url));
  const files = readdirSync(dir, { recursive: true }).map(String).filter((f) => /\.d\.m?ts$/.test(f));
  assert.ok(files.length >= 8, `${files.length} declaration files`);
  const found = [];
  for (const f of files) {
    readFileSync(join(dir, f), 'utf8').split('\n').forEach((line, i) => {
      for (const [pattern, what] of newer) if (pattern.test(line)) found.push(`${f}:${i + 1}: ${what}`);
    });
  }
  assert.deepEqual(found, []);
});

// Bundler resolution picks the web build, also for a Node app that tsup or
// esbuild bundles, whose tsconfig has no DOM library: the web glue's
// loader declarations (wasm-bindgen's InitInput) named RequestInfo,
// BufferSource and WebAssembly, and did not compile there.
test('the web declarations compile without the DOM library (bundler resolution), both entries', () => {
  for (const file of ['web/rotkit.d.ts', 'web/toolkit/rotkit.d.ts']) {
    assert.deepEqual(messages(ts.getPreEmitDiagnostics(programOf(pkg(file), { dom: false }))), [], file);
  }
});

test('init and initSync take what a page loads the wasm from, as a strict TypeScript file with the DOM library', () => {
  const tmp = mkdtempSync(join(tmpdir(), 'rotkit-init-'));
  try {
    const file = join(tmp, 'init.ts');
    writeFileSync(file, `import init, { initSync } from ${JSON.stringify(pkg('web/rotkit.js'))};
import { init as initToolkit } from ${JSON.stringify(pkg('web/toolkit/rotkit.js'))};
declare const url: string, bytes: Uint8Array, buffer: ArrayBuffer, source: BufferSource, module: WebAssembly.Module, response: Response;
export async function load() {
  await init();
  await init(url);
  await init(new URL('rotkit_bg.wasm', import.meta.url));
  await init(new Request(url));
  await init(fetch(url));
  await init(response);
  await init(source);
  await init(bytes);
  await init(buffer);
  await init(module);
  await init({ module_or_path: fetch(url) });
  await initToolkit(fetch(url));
  initSync(source);
  initSync(bytes);
  initSync(buffer);
  initSync(module);
  initSync({ module });
}
`);
    assert.deepEqual(messages(ts.getPreEmitDiagnostics(programOf(file))), []);
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
});

/** The exports and class members of a declaration file that have no doc comment. */
function undocumented(file) {
  const program = programOf(file);
  const checker = program.getTypeChecker();
  const resolve = (e) => (e.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(e) : e);
  const bare = (s) => ts.displayPartsToString(s.getDocumentationComment(checker)).trim() === '';
  const missing = [];
  for (const e of checker.getExportsOfModule(checker.getSymbolAtLocation(program.getSourceFile(file)))) {
    const s = resolve(e);
    if (!(s.flags & ts.SymbolFlags.Value)) continue;
    if (bare(s)) missing.push(e.name);
    if (!(s.flags & ts.SymbolFlags.Class)) continue;
    const members = [...checker.getTypeOfSymbolAtLocation(s, s.valueDeclaration).getProperties(), ...checker.getDeclaredTypeOfSymbol(s).getProperties()];
    for (const m of members) if (m.name !== 'prototype' && m.name !== '#private' && bare(m)) missing.push(`${e.name}.${m.name}`);
  }
  return missing;
}

test('every export and class member the declarations name has its doc comment (both entries)', () => {
  // A class's doc comment must sit right above it in the source: tsc drops
  // one that something else separates from the class.
  assert.deepEqual(undocumented(pkg('node/rotkit.d.ts')), []);
  assert.deepEqual(undocumented(pkg('node/toolkit/rotkit.d.ts')), []);
});

test('every @example of the declarations type-checks in a strict TypeScript file (both entries)', () => {
  // The examples are what users paste into .ts files: mean's mapped number[] to Euler angles, which
  // a Vector3Input does not take (TS2345), and RotationSpline's had an untyped arrow parameter.
  const dir = pkg('node/toolkit/');
  const names = Object.keys(require('../../pkg/node/toolkit/rotkit.cjs')).filter((k) => k !== 'default' && k !== '__esModule');
  // Nothing else is declared: each example defines what it uses (examples.test.mjs runs them).
  let source = `import { ${names.join(', ')} } from ${JSON.stringify(join(dir, 'rotkit.js'))};
`;
  // The toolkit entry's declarations show rotkit's examples too (index.d.ts).
  const examples = declarationExamples(dir);
  for (const { file, index, code } of examples) source += `//# ${file}, example ${index}\n{\n${code}\n}\n`;
  const count = examples.length;
  assert.ok(count >= 80, `${count} examples`);
  const tmp = mkdtempSync(join(tmpdir(), 'rotkit-examples-'));
  try {
    const file = join(tmp, 'examples.ts');
    writeFileSync(file, source);
    const diagnostics = ts.getPreEmitDiagnostics(programOf(file)).map((d) => {
      const at = d.file ? d.file.getLineAndCharacterOfPosition(d.start ?? 0).line : 0;
      const label = source.split('\n').slice(0, at).reverse().find((l) => l.startsWith('//# '));
      return `${label}: ${ts.flattenDiagnosticMessageText(d.messageText, '\n').split('\n')[0]}`;
    });
    assert.deepEqual(diagnostics, []);
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
});
