// The rotation calculator page, in a real browser (Debian's Chromium via playwright-core),
// served by the project's own server. Every test also asserts: no console error, no uncaught
// exception, no request outside the page's origin.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  pageFixture, screenshot, fill, values,
  QUAT, EULER, MATRIX, AXIS, ROTVEC, ALL_FIELDS, eulerToQuat, quatDistance,
} from './helpers.mjs';

const { withPage } = pageFixture();

const SEED = { 'quat-w': '0.653', 'quat-x': '-0.271', 'quat-y': '0.653', 'quat-z': '0.271' };

async function errorFor(page, id) {
  return page.evaluate((id) => {
    const el = document.getElementById(id);
    const ids = (el.getAttribute('aria-describedby') || '').split(/\s+/).filter(Boolean);
    return {
      invalid: el.getAttribute('aria-invalid'),
      text: ids.map((i) => document.getElementById(i)?.textContent ?? '').join(' ').trim(),
      visible: ids.some((i) => { const e = document.getElementById(i); return !!e && e.offsetParent !== null && e.textContent.trim() !== ''; }),
    };
  }, id);
}

const near = (a, b, tol) => assert.ok(quatDistance(a, b) < tol, `${a} ≉ ${b} (distance ${quatDistance(a, b)})`);

/** The page's quaternion as [w, x, y, z] numbers (set precision to full first for exactness). */
async function pageQuat(page) {
  return (await values(page, QUAT)).map(Number);
}

test('starts at the identity, every field labelled', async () => {
  await withPage(async (page) => {
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
    assert.deepEqual(await values(page, EULER), ['0.000', '0.000', '0.000']);
    assert.deepEqual(await values(page, MATRIX), ['1.000', '0.000', '0.000', '0.000', '1.000', '0.000', '0.000', '0.000', '1.000']);
    assert.equal(await page.$eval('#euler-seq', (s) => s.value), 'ZYX');
    assert.equal(await page.$eval('#euler-units', (s) => s.value), 'deg');
    assert.equal(await page.$eval('#gimbal-lock', (g) => g.hidden), true);
    assert.ok(await page.$('#view3d canvas'), 'the 3D view has a canvas');
    const unlabelled = await page.evaluate(() => [...document.querySelectorAll('input, select, textarea')]
      .filter((el) => el.type !== 'hidden' && el.type !== 'radio' && !(el.labels && el.labels.length) && !el.getAttribute('aria-label'))
      .map((el) => el.id || el.name));
    assert.deepEqual(unlabelled, [], 'every field has a label');
    const csp = await page.$eval('meta[http-equiv="Content-Security-Policy"]', (m) => m.content);
    assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'(;|$)/);
    assert.equal(await page.$$eval('script:not([src])', (s) => s.length), 0, 'no inline scripts');
  });
});

test("seed case: W 0.653, X -0.271, Y 0.653, Z 0.271 gives ZYX 45.078, 90.000, 0.000 with the gimbal-lock notice", async () => {
  await withPage(async (page) => {
    await fill(page, SEED);
    await page.click('#quat-apply');
    // Fields in sequence order, each labelled with its axis letter: Z, Y, X.
    const labels = await page.evaluate(() => [1, 2, 3].map((i) => document.querySelector(`label[for="euler-${i}"] .axis-letter`).textContent));
    assert.deepEqual(labels, ['Z', 'Y', 'X']);
    assert.deepEqual(await values(page, EULER), ['45.078', '90.000', '0.000']);
    const g = await page.$eval('#gimbal-lock', (el) => ({ hidden: el.hidden, text: el.textContent, shown: el.offsetParent !== null }));
    assert.equal(g.hidden, false);
    assert.ok(g.shown, 'gimbal-lock notice is visible');
    assert.match(g.text, /gimbal lock/i);
    assert.match(g.text, /X, was set to 0/);
    assert.match(g.text, /degree of freedom/);
    // The typed quaternion was not unit: the page says so, with its norm.
    const n = await page.$eval('#quat-notice', (el) => el.textContent);
    assert.match(n, /norm 0\.9998/);
    assert.match(n, /normalized/i);
    // Every representation is updated from the same rotation.
    assert.deepEqual(await values(page, QUAT), ['0.653', '-0.271', '0.653', '0.271']);
    assert.deepEqual(await values(page, ['m31', 'm32', 'm33']), ['-1.000', '0.000', '0.000']);
    await screenshot(page, 'seed-desktop.png', { fullPage: true });
  });
});

test('Enter applies a panel', async () => {
  await withPage(async (page) => {
    await fill(page, SEED);
    await page.press('#quat-z', 'Enter');
    assert.deepEqual(await values(page, EULER), ['45.078', '90.000', '0.000']);
  });
});

test('Euler to quaternion: ZYX (90°, 0, 0) and XYZ (30°, 89.8°, 40°) exactly', async () => {
  await withPage(async (page) => {
    await fill(page, { 'euler-1': '90', 'euler-2': '0', 'euler-3': '0' });
    await page.click('#euler-apply');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
    assert.deepEqual(await values(page, AXIS), ['0.000', '0.000', '1.000', '90.000']);
    assert.deepEqual(await values(page, MATRIX), ['0.000', '-1.000', '0.000', '1.000', '0.000', '0.000', '0.000', '0.000', '1.000']);
    assert.deepEqual(await values(page, ROTVEC), ['0.000', '0.000', '90.000']);

    // Near gimbal lock (the case another converter gets 0.14° wrong): exact round trip.
    await page.selectOption('#precision', 'full');
    await page.selectOption('#euler-seq', 'XYZ');
    await fill(page, { 'euler-1': '30', 'euler-2': '89.8', 'euler-3': '40' });
    await page.click('#euler-apply');
    const e = (await values(page, EULER)).map(Number);
    [30, 89.8, 40].forEach((v, i) => assert.ok(Math.abs(e[i] - v) < 1e-9, `angle ${i + 1}: ${e[i]} vs ${v}`));
    const q = await pageQuat(page);
    const ref = eulerToQuat('XYZ', [30, 89.8, 40].map((d) => d * Math.PI / 180));
    assert.ok(quatDistance(q, ref) < 1e-14, `quaternion ${q} vs ${ref}`);
    assert.equal(await page.$eval('#gimbal-lock', (g) => g.hidden), true);
  });
});

test('the Euler panel shows the other solution, and warns when the angles look like the other unit', async () => {
  await withPage(async (page) => {
    await fill(page, { 'euler-1': '30', 'euler-2': '20', 'euler-3': '10' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-other', (el) => el.textContent), /^The other solution, the same rotation: \(-150\.000°, 160\.000°, -170\.000°\); its middle angle is outside \[−90°, 90°\]/);
    assert.equal(await page.$eval('#euler-notice', (el) => el.textContent), '');
    // A negative middle angle: π − θ₂ is 200°, shown as −160°, within (−180°, 180°] as the others.
    await fill(page, { 'euler-1': '10', 'euler-2': '-20', 'euler-3': '30' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-other', (el) => el.textContent), /\(-170\.000°, -160\.000°, -150\.000°\)/);
    // π typed under Degrees is the number 3.14159…: said so even beside an angle beyond 2π.
    await fill(page, { 'euler-1': '90', 'euler-2': 'pi/4', 'euler-3': '0' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /^π in degrees\? “pi\/4” is the number 0\.785398, read as 0\.785398° because the units are Degrees\. For pi\/4 radians \(45°\), switch Units to Radians, or type 45\./);
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '1', 'axis-angle': 'π/2' });
    await page.click('#axis-apply');
    assert.match(await page.$eval('#axis-notice', (el) => el.textContent), /^π in degrees\? “π\/2” is the number 1\.5708, read as 1\.5708°/);
    // Radians typed under Degrees.
    await fill(page, { 'euler-1': '0.5', 'euler-2': '1.2', 'euler-3': '0.3' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /^Radians\? Every angle is within ±2π/);
    // Degrees typed under Radians.
    await page.selectOption('#euler-units', 'rad');
    await fill(page, { 'euler-1': '90', 'euler-2': '0', 'euler-3': '0' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /^Degrees\? An angle is beyond ±2π/);
    // A proper sequence: the middle angle negated; none at gimbal lock.
    await page.selectOption('#euler-units', 'deg');
    await page.selectOption('#euler-seq', 'ZXZ');
    await fill(page, { 'euler-1': '10', 'euler-2': '50', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#euler-other', (el) => el.textContent), /\(-170\.000°, -50\.000°, -160\.000°\); its middle angle is outside \[0°, 180°\]/);
    await fill(page, { 'euler-1': '10', 'euler-2': '0', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.equal(await page.$eval('#euler-other', (el) => el.textContent), '');
  });
});

test('all 24 Euler orders re-express one rotation consistently', async () => {
  await withPage(async (page) => {
    await page.selectOption('#precision', 'full');
    await fill(page, { 'quat-w': '0.8', 'quat-x': '0.2', 'quat-y': '-0.4', 'quat-z': '0.3' });
    await page.click('#quat-apply');
    let q0 = await pageQuat(page);
    const seqs = await page.$$eval('#euler-seq option', (os) => os.map((o) => o.value));
    assert.equal(seqs.length, 24);
    assert.equal(new Set(seqs).size, 24);
    for (const s of ['ZYX', 'XYZ', 'ZXZ', 'ZYZ', 'xyz', 'zyx', 'zxz', 'yxy']) assert.ok(seqs.includes(s), s);
    const groups = await page.$$eval('#euler-seq optgroup', (gs) => gs.map((g) => g.label));
    assert.equal(groups.length, 4);
    const zyxText = await page.$eval('#euler-seq option[value="ZYX"]', (o) => o.textContent);
    assert.match(zyxText, /ZYX intrinsic \(yaw-pitch-roll\)/);

    for (const units of ['deg', 'rad']) {
      await page.selectOption('#euler-units', units);
      for (const seq of seqs) {
        await page.selectOption('#euler-seq', seq);
        const labels = await page.evaluate(() => [1, 2, 3].map((i) => document.querySelector(`label[for="euler-${i}"] .axis-letter`).textContent));
        assert.deepEqual(labels, [...seq.toUpperCase()], `labels for ${seq}`);
        const a = (await values(page, EULER)).map(Number);
        const rad = units === 'deg' ? a.map((d) => d * Math.PI / 180) : a;
        const q = eulerToQuat(seq, rad);
        assert.ok(quatDistance(q, q0) < 1e-13, `${seq} ${units}: ${a} → ${q} vs ${q0}`);
        // Changing the order re-expresses, never changes, the rotation.
        const now = await pageQuat(page);
        assert.deepEqual(now, q0, `${seq}: quaternion unchanged`);
        // Applying the shown angles gives back the same rotation.
        if (seq === 'zxz' || seq === 'YZX') {
          await page.click('#euler-apply');
          const q1 = await pageQuat(page);
          assert.ok(quatDistance(q1, q0) < 1e-14, `${seq}: applying the shown angles keeps the rotation`);
          q0 = q1;
        }
      }
    }
  });
});

test('gimbal lock in a proper sequence (ZXZ with middle angle 0) is explained', async () => {
  await withPage(async (page) => {
    await page.selectOption('#euler-seq', 'ZXZ');
    await fill(page, { 'euler-1': '10', 'euler-2': '0', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.deepEqual(await values(page, EULER), ['30.000', '0.000', '0.000']);
    const g = await page.$eval('#gimbal-lock', (el) => ({ hidden: el.hidden, text: el.textContent }));
    assert.equal(g.hidden, false);
    assert.match(g.text, /same axis/);
    assert.match(g.text, /sum/);
    assert.match(g.text, /middle angle X is 0°, so/);
    // Inside the lock band but not at the lock: the digits that tell the middle angle from 90°.
    await page.selectOption('#euler-seq', 'ZYX');
    await fill(page, { 'euler-1': '10', 'euler-2': '89.999999', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#gimbal-lock', (el) => el.textContent), /The middle angle Y is 89\.999999°, next to 90°, so/);
    // Moving away from the lock hides the notice again.
    await page.selectOption('#euler-seq', 'ZXZ');
    await fill(page, { 'euler-1': '10', 'euler-2': '5', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.equal(await page.$eval('#gimbal-lock', (el) => el.hidden), true);
  });
});

test('bad input is marked, explained beside the field, and keeps the last valid rotation', async () => {
  await withPage(async (page) => {
    await fill(page, { 'euler-1': '30', 'euler-2': '20', 'euler-3': '10' });
    await page.click('#euler-apply');
    const before = await values(page, ALL_FIELDS);

    const cases = [
      ['', /empty/i],
      ['abc', /“abc” is not a number/],
      ['1e999', /too large/],
      ['NaN', /NaN is not a number/],
    ];
    for (const [text, re] of cases) {
      for (const [id, apply, panel] of [['quat-x', '#quat-apply', QUAT], ['euler-2', '#euler-apply', EULER], ['m22', '#matrix-apply', MATRIX], ['axis-angle', '#axis-apply', AXIS], ['rotvec-y', '#rotvec-apply', ROTVEC]]) {
        const typed = await values(page, panel);
        await page.fill('#' + id, text);
        await page.click(apply);
        const err = await errorFor(page, id);
        assert.equal(err.invalid, 'true', `${id} "${text}" is marked invalid`);
        assert.match(err.text, re, `${id} "${text}" is explained`);
        assert.ok(err.visible, `${id}: the explanation is visible`);
        // Every other panel keeps the last valid rotation.
        const now = await values(page, ALL_FIELDS);
        for (let i = 0; i < ALL_FIELDS.length; i++) {
          if (panel.includes(ALL_FIELDS[i])) continue;
          assert.equal(now[i], before[i], `${ALL_FIELDS[i]} unchanged after bad ${id}`);
        }
        // Restore the field; fixing it clears the mark.
        await page.fill('#' + id, typed[panel.indexOf(id)]);
        assert.equal(await page.$eval('#' + id, (el) => el.getAttribute('aria-invalid')), null, `${id} is no longer invalid once fixed`);
      }
    }

    // A zero quaternion.
    await fill(page, { 'quat-w': '0', 'quat-x': '0', 'quat-y': '0', 'quat-z': '0' });
    await page.click('#quat-apply');
    for (const id of QUAT) {
      const err = await errorFor(page, id);
      assert.equal(err.invalid, 'true');
      assert.match(err.text, /zero quaternion/);
    }
    // A zero axis with a non-zero angle.
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '0', 'axis-angle': '45' });
    await page.click('#axis-apply');
    const ax = await errorFor(page, 'axis-x');
    assert.equal(ax.invalid, 'true');
    assert.match(ax.text, /no direction/);
    // …while a zero axis with a zero angle is simply the identity? No: we did not apply it; state is intact.
    const now = await values(page, [...EULER, ...MATRIX]);
    assert.deepEqual(now, before.slice(QUAT.length, QUAT.length + EULER.length + MATRIX.length));

    // Markup typed into a field stays text.
    await page.fill('#quat-w', '<img src=x onerror="window.__pwned=1">');
    await page.click('#quat-apply');
    const inj = await page.evaluate(() => ({ imgs: document.querySelectorAll('img[src="x"]').length, pwned: window.__pwned }));
    assert.deepEqual(inj, { imgs: 0, pwned: undefined });
    assert.match((await errorFor(page, 'quat-w')).text, /<img src=x/);
    await screenshot(page, 'bad-input.png', { fullPage: true });
  });
});

test('matrices: reflections and far matrices are rejected, near ones orthonormalized with how far', async () => {
  await withPage(async (page) => {
    const set = (m) => fill(page, Object.fromEntries(MATRIX.map((id, i) => [id, m[i]])));
    // Start somewhere that is not the identity, so "never silently identity" is visible.
    await fill(page, { 'euler-1': '30', 'euler-2': '20', 'euler-3': '10' });
    await page.click('#euler-apply');
    const q = await values(page, QUAT);

    await set([-1, 0, 0, 0, 1, 0, 0, 0, 1]);
    await page.click('#matrix-apply');
    let t = await page.$eval('#matrix-notice', (el) => el.textContent);
    assert.match(t, /reflection/);
    assert.equal((await errorFor(page, 'm11')).invalid, 'true');
    assert.deepEqual(await values(page, QUAT), q, 'a reflection changes nothing');

    await set([2, 0, 0, 0, 1, 0, 0, 0, 1]);
    await page.click('#matrix-apply');
    t = await page.$eval('#matrix-notice', (el) => el.textContent);
    assert.match(t, /not a rotation/);
    assert.match(t, /nearest rotation is 1 away/);
    assert.deepEqual(await values(page, QUAT), q, 'diag(2,1,1) changes nothing');
    // …unless asked for explicitly.
    assert.equal(await page.$eval('#matrix-force', (b) => b.hidden), false);
    await page.click('#matrix-force');
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
    assert.match(await page.$eval('#matrix-notice', (el) => el.textContent), /nearest rotation/);

    // A rounded rotation matrix (3 decimals) is within tolerance: used, and the page says how far.
    await set(['0.000', '-1.000', '0.000', '1.000', '0.000', '0.000', '0.000', '0.000', '1.000']);
    await page.click('#matrix-apply');
    assert.deepEqual(await values(page, AXIS), ['0.000', '0.000', '1.000', '90.000']);
    await set(['0.866', '-0.5', '0', '0.5', '0.866', '0', '0', '0', '1']);
    await page.click('#matrix-apply');
    t = await page.$eval('#matrix-notice', (el) => el.textContent);
    assert.match(t, /Orthonormalized/);
    assert.match(t, /away from the nearest rotation/);
    const angle = Number(await page.$eval('#axis-angle', (el) => el.value));
    assert.ok(Math.abs(angle - 30) < 0.01, `about 30°: ${angle}`);

    // Scaled identities: 1e-300·I is no singular matrix (its determinant underflows), 1e300·I's distance
    // overflows; both are refused in words, with the nearest rotation offered.
    for (const [k, says] of [['1e-300', /not orthonormal.*determinant is positive, too small/], ['1e300', /so large that its distance/]]) {
      await set([k, 0, 0, 0, k, 0, 0, 0, k]);
      await page.click('#matrix-apply');
      t = await page.$eval('#matrix-notice', (el) => el.textContent);
      assert.match(t, says, k);
      assert.doesNotMatch(t, /singular|orthonormalize: true/, k);
      await page.click('#matrix-force');
      assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000'], k);
      assert.match(await page.$eval('#matrix-notice', (el) => el.textContent), /Replaced by the nearest rotation/, k);
    }
  });
});

test('panels: a norm without overflow, a zero axis for whole turns, no notice left from the input before', async () => {
  await withPage(async (page) => {
    await fill(page, { 'quat-w': '1e308', 'quat-x': '1e308', 'quat-y': '1e308', 'quat-z': '1e308' });
    await page.click('#quat-apply');
    let t = await page.$eval('#quat-notice', (el) => el.textContent);
    assert.match(t, /norm 2 × 1e\+308, not 1/);
    // A field that does not parse: the notice about the quaternion before it goes.
    await page.fill('#quat-w', 'abc');
    await page.click('#quat-apply');
    t = await page.$eval('#quat-notice', (el) => el.textContent);
    assert.doesNotMatch(t, /Normalized/);
    assert.match((await errorFor(page, 'quat-w')).text, /is not a number/);
    // 360° about no axis is the identity, as the library says; 45° is refused.
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '0', 'axis-angle': '360' });
    await page.click('#axis-apply');
    assert.match(await page.$eval('#axis-notice', (el) => el.textContent), /Identity\. A whole number of turns/);
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
    // (The panel now shows the identity's own axis, x: give the zero axis again.)
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '0', 'axis-angle': '45' });
    await page.click('#axis-apply');
    assert.match((await errorFor(page, 'axis-x')).text, /no direction/);
  });
});

test('display precision changes only what is shown', async () => {
  await withPage(async (page) => {
    await fill(page, { 'euler-1': '12.3456789', 'euler-2': '-7.654321', 'euler-3': '100.000001' });
    await page.click('#euler-apply');
    assert.deepEqual(await values(page, EULER), ['12.346', '-7.654', '100.000']);
    await page.selectOption('#precision', '6');
    assert.deepEqual(await values(page, EULER), ['12.345679', '-7.654321', '100.000001']);
    await page.selectOption('#precision', '1');
    await page.selectOption('#precision', 'full');
    const e = (await values(page, EULER)).map(Number);
    [12.3456789, -7.654321, 100.000001].forEach((v, i) => assert.ok(Math.abs(e[i] - v) < 1e-10));
  });
});

test('URL round trip restores the exact rotation and settings', async () => {
  let url, shown;
  await withPage(async (page) => {
    await page.selectOption('#euler-seq', 'zxz');
    await page.selectOption('#euler-units', 'rad');
    await fill(page, { 'euler-1': '0.1', 'euler-2': '2.5', 'euler-3': '-1.2345678901234' });
    await page.click('#euler-apply');
    await page.selectOption('#precision', 'full');
    await page.selectOption('#quat-order', 'xyzw');
    url = page.url();
    shown = await values(page, ALL_FIELDS);
    assert.match(url, /#.*wxyz=/);
    assert.match(url, /seq=zxz/);
    assert.match(url, /units=rad/);
    assert.match(url, /prec=full/);
  });
  for (let i = 0; i < 2; i++) {
    // Open the link in a fresh browser context, twice (a restored page re-links identically).
    await withPage(async (page) => {
      assert.equal(await page.$eval('#euler-seq', (s) => s.value), 'zxz');
      assert.equal(await page.$eval('#euler-units', (s) => s.value), 'rad');
      assert.equal(await page.$eval('#precision', (s) => s.value), 'full');
      assert.equal(await page.$eval('#quat-order', (s) => s.value), 'xyzw');
      assert.deepEqual(await values(page, ALL_FIELDS), shown, 'every field restored exactly');
      const order = await page.$$eval('#quat-fields input', (is) => is.map((i) => i.id));
      assert.deepEqual(order, ['quat-x', 'quat-y', 'quat-z', 'quat-w']);
      assert.equal(page.url(), url);
    }, { hash: new URL(url).hash });
  }
  // A broken link says so and does not throw.
  await withPage(async (page) => {
    const t = await page.$eval('#page-notice', (el) => (el.hidden ? '' : el.textContent));
    assert.match(t, /could not be read/);
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
  }, { hash: '#wxyz=1,abc,0,0&seq=QQQ' });
  // A zero quaternion: named as the link's, not by the library's parameter name.
  await withPage(async (page) => {
    const t = await page.$eval('#page-notice', (el) => (el.hidden ? '' : el.textContent));
    assert.match(t, /\(the quaternion in the link: is zero \(norm 0\)/);
  }, { hash: '#wxyz=0,0,0,0' });
});

test("back and forward show each link's own page: what a link leaves out is the default, not the later page's", async () => {
  await withPage(async (page) => {
    const shown = () => page.evaluate(() => ({
      hash: location.hash,
      settings: ['euler-seq', 'euler-units', 'precision', 'quat-order', 'tool-select', 'frame-from', 'frame-to'].map((id) => document.getElementById(id).value),
      first: document.querySelector('#quat-fields input').id,
    }));
    const a = '#wxyz=1,0,0,0&seq=ZYX&units=deg&prec=3';
    await page.evaluate((h) => { location.hash = h; }, a);
    const atA = await shown();
    assert.deepEqual(atA, { hash: a, settings: ['ZYX', 'deg', '3', 'wxyz', 'unity', 'FLU', 'RUF'], first: 'quat-w' });
    const b = '#wxyz=0,1,0,0&seq=xyz&units=rad&prec=6&qorder=xyzw&tool=ros&from=NED&to=ENU';
    await page.evaluate((h) => { location.hash = h; }, b);
    assert.deepEqual((await shown()).settings, ['xyz', 'rad', '6', 'xyzw', 'ros', 'NED', 'ENU']);
    // (The page's own hashchange listener runs before this later one.)
    const changed = page.evaluate(() => new Promise((resolve) => addEventListener('hashchange', () => resolve(), { once: true })));
    await page.goBack();
    await changed;
    assert.deepEqual(await shown(), atA, "back at the first link: its page, and its entry in the history unchanged");
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
    // A link naming only the rotation opens with the default settings whatever was shown before.
    await page.evaluate((h) => { location.hash = h; }, b);
    await page.evaluate(() => { location.hash = '#wxyz=0,0,1,0'; });
    assert.deepEqual((await shown()).settings, ['ZYX', 'deg', '3', 'wxyz', 'unity', 'FLU', 'RUF']);
  });
});

test("a link naming no rotation opens the identity, not the rotation shown before", async () => {
  await withPage(async (page) => {
    await page.evaluate(() => { location.hash = '#wxyz=0,1,0,0&seq=XYZ'; });
    await page.waitForFunction(() => document.getElementById('euler-seq').value === 'XYZ');
    await page.evaluate(() => { location.hash = '#prec=2'; });
    await page.waitForFunction(() => document.getElementById('precision').value === '2');
    assert.deepEqual(await values(page, QUAT), ['1.00', '0.00', '0.00', '0.00']);
    assert.equal(await page.$eval('#page-notice', (el) => el.hidden), true);
  });
});

test('the link holds no Frames field its reader would refuse: one too long is left out', async () => {
  await withPage(async (page) => {
    // Three numbers of 70 digits, which the card reads: 214 characters, over the link's 200.
    const n = (d) => `${d}.${'0'.repeat(68)}`;
    await page.fill('#frame-vec', `${n(1)}, ${n(2)}, ${n(3)}`);
    await page.fill('#frame-from', `${'F'.repeat(30)}`);
    await page.fill('#frame-vec', '1, 2, 0');
    assert.match(await page.evaluate(() => location.hash), /&vec=1,\+2,\+0/);
    await page.fill('#frame-vec', `${n(1)}, ${n(2)}, ${n(3)}`);
    const hash = await page.evaluate(() => location.hash);
    assert.doesNotMatch(hash, /vec=|from=/, hash);
  });
});

test('the skip link (#panels) and an emptied hash change nothing: not the Compose chain, not the settings, not the link', async () => {
  const link = '#wxyz=0.5,0.5,0.5,0.5&seq=xyz&units=rad&prec=6&qorder=xyzw&tool=ros&f=euler%7EZYX%7Edeg%7E0%7E1,2,3';
  await withPage(async (page) => {
    const shown = () => page.evaluate(() => ({
      hash: location.hash,
      settings: ['euler-seq', 'euler-units', 'precision', 'quat-order', 'tool-select'].map((id) => document.getElementById(id).value),
      factors: [...document.querySelectorAll('#compose-list .f-input')].map((i) => i.value),
    }));
    const before = await shown();
    assert.deepEqual(before, { hash: link, settings: ['xyz', 'rad', '6', 'xyzw', 'ros'], factors: ['1,2,3'] });
    const changed = () => page.evaluate(() => new Promise((resolve) => addEventListener('hashchange', () => resolve(), { once: true })));
    let hashchange = changed();
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.className), 'skip');
    await page.keyboard.press('Enter');
    await hashchange;
    assert.deepEqual(await shown(), before, 'after the skip link');
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'quat-order', 'the skip link still skips');
    hashchange = changed();
    await page.evaluate(() => { location.hash = ''; });
    await hashchange;
    assert.deepEqual(await shown(), before, 'after emptying the hash');
  }, { hash: link });
});

test('dragging on the 3D view changes the quaternion, live, and reset returns to identity', async () => {
  await withPage(async (page) => {
    const canvas = await page.$('#view3d canvas');
    const box = await canvas.boundingBox();
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    const hash0 = new URL(page.url()).hash;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + box.width * 0.1, cy, { steps: 4 });
    const mid = await values(page, QUAT);
    assert.notEqual(mid[0], '1.000', 'panels follow during the drag');
    await page.mouse.move(cx + box.width * 0.2, cy + box.height * 0.05, { steps: 4 });
    await page.mouse.up();
    const q = (await values(page, QUAT)).map(Number);
    assert.ok(q[0] < 0.999, `w changed: ${q}`);
    assert.ok(Math.abs(Math.hypot(...q) - 1) < 2e-3, 'still a unit quaternion');
    assert.notEqual(new URL(page.url()).hash, hash0, 'the link follows the drag');
    const e = await values(page, EULER);
    assert.notDeepEqual(e, ['0.000', '0.000', '0.000']);
    // Keyboard: arrow keys on the focused view rotate too.
    await page.focus('#view3d');
    const before = await values(page, QUAT);
    await page.keyboard.press('ArrowRight');
    assert.notDeepEqual(await values(page, QUAT), before);
    await page.click('#reset');
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000']);
  });
});

test('on a touch screen a vertical swipe over the 3D view scrolls the page and turns nothing; a sideways drag turns the body', async () => {
  await withPage(async (page) => {
    const cdp = await page.context().newCDPSession(page);
    const swipe = async (x0, y0, dx, dy) => {
      const at = (k) => [{ x: x0 + (dx * k) / 10, y: y0 + (dy * k) / 10 }];
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
      for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    await page.evaluate(() => window.scrollTo(0, 60));
    const box = await (await page.$('#view3d canvas')).boundingBox();
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    const hash0 = new URL(page.url()).hash;
    await swipe(cx, cy + 60, 0, -150);
    await page.waitForFunction(() => window.scrollY > 60);
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000'], 'a vertical swipe turns nothing');
    assert.equal(new URL(page.url()).hash, hash0);
    const box2 = await (await page.$('#view3d canvas')).boundingBox();
    await swipe(box2.x + box2.width / 2 - 60, box2.y + box2.height / 2, 120, 10);
    assert.notEqual((await values(page, QUAT))[0], '1.000', 'a sideways drag turns the body');
    assert.notEqual(new URL(page.url()).hash, hash0, 'and the link follows');
  }, { touch: true, viewport: { width: 375, height: 667 } });
});

test('copy buttons copy plain arrays; code snippets match the rotation', async () => {
  await withPage(async (page) => {
    await page.selectOption('#euler-seq', 'XYZ');
    await fill(page, { 'euler-1': '90', 'euler-2': '0', 'euler-3': '0' });
    await page.click('#euler-apply');
    await page.click('#quat-copy');
    await page.waitForFunction(() => /Copied/.test(document.getElementById('status').textContent));
    const clip = await page.evaluate(() => navigator.clipboard.readText());
    const arr = JSON.parse(clip);
    assert.equal(arr.length, 4);
    assert.ok(Math.abs(arr[0] - Math.SQRT1_2) < 1e-15 && Math.abs(arr[1] - Math.SQRT1_2) < 1e-15, clip);
    await page.click('#matrix-copy');
    await page.waitForFunction(() => /matrix/.test(document.getElementById('status').textContent));
    const m = JSON.parse(await page.evaluate(() => navigator.clipboard.readText()));
    assert.equal(m.length, 3);
    assert.ok(Math.abs(m[1][2] + 1) < 1e-15, 'r23 = -1 for 90° about x');

    // Snippets: rotkit, SciPy and three.js all carry the quaternion in x, y, z, w order.
    const code = async (lang) => {
      await page.click(`label:has(> input[name="code-lang"][value="${lang}"])`);
      return page.$eval('#code-snippet', (el) => el.textContent);
    };
    const rk = await code('rotkit');
    assert.match(rk, /Rotation\.fromQuaternion\(\[0\.707106781186547\d*, 0, 0, 0\.707106781186547\d*\]\)/);
    assert.match(rk, /fromEuler\('XYZ', \[90, 0, 0\], \{ degrees: true \}\)/);
    const py = await code('scipy');
    assert.match(py, /Rotation\.from_quat\(\[0\.707\d*, 0, 0, 0\.707\d*\]\)/);
    assert.match(py, /from_euler\('XYZ', \[90, 0, 0\], degrees=True\)/);
    const three = await code('three');
    assert.match(three, /new THREE\.Quaternion\(0\.707\d*, 0, 0, 0\.707\d*\)/);
    assert.match(three, /new THREE\.Euler\(1\.57079632679489\d*, 0, 0, 'XYZ'\)/);
  }, { permissions: ['clipboard-read', 'clipboard-write'] });
});

test('three.js snippet: THREE.Euler built from the snippet equals the page quaternion', async () => {
  const THREE = await import('three');
  await withPage(async (page) => {
    await page.selectOption('#precision', 'full');
    await page.click('label:has(> input[name="code-lang"][value="three"])');
    for (const seq of ['ZYX', 'xyz', 'YXZ', 'zxy']) {
      await page.selectOption('#euler-seq', seq);
      await fill(page, { 'euler-1': '25', 'euler-2': '-40', 'euler-3': '70' });
      await page.click('#euler-apply');
      const text = await page.$eval('#code-snippet', (el) => el.textContent);
      const m = /new THREE\.Euler\(([^,]+), ([^,]+), ([^,]+), '([XYZ]{3})'\)/.exec(text);
      assert.ok(m, text);
      const e = new THREE.Euler(Number(m[1]), Number(m[2]), Number(m[3]), m[4]);
      const tq = new THREE.Quaternion().setFromEuler(e);
      const q = (await values(page, QUAT)).map(Number);
      assert.ok(quatDistance([tq.w, tq.x, tq.y, tq.z], q) < 1e-12, `${seq}: three ${tq.toArray()} vs page ${q}`);
    }
  });
});

test('light and dark, desktop and 360 px: screenshots, and nothing overflows', async () => {
  const shots = [
    { name: 'seed-desktop-dark.png', colorScheme: 'dark', viewport: { width: 1366, height: 900 } },
    { name: 'seed-mobile-360.png', colorScheme: 'light', viewport: { width: 360, height: 780 } },
    { name: 'seed-mobile-360-dark.png', colorScheme: 'dark', viewport: { width: 360, height: 780 } },
  ];
  for (const s of shots) {
    await withPage(async (page) => {
      await fill(page, SEED);
      await page.click('#quat-apply');
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.ok(overflow <= 0, `no horizontal scrolling (${overflow}px) at ${s.viewport.width}px`);
      const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
      if (s.colorScheme === 'dark') assert.match(bg, /rgb\(1\d, 1\d, 2\d\)/, 'dark background');
      await screenshot(page, s.name, { fullPage: true });
    }, { colorScheme: s.colorScheme, viewport: s.viewport });
  }
});

test('every number is shown whole, at every precision and width: none is cut off in its field', async () => {
  // A field shows a number's start: -1.2345678901234567e-300 cut off reads as -1.2345…, and
  // 0.123471 at 6 decimals as 0.1234, another number.
  const hashes = [
    '#wxyz=0.1234567890123,-0.2345678901234,-0.3456789012345,-0.9',
    '#wxyz=0.7071067811865476,-1.2345678901234567e-300,0.1234567890123456,-0.6963642403200189',
  ];
  for (const width of [360, 800, 1180, 1366]) {
    await withPage(async (page) => {
      for (const hash of hashes) {
        await page.evaluate((h) => { location.hash = h; }, hash);
        for (const prec of ['3', '6', '12', 'full']) {
          await page.selectOption('#precision', prec);
          for (const units of ['deg', 'rad']) {
            await page.selectOption('#euler-units', units);
            const cut = await page.$$eval('.fields input', (inputs) => inputs.filter((i) => i.offsetWidth > 0 && i.scrollWidth > i.clientWidth).map((i) => `${i.id} ${i.value}`));
            assert.deepEqual(cut, [], `${width} px, ${prec} decimals, ${units}, ${hash}`);
          }
        }
      }
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.ok(overflow <= 0, `no horizontal scrolling (${overflow}px) at ${width}px`);
    }, { viewport: { width, height: 900 } });
  }
});

/** Paste `text` into the field `id`, as the browser does (a paste event with clipboard data). */
async function pasteInto(page, id, text) {
  await page.evaluate(([id, text]) => {
    const data = new DataTransfer();
    data.setData('text/plain', text);
    document.getElementById(id).dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
  }, [id, text]);
}

test('four numbers pasted into a quaternion field: their order is asked, as Paste anything asks it, never taken from the fields', async () => {
  await withPage(async (page) => {
    // SciPy, ROS and three.js print x, y, z, w: pasted into fields shown W, X, Y, Z.
    await pasteInto(page, 'quat-w', '[0.0, 0.0, 0.7071068, 0.7071068]');
    assert.deepEqual(await values(page, QUAT), ['1.000', '0.000', '0.000', '0.000'], 'nothing is filled before the order is known');
    const question = await page.$eval('#quat-notice', (el) => el.textContent);
    assert.match(question, /^Which order\? Four numbers without names \(0\.0, 0\.0, 0\.7071068, 0\.7071068\): in which order are they\?/);
    // It stays until it is answered: a render of the panels (another setting) keeps it.
    await page.selectOption('#quat-order', 'xyzw');
    await page.selectOption('#quat-order', 'wxyz');
    assert.match(await page.$eval('#quat-notice', (el) => el.textContent), /^Which order\?/);
    await page.click('#quat-notice button:text-is("x, y, z, w (Unity, three.js, ROS, SciPy)")');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707'], '90° about z');
    assert.doesNotMatch(await page.$eval('#quat-notice', (el) => el.textContent), /Which order/);
    // MATLAB's and Eigen's w, x, y, z.
    await pasteInto(page, 'quat-x', '0.7071068 0.7071068 0 0');
    await page.click('#quat-notice button:text-is("w, x, y, z (MATLAB, Eigen)")');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.707', '0.000', '0.000'], '90° about x');
    // Dismissed: the fields are as they were.
    await pasteInto(page, 'quat-x', '1 2 3 4');
    await page.click('#quat-notice button:text-is("Cancel")');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.707', '0.000', '0.000']);
    assert.equal(await page.$eval('#quat-notice', (el) => el.textContent), '');
    // Components named in the text are read by their names, whatever field took them.
    await pasteInto(page, 'quat-w', 'orientation: {x: 0.0, y: 0.0, z: 0.7071068, w: 0.7071068}');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
    // The other panels have no such question: their fields are in the order of their numbers.
    await pasteInto(page, 'euler-1', '10, 20, 30');
    assert.deepEqual(await values(page, EULER), ['10', '20', '30']);
  });
});

test('what was typed but not applied survives a change of Units, Convention or Decimals, and the panel says how Apply will read it', async () => {
  await withPage(async (page) => {
    const notice = (panel) => page.$eval(`#${panel}-notice`, (el) => el.textContent);
    await fill(page, { 'euler-1': '30', 'euler-2': '20', 'euler-3': '10' });
    await page.click('#euler-apply');
    // 1.57 typed for radians, before switching Units to Radians.
    await page.fill('#euler-1', '1.57');
    await page.selectOption('#euler-units', 'rad');
    assert.deepEqual(await values(page, EULER), ['1.57', '0.349', '0.175'], 'the typed field kept, the others in the new unit');
    assert.equal(await notice('euler'), 'Not applied yet. What you typed is kept: Apply Rotation reads the angles as ZYX, in radians.');
    await page.click('#euler-apply');
    near(await pageQuat(page), eulerToQuat('ZYX', [1.57, 20 * Math.PI / 180, 10 * Math.PI / 180]), 1e-3);
    // A convention chosen after typing: the typed angle is read in it.
    await page.fill('#euler-2', '0.5');
    await page.selectOption('#euler-seq', 'XYZ');
    assert.equal((await values(page, EULER))[1], '0.5');
    assert.equal(await notice('euler'), 'Not applied yet. What you typed is kept: Apply Rotation reads the angles as XYZ, in radians.');
    // The axis-angle's angle and a quaternion component, kept across Units and Decimals.
    await page.fill('#axis-angle', '90');
    await page.fill('#quat-x', '0.5');
    await page.selectOption('#euler-units', 'deg');
    await page.selectOption('#precision', '6');
    assert.equal(await page.$eval('#axis-angle', (el) => el.value), '90');
    assert.equal(await page.$eval('#quat-x', (el) => el.value), '0.5');
    assert.equal(await notice('axis'), 'Not applied yet. What you typed is kept: Apply Rotation reads the angle in degrees.');
    assert.equal(await notice('quat'), 'Not applied yet. What you typed is kept: press Apply Rotation to use it.');
    // A field that was not typed in follows the settings.
    assert.match(await page.$eval('#rotvec-x', (el) => el.value), /^-?\d+\.\d{6}$/);
  });
});

test('gimbal lock in ZXZ names the two Z angles apart; a whole turn about an axis is said to be the identity', async () => {
  await withPage(async (page) => {
    await page.selectOption('#euler-seq', 'ZXZ');
    await fill(page, { 'euler-1': '120', 'euler-2': '180', 'euler-3': '33' });
    await page.click('#euler-apply');
    const g = await page.$eval('#gimbal-lock', (el) => el.textContent);
    assert.match(g, /only their difference \(θ₁ − θ₃\) is determined/);
    assert.match(g, /The third angle \(θ₃, about Z\) was set to 0 and the first \(θ₁, about Z\) carries the whole turn\./);
    assert.doesNotMatch(g, /Z − Z|Z, was set to 0 and Z/);
    // Tait-Bryan angles keep their letters.
    await page.selectOption('#euler-seq', 'ZYX');
    await fill(page, { 'euler-1': '10', 'euler-2': '90', 'euler-3': '20' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#gimbal-lock', (el) => el.textContent), /\(Z − X\) is determined.*The third angle, X, was set to 0 and Z carries the whole turn\./);
    // 360° about z: the identity, as the panel's header says, not a re-expressed turn.
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '1', 'axis-angle': '360' });
    await page.click('#axis-apply');
    assert.equal(await page.$eval('#axis-meta', (el) => el.textContent), 'identity: any axis will do');
    assert.equal(await page.$eval('#axis-notice', (el) => el.textContent), 'Identity. A whole number of turns is no rotation at all, whatever the axis.');
    // 400° is 40°, re-expressed as before.
    await fill(page, { 'axis-x': '0', 'axis-y': '0', 'axis-z': '1', 'axis-angle': '400' });
    await page.click('#axis-apply');
    assert.match(await page.$eval('#axis-notice', (el) => el.textContent), /^Re-expressed\./);
  });
});

test("a link's precision is one the Decimals menu offers: more than its most is its most, and said", async () => {
  await withPage(async (page) => {
    assert.equal(await page.$eval('#precision', (el) => el.value), '15');
    assert.equal(await page.$eval('#quat-z', (el) => el.value), '0.382683432365090');
    assert.match(await page.$eval('#page-notice', (el) => el.textContent), /precision 20 is more than the 15 decimals offered: 15 are shown/);
    assert.match(page.url(), /[#&]prec=15(&|$)/);
    assert.deepEqual(await page.$$eval('#precision option', (os) => os.map((o) => o.value)), ['0', '1', '2', '3', '4', '5', '6', '8', '10', '12', '15', 'full']);
  }, { hash: '#wxyz=0.9238795325112867,0,0,0.3826834323650898&prec=20' });
});

/**
 * For each visible select matching `selector`: its width and the width it needs to show its
 * options whole (`which` 'all', or only the 'chosen' one), as the browser sizes a select to them.
 */
function selectFits(page, selector, which) {
  return page.$$eval(selector, (els, which) => els.filter((el) => el.offsetWidth > 0).map((el) => {
    const probe = el.cloneNode(true);
    if (which === 'chosen') [...probe.options].forEach((o, i) => { if (i !== el.selectedIndex) o.remove(); });
    probe.style.cssText = 'position: absolute; visibility: hidden; width: auto; min-width: 0; max-width: none';
    el.parentElement.append(probe);
    const need = probe.getBoundingClientRect().width;
    probe.remove();
    return { id: el.id, width: el.getBoundingClientRect().width, need };
  }), which);
}

test('the convention menus show their options whole at 1280 px, and a Compose row on a 390 px phone gives its width to them', async () => {
  const cut = (fits) => fits.filter((f) => f.width + 0.5 < f.need).map((f) => `${f.id}: ${Math.round(f.width)} px of ${Math.round(f.need)}`);
  for (const colorScheme of ['light', 'dark']) {
    await withPage(async (page) => {
      assert.deepEqual(cut(await selectFits(page, '#euler-seq, #euler-units, #compose-list select, #batch-to-seq', 'all')), []);
      await screenshot(page, `menus-1280-${colorScheme}.png`);
    }, { viewport: { width: 1280, height: 800 }, colorScheme });
    await withPage(async (page) => {
      assert.deepEqual(cut(await selectFits(page, '#euler-seq, #euler-units, #compose-list select', 'chosen')), []);
      // The factor's letter shares the first line with its representation: no column of its own.
      const row = await page.$eval('#compose-list > li:first-child', (li) => {
        const box = (sel) => li.querySelector(sel).getBoundingClientRect();
        const inner = li.getBoundingClientRect().width - 2 * parseFloat(getComputedStyle(li).paddingLeft);
        return { inner, name: box('.factor-name'), rep: box('.f-rep'), seq: box('.f-seq'), input: box('.f-input') };
      });
      assert.ok(Math.abs(row.name.top - row.rep.top) < row.rep.height, 'the letter beside the representation');
      assert.ok(row.seq.width > 0.95 * row.inner, `the convention takes the row (${row.seq.width} of ${row.inner} px)`);
      assert.ok(row.input.left - row.seq.left < 100, 'the numbers are not pushed right by a column for the letter');
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.equal(overflow, 0);
      await page.$eval('#compose', (el) => el.scrollIntoView());
      await screenshot(page, `compose-390-${colorScheme}.png`);
    }, { viewport: { width: 390, height: 844 }, touch: true, colorScheme });
  }
});

test('Apply on untouched fields keeps the rotation exactly: the decimals change only what is shown', async () => {
  // Quaternion.Euler(30, 45, 60) printed with 5 decimals; at 0 decimals the panels show 1, 0, 0, 0.
  const hash = '#wxyz=0.82236,0.39190,0.20056,0.36042';
  for (const [prec, panel] of [['0', 'quat'], ['0', 'euler'], ['0', 'matrix'], ['0', 'axis'], ['0', 'rotvec'], ['3', 'quat'], ['1', 'matrix']]) {
    await withPage(async (page) => {
      const before = await page.evaluate(() => location.hash.split('&')[0]);
      await page.click(`#${panel}-apply`);
      const after = await page.evaluate(() => location.hash.split('&')[0]);
      const link = (h) => h.slice('#wxyz='.length).split(',').map(Number);
      near(link(after), link(before), 1e-12);
      const notice = await page.$eval(`#${panel}-notice`, (el) => el.textContent);
      assert.doesNotMatch(notice, /Normalized|Axis normalized|Rejected|Re-expressed/, `${panel} at ${prec} decimals: ${notice}`);
    }, { hash: `${hash}&prec=${prec}` });
  }
  await withPage(async (page) => {
    // One field edited: that one is read as typed, the others keep their exact values.
    await page.fill('#quat-w', '0.8');
    await page.click('#quat-apply');
    await page.selectOption('#precision', 'full');
    const q0 = [0.82236, 0.39190, 0.20056, 0.36042];
    const n0 = Math.hypot(...q0);
    near(await pageQuat(page), [0.8, ...q0.slice(1).map((v) => v / n0)], 1e-12);
    // The Tool card alike: its fields show Unity's angles and quaternion at 0 decimals.
    await page.selectOption('#precision', '0');
    const link = async () => (await page.evaluate(() => location.hash.split('&')[0])).slice('#wxyz='.length).split(',').map(Number);
    const before = await link();
    for (const form of ['euler', 'quat']) {
      await page.click(`#tool-${form}-apply`);
      near(await link(), before, 1e-12);
    }
  }, { hash: `${hash}&prec=0` });
});

test('Apply on untouched angles warns about no unit; a field retyped with the text it shows reads as typed', async () => {
  // ZYX (0.5°, 1.2°, 0.3°): typed, small fractional angles look like radians.
  const q = eulerToQuat('ZYX', [0.5, 1.2, 0.3].map((d) => d * Math.PI / 180));
  await withPage(async (page) => {
    for (const [button, notice] of [['#euler-apply', '#euler-notice'], ['#tool-euler-apply', '#tool-notice']]) {
      await page.click(button);
      assert.doesNotMatch(await page.$eval(notice, (el) => el.textContent), /Radians\?/, button);
    }
  }, { hash: `#wxyz=${q.join(',')}&seq=ZYX&units=deg&prec=3` });
  await withPage(async (page) => {
    // At 0 decimals the 0.4° shows as "0": typing "0" over it means 0.
    await page.fill('#euler-1', '0');
    await page.click('#euler-apply');
    await page.selectOption('#precision', 'full');
    near(await pageQuat(page), [1, 0, 0, 0], 1e-15);
  }, { hash: `#wxyz=${eulerToQuat('ZYX', [0.4 * Math.PI / 180, 0, 0]).join(',')}&seq=ZYX&units=deg&prec=0` });
});

test('inside the gimbal-lock band the notice says how far the angles shown are from the rotation; a huge rotation vector warns', async () => {
  const q = eulerToQuat('ZYX', [0.3, Math.PI / 2 - 1e-7, 0.5]);
  await withPage(async (page) => {
    const lock = await page.$eval('#gimbal-lock', (el) => el.textContent);
    assert.doesNotMatch(lock, /describe the same rotation/);
    const d = Number(/the angles shown give a rotation ([\d.e+-]+) rad from this one, not exactly it/.exec(lock)?.[1]);
    assert.ok(d > 1e-8 && d < 1e-7, lock);
  }, { hash: `#wxyz=${q.join(',')}&seq=ZYX&units=rad&prec=full` });
  await withPage(async (page) => {
    // Exactly at the lock it is exact.
    await fill(page, { 'euler-1': '30', 'euler-2': '90', 'euler-3': '0' });
    await page.click('#euler-apply');
    assert.match(await page.$eval('#gimbal-lock', (el) => el.textContent), /Other pairs with the same difference describe the same rotation\.$/);
    // |(1e20, 1e20, 0)°| has neighbours 16384° apart: the angle is the rounding's.
    await fill(page, { 'rotvec-x': '1e20', 'rotvec-y': '1e20', 'rotvec-z': '0' });
    await page.click('#rotvec-apply');
    const warn = await page.$eval('#rotvec-notice .notice.warn', (el) => el.textContent);
    assert.match(warn, /^Imprecise\. Its length, 1\.41421e\+20°, is a double-precision number whose neighbours are 16384° apart: more than a quarter turn/);
    // An ordinary long vector does not warn, nor a huge one along an axis, whose length is exact.
    for (const x of ['3600', '1e20']) {
      await fill(page, { 'rotvec-x': x, 'rotvec-y': '0', 'rotvec-z': '0' });
      await page.click('#rotvec-apply');
      assert.equal(await page.$$eval('#rotvec-notice .notice.warn', (els) => els.length), 0, x);
    }
  });
});

test("the three.js snippet runs as it is, with three.js's own module, and gives the current rotation", async () => {
  const THREE = await import('three');
  await withPage(async (page) => {
    await page.click('label:has(input[name=code-lang][value=three])');
    const code = await page.$eval('#code-snippet', (el) => el.textContent);
    // The import is the one line a module needs; the rest runs as written.
    const body = code.replace(/^import \* as THREE from 'three';\n/, '');
    const run = new Function('THREE', `${body}\nreturn { q: object.quaternion, e };`);
    const { q, e } = run(THREE);
    near([q.w, q.x, q.y, q.z], [0.82236, 0.39190, 0.20056, 0.36042], 1e-4);
    const qe = new THREE.Quaternion().setFromEuler(e);
    near([qe.w, qe.x, qe.y, qe.z], [q.w, q.x, q.y, q.z], 1e-12);
  }, { hash: '#wxyz=0.82236,0.39190,0.20056,0.36042' });
});
