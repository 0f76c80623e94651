// Assembles the npm package from wasm-pack's builds (the generated glue,
// declarations and optimized wasm for `--target web` and `--target nodejs`,
// each for the conversions and for the toolkit) and the façade (js/: the
// entries index.js and toolkit.js over shared internal modules):
//   pkg/web/rotkit.js    ES module for browsers, bundlers and workers: the
//                        façade and the web glue in one file, minified
//                        (rolldown); `await init()` fetches rotkit_bg.wasm
//                        next to it
//   pkg/node/rotkit.cjs  CommonJS for Node: the façade over the nodejs glue
//                        (pkg/node/rotkit_raw.js), which loads the wasm
//                        synchronously, so no init() is needed
//   pkg/node/rotkit.mjs  ES module for Node: the CommonJS build's exports
//                        by name (one instance for import and require)
//   pkg/{web,node}/toolkit/  the same for `rotkit/toolkit` (js/toolkit.js
//                        over rotkit_toolkit_bg.wasm)
// and the declarations: tsc's from the façade's JSDoc (which it also
// type-checks, strictly) and wasm-bindgen's from the Rust doc comments.
// Usage: node scripts/assemble-package.mjs <wasm-pack out dir> <package dir>
import { execFileSync } from 'node:child_process';
import { copyFileSync, cpSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { rolldown } from 'rolldown';

const [rawDir, out] = process.argv.slice(2).map((p) => resolve(p));
const root = resolve(import.meta.dirname, '..');
const meta = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const stage = join(root, 'build', 'stage');
const tsc = join(root, 'node_modules', '.bin', 'tsc');

/**
 * One entry of the package: `rotkit` (js/index.js over the conversions'
 * wasm) or `rotkit/toolkit` (js/toolkit.js over the toolkit's wasm, which
 * has every export of the first and more). `dir` is where its files go
 * inside web/ and node/.
 */
const entries = [
  { source: 'index.js', wasm: 'rotkit', dir: '' },
  { source: 'toolkit.js', wasm: 'rotkit_toolkit', dir: 'toolkit' },
];

/** Stages the façade over wasm-pack's `target` glue and type-checks it, emitting declarations. */
function staged(entry, target) {
  const dir = join(stage, `${target}-${entry.wasm}`);
  rmSync(dir, { recursive: true, force: true });
  cpSync(join(root, 'js'), dir, { recursive: true });
  const glue = join(rawDir, entry.dir === '' ? target : `${target}-toolkit`);
  for (const [from, to] of [[`${entry.wasm}.js`, 'rotkit_raw.js'], [`${entry.wasm}.d.ts`, 'rotkit_raw.d.ts']]) {
    copyFileSync(join(glue, from), join(dir, to));
  }
  const types = join(dir, 'types');
  try {
    execFileSync(tsc, [
      '--allowJs', '--checkJs', '--strict', '--declaration', '--emitDeclarationOnly', '--skipLibCheck',
      '--target', 'es2022', '--module', 'esnext', '--moduleResolution', 'bundler',
      '--lib', 'es2022,dom,esnext.disposable', '--outDir', types, join(dir, entry.source),
    ], { stdio: 'pipe', encoding: 'utf8' });
  } catch (e) {
    console.error(`assemble-package: js/${entry.source} does not type-check against the ${target} glue:\n${e.stdout}${e.stderr}`);
    process.exit(1);
  }
  return { dir, glue, types };
}

rmSync(out, { recursive: true, force: true });
const banner = `/* rotkit ${meta.version} | MIT OR Apache-2.0 | source: js/, src/wasm/ */`;
// Both declare `[Symbol.dispose]`, which TypeScript knows only with the
// esnext.disposable lib: the directive brings it for every consumer (tsc
// does not keep the façade's own directive in its output).
const disposable = '/// <reference lib="esnext.disposable" />\n';

/**
 * `d` without the static `#private` members tsc writes into declarations
 * emitted from JavaScript as `static "__#private@#name"` (microsoft/TypeScript
 * #52127): a public-looking member that exists nowhere at run time. Each
 * goes with the doc comment just above it; the class keeps its `#private;`
 * brand where it has private instance fields. @param {string} d
 */
function withoutPrivateStatics(d) {
  const lines = d.split('\n');
  const kept = [];
  for (const line of lines) {
    if (!/^\s*static "__#private@/.test(line)) {
      kept.push(line);
      continue;
    }
    if (/^\s*\*\/\s*$|^\s*\/\*\*.*\*\/\s*$/.test(kept.at(-1) ?? '')) {
      while (!/^\s*\/\*\*/.test(kept.at(-1) ?? '/**')) kept.pop();
      kept.pop();
    }
  }
  return kept.join('\n');
}
/**
 * The glue's declarations to ship for both builds: the nodejs glue's. The
 * web glue's are the same followed by those of wasm-bindgen's loader
 * (`default`, `initSync`), whose `InitInput` names DOM types (`RequestInfo`,
 * `BufferSource`, `WebAssembly.Module`): a project without the DOM library
 * under bundler resolution, which picks web/, did not compile. No one
 * imports the web glue (it is bundled into rotkit.js): its loader is what
 * the façade's `init`/`initSync` call, and they are typed by their JSDoc
 * with no DOM type.
 */
function glueDeclarations(web, node) {
  const [webTypes, nodeTypes] = [web, node].map((s) => readFileSync(join(s.dir, 'rotkit_raw.d.ts'), 'utf8'));
  if (!webTypes.startsWith(nodeTypes)) {
    console.error(`assemble-package: the web glue's declarations (${web.glue}) are no longer the nodejs glue's and its loader's`);
    process.exit(1);
  }
  return nodeTypes;
}

/**
 * The façade's declarations, one per module under its own name (modules
 * import each other's types), the entry's re-exported by rotkit.d.ts, and
 * the glue's (`glue`); for Node, also the ES module entry's (`nodeEsm`).
 */
function declarations(s, entry, into, nodeEsm, glue) {
  for (const file of readdirSync(s.types, { recursive: true })) {
    const name = String(file);
    if (!name.endsWith('.d.ts')) continue;
    const to = join(into, name);
    mkdirSync(dirname(to), { recursive: true });
    writeFileSync(to, disposable + withoutPrivateStatics(readFileSync(join(s.types, name), 'utf8')));
  }
  const module = `./${entry.source}`;
  writeFileSync(join(into, 'rotkit.d.ts'), `${disposable}export * from '${module}';\nexport { default } from '${module}';\n`);
  // The Node ES module entry (rotkit.mjs) re-exports the CommonJS build:
  // its types are that build's too, as an ES module's, so that a program
  // mixing import and require sees one Rotation class, as at run time.
  if (nodeEsm) writeFileSync(join(into, 'rotkit.d.mts'), `${disposable}export * from '${module}';\nimport { init } from '${module}';\nexport default init;\n`);
  writeFileSync(join(into, 'rotkit_raw.d.ts'), disposable + glue);
}

/** The names a CommonJS build exports. @param {string} file */
const exportNames = (file) =>
  Object.keys(createRequire(import.meta.url)(file))
    .filter((n) => n !== 'default' && n !== '__esModule')
    .sort();

for (const entry of entries) {
  const web = staged(entry, 'web');
  const node = staged(entry, 'nodejs');
  const webOut = join(out, 'web', entry.dir);
  const nodeOut = join(out, 'node', entry.dir);
  mkdirSync(webOut, { recursive: true });
  mkdirSync(nodeOut, { recursive: true });
  const webBundle = await rolldown({ input: join(web.dir, entry.source), platform: 'browser', logLevel: 'warn' });
  // Without the minifier's `@__PURE__` marks: nearly all are inside
  // functions, where no bundler reads them, and they cost a browser 33
  // bytes of gzip; the whole façade is reachable from any export anyway.
  await webBundle.write({ file: join(webOut, 'rotkit.js'), format: 'esm', minify: true, comments: { annotation: false }, banner });
  const nodeBundle = await rolldown({ input: join(node.dir, entry.source), platform: 'node', external: (id) => /rotkit_raw\.js$/.test(id), logLevel: 'warn' });
  // Strict, as the ES module source is: in sloppy mode a write into a frozen
  // `out` would be dropped silently instead of throwing.
  await nodeBundle.write({ file: join(nodeOut, 'rotkit.cjs'), format: 'cjs', banner: `${banner}\n'use strict';`, exports: 'named' });
  // One .wasm per entry, in web/: the nodejs target's is the same bytes
  // (one cargo build and wasm-opt run each), so its glue reads web/'s
  // rather than the package carrying a second copy (312 KB unpacked).
  const wasm = `${entry.wasm}_bg.wasm`;
  if (!readFileSync(join(web.glue, wasm)).equals(readFileSync(join(node.glue, wasm)))) {
    throw new Error(`${wasm}: the web and nodejs builds differ, so node/ cannot read web/'s`);
  }
  copyFileSync(join(web.glue, wasm), join(webOut, wasm));
  const ownPath = `const wasmPath = \`\${__dirname}/${wasm}\`;`;
  const nodeGlue = readFileSync(join(node.dir, 'rotkit_raw.js'), 'utf8');
  if (!nodeGlue.includes(ownPath)) throw new Error(`${node.dir}/rotkit_raw.js: no \`${ownPath}\` to point at web/'s ${wasm}`);
  writeFileSync(join(nodeOut, 'rotkit_raw.js'), nodeGlue.replace(ownPath, `const wasmPath = \`\${__dirname}/${entry.dir === '' ? '../web' : `../../web/${entry.dir}`}/${wasm}\`;`));
  const glue = glueDeclarations(web, node);
  declarations(web, entry, webOut, false, glue);
  declarations(node, entry, nodeOut, true, glue);
}

// web/ is an ES module scope. Its main and types are for resolvers that do
// not read the exports map (TypeScript's node10 resolution, older bundlers),
// so that `rotkit/web` reaches the web build and its declarations there too.
writeFileSync(join(out, 'web', 'package.json'), JSON.stringify({ type: 'module', main: './rotkit.js', types: './rotkit.d.ts' }, null, 2) + '\n');
// `rotkit/toolkit` for resolvers that do not read the exports map
// (TypeScript's node10 resolution): a directory with a package.json that
// points at the Node build.
mkdirSync(join(out, 'toolkit'), { recursive: true });
writeFileSync(join(out, 'toolkit', 'package.json'), JSON.stringify({ main: '../node/toolkit/rotkit.cjs', types: '../node/toolkit/rotkit.d.ts' }, null, 2) + '\n');
for (const file of ['README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE']) copyFileSync(join(root, file), join(out, file));

// The exports map. The package root (and everything outside web/) is
// CommonJS, said outright ("type": "commonjs") rather than left for Node to
// detect. `rotkit/toolkit` is the same API and more, over its own wasm
// (the two entries are separate instances: use one of them). `rotkit/web` is the web build for whoever imports it; a CommonJS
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
        import: { types: './node/rotkit.d.mts', default: './node/rotkit.mjs' },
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
    './toolkit': {
      node: {
        import: { types: './node/toolkit/rotkit.d.mts', default: './node/toolkit/rotkit.mjs' },
        require: { types: './node/toolkit/rotkit.d.ts', default: './node/toolkit/rotkit.cjs' },
      },
      types: './web/toolkit/rotkit.d.ts',
      default: './web/toolkit/rotkit.js',
    },
    './rotkit_bg.wasm': './web/rotkit_bg.wasm',
    './web/rotkit_bg.wasm': './web/rotkit_bg.wasm',
    './toolkit/rotkit_toolkit_bg.wasm': './web/toolkit/rotkit_toolkit_bg.wasm',
    './package.json': './package.json',
  },
  files: ['node/', 'web/', 'toolkit/', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
  sideEffects: ['./node/rotkit_raw.js', './node/toolkit/rotkit_raw.js'],
  engines: { node: '>=18' },
};
writeFileSync(join(out, 'package.json'), JSON.stringify(pkg, null, 2) + '\n');

// Once package.json says the package root is CommonJS, so the builds can be required:
for (const entry of entries) {
  const nodeOut = join(out, 'node', entry.dir);
  // The ESM entry names every export of the CommonJS build, so that import
  // and require share one wasm instance and one set of classes.
  const names = exportNames(join(nodeOut, 'rotkit.cjs'));
  writeFileSync(
    join(nodeOut, 'rotkit.mjs'),
    `// Node ES module entry: the CommonJS build's exports by name.\n` +
      `import { createRequire } from 'node:module';\n` +
      `const rotkit = createRequire(import.meta.url)('./rotkit.cjs');\n` +
      `export const { ${names.join(', ')} } = rotkit;\n` +
      `export default rotkit.default;\n`,
  );
}
