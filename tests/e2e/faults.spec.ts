// Faults and bad input: no WebGL on any page, context loss on a page of many views, hostile URL
// values and postMessage payloads for every demo, and leaks over five unmounts and remounts.
import { chromium, type Locator, type Page } from '@playwright/test';
import fc from 'fast-check';
import { CHROMIUM_FLAGS, findChromium } from '../../scripts/browser.mjs';
import { isValid, type Schema } from '../../src/params/schema.ts';
import { decodePng, DEMO_IDS, expect, mountAll, panesOnScreen, settle, test, waitForQuiet } from './fixtures/index.ts';

const PREFIX = 'quaternion-explainer:';

/** Strings a reader, a bad link or a hostile page might put in a value. */
const hostileString = fc.oneof(
  fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e308', '-1e999', '', ' ', '0,0,0', '1,,2', 'null', 'undefined', '__proto__', 'constructor', 'toString'),
  fc.constantFrom('<img src=x onerror="window.__pwned=1">', '"><script>window.__pwned=1</script>', '<svg onload="window.__pwned=1">', 'javascript:window.__pwned=1'),
  fc.string({ maxLength: 40 }),
  fc.array(fc.double(), { minLength: 1, maxLength: 5 }).map((a) => a.join(',')),
);
const hostileValue = fc.oneof(
  hostileString,
  fc.double(),
  fc.integer(),
  fc.boolean(),
  fc.constant(null),
  fc.array(fc.oneof(fc.double(), fc.string({ maxLength: 4 }), fc.constant(null)), { maxLength: 6 }),
  fc.dictionary(fc.string({ maxLength: 5 }), fc.oneof(fc.double(), fc.string({ maxLength: 5 })), { maxKeys: 3 }),
);

async function assertUnharmed(page: Page, where: string): Promise<void> {
  const harm = await page.evaluate(() => ({
    pwned: (window as unknown as { __pwned?: number }).__pwned ?? 0,
    injected: document.querySelectorAll('img, script:not([src]), svg[onload], [onerror], [onload]').length,
  }));
  expect(harm, where).toEqual({ pwned: 0, injected: 0 });
}

const HALF = Math.ceil(DEMO_IDS.length / 2);
for (const [part, ids] of [
  [1, DEMO_IDS.slice(0, HALF)],
  [2, DEMO_IDS.slice(HALF)],
] as const) {
test(`hostile URL values and postMessage payloads, demos ${part} of 2: no error, no markup, a valid state`, async ({ page }) => {
  test.setTimeout(300_000);
  await page.route('**/__fault-host.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><html lang="en"><title>host</title><body><iframe id="f" title="demo" width="900" height="700"></iframe></body></html>' }),
  );
  // The parameters' names, as the instructors' page lists them (each demo's schema, generated).
  await page.goto('instructors.html');
  await expect(page.locator('.catalogue-card').first()).toBeVisible();
  const namesOf = Object.fromEntries(
    await Promise.all(ids.map(async (id) => [id, await page.locator(`#catalogue-${id} .param-table tbody th code`).allTextContents()] as const)),
  );
  await page.goto('__fault-host.html');
  const load = (src: string): Promise<void> =>
    page.evaluate((s) => {
      const f = document.getElementById('f') as HTMLIFrameElement;
      return new Promise<void>((resolve) => {
        f.onload = () => resolve();
        f.src = s;
      });
    }, src);
  for (const [n, id] of ids.entries()) {
    const names = namesOf[id]!;
    expect(names.length, `${id}: parameters listed`).toBeGreaterThan(0);
    // A link with every parameter hostile at once (a different one for each demo)…
    const links = fc.sample(fc.tuple(...names.map(() => hostileString)), { numRuns: 1, seed: 42 + n + part * 100 });
    for (const values of links) {
      const search = new URLSearchParams({ demo: id });
      names.forEach((n, i) => search.set(n, values[i]!));
      await load(`embed.html?${search}`);
      const frame = page.frame({ url: /embed\.html/ })!;
      await frame.waitForSelector('.demo--mounted');
      await assertUnharmed(page, `${id}: host page`);
      await expect.poll(() => frame.evaluate(() => document.querySelectorAll('img, script:not([src]), svg[onload], [onerror]').length)).toBe(0);
    }
    const schema = (await page.frame({ url: /embed\.html/ })!.evaluate((d) => window.__quaternionExplainerDemos!.schema(d), id)) as Schema;
    expect(schema.map((p) => p.name)).toEqual(names);
    // …then a few hundred hostile messages into the same frame.
    const messages = fc.sample(
      fc.oneof(
        fc.record({ type: fc.constant(`${PREFIX}set`), params: fc.dictionary(fc.constantFrom(...names, 'extra', '__proto__'), hostileValue, { maxKeys: 4 }) }),
        fc.record({ type: fc.constant(`${PREFIX}set`), params: hostileValue }),
        fc.record({ type: fc.oneof(fc.constant(`${PREFIX}get`), hostileString), id: fc.oneof(fc.integer(), hostileString) }),
        hostileValue,
      ),
      { numRuns: 300, seed: 7 },
    );
    await page.evaluate((list) => {
      const w = (document.getElementById('f') as HTMLIFrameElement).contentWindow!;
      for (const m of list) w.postMessage(m, '*');
    }, messages as unknown[]);
    const state = await page.evaluate(
      (prefix) =>
        new Promise<Record<string, unknown>>((resolve) => {
          const w = (document.getElementById('f') as HTMLIFrameElement).contentWindow!;
          const onMessage = (e: MessageEvent<{ type?: string; id?: string; params: Record<string, unknown> } | null>): void => {
            if (e.data?.type === `${prefix}state` && e.data.id === 'final') {
              window.removeEventListener('message', onMessage);
              resolve(e.data.params);
            }
          };
          window.addEventListener('message', onMessage);
          w.postMessage({ type: `${prefix}get`, id: 'final' }, '*');
        }),
      PREFIX,
    );
    for (const spec of schema) expect(isValid(spec, state[spec.name] as never), `${id}.${spec.name} = ${JSON.stringify(state[spec.name])}`).toBe(true);
    const frame = page.frame({ url: /embed\.html/ })!;
    expect(await frame.evaluate(() => document.querySelectorAll('img, script:not([src]), svg[onload], [onerror]').length), `${id}: markup injected`).toBe(0);
    await assertUnharmed(page, `${id}: after messages`);
  }
});
}

/** Moves the demo's first slider to an end: the sentence in words changes (a demo with no slider is left alone). */
async function expectWordsFollowSlider(demo: Locator, what: string): Promise<void> {
  const slider = demo.locator('input[type="range"]').first();
  if ((await slider.count()) === 0) return;
  const summary = demo.locator('.demo-summary');
  const before = await summary.textContent();
  const min = Number(await slider.getAttribute('min'));
  const max = Number(await slider.getAttribute('max'));
  const now = Number(await slider.inputValue());
  await slider.fill(String(now === max ? min : max));
  await expect(summary, `${what}: the words follow the slider`).not.toHaveText(before ?? '');
}

test('without WebGL, every page shows its fallback, the numbers follow the controls, and nothing throws', async ({ baseURL }) => {
  test.setTimeout(300_000);
  const browser = await chromium.launch({ executablePath: findChromium()?.path, args: [...CHROMIUM_FLAGS, '--disable-webgl', '--disable-webgl2', '--disable-3d-apis'] });
  try {
    const page = await browser.newPage();
    const problems: string[] = [];
    page.on('pageerror', (e) => problems.push(`${page.url()}: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') problems.push(`${page.url()}: ${m.text()}`);
    });
    await page.goto(new URL('index.html', baseURL).href);
    await mountAll(page);
    const withViews = await page.locator('figure.demo .demo-view:not([hidden])').count();
    expect(await page.locator('figure.demo .view-fallback').count()).toBe(withViews);
    expect(await page.locator('canvas').count()).toBe(0);
    // Each demo of the article without its view: move its first slider, and the sentence in words changes. (In the
    // article, where all sixteen are: an embed page of each would cost a page load a demo for the same code.)
    for (const id of DEMO_IDS) await expectWordsFollowSlider(page.locator(`#demo-${id}`), id);
    // An embed page, the demo alone with its fallback.
    await page.goto(new URL('embed.html?demo=rotate-vector', baseURL).href);
    await page.waitForSelector('.demo--mounted');
    await expect(page.locator('.view-fallback')).toContainText('WebGL');
    await expectWordsFollowSlider(page.locator('figure.demo'), 'embed.html?demo=rotate-vector');
    expect(problems).toEqual([]);
  } finally {
    await browser.close();
  }
});

// Five rounds: the DOM's, the listeners' and three.js's counts must come back exactly, which a leak of one node or
// one listener a remount fails in any round; the heap's 10% over 80 remounts (28 MB) would catch 35 KB a remount.
const ROUNDS = 5;

/** What the page holds, from the browser's own counters after a full garbage collection. */
interface HeapCensus {
  /** DOM nodes alive, in the document or out of it. */
  nodes: number;
  /** Event listeners registered from script, on anything alive. */
  listeners: number;
  /** Bytes of the JavaScript heap and of Blink's heap (the DOM, layout, canvases' wrappers) together. */
  bytes: number;
}

/** Non-background pixels inside each visible pane, from a screenshot. */
async function inkPerPane(page: Page): Promise<Record<string, number>> {
  const img = decodePng(await page.screenshot({ scale: 'css' }));
  const rects = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('[data-pane]')]
      .map((el) => ({ key: `${el.closest('figure')!.getAttribute('data-demo')}/${el.dataset.pane}`, r: el.getBoundingClientRect() }))
      .filter(({ r }) => r.top >= 0 && r.bottom <= innerHeight && r.width > 20)
      .map(({ key, r }) => ({ key, left: r.left, top: r.top, width: r.width, height: r.height })),
  );
  const out: Record<string, number> = {};
  for (const { key, left, top, width, height } of rects) {
    const bg = [...img.data.subarray(((Math.round(top) + 3) * img.width + Math.round(left) + 3) * 4, ((Math.round(top) + 3) * img.width + Math.round(left) + 3) * 4 + 3)];
    let ink = 0;
    for (let y = Math.round(top) + 2; y < top + height - 2; y += 2) {
      for (let x = Math.round(left) + 2; x < left + width - 2; x += 2) {
        const i = (y * img.width + x) * 4;
        if (Math.abs(img.data[i]! - bg[0]!) + Math.abs(img.data[i + 1]! - bg[1]!) + Math.abs(img.data[i + 2]! - bg[2]!) > 60) ink++;
      }
    }
    out[key] = ink;
  }
  return out;
}

test('five unmounts and remounts of every demo: three.js counts and DOM counts return, the heap stays within 10%; then a context loss, and every visible view draws again', async ({ page, consoleWatch }) => {
  test.setTimeout(300_000);
  // At composition, so that its two views are on screen and their resources uploaded every round.
  await page.goto('index.html');
  await mountAll(page);
  await page.locator('#demo-composition [data-pane="pq"]').scrollIntoViewIfNeeded();
  const ids = await page.evaluate(() => window.__quaternionExplainerDemos!.ids());
  expect(ids.length).toBe(await page.locator('figure.demo').count());
  const cdp = await page.context().newCDPSession(page);
  const heap = async (): Promise<HeapCensus> => {
    // Every section styled and laid out first: otherwise the new DOM of demos in sections off screen
    // (content-visibility: auto) has no style or layout yet, or has, as it happens (2.4 MB measured).
    await page.evaluate(() => {
      const sections = [...document.querySelectorAll<HTMLElement>('main > section')];
      for (const s of sections) s.style.contentVisibility = 'visible';
      void document.body.offsetHeight;
      for (const s of sections) s.style.contentVisibility = '';
    });
    // Counters, not a heap snapshot: a snapshot of this page is 60 MB of JSON and took 25 s each (two per run);
    // the counters say the same things (nodes, listeners, bytes) after the same collection, in milliseconds.
    await cdp.send('HeapProfiler.collectGarbage');
    const dom = await cdp.send('Memory.getDOMCounters');
    const use = await cdp.send('Runtime.getHeapUsage');
    return { nodes: dom.nodes, listeners: dom.jsEventListeners, bytes: use.usedSize + use.embedderHeapUsedSize };
  };
  const cycle = async (): Promise<void> => {
    await page.evaluate(async (list) => {
      for (const id of list) await window.__quaternionExplainerDemos!.remount(id);
    }, ids);
    await page.waitForFunction((n) => (window.__quaternionExplainer?.panes().length ?? 0) >= n, await page.evaluate(() => window.__quaternionExplainer!.panes().length));
    await page.waitForTimeout(150);
  };
  // Counted once the remounted views have drawn (and so uploaded their resources) again.
  const memory = async (): Promise<{ geometries: number; textures: number }> => {
    const onScreen = await panesOnScreen(page);
    await page.waitForFunction((keys) => {
      const { drawsByPane } = window.__quaternionExplainer!.stats();
      return keys.every((key) => (drawsByPane[key] ?? 0) > 0);
    }, onScreen);
    await waitForQuiet(page);
    return page.evaluate(() => window.__quaternionExplainer!.stats().memory);
  };
  await cycle();
  const panes = await page.evaluate(() => window.__quaternionExplainer!.panes().length);
  const startMemory = await memory();
  const start = await heap();
  for (let i = 0; i < ROUNDS; i++) await cycle();
  await page.waitForFunction((n) => window.__quaternionExplainer!.panes().length === n, panes);
  const endMemory = await memory();
  expect(endMemory.geometries, 'the views on screen drew, and uploaded their geometries').toBeGreaterThan(1);
  const end = await heap();
  console.log(`leaks: ${ids.length} demos remounted ${ROUNDS} times between the counts: DOM nodes ${start.nodes} → ${end.nodes}, event listeners ${start.listeners} → ${end.listeners}`);
  console.log(`leaks: geometries ${startMemory.geometries} → ${endMemory.geometries}, textures ${startMemory.textures} → ${endMemory.textures}, heap (JavaScript and Blink) ${(start.bytes / 1e6).toFixed(2)} MB → ${(end.bytes / 1e6).toFixed(2)} MB`);
  expect(end.nodes, 'DOM nodes kept').toBeLessThanOrEqual(start.nodes);
  expect(end.listeners, 'event listeners').toBeLessThanOrEqual(start.listeners);
  expect(endMemory.geometries).toBeLessThanOrEqual(startMemory.geometries);
  expect(endMemory.textures).toBeLessThanOrEqual(startMemory.textures);
  expect(end.bytes, 'heap').toBeLessThanOrEqual(start.bytes * 1.1);

  // Context loss on this page of many views, with the two views of composition on screen: a notice,
  // then after the restore every visible view draws again (checked by pixels).
  consoleWatch.allow(/CONTEXT_LOST_WEBGL/);
  await page.locator('#demo-composition [data-pane="pq"]').scrollIntoViewIfNeeded();
  // The question blocks that came near are filled first (the page grows under them while they are).
  await page.waitForFunction(() => document.querySelectorAll('section.questions[data-mount-started][aria-busy]').length === 0);
  await settle(page);
  await page.waitForTimeout(600);
  const before = await inkPerPane(page);
  const keys = Object.keys(before).filter((k) => before[k]! > 50);
  expect(keys.length, 'visible views with something drawn').toBeGreaterThan(1);
  await page.evaluate(() => window.__quaternionExplainer!.loseContext());
  await expect(page.locator('.view-lost').first()).toBeVisible();
  await page.evaluate(() => window.__quaternionExplainer!.restoreContext());
  await expect(page.locator('.view-lost:visible')).toHaveCount(0);
  await settle(page);
  // Every view is drawn again, however long the restored context takes to fill on a busy machine.
  for (const k of keys) await expect.poll(async () => (await inkPerPane(page))[k], { message: `${k} draws again after the restore`, timeout: 10_000 }).toBeGreaterThan(before[k]! * 0.8);
});
