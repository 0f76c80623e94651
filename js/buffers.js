// Batch plumbing shared by the façade's typed-array functions: options of
// a conversion, input checks, and raw buffers that copy inputs into wasm
// memory, run one raw call and copy the results out. Internal.

import { raw, append, position, typedKind, typedBuffer, typedOffset, typedBytes, typedLength, typedSet, typedSubarray, mayShare, typeName, raise, refusal, ok, realLength, representationNames, strides, representations, outArea, inWasmMemory, checkSpecies, settle } from './arguments.js';

/**
 * The decoded conversion options: codes and flags for the raw calls.
 * @typedef {{ from: number, fromSeq: number, to: number, toSeq: number, degrees: boolean,
 *   scalarFirst: boolean, orthonormalize: boolean, invalid: boolean }} Conversion
 */

/**
 * What a Batch's views keep alive: its raw buffers, released by `free()` at
 * once (every view of wasm memory detached first if any view of them was
 * ever taken: `viewed`), or, once the Batch is garbage-collected, only when
 * no view of them (`views` counts the live ones) is reachable any more, so
 * that a view kept never writes into another object's memory.
 * @typedef {{ buffers: import('./rotkit_raw.js').Buffers | null, views: number, viewed: boolean, freed: boolean }} Holder
 */

/** @typedef {import('./rotkit_raw.js').EulerSequenceName} EulerSequenceName */

/** `Uint8Array` as it was at load, whatever a page later puts in its place. */
const Bytes = Uint8Array;
/** @typedef {Exclude<import('./rotkit_raw.js').RepresentationName, 'euler'>} NotEuler */
/**
 * The sequence options a conversion's two sides take, as `conversion`
 * checks them: each `'euler'` side its own `fromSeq` / `toSeq` or else
 * `seq`; `seq` only where some Euler side has no sequence of its own;
 * `fromSeq` / `toSeq` only on an Euler side.
 * @typedef {{ readonly from: NotEuler, readonly to: NotEuler, readonly seq?: undefined, readonly fromSeq?: undefined, readonly toSeq?: undefined }
 *   | ({ readonly from: 'euler', readonly to: NotEuler, readonly toSeq?: undefined }
 *     & ({ readonly seq: EulerSequenceName, readonly fromSeq?: undefined } | { readonly seq?: undefined, readonly fromSeq: EulerSequenceName }))
 *   | ({ readonly from: NotEuler, readonly to: 'euler', readonly fromSeq?: undefined }
 *     & ({ readonly seq: EulerSequenceName, readonly toSeq?: undefined } | { readonly seq?: undefined, readonly toSeq: EulerSequenceName }))
 *   | ({ readonly from: 'euler', readonly to: 'euler' }
 *     & ({ readonly seq: EulerSequenceName, readonly fromSeq?: EulerSequenceName, readonly toSeq?: undefined }
 *       | { readonly seq: EulerSequenceName, readonly fromSeq?: undefined, readonly toSeq?: EulerSequenceName }
 *       | { readonly seq?: undefined, readonly fromSeq: EulerSequenceName, readonly toSeq: EulerSequenceName }))} EulerSides
 */
/**
 * `gimbalLock` only for Euler output, as `conversion` checks it.
 * @typedef {{ readonly to: 'euler' } | { readonly to: NotEuler, readonly gimbalLock?: undefined }} GimbalLockSide
 */
/**
 * The options of a conversion from `F` to `T`: `Refined` (only the options those two sides take)
 * where the type checker knows both sides, `Fields` (every option, checked when called) where
 * one is any `RepresentationName`, as in a helper generic over representations.
 * @template {import('./rotkit_raw.js').RepresentationName} F
 * @template {import('./rotkit_raw.js').RepresentationName} T
 * @template Fields
 * @template Refined
 * @typedef {{ readonly from: F, readonly to: T } & (import('./rotkit_raw.js').RepresentationName extends F ? Fields
 *   : import('./rotkit_raw.js').RepresentationName extends T ? Fields : Refined)} OptionsFor
 */

/**
 * The conversion `o` (decoded options) describes; nothing given may go
 * unused.
 * @param {Record<string, any>} o @param {string} param
 * @returns {Conversion}
 */
export function conversion(o, param) {
  representations();
  const EULER = position(/** @type {string[]} */ (representationNames), 'euler');
  /** @param {number} rep @param {string} key */
  const seqOf = (rep, key) => {
    if (rep !== EULER) {
      if (o[key] !== undefined) throw raise('optionUnused', { param, key, why: `opts.${key === 'fromSeq' ? 'from' : 'to'} is not 'euler'` });
      return 0;
    }
    const code = o[key] ?? o.seq;
    if (code === undefined) throw raise('optionSequence', { param, key });
    return code;
  };
  const fromSeq = seqOf(o.from, 'fromSeq');
  const toSeq = seqOf(o.to, 'toSeq');
  // seq is for an Euler side without a sequence of its own.
  const fromEuler = o.from === EULER, toEuler = o.to === EULER;
  if (o.seq !== undefined && (!fromEuler || o.fromSeq !== undefined) && (!toEuler || o.toSeq !== undefined)) {
    const why = !fromEuler && !toEuler ? "neither side is 'euler'"
      : fromEuler && toEuler ? 'opts.fromSeq and opts.toSeq are both given'
        : `opts.${fromEuler ? 'fromSeq' : 'toSeq'} is given`;
    throw raise('optionUnused', { param, key: 'seq', why });
  }
  if (o.gimbalLock !== undefined && o.to !== EULER) {
    throw raise('optionUnused', { param, key: 'gimbalLock', why: "gimbal lock is reported only for opts.to = 'euler'" });
  }
  return {
    from: o.from,
    fromSeq,
    to: o.to,
    toSeq,
    degrees: o.degrees === true,
    scalarFirst: o.scalarFirst === true,
    orthonormalize: o.orthonormalize === true,
    invalid: o.invalid === true,
  };
}

/**
 * `v`, a Float64Array or Float32Array, and its real length (an object: an
 * array destructured would go through an iterator a page may replace); for
 * anything else the TypeError `id` names `param` (the toolkit's readers that
 * also take arrays say so in theirs).
 * @param {unknown} v @param {string} param @param {string} [id]
 * @returns {{ array: Float64Array | Float32Array, length: number }}
 */
export function typedNumbers(v, param, id = 'typedArray') {
  const kind = typedKind(v);
  if (kind !== 'Float64Array' && kind !== 'Float32Array') throw raise(id, { param, got: typeName(v) });
  const array = /** @type {Float64Array | Float32Array} */ (v);
  return { array, length: realLength(array, param) };
}

/**
 * New raw buffers, or a RangeError naming `param` where wasm memory cannot
 * hold them.
 * @param {number} input @param {number} output @param {number} lock @param {string} param
 */
export function allocate(input, output, lock, param) {
  outArea();
  settle();
  checkSpecies(param);
  const buffers = raw.Buffers.allocate(input, output, lock);
  if (buffers === undefined) {
    throw raise('memory', { param, bytes: 8 * (input + output) + lock });
  }
  return buffers;
}

/**
 * Refuses `out` and `lock` where they are views of rotkit's own memory (a
 * Batch's buffers), which the call may grow, and so detach them, or where
 * they overlap, so that the flags would overwrite bytes of the results.
 * @param {Float64Array | undefined} out @param {Uint8Array | undefined} lock
 */
function refuseMemoryViews(out, lock) {
  if (out !== undefined && inWasmMemory(out)) throw raise('memoryView', { param: 'opts.out' });
  if (lock !== undefined && inWasmMemory(lock)) throw raise('memoryView', { param: 'opts.gimbalLock' });
  if (out !== undefined && lock !== undefined && sharesBytes(out, lock)) {
    throw raise('overlap', { param: 'opts.gimbalLock', other: 'opts.out' });
  }
}

/**
 * Whether the typed array `v` and the view `w`, which the call writes, have
 * bytes in common. Where their buffers may be one memory (one buffer, or two
 * SharedArrayBuffer objects that are, one posted to a worker and back) and
 * their ranges overlap by offset, a byte of both, written through `w` and
 * read through `v` (then set back), tells.
 * @param {ArrayBufferView} v @param {ArrayBufferView} w
 */
function sharesBytes(v, w) {
  const a = typedBuffer(v), b = typedBuffer(w);
  const vAt = typedOffset(v), wAt = typedOffset(w);
  const at = vAt > wAt ? vAt : wAt;
  if (!mayShare(a, b) || at >= vAt + typedBytes(v) || at >= wAt + typedBytes(w)) return false;
  const x = new Bytes(a, at, 1), y = new Bytes(b, at, 1);
  const kept = y[0];
  y[0] = ~x[0];
  const one = x[0] === y[0];
  y[0] = kept;
  return one;
}

/**
 * Runs `call` on new raw buffers holding copies of `inputs` (real lengths
 * `lens`), with room for `outLen` results and `lockLen` gimbal-lock bytes;
 * returns the results in `out` or a new Float64Array (and the flags in
 * `lock`). The inputs are copied with `TypedArray.prototype.set`, which
 * reads their real contents, whatever `length` they claim.
 * @param {(Float64Array | Float32Array)[]} inputs @param {number[]} lens
 * @param {number} outLen @param {Float64Array | undefined} outOpt @param {Uint8Array | undefined} lock
 * @param {number} lockLen
 * @param {string} param @param {(b: import('./rotkit_raw.js').Buffers) => number} call @param {string | Record<string, string>} prefix
 * @returns {Float64Array}
 */
export function withBuffers(inputs, lens, outLen, outOpt, lock, lockLen, param, call, prefix) {
  refuseMemoryViews(outOpt, lock);
  // Inputs that are views of rotkit's own memory (a Batch's buffers) are
  // copied first: the allocation below may grow that memory and detach them.
  // By index, not map/reduce/forEach, which a page may have replaced.
  /** @type {(Float64Array | Float32Array)[]} */
  const sources = [];
  let total = 0;
  for (let i = 0; i < inputs.length; i++) {
    append(sources, outsideWasm(inputs[i]));
    total += lens[i];
  }
  const buffers = allocate(total, outLen, lock === undefined ? 0 : lockLen, param);
  try {
    const input = buffers.input();
    let at = 0;
    for (let i = 0; i < sources.length; i++) {
      typedSet(input, sources[i], at);
      at += lens[i];
    }
    ok(call(buffers), prefix);
    // The caller's arrays are filled by TypedArray.prototype.set itself: a
    // `set` of their own (a subclass's) would be handed views on wasm
    // memory that is released below and reused by later Batches.
    const output = buffers.output();
    if (lock !== undefined) typedSet(lock, buffers.lock());
    if (outOpt !== undefined) {
      typedSet(outOpt, output);
      return outOpt;
    }
    return new Float64Array(output);
  } finally {
    buffers.free();
  }
}

/**
 * `view` (`opts.out` or `opts.gimbalLock`, named `param`), which must hold
 * exactly `len` items where it is given.
 * @template {ArrayBufferView | undefined} T @param {T} view @param {number} len @param {string} param
 * @returns {T}
 */
export function outOption(view, len, param) {
  if (view !== undefined) {
    const have = realLength(view, param);
    if (have !== len) throw raise('length', { param, expected: len, len: have });
  }
  return view;
}

/**
 * The RangeError for a batch input that is not a whole number of items.
 * @param {string} param @param {number} len @param {number} stride
 */
export function notWhole(param, len, stride) {
  return raise('lengthMultiple', { param, len, expected: stride });
}

/** Items `convert` moves through wasm at a time. */
export const CHUNK = 4096;
/**
 * The buffers of `convert` and `randomQuaternions`, allocated at the first
 * call and kept: a chunk of
 * items (at most 9 numbers in and out each, 600 KB) stays in cache between
 * copying in, converting and copying out, and no call allocates in wasm.
 * @type {import('./rotkit_raw.js').Buffers | null}
 */
let chunkBuffers = null;

/** The chunk buffers, allocated at the first call that needs them. */
export function chunks() {
  settle();
  checkSpecies('input');
  if (chunkBuffers !== null) {
    try {
      chunkBuffers.check();
    } catch {
      // Held for good by a call that the stack ran out in, inside wasm
      // (see Buffers::check): every later call would fail. Left as they
      // are (they cannot be freed either); new ones are taken.
      chunkBuffers = null;
    }
  }
  if (chunkBuffers === null) chunkBuffers = allocate(9 * CHUNK, 9 * CHUNK, CHUNK, 'input');
  return chunkBuffers;
}

/**
 * The numbers of `array` as a plain view of them, which its chunks can be
 * taken from by `subarray` (`array`'s own would call its species: any code,
 * giving any numbers), or as a copy where `array` is a view of rotkit's own
 * memory (a Batch's buffers: allocating the chunk buffers may grow that
 * memory and detach it) or shares bytes with `out` or `lock` (the results
 * of a chunk written there could overwrite items of a later one).
 * @template {Float64Array | Float32Array} T @param {T} array
 * @param {ArrayBufferView} [out] @param {ArrayBufferView} [lock] @returns {T}
 */
export function outsideWasm(array, out, lock) {
  const buffer = typedBuffer(array);
  // Its class by its internal slot's name (Float64Array or Float32Array).
  const Kind = /** @type {Float64ArrayConstructor} */ (globalThis[/** @type {'Float64Array'} */ (typedKind(array))]);
  return /** @type {T} */ (
    /** @type {unknown} */ (
      inWasmMemory(array) || (out !== undefined && sharesBytes(array, out)) || (lock !== undefined && sharesBytes(array, lock))
        ? new Kind(array)
        : new Kind(/** @type {ArrayBuffer} */ (buffer), typedOffset(array), typedLength(array))
    )
  );
}

/**
 * Converts the `n` items of `array` as `c` says, a chunk at a time through
 * `chunkBuffers`, into `out` or a new Float64Array (flags into `lock`).
 * @param {Float64Array | Float32Array} array @param {number} n @param {Conversion} c
 * @param {Float64Array | undefined} out @param {Uint8Array | undefined} lock
 * @param {string} [param] what an item's refusal names (`input item 3: …`)
 * @returns {Float64Array}
 */
export function convertChunks(array, n, c, out, lock, param = 'input') {
  refuseMemoryViews(out, lock);
  const source = outsideWasm(array, out, lock);
  const b = chunks();
  const si = strides[c.from];
  const so = strides[c.to];
  let result = out;
  if (result === undefined) {
    try {
      result = new Float64Array(n * so);
    } catch {
      // Past the engine's typed-array limit: its RangeError names no parameter.
      throw raise('resultMemory', { param: 'convert', bytes: 8 * n * so });
    }
  }
  const input = b.input();
  const output = b.output();
  const flags = lock === undefined ? undefined : b.lock();
  for (let first = 0; first < n; first += CHUNK) {
    const k = Math.min(CHUNK, n - first);
    typedSet(input, typedSubarray(source, first * si, (first + k) * si));
    const status = b.convert(c.from, c.fromSeq, c.to, c.toSeq, c.degrees, c.scalarFirst, c.orthonormalize, c.invalid, k, flags !== undefined);
    if (status < 0) throw refusal(param, undefined, undefined, first);
    typedSet(result, typedSubarray(output, 0, k * so), first * so);
    if (flags !== undefined) typedSet(/** @type {Uint8Array} */ (lock), typedSubarray(flags, 0, k), first);
  }
  return result;
}
