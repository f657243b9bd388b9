#!/usr/bin/env node
// npm run build:single — the whole site as ONE HTML file (dist-single/quaternions.html): scripts,
// styles, the math font and images inlined, so it opens from disk (file://) with no server and can
// be uploaded to an LMS as a single file. The same file is the embed page: quaternions.html?demo=<id>.
import { spawnSync } from 'node:child_process';
import { readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const out = resolve(process.env.QE_OUT_DIR ?? 'dist-single');
const r = spawnSync('npx', ['vite', 'build', '--mode', 'single', '--logLevel', 'warn'], {
  stdio: 'inherit',
  env: { ...process.env, QE_OUT_DIR: out },
});
if (r.status !== 0) process.exit(r.status ?? 1);

let html = readFileSync(join(out, 'index.html'), 'utf8');
const asset = (href) => readFileSync(join(out, href.replace(/^\.\//, '')), 'utf8');
html = html.replace(/<script type="module" crossorigin src="([^"]+)"><\/script>/g, (_m, src) => {
  const code = asset(src).replace(/<\/(script)/gi, '<\\/$1');
  return `<script type="module">${code}</script>`;
});
html = html.replace(/<link rel="stylesheet" crossorigin href="([^"]+)">/g, (_m, href) => `<style>${asset(href).replace(/<\/(style)/gi, '<\\/$1')}</style>`);
if (/\.\/assets\//.test(html)) {
  console.error('build-single: something still points at ./assets/ after inlining:', html.match(/[^"'(]*\.\/assets\/[^"')]*/g));
  process.exit(1);
}
for (const entry of readdirSync(out)) rmSync(join(out, entry), { recursive: true, force: true });
const file = join(out, 'quaternions.html');
writeFileSync(file, html);
const kib = (n) => `${(n / 1024).toFixed(0)} KiB`;
console.log(`build-single: wrote ${file}: ${kib(statSync(file).size)} (${kib(gzipSync(html).length)} gzipped)`);
