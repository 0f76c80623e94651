// Memory past 2 GiB, in a fresh process (wasm memory never shrinks): batch
// buffers above the 2^31 address are seen through correct views (not
// negative offsets), a batch that does not fit is a RangeError (not a
// trap), and everything works afterwards.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const CHILD = String.raw`
const { Batch, convert } = require(process.argv[1]);
// 1.7 GB and 0.54 GB, then a batch that has to lie above 2 GiB. Items
// left at zero are refused as NaNs ({ invalid: 'nan' }).
const big = new Batch(2 ** 24, { from: 'quaternion', to: 'matrix' });
const mid = new Batch(2 ** 23, { from: 'quaternion', to: 'quaternion' });
const high = new Batch(2 ** 22, { from: 'quaternion', to: 'quaternion', invalid: 'nan' });
const input = high.input;
const report = { bigOffset: big.input.byteOffset, highOffset: input.byteOffset, memory: input.buffer.byteLength };
const last = 2 ** 22 - 1;
input.set([0, 0, 3, 3], 4 * last);
input.set([1, 0, 0, 0], 0);
high.run();
const out = high.output;
report.lastItem = Array.from(out.subarray(4 * last, 4 * last + 4));
report.firstItem = Array.from(out.subarray(0, 4));
// Far more than wasm32 can hold: refused, not a trap.
try {
  new Batch(2 ** 24, { from: 'matrix', to: 'matrix' });
  report.refused = 'no';
} catch (e) {
  report.refused = e.constructor.name + ': ' + e.message;
}
high.free();
mid.free();
big.free();
const after = convert(new Float64Array([0, 0, 0, 1]), { from: 'quaternion', to: 'matrix' });
report.after = Array.from(after);
console.log(JSON.stringify(report));
`;

test('batches above 2 GiB of wasm memory work; one that cannot fit is a RangeError; the module works afterwards', { timeout: 120_000 }, () => {
  const out = execFileSync(process.execPath, ['-e', CHILD, fileURLToPath(new URL('../../pkg', import.meta.url))], { encoding: 'utf8', maxBuffer: 1 << 20 });
  const r = JSON.parse(out);
  assert.ok(r.highOffset > 2 ** 31, `the second batch lies above 2 GiB (offset ${r.highOffset})`);
  assert.ok(r.bigOffset > 0);
  assert.deepEqual(r.lastItem.slice(0, 2), [0, 0]);
  assert.ok(Math.abs(r.lastItem[2] - Math.SQRT1_2) < 2e-16 && Math.abs(r.lastItem[3] - Math.SQRT1_2) < 2e-16);
  assert.deepEqual(r.firstItem, [1, 0, 0, 0]);
  assert.match(r.refused, /^RangeError: capacity: not enough wasm memory for \d+ bytes$/);
  assert.deepEqual(r.after, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
});
