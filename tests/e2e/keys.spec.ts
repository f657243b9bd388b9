// The list of keys (src/ui/keys-dialog.ts, issue 19 point 4): "?" and the Keys buttons open it as a modal dialog
// named by its heading, the focus goes inside and stays there, Escape and Close shut it and the focus goes back; a
// "?" typed into a field is only typed. One page load for the article, one for an embed, where the list's numbers are
// checked against what the keys do (a view's 7.5° and 22.5°, Home; a slider's Page Up).
import type { Locator, Page } from '@playwright/test';
import { axe, expect, settle, test, waitForPane } from './fixtures/index.ts';

const keysDialog = (page: Page): Locator => page.getByRole('dialog', { name: 'Keys' });

/** Whether the focused element is inside the open dialog. */
const focusInside = (page: Page): Promise<boolean> => page.evaluate(() => !!document.activeElement?.closest('dialog[open]'));

/** Presses "?" with `opener` focused: the list opens with the focus inside, Tab keeps it there, Escape closes it and
 * the focus goes back to `opener`. */
async function openAndEscape(page: Page, opener: Locator): Promise<void> {
  await opener.focus();
  await page.keyboard.press('?');
  await expect(keysDialog(page)).toBeVisible();
  expect(await focusInside(page), 'focus inside the list').toBe(true);
  for (const key of ['Tab', 'Tab', 'Shift+Tab']) {
    await page.keyboard.press(key);
    expect(await focusInside(page), `focus inside the list after ${key}`).toBe(true);
  }
  await page.keyboard.press('Escape');
  await expect(page.locator('dialog')).toHaveCount(0);
  await expect(opener).toBeFocused();
}

test('the article: "?" opens the list of keys, Escape closes it; so does the intro\'s Keys button', async ({ page }) => {
  // The listener is the entry script's (a module, run before DOMContentLoaded): no need to wait for the demos' load.
  await page.goto('index.html', { waitUntil: 'domcontentloaded' });
  await openAndEscape(page, page.locator('nav.toc a').first());

  const intro = page.locator('#about').getByRole('button', { name: 'Keys' });
  await expect(intro).toHaveAttribute('aria-haspopup', 'dialog');
  await intro.click();
  const dialog = keysDialog(page);
  await expect(dialog.getByRole('heading', { name: 'Keys' })).toBeVisible();
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toBeHidden();
  await expect(intro).toBeFocused();
});

test('an embed: "?" and the Keys button open the list (axe finds nothing), a "?" typed in a field does not, and the view and slider keys do what it says', async ({ page }) => {
  await page.goto('embed.html?demo=rotate-vector');
  await waitForPane(page, 'rotate-vector/main');
  const view = page.locator('[data-pane="main"]');
  await openAndEscape(page, view);

  // Typed into the angle's field, "?" is a character of the entry, not a command.
  const field = page.getByRole('textbox', { name: /^Angle θ.* in degrees$/ });
  await field.focus();
  await page.keyboard.press('End');
  await page.keyboard.press('?');
  await settle(page);
  await expect(field).toHaveValue('90?');
  await expect(page.locator('dialog')).toHaveCount(0);
  await field.fill('90');

  const button = page.locator('.demo-actions').getByRole('button', { name: 'Keys' });
  await expect(button).toHaveAttribute('aria-haspopup', 'dialog');
  await button.click();
  await expect(keysDialog(page)).toBeVisible();
  expect(await focusInside(page)).toBe(true);
  await axe(page, 'the embed with the list of keys open');
  await keysDialog(page).getByRole('button', { name: 'Close' }).click();
  await expect(page.locator('dialog')).toHaveCount(0);
  await expect(button).toBeFocused();

  // What the list says of a view: an arrow turns it 7.5° about its up axis (z here), 22.5° with Shift; Home brings it back.
  const position = (): Promise<number[]> => page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
  const degrees = (a: number[], b: number[]): number => Math.abs((((Math.atan2(b[1]!, b[0]!) - Math.atan2(a[1]!, a[0]!)) * 180) / Math.PI + 540) % 360 - 180);
  await view.focus();
  const home = await position();
  await page.keyboard.press('ArrowRight');
  const once = await position();
  expect(degrees(home, once)).toBeCloseTo(7.5, 6);
  await page.keyboard.press('Shift+ArrowRight');
  expect(degrees(once, await position())).toBeCloseTo(22.5, 6);
  await page.keyboard.press('Home');
  expect(await position()).toEqual(home);
  // And of a slider: Page Up moves it a tenth of its range (−360° … 360°), End to its largest value.
  const slider = page.getByRole('slider', { name: /^Angle θ/ });
  await slider.focus();
  await page.keyboard.press('PageUp');
  await expect(field).toHaveValue('162');
  await page.keyboard.press('End');
  await expect(field).toHaveValue('360');
});
