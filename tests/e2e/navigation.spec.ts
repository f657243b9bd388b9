// Getting around the long article: the table of contents (beside the text on a wide screen, folded at the top on a
// phone, marking the section the reader is in, usable with the keyboard, axe-clean), and links into the page that land
// where they point: `index.html#demo-<id>` (the embeds' "Open in the full article") leaves its figure at the top once
// the demos around it have mounted. WebKit has no scroll anchoring, so a demo mounting above the target pushes it
// down there; Chromium stands in for it here with `overflow-anchor: none` on every element, from before the first
// layout.
import type { Page } from '@playwright/test';
import { axe, DEMO_IDS, expect, test } from './fixtures/index.ts';

/** As in WebKit: no element anchors the scroll. Injected when the document element exists, before anything is laid out. */
function withoutScrollAnchoring(): void {
  const style = document.createElement('style');
  style.textContent = '* { overflow-anchor: none !important; }';
  new MutationObserver((_, observer) => {
    if (!document.documentElement) return;
    document.documentElement.append(style);
    observer.disconnect();
  }).observe(document, { childList: true });
}

/**
 * The top of a figure once the page has settled: the figure mounted, no demo still mounting, and its top the same
 * (to a pixel) for 0.6 s on end (at most 15 s). (Without a fix, the demos above push the figure down as they mount,
 * before the figure itself has: 1,200 to 10,000 px here, and it stays there.)
 */
async function settledTop(page: Page, id: string): Promise<number> {
  const figure = page.locator(`#demo-${id}`);
  await expect(figure).toHaveClass(/demo--mounted/, { timeout: 20_000 });
  const deadline = Date.now() + 15_000;
  let last = Number.NaN;
  let still = 0;
  while (Date.now() < deadline && still < 3) {
    await page.waitForTimeout(200);
    const { top, busy } = await figure.evaluate((f) => ({
      top: f.getBoundingClientRect().top,
      busy: document.querySelector('figure.demo[aria-busy]') !== null,
    }));
    still = !busy && Math.abs(top - last) < 1 ? still + 1 : 0;
    last = top;
  }
  return last;
}

/** axe on the table of contents alone (the whole article is checked in budgets.spec.ts). */
const axeOnContents = (page: Page, what: string): Promise<void> => axe(page, `the contents, ${what}`, { include: ['nav.toc'] });

/** The page scrolls sideways by this much (0: it does not). */
const sideways = (page: Page): Promise<number> => page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);

/** The entry marked as the reader's place, as its link's words. */
const current = (page: Page): Promise<string[]> => page.locator('nav.toc a[aria-current="location"]').allTextContents();

/**
 * The demos whose links are opened afresh (a blank page between: a change of the hash alone is no new load), at each
 * size: four, from §2 to §7, of the six that WebKit left 1,170–1,844 px off at 1280 × 900 (the measure; the
 * other two, double-cover and interpolation, sit between them), and at 360 × 780 three far down the page, with most
 * demos above them to mount (errata, which the old build left 2,896 px off, among them). Every demo would take a
 * minute a size; these are the cases that failed.
 */
const LANDINGS = [
  { width: 1280, height: 900, ids: ['hamilton-product', 'errata', 'composition', 'hypersphere'] },
  { width: 360, height: 780, ids: ['errata', 'interpolation', 'hypersphere'] },
] as const;

async function landEach(page: Page, ids: readonly string[]): Promise<string[]> {
  const missed: string[] = [];
  for (const id of ids) {
    await page.goto('about:blank');
    await page.goto(`index.html#demo-${id}`);
    const top = await settledTop(page, id);
    if (Math.abs(top) > 50) missed.push(`${id}: ${Math.round(top)} px`);
  }
  return missed;
}

test.describe('index.html#demo-<id> lands its demo within 50 px of the top, without scroll anchoring (as in WebKit)', () => {
  test.beforeEach(async ({ page }) => page.addInitScript(withoutScrollAnchoring));
  for (const { width, height, ids } of LANDINGS) {
    test(`${ids.length} demos far down the page, each opened afresh at ${width} × ${height}`, async ({ page }) => {
      test.setTimeout(240_000);
      expect(ids.every((id) => DEMO_IDS.includes(id))).toBe(true);
      await page.setViewportSize({ width, height });
      expect(await landEach(page, ids), 'figures away from the top once the page settled').toEqual([]);
    });
  }
});

test.describe('the table of contents', () => {
  test('at 1280 × 800: open beside the text, never over it; follows the reader; the keyboard jumps with it; axe-clean', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.goto('index.html');
    const nav = page.locator('nav.toc');
    await expect(nav.locator('details')).toHaveAttribute('open', '');
    // One entry a section, in the words of its heading (generated from them at build time).
    const headings = await page.locator('main > section > h2').evaluateAll((hs) => hs.map((h) => h.textContent.replace(/\s+/g, ' ').trim()));
    const entries = await nav.locator('.toc-list > li > a').evaluateAll((as) => as.map((a) => a.textContent.replace(/\s+/g, ' ').trim()));
    expect(entries).toEqual(headings);
    expect(entries.length).toBeGreaterThan(8);
    // Beside the text: left of every section's box (and so of its demos), the header's lines starting where the text's do.
    const boxes = await page.evaluate(() => ({
      nav: document.querySelector('nav.toc')!.getBoundingClientRect().right,
      sections: Math.min(...[...document.querySelectorAll('main > section')].map((s) => s.getBoundingClientRect().left)),
      header: document.querySelector('.site-header h1')!.getBoundingClientRect().left,
      text: document.querySelector('#about > p')!.getBoundingClientRect().left,
    }));
    expect(boxes.nav).toBeLessThanOrEqual(boxes.sections);
    expect(Math.abs(boxes.header - boxes.text)).toBeLessThan(1);

    // The keyboard: Tab from the top reaches the contents' first entry; Enter on §4's jumps there.
    await page.locator('body').focus();
    let reached = false;
    for (let i = 0; i < 5 && !reached; i++) {
      await page.keyboard.press('Tab');
      reached = await nav.locator('.toc-list a').first().evaluate((a) => a === document.activeElement);
    }
    expect(reached, 'the contents within the first Tab stops').toBe(true);
    await nav.getByRole('link', { name: /§4/ }).focus();
    await page.keyboard.press('Enter');
    await expect(page).toHaveURL(/#s4$/);
    // At the top, to the pixel the page holds a jump's target to (src/pages/article.ts).
    await expect.poll(() => page.locator('#s4').evaluate((s) => Math.abs(Math.round(s.getBoundingClientRect().top)))).toBeLessThanOrEqual(1);
    // Marked: §4's entry, or the subsection of §4 the reading line is in.
    await expect(nav.locator('li.toc-here > a')).toHaveText(/Turning a vector/);
    await expect(nav.locator('li.toc-here a[aria-current="location"]')).toHaveCount(1);
    // Sticky: still on screen here, and §4's subsections listed under its entry.
    const navBox = await nav.boundingBox();
    expect(navBox!.y).toBeGreaterThanOrEqual(0);
    await expect(nav.getByRole('link', { name: 'Why the half angle?' })).toBeVisible();
    await expect(nav.getByRole('link', { name: 'Notation' })).toBeHidden();
    // Reading on: a subsection's heading past the reading line marks its entry; further down, the next section's. (Once
    // the demos and questions near §4 are in: one still mounting above the heading would push it down, under load,
    // after the scroll.)
    await page.waitForFunction(() => !document.querySelector('figure.demo[aria-busy], section.questions[data-mount-started][aria-busy]'));
    await page.locator('#s4-why-the-half-angle').evaluate((h) => window.scrollBy(0, h.getBoundingClientRect().top - 100));
    await expect.poll(() => current(page)).toEqual(['Why the half angle?']);
    await page.locator('#s5').evaluate((s) => window.scrollBy(0, s.getBoundingClientRect().top - 250));
    await expect.poll(() => current(page)).toEqual([expect.stringContaining('The general formula')]);
    await axeOnContents(page, 'wide, following the reader');
  });

});

test.describe('the table of contents on a phone', () => {
  test.use({ viewport: { width: 360, height: 780 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 });

  test('folded at the top, opens with a tap, an entry jumps and folds it again; no sideways scroll at 360 and 320 px; axe-clean', async ({ page }) => {
    await page.goto('index.html');
    const nav = page.locator('nav.toc');
    const details = nav.locator('details');
    await expect(details).not.toHaveAttribute('open');
    // Above the article's first section, as tall as a finger needs.
    const summary = await nav.locator('summary').boundingBox();
    expect(summary!.height).toBeGreaterThanOrEqual(44);
    expect(summary!.y + summary!.height).toBeLessThanOrEqual((await page.locator('#about').boundingBox())!.y);
    await nav.locator('summary').tap();
    await expect(details).toHaveAttribute('open', '');
    await expect(nav.getByRole('link', { name: /§5/ })).toBeVisible();
    expect(await sideways(page)).toBeLessThanOrEqual(0);
    await axeOnContents(page, 'on a phone, open');
    await page.setViewportSize({ width: 320, height: 700 });
    expect(await sideways(page)).toBeLessThanOrEqual(0);
    await page.setViewportSize({ width: 360, height: 780 });
    await nav.getByRole('link', { name: /§5/ }).tap();
    await expect(page).toHaveURL(/#s5$/);
    await expect(details).not.toHaveAttribute('open');
    // At the top, to the pixel the page holds a jump's target to (src/pages/article.ts).
    await expect.poll(() => page.locator('#s5').evaluate((s) => Math.abs(Math.round(s.getBoundingClientRect().top)))).toBeLessThanOrEqual(1);
  });
});
