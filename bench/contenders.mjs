// Every contender of every conversion, behind one small interface so the
// timing loop, the correctness check and the accuracy runs share them:
//
//   const c = contender.make(capacity)
//   c.load(input, n)   untimed: hand over (or copy in, for zero-copy) the data
//   c.exec(n)          timed:   convert the first n items
//   c.result(n)        untimed: the n outputs as a Float64Array (null if none)
//   c.free()
//
// Conventions (checked numerically against rotkit before anything is timed):
// rotkit 'ZYX' [yaw, pitch, roll] = three.js Euler(roll, pitch, yaw, 'ZYX');
// quaternions [x, y, z, w]; rotkit matrices row-major for column vectors,
// three.js Matrix4.elements and gl-matrix mat3 column-major.
import { createRequire } from 'node:module';
import * as THREE from 'three';
import glMatrix from 'gl-matrix';

const require = createRequire(import.meta.url);
export const rotkit = require('../pkg');
const { Rotation, convert, Batch } = rotkit;
const { quat, mat3 } = glMatrix;

/** The four conversions: rotkit options and numbers per input / output item. */
export const CONVERSIONS = {
  q2e: { title: 'quaternion → ZYX Euler', opts: { from: 'quaternion', to: 'euler', seq: 'ZYX' }, si: 4, so: 3 },
  e2q: { title: 'ZYX Euler → quaternion', opts: { from: 'euler', to: 'quaternion', seq: 'ZYX' }, si: 3, so: 4 },
  q2m: { title: 'quaternion → 3×3 matrix', opts: { from: 'quaternion', to: 'matrix' }, si: 4, so: 9 },
  m2q: { title: 'matrix → quaternion', opts: { from: 'matrix', to: 'quaternion' }, si: 9, so: 4 },
};

const RAD2DEG = 180 / Math.PI;

// ---------------------------------------------------------------- rotkit ---

function rkBatch(conv) {
  const { opts, si, so } = CONVERSIONS[conv];
  return (cap) => {
    const b = new Batch(cap, opts);
    return {
      load(input, n) { b.input.set(n * si === input.length ? input : input.subarray(0, n * si)); },
      exec(n) { b.run(n); },
      result(n) { return b.output.slice(0, n * so); },
      free() { b.free(); },
    };
  };
}

function rkFill(conv) {
  const { opts } = CONVERSIONS[conv];
  return (cap) => {
    const b = new Batch(cap, opts);
    let src;
    return {
      load(input) { src = input; },
      exec() { b.input.set(src); },
      result() { return null; },
      free() { b.free(); },
    };
  };
}

function rkRead(conv) {
  const { opts, so } = CONVERSIONS[conv];
  return (cap) => {
    const b = new Batch(cap, opts);
    const out = new Float64Array(cap * so);
    return {
      load(input, n) { b.input.set(input); b.run(n); },
      exec() { out.set(b.output); },
      result() { return null; },
      free() { b.free(); },
    };
  };
}

function rkConvertOut(conv) {
  const { opts, si, so } = CONVERSIONS[conv];
  return (cap) => {
    const out = new Float64Array(cap * so);
    let src;
    return {
      load(input) { src = input; },
      exec(n) {
        const full = n === cap && src.length === n * si;
        convert(full ? src : src.subarray(0, n * si), { ...opts, out: full ? out : out.subarray(0, n * so) });
      },
      result(n) { return out.slice(0, n * so); },
      free() {},
    };
  };
}

function rkConvertAlloc(conv) {
  const { opts, si } = CONVERSIONS[conv];
  return () => {
    let src, last;
    return {
      load(input) { src = input; },
      exec(n) { last = convert(src.length === n * si ? src : src.subarray(0, n * si), opts); },
      result() { return last; },
      free() { last = null; },
    };
  };
}

/**
 * What any function returning a new Float64Array of the results pays before
 * it computes anything: allocating it and writing each number once (the
 * fresh memory's first touch). V8 takes large buffers from the system
 * allocator, so this depends on the size: glibc maps a buffer above its
 * largest mmap threshold (32 MiB) anew each time, page faults included.
 */
function allocation(conv) {
  const { so } = CONVERSIONS[conv];
  return () => {
    let last;
    return {
      load() {},
      exec(n) { last = new Float64Array(n * so).fill(0.5); },
      result() { return null; },
      free() { last = null; },
    };
  };
}

/** One rotation per wasm call through a reused capacity-1 Batch and its runOne(). */
const rkSingleLoops = {
  q2e(b, src, dst, n) {
    const inp = b.input, out = b.output;
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 3 * i;
      inp[0] = src[s]; inp[1] = src[s + 1]; inp[2] = src[s + 2]; inp[3] = src[s + 3];
      b.runOne();
      dst[d] = out[0]; dst[d + 1] = out[1]; dst[d + 2] = out[2];
    }
  },
  e2q(b, src, dst, n) {
    const inp = b.input, out = b.output;
    for (let i = 0; i < n; i++) {
      const s = 3 * i, d = 4 * i;
      inp[0] = src[s]; inp[1] = src[s + 1]; inp[2] = src[s + 2];
      b.runOne();
      dst[d] = out[0]; dst[d + 1] = out[1]; dst[d + 2] = out[2]; dst[d + 3] = out[3];
    }
  },
  q2m(b, src, dst, n) {
    const inp = b.input, out = b.output;
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 9 * i;
      inp[0] = src[s]; inp[1] = src[s + 1]; inp[2] = src[s + 2]; inp[3] = src[s + 3];
      b.runOne();
      for (let k = 0; k < 9; k++) dst[d + k] = out[k];
    }
  },
  m2q(b, src, dst, n) {
    const inp = b.input, out = b.output;
    for (let i = 0; i < n; i++) {
      const s = 9 * i, d = 4 * i;
      for (let k = 0; k < 9; k++) inp[k] = src[s + k];
      b.runOne();
      dst[d] = out[0]; dst[d + 1] = out[1]; dst[d + 2] = out[2]; dst[d + 3] = out[3];
    }
  },
};

function rkSingle(conv) {
  const { opts, so } = CONVERSIONS[conv];
  const loop = rkSingleLoops[conv];
  return (cap) => {
    const b = new Batch(1, opts);
    const dst = new Float64Array(cap * so);
    let src;
    return {
      load(input) { src = input; },
      // The views are taken once per call of exec (runOne does not allocate).
      exec(n) { loop(b, src, dst, n); },
      result(n) { return dst.slice(0, n * so); },
      free() { b.free(); },
    };
  };
}

/** The single-rotation API: a Rotation object per item (plain JS objects: nothing to free). */
const m9 = new Float64Array(9);
const rkObjectLoops = {
  q2e(src, dst, n, t) {
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 3 * i;
      t[0] = src[s]; t[1] = src[s + 1]; t[2] = src[s + 2]; t[3] = src[s + 3];
      const r = Rotation.fromQuaternion(t);
      const a = r.toEuler('ZYX').angles;
      dst[d] = a[0]; dst[d + 1] = a[1]; dst[d + 2] = a[2];
    }
  },
  e2q(src, dst, n, t) {
    for (let i = 0; i < n; i++) {
      const s = 3 * i, d = 4 * i;
      t[0] = src[s]; t[1] = src[s + 1]; t[2] = src[s + 2];
      const r = Rotation.fromEuler('ZYX', t);
      const q = r.toQuaternion();
      dst[d] = q[0]; dst[d + 1] = q[1]; dst[d + 2] = q[2]; dst[d + 3] = q[3];
    }
  },
  q2m(src, dst, n, t) {
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 9 * i;
      t[0] = src[s]; t[1] = src[s + 1]; t[2] = src[s + 2]; t[3] = src[s + 3];
      // toMatrix(out): a new 9-number Float64Array is a V8 off-heap
      // allocation (about 0.7 µs); hot loops pass their own. Copied out by
      // index, as three.js's loop copies its elements (dst.set(m9, d), a
      // builtin call, took 9 ns more an item).
      Rotation.fromQuaternion(t).toMatrix(m9);
      dst[d] = m9[0]; dst[d + 1] = m9[1]; dst[d + 2] = m9[2];
      dst[d + 3] = m9[3]; dst[d + 4] = m9[4]; dst[d + 5] = m9[5];
      dst[d + 6] = m9[6]; dst[d + 7] = m9[7]; dst[d + 8] = m9[8];
    }
  },
  m2q(src, dst, n, t) {
    for (let i = 0; i < n; i++) {
      const s = 9 * i, d = 4 * i;
      for (let k = 0; k < 9; k++) t[k] = src[s + k];
      const r = Rotation.fromMatrix(t);
      const q = r.toQuaternion();
      dst[d] = q[0]; dst[d + 1] = q[1]; dst[d + 2] = q[2]; dst[d + 3] = q[3];
    }
  },
};

function rkObjects(conv) {
  const { so } = CONVERSIONS[conv];
  const loop = rkObjectLoops[conv];
  return (cap) => {
    const dst = new Float64Array(cap * so);
    const t = new Float64Array(CONVERSIONS[conv].si);
    let src;
    return {
      load(input) { src = input; },
      exec(n) { loop(src, dst, n, t); },
      result(n) { return dst.slice(0, n * so); },
      free() {},
    };
  };
}

// -------------------------------------------------------------- three.js ---

const threeLoops = {
  q2e(src, dst, n, s3) {
    const { q, e } = s3;
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 3 * i;
      q.set(src[s], src[s + 1], src[s + 2], src[s + 3]);
      e.setFromQuaternion(q, 'ZYX');
      dst[d] = e.z; dst[d + 1] = e.y; dst[d + 2] = e.x;
    }
  },
  e2q(src, dst, n, s3) {
    const { q, e } = s3;
    for (let i = 0; i < n; i++) {
      const s = 3 * i, d = 4 * i;
      e.set(src[s + 2], src[s + 1], src[s], 'ZYX');
      q.setFromEuler(e);
      dst[d] = q.x; dst[d + 1] = q.y; dst[d + 2] = q.z; dst[d + 3] = q.w;
    }
  },
  q2m(src, dst, n, s3) {
    const { q, m } = s3;
    const te = m.elements;
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 9 * i;
      q.set(src[s], src[s + 1], src[s + 2], src[s + 3]);
      m.makeRotationFromQuaternion(q);
      dst[d] = te[0]; dst[d + 1] = te[4]; dst[d + 2] = te[8];
      dst[d + 3] = te[1]; dst[d + 4] = te[5]; dst[d + 5] = te[9];
      dst[d + 6] = te[2]; dst[d + 7] = te[6]; dst[d + 8] = te[10];
    }
  },
  m2q(src, dst, n, s3) {
    const { q, m } = s3;
    const te = m.elements;
    for (let i = 0; i < n; i++) {
      const s = 9 * i, d = 4 * i;
      // The 3×3 block of a Matrix4 (column-major), written directly.
      te[0] = src[s]; te[4] = src[s + 1]; te[8] = src[s + 2];
      te[1] = src[s + 3]; te[5] = src[s + 4]; te[9] = src[s + 5];
      te[2] = src[s + 6]; te[6] = src[s + 7]; te[10] = src[s + 8];
      q.setFromRotationMatrix(m);
      dst[d] = q.x; dst[d + 1] = q.y; dst[d + 2] = q.z; dst[d + 3] = q.w;
    }
  },
};

function three(conv) {
  const { so } = CONVERSIONS[conv];
  const loop = threeLoops[conv];
  return (cap) => {
    const s3 = { q: new THREE.Quaternion(), e: new THREE.Euler(0, 0, 0, 'ZYX'), m: new THREE.Matrix4() };
    const dst = new Float64Array(cap * so);
    let src;
    return {
      load(input) { src = input; },
      exec(n) { loop(src, dst, n, s3); },
      result(n) { return dst.slice(0, n * so); },
      free() {},
    };
  };
}

// ------------------------------------------------------------- gl-matrix ---

/**
 * gl-matrix 3.4.4's order string for the rotation rotkit calls 'ZYX',
 * found numerically at start-up (see checkGlMatrixOrder); 'zyx' expected.
 */
export const glOrder = { value: 'zyx' };

const glLoops = {
  e2q(src, dst, n, t) {
    const q = t.q, order = glOrder.value;
    for (let i = 0; i < n; i++) {
      const s = 3 * i, d = 4 * i;
      // gl-matrix takes degrees: x = roll, y = pitch, z = yaw.
      quat.fromEuler(q, src[s + 2] * RAD2DEG, src[s + 1] * RAD2DEG, src[s] * RAD2DEG, order);
      dst[d] = q[0]; dst[d + 1] = q[1]; dst[d + 2] = q[2]; dst[d + 3] = q[3];
    }
  },
  q2m(src, dst, n, t) {
    const q = t.q, m = t.m;
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 9 * i;
      q[0] = src[s]; q[1] = src[s + 1]; q[2] = src[s + 2]; q[3] = src[s + 3];
      mat3.fromQuat(m, q);
      dst[d] = m[0]; dst[d + 1] = m[3]; dst[d + 2] = m[6];
      dst[d + 3] = m[1]; dst[d + 4] = m[4]; dst[d + 5] = m[7];
      dst[d + 6] = m[2]; dst[d + 7] = m[5]; dst[d + 8] = m[8];
    }
  },
  m2q(src, dst, n, t) {
    const q = t.q, m = t.m;
    for (let i = 0; i < n; i++) {
      const s = 9 * i, d = 4 * i;
      m[0] = src[s]; m[3] = src[s + 1]; m[6] = src[s + 2];
      m[1] = src[s + 3]; m[4] = src[s + 4]; m[7] = src[s + 5];
      m[2] = src[s + 6]; m[5] = src[s + 7]; m[8] = src[s + 8];
      quat.fromMat3(q, m);
      dst[d] = q[0]; dst[d + 1] = q[1]; dst[d + 2] = q[2]; dst[d + 3] = q[3];
    }
  },
};

function gl(conv) {
  const { so } = CONVERSIONS[conv];
  const loop = glLoops[conv];
  return (cap) => {
    // Float64Array scratch: gl-matrix's own create() would give Float32Array.
    const t = { q: new Float64Array(4), m: new Float64Array(9) };
    const dst = new Float64Array(cap * so);
    let src;
    return {
      load(input) { src = input; },
      exec(n) { loop(src, dst, n, t); },
      result(n) { return dst.slice(0, n * so); },
      free() {},
    };
  };
}

/** gl-matrix quat.fromEuler for ZYX [yaw, pitch, roll] with the given order (degrees in). */
export function glFromEuler(yaw, pitch, roll, order) {
  return quat.fromEuler(new Float64Array(4), roll * RAD2DEG, pitch * RAD2DEG, yaw * RAD2DEG, order);
}

// -------------------------------------------------------------- plain JS ---

const plainLoops = {
  // Textbook (e.g. Wikipedia): roll = atan2, pitch = asin (clamped), yaw = atan2.
  q2e(src, dst, n) {
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 3 * i;
      const x = src[s], y = src[s + 1], z = src[s + 2], w = src[s + 3];
      const sp = 2 * (w * y - z * x);
      dst[d] = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
      dst[d + 1] = Math.asin(sp > 1 ? 1 : sp < -1 ? -1 : sp);
      dst[d + 2] = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    }
  },
  // Half-angle product.
  e2q(src, dst, n) {
    for (let i = 0; i < n; i++) {
      const s = 3 * i, d = 4 * i;
      const hy = 0.5 * src[s], hp = 0.5 * src[s + 1], hr = 0.5 * src[s + 2];
      const cy = Math.cos(hy), sy = Math.sin(hy);
      const cp = Math.cos(hp), sp = Math.sin(hp);
      const cr = Math.cos(hr), sr = Math.sin(hr);
      dst[d] = sr * cp * cy - cr * sp * sy;
      dst[d + 1] = cr * sp * cy + sr * cp * sy;
      dst[d + 2] = cr * cp * sy - sr * sp * cy;
      dst[d + 3] = cr * cp * cy + sr * sp * sy;
    }
  },
  // Standard unit-quaternion matrix.
  q2m(src, dst, n) {
    for (let i = 0; i < n; i++) {
      const s = 4 * i, d = 9 * i;
      const x = src[s], y = src[s + 1], z = src[s + 2], w = src[s + 3];
      const x2 = x + x, y2 = y + y, z2 = z + z;
      const xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
      const wx = w * x2, wy = w * y2, wz = w * z2;
      dst[d] = 1 - (yy + zz); dst[d + 1] = xy - wz; dst[d + 2] = xz + wy;
      dst[d + 3] = xy + wz; dst[d + 4] = 1 - (xx + zz); dst[d + 5] = yz - wx;
      dst[d + 6] = xz - wy; dst[d + 7] = yz + wx; dst[d + 8] = 1 - (xx + yy);
    }
  },
  // The common trace / largest-diagonal branch formula.
  m2q(src, dst, n) {
    for (let i = 0; i < n; i++) {
      const s = 9 * i, d = 4 * i;
      const m00 = src[s], m01 = src[s + 1], m02 = src[s + 2];
      const m10 = src[s + 3], m11 = src[s + 4], m12 = src[s + 5];
      const m20 = src[s + 6], m21 = src[s + 7], m22 = src[s + 8];
      const tr = m00 + m11 + m22;
      if (tr > 0) {
        const k = 0.5 / Math.sqrt(tr + 1);
        dst[d + 3] = 0.25 / k;
        dst[d] = (m21 - m12) * k;
        dst[d + 1] = (m02 - m20) * k;
        dst[d + 2] = (m10 - m01) * k;
      } else if (m00 > m11 && m00 > m22) {
        const k = 2 * Math.sqrt(1 + m00 - m11 - m22);
        dst[d + 3] = (m21 - m12) / k;
        dst[d] = 0.25 * k;
        dst[d + 1] = (m01 + m10) / k;
        dst[d + 2] = (m02 + m20) / k;
      } else if (m11 > m22) {
        const k = 2 * Math.sqrt(1 + m11 - m00 - m22);
        dst[d + 3] = (m02 - m20) / k;
        dst[d] = (m01 + m10) / k;
        dst[d + 1] = 0.25 * k;
        dst[d + 2] = (m12 + m21) / k;
      } else {
        const k = 2 * Math.sqrt(1 + m22 - m00 - m11);
        dst[d + 3] = (m10 - m01) / k;
        dst[d] = (m02 + m20) / k;
        dst[d + 1] = (m12 + m21) / k;
        dst[d + 2] = 0.25 * k;
      }
    }
  },
};

function plain(conv) {
  const { so } = CONVERSIONS[conv];
  const loop = plainLoops[conv];
  return (cap) => {
    const dst = new Float64Array(cap * so);
    let src;
    return {
      load(input) { src = input; },
      exec(n) { loop(src, dst, n); },
      result(n) { return dst.slice(0, n * so); },
      free() {},
    };
  };
}

// ---------------------------------------------------------------- lists ---

/**
 * The contenders of one conversion. kind: 'rotkit' variants are compared
 * with every 'peer'; 'aux' rows (fill / read / allocation costs) are shown, not compared.
 * fewer: items per timed call as a fraction of N (slow contenders).
 */
export function contendersOf(conv) {
  const list = [
    { id: 'batch', name: 'rotkit Batch.run (zero-copy)', kind: 'rotkit', make: rkBatch(conv) },
    { id: 'fill', name: '  └ batch.input.set(data) (fill only)', kind: 'aux', make: rkFill(conv) },
    { id: 'read', name: '  └ out.set(batch.output) (read only)', kind: 'aux', make: rkRead(conv) },
    { id: 'convert', name: 'rotkit convert(…, { out })', kind: 'rotkit', make: rkConvertOut(conv) },
    { id: 'convertAlloc', name: 'rotkit convert(…) new array', kind: 'rotkit', make: rkConvertAlloc(conv) },
    { id: 'alloc', name: '  └ new Float64Array(n·k).fill(x) (result allocation only)', kind: 'aux', make: allocation(conv) },
    { id: 'single', name: 'rotkit single-call (capacity-1 Batch)', kind: 'rotkit', make: rkSingle(conv) },
    { id: 'objects', name: 'rotkit Rotation objects', kind: 'rotkit', make: rkObjects(conv) },
    { id: 'three', name: 'three.js 0.187', kind: 'peer', make: three(conv) },
  ];
  if (glLoops[conv]) list.push({ id: 'gl', name: 'gl-matrix 3.4.4', kind: 'peer', make: gl(conv) });
  list.push({ id: 'plain', name: 'plain JS textbook loop', kind: 'peer', make: plain(conv) });
  return list;
}

export const factories = { rkBatch, rkObjects, rkConvertOut, three, gl, plain };
