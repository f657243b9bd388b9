// interpolation on the built site: the slerp and Euler markers are drawn where three.js's slerp and
// Euler-angle blend put the nose; the plotted slerp speed is flat to within 1% at three.js's angle
// from A to B while the Euler one is not; and when A·B < 0 the shorter arc is taken and said.
import type { Locator, Page } from '@playwright/test';
import { Euler, Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'interpolation/main';
const SLERP = hexToRgb(LIGHT.output);
const EULER = hexToRgb(LIGHT.input);
const rad = (d: number): number => (d * Math.PI) / 180;
const q = (axis: number[], deg: number): Quaternion => new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), rad(deg));
const nose = (r: Quaternion): Vector3 => new Vector3(1, 0, 0).applyQuaternion(r);

function eulerBlend(a: Quaternion, b: Quaternion, t: number): Quaternion {
  const ea = new Euler().setFromQuaternion(a, 'ZYX');
  const eb = new Euler().setFromQuaternion(b, 'ZYX');
  const mix = (x: number, y: number): number => x + t * (y - x);
  return new Quaternion().setFromEuler(new Euler(mix(ea.x, eb.x), mix(ea.y, eb.y), mix(ea.z, eb.z), 'ZYX'));
}

/** The plotted speeds of one method, read back from the SVG polyline (in the plot's own units). */
async function plotted(root: Locator, method: string): Promise<number[]> {
  return root.locator('svg.ip-plot').evaluate((svg, m) => {
    const axis = svg.querySelector('.ip-axes line')!;
    const y0 = Number(axis.getAttribute('y1'));
    const pts = svg.querySelector(`polyline[data-method="${m}"]`)!.getAttribute('points')!.trim().split(/\s+/);
    return pts.map((p) => y0 - Number(p.split(',')[1]));
  }, method);
}

function flatness(v: number[]): number {
  const mean = v.reduce((s, x) => s + x, 0) / v.length;
  return (Math.max(...v) - Math.min(...v)) / mean;
}

async function expectMarker(page: Page, at: Vector3, rgb: readonly number[], what: string): Promise<{ x: number; y: number }> {
  const p = await projectInTest(page, KEY, at);
  expect(await countOnScreen(page, p, rgb, 1, 45), `${what} marker at (${p.x.toFixed(0)}, ${p.y.toFixed(0)})`).toBeGreaterThanOrEqual(5);
  return p;
}

test.describe('interpolation', () => {
  test('markers where three.js puts slerp and the Euler blend; slerp speed flat within 1%, Euler not', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 1300 });
    const A = { axis: [0, 0, 1], angle: -60 };
    const B = { axis: [1, 0.2, 1], angle: 110 };
    await page.goto(`embed.html?demo=interpolation&axisA=${A.axis.join(',')}&angleA=${A.angle}&axisB=${B.axis.join(',')}&angleB=${B.angle}&t=0.3&method=slerp`);
    await waitForPane(page, KEY);
    const root = page.locator('.demo');
    const qa = q(A.axis, A.angle);
    const qb = q(B.axis, B.angle);
    const s = await expectMarker(page, nose(qa.clone().slerp(qb, 0.3)), SLERP, 'slerp at t = 0.3');
    const e = await expectMarker(page, nose(eulerBlend(qa, qb, 0.3)), EULER, 'Euler at t = 0.3');
    // The Euler path is another path: its marker is well away from slerp's.
    expect(Math.hypot(s.x - e.x, s.y - e.y)).toBeGreaterThan(25);

    const slerpSpeeds = await plotted(root, 'slerp');
    expect(slerpSpeeds.length).toBeGreaterThan(50);
    expect(flatness(slerpSpeeds)).toBeLessThan(0.01);
    expect(flatness(await plotted(root, 'euler'))).toBeGreaterThan(0.05);
    expect(flatness(await plotted(root, 'nlerp'))).toBeGreaterThan(0.05);
    // The table's slerp speed is three.js's angle from A to B, per unit of t.
    const row = root.locator('.ip-table tr[data-method="slerp"] td');
    const degAB = (qa.angleTo(qb) * 180) / Math.PI;
    expect(Number((await row.nth(0).textContent())!.replace('°', ''))).toBeCloseTo(degAB, 0);
    await expect(row.nth(3)).toHaveText('0 %');

    // Scrub t: the markers move to the new places.
    await root.getByRole('slider', { name: 'Time t (A at 0, B at 1)' }).fill('0.8');
    await page.evaluate(() => window.scrollTo(0, 0));
    await settle(page);
    await expectMarker(page, nose(qa.clone().slerp(qb, 0.8)), SLERP, 'slerp at t = 0.8');
    await expectMarker(page, nose(eulerBlend(qa, qb, 0.8)), EULER, 'Euler at t = 0.8');
  });

  test('when A·B < 0 slerp takes the shorter arc through −B, and says so', async ({ page }) => {
    await page.goto('embed.html?demo=interpolation');
    await waitForPane(page, KEY);
    const root = page.locator('.demo');
    await root.getByRole('button', { name: 'A·B < 0: the shorter arc' }).click();
    await page.evaluate(() => window.scrollTo(0, 0));
    await settle(page);
    const qa = q([1, 0, 0], 0);
    const qb = q([0.2, 0.3, 1], 250);
    expect(qa.dot(qb)).toBeLessThan(0);
    await expect(root.locator('.ip-note')).toContainText('< 0, so slerp and nlerp go to −B');
    await expect(root.locator('.readout', { hasText: 'Shorter arc' })).toContainText('use');
    // three.js's slerp also takes the shorter arc: the marker is where it says, and the turn is under 180°.
    await expectMarker(page, nose(qa.clone().slerp(qb, 0.5)), SLERP, 'slerp at t = 0.5');
    const degAB = (qa.angleTo(qb) * 180) / Math.PI;
    expect(degAB).toBeLessThan(180);
    const speed = Number((await root.locator('.ip-table tr[data-method="slerp"] td').nth(0).textContent())!.replace('°', ''));
    expect(speed).toBeCloseTo(degAB, 0);
    await expect(root.locator('.demo-summary')).toContainText('is negative, slerp and nlerp use −B and turn');
  });
});
