// The "Which convention is this?" card: three Euler angles as a tool printed them and the
// quaternion (either order) or matrix it printed for them → every convention that reproduces
// them (rotkit's findConventions, held to what the printed digits' rounding can explain), best
// first, equivalent ways of saying the same convention grouped, the tool presets by name, and
// "use this" to load the rotation with that convention selected. Numbers are read by the
// page's own parsers (numparse.js for the angles, paste.js for the printed rotation). User text
// reaches the DOM only through textContent / value.

import { parseNumber, splitLine, prose } from './numparse.js';
import { readPaste, transposed } from './paste.js';
import { isIntrinsic, isProper } from './conventions.js';
import { shownParts, angleNames as toolAngleNames } from './tool.js';

/** Groups listed before "and n more". */
const SHOWN_GROUPS = 8;
/** Printed digits relied on at most: single-precision tools print noise beyond the 6th or 7th. */
const MAX_DECIMALS = 6;
const NUMBER = /[-+]?(?:\d+(?:\.(\d*))?|\.(\d+))(?:[eE]([-+]?\d+))?/g;

/** Decimals `text`'s numbers were printed with (the most any has), or null for whole numbers. */
export function printedDecimals(text) {
  let most = null;
  for (const m of String(text).replace(/\u2212/g, '-').matchAll(NUMBER)) {
    const frac = (m[1] ?? m[2] ?? '').length;
    const d = Math.max(0, frac - Number(m[3] ?? 0));
    if (m[1] !== undefined || m[2] !== undefined || m[3] !== undefined) most = Math.max(most ?? 0, d);
  }
  return most === null ? null : Math.min(most, MAX_DECIMALS);
}

const AXIS_NAMES = { X: 'roll', Y: 'pitch', Z: 'yaw' };

/**
 * The angle names of `seq` in sequence order: roll, pitch, yaw for the turns about x, y, z of
 * a Tait-Bryan sequence; the axis letters, the repeated one numbered, for a proper Euler one.
 */
function angleNames(seq) {
  const axes = [...seq.toLowerCase()];
  return isProper(seq) ? [axes[0] + '₁', axes[1], axes[2] + '₂'] : axes.map((a) => AXIS_NAMES[a.toUpperCase()]);
}

/** "intrinsic Z-Y-X (yaw, pitch, roll), shown as roll, pitch, yaw" */
export function sequenceWords(seq, shownOrder) {
  const names = angleNames(seq);
  const axes = [...seq.toUpperCase()].join('-');
  const base = `${isIntrinsic(seq) ? 'intrinsic' : 'extrinsic'} ${axes} (${names.join(', ')})`;
  const inOrder = shownOrder.every((p, k) => p === k);
  return inOrder ? `${base}, shown in that order` : `${base}, shown as ${shownOrder.map((p) => names[p]).join(', ')}`;
}

const LAYOUT_WORDS = {
  xyzw: 'quaternion x, y, z, w',
  wxyz: 'quaternion w, x, y, z',
  matrix: 'matrix for column vectors (v′ = R v)',
  matrixTransposed: 'transposed matrix (row vectors, v′ = v R)',
};

/** The rest of one interpretation in words. */
function detailWords(i) {
  return [
    i.degrees ? 'degrees' : 'radians',
    LAYOUT_WORDS[i.layout],
    i.passive ? 'passive (the inverse: a change of frame)' : 'active',
    ...(i.anglesNegated ? ['all three angles negated'] : []),
    ...(i.negatedWords ? [i.negatedWords] : []),
  ].join(' · ');
}

/** A residual in radians, with degrees. */
function angleText(rad) {
  return `${prose(rad, 3)} rad (${prose(rad * 180 / Math.PI, 3)}°)`;
}

/** ±half a unit in the d-th decimal, or "exact". */
function roundingText(d) {
  return d === null ? 'exact' : `±${prose(0.5 * 10 ** -d)}`;
}

/**
 * Wires the card. `rk` is the toolkit package; `use(rotation, { seq, units, qorder }, words,
 * from)` loads a rotation into the page's panels with that convention selected (`from`: what
 * became of the angles pasted, in words, or '').
 */
export function createFinder({ rk, use }) {
  const $ = (id) => document.getElementById(id);
  // The tools' names as the library has them (src/presets.rs), by id.
  const presetNames = new Map(rk.presets().map((p) => [p.id, p.name]));
  const say = (text) => { $('finder-status').textContent = text; };
  const list = $('finder-list');

  function readAngles(text) {
    // Labels as tools print them (Unreal's `P=30 Y=45 R=60`, `x: 30`) and degree signs are
    // dropped: the angles are read in the order printed, which is what the search is about.
    const parts = splitLine(String(text).replace(/\u2212/g, '-').replace(/\b[A-Za-z]+\s*[:=]/g, ' ').replace(/°/g, ' '));
    if (parts.length !== 3) return { error: `Angles: found ${parts.length} number${parts.length === 1 ? '' : 's'}; paste the three angles as the tool printed them.` };
    const angles = [];
    for (const p of parts) {
      const r = parseNumber(p);
      if (!r.ok) return { error: `Angles: ${r.message}` };
      angles.push(r.value);
    }
    // Whole numbers (Quaternion.Euler(30, 45, 60)) are taken as exact: typed, not printed.
    return { angles, decimals: printedDecimals(text) === 0 ? null : printedDecimals(text) };
  }

  function readExpected(text) {
    const res = readPaste(text);
    const decimals = printedDecimals(text);
    switch (res.kind) {
      case 'quaternion': return { expected: { quaternion: res.xyzw, order: 'xyzw' }, decimals, what: 'quaternion' };
      case 'quaternion?': return { expected: { quaternion: res.numbers }, decimals, what: 'quaternion' };
      // Either layout: the search tries the matrix and its transpose.
      case 'matrix?': return { expected: { matrix: res.byRows }, decimals, what: 'matrix' };
      // The 9 numbers in the order printed (a tool's layout is what is looked for), not the
      // rotation matrix Paste anything reads from a column-major printout.
      case 'matrix': return { expected: { matrix: res.columnMajor ? transposed(res.m) : res.m }, decimals, what: 'matrix' };
      case 'euler':
      case 'euler?':
      case 'preset': return { error: 'Found 3 numbers where the quaternion or matrix goes: paste 4 (a quaternion) or 9 (a matrix).' };
      default: return { error: res.message };
    }
  }

  /** The member of a group the page's panels can show best: active, angles as shown, first. */
  function natural(members) {
    return members.find((i) => !i.passive && !i.anglesNegated) ?? members[0];
  }

  /**
   * The matches of the tools whose presets negate some of their angles only (Unreal's pitch
   * and roll), which the library's search leaves out: the library's search on the angles with
   * those signs undone, kept where it is the preset's own convention. Each is a group of one,
   * with `shownSigns` and `negatedWords` (what was negated).
   */
  function partlyNegated(angles, expected, opts) {
    const out = [];
    for (const p of rk.presets()) {
      if (!p.eulerCall) continue;
      const parts = shownParts(p.shownOrder);
      const signs = parts.map((x) => x.sign);
      if (signs.every((x) => x === signs[0])) continue;
      // The place in the sequence of each shown turn (a repeated axis keeps its order).
      const seq = [...p.eulerSequence.toUpperCase()];
      const places = [];
      for (const { axis } of parts) places.push(seq.findIndex((c, k) => c === axis && !places.includes(k)));
      const layoutFits = (l) => (l === 'xyzw' || l === 'wxyz' ? (p.quaternionOrder ?? l) === l : (p.matrixLayout ?? l) === l);
      const hit = rk.findConventions(angles.map((x, k) => x * signs[k]), expected, opts).find((i) => i.sequence === p.eulerSequence
        && i.shownOrder.every((place, k) => place === places[k]) && i.degrees === (p.angleUnit === 'degrees')
        && i.passive === p.passive && !i.anglesNegated && layoutFits(i.layout));
      if (!hit) continue;
      const names = toolAngleNames(p).filter((_, k) => signs[k] < 0);
      out.push({ ...hit, presets: [p.id], shownSigns: signs, negatedWords: `${names.join(' and ')} negated, as ${p.name} does` });
    }
    return out;
  }

  /** The library's matches and the partly negated ones, as one list of groups, best first. */
  function merged(found, extra) {
    const groups = [];
    for (const i of found) (groups[i.group] ??= []).push(i);
    for (const i of extra) groups.push([i]);
    groups.sort((a, b) => a[0].residual - b[0].residual);
    const ambiguous = groups.length > 1;
    return groups.flatMap((members, group) => members.map((i) => ({ ...i, group, ambiguous })));
  }

  function useThis(i, angles) {
    const a = [0, 0, 0];
    const signs = i.shownSigns ?? Array(3).fill(i.anglesNegated ? -1 : 1);
    i.shownOrder.forEach((place, k) => { a[place] = signs[k] * angles[k]; });
    let r = rk.Rotation.fromEuler(i.sequence, a, { degrees: i.degrees });
    if (i.passive) { const inv = r.inverse(); r.free(); r = inv; }
    const qorder = i.layout === 'xyzw' || i.layout === 'wxyz' ? i.layout : undefined;
    // What became of the angles pasted, where the panel shows them otherwise.
    const how = [
      ...(i.shownOrder.some((place, k) => place !== k) ? ['put in sequence order'] : []),
      ...(i.negatedWords ? [i.negatedWords] : i.anglesNegated ? ['all three negated'] : []),
    ];
    const from = how.length ? ` The angles pasted (${angles.join(', ')}) were ${how.join(', ')}: (${a.join(', ')}).` : '';
    use(r, { seq: i.sequence, units: i.degrees ? 'deg' : 'rad', qorder }, sequenceWords(i.sequence, i.shownOrder), from);
  }

  function render(found, angles, angleDecimals, expectedDecimals, what) {
    list.replaceChildren();
    list.toggleAttribute('data-ambiguous', found.length > 0 && found[0].ambiguous);
    const rounding = `angles ${roundingText(angleDecimals)}, ${what} components ${roundingText(expectedDecimals)}`;
    if (found.length === 0) {
      say(`Nothing matches within the rounding (${rounding}). Check that the angles and the ${what} were printed by the same call, and that no digits were cut.`);
      return;
    }
    let groups = [];
    for (const i of found) (groups[i.group] ??= []).push(i);
    const ambiguous = found[0].ambiguous;
    // When the numbers do not decide, the conventions of known tools come first (each part
    // still best first): otherwise a tool's own convention can fall past the list's end.
    if (ambiguous) groups = [...groups.filter((m) => m[0].presets.length), ...groups.filter((m) => !m[0].presets.length)];
    // The ways besides the one each card shows, as its card counts them.
    const otherWays = (n) => `${n} other equivalent way${n === 1 ? '' : 's'} to say it`;
    const besides = groups[0].length - 1;
    say(ambiguous
      ? `${groups.length} conventions that differ in general all reproduce these numbers (rounding ${rounding}): they do not decide. A single-axis turn, a half turn, gimbal lock or few decimals does this; paste a less special example to tell them apart. Those of known tools are listed first.`
      : `One convention reproduces these numbers (rounding ${rounding})${besides ? `; ${otherWays(besides)} ${besides === 1 ? 'is' : 'are'} listed under it` : ''}.`);
    groups.slice(0, SHOWN_GROUPS).forEach((members, g) => {
      const best = natural(members);
      const li = document.createElement('li');
      li.className = 'finder-item';
      const h = document.createElement('p');
      h.className = 'finder-seq';
      const code = document.createElement('code');
      code.textContent = best.sequence;
      h.append(code, document.createTextNode(' ' + sequenceWords(best.sequence, best.shownOrder)));
      const d = document.createElement('p');
      d.className = 'finder-detail';
      d.textContent = detailWords(best);
      const res = document.createElement('p');
      res.className = 'finder-detail';
      res.textContent = `Residual ${angleText(best.residual)}, within ${angleText(best.tolerance)}.`;
      li.append(h, d, res);
      const presets = best.presets.map((id) => presetNames.get(id) ?? id);
      const p = document.createElement('p');
      p.className = 'finder-presets';
      p.textContent = presets.length ? `Tools: ${presets.join(', ')}` : 'No tool preset has this convention.';
      li.append(p);
      const others = members.filter((i) => i !== best);
      if (others.length) {
        const det = document.createElement('details');
        const sum = document.createElement('summary');
        sum.textContent = otherWays(others.length);
        const ul = document.createElement('ul');
        for (const o of others) {
          const item = document.createElement('li');
          const c = document.createElement('code');
          c.textContent = o.sequence;
          item.append(c, document.createTextNode(` ${sequenceWords(o.sequence, o.shownOrder)} · ${detailWords(o)}`));
          ul.append(item);
        }
        det.append(sum, ul);
        li.append(det);
      }
      const actions = document.createElement('div');
      actions.className = 'actions';
      const b = document.createElement('button');
      b.type = 'button';
      b.className = g === 0 && !ambiguous ? 'btn primary finder-use' : 'btn finder-use';
      b.textContent = 'Use this';
      // The visible words first, so that voice control ("click Use this") finds it.
      b.setAttribute('aria-label', `Use this: ${best.sequence} in ${best.degrees ? 'degrees' : 'radians'}, loading the rotation with this convention selected`);
      b.addEventListener('click', () => useThis(best, angles));
      actions.append(b);
      li.append(actions);
      list.append(li);
    });
    if (groups.length > SHOWN_GROUPS) {
      const li = document.createElement('li');
      li.className = 'finder-more';
      li.textContent = `… and ${groups.length - SHOWN_GROUPS} more conventions.`;
      list.append(li);
    }
  }

  function run() {
    const a = readAngles($('finder-angles').value);
    const e = readExpected($('finder-expected').value);
    list.replaceChildren();
    if (a.error || e.error) { say(a.error ?? e.error); return; }
    let found;
    try {
      const opts = {
        ...(a.decimals === null ? {} : { angleDecimals: a.decimals }),
        ...(e.decimals === null ? {} : { expectedDecimals: e.decimals }),
      };
      found = merged(rk.findConventions(a.angles, e.expected, opts), partlyNegated(a.angles, e.expected, opts));
    } catch (err) {
      // The library's message starts with its parameter's name; the card's fields have their own.
      const field = { expected: 'The quaternion or matrix', angles: 'The angles' }[err?.param];
      const text = err instanceof Error ? err.message : String(err);
      say(field && text.startsWith(`${err.param}: `) ? `${field}: ${text.slice(err.param.length + 2)}` : text);
      return;
    }
    render(found, a.angles, a.decimals, e.decimals, e.what);
  }

  $('finder-run').addEventListener('click', run);
  for (const id of ['finder-angles', 'finder-expected']) {
    $(id).addEventListener('keydown', (ev) => { if (ev.key === 'Enter' && (ev.ctrlKey || ev.metaKey || id === 'finder-angles')) { ev.preventDefault(); run(); } });
  }
  return { run };
}
