// gimbal-lock on the built site: at pitch 90° the indicator shows the lock and the yaw and roll
// sliders give the same change of orientation (the quaternion read off the page and the drawn panes
// agree, and match three.js's Euler → Quaternion); away from the lock they differ; the quaternion
// buttons turn about world axes and write the angles back.
import type { Locator, Page } from '@playwright/test';
import { Euler, Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { colourDistance, countOnScreen, expect, hexToRgb, type Image, pixel, projectInTest, settle, shot, test, texOf, waitForPane } from './fixtures/index.ts';

const GIMBAL = 'gimbal-lock/gimbal';
const QUAT = 'gimbal-lock/quaternion';
const NOSE = hexToRgb(LIGHT.accent);
/** The aircraft's nose marker sits this far from the centre (src/demos/gimbal-lock/view.ts). */
const NOSE_AT = 0.78;
const rad = (d: number): number => (d * Math.PI) / 180;

/** three.js's orientation for yaw about z, pitch about y, roll about x, order ZYX. */
function zyx(yaw: number, pitch: number, roll: number): Quaternion {
  return new Quaternion().setFromEuler(new Euler(rad(roll), rad(pitch), rad(yaw), 'ZYX'));
}

/** The quaternion of the "Quaternion" readout, read from its TeX source: [w, x, y, z]. */
async function readQuat(root: Locator): Promise<Quaternion> {
  const tex = await texOf(root.locator('.readout', { hasText: 'Quaternion' }));
  const s = (tex ?? '').replace(/^q\s*=\s*/, '').replace(/\\,|\s/g, '');
  const m = /^([-+]?[\d.]+)([-+][\d.]+)i([-+][\d.]+)j([-+][\d.]+)k$/.exec(s);
  if (!m) throw new Error(`cannot read the quaternion from ${tex}`);
  const [w, x, y, z] = [m[1], m[2], m[3], m[4]].map(Number);
  return new Quaternion(x, y, z, w).normalize();
}

/** The same orientation, to the three decimals the readout shows (q and −q alike). */
function near(a: Quaternion, b: Quaternion): boolean {
  return a.angleTo(b) < rad(0.3);
}

/** The two panes cut out of one screenshot of the page. */
async function paneImages(page: Page): Promise<Image[]> {
  const page_ = await shot(page);
  const out: Image[] = [];
  for (const key of [GIMBAL, QUAT]) {
    const r = await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.rect, key);
    const x0 = Math.round(r.left) + 2;
    const y0 = Math.round(r.top) + 24;
    const w = Math.round(r.width) - 4;
    const h = Math.round(r.height) - 26;
    const data = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) data.set(page_.data.subarray(((y0 + y) * page_.width + x0) * 4, ((y0 + y) * page_.width + x0 + w) * 4), y * w * 4);
    out.push({ width: w, height: h, data });
  }
  return out;
}

/** Share of pixels that differ clearly between two images of the same size. */
function changed(a: Image, b: Image): number {
  let n = 0;
  for (let y = 0; y < a.height; y++) for (let x = 0; x < a.width; x++) if (colourDistance(pixel(a, x, y), pixel(b, x, y)) > 60) n++;
  return n / (a.width * a.height);
}

/** Moves a slider like the reader, then brings the panes back into view (filling scrolls the page). */
async function slide(page: Page, root: Locator, name: string, value: number): Promise<void> {
  await root.getByRole('slider', { name }).fill(String(value));
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
}

async function expectNoseAt(page: Page, key: string, q: Quaternion, what: string): Promise<void> {
  const tip = new Vector3(NOSE_AT, 0, 0).applyQuaternion(q);
  const at = await projectInTest(page, key, tip);
  expect(await countOnScreen(page, at, NOSE, 2, 45), `${what}: nose marker in ${key} at (${at.x.toFixed(0)}, ${at.y.toFixed(0)})`).toBeGreaterThanOrEqual(8);
}

test.describe('gimbal-lock', () => {
  test('at pitch 90° the indicator shows the lock, and yaw and roll give the same change of orientation', async ({ page }) => {
    await page.goto('embed.html?demo=gimbal-lock&yaw=0&pitch=90&roll=0&order=ZYX');
    await waitForPane(page, QUAT);
    const root = page.locator('.demo');
    await expect(root.locator('.gl-indicator')).toHaveAttribute('data-state', 'locked');
    await expect(root.locator('.gl-badge')).toHaveText('Gimbal lock');
    await expect(root.locator('.demo-summary')).toContainText('gimbal lock: yaw and roll now both turn the aircraft about z');
    expect(near(await readQuat(root), zyx(0, 90, 0))).toBe(true);
    await expectNoseAt(page, QUAT, zyx(0, 90, 0), 'locked');
    const before = await paneImages(page);

    await slide(page, root, 'Yaw ψ (outer ring)', 25);
    const byYaw = await readQuat(root);
    expect(near(byYaw, zyx(25, 90, 0))).toBe(true);
    const afterYaw = await paneImages(page);

    await slide(page, root, 'Yaw ψ (outer ring)', 0);
    await slide(page, root, 'Roll φ (inner ring)', -25);
    const byRoll = await readQuat(root);
    expect(near(byRoll, zyx(0, 90, -25))).toBe(true);
    // Two sliders, one turn: three.js agrees that yaw +25° and roll −25° are the same orientation here …
    expect(zyx(25, 90, 0).angleTo(zyx(0, 90, -25))).toBeLessThan(1e-6);
    expect(near(byYaw, byRoll)).toBe(true);
    // … and the drawn aircraft is the same in the quaternion pane, and different from before.
    const afterRoll = await paneImages(page);
    expect(changed(before[1]!, afterYaw[1]!)).toBeGreaterThan(0.004);
    expect(changed(afterYaw[1]!, afterRoll[1]!)).toBeLessThan(0.0015);
    // The gimbal pane has changed as well (the aircraft turned in its rings).
    expect(changed(before[0]!, afterRoll[0]!)).toBeGreaterThan(0.004);
    await expect(root.locator('.gl-indicator')).toHaveAttribute('data-state', 'locked');
  });

  test('away from the lock the two sliders give different orientations, and the indicator says free', async ({ page }) => {
    await page.goto('embed.html?demo=gimbal-lock&yaw=0&pitch=30&roll=0&order=ZYX');
    await waitForPane(page, QUAT);
    const root = page.locator('.demo');
    await expect(root.locator('.gl-indicator')).toHaveAttribute('data-state', 'free');
    await slide(page, root, 'Yaw ψ (outer ring)', 25);
    const byYaw = await readQuat(root);
    expect(near(byYaw, zyx(25, 30, 0))).toBe(true);
    await expectNoseAt(page, QUAT, zyx(25, 30, 0), 'yaw 25');
    await expectNoseAt(page, GIMBAL, zyx(25, 30, 0), 'yaw 25');
    await slide(page, root, 'Yaw ψ (outer ring)', 0);
    await slide(page, root, 'Roll φ (inner ring)', -25);
    const byRoll = await readQuat(root);
    expect(near(byRoll, zyx(0, 30, -25))).toBe(true);
    expect(near(byYaw, byRoll)).toBe(false);
    await expectNoseAt(page, QUAT, zyx(0, 30, -25), 'roll −25');
    // Near the lock the indicator warns.
    await root.getByRole('slider', { name: 'Pitch θ (middle ring)' }).fill('85');
    await expect(root.locator('.gl-indicator')).toHaveAttribute('data-state', 'near');
  });

  test('article: a quaternion turn about a world axis leaves the lock, writes the angles back, and the link keeps it', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.goto('index.html?gimbal-lock.yaw=-30&gimbal-lock.pitch=-90&gimbal-lock.roll=0#demo-gimbal-lock');
    const root = page.locator('#demo-gimbal-lock');
    await root.scrollIntoViewIfNeeded();
    await waitForPane(page, QUAT);
    await expect(root.locator('.gl-indicator')).toHaveAttribute('data-state', 'locked');
    await root.getByRole('button', { name: /^\+10° about x/ }).click();
    await settle(page);
    // Expected: the world x turn applied after the locked orientation (three.js, premultiplied).
    const expected = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), rad(10)).multiply(zyx(-30, -90, 0));
    expect(near(await readQuat(root), expected)).toBe(true);
    await expect(root.locator('.gl-indicator')).not.toHaveAttribute('data-state', 'locked');
    await expect(root.locator('.gl-last')).toContainText('Turned +10° about x');
    const pitch = Number(await root.getByRole('textbox', { name: 'Pitch θ (middle ring) in degrees' }).inputValue());
    expect(pitch).toBeGreaterThan(-90);
    expect(pitch).toBeCloseTo((new Euler().setFromQuaternion(expected, 'ZYX').y * 180) / Math.PI, 2);
    await expectNoseAt(page, QUAT, expected, 'after the turn');
    // The state is in the params, so the copied link reopens the turned orientation.
    await root.getByRole('button', { name: 'Copy link' }).click();
    const link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toContain('gimbal-lock.pitch=');
    await page.goto(link);
    const again = page.locator('#demo-gimbal-lock');
    await again.scrollIntoViewIfNeeded();
    await waitForPane(page, QUAT);
    expect(near(await readQuat(again), expected)).toBe(true);
    // A turn's note stays until a slider moves.
    await again.getByRole('button', { name: /^−10° about z/ }).click();
    await expect(again.locator('.gl-last')).toContainText('Turned −10° about z');
    await again.getByRole('slider', { name: 'Roll φ (inner ring)' }).fill('5');
    await expect(again.locator('.gl-last')).toHaveText('');
  });
});
