// The "Frames" card: the current rotation, and a vector, written in another coordinate frame's
// axes (rotkit/toolkit's changeFrame and changeFrameVector). A frame is a text ('FLU', 'RUF',
// '+X-Z+Y') or a tool with a world frame ('unity', 'ros'); every text goes to the library, and
// its message is what the page shows when it is not a frame. What a frame's axes are, and whether
// two frames differ in handedness, are read back from the library too (the images of the unit
// vectors), never parsed here. User text reaches the DOM only through textContent / value.

import { parseNumber, splitLine, fmt, full } from './numparse.js';

const WORDS = { F: 'forward', B: 'back', L: 'left', R: 'right', U: 'up', D: 'down' };
/** The same directions said by compass, for a frame written in compass letters (the library's N = F, E = R). */
const COMPASS = { F: 'north', B: 'south', L: 'west', R: 'east', U: 'up', D: 'down' };
/** A frame written in compass letters ('NED', 'ENU'): a world's axes. */
const isCompass = (text) => /^[NSEWUD]{3}$/i.test(text) && /[NSEW]/i.test(text);
/** The direction letter of a reference axis (F = +X, L = +Y, U = +Z) with its sign. */
const LETTER = [['F', 'B'], ['L', 'R'], ['U', 'D']];
const COMMON = [['FLU', 'x forward, y left, z up (ROS body)'], ['RUF', 'x right, y up, z forward (Unity)'], ['ENU', 'east, north, up'], ['NED', 'north, east, down'], ['RDF', 'x right, y down, z forward (OpenCV camera)'], ['LUF', 'x left, y up, z forward (glTF, three.js)'], ['FRU', 'x forward, y right, z up (Unreal)'], ['+X-Z+Y', 'signed axes of a reference']];

/**
 * Wire the Frames card.
 * ctx: { rk, settings() → {seq, units, prec, qorder}, current() → Rotation, use(rotation, what), copy(text, what) }
 * Returns { update() }, called whenever the current rotation or the page's settings change.
 */
export function createFrames(ctx) {
  const { rk } = ctx;
  const $ = (id) => document.getElementById(id);
  const tools = rk.presets().filter((p) => p.world !== null);
  const dl = $('frame-list');
  for (const [v, label] of COMMON) {
    const o = document.createElement('option');
    o.value = v;
    o.label = label;
    dl.append(o);
  }
  for (const p of tools) {
    const o = document.createElement('option');
    o.value = p.id;
    o.label = `${p.name}: ${p.world}`;
    dl.append(o);
  }
  let result = null; // the rotation in the to-frame, or null

  /**
   * Frame text `text` of field `side` ('from' | 'to'): {ok, axes: ['F', 'L', 'U'], right} or
   * {ok: false, message}. The axes are the frame's x, y and z as direction letters.
   */
  function readFrame(text, side) {
    try {
      // from: the frame's unit vectors in FLU coordinates; to: FLU's unit vectors in the frame
      // (so that a message names the field's own parameter, 'from' or 'to').
      const axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map((e) => (side === 'from' ? rk.changeFrameVector(e, text, 'FLU') : rk.changeFrameVector(e, 'FLU', text)));
      // For `from`, axes[i] is where the frame's axis i points (in FLU); for `to` the map is the
      // inverse, a signed permutation, whose transpose it is: the frame's axis i is row i.
      const dirs = [0, 1, 2].map((i) => {
        const col = side === 'from' ? axes[i] : axes.map((v) => v[i]);
        const k = col.findIndex((c) => c !== 0);
        return LETTER[k][col[k] > 0 ? 0 : 1];
      });
      const m = axes; // the same handedness as FLU (right) exactly when det > 0
      const det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      return { ok: true, dirs, right: det > 0 };
    } catch (e) {
      return { ok: false, message: errText(e) };
    }
  }

  function describe(text, f) {
    const tool = tools.find((p) => p.id === text);
    const words = isCompass(text) ? COMPASS : WORDS;
    const axes = f.dirs.map((d, i) => `${'xyz'[i]} ${words[d]}`).join(', ');
    return `${tool ? `${tool.name}'s world, ${tool.world}: ` : ''}${axes}; ${f.right ? 'right' : 'left'}-handed.`;
  }

  function mark(id, message) {
    const input = $(id);
    input.setAttribute('aria-invalid', 'true');
    input.setAttribute('aria-describedby', id + '-error');
    $(id + '-error').textContent = message;
  }
  function unmark(id, describedBy) {
    const input = $(id);
    input.removeAttribute('aria-invalid');
    if (describedBy) input.setAttribute('aria-describedby', describedBy);
    else input.removeAttribute('aria-describedby');
    $(id + '-error').textContent = '';
  }

  function readVector() {
    const text = $('frame-vec').value;
    const toks = splitLine(text.replace(/\n/g, ' '));
    if (toks.length === 0) return { ok: false, message: 'Empty: enter 3 numbers, x, y, z.' };
    const parsed = toks.map((t) => parseNumber(t));
    const bad = parsed.find((p) => !p.ok);
    if (bad) return { ok: false, message: bad.message };
    if (parsed.length !== 3) return { ok: false, message: `Expected 3 numbers (x, y, z), found ${parsed.length}.` };
    return { ok: true, v: parsed.map((p) => p.value) };
  }

  function update() {
    const s = ctx.settings();
    const deg = s.units === 'deg';
    const u = deg ? '°' : ' rad';
    const f = (v) => fmt(v, s.prec);
    const list3 = (a, unit = '') => Array.from(a, (v) => f(v) + unit).join(', ');
    const fromText = $('frame-from').value, toText = $('frame-to').value;
    const from = readFrame(fromText, 'from');
    const to = readFrame(toText, 'to');
    for (const [id, fr, text] of [['frame-from', from, fromText], ['frame-to', to, toText]]) {
      if (fr.ok) { unmark(id, `${id}-desc frames-hint`); $(id + '-desc').textContent = describe(text, fr); }
      else { mark(id, fr.message); $(id + '-desc').textContent = ''; }
    }
    if (result) { result.free(); result = null; }
    const out = $('frames-out');
    const hand = $('frames-hand');
    const vecOut = $('frame-vec-out');
    const vec = readVector();
    if (vec.ok) unmark('frame-vec'); else mark('frame-vec', vec.message);
    if (!from.ok || !to.ok) {
      const bad = [!from.ok && 'from', !to.ok && 'to'].filter(Boolean);
      out.dataset.state = 'error';
      delete out.dataset.wxyz;
      $('frames-status').textContent = `Not converted: the ${bad.join(' and the ')} frame ${bad.length > 1 ? 'are' : 'is'} not a frame (see above).`;
      for (const id of ['frames-quat', 'frames-euler', 'frames-matrix', 'frames-axis']) $(id).textContent = '—';
      vecOut.textContent = '—';
      hand.hidden = true;
      $('frames-world').hidden = true;
      $('frames-use').disabled = true;
      $('frames-copy').disabled = true;
      return;
    }
    $('frames-status').textContent = '';
    result = rk.changeFrame(ctx.current(), fromText, toText);
    out.dataset.state = 'ok';
    const q = result.toQuaternion();
    const wxyz = [q[3], q[0], q[1], q[2]];
    out.dataset.wxyz = wxyz.map(full).join(',');
    $('frames-quat').textContent = s.qorder === 'xyzw' ? `x, y, z, w = ${list3(q)}` : `w, x, y, z = ${list3(wxyz)}`;
    const e = result.toEuler(s.seq, { degrees: deg });
    $('frames-euler').textContent = `${s.seq} ${list3(e.angles, u)}${e.gimbalLock ? ' (gimbal lock: third angle set to 0)' : ''}`;
    const m = result.toMatrix();
    $('frames-matrix').textContent = [0, 3, 6].map((i) => '[' + list3(m.slice(i, i + 3)) + ']').join('\n');
    const a = result.toAxisAngle({ degrees: deg });
    $('frames-axis').textContent = a.angle === 0 ? 'identity (angle 0, any axis)' : `axis ${list3(a.axis)}, angle ${f(a.angle)}${u}`;
    if (vec.ok) {
      const w = rk.changeFrameVector(vec.v, fromText, toText);
      vecOut.dataset.full = w.map(full).join(',');
      vecOut.textContent = `(${list3(w)}) in ${toText}`;
    } else {
      delete vecOut.dataset.full;
      vecOut.textContent = '—';
    }
    hand.hidden = false;
    // A tool by its name ('Unity', not 'unity').
    const named = (text) => tools.find((p) => p.id === text)?.name ?? text;
    if (from.right !== to.right) {
      hand.className = 'notice warn frames-hand';
      hand.textContent = `${named(fromText)} is ${from.right ? 'right' : 'left'}-handed and ${named(toText)} is ${to.right ? 'right' : 'left'}-handed: the change of axes is a mirror, so the rotation's sense flips. ` +
        'The same physical turn has the opposite sign about the carried-over axis (axis′ = −P axis, same angle): a counter-clockwise turn in one has the numbers of a clockwise one in the other.';
    } else {
      hand.className = 'notice info frames-hand';
      hand.textContent = `Both frames are ${from.right ? 'right' : 'left'}-handed: the axis is carried over (axis′ = P axis) and the angle and its sense stay.`;
    }
    // changeFrame writes the body's axes in the new frame too: from NED to ENU an aircraft's
    // body comes out RFU, a quarter turn from the FLU body of ROS's REP 103 (and mavros).
    const compass = fromText.toUpperCase() === toText.toUpperCase() ? [] : [fromText, toText].filter(isCompass);
    $('frames-world').hidden = compass.length === 0;
    $('frames-world').textContent = compass.length === 0 ? '' : `${compass.join(' and ')} ${compass.length > 1 ? 'are' : 'is a'} compass frame${compass.length > 1 ? 's' : ''}, but Frames changes a body's axes with the world's (a body at rest faces north: N is F, E is R), so ` +
      'this is not how ROS (REP 103) and mavros write an aircraft’s attitude, with the world in ENU and the body in FLU (x forward, y left, z up). ' +
      'For that, change from aerospace to ros, then turn 90° about up: Rz(+90°) · changeFrame(q, \'aerospace\', \'ros\') (rotkit’s README, “Tools’ conventions and coordinate frames”).';
    $('frames-use').disabled = false;
    $('frames-copy').disabled = false;
  }

  const safe = () => {
    try { update(); } catch (e) { $('frames-status').textContent = `Unexpected error: ${errText(e)}`; }
  };
  for (const id of ['frame-from', 'frame-to', 'frame-vec']) $(id).addEventListener('input', safe);
  $('frames-swap').addEventListener('click', () => {
    const a = $('frame-from').value;
    $('frame-from').value = $('frame-to').value;
    $('frame-to').value = a;
    safe();
  });
  $('frames-use').addEventListener('click', () => {
    if (!result) return;
    const r = rk.Rotation.fromQuaternion(result.toQuaternion());
    ctx.use(r, `the rotation changed from ${$('frame-from').value} to ${$('frame-to').value} in Frames`);
  });
  $('frames-copy').addEventListener('click', () => {
    if (!result) return;
    const q = result.toQuaternion();
    const s = ctx.settings();
    const arr = s.qorder === 'xyzw' ? Array.from(q) : [q[3], q[0], q[1], q[2]];
    ctx.copy('[' + arr.map(full).join(', ') + ']', `the quaternion in ${$('frame-to').value} as [${[...s.qorder].join(', ')}]`);
  });
  safe();
  return { update: safe };
}

function errText(e) {
  return e && typeof e.message === 'string' ? e.message : String(e);
}
