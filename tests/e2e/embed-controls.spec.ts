// The embed's controls= (src/ui/embed-controls.ts) from a course page on another origin than the site's, three
// frames of one page load: controls=none in a 720 × 560 frame (the view drawn, the readouts shown, no control to see,
// focus or find in the accessibility tree, the content within the frame); controls=axis-and-angle in 720 × 760 (those
// two controls alone, the reader's angle followed by the words, the presets that set another parameter hidden,
// Reset values changing only what the reader may change, the host still setting v); and a bad value said at the
// top of the frame and in ready's notices, every control kept. Then every demo's compact page, one after another in
// one page: controls=none within 720 × 560 and its two tallest controls within 720 × 760.
import type { Frame, Page } from '@playwright/test';
import { decodePng, DEMO_IDS, expect, MESSAGE_LOG_SCRIPT, PREFIX, received, subfolderBase, test, waitForLayout } from './fixtures/index.ts';

const FRAMES = [
  { id: 'none', controls: 'none', height: 560 },
  { id: 'two', controls: 'angle,axis', height: 760 },
  { id: 'bad', controls: 'spin', height: 560 },
] as const;

async function openCoursePage(page: Page, site: string, hostBase: string): Promise<void> {
  const host = new URL(hostBase).origin;
  const frames = FRAMES.map(
    (f) => `<iframe id="${f.id}" title="${f.id}" src="${site}/embed.html?demo=rotate-vector&controls=${f.controls}&parentOrigin=${host}" width="720" height="${f.height}"></iframe>`,
  ).join('');
  await page.goto(`${hostBase}licenses.txt`);
  await page.setContent(`<!doctype html><html lang="en"><title>Course</title><script>${MESSAGE_LOG_SCRIPT}</script><body>${frames}</body></html>`, { waitUntil: 'commit' });
}

/** The frame's content height (its document's), which must fit the frame: nothing to scroll to. */
const contentHeight = (frame: Frame): Promise<number> => frame.evaluate(() => document.documentElement.scrollHeight);

/** Whether the view is drawn: the pane's picture has many pixels unlike its background (a blank canvas has none). */
async function drawnShare(frame: Frame): Promise<number> {
  const img = decodePng(await frame.locator('.pane').first().screenshot());
  const [r0, g0, b0] = [img.data[4 * (img.width * 10 + 10)]!, img.data[4 * (img.width * 10 + 10) + 1]!, img.data[4 * (img.width * 10 + 10) + 2]!];
  let unlike = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (Math.abs(img.data[i]! - r0) + Math.abs(img.data[i + 1]! - g0) + Math.abs(img.data[i + 2]! - b0) > 90) unlike += 1;
  }
  return unlike / (img.width * img.height);
}

/** Posts a request to a frame of the course page, to the site's exact origin. */
async function post(page: Page, frameId: string, site: string, message: Record<string, unknown>): Promise<void> {
  await page.evaluate(({ frameId, site, message }) => (document.getElementById(frameId) as HTMLIFrameElement).contentWindow!.postMessage(message, site), { frameId, site, message });
}

test('controls=: none, a list and a bad value, from a course page on another origin', async ({ page, baseURL }) => {
  const site = new URL(baseURL!).origin;
  await openCoursePage(page, site, subfolderBase(baseURL));
  await page.waitForFunction(() => (window as unknown as { __messages: { type?: string }[] }).__messages.filter((m) => m.type === 'quaternion-explainer:ready').length === 3);
  const ready = (await received(page)).filter((m) => m.type === `${PREFIX}ready`);
  const frameOf = (id: string): Frame => page.frame({ url: new RegExp(`controls=${FRAMES.find((f) => f.id === id)!.controls}&`) })!;

  // controls=none: a figure for a lecture.
  const none = frameOf('none');
  await expect(none.locator('.demo-readouts')).toBeVisible();
  await expect(none.locator('.demo-readouts')).toContainText('Rotated vector');
  expect(await none.getByRole('slider').count()).toBe(0);
  expect(await none.locator('.demo-controls').isVisible()).toBe(false);
  await expect(none.getByRole('button', { name: 'Reset values' })).toBeHidden();
  // No control of the demo takes the focus: tabbing through the frame never reaches one.
  const focusable = await none.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.demo input, .demo select, .demo button')].filter((e) => e.closest('.demo-controls, .demo-presets') && e.offsetParent !== null).length,
  );
  expect(focusable).toBe(0);
  expect(await contentHeight(none)).toBeLessThanOrEqual(560);
  const readoutsBottom = await none.locator('.demo-readouts').evaluate((e) => e.getBoundingClientRect().bottom);
  expect(readoutsBottom).toBeLessThanOrEqual(560);
  await expect.poll(() => drawnShare(none), 'the view is drawn').toBeGreaterThan(0.01);
  expect(ready.find((m) => m.frame === 'none')!.notices).toEqual([]);

  // controls=angle,axis: those two, nothing else; the presets all set v, so none is offered.
  const two = frameOf('two');
  const shown = await two.locator('.demo-controls > [data-param]').evaluateAll((els) => els.filter((e) => (e as HTMLElement).offsetParent !== null).map((e) => (e as HTMLElement).dataset.param));
  expect(shown).toEqual(['axis', 'angle']);
  expect(await two.getByRole('slider').count()).toBe(4);
  await expect(two.locator('.demo-presets')).toBeHidden();
  expect(await contentHeight(two)).toBeLessThanOrEqual(760);
  const angle = two.getByRole('textbox', { name: /^Angle θ.* in degrees$/ });
  await angle.fill('30');
  await angle.press('Enter');
  await expect(two.locator('.demo-summary')).toHaveText(/^j rotated 30° about i/);
  // The host page still sets a parameter the reader may not change.
  await post(page, 'two', site, { type: `${PREFIX}set`, id: 'v', params: { v: [0, 0, 1] } });
  await expect.poll(async () => (await received(page)).find((m) => m.id === 'v')?.params?.v).toEqual([0, 0, 1]);
  await expect(two.locator('.demo-summary')).toHaveText(/^k rotated 30° about i/);
  // Reset values resets what the reader may change, not what the host set.
  await two.getByRole('button', { name: 'Reset values' }).click();
  await expect(two.locator('.demo-summary')).toHaveText(/^k rotated 90° about i/);

  // controls=spin: said at the top of the frame and in ready, and ignored (every control stays).
  const bad = frameOf('bad');
  const notices = ready.find((m) => m.frame === 'bad')!.notices!;
  expect(notices).toEqual([expect.stringMatching(/^Ignored controls=“spin” from the link: rotate-vector has no parameter spin .*The reader has every control\.$/)]);
  const top = bad.locator('.demo-notices .notice').first();
  await expect(top).toHaveText(notices[0]!);
  expect(await top.evaluate((e) => e.getBoundingClientRect().bottom)).toBeLessThanOrEqual(560);
  await expect(bad.getByRole('slider').first()).toBeVisible();
  expect(await bad.locator('.demo-controls > [data-param]').count()).toBe(5);
});

/** Opens a demo's compact embed page in `page` and waits for its layout (compact, and whole). */
async function openCompact(page: Page, id: string, controls: string, height: number): Promise<void> {
  await page.setViewportSize({ width: 720, height });
  await page.goto(`embed.html?demo=${id}&controls=${controls}`);
  await page.locator('figure.demo.demo--compact').waitFor({ state: 'attached' });
  await waitForLayout(page);
}

/** How far the page's content reaches down (the embed page's root's bottom: the document is never shorter than the
 * frame) and across (the document's width, more than the frame's if anything sticks out sideways). */
const extent = (page: Page): Promise<{ bottom: number; width: number }> =>
  page.evaluate(() => ({ bottom: Math.ceil(document.getElementById('embed-root')!.getBoundingClientRect().bottom), width: document.documentElement.scrollWidth }));

/**
 * The names of the two tallest controls as the compact layout sets them (the same column width), measured in the
 * controls=none page by showing them for a moment. The tallest pair is the one most likely not to fit: the rest of
 * the page (view, readouts, sentence, actions) is the same whichever two are chosen, but the presets those two allow.
 */
function tallestTwo(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const hidden = [...document.querySelectorAll<HTMLElement>('.demo-controls, .demo-controls > [data-param]')];
    for (const e of hidden) e.classList.remove('demo-part--concealed');
    const heights = [...document.querySelectorAll<HTMLElement>('.demo-controls > [data-param]')].map((e) => ({ name: e.dataset.param!, height: e.offsetHeight }));
    for (const e of hidden) e.classList.add('demo-part--concealed');
    return heights.sort((a, b) => b.height - a.height).slice(0, 2).map((c) => c.name);
  });
}

// What the instructors' page says of every demo (src/article/instructors-guide.html): it fits these frames with no
// control or any two, the tallest two being the case that needs the most room.
test('every demo compact: controls=none within 720 × 560, the two tallest controls within 720 × 760, nothing sideways', async ({ page }) => {
  const over: string[] = [];
  const check = async (what: string, height: number): Promise<void> => {
    const { bottom, width } = await extent(page);
    if (bottom > height || width > 720) over.push(`${what}: ${width} × ${bottom}`);
  };
  for (const id of DEMO_IDS) {
    await openCompact(page, id, 'none', 560);
    await check(`${id} none`, 560);
    const pair = (await tallestTwo(page)).join(',');
    await openCompact(page, id, pair, 760);
    await check(`${id} ${pair}`, 760);
  }
  expect(over, 'compact pages larger than their frames (720 × 560 with no control, 720 × 760 with two)').toEqual([]);
});
