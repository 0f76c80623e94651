// Assembles the npm package from wasm-pack's two builds (the generated glue,
// declarations and optimized wasm for `--target web` and `--target nodejs`)
// and the façade js/index.js:
//   pkg/web/rotkit.js    ES module for browsers, bundlers and workers: the
//                        façade and the web glue in one file, minified
//                        (rolldown); `await init()` fetches rotkit_bg.wasm
//                        next to it
//   pkg/node/rotkit.cjs  CommonJS for Node: the façade over the nodejs glue
//                        (pkg/node/rotkit_raw.js), which loads the wasm
//                        synchronously, so no init() is needed
//   pkg/node/rotkit.mjs  ES module for Node: the CommonJS build's exports
//                        by name (one instance for import and require)
// and the declarations: tsc's from the façade's JSDoc (which it also
// type-checks, strictly) and wasm-bindgen's from the Rust doc comments.
// Usage: node scripts/assemble-package.mjs <wasm-pack out dir> <package dir>
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { rolldown } from 'rolldown';

const [rawDir, out] = process.argv.slice(2).map((p) => resolve(p));
const root = resolve(import.meta.dirname, '..');
const meta = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const stage = join(root, 'build', 'stage');
const tsc = join(root, 'node_modules', '.bin', 'tsc');

/** Stages the façade over wasm-pack's `target` glue and type-checks it, emitting declarations. */
function staged(target) {
  const dir = join(stage, target);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  copyFileSync(join(root, 'js', 'index.js'), join(dir, 'rotkit.js'));
  for (const [from, to] of [['rotkit.js', 'rotkit_raw.js'], ['rotkit.d.ts', 'rotkit_raw.d.ts']]) {
    copyFileSync(join(rawDir, target, from), join(dir, to));
  }
  const types = join(dir, 'types');
  try {
    execFileSync(tsc, [
      '--allowJs', '--checkJs', '--strict', '--declaration', '--emitDeclarationOnly', '--skipLibCheck',
      '--target', 'es2022', '--module', 'esnext', '--moduleResolution', 'bundler',
      '--lib', 'es2022,dom,esnext.disposable', '--outDir', types, join(dir, 'rotkit.js'),
    ], { stdio: 'pipe', encoding: 'utf8' });
  } catch (e) {
    console.error(`assemble-package: js/index.js does not type-check against the ${target} glue:\n${e.stdout}${e.stderr}`);
    process.exit(1);
  }
  return dir;
}

const web = staged('web');
const node = staged('nodejs');
rmSync(out, { recursive: true, force: true });
mkdirSync(join(out, 'web'), { recursive: true });
mkdirSync(join(out, 'node'), { recursive: true });

const banner = `/* rotkit ${meta.version} | MIT OR Apache-2.0 | source: js/index.js, src/wasm/ */`;
const webBundle = await rolldown({ input: join(web, 'rotkit.js'), platform: 'browser', logLevel: 'warn' });
await webBundle.write({ file: join(out, 'web', 'rotkit.js'), format: 'esm', minify: true, banner });
const nodeBundle = await rolldown({ input: join(node, 'rotkit.js'), platform: 'node', external: (id) => /rotkit_raw\.js$/.test(id), logLevel: 'warn' });
// Strict, as the ES module source is: in sloppy mode a write into a frozen
// `out` would be dropped silently instead of throwing.
await nodeBundle.write({ file: join(out, 'node', 'rotkit.cjs'), format: 'cjs', banner: `${banner}\n'use strict';`, exports: 'named' });

copyFileSync(join(rawDir, 'web', 'rotkit_bg.wasm'), join(out, 'web', 'rotkit_bg.wasm'));
copyFileSync(join(rawDir, 'nodejs', 'rotkit_bg.wasm'), join(out, 'node', 'rotkit_bg.wasm'));
copyFileSync(join(node, 'rotkit_raw.js'), join(out, 'node', 'rotkit_raw.js'));
// Both declare `[Symbol.dispose]`, which TypeScript knows only with the
// esnext.disposable lib: the directive brings it for every consumer (tsc
// does not keep the façade's own directive in its output).
const disposable = '/// <reference lib="esnext.disposable" />\n';
for (const [dir, target] of [[web, 'web'], [node, 'node']]) {
  for (const [from, to] of [[join(dir, 'types', 'rotkit.d.ts'), 'rotkit.d.ts'], [join(dir, 'rotkit_raw.d.ts'), 'rotkit_raw.d.ts']]) {
    writeFileSync(join(out, target, to), disposable + readFileSync(from, 'utf8'));
  }
}
// web/ is an ES module scope. Its main and types are for resolvers that do
// not read the exports map (TypeScript's node10 resolution, older bundlers),
// so that `rotkit/web` reaches the web build and its declarations there too.
writeFileSync(join(out, 'web', 'package.json'), JSON.stringify({ type: 'module', main: './rotkit.js', types: './rotkit.d.ts' }, null, 2) + '\n');
for (const file of ['README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE']) copyFileSync(join(root, file), join(out, file));

// The exports map. The package root (and everything outside web/) is
// CommonJS, said outright ("type": "commonjs") rather than left for Node to
// detect. `rotkit/web` is the web build for whoever imports it; a CommonJS
// require() in Node gets the Node build instead, the same module and
// instance as require('rotkit'): the web build is an ES module (Node before
// 20.19 cannot require() it at all) whose init() fetches the wasm, which
// Node's fetch cannot do from a file: URL. The .wasm
// subpaths are assets (for require.resolve, `?url` imports, copying), not
// modules.
const pkg = {
  name: meta.name,
  version: meta.version,
  description: meta.description,
  license: meta.license,
  repository: meta.repository,
  homepage: meta.homepage,
  bugs: meta.bugs,
  keywords: meta.keywords,
  type: 'commonjs',
  main: './node/rotkit.cjs',
  module: './web/rotkit.js',
  types: './node/rotkit.d.ts',
  exports: {
    '.': {
      node: {
        import: { types: './web/rotkit.d.ts', default: './node/rotkit.mjs' },
        require: { types: './node/rotkit.d.ts', default: './node/rotkit.cjs' },
      },
      types: './web/rotkit.d.ts',
      default: './web/rotkit.js',
    },
    './web': {
      node: {
        require: { types: './node/rotkit.d.ts', default: './node/rotkit.cjs' },
        import: { types: './web/rotkit.d.ts', default: './web/rotkit.js' },
      },
      types: './web/rotkit.d.ts',
      default: './web/rotkit.js',
    },
    './rotkit_bg.wasm': './web/rotkit_bg.wasm',
    './web/rotkit_bg.wasm': './web/rotkit_bg.wasm',
    './package.json': './package.json',
  },
  files: ['node/', 'web/', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
  sideEffects: ['./node/rotkit_raw.js'],
  engines: { node: '>=18' },
};
writeFileSync(join(out, 'package.json'), JSON.stringify(pkg, null, 2) + '\n');

// The ESM entry names every export of the CommonJS build, so that import
// and require share one wasm instance and one set of classes.
const names = Object.keys(createRequire(import.meta.url)(join(out, 'node', 'rotkit.cjs')))
  .filter((n) => n !== 'default' && n !== '__esModule')
  .sort();
writeFileSync(
  join(out, 'node', 'rotkit.mjs'),
  `// Node ES module entry: the CommonJS build's exports by name.\n` +
    `import { createRequire } from 'node:module';\n` +
    `const rotkit = createRequire(import.meta.url)('./rotkit.cjs');\n` +
    `export const { ${names.join(', ')} } = rotkit;\n` +
    `export default rotkit.default;\n`,
);

