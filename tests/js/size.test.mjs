// What a browser downloads: the web build's .wasm plus its JS glue, gzip -9.
// Issue #4 sets the goal at 30 KB; rotkit is not there yet (see README,
// "Size"), so this test holds the line where it is and fails on growth.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const BUDGET = 64 * 1024;
const GOAL = 30 * 1024;

test(`web build, wasm + glue, gzip -9, stays within ${BUDGET / 1024} KB (goal ${GOAL / 1024} KB)`, () => {
  const size = (f) => gzipSync(readFileSync(new URL(`../../pkg/web/${f}`, import.meta.url)), { level: 9 }).length;
  const wasm = size('rotkit_bg.wasm');
  const glue = size('rotkit.js');
  console.log(`# size: wasm ${(wasm / 1024).toFixed(1)} KB + glue ${(glue / 1024).toFixed(1)} KB = ${((wasm + glue) / 1024).toFixed(1)} KB gzip -9`);
  assert.ok(wasm + glue <= BUDGET, `${wasm + glue} bytes`);
});
