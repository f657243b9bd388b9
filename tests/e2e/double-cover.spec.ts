// double-cover on the built site: at 360° the object's pointer is drawn back where it started while q
// is drawn at −1 on its circle; −q moves q and not the object; the slider and the Play button (which
// never starts by itself) turn it. Expected points come from three.js, projected with the page's cameras.
import type { Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const POINTER = 1.25;

/** Where the object's pointer starts for the axis k: i turned 30° about k (as the demo defines it). */
function startPointer(): Vector3 {
  return new Vector3(Math.cos(Math.PI / 6), Math.sin(Math.PI / 6), 0);
}

/** A point inside the pointer's head after a turn by `deg` about k, from three.js. */
function pointerHead(deg: number): Vector3 {
  const q = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), (deg * Math.PI) / 180);
  return startPointer().applyQuaternion(q).multiplyScalar(POINTER - 0.1);
}

async function orange(page: Page, key: string, p: Vector3, r = 1): Promise<number> {
  const at = await projectInTest(page, key, p);
  return await countOnScreen(page, at, ORANGE, r, 45);
}

test.describe('double-cover', () => {
  test('at 360° the object is back but q sits at −1; −q moves q, not the object', async ({ page }) => {
    await page.goto('embed.html?demo=double-cover&angle=360');
    await waitForPane(page, 'double-cover/q');
    await expect(page.locator('.demo-summary')).toHaveText('Turned 360° about k (1 turn): the object is back where it started, but q = −1.');
    expect(await orange(page, 'double-cover/main', pointerHead(0)), 'pointer back at its start').toBeGreaterThanOrEqual(5);
    expect(await orange(page, 'double-cover/q', new Vector3(-1, 0, 0), 2), 'q at −1').toBeGreaterThanOrEqual(15);
    // Only the thin path of q passes through +1 (a line, not the marker).
    expect(await orange(page, 'double-cover/q', new Vector3(1, 0, 0), 2), 'no q marker at +1').toBeLessThan(9);

    await page.getByRole('checkbox', { name: 'Use −q instead of q' }).check();
    await settle(page);
    await expect(page.locator('.demo-summary')).toContainText('and −q = 1. q = −1 gives the same turn.');
    expect(await orange(page, 'double-cover/q', new Vector3(1, 0, 0), 2), 'the used −q at +1').toBeGreaterThanOrEqual(15);
    expect(await orange(page, 'double-cover/main', pointerHead(0)), 'the object has not moved').toBeGreaterThanOrEqual(5);
  });

  test('article: the slider turns the object by θ and q by θ/2', async ({ page }) => {
    await page.goto('index.html#demo-double-cover');
    const figure = page.locator('#demo-double-cover');
    await waitForPane(page, 'double-cover/main');
    await figure.getByRole('slider', { name: 'Turn θ' }).fill('180');
    await settle(page);
    await expect(figure.locator('.demo-summary')).toHaveText('Turned 180° about k (0.5 turns): q = k.');
    expect(await orange(page, 'double-cover/main', pointerHead(180)), 'pointer turned by 180°').toBeGreaterThanOrEqual(5);
    expect(await orange(page, 'double-cover/main', pointerHead(0)), 'no pointer at the start').toBeLessThan(3);
    // q = cos 90° + k sin 90°: on the circle at the top, (0, 1).
    expect(await orange(page, 'double-cover/q', new Vector3(0, 1, 0), 2), 'q at the top of its circle').toBeGreaterThanOrEqual(15);
  });

  test('Play turns the angle only when pressed, and Pause stops it', async ({ page }) => {
    await page.goto('embed.html?demo=double-cover');
    await waitForPane(page, 'double-cover/main');
    const field = page.getByRole('textbox', { name: 'Turn θ in degrees' });
    await page.waitForTimeout(600);
    await expect(field).toHaveValue('0');
    const play = page.getByRole('button', { name: 'Play' });
    await play.click();
    await expect(page.getByRole('button', { name: 'Pause' })).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(async () => Number(await field.inputValue()), { timeout: 5000 }).toBeGreaterThan(40);
    await page.getByRole('button', { name: 'Pause' }).click();
    await expect(page.getByRole('button', { name: 'Play' })).toHaveAttribute('aria-pressed', 'false');
    await settle(page);
    const stopped = Number(await field.inputValue());
    await page.waitForTimeout(500);
    expect(Number(await field.inputValue())).toBe(stopped);
    expect(stopped).toBeLessThan(720);
  });
});
