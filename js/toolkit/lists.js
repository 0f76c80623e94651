// Reading the lists the toolkit's functions take: vectors (an array of
// 3-vectors, or a typed array of 3 numbers each) and weights (an array or
// typed array of numbers), each length and element read once. Internal.

import { raise, reading, readInto, realLength, typedKind, typeName, numbers } from '../arguments.js';
import { notWhole } from '../buffers.js';

/**
 * The vectors of `v` as numbers to copy into wasm memory, and their count:
 * a Float64Array or Float32Array of 3 numbers per vector as it is (its
 * real length), or an array of 3-vectors (arrays or typed arrays) read
 * into a new Float64Array, every length and element once.
 * @param {unknown} v @param {string} param
 * @returns {{ array: Float64Array | Float32Array, count: number }}
 */
export function vectorsOf(v, param) {
  return reading(param, () => {
    const kind = typedKind(v);
    if (kind === 'Float64Array' || kind === 'Float32Array') {
      const array = /** @type {Float64Array | Float32Array} */ (v);
      const len = realLength(array, param);
      if (len % 3 !== 0) throw notWhole(param, len, 3);
      return { array, count: len / 3 };
    }
    if (!Array.isArray(v)) throw raise('vectorList', { param, got: typeName(v) });
    const list = /** @type {unknown[]} */ (v);
    const n = arrayLength(list, param);
    const out = newNumbers(3 * n, param);
    for (let i = 0; i < n; i++) {
      const p = numbers(list[i], 3, `${param}[${i}]`);
      out[3 * i] = p[0];
      out[3 * i + 1] = p[1];
      out[3 * i + 2] = p[2];
    }
    return { array: out, count: n };
  });
}

/** What `weightsOf` gives where there are no weights. */
export const NO_WEIGHTS = Object.freeze({ array: undefined, count: 0 });

/**
 * The weights `w` (already checked by the option set to be an array,
 * Float64Array or Float32Array) as numbers to copy into wasm memory: a
 * typed array as it is (with its real length), an array read into a new Float64Array, each
 * element once and checked to be a number (the core checks the values).
 * @param {unknown} w @param {string} param
 * @returns {{ array: Float64Array | Float32Array, count: number }}
 */
export function weightsOf(w, param) {
  return reading(param, () => {
    const kind = typedKind(w);
    if (kind === 'Float64Array' || kind === 'Float32Array') {
      const array = /** @type {Float64Array | Float32Array} */ (w);
      return { array, count: realLength(array, param) };
    }
    const list = numberList(/** @type {unknown[]} */ (w), param);
    return { array: list, count: list.length };
  });
}

/**
 * The numbers of the array `list` in a new Float64Array, its length (at
 * most `max`) and each element read once, by index (no iterator a page
 * could have replaced), each checked to be a number.
 * @param {unknown[]} list @param {string} param @param {number} [max] @returns {Float64Array}
 */
export function numberList(list, param, max) {
  const n = arrayLength(list, param, max);
  const out = newNumbers(n, param);
  readInto(list, n, param, out, 0);
  return out;
}

/**
 * The `length` of the array `list`, read once: a whole number up to `max`
 * (an array's own always is; a Proxy's may be 2.5, NaN or a string), or a
 * RangeError naming `param.length`.
 * @param {unknown[]} list @param {string} param @param {number} [max]
 */
export function arrayLength(list, param, max = 2 ** 32 - 1) {
  const n = list.length;
  if (typeof n !== 'number' || !(n >= 0 && n <= max && n % 1 === 0)) {
    throw raise('wholeNumber', { param: `${param}.length`, max, got: typeof n === 'number' ? n : typeName(n) });
  }
  return n;
}

/** A new Float64Array of `n` numbers, or a RangeError naming `param` past the engine's limit. @param {number} n @param {string} param */
function newNumbers(n, param) {
  try {
    return new Float64Array(n);
  } catch {
    throw raise('listMemory', { param, bytes: 8 * n });
  }
}

/**
 * Checks that the typed array `v` still holds `len` numbers after the
 * other arguments were read (a getter of the caller's may have detached
 * or resized its buffer in between): a TypeError naming `param` if not.
 * Arrays read into new Float64Arrays cannot change and pass.
 * @param {Float64Array | Float32Array} v @param {number} len @param {string} param
 */
export function unchanged(v, len, param) {
  const now = realLength(v, param);
  if (now !== len) throw raise('unreadable', { param, reason: `its length changed from ${len} to ${now} while the other arguments were read` });
}
