// The whole article on the production build, served with the strict Content-Security-Policy to a
// reader who prefers reduced motion, scrolled through once, and everything measured on the way: the
// weight budgets (printed every run), every demo inside its section, one WebGL2 context for every
// demo, a drawn pixel of the expected colour, nothing drawn while idle or on its own, nothing drawn
// out of sight, axe in both colour schemes, zero policy violations and zero requests to other
// hosts. Budgets: JavaScript before the text and first equation ≤ 40 KB gzipped; all JavaScript of
// the article ≤ 250 KB with every demo loaded; with every question too ≤ 270 KB (issue 18); the whole article as
// first loaded ≤ 500 KB (gzipped).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { axe, contexts, countOnScreen, DIST, expect, expectInsideSections, hexToRgb, panesOnScreen, projectInTest, scrollThrough, strictPolicy, test, waitForPane, waitForQuiet } from './fixtures/index.ts';

const KB = 1000;
const gz = (buf: Buffer | string): number => gzipSync(buf, { level: 9 }).length;
const kb = (n: number): string => `${(n / KB).toFixed(1)} KB`;

test('JavaScript needed before the text and the first equation are on screen: at most 40 KB gzipped', () => {
  const html = readFileSync(join(DIST, 'index.html'), 'utf8');
  // The text and the equations are in the HTML itself, typeset at build time.
  expect(html).toContain('<math class="tex"');
  expect(html.indexOf('<math class="tex"')).toBeLessThan(html.indexOf('data-demo='));
  const scripts = [...html.matchAll(/<script[^>]+src="\.\/([^"]+)"/g), ...html.matchAll(/<link rel="modulepreload"[^>]+href="\.\/([^"]+)"/g)].map((m) => m[1]!);
  expect(scripts.length).toBeGreaterThan(0);
  const total = scripts.reduce((sum, file) => sum + gz(readFileSync(join(DIST, file))), 0);
  console.log(`budget: JavaScript before first paint of the text: ${kb(total)} gzipped (${scripts.join(', ')}); budget 40 KB`);
  expect(total).toBeLessThanOrEqual(40 * KB);
});

test.describe('with a strict CSP and reduced motion', () => {
test.use({ reducedMotion: 'reduce' });
test('the article scrolled through: weight within budget, one WebGL2 context, drawn pixels, idle and out-of-sight views draw nothing, axe in both schemes, no CSP violation, no other host', async ({ page }) => {
  test.setTimeout(300_000);
  const policy = await strictPolicy(page);
  const bodies: { url: string; type: string; size: number }[] = [];
  const pending: Promise<void>[] = [];
  page.on('response', (r) => {
    if (r.status() >= 300 || r.url().startsWith('data:')) return;
    pending.push(
      r.body().then(
        (body) => void bodies.push({ url: r.url(), type: r.request().resourceType(), size: gz(body) }),
        () => undefined,
      ),
    );
  });
  const response = await page.goto(`${policy.base}index.html`);
  expect(response?.headers()['content-security-policy']).toContain("script-src 'self'");
  await page.waitForLoadState('load');
  await Promise.all(pending);
  const atTop = bodies.filter((b) => b.type === 'script').map((b) => b.url.split('/').pop()!);
  const firstLoad = bodies.reduce((s, b) => s + b.size, 0);

  // Weight: before any demo came near, three.js was not among the scripts.
  expect(atTop.some((u) => /three|stage/.test(u)), `scripts at the top: ${atTop.join(', ')}`).toBe(false);
  await scrollThrough(page);
  await page.waitForLoadState('networkidle');
  await Promise.all(pending);
  const sum = (f: (b: (typeof bodies)[number]) => boolean): number => bodies.filter(f).reduce((s, b) => s + b.size, 0);
  const js = sum((b) => b.type === 'script');
  // The questions' own code (vite.config.ts names its chunks): each part's, what they share, and the progress in the contents.
  const isQuestionCode = (url: string): boolean => /\/assets\/questions(-[a-z0-9]+)?-[\w-]+\.js$/.test(url);
  const questionsJs = sum((b) => b.type === 'script' && isQuestionCode(b.url));
  const demosJs = js - questionsJs;
  const all = sum(() => true);
  console.log(
    `budget: article as first loaded: ${kb(firstLoad)} (budget 500 KB); every demo loaded: JavaScript ${kb(demosJs)} (budget 250 KB), ` +
      `with every question too ${kb(js)} (budget 270 KB; the questions' code ${kb(questionsJs)}), fonts ${kb(sum((b) => b.type === 'font'))}, ` +
      `CSS ${kb(sum((b) => b.type === 'stylesheet'))}, HTML ${kb(sum((b) => b.type === 'document'))}, everything ${kb(all)}, gzipped, ${bodies.length} files`,
  );
  expect(firstLoad).toBeLessThanOrEqual(500 * KB);
  expect(questionsJs, 'the questions loaded with their parts').toBeGreaterThan(0);
  expect(demosJs).toBeLessThanOrEqual(250 * KB);
  expect(js).toBeLessThanOrEqual(270 * KB);

  // On a laptop's screen the demos are wider than the text, and still inside their sections.
  await expectInsideSections(page, 'the article at 1280 px');

  // One context for every demo, on one canvas that assistive technology does not see. (In software, as here, a first
  // multisampled context was given back at once for one without samples: src/stage/context.ts.)
  expect(await contexts(page)).toEqual({ webgl: 0, webgl2: 1, made: { webgl: 0, webgl2: 2 } });
  expect(await page.locator('canvas').count()).toBe(1);
  expect(await page.locator('canvas').evaluate((c: HTMLCanvasElement) => c.getContext('webgl2')?.getContextAttributes()?.antialias)).toBe(false);
  await expect(page.locator('canvas')).toHaveAttribute('aria-hidden', 'true');
  const panes = await page.evaluate(() => window.__quaternionExplainer!.panes());
  expect(panes.length).toBeGreaterThan(0);

  // Idle: two seconds, no frame, no draw call; nothing plays by itself.
  expect(await page.locator('button[aria-pressed="true"].play-button').count()).toBe(0);
  await waitForQuiet(page);
  const a = await page.evaluate(() => window.__quaternionExplainer!.stats());
  await page.waitForTimeout(2000);
  const b = await page.evaluate(() => window.__quaternionExplainer!.stats());
  console.log(`rendering: ${panes.length} panes in ${await page.locator('figure.demo').count()} demos; idle 2 s: ${b.frames - a.frames} frames, ${b.drawCalls - a.drawCalls} draw calls`);
  expect(b.frames - a.frames).toBe(0);
  expect(b.drawCalls - a.drawCalls).toBe(0);

  // Back at rotate-vector: its view is drawn (the tip of w, orange, where three.js projects it),
  // a change draws it again, and no pane out of sight is drawn.
  await page.locator('#demo-rotate-vector [data-pane="main"]').scrollIntoViewIfNeeded();
  await waitForPane(page, 'rotate-vector/main');
  const tip = await projectInTest(page, 'rotate-vector/main', new Vector3(0, 0, 0.91));
  expect(await countOnScreen(page, tip, hexToRgb(LIGHT.output), 1, 45), 'orange pixels at the tip of w').toBeGreaterThanOrEqual(5);
  const c = await page.evaluate(() => window.__quaternionExplainer!.stats());
  await page.locator('#demo-rotate-vector').getByRole('slider', { name: 'Angle θ' }).evaluate((el: HTMLInputElement) => {
    el.value = '33';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForTimeout(300);
  const d = await page.evaluate(() => window.__quaternionExplainer!.stats());
  const onScreen = await panesOnScreen(page);
  for (const key of panes) {
    const drew = (d.drawsByPane[key] ?? 0) - (c.drawsByPane[key] ?? 0);
    if (!onScreen.includes(key)) expect(drew, `${key} is out of sight but was drawn`).toBe(0);
  }
  expect(d.drawsByPane['rotate-vector/main']! - c.drawsByPane['rotate-vector/main']!).toBeGreaterThan(0);

  // axe, every demo mounted, in the light scheme and then the dark one, with every section laid out and two frames
  // given to the page to see it: axe measures a section the browser skips (content-visibility: auto) by laying it
  // out itself, at a moment the page is never told of, so a wide box's tab stop (set on the page's next frame)
  // would be judged on a layout the page had not seen.
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.evaluate(async () => {
    for (const s of document.querySelectorAll<HTMLElement>('main > section')) s.style.contentVisibility = 'visible';
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  });
  await axe(page, 'the article (light)');
  await page.emulateMedia({ colorScheme: 'dark' });
  await axe(page, 'the article (dark)', { coloursOnly: true });
  await page.evaluate(() => {
    for (const s of document.querySelectorAll<HTMLElement>('main > section')) s.style.contentVisibility = '';
  });
  policy.expectClean();
});
});
