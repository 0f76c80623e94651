// "Paste anything": what a pasted text is, read from the usual printed
// forms of rotations. Pure logic; the page wires the UI and the panels.
//
// Recognised:
// - named components in any order, as ROS YAML (`orientation: {x: …, y: …,
//   z: …, w: …}`), JSON (`{"x": …}`), three.js (`Quaternion {_x: …}`) or
//   `w = …` lines: a quaternion, unambiguous. The four must be listed
//   together (only spaces, commas, semicolons and quotes between them), so
//   that the x, y, z of a position, a twist or a scale printed beside the
//   quaternion are never taken for its own; two such quaternions are refused;
// - MATLAB's `a + bi + cj + dk` (signs spaced from the numbers): w, x, y, z;
// - 4 numbers without names (Unity's `(x, y, z, w)`, a NumPy array, a list):
//   a quaternion whose order the user must say;
// - 9 numbers (NumPy, MATLAB, Eigen's `<<` output, nested lists): a matrix,
//   row-major as all of them print, but for three.js's `elements` (its
//   Matrix3 and Matrix4, as JSON.stringify or the console print them),
//   which are column-major;
// - 16 numbers: a homogeneous 4×4 matrix, whose rotation is its upper 3×3:
//   row-major when its last row is (0, 0, 0, 1) up to the last number,
//   column-major (three.js `elements`, OpenGL) when its translation is in
//   the 13th to 15th numbers instead, refused when it is neither;
// - three.js's Euler (`Euler {_x: …, _y: …, _z: …, _order: 'XYZ'}`, and its
//   source `new THREE.Euler(x, y, z, 'XYZ')`, order 'XYZ' when left out, or
//   `new Euler(x, y, z, 'XYZ')` with the order given: OGL's, whose default is
//   'YXZ', reads alike): its angles by axis, in radians, in its (intrinsic)
//   order, unambiguous;
// - Blender's `Euler((x, y, z), 'XYZ')`: angles by axis, in radians, about
//   the fixed axes in the order named (extrinsic: 'XYZ' is rotkit's 'xyz');
// - Unity's `Quaternion.Euler(x, y, z)`: degrees, z then x then y about the
//   fixed axes (rotkit's 'YXZ' with [y, x, z]), the numbers Unity prints;
// - `new THREE.Quaternion(x, y, z, w)` and `new BABYLON.Quaternion(x, y, z,
//   w)` (a bare `new Quaternion(…)` is w first in Quaternion.js, Hipparchus
//   and others, x first in Unity: asked);
//   each code form alone: with a second one, or other numbers beside it
//   (outside quotes: Blender's `"Cube.001"` is a name), the text is refused;
// - roll, pitch and yaw by name: ZYX intrinsic (yaw about z, then pitch,
//   then roll), whose unit the user must say;
// - x, y, z angles by name without an order: angles by axis, taken in the
//   convention chosen on the page (which must turn about three different
//   axes), whose unit the user must say;
// - 3 numbers: Euler angles whose unit the user must say.
// NaN, infinities, hexadecimal, a dangling exponent (`1.5e`), numbers
// that underflow to 0 and expressions (`pi/2`, `Math.PI / 2`, `90 * t`,
// `radians(90)`) are refused, never read as other numbers. Anything
// else is refused with the count it found. The text is scanned in one pass
// (capped at MAX_PASTE_LENGTH characters), so no input is slow.

import { decimalCommaHint } from './numparse.js';

/** The longest paste read. */
export const MAX_PASTE_LENGTH = 10000;

/** A number, or a name (matched so that its digits are not: `dtype=float32`, `Matrix4`, `q1`). */
const NUMBER_OR_NAME = /[A-Za-z_]\w*|[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?/g;
const NAMED = /(?:^|[^A-Za-z0-9])_?([wxyzWXYZ])["']?\s*[:=]\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)/dg;
/** The number matches of `text` (NUMBER_OR_NAME's, names left out). @param {string} text */
const numberMatches = (text) => [...text.matchAll(NUMBER_OR_NAME)].filter((m) => !/^[A-Za-z_]/.test(m[0]));
/** What may stand between two components of one named quaternion. */
const BETWEEN_NAMED = /^[\s,;"'_]*$/;
/** three.js's Euler order, as it prints it (`_order: 'XYZ'`). */
const THREE_ORDER = /\b_?order["']?\s*:\s*["']([XYZ]{3})["']/;
/** A number in source code (a C# `f` suffix allowed). */
const CODE_NUMBER = String.raw`([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)[fFdD]?`;
/** Three or four numbers between commas, captured. */
const CODE_ARGS = (n) => Array(n).fill(String.raw`\s*${CODE_NUMBER}\s*`).join(',');
/** An order argument, captured: `, 'XYZ'`. */
const CODE_ORDER = String.raw`(?:,\s*["']([XYZ]{3})["']\s*)?`;
/**
 * Rotations written as source code, each read as [kind, sequence of the
 * angles' axes (or the quaternion's components), unit]:
 * three.js `new THREE.Euler(x, y, z, order)` (not a method such as Unity's
 * `Quaternion.Euler`), Blender `Euler((x, y, z), order)`, Unity
 * `Quaternion.Euler(x, y, z)`, and three.js's and Babylon.js's `new
 * Quaternion(x, y, z, w)`. The patterns are global: every occurrence counts.
 */
const CODE_FORMS = [
  { re: new RegExp(String.raw`\bQuaternion\.Euler\s*\(${CODE_ARGS(3)}\)`, 'g'), euler: () => ({ seq: 'YXZ', axes: 'yxz', degrees: true, tool: 'Unity’s Quaternion.Euler' }) },
  { re: new RegExp(String.raw`(?<![\w.])(?:mathutils\.)?Euler\s*\(\s*[(\[]${CODE_ARGS(3)}[)\]]\s*${CODE_ORDER}\)`, 'g'), euler: (order = 'XYZ') => ({ seq: order.toLowerCase(), axes: order.toLowerCase(), degrees: false, tool: 'Blender’s Euler' }) },
  // A bare Euler(x, y, z) only with its order: OGL's default order is not three.js's.
  { re: new RegExp(String.raw`(?<![\w.])(THREE\.)?Euler\s*\(${CODE_ARGS(3)}${CODE_ORDER}\)`, 'g'), three: true, euler: (order = 'XYZ') => ({ seq: order, axes: order.toLowerCase(), degrees: false, tool: 'three.js’s Euler' }) },
  { re: new RegExp(String.raw`\bnew\s+(?:THREE|BABYLON)\.Quaternion\s*\(${CODE_ARGS(4)}\)`, 'g'), quaternion: true },
];

/**
 * What a rotation written as source code in `s` is (see CODE_FORMS), or
 * null; refused where there are two, or numbers besides its own (`count`,
 * the numbers in the whole text).
 */
function codeForm(s, count) {
  const found = [];
  for (const form of CODE_FORMS) {
    for (const m of s.matchAll(form.re)) {
      // (three.js's group 1 is the THREE. prefix: its numbers follow it.)
      const n = m.slice(form.three ? 2 : 1, (form.three ? 2 : 1) + (form.quaternion ? 4 : 3)).map(Number);
      const order = form.quaternion ? undefined : m[form.three ? 5 : 4];
      if (form.three && m[1] === undefined && order === undefined) continue;
      found.push({ form, n, order });
    }
  }
  if (found.length === 0) return null;
  if (found.length > 1) return { kind: 'error', message: `Found ${found.length} rotations written as code: paste one.` };
  const [{ form, n, order }] = found;
  if (count !== n.length) return { kind: 'error', message: `Found ${count - n.length} more ${count - n.length === 1 ? 'number' : 'numbers'} beside the rotation written as code: paste it alone.` };
  if (form.quaternion) return { kind: 'quaternion', xyzw: n, tool: 'new Quaternion(x, y, z, w) (three.js, Babylon.js)' };
  if (order !== undefined && new Set(order).size !== 3) return { kind: 'error', message: `The order ${quoted(order)} does not name three different axes.` };
  const { seq, axes, degrees, tool } = form.euler(order);
  const byAxis = { x: n[0], y: n[1], z: n[2] };
  return { kind: 'euler', seq, angles: [...axes].map((k) => byAxis[k]), ...(degrees ? { degrees } : {}), tool };
}

/** Roll, pitch and yaw by name (`roll: 10`, `"yaw"=30`). */
const RPY = /(?:^|[^A-Za-z0-9])["']?(roll|pitch|yaw)["']?\s*[:=]\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)/gi;
/** Texts that look like numbers but are none of the ones read: refused with what they are. */
const NOT_NUMBERS = [
  [/(?:^|[^A-Za-z0-9_])[-+]?(?:nan|inf|infinity)(?![A-Za-z0-9_])|∞/i, () => 'NaN and infinities are not numbers of a rotation: paste finite numbers.'],
  [/(?:^|[^A-Za-z0-9_.])[-+]?0[xX][0-9a-fA-F]+/, (m) => `${quoted(m)} is hexadecimal, which is not read: paste decimals.`],
  [/(?:^|[^A-Za-z0-9_.])[-+]?(?:\d+(?:\.\d*)?|\.\d+)[eE](?![-+]?\d)/, (m) => `${quoted(m)} is not a number: its exponent is missing.`],
  // Arithmetic would be read as its bare numbers (`Math.PI / 2` as 2).
  [/\bpi\b|π|\bPI\b|\b(?:radians|deg2rad|degToRad|toRadians)\s*\(|Deg2Rad|(?:\d|\b[A-Za-z_]\w*|\))\s*[*/]\s*(?:\d|\.\d|[A-Za-z_(])/,
    (_, s, m) => `${quoted(around(s, m.index))} is an expression, which is not read: paste its value, or type it into a panel's field (they read pi/2).`],
];

/**
 * The argument of `s` around index `at`: from the separator before it to the one after it
 * (commas, semicolons, brackets, line ends), parentheses inside it kept whole.
 */
function around(s, at) {
  let from = at, to = at, depth = 0;
  while (from > 0 && !/[,;[{\n]/.test(s[from - 1]) && !(s[from - 1] === '(' && depth === 0)) {
    if (s[from - 1] === ')') depth++;
    else if (s[from - 1] === '(') depth--;
    from--;
  }
  depth = 0;
  while (to < s.length && !/[,;\]}\n]/.test(s[to]) && !(s[to] === ')' && depth === 0)) {
    if (s[to] === '(') depth++;
    else if (s[to] === ')') depth--;
    to++;
  }
  return s.slice(from, to).trim();
}

/** A text as a message quotes it: trimmed, cut to 24 characters. */
function quoted(m) {
  const t = m.replace(/^[^-+0-9.∞A-Za-z]+/, '');
  return `“${t.length > 24 ? `${t.slice(0, 23)}…` : t}”`;
}

/** The word for `n` things: `1 number`, `6 numbers`. */
function count(n, what) {
  return `${n} ${what}${n === 1 ? '' : 's'}`;
}

/**
 * The runs of named components in `s`, as {x, y, …} each: components with
 * nothing but separators between them, a run ending where a name repeats or
 * after all four.
 */
function namedRuns(s) {
  const runs = [];
  let run = {};
  let end = 0;
  for (const m of s.matchAll(NAMED)) {
    const name = m[1].toLowerCase();
    if (name in run || !BETWEEN_NAMED.test(s.slice(end, m.indices[1][0]))) run = {};
    if (Object.keys(run).length === 0) runs.push(run);
    run[name] = Number(m[2]);
    end = m.indices[2][1];
    if (Object.keys(run).length === 4) run = {};
  }
  return runs;
}

/** What stands before MATLAB's x, y and z: a sign spaced from the number, after the unit i or j. */
const IJK_GAPS = [/^\s*([-+]?)\s*$/, /^\s*i\s*([-+]?)\s*$/, /^\s*j\s*([-+]?)\s*$/];

/**
 * MATLAB's quaternion display `a + bi + cj + dk` ('0.5 - 0.5i - 0.5j +
 * 0.5k', each sign spaced from its number) as [x, y, z, w], or null.
 * `numbers` are the text's number matches (NUMBER_OR_NAME).
 */
function ijkQuaternion(s, numbers) {
  if (numbers.length !== 4) return null;
  const end = (k) => numbers[k].index + numbers[k][0].length;
  if (!/^\s*k/.test(s.slice(end(3)))) return null;
  const v = [Number(numbers[0][0])];
  for (let k = 1; k < 4; k++) {
    const sign = IJK_GAPS[k - 1].exec(s.slice(end(k - 1), numbers[k].index));
    if (!sign || (!sign[1] && !/^[-+]/.test(numbers[k][0]))) return null;
    v.push((sign[1] === '-' ? -1 : 1) * Number(numbers[k][0]));
  }
  return [v[1], v[2], v[3], v[0]];
}

/** three.js's matrices, printed: their `elements` are column by column. */
const THREE_ELEMENTS = /\belements\b/;

/**
 * The rotation block of 16 numbers, row by row, and whether they were
 * column-major (always when `byColumns`); null when neither the last row nor
 * the last column is free of translation (not a homogeneous transform).
 */
function upper3x3(n, byColumns) {
  if (!byColumns && n[12] === 0 && n[13] === 0 && n[14] === 0) return { m: [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => n[i]), columnMajor: false };
  if (n[3] === 0 && n[7] === 0 && n[11] === 0) return { m: [0, 4, 8, 1, 5, 9, 2, 6, 10].map((i) => n[i]), columnMajor: true };
  return null;
}

/**
 * What `text` holds.
 * @returns {{ kind: 'quaternion', xyzw: number[], tool?: string } (`tool`: read from that code form)
 *   | { kind: 'quaternion?', numbers: number[] }
 *   | { kind: 'matrix', m: number[], from: 9 | 16, columnMajor?: true }
 *   | { kind: 'euler', seq: string, angles: number[], degrees?: true, tool?: string }
 *     (in sequence order, radians unless `degrees`; `tool` names the code form read)
 *   | { kind: 'euler?', angles: number[], seq?: string } (in sequence order; in `seq` where given)
 *   | { kind: 'euler?', byAxis: { x: number, y: number, z: number } } (angles by axis, no order)
 *   | { kind: 'error', message: string }}
 */
export function readPaste(text) {
  const s = String(text ?? '').replace(/\u2212/g, '-');
  if (s.length > MAX_PASTE_LENGTH) return { kind: 'error', message: `Too long: paste at most ${MAX_PASTE_LENGTH} characters.` };
  for (const [pattern, message] of NOT_NUMBERS) {
    const m = pattern.exec(s);
    if (m) return { kind: 'error', message: message(m[0], s, m) };
  }
  const matches = numberMatches(s);
  // Whole numbers joined by a bare comma (`0,5`) in a text that separates its numbers some
  // other way: the comma may be a decimal one, which would make two numbers of one. Some other
  // way is spaces within a line (`90 0 0,5`, `x: 1,5 y: 2`), a comma and a space (`0,1, 0,2`),
  // or rows (lines, or `;`) that are not a matrix's (`10,5;20;30`, `0,5;0,5`); rows of 3 or 4
  // alike are (`1,0,0\n0,1,0\n0,0,1`, MATLAB's `[1,0,0;0,1,0;0,0,1]`), and `[0.1,0.2, 0.3]`
  // joins no whole numbers.
  const gaps = matches.slice(1).map((m, i) => s.slice(matches[i].index + matches[i][0].length, m.index));
  const comma = matches.findIndex((m, i) => gaps[i] === ',' && /^[+-]?\d+$/.test(m[0]) && /^\d+$/.test(matches[i + 1][0]));
  if (comma >= 0) {
    const rowBreak = (g) => /[\n\r;]/.test(g);
    const rowCounts = [1];
    for (const g of gaps) {
      if (rowBreak(g)) rowCounts.push(1);
      else rowCounts[rowCounts.length - 1]++;
    }
    const spacedInLine = gaps.some((g) => !rowBreak(g) && /[ \t]/.test(g) && (!g.includes(',') || /^\s*,\s+$|^\s+,\s*$/.test(g)));
    const matrixRows = rowCounts.length === 1 || ((rowCounts[0] === 3 || rowCounts[0] === 4) && rowCounts.every((c) => c === rowCounts[0]));
    if (spacedInLine || !matrixRows) {
      const written = `${matches[comma][0]},${matches[comma + 1][0]}`;
      return { kind: 'error', message: `${quoted(written)} among numbers separated otherwise: if it is one number with a decimal comma, write a point (${written.replace(',', '.')}); else put a space after the comma.` };
    }
  }
  const numbers = matches.map((m) => Number(m[0]));
  if (!numbers.every(Number.isFinite)) return { kind: 'error', message: 'A number is too large for double precision.' };
  const lost = matches.find((m) => Number(m[0]) === 0 && /[1-9]/.test(m[0].replace(/[eE].*$/, '')));
  if (lost) return { kind: 'error', message: `${quoted(lost[0])} is too small for double precision: it would be read as 0.` };
  const runs = namedRuns(s);
  const named = runs.filter((r) => Object.keys(r).length === 4);
  if (named.length === 1) return { kind: 'quaternion', xyzw: ['x', 'y', 'z', 'w'].map((k) => named[0][k]) };
  if (named.length > 1) return { kind: 'error', message: `Found ${named.length} quaternions with named components: paste one.` };
  // The numbers outside quotes, which a code form must be all of (`"Cube.001"` is a name).
  const unquoted = s.replace(/"[^"\n]*"|'[^'\n]*'/g, (q) => ' '.repeat(q.length));
  const code = codeForm(s, numberMatches(unquoted).length);
  if (code) return code;
  const rpy = [...s.matchAll(RPY)];
  if (rpy.length > 0) {
    const by = Object.fromEntries(rpy.map((m) => [m[1].toLowerCase(), Number(m[2])]));
    if (rpy.length !== 3 || Object.keys(by).length !== 3) {
      return { kind: 'error', message: 'Found roll, pitch or yaw by name, but not each of the three once: paste all three.' };
    }
    return { kind: 'euler?', seq: 'ZYX', angles: [by.yaw, by.pitch, by.roll] };
  }
  const order = THREE_ORDER.exec(s)?.[1];
  const byAxis = runs.filter((r) => Object.keys(r).length === 3 && !('w' in r));
  if (order && new Set(order).size === 3 && byAxis.length === 1) {
    return { kind: 'euler', seq: order, angles: [...order.toLowerCase()].map((k) => byAxis[0][k]) };
  }
  // Angles named by axis, with no order given: by axis, never by position.
  if (byAxis.length === 1 && numbers.length === 3) return { kind: 'euler?', byAxis: { ...byAxis[0] } };
  const ijk = ijkQuaternion(s, matches);
  if (ijk) return { kind: 'quaternion', xyzw: ijk };
  const byColumns = THREE_ELEMENTS.test(s);
  switch (numbers.length) {
    case 4: return { kind: 'quaternion?', numbers };
    case 9: return byColumns ? { kind: 'matrix', m: [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => numbers[i]), from: 9, columnMajor: true } : { kind: 'matrix', m: numbers, from: 9 };
    case 16: {
      const block = upper3x3(numbers, byColumns);
      if (!block) return { kind: 'error', message: 'Found 16 numbers that are not a 4×4 transform: neither its last row nor its last column starts with 0, 0, 0.' };
      return { kind: 'matrix', m: block.m, from: 16, ...(block.columnMajor ? { columnMajor: true } : {}) };
    }
    case 3: return { kind: 'euler?', angles: numbers };
    case 0: return { kind: 'error', message: 'No numbers found: paste a quaternion, a matrix or Euler angles.' };
    default:
      return { kind: 'error', message: `Found ${count(numbers.length, 'number')}: a rotation is 3 (Euler angles), 4 (a quaternion), 9 (a 3×3 matrix) or 16 (a 4×4 matrix).${decimalCommaHint(s)}` };
  }
}
