// Batch conversion: CSV in, one rotation per line; bad lines are reported by number and the
// rest still convert; the result downloads as CSV at full precision.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pageFixture, screenshot, eulerToQuat, quatDistance, OUT } from './helpers.mjs';

const { withPage } = pageFixture();

const CSV = [
  'w,x,y,z',
  '0.653, -0.271, 0.653, 0.271',
  '1, 0, 0, 0',
  '0.5; 0.5; abc; 0.5',
  '',
  '0.7071067811865476\t0.7071067811865476\t0\t0',
  '0, 0, 0, 0',
  '2 0 0 0',
  '1, 2, 3',
].join('\n');

test('CSV batch: quaternions to ZYX Euler, bad lines reported by number, the rest converted and downloadable', async () => {
  await withPage(async (page) => {
    await page.fill('#batch-input', CSV);
    await page.check('#batch-header');
    await page.selectOption('#batch-from', 'quat-wxyz');
    await page.selectOption('#batch-to', 'euler');
    await page.selectOption('#batch-to-seq', 'ZYX');
    await page.selectOption('#batch-to-units', 'deg');
    await page.click('#batch-convert');

    const summary = await page.$eval('#batch-summary', (el) => el.textContent);
    assert.match(summary, /4 of 7 lines converted/);
    assert.match(summary, /header/);
    const errors = await page.$$eval('#batch-errors li', (lis) => lis.map((li) => li.textContent));
    assert.equal(errors.length, 3);
    assert.match(errors[0], /^Line 4: column 3: “abc” is not a number/);
    assert.match(errors[1], /^Line 7: .*zero/);
    assert.match(errors[2], /^Line 9: expected 4 numbers, found 3/);

    const head = await page.$$eval('#batch-preview thead th', (ths) => ths.map((t) => t.textContent));
    assert.deepEqual(head, ['line', 'angle1_Z_deg', 'angle2_Y_deg', 'angle3_X_deg', 'gimbal_lock']);
    const rows = await page.$$eval('#batch-preview tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
    assert.equal(rows.length, 4);
    assert.deepEqual(rows[0], ['2', '45.078', '90.000', '0.000', 'true']);
    assert.deepEqual(rows.map((r) => r[0]), ['2', '3', '6', '8']);
    assert.match(summary, /2 quaternions were not unit/);

    await screenshot(page, 'batch.png', { fullPage: true });

    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#batch-download')]);
    const file = path.join(OUT, 'batch-result.csv');
    fs.mkdirSync(OUT, { recursive: true });
    await download.saveAs(file);
    const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
    assert.equal(lines[0], 'line,angle1_Z_deg,angle2_Y_deg,angle3_X_deg,gimbal_lock');
    assert.equal(lines.length, 5);
    const [ln, a, b, c, lock] = lines[1].split(',');
    assert.equal(ln, '2');
    assert.equal(lock, 'true');
    assert.ok(Math.abs(Number(a) - 45.0776) < 1e-3 && Number(b) === 90 && Number(c) === 0, lines[1]);
    // Full precision in the file: more digits than the preview.
    assert.ok(a.length > 10, a);
    // Line 6 (90° about x) converted exactly.
    const six = lines.find((l) => l.startsWith('6,')).split(',').map(Number);
    assert.ok(Math.abs(six[3] - 90) < 1e-12 && Math.abs(six[1]) < 1e-12 && Math.abs(six[2]) < 1e-12, String(six));
  });
});

test('CSV batch: Euler in, matrices and quaternions out; upload a file', async () => {
  await withPage(async (page) => {
    const text = '10, 20, 30\n-45, 0, 90\n0, 90, 0\n';
    const file = path.join(OUT, 'batch-upload.csv');
    fs.mkdirSync(OUT, { recursive: true });
    fs.writeFileSync(file, text);
    await page.selectOption('#batch-from', 'euler');
    await page.selectOption('#batch-from-seq', 'zxz');
    await page.selectOption('#batch-from-units', 'deg');
    await page.selectOption('#batch-to', 'quat-xyzw');
    await page.uncheck('#batch-linenos');
    await page.setInputFiles('#batch-file', file);
    await page.waitForFunction(() => /converted/.test(document.getElementById('batch-summary').textContent));
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), /3 of 3 lines converted/);
    assert.equal(await page.$$eval('#batch-errors li', (l) => l.length), 0);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#batch-download')]);
    const out = path.join(OUT, 'batch-result-quat.csv');
    await download.saveAs(out);
    const lines = fs.readFileSync(out, 'utf8').trim().split('\n');
    assert.equal(lines[0], 'x,y,z,w');
    const input = text.trim().split('\n').map((l) => l.split(',').map((v) => Number(v) * Math.PI / 180));
    lines.slice(1).forEach((l, i) => {
      const [x, y, z, w] = l.split(',').map(Number);
      const ref = eulerToQuat('zxz', input[i]);
      assert.ok(quatDistance([w, x, y, z], ref) < 1e-14, `row ${i + 1}`);
    });
    // Matrices in: a reflection is refused by line number, the rest convert.
    await page.selectOption('#batch-from', 'matrix');
    await page.selectOption('#batch-to', 'axisangle');
    await page.fill('#batch-input', '1 0 0 0 1 0 0 0 1\n-1 0 0 0 1 0 0 0 1\n0 -1 0 1 0 0 0 0 1\n');
    await page.click('#batch-convert');
    const errs = await page.$$eval('#batch-errors li', (l) => l.map((x) => x.textContent));
    assert.equal(errs.length, 1);
    assert.match(errs[0], /^Line 2: .*reflection/);
    const rows = await page.$$eval('#batch-preview tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
    assert.deepEqual(rows[1], ['0.000', '0.000', '1.000', '90.000']);
  });
});

test('CSV batch with exactly one bad line: it is reported by number, every other line converts', async () => {
  await withPage(async (page) => {
    await page.selectOption('#batch-from', 'rotvec');
    await page.selectOption('#batch-from-units', 'rad');
    await page.selectOption('#batch-to', 'quat-wxyz');
    await page.fill('#batch-input', '0 0 0\n3.141592653589793 0 0\n0, 1.5707963267948966, x\n0 0 1.5707963267948966\n');
    await page.click('#batch-convert');
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), /3 of 4 lines converted; 1 could not be read/);
    const errs = await page.$$eval('#batch-errors li', (l) => l.map((x) => x.textContent));
    assert.deepEqual(errs, ['Line 3: column 3: “x” is not a number.']);
    const rows = await page.$$eval('#batch-preview tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
    assert.deepEqual(rows, [
      ['1', '1.000', '0.000', '0.000', '0.000'],
      ['2', '0.000', '1.000', '0.000', '0.000'],
      ['4', '0.707', '0.000', '0.000', '0.707'],
    ]);
    assert.equal(await page.$eval('#batch-download', (b) => b.disabled), false);
  });
});

test('CSV batch of 300,000 lines: converted in a worker with progress while the page stays responsive; Cancel stops it', async () => {
  await withPage(async (page) => {
    const N = 300000;
    await page.selectOption('#batch-from', 'quat-xyzw');
    await page.selectOption('#batch-to', 'euler');
    await page.selectOption('#batch-to-seq', 'ZYX');
    await page.selectOption('#batch-to-units', 'deg');
    // Identity and a quarter turn about z alternate; the last line is bad.
    await page.$eval('#batch-input', (el, n) => {
      const lines = [];
      for (let i = 0; i < n - 1; i++) lines.push(i % 2 ? '0, 0, 0.7071067811865476, 0.7071067811865476' : '0, 0, 0, 1');
      lines.push('0, 0, 0, 0');
      el.value = lines.join('\n');
    }, N);

    // Every text the summary shows, recorded as the page shows it.
    await page.evaluate(() => {
      window.summaries = [];
      const el = document.querySelector('#batch-summary');
      new MutationObserver(() => window.summaries.push(el.textContent)).observe(el, { childList: true, characterData: true, subtree: true });
    });

    // Cancel a first run as soon as it has reported progress.
    await page.evaluate(() => document.querySelector('#batch-convert').click());
    assert.equal(await page.$eval('#batch-convert', (b) => b.disabled), true, 'Convert is disabled while a batch runs');
    await page.waitForFunction(() => {
      if (!/^Converting… [1-9]\d* of/.test(document.querySelector('#batch-summary').textContent)) return false;
      document.querySelector('#batch-cancel').click();
      return true;
    }, null, { polling: 'raf', timeout: 60000 });
    assert.equal(await page.$eval('#batch-summary', (el) => el.textContent), 'Cancelled.');
    assert.equal(await page.$eval('#batch-progress', (p) => p.hidden), true);
    assert.equal(await page.$eval('#batch-convert', (b) => b.disabled), false);

    // Then a whole run: the page shows the worker's progress as it goes
    // (its main thread is free to), then the result.
    await page.evaluate(() => { window.summaries = []; document.querySelector('#batch-convert').click(); });
    await page.waitForFunction(() => /converted/.test(document.querySelector('#batch-summary').textContent), null, { timeout: 60000 });
    const shown = (await page.evaluate(() => window.summaries)).map((t) => /^Converting… (\d+) of/.exec(t)?.[1]).filter(Boolean).map(Number);
    assert.ok(shown.length >= 2 && shown.every((n, i) => i === 0 || n > shown[i - 1]), `progress shown: ${shown}`);
    const summary = await page.$eval('#batch-summary', (el) => el.textContent);
    assert.match(summary, new RegExp(`^${N - 1} of ${N} lines converted; 1 could not be read`));
    const errors = await page.$$eval('#batch-errors li', (lis) => lis.map((li) => li.textContent));
    assert.deepEqual(errors, [`Line ${N}: the quaternion is zero, which is not a rotation`]);
    const rows = await page.$$eval('#batch-preview tbody tr', (trs) => trs.slice(0, 2).map((tr) => [...tr.cells].map((c) => c.title)));
    assert.deepEqual(rows[0], ['1', '0', '0', '0', 'false']);
    assert.deepEqual(rows[1].slice(0, 2), ['2', '90']);
    await screenshot(page, 'batch-large.png', { fullPage: false });
    // The worker sent the CSV text and the rows shown, not every row: the download has them all.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#batch-download')]);
    const file = path.join(OUT, 'batch-large.csv');
    fs.mkdirSync(OUT, { recursive: true });
    await download.saveAs(file);
    const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
    assert.equal(lines.length, N, 'the header and every converted line');
    assert.deepEqual(lines.slice(N - 2), [`${N - 2},90,0,0,false`, `${N - 1},0,0,0,false`]);
  });
});

test('a large file opened is converted from the file, the page responsive throughout; typing in the box converts the box again', async () => {
  await withPage(async (page) => {
    const N = 300000;
    await page.selectOption('#batch-from', 'quat-xyzw');
    await page.selectOption('#batch-to', 'euler');
    // The longest task on the page's thread from the file's opening to its result (setting the
    // box to the file's text took 6 s).
    await page.evaluate(() => {
      window.longest = 0;
      new PerformanceObserver((list) => { for (const e of list.getEntries()) window.longest = Math.max(window.longest, e.duration); }).observe({ type: 'longtask' });
    });
    const buffer = Buffer.from(Array.from({ length: N }, () => '0, 0, 0, 1').join('\n'));
    await page.setInputFiles('#batch-file', { name: 'big.csv', mimeType: 'text/csv', buffer });
    await page.waitForFunction(() => /converted/.test(document.querySelector('#batch-summary').textContent), null, { timeout: 60000 });
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), new RegExp(`^${N} of ${N} lines converted`));
    const longest = await page.evaluate(() => window.longest);
    assert.ok(longest < 1000, `the page's thread was busy for ${Math.round(longest)} ms at once`);
    assert.equal((await page.$eval('#batch-input', (el) => el.value)).split('\n').length, 10, 'the box shows the first lines');
    assert.match(await page.$eval('#batch-file-note', (el) => el.textContent), /^Converting big\.csv \(3\.15 MB\) from the file/);
    // Typed in, the box is what converts.
    await page.fill('#batch-input', '0, 0, 0, 1\n0, 0, 0, 1');
    assert.equal(await page.$eval('#batch-file-note', (el) => el.hidden), true);
    await page.click('#batch-convert');
    await page.waitForFunction(() => /^2 of 2 lines converted/.test(document.querySelector('#batch-summary').textContent));
    // Lines ended by CR alone are lines of the preview too (it was the file's first 4 KB as one).
    await page.setInputFiles('#batch-file', { name: 'cr.csv', mimeType: 'text/csv', buffer: Buffer.from('0, 0, 0, 1\r'.repeat(30000)) });
    await page.waitForFunction(() => /^30000 of 30000 lines converted/.test(document.querySelector('#batch-summary').textContent), null, { timeout: 60000 });
    assert.equal(await page.$eval('#batch-input', (el) => el.value), Array(10).fill('0, 0, 0, 1').join('\n'));
  });
});

test("the download is named after the conversion that ran, and a result says when the rows or options changed since", async () => {
  await withPage(async (page) => {
    await page.fill('#batch-input', '1, 0, 0, 0\n0, 1, 0, 0');
    await page.selectOption('#batch-to', 'euler');
    await page.click('#batch-convert');
    await page.waitForFunction(() => /^2 of 2 lines converted/.test(document.querySelector('#batch-summary').textContent));
    const stale = /have changed since: this preview and the download are of the earlier ones/;
    assert.doesNotMatch(await page.$eval('#batch-summary', (el) => el.textContent), stale);
    // It was named after the "To" menu: rotations-matrix.csv holding Euler angles.
    await page.selectOption('#batch-to', 'matrix');
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), stale);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#batch-download')]);
    assert.equal(download.suggestedFilename(), 'rotations-euler.csv');
    await page.click('#batch-convert');
    await page.waitForFunction(() => /^2 of 2 lines converted/.test(document.querySelector('#batch-summary').textContent));
    assert.doesNotMatch(await page.$eval('#batch-summary', (el) => el.textContent), stale);
    await page.fill('#batch-input', '0, 0, 1, 0');
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), stale);
  });
});

test('a file opened while a large batch runs replaces it: the large result never lands over the small one', async () => {
  await withPage(async (page) => {
    await page.$eval('#batch-input', (el) => { el.value = Array.from({ length: 300000 }, () => '1, 0, 0, 0').join('\n'); });
    await page.evaluate(() => document.querySelector('#batch-convert').click());
    await page.waitForFunction(() => /^Converting… [1-9]\d* of/.test(document.querySelector('#batch-summary').textContent), null, { polling: 'raf', timeout: 60000 });
    await page.setInputFiles('#batch-file', { name: 'one.csv', mimeType: 'text/csv', buffer: Buffer.from('0.7071067811865476, 0.7071067811865476, 0, 0\n') });
    await page.waitForFunction(() => /^1 of 1 line converted/.test(document.querySelector('#batch-summary').textContent), null, { timeout: 60000 });
    // The large batch was stopped, not left to finish and overwrite this result.
    assert.equal(await page.$eval('#batch-cancel', (b) => b.hidden), true, 'no batch is still running');
    assert.equal(await page.$eval('#batch-progress', (p) => p.hidden), true);
    assert.equal(await page.$eval('#batch-convert', (b) => b.disabled), false);
    const rows = await page.$$eval('#batch-preview tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.title)));
    assert.deepEqual(rows, [['1', '0', '0', '90', 'false']], "the file's one line: 90° about x");
  });
});

test("a result past V8's longest string is still a download: the CSV is a Blob of chunks", async () => {
  const { toCsv } = await import('../../www/batch.js');
  // 2.8 million matrix rows with line numbers, 551 MB: as one string, "Invalid string length".
  const row = ['2800000', ...Array(9).fill('-0.12345678901234567')];
  const csv = toCsv(['line', 'r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'], Array(2800000).fill(row));
  assert.equal(csv.size, 41 + 2800000 * (row.join(',').length + 1));
  assert.equal(await csv.slice(csv.size - 22).text(), ',-0.12345678901234567\n');
});

test('a row with decimal commas says so, miscounted or not', async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { convertBatch } = await import('../../www/batch.js');
  const r = convertBatch(rk, '0,5;0,5;0,5;0,5\n45 0,5\n12,5; 30\n10,5 20 30', { from: 'euler', fromSeq: 'ZYX', fromUnits: 'deg', to: 'matrix' });
  const hint = ' If your numbers have decimal commas (0,7071), write points (0.7071).';
  assert.deepEqual(r.errors, [
    { line: 1, message: 'expected 3 numbers, found 4.' + hint },
    // These two were read as (45, 0, 5) and (12, 5, 30): their counts came out right.
    { line: 2, message: 'expected 3 numbers, found 2.' + hint },
    { line: 3, message: 'expected 3 numbers, found 2.' + hint },
    { line: 4, message: 'column 1: “10,5”: use a point for decimals, e.g. 10.5.' },
  ]);
  // Words are counted as items, and said to be no numbers.
  const words = convertBatch(rk, 'bad line\n1 2', { from: 'euler', fromSeq: 'ZYX', fromUnits: 'deg', to: 'matrix' });
  assert.deepEqual(words.errors, [
    { line: 1, message: 'expected 3 numbers, found 2 (not all numbers: “bad”).' },
    { line: 2, message: 'expected 3 numbers, found 2.' },
  ]);
  // Commas alone, one short: decimal commas would have made more numbers, so no hint; empty
  // fields are said to be, not quoted as “”.
  const plain = convertBatch(rk, '1,0,0\n , , , ', { from: 'quat-wxyz', to: 'matrix' });
  assert.deepEqual(plain.errors, [
    { line: 1, message: 'expected 4 numbers, found 3.' },
    { line: 2, message: 'expected 4 numbers, found 3 (some of them empty).' },
  ]);
});

test('rows judged as the panels judge them: scaled identities, a zero axis for whole turns', async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { convertBatch } = await import('../../www/batch.js');
  const matrices = convertBatch(rk, '1e-300 0 0 0 1e-300 0 0 0 1e-300\n1e300 0 0 0 1e300 0 0 0 1e300\n-1 0 0 0 1 0 0 0 1\n0 0 0 0 1 0 0 0 1',
    { from: 'matrix', to: 'quat-xyzw' });
  assert.deepEqual(matrices.errors.map((e) => e.message), [
    'too far from a rotation (‖MᵀM − I‖ = 1.73 > 0.01)',
    'too far from a rotation (its distance does not fit in double precision)',
    'determinant -1 < 0: a reflection, not a rotation',
    'determinant 0: a singular matrix, not a rotation',
  ]);
  const axes = convertBatch(rk, '0 0 0 360\n0 0 0 45', { from: 'axisangle', fromUnits: 'deg', to: 'quat-xyzw', toUnits: 'deg' });
  assert.deepEqual(axes.errors, [{ line: 2, message: 'zero axis with this angle: the axis has no direction' }]);
  assert.deepEqual(axes.rows.map((row) => row.map(Number)), [[0, 0, 0, 1]]);
});

test('a matrix too large for its report is still refused when its determinant is not positive, never offered as a rotation', async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { matrixProblem, convertBatch } = await import('../../www/batch.js');
  const problem = (m) => matrixProblem(rk, m).problem;
  // Reflections and singular matrices, whatever their scale and spread (the core judges them).
  for (const m of [[0, 1e308, 0, 1e308, 0, 0, 0, 0, 1e308], [1e200, 0, 0, 0, 1, 0, 0, 0, -1], [1e200, 0, 0, 0, 1e50, 0, 0, 0, -1e50],
    [1e308, 1e308, 0, 1e308, 1e308, 0, 0, 0, 1e308]]) assert.equal(problem(m), 'notPositive', String(m));
  // A positive determinant: the nearest rotation can be had (force), or cannot be computed.
  assert.equal(problem([1e308, 0, 0, 0, 1e308, 0, 0, 0, 1e308]), 'huge');
  assert.equal(problem([1e308, 0, 0, 0, 1e-300, 0, 0, 0, 1e-300]), 'incomputable');
  const r = convertBatch(rk, '0 1e308 0 1e308 0 0 0 0 1e308', { from: 'matrix', to: 'quat-xyzw' });
  assert.deepEqual(r.errors, [{ line: 1, message: 'determinant not positive (a reflection or a singular matrix; its entries are too large to report more): not a rotation' }]);
});

test('RFC 4180 quoted fields: a quoted field holding a number is that number', async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { convertBatch } = await import('../../www/batch.js');
  const { splitLine } = await import('../../www/numparse.js');
  const text = [
    '"w","x","y","z"',
    '"0.5","0.5","0.5","0.5"',
    '"1", 0, "0" ,0',
    '"0,5";"0,5";"0,5";"0,5"',
    '"0.5"x,1,2,3',
    '"",1,2,3',
    '"0.5","0.5","0.5,"0.5"',
  ].join('\n');
  const r = convertBatch(rk, text, { from: 'quat-wxyz', to: 'quat-xyzw', header: true });
  assert.deepEqual(r.rows, [['0.5', '0.5', '0.5', '0.5'], ['0', '0', '0', '1']]);
  assert.deepEqual(r.errors, [
    // A comma inside quotes belongs to the field: here a decimal comma.
    { line: 4, message: 'column 1: “0,5”: use a point for decimals, e.g. 0.5.' },
    { line: 5, message: 'column 1: “"0.5"x” is not a number.' },
    { line: 6, message: 'column 1: Empty: enter a number.' },
    // A quote left open is no field of its own: kept as written, never read as two numbers.
    { line: 7, message: 'expected 4 numbers, found 3 (not all numbers: “"0.5,"0.5"”).' },
  ]);
  // The header of quoted names is still a header, and a quote inside a field is doubled.
  assert.deepEqual(splitLine('"a ""b""", 1'), ['a "b"', '1']);
  // A line of 500,000 numbers: split, not a stack overflow (a spread into push was one).
  assert.equal(splitLine(Array(500000).fill('0.5').join(',')).length, 500000);
});
