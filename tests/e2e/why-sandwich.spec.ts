// why-sandwich on the built site: the product picked with the real select, its real part highlighted
// or not, the drawn vector part where three.js puts the turned v, the arc of the turn in the sense the
// reader set (270° counter-clockwise, not 90° clockwise), the turn and the stretch of a non-unit Q set
// through the URL, and §3's derivation numbers against a Hamilton product done in the test.
import type { Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, pixel, projectInTest, settle, shotOf, test, texOf, waitForPane } from './fixtures/index.ts';

const KEY = 'why-sandwich/main';
const ORANGE = hexToRgb(LIGHT.output);
const PURPLE = hexToRgb(LIGHT.input);
const WHITE = hexToRgb(LIGHT.background);

/**
 * Whether a pixel belongs to an orange 1-pixel line (the arc, the dashed stretch): antialiased, so any mix of the
 * white background and orange with at least 35% orange (and nothing else).
 */
function orangeLine(p: readonly number[]): boolean {
  const d = ORANGE.map((c, i) => c - WHITE[i]!);
  const q = p.map((c, i) => c - WHITE[i]!);
  const a = (q[0]! * d[0]! + q[1]! * d[1]! + q[2]! * d[2]!) / (d[0]! ** 2 + d[1]! ** 2 + d[2]! ** 2);
  return a >= 0.35 && Math.hypot(q[0]! - a * d[0]!, q[1]! - a * d[1]!, q[2]! - a * d[2]!) <= 30;
}

/** How many pixels of the (2r+1)² square around the projection of `world` belong to an orange line. */
async function linePixelsAt(page: Page, world: Vector3, r = 3): Promise<number> {
  const at = await projectInTest(page, KEY, world);
  const { img } = await shotOf(page, { x: at.x - r, y: at.y - r, width: 2 * r + 1, height: 2 * r + 1 });
  let n = 0;
  for (let y = 0; y < img.height; y++) for (let x = 0; x < img.width; x++) if (orangeLine(pixel(img, x, y))) n++;
  return n;
}

/** v turned by `deg` degrees about `axis`, with three.js. */
function turned(v: Vector3, axis: Vector3, deg: number): Vector3 {
  return v.clone().applyQuaternion(new Quaternion().setFromAxisAngle(axis.clone().normalize(), (deg * Math.PI) / 180));
}

/** A point inside an arrow's head: a little back from the tip towards the origin. */
function headPoint(tip: Vector3, back = 0.09): Vector3 {
  return tip.clone().multiplyScalar(1 - back / tip.length());
}

async function orangeAt(page: Page, world: Vector3): Promise<number> {
  const at = await projectInTest(page, KEY, headPoint(world));
  return await countOnScreen(page, at, ORANGE, 1, 45);
}

/** Hamilton product on [w, x, y, z] tuples, written out here (not src/math). */
function mul(a: number[], b: number[]): number[] {
  const [a0, a1, a2, a3] = a as [number, number, number, number];
  const [b0, b1, b2, b3] = b as [number, number, number, number];
  return [
    a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
    a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
    a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
    a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
  ];
}

test.describe('why-sandwich', () => {
  test('article: Q v has a highlighted real part; choosing Q v Q* gives a vector drawn where three.js turns v', async ({ page }) => {
    await page.goto('index.html#demo-why-sandwich');
    const figure = page.locator('#demo-why-sandwich');
    await figure.scrollIntoViewIfNeeded();
    await waitForPane(page, KEY);
    const real = figure.locator('.ws-real');
    await expect(real).toHaveClass(/ws-real--nonzero/);
    // Q = cos 45° + k sin 45°, v = i + k: the real part of Q v is −q⃗·v = −√2/2.
    expect(await texOf(real)).toBe('-0.707');
    await expect(figure.locator('.ws-verdict')).toContainText('not a vector');
    await expect(figure.locator('.pk-step--current')).toContainText('One factor');

    await figure.getByLabel('Product', { exact: true }).selectOption('qvq*');
    await settle(page);
    await expect(real).not.toHaveClass(/ws-real--nonzero/);
    expect(await texOf(real)).toBe('0');
    await expect(figure.locator('.demo-summary')).toHaveText(
      'Q v Q* with v = (1, 0, 1) gives the vector (0, 1, 1) (real part 0); for every v, Q v Q* turns every v by 90° about k.',
    );
    const w = new Vector3(1, 0, 1).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 2));
    expect(await orangeAt(page, w), "w's head").toBeGreaterThanOrEqual(5);
    // The R controls do not apply to Q v Q* and are hidden; the components of Q are hidden too.
    await expect(figure.locator('[data-param="rq"]')).toBeHidden();
    await expect(figure.locator('[data-param="q"]')).toBeHidden();
  });

  test('embed: Q = 1 + i from the URL stretches j to 2k; Q v Q⁻¹ from the select gives k', async ({ page }) => {
    await page.goto('embed.html?demo=why-sandwich&input=components&q=1,1,0,0&v=0,1,0&product=qvq*');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toHaveText(
      'Q v Q* with v = j gives the vector (0, 0, 2) (real part 0); for every v, Q v Q* turns every v by 90° about i and multiplies it by 2.',
    );
    await expect(page.locator('[data-param="q"]')).toBeVisible();
    expect(await orangeAt(page, new Vector3(0, 0, 2)), 'the stretched w').toBeGreaterThanOrEqual(5);
    await page.getByLabel('Product', { exact: true }).selectOption('qvqinv');
    await settle(page);
    await expect(page.locator('.demo-summary')).toContainText('gives the vector k');
    expect(await orangeAt(page, new Vector3(0, 0, 1)), 'w of Q v Q⁻¹').toBeGreaterThanOrEqual(5);
    expect(await orangeAt(page, new Vector3(0, 0, 2)), 'no arrow left at 2k').toBeLessThan(3);
  });

  test("a free R: §3's real part of Q v R, term by term, matches the product computed in the test", async ({ page }) => {
    const q = [0.9, 0.3, -0.5, 0.7];
    const r = [0.2, 1.1, 0.4, -0.6];
    const v = [0.5, -1, 1.5];
    await page.goto(`embed.html?demo=why-sandwich&input=components&q=${q.join(',')}&r=free&rq=${r.join(',')}&v=${v.join(',')}&product=qvr`);
    await expect(page.locator('.ws-real')).toHaveClass(/ws-real--nonzero/);
    const expected = mul(mul(q, [0, ...v]), r);
    expect(Number(await texOf(page.locator('.ws-real')))).toBeCloseTo(expected[0]!, 3);
    // Step 5's second line ends "= <the real part>".
    const line = await texOf(page.locator('.pk-step').nth(4).locator('.pk-display').nth(1));
    const total = Number(line.slice(line.lastIndexOf('=') + 1).trim());
    expect(total).toBeCloseTo(expected[0]!, 3);
    await expect(page.locator('.pk-step--current')).toContainText('The real part of Q v R');
    // With R = Q* (the real radio button) the same product becomes a vector.
    await page.getByRole('radio', { name: 'R = Q*' }).check();
    await expect(page.locator('.ws-real')).not.toHaveClass(/ws-real--nonzero/);
    await expect(page.locator('.ws-verdict')).toContainText('It stays a vector for every v');
  });

  // The arc starts at v's tip and turns about k by θ: counter-clockwise seen from +k for θ > 0. At 270° it must pass
  // through v turned by 135° (on the 270° arc, not on the 90° clockwise one, which ends at the same w), and not
  // through v turned by −45° (on the 90° clockwise arc only); the other way round for −90°.
  for (const c of [
    { angle: 90, on: 45, off: -135, words: 'turns every v by 90° about k.' },
    { angle: 270, on: 135, off: -45, words: 'turns every v by 270° about k (the same as 90° about −k).' },
    { angle: -90, on: -45, off: 135, words: 'turns every v by −90° about k (the same as 90° about −k).' },
  ]) {
    test(`the arc of Q v Q* turns the way the reader set: θ = ${c.angle}°`, async ({ page }) => {
      await page.goto(`embed.html?demo=why-sandwich&product=qvq*&axis=0,0,1&angle=${c.angle}&v=1,0,1`);
      await waitForPane(page, KEY);
      const v = new Vector3(1, 0, 1);
      const k = new Vector3(0, 0, 1);
      const w = turned(v, k, c.angle);
      expect(await orangeAt(page, w), "w's head").toBeGreaterThanOrEqual(5);
      expect(await linePixelsAt(page, turned(v, k, c.on)), `the arc at v turned by ${c.on}°`).toBeGreaterThanOrEqual(2);
      expect(await linePixelsAt(page, turned(v, k, c.off)), `no arc at v turned by ${c.off}°`).toBe(0);
      await expect(page.locator('.demo-summary')).toContainText(c.words);
    });
  }

  test('a non-unit Q: the arc of the turn from v, a dot at v turned, and the stretch (or shrink) to w along its line', async ({ page }) => {
    // Q = 1 + i turns by 90° about i and multiplies by N(Q)² = 2: j turns to k, then stretches to 2k.
    await page.goto('embed.html?demo=why-sandwich&input=components&q=1,1,0,0&v=0,1,0&product=qvq*');
    await waitForPane(page, KEY);
    const i = new Vector3(1, 0, 0);
    const j = new Vector3(0, 1, 0);
    expect(await linePixelsAt(page, turned(j, i, 45)), 'the arc half-way, at j turned by 45° about i').toBeGreaterThanOrEqual(2);
    expect(await countOnScreen(page, await projectInTest(page, KEY, turned(j, i, 90)), PURPLE, 2, 45), 'the dot at k, j turned').toBeGreaterThanOrEqual(5);
    // Q = 0.5 + 0.5i: the same turn, and a shrink by N(Q)² = 0.5. With v = j + 0.5k (off the axes, whose lines would
    // hide it) v turns to t = −0.5j + k, and the dashed line runs from t down to w = 0.5 t.
    await page.goto('embed.html?demo=why-sandwich&input=components&q=0.5,0.5,0,0&v=0,1,0.5&product=qvq*');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toContainText('turns every v by 90° about i and multiplies it by 0.5.');
    const v = new Vector3(0, 1, 0.5);
    const t = turned(v, i, 90);
    expect(await linePixelsAt(page, turned(v, i, 45)), 'the arc half-way').toBeGreaterThanOrEqual(2);
    expect(await countOnScreen(page, await projectInTest(page, KEY, t), PURPLE, 2, 45), 'the dot at v turned').toBeGreaterThanOrEqual(5);
    let dashes = 0;
    for (const f of [0.7, 0.76, 0.82, 0.88]) dashes += await linePixelsAt(page, t.clone().multiplyScalar(f), 1);
    expect(dashes, 'the dashed shrink from v turned to w').toBeGreaterThanOrEqual(3);
    expect(await orangeAt(page, t.clone().multiplyScalar(0.5)), "w's head at half of v turned").toBeGreaterThanOrEqual(5);
  });
});
