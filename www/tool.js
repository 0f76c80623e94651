// The "Tool" card: the current rotation as one tool (three.js, Unity, ROS, … : rotkit/toolkit's
// presets(), never a list of our own) shows and prints it: its Euler angles in the order, signs
// and unit the tool shows them, and its quaternion in the tool's component order; both editable.
// The numbers are the tool's in the tool's own axes, which is also what the page's panels show
// in rotkit's conventions (the presets' quaternions have rotkit's numbers); moving a rotation
// into another tool's axes is the Frames card's job. User text reaches the DOM only through
// textContent / value.

import { parseNumber, exactFields, fmt, full, norm, proseNorm, unitWarning } from './numparse.js';
import { isIntrinsic, isProper, seqDescription } from './conventions.js';

const DIR = { F: 'forward', B: 'back', L: 'left', R: 'right', U: 'up', D: 'down', N: 'north', S: 'south', E: 'east', W: 'west' };
const OPPOSITE = { F: 'B', B: 'F', L: 'R', R: 'L', U: 'D', D: 'U', N: 'S', S: 'N', E: 'W', W: 'E' };
const MINUS = '\u2212';

/** "x right, y up, z forward" for a world of direction letters ('RUF'). */
export function worldWords(world) {
  return [...world].map((c, i) => `${'xyz'[i]} ${DIR[c] ?? c}`).join(', ');
}

/** Which of the tool's axes points `dir` (a letter), as "+y" / "−z", or '' when none. */
function axisTowards(world, dir) {
  const i = world.indexOf(dir);
  if (i >= 0) return '+' + 'xyz'[i];
  const j = world.indexOf(OPPOSITE[dir]);
  return j >= 0 ? MINUS + 'xyz'[j] : '';
}

/** The shown order '+X-Y+Z' (lower case for an extrinsic sequence) as [{sign: 1 | -1, axis: 'X'}, …]. */
export function shownParts(shownOrder) {
  return [...shownOrder.matchAll(/([+-])([XYZ])/gi)].map((m) => ({ sign: m[1] === '-' ? -1 : 1, axis: m[2].toUpperCase() }));
}

/**
 * The names the tool gives its three angles, read from its Euler call
 * ('FRotator(Pitch, Yaw, Roll)' → Pitch, Yaw, Roll; '<origin rpy="roll pitch yaw"/>' → roll, pitch,
 * yaw; 'eul2quat([z y x])' → z, y, x), or else the shown axes ('m.eulerAngles(2, 1, 0)' → Z, Y, X).
 */
export function angleNames(p) {
  const parts = shownParts(p.shownOrder);
  for (const m of p.eulerCall.matchAll(/[({["]([^(){}[\]"]*)[)}\]"]/g)) {
    const toks = m[1].split(/[\s,]+/).filter(Boolean);
    if (toks.length === 3 && toks.every((t) => /^[A-Za-z_]\w*$/.test(t))) return toks;
  }
  return parts.map((s) => s.axis);
}

/**
 * How a tool's own Euler printout is known to differ from rotkit's ranges, by preset id (the
 * presets say how a tool's angles map, not how it picks among equivalent ones).
 */
const PRINT_QUIRKS = {
  unity: 'Unity shows them in [0°, 360°)',
  eigen: 'Eigen’s eulerAngles puts its first angle in [0°, 180°]',
  'three-js': 'three.js’s setFromQuaternion sets one angle to 0 near its middle angle’s ±90°',
};

/** The tool's name without what its preset adds in parentheses: 'ROS (tf2, URDF rpy)' → 'ROS'. */
const shortName = (p) => p.name.replace(/ \(.*\)$/, '');

/**
 * rotkit's ranges for the tool's angles, in its unit: the ones its angles are shown in, which
 * the tool itself may not keep to (Unity's [0°, 360°), Eigen's first angle in [0°, 180°]).
 */
function rangesWords(p) {
  const deg = p.angleUnit === 'degrees';
  const middle = isProper(p.eulerSequence) ? (deg ? '[0°, 180°]' : '[0, π]') : (deg ? '±90°' : '±π/2');
  return `first and third turns within ±${deg ? '180°' : 'π'}, the middle one within ${middle}`;
}

/** One shown angle's meaning: "+ turn about y" / "− turn about x" (the sequence's turn). */
function partWords(part) {
  return `${part.sign < 0 ? 'minus the' : 'the'} turn about ${part.axis.toLowerCase()}`;
}

/**
 * Wire the Tool card.
 * ctx: { rk, settings() → {prec}, current() → Rotation, set(rotation, notice), copy(text, what) }
 * Returns { update() }, called whenever the current rotation or the page's settings change.
 */
export function createTool(ctx) {
  const { rk } = ctx;
  const $ = (id) => document.getElementById(id);
  const list = rk.presets();
  const select = $('tool-select');
  for (const p of list) {
    const o = document.createElement('option');
    o.value = p.id;
    o.textContent = p.name;
    select.append(o);
  }
  select.value = list.some((p) => p.id === 'unity') ? 'unity' : list[0].id;
  const ANGLES = ['tool-a1', 'tool-a2', 'tool-a3'];
  const QUAT = ['tool-q1', 'tool-q2', 'tool-q3', 'tool-q4'];

  const tool = () => rk.preset(select.value);
  /** The card's fields, each with the exact value behind the rounded text it shows. */
  const fields = exactFields();
  const unitOf = (p) => (p.angleUnit === 'degrees' ? '°' : ' rad');

  function setNotices(list2) {
    const box = $('tool-notice');
    box.replaceChildren();
    for (const n of list2) {
      const el = document.createElement('p');
      el.className = 'notice ' + n.kind;
      if (n.id) el.id = n.id;
      const b = document.createElement('strong');
      b.textContent = n.title + ' ';
      el.append(b, document.createTextNode(n.text));
      box.append(el);
    }
  }

  function mark(id, message) {
    const input = $(id);
    input.setAttribute('aria-invalid', 'true');
    input.setAttribute('aria-describedby', id + '-error');
    $(id + '-error').textContent = message;
  }
  function unmark(id) {
    const input = $(id);
    input.removeAttribute('aria-invalid');
    input.removeAttribute('aria-describedby');
    $(id + '-error').textContent = '';
  }
  function read(ids) {
    const v = [];
    let ok = true;
    for (const id of ids) {
      const r = fields.read($(id));
      if (r.ok) { unmark(id); v.push(r.value); } else { mark(id, r.message); ok = false; }
    }
    if (!ok) document.querySelector(ids.map((id) => `#${id}[aria-invalid="true"]`).join(','))?.focus();
    return ok ? v : null;
  }

  /** The conventions in words, for tool `p`. */
  function renderFacts(p) {
    const dl = $('tool-facts');
    dl.replaceChildren();
    const row = (term, ...content) => {
      const dt = document.createElement('dt');
      dt.textContent = term;
      const dd = document.createElement('dd');
      dd.append(...content);
      dl.append(dt, dd);
    };
    const right = p.handedness === 'right';
    row('Handedness', right
      ? 'right-handed (a positive angle turns counter-clockwise seen from the tip of its axis: the right-hand rule)'
      : 'left-handed (a positive angle turns clockwise seen from the tip of its axis: the left-hand rule)');
    if (p.world) {
      row('Axes', `${worldWords(p.world)} (frame ${p.world}); up is ${axisTowards(p.world, 'U') || 'none of them'}, forward ${axisTowards(p.world, 'F') || 'none of them'}`);
    } else {
      row('Axes', 'no world frame in its preset: the axes are whatever the model or the program says');
    }
    row('Quaternion', p.quaternionOrder
      ? `${[...p.quaternionOrder].join(', ')} (${p.quaternionOrder === 'wxyz' ? 'scalar first' : 'scalar last'}), Hamilton, the same numbers as rotkit's`
      : 'none: this tool has no quaternion');
    if (p.eulerCall) {
      const code = document.createElement('code');
      code.textContent = p.eulerCall;
      row('Euler call', code);
      const seq = p.eulerSequence;
      row('Sequence', `${isIntrinsic(p.eulerSequence) ? 'intrinsic' : 'extrinsic'} ${seq}${isProper(seq) ? ' (proper Euler)' : ''}: ${seqDescription(seq)}`);
      const names = angleNames(p);
      const parts = shownParts(p.shownOrder);
      row('Shown order', `${names.join(', ')}: ${parts.map((s, i) => `${names[i]} is ${partWords(s)}`).join('; ')} (rotkit: ${p.shownOrder})`);
      row('Units', p.angleUnit);
    } else {
      // Of the presets without Euler angles, a format with a world frame (glTF) stores none; a
      // library without one (SciPy) takes the sequence in each call, with no default.
      row('Euler angles', p.world
        ? 'none: it stores rotations as quaternions (and matrices), not as Euler angles'
        : 'none fixed: its calls take the sequence as an argument, so there is no one convention to show here; choose the call’s sequence in the Euler panel above');
    }
    if (/^https:\/\//.test(p.source)) {
      const a = document.createElement('a');
      a.href = p.source;
      a.rel = 'noreferrer';
      a.textContent = p.source.replace(/^https:\/\//, '');
      row('Source', a);
    } else {
      row('Source', p.source);
    }
  }

  /** What the printout's numbers keep to, for tool `p`, and how the tool itself may print the same rotation. */
  function printNote(p) {
    const here = [p.eulerCall && `the angles are in rotkit’s ranges (${rangesWords(p)})`, p.quaternionOrder && 'the quaternion has w ≥ 0'].filter(Boolean);
    const quirk = PRINT_QUIRKS[p.id];
    const there = [
      p.eulerCall && `the angles by whole turns or as the other set of angles${quirk ? ` (${quirk})` : ''}`,
      p.quaternionOrder && 'the quaternion as −q',
    ].filter(Boolean);
    return `Here ${here.join(' and ')}: ${shortName(p)} itself may print the same rotation otherwise, ${there.join(', and ')}.`;
  }

  /** Field labels, visibility and placeholders for tool `p`. */
  function renderFields(p) {
    const hasEuler = p.eulerCall !== null;
    $('tool-euler-form').hidden = !hasEuler;
    if (hasEuler) {
      const names = angleNames(p);
      const parts = shownParts(p.shownOrder);
      ANGLES.forEach((id, i) => {
        const lab = $(id + '-label');
        lab.replaceChildren();
        const name = document.createElement('span');
        name.textContent = names[i];
        const ax = document.createElement('span');
        ax.className = 'tool-axis axis-letter c' + parts[i].axis.toLowerCase();
        ax.textContent = (parts[i].sign < 0 ? MINUS : '') + parts[i].axis;
        ax.setAttribute('aria-label', `, ${partWords(parts[i])}`);
        const u = document.createElement('span');
        u.className = 'tool-unit';
        u.textContent = p.angleUnit === 'degrees' ? '(°)' : '(rad)';
        // The axis only where the name does not already say it ('Pitch −Y', not 'x X').
        if (names[i].toUpperCase() === parts[i].axis && parts[i].sign > 0) lab.append(name, ' ', u);
        else lab.append(name, ' ', ax, ' ', u);
      });
      $('tool-euler-title').textContent = `Euler angles as ${shortName(p)} shows them`;
    }
    $('tool-print-note').textContent = printNote(p);
    const hasQuat = p.quaternionOrder !== null;
    $('tool-quat-form').hidden = !hasQuat;
    if (hasQuat) {
      [...p.quaternionOrder].forEach((c, i) => { $(QUAT[i] + '-label').textContent = c; });
      $('tool-quat-title').textContent = `Quaternion in its order (${[...p.quaternionOrder].join(', ')})`;
    }
  }

  /** The tool's numbers for the current rotation, into the fields and the printout. */
  function renderValues(p) {
    const s = ctx.settings();
    const r = ctx.current();
    const lines = [];
    const name = shortName(p);
    if (p.eulerCall) {
      const e = rk.toShownAngles(p.id, r);
      ANGLES.forEach((id, i) => { fields.show($(id), e.angles[i], s.prec); unmark(id); });
      const names = angleNames(p);
      lines.push(`${name} angles (${names.join(', ')}) = ${e.angles.map((a) => fmt(a, s.prec) + unitOf(p)).join(', ')}${e.gimbalLock ? '  (gimbal lock: the third angle of the sequence set to 0)' : ''}`);
      $('tool-gimbal').hidden = !e.gimbalLock;
      $('tool-gimbal').textContent = e.gimbalLock
        ? `Gimbal lock: ${p.eulerSequence}'s middle turn makes its first and third axes line up, so only their combination is determined; the third turn of the sequence was set to 0.`
        : '';
    } else {
      $('tool-gimbal').hidden = true;
    }
    if (p.quaternionOrder) {
      const q = rk.writeQuaternion(p.id, r);
      QUAT.forEach((id, i) => { fields.show($(id), q[i], s.prec); unmark(id); });
      lines.push(`${name} quaternion (${[...p.quaternionOrder].join(', ')}) = ${q.map((v) => fmt(v, s.prec)).join(', ')}`);
    }
    $('tool-printout').textContent = lines.join('\n');
  }

  /** Re-render the tool's numbers for the current rotation (and drop the last Apply's notices). */
  function update() {
    setNotices([]);
    renderValues(tool());
  }

  function switchTool() {
    const p = tool();
    renderFacts(p);
    renderFields(p);
    update();
  }

  /**
   * The library's refusal of the numbers in `ids` (`what` they are, in words), its parameter's
   * name replaced by those words; the fields marked by it and the first focused.
   */
  function reject(ids, what, e) {
    const text = errText(e);
    const prefix = `${e?.param}: `;
    setNotices([{ kind: 'error', title: 'Rejected.', text: `${(text.startsWith(prefix) ? `${what} ${text.slice(prefix.length)}` : text).replace(/\.?$/, '.')} Nothing was changed.`, id: 'tool-problem' }]);
    for (const id of ids) {
      $(id).setAttribute('aria-invalid', 'true');
      $(id).setAttribute('aria-describedby', 'tool-problem');
    }
    $(ids[0]).focus();
  }

  function applyAngles() {
    const p = tool();
    const v = read(ANGLES);
    if (!v) return;
    let r;
    try {
      r = rk.fromShownAngles(p.id, v);
    } catch (e) {
      reject(ANGLES, 'The angles', e);
      return;
    }
    const names = angleNames(p);
    // Read from the fields as typed, before they show the rotation.
    const notes = [unitWarning(fields.typedTexts(ANGLES.map($)), p.angleUnit === 'degrees', shortName(p))].filter(Boolean);
    const back = rk.toShownAngles(p.id, r);
    const tol = p.angleUnit === 'degrees' ? 1e-9 : 1e-11;
    if (!back.gimbalLock && back.angles.some((a, i) => Math.abs(a - v[i]) > tol)) {
      notes.push({ kind: 'info', title: 'Re-expressed.', text: `The same rotation is shown with rotkit's ranges for ${p.eulerSequence} (${rangesWords(p)}), which ${shortName(p)} reads as the same rotation.` });
    }
    ctx.set(r, `the ${names.join(', ')} angles typed in the Tool card (${p.name})`);
    setNotices(notes);
  }

  function applyQuat() {
    const p = tool();
    const v = read(QUAT);
    if (!v) return;
    const n = norm(v);
    let r;
    try {
      r = rk.readQuaternion(p.id, v);
    } catch (e) {
      reject(QUAT, 'The quaternion', e);
      return;
    }
    const notes = [];
    if (Math.abs(n - 1) > 1e-12) notes.push({ kind: 'info', title: 'Normalized.', text: `The quaternion you entered has norm ${proseNorm(v)}, not 1, so it was divided by its norm.` });
    ctx.set(r, `the quaternion typed in the Tool card (${p.name}, ${[...p.quaternionOrder].join(', ')})`);
    setNotices(notes);
  }

  const guard = (fn) => (ev) => {
    ev.preventDefault();
    try { fn(); } catch (e) { setNotices([{ kind: 'error', title: 'Unexpected error.', text: errText(e) }]); }
  };
  $('tool-euler-form').addEventListener('submit', guard(applyAngles));
  $('tool-quat-form').addEventListener('submit', guard(applyQuat));
  select.addEventListener('change', () => { try { switchTool(); } catch (e) { setNotices([{ kind: 'error', title: 'Unexpected error.', text: errText(e) }]); } });
  for (const id of [...ANGLES, ...QUAT]) {
    $(id).addEventListener('input', () => { if (parseNumber($(id).value).ok) unmark(id); });
  }
  $('tool-copy-angles').addEventListener('click', () => {
    const p = tool();
    const e = rk.toShownAngles(p.id, ctx.current());
    ctx.copy('[' + e.angles.map(full).join(', ') + ']', `the angles as ${p.name} shows them`);
  });
  $('tool-copy-quat').addEventListener('click', () => {
    const p = tool();
    const q = rk.writeQuaternion(p.id, ctx.current());
    ctx.copy('[' + q.map(full).join(', ') + ']', `the quaternion in ${p.name}'s order`);
  });
  $('tool-copy-print').addEventListener('click', () => ctx.copy($('tool-printout').textContent, `the rotation as ${tool().name} prints it`));
  switchTool();
  return { update };
}

function errText(e) {
  return e && typeof e.message === 'string' ? e.message : String(e);
}
