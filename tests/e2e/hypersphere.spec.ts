// hypersphere on the built site: the drawn point is the stereographic image (q1, q2, q3)/(1 + q0) of
// the reader's quaternion, computed here from three.js's axis–angle quaternion; at 359° it is far out
// (shown at the edge), at 360° (q = −1) the text says infinity; the 1D inset agrees.
import type { Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { EDGE } from '../../src/demos/hypersphere/view.ts';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, texOf, waitForPane } from './fixtures/index.ts';

const ORANGE = hexToRgb(LIGHT.output);
const SPACE = 'hypersphere/space';
const AXIS = [0.3, -0.6, 1];

/** Stereographic projection from −1 of three.js's quaternion for the turn, or null at −1. */
function image(deg: number): Vector3 | null {
  const r = new Quaternion().setFromAxisAngle(new Vector3(...AXIS).normalize(), (deg * Math.PI) / 180);
  const d = 1 + r.w;
  return d < 1e-12 ? null : new Vector3(r.x / d, r.y / d, r.z / d);
}

async function orangeAt(page: Page, key: string, p: Vector3, r = 2): Promise<number> {
  const at = await projectInTest(page, key, p);
  return await countOnScreen(page, at, ORANGE, r, 45);
}

test.describe('hypersphere', () => {
  // Tall enough for the insets and the whole main pane without scrolling.
  test.use({ viewport: { width: 1280, height: 1250 } });

  test('the point sits at the projection of q (540°: a half-turn, on the unit sphere); the 1D inset agrees', async ({ page }) => {
    for (const angle of [120, 540]) {
      await page.goto(`embed.html?demo=hypersphere&axis=${AXIS.join(',')}&angle=${angle}`);
      await waitForPane(page, SPACE);
      const p = image(angle)!;
      if (angle === 540) expect(p.length()).toBeCloseTo(1, 9);
      expect(await orangeAt(page, SPACE, p), `q at ${angle}°`).toBeGreaterThanOrEqual(10);
      // 1D: on the circle through 1 and û, q is at (sin θ/2, cos θ/2) and its image at tan(θ/4) on the line.
      const half = (angle * Math.PI) / 360;
      expect(await orangeAt(page, 'hypersphere/circle', new Vector3(Math.sin(half), Math.cos(half), 0)), `1D q at ${angle}°`).toBeGreaterThanOrEqual(8);
      expect(await orangeAt(page, 'hypersphere/circle', new Vector3(Math.tan((angle * Math.PI) / 720), 0, 0)), `1D p at ${angle}°`).toBeGreaterThanOrEqual(6);
      const shown = await texOf(page.locator('.readout', { hasText: 'Distance' }));
      expect(shown).toContain(`= ${Number(p.length().toFixed(3))}`);
    }
  });

  test('at 359° the point is far from the centre; at 360° it is at infinity, and the text says so', async ({ page }) => {
    await page.goto(`embed.html?demo=hypersphere&axis=${AXIS.join(',')}&angle=120`);
    await waitForPane(page, SPACE);
    const u = image(120)!.normalize();
    const edge = u.clone().multiplyScalar(EDGE - 0.15);
    // At 120° nothing but the thin dashed line of û passes the edge of the view.
    expect(await orangeAt(page, SPACE, edge, 3)).toBeLessThan(20);

    await page.getByRole('slider', { name: 'Angle θ' }).fill('359');
    await page.evaluate(() => window.scrollTo(0, 0));
    await settle(page);
    const far = image(359)!;
    expect(far.length()).toBeGreaterThan(200);
    await expect.poll(() => texOf(page.locator('.readout', { hasText: 'Distance' }))).toContain(`= ${Number(far.length().toFixed(3))}`);
    await expect(page.locator('.demo-summary')).toContainText(`${Number(far.length().toFixed(3))} from the centre`);
    // Far out, q is shown by a wide arrow head at the edge of the view along û.
    expect(await orangeAt(page, SPACE, edge, 3)).toBeGreaterThanOrEqual(40);

    await page.getByRole('slider', { name: 'Angle θ' }).fill('360');
    expect(image(360)).toBeNull();
    await expect(page.locator('.readout', { hasText: 'Image' })).toContainText('q = −1: the projection sends it to infinity');
    await expect(page.locator('.demo-summary')).toContainText('sends to infinity');
    await expect(page.getByRole('textbox', { name: 'Angle θ in degrees' })).toHaveValue('360');
  });
});
