// Parsing typed numbers strictly (the page must say in words what is wrong) and formatting them.

const DEC = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;
const PI = /^([+-])?\s*(\d+(?:\.\d*)?|\.\d+)?\s*\*?\s*(?:pi|π)\s*(?:\/\s*(\d+(?:\.\d*)?|\.\d+))?$/i;

function quote(s) {
  const t = s.length > 24 ? s.slice(0, 23) + '…' : s;
  return `“${t}”`;
}

/**
 * Parse one typed number. Accepts decimals, scientific notation, a Unicode minus, and
 * multiples of pi ("pi/2", "-2π", "0.5*pi").
 * @returns {{ok: true, value: number} | {ok: false, message: string}}
 */
export function parseNumber(raw) {
  const s = String(raw ?? '').trim().replace(/\u2212/g, '-');
  if (s === '') return { ok: false, message: 'Empty: enter a number.' };
  if (/^[+-]?nan$/i.test(s)) return { ok: false, message: 'NaN is not a number.' };
  if (/^[+-]?(inf|infinity|∞)$/i.test(s)) return { ok: false, message: 'Must be a finite number.' };
  let v;
  if (DEC.test(s)) {
    v = Number(s);
    if (!Number.isFinite(v)) return { ok: false, message: `${quote(s)} is too large: it overflows double precision.` };
    return { ok: true, value: v };
  }
  const m = PI.exec(s);
  if (m) {
    const sign = m[1] === '-' ? -1 : 1;
    const coef = m[2] === undefined ? 1 : Number(m[2]);
    const den = m[3] === undefined ? 1 : Number(m[3]);
    if (den === 0) return { ok: false, message: 'Division by zero.' };
    v = sign * coef * Math.PI / den;
    if (!Number.isFinite(v)) return { ok: false, message: `${quote(s)} is too large.` };
    return { ok: true, value: v };
  }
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

/** Split one CSV/TSV/space separated line into tokens; brackets and parentheses are ignored. */
export function splitLine(line) {
  const t = line.replace(/[\[\]\(\)\{\}]/g, ' ').trim();
  if (t === '') return [];
  return t.split(/\s*[,;\t]\s*|\s+/).filter((x, i, arr) => !(x === '' && (i === arr.length - 1)));
}
