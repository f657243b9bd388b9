// Shared test fixtures: every page counts the WebGL contexts it creates and fails the test on any
// console error or warning or page error (a test that provokes one on purpose lists it as allowed).
import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { test as base, expect, type Page } from '@playwright/test';
import { Matrix4, Vector3 } from 'three';
import { decodePng, pixel, type Image } from './png.ts';

export interface ConsoleWatch {
  messages: string[];
  allow(pattern: RegExp): void;
}

export const test = base.extend<{ consoleWatch: ConsoleWatch }>({
  consoleWatch: [
    async ({ page }, use) => {
      const messages: string[] = [];
      const allowed: RegExp[] = [];
      page.on('console', (msg) => {
        if (msg.type() === 'error' || msg.type() === 'warning') messages.push(`${msg.type()}: ${msg.text()}`);
      });
      page.on('pageerror', (err) => messages.push(`pageerror: ${err.message}`));
      await page.addInitScript(() => {
        const w = window as unknown as { __contexts: { webgl: number; webgl2: number } };
        w.__contexts = { webgl: 0, webgl2: 0 };
        const original = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
          const ctx = (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
          if (ctx && (type === 'webgl' || type === 'experimental-webgl')) w.__contexts.webgl++;
          if (ctx && type === 'webgl2') w.__contexts.webgl2++;
          return ctx;
        } as typeof original;
      });
      await use({ messages, allow: (p) => allowed.push(p) });
      const unexpected = messages.filter((m) => !allowed.some((p) => p.test(m)));
      expect(unexpected, 'console errors or warnings').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/** Waits until the pane `key` ("demo/pane") is mounted and the stage has drawn at least once. */
export async function waitForPane(page: Page, key: string): Promise<void> {
  await page.waitForFunction((k) => {
    const hook = window.__quaternionExplainer;
    return !!hook && hook.panes().includes(k) && hook.stats().frames > 0;
  }, key);
  await settle(page);
}

/** The views ("<demo>/<pane>") whose boxes are on screen now, found from the page's layout, not from the stage. */
export async function panesOnScreen(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('[data-pane]')]
      .filter((el) => {
        const r = el.getBoundingClientRect();
        return r.bottom > 0 && r.top < innerHeight && r.width > 0;
      })
      .map((el) => `${el.closest('figure')!.getAttribute('data-demo')}/${el.dataset.pane}`),
  );
}

/** Waits for two animation frames, so that a requested render has happened. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

export async function contexts(page: Page): Promise<{ webgl: number; webgl2: number }> {
  return page.evaluate(() => (window as unknown as { __contexts: { webgl: number; webgl2: number } }).__contexts);
}

/**
 * Projects a world point with the pane's camera, in the test (three.js in Node), from the camera
 * matrices the page reports; gives CSS pixels from the viewport's top left.
 */
export async function projectInTest(page: Page, key: string, point: Vector3): Promise<{ x: number; y: number }> {
  const cam = await page.evaluate((k) => window.__quaternionExplainer!.camera(k), key);
  if (!cam) throw new Error(`no pane ${key}`);
  const view = new Matrix4().fromArray(cam.matrixWorldInverse);
  const proj = new Matrix4().fromArray(cam.projectionMatrix);
  const ndc = point.clone().applyMatrix4(view).applyMatrix4(proj);
  return { x: cam.rect.left + ((ndc.x + 1) / 2) * cam.rect.width, y: cam.rect.top + ((1 - ndc.y) / 2) * cam.rect.height };
}

/** A screenshot of the viewport, decoded. */
export async function shot(page: Page): Promise<Image> {
  return decodePng(await page.screenshot({ scale: 'css' }));
}

export function hexToRgb(hex: string): [number, number, number] {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

export function colourDistance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
}

/** A screenshot of part of the viewport, decoded, with the page position of its top-left pixel. */
export interface Shot {
  img: Image;
  ox: number;
  oy: number;
}

/** A screenshot of `box` (CSS pixels from the viewport's top left, widened to whole pixels) only. */
export async function shotOf(page: Page, box: { x: number; y: number; width: number; height: number }): Promise<Shot> {
  const x = Math.floor(box.x);
  const y = Math.floor(box.y);
  const clip = { x, y, width: Math.ceil(box.x + box.width) - x, height: Math.ceil(box.y + box.height) - y };
  return { img: decodePng(await page.screenshot({ clip, scale: 'css' })), ox: x, oy: y };
}

/**
 * How many pixels of the (2r+1)² square around `at` (CSS pixels from the viewport's top left) are
 * within `tol` of `rgb` on screen now. Takes a screenshot of that square only (a full one costs
 * three times as long here); a point off screen has none.
 */
export async function countOnScreen(page: Page, at: { x: number; y: number }, rgb: readonly number[], r = 2, tol = 40): Promise<number> {
  const view = page.viewportSize()!;
  const x0 = Math.max(0, Math.round(at.x) - r);
  const y0 = Math.max(0, Math.round(at.y) - r);
  const x1 = Math.min(view.width, Math.round(at.x) + r + 1);
  const y1 = Math.min(view.height, Math.round(at.y) + r + 1);
  if (x1 <= x0 || y1 <= y0) return 0;
  const { img, ox, oy } = await shotOf(page, { x: x0, y: y0, width: x1 - x0, height: y1 - y0 });
  return countNear(img, at.x - ox, at.y - oy, rgb, r, tol);
}

/** How many pixels of the (2r+1)² square around (x, y) are within `tol` of `rgb`. */
export function countNear(img: Image, x: number, y: number, rgb: readonly number[], r = 2, tol = 40): number {
  let n = 0;
  for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) if (colourDistance(pixel(img, x + dx, y + dy), rgb) <= tol) n++;
  return n;
}

/** The sub-folder server (a course site's folder) and the strict-CSP server, beside the main one. */
export const SUBFOLDER = '/courses/math101/quaternions/';
export function subfolderBase(baseURL: string | undefined): string {
  const u = new URL(baseURL!);
  return `http://127.0.0.1:${Number(u.port) + 5}${SUBFOLDER}`;
}
export function cspBase(baseURL: string | undefined): string {
  const u = new URL(baseURL!);
  return `http://127.0.0.1:${Number(u.port) + 6}/`;
}

/**
 * Serves `page` from the strict-CSP server from now on: returns that server's address and a check
 * that no page broke the policy and that nothing was asked of another host (every such request is
 * blocked and counted). Violations are reported as they happen, so navigating loses none.
 */
export async function strictPolicy(page: Page): Promise<{ base: string; expectClean(): void }> {
  const base = cspBase(test.info().project.use.baseURL);
  const own = new URL(base).host;
  const foreign: string[] = [];
  const violations: string[] = [];
  await page.context().route('**/*', (route) => {
    const url = new URL(route.request().url());
    if (url.protocol === 'data:' || url.protocol === 'blob:' || url.host === own) return route.continue();
    foreign.push(url.href);
    return route.abort();
  });
  await page.exposeFunction('__reportViolation', (v: string) => void violations.push(v));
  await page.addInitScript(() => {
    const report = (window as unknown as { __reportViolation: (v: string) => void }).__reportViolation;
    document.addEventListener('securitypolicyviolation', (e) => report(`${location.pathname}: ${e.violatedDirective} ${e.blockedURI}`));
  });
  return {
    base,
    expectClean() {
      expect(violations, 'Content-Security-Policy violations').toEqual([]);
      expect(foreign, 'requests to other hosts').toEqual([]);
    },
  };
}

/** Scrolls a page top to bottom so that every demo on it mounts. */
export async function scrollThrough(page: Page): Promise<void> {
  // The page grows as demos mount, so read its height on every step. A demo mounts when it comes
  // within 400 px of the screen, so steps of a screen and 300 px leave none out.
  const step = (await page.evaluate(() => innerHeight)) + 300;
  for (let y = 0; y <= (await page.evaluate(() => document.documentElement.scrollHeight)); y += step) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    await settle(page);
  }
  await page.waitForFunction(() => document.querySelectorAll('figure.demo:not(.demo--mounted)').length === 0, undefined, { timeout: 30_000 });
}

/**
 * Mounts every demo on a page the quick way: brings each figure not yet mounted into view in turn (a
 * jump, as a link to it would), instead of scrolling a screen at a time. The article's one
 * scroll-through, a reader's, is in budgets.spec.ts.
 */
export async function mountAll(page: Page): Promise<void> {
  await page.waitForFunction(
    () => {
      const waiting = [...document.querySelectorAll<HTMLElement>('figure.demo:not(.demo--mounted)')];
      waiting.find((f) => !f.dataset.mountStarted)?.scrollIntoView({ block: 'center' });
      return waiting.length === 0;
    },
    undefined,
    { timeout: 60_000, polling: 100 },
  );
}

/**
 * Nothing in the article reaches outside its section's box: a section contains its paint (content-visibility),
 * so whatever did would be cut off where the section ends, as the demos' overhang on a wide screen once was.
 */
export async function expectInsideSections(page: Page, what: string): Promise<void> {
  const outside = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('main > section')].flatMap((section) => {
      const box = section.getBoundingClientRect();
      return [...section.children]
        .filter((el) => {
          const r = el.getBoundingClientRect();
          return r.width > 0 && (r.left < box.left - 0.5 || r.right > box.right + 0.5);
        })
        .map((el) => `${el.tagName.toLowerCase()}#${el.id} in section#${section.id}`);
    }),
  );
  expect(outside, `${what}: cut off at the edge of their section`).toEqual([]);
}

/** The demo ids of src/demos/registry.ts (read as text: the definitions import CSS, which Node cannot). */
export const DEMO_IDS: readonly string[] = [
  ...readFileSync(new URL('../../src/demos/registry.ts', import.meta.url), 'utf8').matchAll(/^\s*'?([a-z][a-z0-9-]*)'?: \(\) => import\(/gm),
].map((m) => m[1]!);

/** Waits until demos have finished mounting and no frame has been drawn for 700 ms (at most 20 s). */
export async function waitForQuiet(page: Page): Promise<void> {
  await page.waitForFunction(() => document.querySelectorAll('figure.demo[aria-busy="true"]').length === 0, undefined, { timeout: 20_000 });
  const deadline = Date.now() + 20_000;
  let last = -1;
  while (Date.now() < deadline) {
    const frames = await page.evaluate(() => window.__quaternionExplainer?.stats().frames ?? 0);
    if (frames === last) return;
    last = frames;
    await page.waitForTimeout(700);
  }
}

/**
 * axe-core on the page as it is now: WCAG 2.1 A and AA and best practice, nothing found. With
 * `coloursOnly`, only the rules that a colour scheme can change (contrast), for the second scheme
 * of a page whose markup was already checked.
 */
export async function axe(page: Page, what: string, coloursOnly = false): Promise<void> {
  // Legacy mode runs axe in the page itself: the default opens a blank page for every check to merge
  // the results of cross-origin frames, which these pages do not have (measured: 4.5 s → 2.2 s a page).
  const builder = new AxeBuilder({ page }).setLegacyMode(true);
  const results = await (coloursOnly ? builder.withRules(['color-contrast', 'link-in-text-block']) : builder.withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'])).analyze();
  const found = results.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.length} × ${v.nodes[0]?.target.join(' ')} — ${v.help}`);
  expect(found, `axe violations on ${what}`).toEqual([]);
}
