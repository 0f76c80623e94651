// "Paste anything": the printed forms of real tools fill the right panel;
// what is ambiguous is asked, not guessed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readPaste, MAX_PASTE_LENGTH } from '../../www/paste.js';
import { pageFixture, values, QUAT, EULER, MATRIX, screenshot, quatDistance } from './helpers.mjs';

const S = Math.SQRT1_2;

test('the parser reads the usual printed forms', () => {
  const quaternions = [
    ['orientation: {x: 0.0, y: 0.0, z: 0.7071067811865476, w: 0.7071067811865476}', [0, 0, S, S]],
    ['orientation:\n  x: 0.0\n  y: 0.0\n  z: 0.7071067811865476\n  w: 0.7071067811865476', [0, 0, S, S]],
    ['{"w": 0.7071067811865476, "x": 0, "y": 0, "z": 0.7071067811865476}', [0, 0, S, S]],
    ['Quaternion {isQuaternion: true, _x: 0, _y: 0, _z: 0.7071067811865476, _w: 0.7071067811865476}', [0, 0, S, S]],
    ['w = 0.5; x = -0.5; y = 0.5; z = -0.5', [-0.5, 0.5, -0.5, 0.5]],
  ];
  for (const [text, xyzw] of quaternions) assert.deepEqual(readPaste(text), { kind: 'quaternion', xyzw }, text);
  assert.deepEqual(readPaste('(0.00000, 0.00000, 0.70711, 0.70711)'), { kind: 'quaternion?', numbers: [0, 0, 0.70711, 0.70711] });
  const m = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (const text of [
    'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])',
    '[0 -1 0; 1 0 0; 0 0 1]',
    ' 0 -1  0\n 1  0  0\n 0  0  1',
    '[[0, -1, 0], [1, 0, 0], [0, 0, 1]]',
  ]) assert.deepEqual(readPaste(text), { kind: 'matrix', m, from: 9 }, text);
  assert.deepEqual(readPaste('0 -1 0 5\n1 0 0 6\n0 0 1 7\n0 0 0 1'), { kind: 'matrix', m, from: 16 });
  assert.deepEqual(readPaste('[45, 90, 0]'), { kind: 'euler?', angles: [45, 90, 0] });
  assert.match(readPaste('1 2 3 4 5').message, /^Found 5 numbers/);
  assert.match(readPaste('hello').message, /^No numbers found/);
  assert.match(readPaste('1'.repeat(MAX_PASTE_LENGTH + 1)).message, /^Too long/);
  assert.match(readPaste('1e999 0 0').message, /too large/);
});

test('a number run into another, or with digits or characters not read, is refused with its token quoted', () => {
  // Each was read as other numbers: 90+45 as 90 and 45, 1.5.3 as 1.5 and 0.3, a date as three.
  const refused = [
    ['[90+45, 0]', '“90+45”'], ['180-45, 0, 0', '“180-45”'], ['1.5.3, 0', '“1.5.3”'], ['1.2.3.4', '“1.2.3.4”'],
    ['1e5e5, 0, 0', '“1e5e5”'], ['--30, 45, 60', '“--30”'], ['2024-01-05', '“2024-01-05”'], ['0.1..2, 0.3', '“0.1..2”'],
    ['4\u200b5, 10, 20', '“4·5” holds an invisible character (U+200B'], ['45, \uff19\uff10, 0, 30', '“\uff19\uff10” has digits other than 0–9'],
    ['1, \u0664\u0665, 2', '“\u0664\u0665” has digits other than 0–9'],
  ];
  for (const [text, says] of refused) {
    const r = readPaste(text);
    assert.equal(r.kind, 'error', text);
    assert.ok(r.message.includes(says), `${text}: ${r.message}`);
  }
  // A no-break space separates as a space does, so the bare comma beside it may be a decimal one.
  assert.match(readPaste('0,5\u00a090').message, /^“0,5” among numbers separated otherwise/);
  assert.match(readPaste('12,5\u00a030\u00a045').message, /^“12,5” among numbers separated otherwise/);
  // What a number may touch, as before: signs of exponents, suffixes, MATLAB's terms, brackets.
  assert.deepEqual(readPaste('1e-5, -0.5, +3'), { kind: 'euler?', angles: [1e-5, -0.5, 3] });
  assert.deepEqual(readPaste('.5, 5., 1E+10'), { kind: 'euler?', angles: [0.5, 5, 1e10] });
  assert.deepEqual(readPaste('q = 0.1 + 0.2i + 0.3j + 0.4k'), { kind: 'quaternion', xyzw: [0.2, 0.3, 0.4, 0.1] });
  assert.deepEqual(readPaste('new THREE.Quaternion(0f, 0, 0.7071f, 0.7071f)').xyzw, [0, 0, 0.7071, 0.7071]);
});

test("named components come from one quaternion: never a position's, a twist's or a scale's printed beside it", () => {
  // `ros2 topic echo /odom`: the twist's x, y, z follow the orientation.
  const odometry = `pose:
  pose:
    position:
      x: 1.0
      y: 2.0
      z: 0.0
    orientation:
      x: 0.0
      y: 0.0
      z: 0.7071067811865476
      w: 0.7071067811865476
twist:
  twist:
    linear:
      x: 0.5
      y: 0.0
      z: 0.0
    angular:
      x: 0.0
      y: 0.0
      z: 0.3`;
  const cases = [
    odometry,
    '{"rotation": {"x": 0, "y": 0, "z": 0.7071067811865476, "w": 0.7071067811865476}, "scale": {"x": 2, "y": 2, "z": 2}}',
    '{"position": {"x": 1, "y": 2}, "orientation": {"z": 0.7071067811865476, "w": 0.7071067811865476, "x": 0, "y": 0}}',
    'geometry_msgs.msg.Quaternion(x=0.0, y=0.0, z=0.7071067811865476, w=0.7071067811865476)',
  ];
  for (const text of cases) assert.deepEqual(readPaste(text), { kind: 'quaternion', xyzw: [0, 0, S, S] }, text);
  // Two quaternions: which one is meant is not guessed.
  assert.match(readPaste('a: {x: 0, y: 0, z: 0, w: 1}\nb: {x: 1, y: 0, z: 0, w: 0}').message, /^Found 2 quaternions with named components/);
});

test("MATLAB's quaternion display keeps its signs, spaced from the numbers as MATLAB prints them", () => {
  const cases = [
    ['q = \n  quaternion\n\n     0.5 - 0.5i - 0.5j + 0.5k', [-0.5, -0.5, 0.5, 0.5]],
    ['  -0.70711 +       0i +       0j - 0.70711k', [0, 0, -0.70711, -0.70711]],
    ['0.5-0.5i+0.5j-0.5k', [-0.5, 0.5, -0.5, 0.5]],
  ];
  for (const [text, xyzw] of cases) assert.deepEqual(readPaste(text), { kind: 'quaternion', xyzw }, text);
  // Without the signs it is not that display: four unnamed numbers, asked about.
  assert.deepEqual(readPaste('1 2i 3j 4k'), { kind: 'quaternion?', numbers: [1, 2, 3, 4] });
});

test('16 numbers: row-major or column-major (three.js elements, OpenGL), told by where the translation is', () => {
  const m = [0, -1, 0, 1, 0, 0, 0, 0, 1]; // a quarter turn about z, row by row
  assert.deepEqual(readPaste('0 -1 0 5\n1 0 0 6\n0 0 1 7\n0 0 0 1'), { kind: 'matrix', m, from: 16 });
  // three.js `new Matrix4().makeRotationZ(Math.PI / 2).setPosition(5, 6, 7).toArray()`, column by column.
  assert.deepEqual(readPaste('[0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]'), { kind: 'matrix', m, from: 16, columnMajor: true });
  assert.match(readPaste('1 0 0 5\n0 1 0 6\n0 0 1 7\n5 6 7 1').message, /^Found 16 numbers that are not a 4×4 transform/);
  // three.js's `elements` are column by column, translation or not: JSON.stringify of
  // new Matrix4().makeRotationZ(Math.PI / 2) and of the Matrix3 of it.
  assert.deepEqual(readPaste('{"elements":[0,1,0,0,-1,0,0,0,0,0,1,0,0,0,0,1]}'), { kind: 'matrix', m, from: 16, columnMajor: true });
  assert.deepEqual(readPaste('{"elements":[0,1,0,-1,0,0,0,0,1]}'), { kind: 'matrix', m, from: 9, columnMajor: true });
  assert.match(readPaste('{"elements":[0,-1,0,5,1,0,0,6,0,0,1,7,0,0,0,1]}').message, /^Found 16 numbers that are not a 4×4 transform/);
});

test("three.js's Euler printout: its angles by axis in its own order, in radians", () => {
  // console.log(mesh.rotation): x, y, z are per axis, whatever the order; the order is the sequence.
  assert.deepEqual(readPaste("Euler {isEuler: true, _x: 0.1, _y: 0.2, _z: 0.3, _order: 'ZYX', _onChangeCallback: ƒ}"), { kind: 'euler', seq: 'ZYX', angles: [0.3, 0.2, 0.1] });
  assert.deepEqual(readPaste('{"isEuler":true,"_x":0.1,"_y":0.2,"_z":0.3,"_order":"YXZ"}'), { kind: 'euler', seq: 'YXZ', angles: [0.2, 0.1, 0.3] });
  // Without a three.js order, three angles named by axis stay by axis (never by position: in ZYX that
  // put x's angle about z); the page takes them in its convention and asks their unit.
  assert.deepEqual(readPaste('x: 0.1, y: 0.2, z: 0.3'), { kind: 'euler?', byAxis: { x: 0.1, y: 0.2, z: 0.3 } });
  assert.deepEqual(readPaste('z: 0.3\ny: 0.2\nx: 0.1'), { kind: 'euler?', byAxis: { x: 0.1, y: 0.2, z: 0.3 } });
});

test("rotations written as code: three.js's and Blender's Euler, Unity's Quaternion.Euler, new Quaternion(x, y, z, w)", async () => {
  const THREE = await import('three');
  const { Rotation } = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  // The rotation rotkit makes of what was read, against a product of elemental turns in three.js.
  const turn = (axis, a) => new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...{ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] }[axis]), a);
  const product = (...turns) => turns.reduce((acc, [axis, a]) => acc.multiply(turn(axis, a)), new THREE.Quaternion());
  const read = (text) => {
    const r = readPaste(text);
    assert.equal(r.kind, 'euler', text);
    const q = Rotation.fromEuler(r.seq, r.angles, { degrees: r.degrees === true }).toQuaternion();
    return { r, q: [q[3], q[0], q[1], q[2]] };
  };
  const wxyz = (t) => [t.w, t.x, t.y, t.z];
  const [x, y, z] = [0.1, 0.2, 0.3];
  for (const order of ['XYZ', 'ZYX', 'YZX']) {
    // three.js: intrinsic, R = R_first R_second R_third, angles by axis.
    const { r, q } = read(`const e = new THREE.Euler(${x}, ${y}, ${z}, '${order}');`);
    assert.equal(r.tool, 'three.js’s Euler');
    const ref = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
    assert.ok(quatDistance(wxyz(ref), q) < 1e-15, order);
    // Blender: about the fixed axes in the order named, R = R_third R_second R_first.
    const b = read(`obj.rotation_euler = mathutils.Euler((${x}, ${y}, ${z}), '${order}')`);
    const byAxis = { x, y, z };
    const [o1, o2, o3] = [...order.toLowerCase()];
    assert.ok(quatDistance(wxyz(product([o3, byAxis[o3]], [o2, byAxis[o2]], [o1, byAxis[o1]])), b.q) < 1e-15, `Blender ${order}`);
  }
  assert.deepEqual(read('new THREE.Euler(0.1, 0.2, 0.3)').r.seq, 'XYZ', "three.js's default order");
  // A bare Euler(x, y, z) with no order may be OGL's, whose default is YXZ: three numbers, asked.
  assert.deepEqual(readPaste('new Euler(0.1, 0.2, 0.3)'), { kind: 'euler?', angles: [0.1, 0.2, 0.3] });
  assert.deepEqual(read("new Euler(0.1, 0.2, 0.3, 'ZYX')").r.seq, 'ZYX');
  assert.deepEqual(read('Euler([0.1, 0.2, 0.3])').r.seq, 'xyz', "Blender's default order");
  // Unity, degrees: z, then x, then y about the fixed axes: R = Ry Rx Rz; its documented
  // Quaternion.Euler(0, 90, 0) is (0, 0.7071, 0, 0.7071).
  const u = read('transform.rotation = Quaternion.Euler(30f, 45f, 10f);');
  assert.deepEqual([u.r.seq, u.r.degrees, u.r.tool], ['YXZ', true, 'Unity’s Quaternion.Euler']);
  const d = Math.PI / 180;
  assert.ok(quatDistance(wxyz(product(['y', 45 * d], ['x', 30 * d], ['z', 10 * d])), u.q) < 1e-15);
  assert.ok(quatDistance([S, 0, S, 0], read('Quaternion.Euler(0, 90, 0)').q) < 1e-15);
  // A method named Euler on something else is not three.js's constructor.
  assert.equal(readPaste('Foo.Euler(0.1, 0.2, 0.3)').kind, 'euler?');
  assert.match(readPaste("new THREE.Euler(0.1, 0.2, 0.3, 'XXZ')").message, /“XXZ” does not name three different axes/);
  // three.js's and Babylon.js's new Quaternion(x, y, z, w).
  for (const text of ['new THREE.Quaternion(0, 0, 0.7071, 0.7071)', 'new BABYLON.Quaternion(0, 0, 0.7071, 0.7071)']) {
    assert.deepEqual(readPaste(text), { kind: 'quaternion', xyzw: [0, 0, 0.7071, 0.7071], tool: 'new Quaternion(x, y, z, w) (three.js, Babylon.js)' }, text);
  }
  // Any other Quaternion(…) may be w first (Quaternion.js, Hipparchus, pyquaternion) or not (Unity): asked.
  for (const text of ['var q = new Quaternion(0f, 0f, 0.7071f, 0.7071f);', 'new Quaternion(0.7071, 0, 0, 0.7071)', 'Quaternion(0.7071, 0, 0, 0.7071)']) {
    assert.equal(readPaste(text).kind, 'quaternion?', text);
  }
  // A code form alone: two of them, or other numbers beside one, are refused rather than one picked.
  assert.match(readPaste('a = new THREE.Quaternion(0, 0, 0, 1); b = new THREE.Quaternion(0, 0, 1, 0);').message, /^Found 2 rotations written as code/);
  assert.match(readPaste('new THREE.Euler(0.1, 0.2, 0.3); Quaternion.Euler(10, 20, 30)').message, /^Found 2 rotations written as code/);
  assert.match(readPaste('new THREE.Euler(1, 2, 3) 4 5').message, /^Found 2 more numbers beside the rotation written as code/);
  // Numbers in quotes are names: Blender's duplicates are "Cube.001".
  assert.deepEqual(read(`bpy.data.objects["Cube.001"].rotation_euler = Euler((0.1, 0.2, 0.3), 'XYZ')`).r.angles, [0.1, 0.2, 0.3]);
  // Expressions would be read as their bare numbers (Math.PI / 2 as 2): refused, naming the argument.
  for (const [text, what] of [
    ['new THREE.Euler(0, Math.PI / 2, 0)', 'Math.PI / 2'],
    ['transform.rotation = Quaternion.Euler(0, 90 * Time.deltaTime, 0);', '90 * Time.deltaTime'],
    ["Euler((radians(90), 0, 0), 'XYZ')", 'radians(90)'],
    ['q.setFromAxisAngle(new THREE.Vector3(0, 1, 0), Math.PI / 2)', 'Math.PI / 2'],
    ['0 pi/2 0', '0 pi/2 0'],
    ['[1/2, 0, 0]', '1/2'],
  ]) {
    assert.equal(readPaste(text).message, `“${what}” is an expression, which is not read: paste its value, or type it into a panel's field (they read pi/2).`, text);
  }
});

test('URDF and SDF, SciPy and tf written as they are: their own sequence, order and unit', async () => {
  const { Rotation } = (await import('node:module')).createRequire(import.meta.url)('../../pkg');
  const { eulerToQuat } = await import('./helpers.mjs');
  const q = (r) => { const [x, y, z, w] = Rotation.fromEuler(r.seq, r.angles, { degrees: r.degrees === true }).toQuaternion(); return [w, x, y, z]; };
  const D = Math.PI / 180;
  // [text, sequence, angles, degrees, the reference rotation as w, x, y, z]
  const cases = [
    // URDF: roll, pitch, yaw about the fixed x, y, z axes, radians: yaw last in the text.
    ['<origin rpy="0 0 1.5708"/>', 'xyz', [0, 0, 1.5708], false, [Math.cos(0.7854), 0, 0, Math.sin(0.7854)]],
    ['<origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/>', 'xyz', [0.1, 0.2, 0.3], false, eulerToQuat('xyz', [0.1, 0.2, 0.3])],
    // SDF's <pose>: x y z roll pitch yaw, radians unless degrees="true".
    ['<pose>1 2 3 0 0 1.5708</pose>', 'xyz', [0, 0, 1.5708], false, eulerToQuat('xyz', [0, 0, 1.5708])],
    ['<pose relative_to="base" degrees="true">1 2 3 10 20 30</pose>', 'xyz', [10, 20, 30], true, eulerToQuat('xyz', [10 * D, 20 * D, 30 * D])],
    // SciPy: the sequence as given (upper case intrinsic), radians unless degrees=True.
    ["R.from_euler('xyz', [90, 0, 0], degrees=True)", 'xyz', [90, 0, 0], true, [Math.SQRT1_2, Math.SQRT1_2, 0, 0]],
    ["r = Rotation.from_euler('ZYX', np.array([0.1, 0.2, 0.3]))", 'ZYX', [0.1, 0.2, 0.3], false, eulerToQuat('ZYX', [0.1, 0.2, 0.3])],
    ['from_euler("zxz", (10, 20, 30), True)', 'zxz', [10, 20, 30], true, eulerToQuat('zxz', [10 * D, 20 * D, 30 * D])],
    ["from_euler(seq='YXY', angles=[1, 2, 3], degrees=False)", 'YXY', [1, 2, 3], false, eulerToQuat('YXY', [1, 2, 3])],
    // tf.transformations: axes 'sxyz' (static, extrinsic) unless given; 'r…' is rotating (intrinsic).
    ['q = quaternion_from_euler(0, 0, 1.5708)', 'xyz', [0, 0, 1.5708], false, eulerToQuat('xyz', [0, 0, 1.5708])],
    ["tf.transformations.quaternion_from_euler(0.1, 0.2, 0.3, axes='rzyx')", 'ZYX', [0.1, 0.2, 0.3], false, eulerToQuat('ZYX', [0.1, 0.2, 0.3])],
    // Its documented example: quaternion_from_euler(1, 2, 3, 'ryxz') is (x, y, z, w) (0.310622, -0.718287, 0.444435, 0.435953).
    ["quaternion_from_euler(1, 2, 3, 'ryxz')", 'YXZ', [1, 2, 3], false, [0.435953, 0.310622, -0.718287, 0.444435]],
    ["quaternion_from_euler(1, 2, 3, 'SXYX')", 'xyx', [1, 2, 3], false, eulerToQuat('xyx', [1, 2, 3])],
    // tf2's setRPY(roll, pitch, yaw): fixed axes, radians.
    ['tf2::Quaternion q; q.setRPY(0, 0, 1.5708);', 'xyz', [0, 0, 1.5708], false, eulerToQuat('xyz', [0, 0, 1.5708])],
    ['q = tf::createQuaternionMsgFromRollPitchYaw(0.1, 0.2, 0.3);', 'xyz', [0.1, 0.2, 0.3], false, eulerToQuat('xyz', [0.1, 0.2, 0.3])],
  ];
  for (const [text, seq, angles, degrees, ref] of cases) {
    const r = readPaste(text);
    assert.equal(r.kind, 'euler', `${text}: ${r.message}`);
    assert.deepEqual([r.seq, r.angles, r.degrees === true], [seq, angles, degrees], text);
    assert.ok(quatDistance(q(r), ref) < 1e-6, `${text}: ${q(r)} vs ${ref}`);
    assert.equal(typeof r.tool, 'string', text);
  }
  // SDF's quaternion form: x y z, then the quaternion x, y, z, w.
  assert.deepEqual(readPaste('<pose rotation_format="quat_xyzw">1 2 3 0 0 0.7071 0.7071</pose>'), { kind: 'quaternion', xyzw: [0, 0, 0.7071, 0.7071], tool: 'SDF’s <pose> (its position x, y, z left out)' });
  // rpy as a list (a ROS parameter file): roll, pitch, yaw by name, whose unit is asked.
  assert.deepEqual(readPaste('rpy: [0.1, 0.2, 0.3]'), { kind: 'euler?', seq: 'ZYX', angles: [0.3, 0.2, 0.1] });
  // These forms, written otherwise, are refused: never read as bare numbers in the page's convention.
  for (const [text, message] of [
    ["R.from_euler('z', 90, degrees=True)", /^SciPy’s from_euler is read only when written from_euler\('xyz', \[a, b, c\], degrees=True\)/],
    ["R.from_euler('Xyz', [1, 2, 3])", /“Xyz” mixes upper and lower case/],
    ["R.from_euler('xxz', [1, 2, 3])", /“xxz” turns about the same axis twice in a row/],
    ["quaternion_from_euler(1, 2, 3, axes='qxyz')", /^tf’s quaternion_from_euler is read only when written/],
    ['q.setRPY(roll, 0, 0)', /^setRPY is read only when written/],
    ['<origin rpy="0 0"/>', /^rpy= is read only when written/],
    ['<pose rotation_format="quat_wxyz">1 2 3 1 0 0 0</pose>', /^SDF’s <pose> is read only when written/],
  ]) assert.match(readPaste(text).message ?? '', message, text);
});

test('URDF as pasted whole: the joint around its rpy is no rotation; long runs of spaces take no time', () => {
  // A joint's axis, limits and name are attributes beside the rotation: they were counted as
  // numbers beside it ('Found 4 more numbers') and name="xyz" as a sequence named.
  const joint = '<joint name="xyz" type="revolute">\n  <origin xyz="0 0 0.1" rpy="0 0 1.5708"/>\n  <axis xyz="0 0 1"/>\n' +
    '  <limit lower="-1.57" upper="1.57" effort="10" velocity="1"/>\n</joint>';
  assert.deepEqual(readPaste(joint), { kind: 'euler', seq: 'xyz', angles: [0, 0, 1.5708], tool: 'URDF’s rpy (the position xyz beside it left out)' });
  // Two rotations in one joint list are still two.
  assert.equal(readPaste('<origin rpy="0 0 1"/><origin rpy="0 1 0"/>').kind, 'error');
  // from_euler's pattern split a run of spaces among its optional parts: 4,000 took 18 s.
  for (const text of ["from_euler('xyz', [1, 2, 3]", 'quaternion_from_euler(1, 2, 3', 'new THREE.Euler(1, 2, 3', 'setRPY(1, 2, 3']) {
    const start = performance.now();
    readPaste(text + ' '.repeat(MAX_PASTE_LENGTH - text.length - 1));
    assert.ok(performance.now() - start < 1000, `${text}: ${performance.now() - start} ms`);
  }
});

test('a sequence or a degrees flag the text names, in no form read here, is refused: never left out', () => {
  for (const [text, message] of [
    ["eul2quat([0 0 1.5708], 'XYZ')", /^The text names the Euler sequence “XYZ”/],
    ["r.as_euler('zyx', degrees=True)\narray([90.,  0.,  0.])", /^The text names the Euler sequence “zyx”/],
    ['[90, 0, 0]  # degrees=True', /^The text says degrees=True/],
    ['{"angles": [1, 2, 3], "degrees": false}', /^The text says degrees=false/],
    // Beside a code form, an order set afterwards changes its rotation.
    ["const e = new THREE.Euler(0.1, 0.2, 0.3); e.order = 'ZYX';", /^The text names the Euler sequence “ZYX”/],
    ['{"order": "ZYX", "angles": [10, 20, 30]}', /^The text names the Euler sequence “ZYX”/],
  ]) assert.match(readPaste(text).message ?? '', message, text);
  // The ones the forms read are theirs.
  assert.equal(readPaste("Euler((0.1, 0.2, 0.3), 'ZYX')").kind, 'euler');
  assert.equal(readPaste("Euler {isEuler: true, _x: 0.1, _y: 0.2, _z: 0.3, _order: 'ZYX'}").kind, 'euler');
});

test('roll, pitch and yaw by name are ZYX intrinsic, [yaw, pitch, roll], whatever their order', () => {
  for (const text of ['roll: 10, pitch: 20, yaw: 30', '{"yaw": 30, "pitch": 20, "roll": 10}', 'Yaw=30 Pitch=20 Roll=10']) {
    assert.deepEqual(readPaste(text), { kind: 'euler?', seq: 'ZYX', angles: [30, 20, 10] }, text);
  }
  assert.match(readPaste('yaw: 1, pitch: 2').message, /not each of the three once/);
  assert.match(readPaste('yaw: 1, pitch: 2, roll: 3, yaw: 4').message, /not each of the three once/);
});

test('what is no number is refused, never read as other numbers', () => {
  const cases = [
    ['NaN, 0, 0, 1', /^NaN and infinities/], ['Infinity, 0, 0, 1', /^NaN and infinities/], ['0, 0, -inf', /^NaN and infinities/],
    ['∞ 0 0', /^NaN and infinities/], ['0x1, 0, 0, 1', /^“0x1” is hexadecimal/], ['q = 1.5e, 0, 0, 1', /^“1.5e” is not a number/],
    ['1e-400, 0, 0, 1', /^“1e-400” is too small/], ['5', /^Found 1 number:/],
    ['0,7071; 0; 0; 0,7071', /^“0,7071” among numbers separated otherwise: if it is one number with a decimal comma, write a point \(0\.7071\)/],
    ['0,1, 0,2, 0,3, 0,9 0,5', /^“0,1” among numbers separated otherwise/],
    // Decimal commas that happen to give a rotation's count of numbers: refused, not misread.
    ['90 0 0,5', /^“0,5” among numbers separated otherwise/], ['0,1, 0,2', /^“0,1” among/], ['x: 1,5 y: 2', /^“1,5” among/],
    ['1\t2\t3,5', /^“3,5” among/],
    // European CSV (semicolons), whose rows are no matrix's.
    ['10,5;20;30', /^“10,5” among/], ['90;0,5', /^“0,5” among/], ['0,5;0,5', /^“0,5” among/], ['x: 0\ny: 0\nz: 0,5\nw: 1', /^“0,5” among/],
  ];
  for (const [text, message] of cases) assert.match(readPaste(text).message ?? '', message, text);
  // Words that merely contain those letters are names, as before.
  assert.deepEqual(readPaste('information: 1, 2, 3'), { kind: 'euler?', angles: [1, 2, 3] });
  assert.deepEqual(readPaste('0 0 0 1 # nanometres'), { kind: 'quaternion?', numbers: [0, 0, 0, 1] });
  // Commas that are separators stay so: JSON with or without line breaks, CSV, decimals.
  const identity = { kind: 'matrix', m: [1, 0, 0, 0, 1, 0, 0, 0, 1], from: 9 };
  assert.deepEqual(readPaste('[[1,0,0],[0,1,0],[0,0,1]]'), identity);
  assert.deepEqual(readPaste('[[1,0,0],\n [0,1,0],\n [0,0,1]]'), identity);
  assert.deepEqual(readPaste('[1,0,0], [0,1,0], [0,0,1]'), identity);
  assert.deepEqual(readPaste('0,0,0,1'), { kind: 'quaternion?', numbers: [0, 0, 0, 1] });
  assert.deepEqual(readPaste('[0.1,0.2, 0.3, 0.9]'), { kind: 'quaternion?', numbers: [0.1, 0.2, 0.3, 0.9] });
  // Rows of a matrix, on lines or after semicolons (MATLAB), are no decimal commas.
  for (const text of ['1,0,0\n0,1,0\n0,0,1', '1,0,0\r\n0,1,0\r\n0,0,1', '[1,0,0;0,1,0;0,0,1]', '[1,0,0; 0,1,0; 0,0,1]']) assert.deepEqual(readPaste(text), identity, text);
  assert.deepEqual(readPaste('0,-1,0\n1,0,0\n0,0,1'), { kind: 'matrix', m: [0, -1, 0, 1, 0, 0, 0, 0, 1], from: 9 });
  assert.equal(readPaste('1,0,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1').kind, 'matrix');
});

test('digits in names are not numbers: NumPy float32 arrays, three.js Matrix4, q1 = …', () => {
  assert.deepEqual(readPaste('array([0.        , 0.        , 0.70710677, 0.70710677], dtype=float32)'), { kind: 'quaternion?', numbers: [0, 0, 0.70710677, 0.70710677] });
  // Three angles with their dtype were four numbers, asked about as a quaternion.
  assert.deepEqual(readPaste('array([10., 20., 30.], dtype=float64)'), { kind: 'euler?', angles: [10, 20, 30] });
  assert.deepEqual(readPaste('q1 = [0, 0, 0, 1]'), { kind: 'quaternion?', numbers: [0, 0, 0, 1] });
  assert.deepEqual(readPaste('Matrix4 {elements: [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}'), { kind: 'matrix', m: [0, -1, 0, 1, 0, 0, 0, 0, 1], from: 16, columnMajor: true });
  // A sign after MATLAB's i, j or k still belongs to the next number.
  assert.deepEqual(readPaste('0.5-0.5i+0.5j-0.5k'), { kind: 'quaternion', xyzw: [-0.5, 0.5, -0.5, 0.5] });
  assert.deepEqual(readPaste('1e-3 2E+2 .5 -7'), { kind: 'quaternion?', numbers: [1e-3, 200, 0.5, -7] });
});

const { withPage } = pageFixture();

test('the page fills the panel, and asks when four or three numbers are ambiguous', async () => {
  await withPage(async (page) => {
    await page.fill('#paste-input', 'orientation: {x: 0.0, y: 0.0, z: 0.7071067811865476, w: 0.7071067811865476}');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
    assert.deepEqual(await values(page, EULER), ['90.000', '0.000', '0.000']);

    // Unity's (x, y, z, w): asked, then filled in the order chosen.
    await page.fill('#paste-input', '(0.70711, 0.00000, 0.00000, 0.70711)');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), false);
    assert.match(await page.$eval('#paste-question', (el) => el.textContent), /in which order/);
    await screenshot(page, 'paste-question.png', { fullPage: false });
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.707', '0.000', '0.000']);
    await page.fill('#paste-input', '(0.70711, 0.00000, 0.00000, 0.70711)');
    await page.click('#paste-fill');
    await page.check('input[name="paste-answer"][value="wxyz"]');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);

    // A NumPy matrix.
    await page.fill('#paste-input', 'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, MATRIX), ['0.000', '-1.000', '0.000', '1.000', '0.000', '0.000', '0.000', '0.000', '1.000']);

    // Three numbers in radians.
    await page.fill('#paste-input', '[1.5707963267948966, 0, 0]');
    await page.click('#paste-fill');
    await page.check('input[name="paste-answer"][value="rad"]');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#euler-units', (el) => el.value), 'rad');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);

    // A column-major 4×4 (three.js `elements`): the rotation, not its inverse.
    await page.fill('#paste-input', '[0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, MATRIX), ['0.000', '-1.000', '0.000', '1.000', '0.000', '0.000', '0.000', '0.000', '1.000']);
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /upper 3×3 of the 4×4 \(read column by column/);

    // three.js's Euler, order ZYX, while the page shows YXZ in degrees: the page takes its order and radians.
    const THREE = await import('three');
    await page.selectOption('#euler-seq', 'YXZ');
    await page.selectOption('#euler-units', 'deg');
    await page.fill('#paste-input', "Euler {isEuler: true, _x: 0.1, _y: 0.2, _z: 0.3, _order: 'ZYX', _onChangeCallback: ƒ}");
    await page.click('#paste-fill');
    assert.deepEqual([await page.$eval('#euler-seq', (el) => el.value), await page.$eval('#euler-units', (el) => el.value)], ['ZYX', 'rad']);
    await page.selectOption('#precision', 'full');
    const tq = new THREE.Quaternion().setFromEuler(new THREE.Euler(0.1, 0.2, 0.3, 'ZYX'));
    const q = (await values(page, QUAT)).map(Number);
    assert.ok(quatDistance([tq.w, tq.x, tq.y, tq.z], q) < 1e-15, `three.js ${tq.toArray()} vs the page ${q}`);
    await page.selectOption('#precision', '3');
    // The same as three.js code: order and radians taken from it, and said.
    await page.selectOption('#euler-seq', 'YXZ');
    await page.selectOption('#euler-units', 'deg');
    await page.fill('#paste-input', "mesh.rotation.copy(new THREE.Euler(0.1, 0.2, 0.3, 'ZYX'));");
    await page.click('#paste-fill');
    assert.deepEqual([await page.$eval('#euler-seq', (el) => el.value), await page.$eval('#euler-units', (el) => el.value)], ['ZYX', 'rad']);
    assert.equal(await page.$eval('#paste-status', (el) => el.textContent), 'Read as three.js’s Euler: filled the Euler angles (ZYX, radians).');
    assert.ok(quatDistance([tq.w, tq.x, tq.y, tq.z], (await values(page, QUAT)).map(Number)) < 1e-3);

    await page.fill('#paste-input', '1 2 3 4 5');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /^Found 5 numbers/);

    // Roll, pitch and yaw by name: ZYX intrinsic, yaw first, whatever the convention shown.
    await page.selectOption('#euler-seq', 'XYZ');
    await page.fill('#paste-input', 'roll: 10, pitch: 20, yaw: 30');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-question', (el) => el.textContent), /^Roll, pitch and yaw: ZYX intrinsic/);
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#euler-seq', (el) => el.value), 'ZYX');
    assert.deepEqual(await values(page, EULER), ['30.000', '20.000', '10.000']);
    // ROS's radians: ticked as the likely answer when every angle looks like one.
    await page.fill('#paste-input', 'roll: 0.1\npitch: 0.2\nyaw: 0.3');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('input[name="paste-answer"]:checked', (el) => el.value), 'rad');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#euler-units', (el) => el.value), 'rad');
    // Taken as degrees anyway: filled, and the panel's warning is repeated where the paste is.
    await page.fill('#paste-input', 'roll: 0.15, pitch: 0.2, yaw: 0.3');
    await page.click('#paste-fill');
    await page.check('input[name="paste-answer"][value="deg"]');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#paste-status', (el) => el.textContent), 'Filled the Euler angles (ZYX, degrees). The panel warns: Radians?');

    // Angles named by axis go to their axes in the convention shown (in ZYX: z first), never by position.
    await page.fill('#paste-input', 'x: 10\ny: 20\nz: 30');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-question', (el) => el.textContent), /^Angles named by axis/);
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, EULER), ['30.000', '20.000', '10.000']);
    await page.selectOption('#euler-seq', 'ZXZ');
    await page.fill('#paste-input', 'x: 1, y: 2, z: 3');
    await page.click('#paste-fill');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /need a convention that turns about three different axes; ZXZ/);
    await page.selectOption('#euler-seq', 'ZYX');

    // What a panel refuses is not reported as filled.
    await page.fill('#paste-input', '{"x": 0, "y": 0, "z": 0, "w": 0}');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /^Put into the quaternion panel, which refused it/);
    await page.fill('#paste-input', 'NaN, 0, 0, 1');
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /^NaN and infinities/);
  });
});

test('on a fresh page, URDF, SciPy and tf fill their own convention and unit, without asking', async () => {
  await withPage(async (page) => {
    const fillWith = async (text) => {
      await page.fill('#paste-input', text);
      await page.click('#paste-fill');
      assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), true, `${text}: nothing to ask`);
      return page.$eval('#paste-status', (el) => el.textContent);
    };
    const settings = () => page.evaluate(() => [document.getElementById('euler-seq').value, document.getElementById('euler-units').value]);
    // 90° about z, not ZYX (0, 0, 1.5708), which is 90° about x.
    assert.equal(await fillWith('<origin rpy="0 0 1.5708"/>'), 'Read as URDF’s rpy: filled the Euler angles (xyz, radians).');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
    assert.deepEqual(await settings(), ['xyz', 'rad']);
    assert.equal(await fillWith("R.from_euler('xyz', [90, 0, 0], degrees=True)"), 'Read as SciPy’s from_euler: filled the Euler angles (xyz, degrees).');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.707', '0.000', '0.000']);
    assert.deepEqual(await settings(), ['xyz', 'deg']);
    await page.selectOption('#euler-seq', 'ZYX');
    assert.equal(await fillWith('quaternion_from_euler(0, 0, 1.5708)'), 'Read as tf’s quaternion_from_euler (axes sxyz): filled the Euler angles (xyz, radians).');
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
    // A sequence the text names in a form not read here: refused, nothing filled.
    await page.fill('#paste-input', "eul2quat([0 0 1.5708], 'XYZ')");
    await page.click('#paste-fill');
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /^The text names the Euler sequence “XYZ”/);
    assert.deepEqual(await values(page, QUAT), ['0.707', '0.000', '0.000', '0.707']);
  });
});

test("Godot 4's Basis is its columns; Unreal's FRotator is its preset's; a flat 4×4 without translation is asked", () => {
  // Basis(Vector3(0, 0, 1), deg_to_rad(30)) printed by Godot 4: columns X, Y, Z.
  const c = 0.866025;
  assert.deepEqual(readPaste('[X: (0.866025, 0.5, 0), Y: (-0.5, 0.866025, 0), Z: (0, 0, 1)]'),
    { kind: 'matrix', m: [c, -0.5, 0, 0.5, c, 0, 0, 0, 1], from: 9, columnMajor: true, tool: 'Godot 4’s Basis (its columns X, Y, Z)' });
  // A Transform3D: the same basis, its origin O beside it.
  assert.deepEqual(readPaste('[X: (0.866025, 0.5, 0), Y: (-0.5, 0.866025, 0), Z: (0, 0, 1), O: (1, 2, 3)]').m, [c, -0.5, 0, 0.5, c, 0, 0, 0, 1]);
  // FRotator(30, 45, 60).ToString(): by the preset, never by position nor Y= as a quaternion's y.
  const r = readPaste('P=30.000000 Y=45.000000 R=60.000000');
  assert.deepEqual([r.kind, r.preset, r.angles], ['preset', 'unreal-engine', [30, 45, 60]]);
  // The editor's copy of the same FRotator (ExportText), which by its names read as plain roll, pitch, yaw.
  const copied = readPaste('(Pitch=30.000000,Yaw=45.000000,Roll=60.000000)');
  assert.deepEqual([copied.kind, copied.preset, copied.angles], ['preset', 'unreal-engine', [30, 45, 60]]);
  // A flat list of 16 with no translation reads either way: asked. Printed as rows, or with a
  // translation, or three.js's elements, it tells.
  const flat = '0.866025 0.5 0 0 -0.5 0.866025 0 0 0 0 1 0 0 0 0 1';
  assert.deepEqual(readPaste(flat), { kind: 'matrix?', byRows: [c, 0.5, 0, -0.5, c, 0, 0, 0, 1], byColumns: [c, -0.5, 0, 0.5, c, 0, 0, 0, 1] });
  assert.equal(readPaste(flat.replace(/ 0 0 0 1$/, ' 1 2 3 1')).columnMajor, true);
  // Both readings the same matrix (the identity): nothing to ask.
  assert.deepEqual(readPaste('1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1'), { kind: 'matrix', m: [1, 0, 0, 0, 1, 0, 0, 0, 1], from: 16 });
  assert.deepEqual(readPaste('0.866025 0.5 0 0\n-0.5 0.866025 0 0\n0 0 1 0\n0 0 0 1').m, [c, 0.5, 0, -0.5, c, 0, 0, 0, 1]);
  assert.deepEqual(readPaste('[[0.866025, 0.5, 0, 0], [-0.5, 0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]').m, [c, 0.5, 0, -0.5, c, 0, 0, 0, 1]);
});

test('on the page: Godot 4 Basis +30° about z, Unreal FRotator through its preset, a flat 4×4 asked', async () => {
  await withPage(async (page) => {
    const fillWith = async (text) => { await page.fill('#paste-input', text); await page.click('#paste-fill'); };
    await fillWith('[X: (0.866025, 0.5, 0), Y: (-0.5, 0.866025, 0), Z: (0, 0, 1)]');
    assert.deepEqual(await values(page, EULER), ['30.000', '0.000', '0.000']);
    assert.match(await page.$eval('#paste-status', (el) => el.textContent), /^Read as Godot 4’s Basis \(its columns X, Y, Z\): filled the matrix/);

    await fillWith('P=30.000000 Y=45.000000 R=60.000000');
    assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), true, 'nothing to ask');
    assert.deepEqual([await page.$eval('#euler-seq', (el) => el.value), await page.$eval('#euler-units', (el) => el.value)], ['ZYX', 'deg']);
    assert.deepEqual(await values(page, EULER), ['45.000', '-30.000', '-60.000']);
    assert.equal(await page.$eval('#tool-select', (el) => el.value), 'unreal-engine');
    assert.deepEqual(await values(page, ['tool-a1', 'tool-a2', 'tool-a3']), ['30.000', '45.000', '60.000']);
    assert.match(await page.$eval('#euler-notice', (el) => el.textContent), /Pitch 30, Yaw 45, Roll 60 by the Unreal Engine preset, which negates Pitch and Roll/);

    // Babylon.js's m of RotationZ(π/6): its translation is 0, so the list alone does not tell.
    await fillWith('0.866025 0.5 0 0 -0.5 0.866025 0 0 0 0 1 0 0 0 0 1');
    assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), false);
    assert.match(await page.$eval('#paste-question', (el) => el.textContent), /^Sixteen numbers in one list/);
    await page.check('input[name="paste-answer"][value="columns"]');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, EULER), ['30.000', '0.000', '0.000']);
    await fillWith('0.866025 0.5 0 0 -0.5 0.866025 0 0 0 0 1 0 0 0 0 1');
    await page.check('input[name="paste-answer"][value="rows"]');
    await page.click('#paste-fill');
    assert.deepEqual(await values(page, EULER), ['-30.000', '0.000', '0.000']);
    await screenshot(page.locator('#paste'), 'paste-godot-unreal.png');
  });
});

test('an answer is for the text it was asked about: a text edited before Fill is asked about again', async () => {
  await withPage(async (page) => {
    // 0.1, 0.2, 0.3 look like radians, and Radians is ticked; 10, 20, 30 typed over them was
    // filled as radians, the earlier answer taken without a question.
    await page.fill('#paste-input', '0.1, 0.2, 0.3');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('input[name="paste-answer"]:checked', (el) => el.value), 'rad');
    await page.fill('#paste-input', '10, 20, 30');
    assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), true);
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#paste-choice', (el) => el.hidden), false, 'asked again');
    assert.equal(await page.$eval('input[name="paste-answer"]:checked', (el) => el.value), 'deg');
    await page.click('#paste-fill');
    assert.equal(await page.$eval('#euler-units', (el) => el.value), 'deg');
  });
});
