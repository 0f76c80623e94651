// Shared set-up for the browser tests: the project's own server, Debian's Chromium through
// playwright-core, and a page that records console errors, uncaught exceptions and every
// request, so that each test can assert the page stayed clean and never left its origin;
// `pageFixture` wires the three together for a test file.

import { before, after } from 'node:test';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const OUT = path.join(ROOT, 'test-output');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

const ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** Start a server script that prints `listening on http://HOST:PORT/` when ready. */
export function startProcess(cmd, args, { env = {}, cwd = ROOT, ready = /listening on (http:\/\/\S+)/ } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { cwd, env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let done = false;
    const timer = setTimeout(() => {
      if (!done) { done = true; child.kill(); reject(new Error(`${cmd} ${args.join(' ')} did not report ready:\n${out}`)); }
    }, 30000);
    const onData = (d) => {
      out += d;
      const m = ready.exec(out);
      if (m && !done) {
        done = true;
        clearTimeout(timer);
        resolve({ url: m[1].endsWith('/') ? m[1] : m[1] + '/', child, stop: () => stopChild(child) });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => {
      if (!done) { done = true; clearTimeout(timer); reject(new Error(`${cmd} exited with ${code} before it was ready:\n${out}`)); }
    });
  });
}

function stopChild(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null || child.signalCode !== null) return resolve();
    child.once('exit', () => resolve());
    child.kill('SIGTERM');
  });
}

/** The project's server (`node scripts/serve.mjs`, PORT=0 picks a free port) serving www/. */
export async function startServer() {
  for (const f of ['www/index.html', 'www/pkg/rotkit.js', 'www/pkg/toolkit/rotkit.js', 'www/vendor/three.module.js']) {
    if (!fs.existsSync(path.join(ROOT, f)) && !process.env.ROTKIT_SERVER) {
      throw new Error(`${f} is missing: build the page first with \`bash scripts/build.sh web\``);
    }
  }
  const script = process.env.ROTKIT_SERVER || path.join(ROOT, 'scripts', 'serve.mjs');
  return startProcess(process.execPath, [script], { env: { PORT: '0', HOST: '127.0.0.1' } });
}

export async function launchBrowser() {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install -y chromium`);
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: ARGS });
}

/**
 * A fresh context + page that records problems (`touch`: a phone's, with a touch screen).
 * Returns { page, context, problems, requests }.
 * `problems` collects console errors, uncaught exceptions, failed requests and requests
 * outside the page's origin.
 */
export async function openPage(browser, baseUrl, { hash = '', colorScheme = 'light', viewport = { width: 1366, height: 900 }, permissions = [], touch = false } = {}) {
  const context = await browser.newContext({ colorScheme, viewport, acceptDownloads: true, serviceWorkers: 'block', ...(touch ? { hasTouch: true, isMobile: true } : {}) });
  if (permissions.length) await context.grantPermissions(permissions, { origin: new URL(baseUrl).origin });
  const page = await context.newPage();
  const origin = new URL(baseUrl).origin;
  const problems = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught exception: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    requests.push(u);
    if (!sameOrigin(u, origin)) problems.push(`request outside the origin: ${u}`);
  });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()} for ${r.url()}`); });
  await page.goto(baseUrl + hash);
  await page.waitForFunction(() => document.documentElement.dataset.ready);
  const ready = await page.evaluate(() => document.documentElement.dataset.ready);
  assert.equal(ready, 'true', 'the page should start (rotkit loaded)');
  return { page, context, problems, requests };
}

/**
 * A test file's server and Chromium: registers node:test hooks that start them (the server with
 * `start`, the project's own unless given) before the file's tests and stop them after.
 * `withPage(fn, opts)` opens a fresh page of the server's url with openPage's `opts`, runs
 * `fn(page, s)` (`s` is what openPage returns), asserts the page stayed clean, and always closes
 * the page's context. `server()` is the running server.
 */
export function pageFixture(start = startServer) {
  let server, browser;
  before(async () => {
    server = await start();
    browser = await launchBrowser();
  });
  after(async () => {
    await browser?.close();
    await server?.stop();
  });
  async function withPage(fn, opts = {}) {
    const s = await openPage(browser, server.url, opts);
    try {
      await fn(s.page, s);
      assertClean(s.problems);
    } finally {
      await s.context.close();
    }
  }
  return { withPage, server: () => server };
}

export function sameOrigin(u, origin) {
  if (u.startsWith('data:')) return true;
  if (u.startsWith('blob:')) u = u.slice(5);
  try { return new URL(u).origin === origin; } catch { return false; }
}

export function assertClean(problems) {
  assert.deepEqual(problems, [], 'no console errors, uncaught exceptions or outside requests');
}

export async function screenshot(page, name, opts = {}) {
  fs.mkdirSync(OUT, { recursive: true });
  const file = path.join(OUT, name);
  await page.screenshot({ path: file, ...opts });
  return file;
}

/** Type values into inputs (by id) and click a button. */
export async function fill(page, values) {
  for (const [id, v] of Object.entries(values)) await page.fill('#' + id, String(v));
}

export async function values(page, ids) {
  return page.evaluate((ids) => ids.map((id) => document.getElementById(id).value), ids);
}

export const QUAT = ['quat-w', 'quat-x', 'quat-y', 'quat-z'];
export const EULER = ['euler-1', 'euler-2', 'euler-3'];
export const MATRIX = ['m11', 'm12', 'm13', 'm21', 'm22', 'm23', 'm31', 'm32', 'm33'];
export const AXIS = ['axis-x', 'axis-y', 'axis-z', 'axis-angle'];
export const ROTVEC = ['rotvec-x', 'rotvec-y', 'rotvec-z'];
export const ALL_FIELDS = [...QUAT, ...EULER, ...MATRIX, ...AXIS, ...ROTVEC];

// --- independent reference math (not rotkit), for checking what the page shows ----------

/** Hamilton product of [w, x, y, z] quaternions. */
export function qmul(a, b) {
  const [aw, ax, ay, az] = a, [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

/** Quaternion [w, x, y, z] of Euler angles (radians) in sequence order; upper case = intrinsic. */
export function eulerToQuat(seq, angles) {
  const idx = [...seq.toLowerCase()].map((c) => 'xyz'.indexOf(c));
  const qs = idx.map((ax, i) => {
    const q = [Math.cos(angles[i] / 2), 0, 0, 0];
    q[ax + 1] = Math.sin(angles[i] / 2);
    return q;
  });
  const intrinsic = seq === seq.toUpperCase();
  return intrinsic ? qmul(qmul(qs[0], qs[1]), qs[2]) : qmul(qmul(qs[2], qs[1]), qs[0]);
}

/** |â − b̂| and |â + b̂| for quaternions a, b scaled to unit length. */
function chords(a, b) {
  const na = Math.hypot(...a), nb = Math.hypot(...b);
  return [Math.hypot(...a.map((v, i) => v / na - b[i] / nb)), Math.hypot(...a.map((v, i) => v / na + b[i] / nb))];
}

/**
 * Chordal distance between two rotations given as quaternions: the smaller of |â − b̂| and
 * |â + b̂| (q and −q are the same rotation). Accurate near 0 (no acos); about half the angle there.
 */
export function quatDistance(a, b) {
  return Math.min(...chords(a, b));
}

/**
 * Angle (radians) between two rotations given as quaternions, with atan2 (acos loses digits near
 * 0): |â ∓ b̂| = 2·sin(θ/4) and |â ± b̂| = 2·cos(θ/4), the smaller chord for q ≡ −q.
 */
export function quatAngle(a, b) {
  const [minus, plus] = chords(a, b);
  return 4 * Math.atan2(Math.min(minus, plus), Math.max(minus, plus));
}
