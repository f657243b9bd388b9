// Full screen for the lecture hall (issue 19): the button puts the whole demo (its figure) on the screen, its view
// larger and drawn there (the stage's canvas goes with it), Escape and the button bring it back, drawn in the page
// again; in a frame, the button is there only where the host page allows full screen.
import type { Frame, Locator, Page } from '@playwright/test';
import { Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const KEY = 'rotate-vector/main';
/** rotate-vector's default: j turned 90° about i gives w = k; a point on w's head, inside the cone. */
const W_HEAD = new Vector3(0, 0, 0.91);
/** A pane of the demo after it in the article. */
const BEHIND = 'double-cover/main';

/** How many orange pixels of w's head are drawn where three.js projects it with the pane's camera now. */
async function headHits(page: Page): Promise<number> {
  await settle(page);
  return countOnScreen(page, await projectInTest(page, KEY, W_HEAD), ORANGE, 1, 45);
}

async function drawsOf(page: Page, key: string): Promise<number> {
  return page.evaluate((k) => window.__quaternionExplainer!.stats().drawsByPane[k] ?? 0, key);
}

async function fullscreenId(page: Page | Frame): Promise<string | null> {
  return page.evaluate(() => document.fullscreenElement?.id ?? null);
}

async function expectButton(button: Locator, pressed: boolean): Promise<void> {
  await expect(button).toHaveAttribute('aria-pressed', String(pressed));
  await expect(button).toHaveText(pressed ? 'Leave full screen' : 'Full screen');
}

test.use({ viewport: { width: 1280, height: 800 } });

test('article: Full screen shows the whole demo, its view larger and drawn; Escape and the button leave it', async ({ page }) => {
  await page.goto('index.html#demo-rotate-vector');
  const figure = page.locator('#demo-rotate-vector');
  const pane = figure.locator('[data-pane="main"]');
  const button = figure.locator('.view-tools button[aria-pressed]').filter({ hasText: 'full screen' });
  await waitForPane(page, KEY);
  await expectButton(button, false);
  const before = (await pane.boundingBox())!;

  await button.click();
  await expect.poll(() => fullscreenId(page)).toBe('demo-rotate-vector');
  await expectButton(button, true);
  const full = (await pane.boundingBox())!;
  expect(full.width, 'the pane in full screen is wider than in the page').toBeGreaterThan(before.width * 1.3);
  expect(full.height, 'and taller').toBeGreaterThan(before.height * 1.3);
  // The controls are in full screen too, beside the view.
  await expect(figure.getByRole('slider').first()).toBeInViewport();
  await expect.poll(() => headHits(page), { message: "w's head drawn in the full-screen pane" }).toBeGreaterThanOrEqual(5);

  await page.keyboard.press('Escape');
  await expect.poll(() => fullscreenId(page)).toBeNull();
  await expectButton(button, false);
  await expect.poll(async () => Math.round((await pane.boundingBox())!.width)).toBe(Math.round(before.width));
  await expect.poll(() => headHits(page), { message: "w's head drawn in the page again" }).toBeGreaterThanOrEqual(5);

  // The page behind stays laid out: a demo scrolled into its viewport there is not drawn over the screen's.
  await button.click();
  await expect.poll(() => fullscreenId(page)).toBe('demo-rotate-vector');
  await page.locator('#demo-double-cover').evaluate((el) => el.scrollIntoView());
  await waitForPane(page, BEHIND);
  expect(await drawsOf(page, BEHIND), 'draws of a pane behind the full-screen demo').toBe(0);
  await expect.poll(() => headHits(page), { message: "w's head drawn in full screen, the page behind scrolled" }).toBeGreaterThanOrEqual(5);
  await button.click();
  await expect.poll(() => fullscreenId(page)).toBeNull();
  await expectButton(button, false);
  await expect.poll(() => drawsOf(page, BEHIND), { message: 'the pane behind drawn once the page is shown again' }).toBeGreaterThan(0);
});

test('embed: the button only where the host page allows full screen (allowfullscreen)', async ({ page, baseURL }) => {
  // The host page is of another origin than its frames, as a course page is (here about:blank): a frame of the
  // page's own origin may go full screen without allowfullscreen.
  const src = `${baseURL}embed.html?demo=rotate-vector`;
  await page.setContent(
    `<!doctype html><html lang="en"><title>Test host</title><body><iframe name="plain" title="demo" src="${src}" width="900" height="700"></iframe><iframe name="allowed" title="demo" src="${src}" width="900" height="700" allowfullscreen></iframe></body></html>`,
  );
  const frames = { plain: page.frameLocator('[name="plain"]'), allowed: page.frameLocator('[name="allowed"]') };
  for (const frame of Object.values(frames)) await expect(frame.getByRole('button', { name: 'Reset view' })).toBeVisible();
  await expect(frames.plain.getByRole('button', { name: /full screen/i })).toHaveCount(0);

  const button = frames.allowed.getByRole('button', { name: 'Full screen' });
  await expect(button).toBeVisible();
  await button.click();
  const allowed = page.frame('allowed')!;
  await expect.poll(() => fullscreenId(allowed)).toBe('demo-rotate-vector');
  await frames.allowed.getByRole('button', { name: 'Leave full screen' }).click();
  await expect.poll(() => fullscreenId(allowed)).toBeNull();
});
