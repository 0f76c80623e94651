// The Tool and Frames cards: a rotation typed as a tool shows it, printed as the tool prints it,
// and written in another frame's axes; checked against numbers from the tools' documentation and
// quaternion products computed here (helpers.mjs, not rotkit).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  pageFixture, values, screenshot, fill,
  QUAT, eulerToQuat, quatDistance,
} from './helpers.mjs';

const S = Math.SQRT1_2;
const ANGLES = ['tool-a1', 'tool-a2', 'tool-a3'];
const TQUAT = ['tool-q1', 'tool-q2', 'tool-q3', 'tool-q4'];

const { withPage } = pageFixture();

const text = (page, sel) => page.$eval(sel, (el) => el.textContent);
const nums = async (page, ids) => (await values(page, ids)).map(Number);
/** The page's current rotation as [w, x, y, z], from the quaternion panel (W, X, Y, Z order). */
const current = (page) => nums(page, QUAT);
const near = (a, b, tol = 1e-12) => assert.ok(quatDistance(a, b) < tol, `${a} ≉ ${b} (distance ${quatDistance(a, b)})`);
const close = (a, b, tol = 1e-12) => assert.ok(a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) <= tol), `${a} ≉ ${b}`);
/** The Frames result as [w, x, y, z] at full precision, or null. */
const framed = (page) => page.$eval('#frames-out', (el) => (el.dataset.wxyz ? el.dataset.wxyz.split(',').map(Number) : null));
const typeAngles = async (page, a) => { await fill(page, Object.fromEntries(ANGLES.map((id, i) => [id, a[i]]))); await page.click('#tool-euler-apply'); };

test('the tool list is rotkit\'s presets, and Unity\'s Quaternion.Euler(0, 90, 0) prints (0, 0.7071, 0, 0.7071)', async () => {
  await withPage(async (page) => {
    const options = await page.$$eval('#tool-select option', (os) => os.map((o) => [o.value, o.textContent]));
    assert.equal(options.length, 15);
    for (const id of ['three-js', 'babylon-js', 'unity', 'unreal-engine', 'godot', 'blender', 'gltf', 'ros', 'matlab', 'scipy', 'eigen', 'directx-math', 'aerospace', 'adams', 'v-rep']) {
      assert.ok(options.some(([v]) => v === id), id);
    }
    await page.selectOption('#tool-select', 'unity');
    const facts = await text(page, '#tool-facts');
    for (const w of ['left-handed', 'x right, y up, z forward', 'up is +y, forward +z', 'x, y, z, w (scalar last)', 'Quaternion.Euler(x, y, z)', 'intrinsic YXZ', 'degrees', 'docs.unity3d.com']) {
      assert.ok(facts.includes(w), `${w} in ${facts}`);
    }
    assert.equal(await page.$eval('#tool-facts a', (a) => a.href), 'https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html');
    await page.selectOption('#precision', 'full');
    await typeAngles(page, [0, 90, 0]);
    // Unity prints (0.00000, 0.70711, 0.00000, 0.70711): x, y, z, w.
    close(await nums(page, TQUAT), [0, S, 0, S], 1e-15);
    assert.deepEqual(await page.$$eval('#tool-quat-form label', (ls) => ls.map((l) => l.textContent)), ['x', 'y', 'z', 'w']);
    assert.deepEqual(await page.$$eval('#tool-euler-form label', (ls) => ls.map((l) => l.textContent)), ['x (°)', 'y (°)', 'z (°)']);
    // The panels above: the same numbers, in rotkit's W, X, Y, Z.
    near(await current(page), [S, 0, S, 0], 1e-15);
    assert.match(await text(page, '#quat-notice'), /angles typed in the Tool card \(Unity\)/);
    await page.selectOption('#precision', '4');
    assert.equal(await text(page, '#tool-printout'), 'Unity angles (x, y, z) = 0.0000°, 90.0000°, 0.0000°\nUnity quaternion (x, y, z, w) = 0.0000, 0.7071, 0.0000, 0.7071');
    // And a general one, against the sequence YXZ with the angles given per axis.
    await page.selectOption('#precision', 'full');
    await typeAngles(page, [30, 45, 60]);
    const DEG = Math.PI / 180;
    near(await current(page), eulerToQuat('YXZ', [45 * DEG, 30 * DEG, 60 * DEG]), 1e-12);
    close(await nums(page, ANGLES), [30, 45, 60], 1e-9);
  });
});

test('ROS: roll, pitch, yaw about the fixed axes, in radians; the quaternion in x, y, z, w', async () => {
  await withPage(async (page) => {
    await page.selectOption('#tool-select', 'ros');
    const labels = await page.$$eval('#tool-euler-form label', (ls) => ls.map((l) => l.textContent));
    assert.match(labels[0], /^roll X \(rad\)$/);
    assert.match(labels[1], /^pitch Y \(rad\)$/);
    assert.match(labels[2], /^yaw Z \(rad\)$/);
    const facts = await text(page, '#tool-facts');
    assert.ok(facts.includes('extrinsic xyz') && facts.includes('right-handed') && facts.includes('x forward, y left, z up'), facts);
    await page.selectOption('#precision', 'full');
    await typeAngles(page, ['0.1', '0.2', 'pi/4']);
    const expected = eulerToQuat('xyz', [0.1, 0.2, Math.PI / 4]); // setRPY(roll, pitch, yaw)
    near(await current(page), expected, 1e-12);
    const [w, x, y, z] = expected;
    close(await nums(page, TQUAT), [x, y, z, w], 1e-12);
    // A quaternion typed in ROS's order (geometry_msgs: x, y, z, w): 90° about z.
    await fill(page, { 'tool-q1': 0, 'tool-q2': 0, 'tool-q3': 1, 'tool-q4': 1 });
    await page.click('#tool-quat-apply');
    near(await current(page), [S, 0, 0, S], 1e-15);
    assert.match(await text(page, '#tool-notice'), /norm 1\.4142136, not 1/);
    close(await nums(page, ANGLES), [0, 0, Math.PI / 2], 1e-15);
  });
});

test('switching the tool re-expresses the current rotation: Unreal, Blender, MATLAB, glTF, ADAMS', async () => {
  await withPage(async (page) => {
    await page.selectOption('#precision', 'full');
    await page.selectOption('#tool-select', 'unity');
    await typeAngles(page, [0, 90, 0]); // rotkit: +90° about y
    // Unreal's FRotator(Pitch, Yaw, Roll) is ZYX with [Yaw, −Pitch, −Roll]: pitch −90.
    await page.selectOption('#tool-select', 'unreal-engine');
    close(await nums(page, ANGLES), [-90, 0, 0], 1e-12);
    assert.match(await text(page, '#tool-facts'), /Pitch is minus the turn about y; Yaw is the turn about z; Roll is minus the turn about x/);
    assert.match(await text(page, '#tool-a1-label'), /^Pitch −Y/);
    close(await nums(page, TQUAT), [0, S, 0, S], 1e-15);
    // Blender writes w, x, y, z.
    await page.selectOption('#tool-select', 'blender');
    assert.deepEqual(await page.$$eval('#tool-quat-form label', (ls) => ls.map((l) => l.textContent)), ['w', 'x', 'y', 'z']);
    close(await nums(page, TQUAT), [S, 0, S, 0], 1e-15);
    // Blender's (0, 0, 0, 1) is w = 0, z = 1: 180° about z.
    await fill(page, { 'tool-q1': 0, 'tool-q2': 0, 'tool-q3': 0, 'tool-q4': 1 });
    await page.click('#tool-quat-apply');
    near(await current(page), [0, 0, 0, 1], 1e-15);
    // MATLAB eul2quat([0 pi/2 0]) = [0.7071 0 0.7071 0] (its documented example).
    await page.selectOption('#tool-select', 'matlab');
    await typeAngles(page, ['0', 'pi/2', '0']);
    close(await nums(page, TQUAT), [S, 0, S, 0], 1e-15);
    // glTF has no Euler angles; ADAMS no quaternion.
    await page.selectOption('#tool-select', 'gltf');
    assert.equal(await page.$eval('#tool-euler-form', (f) => f.hidden), true);
    assert.match(await text(page, '#tool-facts'), /Euler angles\s*none/);
    await page.selectOption('#tool-select', 'adams');
    assert.equal(await page.$eval('#tool-quat-form', (f) => f.hidden), true);
    assert.equal(await page.$eval('#tool-euler-form', (f) => f.hidden), false);
    // Its source is no page of MSC's, and says so in words a user can follow (no path into the repository).
    assert.match(await text(page, '#tool-facts'), /Sourcenot MSC's documentation, which could not be checked/);
    assert.doesNotMatch(await text(page, '#tool-facts'), /\.txt|shared\//);
    assert.doesNotMatch(await text(page, '#tool-printout'), /quaternion/);
  });
});

test("the Tool card warns as the Euler panel does: π where the tool takes degrees, the other unit's look", async () => {
  await withPage(async (page) => {
    await page.selectOption('#tool-select', 'unity');
    await typeAngles(page, ['pi/2', '0', '0']);
    assert.equal(await text(page, '#tool-notice'), 'π in degrees? “pi/2” is the number 1.5708, read as 1.5708° because Unity takes degrees. For pi/2 radians (90°), type 90.');
    await typeAngles(page, ['0.5', '1.2', '0.3']);
    assert.equal(await text(page, '#tool-notice'), 'Radians? Every angle is within ±2π and not all are whole numbers: these look like radians, but Unity takes degrees. For radians, type their values in degrees (× 180/π).');
    await page.selectOption('#tool-select', 'ros');
    await typeAngles(page, ['90', '0', '45']);
    // (90 rad is beyond rotkit's ranges too: a Re-expressed notice follows.)
    assert.equal(await text(page, '#tool-notice p'), 'Degrees? An angle is beyond ±2π: these look like degrees, but ROS takes radians. For degrees, type their values in radians (× π/180).');
    await typeAngles(page, ['0.1', '0.2', 'pi/4']);
    assert.equal(await text(page, '#tool-notice'), '');
  });
});

test("the Tool card says only what is true of the tool: SciPy's Euler angles, ADAMS's missing quaternion", async () => {
  await withPage(async (page) => {
    const note = () => text(page, '#tool-print-note');
    // SciPy has from_euler and as_euler, with the sequence as an argument; glTF has no Euler angles.
    await page.selectOption('#tool-select', 'scipy');
    assert.match(await text(page, '#tool-facts'), /Euler angles\s*none fixed: its calls take the sequence as an argument/);
    assert.equal(await note(), 'Here the quaternion has w ≥ 0: SciPy itself may print the same rotation otherwise, the quaternion as −q.');
    await page.selectOption('#tool-select', 'gltf');
    assert.match(await text(page, '#tool-facts'), /Euler angles\s*none: it stores rotations as quaternions \(and matrices\), not as Euler angles/);
    // ADAMS has no quaternion: its note says nothing of one; its ranges are its sequence's, in its unit.
    // Nor is it a math library, though its preset has no world frame.
    await page.selectOption('#tool-select', 'adams');
    assert.match(await text(page, '#tool-facts'), /Axes\s*no world frame in its preset: the axes are whatever the model or the program says/);
    assert.equal(await note(), 'Here the angles are in rotkit’s ranges (first and third turns within ±180°, the middle one within [0°, 180°]): MSC ADAMS itself may print the same rotation otherwise, the angles by whole turns or as the other set of angles.');
    // Each tool's own quirk on its own card only.
    await page.selectOption('#tool-select', 'unity');
    assert.match(await note(), /the other set of angles \(Unity shows them in \[0°, 360°\)\), and the quaternion as −q\.$/);
    assert.doesNotMatch(await note(), /Eigen|three\.js/);
    await page.selectOption('#tool-select', 'ros');
    assert.match(await note(), /^Here the angles are in rotkit’s ranges \(first and third turns within ±π, the middle one within ±π\/2\) and the quaternion has w ≥ 0: ROS itself may print/);
  });
});

test('a bad angle or quaternion in the Tool card is marked and changes nothing', async () => {
  await withPage(async (page) => {
    await page.selectOption('#tool-select', 'unity');
    await fill(page, { 'tool-a1': '10', 'tool-a2': 'abc', 'tool-a3': '' });
    await page.click('#tool-euler-apply');
    for (const id of ['tool-a2', 'tool-a3']) {
      const st = await page.$eval('#' + id, (i) => ({ invalid: i.getAttribute('aria-invalid'), err: document.getElementById(i.getAttribute('aria-describedby'))?.textContent }));
      assert.equal(st.invalid, 'true', id);
      assert.ok(st.err && st.err.length > 5, id);
    }
    assert.match(await text(page, '#tool-a2-error'), /“abc” is not a number/);
    near(await current(page), [1, 0, 0, 0], 1e-15);
    await fill(page, { 'tool-q1': 0, 'tool-q2': 0, 'tool-q3': 0, 'tool-q4': 0 });
    await page.click('#tool-quat-apply');
    assert.match(await text(page, '#tool-notice'), /Rejected\..*zero/i);
    near(await current(page), [1, 0, 0, 0], 1e-15);
    // In the card's words (not the library's parameter name), the four fields marked by it, the first focused.
    assert.equal(await text(page, '#tool-notice'), 'Rejected. The quaternion is zero (norm 0), which gives no direction and no rotation. Nothing was changed.');
    assert.deepEqual(await page.$$eval('#tool-quat-form input', (els) => els.map((i) => [i.getAttribute('aria-invalid'), i.getAttribute('aria-describedby')])), Array(4).fill(['true', 'tool-problem']));
    assert.equal(await page.evaluate(() => document.activeElement.id), 'tool-q1');
  });
});

test('Frames: 90° about up, FLU → RUF is −90° about Unity\'s y (the sense flips), and a vector', async () => {
  await withPage(async (page) => {
    await fill(page, { 'axis-x': 0, 'axis-y': 0, 'axis-z': 1, 'axis-angle': 90 });
    await page.click('#axis-apply');
    assert.equal(await page.$eval('#frame-from', (i) => i.value), 'FLU');
    assert.equal(await page.$eval('#frame-to', (i) => i.value), 'RUF');
    // changeFrame(Rz(90°), 'ros', 'unity') ≈ [0, −0.7071, 0, 0.7071] (x, y, z, w).
    close(await framed(page), [S, 0, -S, 0], 1e-15);
    assert.equal(await text(page, '#frames-axis'), 'axis 0.000, -1.000, 0.000, angle 90.000°');
    assert.match(await text(page, '#frames-hand'), /FLU is right-handed and RUF is left-handed.*the rotation's sense flips/);
    assert.match(await page.$eval('#frames-hand', (e) => e.className), /warn/);
    assert.equal(await text(page, '#frame-from-desc'), 'x forward, y left, z up; right-handed.');
    assert.equal(await text(page, '#frame-to-desc'), 'x right, y up, z forward; left-handed.');
    // A vector: 1 forward and 2 left is, in Unity's axes, (−2, 0, 1).
    await page.fill('#frame-vec', '1, 2, 0');
    assert.deepEqual(await page.$eval('#frame-vec-out', (e) => e.dataset.full.split(',').map(Number)), [-2, 0, 1]);
    // Tool ids are frames too, and give the same; the same handedness keeps the sense.
    await page.fill('#frame-from', 'ros');
    await page.fill('#frame-to', 'unity');
    close(await framed(page), [S, 0, -S, 0], 1e-15);
    assert.match(await text(page, '#frame-to-desc'), /^Unity's world, RUF: x right, y up, z forward; left-handed\.$/);
    await page.fill('#frame-to', 'NED');
    assert.match(await text(page, '#frames-hand'), /Both frames are right-handed/);
    // NED's z is down, FLU's −z: the same 90° turn about up is 90° about NED's −z.
    close(await framed(page), [S, 0, 0, -S], 1e-15);
    // Swap, and use the result as the current rotation.
    await page.click('#frames-swap');
    assert.equal(await page.$eval('#frame-from', (i) => i.value), 'NED');
    assert.equal(await page.$eval('#frame-to', (i) => i.value), 'ros');
    await page.selectOption('#precision', 'full');
    await page.click('#frames-use');
    near(await current(page), [S, 0, 0, -S], 1e-15);
    assert.match(await text(page, '#quat-notice'), /changed from NED to ros in Frames/);
  });
});

test('Frames: a text that is not a frame shows the library\'s message beside the field', async () => {
  await withPage(async (page) => {
    const cases = [
      ['frame-to', 'FFU', /^to: 'FFU' is not a coordinate frame \(repeated axis/],
      ['frame-to', 'FL', /^to: 'FL' is not a coordinate frame \(length: it must be 3 letters or 3 signed axes\)/],
      ['frame-from', 'xyz', /^from: 'xyz' is not a coordinate frame \(unknown letter/],
      ['frame-from', '+X+X+Y', /^from: '\+X\+X\+Y' is not a coordinate frame/],
      ['frame-from', 'scipy', /a preset without world axes/],
      ['frame-to', 'unity3d', /did you mean 'unity'\?/],
    ];
    for (const [id, value, message] of cases) {
      await page.fill('#frame-from', 'FLU');
      await page.fill('#frame-to', 'RUF');
      await page.fill('#' + id, value);
      const st = await page.$eval('#' + id, (i) => {
        const err = document.getElementById(i.getAttribute('aria-describedby'));
        return { invalid: i.getAttribute('aria-invalid'), err: err?.textContent, shown: !!err && err.offsetParent !== null };
      });
      assert.equal(st.invalid, 'true', value);
      assert.ok(st.shown, value);
      assert.match(st.err, message, value);
      assert.equal(await framed(page), null, value);
      assert.equal(await text(page, '#frames-quat'), '—');
      assert.equal(await page.$eval('#frames-use', (b) => b.disabled), true);
      assert.match(await text(page, '#frames-status'), /Not converted/);
    }
    await page.fill('#frame-to', 'RUF');
    await page.fill('#frame-from', '+X-Z+Y');
    assert.equal(await text(page, '#frame-from-desc'), 'x forward, y down, z left; right-handed.');
    assert.equal(await page.$eval('#frame-from', (i) => i.getAttribute('aria-invalid')), null);
    assert.notEqual(await framed(page), null);
    await page.fill('#frame-vec', '1, 2');
    assert.match(await text(page, '#frame-vec-error'), /Expected 3 numbers/);
    assert.equal(await text(page, '#frame-vec-out'), '—');
  });
});

test('every control of the two cards has a label, and the cards fit 360 px in dark mode', async () => {
  await withPage(async (page) => {
    const unlabelled = await page.$$eval('#tool input, #tool select, #frames input', (els) => els.filter((e) => e.labels.length === 0 || !e.labels[0].textContent.trim()).map((e) => e.id));
    assert.deepEqual(unlabelled, []);
    for (const id of ['unreal-engine', 'ros']) {
      await page.selectOption('#tool-select', id);
      await page.fill('#frame-to', 'FFU');
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.equal(overflow, 0, 'no horizontal scrolling');
      const wide = await page.$$eval('#tool *, #frames *', (els) => els.filter((e) => e.getBoundingClientRect().right > document.documentElement.clientWidth + 0.5).map((e) => e.id || e.className || e.tagName));
      assert.deepEqual(wide, []);
    }
    await page.$eval('#tool', (e) => e.scrollIntoView());
    await screenshot(page, 'tool-360-dark.png');
  }, { viewport: { width: 360, height: 800 }, colorScheme: 'dark' });
});

test('the link keeps the chosen tool and frames: a shared link opens on them, and a bad one says so', async () => {
  await withPage(async (page) => {
    // Choosing a tool and frames writes them into the link …
    await page.selectOption('#tool-select', 'ros');
    await fill(page, { 'frame-from': 'NED', 'frame-to': 'ENU' });
    const hash = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
    assert.deepEqual([hash.get('tool'), hash.get('from'), hash.get('to')], ['ros', 'NED', 'ENU']);
  });
  // … and a link with them opens on them, the cards working from them.
  await withPage(async (page) => {
    assert.equal(await page.$eval('#tool-select', (el) => el.value), 'ros');
    assert.deepEqual(await values(page, ['frame-from', 'frame-to']), ['NED', 'ENU']);
    assert.match(await text(page, '#frame-from-desc'), /north|forward/i);
  }, { hash: '#wxyz=1,0,0,0&tool=ros&from=NED&to=ENU' });
  // An unknown tool is reported and the default kept; a frame text that is not a frame is the Frames card's
  // error, shown beside the field; markup in either is text.
  await withPage(async (page) => {
    assert.match(await text(page, '#page-notice'), /unknown tool “<img src=x>”/);
    assert.equal(await page.$eval('#tool-select', (el) => el.value), 'unity');
    assert.equal(await page.$eval('#frame-from', (el) => el.value), 'FFU');
    assert.match(await text(page, '#frame-from-error'), /repeated/);
    assert.equal(await page.$$eval('img[src="x"]', (els) => els.length), 0);
  }, { hash: '#wxyz=1,0,0,0&tool=%3Cimg%20src%3Dx%3E&from=FFU' });
});

test('Frames: NED and ENU are described by compass and say that REP 103 attitudes need a quarter turn; tools by name; the vector kept in the link', async () => {
  await withPage(async (page) => {
    await fill(page, { 'frame-from': 'NED', 'frame-to': 'ENU', 'frame-vec': '1, 2, 3' });
    assert.equal(await text(page, '#frame-from-desc'), 'x north, y east, z down; right-handed.');
    assert.equal(await text(page, '#frame-to-desc'), 'x east, y north, z up; right-handed.');
    const world = await page.$eval('#frames-world', (el) => ({ hidden: el.hidden, text: el.textContent }));
    assert.equal(world.hidden, false);
    assert.match(world.text, /^NED and ENU are compass frames, but Frames changes a body's axes with the world's .*not how ROS \(REP 103\) and mavros write an aircraft’s attitude.*Rz\(\+90°\) · changeFrame\(q, 'aerospace', 'ros'\)/);
    const hash = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
    assert.equal(hash.get('vec'), '1, 2, 3');
    // From a compass frame to itself nothing changes: nothing to warn about.
    await fill(page, { 'frame-from': 'NED', 'frame-to': 'ned' });
    assert.equal(await page.$eval('#frames-world', (el) => el.hidden), true);
    await fill(page, { 'frame-from': 'unity', 'frame-to': 'ros' });
    assert.equal(await page.$eval('#frames-world', (el) => el.hidden), true);
    assert.match(await text(page, '#frames-hand'), /^Unity is left-handed and ROS \(tf2, URDF rpy\) is right-handed/);
  });
  await withPage(async (page) => {
    assert.equal(await page.$eval('#frame-vec', (el) => el.value), '1, 2, 3');
    assert.match(await text(page, '#frame-vec-out'), /^\(/);
  }, { hash: '#wxyz=1,0,0,0&vec=1,+2,+3' });
});
