// Batch conversion of CSV text: one rotation per line. Pure logic; the page wires the UI.

import { parseNumber, splitLine, full, prose, proseBeyond, decimalCommaHint, norm } from './numparse.js';

export const REPS = [
  { value: 'quat-wxyz', label: 'Quaternion w, x, y, z', n: 4 },
  { value: 'quat-xyzw', label: 'Quaternion x, y, z, w', n: 4 },
  { value: 'euler', label: 'Euler angles (3)', n: 3 },
  { value: 'matrix', label: 'Matrix, 9 numbers row-major', n: 9 },
  { value: 'axisangle', label: 'Axis-angle x, y, z, angle', n: 4 },
  { value: 'rotvec', label: 'Rotation vector x, y, z', n: 3 },
];

export function columns(rep, seq, units) {
  const u = units === 'rad' ? 'rad' : 'deg';
  switch (rep) {
    case 'quat-wxyz': return ['w', 'x', 'y', 'z'];
    case 'quat-xyzw': return ['x', 'y', 'z', 'w'];
    case 'euler': return [...seq].map((a, i) => `angle${i + 1}_${a}_${u}`).concat(['gimbal_lock']);
    case 'matrix': return ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'];
    case 'axisangle': return ['axis_x', 'axis_y', 'axis_z', `angle_${u}`];
    case 'rotvec': return [`x_${u}`, `y_${u}`, `z_${u}`];
    default: throw new Error('unknown representation ' + rep);
  }
}

/**
 * What keeps matrix `v` from being a rotation, by `analyzeMatrix`: 'reflection' (det < 0),
 * 'singular' (det = 0; the distance is NaN exactly there, the sign decided on the scaled matrix,
 * so a positive determinant that underflows, as 1e-300·I's, is none), 'far' (‖MᵀM − I‖ over the
 * report's tolerance, the library's line, 0.01), 'huge' (a figure of the report overflows f64: entries around 1e103
 * and beyond), or null; with the analysis where there is one. The matrix panel and the batch
 * judge matrices by it.
 */
export function matrixProblem(rk, v) {
  let analysis;
  try {
    analysis = rk.analyzeMatrix(v);
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    // Entries so large that the report overflows. Whether the nearest rotation can still be
    // had, the core says: it refuses a determinant ≤ 0 (a reflection or a singular matrix,
    // which no force can make a rotation) and entries too far apart for the computation.
    let nearest;
    try {
      nearest = rk.Rotation.fromMatrix(v, { orthonormalize: true });
    } catch (f) {
      if (f?.kind === 'notRotationDeterminant') return { problem: 'notPositive', analysis: null };
      if (f?.kind === 'overflow') return { problem: 'incomputable', analysis: null };
      throw f;
    }
    nearest.free();
    return { problem: 'huge', analysis: null };
  }
  const problem = analysis.determinant < 0 ? 'reflection'
    : Number.isNaN(analysis.distance) ? 'singular'
      : analysis.orthonormalityError > analysis.tolerance ? 'far' : null;
  return { problem, analysis };
}

/** Build a Rotation from numbers; throws Error with a readable message. */
export function fromNumbers(rk, rep, v, seq, degrees, notes) {
  const { Rotation } = rk;
  switch (rep) {
    case 'quat-wxyz':
    case 'quat-xyzw': {
      const q = rep === 'quat-wxyz' ? [v[1], v[2], v[3], v[0]] : v;
      const n = norm(q);
      if (n === 0) throw new Error('the quaternion is zero, which is not a rotation');
      if (Math.abs(n - 1) > 1e-12) notes.normalized++;
      return Rotation.fromQuaternion(q);
    }
    case 'euler': return Rotation.fromEuler(seq, v, { degrees });
    case 'matrix': {
      const { problem, analysis: a } = matrixProblem(rk, v);
      switch (problem) {
        case 'reflection': throw new Error(`determinant ${prose(a.determinant, 4)} < 0: a reflection, not a rotation`);
        case 'notPositive': throw new Error('determinant not positive (a reflection or a singular matrix; its entries are too large to report more): not a rotation');
        case 'incomputable': throw new Error('entries too far apart for the nearest rotation to be computed in double precision');
        case 'singular': throw new Error('determinant 0: a singular matrix, not a rotation');
        case 'far': throw new Error(`too far from a rotation (‖MᵀM − I‖ = ${proseBeyond(a.orthonormalityError, a.tolerance, 3)} > ${prose(a.tolerance, 3)})`);
        case 'huge': throw new Error('too far from a rotation (its distance does not fit in double precision)');
        default: break;
      }
      if (a.distance > 1e-12) { notes.orthonormalized++; notes.maxDistance = Math.max(notes.maxDistance, a.distance); }
      return Rotation.fromMatrix(v);
    }
    case 'axisangle': {
      const axis = v.slice(0, 3);
      // The library takes a zero axis where the angle turns by nothing (0, or whole turns in degrees).
      try {
        return Rotation.fromAxisAngle(axis, v[3], { degrees });
      } catch (e) {
        if (norm(axis) === 0) throw new Error('zero axis with this angle: the axis has no direction');
        throw e;
      }
    }
    case 'rotvec': return Rotation.fromRotationVector(v, { degrees });
    default: throw new Error('unknown representation ' + rep);
  }
}

function toNumbers(r, rep, seq, degrees) {
  switch (rep) {
    case 'quat-wxyz': return Array.from(r.toQuaternion({ scalarFirst: true }));
    case 'quat-xyzw': return Array.from(r.toQuaternion());
    case 'euler': { const e = r.toEuler(seq, { degrees }); return [...e.angles, e.gimbalLock]; }
    case 'matrix': return Array.from(r.toMatrix());
    case 'axisangle': { const a = r.toAxisAngle({ degrees }); return [...a.axis, a.angle]; }
    case 'rotvec': return Array.from(r.toRotationVector({ degrees }));
    default: throw new Error('unknown representation ' + rep);
  }
}

/** Lines between two progress reports. */
const PROGRESS_EVERY = 5000;

/**
 * Convert CSV text.
 * opts: { from, fromSeq, fromUnits, to, toSeq, toUnits, header, lineNumbers }
 * onProgress(done, total), if given, is called every few thousand lines (the
 * page's worker posts it to the progress bar).
 * returns { header: string[], rows: (string[])[], errors: {line, message}[], notes, total }
 */
export function convertBatch(rk, text, opts, onProgress) {
  const lines = String(text).split(/\r\n|\n|\r/);
  const rep = REPS.find((r) => r.value === opts.from);
  const outCols = columns(opts.to, opts.toSeq, opts.toUnits);
  const header = (opts.lineNumbers ? ['line'] : []).concat(outCols);
  const rows = [];
  const errors = [];
  const notes = { normalized: 0, orthonormalized: 0, maxDistance: 0, headerSkipped: false, blank: 0 };
  let total = 0;
  lines.forEach((line, i) => {
    const lineNo = i + 1;
    if (onProgress && i % PROGRESS_EVERY === 0) onProgress(i, lines.length);
    if (line.trim() === '' || /^\s*#/.test(line)) { notes.blank++; return; }
    if (opts.header && !notes.headerSkipped) { notes.headerSkipped = true; return; }
    total++;
    const toks = splitLine(line);
    if (toks.length !== rep.n) {
      // Counted as items: say so where some are words, not numbers (`bad line` is not 2
      // numbers), unless the decimal-comma hint says more.
      const hint = decimalCommaHint(line, toks.length < rep.n);
      const word = hint ? undefined : toks.find((t) => !parseNumber(t).ok);
      const what = word === undefined ? '' : word.trim() === '' ? ' (some of them empty)'
        : ` (not all numbers: “${word.length > 24 ? `${word.slice(0, 23)}…` : word}”)`;
      errors.push({ line: lineNo, message: `expected ${rep.n} numbers, found ${toks.length}${what}.${hint}` });
      return;
    }
    const vals = [];
    for (let c = 0; c < toks.length; c++) {
      const p = parseNumber(toks[c]);
      if (!p.ok) {
        const header = errors.length === 0 && rows.length === 0 && !opts.header && toks.every((t) => /[a-z_]/i.test(t) && !parseNumber(t).ok);
        errors.push({ line: lineNo, message: header ? 'this looks like a header: tick “First line is a header”' : `column ${c + 1}: ${p.message}` });
        return;
      }
      vals.push(p.value);
    }
    let r = null;
    try {
      r = fromNumbers(rk, opts.from, vals, opts.fromSeq, opts.fromUnits === 'deg', notes);
      const out = toNumbers(r, opts.to, opts.toSeq, opts.toUnits === 'deg');
      const cells = out.map((x) => (typeof x === 'boolean' ? String(x) : full(x)));
      rows.push(opts.lineNumbers ? [String(lineNo), ...cells] : cells);
    } catch (e) {
      errors.push({ line: lineNo, message: e && e.message ? e.message : String(e) });
    } finally {
      r?.free();
    }
  });
  return { header, rows, errors, notes, total };
}

/** Rows joined into one string at a time: the whole CSV as one string passed V8's longest (a 600 MB result). */
const CSV_CHUNK_ROWS = 10000;

/** The CSV of `header` and `rows`, as a Blob made of chunks (never one string). */
export function toCsv(header, rows) {
  const chunks = [`${header.join(',')}\n`];
  for (let i = 0; i < rows.length; i += CSV_CHUNK_ROWS) chunks.push(`${rows.slice(i, i + CSV_CHUNK_ROWS).map((r) => r.join(',')).join('\n')}\n`);
  return new Blob(chunks, { type: 'text/csv' });
}

/** Rows and errors the page shows of a batch; the rest is in the CSV text and the counts. */
export const PREVIEW_ROWS = 10;
export const LISTED_ERRORS = 200;

/**
 * What the page needs of convertBatch's result: the CSV (a Blob), the counts, and only the rows and
 * errors it shows. A worker posts this, not a million rows (their copy stalled the page 4.6 s).
 */
export function shownBatch(result) {
  return {
    header: result.header,
    total: result.total,
    notes: result.notes,
    converted: result.rows.length,
    rows: result.rows.slice(0, PREVIEW_ROWS),
    errorCount: result.errors.length,
    errors: result.errors.slice(0, LISTED_ERRORS),
    csv: result.rows.length ? toCsv(result.header, result.rows) : null,
  };
}
