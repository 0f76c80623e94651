// What a browser downloads: the web build's .wasm plus its JS glue, gzip -9.
// Issue #4's limit is 30 KB; the size is deterministic, so any growth past
// it fails here. (Where the bytes go, and what was taken out to get under
// it, is in README "Speed and size".)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const LIMIT = 30 * 1024;

test(`web build, wasm + glue, gzip -9, is at most ${LIMIT / 1024} KB`, () => {
  const file = (f) => readFileSync(new URL(`../../pkg/web/${f}`, import.meta.url));
  const size = (f) => gzipSync(file(f), { level: 9 }).length;
  const wasm = size('rotkit_bg.wasm');
  const glue = size('rotkit.js');
  console.log(`# size: wasm ${(wasm / 1024).toFixed(1)} KB + glue ${(glue / 1024).toFixed(1)} KB = ${((wasm + glue) / 1024).toFixed(1)} KB gzip -9 (${wasm + glue} bytes)`);
  assert.ok(wasm + glue <= LIMIT, `${wasm + glue} bytes > ${LIMIT}`);
  // The module needs nothing from JavaScript: no imports (a panic path or
  // a libm call creeping in shows up in the size first, an import here).
  assert.deepEqual(WebAssembly.Module.imports(new WebAssembly.Module(file('rotkit_bg.wasm'))), []);
});
