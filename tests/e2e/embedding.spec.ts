// For course pages and offline use: the embed dialog's snippet, the host-page API, the single file
// from disk, and a sub-folder. Every page under a strict Content-Security-Policy, with no request to
// other hosts: budgets.spec.ts (the article) and a11y.spec.ts (every other page).
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Frame, Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, DEMO_IDS, DIST, expect, hexToRgb, projectInTest, settle, SINGLE_FILE, subfolderBase, test, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const PREFIX = 'quaternion-explainer:';

interface Message {
  type: string;
  demo?: string;
  id?: number;
  params?: Record<string, unknown>;
  outputs?: Record<string, number[]>;
  errors?: Record<string, string>;
}

/**
 * A host page of the test's own, served from the site's origin (routed, so nothing extra ships),
 * holding one frame and recording every message the frame sends.
 */
async function openHost(page: Page, frameSrc: string, waitForReady = true): Promise<Frame> {
  await page.route('**/__test-host.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html lang="en"><title>Test host</title><body><iframe id="frame-rotate" title="demo" src="${frameSrc}" width="900" height="760"></iframe></body></html>`,
    }),
  );
  await page.addInitScript(() => {
    const w = window as unknown as { __messages: unknown[] };
    w.__messages = [];
    window.addEventListener('message', (e) => w.__messages.push(e.data));
  });
  await page.goto('__test-host.html');
  const frame = page.frame({ url: /embed\.html\?demo=rotate-vector/ })!;
  if (waitForReady) {
    await page.waitForFunction(() => (window as unknown as { __messages: { type: string }[] }).__messages.some((m) => m?.type === 'quaternion-explainer:ready'));
  } else {
    await frame.waitForSelector('.demo--mounted');
  }
  return frame;
}

async function messages(page: Page): Promise<Message[]> {
  return page.evaluate(() => (window as unknown as { __messages: Message[] }).__messages.filter((m) => typeof m?.type === 'string'));
}

async function post(page: Page, message: unknown): Promise<void> {
  await page.evaluate((m) => (document.getElementById('frame-rotate') as HTMLIFrameElement).contentWindow!.postMessage(m, '*'), message);
}

async function reply(page: Page, id: number): Promise<Message> {
  await page.waitForFunction((i) => (window as unknown as { __messages: { id?: number }[] }).__messages.some((m) => m?.id === i), id);
  return (await messages(page)).find((m) => m.id === id)!;
}

test.describe('the host-page API', () => {
  test('ready, set then get, state on a slider drag, error on bad values', async ({ page }) => {
    const frame = await openHost(page, 'embed.html?demo=rotate-vector');
    const ready = (await messages(page)).find((m) => m.type === `${PREFIX}ready`)!;
    expect(ready.params).toMatchObject({ axis: [1, 0, 0], angle: 90, v: [0, 1, 0], operator: 'qvq*' });
    expect(ready.outputs!.q).toHaveLength(4);

    await post(page, { type: `${PREFIX}set`, id: 1, params: { axis: [0, 0, 1], angle: 45, v: [1, 0, 0] } });
    const set = await reply(page, 1);
    expect(set.type).toBe(`${PREFIX}state`);
    const w = new Vector3(1, 0, 0).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 4));
    set.outputs!.w!.forEach((x, i) => expect(x).toBeCloseTo(w.getComponent(i), 12));
    const q = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 4);
    expect(set.outputs!.q![0]).toBeCloseTo(q.w, 12);
    expect(set.outputs!.q![3]).toBeCloseTo(q.z, 12);
    await expect(frame.locator('.demo-summary')).toHaveText('i rotated 45° about k gives (0.707, 0.707, 0).');

    await post(page, { type: `${PREFIX}get`, id: 2 });
    expect((await reply(page, 2)).params).toMatchObject({ axis: [0, 0, 1], angle: 45, v: [1, 0, 0] });

    // The reader drags the slider: a state message goes out.
    const before = (await messages(page)).length;
    await frame.getByRole('slider', { name: 'Angle θ' }).fill('60');
    await page.waitForFunction((n) => (window as unknown as { __messages: unknown[] }).__messages.length > n, before);
    const state = (await messages(page)).slice(before).find((m) => m.type === `${PREFIX}state`)!;
    expect(state.params!.angle).toBe(60);

    // Invalid values: an error naming each, and nothing changes.
    await post(page, { type: `${PREFIX}set`, id: 3, params: { angle: 'ninety', axis: [0, 0, 0], v: [1, 2, 3] } });
    const error = await reply(page, 3);
    expect(error.type).toBe(`${PREFIX}error`);
    expect(Object.keys(error.errors!).sort()).toEqual(['angle', 'axis', 'v']);
    expect(error.errors!.axis).toMatch(/zero/);
    await post(page, { type: `${PREFIX}get`, id: 4 });
    expect((await reply(page, 4)).params).toMatchObject({ axis: [0, 0, 1], angle: 60, v: [1, 0, 0] });
  });

  test('malformed messages change nothing and run no markup: each is refused or ignored, and the demo still answers', async ({ page }) => {
    const frame = await openHost(page, 'embed.html?demo=rotate-vector');
    const junk = [
      'quaternion-explainer:get',
      null,
      42,
      [],
      { type: 5 },
      { type: `${PREFIX}explode` },
      { type: `${PREFIX}set`, params: 'angle=10' },
      { type: `${PREFIX}set`, params: [1, 2] },
      { type: `${PREFIX}set`, params: null },
      { type: `${PREFIX}set`, id: 8, params: { angle: '<img src=x onerror=alert(1)>' } },
    ];
    for (const m of junk) await post(page, m);
    // A deeply nested object, built in the page (too deep to pass in from the test).
    await page.evaluate((prefix) => {
      let deep: Record<string, unknown> = { x: 1 };
      for (let i = 0; i < 400; i++) deep = { deep };
      const frame = document.getElementById('frame-rotate') as HTMLIFrameElement;
      frame.contentWindow!.postMessage({ type: `${prefix}set`, id: 7, params: { angle: deep, axis: deep } }, '*');
    }, PREFIX);
    await post(page, { type: `${PREFIX}get`, id: 9 });
    expect((await reply(page, 9)).params).toMatchObject({ angle: 90 });
    expect((await reply(page, 7)).type).toBe(`${PREFIX}error`);
    await expect(frame.locator('img')).toHaveCount(0);
  });

  test('with parentOrigin, messages from another origin are ignored', async ({ page, baseURL, consoleWatch }) => {
    // The frame says that parentOrigin does not name the page it is in (src/pages/embed-api.ts), and posts nothing to it.
    consoleWatch.allow(/quaternion-explainer: This frame is in a page from http:\/\/127\.0\.0\.1:\d+, which parentOrigin/);
    const other = new URL(baseURL!);
    other.hostname = 'localhost'; // a different origin from 127.0.0.1
    const frame = await openHost(page, `embed.html?demo=rotate-vector&parentOrigin=${encodeURIComponent(other.origin)}`, false);
    await post(page, { type: `${PREFIX}set`, id: 1, params: { angle: 10 } });
    await post(page, { type: `${PREFIX}get`, id: 2 });
    await page.waitForTimeout(500);
    await expect(frame.locator('.demo-summary')).toHaveText('j rotated 90° about i gives k.');
    // The ready message went to the other origin only, so the host never saw one either.
    expect((await messages(page)).filter((m) => m.type.startsWith(PREFIX))).toEqual([]);
  });

  test('with a matching parentOrigin, the host page drives the demo', async ({ page, baseURL }) => {
    const frame = await openHost(page, `embed.html?demo=rotate-vector&parentOrigin=${encodeURIComponent(new URL(baseURL!).origin)}`);
    await post(page, { type: `${PREFIX}set`, id: 1, params: { angle: 180 } });
    expect((await reply(page, 1)).params!.angle).toBe(180);
    await expect(frame.locator('.demo-summary')).toHaveText('j rotated 180° about i gives −j.');
  });

  test("the example course page's own buttons drive the demo", async ({ page }) => {
    await page.goto('examples/course-page.html');
    await page.getByRole('button', { name: '45° about k' }).click();
    await expect(page.locator('#out-frame-rotate')).toContainText('w = [-0.707, 0.707, 0]');
    await page.getByRole('button', { name: 'Send a bad angle' }).click();
    await expect(page.locator('#out-frame-rotate')).toContainText('error: angle must be between');
  });
});

test('the embed dialog gives a snippet that shows the same state in a page of its own', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('index.html#demo-rotate-vector');
  const figure = page.locator('#demo-rotate-vector');
  await waitForPane(page, 'rotate-vector/main');
  await figure.getByRole('slider', { name: 'Angle θ' }).fill('135');
  await figure.getByRole('button', { name: 'k (z)' }).click();
  await figure.getByRole('button', { name: 'Embed' }).click();
  const dialog = page.getByRole('dialog');
  await expect(dialog).toBeVisible();
  await dialog.getByRole('radio', { name: /Small/ }).check();
  const snippet = await dialog.getByRole('textbox', { name: 'Code' }).inputValue();
  expect(snippet).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/embed\.html\?demo=rotate-vector&amp;axis=0,0,1&amp;angle=135&amp;encoding=half&amp;v=0,1,0&amp;operator=qvq\*" title="[^"]+" width="400" height="720"[^>]* loading="lazy" allowfullscreen><\/iframe>$/);
  expect(snippet, 'attributes only: a strict host page refuses inline styles').not.toContain('style=');
  expect(snippet).not.toContain('sandbox');
  await dialog.getByRole('button', { name: 'Copy code' }).click();
  await expect(dialog.getByRole('status')).toHaveText('Code copied.');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(snippet);
  await expect(dialog.locator('iframe')).toHaveAttribute('width', '400');
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toBeHidden();
  await expect(figure.getByRole('button', { name: 'Embed' })).toBeFocused();

  // Pasted into another page, it shows the same state.
  await page.setContent(`<!doctype html><title>Pasted</title><body>${snippet}</body>`);
  const frame = page.frameLocator('iframe');
  await expect(frame.locator('.demo-summary')).toHaveText('j rotated 135° about k gives (−0.707, −0.707, 0).');
});

test('the single file opened from disk renders a demo and a slider changes it, and its list of demos is itself', async ({ page }) => {
  const file = SINGLE_FILE;
  expect(existsSync(file), 'npm run build:single first').toBe(true);
  await page.goto(`${pathToFileURL(file).href}?demo=rotate-vector`);
  await waitForPane(page, 'rotate-vector/main');
  const tipAt = async (deg: number): Promise<number> => {
    const w = new Vector3(0, 1, 0).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), (deg * Math.PI) / 180));
    const at = await projectInTest(page, 'rotate-vector/main', w.multiplyScalar(0.91));
    return await countOnScreen(page, at, ORANGE, 1, 45);
  };
  expect(await tipAt(90)).toBeGreaterThanOrEqual(5);
  await page.getByRole('slider', { name: 'Angle θ' }).fill('200');
  await settle(page);
  expect(await tipAt(200)).toBeGreaterThanOrEqual(5);
  // The article is in the same file.
  await page.goto(`${pathToFileURL(file).href}#demo-rotate-vector`);
  await expect(page.locator('h1')).toHaveText('Quaternions as a rotation operator');
  await waitForPane(page, 'rotate-vector/main');
  // Its list of demos is the same file too (the folder build's embed.html is not beside it), and lists them all.
  await page.getByRole('link', { name: 'All demos, one at a time' }).click();
  await expect(page).toHaveURL(`${pathToFileURL(file).href}?demo=`);
  await expect(page.locator('.demo-list li')).toHaveCount(DEMO_IDS.length);
});

test('the built site and the single file carry the licences: the project’s, three.js’s and the math font’s', async ({ request }) => {
  const single = readFileSync(SINGLE_FILE, 'utf8');
  const notices = single.slice(single.lastIndexOf('<!--'));
  const served = await request.get('licenses.txt');
  expect(served.status()).toBe(200);
  for (const text of [readFileSync(resolve(DIST, 'licenses.txt'), 'utf8'), await served.text(), notices]) {
    expect(text).toContain('Copyright (c) 2026 The quaternion explainer authors');
    expect(text).toMatch(/Creative Commons\s+Attribution 4\.0 International/);
    // three.js's own MIT licence, as its package ships it, and the font's licence, as the repository holds it.
    expect(text).toMatch(/== three 0\.\d+\.\d+ \(MIT\)[\s\S]*Copyright © 2010-\d{4} three\.js authors/);
    expect(text).toContain('This is version 1.0, dated 22 June 2009, of the GUST Font License.');
  }
  // The article's footer says so: a link to the file in a folder build, the comment in the single file.
  expect(readFileSync(resolve(DIST, 'index.html'), 'utf8')).toMatch(/\(CC BY 4\.0\)[\s\S]*<a href="\.\/licenses\.txt" data-licences>/);
  expect(single).toContain('whose notices are in a comment at the end of this file (view its source)');
  // In the single file, after the page: nothing else may follow the comment.
  expect(single.trimEnd().endsWith('-->')).toBe(true);
  expect(single.indexOf('</html>')).toBeLessThan(single.lastIndexOf('<!--'));
});

test('the site works from a sub-folder of a course site', async ({ page }) => {
  const base = subfolderBase(test.info().project.use.baseURL);
  const failed: string[] = [];
  page.on('response', (r) => {
    if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
  });
  await page.goto(`${base}index.html#demo-rotate-vector`);
  await waitForPane(page, 'rotate-vector/main');
  const at = await projectInTest(page, 'rotate-vector/main', new Vector3(0, 0, 0.91));
  expect(await countOnScreen(page, at, ORANGE, 1, 45)).toBeGreaterThanOrEqual(5);
  await page.goto(`${base}embed.html?demo=rotate-vector&angle=180`);
  await expect(page.locator('.demo-summary')).toHaveText('j rotated 180° about i gives −j.');
  await page.goto(`${base}instructors.html`);
  await expect(page.locator('.catalogue-card').first()).toBeVisible();
  expect(failed).toEqual([]);
});
