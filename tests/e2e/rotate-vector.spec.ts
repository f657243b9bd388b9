// rotate-vector on the built site: the drawn tip of w is where three.js's own rotation and the
// view's camera put it, for settings made through the URL and through the real slider; the paper's
// encoding switch (the slider as the paper's angle α, a turn by θ = 2α) and the step-through of §4's
// algebra, driven by the real buttons.
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, texOf, texSources, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const KEY = 'rotate-vector/main';

/** w = v turned by `deg` about `axis`, computed with three.js (not src/math). */
function expectedW(axis: [number, number, number], deg: number, v: [number, number, number], clockwise = false): Vector3 {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  if (clockwise) q.invert();
  return new Vector3(...v).applyQuaternion(q);
}

/** A point on w's arrow head, a little back from the tip (inside the cone, not on its edge). */
function headPoint(w: Vector3): Vector3 {
  return w.clone().multiplyScalar(1 - 0.09 / w.length());
}

/** Where w's head is on screen, and how many orange pixels are drawn around it. */
async function tipHits(page: import('@playwright/test').Page, w: Vector3): Promise<{ at: { x: number; y: number }; hits: number }> {
  const at = await projectInTest(page, KEY, headPoint(w));
  return { at, hits: await countOnScreen(page, at, ORANGE, 1, 45) };
}

async function expectTipAt(page: import('@playwright/test').Page, w: Vector3, what: string): Promise<void> {
  const { at, hits } = await tipHits(page, w);
  expect(hits, `${what}: orange pixels of w's head around (${at.x.toFixed(1)}, ${at.y.toFixed(1)})`).toBeGreaterThanOrEqual(5);
}

const CASES: { axis: [number, number, number]; angle: number; v: [number, number, number]; op?: 'q*vq' }[] = [
  { axis: [1, 0, 0], angle: 90, v: [0, 1, 0] },
  { axis: [0, 0, 1], angle: 60, v: [1, 0, 0.5] },
  { axis: [1, 1, 1], angle: 120, v: [1, 0, 0] },
  { axis: [0, 1, 0], angle: -45, v: [1, 0.5, 0] },
  { axis: [1, 0, 0], angle: 90, v: [0, 1, 0], op: 'q*vq' },
];

test.describe('rotate-vector', () => {
  test('URL: five axes, angles and vectors, Q*vQ among them, each drawn where three.js puts w', async ({ page }) => {
    for (const c of CASES) {
      const q = new URLSearchParams({ demo: 'rotate-vector', axis: c.axis.join(','), angle: String(c.angle), v: c.v.join(',') });
      if (c.op) q.set('operator', c.op);
      await page.goto(`embed.html?${q.toString().replace(/%2C/g, ',')}`);
      await waitForPane(page, KEY);
      await expectTipAt(page, expectedW(c.axis, c.angle, c.v, c.op === 'q*vq'), `embed via URL: axis ${c.axis.join(',')} angle ${c.angle} v ${c.v.join(',')}${c.op ? ' Q*vQ' : ''}`);
    }
  });

  test('article: the slider moves the tip, and the numbers follow', async ({ page }) => {
    await page.goto('index.html#demo-rotate-vector');
    const figure = page.locator('#demo-rotate-vector');
    await figure.scrollIntoViewIfNeeded();
    await waitForPane(page, KEY);
    await expectTipAt(page, expectedW([1, 0, 0], 90, [0, 1, 0]), 'default');
    await expect(figure.locator('.demo-summary')).toHaveText('j rotated 90° about i gives k.');

    const slider = figure.getByRole('slider', { name: 'Angle θ' });
    await slider.fill('150');
    await settle(page);
    await expectTipAt(page, expectedW([1, 0, 0], 150, [0, 1, 0]), 'after the slider');
    // The old tip is no longer drawn there.
    const old = await projectInTest(page, KEY, headPoint(expectedW([1, 0, 0], 90, [0, 1, 0])));
    expect(await countOnScreen(page, old, ORANGE, 1, 45)).toBeLessThan(3);
    await expect(figure.getByRole('textbox', { name: "Angle θ (α in the paper's encoding) in degrees" })).toHaveValue('150');

    // The keyboard: one arrow press is one degree.
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await settle(page);
    await expect(figure.getByRole('textbox', { name: "Angle θ (α in the paper's encoding) in degrees" })).toHaveValue('151');
    await expectTipAt(page, expectedW([1, 0, 0], 151, [0, 1, 0]), 'after an arrow key');
  });

  test("article URL state reopens the demo, and the paper's preset gives k", async ({ page }) => {
    await page.goto('index.html?rotate-vector.axis=0,0,1&rotate-vector.angle=150&rotate-vector.v=1,0,0.5#demo-rotate-vector');
    const figure = page.locator('#demo-rotate-vector');
    await waitForPane(page, KEY);
    await expectTipAt(page, expectedW([0, 0, 1], 150, [1, 0, 0.5]), 'article via URL');
    await figure.getByRole('button', { name: "The paper's example" }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toHaveText('j rotated 90° about i gives k.');
    await expectTipAt(page, new Vector3(0, 0, 1), 'preset');
  });

  test('bad input in a field shows a message and keeps the last valid value; hostile URL values are ignored with a notice', async ({ page }) => {
    await page.goto('embed.html?demo=rotate-vector');
    await waitForPane(page, KEY);
    const field = page.getByRole('textbox', { name: "Angle θ (α in the paper's encoding) in degrees" });
    for (const bad of ['', 'abc', 'NaN', 'Infinity', '1e400', '99999', '<b>1</b>']) {
      await field.fill(bad);
      await expect(field).toHaveAttribute('aria-invalid', 'true');
      await expect(page.locator('[data-param="angle"] .field-error')).toBeVisible();
    }
    await expect(page.locator('.demo-summary')).toHaveText('j rotated 90° about i gives k.');
    await expect(page.locator('b')).toHaveCount(0);
    // A zero axis is refused as a whole.
    const axisX = page.getByRole('textbox', { name: 'Axis u, x' });
    await axisX.fill('0');
    await expect(page.locator('[data-param="axis"] .field-error')).toContainText('zero vector');
    await expectTipAt(page, new Vector3(0, 0, 1), 'after bad input');

    // Hostile URL values are ignored with a notice, never inserted as HTML.
    await page.goto('embed.html?demo=rotate-vector&angle=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&axis=0,0,0&v=1e9,0,0');
    await waitForPane(page, KEY);
    await expect(page.locator('img')).toHaveCount(0);
    const notices = page.locator('.demo-notices');
    await expect(notices).toContainText('Ignored angle');
    await expect(notices).toContainText('Ignored axis');
    await expect(notices).toContainText('out of range');
    await expect(page.locator('.demo-summary')).toHaveText('(2, 0, 0) rotated 90° about i gives (2, 0, 0).');
  });

  test('copy link gives an address that reopens the same state', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.goto('index.html#demo-rotate-vector');
    const figure = page.locator('#demo-rotate-vector');
    await waitForPane(page, KEY);
    await figure.getByRole('slider', { name: 'Angle θ' }).fill('45');
    await figure.getByRole('button', { name: 'k (z)' }).click();
    await figure.getByRole('button', { name: 'Copy link' }).click();
    await expect(figure.locator('.copy-status')).toHaveText('Link copied.');
    const link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toContain('rotate-vector.angle=45');
    expect(link).toContain('rotate-vector.axis=0,0,1');
    await page.goto(link);
    await waitForPane(page, KEY);
    await expect(page.locator('#demo-rotate-vector .demo-summary')).toHaveText('j rotated 45° about k gives (−0.707, 0.707, 0).');
  });

  test("the paper's encoding: the slider is α in Q = cos α + u sin α, and the turn is θ = 2α", async ({ page }) => {
    await page.goto('embed.html?demo=rotate-vector&axis=0,0,1&v=1,0,0.5');
    await waitForPane(page, KEY);
    await page.getByRole('radio', { name: /the paper's/ }).check();
    await page.getByRole('slider', { name: "Angle θ (α in the paper's encoding)" }).fill('30');
    await settle(page);
    await expect(page.locator('.demo-summary')).toHaveText('(1, 0, 0.5) rotated 60° about k gives (0.5, 0.866, 0.5).');
    const w = new Vector3(1, 0, 0.5).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 3));
    expect((await tipHits(page, w)).hits, 'w after a 60° turn').toBeGreaterThanOrEqual(5);
    // The paper's Q for α = 30°: cos 30° + k sin 30°, and the turn θ = 2α = 60°.
    await expect(page.locator('.demo-readouts')).toContainText('The turn');
    await expect.poll(() => texOf(page.locator('.readout', { hasText: 'The turn' }))).toBe('\\theta = 2\\alpha = 60^\\circ');
  });

  test("the step-through of the paper's example, one step at a time and all at once", async ({ page }) => {
    await page.goto('index.html#demo-rotate-vector');
    const figure = page.locator('#demo-rotate-vector');
    await waitForPane(page, KEY);
    await figure.getByRole('button', { name: "The paper's example" }).click();
    await expect(figure.locator('.demo-summary')).toHaveText('j rotated 90° about i gives k.');
    const steps = figure.locator('.rv-steps .pk-step');
    const status = figure.locator('.rv-step-status');
    await expect(status).toHaveText('Step 1 of 6');
    await expect(figure.getByRole('button', { name: 'Previous step' })).toBeDisabled();
    await expect(steps.nth(0)).toBeVisible();
    await expect(steps.nth(1)).toBeHidden();
    expect((await texSources(steps.nth(0)))[1]).toBe(
      'Q = \\tfrac{\\sqrt{2}}{2} + \\tfrac{\\sqrt{2}}{2}\\,i,\\qquad Q^{*} = \\tfrac{\\sqrt{2}}{2} - \\tfrac{\\sqrt{2}}{2}\\,i',
    );
    const next = figure.getByRole('button', { name: 'Next step' });
    for (let i = 0; i < 5; i++) await next.click();
    await expect(status).toHaveText('Step 6 of 6');
    await expect(next).toBeDisabled();
    await expect(steps.nth(5)).toBeVisible();
    // Numbered as itself, not as the first of the list's visible items.
    await expect(steps.nth(5)).toHaveJSProperty('value', 6);
    expect(await texOf(steps.nth(5))).toBe(
      'Q\\,v\\,Q^{*} = \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k - \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k = k',
    );
    // Q* v Q (the real radio button): the last line now ends at −k, the clockwise turn.
    await figure.getByRole('radio', { name: /Q\* v Q/ }).check();
    await expect(steps.nth(5)).toContainText('clockwise');
    await expect.poll(() => texOf(steps.nth(5))).toMatch(/= -k$/);
    await figure.getByRole('button', { name: 'Show all steps' }).click();
    await expect(status).toHaveText('All 6 steps');
    for (let i = 0; i < 6; i++) await expect(steps.nth(i)).toBeVisible();
  });
});
