// The page's look (issue 19, point 2): theme= in the address wins over the system's scheme, for the page's colours
// and the 3D view's palette alike; the control changes it and keeps it in the address, the copy link and the embed
// code; a bad value says so and follows the system. axe's colour rules hold in each.
import type { Page } from '@playwright/test';
import { DARK, LIGHT } from '../../src/stage/palette.ts';
import { axe, countNear, expect, hexToRgb, shotOf, test, waitForPane } from './fixtures/index.ts';

/** The page's background: the body's (an embed's), else the root's (the article's). */
const background = (page: Page): Promise<string> =>
  page.evaluate(() => [document.body, document.documentElement].map((e) => getComputedStyle(e).backgroundColor).find((c) => c !== 'rgba(0, 0, 0, 0)') ?? '');

/** Pixels of the x axis's colour in a scheme, in the rotate-vector view. */
async function axisPixels(page: Page, colour: string): Promise<number> {
  const box = (await page.locator('[data-pane="main"]').boundingBox())!;
  const { img } = await shotOf(page, box);
  return countNear(img, img.width / 2, img.height / 2, hexToRgb(colour), Math.floor(Math.min(img.width, img.height) / 2) - 1, 30);
}

test('theme= fixes the colours against the system, in the page and the 3D view; the control keeps it in the address and the links', async ({ browser }) => {
  // A dark system with theme=light: the light page and the light palette.
  const dark = await browser.newPage({ colorScheme: 'dark', viewport: { width: 1280, height: 900 } });
  await dark.goto('embed.html?demo=rotate-vector&theme=light');
  await waitForPane(dark, 'rotate-vector/main');
  expect(await background(dark)).toBe('rgb(255, 255, 255)');
  await expect.poll(() => axisPixels(dark, LIGHT.x)).toBeGreaterThan(20);
  // (A light red's antialiased edge on white comes near the dark scheme's red in a few pixels: far fewer.)
  expect(await axisPixels(dark, DARK.x)).toBeLessThan((await axisPixels(dark, LIGHT.x)) / 5);
  await axe(dark, 'the embed with theme=light on a dark system', { coloursOnly: true });
  await dark.close();

  // A light system with theme=dark, and the control back to the system's.
  const light = await browser.newPage({ colorScheme: 'light', viewport: { width: 1280, height: 900 } });
  await light.goto('embed.html?demo=rotate-vector&theme=dark');
  await waitForPane(light, 'rotate-vector/main');
  expect(await background(light)).toBe('rgb(24, 27, 33)');
  await expect.poll(() => axisPixels(light, DARK.x)).toBeGreaterThan(20);
  expect(await axisPixels(light, LIGHT.x)).toBeLessThan((await axisPixels(light, DARK.x)) / 5);
  await axe(light, 'the embed with theme=dark on a light system', { coloursOnly: true });
  const article = light.getByRole('link', { name: 'Open in the full article' });
  await expect(article).toHaveAttribute('href', /[?&]theme=dark/);
  await light.getByLabel('Colours').selectOption('auto');
  expect(light.url()).not.toContain('theme=');
  expect(await background(light)).toBe('rgb(255, 255, 255)');
  await expect.poll(() => axisPixels(light, LIGHT.x)).toBeGreaterThan(20);
  await light.getByLabel('Colours').selectOption('dark');
  expect(light.url()).toContain('theme=dark');

  // The article: the embed code carries the theme; a bad value is said, and the system's scheme kept.
  await light.goto('index.html?theme=dark#demo-rotate-vector');
  await light.locator('#demo-rotate-vector').getByRole('button', { name: 'Embed' }).click();
  await expect(light.locator('dialog[open] textarea.embed-code')).toHaveValue(/theme=dark/);
  await light.keyboard.press('Escape');
  await light.goto('index.html?theme=purple');
  await expect(light.locator('.display-controls .notice-warn')).toContainText('theme “purple” is not light, dark or auto');
  expect(await background(light)).toBe('rgb(251, 251, 250)');
  await light.close();
});

test('projector=1: a quarter larger type, thicker arrows in the views, axe colour-clean; the control turns it off and on', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  const rootSize = (): Promise<number> => page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
  const inked = (): Promise<number> => axisPixels(page, LIGHT.output);
  await page.goto('embed.html?demo=rotate-vector');
  await waitForPane(page, 'rotate-vector/main');
  const normal = { size: await rootSize(), ink: await inked() };
  await page.goto('embed.html?demo=rotate-vector&projector=1');
  await waitForPane(page, 'rotate-vector/main');
  expect(await rootSize()).toBeGreaterThanOrEqual(normal.size * 1.25 - 0.01);
  await expect.poll(inked, { message: 'the rotated vector drawn thicker' }).toBeGreaterThan(normal.ink * 1.3);
  await axe(page, 'the embed in projector mode', { coloursOnly: true });
  await expect(page.getByRole('link', { name: 'Open in the full article' })).toHaveAttribute('href', /[?&]projector=1/);
  await page.getByLabel('Projector: large type and lines').uncheck();
  expect(page.url()).not.toContain('projector=');
  expect(await rootSize()).toBeCloseTo(normal.size, 1);
  await expect.poll(inked).toBeLessThan(normal.ink * 1.15);
});
