// conjugate-norm-inverse on the built site: q, q* and q⁻¹ drawn in the plane of 1 and q⃗ where the
// numbers (worked here by hand) put them, the unit case through the Normalise button, and the zero
// quaternion's "no inverse" instead of NaN.
import { Vector3 } from 'three';
import type { Page } from '@playwright/test';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'conjugate-norm-inverse/main';
const ORANGE = hexToRgb(LIGHT.output);
const PURPLE = hexToRgb(LIGHT.input);

/** The plane point (real part, part along û) at the view's scale 1.25 / max(1, N, 1/N). */
function plane(re: number, along: number, n: number): Vector3 {
  const k = n > 0 ? 1.25 / Math.max(1, n, 1 / n) : 1.25;
  return new Vector3(re * k, along * k, 0);
}
const inside = (tip: Vector3, back = 0.09): Vector3 => tip.clone().multiplyScalar(1 - back / tip.length());

async function count(page: Page, point: Vector3, rgb: number[]): Promise<number> {
  const at = await projectInTest(page, KEY, point);
  return await countOnScreen(page, at, rgb, 1, 45);
}

test.describe('conjugate-norm-inverse', () => {
  test('embed: q = 1 + i + j + k, its inverse (1 − i − j − k)/4, and q q⁻¹ = 1 drawn on the real axis', async ({ page }) => {
    await page.goto('embed.html?demo=conjugate-norm-inverse');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toHaveText(
      'q = 1 + i + j + k has conjugate 1 − i − j − k, norm 2 and inverse 0.25 − 0.25i − 0.25j − 0.25k; q q⁻¹ = 1.',
    );
    // |q⃗| = √3, N = 2: q at (1, √3), q⁻¹ = q*/4 at (1/4, −√3/4), and 1 at (1, 0).
    const s3 = Math.sqrt(3);
    expect(await count(page, inside(plane(1, s3, 2)), PURPLE), 'head of q').toBeGreaterThanOrEqual(5);
    expect(await count(page, plane(0.25, -s3 / 4, 2).multiplyScalar(0.8), ORANGE), 'head of q⁻¹').toBeGreaterThanOrEqual(5);
    expect(await count(page, plane(1, 0, 2), ORANGE), 'the marker 1').toBeGreaterThanOrEqual(5);
  });

  test('article: Normalise makes q a unit quaternion, whose inverse is its conjugate', async ({ page }) => {
    await page.goto('index.html#demo-conjugate-norm-inverse');
    const figure = page.locator('#demo-conjugate-norm-inverse');
    await waitForPane(page, KEY);
    await figure.locator('[data-param="q"]').getByRole('button', { name: 'Normalise' }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toHaveText(
      'q = 0.5 + 0.5i + 0.5j + 0.5k has conjugate 0.5 − 0.5i − 0.5j − 0.5k, norm 1 (a unit quaternion, so its inverse is its conjugate) and inverse 0.5 − 0.5i − 0.5j − 0.5k; q q⁻¹ = 1.',
    );
    await expect(figure.locator('.demo-readouts')).toContainText('Yes: N(q) = 1, so q is a unit quaternion');
    // q⁻¹ now has the full length of q*: its head sits at (1/2, −√3/2).
    expect(await count(page, inside(plane(0.5, -Math.sqrt(3) / 2, 1)), ORANGE), 'head of q⁻¹ = q*').toBeGreaterThanOrEqual(5);
    // N(pq) = N(p) N(q) with the default p = 2 + i + 2k, N(p) = 3.
    await expect(figure.locator('.demo-readouts')).toContainText('N(pq)=3');
    // The preset cos 30° + k sin 30° (√3/2 as the computer holds it) is unit to its 16 decimals
    // (issue 16: it said "No: N(q) = 1"), and q⁻¹ is drawn at q*, orange, at (√3/2, −1/2).
    await figure.getByRole('button', { name: 'A unit quaternion: cos 30° + k sin 30°' }).click();
    await settle(page);
    await expect(figure.locator('.demo-readouts')).toContainText('Yes, to 16 decimals: N(q) = 1 − 4 × 10⁻¹⁷');
    expect(await count(page, inside(plane(Math.sqrt(3) / 2, -0.5, 1)), ORANGE), 'head of q⁻¹ ≈ q*').toBeGreaterThanOrEqual(5);
  });

  test('URL: the zero quaternion says it has no inverse, and nothing is NaN', async ({ page }) => {
    await page.goto('embed.html?demo=conjugate-norm-inverse&q=0,0,0,0');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toHaveText('q = 0 has conjugate 0 and norm 0, and no inverse: nothing times 0 gives 1.');
    await expect(page.locator('.demo-readouts')).toContainText('None. The zero quaternion has no inverse');
    await expect(page.locator('.demo')).not.toContainText('NaN');
    await expect(page.locator('.demo')).not.toContainText('Infinity');
    expect(await count(page, plane(1, 0, 0), ORANGE), 'no marker 1 without an inverse').toBe(0);
  });
});
