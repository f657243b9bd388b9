// "Save image" and "Copy image" (issue 19): the view's PNG, decoded here, is the view as it is now at twice its size
// in device pixels, on the theme's background, with v's head in v's colour where three.js projects it (scaled by
// two); its name comes from the demo and its state. "Copy image" puts the same picture on the clipboard, or says in
// words why it could not. The "Image" button opens both, and Escape closes them again.
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { Vector3 } from 'three';
import { DARK } from '../../src/stage/palette.ts';
import { countNear, decodePng, expect, hexToRgb, projectInTest, test, waitForPane, type Image } from './fixtures/index.ts';

const KEY = 'rotate-vector/main';
/** v = j, turned 45° about k: w = (−√½, √½, 0); the dark theme, so that a transparent or white picture fails. */
const URL = 'embed.html?demo=rotate-vector&axis=0,0,1&angle=45&theme=dark';
const NAME = 'rotate-vector-axis0_0_1-angle45.png';
/** Points on the heads of v and w, a little back from their tips (inside the cones). */
const V_HEAD = new Vector3(0, 0.91, 0);
const W_HEAD = new Vector3(-Math.SQRT1_2, Math.SQRT1_2, 0).multiplyScalar(0.91);

test.use({ viewport: { width: 1000, height: 760 }, permissions: ['clipboard-read', 'clipboard-write'] });

/** The most frequent colour of an image, as a hex-free triple. */
function commonest(img: Image): number[] {
  const counts = new Map<number, number>();
  for (let i = 0; i < img.data.length; i += 4) {
    const key = (img.data[i]! << 16) | (img.data[i + 1]! << 8) | img.data[i + 2]!;
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const [key] = [...counts].reduce((a, b) => (b[1] > a[1] ? b : a));
  return [(key >> 16) & 255, (key >> 8) & 255, key & 255];
}

/** How many colours an image has, each channel in steps of 16. */
function colourCount(img: Image): number {
  const seen = new Set<number>();
  for (let i = 0; i < img.data.length; i += 4) seen.add(((img.data[i]! >> 4) << 8) | ((img.data[i + 1]! >> 4) << 4) | (img.data[i + 2]! >> 4));
  return seen.size;
}

/** Where a world point lands in the picture: on the page through the pane's camera, from the picture's top left,
 * `density` pixels a CSS pixel. */
async function inPicture(page: Page, point: Vector3, density: number): Promise<{ x: number; y: number }> {
  const rect = (await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.rect, KEY));
  const at = await projectInTest(page, KEY, point);
  return { x: (at.x - rect.left) * density, y: (at.y - rect.top) * density };
}

test('embed: Save image downloads the view at twice its size, in the theme, named after its state; Copy image copies it; in a frame', async ({ page, consoleWatch }) => {
  await page.goto(URL);
  await waitForPane(page, KEY);
  const figure = page.locator('figure.demo');
  const toggle = figure.getByRole('button', { name: /^Image/ });
  const save = figure.getByRole('button', { name: /^Save image/ });
  const copy = figure.getByRole('button', { name: /^Copy image/ });

  // From the keyboard: the button opens the two, the first takes the focus; Escape closes them, back on the button.
  await toggle.focus();
  await page.keyboard.press('Enter');
  await expect(save).toBeFocused();
  await expect(copy).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(save).toBeHidden();
  await expect(toggle).toBeFocused();
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');

  const { rect, dpr } = await page.evaluate((k) => ({ rect: window.__quaternionExplainer!.camera(k)!.rect, dpr: devicePixelRatio }), KEY);
  await toggle.click();
  const [download] = await Promise.all([page.waitForEvent('download'), save.click()]);
  expect(download.suggestedFilename(), 'the file is named after the demo and what differs from its defaults').toBe(NAME);
  const img = decodePng(await readFile((await download.path())));
  const density = 2 * dpr;
  expect(Math.abs(img.width - rect.width * density), `width ${img.width} against 2 × ${rect.width} × ${dpr}`).toBeLessThanOrEqual(1);
  expect(Math.abs(img.height - rect.height * density), `height ${img.height} against 2 × ${rect.height} × ${dpr}`).toBeLessThanOrEqual(1);
  expect(colourCount(img), 'colours in the picture (not blank)').toBeGreaterThan(20);
  expect(commonest(img), "the picture's background is the dark theme's").toEqual(hexToRgb(DARK.background));
  const v = await inPicture(page, V_HEAD, density);
  expect(countNear(img, v.x, v.y, hexToRgb(DARK.input), 3, 45), `v's colour around v's head (${v.x.toFixed(0)}, ${v.y.toFixed(0)})`).toBeGreaterThanOrEqual(20);
  const w = await inPicture(page, W_HEAD, density);
  expect(countNear(img, w.x, w.y, hexToRgb(DARK.output), 3, 45), `w's colour around w's head (${w.x.toFixed(0)}, ${w.y.toFixed(0)})`).toBeGreaterThanOrEqual(20);
  await expect(figure.locator('.notice').filter({ hasText: NAME })).toBeVisible();

  // The clipboard: the same picture where headless Chromium keeps it, or a failure said in words.
  await toggle.click();
  await copy.click();
  const said = figure.locator('.notice').filter({ hasText: /Image copied|could not be copied \(.+\)/ });
  await expect(said).toBeVisible();
  if ((await said.textContent())!.includes('Image copied')) {
    const size = await page.evaluate(async () => {
      const [item] = await navigator.clipboard.read();
      const bitmap = await createImageBitmap(await item!.getType('image/png'));
      return [bitmap.width, bitmap.height];
    });
    expect(size, 'the copied picture is the saved one').toEqual([img.width, img.height]);
  }

  // In a frame of another origin (localhost against 127.0.0.1) that the host page does not let write to the
  // clipboard: Save image still downloads, and Copy image says why it could not, the page going on.
  consoleWatch.allow(/Permissions policy violation: The Clipboard API has been blocked/);
  const src = new globalThis.URL(URL, page.url().replace('127.0.0.1', 'localhost')).href;
  await page.setContent(`<!doctype html><html lang="en"><title>Test host</title><body><iframe title="demo" src="${src}" width="900" height="700"></iframe></body></html>`);
  const frame = page.frameLocator('iframe');
  const inFrame = { toggle: frame.getByRole('button', { name: /^Image/ }), save: frame.getByRole('button', { name: /^Save image/ }) };
  await inFrame.toggle.click();
  const [framed] = await Promise.all([page.waitForEvent('download'), inFrame.save.click()]);
  expect(framed.suggestedFilename(), 'the name in a frame').toBe(NAME);
  await inFrame.toggle.click();
  await frame.getByRole('button', { name: /^Copy image/ }).click();
  await expect(frame.locator('.notice').filter({ hasText: /could not be copied \(the browser does not let this page write to the clipboard here/ })).toBeVisible();
  await frame.getByRole('slider', { name: /^Angle θ/ }).press('ArrowRight');
  await expect(frame.locator('.demo-summary')).toContainText('46°');
});
