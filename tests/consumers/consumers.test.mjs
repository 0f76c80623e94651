// The npm package as its users get it: `npm pack` the built pkg/, install the
// tarball into fresh projects and convert a rotation from each environment
// the exports map serves — Node CommonJS, Node ES module, `rotkit/web` from
// Node, TypeScript (strict, both Node and bundler resolution), vitest, apps
// bundled by Vite, webpack and esbuild in Chromium, a plain HTML page and a
// module worker importing the browser module — and lint the tarball with
// arethetypeswrong and publint. The tools are the root project's
// devDependencies, run from its node_modules: nothing but the tarball is
// installed into a test project.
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
  // The documents, and per build (node/, web/) and entry (the conversions
  // at the top, the toolkit under toolkit/): the bundle, the glue (Node),
  // the declarations of the façade's modules and of the glue, and (Node)
  // those of the ES module entry; each entry's wasm once, in web/ (the Node
  // glue reads it there: a second, identical copy was 312 KB unpacked).
  const entry = (dir, bundle) => [`${dir}${bundle}`, `${dir}rotkit.d.ts`, `${dir}rotkit_raw.d.ts`];
  for (const must of [
    'CHANGELOG.md', 'LICENSE-APACHE', 'LICENSE-MIT', 'README.md', 'package.json', 'web/package.json', 'toolkit/package.json',
    ...entry('node/', 'rotkit.cjs'), 'node/rotkit.mjs', 'node/rotkit.d.mts', 'node/rotkit_raw.js', ...entry('web/', 'rotkit.js'), 'web/rotkit_bg.wasm',
    ...entry('node/toolkit/', 'rotkit.cjs'), 'node/toolkit/rotkit.mjs', 'node/toolkit/rotkit.d.mts', 'node/toolkit/rotkit_raw.js',
    ...entry('web/toolkit/', 'rotkit.js'), 'web/toolkit/rotkit_toolkit_bg.wasm',
  ]) {
    assert.ok(files.includes(must), `the tarball has ${must}`);
  }
  const allowed = /^(CHANGELOG\.md|LICENSE-APACHE|LICENSE-MIT|README\.md|package\.json|(web|toolkit)\/package\.json|web\/(toolkit\/)?rotkit(_toolkit)?_bg\.wasm|(node|web)\/(toolkit\/)?(rotkit\.(cjs|mjs|js)|rotkit_raw\.js|([a-z]+\/)?[a-z_]+\.d\.ts|rotkit\.d\.mts))$/;
  assert.deepEqual(files.filter((f) => !allowed.test(f)), []);
  const meta = JSON.parse(fs.readFileSync(path.join(ROOT, 'pkg', 'package.json'), 'utf8'));
  for (const key of ['name', 'version', 'description', 'license', 'repository', 'keywords', 'types', 'sideEffects', 'files', 'exports']) {
    assert.ok(meta[key] !== undefined, `package.json has ${key}`);
  }
});

test('Node CommonJS: require("rotkit"), no init call', () => {
  const dir = project('cjs', { 'index.cjs': `const { Rotation } = require('rotkit');\nconsole.log(${CONVERT});\n` });
  assert.equal(run(process.execPath, ['index.cjs'], dir).trim(), EXPECTED);
});

test('rotkit/toolkit in Node, CommonJS and ES module: the same API and the toolkit, one instance each', () => {
  const toolkit = `const set = Rotations.fromEuler('ZYX', new Float64Array([45, 90, 0]), { degrees: true });\nconst Rotation = set.at(0).constructor;\nconsole.log(${CONVERT});\n`;
  const dir = project('toolkit', {
    'index.cjs': `const { Rotations } = require('rotkit/toolkit');\n${toolkit}`,
    'index.mjs': `import init, { Rotations } from 'rotkit/toolkit';\nimport { createRequire } from 'node:module';\n` +
      `if (createRequire(import.meta.url)('rotkit/toolkit').Rotations !== Rotations) throw new Error('import and require differ');\nawait init();\n${toolkit}`,
  });
  assert.equal(run(process.execPath, ['index.cjs'], dir).trim(), EXPECTED);
  assert.equal(run(process.execPath, ['index.mjs'], dir).trim(), EXPECTED);
});

test('Node ES module: import init, { Rotation } from "rotkit"; init() is optional and resolves', () => {
  const dir = project('esm', {
    'index.mjs': `import init, { Rotation, convert, init as named } from 'rotkit';\nimport { createRequire } from 'node:module';\n` +
      `if (createRequire(import.meta.url)('rotkit').Rotation !== Rotation || typeof convert !== 'function') throw new Error('import and require differ');\n` +
      `if (init !== named) throw new Error('default is init');\nconsole.log(${CONVERT});\nawait init();\n`,
  });
  assert.equal(run(process.execPath, ['index.mjs'], dir).trim(), EXPECTED);
});

// `rotkit/web` names the browser module; a CommonJS require() in Node gets
// the Node build instead, the very module require('rotkit') gets (the
// browser module is an ES module whose init() fetches its wasm).
test('rotkit/web in Node: import gets the browser module, require gets the Node build', () => {
  const dir = project('web-subpath', {
    'index.cjs': `const web = require('rotkit/web');\nif (web !== require('rotkit')) throw new Error('require("rotkit/web") is not the Node build');\n` +
      `import('rotkit/web').then((m) => {\n  if (m.Rotation === web.Rotation || typeof m.initSync !== 'function') throw new Error('import("rotkit/web") is not the browser module');\n` +
      `  m.initSync(require('fs').readFileSync(require.resolve('rotkit/web/rotkit_bg.wasm')));\n  const { Rotation } = m;\n  console.log(${CONVERT});\n});\n`,
  });
  assert.equal(run(process.execPath, ['index.cjs'], dir).trim(), EXPECTED);
});

test('TypeScript: the declarations type-check a strict consumer (Node and bundler resolution)', () => {
  const typed = `
const r: Rotation = Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true });
const e: { angles: [number, number, number]; gimbalLock: boolean } = r.toEuler('ZYX');
const aa: { axis: [number, number, number]; angle: number } = r.toAxisAngle();
const q: [number, number, number, number] = r.toQuaternion();
const mm: [number, number, number, number, number, number, number, number, number] = r.toMatrix();
const into: Float32Array = r.toMatrix(new Float32Array(9));
// @ts-expect-error without out, toMatrix() is a plain array, whatever type is asked for
const lie: Float64Array = r.toMatrix();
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
// The sequence options each side takes (the rule convert checks):
const pipeline: ConvertOptions = { from: 'quaternion', to: 'euler', seq: 'ZYX', degrees: true };
convert(new Float64Array(4), pipeline);
convert(new Float64Array(3), { from: 'euler', to: 'euler', seq: 'ZYX' });
convert(new Float64Array(3), { from: 'euler', to: 'euler', seq: 'ZYX', toSeq: 'xyz' });
convert(new Float64Array(3), { from: 'euler', to: 'euler', fromSeq: 'ZYX', toSeq: 'xyz' });
convert(new Float64Array(4), { from: 'quaternion', to: 'euler', toSeq: 'ZYX', gimbalLock: new Uint8Array(1) });
// @ts-expect-error an Euler side needs a sequence
convert(new Float64Array(4), { from: 'quaternion', to: 'euler' });
// @ts-expect-error an Euler side needs a sequence
new Batch(1, { from: 'euler', to: 'matrix' });
// @ts-expect-error seq with no Euler side
convert(new Float64Array(4), { from: 'quaternion', to: 'matrix', seq: 'ZYX' });
// @ts-expect-error seq that fromSeq and toSeq both override
convert(new Float64Array(3), { from: 'euler', to: 'euler', seq: 'ZYX', fromSeq: 'ZYX', toSeq: 'xyz' });
// @ts-expect-error fromSeq on a side that is not Euler
convert(new Float64Array(4), { from: 'quaternion', to: 'euler', seq: 'ZYX', fromSeq: 'XYZ' });
// @ts-expect-error gimbalLock only for Euler output
convert(new Float64Array(4), { from: 'quaternion', to: 'matrix', gimbalLock: new Uint8Array(1) });
// @ts-expect-error not constructible
new Rotation(Symbol(), 0, 0, 0, 1);
// @ts-expect-error a namespace
new directx();
const fresh: [number, number, number, number, number, number, number, number, number] = r.toMatrix(undefined);
// Rows as typed arrays, which the runtime takes (the type refused them).
Rotation.fromMatrix([new Float64Array([1, 0, 0]), new Float64Array([0, 1, 0]), new Float64Array([0, 0, 1])]);
// A caller's own optional out, passed on (it needed a union overload).
const passOn = (out?: Float64Array) => r.toMatrix(out);
passOn();
// Code generic over representations is checked when it runs, as before the sides were typed.
function toMatrices(data: Float64Array, from: RepresentationName, seq?: EulerSequenceName): Float64Array {
  return convert(data, { from, to: 'matrix', seq });
}
const reps: RepresentationName[] = ['quaternion', 'euler', 'matrix', 'axisAngle', 'rotationVector'];
for (const from of reps) for (const to of reps) new Batch(1, { from, to, seq: from === 'euler' || to === 'euler' ? 'ZYX' : undefined }).free();
void toMatrices;
export const used = [e, aa, q, mm, into, lie, same, m, v, p, dx, report, fresh];
`;
  const typedToolkit = `
const set: Rotations = Rotations.fromEuler('ZYX', new Float64Array(3), { degrees: true });
const first: Rotation = set.at(0);
const n: number = set.inverse().multiply(first).length;
// @ts-expect-error not one of the 24 sequences
Rotations.fromEuler('ZYY', new Float64Array(3));
const unity: Preset = preset('unity');
const ids: PresetId[] = presets().map((p) => p.id);
// @ts-expect-error not a preset id
preset('threejs');
// @ts-expect-error glTF has no Euler angles
fromShownAngles('gltf', [0, 0, 0]);
// @ts-expect-error ADAMS has no quaternion of its own
readQuaternion('adams', [0, 0, 0, 1]);
lookAt([1, 0, 0], [0, 0, 1], { axes: { forward: '+X', up: '+Z' } });
// @ts-expect-error forward and up on one axis
lookAt([1, 0, 0], [0, 0, 1], { axes: { forward: '+X', up: '-X' } });
// @ts-expect-error not constructible
new Rotations(Symbol(), new Float64Array(4));
const fit: Alignment = alignVectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0]]);
const sensitivity: [number, number, number, number, number, number, number, number, number] | null = fit.sensitivity;
const spline = new RotationSpline([0, 1], [first, first]);
const someTimes: number | number[] = 0.5;
const rate: [number, number, number] | Float64Array = spline.angularRate(someTimes);
// Testing a preset's facts narrows its id to the presets a function takes.
for (const p of presets()) if (p.eulerSequence !== null) fromShownAngles(p.id, [0, 0, 0]);
for (const p of presets()) if (p.quaternionOrder !== null) readQuaternion(p.id, [0, 0, 0, 1]);
// A name from outside, checked before use: the guard narrows it; includes() refuses a string.
declare const typed: string;
if (isEulerSequence(typed)) Rotation.fromEuler(typed, [0, 0, 0]);
// @ts-expect-error a string is not an EulerSequenceName
if (eulerSequences().includes(typed)) Rotation.fromEuler(typed, [0, 0, 0]);
const either: Rotations | Float64Array = set;
const average: Rotation = mean(either);
export const usedToolkit = [first, n, unity, ids, sensitivity, rate, average];
`;
  const node = project('ts', {
    'index.ts': `import { Rotation, Quaternion, Batch, convert, directx, analyzeMatrix, type ConvertOptions, type RepresentationName, type EulerSequenceName } from 'rotkit';\n${typed}`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', types: [] }, files: ['index.ts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', node], node);
  // A Node project without the DOM library: the declarations name no DOM type.
  const noDom = project('ts-no-dom', {
    'index.mts': `import init, { Rotation, Quaternion, Batch, convert, directx, analyzeMatrix, type ConvertOptions, type RepresentationName, type EulerSequenceName } from 'rotkit';\nawait init();\n${typed}`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', lib: ['es2022'], types: [], skipLibCheck: false }, files: ['index.mts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', noDom], noDom);
  // The same under bundler resolution (a Node app bundled by tsup or esbuild), which picks the web build.
  fs.writeFileSync(path.join(noDom, 'tsconfig.bundler.json'), JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'esnext', moduleResolution: 'bundler', target: 'es2022', lib: ['es2022'], types: [], skipLibCheck: false }, files: ['index.mts'] }));
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', path.join(noDom, 'tsconfig.bundler.json')], noDom);
  const web = project('ts-web', {
    'index.ts': `import init, { initSync, Rotation, Quaternion, Batch, convert, directx, analyzeMatrix, type ConvertOptions, type RepresentationName, type EulerSequenceName } from 'rotkit';\nawait init();\nvoid initSync;\n${typed}`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'esnext', moduleResolution: 'bundler', target: 'es2022', lib: ['es2022', 'dom'], types: [] }, files: ['index.ts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', web], web);
  // A Node program mixing require (a .cts helper) and import sees one
  // Rotation class, as at run time (rotkit.mjs re-exports the CommonJS build).
  const mixed = project('ts-mixed', {
    'helper.cts': `import { Rotation } from 'rotkit';\nexport const make = (): Rotation => Rotation.identity();\n`,
    'main.mts': `import init, { Rotation } from 'rotkit';\nimport helper = require('./helper.cjs');\nawait init();\nexport const r: Rotation = helper.make();\n`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', types: [] }, files: ['helper.cts', 'main.mts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', mixed], mixed);
  for (const [name, resolution] of [['ts-toolkit', { module: 'nodenext', moduleResolution: 'nodenext' }], ['ts-toolkit-web', { module: 'esnext', moduleResolution: 'bundler' }]]) {
    const dir = project(name, {
      'index.ts': `import { Rotation, Rotations, preset, presets, fromShownAngles, readQuaternion, lookAt, alignVectors, RotationSpline, mean, isEulerSequence, eulerSequences, type Preset, type PresetId, type Alignment } from 'rotkit/toolkit';\n${typedToolkit}`,
      'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, ...resolution, target: 'es2022', lib: ['es2022', 'dom'], types: [] }, files: ['index.ts'] }),
    });
    run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', dir], dir);
  }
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

// webpack 5 with no configuration at all (src/index.js → dist/main.js, a
// classic script): it turns the web build's `new URL('rotkit_bg.wasm',
// import.meta.url)` into an emitted asset and its top-level await into an
// async module.
test('webpack 5: an app that imports "rotkit" bundles (production, no config) and converts in Chromium', async () => {
  const dir = project('webpack', {
    'src/index.js': `import init, { Rotation } from 'rotkit';\nawait init();\ndocument.querySelector('#out').textContent = ${CONVERT};\n`,
  });
  const log = run(process.execPath, [path.join(ROOT, 'node_modules', 'webpack-cli', 'bin', 'cli.js'), '--mode', 'production', '--no-color'], dir);
  assert.doesNotMatch(log, /WARNING|ERROR/, log);
  const emitted = fs.readdirSync(path.join(dir, 'dist'));
  assert.ok(emitted.some((f) => f.endsWith('.wasm')), `webpack emits the wasm: ${emitted}`);
  fs.writeFileSync(path.join(dir, 'dist', 'index.html'), PAGE.replace('<script type="module" src="./main.js">', '<script defer src="./main.js">'));
  assert.equal(await pageResult(path.join(dir, 'dist')), EXPECTED);
});

// esbuild leaves `new URL('rotkit_bg.wasm', import.meta.url)` alone: the
// README's one line copies the wasm next to the bundle.
test('esbuild: an app bundled with --bundle --format=esm, plus the README\'s copy of the wasm, converts in Chromium', async () => {
  const dir = project('esbuild', {
    'index.js': `import init, { Rotation } from 'rotkit';\nawait init();\ndocument.querySelector('#out').textContent = ${CONVERT};\n`,
  });
  run(bin('esbuild'), ['index.js', '--bundle', '--format=esm', '--outfile=dist/main.js', '--log-level=warning'], dir);
  run('cp', ['node_modules/rotkit/web/rotkit_bg.wasm', 'dist/'], dir);
  fs.writeFileSync(path.join(dir, 'dist', 'index.html'), PAGE);
  assert.equal(await pageResult(path.join(dir, 'dist')), EXPECTED);
});

// The README's other esbuild recipe, in TypeScript: the wasm imported by its
// subpath through esbuild's file loader, typed by the README's own
// `declare module` line (the package gives the .wasm subpaths no types).
test("esbuild: the README's file-loader recipe type-checks in strict TypeScript and converts in Chromium", async () => {
  const readme = fs.readFileSync(path.join(ROOT, 'README.md'), 'utf8');
  const declaration = readme.match(/`(declare module 'rotkit\/rotkit_bg\.wasm' \{[^`]*\})`/)?.[1];
  assert.ok(declaration, "the README declares 'rotkit/rotkit_bg.wasm' for TypeScript");
  const dir = project('esbuild-ts', {
    'index.ts': `import init, { Rotation } from 'rotkit';\nimport wasmUrl from 'rotkit/rotkit_bg.wasm';\nawait init(wasmUrl);\ndocument.querySelector('#out')!.textContent = ${CONVERT};\n`,
    'rotkit-wasm.d.ts': `${declaration}\n`,
    'tsconfig.json': JSON.stringify({ compilerOptions: { strict: true, noEmit: true, module: 'esnext', moduleResolution: 'bundler', target: 'es2022', lib: ['es2022', 'dom'], types: [] }, files: ['index.ts', 'rotkit-wasm.d.ts'] }),
  });
  run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', dir], dir);
  run(bin('esbuild'), ['index.ts', '--bundle', '--format=esm', '--loader:.wasm=file', '--outdir=dist', '--log-level=warning'], dir);
  fs.writeFileSync(path.join(dir, 'dist', 'index.html'), PAGE.replace('./main.js', './index.js'));
  assert.equal(await pageResult(path.join(dir, 'dist')), EXPECTED);
});

test('module worker: a worker imports the browser module, awaits init() and posts the conversion back', async () => {
  const dir = project('worker', {
    'index.html': PAGE,
    'main.js': `const out = document.querySelector('#out');\n` +
      `const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });\n` +
      `worker.onmessage = (e) => { out.textContent = e.data; };\n` +
      `worker.onerror = (e) => { out.textContent = 'worker error: ' + e.message; };\n`,
    'worker.js': `import init, { Rotation } from './node_modules/rotkit/web/rotkit.js';\n` +
      `try {\n  await init();\n  postMessage(${CONVERT});\n} catch (e) {\n  postMessage('worker error: ' + e);\n}\n`,
  });
  assert.equal(await pageResult(dir), EXPECTED);
});

test('vitest (Node environment): a test file imports "rotkit", awaits init() and passes; toEqual tells rotations apart', () => {
  const dir = project('vitest', {
    'rotkit.test.mjs': `import { test, expect } from 'vitest';\nimport init, { Rotation, Quaternion } from 'rotkit';\n\n` +
      `test('the seed check', async () => {\n  await init();\n` +
      `  expect(Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }).toQuaternion({ scalarFirst: true }).map((c) => +c.toFixed(4))).toEqual([0.6533, -0.2706, 0.6533, 0.2706]);\n});\n` +
      // Private fields are invisible to deep equality: without the tag, any two rotations were toEqual.
      `test('deep equality compares the quaternions', () => {\n` +
      `  const a = Rotation.fromEuler('ZYX', [90, 0, 0], { degrees: true });\n` +
      `  expect(a).not.toEqual(Rotation.identity());\n  expect(a).not.toStrictEqual(Rotation.identity());\n` +
      `  expect(a).toEqual(Rotation.fromQuaternion(a.toQuaternion()));\n  expect([a]).not.toEqual([Rotation.identity()]);\n` +
      `  expect(new Quaternion(1, 2, 3, 4)).not.toEqual(new Quaternion(0, 0, 0, 1));\n` +
      // A quarter turn's zeros are +0, which toEqual tells from −0.
      `  expect(Rotation.fromAxisAngle([0, 0, 1], -90, { degrees: true }).toMatrix()).toEqual([0, 1, 0, -1, 0, 0, 0, 0, 1]);\n});\n`,
  });
  const log = run(process.execPath, [path.join(ROOT, 'node_modules', 'vitest', 'vitest.mjs'), 'run', '--environment', 'node'], dir).replace(/\x1b\[[\d;]*m/g, '');
  assert.match(log, /Tests\s+2 passed \(2\)/, log);
});

// Jest's Node environment and Vitest's vm pools run each test file in a
// context whose Uint8Array is the outer realm's (beside the context's own
// Float64Array): the façade took that for a page's tampering and refused
// every sequence, option and message ('seq: intercepted').
test("vitest's vmThreads pool (another realm's Uint8Array, as in Jest): conversions, options, messages and the toolkit work", () => {
  const dir = project('vitest-vm', {
    'realm.test.mjs': `import { test, expect } from 'vitest';\nimport { Rotation, convert, lookAt } from 'rotkit/toolkit';\n\n` +
      `test('the context mixes realms, as Jest does', () => {\n` +
      `  expect(Object.getPrototypeOf(Uint8Array)).not.toBe(Object.getPrototypeOf(Int8Array));\n});\n` +
      `test('sequences, options, messages, batches and the toolkit', () => {\n` +
      `  expect(Rotation.fromEuler('ZYX', [45, 90, 0], { degrees: true }).toQuaternion({ scalarFirst: true }).map((c) => +c.toFixed(4))).toEqual([0.6533, -0.2706, 0.6533, 0.2706]);\n` +
      `  expect(Rotation.identity().toEuler('XYZ')).toEqual({ angles: [0, 0, 0], gimbalLock: false });\n` +
      `  expect(() => Rotation.fromQuaternion([0, 0, 0, 0])).toThrow(/q: is zero/);\n` +
      `  expect(() => Rotation.fromEuler('ZYX', [0, 0, 0], { degree: true })).toThrow(/did you mean 'degrees'/);\n` +
      `  expect(Array.from(convert(new Float64Array([0, 0, 0, 1]), { from: 'quaternion', to: 'matrix' }))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);\n` +
      `  expect(lookAt([0, 0, 1], [0, 1, 0]).toQuaternion()).toEqual([0, 0, 0, 1]);\n});\n`,
  });
  const log = run(process.execPath, [path.join(ROOT, 'node_modules', 'vitest', 'vitest.mjs'), 'run', '--pool', 'vmThreads', '--environment', 'node'], dir).replace(/\x1b\[[\d;]*m/g, '');
  assert.match(log, /Tests\s+2 passed \(2\)/, log);
});

// The .wasm subpaths are assets (for require.resolve, bundlers' `?url`
// imports, copying) with no types, since what importing one gives is the
// bundler's choice (the README's esbuild recipe declares it), which
// arethetypeswrong can only report as modules that fail to resolve: it
// checks every other entry point of the exports map.
test('arethetypeswrong and publint find no problems in the tarball', () => {
  const attw = run(bin('attw'), [tarball, '--exclude-entrypoints', './rotkit_bg.wasm', './web/rotkit_bg.wasm', './toolkit/rotkit_toolkit_bg.wasm', '--format', 'table-flipped', '--no-color', '--no-emoji'], work);
  assert.match(attw, /No problems found/, attw);
  for (const subpath of ['"rotkit"', '"rotkit/web"', '"rotkit/toolkit"']) assert.match(attw, new RegExp(subpath), attw);
  const publint = run(bin('publint'), ['run', tarball], work);
  assert.match(publint, /All good!/, publint);
});
