// Phones, with the browser's own touch handling (CDP touch events, so Chromium's gestures, scrolling and touch-action
// run as under a finger): on demos with every kind of slider row, a vertical swipe that starts on a slider scrolls
// the page and changes no parameter, a sideways drag changes the value, every control is a 44-pixel target, and the
// angle's − and + hit a chosen degree where a finger on the track moves it by a few degrees a pixel. One embed page a
// demo, shared by all its checks. In the article, each view of several panes keeps a pane in sight, drawn, while the
// reader is at its first slider. (That a view held at the top never covers a control is in covered.spec.ts.)
import type { CDPSession, Locator, Page } from '@playwright/test';
import { colourDistance, expect, pixel, settle, shotOf, test, type Image } from './fixtures/index.ts';

test.use({ viewport: { width: 360, height: 780 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

type Point = { x: number; y: number };

/**
 * One finger along `path`, held still for a moment at its end (so that the page does not fling on after it), then
 * lifted.
 */
async function finger(page: Page, cdp: CDPSession, path: readonly Point[]): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [path[0]!] });
  for (const p of path.slice(1)) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [p] });
  await page.waitForTimeout(80);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [path.at(-1)!] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await settle(page);
}

/** A straight line from `a`, `steps` moves of (dx, dy) each. */
function line(a: Point, dx: number, dy: number, steps: number): Point[] {
  return Array.from({ length: steps + 1 }, (_, i) => ({ x: a.x + i * dx, y: a.y + i * dy }));
}

/** Everything the reader can set on the page, as shown: every field, slider, box and choice, and the sentence. */
function state(page: Page): Promise<string> {
  return page.evaluate(() =>
    JSON.stringify([
      ...[...document.querySelectorAll<HTMLInputElement | HTMLSelectElement>('figure.demo input, figure.demo select')].map((el) =>
        el instanceof HTMLInputElement && (el.type === 'checkbox' || el.type === 'radio') ? el.checked : el.value,
      ),
      document.querySelector('.demo-summary')?.textContent,
    ]),
  );
}

/**
 * Puts the slider's centre 70% of the way down the screen (below a view that stays at the top), and gives the point a
 * finger would touch there; it must land on the slider, not on anything over it.
 */
async function touchPoint(page: Page, slider: Locator): Promise<Point> {
  return slider.evaluate((range: HTMLInputElement) => {
    const r0 = range.getBoundingClientRect();
    scrollBy(0, r0.top + r0.height / 2 - innerHeight * 0.7);
    const r = range.getBoundingClientRect();
    const p = { x: r.left + r.width * 0.4, y: r.top + r.height / 2 };
    const hit = document.elementFromPoint(p.x, p.y);
    if (!hit || !(hit === range || (hit.contains(range) && hit.closest('.slider-row')))) throw new Error(`${range.id}: a finger there touches ${hit?.className}`);
    return p;
  });
}

/**
 * Sliders of the demo: a vertical swipe that starts on one scrolls the page and changes nothing; a sideways drag
 * changes its value. `every`: each slider; else the first of each control (each kind of row), and only the demo's
 * first is dragged sideways (each gesture costs about half a second here).
 */
async function trySliders(page: Page, cdp: CDPSession, id: string, every: boolean): Promise<void> {
  const all = page.locator('figure.demo input[type="range"]');
  const firstOfEach = (): Promise<string[]> =>
    page.evaluate(() =>
      [...document.querySelectorAll('figure.demo .control')].flatMap((c) => {
        const first = [...c.querySelectorAll<HTMLInputElement>('input[type="range"]')].find((r) => r.offsetParent !== null);
        return first ? [first.id] : [];
      }),
    );
  const picked = every ? await all.all() : await firstOfEach();
  let tried = 0;
  for (const one of picked) {
    const slider = typeof one === 'string' ? page.locator(`[id="${one}"]`) : one;
    if (!(await slider.isVisible())) continue;
    const name = `${id}: ${await slider.getAttribute('aria-label')}`;
    const at = await touchPoint(page, slider);
    // Up the page where there is room below, else down it.
    const room = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight - scrollY);
    const dy = room > 200 ? -30 : 30;
    const before = await state(page);
    const y0 = await page.evaluate(() => scrollY);
    await finger(page, cdp, line(at, 1, dy, 5));
    expect(Math.abs((await page.evaluate(() => scrollY)) - y0), `${name}: a vertical swipe scrolls the page`).toBeGreaterThan(60);
    expect(await state(page), `${name}: a vertical swipe changes no parameter`).toBe(before);
    if (every || tried === 0) {
      const from = await touchPoint(page, slider);
      const value = Number(await slider.inputValue());
      const high = value > (Number(await slider.getAttribute('min')) + Number(await slider.getAttribute('max'))) / 2;
      await finger(page, cdp, line(from, high ? -12 : 12, 0, 4));
      expect(Number(await slider.inputValue()), `${name}: a sideways drag changes the value`).not.toBe(value);
      expect(await state(page), `${name}: … and the demo`).not.toBe(before);
    }
    tried++;
  }
  expect(tried, `${id}: sliders tried`).toBeGreaterThan(0);
}

/** Every control on screen is a target of at least 44 × 44 px (a slider: its row's height, a finger's width anyway). */
async function expectTargets(page: Page, id: string): Promise<void> {
  const small = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('figure.demo button, figure.demo select, figure.demo a.action, figure.demo input:not([type="radio"]):not([type="checkbox"]), figure.demo label.radio, figure.demo label.toggle')]
      .filter((el) => el.offsetParent !== null && !el.closest('[hidden]'))
      .map((el) => ({ el, r: el.getBoundingClientRect() }))
      .filter(({ r }) => r.height < 44 || r.width < 44)
      .map(({ el, r }) => `${el.tagName.toLowerCase()}.${el.className} “${el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 24)}” ${r.width.toFixed(0)}×${r.height.toFixed(0)}`),
  );
  expect(small, `${id}: targets under 44 px`).toEqual([]);
}

/** Opens a demo alone, as a phone shows it, and checks its targets. */
async function open(page: Page, id: string): Promise<void> {
  await page.goto(`embed.html?demo=${id}`);
  await expect(page.locator('.demo--mounted')).toBeVisible();
  await settle(page);
  await expectTargets(page, id);
}

test('at 360×780 with touch, rotate-vector: every slider; the angle has a track of its own and − / + hit a chosen degree', async ({ page }) => {
  const cdp = await page.context().newCDPSession(page);
  await open(page, 'rotate-vector');
  await trySliders(page, cdp, 'rotate-vector', true);

  await page.goto('embed.html?demo=rotate-vector');
  const control = page.locator('.control[data-param="angle"]');
  const slider = control.getByRole('slider', { name: /^Angle θ/ });
  const field = control.getByRole('textbox', { name: /^Angle θ.* in degrees$/ });
  await expect(field).toHaveValue('90');
  // Degrees a pixel along the track (−360…360°): at most 2.5 (the row shared with the field gave 5.3).
  const width = (await slider.boundingBox())!.width;
  const perPixel = 720 / (width - 16);
  expect(perPixel, 'degrees a pixel').toBeLessThanOrEqual(2.5);
  // A drag brings the angle near 37°, the steps make it exactly 37°, one degree a tap.
  const from = await touchPoint(page, slider);
  // 12 px say "sideways", then the drag itself.
  await finger(page, cdp, [from, ...line({ x: from.x - 12, y: from.y }, -(90 - 37) / perPixel / 4, 0, 4)]);
  let angle = Number(await field.inputValue());
  expect(Math.abs(angle - 37), 'the drag lands near 37°').toBeLessThan(12);
  for (let taps = 0; angle !== 37 && taps < 12; taps++) {
    await control.getByRole('button', { name: angle < 37 ? /^Angle θ.*: 1° more$/ : /^Angle θ.*: 1° less$/ }).tap();
    const next = Number(await field.inputValue());
    expect(Math.abs(next - angle), 'one degree a tap').toBe(1);
    angle = next;
  }
  await expect(field).toHaveValue('37');
  await expect(page.locator('.demo-summary')).toContainText('37°');
  // The keyboard still moves the slider a degree a key.
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await expect(field).toHaveValue('38');
  await cdp.detach();
});

// One slider of each control in demos that have other kinds of rows and views: a quaternion's rows, a number with a
// Play button and a choice, steps of 0.5, views of two and three panes (held together at the top), the wide layout.
// Every slider is the same code (src/ui/controls.ts); what differs from demo to demo is the layout around it.
const OTHERS = ['hamilton-product', 'interpolation', 'triplet-modulus', 'gimbal-lock', 'hypersphere'];
test(`at 360×780 with touch, ${OTHERS.join(', ')}: a vertical swipe on a slider of each control scrolls and changes nothing, a sideways drag changes it, 44 px targets`, async ({ page }) => {
  test.setTimeout(120_000);
  const cdp = await page.context().newCDPSession(page);
  for (const id of OTHERS) {
    await open(page, id);
    await trySliders(page, cdp, id, false);
  }
  await cdp.detach();
});

type Box = { x: number; y: number; width: number; height: number };
type InSight = { name: string; box: Box; under: number };

/**
 * The panes of a demo wholly on screen and the top element at their centre, with their boxes, and how much of
 * other panes of the demo lies under each (in px²: they scroll under a pane held at the top).
 */
function panesInSight(page: Page, id: string): Promise<InSight[]> {
  return page.evaluate((id) => {
    const panes = [...document.querySelectorAll<HTMLElement>(`figure.demo[data-demo="${id}"] .pane`)].map((el) => ({ el, r: el.getBoundingClientRect() }));
    return panes.flatMap(({ el, r }) => {
      const inside = r.width > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth;
      const mine = (x: number, y: number): boolean => {
        const hit = document.elementFromPoint(x, y);
        return !!hit && el.parentElement!.contains(hit);
      };
      if (!inside || !mine(r.left + r.width / 2, r.top + r.height / 2)) return [];
      // Where another pane overlaps it with this one on top.
      let under = 0;
      for (const o of panes) {
        const [top, bottom, left, right] = [Math.max(o.r.top, r.top), Math.min(o.r.bottom, r.bottom), Math.max(o.r.left, r.left), Math.min(o.r.right, r.right)];
        if (o.el !== el && bottom > top && right > left && mine((left + right) / 2, (top + bottom) / 2)) under += (bottom - top) * (right - left);
      }
      return [{ name: el.dataset.pane!, box: { x: r.left, y: r.top, width: r.width, height: r.height }, under }];
    });
  }, id);
}

/**
 * How much is drawn in a box on screen: its pixels' distances from its background (its commonest colour), in whole
 * pixels' worth, a sum that a line's antialiasing spreads but keeps.
 */
async function drawnIn(page: Page, box: Box): Promise<number> {
  const { img } = await shotOf(page, box);
  const counts = new Map<string, number>();
  for (let y = 0; y < img.height; y += 2) for (let x = 0; x < img.width; x += 2) {
    const key = pixel(img, x, y).join();
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const background = [...counts].reduce((a, b) => (b[1] > a[1] ? b : a))[0].split(',').map(Number);
  let ink = 0;
  for (let y = 3; y < img.height - 3; y++) for (let x = 3; x < img.width - 3; x++) ink += Math.min(colourDistance(pixel(img, x, y), background), 255) / 255;
  return Math.round(ink);
}

/** The share of pixels that differ between two shots of one box. */
function differing(a: Image, b: Image): number {
  let n = 0;
  for (let y = 0; y < a.height; y++) for (let x = 0; x < a.width; x++) if (colourDistance(pixel(a, x, y), pixel(b, x, y)) > 40) n++;
  return n / (a.width * a.height);
}

/** Scrolls the page to `y` and gives the demo's panes in sight there. */
async function at(page: Page, id: string, y: number): Promise<InSight[]> {
  await page.evaluate((y) => scrollTo(0, y), y);
  await settle(page);
  return panesInSight(page, id);
}

// Issue 20, point 4: the views of several panes are too tall to be held whole at the top of a phone's screen. With
// the demo's first slider in the middle of the screen, a pane of its view must be wholly on screen and uncovered,
// showing what it showed at the top of the demo; on the way there, where another pane scrolls under one held at the
// top (the stage draws both), the held one looks as it does when nothing is under it.
const SEVERAL_PANES = ['double-cover', 'gimbal-lock', 'composition', 'hypersphere', 'circle-simulation', 'color-rotation'];
test(`at 360×780, in the article, ${SEVERAL_PANES.join(', ')}: at the first slider, a pane of the view is in sight and drawn`, async ({ page }) => {
  test.setTimeout(90_000);
  await page.goto('index.html');
  for (const id of SEVERAL_PANES) {
    // Brought into view, it mounts (and so may demos around it): then its top is brought to the screen's top again.
    const figure = page.locator(`figure.demo[data-demo="${id}"]`);
    await figure.evaluate((f) => f.scrollIntoView());
    await page.waitForFunction((id) => window.__quaternionExplainer?.panes().some((k) => k.startsWith(`${id}/`)), id);
    await settle(page);
    const top = await figure.evaluate((f) => {
      f.scrollIntoView();
      return scrollY;
    });
    await settle(page);
    const atTop = new Map<string, number>();
    for (const p of await panesInSight(page, id)) atTop.set(p.name, await drawnIn(page, p.box));
    const end = await figure.evaluate((f) => {
      const slider = [...f.querySelectorAll<HTMLInputElement>('input[type="range"]')].find((r) => r.offsetParent !== null)!;
      const r = slider.getBoundingClientRect();
      return scrollY + r.top + r.height / 2 - innerHeight / 2;
    });
    let most: { y: number; name: string; under: number } | null = null;
    for (let y = top + 40; y < end; y += 40) for (const p of await at(page, id, y)) if (p.under > (most?.under ?? 0)) most = { y, name: p.name, under: p.under };

    const inSight = await at(page, id, end);
    expect(inSight.map((p) => p.name), `${id}: panes in sight with the first slider mid-screen`).not.toEqual([]);
    for (const p of inSight) {
      const drawn = await drawnIn(page, p.box);
      const before = atTop.get(p.name);
      expect(drawn, `${id}/${p.name}: drawn`).toBeGreaterThan(100);
      if (before) expect(Math.abs(drawn - before) / before, `${id}/${p.name}: as at the top (${before}, now ${drawn})`).toBeLessThan(0.2);
    }
    if (!most) continue;
    const held = inSight.find((p) => p.name === most.name);
    expect(held, `${id}/${most.name}: held from where a pane was under it to the first slider`).toBeDefined();
    const alone = (await shotOf(page, held!.box)).img;
    const then = (await at(page, id, most.y)).find((p) => p.name === most.name)!;
    expect(then.box, `${id}/${most.name}: held in the same place`).toEqual(held!.box);
    const over = (await shotOf(page, then.box)).img;
    expect(differing(over, alone), `${id}/${most.name}: with a pane under it, drawn as without`).toBeLessThan(0.01);
  }
});
