// Assembles the npm package from the optimized wasm and the hand-written
// JavaScript layer in js/:
//   pkg/node/rotkit.cjs  CommonJS for Node: js/rotkit.js plus js/load-node.cjs
//                        (loads the .wasm synchronously: no init call)
//   pkg/node/rotkit.mjs  ES module for Node: the same exports by name
//   pkg/web/rotkit.js    ES module for browsers and bundlers: js/rotkit.js
//                        plus js/load-web.js (await init() fetches
//                        rotkit_bg.wasm next to it, or initSync(bytes)),
//                        minified (by rolldown's oxc minifier), since
//                        browsers download it
// and one package.json whose exports map sends each environment to its
// build. Usage: node scripts/assemble-package.mjs <rotkit_bg.wasm> <out>
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { minifySync } from 'rolldown/experimental';

const [wasmFile, out] = process.argv.slice(2).map((p) => resolve(p));
const root = resolve(import.meta.dirname, '..');
const meta = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const source = (file) => readFileSync(join(root, 'js', file), 'utf8');

// The API module may only export declarations (`export class X`,
// `export function f`), so that the CommonJS build can drop the keyword and
// list the names; anything else fails the build.
const api = source('rotkit.js');
const names = [...api.matchAll(/^export (?:class|function) (\w+)/gm)].map((m) => m[1]).sort();
const otherExports = api.split('\n').filter((l) => /^\s*export\b/.test(l) && !/^export (class|function) \w+/.test(l));
if (otherExports.length) {
  console.error(`assemble-package: js/rotkit.js: unsupported export form:\n${otherExports.join('\n')}`);
  process.exit(1);
}

mkdirSync(join(out, 'node'), { recursive: true });
mkdirSync(join(out, 'web'), { recursive: true });
writeFileSync(
  join(out, 'node/rotkit.cjs'),
  `'use strict';\n${api.replace(/^export (class|function) /gm, '$1 ')}\n${source('load-node.cjs')}\n` +
    `module.exports = { ${names.join(', ')} };\n`,
);
const web = minifySync('rotkit.js', `${api}\n${source('load-web.js')}`, { module: true, compress: true, mangle: true });
if (web.errors.length) {
  console.error(`assemble-package: minifying the web build failed: ${web.errors.map((e) => e.message).join('; ')}`);
  process.exit(1);
}
writeFileSync(join(out, 'web/rotkit.js'), `/* rotkit ${meta.version} | MIT OR Apache-2.0 | source: js/rotkit.js */\n${web.code}`);
const types = source('rotkit.d.ts');
writeFileSync(join(out, 'node/rotkit.d.ts'), types);
writeFileSync(join(out, 'web/rotkit.d.ts'), types + source('load-web.d.ts'));
copyFileSync(wasmFile, join(out, 'node/rotkit_bg.wasm'));
copyFileSync(wasmFile, join(out, 'web/rotkit_bg.wasm'));
for (const file of ['README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE']) {
  copyFileSync(join(root, file), join(out, file));
}

// The ESM wrapper names every export of the CommonJS build, so
// `import { Rotation } from 'rotkit'` works in Node without an init call.
writeFileSync(
  join(out, 'node/rotkit.mjs'),
  `// Node ES module entry: the CommonJS build's exports by name.\n` +
    `import { createRequire } from 'node:module';\n` +
    `const rotkit = createRequire(import.meta.url)('./rotkit.cjs');\n` +
    `export const { ${names.join(', ')} } = rotkit;\n` +
    `export default rotkit;\n`,
);
writeFileSync(join(out, 'web/package.json'), JSON.stringify({ type: 'module' }, null, 2) + '\n');

const pkg = {
  name: meta.name,
  version: meta.version,
  description: meta.description,
  license: meta.license,
  repository: meta.repository,
  homepage: meta.homepage,
  bugs: meta.bugs,
  keywords: meta.keywords,
  main: './node/rotkit.cjs',
  module: './web/rotkit.js',
  types: './node/rotkit.d.ts',
  exports: {
    '.': {
      node: {
        types: './node/rotkit.d.ts',
        import: './node/rotkit.mjs',
        require: './node/rotkit.cjs',
      },
      types: './web/rotkit.d.ts',
      default: './web/rotkit.js',
    },
    './web': { types: './web/rotkit.d.ts', default: './web/rotkit.js' },
    './web/rotkit_bg.wasm': './web/rotkit_bg.wasm',
    './package.json': './package.json',
  },
  files: ['node/', 'web/', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
  sideEffects: false,
  engines: { node: '>=16.4' },
};
writeFileSync(join(out, 'package.json'), JSON.stringify(pkg, null, 2) + '\n');
