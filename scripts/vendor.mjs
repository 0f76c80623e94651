#!/usr/bin/env node
// Copy three.js's ES module build from node_modules into www/vendor/, so the page loads it
// from its own origin (no CDN). Follows the module's relative imports (three.module.js
// imports ./three.core.js in recent versions) so every file it needs is copied.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const srcDir = path.join(root, 'node_modules', 'three', 'build');
const outDir = path.join(root, 'www', 'vendor');
const entry = 'three.module.js';

if (!fs.existsSync(path.join(srcDir, entry))) {
  console.error(`vendor: ${path.relative(root, path.join(srcDir, entry))} is missing; run npm install (three is a devDependency).`);
  process.exit(1);
}

fs.mkdirSync(outDir, { recursive: true });
const seen = new Set();
const queue = [entry];
const IMPORT = /(?:import|export)\s[^'"]*?from\s*['"](\.\/[^'"]+)['"]|import\s*\(\s*['"](\.\/[^'"]+)['"]\s*\)|import\s*['"](\.\/[^'"]+)['"]/g;
while (queue.length) {
  const rel = queue.shift();
  if (seen.has(rel)) continue;
  seen.add(rel);
  const src = path.join(srcDir, rel);
  const text = fs.readFileSync(src, 'utf8');
  fs.mkdirSync(path.dirname(path.join(outDir, rel)), { recursive: true });
  fs.writeFileSync(path.join(outDir, rel), text);
  for (const m of text.matchAll(IMPORT)) {
    const dep = path.posix.normalize(path.posix.join(path.posix.dirname(rel), m[1] || m[2] || m[3]));
    if (!seen.has(dep)) queue.push(dep);
  }
}
const license = path.join(root, 'node_modules', 'three', 'LICENSE');
if (fs.existsSync(license)) fs.copyFileSync(license, path.join(outDir, 'three.LICENSE'));
const version = JSON.parse(fs.readFileSync(path.join(root, 'node_modules', 'three', 'package.json'), 'utf8')).version;
console.log(`vendor: three ${version} -> www/vendor/ (${[...seen].join(', ')})`);
