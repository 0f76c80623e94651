// Parsing typed numbers strictly (the page must say in words what is wrong) and formatting them.

/** A decimal number as the pages read it (`-1.5e-3`, `.5`, `5.`, `+3`): the one grammar they share. */
export const DECIMAL = String.raw`[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?`;
const DEC = new RegExp(`^${DECIMAL}$`);
/** The longest text a number field takes: anything longer gets a clear message, not a slow parse. */
export const MAX_NUMBER_LENGTH = 100;

/**
 * A multiple of pi: `[sign] [coefficient] [*] pi|π [/ denominator]`, spaces
 * allowed between the parts. Scanned by hand, left to right, so the time is
 * linear in the length whatever the text (a regular expression with
 * optional spaces around optional parts backtracks super-linearly).
 * @returns {{ sign: number, coef: number, den: number } | null}
 */
function piMultiple(s) {
  let i = 0;
  const spaces = () => { while (i < s.length && /\s/.test(s[i])) i++; };
  const decimal = () => {
    const start = i;
    while (i < s.length && s[i] >= '0' && s[i] <= '9') i++;
    const whole = i > start;
    if (s[i] === '.') {
      i++;
      const f = i;
      while (i < s.length && s[i] >= '0' && s[i] <= '9') i++;
      if (!whole && i === f) { i = start; return undefined; }
    } else if (!whole) return undefined;
    return Number(s.slice(start, i));
  };
  let sign = 1;
  if (s[i] === '+' || s[i] === '-') { sign = s[i] === '-' ? -1 : 1; i++; }
  spaces();
  const coef = decimal();
  spaces();
  if (s[i] === '*') { i++; spaces(); }
  if (s.slice(i, i + 2).toLowerCase() === 'pi') i += 2;
  else if (s[i] === 'π') i += 1;
  else return null;
  spaces();
  let den = 1;
  if (s[i] === '/') {
    i++;
    spaces();
    const d = decimal();
    if (d === undefined) return null;
    den = d;
  }
  return i === s.length ? { sign, coef: coef ?? 1, den } : null;
}

/**
 * A character that is neither read nor may be dropped: an invisible (format) one, which would
 * join or split digits unseen (`4` U+200B `5`), or a digit other than 0–9 (`９０`), refused
 * rather than normalized (NFKC would also make x² x2). U+FEFF is white space, as for \s.
 */
export const STRAY = /(?!\uFEFF)\p{Cf}|(?![0-9])\p{Nd}/u;

/** The refusal of `token`, which holds the STRAY character `ch`. */
export function strayMessage(token, ch) {
  if (/\p{Nd}/u.test(ch)) return `${quote(token)} has digits other than 0–9, which are not read: type it with 0–9.`;
  const code = ch.codePointAt(0).toString(16).toUpperCase().padStart(4, '0');
  return `${quote(token.replace(/(?!\uFEFF)\p{Cf}/gu, '·'))} holds an invisible character (U+${code}, shown as ·), which is not read: delete it.`;
}

function quote(s) {
  const t = s.length > 24 ? s.slice(0, 23) + '…' : s;
  return `“${t}”`;
}

/**
 * Parse one typed number. Accepts decimals, scientific notation, a Unicode minus, and
 * multiples of pi ("pi/2", "-2π", "0.5*pi"), which are numbers (π/2 is 1.5707…, whatever the
 * units) and say so with `pi: true`, for the pages' warning where the units are degrees.
 * @returns {{ok: true, value: number, pi?: true} | {ok: false, message: string}}
 */
export function parseNumber(raw) {
  const text = String(raw ?? '');
  if (text.length > MAX_NUMBER_LENGTH) return { ok: false, message: `Too long: a number here has at most ${MAX_NUMBER_LENGTH} characters.` };
  const s = text.trim().replace(/\u2212/g, '-');
  if (s === '') return { ok: false, message: 'Empty: enter a number.' };
  if (/^[+-]?nan$/i.test(s)) return { ok: false, message: 'NaN is not a number.' };
  if (/^[+-]?(inf|infinity|∞)$/i.test(s)) return { ok: false, message: 'Must be a finite number.' };
  let v;
  if (DEC.test(s)) {
    v = Number(s);
    if (!Number.isFinite(v)) return { ok: false, message: `${quote(s)} is too large: it overflows double precision.` };
    if (v === 0 && /[1-9]/.test(s.replace(/e.*$/i, ''))) return { ok: false, message: `${quote(s)} is too small: double precision would read it as 0.` };
    return { ok: true, value: v };
  }
  const m = piMultiple(s);
  if (m) {
    if (m.den === 0) return { ok: false, message: 'Division by zero.' };
    v = m.sign * m.coef * Math.PI / m.den;
    if (!Number.isFinite(v)) return { ok: false, message: `${quote(s)} is too large.` };
    return { ok: true, value: v, pi: true };
  }
  const stray = STRAY.exec(s);
  if (stray) return { ok: false, message: strayMessage(s, stray[0]) };
  if (/^[+-]?\d+,\d+$/.test(s)) return { ok: false, message: `${quote(s)}: use a point for decimals, e.g. ${s.replace(',', '.')}.` };
  return { ok: false, message: `${quote(s)} is not a number.` };
}

/** Format for display. prec: number of decimals, or 'full' for the shortest exact round-trip form. */
export function fmt(v, prec) {
  if (!Number.isFinite(v)) return String(v);
  if (prec === 'full') return Object.is(v, -0) ? '0' : String(v);
  let s = v.toFixed(prec);
  if (/^-0(?:\.0*)?$/.test(s)) s = s.slice(1);
  return s;
}

/**
 * Number fields that show values rounded to the decimals chosen: each field's value is kept
 * beside the text it was shown as, and read back while the field still holds exactly that
 * text, so that applying an untouched field does not round the rotation to what is shown.
 * `put` writes a text that is the user's (pasted, or kept over a re-render): it is read as typed.
 */
export function exactFields() {
  const shown = new Map();
  // A field typed in holds the user's number, even where its text is again the one shown (at 0
  // decimals "0" typed over "0" for 0.4° means 0).
  globalThis.document?.addEventListener('input', (e) => shown.delete(e.target.id));
  return {
    show(input, v, prec) {
      const text = fmt(v, prec);
      input.value = text;
      shown.set(input.id, { text, value: v });
    },
    put(input, text) {
      input.value = text;
      shown.delete(input.id);
    },
    typed: (input) => shown.get(input.id)?.text !== input.value,
    /**
     * The texts of `inputs`, for the unit and π warnings, or none where no field of them was
     * typed in: an untouched panel holds the page's own numbers, which warn about nothing typed.
     */
    typedTexts(inputs) {
      return inputs.some((input) => this.typed(input)) ? inputs.map((input) => input.value) : [];
    },
    read(input) {
      const s = shown.get(input.id);
      return s && s.text === input.value ? { ok: true, value: s.value } : parseNumber(input.value);
    },
  };
}

/** Full-precision text for links, copies and code. */
export function full(v) { return Object.is(v, -0) ? '0' : String(v); }

/** A short number for prose notices: enough significant digits to be meaningful. */
export function prose(v, sig = 6) {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a < 1e-4 || a >= 1e6) return v.toExponential(Math.max(0, sig - 1)).replace(/\.?0+e/, 'e');
  return String(Number(v.toPrecision(sig)));
}

/**
 * `v` as `prose` shows it to `sig` digits, or with as many more as tell it apart from `bound`
 * where those would show the two alike (0.0100001 against the tolerance 0.01 is not "0.01").
 */
export function proseBeyond(v, bound, sig = 4) {
  let p = sig;
  while (p < 17 && v !== bound && prose(v, p) === prose(bound, p)) p++;
  return prose(v, p);
}

/**
 * The hint for a count of numbers that decimal commas may have thrown off (`0,7071` read as
 * two numbers), to add to its message: '' when `text` has no digit, comma, digit in it, or
 * when `fewer` numbers were found than expected in a text separated by commas alone
 * (`1,0,0` for 4): there decimal commas would have made more numbers, not fewer.
 */
export function decimalCommaHint(text, fewer = false) {
  if (!/\d,\d/.test(text) || (fewer && !/[;\t]|\S\s+\S/.test(text.trim()))) return '';
  return ' If your numbers have decimal commas (0,7071), write points (0.7071).';
}

/**
 * Which other unit `angles` look like: 'radians' where they are taken as degrees but every one
 * is within ±2π and not all are whole numbers (and not all 0), 'degrees' where they are taken
 * as radians but one is beyond ±2π, else null. unitWarning and Compose warn with it.
 */
export function otherUnitLook(angles, degrees) {
  const TAU = 2 * Math.PI;
  if (degrees && angles.some((x) => x !== 0) && angles.every((x) => Math.abs(x) <= TAU) && angles.some((x) => !Number.isInteger(x))) return 'radians';
  if (!degrees && angles.some((x) => Math.abs(x) > TAU)) return 'degrees';
  return null;
}

/**
 * A warning when one of the angles typed as `typed` (the fields' texts, each a number) and read
 * in degrees is a multiple of π: π is the number 3.14159… there, so `pi/4` is 0.785°, which
 * someone typing it rarely means. `tool` names whose unit it is when that is fixed (the Tool
 * card's tool); else it is the page's Units setting, which the warning says to switch.
 */
export function piWarning(typed, degrees, tool = null) {
  if (!degrees) return null;
  for (const raw of typed) {
    const t = raw.trim();
    const p = parseNumber(t);
    if (!p.pi) continue;
    const meant = prose(p.value * 180 / Math.PI, 6);
    const because = tool ? `${tool} takes degrees` : 'the units are Degrees';
    const fix = tool ? `type ${meant}` : `switch Units to Radians, or type ${meant}`;
    return { kind: 'warn', title: 'π in degrees?', text: `“${t}” is the number ${prose(p.value, 6)}, read as ${prose(p.value, 6)}° because ${because}. For ${t} radians (${meant}°), ${fix}.` };
  }
  return null;
}

/**
 * A warning when the angles typed as `typed` look like the other unit (otherUnitLook), or when
 * one read in degrees is a multiple of π (piWarning); null when they look right. `tool` as for
 * piWarning. The Euler panel and the Tool card warn with it.
 */
export function unitWarning(typed, degrees, tool = null) {
  const pi = piWarning(typed, degrees, tool);
  if (pi) return pi;
  switch (otherUnitLook(typed.map((t) => parseNumber(t).value), degrees)) {
    case 'radians': return {
      kind: 'warn', title: 'Radians?',
      text: `Every angle is within ±2π and not all are whole numbers: these look like radians${tool ? `, but ${tool} takes degrees. For radians, type their values in degrees (× 180/π).` : '. Units are set to Degrees; switch them if the angles are radians.'}`,
    };
    case 'degrees': return {
      kind: 'warn', title: 'Degrees?',
      text: `An angle is beyond ±2π: these look like degrees${tool ? `, but ${tool} takes radians. For degrees, type their values in radians (× π/180).` : '. Units are set to Radians; switch them if the angles are degrees.'}`,
    };
    default: return null;
  }
}

/** `Math.hypot` of `v` scaled by its largest magnitude first, so that it underflows nowhere and overflows only where the norm itself does. */
export function norm(v) {
  const m = Math.max(...v.map(Math.abs));
  return m === 0 ? 0 : m * Math.hypot(...v.map((c) => c / m));
}

/**
 * A norm for prose, `sig` significant digits, or as many more as tell it from 1 (a norm said is
 * one that is not 1: 1.0000000266 is not "1"); beyond double precision (2e308), as its two factors.
 */
export function proseNorm(v, sig = 8) {
  const n = norm(v);
  if (Number.isFinite(n)) return proseBeyond(n, 1, sig);
  const m = Math.max(...v.map(Math.abs));
  return `${prose(Math.hypot(...v.map((c) => c / m)), sig)} × ${prose(m, sig)}`;
}

/**
 * Split one CSV/TSV/space separated line into tokens; brackets and parentheses are ignored.
 * In a line that also separates by spaces, tabs or semicolons, two whole numbers joined by a
 * bare comma (`45 0,5`, `12,5; 30`) are one token, a decimal comma, which parseNumber then
 * refuses with a hint, rather than two numbers that happen to make the expected count; every
 * other comma separates (`1,2,3`, `1, 2`, `0.1,0.2 0.3`, `[1,0,0], [0,1,0]`, a trailing one).
 * A field in double quotes (RFC 4180: `"0.5","0.5"`, `""` for a quote in it) is its text as
 * one token, separators and all (`"0,5"` is one decimal comma); a quoted field with more
 * after it before the next separator (`"0.5"x`), or never closed, is kept as written.
 */
export function splitLine(line) {
  if (!line.includes('"')) return splitUnquoted(line);
  const tokens = [];
  // The unquoted text since the last quoted field (from `from`), without the separator before the next one.
  let from = 0;
  const flush = (to) => {
    const t = line.slice(from, to).trimEnd();
    for (const token of splitUnquoted(/[,;\t]/.test(t.slice(-1)) ? t.slice(0, -1) : t)) tokens.push(token);
  };
  let i = 0;
  while (i < line.length) {
    const quote = line.indexOf('"', i);
    if (quote < 0) break;
    i = quote + 1;
    // A quote inside an unquoted token (`a"b"`) is part of it; brackets are no part of a token.
    if (quote > from && !/[\s,;[\](){}]/.test(line[quote - 1])) continue;
    flush(quote);
    let content = '';
    let closed = false;
    let j = i;
    while (!closed) {
      const q = line.indexOf('"', j);
      if (q < 0) break;
      content += line.slice(j, q);
      if (line[q + 1] === '"') { content += '"'; j = q + 2; } else { j = q + 1; closed = true; }
    }
    AFTER_FIELD.lastIndex = j;
    if (closed && AFTER_FIELD.test(line)) {
      tokens.push(content);
      i = AFTER_FIELD.lastIndex;
    } else {
      // Not a whole quoted field: as written, to the next separator (or, never closed, the line's end).
      TO_SEPARATOR.lastIndex = j;
      const end = closed && TO_SEPARATOR.test(line) ? TO_SEPARATOR.lastIndex : line.length;
      tokens.push(line.slice(quote, end));
      SEPARATOR.lastIndex = end;
      SEPARATOR.test(line);
      i = SEPARATOR.lastIndex;
    }
    from = i;
  }
  flush(line.length);
  return tokens;
}

/** What may follow a quoted field: its separator (spaces too), or the line's end; brackets ignored. */
const AFTER_FIELD = /[\s\])}]*(?:[,;\t][\s[({]*|$)|[\s\])}]+/y;
/** Text up to the next separator. */
const TO_SEPARATOR = /[^\s,;\t]*/y;
/** A separator, with the spaces around it. */
const SEPARATOR = /\s*[,;\t]?\s*/y;

/** splitLine for a line without quotes. */
function splitUnquoted(line) {
  const t = line.replace(/[\[\]\(\)\{\}]/g, ' ').trim();
  if (t === '') return [];
  // Whether the text itself (not the brackets, `[[1,0],[0,1]]`) separates by spaces or semicolons.
  const spaced = /[\s;]/.test(line.replace(/[\[\]\(\)\{\}]/g, '').trim());
  const pieces = t.split(/\s*[;\t]\s*|\s+,\s*|\s*,\s+|\s+/);
  const tokens = [];
  for (const piece of pieces) {
    if (spaced && /^[+-]?\d+,\d+$/.test(piece)) tokens.push(piece);
    // One at a time: spreading a line of 500,000 numbers into push overflowed the stack.
    else for (const part of piece.split(',')) tokens.push(part);
  }
  return tokens.filter((x, i, arr) => !(x === '' && (i === arr.length - 1)));
}
