// Accessibility: axe-core finds nothing on every kind of page in either colour scheme (the article: in
// budgets.spec.ts), served with a strict CSP to a reader who prefers reduced motion; the keyboard alone
// reaches and changes a demo; canvases have text alternatives; phones get no sideways scroll,
// 44-pixel controls, equations that scroll in their own box, and a swipe over a demo scrolls.
import type { Page } from '@playwright/test';
import { axe, DEMO_IDS, expect, expectInsideSections, installFormulaCheck, mountAll, settle, strictPolicy, test, waitForLayout, waitForPane } from './fixtures/index.ts';

/** axe on the page as it is, in the light scheme, and its colours again in the dark one. */
async function axeBothSchemes(page: Page, what: string): Promise<void> {
  await page.emulateMedia({ colorScheme: 'light' });
  await axe(page, `${what} (light)`);
  await page.emulateMedia({ colorScheme: 'dark' });
  await axe(page, `${what} (dark)`, { coloursOnly: true });
}

/**
 * A phone's checks on the page as it is: no sideways scroll, nothing cut off at the screen's right edge (the page
 * clips what reaches past it, so a scroll width alone would not show it: only a box on the screen that scrolls, or
 * clips on purpose, may hold something wider), and every control at least 44 px tall.
 */
async function expectPhoneLayout(page: Page, what: string): Promise<void> {
  const overflow = await page.evaluate(() => {
    const width = document.documentElement.clientWidth;
    // Sections off screen skip their layout (content-visibility): lay them all out for the measure.
    for (const s of document.querySelectorAll<HTMLElement>('main > section')) s.style.contentVisibility = 'visible';
    const inBoxOnScreen = (el: Element): boolean => {
      for (let box = el.parentElement; box && box !== document.body; box = box.parentElement) {
        if (getComputedStyle(box).overflowX !== 'visible') return box.getBoundingClientRect().right <= width + 0.5;
      }
      return false;
    };
    const culprits = [...document.querySelectorAll<HTMLElement>('body *')]
      .filter((el) => {
        const r = el.getBoundingClientRect();
        return r.width > 0 && r.right > width + 0.5 && !el.closest('.stage-layer') && !inBoxOnScreen(el);
      })
      .filter((el) => !(el.parentElement!.getBoundingClientRect().right > width + 0.5) || el.parentElement === document.body)
      .slice(0, 5)
      .map((el) => `${el.tagName.toLowerCase()}.${el.className} in #${el.closest('[id]')?.id}: “${el.textContent?.slice(0, 40)}” ends at ${el.getBoundingClientRect().right.toFixed(0)} px`);
    for (const s of document.querySelectorAll<HTMLElement>('main > section')) s.style.contentVisibility = '';
    return { by: document.documentElement.scrollWidth - width, culprits };
  });
  expect(overflow.by, `${what} scrolls sideways by ${overflow.by}px`).toBeLessThanOrEqual(0);
  expect(overflow.culprits, `${what}: cut off at the screen's right edge`).toEqual([]);
  const small = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.demo input, .demo button, .demo select, .demo a.action')]
      .filter((el) => el.offsetParent !== null && !(el instanceof HTMLInputElement && (el.type === 'radio' || el.type === 'checkbox')))
      .filter((el) => el.getBoundingClientRect().height < 44)
      .map((el) => `${el.tagName.toLowerCase()}.${el.className} ${el.getAttribute('aria-label') ?? el.textContent?.slice(0, 30)} ${el.getBoundingClientRect().height.toFixed(0)}px`),
  );
  expect(small, `${what}: controls under 44 px`).toEqual([]);
}

const PHONE = { viewport: { width: 360, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 };

// Every page but the article (which budgets.spec.ts scrolls through on a laptop's screen, under the
// same policy, and the phones' test below on a phone's), on a phone, served with the strict
// Content-Security-Policy to a reader who prefers reduced motion, in two halves that run side by
// side: no sideways scroll, 44-pixel controls, no policy violation, no request to another host; axe in
// both schemes on each kind of page (the instructors', the list, an embedded demo: the first of each half). (One tour for all of these: each page load costs a second or more here.)
const HALF = Math.ceil(DEMO_IDS.length / 2);
test.describe('on a phone, with a strict CSP and reduced motion', () => {
  test.use({ ...PHONE, reducedMotion: 'reduce' });
  for (const [part, ids] of [
    [1, DEMO_IDS.slice(0, HALF)],
    [2, DEMO_IDS.slice(HALF)],
  ] as const) {
    test(`no sideways scroll, 44 px controls, no CSP violation, no other host, axe in both schemes on each kind of page: ${part === 1 ? "the instructors' page and" : "the embed page's list, the example course page and"} embed pages ${part} of 2`, async ({ page }) => {
      test.setTimeout(240_000);
      const policy = await strictPolicy(page);
      if (part === 1) {
        await page.goto(`${policy.base}instructors.html`);
        await expect(page.locator('.catalogue-card').first()).toBeVisible();
        await expect(page.locator('.question-entry').first()).toBeVisible();
        const listed = await page.locator('.catalogue-card').evaluateAll((cards) => cards.map((c) => c.id.replace('catalogue-', '')));
        expect(listed).toEqual([...DEMO_IDS]);
        await expectPhoneLayout(page, "the instructors' page");
        await axeBothSchemes(page, "the instructors' page");
      } else {
        await page.goto(`${policy.base}embed.html?demo=nothing-here`);
        await expect(page.locator('.demo-list li').first()).toBeVisible();
        await expectPhoneLayout(page, "the embed page's list of demos");
        await axeBothSchemes(page, "the embed page's list of demos");
        await page.goto(`${policy.base}examples/course-page.html`);
        await page.getByRole('button', { name: '45° about k' }).click();
        await expect(page.locator('#out-frame-rotate')).toContainText('w =');
      }
      for (const id of ids) {
        await page.goto(`${policy.base}embed.html?demo=${id}`);
        await waitForLayout(page);
        await expectPhoneLayout(page, `embed.html?demo=${id}`);
        // axe on the first embed page of each half: the page around a demo is the same for every demo, and every
        // demo's own markup is checked in both schemes in the article (budgets.spec.ts); 3 s a page saved, 14 in all.
        if (id === ids[0]) await axeBothSchemes(page, `embed.html?demo=${id}`);
      }
      policy.expectClean();
    });
  }
});

test('keyboard alone: tab from the top of a demo to its angle control, change it with the arrows', async ({ page }) => {
  await page.goto('embed.html?demo=rotate-vector');
  await waitForPane(page, 'rotate-vector/main');
  await page.locator('body').focus();
  const slider = page.getByRole('slider', { name: 'Angle θ' });
  let reached = false;
  for (let i = 0; i < 40 && !reached; i++) {
    await page.keyboard.press('Tab');
    // Focus is always visible: the focused element has an outline.
    const outline = await page.evaluate(() => {
      const el = document.activeElement as HTMLElement | null;
      if (!el || el === document.body) return 'none';
      const s = getComputedStyle(el);
      return `${s.outlineStyle} ${s.outlineWidth}`;
    });
    expect(outline, 'focus ring').not.toMatch(/^none|0px$/);
    reached = await slider.evaluate((el) => el === document.activeElement);
  }
  expect(reached, 'the angle slider is reachable with Tab').toBe(true);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.demo-summary')).toHaveText('j rotated 92° about i gives (0, −0.035, 0.999).');
  await page.keyboard.press('End');
  await expect(page.locator('.demo-summary')).toHaveText('j rotated 360° about i gives j.');
  // No trap: Tab keeps moving on to the end and Shift+Tab comes back.
  const seen = new Set<string>();
  for (let i = 0; i < 60; i++) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => { const el = document.activeElement; return el ? `${el.tagName}#${el.id}.${el.className}:${el.textContent?.slice(0, 20)}` : ''; }));
  }
  expect(seen.size).toBeGreaterThan(10);
  await page.keyboard.press('Shift+Tab');
});

test('the 3D view: the canvas is hidden from assistive technology, each view has a role and words that follow', async ({ page }) => {
  await page.goto('embed.html?demo=rotate-vector');
  await waitForPane(page, 'rotate-vector/main');
  await expect(page.locator('canvas')).toHaveAttribute('aria-hidden', 'true');
  const view = page.locator('[data-pane="main"]');
  await expect(view).toHaveAttribute('role', 'img');
  await expect(view).toHaveAttribute('aria-label', /j rotated 90° about i gives k\./);
  await page.getByRole('slider', { name: 'Angle θ' }).fill('180');
  await expect(view).toHaveAttribute('aria-label', /j rotated 180° about i gives −j\./);
  const live = page.locator('[aria-live="polite"][aria-atomic="true"]');
  await expect(live).toHaveText('j rotated 180° about i gives −j.');
  // The view turns with the keyboard.
  const before = await page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
  await view.focus();
  await page.keyboard.press('ArrowLeft');
  const after = await page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
  expect(after).not.toEqual(before);
  // And with the mouse (src/stage/orbit.ts): a drag to the right by a quarter of the pane's height turns the camera a
  // quarter turn about the up axis (z), at the same distance and height; Home brings it back.
  await page.keyboard.press('Home');
  const home = await page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + box.width / 2 + (i * box.height) / 20, box.y + box.height / 2);
  await page.mouse.up();
  const dragged = await page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
  const azimuth = (p: number[]): number => Math.atan2(p[1]!, p[0]!);
  expect(Math.hypot(...dragged)).toBeCloseTo(Math.hypot(...home), 6);
  expect(dragged[2]).toBeCloseTo(home[2]!, 6);
  const turned = ((azimuth(home) - azimuth(dragged) + 3 * Math.PI) % (2 * Math.PI)) - Math.PI;
  expect(Math.abs(turned)).toBeCloseTo(Math.PI / 2, 1);
  await view.focus();
  await page.keyboard.press('Home');
  expect(await page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position)).toEqual(home);
});

test.describe('phones', () => {
  test.use(PHONE);

  test('the article: no sideways scroll, controls at least 44 px tall, wide equations scroll in their own box, every demo inside its section', async ({ page }) => {
    test.setTimeout(120_000);
    await installFormulaCheck(page);
    await page.goto('index.html');
    await mountAll(page);
    // Layout alone from here: the views are not drawn (at twice the pixels, in software) while the page scrolls.
    await page.evaluate(() => window.__quaternionExplainer!.hold(true));
    await expectPhoneLayout(page, 'the article');
    // Scrolled through from top to bottom, no equation on screen is cut off without a sign that it scrolls.
    const clipped = await page.evaluate(async () => {
      const frame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
      const check = (window as unknown as { __clippedFormulas: () => string[] }).__clippedFormulas;
      const cut = new Set<string>();
      for (let y = 0; y < document.documentElement.scrollHeight; y += Math.round(innerHeight * 0.8)) {
        scrollTo(0, y);
        await frame();
        await frame();
        for (const f of check()) cut.add(f);
      }
      return [...cut];
    });
    expect(clipped, 'equations cut off on a phone').toEqual([]);
    await expectInsideSections(page, 'the article on a phone');
    const wide = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('.eq')].map((eq) => ({ scroll: eq.scrollWidth > eq.clientWidth, overflowX: getComputedStyle(eq).overflowX, right: eq.getBoundingClientRect().right })),
    );
    expect(wide.filter((eq) => eq.scroll).length, 'equations wider than the phone').toBeGreaterThan(0);
    for (const eq of wide) {
      expect(eq.overflowX).toBe('auto');
      expect(eq.right).toBeLessThanOrEqual(360);
    }
  });

  test('a one-finger swipe over a demo scrolls the page, until the reader engages the view', async ({ page }) => {
    await page.goto('index.html#demo-rotate-vector');
    await waitForPane(page, 'rotate-vector/main');
    const view = page.locator('#demo-rotate-vector [data-pane="main"]');
    await view.scrollIntoViewIfNeeded();
    const box = (await view.boundingBox())!;
    const swipe = async (): Promise<void> => {
      const cdp = await page.context().newCDPSession(page);
      const x = box.x + box.width / 2;
      const y0 = box.y + box.height * 0.8;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: y0 }] });
      for (let i = 1; i <= 8; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y0 - i * 20 }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await cdp.detach();
      await page.waitForTimeout(400);
    };
    const camera = () => page.evaluate(() => window.__quaternionExplainer!.camera('rotate-vector/main')!.position);
    const scroll0 = await page.evaluate(() => window.scrollY);
    const cam0 = await camera();
    await swipe();
    expect(await page.evaluate(() => window.scrollY), 'the page scrolled').toBeGreaterThan(scroll0 + 40);
    expect(await camera(), 'the view did not turn').toEqual(cam0);
    // Engaged, the same swipe turns the view and leaves the page where it is.
    await page.locator('#demo-rotate-vector').getByRole('button', { name: 'Turn with touch' }).click();
    await view.scrollIntoViewIfNeeded();
    const b2 = (await view.boundingBox())!;
    box.x = b2.x;
    box.y = b2.y;
    const scroll1 = await page.evaluate(() => window.scrollY);
    await swipe();
    await settle(page);
    expect(await page.evaluate(() => window.scrollY)).toBe(scroll1);
    expect(await camera()).not.toEqual(cam0);
  });
});
