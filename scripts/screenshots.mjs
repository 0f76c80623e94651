#!/usr/bin/env node
// Screenshots of the whole calculator page, light and dark colour schemes, at desktop
// (1280 px) and phone (360 px) widths, into docs/screenshots/ (the README and reviews of the
// layout use them). Build the page first (`npm run build:web`); then
// `node scripts/screenshots.mjs`. The page is opened on a rotation with a Compose chain of
// three factors, one of them inverted, so that every card shows real content; the run fails
// if the page logs an error, leaves its origin or scrolls sideways.
//
// The PNGs are kept small: 1× device pixels, and, when pngquant is on the PATH
// (`apt-get install pngquant`), reduced to a palette (the page is flat colours and text;
// without pngquant they are written as Chromium makes them, about 3 times larger).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { ROOT, startServer, launchBrowser, openPage, assertClean } from '../tests/browser/helpers.mjs';

const OUT = path.join(ROOT, 'docs', 'screenshots');
// The Compose chain comes from the link: A = ZYX (30°, 20°, 10°), B⁻¹ = (90° about x)⁻¹, C.
const HASH = '#wxyz=0.8660254037844387,0,0.5,0&seq=ZYX&units=deg&prec=3'
  + '&f=euler~ZYX~deg~0~30, 20, 10&f=axisangle~ZYX~deg~1~1, 0, 0, 90&f=quat-wxyz~ZYX~deg~0~0.9239, 0, 0, 0.3827';
const SHOTS = [
  { name: 'calculator-1280-light.png', width: 1280, colorScheme: 'light' },
  { name: 'calculator-1280-dark.png', width: 1280, colorScheme: 'dark' },
  { name: 'calculator-360-light.png', width: 360, colorScheme: 'light' },
  { name: 'calculator-360-dark.png', width: 360, colorScheme: 'dark' },
];

function hasPngquant() {
  try { return /^\d+\.\d+/.test(execFileSync('pngquant', ['--version'], { encoding: 'utf8' })); } catch { return false; }
}

fs.mkdirSync(OUT, { recursive: true });
const server = await startServer();
const browser = await launchBrowser();
const shrink = hasPngquant();
if (!shrink) console.log('pngquant not found: the PNGs are not reduced');
try {
  for (const shot of SHOTS) {
    const s = await openPage(browser, server.url, { hash: HASH, colorScheme: shot.colorScheme, viewport: { width: shot.width, height: 900 } });
    const { page } = s;
    try {
      await page.fill('#frame-vec', '1, 2, 3'); // Tool: Unity (the default); Frames: FLU → RUF
      await page.fill('#paste-input', 'orientation: {x: 0.0, y: 0.0, z: 0.7071, w: 0.7071}');
      await page.evaluate(() => document.activeElement?.blur());
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      if (overflow > 0) throw new Error(`${shot.name}: the page scrolls sideways by ${overflow} px`);
      const file = path.join(OUT, shot.name);
      await page.screenshot({ path: file, fullPage: true, animations: 'disabled' });
      if (shrink) execFileSync('pngquant', ['--force', '--skip-if-larger', '--strip', '--quality', '60-90', '--output', file, '--', file]);
      assertClean(s.problems);
      console.log(`${path.relative(ROOT, file)}: ${(fs.statSync(file).size / 1024).toFixed(0)} KiB`);
    } finally {
      await s.context.close();
    }
  }
} finally {
  await browser.close();
  await server.stop();
}
