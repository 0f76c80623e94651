// The page as an attacker would try it: payloads in the URL hash, markup
// typed into fields and pasted into the batch box, formula-looking CSV
// lines, rapid edits. Nothing may run (a payload that ran would set
// window.__pwned or raise a dialog), nothing may be requested from another
// origin, no markup may reach the DOM as markup, and the page must still
// convert afterwards.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pageFixture } from './helpers.mjs';

const { withPage } = pageFixture();

const MARKUP = [
  '<img src=x onerror="window.__pwned=1">',
  '"><script>window.__pwned=1</script>',
  "javascript:window.__pwned=1",
  '<svg/onload=window.__pwned=1>',
  '{{constructor.constructor("window.__pwned=1")()}}',
  '${window.__pwned=1}',
  '<iframe src="https://evil.example/">',
  '<a href="https://evil.example/">x</a>',
];

/** No payload ran, no dialog opened, no element came from one. */
async function assertInert(page, dialogs) {
  assert.equal(await page.evaluate(() => window.__pwned), undefined, 'no payload ran');
  assert.deepEqual(dialogs, [], 'no dialog');
  const injected = await page.evaluate(() => document.querySelectorAll('body img[src="x"], body script:not([src]), body svg[onload], body iframe, body a[href^="https://evil"]').length);
  assert.equal(injected, 0, 'no injected element');
}

/** The page still converts: the seed quaternion gives ZYX (45.078, 90, 0). */
async function assertWorks(page) {
  await page.selectOption('#quat-order', { index: 0 });
  for (const [id, v] of [['quat-w', '0.653'], ['quat-x', '-0.271'], ['quat-y', '0.653'], ['quat-z', '0.271']]) await page.fill(`#${id}`, v);
  await page.click('#quat-apply');
  assert.equal(await page.$eval('#euler-2', (el) => el.value), '90.000');
}

test('payloads in the URL hash are inert and the page keeps working', async () => {
  const hashes = [
    ...MARKUP.map((m) => encodeURIComponent(m)),
    ...MARKUP.map((m) => `q=${encodeURIComponent(m)}`),
    'q=1,2,3,<script>', 'q=NaN,NaN,NaN,NaN', 'q=1e999,0,0,0', 'q=0,0,0,0', `q=${'9'.repeat(100000)}`,
    'seq=<img/src/onerror=window.__pwned=1>', 'prec=<b>', 'order=__proto__', 'q=1,0,0,0&__proto__[x]=1', '%E0%A4%A',
  ];
  await withPage(async (page) => {
    const dialogs = [];
    page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
    for (const h of hashes) {
      await page.evaluate((hash) => { location.hash = hash; }, h);
      await page.waitForTimeout(5);
    }
    await assertInert(page, dialogs);
    await assertWorks(page);
  });
});

test('markup typed into fields and pasted into the batch box is shown as text, never run', async () => {
  await withPage(async (page) => {
    const dialogs = [];
    page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
    for (const m of MARKUP) {
      await page.fill('#quat-w', m);
      await page.click('#quat-apply');
    }
    const error = await page.$eval('#quat-w-error', (el) => el.textContent);
    assert.ok(error.length > 0 && error.length < 200, `a short message: ${error}`);
    // Formula-looking and markup lines in the batch: reported as bad lines by number, as text.
    const lines = ['=cmd|"/c calc"!A1, 0, 0, 1', '+1+1, 0, 0, 1', '@SUM(1), 0, 0, 1', ...MARKUP.map((m) => `${m}, 0, 0, 1`), '1, 0, 0, 0'];
    await page.fill('#batch-input', lines.join('\n'));
    await page.click('#batch-convert');
    const items = await page.$$eval('#batch-errors li', (lis) => lis.map((li) => li.textContent));
    assert.equal(items.length, lines.length - 1, items.join('\n'));
    assert.match(await page.$eval('#batch-summary', (el) => el.textContent), /^1 of 12 lines converted/);
    // The one good line's output starts with a digit: nothing a spreadsheet would read as a formula.
    const cells = await page.$$eval('#batch-preview tbody td', (tds) => tds.map((td) => td.title));
    assert.ok(cells.every((c) => !/^[=+@-]\D/.test(c)), cells.join(','));
    await assertInert(page, dialogs);
  });
});

test('10,000 rapid edits leave no stuck state', async () => {
  await withPage(async (page) => {
    await page.evaluate(() => {
      const ids = ['quat-w', 'quat-x', 'euler-1', 'matrix-0', 'axis-x', 'rotvec-x'].map((id) => document.getElementById(id)).filter(Boolean);
      const junk = ['', '1', '-', 'pi/', 'x', '1e999', '0.5', 'NaN', '<b>'];
      for (let i = 0; i < 10000; i++) {
        const el = ids[i % ids.length];
        el.value = junk[i % junk.length];
        el.dispatchEvent(new Event('input', { bubbles: true }));
        if (i % 97 === 0) el.form?.requestSubmit?.();
      }
    });
    await assertWorks(page);
  });
});
