// Reading and checking the caller's arguments for rotkit's façade: the raw
// layer's exports, typed-array accessors that cannot be fooled by an own
// `length` or a subclass, the errors built from the core's message
// templates, option decoding against the core's option sets, and the
// output area the raw exports write to. Internal: not a package entry.

import * as rawModule from './rotkit_raw.js';

/**
 * The raw layer's exports as a plain object, read once: a bundler's
 * CommonJS interop may present the module namespace through getters, one
 * call per property read (measured: 16% of a `fromQuaternion(q).toEuler()`
 * loop in the Node build).
 */
export const raw = /** @type {typeof rawModule} */ ({ ...rawModule });

const ownNames = Object.getOwnPropertyNames;
const getPrototypeOf = Object.getPrototypeOf;
const ownDescriptor = Object.getOwnPropertyDescriptor;
const TypedArray = getPrototypeOf(Int8Array);
const TypedArrayPrototype = TypedArray.prototype;
/** The getter of %TypedArray%.prototype[key] as a plain function of its receiver, bound now (a page that later replaces `Function.prototype.call` changes nothing). @param {PropertyKey} key */
const receiverOf = (key) =>
  /** @type {(v: unknown) => any} */ (Function.prototype.call.bind(/** @type {Function} */ (Object.getOwnPropertyDescriptor(TypedArrayPrototype, key)?.get)));
/** The real length of a typed array (not a `length` it may claim); throws for anything else. */
export const typedLength = /** @type {(v: unknown) => number} */ (receiverOf('length'));
/** The real byte offset of a typed array in its buffer. */
export const typedOffset = /** @type {(v: unknown) => number} */ (receiverOf('byteOffset'));
/** The real byte length of a typed array. */
export const typedBytes = /** @type {(v: unknown) => number} */ (receiverOf('byteLength'));
/** A typed array's class name from its internal slot, or undefined for anything else. */
export const typedKind = /** @type {(v: unknown) => string | undefined} */ (receiverOf(Symbol.toStringTag));
/** The real buffer of a typed array (not a `buffer` it may claim). */
export const typedBuffer = /** @type {(v: unknown) => ArrayBufferLike} */ (receiverOf('buffer'));
/** `TypedArray.prototype.set` and `subarray` as functions of the target, not what a subclass, the array itself or a later page script may define. */
export const typedSet = /** @type {(target: ArrayBufferView, source: ArrayLike<number>, offset?: number) => void} */ (
  Function.prototype.call.bind(TypedArrayPrototype.set)
);
/** `TypedArray.prototype.subarray` as a function of its receiver, for a Batch view's own `subarray`, whose caller picks the bounds. */
export const nativeSubarray = /** @type {<T extends ArrayBufferView>(v: T, begin?: number, end?: number) => T} */ (
  Function.prototype.call.bind(TypedArrayPrototype.subarray)
);
/** The typed-array classes the façade views numbers and flags with, taken now. */
const viewClasses = { Float64Array, Float32Array, Uint8Array };
/**
 * Elements `begin` … `end − 1` of `v` (within its length) as a new view of
 * the same memory, made by its class's constructor: `subarray` asks
 * `v.constructor[Symbol.species]`, which a page may set to any class that
 * views any memory.
 * @template {Float64Array | Float32Array | Uint8Array} T @param {T} v @param {number} begin @param {number} end @returns {T}
 */
export function typedSubarray(v, begin, end) {
  const View = viewClasses[/** @type {'Float64Array'} */ (typedKind(v))];
  return /** @type {T} */ (/** @type {unknown} */ (new View(typedBuffer(v), typedOffset(v) + begin * View.BYTES_PER_ELEMENT, end - begin)));
}
/**
 * `View` with its %TypedArray% and that one's `Symbol.species` getter, taken
 * now: each class's own, since a test runner's context (Jest's, Vitest's vm
 * pools) may hold another realm's `Uint8Array` beside its own `Float64Array`.
 * @param {Function} View
 */
const withBase = (View) => {
  const base = getPrototypeOf(View);
  return { View, base, species: ownDescriptor(base, Symbol.species)?.get };
};
const guardedViews = [withBase(Float64Array), withBase(Uint8Array)];
/**
 * Whether `Float64Array` and `Uint8Array` still make their own views:
 * wasm-bindgen's glue takes every string and view it passes as a
 * `subarray` of a view of the whole wasm memory, which asks their
 * `Symbol.species` (see `typedSubarray`), so a page that set it, or a
 * `constructor`, could choose the bytes of a sequence's name, of a
 * result's text or the memory a Batch's view shows. Read by descriptors,
 * which run no getter.
 */
function speciesIntact() {
  return makesOwn(guardedViews[0]) && makesOwn(guardedViews[1]);
}
/**
 * Whether `View`'s base and its species getter are still those taken at
 * load, and `View[Symbol.species]` and `View.prototype.constructor` are `View`.
 * @param {ReturnType<typeof withBase>} guarded
 */
const makesOwn = ({ View, base, species }) =>
  getPrototypeOf(View) === base && ownDescriptor(base, Symbol.species)?.get === species && !hasOwn.call(View, Symbol.species) && ownDescriptor(View.prototype, 'constructor')?.value === View;
export const hasOwn = Object.prototype.hasOwnProperty;
/** `ArrayBuffer.prototype.byteLength`'s getter, taken now: it throws for anything but an ArrayBuffer, whatever its prototype. */
const arrayBufferLength = Function.prototype.call.bind(/** @type {Function} */ (Object.getOwnPropertyDescriptor(ArrayBuffer.prototype, 'byteLength')?.get));
/** Whether `b` is no ArrayBuffer (so a SharedArrayBuffer). @param {ArrayBufferLike} b */
const shared = (b) => {
  try {
    arrayBufferLength(b);
    return false;
  } catch {
    return true;
  }
};
/**
 * Whether the buffers `a` and `b` may be one memory: the same object, or
 * both SharedArrayBuffers (two of those can be one memory, such as one
 * posted to a worker and back, and nothing tells them apart).
 * @param {ArrayBufferLike} a @param {ArrayBufferLike} b
 */
export const mayShare = (a, b) => a === b || (shared(a) && shared(b));
/**
 * `Array.prototype.slice` as a function of its receiver, bound now: numbers
 * `begin` … `end − 1` of a typed array as a new plain array, element by
 * element (defined, not assigned; `Array.from` would call the typed
 * array's iterator, which a page may replace).
 */
export const plainSlice = /** @type {(v: ArrayLike<number>, begin: number, end: number) => number[]} */ (
  Function.prototype.call.bind(Array.prototype.slice)
);
const ownKeys = Object.keys;
const parseJson = JSON.parse;
/** `Map`'s methods as functions of the map, taken now: a page's `Map.prototype.get` would otherwise choose the façade's cached sequences, options, messages and frames. */
export const mapGet = /** @type {<K, V>(m: Map<K, V>, key: K) => V | undefined} */ (Function.prototype.call.bind(Map.prototype.get));
export const mapSet = /** @type {<K, V>(m: Map<K, V>, key: K, value: V) => void} */ (Function.prototype.call.bind(Map.prototype.set));
const weakHas = /** @type {(s: WeakSet<object>, v: object) => boolean} */ (Function.prototype.call.bind(WeakSet.prototype.has));
const weakAdd = /** @type {(s: WeakSet<object>, v: object) => void} */ (Function.prototype.call.bind(WeakSet.prototype.add));
const defineProperty = Object.defineProperty;

/**
 * The index of `value` in `list`, or −1: `indexOf` by a loop, since a page
 * may have replaced `Array.prototype.indexOf`.
 * @template T @param {readonly T[]} list @param {T} value
 */
export function position(list, value) {
  for (let i = 0; i < list.length; i++) if (list[i] === value) return i;
  return -1;
}

/**
 * Appends `value` to the array `list` as its own element. (`push` and
 * `list[i] = value` run a setter that a page may have defined on
 * `Array.prototype` for that index, which would take the value.)
 * @template T @param {T[]} list @param {T} value
 */
export function append(list, value) {
  define(list, list.length, value);
}

/**
 * Sets `o[key]` to `value` as an own property, as an object literal does
 * (an assignment runs a setter a page may have defined on the prototype).
 * @param {object} o @param {PropertyKey} key @param {unknown} value
 */
export function define(o, key, value) {
  defineProperty(o, key, { value, writable: true, enumerable: true, configurable: true });
}

/** Whether the last `entries` walk met an array. */
let metArray = false;

/** The own entries of `v` (fields and elements, nested ones included). @param {unknown} v @returns {number} */
function entries(v) {
  if (typeof v !== 'object' || v === null) return 0;
  if (isArray(v)) metArray = true;
  const keys = ownKeys(v);
  let n = keys.length;
  for (let i = 0; i < keys.length; i++) n += entries(/** @type {Record<string, unknown>} */ (v)[keys[i]]);
  return n;
}

/**
 * `value`, an object or array the raw layer built with serde-wasm-bindgen
 * (src/wasm/object.rs), checked to hold every entry the core put in it
 * as the core gave it: serde-wasm-bindgen assigns them, so a setter on
 * `Object.prototype` or `Array.prototype` for one of their names or
 * indices takes the value (and may define another in its place), and a
 * read-only one there refuses it, silently in the glue's sloppy mode.
 * Either would leave it silently wrong: a TypeError naming `param` (the
 * function) then.
 * @template T @param {() => T} make what builds it @param {string} param @returns {T}
 */
export function built(make, param) {
  const before = prototypes();
  const value = inside(make);
  if (!whole(value, before)) throw raise('intercepted', { param });
  return value;
}

/**
 * Whether the page's prototypes leave values built by assignment alone:
 * `objects`, no setter on `Object.prototype`; `arrays`, `Array.prototype`
 * still on `Object.prototype` and without index setters; both false where
 * a species would choose the glue's strings (`speciesIntact`). Taken before the
 * core builds a value and again after it, since a setter may remove itself.
 */
export function prototypes() {
  const species = speciesIntact();
  return {
    objects: species && !settable(objectPrototype, false),
    arrays: species && getPrototypeOf(arrayPrototype) === objectPrototype && !settable(arrayPrototype, true),
  };
}

/**
 * A TypeError naming `param` where the glue's views and strings would not
 * be what the core made (see `speciesIntact`); for the calls that pass
 * strings or views and build no object (`built` checks the rest).
 * @param {string} param
 */
export function checkSpecies(param) {
  if (!speciesIntact()) throw raise('intercepted', { param });
}

/**
 * The wasm's shadow-stack pointer (`__stack_pointer`, see src/wasm/mod.rs,
 * `wasm_exports`) and its value with no call running, read at the first
 * `settle()`. An exception that passes through wasm frames — a JavaScript
 * stack overflow inside a call, a page's setter throwing while the core
 * builds a result — skips their epilogues and leaves the pointer lower by
 * their frames: a few thousand such made every later call trap ("memory
 * access out of bounds"), and a Batch's finalizer then threw uncaught.
 * @type {{ value: number } | undefined}
 */
let stackPointer;
let stackTop = 0;
/** Calls running that may run page code inside wasm (`built`, `refusal`): their frames are live. */
let within = 0;

/**
 * Sets the shadow-stack pointer back to its top where no wasm frame can be
 * live: outside every call that runs page code (a setter that calls rotkit
 * runs inside one). The number-only calls run none, and trap rather than
 * leak only after thousands of exceptions; the cold paths and every
 * refusal settle it.
 */
export function settle() {
  if (within !== 0) return;
  if (stackPointer === undefined) {
    outArea(); // before init(), its TypeError
    stackPointer = /** @type {{ __stack_pointer: { value: number } }} */ (raw.wasm_exports()).__stack_pointer;
    stackTop = stackPointer.value;
  }
  if (stackPointer.value !== stackTop) stackPointer.value = stackTop;
}

/**
 * What a raw object's method threw, `e`, after the shadow stack is settled:
 * rotkit's `held` TypeError naming `param` where a call on `b` that never
 * returned (the stack ran out inside wasm) holds its buffers for good
 * (`check()` then throws too), which wasm-bindgen reports as "recursive
 * use of an object detected…" on every later call.
 * @param {{ check(): void }} b @param {unknown} e @param {string} param
 */
export function rawThrew(b, e, param) {
  settle();
  try {
    b.check();
  } catch {
    return raise('held', { param });
  }
  return e;
}

/**
 * Frees the raw object `r`, unless a call on it that the stack ran out in,
 * inside wasm, holds it for good (wasm-bindgen then throws "attempted to
 * take ownership of Rust value while it was borrowed"): it is left as it
 * is, since a finalizer's throw would end the process and `free()` has
 * nothing better to do.
 * @param {{ free(): void }} r
 */
export function freeRaw(r) {
  try {
    r.free();
  } catch {
    settle();
  }
}

/**
 * `make()`, counted in `within` while it runs, and the stack settled after
 * it however it ends.
 * @template T @param {() => T} make @returns {T}
 */
export function inside(make) {
  settle();
  within++;
  try {
    return make();
  } finally {
    within--;
    settle();
  }
}

/**
 * Whether `value` (as `built` takes) holds every entry the core put in it,
 * unchanged, given `before`, the `prototypes()` from before it was built.
 * @param {unknown} value @param {{ objects: boolean, arrays: boolean }} before
 */
export function whole(value, before) {
  if (typeof value !== 'object' || value === null) return true;
  metArray = false;
  if (entries(value) !== raw.built_entries()) return false;
  const after = prototypes();
  return before.objects && after.objects && (!metArray || (before.arrays && after.arrays));
}

const objectPrototype = Object.prototype;
const arrayPrototype = Array.prototype;

/**
 * Whether `proto` has a setter (for an index, with `indices`) that an
 * assignment of a name or index the core uses could run. Any name counts
 * on `Object.prototype`: a setter for one the core assigns may define a
 * different name in its place, which no count of entries shows. Its own
 * `__proto__` is no such name.
 * @param {object} proto @param {boolean} indices
 */
function settable(proto, indices) {
  const names = ownNames(proto);
  for (let i = 0; i < names.length; i++) {
    const name = names[i];
    if (name === '__proto__' || (indices && !(name.charCodeAt(0) <= 57 && name.charCodeAt(0) >= 48))) continue;
    const d = /** @type {PropertyDescriptor} */ (ownDescriptor(proto, name));
    if (hasOwn.call(d, 'set') && d.set !== undefined) return true;
  }
  return false;
}

/** How a message describes a value. @param {unknown} v */
export function typeName(v) {
  if (v === null) return 'null';
  let array = false;
  try {
    array = Array.isArray(v);
  } catch {
    // Only a revoked Proxy makes Array.isArray throw.
    return 'a revoked Proxy';
  }
  if (array) return 'an array';
  const kind = typedKind(v);
  if (kind) return `${kind[0] === 'I' ? 'an' : 'a'} ${kind}`;
  return typeof v;
}

/** This module's classes, each added by `ownClass` in its static block. */
const ownClasses = new WeakSet();
/** What every rotkit class carries: a registered symbol, so that another copy's carries the same. */
const CLASS_MARK = Symbol.for('rotkit.class');

/** Marks `c` as one of this module's classes (see `ofClassNamed`). @param {Function} c */
export function ownClass(c) {
  weakAdd(ownClasses, c);
  defineProperty(c, CLASS_MARK, { value: true });
}

/** Errors of rotkit's own making, which the readers pass on unchanged. */
const ours = new WeakSet();

/**
 * The core's tables (src/wasm/tables.rs), parsed once.
 * @typedef {{ representations: [string, number][], optionSets: [string, [string, string, boolean][]][],
 *   messages: [string, string, string][] }} Tables
 * @type {Tables | null}
 */
let coreTables = null;

function tables() {
  if (coreTables === null) {
    outArea();
    checkSpecies('tables');
    coreTables = /** @type {Tables} */ (parseJson(raw.tables()));
  }
  return coreTables;
}

/** @type {Map<string, [string, string, string]> | null} */
let messageTable = null;

/**
 * The row `[id, class, template]` of message `id` (src/error.rs,
 * `MESSAGES`).
 * @param {string} id
 * @returns {[string, string, string]}
 */
function message(id) {
  if (messageTable === null) {
    // The templates are text from wasm, which a page's species (see
    // `speciesIntact`) would choose: where they are not read yet, the
    // message is the kind alone.
    if (coreTables === null && !speciesIntact()) return [id, 'TypeError', `{param}: ${id}`];
    const table = new Map();
    const rows = tables().messages;
    for (let i = 0; i < rows.length; i++) mapSet(table, rows[i][0], rows[i]);
    messageTable = table;
  }
  return mapGet(messageTable, id) ?? [id, 'TypeError', id];
}

/**
 * The text of message row `m` with its fields filled in.
 * @param {[string, string, string]} m
 * @param {Record<string, string | number>} fields
 */
function text(m, fields) {
  return m[2].replace(/\{([A-Za-z0-9]+)\}/g, (_, name) => (hasOwn.call(fields, name) ? String(fields[name]) : ''));
}

/**
 * The error of message `id` (src/error.rs, `MESSAGES`) with its fields
 * filled in, and `kind` and `param` properties. A message about one
 * option (its text starts `{param}.{key}`) names that option in `param`
 * too: `'opts.degrees'`, as the message does.
 * @param {string} id
 * @param {Record<string, string | number>} fields
 */
export function raise(id, fields) {
  const m = message(id);
  const error = m[1] === 'RangeError' ? new RangeError(text(m, fields)) : new TypeError(text(m, fields));
  return mark(error, id, m[2].startsWith('{param}.{key}') ? `${fields.param}.${fields.key}` : fields.param);
}

/**
 * What a thrown value says, for a message: an Error's message or the
 * value as a string, cut to 200 characters. Never throws, whatever was
 * thrown (an object without prototype, a revoked Proxy, a throwing
 * `message` getter or `toString`).
 * @param {unknown} e
 */
function reasonOf(e) {
  let s;
  try {
    s = e instanceof Error ? String(e.message) : String(e);
  } catch {
    s = text(message('thrown'), { got: typeName(e) });
  }
  return s.length > 200 ? `${s.slice(0, 200)}…` : s;
}

/**
 * @template {Error} E
 * @param {E} error
 * @param {string} kind
 * @param {unknown} param
 * @returns {E & { kind: string, param?: string, item?: number }}
 */
function mark(error, kind, param) {
  const e = /** @type {E & { kind: string, param?: string, item?: number }} */ (error);
  define(e, 'kind', kind);
  if (typeof param === 'string') define(e, 'param', param);
  weakAdd(ours, e);
  return e;
}

/** A number as messages show it: 4 significant digits (as src/error.rs `short`). @param {number} x */
function short(x) {
  return Number.isInteger(x) && Math.abs(x) < 2 ** 53 ? String(x) : String(Number(x.toPrecision(4)));
}

/**
 * The fields of one message as it shows them (as src/error.rs
 * `shown_numbers`): texts as they are, numbers `short`, except one that
 * would then read the same as another number of different value
 * (`‖MᵀM − I‖ = 0.01 exceeds the tolerance 0.01`), which is shown in full.
 * @param {unknown[]} values
 */
function shownFields(values) {
  const n = values.length;
  /** @type {unknown[]} */
  const brief = [];
  for (let i = 0; i < n; i++) append(brief, typeof values[i] === 'number' ? short(/** @type {number} */ (values[i])) : values[i]);
  /** @type {unknown[]} */
  const shown = [];
  for (let i = 0; i < n; i++) {
    const x = values[i];
    let clash = false;
    for (let j = 0; j < n && typeof x === 'number'; j++) {
      if (typeof values[j] === 'number' && values[j] !== x && brief[j] === brief[i]) clash = true;
    }
    append(shown, clash ? String(x) : brief[i]);
  }
  return shown;
}

/**
 * The core's last refusal as the error to throw: the core gives the
 * message id and its fields, filled here like every other message. A
 * refusal about one batch item is prefixed with `prefix` and the item
 * ("input item 3: q: …"), names `prefix` as its `param` and has an `item`
 * property. For a batch of several inputs, `prefix` maps each input's name
 * (which the core gives as the refusal's parameter) to what its items are
 * called: `{ quaternions: 'q', vectors: 'v' }` gives "quaternions item 3:
 * q: …" naming `quaternions`. `subject` is the refused text of a sequence,
 * `param` the name to report instead of the core's, `first` the index of
 * the first item the core was given.
 * @param {string | Record<string, string>} [batch] @param {string} [subject] @param {string} [param] @param {number} [first]
 */
export function refusal(batch = 'input', subject, param, first = 0) {
  const before = prototypes();
  const r = inside(raw.take_error);
  // Own fields only: `item` is absent from most refusals, and a page's
  // Object.prototype.item must not make them batch items.
  const item = r !== undefined && hasOwn.call(r, 'item') && typeof r.item === 'number' ? first + r.item : undefined;
  const several = typeof batch === 'object' && item !== undefined && hasOwn.call(batch, r.param);
  const prefix = typeof batch === 'string' ? batch : several ? /** @type {string} */ (r.param) : 'input';
  if (r === undefined) return raise('unreadable', { param: prefix, reason: 'the core refused it' });
  if (!whole(r, before)) return raise('intercepted', { param: param ?? prefix });
  /** @type {Record<string, string | number>} */
  const fields = {
    param: param ?? (several ? /** @type {Record<string, string>} */ (batch)[r.param] : r.param),
    subject: subject === undefined ? '' : `${quoted(subject)} is `,
  };
  // The template's other fields (src/error.rs, `Error::fields`), as
  // `shownFields` shows them; defined, not assigned (see `append`).
  const all = ownKeys(r);
  /** @type {string[]} */
  const keys = [];
  /** @type {unknown[]} */
  const values = [];
  for (let i = 0; i < all.length; i++) {
    if (all[i] !== 'kind' && all[i] !== 'param' && all[i] !== 'item') {
      append(keys, all[i]);
      append(values, r[all[i]]);
    }
  }
  const shown = shownFields(values);
  for (let i = 0; i < keys.length; i++) define(fields, keys[i], /** @type {string | number} */ (shown[i]));
  const inner = raise(r.kind, fields);
  if (item === undefined) return inner;
  // The parameter is the batch (`input`, `quaternions`); the item's own
  // field (`q`, `axis`) is in the message.
  const e = mark(new RangeError(raise('batchItem', { param: prefix, item, message: inner.message }).message), r.kind, prefix);
  define(e, 'item', item);
  return e;
}

/** A raw call's status, or its refusal thrown. @param {number} status @param {string | Record<string, string>} [prefix] */
export function ok(status, prefix) {
  if (status < 0) throw refusal(prefix);
  return status;
}

/**
 * The error to throw for `e`, thrown while reading `param`: rotkit's own
 * errors as they are; what the engine or a getter threw (a revoked Proxy, a
 * detached buffer) as a TypeError naming `param`, with `e` as its cause.
 * @param {unknown} e @param {string} param
 */
function unreadable(e, param) {
  if (ownError(e, param)) return e;
  const error = raise('unreadable', { param, reason: reasonOf(e) });
  define(error, 'cause', e);
  return error;
}

/**
 * Whether `e` is rotkit's own error about `param` or a part of it (`q[2]`,
 * `opts.degrees`), raised by the call reading it, or one about the page
 * (`intercepted`: a table the call read while it checked `param`): one of
 * ours about anything else came from a nested call that a getter or setter
 * made, and is the caller's error like any other that code throws.
 * @param {unknown} e @param {string} param
 */
function ownError(e, param) {
  if (!weakHas(ours, /** @type {object} */ (e))) return false;
  const { param: p, kind } = /** @type {{ param: unknown, kind: unknown }} */ (e);
  return p === param || kind === 'intercepted' || String(p).startsWith(`${param}.`) || String(p).startsWith(`${param}[`);
}

/**
 * Runs `read`, turning what it throws into `unreadable`'s error.
 * @template T
 * @param {string} param
 * @param {() => T} read
 * @returns {T}
 */
export function reading(param, read) {
  try {
    return read();
  } catch (e) {
    throw unreadable(e, param);
  }
}

/**
 * The real length of the typed array `v`; a TypeError naming `param` if
 * its buffer is detached or too short for it (rather than silently 0
 * numbers).
 * @param {ArrayBufferView} v @param {string} param
 */
export function realLength(v, param) {
  const len = typedLength(v);
  if (len === 0 && isDetached(v)) throw raise('detached', { param });
  return len;
}

/**
 * Whether the typed array `v` is on a detached ArrayBuffer, or out of the
 * bounds of a resizable one that shrank (its length then reads 0 too).
 * @param {ArrayBufferView} v
 */
function isDetached(v) {
  try {
    // `set` refuses a target that is either, even with nothing to set
    // (Node 20 has no ArrayBuffer.prototype.detached).
    typedSet(v, []);
    return false;
  } catch {
    return true;
  }
}

/**
 * The length of `v`, read once: an array's `length`, or a typed array's
 * real length; a TypeError naming `param` for anything else.
 * @param {unknown} v @param {number} n numbers expected (for the message) @param {string} param
 */
export function listLength(v, n, param) {
  if (Array.isArray(v)) return /** @type {unknown[]} */ (v).length;
  if (typedKind(v) !== undefined) return realLength(/** @type {ArrayBufferView} */ (v), param);
  throw raise('list', { param, n, got: typeName(v) });
}

/** `x`, which must be a number. @param {unknown} x @param {string} param */
export function number(x, param) {
  if (typeof x !== 'number') throw raise('number', { param, got: typeName(x) });
  return x;
}

/**
 * Reads the first `n` numbers of the list `a` (whose length the caller
 * checked) into `out` from `at`, each once and by index (no iterator a page
 * could have replaced).
 * @param {ArrayLike<unknown>} a @param {number} n @param {string} param @param {number[] | Float64Array} out @param {number} at
 */
export function readInto(a, n, param, out, at) {
  for (let i = 0; i < n; i++) {
    const x = a[i];
    if (typeof x !== 'number') throw notNumber(param, i, x);
    out[at + i] = x;
  }
}

// The errors of the readers, made out of line: their object literals and
// template strings would be most of the readers' bytecode, and V8 inlines
// a call's callees only within a budget of bytecode (920 bytes in all for
// one optimized function), which the readers, inlined into every `from…`,
// exhausted: whether `numbers` got inlined then depended on the order V8
// happened to compile in, and `fromUnitVectors` took 83 ns a call in some
// processes and 62–68 in others.

/** @param {string} param @param {number} i @param {unknown} x */
function notNumber(param, i, x) {
  return raise('number', { param: `${param}[${i}]`, got: typeName(x) });
}

/** @param {string} param @param {number} n @param {number} got */
function countError(param, n, got) {
  return raise('count', { param, n, got });
}

/**
 * Arrays `numbers` reads into, one per nesting depth: reading an argument
 * may run a getter of the caller's that calls rotkit, which then reads into
 * the next one. (Allocating one per call measured 12% of a
 * `fromQuaternion(q)` loop, in the garbage collector.) Float64Arrays in an
 * object without prototype, like every array the façade writes by index
 * before reading it back: an Array's missing element is looked up on
 * `Array.prototype`, where a page may have put a getter and a setter.
 * @type {Record<number, Float64Array>}
 */
const readPool = Object.create(null);
let readDepth = 0;

/** The pool's array for the current depth, which the caller enters (and leaves: `readDepth--`). */
const enter = () => (readPool[readDepth++] ??= new Float64Array(16));

/** What `numbers` returns for an array, outside a nested call. */
const arrayArea = new Float64Array(16);
/** Whether an array is being read into `arrayArea`: a getter of its elements that calls rotkit reads through the pool instead. */
let arrayBusy = false;

/** `Array.isArray(v)`, false for a revoked Proxy (whose error `listNumbers` gives). @param {unknown} v */
function isArray(v) {
  try {
    return Array.isArray(v);
  } catch {
    return false;
  }
}

/**
 * The `n` numbers (at most 16) of the array or typed array `v`, its length
 * and each element read once: a typed array itself, or an array the next
 * call reuses. Take the numbers out of it before reading anything else.
 *
 * The common cases are written small enough for V8 to inline into the
 * caller (one call that it did not inline, to the general reader below,
 * was 10 of the 50 ns of a `fromQuaternion`).
 * @param {unknown} v @param {number} n @param {string} param
 * @returns {ArrayLike<number>}
 */
export function numbers(v, n, param) {
  const a = /** @type {ArrayLike<unknown>} */ (v);
  // A real typed array of n numbers (a detached one has length 0) as it
  // is: reading its elements runs no code.
  if (typedKind(v) !== undefined && typedLength(v) === n && typeof a[0] === 'number') return /** @type {ArrayLike<number>} */ (a);
  return arrayBusy || !isArray(v) ? listNumbers(v, n, param) : arrayNumbers(a, n, param);
}

/** `numbers` of an array, into `arrayArea`. @param {ArrayLike<unknown>} a @param {number} n @param {string} param */
function arrayNumbers(a, n, param) {
  arrayBusy = true;
  try {
    const len = a.length;
    if (len !== n) throw countError(param, n, len);
    readInto(a, n, param, arrayArea, 0);
    return arrayArea;
  } catch (e) {
    throw unreadable(e, param);
  } finally {
    arrayBusy = false;
  }
}

/** `numbers` for the other cases, through the pool. @param {unknown} v @param {number} n @param {string} param */
function listNumbers(v, n, param) {
  const out = enter();
  try {
    const len = listLength(v, n, param);
    if (len !== n) throw countError(param, n, len);
    readInto(/** @type {ArrayLike<unknown>} */ (v), n, param, out, 0);
    return out;
  } catch (e) {
    throw unreadable(e, param);
  } finally {
    readDepth--;
  }
}

/**
 * A 3×3 matrix, 9 numbers row-major or 3 rows of 3, every length and
 * element read once, as `numbers` reads (a typed array as it is, the rest
 * into the pool: a new Float64Array per call cost V8 about a
 * microsecond): take the numbers out before reading anything else.
 * @param {unknown} m @param {string} param
 * @returns {ArrayLike<number>}
 */
export function matrix(m, param) {
  return typedKind(m) !== undefined && typedLength(m) === 9 ? numbers(m, 9, param) : listMatrix(m, param);
}

/** `matrix` of anything but a typed array of 9, through the pool (out of line: see `notNumber`). @param {unknown} m @param {string} param */
function listMatrix(m, param) {
  const out = enter();
  try {
    const len = listLength(m, 9, param);
    if (len === 9) {
      readInto(/** @type {ArrayLike<unknown>} */ (m), 9, param, out, 0);
      return out;
    }
    if (len === 3 && Array.isArray(m)) {
      for (let r = 0; r < 3; r++) {
        const row = m[r];
        if (!Array.isArray(row) && typedKind(row) === undefined) throw raise('matrix', { param, got: `a row that is ${typeName(row)}` });
        const name = `${param}[${r}]`;
        const rowLen = listLength(row, 3, name);
        if (rowLen !== 3) throw raise('count', { param: name, n: 3, got: rowLen });
        readInto(row, 3, name, out, 3 * r);
      }
      return out;
    }
    throw raise('matrix', { param, got: `${len} items` });
  } catch (e) {
    throw unreadable(e, param);
  } finally {
    readDepth--;
  }
}

/**
 * `out` for `n` results: an Array, Float64Array or Float32Array of
 * exactly `n` numbers.
 * @param {unknown} out @param {number} n @param {string} param
 * @returns {number[] | Float64Array | Float32Array}
 */
export function outArray(out, n, param) {
  const kind = typedKind(out);
  if ((kind === 'Float64Array' || kind === 'Float32Array') && typedLength(out) === n) return /** @type {Float64Array | Float32Array} */ (out);
  return listOut(out, kind, n, param);
}

/** `outArray` for the other cases (out of line: see `notNumber`). @param {unknown} out @param {string | undefined} kind @param {number} n @param {string} param */
function listOut(out, kind, n, param) {
  try {
    const ok = Array.isArray(out) || kind === 'Float64Array' || kind === 'Float32Array';
    const len = ok ? listLength(out, n, param) : -1;
    if (len !== n) throw raise('outArray', { param, n, got: ok ? `${len} numbers` : typeName(out) });
    return /** @type {number[] | Float64Array | Float32Array} */ (out);
  } catch (e) {
    throw unreadable(e, param);
  }
}

/**
 * Writes the 9 numbers of a matrix from the output area into `out`
 * (checked by `outArray`). They are copied first, so a setter of `out` that
 * calls rotkit (and so overwrites the output area) changes nothing; an
 * element that cannot be written (a frozen array) or a setter that throws
 * is a TypeError naming `param`.
 * @template {number[] | Float64Array | Float32Array} T
 * @param {T} out @param {Float64Array} area @param {string} param
 * @returns {T}
 */
export function fillMatrix(out, area, param) {
  if (typedKind(out) === undefined) return fillList(out, area, param);
  // A typed array's elements run no code and cannot be frozen; its buffer
  // was checked not to be detached. A loop, not nine assignments: those
  // took `toMatrix` past V8's inlining budget (see `notNumber`).
  for (let k = 0; k < 9; k++) out[k] = area[k];
  return out;
}

/**
 * `fillMatrix` for an Array (out of line: see `notNumber`).
 * @template {number[] | Float64Array | Float32Array} T
 * @param {T} out @param {Float64Array} area @param {string} param
 * @returns {T}
 */
function fillList(out, area, param) {
  const copy = enter();
  let i = 0;
  try {
    for (let k = 0; k < 9; k++) copy[k] = area[k];
    // Strict code: a read-only element throws rather than being skipped.
    // A hole is defined, not assigned: an assignment would go to a setter
    // a page put on Array.prototype for that index, and leave it a hole.
    for (; i < 9; i++) {
      if (hasOwn.call(out, i)) out[i] = copy[i];
      else defineProperty(out, i, { value: copy[i], writable: true, enumerable: true, configurable: true });
    }
  } catch (e) {
    if (ownError(e, param)) throw e;
    if (readOnly(out, i)) throw raise('readOnly', { param, index: i });
    const error = raise('unwritable', { param, reason: reasonOf(e) });
    define(error, 'cause', e);
    throw error;
  } finally {
    readDepth--;
  }
  return out;
}

/** Whether element `i` of `out` cannot be written (frozen, or a getter without a setter). @param {object} out @param {number} i */
function readOnly(out, i) {
  try {
    const d = Reflect.getOwnPropertyDescriptor(out, i);
    if (d === undefined) return !Reflect.isExtensible(out);
    return d.writable === false || (d.get !== undefined && d.set === undefined);
  } catch {
    return false;
  }
}

// ---- Tables from the core -------------------------------------------------

/**
 * @typedef {{ type: string, required: boolean }} OptionSpec
 * @typedef {{ name: string, keys: string, names: string[], options: Map<string, OptionSpec> }} OptionSet
 */
/** @type {Map<string, OptionSet> | null} */
let optionSets = null;

/** The option set `name` of the core's tables (src/wasm/tables.rs). @param {string} name */
function optionSet(name) {
  if (optionSets === null) {
    // The tables first: before init() they throw, and must leave no empty
    // map behind for the calls after it.
    const all = tables().optionSets;
    optionSets = new Map();
    // By index, here and wherever the façade walks an array: no iterator
    // (nor destructuring, spread or `for…of`, which call it) that a page
    // may have replaced.
    for (let i = 0; i < all.length; i++) {
      const setName = all[i][0], rows = all[i][1];
      /** @type {Map<string, OptionSpec>} */
      const options = new Map();
      let keys = '';
      /** @type {string[]} */
      const names = [];
      for (let k = 0; k < rows.length; k++) {
        mapSet(options, rows[k][0], { type: rows[k][1], required: rows[k][2] });
        keys += `${k === 0 ? '' : ', '}${rows[k][0]}`;
        append(names, rows[k][0]);
      }
      mapSet(optionSets, setName, { name: setName, keys, names, options });
    }
  }
  return /** @type {OptionSet} */ (mapGet(optionSets, name));
}

/** @type {string[] | null} */
export let representationNames = null;
/** @type {number[]} */
export let strides = [];

/** The representation names and their numbers per item. */
export function representations() {
  if (representationNames === null) {
    const rows = tables().representations;
    /** @type {string[]} */
    const names = [];
    /** @type {number[]} */
    const numbers = [];
    for (let i = 0; i < rows.length; i++) {
      append(names, rows[i][0]);
      append(numbers, rows[i][1]);
    }
    representationNames = names;
    strides = numbers;
  }
  return /** @type {string[]} */ (representationNames);
}

/** Edit distance, for "did you mean". @param {string} a @param {string} b */
export function distance(a, b) {
  // Typed rows: writing an Array past its end would run a setter a page put on Array.prototype.
  let row = new Float64Array(b.length + 1);
  for (let j = 0; j <= b.length; j++) row[j] = j;
  for (let i = 1; i <= a.length; i++) {
    const next = new Float64Array(b.length + 1);
    next[0] = i;
    for (let j = 1; j <= b.length; j++) {
      next[j] = Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    }
    row = next;
  }
  return row[b.length];
}

/**
 * The TypeError for an unknown option key, naming the nearest known one.
 * @param {OptionSet} set @param {string} key @param {string} param
 */
function unknownOption(set, key, param) {
  let near = '';
  let best = Infinity;
  const limit = Math.max(2, Math.floor(key.length / 3));
  const lower = key.toLowerCase();
  for (let i = 0; i < set.names.length; i++) {
    const known = set.names[i];
    const k = known.toLowerCase();
    // A key cut short ('maxIter' for 'maxIterations') is near at any length,
    // as near as the farthest typo: a closer key still wins.
    const cut = lower.length >= 3 && k.length > lower.length && k.slice(0, lower.length) === lower;
    // Otherwise the distance is at least the difference in length: a key too
    // long (or short) to be near is not compared (a huge key would take seconds).
    if (!cut && Math.abs(k.length - lower.length) > limit) continue;
    const d = k === lower ? 0 : cut ? limit : distance(k, lower);
    if (d < best) {
      best = d;
      near = known;
    }
  }
  const shown = key.length > 40 ? `${key.slice(0, 40)}…` : key;
  if (best <= limit) {
    return raise('unknownOptionNear', { param, key: shown, near, keys: set.keys });
  }
  return raise('unknownOption', { param, key: shown, keys: set.keys });
}

/** @type {Map<string, number>} */
const sequenceCodes = new Map();
/**
 * The last sequence looked up and its code: most code uses one sequence.
 * Before the first, a value equal to nothing (not '', which a caller may
 * pass, and would get code -1).
 * @type {unknown}
 */
let recentSequence = NaN;
let recentCode = -1;

/**
 * The core's code for the Euler sequence `seq`, parsed by the core.
 * @param {unknown} seq @param {string} param
 */
export function sequence(seq, param) {
  return seq === recentSequence ? recentCode : lookUpSequence(seq, param);
}

/** `sequence` for another sequence than the last (out of line: see `notNumber`). @param {unknown} seq @param {string} param */
function lookUpSequence(seq, param) {
  if (typeof seq !== 'string') throw raise('string', { param, got: typeName(seq) });
  let code = mapGet(sequenceCodes, seq);
  if (code === undefined) {
    outArea();
    // A huge string is cut (it cannot be a sequence anyway), so it is not
    // copied whole into wasm memory.
    checkSpecies(param);
    const status = raw.parse_sequence(seq.length > 64 ? seq.slice(0, 65) : seq);
    if (status < 0) throw refusal(undefined, seq, param);
    code = status;
    mapSet(sequenceCodes, seq, code);
  }
  recentSequence = seq;
  recentCode = code;
  return code;
}

/**
 * Whether `v` is a plain object: its prototype null or `Object.prototype`,
 * this realm's or another's (an object literal from an iframe or a `vm`
 * context: a prototype whose own prototype is null and that has
 * `isPrototypeOf`); what a Proxy's trap throws meanwhile is a TypeError
 * naming `param`.
 * @param {unknown} v @param {string} param
 */
export function plainObject(v, param) {
  return v !== null && typeof v === 'object' && reading(param, () => {
    const proto = getPrototypeOf(v);
    return proto === null || proto === objectPrototype || (getPrototypeOf(proto) === null && hasOwn.call(proto, 'isPrototypeOf'));
  });
}

/** @type {Readonly<Record<string, any>>} */
export const NO_OPTIONS = Object.freeze(Object.create(null));

/**
 * The options object `opts`, checked against option set `setName`: only
 * its own keys count (a polluted `Object.prototype` changes nothing), each
 * is read once, an unknown key or a wrong type is a TypeError naming it.
 * Returns a fresh object of the values given.
 * @param {unknown} opts @param {string} setName @param {string} [param]
 * @returns {Record<string, any>}
 */
export function options(opts, setName, param = 'opts') {
  const set = optionSet(setName);
  /** @type {Record<string, any>} */
  let values = NO_OPTIONS;
  if (opts !== undefined) {
    // A plain object (or one without a prototype): a Map, Date or class
    // instance would have its entries silently ignored.
    if (!plainObject(opts, param)) {
      const got = typeof opts === 'object' && opts !== null && !Array.isArray(opts) && typedKind(opts) === undefined ? 'an object that is not a plain object' : typeName(opts);
      throw raise('options', { param, keys: set.keys, got });
    }
    values = reading(param, () => {
      /** @type {Record<string, any>} */
      const given = Object.create(null);
      // By index, not by an iterator a page could have replaced.
      const keys = Reflect.ownKeys(/** @type {object} */ (opts));
      for (let i = 0; i < keys.length; i++) {
        const key = keys[i];
        const spec = typeof key === 'string' ? mapGet(set.options, key) : undefined;
        if (spec === undefined) throw unknownOption(set, String(key), param);
        const v = reading(`${param}.${String(key)}`, () => /** @type {Record<string, unknown>} */ (opts)[/** @type {string} */ (key)]);
        if (v !== undefined) given[/** @type {string} */ (key)] = checkOption(v, spec, /** @type {string} */ (key), param);
      }
      return given;
    });
  }
  // By index over the names: Map.prototype.forEach is the page's to replace.
  for (let i = 0; i < set.names.length; i++) {
    const key = set.names[i];
    const spec = /** @type {OptionSpec} */ (mapGet(set.options, key));
    if (spec.required && values[key] === undefined) throw raise('optionRequired', { param, key, choices: choices(spec.type) });
  }
  return values;
}

/** What an option of `type` may be, for messages. @param {string} type */
function choices(type) {
  if (type === 'representation') return representations().map((n) => `'${n}'`).join(', ');
  if (type === 'invalid') return "'throw', 'nan'";
  return toolkitOptionTypes[type]?.choices() ?? type;
}

/**
 * `v`, checked to be what option `key` of type `spec.type` takes.
 * @param {unknown} v @param {OptionSpec} spec @param {string} key @param {string} param
 */
function checkOption(v, spec, key, param) {
  switch (spec.type) {
    case 'boolean':
      if (typeof v !== 'boolean') throw raise('optionType', { param, key, type: 'a boolean', got: typeName(v) });
      return v;
    case 'sequence':
      return sequence(v, `${param}.${key}`);
    case 'representation': {
      if (typeof v !== 'string') throw raise('optionType', { param, key, type: 'a string', got: typeName(v) });
      const code = position(representations(), v);
      if (code < 0) throw raise('optionValue', { param, key, value: quoted(v), choices: choices('representation') });
      return code;
    }
    case 'invalid':
      if (v !== 'throw' && v !== 'nan') {
        if (typeof v !== 'string') throw raise('optionType', { param, key, type: 'a string', got: typeName(v) });
        throw raise('optionValue', { param, key, value: quoted(v), choices: choices('invalid') });
      }
      return v === 'nan';
    case 'out':
      if (typedKind(v) !== 'Float64Array') throw raise('optionType', { param, key, type: 'a Float64Array', got: typeName(v) });
      return v;
    case 'gimbalLock':
      if (typedKind(v) !== 'Uint8Array') throw raise('optionType', { param, key, type: 'a Uint8Array', got: typeName(v) });
      return v;
    case 'seed':
      if (typeof v !== 'number') throw raise('optionType', { param, key, type: 'a number', got: typeName(v) });
      if (!(Number.isInteger(v) && v >= 0 && v <= Number.MAX_SAFE_INTEGER)) {
        throw raise('wholeNumber', { param: `${param}.${key}`, max: Number.MAX_SAFE_INTEGER, got: v });
      }
      return v;
    default: {
      // The toolkit's option types (js/toolkit/options.js and the modules
      // that use them register their checks): only its build has them.
      const t = toolkitOptionTypes[spec.type];
      if (t === undefined) throw raise('optionType', { param, key, type: spec.type, got: typeName(v) });
      return t.check(v, key, param);
    }
  }
}

/**
 * The checks of the toolkit's option types (`iterations`, `weights`,
 * `decimals`, `signedAxis`, `lookAxes`), filled in by the toolkit's modules,
 * so that the conversions' build carries none of them: `check(value, key, param)` → the decoded value, or a throw
 * naming `param.key`; `choices()`, what the type takes, for messages.
 * @type {Record<string, { check: (v: unknown, key: string, param: string) => unknown, choices: () => string }>}
 */
export const toolkitOptionTypes = Object.create(null);

/**
 * A string as a message quotes it, cut to 24 characters, with what would
 * not show escaped (`\u0000`): control characters, and those that show as
 * nothing or reorder the text around them (zero widths, bidi controls,
 * line and paragraph separators, the BOM). Raw, `'ZY\0'` read as `'ZY'`.
 * @param {string} s
 */
export function quoted(s) {
  return `'${(s.length > 24 ? `${s.slice(0, 24)}…` : s).replace(/[\0-\x1f\x7f-\x9f\u200b-\u200f\u2028-\u202e\u2066-\u2069\ufeff]/g, (c) => `\\u${(c.charCodeAt(0) + 65536).toString(16).slice(1)}`)}'`;
}

// ---- The raw layer's output area -----------------------------------------

let outView = new Float64Array(0);

/**
 * The output area, viewed anew after the wasm memory grew (or at first
 * use); the rare view is made out of line, so that V8 inlines this into
 * every caller (see `notNumber`).
 * @returns {Float64Array}
 */
export function outArea() {
  // A length as a condition: the comparison with 0 took its bytecode past
  // V8's 27 bytes of a "small function", inlined outside the budget.
  return outView.length ? outView : newOutArea();
}

/** A new view of the output area, kept for the calls after this one. */
function newOutArea() {
  /** @type {WebAssembly.Memory} */
  let memory;
  try {
    memory = raw.wasm_memory();
  } catch {
    // The messages the wasm cannot give: it is not loaded yet.
    throw mark(new TypeError('rotkit: await init() (or call initSync()) before using it'), 'uninitialized', undefined);
  }
  outView = new Float64Array(memory.buffer, raw.out_ptr(), raw.out_len());
  return outView;
}

/**
 * For `initSync(module)` given no wasm (`source`, what it would load, is no
 * bytes or module): the refusal where the wasm is not loaded yet
 * (wasm-bindgen's glue would pass it to `new WebAssembly.Module`, whose
 * error names no parameter), else nothing: a second call does nothing.
 * @param {unknown} source
 */
export function checkInitSync(source) {
  if (source instanceof WebAssembly.Module || source instanceof ArrayBuffer || ArrayBuffer.isView(source)) return;
  try {
    raw.wasm_memory();
  } catch {
    throw mark(new TypeError(`rotkit: initSync(module) needs the .wasm as bytes or a WebAssembly.Module, got ${typeName(source)} (await init() fetches it)`), 'uninitialized', 'module');
  }
}

/** Whether `v` lies in rotkit's own wasm memory (its real buffer, whatever `buffer` it claims). @param {ArrayBufferView} v */
export function inWasmMemory(v) {
  // The output area first: taking it is what says "await init()" before the wasm is loaded.
  outArea();
  return typedBuffer(v) === raw.wasm_memory().buffer;
}

/** @param {unknown} v @param {string} param @param {string} cls */
export function instanceError(v, param, cls) {
  return raise(ofClassNamed(v, cls) ? 'otherCopy' : 'instance', { param, class: cls, got: typeName(v) });
}

/**
 * Whether `v` is an object of rotkit's class named `cls` that is not this
 * module's: a `Rotation` of the other entry, or of another installed copy
 * (its class carries the mark; three.js's `Quaternion` does not). Reads
 * its prototype's `constructor`, never throws.
 * @param {unknown} v @param {string} cls
 */
function ofClassNamed(v, cls) {
  try {
    const c = typeof v === 'object' && v !== null ? getPrototypeOf(v)?.constructor : undefined;
    const name = weakHas(ownClasses, c) || c?.[CLASS_MARK] !== true ? undefined : c.name;
    return typeof name === 'string' && name !== '' && (cls === name || cls.startsWith(`${name} or `) || cls.endsWith(` or ${name}`));
  } catch {
    return false;
  }
}

/** The error for an object of class `cls` used after `free()`. @param {string} param @param {string} cls */
export function freedError(param, cls) {
  return raise('freed', { param, class: cls });
}

export const INSPECT = Symbol.for('nodejs.util.inspect.custom');

/**
 * The key of `using`'s dispose method: `Symbol.dispose`, or where the engine
 * has none (Node 18, older browsers) the symbol the downlevel `using` of
 * esbuild, Babel and core-js look up instead.
 * @type {typeof Symbol.dispose}
 */
export const DISPOSE = Symbol.dispose ?? /** @type {typeof Symbol.dispose} */ (Symbol.for('Symbol.dispose'));

/**
 * What the façade's other modules need of a `Rotation`, whose fields are
 * private to its class: index.js fills these in. `make` builds one from a
 * canonical unit quaternion the core returned; `write` checks that `r` is a
 * live Rotation (a TypeError naming `param` otherwise) and writes its
 * quaternion `[x, y, z, w]` at `out[at]`.
 * @type {{ make: (x: number, y: number, z: number, w: number) => import('./index.js').Rotation,
 *   write: (r: unknown, param: string, out: Float64Array, at: number) => void }}
 */
export const rotationParts = /** @type {any} */ ({});
/** Creates objects without the public checks (a module-private token). */
export const INTERNAL = Symbol('rotkit.internal');
