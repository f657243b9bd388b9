// ijk-table on the built site: the sixteen cells read eq. 4, a click on a cell moves the product's
// arrow to where the right-hand rule puts it (ij = +k, ji = −k), and a URL state reopens a cell.
import { Vector3 } from 'three';
import type { Page } from '@playwright/test';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'ijk-table/main';
const ORANGE = hexToRgb(LIGHT.output);

async function orangeAt(page: Page, point: Vector3): Promise<number> {
  const at = await projectInTest(page, KEY, point);
  return await countOnScreen(page, at, ORANGE, 1, 45);
}

test.describe('ijk-table', () => {
  test('article: the table is eq. 4; clicking j × i turns the product from +k to −k', async ({ page }) => {
    await page.goto('index.html#demo-ijk-table');
    const figure = page.locator('#demo-ijk-table');
    await waitForPane(page, KEY);
    // Eq. 4 written out by hand, row by row (row × column).
    const rows = figure.locator('.ijk-table tbody tr');
    await expect(rows.nth(0).locator('td')).toHaveText(['1', 'i', 'j', 'k']);
    await expect(rows.nth(1).locator('td')).toHaveText(['i', '−1', 'k', '−j']);
    await expect(rows.nth(2).locator('td')).toHaveText(['j', '−k', '−1', 'i']);
    await expect(rows.nth(3).locator('td')).toHaveText(['k', 'j', '−i', '−1']);

    expect(await orangeAt(page, new Vector3(0, 0, 0.91)), 'ij = k: head at +k').toBeGreaterThanOrEqual(5);
    await figure.getByRole('button', { name: 'j times i is −k' }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toHaveText('j times i: ji = −k, while ij = k.');
    await expect(figure.getByRole('button', { name: 'j times i is −k' })).toHaveAttribute('aria-pressed', 'true');
    await expect(figure.getByRole('radio', { name: 'j' }).first()).toBeChecked();
    expect(await orangeAt(page, new Vector3(0, 0, -0.91)), 'ji = −k: head at −k').toBeGreaterThanOrEqual(5);
    expect(await orangeAt(page, new Vector3(0, 0, 0.91)), 'nothing left at +k').toBeLessThan(3);
    await expect(figure.locator('.demo-readouts')).toContainText('Curl the fingers of your right hand from j to i: the thumb points along −k.');
  });

  test('URL and radios: k × i = j points along +j; i × i = −1 has no arrow', async ({ page }) => {
    await page.goto('embed.html?demo=ijk-table&row=k&col=i');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toHaveText('k times i: ki = j, while ik = −j.');
    expect(await orangeAt(page, new Vector3(0, 0.91, 0)), 'ki = j: head at +j').toBeGreaterThanOrEqual(5);
    await page.getByRole('group', { name: 'Left factor (row)' }).getByRole('radio', { name: 'i' }).check();
    await settle(page);
    await expect(page.locator('.demo-summary')).toHaveText('i times i: i² = −1, the same as i².');
    expect(await orangeAt(page, new Vector3(0, 0.91, 0)), 'no product arrow for a real product').toBeLessThan(3);
  });
});
