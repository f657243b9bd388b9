#!/usr/bin/env node
// npm run audit — Lighthouse (12.2.3, which runs on Node 20) on the built article, mobile settings,
// with the system Chromium; prints the four scores. A benchmark: it prints, it does not fail a build.
// Run `npm run build` first (or set QE_OUT_DIR to the build's folder).
// Usage: node scripts/audit.mjs [page=index.html] [--desktop]
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { preview } from 'vite';
import { CHROMIUM_FLAGS, findChromium } from './browser.mjs';

const pagePath = process.argv.slice(2).find((a) => !a.startsWith('--')) ?? 'index.html';
const desktop = process.argv.includes('--desktop');
const port = 4390;
// Served as `npm start` serves it (vite.config.ts), text gzip-compressed: Lighthouse simulates a slow
// link, over which the site sent uncompressed scored 29–36 (docs/performance.md). Resolves once it listens.
const server = await preview({ preview: { port, strictPort: true }, logLevel: 'warn' });

const chromium = findChromium({ full: true });
if (!chromium) {
  console.error('audit: no Chromium found (run node scripts/ensure-browser.mjs)');
  process.exit(1);
}
const chrome = await chromeLauncher.launch({
  chromePath: chromium.path,
  chromeFlags: ['--headless=new', ...CHROMIUM_FLAGS.filter((f) => f !== '--no-first-run')],
});
try {
  const url = `http://127.0.0.1:${port}/${pagePath}`;
  const result = await lighthouse(url, {
    port: chrome.port,
    output: 'json',
    logLevel: 'error',
    onlyCategories: ['performance', 'accessibility', 'best-practices', 'seo'],
    ...(desktop ? { formFactor: 'desktop', screenEmulation: { mobile: false, width: 1350, height: 940, deviceScaleFactor: 1, disabled: false } } : {}),
  });
  const lhr = result.lhr;
  console.log(`Lighthouse ${lhr.lighthouseVersion} on ${url} (${desktop ? 'desktop' : 'mobile'} settings, ${lhr.environment.hostUserAgent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'})`);
  for (const cat of Object.values(lhr.categories)) console.log(`  ${cat.title.padEnd(16)} ${Math.round((cat.score ?? 0) * 100)}`);
  const m = (id) => lhr.audits[id]?.displayValue ?? 'n/a';
  console.log(`  FCP ${m('first-contentful-paint')}, LCP ${m('largest-contentful-paint')}, TBT ${m('total-blocking-time')}, CLS ${m('cumulative-layout-shift')}, SI ${m('speed-index')}`);
  // Where the time goes, for the next engineer: the DOM's size, the main thread's work by kind.
  const work = lhr.audits['mainthread-work-breakdown']?.details?.items ?? [];
  console.log(`  DOM ${m('dom-size')}; main thread ${m('mainthread-work-breakdown')}: ${work.slice(0, 4).map((w) => `${w.groupLabel} ${Math.round(w.duration)} ms`).join(', ')}`);
  for (const cat of Object.values(lhr.categories)) {
    const failing = cat.auditRefs.map((r) => lhr.audits[r.id]).filter((a) => a && a.score !== null && a.score < 1 && a.scoreDisplayMode !== 'informative' && a.scoreDisplayMode !== 'manual' && a.scoreDisplayMode !== 'notApplicable');
    if (cat.id !== 'performance' && failing.length) console.log(`  ${cat.title}: ${failing.map((a) => a.id).join(', ')}`);
  }
} finally {
  await chrome.kill();
  await server.close();
}
