// The Embed dialog's code as an instructor pastes it, into a course page on another origin than the site's whose
// Content-Security-Policy says style-src 'self' (a strict LMS): no violation; both frames within the page's 480 px
// column; every parameter in each frame's address; the clipboard allowed to the frame (its Copy link works); and the
// auto-height code, pasted twice for two frames, sets each frame's height to what the frame reports, again after
// the content grows (the reader turns on projector mode). One article load and one course page load.
import type { Frame, Page } from '@playwright/test';
import { expect, subfolderBase, test } from './fixtures/index.ts';

const PREFIX = 'quaternion-explainer:';

interface Received {
  frame: string;
  type: string;
  height?: number;
  demo?: string;
  version?: number;
  params?: Record<string, unknown>;
}

/** The code the dialog gives for a size and a height, its radios chosen by their labels. */
async function codeFor(page: Page, size: RegExp, height: RegExp): Promise<string> {
  const dialog = page.getByRole('dialog');
  await dialog.getByRole('radio', { name: size }).check();
  await dialog.getByRole('radio', { name: height }).check();
  return dialog.getByRole('textbox', { name: 'Code' }).inputValue();
}

/**
 * The course page, on the sub-folder server's origin: the two codes pasted one after the other into a page with its
 * own style sheet, served with the policy style-src 'self'. (A routed page has no address Chromium knows: it may
 * frame the site, a page of this machine, only with the local-network-access permission the test grants.)
 */
async function openCoursePage(page: Page, hostBase: string, codes: string[]): Promise<void> {
  await page.route(`${hostBase}__course.css`, (route) =>
    // The dialog's advice for a fixed width, as an instructor would add it to the page's style sheet.
    route.fulfill({ contentType: 'text/css', body: 'main { max-width: 480px; } iframe { max-width: 100%; }' }),
  );
  const script = `window.__violations = [];
    window.__messages = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(e.violatedDirective + ' ' + e.blockedURI));
    window.addEventListener('message', (e) => {
      const frames = [...document.querySelectorAll('iframe')];
      window.__messages.push({ frame: String(frames.findIndex((f) => f.contentWindow === e.source)), ...e.data });
    });`;
  await page.route(`${hostBase}__course.html`, (route) =>
    route.fulfill({
      contentType: 'text/html',
      headers: { 'Content-Security-Policy': "style-src 'self'" },
      body:
        `<!doctype html><html lang="en"><head><title>Course</title><link rel="stylesheet" href="__course.css"><script>${script}</script></head>` +
        `<body><main>${codes.join('\n<p>Between the demos.</p>\n')}</main></body></html>`,
    }),
  );
  await page.goto(`${hostBase}__course.html`);
}

const received = (page: Page): Promise<Received[]> =>
  page.evaluate((p) => (window as unknown as { __messages: Received[] }).__messages.filter((m) => typeof m.type === 'string' && m.type.startsWith(p)), PREFIX);

/** The last height frame `n` reported (0 before it has reported one). */
async function lastHeight(page: Page, n: number): Promise<number> {
  const sizes = (await received(page)).filter((m) => m.frame === String(n) && m.type === `${PREFIX}resize`);
  return sizes.at(-1)?.height ?? 0;
}

/** Frame `n` settles at its content's height: the last height it reported, and its height attribute. */
async function expectSized(page: Page, n: number, frame: Frame): Promise<number> {
  const iframe = page.locator('iframe').nth(n);
  const sizes = async (): Promise<[number, number, string | null]> => [await contentHeight(frame), await lastHeight(page, n), await iframe.getAttribute('height')];
  await expect
    .poll(async () => {
      const [content, reported, attribute] = await sizes();
      return content > 0 && content === reported && attribute === String(content);
    })
    .toBeTruthy();
  return lastHeight(page, n);
}

/** The frame's content, measured inside it: the height of its root, rounded up. */
const contentHeight = (frame: Frame): Promise<number> => frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));

test('the embed code on a strict course page: no inline style, within a 480 px column, every parameter, the clipboard allowed, and a height that follows the content', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write', 'local-network-access']);
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('index.html#demo-rotate-vector');
  const figure = page.locator('#demo-rotate-vector');
  await figure.getByRole('slider', { name: 'Angle θ' }).fill('135');
  await figure.getByRole('button', { name: 'Embed' }).click();
  const responsive = await codeFor(page, /Full width/, /Automatic/);
  const fixed = await codeFor(page, /Medium/, /Automatic/);
  for (const code of [responsive, fixed]) {
    expect(code).not.toMatch(/\sstyle=/);
    expect(code).toMatch(/<iframe [^>]*\sallow="clipboard-write"[^>]*\sallowfullscreen><\/iframe>\n<script>/);
  }
  expect(responsive).toMatch(/ width="100%" height="\d+"/);
  expect(fixed).toMatch(/ width="720" height="760"/);

  const hostBase = subfolderBase(baseURL);
  await page.setViewportSize({ width: 480, height: 800 });
  await openCoursePage(page, hostBase, [responsive, fixed]);
  const iframes = page.locator('iframe');
  await expect(iframes).toHaveCount(2);
  const frameOf = async (n: number): Promise<Frame> => (await (await iframes.nth(n).elementHandle()).contentFrame())!;
  const frames = [await frameOf(0), await frameOf(1)] as const;

  // Both frames load, and their readiness names every parameter of the demo: each is in the frame's address.
  await expect.poll(async () => (await received(page)).filter((m) => m.type === `${PREFIX}ready`).length).toBe(2);
  const ready = (await received(page)).find((m) => m.type === `${PREFIX}ready`)!;
  const names = Object.keys(ready.params!);
  expect(names.length).toBeGreaterThan(2);
  for (let n = 0; n < 2; n++) {
    const src = new URL((await iframes.nth(n).getAttribute('src'))!);
    expect([...src.searchParams.keys()].sort(), `frame ${n}`).toEqual(['demo', ...names].sort());
    expect(src.searchParams.get('angle')).toBe('135');
  }

  // Within the column: neither frame is wider than the page's main column, and nothing scrolls sideways.
  const widths = await page.evaluate(() => ({
    column: document.querySelector('main')!.clientWidth,
    page: document.documentElement.scrollWidth,
    view: innerWidth,
    frames: [...document.querySelectorAll('iframe')].map((f) => f.getBoundingClientRect().width),
  }));
  expect(widths.column).toBeLessThanOrEqual(480);
  for (const w of widths.frames) expect(w).toBeLessThanOrEqual(widths.column);
  expect(widths.frames[0]).toBe(widths.column);
  expect(widths.page).toBeLessThanOrEqual(widths.view);

  // Each frame's height attribute is the height its content reports, which is its content's height: no scroll bar.
  // The second frame is out of sight, where Chromium does not render a frame of another site: it reports the height
  // it has when it is ready (the frame takes it), and the rest once the reader scrolls to it.
  await expect.poll(async () => (await received(page)).find((m) => m.type === `${PREFIX}resize`)).toMatchObject({ version: 1, demo: 'rotate-vector' });
  await expect.poll(() => lastHeight(page, 1)).toBeGreaterThan(760);
  await expect(iframes.nth(1)).toHaveAttribute('height', String(await lastHeight(page, 1)));
  await iframes.nth(1).scrollIntoViewIfNeeded();
  await expectSized(page, 1, frames[1]);
  await iframes.nth(0).scrollIntoViewIfNeeded();
  const before = await expectSized(page, 0, frames[0]);

  // The content grows (projector mode: larger type): a new height is reported, and the frame takes it.
  await frames[0].getByRole('checkbox', { name: /Projector/ }).check();
  await expect.poll(() => lastHeight(page, 0)).toBeGreaterThan(before);
  await expectSized(page, 0, frames[0]);
  // The other frame kept its own.
  await expect(iframes.nth(1)).toHaveAttribute('height', String(await lastHeight(page, 1)));

  // The frame may write to the clipboard: its Copy link copies (without allow, Chromium refuses it in a frame of another site).
  const copyLink = frames[1].getByRole('button', { name: 'Copy link to this view' });
  await copyLink.click();
  await expect(frames[1].locator('.demo-actions .copy-status')).toHaveText('Link copied.');

  expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
});
