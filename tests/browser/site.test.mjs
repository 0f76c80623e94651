// `npm run build:site` output: static files with relative paths only, served from a
// sub-path by `python3 -m http.server`, work exactly like the page from the project server.

import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { ROOT, startProcess, pageFixture, values } from './helpers.mjs';

let tmp;
const { withPage, server } = pageFixture(async () => {
  tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'rotkit-site-'));
  const out = path.join(tmp, 'some', 'sub-path');
  execFileSync(process.execPath, [path.join(ROOT, 'scripts', 'build-site.mjs'), '--out', out], { cwd: ROOT, stdio: 'pipe' });
  const s = await startProcess('python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1', '--directory', tmp], {
    ready: /Serving HTTP on \S+ port (\d+)/,
  });
  return { ...s, url: `http://127.0.0.1:${/(\d+)\/?$/.exec(s.url)?.[1] ?? s.url}/some/sub-path/` };
});
after(() => {
  if (tmp) fs.rmSync(tmp, { recursive: true, force: true });
});

test('the static site works from a sub-path of python3 -m http.server', async () => {
  const base = server().url;
  const files = fs.readdirSync(path.join(tmp, 'some', 'sub-path'), { recursive: true });
  for (const f of ['index.html', 'app.js', 'style.css', 'pkg/rotkit.js', 'pkg/rotkit_bg.wasm', 'vendor/three.module.js']) {
    assert.ok(files.includes(f), `${f} is in the site`);
  }
  await withPage(async (page, s) => {
    await page.fill('#quat-w', '0.653');
    await page.fill('#quat-x', '-0.271');
    await page.fill('#quat-y', '0.653');
    await page.fill('#quat-z', '0.271');
    await page.click('#quat-apply');
    assert.deepEqual(await values(page, ['euler-1', 'euler-2', 'euler-3']), ['45.078', '90.000', '0.000']);
    assert.ok(await page.$('#view3d canvas'));
    assert.ok(s.requests.every((u) => u.startsWith(base) || u.startsWith('blob:') || u.startsWith('data:')), 'every request stays under the sub-path');
  });
});
