// Assembles the npm package from wasm-pack's two builds:
//   pkg/node/rotkit.cjs  CommonJS for Node (loads the .wasm synchronously,
//                        so there is no init call)
//   pkg/node/rotkit.mjs  ES module for Node: the same exports by name
//   pkg/web/rotkit.js    ES module for browsers and bundlers: await init()
//                        (fetches rotkit_bg.wasm next to it) or initSync(bytes)
// and one package.json whose exports map sends each environment to its
// build. Usage: node scripts/assemble-package.mjs <wasm-pack builds> <out>
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

const [builds, out] = process.argv.slice(2).map((p) => resolve(p));
const root = resolve(import.meta.dirname, '..');
const meta = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));

mkdirSync(join(out, 'node'), { recursive: true });
mkdirSync(join(out, 'web'), { recursive: true });
const copy = (from, to) => copyFileSync(join(builds, from), join(out, to));
copy('node/rotkit.js', 'node/rotkit.cjs');
copy('node/rotkit_bg.wasm', 'node/rotkit_bg.wasm');
copy('node/rotkit.d.ts', 'node/rotkit.d.ts');
copy('web/rotkit.js', 'web/rotkit.js');
copy('web/rotkit_bg.wasm', 'web/rotkit_bg.wasm');
copy('web/rotkit.d.ts', 'web/rotkit.d.ts');
for (const file of ['README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE']) {
  copyFileSync(join(root, file), join(out, file));
}

// The ESM wrapper names every export of the CommonJS build, so
// `import { Rotation } from 'rotkit'` works in Node without an init call.
const names = Object.keys(createRequire(import.meta.url)(join(out, 'node/rotkit.cjs'))).sort();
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
