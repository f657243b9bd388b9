// rotate-vector's part-2 additions on the built site: the paper's encoding switch (the slider as the
// paper's angle α, a turn by θ = 2α) and the step-through of §4's algebra, driven by the real buttons.
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures.ts';

const KEY = 'rotate-vector/main';
const ORANGE = hexToRgb(LIGHT.output);

async function tipDrawn(page: import('@playwright/test').Page, w: Vector3): Promise<number> {
  const at = await projectInTest(page, KEY, w.clone().multiplyScalar(1 - 0.09 / w.length()));
  return await countOnScreen(page, at, ORANGE, 1, 45);
}

test.describe('rotate-vector, part 2', () => {
  test("the paper's encoding: the slider is α in Q = cos α + u sin α, and the turn is θ = 2α", async ({ page }) => {
    await page.goto('embed.html?demo=rotate-vector&axis=0,0,1&v=1,0,0.5');
    await waitForPane(page, KEY);
    await page.getByRole('radio', { name: /the paper's/ }).check();
    await page.getByRole('slider', { name: "Angle θ (α in the paper's encoding)" }).fill('30');
    await settle(page);
    await expect(page.locator('.demo-summary')).toHaveText('(1, 0, 0.5) rotated 60° about k gives (0.5, 0.866, 0.5).');
    const w = new Vector3(1, 0, 0.5).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 3));
    expect(await tipDrawn(page, w), 'w after a 60° turn').toBeGreaterThanOrEqual(5);
    // The paper's Q for α = 30°: cos 30° + k sin 30°, and the turn θ = 2α = 60°.
    await expect(page.locator('.demo-readouts')).toContainText('The turn');
    await expect(page.locator('.readout', { hasText: 'The turn' }).locator('annotation')).toHaveText('\\theta = 2\\alpha = 60^\\circ');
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
    expect(await steps.nth(0).locator('annotation').nth(1).textContent()).toBe(
      'Q = \\tfrac{\\sqrt{2}}{2} + \\tfrac{\\sqrt{2}}{2}\\,i,\\qquad Q^{*} = \\tfrac{\\sqrt{2}}{2} - \\tfrac{\\sqrt{2}}{2}\\,i',
    );
    const next = figure.getByRole('button', { name: 'Next step' });
    for (let i = 0; i < 5; i++) await next.click();
    await expect(status).toHaveText('Step 6 of 6');
    await expect(next).toBeDisabled();
    await expect(steps.nth(5)).toBeVisible();
    expect(await steps.nth(5).locator('annotation').first().textContent()).toBe(
      'Q\\,v\\,Q^{*} = \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k - \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k = k',
    );
    // Q* v Q (the real radio button): the last line now ends at −k, the clockwise turn.
    await figure.getByRole('radio', { name: /Q\* v Q/ }).check();
    await expect(steps.nth(5)).toContainText('clockwise');
    await expect(steps.nth(5).locator('annotation').first()).toHaveText(/= -k$/);
    await figure.getByRole('button', { name: 'Show all steps' }).click();
    await expect(status).toHaveText('All 6 steps');
    for (let i = 0; i < 6; i++) await expect(steps.nth(i)).toBeVisible();
  });
});
