// The page's number parser (www/numparse.js): what it accepts, and that
// hostile text cannot make it slow — it scans by hand (no backtracking
// regular expression over optional spaces) and refuses anything longer than
// MAX_NUMBER_LENGTH with a clear message. The inputs that took 34 s and
// 12.5 s before are here.
import test from 'node:test';
import assert from 'node:assert/strict';
import { parseNumber, MAX_NUMBER_LENGTH, proseBeyond, splitLine } from '../../www/numparse.js';

test('numbers and multiples of pi', () => {
  const cases = [
    ['3', 3], ['-2.5', -2.5], ['1e5', 1e5], ['.5', 0.5], ['5.', 5], ['\u22121', -1], ['  7  ', 7],
    ['pi', Math.PI], ['-pi/2', -Math.PI / 2], ['2π', 2 * Math.PI], ['0.5*pi', Math.PI / 2], ['0.5 * pi / 2', Math.PI / 4],
    ['.5pi', Math.PI / 2], ['+ pi', Math.PI], ['- 2 * π / 4', -Math.PI / 2], ['PI/4', Math.PI / 4],
  ];
  // A multiple of π says so, for the page's warning where the units are degrees.
  for (const [text, value] of cases) assert.deepEqual(parseNumber(text), { ok: true, value, ...(/pi|π/i.test(text) ? { pi: true } : {}) }, text);
});

test('what is not a number says why', () => {
  const cases = [
    ['', /^Empty/], ['NaN', /NaN/], ['-Infinity', /finite/], ['1e999', /too large/], ['pi/0', /Division by zero/],
    ['1,5', /use a point/], ['1.2.3', /is not a number/], ['pi/', /is not a number/], ['pi/.', /is not a number/],
    ['2 pi pi', /is not a number/], ['<img src=x>', /is not a number/],
    // Underflow to 0 would be another number than the one typed; 0 written any way is 0.
    ['1e-400', /too small/], ['-2.5e-330', /too small/], ['1.5e', /is not a number/], ['0x1', /is not a number/],
    // Said as what they are (the invisible character was quoted invisibly).
    ['4\u200b5', /^“4·5” holds an invisible character \(U\+200B/], ['\uff19\uff10', /has digits other than 0–9/], ['\u0664\u0665', /has digits other than 0–9/],
  ];
  for (const zero of ['0', '-0', '0.000', '0e-400', '.0e5']) assert.equal(Math.abs(parseNumber(zero).value), 0, zero);
  assert.equal(parseNumber('5e-324').value, 5e-324);
  for (const [text, message] of cases) {
    const r = parseNumber(text);
    assert.equal(r.ok, false, text);
    assert.match(r.message, message, text);
  }
});

test('hostile text: refused at once, over the length cap or not', () => {
  const hostile = [
    '+' + ' '.repeat(3000) + 'x',
    '1' + ' '.repeat(30000) + 'pi/' + ' '.repeat(30000) + 'x',
    '9'.repeat(1e6),
    ' '.repeat(MAX_NUMBER_LENGTH - 3) + 'x',
    '-' + ' '.repeat(MAX_NUMBER_LENGTH - 4) + 'pj',
    '1' + ' '.repeat(40) + '*' + ' '.repeat(40) + 'p',
  ];
  for (const text of hostile) {
    const r = parseNumber(text);
    assert.equal(r.ok, false, `${text.length} characters`);
    if (text.length > MAX_NUMBER_LENGTH) assert.match(r.message, new RegExp(`^Too long: a number here has at most ${MAX_NUMBER_LENGTH} characters`));
    assert.ok(r.message.length < 200, 'the message does not echo the text');
  }
  assert.deepEqual(parseNumber(' '.repeat(40) + 'pi' + ' '.repeat(40)), { ok: true, value: Math.PI, pi: true });
});

test('a value shown beside its bound gets the digits that tell them apart', () => {
  // Four digits showed the orthonormality error 0.0100001 as the tolerance, "0.01".
  assert.equal(proseBeyond(0.0100001, 0.01), '0.0100001');
  assert.equal(proseBeyond(0.010000100000000067, 0.01), '0.0100001');
  assert.equal(proseBeyond(3, 0.01), '3');
  assert.equal(proseBeyond(0.0123456, 0.01), '0.01235');
  assert.equal(proseBeyond(0.01, 0.01), '0.01');
  assert.equal(proseBeyond(1.0000000000000002, 1), '1.0000000000000002');
});

test('a line of numbers: commas separate, except a decimal comma among numbers apart by spaces', () => {
  const cases = [
    ['1,2,3', ['1', '2', '3']], ['1, 2, 3', ['1', '2', '3']], ['1 ,2 ,3', ['1', '2', '3']], ['1;2;3', ['1', '2', '3']],
    ['1\t2\t3', ['1', '2', '3']], ['1 2 3', ['1', '2', '3']], ['1,2,3,', ['1', '2', '3']], ['(1,2,3)', ['1', '2', '3']],
    ['[[1,0],[0,1]]', ['1', '0', '0', '1']], ['[1, 0], [0, 1]', ['1', '0', '0', '1']], ['0.5,0.25', ['0.5', '0.25']],
    // Each of these once read as the expected count of other numbers.
    ['1,5 2', ['1,5', '2']], ['45 0,5', ['45', '0,5']], ['12,5; 30', ['12,5', '30']], ['0,1, 0,2, 0,3', ['0,1', '0,2', '0,3']],
    ['10,5;20;30', ['10,5', '20', '30']],
    // Commas that separate, with spaces or semicolons elsewhere in the line: trailing ones (Eigen's
    // `<<` rows), after decimals, between bracketed rows.
    ['1, 2, 3,', ['1', '2', '3']], ['0.1, 0.2, 0.3,', ['0.1', '0.2', '0.3']], ['1,2,3;', ['1', '2', '3']], ['[1,2,3];', ['1', '2', '3']],
    ['0.5,0.5, 0.5', ['0.5', '0.5', '0.5']], ['[0.1,0.2, 0.3]', ['0.1', '0.2', '0.3']],
    ['[[1,0,0], [0,1,0], [0,0,1]]', ['1', '0', '0', '0', '1', '0', '0', '0', '1']], ['-1,-2,-3', ['-1', '-2', '-3']], ['1e-3,2e-3', ['1e-3', '2e-3']],
  ];
  for (const [text, tokens] of cases) assert.deepEqual(splitLine(text), tokens, text);
  assert.match(parseNumber(splitLine('45 0,5')[1]).message, /use a point for decimals, e\.g\. 0\.5/);
});
