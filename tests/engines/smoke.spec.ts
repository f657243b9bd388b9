// The smoke suite in the engines students read with besides Chromium: Firefox (Gecko) and WebKitGTK (WebKit,
// Safari's engine), one project each (engines.config.ts), each page loaded once. Every page and all 16 embeds
// load with no uncaught error or console error (the probe the server puts into each page keeps them); a link to a
// demo (index.html#demo-<id>) lands it at the top; the article's inline ½ is smaller than its line; each embed's
// 3D view draws; a slider changes a readout. The detailed checks of each demo are the Chromium suite's (tests/e2e).
// One test an engine, a step a page or group of pages, every check soft: a failure reports itself and the steps
// after it still run in the same browser (a failed test would restart the worker and its browser).
import { expect, test } from '@playwright/test';
import { DEMO_IDS } from '../../src/demos/registry.ts';
import { embedReady, firstHalfOnScreen, halfSizes, inkHeight, landing, markSlider, pageErrors, readoutChanged, readoutText, twoFrames, viewsDrawn, waitInPage } from './checks.ts';
import { engineProblem, launchEngine, type Engine, type EngineName } from './engines.ts';
import { ENGINES_PORT } from './setup.ts';

const BASE = `http://127.0.0.1:${ENGINES_PORT}/`;

/**
 * Two of the six demos that WebKit, without scroll anchoring, once left 1,170–1,920 px below a link's target (issue
 * 20), in §5 and §7, with most demos above them to mount: each load costs WebKit 3–6 s here. (The Chromium suite lands
 * four of them, and three on a phone, with scroll anchoring turned off as WebKit has it: navigation.spec.ts.)
 */
const LANDINGS = ['errata', 'hypersphere'];

test('the site loads, draws and works in this engine', async () => {
  const name = test.info().project.name as EngineName;
  const display = process.env.ENGINES_DISPLAY;
  // Not installed, or installed and not starting: skipped, and said why.
  const started: Engine | string =
    engineProblem(name, display) ?? (await launchEngine(name, display!, ENGINES_PORT + 1).catch((err: Error) => `${name} skipped: it did not start: ${err.message}`));
  const skipped = typeof started === 'string' ? started : '';
  console.log(`engines: ${skipped || `${name} is ${(started as Engine).version}`}`);
  test.skip(!!skipped, skipped);
  const e = started as Engine;
  // A step that throws (a page that never got ready) is a soft failure too: the next step still runs.
  const step = async (title: string, body: () => Promise<void>) => {
    const t0 = Date.now();
    const failure = await test.step(title, body).then(() => undefined, (err: Error) => err.message);
    expect.soft(failure, `${title}: ran to its end`).toBeUndefined();
    console.log(`engines: ${name}: ${title} took ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  };
  try {
    await step('the article at links to demos', () => landings(e));
    await step("the article's inline ½", () => inlineHalf(e));
    await step('the embeds', () => embeds(e));
    await step("the instructors' page", () => instructors(e));
  } finally {
    await e.close();
  }
});

/** The page's errors so far: none expected. */
async function expectNoErrors(engine: Engine, where: string): Promise<void> {
  expect.soft(await engine.run(pageErrors), `errors on ${where}`).toEqual([]);
}

/** In the article as the last link left it: its inline ½ is set smaller than its line. */
async function inlineHalf(engine: Engine): Promise<void> {
  // WebKit has no math-depth: it once set \tfrac12 at full size, 31 px in a 27 px line.
  const sizes = await engine.run(halfSizes, 3);
  expect.soft(sizes, "the digits of §1's, §2's and §4's inline ½ against their formula's").toEqual([expect.closeTo(0.7, 1), expect.closeTo(0.7, 1), expect.closeTo(0.7, 1)]);
  const half = await engine.run(firstHalfOnScreen);
  const ink = inkHeight(await engine.screenshot(half.box), half.box);
  expect.soft(ink, `the height of §1's inline ½ on screen, against its line's ${half.line} px`).toBeLessThan(half.line);
  await expectNoErrors(engine, 'index.html, scrolled back to §1');
}

/**
 * Each link lands its demo within 50 px of the window's top, once it and every demo above it have mounted: a load of
 * the article each, a jump into it, with no error (WebKit once raised a ResizeObserver loop there).
 */
async function landings(engine: Engine): Promise<void> {
  const tops: Record<string, number> = {};
  for (const id of LANDINGS) {
    await engine.open(`${BASE}index.html#demo-${id}`);
    // Until the demo and every one above it have mounted, and it stays where it is for 0.4 s (at most 8 s).
    const deadline = Date.now() + 8_000;
    let last = await engine.run(landing, id);
    for (;;) {
      await new Promise((r) => setTimeout(r, 400));
      const now = await engine.run(landing, id);
      if ((now.settled && now.top === last.top) || Date.now() > deadline) break;
      last = now;
    }
    tops[id] = last.top;
    await expectNoErrors(engine, `index.html#demo-${id}`);
  }
  const missed = Object.entries(tops).filter(([, top]) => Math.abs(top) > 50);
  expect.soft(missed, `demos whose top is not within 50 px of the window's (all: ${JSON.stringify(tops)})`).toEqual([]);
}

async function embeds(engine: Engine): Promise<void> {
  for (const id of DEMO_IDS) {
    await engine.open(`${BASE}embed.html?demo=${id}`);
    await waitInPage(engine, `embed ${id} mounted and drawn`, 20_000, embedReady);
    await engine.run(twoFrames);
    // A view draws axes, arrows and labels over at least 1% of its area (a blank one: 0).
    const views = await viewsDrawn(engine);
    for (const v of views) expect.soft(v.share, `the share of ${v.key}'s pixels drawn`).toBeGreaterThan(0.01);
    expect.soft(await engine.run(() => document.body.textContent.includes('needs WebGL')), `${id}: no WebGL`).toBe(false);
    if (id === 'rotate-vector') {
      expect.soft(views.length, 'rotate-vector: views on screen').toBeGreaterThan(0);
      await sliderMovesReadout(engine);
    }
    await expectNoErrors(engine, `embed.html?demo=${id}`);
  }
}

/** A slider, moved a step up with the keyboard (a real key press, the right arrow), changes the readouts. */
async function sliderMovesReadout(engine: Engine): Promise<void> {
  const before = await engine.run(readoutText);
  const was = await engine.run(markSlider);
  expect.soft(was, 'rotate-vector: a slider that can go up').not.toBeNull();
  await engine.press('[data-engine-slider]', 'ArrowRight');
  const changed = await waitInPage(engine, 'a readout changed', 5_000, readoutChanged, before).then(() => true, () => false);
  const now = await engine.run(() => document.querySelector<HTMLInputElement>('[data-engine-slider]')?.value);
  expect.soft(changed, `rotate-vector: the slider went from ${was} to ${now}; a readout changed`).toBe(true);
}

async function instructors(engine: Engine): Promise<void> {
  await engine.open(`${BASE}instructors.html`);
  await waitInPage(engine, "the instructors' page filled", 15_000, () => !document.querySelector('[aria-busy="true"]'));
  await expectNoErrors(engine, 'instructors.html');
}
