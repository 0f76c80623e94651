// rotkit rotation calculator: one current Rotation, shown in every representation at once.
// All numbers stay in double precision; the "Decimals" setting changes only what is shown.
// User input reaches the DOM only through textContent / value, never as HTML.

import * as rk from './pkg/toolkit/rotkit.js';
import { parseNumber, exactFields, fmt, full, prose, proseBeyond, splitLine, otherUnitLook, norm, proseNorm, piWarning, unitWarning } from './numparse.js';
import { isSequence, fillSeqSelect, isProper, isIntrinsic, seqDescription } from './conventions.js';
import { REPS, convertBatch, shownBatch, LISTED_ERRORS, matrixProblem } from './batch.js';
import { readPaste } from './paste.js';
import { createCompose, factorsFromLink, factorLink } from './compose.js';
import { createFinder } from './finder.js';
import { createTool, angleNames as toolAngleNames, shownParts } from './tool.js';
import { createFrames } from './frames.js';

const $ = (id) => document.getElementById(id);
const DEG = Math.PI / 180;

/** The settings a link that does not name them (or names them wrongly) opens with. */
const DEFAULTS = { seq: 'ZYX', units: 'deg', prec: 3, qorder: 'wxyz' };
const state = {
  rot: null, // the current rotkit Rotation (owned here; freed when replaced)
  linkQ: [0, 0, 0, 1], // the quaternion the link holds; state.rot === fromQuaternion(linkQ)
  ...DEFAULTS,
  lang: 'rotkit',
};
let Rotation;
let view = { setQuaternion() {}, setTheme() {} };
/** The Compose card once made; until then its factors are those the link gave. */
let compose = { update() {}, set() {}, link: () => linkedFactors.map(factorLink) };
/** The Tool and Frames cards: they show the current rotation, so they follow every render. */
const followers = [];

// ------------------------------------------------------------------------------------------
// Field validation and messages

const PANELS = {
  quat: ['quat-w', 'quat-x', 'quat-y', 'quat-z'],
  euler: ['euler-1', 'euler-2', 'euler-3'],
  matrix: ['m11', 'm12', 'm13', 'm21', 'm22', 'm23', 'm31', 'm32', 'm33'],
  axis: ['axis-x', 'axis-y', 'axis-z', 'axis-angle'],
  rotvec: ['rotvec-x', 'rotvec-y', 'rotvec-z'],
};

function markInvalid(id, message, describedBy) {
  const input = $(id);
  input.setAttribute('aria-invalid', 'true');
  const err = $(id + '-error');
  if (message) err.textContent = message;
  input.setAttribute('aria-describedby', describedBy || err.id);
}

function clearInvalid(id) {
  const input = $(id);
  input.removeAttribute('aria-invalid');
  input.removeAttribute('aria-describedby');
  $(id + '-error').textContent = '';
}

/** Read and validate a panel's fields. Marks every bad field; returns numbers or null. */
function readPanel(panel) {
  const ids = PANELS[panel];
  const values = [];
  let ok = true;
  for (const id of ids) {
    const p = fields.read($(id));
    if (p.ok) {
      clearInvalid(id);
      values.push(p.value);
    } else {
      markInvalid(id, p.message);
      values.push(NaN);
      ok = false;
    }
  }
  if (!ok) {
    // The panel's notices were about the input before this one.
    setNotices(panel, []);
    focusFirstInvalid(panel);
  }
  return ok ? values : null;
}

function focusFirstInvalid(panel) {
  const form = $(panel + '-form');
  const bad = form.querySelector('input[aria-invalid="true"]');
  if (bad) bad.focus({ preventScroll: false });
}

/** Notices: [{kind: 'info'|'warn'|'error', text, id?}] shown in the panel's notice area. */
function setNotices(panel, list = []) {
  const box = $(panel + '-notice');
  box.replaceChildren();
  for (const n of list) {
    const p = document.createElement('p');
    p.className = 'notice ' + (n.kind || 'info');
    if (n.id) p.id = n.id;
    if (n.title) {
      const b = document.createElement('strong');
      b.textContent = n.title + ' ';
      p.append(b);
    }
    p.append(document.createTextNode(n.text));
    box.append(p);
  }
  if (panel === 'matrix') $('matrix-force').hidden = !list.some((n) => n.force);
}

/** A problem with the panel as a whole (all fields parse but together are not a rotation). */
function panelProblem(panel, title, text, fieldIds, extra = {}) {
  const id = panel + '-problem';
  setNotices(panel, [{ kind: 'error', title, text, id, ...extra }]);
  for (const f of fieldIds) markInvalid(f, '', id);
  focusFirstInvalid(panel);
}

function clearAllErrors() {
  for (const ids of Object.values(PANELS)) for (const id of ids) clearInvalid(id);
}

function clearAllNotices() {
  for (const p of Object.keys(PANELS)) setNotices(p, []);
}

function errText(e) {
  return e && typeof e.message === 'string' ? e.message : String(e);
}

// ------------------------------------------------------------------------------------------
// The current rotation

/**
 * Make r the current rotation. It is passed once through fromQuaternion(r.toQuaternion()),
 * the very path a link takes when it is opened, so that opening a link to this state
 * restores it bit for bit (normalizing is not idempotent to the last bit).
 */
function adopt(r) {
  const q = Array.from(r.toQuaternion());
  const canon = Rotation.fromQuaternion(q);
  r.free();
  if (state.rot) state.rot.free();
  state.rot = canon;
  state.linkQ = q; // [x, y, z, w]: the link holds this input, not the output
}

function setRotation(r, { notices = null, source = null, updateUrl = true } = {}) {
  adopt(r);
  if (notices) {
    clearAllNotices();
    if (source) setNotices(source, notices);
  }
  clearAllErrors();
  renderAll();
  if (updateUrl) writeHash();
}

const degrees = () => state.units === 'deg';
const unitSym = () => (degrees() ? '°' : ' rad');

/** The panels' fields, each with the exact value behind the rounded text it shows. */
const fields = exactFields();

function show(id, v) {
  fields.show($(id), v, state.prec);
}

/** How a panel's Apply reads its fields under the current settings, for the "Not applied yet" notice. */
function howApplyReads(panel) {
  const unit = degrees() ? 'degrees' : 'radians';
  switch (panel) {
    case 'euler': return `Apply Rotation reads the angles as ${state.seq}, in ${unit}.`;
    case 'axis': return `Apply Rotation reads the angle in ${unit}.`;
    case 'rotvec': return `Apply Rotation reads the vector in ${unit}.`;
    default: return 'press Apply Rotation to use it.';
  }
}

/**
 * Re-render with `render` after a change of setting, keeping what was typed in the fields of
 * `panels` and not applied (a change of setting applies nothing, and must lose nothing): those
 * fields keep their text, and their panel says so and how its Apply will read them.
 */
function keepingTyped(panels, render) {
  const typed = panels.flatMap((p) => PANELS[p].filter((id) => fields.typed($(id))).map((id) => ({ p, id, text: $(id).value })));
  render();
  for (const { id, text } of typed) fields.put($(id), text);
  for (const p of new Set(typed.map((t) => t.p))) {
    setNotices(p, [{ kind: 'info', title: 'Not applied yet.', text: `What you typed is kept: ${howApplyReads(p)}` }]);
  }
}

function renderQuat() {
  const q = state.rot.toQuaternion(); // [x, y, z, w], canonical w >= 0
  show('quat-x', q[0]); show('quat-y', q[1]); show('quat-z', q[2]); show('quat-w', q[3]);
  view.setQuaternion(q);
  return q;
}

function renderEuler() {
  const seq = state.seq;
  const letters = [...seq.toUpperCase()];
  const primes = isIntrinsic(seq) ? ['', '′', '″'] : ['', '', ''];
  for (let i = 0; i < 3; i++) {
    const lab = $(`euler-${i + 1}-label`);
    lab.replaceChildren();
    const sr = document.createElement('span');
    sr.className = 'sr-only';
    sr.textContent = `Angle ${i + 1}, about `;
    const ax = document.createElement('span');
    ax.className = 'axis-letter c' + letters[i].toLowerCase();
    ax.textContent = letters[i];
    const pr = document.createElement('span');
    pr.className = 'prime';
    pr.setAttribute('aria-hidden', 'true');
    pr.textContent = primes[i];
    lab.append(sr, ax, pr);
  }
  $('euler-desc').textContent = seqDescription(seq);
  const e = state.rot.toEuler(seq, { degrees: degrees() });
  e.angles.forEach((a, i) => show(`euler-${i + 1}`, a));
  $('euler-other').textContent = e.gimbalLock ? '' : otherSolutionText(seq, e.angles);
  const g = $('gimbal-lock');
  if (e.gimbalLock) {
    g.replaceChildren();
    const b = document.createElement('strong');
    b.textContent = 'Gimbal lock. ';
    g.append(b, document.createTextNode(gimbalText(seq, e.angles)));
    g.hidden = false;
  } else {
    g.hidden = true;
    g.textContent = '';
  }
  return e;
}

/**
 * The other Euler triple of the same rotation, in words: the middle angle
 * reflected (π − θ₂ for Tait-Bryan, −θ₂ for proper sequences) and the outer
 * ones turned by a half turn, each in (−π, π]. Shown only once rotkit
 * confirms it is the same rotation.
 */
function otherSolutionText(seq, angles) {
  const half = degrees() ? 180 : Math.PI;
  const wrap = (x) => { const y = x - 2 * half * Math.round(x / (2 * half)); return y <= -half ? y + 2 * half : y; };
  const other = [wrap(angles[0] + half), isProper(seq) ? -angles[1] : wrap(half - angles[1]), wrap(angles[2] + half)];
  try {
    if (!Rotation.fromEuler(seq, other, { degrees: degrees() }).equals(state.rot, 1e-9)) return '';
  } catch {
    return '';
  }
  const u = degrees() ? '°' : '';
  const range = isProper(seq)
    ? `its middle angle is outside ${degrees() ? '[0°, 180°]' : '[0, π]'}`
    : `its middle angle is outside ${degrees() ? '[−90°, 90°]' : '[−π/2, π/2]'}`;
  return `The other solution, the same rotation: (${other.map((x) => `${fmt(x, state.prec)}${u}`).join(', ')}); ${range}, so it is not the one shown.`;
}

/** The texts typed in the fields `ids`, for the unit warnings. */
const typedIn = (ids) => fields.typedTexts(ids.map($));

/** Explain the lost degree of freedom, in words. */
function gimbalText(seq, angles) {
  const L = [...seq.toUpperCase()];
  const mid = angles[1];
  // The singular value it is next to (the lock band is a little wide), and the digits that
  // tell the two apart: 89.999999°, not a rounded 90°.
  const half = degrees() ? 180 : Math.PI;
  const lock = isProper(seq) ? (Math.abs(mid) < half / 2 ? 0 : half) : Math.sign(mid) * (half / 2);
  const unit = (v) => (degrees() ? `${v}°` : `${v} rad`);
  const midText = mid === lock ? unit(prose(mid, 6)) : `${unit(proseBeyond(mid, lock, 6))}, next to ${unit(prose(lock, 6))}`;
  // Which combination of the first and third angles is still determined? Try it.
  const toRad = degrees() ? DEG : 1;
  const a = angles.map((x) => x * toRad);
  let combo = 'sum';
  try {
    const moved = Rotation.fromEuler(seq, [a[0] + 0.25, a[1], a[2] + 0.25]);
    const m1 = moved.toMatrix(), m0 = state.rot.toMatrix();
    combo = m1.every((v, i) => Math.abs(v - m0[i]) < 1e-4) ? 'difference' : 'sum';
    moved.free();
  } catch { /* keep the default wording */ }
  // A proper sequence's outer angles share their axis letter (ZXZ), which tells them apart no
  // more: there they are θ₁ and θ₃, as in the formula above the fields.
  const [first, third] = isProper(seq) ? ['θ₁', 'θ₃'] : [L[0], L[2]];
  const what = `${first} ${combo === 'sum' ? '+' : '−'} ${third}`;
  const why = isProper(seq)
    ? `the middle angle ${L[1]} is ${midText}, so the first and third rotations are about the same axis`
    : `the middle angle ${L[1]} is ${midText}, so the third axis has turned onto the first one`;
  const zeroed = isProper(seq)
    ? `The third angle (θ₃, about ${L[2]}) was set to 0 and the first (θ₁, about ${L[0]}) carries the whole turn.`
    : `The third angle, ${L[2]}, was set to 0 and ${L[0]} carries the whole turn.`;
  // Off the singular value (inside the band where the library locks), the angles shown are not
  // exactly this rotation: how far they are, rather than a claim that they are.
  let exactness = `Other pairs with the same ${combo} describe the same rotation.`;
  if (mid !== lock) {
    try {
      const shown = Rotation.fromEuler(seq, a);
      const d = shown.angleTo(state.rot) / toRad;
      shown.free();
      exactness = `Since the middle angle is not exactly ${unit(prose(lock, 6))}, the angles shown give a rotation ${unit(prose(d, 3))} from this one, not exactly it, and other pairs with the same ${combo} other rotations near it; the quaternion, the matrix and the link hold the exact rotation.`;
    } catch { /* keep the plain wording */ }
  }
  return `${why[0].toUpperCase()}${why.slice(1)}: only their ${combo} (${what}) is determined and one degree of freedom is lost. ` +
    `${zeroed} ${exactness}`;
}

function renderMatrix() {
  const m = state.rot.toMatrix();
  PANELS.matrix.forEach((id, i) => show(id, m[i]));
  return m;
}

function renderAxis() {
  const a = state.rot.toAxisAngle({ degrees: degrees() });
  show('axis-x', a.axis[0]); show('axis-y', a.axis[1]); show('axis-z', a.axis[2]); show('axis-angle', a.angle);
  $('axis-angle-label').textContent = `Angle (${degrees() ? '°' : 'rad'})`;
  $('axis-meta').textContent = a.angle === 0 ? 'identity: any axis will do' : `unit axis, angle in ${degrees() ? 'degrees' : 'radians'}`;
  return a;
}

function renderRotvec() {
  const v = state.rot.toRotationVector({ degrees: degrees() });
  show('rotvec-x', v[0]); show('rotvec-y', v[1]); show('rotvec-z', v[2]);
  $('rotvec-meta').textContent = `axis × angle, in ${degrees() ? 'degrees' : 'radians'}`;
  return v;
}

function renderAll() {
  if (state.prec === 'full' || state.prec > 6) document.documentElement.dataset.long = '';
  else delete document.documentElement.dataset.long;
  renderQuat();
  renderEuler();
  renderMatrix();
  renderAxis();
  renderRotvec();
  renderCode();
  for (const f of followers) f.update();
  fitFields();
}

/**
 * Give a group of number fields fewer columns (style.css: data-fit 1, then 2) while one of
 * its numbers does not fit its field: a field shows a number's start, so a cut-off number
 * reads as another one (-1.2345e-300 as -1.2345, 0.123471 at 6 decimals as 0.1234). The
 * widest layout is tried again only when the page's width, the group's being shown or the
 * precision changed; otherwise a group only loses columns, so an edit writes nothing.
 */
function fitFields() {
  const width = document.documentElement.clientWidth;
  const groups = [...document.querySelectorAll('.fields')].map((g) => ({ g, inputs: [...g.querySelectorAll('input')], key: `${width} ${g.offsetWidth > 0} ${state.prec}` }));
  for (const { g, key } of groups) if (g.dataset.fitKey !== key) { g.dataset.fitKey = key; delete g.dataset.fit; }
  for (let level = 1; level <= 2; level++) {
    const cut = groups.filter(({ g, inputs }) => Number(g.dataset.fit ?? 0) < level && inputs.some((i) => i.scrollWidth > i.clientWidth));
    for (const { g } of cut) g.dataset.fit = String(level);
  }
}

// ------------------------------------------------------------------------------------------
// Applying panels

/** Each apply function returns whether the panel's input became the rotation. */
function applyQuat() {
  const v = readPanel('quat'); // [w, x, y, z] by id order
  if (!v) return false;
  const [w, x, y, z] = v;
  const n = norm(v);
  if (n === 0) {
    panelProblem('quat', 'Not a rotation.', 'All four components are 0: a zero quaternion has no direction, so it is not a rotation. Nothing was changed.', PANELS.quat);
    return false;
  }
  let r;
  try {
    r = Rotation.fromQuaternion([x, y, z, w]);
  } catch (e) {
    panelProblem('quat', 'Rejected.', errText(e), PANELS.quat);
    return false;
  }
  const notices = [];
  if (Math.abs(n - 1) > 1e-12) {
    notices.push({ kind: 'info', title: 'Normalized.', text: `The quaternion you entered has norm ${proseNorm(v)}, not 1, so it was divided by its norm (only unit quaternions are rotations).` });
  }
  setRotation(r, { notices, source: 'quat' });
  const c = state.rot.toQuaternion();
  if (c[0] * x + c[1] * y + c[2] * z + c[3] * w < 0) {
    notices.push({ kind: 'info', title: 'Sign flipped.', text: 'Shown as −q, with W ≥ 0: q and −q are the same rotation.' });
    setNotices('quat', notices);
  }
  return true;
}

function applyEuler() {
  const v = readPanel('euler');
  if (!v) return false;
  let r;
  try {
    r = Rotation.fromEuler(state.seq, v, { degrees: degrees() });
  } catch (e) {
    panelProblem('euler', 'Rejected.', errText(e), PANELS.euler);
    return false;
  }
  // Read from the fields as typed, before they show the rotation.
  const units = unitWarning(typedIn(PANELS.euler), degrees());
  setRotation(r, { notices: [], source: 'euler' });
  const notices = [];
  if (units) notices.push(units);
  // Say so when the angles shown differ from the ones typed (another triple, same rotation).
  const e = state.rot.toEuler(state.seq, { degrees: degrees() });
  const tol = degrees() ? 1e-9 : 1e-11;
  if (!e.gimbalLock && e.angles.some((a, i) => Math.abs(a - v[i]) > tol)) {
    const mid = isProper(state.seq) ? (degrees() ? '[0°, 180°]' : '[0, π]') : (degrees() ? '[−90°, 90°]' : '[−π/2, π/2]');
    const outer = degrees() ? '[−180°, 180°]' : '[−π, π]';
    notices.push({ kind: 'info', title: 'Re-expressed.', text: `The same rotation is shown with the first and third angles in ${outer} and the middle one in ${mid}.` });
  }
  if (notices.length) setNotices('euler', notices);
  return true;
}

function applyMatrix(force = false) {
  const v = readPanel('matrix');
  if (!v) return false;
  const { problem, analysis: a } = matrixProblem(rk, v);
  const notices = [];
  if (problem === 'reflection') {
    panelProblem('matrix', 'Rejected: a reflection.', `The determinant is ${prose(a.determinant, 4)} < 0, so this matrix mirrors space; no rotation matches it. Nothing was changed.`, PANELS.matrix);
    return false;
  }
  if (problem === 'singular') {
    panelProblem('matrix', 'Rejected: singular.', 'The determinant is 0, so this matrix flattens space; it is not a rotation. Nothing was changed.', PANELS.matrix);
    return false;
  }
  if (problem === 'far' && !force) {
    const tiny = a.determinant === 0 ? ' (its determinant is positive, too small for double precision)' : '';
    panelProblem('matrix', 'Rejected: not a rotation.',
      `Its columns are not orthonormal: ‖MᵀM − I‖ = ${proseBeyond(a.orthonormalityError, a.tolerance)}, more than the ${prose(a.tolerance, 4)} allowed for rounding${tiny}. ` +
      `The nearest rotation is ${prose(a.distance, 4)} away (Frobenius norm). Nothing was changed.`, PANELS.matrix, { force: true });
    return false;
  }
  if (problem === 'notPositive') {
    panelProblem('matrix', 'Rejected: not a rotation.', 'Its entries are too large to report on, but its determinant is not positive: this matrix mirrors or flattens space, and no rotation matches it. Nothing was changed.', PANELS.matrix);
    return false;
  }
  if (problem === 'incomputable') {
    panelProblem('matrix', 'Rejected: not computable.', 'Its entries are too far apart in size for its nearest rotation to be computed in double precision. Nothing was changed.', PANELS.matrix);
    return false;
  }
  if (problem === 'huge' && !force) {
    panelProblem('matrix', 'Rejected: not a rotation.',
      'Its entries are so large that its distance from a rotation does not fit in double precision. Nothing was changed.', PANELS.matrix, { force: true });
    return false;
  }
  let r;
  try {
    r = Rotation.fromMatrix(v, force ? { orthonormalize: true } : undefined);
  } catch (e) {
    panelProblem('matrix', 'Rejected.', errText(e), PANELS.matrix);
    return false;
  }
  if (a && a.distance > 1e-12) {
    notices.push({
      kind: force ? 'warn' : 'info',
      title: force ? 'Replaced by the nearest rotation.' : 'Orthonormalized.',
      text: `The matrix you entered is ${prose(a.distance, 4)} away from the nearest rotation (Frobenius norm; ‖MᵀM − I‖ = ${prose(a.orthonormalityError, 4)}), which is what is used and shown.`,
    });
  } else if (problem === 'huge') {
    notices.push({ kind: 'warn', title: 'Replaced by the nearest rotation.', text: 'The matrix you entered is farther from it than double precision can say; the nearest rotation is what is used and shown.' });
  }
  setRotation(r, { notices, source: 'matrix' });
  return true;
}

function applyAxis() {
  const v = readPanel('axis');
  if (!v) return false;
  const axis = v.slice(0, 3);
  const angle = v[3];
  const len = norm(axis);
  let r;
  try {
    r = Rotation.fromAxisAngle(axis, angle, { degrees: degrees() });
  } catch (e) {
    // The library accepts a zero axis where the angle turns by nothing (0, or whole turns in degrees).
    if (len === 0) panelProblem('axis', 'No axis.', 'The axis is (0, 0, 0): with this angle it has no direction to turn about. Nothing was changed.', ['axis-x', 'axis-y', 'axis-z']);
    else panelProblem('axis', 'Rejected.', errText(e), PANELS.axis);
    return false;
  }
  const notices = [piWarning(typedIn(['axis-angle']), degrees())].filter(Boolean);
  // Whole turns about any axis are the identity, as the panel's header then says: not a
  // turn re-expressed, nor an axis that counts.
  const identity = r.toAxisAngle().angle === 0;
  if (identity && (len === 0 || angle !== 0)) notices.push({ kind: 'info', title: 'Identity.', text: `${angle === 0 ? 'A zero angle' : 'A whole number of turns'} is no rotation at all, whatever the axis.` });
  else if (!identity && Math.abs(len - 1) > 1e-12) notices.push({ kind: 'info', title: 'Axis normalized.', text: `The axis you entered has length ${proseNorm(axis)}; only its direction counts.` });
  const half = degrees() ? 180 : Math.PI;
  if (!identity && (angle < 0 || angle > half)) {
    notices.push({ kind: 'info', title: 'Re-expressed.', text: `The same rotation is shown with an angle between 0 and ${degrees() ? '180°' : 'π'} (turning the other way about the opposite axis when needed).` });
  }
  setRotation(r, { notices, source: 'axis' });
  return true;
}

function applyRotvec() {
  const v = readPanel('rotvec');
  if (!v) return false;
  let r;
  try {
    r = Rotation.fromRotationVector(v, { degrees: degrees() });
  } catch (e) {
    const text = e?.kind === 'overflow'
      ? `Its length is beyond the largest double-precision number (about 1.8e308${unitSym()}), so it gives no angle. Nothing was changed.`
      : errText(e);
    panelProblem('rotvec', 'Rejected.', text, PANELS.rotvec);
    return false;
  }
  const len = norm(v);
  const notices = [piWarning(typedIn(PANELS.rotvec), degrees())].filter(Boolean);
  // The angle is |v| less whole turns, but |v| is only known to its double-precision spacing
  // (the components' rounding and the length's own): beyond ~5e9 turns that is a sizeable
  // part of a turn, and the rotation is what the rounding made it.
  const turn = degrees() ? 360 : 2 * Math.PI;
  const spacing = len > 0 ? 2 ** (Math.floor(Math.log2(len)) - 52) : 0;
  // Along an axis the length is the component itself, exact, and so is the angle.
  const alongAxis = v.filter((c) => c !== 0).length <= 1;
  if (!alongAxis && spacing > 1e-6 * turn) {
    notices.push({ kind: 'warn', title: 'Imprecise.', text: `Its length, ${prose(len, 6)}${unitSym()}, is a double-precision number whose neighbours are ${prose(spacing, 6)}${unitSym()} apart: ` +
      (spacing >= turn / 4 ? 'more than a quarter turn, so the rotation shown depends on that rounding alone, not on the numbers typed.' : 'the angle left after its whole turns is uncertain by that much.') });
  }
  if (len > (degrees() ? 180 : Math.PI) * (1 + 1e-12)) {
    notices.push({ kind: 'info', title: 'Re-expressed.', text: `Its length, ${prose(len, 6)}${unitSym()}, is more than half a turn; the same rotation is shown as the shorter one.` });
  }
  setRotation(r, { notices, source: 'rotvec' });
  return true;
}

// ------------------------------------------------------------------------------------------
// URL state: #wxyz=w,x,y,z&seq=ZYX&units=deg&prec=3&qorder=wxyz (quaternion at full precision),
// the Tool and Frames choices, and one f=rep~seq~units~inverted~text per Compose factor

/**
 * Card fields kept in the link: [hash key, element id, the page's default, the longest value a
 * link holds (null: a tool is judged by its id)]. writeHash leaves a longer one out, since
 * readHash refuses it (a 2 MB frame text rewrote a 2 MB link on every Apply).
 */
const LINKED_FIELDS = [['tool', 'tool-select', 'unity', null], ['from', 'frame-from', 'FLU', 24], ['to', 'frame-to', 'RUF', 24], ['vec', 'frame-vec', '1, 0, 0', 200]];
/** Card fields read from the link, set once the cards exist ([element id, value]). */
const linked = [];
/** Compose factors read from the link, given to the card once it exists. */
let linkedFactors = [];

function writeHash() {
  const q = state.linkQ;
  const p = new URLSearchParams();
  p.set('wxyz', [q[3], q[0], q[1], q[2]].map(full).join(','));
  p.set('seq', state.seq);
  p.set('units', state.units);
  p.set('prec', String(state.prec));
  if (state.qorder !== 'wxyz') p.set('qorder', state.qorder);
  // The Tool and Frames cards' choices, where they differ from the page's defaults.
  for (const [key, id, fallback, longest] of LINKED_FIELDS) {
    // (Empty until the cards are made: the Tool list is filled from presets().)
    const v = document.getElementById(id)?.value;
    if (v && v !== fallback && !(longest !== null && v.length > longest)) p.set(key, v);
  }
  for (const f of compose.link()) p.append('f', f);
  const hash = '#' + p.toString().replace(/%2C/g, ',');
  if (location.hash !== hash) history.replaceState(null, '', hash);
}

/** Give the cards what the link says of them (the Tool, the frames, the Compose factors). */
function applyLinked() {
  for (const [id, v] of linked) {
    $(id).value = v;
    $(id).dispatchEvent(new Event(id === 'tool-select' ? 'change' : 'input'));
  }
  compose.set(linkedFactors);
  linkedFactors = [];
}

function pageNotice(text) {
  const el = $('page-notice');
  el.textContent = text || '';
  el.hidden = !text;
}

/**
 * Restore settings and rotation from the hash. Returns true when a rotation was read (the
 * identity, where the link names none).
 * What the link leaves out is the default, not what the page showed before (going back to
 * an earlier link must show that link's page, not keep the later one's settings).
 */
function readHash() {
  const h = location.hash.replace(/^#/, '');
  if (!h) return false;
  const p = new URLSearchParams(h);
  const problems = [];
  Object.assign(state, DEFAULTS);
  const seq = p.get('seq');
  if (seq !== null) { if (isSequence(seq)) state.seq = seq; else problems.push(`unknown Euler convention “${seq.slice(0, 12)}”`); }
  const units = p.get('units');
  if (units !== null) { if (units === 'deg' || units === 'rad') state.units = units; else problems.push('units must be deg or rad'); }
  const prec = p.get('prec');
  if (prec !== null) {
    // No more decimals than the menu offers: beyond 15, digits past double precision show.
    const most = Math.max(...[...$('precision').options].map((o) => Number(o.value)).filter(Number.isFinite));
    if (prec === 'full') state.prec = 'full';
    else if (!/^\d{1,2}$/.test(prec)) problems.push('bad precision');
    else if (Number(prec) > most) { state.prec = most; problems.push(`precision ${prec} is more than the ${most} decimals offered: ${most} are shown`); }
    else state.prec = Number(prec);
  }
  const qo = p.get('qorder');
  if (qo !== null) { if (qo === 'xyzw' || qo === 'wxyz') state.qorder = qo; else problems.push('qorder must be wxyz or xyzw'); }
  linked.length = 0;
  for (const [key, id, fallback, longest] of LINKED_FIELDS) {
    const v = p.get(key) ?? fallback;
    // A frame text or the vector is the Frames card's to judge (it shows the library's message
    // or its own); it only has to be short.
    const problem = key === 'tool'
      ? !rk.presets().some((t) => t.id === v) && `unknown tool “${v.slice(0, 24)}”`
      : v.length > longest && (key === 'vec' ? 'the Frames vector in the link is too long' : `the ${key} frame in the link is too long`);
    if (problem) problems.push(problem);
    linked.push([id, problem ? fallback : v]);
  }
  const read = factorsFromLink(p.getAll('f'));
  problems.push(...read.problems);
  linkedFactors = read.factors;
  let got = false;
  const raw = p.get('wxyz') ?? p.get('q');
  if (raw === null) {
    adopt(Rotation.identity());
    got = true;
  } else {
    const toks = splitLine(raw);
    const nums = toks.map((t) => parseNumber(t));
    if (nums.length !== 4 || nums.some((n) => !n.ok)) {
      problems.push('the quaternion in the link is not 4 numbers');
    } else {
      const [w, x, y, z] = nums.map((n) => n.value);
      try {
        const r = Rotation.fromQuaternion([x, y, z, w]);
        if (state.rot) state.rot.free();
        state.rot = r;
        state.linkQ = [x, y, z, w];
        got = true;
      } catch (e) {
        // The library names its parameter (`q: is zero …`); the link's reader knows it as the link's quaternion.
        problems.push(`the quaternion in the link: ${errText(e).replace(/^q: /, '')}`);
      }
    }
  }
  pageNotice(problems.length ? `This link could not be read completely (${problems.join('; ')}); the rest was restored.` : '');
  return got;
}

function syncControls() {
  $('euler-seq').value = state.seq;
  $('euler-units').value = state.units;
  $('precision').value = String(state.prec);
  if ($('precision').value !== String(state.prec)) {
    // A precision that is not in the list (from a link): add it.
    const o = document.createElement('option');
    o.value = String(state.prec);
    o.textContent = String(state.prec);
    $('precision').append(o);
    $('precision').value = String(state.prec);
  }
  $('quat-order').value = state.qorder;
  orderQuatFields();
}

function orderQuatFields() {
  const box = $('quat-fields');
  const order = state.qorder === 'xyzw' ? ['x', 'y', 'z', 'w'] : ['w', 'x', 'y', 'z'];
  for (const c of order) box.append(box.querySelector(`[data-comp="${c}"]`));
}

// ------------------------------------------------------------------------------------------
// Copy buttons, code snippets

let statusTimer = 0;
function status(text) {
  const el = $('status');
  el.textContent = text;
  clearTimeout(statusTimer);
  statusTimer = setTimeout(() => { el.textContent = ''; }, 4000);
}

async function copyText(text, what) {
  let ok = false;
  try {
    if (navigator.clipboard && window.isSecureContext) {
      await navigator.clipboard.writeText(text);
      ok = true;
    }
  } catch { ok = false; }
  if (!ok) {
    const ta = document.createElement('textarea');
    ta.value = text;
    ta.setAttribute('readonly', '');
    ta.className = 'offscreen';
    document.body.append(ta);
    ta.select();
    try { ok = document.execCommand('copy'); } catch { ok = false; }
    ta.remove();
  }
  status(ok ? `Copied ${what}.` : `Could not copy ${what}: your browser blocked the clipboard.`);
  return ok;
}

const arr = (a) => '[' + Array.from(a, full).join(', ') + ']';

function panelArray(panel) {
  const r = state.rot;
  switch (panel) {
    case 'quat': {
      const q = r.toQuaternion();
      return state.qorder === 'xyzw' ? arr(q) : arr([q[3], q[0], q[1], q[2]]);
    }
    case 'euler': return arr(r.toEuler(state.seq, { degrees: degrees() }).angles);
    case 'matrix': {
      const m = r.toMatrix();
      return '[' + [0, 3, 6].map((i) => arr(m.slice(i, i + 3))).join(', ') + ']';
    }
    case 'axis': { const a = r.toAxisAngle({ degrees: degrees() }); return arr([...a.axis, a.angle]); }
    case 'rotvec': return arr(r.toRotationVector({ degrees: degrees() }));
    default: return '';
  }
}

const PANEL_NAMES = { quat: 'the quaternion', euler: 'the Euler angles', matrix: 'the matrix', axis: 'the axis-angle', rotvec: 'the rotation vector' };

function codeText() {
  const r = state.rot;
  const q = r.toQuaternion();
  const [x, y, z, w] = Array.from(q, full);
  const seq = state.seq;
  const deg = degrees();
  const e = r.toEuler(seq, { degrees: deg });
  const ang = arr(e.angles);
  const m = r.toMatrix();
  const lock = e.gimbalLock ? '  (gimbal lock: third angle set to 0)' : '';
  if (state.lang === 'scipy') {
    return [
      'from scipy.spatial.transform import Rotation',
      '',
      `r = Rotation.from_quat([${x}, ${y}, ${z}, ${w}])  # scalar-last: x, y, z, w`,
      `# the same rotation as ${isIntrinsic(seq) ? 'intrinsic' : 'extrinsic'} ${seq} Euler angles${lock ? ' (gimbal lock)' : ''}:`,
      `r = Rotation.from_euler('${seq}', ${ang}${deg ? ', degrees=True' : ''})`,
      `r.as_euler('${seq}'${deg ? ', degrees=True' : ''})`,
      `r.as_matrix()  # [${[0, 3, 6].map((i) => arr(m.slice(i, i + 3))).join(', ')}]`,
    ].join('\n');
  }
  if (state.lang === 'three') {
    const lines = [
      "import * as THREE from 'three';",
      '',
      `const q = new THREE.Quaternion(${x}, ${y}, ${z}, ${w});  // x, y, z, w`,
      'const object = new THREE.Object3D();  // or your mesh, camera, …',
      'object.quaternion.copy(q);',
    ];
    if (isProper(seq)) {
      lines.push('', `// THREE.Euler has only the 6 Tait-Bryan orders; a proper sequence such as ${seq}`, '// has no THREE.Euler form: use the quaternion.');
    } else {
      // three.js orders are intrinsic, angles given per axis (x, y, z), in radians.
      // An extrinsic sequence is the intrinsic one read backwards.
      const order = isIntrinsic(seq) ? seq : [...seq.toUpperCase()].reverse().join('');
      const ea = r.toEuler(order, { degrees: false });
      const byAxis = { X: 0, Y: 0, Z: 0 };
      [...order].forEach((a, i) => { byAxis[a] = ea.angles[i]; });
      lines.push('', `// the same rotation as a THREE.Euler (radians, one angle per axis, order '${order}'${isIntrinsic(seq) ? '' : ` = extrinsic ${seq}`}):`,
        `const e = new THREE.Euler(${full(byAxis.X)}, ${full(byAxis.Y)}, ${full(byAxis.Z)}, '${order}');${ea.gimbalLock ? '  // gimbal lock' : ''}`);
    }
    return lines.join('\n');
  }
  return [
    "import init, { Rotation } from 'rotkit';",
    'await init();',
    '',
    `const r = Rotation.fromQuaternion([${x}, ${y}, ${z}, ${w}]);  // x, y, z, w`,
    `// the same rotation as ${isIntrinsic(seq) ? 'intrinsic' : 'extrinsic'} ${seq} Euler angles:`,
    `const r2 = Rotation.fromEuler('${seq}', ${ang}${deg ? ', { degrees: true }' : ''});`,
    `r.toEuler('${seq}'${deg ? ', { degrees: true }' : ''});  // { angles: ${ang}, gimbalLock: ${e.gimbalLock} }`,
    'r.toMatrix();  // 9 numbers, row-major, v′ = R v',
  ].join('\n');
}

function renderCode() {
  $('code-snippet').textContent = codeText();
}

// ------------------------------------------------------------------------------------------
// Batch

let batchResult = null;
/** Edits to the batch's rows or options, counted so that a result can tell it is no longer theirs. */
let batchEdits = 0;

function batchOptions() {
  return {
    from: $('batch-from').value, fromSeq: $('batch-from-seq').value, fromUnits: $('batch-from-units').value,
    to: $('batch-to').value, toSeq: $('batch-to-seq').value, toUnits: $('batch-to-units').value,
    header: $('batch-header').checked, lineNumbers: $('batch-linenos').checked,
  };
}

function syncBatchControls() {
  for (const side of ['from', 'to']) {
    const rep = $(`batch-${side}`).value;
    const fs = $(`batch-${side}`).closest('fieldset');
    fs.querySelector('.seq-only').hidden = rep !== 'euler';
    fs.querySelector('.units-only').hidden = !['euler', 'axisangle', 'rotvec'].includes(rep);
  }
}

/**
 * Batches longer than this, in lines or in characters (one 50 MB line blocked the page for
 * 4 s), run in a worker (batch-worker.js), with progress and Cancel.
 */
const WORKER_LINES = 2000;
const WORKER_CHARS = 200000;
/** The worker converting now, if any. */
let batchWorker = null;
/**
 * The large file opened (a File), converted in place of the box's text until the box is typed
 * in: the box shows its first lines only (setting a textarea to 8 MB froze the page for 26 s).
 */
let batchFile = null;
/** Lines of a large file the box shows. */
const FILE_PREVIEW_LINES = 10;

/** Lines in `text`, counted without splitting it. */
function lineCount(text) {
  let n = 1;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) n++;
  return n;
}

function runBatch() {
  const file = batchFile;
  const text = file ? '' : $('batch-input').value;
  const opts = batchOptions();
  // What the result is of: its download's name, and whether rows or options changed since.
  const stamp = { to: opts.to, edits: batchEdits };
  // A batch still running (a file opened meanwhile) would land over this one's result.
  cancelBatch();
  if (!file && ((text.length <= WORKER_CHARS && lineCount(text) <= WORKER_LINES) || typeof Worker !== 'function')) {
    showBatch({ ...shownBatch(convertBatch(rk, text, opts)), ...stamp });
    return;
  }
  const worker = new Worker(new URL('./batch-worker.js', import.meta.url), { type: 'module' });
  batchWorker = worker;
  const progress = $('batch-progress');
  progress.value = 0;
  progress.hidden = false;
  $('batch-cancel').hidden = false;
  $('batch-convert').disabled = true;
  $('batch-summary').textContent = 'Converting…';
  const finish = () => {
    worker.terminate();
    if (batchWorker === worker) batchWorker = null;
    progress.hidden = true;
    $('batch-cancel').hidden = true;
    $('batch-convert').disabled = false;
  };
  worker.onmessage = (event) => {
    const m = event.data;
    if (m.type === 'progress') {
      progress.value = m.total ? m.done / m.total : 0;
      $('batch-summary').textContent = `Converting… ${m.done} of ${m.total} lines.`;
    } else if (m.type === 'done') {
      finish();
      showBatch({ ...m.result, ...stamp });
    } else {
      finish();
      $('batch-summary').textContent = `The conversion failed: ${m.message}`;
    }
  };
  worker.onerror = (event) => {
    event.preventDefault();
    finish();
    $('batch-summary').textContent = `The conversion failed: ${event.message || 'the worker could not run'}`;
  };
  // A file goes to the worker as it is, which reads it: its text never weighs on the page.
  worker.postMessage({ ...(file ? { file } : { text }), opts });
}

/** The note saying that the large file opened is converted, not the box's text (its first lines). */
function showBatchFile() {
  const note = $('batch-file-note');
  note.hidden = batchFile === null;
  if (batchFile) note.textContent = `Converting ${batchFile.name} (${prose(batchFile.size / 1048576, 3)} MB) from the file; the box shows its first lines. Type in the box to convert its text instead.`;
}

/** A change to the batch's rows or options: a result shown says it is of the earlier ones. */
function batchEdited() {
  const fresh = batchResult?.edits === batchEdits;
  batchEdits++;
  if (fresh && batchWorker === null) showBatch(batchResult);
}

/** Stops a batch running in the worker; the last result stays. */
function cancelBatch() {
  if (batchWorker === null) return;
  batchWorker.terminate();
  batchWorker = null;
  $('batch-progress').hidden = true;
  $('batch-cancel').hidden = true;
  $('batch-convert').disabled = false;
  $('batch-summary').textContent = batchResult ? 'Cancelled: the preview and the download are of the conversion before.' : 'Cancelled.';
}

function showBatch(res) {
  batchResult = res;
  const sum = $('batch-summary');
  const n = res.converted;
  const parts = [];
  if (res.total === 0) parts.push('Nothing to convert: paste rotations, one per line, or open a CSV file.');
  else parts.push(`${n} of ${res.total} line${res.total === 1 ? '' : 's'} converted${res.errorCount ? `; ${res.errorCount} could not be read (listed below, by line number)` : ''}.`);
  if (res.notes.headerSkipped) parts.push('The first line was skipped as a header.');
  if (res.notes.normalized) parts.push(`${res.notes.normalized} quaternion${res.notes.normalized === 1 ? ' was' : 's were'} not unit and ${res.notes.normalized === 1 ? 'was' : 'were'} normalized.`);
  if (res.notes.orthonormalized) parts.push(`${res.notes.orthonormalized} matri${res.notes.orthonormalized === 1 ? 'x was' : 'ces were'} orthonormalized (the farthest was ${prose(res.notes.maxDistance, 3)} from a rotation).`);
  if (res.edits !== batchEdits) parts.push('The rows or options have changed since: this preview and the download are of the earlier ones; Convert again for the new.');
  sum.textContent = parts.join(' ');
  sum.className = 'batch-summary' + (res.errorCount ? ' has-errors' : '');

  const ul = $('batch-errors');
  ul.replaceChildren();
  for (const e of res.errors) {
    const li = document.createElement('li');
    const b = document.createElement('strong');
    b.textContent = `Line ${e.line}: `;
    li.append(b, document.createTextNode(e.message));
    ul.append(li);
  }
  if (res.errorCount > LISTED_ERRORS) {
    const li = document.createElement('li');
    li.textContent = `… and ${res.errorCount - LISTED_ERRORS} more.`;
    ul.append(li);
  }

  const table = $('batch-preview');
  const thead = table.tHead, tbody = table.tBodies[0];
  thead.replaceChildren(); tbody.replaceChildren();
  const hr = document.createElement('tr');
  for (const h of res.header) { const th = document.createElement('th'); th.scope = 'col'; th.textContent = h; hr.append(th); }
  thead.append(hr);
  const shown = res.rows;
  for (const row of shown) {
    const tr = document.createElement('tr');
    row.forEach((c, i) => {
      const td = document.createElement('td');
      const num = Number(c);
      const isLineNo = i === 0 && res.header[0] === 'line';
      td.textContent = !isLineNo && c !== '' && Number.isFinite(num) ? fmt(num, state.prec) : c;
      td.title = c;
      tr.append(td);
    });
    tbody.append(tr);
  }
  table.caption.textContent = n > shown.length ? `Preview: first ${shown.length} of ${n} rows (the download has full precision)` : `Preview (the download has full precision)`;
  $('batch-preview-wrap').hidden = n === 0;
  $('batch-download').disabled = n === 0;
}

function downloadBatch() {
  if (!batchResult || batchResult.converted === 0) return;
  const url = URL.createObjectURL(batchResult.csv);
  const a = document.createElement('a');
  a.href = url;
  a.download = `rotations-${batchResult.to}.csv`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// ------------------------------------------------------------------------------------------
// Paste anything

/** The questions a paste can raise, and the answers offered (the first is the default). */
const PASTE_QUESTIONS = {
  'quaternion?': {
    question: (res) => `Four numbers without names${res.written ? ` (${res.written})` : ''}: in which order are they?`,
    answers: [['xyzw', 'x, y, z, w (Unity, three.js, ROS, SciPy)'], ['wxyz', 'w, x, y, z (MATLAB, Eigen)']],
  },
  'euler?': {
    question: (res) => (res.seq ? 'Roll, pitch and yaw: ZYX intrinsic (yaw about z, then pitch about y′, then roll about x″), in which unit?'
      : res.byAxis ? 'Angles named by axis, with no order: turned in the convention chosen above, in which unit?'
        : 'Three numbers: Euler angles in the convention chosen above, in which unit?'),
    answers: [['deg', 'Degrees'], ['rad', 'Radians']],
  },
  'matrix?': {
    question: () => 'Sixteen numbers in one list, with no translation to tell how they are laid out: a 4×4 row by row reads as the inverse rotation of the same list column by column. In which order are they?',
    answers: [['rows', 'Row by row (NumPy, Eigen, Unity, MATLAB)'], ['columns', 'Column by column (three.js toArray(), Babylon.js m, OpenGL)']],
  },
};

/** What a paste's question is about: a new question (and its default answer) when it changes. */
const pasteKey = (res) => `${res.kind} ${res.seq ?? ''} ${res.byAxis ? 'byAxis' : ''}`;

/** Fill the panel a pasted text belongs to, asking first when it is ambiguous. */
function fillFromPaste() {
  const res = readPaste($('paste-input').value);
  const choice = $('paste-choice');
  const say = (text) => { $('paste-status').textContent = text; };
  if (res.kind === 'error') { choice.hidden = true; say(res.message); return; }
  const ask = PASTE_QUESTIONS[res.kind];
  if (ask) {
    const picked = choice.querySelector('input[name="paste-answer"]:checked');
    if (choice.hidden || choice.dataset.kind !== pasteKey(res) || !picked) {
      choice.dataset.kind = pasteKey(res);
      $('paste-question').textContent = ask.question(res);
      const box = $('paste-options');
      box.replaceChildren();
      // Angles that look like radians (all within ±2π, not all whole) have that unit ticked.
      const angles = res.kind === 'euler?' ? res.angles ?? Object.values(res.byAxis) : null;
      const first = angles && otherUnitLook(angles, true) === 'radians' ? 'rad' : ask.answers[0][0];
      ask.answers.forEach(([value, label]) => {
        const l = document.createElement('label');
        l.className = 'check';
        const input = document.createElement('input');
        input.type = 'radio'; input.name = 'paste-answer'; input.value = value; input.checked = value === first;
        l.append(input, document.createTextNode(' ' + label));
        box.append(l);
      });
      choice.hidden = false;
      say('Choose, then press Fill again.');
      return;
    }
    choice.hidden = true;
    if (res.kind === 'matrix?') {
      const columns = picked.value === 'columns';
      fillMatrix({ m: columns ? res.byColumns : res.byRows, from: 16, columnMajor: columns });
    } else if (res.kind === 'quaternion?') {
      const n = res.numbers;
      fillQuat(picked.value === 'xyzw' ? n : [n[1], n[2], n[3], n[0]]);
    } else if (res.byAxis) {
      // Each angle turns about its own axis: the convention must name three different ones.
      if (new Set(state.seq.toLowerCase()).size !== 3) {
        say(`Angles named x, y, z need a convention that turns about three different axes; ${state.seq} turns about ${state.seq[0]} twice. Choose one above, or paste the angles in order.`);
        return;
      }
      fillEuler([...state.seq.toLowerCase()].map((k) => res.byAxis[k]), picked.value);
    } else {
      fillEuler(res.angles, picked.value, res.seq);
    }
    return;
  }
  choice.hidden = true;
  if (res.kind === 'quaternion') fillQuat(res.xyzw, res.tool);
  else if (res.kind === 'euler') fillEuler(res.angles, res.degrees ? 'deg' : 'rad', res.seq, res.tool);
  else if (res.kind === 'preset') fillPreset(res);
  else fillMatrix(res);
}

/** Fill and apply the matrix panel from readPaste's matrix `res` (row by row, and how it was read). */
function fillMatrix(res) {
  PANELS.matrix.forEach((id, i) => { fields.put($(id), String(res.m[i])); });
  const how = res.columnMajor ? `read column by column${res.tool ? '' : ', as three.js and OpenGL store it'}` : 'row-major';
  const done = res.from === 9 ? `illed the matrix (${how}).` : `illed the matrix with the upper 3×3 of the 4×4 (${how}).`;
  $('paste-status').textContent = filled(applyMatrix(false), 'matrix', res.tool ? `Read as ${res.tool}: f${done}` : `F${done}`);
}

/**
 * Make the rotation a tool's angles, as it shows them, are in its preset (rotkit's
 * fromShownAngles), with the preset's sequence and unit selected and the Tool card on the tool,
 * so that both show the same turns.
 */
function fillPreset({ preset, angles, tool }) {
  const p = rk.preset(preset);
  let r;
  try {
    r = rk.fromShownAngles(preset, angles);
  } catch (e) {
    $('paste-status').textContent = errText(e);
    return;
  }
  for (const [id, v] of [['euler-seq', p.eulerSequence], ['euler-units', p.angleUnit === 'degrees' ? 'deg' : 'rad']]) {
    if ($(id).value !== v) { $(id).value = v; $(id).dispatchEvent(new Event('change')); }
  }
  $('tool-select').value = preset;
  $('tool-select').dispatchEvent(new Event('change'));
  const names = toolAngleNames(p);
  const signs = shownParts(p.shownOrder).map((x) => x.sign);
  const negated = names.filter((_, k) => signs[k] < 0);
  const read = `Read as ${tool}: ${names.map((n, k) => `${n} ${angles[k]}`).join(', ')} by the ${p.name} preset${negated.length ? `, which negates ${negated.join(' and ')}` : ''}.`;
  setRotation(r, { notices: [{ kind: 'info', title: 'From Paste anything.', text: `${read} Shown here as ${p.eulerSequence} in sequence order, and in the Tool card as ${p.name} shows it.` }], source: 'euler' });
  $('paste-status').textContent = read;
}

/** What the paste says once a panel was filled: `done`, or where the panel said why it refused. */
function filled(accepted, panel, done) {
  if (accepted) return done;
  $(panel + '-notice').scrollIntoView({ block: 'nearest' });
  return `Put into the ${panel === 'quat' ? 'quaternion' : panel === 'euler' ? 'Euler' : 'matrix'} panel, which refused it: see its message.`;
}

/** `done`, and the panel's warnings by title where it gave any (the panel may be a screen away). */
function withWarnings(panel, done) {
  const warned = [...$(panel + '-notice').querySelectorAll('.notice.warn strong')].map((b) => b.textContent.trim());
  return warned.length ? `${done} The panel warns: ${warned.join(' ')}` : done;
}

/**
 * Fill and apply the Euler panel from angles in `units`, in sequence `seq` (selected first);
 * `tool` names the code form they were read from.
 */
function fillEuler(angles, units, seq = state.seq, tool) {
  for (const [id, v] of [['euler-seq', seq], ['euler-units', units]]) {
    if ($(id).value !== v) { $(id).value = v; $(id).dispatchEvent(new Event('change')); }
  }
  PANELS.euler.forEach((id, i) => { fields.put($(id), String(angles[i])); });
  const done = `${tool ? `Read as ${tool}: f` : 'F'}illed the Euler angles (${seq}, ${units === 'deg' ? 'degrees' : 'radians'}).`;
  $('paste-status').textContent = filled(applyEuler(), 'euler', withWarnings('euler', done));
}

/** Put [x, y, z, w] (numbers, or the texts pasted) into the quaternion fields, each into its component's. */
function putQuat([x, y, z, w]) {
  const byId = { 'quat-x': x, 'quat-y': y, 'quat-z': z, 'quat-w': w };
  for (const [id, v] of Object.entries(byId)) { fields.put($(id), String(v)); clearInvalid(id); }
}

/** Fill and apply the quaternion panel from [x, y, z, w]; `tool` names the code form read. */
function fillQuat([x, y, z, w], tool) {
  putQuat([x, y, z, w]);
  const done = `${tool ? `Read as ${tool}: f` : 'F'}illed the quaternion (x ${x}, y ${y}, z ${z}, w ${w}).`;
  $('paste-status').textContent = filled(applyQuat(), 'quat', withWarnings('quat', done));
}

/**
 * Ask in the quaternion panel in which order four numbers pasted into its field `fieldId` are
 * (`tokens`, as typed), with Paste anything's question and answers: a quaternion printed x, y,
 * z, w pasted into fields shown W, X, Y, Z would otherwise be misread. The question stays until
 * it is answered, which fills and applies the panel, or cancelled, or the panel's notices change.
 */
function askQuatOrder(tokens, fieldId) {
  const ask = PASTE_QUESTIONS['quaternion?'];
  const box = document.createElement('div');
  box.className = 'notice warn order-question';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-labelledby', 'quat-order-question');
  const p = document.createElement('p');
  p.id = 'quat-order-question';
  const title = document.createElement('strong');
  title.textContent = 'Which order? ';
  p.append(title, document.createTextNode(ask.question({ written: tokens.join(', ') })));
  const answers = document.createElement('div');
  answers.className = 'actions';
  const button = (label, className, onClick) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = className;
    b.textContent = label;
    // The question goes with the button: focus returns to the field pasted into.
    b.addEventListener('click', () => { onClick(); $(fieldId).focus(); });
    answers.append(b);
  };
  for (const [order, label] of ask.answers) {
    button(label, 'btn small', () => {
      const [first, second, third, fourth] = tokens;
      putQuat(order === 'xyzw' ? [first, second, third, fourth] : [second, third, fourth, first]);
      status(applyQuat() ? `Filled the quaternion as ${[...order].join(', ')}.` : 'The quaternion panel refused these numbers: see its message.');
    });
  }
  button('Cancel', 'btn small ghost', () => setNotices('quat', []));
  box.append(p, answers);
  $('quat-notice').replaceChildren(box);
}

// ------------------------------------------------------------------------------------------
// Wiring

function wire() {
  const forms = { quat: applyQuat, euler: applyEuler, matrix: () => applyMatrix(false), axis: applyAxis, rotvec: applyRotvec };
  for (const [panel, fn] of Object.entries(forms)) {
    const form = $(panel + '-form');
    form.addEventListener('submit', (ev) => {
      ev.preventDefault();
      try { fn(); } catch (e) { setNotices(panel, [{ kind: 'error', title: 'Unexpected error.', text: errText(e) }]); }
    });
    // Re-validate a marked field as the user fixes it.
    for (const id of PANELS[panel]) {
      const input = $(id);
      input.addEventListener('input', () => {
        if (input.getAttribute('aria-invalid') === 'true' && input.getAttribute('aria-describedby') === id + '-error' && parseNumber(input.value).ok) clearInvalid(id);
      });
      // Pasting a whole array into one field fills the panel.
      input.addEventListener('paste', (ev) => {
        const text = ev.clipboardData?.getData('text') ?? '';
        const toks = splitLine(text.replace(/\n/g, ' '));
        const inputs = [...form.querySelectorAll('input[type="text"]')];
        const whole = toks.length === inputs.length && toks.length > 1 && toks.every((t) => parseNumber(t).ok);
        if (panel === 'quat') {
          // Numbers without names are in either order, whatever the fields show: asked, as
          // Paste anything asks; named ones are read by their names.
          const named = whole ? null : readPaste(text);
          if (whole) { ev.preventDefault(); askQuatOrder(toks, id); }
          else if (named.kind === 'quaternion') {
            ev.preventDefault();
            putQuat(named.xyzw);
            const read = named.tool ? `Read as ${named.tool}` : 'Read by the components’ names';
            status(applyQuat() ? `${read}: applied.` : `${read}; the quaternion panel refused it: see its message.`);
          }
          return;
        }
        if (whole) {
          ev.preventDefault();
          inputs.forEach((f, i) => { fields.put(f, toks[i]); clearInvalid(f.id); });
          // Which field took which number, in words (the matrix's, row by row).
          const names = inputs.map((f) => form.querySelector(`label[for="${f.id}"]`)?.textContent?.trim() || f.id);
          status(`Pasted ${toks.length} numbers into ${names.join(', ')}, in that order; press Apply Rotation.`);
        }
      });
    }
  }
  $('matrix-force').addEventListener('click', () => applyMatrix(true));

  $('euler-seq').addEventListener('change', () => {
    state.seq = $('euler-seq').value;
    setNotices('euler', []);
    for (const id of PANELS.euler) clearInvalid(id);
    keepingTyped(['euler'], () => { renderEuler(); renderCode(); });
    fitFields(); writeHash(); compose.update();
  });
  $('euler-units').addEventListener('change', () => {
    state.units = $('euler-units').value;
    const panels = ['euler', 'axis', 'rotvec'];
    for (const p of panels) { setNotices(p, []); for (const id of PANELS[p]) clearInvalid(id); }
    keepingTyped(panels, () => { renderEuler(); renderAxis(); renderRotvec(); renderCode(); });
    fitFields(); writeHash(); compose.update();
  });
  $('precision').addEventListener('change', () => {
    const v = $('precision').value;
    state.prec = v === 'full' ? 'full' : Number(v);
    clearAllErrors();
    keepingTyped(Object.keys(PANELS), renderAll);
    fitFields(); writeHash(); compose.update();
  });
  $('quat-order').addEventListener('change', () => {
    state.qorder = $('quat-order').value;
    orderQuatFields(); writeHash(); compose.update();
  });
  $('reset').addEventListener('click', () => {
    setRotation(Rotation.identity(), { notices: [] });
    // What the page said about the link it was opened with is moot now.
    $('page-notice').hidden = true;
  });
  $('copy-link').addEventListener('click', () => { writeHash(); copyText(location.href, 'the link'); });
  for (const b of document.querySelectorAll('button[data-copy]')) {
    b.addEventListener('click', () => {
      const p = b.dataset.copy;
      const what = p === 'quat' ? `the quaternion as [${state.qorder.split('').join(', ')}]` : PANEL_NAMES[p];
      copyText(panelArray(p), what);
    });
  }
  $('code-copy').addEventListener('click', () => copyText(codeText(), 'the code'));
  for (const r of document.querySelectorAll('input[name="code-lang"]')) {
    r.addEventListener('change', () => { if (r.checked) { state.lang = r.value; renderCode(); } });
  }
  window.addEventListener('hashchange', () => {
    // A hash that is not a link (the skip link's #panels, an emptied one) changes nothing: the
    // page's own link is put back.
    if (!location.hash.includes('=')) { writeHash(); return; }
    if (readHash()) { syncControls(); clearAllNotices(); clearAllErrors(); renderAll(); }
    else { syncControls(); renderAll(); }
    applyLinked();
    compose.update();
  });

  // Batch
  for (const id of ['batch-from', 'batch-to']) {
    const sel = $(id);
    for (const r of REPS) { const o = document.createElement('option'); o.value = r.value; o.textContent = r.label; sel.append(o); }
  }
  $('batch-from').value = 'quat-wxyz';
  $('batch-to').value = 'euler';
  fillSeqSelect($('batch-from-seq'), 'ZYX');
  fillSeqSelect($('batch-to-seq'), 'ZYX');
  syncBatchControls();
  for (const id of ['batch-from', 'batch-to']) $(id).addEventListener('change', syncBatchControls);
  $('batch-convert').addEventListener('click', runBatch);
  $('paste-fill').addEventListener('click', fillFromPaste);
  // Ctrl+Enter (⌘+Enter) fills, as in the convention finder; Enter alone is a new line.
  $('paste-input').addEventListener('keydown', (ev) => { if (ev.key === 'Enter' && (ev.ctrlKey || ev.metaKey)) { ev.preventDefault(); fillFromPaste(); } });
  // An answer is for the text it was asked about: an edited text is asked about afresh (the
  // unit ticked for 0.1, 0.2, 0.3 was taken for 10, 20, 30 typed over it).
  $('paste-input').addEventListener('input', () => {
    if ($('paste-choice').hidden) return;
    $('paste-choice').hidden = true;
    $('paste-status').textContent = '';
  });
  $('batch-cancel').addEventListener('click', cancelBatch);
  $('batch-download').addEventListener('click', downloadBatch);
  // Every control of the card fires input: the text, the menus, the checkboxes, the file.
  $('batch').addEventListener('input', batchEdited);
  // Typing in the box converts the box's text again, not the file it previewed.
  $('batch-input').addEventListener('input', () => { batchFile = null; showBatchFile(); });
  $('batch-file').addEventListener('change', async () => {
    const f = $('batch-file').files[0];
    if (!f) return;
    if (f.size > 20 * 1024 * 1024) { $('batch-summary').textContent = 'That file is larger than 20 MB; split it first.'; return; }
    try {
      if (f.size <= WORKER_CHARS || typeof Worker !== 'function') {
        batchFile = null;
        $('batch-input').value = await f.text();
      } else {
        // Its first lines only (ended as convertBatch ends them: CR alone too), the last one cut
        // off where the slice may end inside it.
        const lines = (await f.slice(0, 4096).text()).split(/\r\n|\n|\r/);
        const head = lines.slice(0, Math.min(FILE_PREVIEW_LINES, lines.length - 1)).join('\n');
        batchFile = f;
        $('batch-input').value = head;
      }
      showBatchFile();
      runBatch();
    } catch (e) {
      $('batch-summary').textContent = `Could not read ${f.name}: ${errText(e)}`;
    }
  });
}

async function loadView() {
  try {
    const { createView } = await import('./view3d.js');
    // The rotation before a drag, as the link holds it, for a drag the browser cancels.
    let beforeDrag = null;
    view = createView($('view3d'), {
      onRotateStart() { beforeDrag = state.linkQ; },
      onRotate(axis, angle) {
        const d = Rotation.fromAxisAngle(axis, angle);
        const next = d.multiply(state.rot);
        d.free();
        setRotation(next, { notices: [], updateUrl: false });
      },
      onRotateEnd() { beforeDrag = null; writeHash(); },
      // A keyboard user hears where each step went (the status is a polite live region).
      onKeyTurn() {
        const q = state.rot.toQuaternion();
        const by = { w: q[3], x: q[0], y: q[1], z: q[2] };
        status(`Quaternion ${[...state.qorder].map((k) => `${k} ${fmt(by[k], state.prec)}`).join(', ')}`);
      },
      onRotateCancel() {
        // Back to exactly the rotation the link still holds (it is written only at a drag's end).
        if (beforeDrag && beforeDrag !== state.linkQ) {
          if (state.rot) state.rot.free();
          state.rot = Rotation.fromQuaternion(beforeDrag);
          state.linkQ = beforeDrag;
          renderAll();
        }
        beforeDrag = null;
      },
    });
    const mq = window.matchMedia('(prefers-color-scheme: dark)');
    view.setTheme(mq.matches);
    mq.addEventListener('change', () => view.setTheme(mq.matches));
    view.setQuaternion(state.rot.toQuaternion());
  } catch (e) {
    const p = document.createElement('p');
    p.className = 'view-fallback';
    p.textContent = `The 3D view could not start (${errText(e)}). Every conversion still works.`;
    $('view3d').append(p);
  }
}

async function main() {
  try {
    await rk.default();
  } catch (e) {
    pageNotice(`The rotkit WebAssembly module could not be loaded (${errText(e)}). The calculator cannot work without it.`);
    document.documentElement.dataset.ready = 'error';
    return;
  }
  try {
    Rotation = rk.Rotation;
    fillSeqSelect($('euler-seq'), state.seq);
    wire();
    if (!readHash()) adopt(Rotation.identity());
    syncControls();
    renderAll();
    writeHash();
    compose = createCompose({
      rk,
      settings: () => ({ seq: state.seq, units: state.units, prec: state.prec, qorder: state.qorder }),
      current: () => state.rot,
      changed: writeHash,
      use(product, names) {
        setRotation(Rotation.fromQuaternion(product.toQuaternion()), { notices: [{ kind: 'info', title: 'Composed.', text: `This is the product ${names.join(' · ')} from Compose.` }], source: 'quat' });
        status(`The product ${names.join(' · ')} is now the current rotation.`);
        $('quat-form').scrollIntoView({ block: 'nearest' });
      },
    });
    createFinder({
      rk,
      use(r, { seq, units, qorder }, words, from) {
        state.seq = seq;
        state.units = units;
        if (qorder) state.qorder = qorder;
        syncControls();
        setRotation(r, { notices: [{ kind: 'info', title: 'From “Which convention is this?”.', text: `Euler ${seq} (${words}) in ${units === 'deg' ? 'degrees' : 'radians'}; the angles here are in sequence order.${from}` }], source: 'euler' });
        compose.update();
        status(`Loaded with ${seq} in ${units === 'deg' ? 'degrees' : 'radians'}.`);
        $('euler-form').scrollIntoView({ block: 'nearest' });
      },
    });
    const cardCtx = {
      rk,
      settings: () => ({ seq: state.seq, units: state.units, prec: state.prec, qorder: state.qorder }),
      current: () => state.rot,
      copy: copyText,
      set(r, what) { setRotation(r, { notices: [{ kind: 'info', title: 'From the Tool card.', text: `This is ${what}.` }], source: 'quat' }); },
      use(r, what) {
        setRotation(r, { notices: [{ kind: 'info', title: 'From Frames.', text: `This is ${what}.` }], source: 'quat' });
        status(`The rotation from Frames is now the current rotation.`);
        $('quat-form').scrollIntoView({ block: 'nearest' });
      },
    };
    followers.push(createTool(cardCtx), createFrames(cardCtx));
    // The link follows the cards' choices; the cards take the link's.
    for (const [, id] of LINKED_FIELDS) $(id).addEventListener(id === 'tool-select' ? 'change' : 'input', writeHash);
    $('tool-select').addEventListener('change', fitFields);
    window.addEventListener('resize', fitFields);
    $('frames-swap').addEventListener('click', writeHash);
    applyLinked();
    writeHash();
    // Settings that change only some panels (convention, order) re-render these cards too.
    for (const id of ['euler-seq', 'euler-units', 'quat-order']) $(id).addEventListener('change', () => { for (const f of followers) f.update(); });
  } catch (e) {
    pageNotice(`The calculator failed to start: ${errText(e)}`);
    document.documentElement.dataset.ready = 'error';
    return;
  }
  await loadView();
  document.documentElement.dataset.ready = 'true';
}

// A bug anywhere should at least be visible on the page, not only in the console.
window.addEventListener('error', (e) => pageNotice(`Unexpected error: ${e.message}. Please report it; the last valid rotation is kept.`));
window.addEventListener('unhandledrejection', (e) => pageNotice(`Unexpected error: ${errText(e.reason)}. Please report it; the last valid rotation is kept.`));

main();
