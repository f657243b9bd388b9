// axis-angle-matrix on the built site: the F's marked tip is drawn where three.js's own axis–angle
// rotation puts it, the sixteen entries shown are three.js's matrix, and an entry traces to its term.
import { Matrix4, Vector3 } from 'three';
import type { Page } from '@playwright/test';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'axis-angle-matrix/main';
const TEAL = hexToRgb(LIGHT.accent);
const PURPLE = hexToRgb(LIGHT.input);
/** The view's marked tip of the letter F (F_TIP in the view), before the turn. */
const TIP = new Vector3(0, 0.86, 0.92);

function turned(p: Vector3, axis: [number, number, number], deg: number): Vector3 {
  return p.clone().applyAxisAngle(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
}

async function expectAt(page: Page, point: Vector3, rgb: number[], what: string, min = 5): Promise<void> {
  const at = await projectInTest(page, KEY, point);
  const hits = await countOnScreen(page, at, rgb, 2, 45);
  expect(hits, `${what} at (${at.x.toFixed(1)}, ${at.y.toFixed(1)})`).toBeGreaterThanOrEqual(min);
}

test.describe('axis-angle-matrix', () => {
  test('URL: a quarter turn about k moves the tip of the F, and the words say where i, j, k go', async ({ page }) => {
    await page.goto('embed.html?demo=axis-angle-matrix&axis=0,0,1&angle=90');
    await waitForPane(page, KEY);
    await expectAt(page, turned(TIP, [0, 0, 1], 90), TEAL, 'tip after 90° about k');
    // Not where it started.
    const start = await projectInTest(page, KEY, TIP);
    expect(await countOnScreen(page, start, TEAL, 1, 45)).toBeLessThan(3);
    await expect(page.locator('.demo-summary')).toHaveText(
      'glRotated(90, 0, 0, 1) puts c = 0 and s = 1 into eq. 1 and turns the F 90° about k: i goes to j, j to −i, k to k.',
    );
  });

  test('article URL: the sixteen entries are those of three.js’s matrix for the same axis and angle', async ({ page }) => {
    await page.goto('index.html?axis-angle-matrix.axis=2,3,6&axis-angle-matrix.angle=60#demo-axis-angle-matrix');
    const figure = page.locator('#demo-axis-angle-matrix');
    await waitForPane(page, KEY);
    await expectAt(page, turned(TIP, [2, 3, 6], 60), TEAL, 'tip after 60° about (2, 3, 6)');
    const m = new Matrix4().makeRotationAxis(new Vector3(2, 3, 6).normalize(), Math.PI / 3).elements; // column-major
    const cells = figure.locator('button.aam-cell');
    await expect(cells).toHaveCount(16);
    for (let n = 0; n < 16; n++) {
      const label = (await cells.nth(n).textContent()) ?? '';
      const shown = Number((await cells.nth(n).locator('.aam-val').textContent())!.replace('−', '-'));
      const want = n % 4 === 3 || n >= 12 ? (n === 15 ? 1 : 0) : m[(n % 4) * 4 + Math.floor(n / 4)]!;
      expect(Math.abs(shown - want), `entry ${n}: ${label}`).toBeLessThan(6e-4);
    }
  });

  test('controls: preset axis and angle field turn the F; an entry traces to its term and its column', async ({ page }) => {
    await page.goto('embed.html?demo=axis-angle-matrix');
    await waitForPane(page, KEY);
    // The default axis (2, 3, 6): each slider spans ±6 and holds its own component, none pinned at an end.
    const sliders = ['x', 'y', 'z'].map((c) => page.getByRole('slider', { name: `Axis u, ${c}` }));
    for (const [i, value] of ['2', '3', '6'].entries()) {
      await expect(sliders[i]!).toHaveValue(value);
      await expect(sliders[i]!).toHaveAttribute('max', '6');
    }
    await page.getByRole('button', { name: '(1, 1, 1)', exact: true }).click();
    // Back to ±1 for a unit-sized axis.
    await expect(sliders[0]!).toHaveAttribute('max', '1');
    await expect(sliders[0]!).toHaveValue('1');
    await page.getByRole('textbox', { name: 'Angle β in degrees' }).fill('120');
    await settle(page);
    // 120° about (1, 1, 1) sends (x, y, z) to (z, x, y).
    await expectAt(page, new Vector3(0.92, 0, 0.86), TEAL, 'tip after 120° about (1, 1, 1)');
    await page.getByRole('button', { name: /^Row 3, column 1:/ }).click();
    await settle(page);
    const detail = page.locator('.aam-detail');
    await expect(detail.locator('.aam-where')).toHaveText('Row 3, column 1:');
    await expect(detail.locator('.aam-meaning')).toContainText('Column 1 is where i goes: R i = (0, 1, 0)');
    // About (1, 1, 1) the print is right, and the words say why (not "along i, j or k").
    await expect(detail.locator('.aam-printed')).toContainText('Here the two agree: the difference is 0 because the y and z components of û are equal.');
    await expect(page.locator('.demo-readouts')).toContainText('Eq. 1 as printed agrees here: both differences are 0, because û = (1, 1, 1)/√3.');
    // The column's arrow R i is drawn along j.
    await expectAt(page, new Vector3(0, 0.9, 0), PURPLE, 'the arrow R i');
    // The misprint: with û = (2, 3, 6)/7 the printed entry differs and the print is no rotation.
    await page.getByRole('button', { name: '(2, 3, 6)', exact: true }).click();
    await page.getByRole('checkbox', { name: /as printed/ }).check();
    await settle(page);
    await expect(detail.locator('.aam-printed')).toContainText('The paper prints this entry as');
    await expect(detail.locator('.aam-printed')).toContainText('the printed matrix is not a rotation');
    await expect(page.locator('.demo-readouts')).toContainText('not a rotation');
    await page.getByRole('button', { name: 'k (z)', exact: true }).click();
    await settle(page);
    await expect(detail.locator('.aam-printed')).toContainText('Here the two agree: the difference is 0 because the x component of û is 0.');
  });
});
