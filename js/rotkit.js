// rotkit's JavaScript API: a thin layer over the wasm core's exports of
// plain numbers (src/wasm/). It checks argument types and shapes (a
// TypeError naming the parameter), moves numbers through the core's scratch
// area, turns the core's refusals into RangeErrors carrying its message,
// and builds the objects users see. The math is all in Rust.
//
// scripts/assemble-package.mjs turns this module into the package's builds:
// it adds a loader (js/load-node.cjs or js/load-web.js) that calls
// attach() with the instance's exports.

const SCRATCH_LEN = 32;
const TEXT_LEN = 256;

/** The wasm instance's exports, once loaded. */
let wasm = null;
/** The core's scratch area; length 0 once memory growth detaches it. */
let scratchView = new Float64Array(0);

const encoder = new TextEncoder();
const decoder = new TextDecoder();
/** Creates objects without the public checks (a module-private token). */
const INTERNAL = {};

function attach(exports) {
  wasm = exports;
  scratchView = new Float64Array(0);
}

/** The scratch area, re-viewed after the wasm memory grew. */
function scratch() {
  if (scratchView.length === 0) {
    if (wasm === null) throw new Error('rotkit: call init() (or initSync()) before using it');
    scratchView = new Float64Array(wasm.memory.buffer, wasm.rk_scratch(), SCRATCH_LEN);
  }
  return scratchView;
}

/** A number as a message shows it: 4 significant digits. */
function short(x) {
  return String(Number(x.toPrecision(4)));
}

/**
 * The RangeError for the core's last refusal, which it described in the
 * scratch and text areas (src/wasm/mod.rs, `fail`). The messages are those
 * of the Rust core's `Display for Error` (src/error.rs); keep the two in
 * step. A refusal about one item of a batch is prefixed with `prefix` and
 * the item.
 */
function refusal(prefix) {
  const s = scratch();
  const text = new Uint8Array(wasm.memory.buffer, wasm.rk_text(), s[2] + s[3]);
  const param = decoder.decode(text.subarray(0, s[2]));
  const reason = decoder.decode(text.subarray(s[2]));
  let message;
  switch (s[0]) {
    case 0:
      message = `${param}: every component must be finite (found NaN or ±Infinity)`;
      break;
    case 1:
      message = s[6]
        ? `${param}: length ${s[4]} is not a multiple of ${s[5]}, the numbers per item`
        : `${param}: length must be ${s[5]}, got ${s[4]}`;
      break;
    case 2:
      message = `${param}: the result does not fit in an f64 (it overflows)`;
      break;
    case 3:
      message = `${param}: is zero (norm 0), which gives no direction and no rotation`;
      break;
    case 4:
      message = `${param}: the axis is zero but the angle is not; a rotation needs a direction`;
      break;
    case 5:
      message =
        `${param}: '${lastSequence}' is not an Euler sequence (${reason}); use three of x, y, z with no two ` +
        `neighbours equal, all UPPERCASE for intrinsic (e.g. 'ZYX') or all lowercase for extrinsic (e.g. 'xyz')`;
      break;
    case 6:
      message = s[6]
        ? `${param}: not a rotation: ‖MᵀM − I‖ = ${short(s[5])} exceeds the tolerance ${short(s[7])}; ` +
          'pass { orthonormalize: true } to use the nearest rotation'
        : `${param}: not a rotation: its determinant is ${short(s[4])} (a rotation has +1; a value <= 0 ` +
          'means a reflection or a singular matrix, which no rotation can represent)';
      break;
    default:
      message = param;
  }
  return new RangeError(s[1] >= 0 ? `${prefix} item ${s[1]}: ${message}` : message);
}

/** A core call's status, or its refusal thrown (`prefix` names a batch's items). */
function ok(status, prefix = 'input') {
  if (status < 0) throw refusal(prefix);
  return status;
}

// ---- Reading arguments --------------------------------------------------

/** How a message describes a value's type. */
function typeName(v) {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  return typeof v;
}

/** What a message calls the object passed where a rotkit class belongs. */
function kindOf(v) {
  if (v === null || typeof v !== 'object') return typeName(v);
  return (v.constructor && v.constructor.name) || 'object';
}

function number(v, param) {
  if (typeof v !== 'number') throw new TypeError(`${param} must be a number, got ${typeName(v)}`);
  return v;
}

function isList(v) {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** Writes `n` numbers of the array or typed array `v` to scratch slot `at`. */
function put(v, n, param, at) {
  if (!isList(v)) {
    throw new TypeError(`${param} must be an array or typed array of ${n} numbers, got ${typeName(v)}`);
  }
  if (v.length !== n) throw new TypeError(`${param} must have ${n} numbers, got ${v.length}`);
  const s = scratch();
  for (let i = 0; i < n; i++) {
    const x = v[i];
    if (typeof x !== 'number') throw new TypeError(`${param}[${i}] must be a number, got ${typeName(x)}`);
    s[at + i] = x;
  }
}

/** A 3×3 matrix, 9 numbers row-major or 3 rows of 3, to scratch slots 0–8. */
function putMatrix(m, param) {
  if (isList(m) && m.length === 3 && Array.from(m).every(isList)) {
    for (let i = 0; i < 3; i++) put(m[i], 3, `${param}[${i}]`, 3 * i);
  } else if (isList(m) && m.length === 9) {
    put(m, 9, param, 0);
  } else {
    const got = isList(m) ? `${m.length} items` : typeName(m);
    throw new TypeError(`${param} must be 9 numbers (row-major) or 3 rows of 3 numbers, got ${got}`);
  }
}

/** `opts[key]`; `opts` may be undefined or null (every option absent). */
function option(opts, key) {
  if (opts === undefined || opts === null) return undefined;
  if (typeof opts !== 'object' || Array.isArray(opts)) {
    throw new TypeError(`opts must be an object such as { ${key}: … }, got ${typeName(opts)}`);
  }
  return opts[key];
}

/** A boolean option as 0 or 1; absent is 0. */
function flag(opts, key) {
  const v = option(opts, key);
  if (v === undefined) return 0;
  if (typeof v !== 'boolean') throw new TypeError(`opts.${key} must be a boolean, got ${typeName(v)}`);
  return v ? 1 : 0;
}

function textOption(opts, key) {
  const v = option(opts, key);
  if (v !== undefined && typeof v !== 'string') {
    throw new TypeError(`opts.${key} must be a string, got ${typeName(v)}`);
  }
  return v;
}

/** Codes of the sequences parsed so far (at most the 24 valid ones). */
const sequenceCodes = new Map();
/** The sequence being parsed, for the core's refusal of it. */
let lastSequence = '';

/** The last sequence looked up and its code: most code uses one sequence.
 * (Starts as an object no argument can be identical to.) */
let recentSequence = {};
let recentCode = -1;

/** The core's code for the Euler sequence `seq`, parsed by the core. */
function sequence(seq) {
  if (seq === recentSequence) return recentCode;
  if (typeof seq !== 'string') throw new TypeError(`seq must be a string, got ${typeName(seq)}`);
  let code = sequenceCodes.get(seq);
  if (code === undefined) {
    scratch();
    const text = new Uint8Array(wasm.memory.buffer, wasm.rk_text(), TEXT_LEN);
    lastSequence = seq;
    code = ok(wasm.rk_parse_sequence(encoder.encodeInto(seq, text).written));
    sequenceCodes.set(seq, code);
  }
  recentSequence = seq;
  recentCode = code;
  return code;
}

const disposeSymbol = typeof Symbol.dispose === 'symbol' ? Symbol.dispose : undefined;

// ---- Rotation -------------------------------------------------------------

export class Rotation {
  // The canonical unit quaternion the core returned; NaN after free().
  #x;
  #y;
  #z;
  #w;

  constructor(token, x, y, z, w) {
    if (token !== INTERNAL) {
      throw new TypeError(
        'Rotation has no public constructor: use Rotation.identity(), fromQuaternion, fromEuler, fromMatrix, fromAxisAngle or fromRotationVector',
      );
    }
    this.#x = x;
    this.#y = y;
    this.#z = z;
    this.#w = w;
  }

  /** The rotation the core left in scratch slots 0–3. */
  static #result(s) {
    return new Rotation(INTERNAL, s[0], s[1], s[2], s[3]);
  }

  /** Writes `r`'s quaternion to scratch slot `at`, checking it is a live Rotation. */
  static #put(r, param, at) {
    if (typeof r !== 'object' || r === null || !(#w in r)) {
      throw new TypeError(param === 'this' ? 'this must be a Rotation' : `${param} must be a Rotation, got ${kindOf(r)}`);
    }
    if (Number.isNaN(r.#w)) {
      throw new TypeError(`${param === 'this' ? 'this' : `${param}: this`} Rotation was freed by free() and cannot be used any more`);
    }
    const s = scratch();
    s[at] = r.#x;
    s[at + 1] = r.#y;
    s[at + 2] = r.#z;
    s[at + 3] = r.#w;
    return s;
  }

  static identity() {
    return new Rotation(INTERNAL, 0, 0, 0, 1);
  }

  static fromQuaternion(q, opts) {
    const scalarFirst = flag(opts, 'scalarFirst');
    put(q, 4, 'q', 0);
    ok(wasm.rk_from_quaternion(scalarFirst));
    return Rotation.#result(scratch());
  }

  static fromEuler(seq, angles, opts) {
    const degrees = flag(opts, 'degrees');
    const code = sequence(seq);
    put(angles, 3, 'angles', 0);
    ok(wasm.rk_from_euler(code, degrees));
    return Rotation.#result(scratch());
  }

  static fromMatrix(m, opts) {
    const orthonormalize = flag(opts, 'orthonormalize');
    putMatrix(m, 'm');
    ok(wasm.rk_from_matrix(orthonormalize));
    return Rotation.#result(scratch());
  }

  static fromAxisAngle(axis, angle, opts) {
    const degrees = flag(opts, 'degrees');
    put(axis, 3, 'axis', 0);
    scratchView[3] = number(angle, 'angle');
    ok(wasm.rk_from_axis_angle(degrees));
    return Rotation.#result(scratch());
  }

  static fromRotationVector(v, opts) {
    const degrees = flag(opts, 'degrees');
    put(v, 3, 'v', 0);
    ok(wasm.rk_from_rotation_vector(degrees));
    return Rotation.#result(scratch());
  }

  toQuaternion(opts) {
    const scalarFirst = flag(opts, 'scalarFirst');
    const s = Rotation.#put(this, 'this', 0);
    return scalarFirst ? Float64Array.of(s[3], s[0], s[1], s[2]) : s.slice(0, 4);
  }

  toEuler(seq, opts) {
    const degrees = flag(opts, 'degrees');
    const code = sequence(seq);
    const s = Rotation.#put(this, 'this', 0);
    const lock = wasm.rk_to_euler(code, degrees);
    return { angles: [s[0], s[1], s[2]], gimbalLock: lock === 1 };
  }

  toMatrix(out) {
    if (out !== undefined && !(isList(out) && out.length === 9)) {
      throw new TypeError(`out must be an array or typed array of 9 numbers, got ${isList(out) ? `${out.length} items` : typeName(out)}`);
    }
    const s = Rotation.#put(this, 'this', 0);
    wasm.rk_to_matrix();
    if (out === undefined) return s.slice(0, 9);
    for (let i = 0; i < 9; i++) out[i] = s[i];
    return out;
  }

  toAxisAngle(opts) {
    const degrees = flag(opts, 'degrees');
    const s = Rotation.#put(this, 'this', 0);
    wasm.rk_to_axis_angle(degrees);
    return { axis: [s[0], s[1], s[2]], angle: s[3] };
  }

  toRotationVector(opts) {
    const degrees = flag(opts, 'degrees');
    const s = Rotation.#put(this, 'this', 0);
    wasm.rk_to_rotation_vector(degrees);
    return s.slice(0, 3);
  }

  multiply(other) {
    Rotation.#put(this, 'this', 0);
    const s = Rotation.#put(other, 'other', 4);
    wasm.rk_multiply();
    return Rotation.#result(s);
  }

  inverse() {
    const s = Rotation.#put(this, 'this', 0);
    wasm.rk_inverse();
    return Rotation.#result(s);
  }

  apply(v) {
    const s = Rotation.#put(this, 'this', 0);
    put(v, 3, 'v', 4);
    ok(wasm.rk_apply());
    return s.slice(0, 3);
  }

  angleTo(other) {
    Rotation.#put(this, 'this', 0);
    const s = Rotation.#put(other, 'other', 4);
    wasm.rk_angle_to();
    return s[0];
  }

  slerp(other, t) {
    Rotation.#put(this, 'this', 0);
    Rotation.#put(other, 'other', 4);
    ok(wasm.rk_slerp(number(t, 't')));
    return Rotation.#result(scratch());
  }

  equals(other, tol) {
    Rotation.#put(this, 'this', 0);
    Rotation.#put(other, 'other', 4);
    const t = tol === undefined ? 1e-12 : number(tol, 'tol');
    if (!(t >= 0)) throw new RangeError(`tol must be a number ≥ 0, got ${t}`);
    return wasm.rk_equals(t) === 1;
  }

  free() {
    if (#w in this) this.#w = NaN;
  }
}
if (disposeSymbol) Rotation.prototype[disposeSymbol] = Rotation.prototype.free;

// ---- Quaternion -------------------------------------------------------------

/** Operation numbers of the core's rk_quaternion (src/wasm/quaternion.rs). */
const Q = { new: 0, fromArray: 1, add: 2, sub: 3, mul: 4, scale: 5, inverse: 6, norm: 7, normalize: 8, dot: 9, exp: 10, log: 11, toRotation: 12 };

export class Quaternion {
  // Always finite (the core checks every result); w is NaN after free().
  #x;
  #y;
  #z;
  #w;

  constructor(x, y, z, w) {
    if (x === INTERNAL) {
      this.#x = y[0];
      this.#y = y[1];
      this.#z = y[2];
      this.#w = y[3];
      return;
    }
    const s = scratch();
    s[0] = number(x, 'x');
    s[1] = number(y, 'y');
    s[2] = number(z, 'z');
    s[3] = number(w, 'w');
    ok(wasm.rk_quaternion(Q.new, 0));
    this.#x = x;
    this.#y = y;
    this.#z = z;
    this.#w = w;
  }

  /** `q`, checked to be a live Quaternion. */
  static #live(q, param) {
    if (typeof q !== 'object' || q === null || !(#w in q)) {
      throw new TypeError(param === 'this' ? 'this must be a Quaternion' : `${param} must be a Quaternion, got ${kindOf(q)}`);
    }
    if (Number.isNaN(q.#w)) {
      throw new TypeError(`${param === 'this' ? 'this' : `${param}: this`} Quaternion was freed by free() and cannot be used any more`);
    }
    return q;
  }

  /** Writes `q` to scratch slot `at`, checking it is a live Quaternion. */
  static #put(q, param, at) {
    Quaternion.#live(q, param);
    const s = scratch();
    s[at] = q.#x;
    s[at + 1] = q.#y;
    s[at + 2] = q.#z;
    s[at + 3] = q.#w;
    return s;
  }

  /** Runs core operation `op` on this and, for a binary one, `o`. */
  #call(op, binary, o, scalar) {
    if (binary) Quaternion.#put(o, 'o', 4);
    Quaternion.#put(this, 'this', 0);
    ok(wasm.rk_quaternion(op, scalar));
    return scratch();
  }

  static fromArray(a, opts) {
    const scalarFirst = flag(opts, 'scalarFirst');
    put(a, 4, 'a', 0);
    ok(wasm.rk_quaternion(Q.fromArray, 0));
    const s = scratch();
    return new Quaternion(INTERNAL, scalarFirst ? [s[1], s[2], s[3], s[0]] : s);
  }

  get x() {
    return Quaternion.#live(this, 'this').#x;
  }

  get y() {
    return Quaternion.#live(this, 'this').#y;
  }

  get z() {
    return Quaternion.#live(this, 'this').#z;
  }

  get w() {
    return Quaternion.#live(this, 'this').#w;
  }

  add(o) {
    return new Quaternion(INTERNAL, this.#call(Q.add, true, o, 0));
  }

  sub(o) {
    return new Quaternion(INTERNAL, this.#call(Q.sub, true, o, 0));
  }

  mul(o) {
    return new Quaternion(INTERNAL, this.#call(Q.mul, true, o, 0));
  }

  scale(s) {
    Quaternion.#live(this, 'this');
    return new Quaternion(INTERNAL, this.#call(Q.scale, false, undefined, number(s, 's')));
  }

  conjugate() {
    const s = Quaternion.#put(this, 'this', 0);
    return new Quaternion(INTERNAL, [-s[0], -s[1], -s[2], s[3]]);
  }

  inverse() {
    return new Quaternion(INTERNAL, this.#call(Q.inverse, false, undefined, 0));
  }

  norm() {
    return this.#call(Q.norm, false, undefined, 0)[0];
  }

  normalize() {
    return new Quaternion(INTERNAL, this.#call(Q.normalize, false, undefined, 0));
  }

  dot(o) {
    return this.#call(Q.dot, true, o, 0)[0];
  }

  exp() {
    return new Quaternion(INTERNAL, this.#call(Q.exp, false, undefined, 0));
  }

  log() {
    return new Quaternion(INTERNAL, this.#call(Q.log, false, undefined, 0));
  }

  toArray(opts) {
    const scalarFirst = flag(opts, 'scalarFirst');
    const s = Quaternion.#put(this, 'this', 0);
    return scalarFirst ? Float64Array.of(s[3], s[0], s[1], s[2]) : s.slice(0, 4);
  }

  toRotation() {
    const s = this.#call(Q.toRotation, false, undefined, 0);
    return new Rotation(INTERNAL, s[0], s[1], s[2], s[3]);
  }

  free() {
    if (#w in this) this.#w = NaN;
  }
}
if (disposeSymbol) Quaternion.prototype[disposeSymbol] = Quaternion.prototype.free;

// ---- analyzeMatrix and directx ----------------------------------------------

export function analyzeMatrix(m) {
  putMatrix(m, 'm');
  ok(wasm.rk_analyze_matrix());
  const s = scratch();
  return { determinant: s[0], orthonormalityError: s[1], distance: s[2] };
}

/** Function numbers of the core's rk_directx (src/wasm/directx.rs). */
const DX = {
  quaternionMultiply: 0,
  quaternionRotationMatrix: 1,
  matrixRotationQuaternion: 2,
  quaternionRotationRollPitchYaw: 3,
  matrixRotationRollPitchYaw: 4,
  quaternionToAxisAngle: 5,
  matrixRotationAxis: 6,
  matrixRotationX: 7,
  matrixRotationY: 8,
  matrixRotationZ: 9,
};

/** Runs DirectXMath function `f`; its first `n` result numbers. */
function dx(f, n) {
  ok(wasm.rk_directx(f));
  return scratch().slice(0, n);
}

/** pitch, yaw, roll to scratch slots 0–2. */
function putAngles(pitch, yaw, roll) {
  const s = scratch();
  s[0] = number(pitch, 'pitch');
  s[1] = number(yaw, 'yaw');
  s[2] = number(roll, 'roll');
}

export class directx {
  constructor() {
    throw new TypeError('directx is a namespace of static functions, not a class to construct');
  }

  static quaternionMultiply(q1, q2) {
    put(q1, 4, 'q1', 0);
    put(q2, 4, 'q2', 4);
    return dx(DX.quaternionMultiply, 4);
  }

  static quaternionRotationMatrix(m) {
    if (isList(m) && m.length === 16) {
      const upper = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
      // Check the other seven too: an XMMATRIX is 16 numbers.
      for (let i = 0; i < 16; i++) {
        if (typeof m[i] !== 'number') throw new TypeError(`m[${i}] must be a number, got ${typeName(m[i])}`);
      }
      put(upper, 9, 'm', 0);
    } else if (isList(m) && m.length === 9) {
      put(m, 9, 'm', 0);
    } else {
      throw new TypeError('m must be 16 numbers (an XMMATRIX, row-major) or 9 (its upper 3×3)');
    }
    return dx(DX.quaternionRotationMatrix, 4);
  }

  static matrixRotationQuaternion(q) {
    put(q, 4, 'q', 0);
    return dx(DX.matrixRotationQuaternion, 16);
  }

  static quaternionRotationRollPitchYaw(pitch, yaw, roll) {
    putAngles(pitch, yaw, roll);
    return dx(DX.quaternionRotationRollPitchYaw, 4);
  }

  static matrixRotationRollPitchYaw(pitch, yaw, roll) {
    putAngles(pitch, yaw, roll);
    return dx(DX.matrixRotationRollPitchYaw, 16);
  }

  static quaternionToAxisAngle(q) {
    put(q, 4, 'q', 0);
    const s = dx(DX.quaternionToAxisAngle, 4);
    return { axis: [s[0], s[1], s[2]], angle: s[3] };
  }

  static matrixRotationAxis(axis, angle) {
    put(axis, 3, 'axis', 0);
    scratchView[3] = number(angle, 'angle');
    return dx(DX.matrixRotationAxis, 16);
  }

  static matrixRotationX(angle) {
    scratch()[0] = number(angle, 'angle');
    return dx(DX.matrixRotationX, 16);
  }

  static matrixRotationY(angle) {
    scratch()[0] = number(angle, 'angle');
    return dx(DX.matrixRotationY, 16);
  }

  static matrixRotationZ(angle) {
    scratch()[0] = number(angle, 'angle');
    return dx(DX.matrixRotationZ, 16);
  }
}

// ---- Batch conversions ----------------------------------------------------

/** Representation codes of the core (src/wasm/batch.rs) and numbers per item. */
const REPRESENTATIONS = ['quaternion', 'euler', 'matrix', 'axisAngle', 'rotationVector'];
const STRIDES = [4, 3, 9, 4, 3];
/** Bits of the core's options argument. */
const DEGREES = 1;
const SCALAR_FIRST = 2;
const ORTHONORMALIZE = 4;
const INVALID_AS_NAN = 8;
/** The largest Batch: 2^24 items of 9 + 9 numbers is 2.4 GiB, about what wasm32 allows. */
const MAX_CAPACITY = 16777216;

/** `opts.invalid` as its option bit. */
function invalidBit(opts) {
  const v = textOption(opts, 'invalid');
  if (v === undefined || v === 'throw') return 0;
  if (v === 'nan') return INVALID_AS_NAN;
  throw new RangeError(`opts.invalid: '${v}' is not 'throw' or 'nan'`);
}

/** `opts[key]` ('from' or 'to') as [code, sequence code]. */
function representation(opts, key, seqKey) {
  const name = textOption(opts, key);
  if (name === undefined) {
    throw new TypeError(`opts.${key} is required: 'quaternion', 'euler', 'matrix', 'axisAngle' or 'rotationVector'`);
  }
  const code = REPRESENTATIONS.indexOf(name);
  if (code < 0) {
    throw new RangeError(`opts.${key}: '${name}' is not one of 'quaternion', 'euler', 'matrix', 'axisAngle', 'rotationVector'`);
  }
  if (code !== 1) return [code, 0];
  const seq = textOption(opts, seqKey) ?? textOption(opts, 'seq');
  if (seq === undefined) throw new TypeError(`opts.seq (or opts.${seqKey}) is required for Euler angles`);
  return [code, sequence(seq)];
}

/** Everything a conversion needs from `opts`: [from, fromSeq, to, toSeq, bits]. */
function conversion(opts) {
  const invalid = invalidBit(opts);
  const [from, fromSeq] = representation(opts, 'from', 'fromSeq');
  const [to, toSeq] = representation(opts, 'to', 'toSeq');
  const bits =
    invalid |
    (flag(opts, 'degrees') && DEGREES) |
    (flag(opts, 'scalarFirst') && SCALAR_FIRST) |
    (flag(opts, 'orthonormalize') && ORTHONORMALIZE);
  return [from, fromSeq, to, toSeq, bits];
}

function simpleBits(opts) {
  return invalidBit(opts) | (flag(opts, 'scalarFirst') && SCALAR_FIRST);
}

function typedNumbers(v, param) {
  if (!(v instanceof Float64Array || v instanceof Float32Array)) {
    throw new TypeError(`${param} must be a Float64Array or Float32Array, got ${typeName(v)}`);
  }
  return v;
}

/** `opts[key]` if given, which must be an instance of `type`. */
function typedOption(opts, key, type) {
  const v = option(opts, key);
  if (v !== undefined && !(v instanceof type)) throw new TypeError(`opts.${key} must be a ${type.name}, got ${typeName(v)}`);
  return v;
}

/** Memory from rk_alloc, or a RangeError when the wasm memory is exhausted. */
function allocate(bytes, what) {
  scratch();
  const ptr = wasm.rk_alloc(bytes);
  if (ptr === 0) throw new RangeError(`${what}: not enough wasm memory for ${bytes} bytes`);
  return ptr;
}

/**
 * Runs `call(pointers…)` over wasm copies of the Float64Array/Float32Array
 * `inputs`, with an output of `outLen` numbers and, if `lock` is given, a
 * byte per item for gimbal-lock flags; returns the output in `out` or a new
 * Float64Array. A refused item is reported as `${prefix} item i`.
 */
function withBuffers(inputs, outLen, out, lock, prefix, call) {
  // Views on rotkit's own memory (a Batch's input or output) would be
  // detached if the allocation below grows it: inputs are copied first,
  // and outputs there are refused.
  scratch();
  inputs = inputs.map((a) => (a.buffer === wasm.memory.buffer ? a.slice() : a));
  for (const [view, name] of [[out, 'opts.out'], [lock, 'opts.gimbalLock']]) {
    if (view && view.buffer === wasm.memory.buffer) {
      throw new TypeError(`${name} must not be a view on rotkit's wasm memory (a Batch's buffers): this call may grow that memory and detach it`);
    }
  }
  const lens = inputs.map((a) => a.length);
  const total = lens.reduce((a, b) => a + b, 0) + outLen;
  const lockLen = lock ? lock.length : 0;
  const bytes = 8 * total + lockLen;
  const ptr = allocate(bytes, 'convert');
  try {
    const heap = new Float64Array(wasm.memory.buffer);
    const ptrs = [];
    let at = ptr;
    inputs.forEach((a, i) => {
      heap.set(a, at / 8);
      ptrs.push(at, lens[i]);
      at += 8 * lens[i];
    });
    const outPtr = at;
    const lockPtr = lock ? outPtr + 8 * outLen : 0;
    ok(call(...ptrs, outPtr, outLen, lockPtr, lockLen), prefix);
    const result = new Float64Array(wasm.memory.buffer, outPtr, outLen);
    if (lock) lock.set(new Uint8Array(wasm.memory.buffer, lockPtr, lockLen));
    if (out) {
      out.set(result);
      return out;
    }
    return result.slice();
  } finally {
    wasm.rk_free(ptr);
  }
}

/** `opts.out`, which must have `len` numbers. */
function outOption(opts, len, valid) {
  const out = typedOption(opts, 'out', Float64Array);
  if (out && valid && out.length !== len) throw new RangeError(`opts.out: length must be ${len}, got ${out.length}`);
  return out;
}

export function convert(input, opts) {
  const [from, fromSeq, to, toSeq, bits] = conversion(opts);
  typedNumbers(input, 'input');
  const lock = typedOption(opts, 'gimbalLock', Uint8Array);
  const n = Math.floor(input.length / STRIDES[from]);
  const outLen = n * STRIDES[to];
  const out = outOption(opts, outLen, input.length % STRIDES[from] === 0);
  return withBuffers([input], outLen, out, lock, 'input', (inPtr, inLen, outPtr, len, lockPtr, lockLen) =>
    wasm.rk_convert(from, fromSeq, to, toSeq, bits, inPtr, inLen, outPtr, len, lockPtr, lockLen),
  );
}

export function applyRotations(quaternions, vectors, opts) {
  const bits = simpleBits(opts);
  typedNumbers(quaternions, 'quaternions');
  typedNumbers(vectors, 'vectors');
  const outLen = vectors.length - (vectors.length % 3);
  const out = outOption(opts, outLen, vectors.length % 3 === 0);
  return withBuffers([quaternions, vectors], outLen, out, null, 'vectors', (q, nq, v, nv, outPtr, len) =>
    wasm.rk_apply_rotations(bits, q, nq, v, nv, outPtr, len),
  );
}

export function composeRotations(a, b, opts) {
  const bits = simpleBits(opts);
  typedNumbers(a, 'a');
  typedNumbers(b, 'b');
  const outLen = 4 * Math.max(Math.floor(a.length / 4), Math.floor(b.length / 4));
  const out = outOption(opts, outLen, a.length % 4 === 0 && b.length % 4 === 0);
  return withBuffers([a, b], outLen, out, null, 'a·b', (pa, na, pb, nb, outPtr, len) =>
    wasm.rk_compose_rotations(bits, pa, na, pb, nb, outPtr, len),
  );
}

/** Releases a forgotten Batch's buffers. */
const batchBuffers =
  typeof FinalizationRegistry === 'function'
    ? new FinalizationRegistry((ptr) => wasm.rk_free(ptr))
    : { register() {}, unregister() {} };

export class Batch {
  #ptr = 0;
  #capacity = 0;
  #from;
  #fromSeq;
  #to;
  #toSeq;
  #bits;
  /** Addresses of the output and gimbal-lock buffers (input is at #ptr). */
  #out;
  #lock;

  constructor(capacity, opts) {
    number(capacity, 'capacity');
    if (!(Number.isInteger(capacity) && capacity >= 0 && capacity <= MAX_CAPACITY)) {
      throw new RangeError(`capacity must be a whole number from 0 to ${MAX_CAPACITY}, got ${capacity}`);
    }
    [this.#from, this.#fromSeq, this.#to, this.#toSeq, this.#bits] = conversion(opts);
    const si = STRIDES[this.#from];
    const so = STRIDES[this.#to];
    this.#ptr = allocate(8 * capacity * (si + so) + capacity, `Batch(${capacity})`);
    this.#out = this.#ptr + 8 * capacity * si;
    this.#lock = this.#out + 8 * capacity * so;
    this.#capacity = capacity;
    batchBuffers.register(this, this.#ptr, this);
  }

  /** This batch's buffer address, checking `this`. */
  static #live(b) {
    if (typeof b !== 'object' || b === null || !(#ptr in b)) throw new TypeError('this must be a Batch');
    if (b.#ptr === 0) throw new TypeError('this Batch was freed by free() and cannot be used any more');
    scratch();
    return b.#ptr;
  }

  get capacity() {
    Batch.#live(this);
    return this.#capacity;
  }

  get input() {
    const ptr = Batch.#live(this);
    return new Float64Array(wasm.memory.buffer, ptr, this.#capacity * STRIDES[this.#from]);
  }

  get output() {
    Batch.#live(this);
    return new Float64Array(wasm.memory.buffer, this.#out, this.#capacity * STRIDES[this.#to]);
  }

  get gimbalLock() {
    Batch.#live(this);
    return new Uint8Array(wasm.memory.buffer, this.#lock, this.#capacity);
  }

  runOne() {
    const ptr = Batch.#live(this);
    if (this.#capacity === 0) throw new RangeError('runOne needs a batch of capacity 1 or more');
    const lock = wasm.rk_convert_one(this.#from, this.#fromSeq, this.#to, this.#toSeq, this.#bits, ptr, this.#out, this.#lock);
    return ok(lock) === 1;
  }

  run(count) {
    const ptr = Batch.#live(this);
    let n = this.#capacity;
    if (count !== undefined) {
      number(count, 'count');
      if (!(Number.isInteger(count) && count >= 0 && count <= n)) {
        throw new RangeError(`count must be a whole number from 0 to the capacity ${n}, got ${count}`);
      }
      n = count;
    }
    const si = STRIDES[this.#from];
    const so = STRIDES[this.#to];
    ok(wasm.rk_convert(this.#from, this.#fromSeq, this.#to, this.#toSeq, this.#bits, ptr, n * si, this.#out, n * so, this.#lock, n));
  }

  free() {
    if (!(#ptr in this) || this.#ptr === 0) return;
    batchBuffers.unregister(this);
    wasm.rk_free(this.#ptr);
    this.#ptr = 0;
  }
}
if (disposeSymbol) Batch.prototype[disposeSymbol] = Batch.prototype.free;
