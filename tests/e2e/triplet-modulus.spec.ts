// triplet-modulus on the built site: Table 1 worked exactly as the reader sees it (with 714, not the
// paper's 514), the product's tip drawn where the numbers put it against the sphere |z₁||z₂|, the
// other rule and the fourth unit through the real controls, and a URL state.
import { Vector3 } from 'three';
import type { Page } from '@playwright/test';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'triplet-modulus/main';
const ORANGE = hexToRgb(LIGHT.output);
const TEAL = hexToRgb(LIGHT.accent);

/** A point just inside the head of an arrow from 0 to `tip`. */
function head(tip: Vector3): Vector3 {
  return tip.clone().multiplyScalar(1 - 0.09 / tip.length());
}

async function expectAt(page: Page, point: Vector3, rgb: number[], what: string): Promise<void> {
  const at = await projectInTest(page, KEY, point);
  const hits = await countOnScreen(page, at, rgb, 1, 45);
  expect(hits, `${what} at (${at.x.toFixed(1)}, ${at.y.toFixed(1)})`).toBeGreaterThanOrEqual(5);
}

test.describe('triplet-modulus', () => {
  test('article: Table 1 reads term by term with the correct arithmetic, and the tip misses the sphere', async ({ page }) => {
    await page.goto('index.html#demo-triplet-modulus');
    const figure = page.locator('#demo-triplet-modulus');
    await waitForPane(page, KEY);
    const lines = figure.locator('.tm-work p');
    // Worked by hand from the paper's triplets, with 20² = 400.
    await expect(lines).toHaveText([
      '(1 + 2i + 6j)(−4 + 3i + 7j) = {−4 − 6 − 42 + 14 + 18} + {3 − 8}i + {7 − 24}j',
      '= −20 − 5i − 17j',
      '|z₁|² = 1² + 2² + 6² = 1 + 4 + 36 = 41',
      '|z₂|² = (−4)² + 3² + 7² = 16 + 9 + 49 = 74',
      '|z₁|²|z₂|² = 41 × 74 = 3034',
      '|z₁z₂|² = (−20)² + (−5)² + (−17)² = 400 + 25 + 289 = 714',
      '3034 ≠ 714: the modulus law fails.',
    ]);
    const grid = figure.locator('.tm-grid');
    await expect(grid.locator('tbody tr').nth(1).locator('td')).toHaveText(['−8i', '6i² = −6', '14ij = 14']);
    await expect(grid.locator('tbody tr').nth(2).locator('td')).toHaveText(['−24j', '18ji = 18', '42j² = −42']);
    // The view: axes 1, i, j, drawn so that |z₁||z₂| = √3034 is 1.
    const tip = new Vector3(-20, -5, -17).divideScalar(Math.sqrt(3034));
    await expectAt(page, head(tip), ORANGE, 'product head');
    await expectAt(page, tip.clone().normalize(), TEAL, 'where the law wants the tip, on the sphere');
    // The vertical axis is j, green as j is everywhere on the site (it was blue, k's colour), up to its end.
    await expectAt(page, new Vector3(0, 0, 1.1), hexToRgb(LIGHT.y), 'the j axis, green');
    await expectAt(page, new Vector3(0, 0, 1.25), hexToRgb(LIGHT.y), 'the j axis near its end');
  });

  test('controls: ij = −1 overshoots, and the fourth unit k makes the law hold', async ({ page }) => {
    await page.goto('embed.html?demo=triplet-modulus');
    await waitForPane(page, KEY);
    await page.getByRole('radio', { name: 'ij = ji = −1' }).check();
    await settle(page);
    await expect(page.locator('.tm-verdict')).toHaveText('3034 ≠ 7370: the modulus law fails.');
    await expectAt(page, head(new Vector3(-84, -5, -17).divideScalar(Math.sqrt(3034))), ORANGE, 'product head, ij = −1');

    await page.getByRole('checkbox', { name: /Add a fourth unit k/ }).check();
    await settle(page);
    await expect(page.locator('.tm-work p').first()).toHaveText(
      '(1 + 2i + 6j)(−4 + 3i + 7j) = {−4 − 6 − 42} + {3 − 8}i + {7 − 24}j + {14 − 18}k',
    );
    await expect(page.locator('.tm-verdict')).toHaveText('3034 = 3034: the modulus law holds.');
    await expect(page.locator('.demo-readouts')).toContainText('four-square');
    // The (1, i, j) part of −52 − 5i − 17j − 4k.
    await expectAt(page, head(new Vector3(-52, -5, -17).divideScalar(Math.sqrt(3034))), ORANGE, 'the (1, i, j) part');

    // Any input: set d₁ = 3 and a₁ = 2 through the fields; the law still holds.
    await page.getByRole('textbox', { name: /d₁, the k part of z₁/ }).fill('3');
    await page.getByRole('textbox', { name: 'z₁ = a₁ + b₁i + c₁j, a₁' }).fill('2');
    await settle(page);
    await expect(page.locator('.tm-verdict')).toHaveText('3922 = 3922: the modulus law holds.');
  });

  test('URL: 3 × 21 = 63 cannot be reached; the product lands at (4, 6, 5)', async ({ page }) => {
    await page.goto('embed.html?demo=triplet-modulus&z1=1,1,1&z2=4,2,1');
    await waitForPane(page, KEY);
    await expect(page.locator('.tm-verdict')).toHaveText('63 ≠ 77: the modulus law fails.');
    await expect(page.locator('.demo-summary')).toHaveText(
      'With ij = ji = +1, (1 + i + j)(4 + 2i + j) = 4 + 6i + 5j, and |z₁|²|z₂|² = 63 but |z₁z₂|² = 77: the modulus law fails.',
    );
    // Just outside the sphere: the teal mark of |z₁||z₂| sits on the head, so look at the shaft.
    const tip = new Vector3(4, 6, 5).divideScalar(Math.sqrt(63));
    await expectAt(page, tip.clone().multiplyScalar(0.7), ORANGE, 'product shaft');
  });
});
