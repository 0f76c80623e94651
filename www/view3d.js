// The 3D view: a body with its own X/Y/Z axes over faint world axes, Z up, turned by the
// current rotation. Dragging is a trackball in the world frame; the view only *reports*
// rotations (as axis + angle in world coordinates) — the page composes them with rotkit.

import * as THREE from './vendor/three.module.js';

const AXIS_COLORS = [0xe5484d, 0x30a46c, 0x3e7bfa];

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}

function labelSprite(text, color, size = 0.32, opacity = 1) {
  const c = document.createElement('canvas');
  c.width = c.height = 128;
  const g = c.getContext('2d');
  g.font = 'bold 92px system-ui, sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillStyle = color;
  g.fillText(text, 64, 70);
  const tex = new THREE.CanvasTexture(c);
  tex.colorSpace = THREE.SRGBColorSpace;
  const mat = new THREE.SpriteMaterial({ map: tex, transparent: true, opacity, depthTest: false });
  const s = new THREE.Sprite(mat);
  s.scale.set(size, size, size);
  s.renderOrder = 10;
  return s;
}

function hex(n) { return '#' + n.toString(16).padStart(6, '0'); }

function arrow(dir, color, length, radius) {
  const g = new THREE.Group();
  const mat = new THREE.MeshLambertMaterial({ color });
  const shaftLen = length - radius * 4;
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, shaftLen, 16), mat);
  shaft.position.y = shaftLen / 2;
  const head = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, radius * 4, 20), mat);
  head.position.y = shaftLen + radius * 2;
  g.add(shaft, head);
  // Cylinder/cone geometries point along +Y; turn the group to point along dir.
  g.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.clone().normalize());
  return g;
}

export function createView(container, { onRotate, onRotateEnd, onRotateStart, onRotateCancel, onKeyTurn } = {}) {
  if (!webglAvailable()) {
    const p = document.createElement('p');
    p.className = 'view-fallback';
    p.textContent = 'The 3D view needs WebGL, which this browser has turned off. Every conversion still works.';
    container.append(p);
    return { setQuaternion() {}, setTheme() {}, available: false };
  }

  const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: false });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  const canvas = renderer.domElement;
  canvas.setAttribute('aria-hidden', 'true');
  container.append(canvas);

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(32, 1, 0.1, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(5.2, 3.4, 2.9);
  camera.lookAt(0, 0, 0);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x667080, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.7);
  sun.position.set(3, 2, 5);
  scene.add(sun);
  const fill = new THREE.DirectionalLight(0xffffff, 0.5);
  fill.position.set(-3, -4, -1);
  scene.add(fill);

  // World: faint axes and a faint grid in the XY plane.
  const world = new THREE.Group();
  const grid = new THREE.GridHelper(4, 8, 0x888888, 0x888888);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in XZ; put it in XY (Z up)
  grid.material.transparent = true;
  grid.material.opacity = 0.16;
  grid.position.z = -1.05;
  world.add(grid);
  const worldAxisMats = [];
  for (let i = 0; i < 3; i++) {
    const d = new THREE.Vector3(); d.setComponent(i, 1);
    const geo = new THREE.BufferGeometry().setFromPoints([d.clone().multiplyScalar(-1.9), d.clone().multiplyScalar(1.9)]);
    const mat = new THREE.LineDashedMaterial({ color: AXIS_COLORS[i], transparent: true, opacity: 0.45, dashSize: 0.08, gapSize: 0.06 });
    const line = new THREE.Line(geo, mat);
    line.computeLineDistances();
    world.add(line);
    worldAxisMats.push(mat);
    const lbl = labelSprite('xyz'[i], hex(AXIS_COLORS[i]), 0.26, 0.55);
    lbl.position.copy(d.clone().multiplyScalar(2.08));
    world.add(lbl);
  }
  scene.add(world);

  // The body: a slab, longest along its X (a "nose" marks +X), with its own axes.
  const body = new THREE.Group();
  const slabMat = new THREE.MeshLambertMaterial({ color: 0xc9ced6, transparent: true, opacity: 0.88 });
  const slab = new THREE.Mesh(new THREE.BoxGeometry(1.5, 0.95, 0.34), slabMat);
  body.add(slab);
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(slab.geometry), new THREE.LineBasicMaterial({ color: 0x4b5563, transparent: true, opacity: 0.7 }));
  body.add(edges);
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.2, 0.36, 24), new THREE.MeshLambertMaterial({ color: 0xf0b429 }));
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = 0.93;
  body.add(nose);
  const top = new THREE.Mesh(new THREE.BoxGeometry(0.5, 0.5, 0.02), new THREE.MeshLambertMaterial({ color: 0x3e7bfa }));
  top.position.z = 0.18;
  body.add(top);
  for (let i = 0; i < 3; i++) {
    const d = new THREE.Vector3(); d.setComponent(i, 1);
    body.add(arrow(d, AXIS_COLORS[i], 1.45, 0.03));
    const lbl = labelSprite('XYZ'[i], hex(AXIS_COLORS[i]), 0.34);
    lbl.position.copy(d.clone().multiplyScalar(1.68));
    body.add(lbl);
  }
  scene.add(body);

  let width = 0, height = 0, pending = false;
  function render() {
    pending = false;
    renderer.render(scene, camera);
  }
  function requestRender() {
    if (!pending) { pending = true; requestAnimationFrame(render); }
  }
  function resize() {
    const r = container.getBoundingClientRect();
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (w === width && h === height) return;
    width = w; height = h;
    renderer.setSize(w, h, false);
    canvas.style.width = '100%';
    canvas.style.height = '100%';
    camera.aspect = w / h;
    // Keep the whole body in view on narrow (portrait) canvases.
    camera.fov = w < h ? 40 : 32;
    camera.updateProjectionMatrix();
    requestRender();
  }
  new ResizeObserver(resize).observe(container);
  resize();

  // --- trackball ---------------------------------------------------------------------------
  // Map a pointer position to a point on a virtual sphere (Bell's trackball: sphere inside,
  // hyperbolic sheet outside), in camera coordinates (x right, y up, z toward the viewer).
  function sphere(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    const s = Math.min(r.width, r.height) * 0.45;
    const x = (clientX - (r.left + r.width / 2)) / s;
    const y = -(clientY - (r.top + r.height / 2)) / s;
    const d2 = x * x + y * y;
    const z = d2 <= 0.5 ? Math.sqrt(1 - d2) : 0.5 / Math.sqrt(d2);
    return new THREE.Vector3(x, y, z).normalize();
  }
  function camToWorld(v) { return v.clone().applyQuaternion(camera.quaternion); }

  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    // A touch is left to the browser until it moves sideways (touch-action below): a
    // preventDefault here would stop a vertical swipe from scrolling the page.
    if (e.pointerType !== 'touch') e.preventDefault();
    container.focus({ preventScroll: true });
    canvas.setPointerCapture(e.pointerId);
    drag = { id: e.pointerId, last: sphere(e.clientX, e.clientY), moved: false };
    onRotateStart?.();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const p = sphere(e.clientX, e.clientY);
    const axis = new THREE.Vector3().crossVectors(drag.last, p);
    const len = axis.length();
    if (len < 1e-9) return;
    const angle = Math.atan2(len, drag.last.dot(p)) * 1.6;
    drag.last = p;
    drag.moved = true;
    const w = camToWorld(axis.divideScalar(len));
    onRotate?.([w.x, w.y, w.z], angle);
  });
  const end = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const moved = drag.moved;
    drag = null;
    // A cancelled drag is one the browser took over (a swipe that became a scroll): what it
    // turned is undone.
    if (e.type === 'pointercancel') onRotateCancel?.();
    else if (moved) onRotateEnd?.();
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  // On a touch screen a vertical swipe scrolls the page, as everywhere else, and a pinch
  // zooms; a drag that starts sideways turns the body (as <model-viewer> does), and may
  // then go any way.
  canvas.style.touchAction = 'pan-y pinch-zoom';

  // Keyboard: arrows turn about the screen's vertical and horizontal axes.
  container.addEventListener('keydown', (e) => {
    const step = (e.shiftKey ? 1 : 5) * Math.PI / 180;
    let axis = null, sign = 1;
    switch (e.key) {
      case 'ArrowLeft': axis = new THREE.Vector3(0, 1, 0); sign = -1; break;
      case 'ArrowRight': axis = new THREE.Vector3(0, 1, 0); break;
      case 'ArrowUp': axis = new THREE.Vector3(1, 0, 0); sign = -1; break;
      case 'ArrowDown': axis = new THREE.Vector3(1, 0, 0); break;
      case 'PageUp': axis = new THREE.Vector3(0, 0, 1); break;
      case 'PageDown': axis = new THREE.Vector3(0, 0, 1); sign = -1; break;
      default: return;
    }
    e.preventDefault();
    const w = camToWorld(axis);
    onRotate?.([w.x, w.y, w.z], sign * step);
    onRotateEnd?.();
    onKeyTurn?.();
  });

  return {
    available: true,
    canvas,
    /** q as [x, y, z, w] */
    setQuaternion(q) {
      body.quaternion.set(q[0], q[1], q[2], q[3]);
      requestRender();
    },
    setTheme(dark) {
      slabMat.color.set(dark ? 0x8b95a5 : 0xc9ced6);
      edges.material.color.set(dark ? 0xd1d5db : 0x4b5563);
      grid.material.opacity = dark ? 0.22 : 0.16;
      for (const m of worldAxisMats) m.opacity = dark ? 0.6 : 0.45;
      requestRender();
    },
  };
}
