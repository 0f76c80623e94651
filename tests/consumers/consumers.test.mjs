// The npm package as its users get it: `npm pack` the built pkg/, install the
// tarball into fresh projects and convert a rotation from each environment
// the exports map serves — Node CommonJS, Node ES module, TypeScript (strict,
// both Node and bundler resolution), a Vite app in Chromium and a plain HTML
// page importing the browser module.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, launchBrowser, startProcess } from '../browser/helpers.mjs';

const bin = (name) => path.join(ROOT, 'node_modules', '.bin', name);
function run(cmd, args, cwd) {
  try {
    return execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    throw new Error(`${path.basename(cmd)} ${args.join(' ')} failed:\n${e.stdout}${e.stderr}`);
  }
}

// The seed article's check: intrinsic ZYX (45°, 90°, 0°) is (w, x, y, z) =
// (0.6533, -0.2706, 0.6533, 0.2706).
const EXPECTED = '0.6533,-0.2706,0.6533,0.2706';
const CONVERT = `Array.from(Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }).toQuaternion({ scalarFirst: true }), (c) => c.toFixed(4)).join(',')`;

let work;
let tarball;
let browser;

function project(name, files) {
  const dir = path.join(work, name);
  fs.mkdirSync(dir, { recursive: true });
  for (const [file, text] of Object.entries({ 'package.json': JSON.stringify({ name, private: true }), ...files })) {
    fs.mkdirSync(path.dirname(path.join(dir, file)), { recursive: true });
    fs.writeFileSync(path.join(dir, file), text);
  }
  run('npm', ['install', '--no-audit', '--no-fund', '--no-save', tarball], dir);
  return dir;
}

before(() => {
  assert.ok(fs.existsSync(path.join(ROOT, 'pkg', 'package.json')), 'build the package first: npm run build');
  work = fs.mkdtempSync(path.join(os.tmpdir(), 'rotkit-consumers-'));
  const packed = JSON.parse(run('npm', ['pack', path.join(ROOT, 'pkg'), '--pack-destination', work, '--json'], ROOT));
  tarball = path.join(work, packed[0].filename);
  fs.writeFileSync(path.join(work, 'files.json'), JSON.stringify(packed[0].files.map((f) => f.path)));
});

after(async () => {
  if (browser) await browser.close();
  fs.rmSync(work, { recursive: true, force: true });
});

test('the tarball holds only the package', () => {
  const files = JSON.parse(fs.readFileSync(path.join(work, 'files.json'), 'utf8')).sort();
  assert.deepEqual(files, [
    'CHANGELOG.md',
    'LICENSE-APACHE',
    'LICENSE-MIT',
    'README.md',
    'node/rotkit.cjs',
    'node/rotkit.d.ts',
    'node/rotkit.mjs',
    'node/rotkit_bg.wasm',
    'node/rotkit_raw.d.ts',
    'node/rotkit_raw.js',
    'package.json',
    'web/package.json',
    'web/rotkit.d.ts',
    'web/rotkit.js',
    'web/rotkit_bg.wasm',
    'web/rotkit_raw.d.ts',
  ]);
  const meta = JSON.parse(fs.readFileSync(path.join(ROOT, 'pkg', 'package.json'), 'utf8'));
  for (const key of ['name', 'version', 'description', 'license', 'repository', 'keywords', 'types', 'sideEffects', 'files', 'exports']) {
    assert.ok(meta[key] !== undefined, `package.json has ${key}`);
  }
});

test('Node CommonJS: require("rotkit"), no init call', () => {
  const dir = project('cjs', { 'index.cjs': `const { Rotation } = require('rotkit');\nconsole.log(${CONVERT});\n` });
  assert.equal(run(process.execPath, ['index.cjs'], dir).trim(), EXPECTED);
});

test('Node ES module: import init, { Rotation } from "rotkit"; init() is optional and resolves', () => {
  const dir = project('esm', {
    'index.mjs': `import init, { Rotation, convert, init as named } from 'rotkit';\nimport { createRequire } from 'node:module';\n` +
      `if (createRequire(import.meta.url)('rotkit').Rotation !== Rotation || typeof convert !== 'function') throw new Error('import and require differ');\n` +
      `if (init !== named) throw new Error('default is init');\nconsole.log(${CONVERT});\nawait init();\n`,
  });
  assert.equal(run(process.execPath, ['index.mjs'], dir).trim(), EXPECTED);
});

test('TypeScript: the declarations type-check a strict consumer (Node and bundler resolution)', () => {
  const typed = `
const r: Rotation = Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true });
const e: { angles: [number, number, number]; gimbalLock: boolean } = r.toEuler('ZYX');
const aa: { axis: [number, number, number]; angle: number } = r.toAxisAngle();
const q: [number, number, number, number] = r.toQuaternion();
const mm: [number, number, number, number, number, number, number, number, number] = r.toMatrix();
const into: Float32Array = r.toMatrix(new Float32Array(9));
r[Symbol.dispose]();
// @ts-expect-error not one of the 24 sequences
Rotation.fromEuler('ZYY', [1, 2, 3]);
// @ts-expect-error a quaternion has 4 numbers
Rotation.fromQuaternion([0, 1]);
// @ts-expect-error unknown option
Rotation.fromEuler('ZYX', [1, 2, 3], { degree: true });
const same: boolean = r.equals(Rotation.identity());
const m: Float64Array = convert(new Float64Array(4), { from: 'quaternion', to: 'matrix' });
const b = new Batch(10, { from: 'quaternion', to: 'euler', seq: 'ZYX' });
b.run();
const v: Float64Array = b.output;
const p: number = new Quaternion(1, 2, 3, 4).mul(new Quaternion(0, 0, 0, 1)).norm();
const dx: number[] = directx.matrixRotationX(1);
const report: { determinant: number; orthonormalityError: number; distance: number } = analyzeMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1]);
// @ts-expect-error degrees is a boolean
Rotation.fromEuler('ZYX', [1, 2, 3], { degrees: 'yes' });
// @ts-expect-error convert needs from and to
convert(new Float64Array(4), {});
// @ts-expect-error multiply takes a Rotation
r.multiply([0, 0, 0, 1]);
export const used = [e, aa, q, mm, into, same, m, v, p, dx, report];
`;
  const node = project('ts', {
    'index.ts': `import { Rotation, Quaternion, Batch, convert, directx, analyzeMatrix } from 'rotkit';\n${typed}`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', types: [] }, files: ['index.ts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', node], node);
  const web = project('ts-web', {
    'index.ts': `import init, { initSync, Rotation, Quaternion, Batch, convert, directx, analyzeMatrix } from 'rotkit';\nawait init();\nvoid initSync;\n${typed}`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'esnext', moduleResolution: 'bundler', target: 'es2022', lib: ['es2022', 'dom'], types: [] }, files: ['index.ts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', web], web);
});

/** Serves `dir`, opens it in Chromium and returns #out's text once set. */
async function pageResult(dir) {
  browser ??= await launchBrowser();
  const server = await startProcess(process.execPath, [path.join(ROOT, 'scripts', 'serve.mjs'), dir], { env: { PORT: '0' } });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(e.message));
    page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
    await page.goto(server.url);
    await page.waitForFunction(() => document.querySelector('#out')?.textContent, null, { timeout: 20000 });
    const text = await page.textContent('#out');
    await page.close();
    assert.deepEqual(problems, []);
    return text;
  } finally {
    server.stop();
  }
}

const PAGE = '<!doctype html><meta charset="utf-8"><title>rotkit</title><link rel="icon" href="data:,"><p id="out"></p><script type="module" src="./main.js"></script>';

test('Vite: an app that imports "rotkit" builds and converts in Chromium', async () => {
  const dir = project('vite', {
    'index.html': PAGE,
    'main.js': `import init, { Rotation } from 'rotkit';\ninit().then(() => { document.querySelector('#out').textContent = ${CONVERT}; });\n`,
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--logLevel', 'error'], dir);
  assert.equal(await pageResult(path.join(dir, 'dist')), EXPECTED);
});

test('plain HTML: a page imports the browser module directly', async () => {
  const dir = project('html', {
    'index.html': PAGE,
    'main.js': `import init, { Rotation } from './node_modules/rotkit/web/rotkit.js';\nawait init();\ndocument.querySelector('#out').textContent = ${CONVERT};\n`,
  });
  assert.equal(await pageResult(dir), EXPECTED);
});
