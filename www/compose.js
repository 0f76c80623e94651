// The "Compose" card: a chain A · B · C … of rotations, each typed in any representation
// the page knows, each invertible and movable, and their product in every representation.
// Numbers are read by the page's own parsers: numparse.js (decimals, pi multiples) for typed
// lists and paste.js (Paste anything) for printed forms; rotations are built by batch.js's
// fromNumbers, the same checks the batch converter makes. User text reaches the DOM only
// through textContent / value.

import { parseNumber, splitLine, fmt, full, prose, decimalCommaHint, otherUnitLook, norm, proseNorm, DECIMAL } from './numparse.js';
import { isSequence, fillSeqSelect, isIntrinsic } from './conventions.js';
import { REPS, fromNumbers } from './batch.js';
import { readPaste } from './paste.js';

export const MAX_FACTORS = 8;
const LETTERS = 'ABCDEFGH';
const DEG = Math.PI / 180;
/** The factors the card starts with, where the link has none. */
const DEFAULT_FACTORS = [
  { rep: 'euler', seq: 'ZYX', units: 'deg', inverted: false, text: '30, 20, 10' },
  { rep: 'axisangle', seq: 'ZYX', units: 'deg', inverted: false, text: '1, 0, 0, 90' },
];
/** Longest factor text the card reads (factorNumbers refuses longer). */
const MAX_TEXT = 10000;

/**
 * A factor's form in the page's link: `rep~seq~units~inverted~text`. The first four never
 * contain '~', so the text keeps everything after the fourth (its own '~' included).
 */
export const factorLink = (f) => [f.rep, f.seq, f.units, f.inverted ? 1 : 0, f.text].join('~');

/**
 * The factors of the link's values (each as `factorLink` writes it), at most MAX_FACTORS:
 * {factors, problems}. A value that is not of that form is left out and named in `problems`;
 * a text that is not a rotation is kept, and the card shows why, as for a typed one.
 */
export function factorsFromLink(values) {
  const factors = [];
  const problems = [];
  if (values.length > MAX_FACTORS) problems.push(`only the first ${MAX_FACTORS} of the link's ${values.length} Compose factors were read`);
  values.slice(0, MAX_FACTORS).forEach((v, i) => {
    const parts = v.split('~');
    const [rep, seq, units, inverted] = parts;
    const text = parts.slice(4).join('~');
    const ok = parts.length >= 5 && REPS.some((r) => r.value === rep) && isSequence(seq)
      && (units === 'deg' || units === 'rad') && (inverted === '0' || inverted === '1');
    if (!ok) problems.push(`Compose factor ${i + 1} in the link is not of the form representation~convention~units~inverted~numbers`);
    else if (text.length > MAX_TEXT) problems.push(`Compose factor ${i + 1} in the link is longer than ${MAX_TEXT} characters`);
    else factors.push({ rep, seq, units, inverted: inverted === '1', text });
  });
  return { factors, problems };
}

/** What each representation's field expects, for the placeholder and the messages. */
function expects(rep, seq, units) {
  const u = units === 'deg' ? '°' : 'rad';
  switch (rep) {
    case 'quat-wxyz': return 'w, x, y, z';
    case 'quat-xyzw': return 'x, y, z, w';
    case 'euler': return `${[...seq].join(', ')} angles (${u})`;
    case 'matrix': return '9 numbers, row-major';
    case 'axisangle': return `axis x, y, z, angle (${u})`;
    case 'rotvec': return `x, y, z (${u})`;
    default: return '';
  }
}

const isQuat = (rep) => rep === 'quat-wxyz' || rep === 'quat-xyzw';
const UNITS_REPS = ['euler', 'axisangle', 'rotvec'];

/** Printed decoration a pasted array may carry around its numbers (NumPy, Eigen, MATLAB, three.js). */
const NUMBER = new RegExp(DECIMAL, 'g');
const DECORATION = /\b(?:np\.|numpy\.)?array\b|\bdtype\s*=\s*\w+|\bMatrix\w*|\bQuaternion\w*|\bVector\w*|\bmat\b/gi;

/**
 * The numbers of one factor's text, for representation `rep`:
 * {ok: true, values, pi?, byName?, tool?} or {ok: false, message} (`pi`, where a plain
 * list has a multiple of π in it: per value, whether it was typed as one).
 * A plain list goes through parseNumber token by token (so "pi/2" works and "1,5" or "0x"
 * is an error, never silently read); a printed form goes through readPaste, and only when
 * nothing but numbers and known decoration is in it.
 */
export function factorNumbers(text, rep, what = '') {
  const n = REPS.find((r) => r.value === rep).n;
  const s = String(text ?? '');
  if (s.trim() === '') return { ok: false, message: `Empty: enter ${n} numbers.` };
  if (s.length > MAX_TEXT) return { ok: false, message: `Too long: a factor has at most ${MAX_TEXT} characters.` };
  const toks = splitLine(s.replace(/\n/g, ' '));
  const parsed = toks.map((t) => parseNumber(t));
  if (parsed.every((p) => p.ok)) {
    if (parsed.length === n) {
      const values = parsed.map((p) => p.value);
      return parsed.some((p) => p.pi) ? { ok: true, values, pi: parsed.map((p) => p.pi === true) } : { ok: true, values };
    }
    if (!(rep === 'matrix' && parsed.length === 16)) {
      return { ok: false, message: `Expected ${n} numbers${what ? ` (${what})` : ''}, found ${parsed.length}.${decimalCommaHint(s, parsed.length < n)}` };
    }
  }
  // A printed form: Paste anything reads it, if nothing else is in the text.
  const p = readPaste(s);
  if (p.kind === 'quaternion') {
    if (!isQuat(rep)) return { ok: false, message: 'This is a quaternion with named components: choose Quaternion as the representation.' };
    const [x, y, z, w] = p.xyzw;
    return { ok: true, values: rep === 'quat-wxyz' ? [w, x, y, z] : [x, y, z, w], ...(p.tool ? { tool: p.tool } : { byName: true }) };
  }
  const residue = s.replace(/\u2212/g, '-').replace(NUMBER, ' ').replace(DECORATION, ' ');
  const clean = /^[\s[\](){};,:<>]*$/.test(residue);
  if (clean && p.kind === 'matrix' && rep === 'matrix') return { ok: true, values: p.m, from16: p.from === 16, columnMajor: p.columnMajor };
  if (clean && p.kind === 'quaternion?' && n === 4) return { ok: true, values: p.numbers };
  if (clean && p.kind === 'euler?' && n === 3) return { ok: true, values: p.angles };
  if (p.kind === 'euler') return { ok: false, message: `${p.tool ?? 'A three.js Euler'}: choose Euler angles, ${p.seq}, ${p.degrees ? 'deg' : 'rad'}, and type its angles in that order, ${p.angles.join(', ')}.` };
  const bad = parsed.find((q) => !q.ok);
  if (bad) return { ok: false, message: bad.message };
  return { ok: false, message: p.kind === 'error' ? p.message : `Expected ${n} numbers.` };
}

/**
 * Build the Rotation of one factor (before its inverse toggle).
 * @returns {{ok: true, rot, notes: string[]} | {ok: false, message: string}}
 */
export function factorRotation(rk, f) {
  const got = factorNumbers(f.text, f.rep, expects(f.rep, f.seq.toUpperCase(), f.units));
  if (!got.ok) return got;
  const v = got.values;
  const notes = [];
  if (got.byName) notes.push('read by component names');
  if (got.tool) notes.push(`read as ${got.tool}`);
  if (got.from16) notes.push(`the upper 3×3 of a ${got.columnMajor ? 'column-major ' : ''}4×4`);
  // The angles of the factor, for the same warning as the Euler panel's: `pi/2` in degrees is 1.57°.
  const angles = f.rep === 'euler' ? v : f.rep === 'axisangle' ? [v[3]] : f.rep === 'rotvec' ? v : null;
  const look = angles && otherUnitLook(angles, f.units === 'deg');
  // π typed in degrees is the number 3.14159…, which someone typing it rarely means.
  // (Only a plain list has π in it: a printed form with an expression is refused.)
  const piAngle = (got.pi ?? []).slice(f.rep === 'axisangle' ? 3 : 0).some(Boolean);
  if (angles && f.units === 'deg' && piAngle) notes.push('π is the number 3.14159… here, so pi/2 is 1.571°: for radians, choose rad');
  else if (look) notes.push(`these look like ${look}, but the units are ${f.units === 'deg' ? 'degrees' : 'radians'}`);
  if (isQuat(f.rep)) {
    const q = f.rep === 'quat-wxyz' ? v.slice(1).concat(v[0]) : v;
    const nq = norm(q);
    if (nq !== 0 && Math.abs(nq - 1) > 1e-12) notes.push(`norm ${proseNorm(q, 6)}: normalized`);
  }
  const tally = { normalized: 0, orthonormalized: 0, maxDistance: 0 };
  try {
    const rot = fromNumbers(rk, f.rep, v, f.seq, f.units === 'deg', tally);
    if (tally.orthonormalized) notes.push(`orthonormalized (${prose(tally.maxDistance, 3)} from a rotation)`);
    return { ok: true, rot, notes, values: v };
  } catch (e) {
    const m = e && typeof e.message === 'string' ? e.message : String(e);
    return { ok: false, message: m[0].toUpperCase() + m.slice(1) + '.' };
  }
}

/** The reversed sequence, same case: intrinsic ZYX ↔ XYZ, extrinsic zyx ↔ xyz. */
export function reversedSeq(seq) { return [...seq].reverse().join(''); }

/** A factor's display name: A, B⁻¹, … */
export function factorName(i, inverted) { return LETTERS[i] + (inverted ? '⁻¹' : ''); }

/**
 * The order of application, in words, for the factor names `names` (left to right).
 * Active rotations on column vectors: v′ = A B C v applies C first.
 */
export function orderText(names) {
  const prod = names.join(' · ');
  if (names.length === 1) return `v′ = ${prod} v: a single rotation.`;
  const rev = [...names].reverse();
  const world = `${rev[0]} is applied first, then ${rev.slice(1).join(', then ')}, each about the fixed world axes`;
  const body = names.map((n, i) => (i === 0
    ? `first ${n} about the world axes`
    : `then ${n} about the body’s axes as ${names.slice(0, i).join(' · ')} left them`)).join(', ');
  return `v′ = ${prod} v (active rotations of column vectors): ${world}. ` +
    `Equivalently, in the body frame, read left to right: ${body}.`;
}

/**
 * Why the inverse of Euler angles is not the negated angles, with numbers.
 * seq, angles (in `units`), rot: the rotation they describe.
 */
export function eulerInverseExample(rk, seq, angles, units, rot, prec) {
  const deg = units === 'deg';
  const u = deg ? '°' : ' rad';
  const show = (a) => `(${a.map((x) => fmt(x, prec) + u).join(', ')})`;
  const inv = rot.inverse();
  const naiveAngles = angles.map((a) => -a);
  const naive = rk.Rotation.fromEuler(seq, naiveAngles, { degrees: deg });
  const rseq = reversedSeq(seq);
  const recipeAngles = [...angles].reverse().map((a) => -a);
  const recipe = rk.Rotation.fromEuler(rseq, recipeAngles, { degrees: deg });
  const sameSeq = inv.toEuler(seq, { degrees: deg });
  const gap = naive.angleTo(inv); // radians
  const gapShown = deg ? gap / DEG : gap;
  const recipeOk = recipe.equals(inv, 1e-9);
  const kind = isIntrinsic(seq) ? 'intrinsic' : 'extrinsic';
  naive.free(); recipe.free(); inv.free();
  return {
    seq, rseq, angles, naiveAngles, recipeAngles, sameSeqAngles: Array.from(sameSeq.angles),
    gapRad: gap, recipeOk,
    text: [
      `${kind} ${seq} ${show(angles)}: negating the angles, ${seq} ${show(naiveAngles)}, is ` +
        (gap > 1e-9
          ? `not the inverse but another rotation, ${prose(gapShown, 6)}${u} away from it.`
          : 'the inverse here only because these turns commute (at most one is non-zero, or they are about the same axis); give two angles a value to see the difference.'),
      `The inverse undoes the three turns in reverse order: ${rseq} ${show(recipeAngles)}` +
        `${recipeOk ? ' (rotkit confirms it)' : ''}, which in ${seq} itself is ${show(sameSeq.angles)}${sameSeq.gimbalLock ? ' (gimbal lock)' : ''}.`,
    ],
  };
}

// ------------------------------------------------------------------------------------------
// The card

/**
 * Wire the Compose card.
 * ctx: { rk, settings() → {seq, units, prec, qorder}, use(rotation, names), current() → Rotation,
 * changed() after every change of the factors }
 * Returns { update() } to re-render the product when the page's settings change, set(factors)
 * to replace the factors (as factorsFromLink gives them; none: the defaults), and link(): the factors for the
 * page's link (none while they are the defaults, which keeps plain links short).
 */
export function createCompose(ctx) {
  const { rk } = ctx;
  const $ = (id) => document.getElementById(id);
  const list = $('compose-list');
  let uid = 0;
  const newFactor = (rep, text, seq = 'ZYX') => ({ uid: ++uid, rep, text, seq, units: ctx.settings().units, inverted: false });
  const factors = DEFAULT_FACTORS.map((f) => ({ ...f, uid: ++uid }));
  const defaultLinks = DEFAULT_FACTORS.map(factorLink);
  let product = null; // the last valid product Rotation, or null

  function rowFor(f) {
    const li = document.createElement('li');
    li.className = 'factor';
    li.dataset.uid = String(f.uid);
    const idp = `compose-f${f.uid}`;

    const name = document.createElement('span');
    name.className = 'factor-name';
    name.id = idp + '-name';

    const repLab = document.createElement('label');
    repLab.htmlFor = idp + '-rep';
    repLab.className = 'sr-only';
    const rep = document.createElement('select');
    rep.id = idp + '-rep';
    rep.className = 'f-rep';
    for (const r of REPS) { const o = document.createElement('option'); o.value = r.value; o.textContent = r.label; rep.append(o); }
    rep.value = f.rep;

    const seqLab = document.createElement('label');
    seqLab.htmlFor = idp + '-seq';
    seqLab.className = 'sr-only';
    const seq = document.createElement('select');
    seq.id = idp + '-seq';
    seq.className = 'f-seq';
    fillSeqSelect(seq, f.seq);

    const unitsLab = document.createElement('label');
    unitsLab.htmlFor = idp + '-units';
    unitsLab.className = 'sr-only';
    const units = document.createElement('select');
    units.id = idp + '-units';
    units.className = 'f-units';
    for (const [v, t] of [['deg', '°'], ['rad', 'rad']]) { const o = document.createElement('option'); o.value = v; o.textContent = t; units.append(o); }
    units.value = f.units;

    const inLab = document.createElement('label');
    inLab.htmlFor = idp + '-input';
    inLab.className = 'sr-only';
    const input = document.createElement('input');
    input.type = 'text';
    input.id = idp + '-input';
    input.className = 'f-input';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.value = f.text;

    const btn = (cls, text, title) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'btn small ' + cls;
      b.textContent = text;
      b.title = title;
      return b;
    };
    const inv = btn('f-inv', 'x⁻¹', 'Use the inverse of this factor');
    const up = btn('f-up', '↑', 'Move left in the product (up)');
    const down = btn('f-down', '↓', 'Move right in the product (down)');
    const cur = btn('f-cur', 'current', 'Fill with the page’s current rotation (as a quaternion)');
    const rm = btn('f-remove', '✕', 'Remove this factor');

    const err = document.createElement('p');
    err.className = 'field-error f-error';
    err.id = idp + '-error';
    const note = document.createElement('p');
    note.className = 'f-note';
    note.id = idp + '-note';

    const controls = document.createElement('div');
    controls.className = 'factor-controls';
    controls.append(repLab, rep, seqLab, seq, unitsLab, units);
    const buttons = document.createElement('div');
    buttons.className = 'factor-buttons';
    buttons.append(inv, up, down, cur, rm);
    li.append(name, controls, inLab, input, buttons, err, note);

    rep.addEventListener('change', () => { f.rep = rep.value; syncRow(li, f); recompute(); });
    seq.addEventListener('change', () => { f.seq = seq.value; syncRow(li, f); recompute(); });
    units.addEventListener('change', () => { f.units = units.value; syncRow(li, f); recompute(); });
    input.addEventListener('input', () => { f.text = input.value; recompute(); });
    inv.addEventListener('click', () => { f.inverted = !f.inverted; syncRow(li, f); recompute(); });
    up.addEventListener('click', () => move(f, -1, 'f-up'));
    down.addEventListener('click', () => move(f, +1, 'f-down'));
    rm.addEventListener('click', () => remove(f));
    cur.addEventListener('click', () => {
      const r = ctx.current();
      const q = Array.from(r.toQuaternion());
      f.rep = 'quat-wxyz';
      f.text = [q[3], q[0], q[1], q[2]].map(full).join(', ');
      rebuild(f.uid, 'f-input');
    });
    return li;
  }

  /** Labels, visibility and button states of one row from its factor. */
  function syncRow(li, f) {
    const i = factors.indexOf(f);
    const letter = factorName(i, f.inverted);
    li.querySelector('.factor-name').textContent = letter;
    const q = (c) => li.querySelector(c);
    q('.f-rep').previousElementSibling.textContent = `Factor ${LETTERS[i]}: representation`;
    q('.f-seq').previousElementSibling.textContent = `Factor ${LETTERS[i]}: Euler convention`;
    q('.f-units').previousElementSibling.textContent = `Factor ${LETTERS[i]}: units`;
    q('.f-input').previousElementSibling.textContent = `Factor ${LETTERS[i]}: ${expects(f.rep, f.seq.toUpperCase(), f.units)}`;
    q('.f-seq').hidden = f.rep !== 'euler';
    q('.f-units').hidden = !UNITS_REPS.includes(f.rep);
    q('.f-input').placeholder = expects(f.rep, f.seq.toUpperCase(), f.units);
    const inv = q('.f-inv');
    inv.textContent = `${LETTERS[i]}⁻¹`;
    inv.setAttribute('aria-pressed', String(f.inverted));
    inv.setAttribute('aria-label', `${LETTERS[i]}⁻¹: invert factor ${LETTERS[i]}`);
    q('.f-up').disabled = i === 0;
    q('.f-up').setAttribute('aria-label', `Move factor ${LETTERS[i]} up`);
    q('.f-down').disabled = i === factors.length - 1;
    q('.f-down').setAttribute('aria-label', `Move factor ${LETTERS[i]} down`);
    q('.f-remove').disabled = factors.length === 1;
    q('.f-remove').setAttribute('aria-label', `Remove factor ${LETTERS[i]}`);
    q('.f-cur').setAttribute('aria-label', `Fill factor ${LETTERS[i]} with the current rotation`);
    li.classList.toggle('inverted', f.inverted);
  }

  /** Rebuild the whole list (after a structural change), keeping focus on `focusClass` of factor `uid`. */
  function rebuild(uidFocus, focusClass) {
    list.replaceChildren(...factors.map((f) => rowFor(f)));
    [...list.children].forEach((li, i) => syncRow(li, factors[i]));
    $('compose-add').disabled = factors.length >= MAX_FACTORS;
    recompute();
    if (uidFocus !== undefined) {
      const li = list.querySelector(`li[data-uid="${uidFocus}"]`);
      let el = li?.querySelector('.' + focusClass);
      // A move button that has just become disabled (the factor reached an end) hands focus
      // to the other one, so that the keyboard user can move it back.
      if (el && el.disabled) el = li.querySelector(focusClass === 'f-down' ? '.f-up' : focusClass === 'f-up' ? '.f-down' : '.f-input');
      el?.focus();
    }
  }

  function move(f, d, focusClass) {
    const i = factors.indexOf(f), j = i + d;
    if (j < 0 || j >= factors.length) return;
    [factors[i], factors[j]] = [factors[j], factors[i]];
    rebuild(f.uid, focusClass);
  }

  function remove(f) {
    if (factors.length === 1) return;
    const i = factors.indexOf(f);
    factors.splice(i, 1);
    rebuild(factors[Math.min(i, factors.length - 1)].uid, 'f-input');
  }

  function add() {
    if (factors.length >= MAX_FACTORS) return;
    const f = newFactor('quat-wxyz', '1, 0, 0, 0');
    factors.push(f);
    rebuild(f.uid, 'f-input');
  }

  /** Parse every factor, mark the bad ones, and show the product (or why there is none). */
  function recompute() {
    const s = ctx.settings();
    const rows = [...list.children];
    const rots = [];
    const bad = [];
    factors.forEach((f, i) => {
      const li = rows[i];
      const input = li.querySelector('.f-input');
      const err = li.querySelector('.f-error');
      const note = li.querySelector('.f-note');
      const res = factorRotation(rk, f);
      if (res.ok) {
        input.removeAttribute('aria-invalid');
        input.removeAttribute('aria-describedby');
        err.textContent = '';
        note.textContent = res.notes.length ? res.notes.join('; ') + '.' : '';
        if (res.notes.length) input.setAttribute('aria-describedby', note.id);
        li.classList.remove('bad');
        rots.push({ f, i, rot: res.rot, values: res.values });
      } else {
        input.setAttribute('aria-invalid', 'true');
        input.setAttribute('aria-describedby', err.id);
        err.textContent = res.message;
        note.textContent = '';
        li.classList.add('bad');
        bad.push(LETTERS[i]);
      }
    });
    const names = factors.map((f, i) => factorName(i, f.inverted));
    $('compose-order').textContent = orderText(names);
    if (product) { product.free(); product = null; }
    const out = $('compose-product');
    if (bad.length) {
      out.dataset.state = 'error';
      delete out.dataset.wxyz;
      $('compose-status').textContent = `No product: factor${bad.length > 1 ? 's' : ''} ${bad.join(', ')} ${bad.length > 1 ? 'are' : 'is'} not a rotation (marked above). The product is not shown until ${bad.length > 1 ? 'they are' : 'it is'} fixed.`;
      for (const id of ['compose-quat', 'compose-euler', 'compose-matrix', 'compose-axis', 'compose-rotvec']) $(id).textContent = '—';
      $('compose-use').disabled = true;
    } else {
      let p = rk.Rotation.identity();
      for (const { f, rot } of rots) {
        const factor = f.inverted ? rot.inverse() : rot;
        const next = p.multiply(factor);
        p.free();
        if (factor !== rot) factor.free();
        p = next;
      }
      product = p;
      out.dataset.state = 'ok';
      $('compose-status').textContent = '';
      renderProduct(s);
      $('compose-use').disabled = false;
    }
    renderExplanation(rots, s);
    for (const r of rots) r.rot.free();
    ctx.changed();
  }

  function renderProduct(s) {
    const deg = s.units === 'deg';
    const u = deg ? '°' : ' rad';
    const f = (v) => fmt(v, s.prec);
    const list3 = (a, unit = '') => a.map((v) => f(v) + unit).join(', ');
    const q = product.toQuaternion();
    const wxyz = [q[3], q[0], q[1], q[2]];
    $('compose-product').dataset.wxyz = wxyz.map(full).join(',');
    $('compose-quat').textContent = s.qorder === 'xyzw' ? `x, y, z, w = ${list3(q)}` : `w, x, y, z = ${list3(wxyz)}`;
    const e = product.toEuler(s.seq, { degrees: deg });
    $('compose-euler').textContent = `${s.seq} ${list3(e.angles, u)}${e.gimbalLock ? ' (gimbal lock: third angle set to 0)' : ''}`;
    const m = product.toMatrix();
    $('compose-matrix').textContent = [0, 3, 6].map((i) => '[' + list3(m.slice(i, i + 3)) + ']').join('\n');
    const a = product.toAxisAngle({ degrees: deg });
    $('compose-axis').textContent = a.angle === 0 ? 'identity (angle 0, any axis)' : `axis ${list3(a.axis)}, angle ${f(a.angle)}${u}`;
    $('compose-rotvec').textContent = list3(product.toRotationVector({ degrees: deg }), u);
  }

  /** The Euler-inverse lesson, from the first Euler factor, or else factor A in the page's convention. */
  function renderExplanation(rots, s) {
    const box = $('compose-euler-inverse');
    const pick = rots.find((r) => r.f.rep === 'euler') || rots[0];
    if (!pick) { box.replaceChildren(); box.hidden = true; return; }
    let seq, angles, units;
    if (pick.f.rep === 'euler') { seq = pick.f.seq; angles = pick.values; units = pick.f.units; }
    else { seq = s.seq; units = s.units; angles = Array.from(pick.rot.toEuler(seq, { degrees: units === 'deg' }).angles); }
    const ex = eulerInverseExample(rk, seq, angles, units, pick.rot, s.prec);
    const head = document.createElement('strong');
    head.textContent = `Why ${LETTERS[pick.i]}⁻¹ is not the negated Euler angles. `;
    const p1 = document.createElement('span');
    p1.textContent = `${LETTERS[pick.i]} = ${ex.text[0]} `;
    const p2 = document.createElement('span');
    p2.textContent = ex.text[1];
    box.replaceChildren(head, p1, p2);
    box.dataset.gap = String(ex.gapRad);
    box.hidden = false;
  }

  $('compose-add').addEventListener('click', add);
  $('compose-use').addEventListener('click', () => {
    if (!product) return;
    ctx.use(product, factors.map((f, i) => factorName(i, f.inverted)));
  });
  rebuild();
  return {
    update: () => recompute(),
    set(list) {
      factors.splice(0, factors.length, ...(list.length ? list : DEFAULT_FACTORS).map((f) => ({ ...f, uid: ++uid })));
      rebuild();
    },
    link() {
      // A text too long to be read back from a link stays out of it (the factor keeps its place,
      // empty): a 6 MB text made every edit slow and the browser drop the link.
      const links = factors.map((f) => factorLink(f.text.length > MAX_TEXT ? { ...f, text: '' } : f));
      return links.length === defaultLinks.length && links.every((l, i) => l === defaultLinks[i]) ? [] : links;
    },
  };
}
