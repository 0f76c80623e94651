// Every ```js example in README.md runs against the built package, and every
// ```mjs one as an ES module importing 'rotkit' as users do (the package is
// linked into a scratch project); every `console.log(...) // → value` in
// either prints that value (to the decimals written), so the README cannot
// drift from the code.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { checkExpected } from './expected.mjs';

const require = createRequire(import.meta.url);
const rotkit = require('../../pkg');
const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
const blocks = [...readme.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);
const modules = [...readme.matchAll(/```mjs\n([\s\S]*?)```/g)].map((m) => m[1]);

test('README has examples', () => assert.ok(blocks.length >= 10, `${blocks.length} blocks`));

test("README examples require 'rotkit' as users do, not a path into the repository", () => {
  for (const code of [...blocks, ...modules]) {
    for (const m of code.matchAll(/(?:require\(|from )'([^']+)'/g)) assert.ok(/^(rotkit|rotkit\/toolkit|three|node:\w+)$/.test(m[1]), m[0]);
  }
});

for (const [index, code] of blocks.entries()) {
  test(`README example ${index + 1}`, () => {
    const logged = [];
    const fakeConsole = { log: (v) => logged.push(v) };
    // 'rotkit' as a user's require finds it: this repository's build.
    const fakeRequire = (name) => (name === 'rotkit' ? rotkit : name === 'rotkit/toolkit' ? require('../../pkg/toolkit') : require(name));
    const run = new Function('require', 'console', 'Rotation', `{\n${code}\n}`);
    run(fakeRequire, fakeConsole, rotkit.Rotation);
    const expectations = [...code.matchAll(/console\.log\(.*\);\s*\/\/ → (.*)$/gm)].map((m) => m[1]);
    assert.equal(logged.length, [...code.matchAll(/console\.log\(/g)].length);
    for (const [i, text] of expectations.entries()) checkExpected(logged[i], text.trim(), `example ${index + 1} line ${i + 1}`);
  });
}

for (const [index, code] of modules.entries()) {
  test(`README ES module example ${index + 1}, importing 'rotkit'`, () => {
    const dir = mkdtempSync(join(tmpdir(), 'rotkit-readme-'));
    try {
      mkdirSync(join(dir, 'node_modules'));
      symlinkSync(fileURLToPath(new URL('../../pkg', import.meta.url)), join(dir, 'node_modules', 'rotkit'), 'dir');
      // console.log collects its values; they come back as JSON.
      const wrapped = `const __logged = [];\nconst console = { log: (v) => __logged.push(ArrayBuffer.isView(v) ? Array.from(v) : v) };\n${code}\nprocess.stdout.write(JSON.stringify(__logged));\n`;
      writeFileSync(join(dir, 'example.mjs'), wrapped);
      const logged = JSON.parse(execFileSync(process.execPath, [join(dir, 'example.mjs')], { cwd: dir, encoding: 'utf8' }));
      const expectations = [...code.matchAll(/console\.log\(.*\);\s*\/\/ → (.*)$/gm)].map((m) => m[1]);
      assert.equal(logged.length, [...code.matchAll(/console\.log\(/g)].length);
      for (const [i, text] of expectations.entries()) checkExpected(logged[i], text.trim(), `ES module example ${index + 1} line ${i + 1}`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
}

test('README examples type-check under checkJs --strict against the package declarations', () => {
  // As a user's editor checks them: each example in its own file of a
  // project that depends on the package, ```js ones as CommonJS (`Rotation`,
  // which the runner above provides, required like the rest), ```mjs ones as
  // ES modules.
  const dir = mkdtempSync(join(tmpdir(), 'rotkit-readme-types-'));
  try {
    mkdirSync(join(dir, 'node_modules'));
    symlinkSync(fileURLToPath(new URL('../../pkg', import.meta.url)), join(dir, 'node_modules', 'rotkit'), 'dir');
    symlinkSync(fileURLToPath(new URL('../../node_modules/@types', import.meta.url)), join(dir, 'node_modules', '@types'), 'dir');
    const files = [];
    for (const [i, code] of blocks.entries()) {
      const needsRotation = /\bRotation\b/.test(code) && !/\{[^}]*\bRotation\b[^}]*\}\s*=\s*require/.test(code);
      files.push([`example${i + 1}.cjs`, `${needsRotation ? "const { Rotation } = require('rotkit');\n" : ''}${code}`]);
    }
    for (const [i, code] of modules.entries()) files.push([`module${i + 1}.mjs`, code]);
    for (const [name, text] of files) writeFileSync(join(dir, name), text);
    writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'readme-types', private: true }));
    writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({
      compilerOptions: { allowJs: true, checkJs: true, strict: true, noEmit: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', lib: ['es2022', 'dom'], types: ['node'] },
      files: files.map(([name]) => name),
    }));
    const tsc = fileURLToPath(new URL('../../node_modules/typescript/bin/tsc', import.meta.url));
    let out = '';
    try {
      execFileSync(process.execPath, [tsc, '-p', dir], { encoding: 'utf8' });
    } catch (e) {
      out = `${e.stdout}${e.stderr}`;
    }
    assert.equal(out, '', `tsc reports:\n${out}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
