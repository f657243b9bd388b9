#!/usr/bin/env node
// Screenshots a page of the built site, as a reader would see it, for looking at changes by eye.
// Usage: node scripts/screenshot.mjs <url> <out.png> [width=1280] [height=900] [--full] [--dark] [--wait=ms]
// Serve the build first: `npm run preview` (dist/), or `QE_OUT_DIR=<folder> npx vite preview --port <p>`.
import { chromium } from '@playwright/test';
import { CHROMIUM_FLAGS, findChromium } from './browser.mjs';

const [url, out, w = '1280', hgt = '900'] = process.argv.slice(2).filter((a) => !a.startsWith('--'));
if (!url || !out) {
  console.error('usage: node scripts/screenshot.mjs <url> <out.png> [width] [height] [--full] [--dark] [--wait=ms]');
  process.exit(2);
}
const flag = (name) => process.argv.includes(`--${name}`);
const wait = Number((process.argv.find((a) => a.startsWith('--wait=')) ?? '--wait=800').slice(7));
const browser = await chromium.launch({ executablePath: findChromium()?.path, args: CHROMIUM_FLAGS });
const page = await browser.newPage({
  viewport: { width: Number(w), height: Number(hgt) },
  colorScheme: flag('dark') ? 'dark' : 'light',
  hasTouch: Number(w) < 500,
  isMobile: Number(w) < 500,
});
page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && console.log(`[${m.type()}] ${m.text()}`));
page.on('pageerror', (e) => console.log(`[pageerror] ${e.message}`));
await page.goto(url);
await page.waitForTimeout(wait);
await page.screenshot({ path: out, fullPage: flag('full') });
await browser.close();
console.log(`wrote ${out}`);
