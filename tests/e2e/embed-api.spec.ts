// The host-page API as an instructor meets it, from a course page on another origin than the site's: requests sent
// before the demo is ready are answered after its ready, in order; every malformed request with an id gets an error;
// a list of origins in parentOrigin is accepted; the address's ignored values and a wrong parentOrigin are said at
// the top of a 720 × 560 frame, in ready's notices, and (parentOrigin) in a console warning. One page load.
import type { Frame, Page } from '@playwright/test';
import { expect, MESSAGE_LOG_SCRIPT, PREFIX, received, subfolderBase, test } from './fixtures/index.ts';

/** The frames of the course page: their address (after the site's embed.html) and what each shows. */
const FRAMES = {
  // parentOrigin a list, the course page's origin second; two values of the address ignored.
  driven: (host: string) => `demo=rotate-vector&parentOrigin=https://other.example,${host}&angle=abc&angel=3`,
  malformed: () => 'demo=rotate-vector&parentOrigin=abc',
  elsewhere: () => 'demo=rotate-vector&parentOrigin=https://other.example',
};

/**
 * A course page of the test's own on the sub-folder server's origin: a real page of that server (so that Chromium
 * treats it as a local page, which may frame another local one) whose content is then replaced.
 */
async function openCoursePage(page: Page, site: string, hostBase: string): Promise<void> {
  const host = new URL(hostBase).origin;
  const frames = Object.entries(FRAMES)
    .map(([id, src]) => `<iframe id="${id}" title="${id}" src="${site}/embed.html?${src(host)}" width="720" height="560"></iframe>`)
    .join('');
  await page.goto(`${hostBase}licenses.txt`);
  await page.setContent(`<!doctype html><html lang="en"><title>Course</title><script>${MESSAGE_LOG_SCRIPT}</script><body>${frames}</body></html>`, { waitUntil: 'commit' });
}

/** The top of a frame's first screen holds its notices: each is visible without scrolling the frame. */
async function noticesOnFirstScreen(frame: Frame): Promise<string[]> {
  const notices = frame.locator('.demo-notices .notice');
  await expect(notices.first()).toBeVisible();
  const boxes = await notices.evaluateAll((els) => els.map((e) => ({ bottom: e.getBoundingClientRect().bottom, text: e.textContent ?? '' })));
  for (const b of boxes) expect(b.bottom, b.text).toBeLessThanOrEqual(560);
  return boxes.map((b) => b.text);
}

test('the API from a course page on another origin: requests before ready, errors for malformed ones, parentOrigin said', async ({ page, baseURL, consoleWatch }) => {
  const site = new URL(baseURL!).origin;
  const hostBase = subfolderBase(baseURL);
  const host = new URL(hostBase).origin;
  // The two frames whose parentOrigin is wrong say so in the console.
  consoleWatch.allow(/quaternion-explainer: parentOrigin “abc” is not an origin/);
  consoleWatch.allow(/quaternion-explainer: So no page may drive this demo/);
  consoleWatch.allow(new RegExp(`quaternion-explainer: This frame is in a page from ${host}, which parentOrigin \\(https://other.example\\) does not name`));

  // The demos' code is held back until the course page has sent its requests: they reach the frames before ready.
  let release!: () => void;
  const held = new Promise<void>((r) => (release = r));
  let asked!: () => void;
  const modelAsked = new Promise<void>((r) => (asked = r));
  await page.route(/\/assets\/demos-[^/]*\.js$/, async (route) => {
    // The driven frame's own request: its page is listening once it asks for its demo (the other frames may ask first).
    if (route.request().frame().url().includes('angel=3')) asked();
    await held;
    await route.continue();
  });
  await openCoursePage(page, site, hostBase);
  await modelAsked;
  await page.evaluate((site) => {
    const frame = (document.getElementById('driven') as HTMLIFrameElement).contentWindow!;
    const send = (m: unknown): void => frame.postMessage(m, site);
    const T = 'quaternion-explainer:';
    send({ type: `${T}set`, id: 1, params: { axis: [0, 0, 1], angle: 45, v: [1, 0, 0] } });
    send({ type: `${T}get`, id: 'two' });
    send({ type: `${T}set`, id: 3 });
    send({ type: `${T}set`, id: 4, params: 'angle=10' });
    send({ type: `${T}spin`, id: 5 });
    send({ type: `${T}set`, id: 6, params: { angle: 9999 } });
    send({ type: `${T}get`, id: { n: 7 } });
    send({ type: `${T}get`, id: Number.NaN });
    send({ type: `${T}get`, id: 9 });
  }, site);
  expect(await received(page)).toEqual([]);
  release();
  await page.waitForFunction(() => (window as unknown as { __messages: { id?: unknown }[] }).__messages.some((m) => m.id === 9));

  const driven = (await received(page)).filter((m) => m.frame === 'driven' && m.type !== `${PREFIX}resize`);
  // ready first, then every request answered in the order sent; the two bad ids answered without one.
  expect(driven.map((m) => [m.type.slice(PREFIX.length), m.id ?? null])).toEqual([
    ['ready', null],
    ['state', 1],
    ['state', 'two'],
    ['error', 3],
    ['error', 4],
    ['error', 5],
    ['error', 6],
    ['error', null],
    ['error', null],
    ['state', 9],
  ]);
  const [ready, , get, noParams, badParams, unknownVerb, badValue, objectId, nanId] = driven;
  expect(get!.params).toMatchObject({ axis: [0, 0, 1], angle: 45, v: [1, 0, 0] });
  expect(noParams!.message).toMatch(/^set needs params/);
  expect(badParams!.message).toMatch(/not a string/);
  expect(unknownVerb!.message).toMatch(/“spin” is not a request of this API/);
  expect(badValue!.errors).toHaveProperty('angle');
  expect(objectId!.message).toMatch(/^id must be a string or a finite number, not an object/);
  expect(nanId!.message).toMatch(/not the number NaN/);

  // The address's ignored values: in ready, and at the top of the frame.
  expect(ready!.notices).toEqual([expect.stringMatching(/^Ignored angle=“abc” from the link/), expect.stringMatching(/^Ignored angel=“3” from the link: rotate-vector has no parameter angel/)]);
  const drivenFrame = page.frame({ url: /parentOrigin=https:\/\/other\.example,/ })!;
  expect(await noticesOnFirstScreen(drivenFrame)).toEqual(ready!.notices);
  await expect(drivenFrame.locator('.demo-summary')).toHaveText('i rotated 45° about k gives (0.707, 0.707, 0).');

  // A malformed parentOrigin, and one that is not this page's: each said at the top, and in the console.
  const malformed = page.frame({ url: /parentOrigin=abc/ })!;
  expect((await noticesOnFirstScreen(malformed)).join(' ')).toMatch(/parentOrigin “abc” is not an origin.*So no page may drive this demo/);
  const elsewhere = page.frame({ url: /parentOrigin=https:\/\/other\.example$/ })!;
  expect((await noticesOnFirstScreen(elsewhere)).join(' ')).toContain(`This frame is in a page from ${host}, which parentOrigin (https://other.example) does not name`);
  await expect.poll(() => consoleWatch.messages.filter((m) => m.startsWith('warning: quaternion-explainer:')).length).toBe(3);
  // Neither frame posts to a page that may not hear it.
  expect((await received(page)).filter((m) => m.frame !== 'driven')).toEqual([]);
});
