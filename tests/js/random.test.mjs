// Random rotations from JavaScript: reproducible from a seed (the values
// below are part of the API: SplitMix64 and Shoemake's method, documented
// in src/random.rs, whose tests prove the distribution uniform), the single
// and the batch form agree, and bad arguments name themselves. The same
// values are pinned natively in tests/random.rs: the bits do not depend on
// the platform.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { Rotation, randomQuaternions } = require('../../pkg');

test('a seed gives the same rotations, now and in later versions', () => {
  assert.deepEqual(Rotation.random({ seed: 42 }).toQuaternion(), [0.42907345702591587, 0.27263728597535264, -0.5518229749341014, 0.6611023242333227]);
  assert.deepEqual(Array.from(randomQuaternions(2, { seed: 42 }).subarray(4)), [0.1916708890748631, 0.7868110025651738, 0.5371208118067583, 0.23599141943656873]);
  assert.deepEqual(randomQuaternions(1000, { seed: 9 }), randomQuaternions(1000, { seed: 9 }));
  assert.notDeepEqual(randomQuaternions(10, { seed: 9 }), randomQuaternions(10, { seed: 10 }));
});

test('the batch is the single rotation first, canonical and unit, in either order', () => {
  for (const seed of [0, 1, 2 ** 53 - 1]) {
    const q = randomQuaternions(3, { seed });
    assert.deepEqual(Array.from(q.subarray(0, 4)), Rotation.random({ seed }).toQuaternion());
    const first = randomQuaternions(3, { seed, scalarFirst: true });
    for (let i = 0; i < 3; i++) {
      assert.deepEqual(Array.from(first.subarray(4 * i, 4 * i + 4)), [q[4 * i + 3], q[4 * i], q[4 * i + 1], q[4 * i + 2]]);
      assert.ok(q[4 * i + 3] >= 0);
      assert.ok(Math.abs(Math.hypot(...q.subarray(4 * i, 4 * i + 4)) - 1) < 6e-16);
    }
  }
  assert.equal(randomQuaternions(0).length, 0);
  assert.notDeepEqual(Rotation.random().toQuaternion(), Rotation.random().toQuaternion(), 'unseeded calls differ');
});

test('bad arguments are TypeErrors or RangeErrors naming them', () => {
  const cases = [
    [() => Rotation.random({ seed: -1 }), RangeError, /^opts\.seed must be a whole number/],
    [() => Rotation.random({ seed: 1.5 }), RangeError, /^opts\.seed/],
    [() => Rotation.random({ seed: 2 ** 53 }), RangeError, /^opts\.seed/],
    [() => Rotation.random({ seed: '1' }), TypeError, /^opts\.seed must be a number/],
    [() => Rotation.random({ sead: 1 }), TypeError, /did you mean 'seed'/],
    [() => randomQuaternions(-1), RangeError, /^n must be a whole number/],
    [() => randomQuaternions('3'), TypeError, /^n must be a number/],
    [() => randomQuaternions(2 ** 24 + 1), RangeError, /^n must be a whole number/],
  ];
  for (const [f, Kind, message] of cases) assert.throws(f, (e) => e instanceof Kind && message.test(e.message), String(f));
});
