// The Compose card: a product of rotations typed in any representation, checked against
// quaternion products computed here (helpers.mjs, not rotkit).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  pageFixture, values, screenshot,
  QUAT, qmul, eulerToQuat, quatDistance, quatAngle,
} from './helpers.mjs';

const DEG = Math.PI / 180;
const S = Math.SQRT1_2;
/** [w, x, y, z] of a turn by `deg` degrees about a unit axis. */
const turn = (axis, deg) => [Math.cos(deg * DEG / 2), ...axis.map((a) => a * Math.sin(deg * DEG / 2))];
const conj = ([w, x, y, z]) => [w, -x, -y, -z];

const { withPage } = pageFixture();

const row = (i) => `#compose-list > li:nth-child(${i})`;
const setFactor = async (page, i, text, rep) => {
  if (rep) await page.selectOption(`${row(i)} .f-rep`, rep);
  await page.fill(`${row(i)} .f-input`, text);
};
/** The product as [w, x, y, z] at full precision, or null when there is none. */
const product = (page) => page.$eval('#compose-product', (el) => (el.dataset.wxyz ? el.dataset.wxyz.split(',').map(Number) : null));
const text = (page, sel) => page.$eval(sel, (el) => el.textContent);
const near = (a, b, tol = 1e-12) => assert.ok(quatDistance(a, b) < tol, `${a} ≉ ${b} (distance ${quatDistance(a, b)})`);

test('two 90° turns: Rz(90°) · Rx(90°) is 120° about (1, 1, 1), as the quaternion product says', async () => {
  await withPage(async (page) => {
    // The default chain: A = intrinsic ZYX (30°, 20°, 10°), B = 90° about x.
    near(await product(page), qmul(eulerToQuat('ZYX', [30 * DEG, 20 * DEG, 10 * DEG]), turn([1, 0, 0], 90)));
    await setFactor(page, 1, '90, 0, 0');
    const expected = qmul(turn([0, 0, 1], 90), turn([1, 0, 0], 90));
    near(expected, [0.5, 0.5, 0.5, 0.5], 1e-15);
    near(await product(page), expected);
    assert.equal(await text(page, '#compose-quat'), 'w, x, y, z = 0.500, 0.500, 0.500, 0.500');
    assert.equal(await text(page, '#compose-matrix'), '[0.000, 0.000, 1.000]\n[1.000, 0.000, 0.000]\n[0.000, 1.000, 0.000]');
    assert.equal(await text(page, '#compose-axis'), 'axis 0.577, 0.577, 0.577, angle 120.000°');
    assert.equal(await text(page, '#compose-euler'), 'ZYX 90.000°, 0.000°, 90.000°');
    assert.equal(await text(page, '#compose-rotvec'), '69.282°, 69.282°, 69.282°');
    // The page's settings apply: quaternion order, convention, decimals.
    await page.selectOption('#quat-order', 'xyzw');
    await page.selectOption('#euler-seq', 'xyz');
    await page.selectOption('#precision', '1');
    assert.equal(await text(page, '#compose-quat'), 'x, y, z, w = 0.5, 0.5, 0.5, 0.5');
    assert.match(await text(page, '#compose-euler'), /^xyz /);
    // Use as current rotation fills the main panels.
    await page.selectOption('#precision', 'full');
    await page.click('#compose-use');
    near((await values(page, QUAT)).map(Number).slice(0, 4), [0.5, 0.5, 0.5, 0.5], 1e-15);
    assert.match(await text(page, '#quat-notice'), /product A · B from Compose/);
  });
});

test('every representation and convention, pasted forms and pi multiples, against the reference', async () => {
  await withPage(async (page) => {
    for (let i = 0; i < 3; i++) await page.click('#compose-add');
    // A: extrinsic zyx in radians with pi; B: a quaternion x, y, z, w by names (ROS YAML);
    // C: a NumPy 3x3; D: a rotation vector; E: a quaternion w, x, y, z (not unit).
    await page.selectOption(`${row(1)} .f-rep`, 'euler');
    await page.selectOption(`${row(1)} .f-seq`, 'zyx');
    await page.selectOption(`${row(1)} .f-units`, 'rad');
    await setFactor(page, 1, 'pi/2, 0.3, -pi/6');
    await setFactor(page, 2, 'orientation: {x: 0.0, y: 0.0, z: 0.7071067811865476, w: 0.7071067811865476}', 'quat-xyzw');
    await setFactor(page, 3, 'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])', 'matrix');
    await setFactor(page, 4, '0, 90, 0', 'rotvec');
    await setFactor(page, 5, '2, 0, 0, 2', 'quat-wxyz');
    const expected = [
      eulerToQuat('zyx', [Math.PI / 2, 0.3, -Math.PI / 6]),
      [S, 0, 0, S],
      turn([0, 0, 1], 90),
      turn([0, 1, 0], 90),
      turn([0, 0, 1], 90),
    ].reduce(qmul);
    near(await product(page), expected, 1e-12);
    assert.match(await text(page, `${row(2)} .f-note`), /read by component names/);
    assert.match(await text(page, `${row(5)} .f-note`), /norm 2.82843: normalized/);
    assert.equal(await page.$$eval('#compose-list [aria-invalid="true"]', (l) => l.length), 0);
  });
});

test('the inverse toggle, reordering, adding up to 8 and removing down to 1', async () => {
  await withPage(async (page) => {
    await setFactor(page, 1, '90, 0, 0');
    const rz = turn([0, 0, 1], 90), rx = turn([1, 0, 0], 90);
    await page.click(`${row(2)} .f-inv`);
    assert.equal(await page.$eval(`${row(2)} .f-inv`, (b) => b.getAttribute('aria-pressed')), 'true');
    assert.equal(await text(page, `${row(2)} .factor-name`), 'B⁻¹');
    near(await product(page), qmul(rz, conj(rx)));
    assert.match(await text(page, '#compose-order'), /^v′ = A · B⁻¹ v/);
    await page.click(`${row(2)} .f-inv`);
    near(await product(page), qmul(rz, rx));

    // Move A down: the axis-angle turn is now first, and the product is Rx · Rz.
    await page.click(`${row(1)} .f-down`);
    assert.equal(await page.$eval(`${row(1)} .f-rep`, (s) => s.value), 'axisangle');
    assert.equal(await page.$eval(`${row(2)} .f-input`, (s) => s.value), '90, 0, 0');
    near(await product(page), qmul(rx, rz));
    assert.ok(quatDistance(qmul(rx, rz), qmul(rz, rx)) > 0.5, 'the order matters');
    assert.equal(await page.evaluate(() => document.activeElement.className), 'btn small f-up', 'focus stays on the moved factor (its other move button, at the end)');
    await page.click(`${row(2)} .f-up`);
    near(await product(page), qmul(rz, rx));

    for (let i = 0; i < 6; i++) await page.click('#compose-add');
    assert.equal(await page.$$eval('#compose-list > li', (l) => l.length), 8);
    assert.equal(await page.$eval('#compose-add', (b) => b.disabled), true);
    near(await product(page), qmul(rz, rx), 1e-15); // identities added
    assert.match(await text(page, '#compose-order'), /^v′ = A · B · C · D · E · F · G · H v .*H is applied first, then G, then F, then E, then D, then C, then B, then A, each about the fixed world axes/);
    for (let i = 0; i < 7; i++) await page.click(`${row(1)} .f-remove`);
    assert.equal(await page.$$eval('#compose-list > li', (l) => l.length), 1);
    assert.equal(await page.$eval(`${row(1)} .f-remove`, (b) => b.disabled), true);
    near(await product(page), [1, 0, 0, 0], 1e-15);

    // "current" fills a factor with the page's rotation.
    await page.fill('#axis-x', '0'); await page.fill('#axis-y', '1'); await page.fill('#axis-z', '0'); await page.fill('#axis-angle', '60');
    await page.click('#axis-apply');
    await page.click(`${row(1)} .f-cur`);
    assert.equal(await page.$eval(`${row(1)} .f-rep`, (s) => s.value), 'quat-wxyz');
    near(await product(page), turn([0, 1, 0], 60));
  });
});

test('the order of application is said precisely', async () => {
  await withPage(async (page) => {
    await page.click('#compose-add');
    assert.equal(await text(page, '#compose-order'),
      'v′ = A · B · C v (active rotations of column vectors): C is applied first, then B, then A, each about the fixed world axes. ' +
      'Equivalently, in the body frame, read left to right: first A about the world axes, then B about the body’s axes as A left them, ' +
      'then C about the body’s axes as A · B left them.');
    // And it is what the product does to a vector: A = 90° about z, B = 90° about x.
    // x̂ under B (first, world x) stays x̂, then A turns it to ŷ: the product's first column is ŷ.
    await setFactor(page, 1, '90, 0, 0');
    assert.equal(await text(page, '#compose-matrix'), '[0.000, 0.000, 1.000]\n[1.000, 0.000, 0.000]\n[0.000, 1.000, 0.000]');
  });
});

test('a bad factor is marked and no product is shown', async () => {
  await withPage(async (page) => {
    const cases = [
      [2, '1, 0, 0, abc', 'axisangle', /“abc” is not a number/],
      [2, '1, 0', 'axisangle', /Expected 4 numbers \(axis x, y, z, angle \(°\)\), found 2/],
      [2, '1,5, 0, 0', 'euler', /“1,5”: use a point for decimals, e\.g\. 1\.5/],
      [2, '90, 0, 0x', 'euler', /“0x” is not a number/],
      [2, '1 0 0  0 1 0  0 0 -1', 'matrix', /reflection/],
      [2, '1 0 0  0 2 0  0 0 1', 'matrix', /too far from a rotation/i],
      [2, '0, 0, 0, 0', 'quat-wxyz', /zero/i],
      [2, '0, 0, 0, 90', 'axisangle', /zero axis/i],
      [2, '', 'rotvec', /Empty/],
      [2, 'x: 0, y: 0, z: 1, w: 0', 'euler', /choose Quaternion/],
    ];
    for (const [i, t, rep, message] of cases) {
      await setFactor(page, i, t, rep);
      const state = await page.$eval(row(i), (li) => {
        const input = li.querySelector('.f-input');
        const err = document.getElementById(input.getAttribute('aria-describedby'));
        return { invalid: input.getAttribute('aria-invalid'), bad: li.classList.contains('bad'), err: err?.textContent, shown: !!err && err.offsetParent !== null };
      });
      assert.equal(state.invalid, 'true', t);
      assert.ok(state.bad && state.shown, t);
      assert.match(state.err, message, t);
      assert.equal(await product(page), null, `${t}: no product`);
      assert.match(await text(page, '#compose-status'), /No product: factor B is not a rotation/);
      assert.equal(await text(page, '#compose-quat'), '—');
      assert.equal(await page.$eval('#compose-use', (b) => b.disabled), true);
      assert.equal(await page.$eval(`${row(1)} .f-input`, (el) => el.getAttribute('aria-invalid')), null, 'A stays valid');
    }
    await setFactor(page, 1, 'nope');
    assert.match(await text(page, '#compose-status'), /factors A, B are not a rotation/);
    await setFactor(page, 1, '90, 0, 0', 'euler');
    await setFactor(page, 2, '1, 0, 0, 90', 'axisangle');
    near(await product(page), [0.5, 0.5, 0.5, 0.5]);
    assert.equal(await page.$eval('#compose-use', (b) => b.disabled), false);
    assert.equal(await text(page, '#compose-status'), '');
  });
});

test('why the inverse of ZYX (30°, 20°, 10°) is not ZYX (−30°, −20°, −10°), with the numbers', async () => {
  await withPage(async (page) => {
    await setFactor(page, 1, '30, 20, 10');
    const a = eulerToQuat('ZYX', [30, 20, 10].map((x) => x * DEG));
    const naive = eulerToQuat('ZYX', [-30, -20, -10].map((x) => x * DEG));
    const gap = quatAngle(naive, conj(a));
    assert.ok(gap > 0.2, 'the negated angles are far from the inverse');
    near(eulerToQuat('XYZ', [-10, -20, -30].map((x) => x * DEG)), conj(a), 1e-15);
    const box = await text(page, '#compose-euler-inverse');
    assert.ok(box.startsWith('Why A⁻¹ is not the negated Euler angles. A = intrinsic ZYX (30.000°, 20.000°, 10.000°)'), box);
    assert.ok(box.includes(`ZYX (-30.000°, -20.000°, -10.000°), is not the inverse but another rotation, ${Number((gap / DEG).toPrecision(6))}° away from it.`), box);
    assert.ok(box.includes('XYZ (-10.000°, -20.000°, -30.000°) (rotkit confirms it)'), box);
    assert.equal(Number(await page.$eval('#compose-euler-inverse', (el) => el.dataset.gap)).toFixed(12), gap.toFixed(12));
    // The inverse in ZYX itself, as shown, is the inverse (to the 3 decimals shown).
    const m = /which in ZYX itself is \((-?[\d.]+)°, (-?[\d.]+)°, (-?[\d.]+)°\)/.exec(box);
    assert.ok(m, box);
    assert.ok(quatAngle(eulerToQuat('ZYX', m.slice(1, 4).map((x) => Number(x) * DEG)), conj(a)) < 1e-4);
    // Extrinsic: zyx (a, b, c) inverts as xyz (−c, −b, −a).
    await page.selectOption(`${row(1)} .f-seq`, 'zyx');
    assert.match(await text(page, '#compose-euler-inverse'), /extrinsic zyx .* xyz \(-10\.000°, -20\.000°, -30\.000°\) \(rotkit confirms it\)/);
    // One non-zero angle: negating works, and the page says why.
    await page.selectOption(`${row(1)} .f-seq`, 'ZYX');
    await setFactor(page, 1, '40, 0, 0');
    assert.match(await text(page, '#compose-euler-inverse'), /the inverse here only because these turns commute/);
    // No Euler factor: factor A in the page's convention.
    await setFactor(page, 1, '0, 0, 1, 90', 'axisangle');
    assert.match(await text(page, '#compose-euler-inverse'), /A = intrinsic ZYX \(90\.000°, 0\.000°, 0\.000°\)/);
  });
});

test('the card at 360 px in dark mode fits the width', async () => {
  await withPage(async (page) => {
    await page.click('#compose-add');
    await setFactor(page, 3, '1 0 0 0 1 0 0 0 -1', 'matrix');
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.equal(overflow, 0, 'no horizontal scrolling');
    const wide = await page.$$eval('#compose *', (els) => els.filter((e) => e.getBoundingClientRect().right > document.documentElement.clientWidth + 0.5).map((e) => e.className || e.tagName));
    assert.deepEqual(wide, []);
    await screenshot(page, 'compose-360-dark.png', { fullPage: false, clip: undefined });
  }, { viewport: { width: 360, height: 800 }, colorScheme: 'dark' });
});

test('the link keeps the factors: a copied link restores them, a bad one is reported', async () => {
  let hash;
  const rz = turn([0, 0, 1], 90), rx = turn([1, 0, 0], 90);
  await withPage(async (page) => {
    // The default factors stay out of the link.
    assert.doesNotMatch(await page.evaluate(() => location.hash), /[#&]f=/);
    await setFactor(page, 1, '90, 0, 0');
    await page.click(`${row(2)} .f-inv`);
    await page.click('#compose-add');
    // A text with the link's own separator and characters a URL escapes (not a rotation: the
    // link keeps what was typed, as it is).
    await setFactor(page, 3, '[1, 0, 0, 0] ~ & # %', 'quat-wxyz');
    assert.equal(await product(page), null);
    hash = await page.evaluate(() => location.hash);
    assert.equal(new URLSearchParams(hash.slice(1)).getAll('f').length, 3);
  });
  await withPage(async (page) => {
    assert.equal(await page.$$eval('#compose-list > li', (l) => l.length), 3);
    assert.equal(await text(page, `${row(2)} .factor-name`), 'B⁻¹');
    assert.equal(await page.$eval(`${row(3)} .f-input`, (el) => el.value), '[1, 0, 0, 0] ~ & # %');
    // The third factor's text is not 4 numbers: the card says so, as for a typed one.
    assert.equal(await product(page), null);
    await setFactor(page, 3, '1, 0, 0, 0');
    near(await product(page), qmul(rz, conj(rx)));
    assert.equal(await page.$eval('#page-notice', (el) => el.hidden), true);
  }, { hash });
  const bad = `#f=euler~ZYX~deg~0~90, 0, 0&f=spin~ZYX~deg~0~1&f=euler~ZZZ~deg~0~1, 2, 3&f=euler~ZYX~deg~0~${'1'.repeat(10001)}&qorder=zzzz`;
  await withPage(async (page) => {
    assert.equal(await page.$$eval('#compose-list > li', (l) => l.length), 1);
    near(await product(page), rz);
    assert.match(await text(page, '#page-notice'), /Compose factor 2 in the link is not of the form .*Compose factor 3 in the link/);
    assert.match(await text(page, '#page-notice'), /qorder must be wxyz or xyzw; .*Compose factor 4 in the link is longer than 10000 characters/);
    // A hash changed while the page is open is applied too.
    await page.evaluate(() => { location.hash = '#f=rotvec~ZYX~deg~0~0, 0, 90&f=axisangle~ZYX~rad~1~1, 0, 0, pi/2'; });
    await page.waitForFunction(() => document.querySelectorAll('#compose-list > li').length === 2);
    near(await product(page), qmul(rz, conj(rx)));
  }, { hash: bad });
});

test('a factor with decimal commas says so, miscounted or not; one over the length cap says the cap', async () => {
  const { factorNumbers } = await import('../../www/compose.js');
  assert.deepEqual(factorNumbers('1,5, 2, 3', 'euler'), { ok: false, message: '“1,5”: use a point for decimals, e.g. 1.5.' });
  // Once read as (45, 0, 5): the count happened to be right.
  assert.deepEqual(factorNumbers('45 0,5', 'euler'), { ok: false, message: '“0,5”: use a point for decimals, e.g. 0.5.' });
  assert.deepEqual(factorNumbers('45 0,5 1', 'euler'), { ok: false, message: '“0,5”: use a point for decimals, e.g. 0.5.' });
  assert.deepEqual(factorNumbers('0,1,2', 'euler'), { ok: true, values: [0, 1, 2] });
  assert.deepEqual(factorNumbers('1, 2', 'euler'), { ok: false, message: 'Expected 3 numbers, found 2.' });
  assert.deepEqual(factorNumbers('30,20', 'euler'), { ok: false, message: 'Expected 3 numbers, found 2.' }, 'commas alone, one short: no decimal-comma hint');
  assert.deepEqual(factorNumbers('1'.repeat(10001), 'euler'), { ok: false, message: 'Too long: a factor has at most 10000 characters.' });
});

test('a factor with arithmetic, a malformed number or foreign digits is refused, never read as other numbers', async () => {
  const { factorNumbers } = await import('../../www/compose.js');
  // Each was read as numbers of the right count: (90, 45, 0), (180, -45, 0), (1.5, 0.3, 0), (2024, -1, -5).
  for (const text of ['90+45, 0', '180-45 0', '1.5.3, 0', '2024-01-05', '4\u200b5, 10', '45, \uff19\uff10']) {
    assert.equal(factorNumbers(text, 'euler').ok, false, text);
  }
  // Said as what they are, not only "not a number" (the invisible character shown).
  assert.match(factorNumbers('4\u200b5, 10, 20', 'euler').message, /^“4·5” holds an invisible character \(U\+200B/);
  assert.match(factorNumbers('45, \uff19\uff10, 0', 'euler').message, /^“\uff19\uff10” has digits other than 0–9/);
  assert.deepEqual(factorNumbers('0.5-0.5i+0.5j-0.5k', 'quat-wxyz'), { ok: true, values: [0.5, -0.5, 0.5, -0.5], byName: true });
});

test('a factor whose angles look like the other unit says so, as the Euler panel does', async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { factorRotation } = await import('../../www/compose.js');
  const notes = (rep, units, text) => factorRotation(rk, { rep, units, seq: 'ZYX', text }).notes;
  const piNote = 'π is the number 3.14159… here, so pi/2 is 1.571°: for radians, choose rad';
  assert.deepEqual(notes('euler', 'deg', 'pi/2, 0, 0'), [piNote]);
  assert.deepEqual(notes('euler', 'deg', '90, pi/4, 0'), [piNote], 'π beside an angle beyond 2π, which alone would not warn');
  assert.deepEqual(notes('axisangle', 'deg', '0, 0, 1, π/2'), [piNote]);
  assert.deepEqual(notes('euler', 'rad', 'pi/2, 0, 0'), []);
  assert.deepEqual(notes('axisangle', 'deg', 'pi, 0, 1, 90'), [], 'π in an axis component is no angle');
  assert.deepEqual(notes('euler', 'deg', '0.1, 0.2, 0.3'), ['these look like radians, but the units are degrees']);
  assert.deepEqual(notes('axisangle', 'deg', '0, 0, 1, 1.5708'), ['these look like radians, but the units are degrees']);
  assert.deepEqual(notes('rotvec', 'rad', '0, 0, 90'), ['these look like degrees, but the units are radians']);
  assert.deepEqual(notes('euler', 'deg', '90, 0, 0'), []);
  assert.deepEqual(notes('quat-wxyz', 'deg', '0.5, 0.5, 0.5, 0.5'), []);
});

test("a quaternion factor's norm is shown with the digits that tell it from 1", async () => {
  const rk = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { factorRotation } = await import('../../www/compose.js');
  const notes = (text) => factorRotation(rk, { rep: 'quat-wxyz', units: 'deg', seq: 'ZYX', text }).notes;
  // Its norm is 1.0000000266: "norm 1" would say it needed no normalizing.
  assert.deepEqual(notes('0, 0, 0.7071068, 0.7071068'), ['norm 1.00000003: normalized']);
  assert.deepEqual(notes('1, 1, 0, 0'), ['norm 1.41421: normalized']);
  assert.deepEqual(notes('0, 0, 0.7071067811865476, 0.7071067811865476'), []);
});
