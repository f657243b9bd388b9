// circle-simulation on the built site. In the 3D view the tracked point is drawn where the camera
// projects the point turned by three.js (not by src/math); in the paper's view, looking down z, the
// turn about x collapses to a vertical line on the screen, as the paper saw (ERRATA 8).
import type { Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { colourDistance, countOnScreen, expect, hexToRgb, projectInTest, settle, type Shot, shotOf, test, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const TEAL = hexToRgb(LIGHT.accent);
const KEY = 'circle-simulation/main';
type V3 = [number, number, number];

/** (cos t, sin t, 0) turned by `deg` degrees about `axis`, with three.js. */
function expectedPoint(axis: V3, deg: number, tDeg: number): Vector3 {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  const t = (tDeg * Math.PI) / 180;
  return new Vector3(Math.cos(t), Math.sin(t), 0).applyQuaternion(q);
}

/** A screenshot of the demo's panes only (quicker to take and decode than the viewport), read in page coordinates. */
async function shot(page: Page): Promise<Shot> {
  const panes = page.locator('#demo-circle-simulation .demo-panes');
  await panes.scrollIntoViewIfNeeded();
  return shotOf(page, (await panes.boundingBox())!);
}

function rgbAt(s: Shot, x: number, y: number): [number, number, number] {
  const px = Math.floor(x) - s.ox;
  const py = Math.floor(y) - s.oy;
  if (px < 0 || py < 0 || px >= s.img.width || py >= s.img.height) return [-999, -999, -999];
  const i = (py * s.img.width + px) * 4;
  return [s.img.data[i]!, s.img.data[i + 1]!, s.img.data[i + 2]!];
}

/** How many pixels of the (2r+1)² square around (x, y) are within `tol` of `rgb`. */
function countNear(s: Shot, x: number, y: number, rgb: readonly number[], r: number, tol: number): number {
  let n = 0;
  for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) if (colourDistance(rgbAt(s, x + dx, y + dy), rgb) <= tol) n++;
  return n;
}

/** Centroid of the orange pixels in the square of half-size r around (x, y). */
function orangeCentroid(img: Shot, x: number, y: number, r = 16): { x: number; y: number; n: number } {
  let sx = 0;
  let sy = 0;
  let n = 0;
  for (let dy = -r; dy <= r; dy++)
    for (let dx = -r; dx <= r; dx++) {
      const px = Math.floor(x) + dx;
      const py = Math.floor(y) + dy;
      if (colourDistance(rgbAt(img, px, py), ORANGE) <= 40) {
        sx += px + 0.5;
        sy += py + 0.5;
        n++;
      }
    }
  return { x: sx / n, y: sy / n, n };
}

/**
 * Whether a pixel belongs to the teal trail: a 1-pixel line, antialiased, so a pixel may be any mix of
 * white and teal with at least 35% teal (and nothing else).
 */
function tealLine(p: readonly number[]): boolean {
  const d = TEAL.map((c) => c - 255);
  const q = p.map((c) => c - 255);
  const a = (q[0]! * d[0]! + q[1]! * d[1]! + q[2]! * d[2]!) / (d[0]! ** 2 + d[1]! ** 2 + d[2]! ** 2);
  return a >= 0.35 && Math.hypot(q[0]! - a * d[0]!, q[1]! - a * d[1]!, q[2]! - a * d[2]!) <= 25;
}

async function setAngle(page: Page, deg: number): Promise<void> {
  await page.getByRole('textbox', { name: 'Angle in degrees', exact: true }).fill(String(deg));
  await expect(page.locator('.demo-summary')).toContainText(`turned ${deg}°`);
  await settle(page);
}

async function paneRect(page: Page): Promise<{ left: number; top: number; width: number; height: number }> {
  return (await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.rect, KEY));
}

test.describe('circle-simulation', () => {
  const AXES: [string, V3][] = [
    ['z', [0, 0, 1]],
    ['y', [0, 1, 0]],
    ['x', [1, 0, 0]],
  ];
  for (const [name, axis] of AXES) {
    test(`3D view: the point turned about ${name} is drawn where three.js puts it`, async ({ page }) => {
      await page.goto(`embed.html?demo=circle-simulation&view=3d&t=45&angle=40&axis=${axis.join(',')}`);
      await waitForPane(page, KEY);
      expect(await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.type, KEY)).toBe('PerspectiveCamera');
      for (const angle of [40, 135, 250]) {
        if (angle !== 40) await setAngle(page, angle);
        const img = await shot(page);
        const at = await projectInTest(page, KEY, expectedPoint(axis, angle, 45));
        expect(countNear(img, at.x, at.y, ORANGE, 2, 40), `${name} ${angle}°: orange at (${at.x.toFixed(1)}, ${at.y.toFixed(1)})`).toBeGreaterThanOrEqual(18);
        // Not where the opposite turn would have put it.
        const wrong = await projectInTest(page, KEY, expectedPoint(axis, -angle, 45));
        if (Math.hypot(wrong.x - at.x, wrong.y - at.y) > 20) expect(countNear(img, wrong.x, wrong.y, ORANGE, 2, 40)).toBe(0);
      }
    });
  }

  test("paper view: the turn about x collapses to a vertical line, as the paper saw; about z it is a circle", async ({ page }) => {
    await page.goto('embed.html?demo=circle-simulation&view=paper&t=45&angle=0&axis=1,0,0');
    await waitForPane(page, KEY);
    expect(await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.type, KEY)).toBe('OrthographicCamera');
    const found: { x: number; y: number }[] = [];
    for (const angle of [0, 45, 90, 135, 180, 225, 270, 315]) {
      if (angle !== 0) await setAngle(page, angle);
      const at = await projectInTest(page, KEY, expectedPoint([1, 0, 0], angle, 45));
      const c = orangeCentroid(await shot(page), at.x, at.y);
      expect(c.n, `${angle}°: the orange point near (${at.x.toFixed(1)}, ${at.y.toFixed(1)})`).toBeGreaterThan(40);
      expect(Math.hypot(c.x - at.x, c.y - at.y), `${angle}°: centroid off by`).toBeLessThan(2.5);
      found.push(c);
    }
    const xs = found.map((c) => c.x);
    const ys = found.map((c) => c.y);
    expect(Math.max(...xs) - Math.min(...xs), 'screen x of the point over a whole turn').toBeLessThan(2);
    expect(Math.max(...ys) - Math.min(...ys), 'screen y of the point over a whole turn').toBeGreaterThan(100);

    // The whole trail at 360°: every column of teal pixels is the one at x = cos 45°.
    const rect = await paneRect(page);
    const columnsOfTrail = async (): Promise<{ columns: number[]; rows: number }> => {
      const img = await shot(page);
      const counts = new Map<number, number>();
      const rowsHit = new Set<number>();
      for (let y = Math.ceil(rect.top) + 2; y < rect.top + rect.height - 2; y++)
        for (let x = Math.ceil(rect.left) + 2; x < rect.left + rect.width - 2; x++)
          if (tealLine(rgbAt(img, x, y))) {
            counts.set(x, (counts.get(x) ?? 0) + 1);
            rowsHit.add(y);
          }
      return { columns: [...counts].filter(([, n]) => n >= 8).map(([x]) => x), rows: rowsHit.size };
    };
    await setAngle(page, 360);
    const lineX = (await projectInTest(page, KEY, new Vector3(Math.SQRT1_2, 0, 0))).x;
    const top = await projectInTest(page, KEY, new Vector3(Math.SQRT1_2, Math.SQRT1_2, 0));
    const bottom = await projectInTest(page, KEY, new Vector3(Math.SQRT1_2, -Math.SQRT1_2, 0));
    const x = await columnsOfTrail();
    expect(x.columns.length).toBeGreaterThan(0);
    for (const col of x.columns) expect(Math.abs(col + 0.5 - lineX), `trail column ${col} vs x = cos 45° at ${lineX.toFixed(1)}`).toBeLessThan(2.5);
    expect(x.rows, 'rows the vertical trail covers').toBeGreaterThan(0.7 * Math.abs(bottom.y - top.y));

    // The same in the same view about z: the trail is the whole circle, spread over many columns.
    await page.getByRole('button', { name: 'z (0, 0, 1)' }).click();
    await settle(page);
    const z = await columnsOfTrail();
    expect(Math.max(...z.columns) - Math.min(...z.columns)).toBeGreaterThan(100);
  });

  test('article: the 3D preset, the view switch and the matrix pipeline', async ({ page }) => {
    await page.goto('index.html#demo-circle-simulation');
    const figure = page.locator('#demo-circle-simulation');
    await figure.scrollIntoViewIfNeeded();
    await waitForPane(page, KEY);
    await figure.getByRole('button', { name: 'The same turn about x, in 3D' }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toContainText('turned 300° about the x axis');
    expect(await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.type, KEY)).toBe('PerspectiveCamera');
    let at = await projectInTest(page, KEY, expectedPoint([1, 0, 0], 300, 45));
    expect(await countOnScreen(page, at, ORANGE, 2, 40)).toBeGreaterThanOrEqual(18);
    await expect(figure.locator('.demo-readouts')).toContainText('GL_MODELVIEW × mat');

    // Back to the paper's view with the radio button: the same point, seen down z.
    await figure.getByRole('radio', { name: "The paper's view (down the z axis)" }).check();
    await settle(page);
    expect(await page.evaluate((k) => window.__quaternionExplainer!.camera(k)!.type, KEY)).toBe('OrthographicCamera');
    at = await projectInTest(page, KEY, expectedPoint([1, 0, 0], 300, 45));
    expect(await countOnScreen(page, at, ORANGE, 2, 40)).toBeGreaterThanOrEqual(18);
    await expect(figure.locator('.demo-summary')).toContainText('cannot be seen');
    // The insets are drawn too: the front inset shows the point where its own camera puts it.
    const front = await projectInTest(page, 'circle-simulation/front', expectedPoint([1, 0, 0], 300, 45));
    expect(await countOnScreen(page, front, ORANGE, 1, 40)).toBeGreaterThanOrEqual(5);
  });
});
