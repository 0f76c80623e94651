// "Which convention is this?": a Unity printout is recognised (intrinsic YXZ shown x, y, z,
// degrees, quaternion x, y, z, w, the Unity preset by name), numbers no convention explains
// say so with the rounding, a single-axis turn is flagged ambiguous, bad input is refused in
// words, and "use this" loads the rotation with that convention selected. Screenshots of the
// card at 360 px, light and dark.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pageFixture, values, QUAT, EULER, OUT, eulerToQuat, quatDistance } from './helpers.mjs';

const { withPage } = pageFixture();

const UNITY_ANGLES = '30, 45, 60';
// Quaternion.Euler(30, 45, 60).ToString("F5"): x, y, z, w.
const UNITY_QUAT = '(0.39190, 0.20056, 0.36042, 0.82236)';

async function find(page, angles, expected) {
  await page.fill('#finder-angles', angles);
  await page.fill('#finder-expected', expected);
  await page.click('#finder-run');
  return {
    status: await page.$eval('#finder-status', (el) => el.textContent),
    items: await page.$$eval('#finder-list > li', (els) => els.map((el) => el.innerText)),
  };
}

test('a Unity printout: the one convention, in words, with the Unity preset; then "use this"', async () => {
  await withPage(async (page) => {
    const r = await find(page, UNITY_ANGLES, UNITY_QUAT);
    // The status and the card count the same ways: the ones besides the one shown.
    assert.match(r.status, /^One convention reproduces these numbers \(rounding angles exact, quaternion components ±5e-6\); 3 other equivalent ways to say it are listed under it\./);
    assert.equal(r.items.length, 1);
    const item = r.items[0];
    assert.match(item, /^YXZ intrinsic Y-X-Z \(pitch, roll, yaw\), shown as roll, pitch, yaw/);
    assert.match(item, /degrees · quaternion x, y, z, w · active/);
    assert.match(item, /Residual [\d.e-]+ rad \([\d.e-]+°\), within [\d.e-]+ rad/);
    assert.match(item, /Tools: Unity\n/);
    assert.match(item, /\n3 other equivalent ways to say it\n/);
    assert.equal(await page.$$eval('#finder-list details li', (l) => l.length), 3);
    const open = await page.$eval('#finder-list details', (d) => { d.open = true; return d.innerText; });
    assert.match(open, /zxy extrinsic Z-X-Y \(yaw, roll, pitch\), shown as roll, pitch, yaw/);

    await page.click('#finder-list .finder-use');
    assert.equal(await page.$eval('#euler-seq', (el) => el.value), 'YXZ');
    assert.equal(await page.$eval('#euler-units', (el) => el.value), 'deg');
    assert.equal(await page.$eval('#quat-order', (el) => el.value), 'xyzw');
    // The Euler panel, in sequence order (y, x, z), shows Unity's angles.
    assert.deepEqual(await values(page, EULER), ['45.000', '30.000', '60.000']);
    const q = (await values(page, QUAT)).map(Number); // w, x, y, z fields
    const want = eulerToQuat('YXZ', [45, 30, 60].map((d) => d * Math.PI / 180));
    assert.ok(quatDistance(q, want) < 1e-3, String(q));
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /From “Which convention is this\?”/);
  });
});

test('nothing matches, ambiguous input, and refusals in words', async () => {
  await withPage(async (page) => {
    let r = await find(page, '10, 20, 30', '0.1234, 0.2345, 0.3456, 0.9012');
    assert.match(r.status, /^Nothing matches within the rounding \(angles exact, quaternion components ±5e-5\)/);
    assert.equal(r.items.length, 0);

    // MATLAB eul2quat([0 pi/2 0]) = 0.7071 0 0.7071 0: a quarter turn about y.
    r = await find(page, '0 pi/2 0', '0.7071 0 0.7071 0');
    assert.match(r.status, /^\d+ conventions that differ in general all reproduce these numbers .*they do not decide/);
    assert.ok(r.items.length === 9 && /^… and \d+ more conventions\.$/.test(r.items[8]), r.items.at(-1));
    assert.equal(await page.$$eval('#finder-list .btn.primary', (els) => els.length), 0, 'no answer is singled out');
    // MATLAB's own convention is listed (tools' conventions first when the numbers do not decide).
    const matlab = r.items.findIndex((t) => /^ZYX intrinsic Z-Y-X \(yaw, pitch, roll\), shown in that order\s+radians · quaternion w, x, y, z · active/.test(t));
    assert.ok(matlab >= 0 && matlab < 3, String(matlab));
    assert.match(r.items[matlab], /Tools: MATLAB \(eul2quat\), Eigen \(eulerAngles\(2, 1, 0\)\), Aerospace \(NED, yaw-pitch-roll\)/);
    assert.match(r.status, /Those of known tools are listed first\.$/);

    // A matrix: ROS-style rotation about z by 90°, as NumPy prints it.
    r = await find(page, '0, 0, 90', 'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])');
    assert.ok(r.items.length > 1);
    assert.match(r.items[0], /matrix for column vectors|transposed matrix/);

    r = await find(page, '1, 2', UNITY_QUAT);
    assert.match(r.status, /^Angles: found 2 numbers/);
    r = await find(page, '30', UNITY_QUAT);
    assert.match(r.status, /^Angles: found 1 number;/);
    r = await find(page, '1, 2, abc', UNITY_QUAT);
    assert.match(r.status, /^Angles: /);
    r = await find(page, UNITY_ANGLES, '1 2 3');
    assert.match(r.status, /^Found 3 numbers where the quaternion or matrix goes/);
    r = await find(page, UNITY_ANGLES, '0 0 0 0');
    assert.match(r.status, /^The quaternion or matrix: is zero/);
    r = await find(page, UNITY_ANGLES, '1 0 0 0 1 0 0 0 -1');
    assert.match(r.status, /^The quaternion or matrix: not a rotation/);
    r = await find(page, UNITY_ANGLES, '<img src=x onerror=alert(1)>');
    assert.match(r.status, /^Found 1 number:/);
    assert.equal(await page.$$eval('#finder img', (els) => els.length), 0);
  });
});

for (const colorScheme of ['light', 'dark']) {
  test(`the card at 360 px, ${colorScheme}`, async () => {
    await withPage(async (page) => {
      await find(page, UNITY_ANGLES, UNITY_QUAT);
      await page.$eval('#finder-list details', (d) => { d.open = true; });
      const card = await page.$('#finder');
      await card.scrollIntoViewIfNeeded();
      fs.mkdirSync(OUT, { recursive: true });
      await card.screenshot({ path: path.join(OUT, `finder-360-${colorScheme}.png`) });
      // Nothing wider than the screen.
      const wide = await page.$$eval('#finder *', (els) => els.filter((el) => el.getBoundingClientRect().right > document.documentElement.clientWidth + 0.5).map((el) => el.tagName + '.' + el.className));
      assert.deepEqual(wide, []);
      await find(page, '0 pi/2 0', '0.7071 0 0.7071 0');
      await card.screenshot({ path: path.join(OUT, `finder-360-${colorScheme}-ambiguous.png`) });
    }, { colorScheme, viewport: { width: 360, height: 800 } });
  });
}

test("Unreal Engine's FRotator, which negates pitch and roll, is found, its ToString() labels read; Use this says what became of the angles", async () => {
  await withPage(async (page) => {
    // FRotator(30, 45, 60).Quaternion(), printed by FQuat::ToString().
    const fquat = 'X=-0.36042 Y=-0.39190 Z=0.20056 W=0.82236';
    for (const angles of ['30, 45, 60', 'P=30.000000 Y=45.000000 R=60.000000']) {
      const r = await find(page, angles, fquat);
      assert.match(r.status, /^One convention reproduces these numbers/, angles);
      assert.match(r.items[0], /^ZYX intrinsic Z-Y-X \(yaw, pitch, roll\), shown as pitch, yaw, roll\s+degrees · quaternion x, y, z, w · active · Pitch and Roll negated, as Unreal Engine does/);
      assert.match(r.items[0], /Tools: Unreal Engine/);
    }
    await page.click('#finder-list .finder-use');
    assert.deepEqual(await values(page, EULER), ['45.000', '-30.000', '-60.000']);
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /The angles pasted \(30, 45, 60\) were put in sequence order, Pitch and Roll negated, as Unreal Engine does: \(45, -30, -60\)\./);
    // Labels and degree signs, as tools and people write angles.
    for (const angles of ['30°, 45°, 60°', 'x: 30, y: 45, z: 60']) {
      const u = await find(page, angles, UNITY_QUAT);
      assert.match(u.status, /^One convention reproduces these numbers/, angles);
      assert.match(u.items[0], /Tools: Unity/);
    }
  });
});

test("three.js's own matrix printout (its elements, column by column) is three.js's, with or without the key", async () => {
  await withPage(async (page) => {
    // new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(0.3, 0.5, 0.7, 'XYZ')).elements
    const elements = '0.671212,0.723807,-0.159928,0.000000,-0.565354,0.639409,0.521086,0.000000,0.479426,-0.259343,0.838387,0.000000,0.000000,0.000000,0.000000,1.000000';
    for (const text of [`{"elements":[${elements}]}`, elements]) {
      const r = await find(page, '0.3, 0.5, 0.7', text);
      assert.match(r.items[0], /^XYZ intrinsic X-Y-Z/);
      assert.match(r.items[0], /transposed matrix \(row vectors, v′ = v R\)/, text.slice(0, 20));
      assert.match(r.items[0], /Tools: three\.js/, text.slice(0, 20));
    }
  });
});
