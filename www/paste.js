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
//   Godot 4's Basis `[X: (…), Y: (…), Z: (…)]` is its columns;
// - 16 numbers: a homogeneous 4×4 matrix, whose rotation is its upper 3×3:
//   row-major when its last row is (0, 0, 0, 1) up to the last number,
//   column-major (three.js `elements`, OpenGL) when its translation is in
//   the 13th to 15th numbers instead, refused when it is neither; without
//   a translation to tell, row-major when printed as four rows (lines,
//   `;`, nested brackets: NumPy, Eigen, MATLAB, Unity), else (one flat list:
//   three.js `toArray()`, Babylon.js `m`, OpenGL) the user must say which;
// - Unreal Engine's `FRotator::ToString()` (`P=… Y=… R=…`) and the editor's copy of one
//   (`(Pitch=…,Yaw=…,Roll=…)`): its preset's
//   angles, read by the page with the preset (pitch and roll negated);
// - three.js's Euler (`Euler {_x: …, _y: …, _z: …, _order: 'XYZ'}`, and its
//   source `new THREE.Euler(x, y, z, 'XYZ')`, order 'XYZ' when left out, or
//   `new Euler(x, y, z, 'XYZ')` with the order given: OGL's, whose default is
//   'YXZ', reads alike): its angles by axis, in radians, in its (intrinsic)
//   order, unambiguous;
// - Blender's `Euler((x, y, z), 'XYZ')`: angles by axis, in radians, about
//   the fixed axes in the order named (extrinsic: 'XYZ' is rotkit's 'xyz');
// - Unity's `Quaternion.Euler(x, y, z)`: degrees, z then x then y about the
//   fixed axes (rotkit's 'YXZ' with [y, x, z]), the numbers Unity prints;
// - URDF's `rpy="r p y"` (a position `xyz="…"` beside it left out) and SDF's
//   `<pose>x y z r p y</pose>`: roll, pitch, yaw about the fixed x, y, z axes
//   (rotkit's 'xyz'), radians unless SDF's `degrees="true"`;
// - SciPy's `from_euler('xyz', [a, b, c], degrees=True)`: its sequence as it
//   is (rotkit's syntax), radians unless degrees=True; tf's (and
//   transforms3d's) `quaternion_from_euler(ai, aj, ak, axes)`, axes 'sxyz'
//   (static: extrinsic 'xyz') unless given, 'r…' rotating (intrinsic), in
//   radians; tf's `setRPY(roll, pitch, yaw)`: fixed axes x, y, z, radians;
//   one of these names written otherwise is refused, not read as bare numbers;
// - `new THREE.Quaternion(x, y, z, w)` and `new BABYLON.Quaternion(x, y, z,
//   w)` (a bare `new Quaternion(…)` is w first in Quaternion.js, Hipparchus
//   and others, x first in Unity: asked);
//   each code form alone: with a second one, or other numbers beside it
//   (outside quotes: Blender's `"Cube.001"` is a name), the text is refused;
// - roll, pitch and yaw by name, or as a list `rpy: [r, p, y]`: ZYX
//   intrinsic (yaw about z, then pitch, then roll), whose unit the user must say;
// - x, y, z angles by name without an order: angles by axis, taken in the
//   convention chosen on the page (which must turn about three different
//   axes), whose unit the user must say;
// - 3 numbers: Euler angles whose unit the user must say.
// Euler angles are refused where the text names a sequence ('xyz', "ZYX") or a
// degrees=… flag that no form above read: the fill would not use it.
// NaN, infinities, hexadecimal, a dangling exponent (`1.5e`), numbers
// that underflow to 0, expressions (`pi/2`, `Math.PI / 2`, `90 * t`,
// `radians(90)`), a number run into another (`90+45`, `1.5.3`, `2024-01-05`,
// `--30`), invisible characters (U+200B) and digits other than 0–9 (`９０`)
// are refused, never read as other numbers or dropped. Anything
// else is refused with the count it found. The text is scanned in one pass
// (capped at MAX_PASTE_LENGTH characters), so no input is slow.

import { decimalCommaHint, DECIMAL, STRAY, strayMessage } from './numparse.js';

/** The longest paste read. */
export const MAX_PASTE_LENGTH = 10000;

/** The transpose of the 3×3 `m` (9 numbers): 9 printed column by column as rows, and back. @param {number[]} m */
export const transposed = (m) => [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => m[k]);

/** A number, or a name (matched so that its digits are not: `dtype=float32`, `Matrix4`, `q1`). */
const NUMBER_OR_NAME = new RegExp(String.raw`[A-Za-z_]\w*|${DECIMAL}`, 'g');
const NAMED = new RegExp(String.raw`(?:^|[^A-Za-z0-9])_?([wxyzWXYZ])["']?\s*[:=]\s*(${DECIMAL})`, 'dg');
/** The number matches of `text` (NUMBER_OR_NAME's, names left out). @param {string} text */
const numberMatches = (text) => [...text.matchAll(NUMBER_OR_NAME)].filter((m) => !/^[A-Za-z_]/.test(m[0]));
/** What may stand between two components of one named quaternion. */
const BETWEEN_NAMED = /^[\s,;"'_]*$/;
/** three.js's Euler order, as it prints it (`_order: 'XYZ'`). */
const THREE_ORDER = /\b_?order["']?\s*:\s*["']([XYZ]{3})["']/;
/** A number in source code (a C# `f` suffix allowed). */
const CODE_NUMBER = `(${DECIMAL})[fFdD]?`;
/** A number in markup (URDF, SDF), captured. */
const MARKUP_NUMBER = `(${DECIMAL})`;
/** Three or four numbers between commas, captured. */
const CODE_ARGS = (n) => Array(n).fill(String.raw`\s*${CODE_NUMBER}\s*`).join(',');
/** An order argument, captured: `, 'XYZ'`. */
const CODE_ORDER = String.raw`(?:,\s*["']([XYZ]{3})["']\s*)?`;
/** The text of a match `m` of `s` blanked (its length kept, so that other indices stay). */
const blank = (s, m) => s.slice(0, m.index) + ' '.repeat(m[0].length) + s.slice(m.index + m[0].length);

/** An Euler rotation read from code: angles in sequence order, radians unless `degrees`. */
const euler = (seq, angles, degrees, tool) => ({ kind: 'euler', seq, angles, ...(degrees ? { degrees } : {}), tool });
/** Angles given per axis (`x, y, z`), in the order of `axes` ('yxz'). */
const byAxes = (n, axes) => [...axes].map((k) => n['xyz'.indexOf(k)]);
/** Why `seq` (letters of x, y, z in one case, written as `written`) is no sequence, as an error; or null. */
function sequenceProblem(seq, written) {
  const refuse = (why) => ({ kind: 'error', message: `${quoted(written)} ${why}` });
  if (!/^(?:[xyz]{3}|[XYZ]{3})$/.test(seq)) {
    return refuse(/^[xyz]{3}$/i.test(seq) ? 'mixes upper and lower case: upper case is intrinsic, lower case extrinsic, one or the other.' : 'is not three of the axes x, y and z.');
  }
  return seq[0] === seq[1] || seq[1] === seq[2] ? refuse('turns about the same axis twice in a row, which is no Euler sequence.') : null;
}
/** `n` numbers of match `m`, from its group `from`. */
const numbersOf = (m, from, n) => m.slice(from, from + n).map(Number);

/**
 * Rotations written as source code or markup, each with how `read(m)` makes a rotation (or
 * an error) of its match: three.js `new THREE.Euler(x, y, z, order)` (not a method such as
 * Unity's `Quaternion.Euler`), Blender `Euler((x, y, z), order)`, Unity
 * `Quaternion.Euler(x, y, z)`, three.js's and Babylon.js's `new Quaternion(x, y, z, w)`;
 * URDF's `rpy="r p y"` and SDF's `<pose>x y z r p y</pose>` (fixed axes x, y, z, radians
 * unless SDF's `degrees="true"`, as the URDF spec and SDFormat's specify_pose say); SciPy's `from_euler(seq,
 * angles, degrees)` (its sequence as rotkit writes it), tf's and transforms3d's
 * `quaternion_from_euler(ai, aj, ak, axes)` (axes 'sxyz' unless given: 's' static, extrinsic;
 * 'r' rotating, intrinsic, angles in sequence order) and tf's `setRPY(roll, pitch, yaw)`
 * (fixed axes x, y, z). The patterns are global: every occurrence counts. `read(m, s)` gives
 * null where the match is not that form after all. `head` finds a form's name, which written
 * otherwise than `re` reads is refused, never read as bare numbers (`name(h)` of the head's
 * match and `written`, how it is read, say so); `markup`: its numbers are in quotes, so
 * numbers in quotes beside it count, but for a position (`xyz="…"`), which is no rotation.
 */
const CODE_FORMS = [
  // Godot 4 prints a Basis as its columns (Basis's operator String); a Transform3D as its
  // basis's columns and its origin, O.
  {
    re: new RegExp(String.raw`\[\s*X:\s*\(${CODE_ARGS(3)}\)\s*,\s*Y:\s*\(${CODE_ARGS(3)}\)\s*,\s*Z:\s*\(${CODE_ARGS(3)}\)\s*(?:,\s*O:\s*\(${CODE_ARGS(3)}\)\s*)?\]`, 'g'),
    read: (m) => ({
      kind: 'matrix', m: [1, 4, 7, 2, 5, 8, 3, 6, 9].map((k) => Number(m[k])), from: 9, columnMajor: true,
      tool: m[10] === undefined ? 'Godot 4’s Basis (its columns X, Y, Z)' : 'Godot 4’s Transform3D (its basis’s columns X, Y, Z; the origin O left out)',
    }),
  },
  // Unreal's FRotator::ToString(): the tool's own angles, which its preset reads (by position
  // they would be another rotation: Unreal negates pitch and roll).
  {
    re: new RegExp(String.raw`\bP=${CODE_NUMBER}\s+Y=${CODE_NUMBER}\s+R=${CODE_NUMBER}`, 'g'),
    read: (m) => ({ kind: 'preset', preset: 'unreal-engine', angles: numbersOf(m, 1, 3), tool: 'Unreal Engine’s FRotator::ToString() (P=pitch Y=yaw R=roll)' }),
  },
  // The same angles as the editor copies them (ExportText): by name they would be read as
  // plain roll, pitch and yaw, Unreal's negations lost.
  {
    re: new RegExp(String.raw`\(\s*Pitch=${CODE_NUMBER}\s*,\s*Yaw=${CODE_NUMBER}\s*,\s*Roll=${CODE_NUMBER}\s*\)`, 'g'),
    read: (m) => ({ kind: 'preset', preset: 'unreal-engine', angles: numbersOf(m, 1, 3), tool: 'Unreal Engine’s FRotator as the editor copies it (Pitch=…,Yaw=…,Roll=…)' }),
  },
  {
    re: new RegExp(String.raw`\bQuaternion\.Euler\s*\(${CODE_ARGS(3)}\)`, 'g'),
    read: (m) => euler('YXZ', byAxes(numbersOf(m, 1, 3), 'yxz'), true, 'Unity’s Quaternion.Euler'),
  },
  {
    re: new RegExp(String.raw`(?<![\w.])(?:mathutils\.)?Euler\s*\(\s*[(\[]${CODE_ARGS(3)}[)\]]\s*${CODE_ORDER}\)`, 'g'),
    read(m) {
      const order = m[4] ?? 'XYZ';
      return orderProblem(order) ?? euler(order.toLowerCase(), byAxes(numbersOf(m, 1, 3), order.toLowerCase()), false, 'Blender’s Euler');
    },
  },
  // A bare Euler(x, y, z) only with its order: OGL's default order is not three.js's.
  {
    re: new RegExp(String.raw`(?<![\w.])(THREE\.)?Euler\s*\(${CODE_ARGS(3)}${CODE_ORDER}\)`, 'g'),
    read(m) {
      if (m[1] === undefined && m[5] === undefined) return null;
      const order = m[5] ?? 'XYZ';
      return orderProblem(order) ?? euler(order, byAxes(numbersOf(m, 2, 3), order.toLowerCase()), false, 'three.js’s Euler');
    },
  },
  {
    re: new RegExp(String.raw`\bnew\s+(?:THREE|BABYLON)\.Quaternion\s*\(${CODE_ARGS(4)}\)`, 'g'),
    read: (m) => ({ kind: 'quaternion', xyzw: numbersOf(m, 1, 4), tool: 'new Quaternion(x, y, z, w) (three.js, Babylon.js)' }),
  },
  {
    re: new RegExp(String.raw`\brpy\s*=\s*(["'])\s*${MARKUP_NUMBER}(?:\s*,\s*|\s+)${MARKUP_NUMBER}(?:\s*,\s*|\s+)${MARKUP_NUMBER}\s*\1`, 'g'),
    head: /\brpy\s*=\s*["']/, name: () => 'rpy=', written: 'rpy="roll pitch yaw" (URDF), with three numbers in radians', markup: true,
    read: (m, s) => euler('xyz', numbersOf(m, 2, 3), false, `URDF’s rpy${/\bxyz\s*=\s*["']/.test(s) ? ' (the position xyz beside it left out)' : ''}`),
  },
  {
    re: new RegExp(String.raw`<pose\b([^>]*)>\s*${MARKUP_NUMBER}${String.raw`\s+${MARKUP_NUMBER}`.repeat(5)}(?:\s+${MARKUP_NUMBER})?\s*</pose>`, 'g'),
    head: /<pose\b/, name: () => 'SDF’s <pose>', written: '<pose>x y z roll pitch yaw</pose> (SDF, radians unless degrees="true"), or x y z and a quaternion x y z w with rotation_format="quat_xyzw"', markup: true,
    read(m) {
      const format = /\brotation_format\s*=\s*["']([^"']*)["']/.exec(m[1])?.[1] ?? 'euler_rpy';
      const degrees = /\bdegrees\s*=\s*["']\s*true\s*["']/i.test(m[1]);
      const n = numbersOf(m, 2, 7);
      if (format === 'euler_rpy' && m[8] === undefined) return euler('xyz', n.slice(3, 6), degrees, 'SDF’s <pose> (its position x, y, z left out)');
      if (format === 'quat_xyzw' && m[8] !== undefined) return { kind: 'quaternion', xyzw: n.slice(3, 7), tool: 'SDF’s <pose> (its position x, y, z left out)' };
      return null;
    },
  },
  {
    re: new RegExp(String.raw`\bfrom_euler\s*\(\s*(?:seq\s*=\s*)?(["'])([A-Za-z]+)\1\s*,\s*(?:angles\s*=\s*)?(?:(?:np|numpy)\.array\s*\(\s*)?[\[(]${CODE_ARGS(3)}[\])]\s*\)?\s*(?:,\s*(?:degrees\s*=\s*)?(True|False)\s*)?,?\s*\)`, 'g'),
    head: /\bfrom_euler\s*\(/, name: () => 'SciPy’s from_euler', written: "from_euler('xyz', [a, b, c], degrees=True), with three axes and three numbers",
    read: (m) => sequenceProblem(m[2], m[2]) ?? euler(m[2], numbersOf(m, 3, 3), m[6] === 'True', 'SciPy’s from_euler'),
  },
  {
    re: new RegExp(String.raw`\b(quaternion_from_euler|euler_matrix|euler2quat|euler2mat)\s*\(${CODE_ARGS(3)}(?:,\s*(?:axes\s*=\s*)?(["'])([A-Za-z]+)\5\s*)?\)`, 'g'),
    head: /\b(quaternion_from_euler|euler_matrix|euler2quat|euler2mat)\s*\(/, name: (h) => `${toolkitOf(h[1])}’s ${h[1]}`,
    written: "quaternion_from_euler(ai, aj, ak, axes='sxyz'), with three numbers and axes of 's' (static) or 'r' (rotating) and three of x, y, z",
    read(m) {
      const axes = (m[6] ?? 'sxyz').toLowerCase();
      if (!/^[sr][xyz]{3}$/.test(axes)) return null;
      const seq = axes[0] === 's' ? axes.slice(1) : axes.slice(1).toUpperCase();
      return sequenceProblem(seq, m[6]) ?? euler(seq, numbersOf(m, 2, 3), false, `${toolkitOf(m[1])}’s ${m[1]} (axes ${axes})`);
    },
  },
  {
    re: new RegExp(String.raw`\b(setRPY|createQuaternionFromRPY|createQuaternionMsgFromRollPitchYaw)\s*\(${CODE_ARGS(3)}\)`, 'g'),
    head: /\b(setRPY|createQuaternion(?:Msg)?From(?:RPY|RollPitchYaw))\s*\(/, name: (h) => h[1], written: 'setRPY(roll, pitch, yaw), with three numbers in radians',
    read: (m) => euler('xyz', numbersOf(m, 2, 3), false, `tf’s ${m[1]}`),
  },
];

/** Why a three.js or Blender order names no three different axes, as an error; or null. */
function orderProblem(order) {
  return new Set(order).size === 3 ? null : { kind: 'error', message: `The order ${quoted(order)} does not name three different axes.` };
}

/** Whose Euler function `name` is: transforms3d's euler2…, else tf.transformations'. */
const toolkitOf = (name) => (name.startsWith('euler2') ? 'transforms3d' : 'tf');

/**
 * What a rotation written as source code or markup in `s` is (see CODE_FORMS), or null;
 * refused where there are two, or numbers besides its own, or a form's name written otherwise,
 * or (for Euler angles) a sequence or a unit named beside it (see unread).
 */
function codeForm(text) {
  // Runs of white space as one space: the forms' patterns then never split a long run among
  // their optional parts (from_euler's took minutes on 10,000 spaces before its closing bracket).
  const s = text.replace(/\s+/g, ' ');
  const found = [];
  for (const form of CODE_FORMS) {
    for (const m of s.matchAll(form.re)) {
      const rotation = form.read(m, s);
      if (rotation) found.push({ form, m, rotation });
    }
  }
  if (found.length > 1) return { kind: 'error', message: `Found ${found.length} rotations written as code: paste one.` };
  if (found.length === 0) {
    for (const form of CODE_FORMS) {
      const h = form.head?.exec(s);
      if (h) return { kind: 'error', message: `${form.name(h)} is read only when written ${form.written}; this text writes it otherwise, so nothing is read from it.` };
    }
    return null;
  }
  const [{ form, m, rotation }] = found;
  if (rotation.kind === 'error') return rotation;
  const rest = blank(s, m);
  // The numbers outside quotes, which a code form must be all of (`"Cube.001"` is a name); in
  // markup, whose numbers are in quotes, those outside its other attributes (a position
  // `xyz="0 0 0.1"`, a joint's `<limit lower="-1" …>`, a `name="xyz"`), which are no rotation.
  const others = form.markup ? rest.replace(/[\w:.-]+\s*=\s*(["'])[^"']*\1/g, ' ') : rest;
  const beside = numberMatches(form.markup ? others : rest.replace(/"[^"\n]*"|'[^'\n]*'/g, ' ')).length;
  if (beside > 0) return { kind: 'error', message: `Found ${count(beside, 'more number')} beside the rotation written as code: paste it alone.` };
  return rotation.kind === 'euler' ? unread(others) ?? rotation : rotation;
}

/** An Euler sequence written in quotes ('xyz', "ZYX", tf's 'rzyx'), not as a key (`"xyz": …`). */
const SEQUENCE_STRING = /(["'])([sr]?[xyz]{3})\1(?!\s*[:=])/gi;
/** A degrees flag (SciPy's `degrees=True`, JSON's `"degrees": false`). */
const DEGREES_FLAG = /\bdegrees["']?\s*[:=]\s*["']?(true|false)\b/i;

/**
 * The refusal of a text whose Euler angles would be read without a sequence or a unit it names
 * (`s`, the forms read blanked): what its angles mean depends on the tool, so it is not guessed.
 */
function unread(s) {
  for (const m of s.matchAll(SEQUENCE_STRING)) {
    const seq = m[2].replace(/^[sr]/i, '');
    if (seq[0].toLowerCase() === seq[1].toLowerCase() || seq[1].toLowerCase() === seq[2].toLowerCase()) continue;
    return { kind: 'error', message: `The text names the Euler sequence ${quoted(m[2])}, but not in a form read here (${READ_FORMS}): what its angles mean depends on the tool, so they are not guessed. Choose the convention in the Euler panel and type the angles there.` };
  }
  const flag = DEGREES_FLAG.exec(s);
  if (flag) return { kind: 'error', message: `The text says degrees=${flag[1]}, but not in a form read here (${READ_FORMS}): its unit is not guessed. Choose the units in the Euler panel and type the angles there.` };
  return null;
}
/** The forms that read a sequence or a unit, for the messages. */
const READ_FORMS = 'SciPy’s from_euler, tf’s quaternion_from_euler, URDF’s rpy, SDF’s <pose>, three.js’s and Blender’s Euler';

/** Roll, pitch and yaw by name (`roll: 10`, `"yaw"=30`). */
const RPY = new RegExp(String.raw`(?:^|[^A-Za-z0-9])["']?(roll|pitch|yaw)["']?\s*[:=]\s*(${DECIMAL})`, 'gi');
/** Roll, pitch and yaw as one list named rpy (`rpy: [0, 0, 1.57]`, a ROS parameter file). */
const RPY_LIST = new RegExp(String.raw`\brpy["']?\s*:\s*[\[(]${CODE_ARGS(3)}[\])]`, 'g');
/** Texts that look like numbers but are none of the ones read: refused with what they are. */
const NOT_NUMBERS = [
  [/(?:^|[^A-Za-z0-9_])[-+]?(?:nan|inf|infinity)(?![A-Za-z0-9_])|∞/i, () => 'NaN and infinities are not numbers of a rotation: paste finite numbers.'],
  [/(?:^|[^A-Za-z0-9_.])[-+]?0[xX][0-9a-fA-F]+/, (m) => `${quoted(m)} is hexadecimal, which is not read: paste decimals.`],
  [/(?:^|[^A-Za-z0-9_.])[-+]?(?:\d+(?:\.\d*)?|\.\d+)[eE](?![-+]?\d)/, (m) => `${quoted(m)} is not a number: its exponent is missing.`],
  [STRAY, (m, s, at) => strayMessage(tokenAt(s, at.index), m)],
  // Arithmetic would be read as its bare numbers (`Math.PI / 2` as 2).
  [/\bpi\b|π|\bPI\b|\b(?:radians|deg2rad|degToRad|toRadians)\s*\(|Deg2Rad|(?:\d|\b[A-Za-z_]\w*|\))\s*[*/]\s*(?:\d|\.\d|[A-Za-z_(])/,
    (_, s, m) => `${quoted(around(s, m.index))} is an expression, which is not read: paste its value, or type it into a panel's field (they read pi/2).`],
];

/**
 * What may not touch a number: more of a number or a sign (`1.5.3`, `1e5e5`, `0.1..2`, `90+45`,
 * `2024-01-05`) after it; a sign or a point (`--30`, `1.2.3`) or a digit (`x1.5`) before it.
 */
const RUN_ON_AFTER = /[-+.\deE]/, RUN_ON_BEFORE = /[-+.]/;
/** A MATLAB term after a sign with no space (`0.5-0.5i`): legitimate, its i, j or k tells it. */
const IMAGINARY = new RegExp(String.raw`(?=[-+])${MARKUP_NUMBER}[ijk](?![\w.])`, 'y');
const imaginaryAt = (s, i) => { IMAGINARY.lastIndex = i; return IMAGINARY.test(s); };

/**
 * The refusal of the first number match of `matches` (in `s`) that is not delimited: its
 * number-shaped prefix would be read as some other number. Or null.
 */
function runOn(s, matches) {
  for (const m of matches) {
    const end = m.index + m[0].length;
    const before = s[m.index - 1] ?? '';
    const runOnBefore = RUN_ON_BEFORE.test(before) || (/\d/.test(before) && !imaginaryAt(s, m.index));
    if (runOnBefore || (RUN_ON_AFTER.test(s[end] ?? '') && !imaginaryAt(s, end))) {
      return { kind: 'error', message: `${quoted(tokenAt(s, m.index))} is not a number: separate numbers with commas or spaces (arithmetic, dates and versions are not read).` };
    }
  }
  return null;
}

/** The text of `s` around index `at` up to spaces, commas, semicolons, brackets or quotes. */
function tokenAt(s, at) {
  const from = s.slice(0, at).search(/[^\s,;()[\]{}"']*$/);
  return s.slice(from, at) + /^[^\s,;()[\]{}"']*/.exec(s.slice(at))[0];
}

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
  if (!byColumns && n[12] === 0 && n[13] === 0 && n[14] === 0) return { m: ROWS_3x3.map((i) => n[i]), columnMajor: false };
  if (n[3] === 0 && n[7] === 0 && n[11] === 0) return { m: COLUMNS_3x3.map((i) => n[i]), columnMajor: true };
  return null;
}
/** Where the upper 3×3 of 16 numbers is, row by row, read by rows or by columns. */
const ROWS_3x3 = [0, 1, 2, 4, 5, 6, 8, 9, 10];
const COLUMNS_3x3 = [0, 4, 8, 1, 5, 9, 2, 6, 10];

/** Whether 16 numbers (`gaps`, the texts between them) are printed as four rows of four. */
const inRows = (gaps) => gaps.every((g, k) => /[\n\r;\]]/.test(g) === (k % 4 === 3));

/**
 * What `text` holds.
 * @returns {{ kind: 'quaternion', xyzw: number[], tool?: string } (`tool`: read from that code form)
 *   | { kind: 'quaternion?', numbers: number[] }
 *   | { kind: 'matrix', m: number[], from: 9 | 16, columnMajor?: true, tool?: string }
 *   | { kind: 'matrix?', byRows: number[], byColumns: number[] } (a flat 4×4 without translation: its
 *     upper 3×3 row by row, read either way)
 *   | { kind: 'preset', preset: string, angles: number[], tool: string } (a tool's angles as it
 *     shows them, for its preset: rotkit's fromShownAngles)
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
  const runOnError = runOn(s, matches);
  if (runOnError) return runOnError;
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
    const spacedInLine = gaps.some((g) => !rowBreak(g) && /\s/.test(g) && (!g.includes(',') || /^\s*,\s+$|^\s+,\s*$/.test(g)));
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
  const code = codeForm(s);
  if (code) return code;
  const rpy = [...s.matchAll(RPY)];
  if (rpy.length > 0) {
    const by = Object.fromEntries(rpy.map((m) => [m[1].toLowerCase(), Number(m[2])]));
    if (rpy.length !== 3 || Object.keys(by).length !== 3) {
      return { kind: 'error', message: 'Found roll, pitch or yaw by name, but not each of the three once: paste all three.' };
    }
    return unread(s) ?? { kind: 'euler?', seq: 'ZYX', angles: [by.yaw, by.pitch, by.roll] };
  }
  const rpyLists = [...s.matchAll(RPY_LIST)];
  if (rpyLists.length > 1) return { kind: 'error', message: `Found ${rpyLists.length} rpy lists: paste one.` };
  if (rpyLists.length === 1) {
    const [r, p, y] = numbersOf(rpyLists[0], 1, 3);
    return unread(blank(s, rpyLists[0])) ?? { kind: 'euler?', seq: 'ZYX', angles: [y, p, r] };
  }
  const order = THREE_ORDER.exec(s);
  const byAxis = runs.filter((r) => Object.keys(r).length === 3 && !('w' in r));
  if (order && new Set(order[1]).size === 3 && byAxis.length === 1) {
    return unread(blank(s, order)) ?? { kind: 'euler', seq: order[1], angles: [...order[1].toLowerCase()].map((k) => byAxis[0][k]) };
  }
  // Angles named by axis, with no order given: by axis, never by position.
  if (byAxis.length === 1 && numbers.length === 3) return unread(s) ?? { kind: 'euler?', byAxis: { ...byAxis[0] } };
  const ijk = ijkQuaternion(s, matches);
  if (ijk) return { kind: 'quaternion', xyzw: ijk };
  const byColumns = THREE_ELEMENTS.test(s);
  switch (numbers.length) {
    case 4: return { kind: 'quaternion?', numbers };
    case 9: return byColumns ? { kind: 'matrix', m: transposed(numbers), from: 9, columnMajor: true } : { kind: 'matrix', m: numbers, from: 9 };
    case 16: {
      // No translation to tell the layouts apart, and no rows printed: asked, unless the two
      // readings are the same matrix (a symmetric one, such as the identity).
      const untranslated = [3, 7, 11, 12, 13, 14].every((k) => numbers[k] === 0);
      const rowsRead = ROWS_3x3.map((k) => numbers[k]), columnsRead = COLUMNS_3x3.map((k) => numbers[k]);
      if (untranslated && !byColumns && !inRows(gaps) && rowsRead.some((x, k) => x !== columnsRead[k])) {
        return { kind: 'matrix?', byRows: rowsRead, byColumns: columnsRead };
      }
      const block = upper3x3(numbers, byColumns);
      if (!block) return { kind: 'error', message: 'Found 16 numbers that are not a 4×4 transform: neither its last row nor its last column starts with 0, 0, 0.' };
      return { kind: 'matrix', m: block.m, from: 16, ...(block.columnMajor ? { columnMajor: true } : {}) };
    }
    case 3: return unread(s) ?? { kind: 'euler?', angles: numbers };
    case 0: return { kind: 'error', message: 'No numbers found: paste a quaternion, a matrix or Euler angles.' };
    default:
      return { kind: 'error', message: `Found ${count(numbers.length, 'number')}: a rotation is 3 (Euler angles), 4 (a quaternion), 9 (a 3×3 matrix) or 16 (a 4×4 matrix).${decimalCommaHint(s)}` };
  }
}
