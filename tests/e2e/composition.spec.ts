// composition on the built site: the nose of the aircraft in the PQ pane and in the QP pane is where
// three.js's products put it; halfway through, the world reading has turned by the right-hand factor
// and the aircraft's-own reading by the left-hand one; parallel axes commute.
import type { Locator, Page } from '@playwright/test';
import { Quaternion, Vector3 } from 'three';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const NOSE = hexToRgb(LIGHT.output);
/** The aircraft's size (centre to nose) in src/demos/composition/view.ts. */
const SIZE = 0.85;
const rad = (d: number): number => (d * Math.PI) / 180;
const q = (axis: number[], deg: number): Quaternion => new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), rad(deg));
const P = q([0, 0, 1], 90);
const Q = q([1, 0, 0], 90);

async function expectNose(page: Page, pane: 'pq' | 'qp', r: Quaternion, what: string): Promise<void> {
  const at = await projectInTest(page, `composition/${pane}`, new Vector3(SIZE, 0, 0).applyQuaternion(r));
  expect(await countOnScreen(page, at, NOSE, 2, 45), `${what}: nose in ${pane} at (${at.x.toFixed(0)}, ${at.y.toFixed(0)})`).toBeGreaterThanOrEqual(8);
}

async function refresh(page: Page): Promise<void> {
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
}

async function setProgress(page: Page, root: Locator, value: number): Promise<void> {
  await root.getByRole('slider', { name: 'Progress (0–1 first turn, 1–2 second)' }).fill(String(value));
  await refresh(page);
}

test.describe('composition', () => {
  test('PQ and QP side by side, and the two readings step by step', async ({ page }) => {
    await page.goto('embed.html?demo=composition');
    await waitForPane(page, 'composition/qp');
    const root = page.locator('.demo');
    // Finished: PQ = P·Q and QP = Q·P, as three.js multiplies them (nose along j, and along k).
    await expectNose(page, 'pq', P.clone().multiply(Q), 'PQ');
    await expectNose(page, 'qp', Q.clone().multiply(P), 'QP');
    expect(new Vector3(1, 0, 0).applyQuaternion(P.clone().multiply(Q)).distanceTo(new Vector3(0, 1, 0))).toBeLessThan(1e-9);
    await expect(root.locator('.demo-summary')).toContainText('PQ leaves the nose along j but QP along k');
    await expect(root.locator('.co-table tr[data-product="PQ"] td').first()).toHaveText("Q: 90° about Q's axis, fixed in the world");

    // About the world's axes, halfway: PQ has done Q (its right-hand factor), QP has done P.
    await setProgress(page, root, 1);
    await expectNose(page, 'pq', Q, 'world, PQ after its first turn');
    await expectNose(page, 'qp', P, 'world, QP after its first turn');

    // About the aircraft's own axes, halfway: PQ has done P (its left-hand factor), QP has done Q.
    await root.getByText('the aircraft’s own axes').click();
    await refresh(page);
    await expect(root.locator('.co-table tr[data-product="PQ"] td').nth(1)).toHaveText("Q: 90° about Q's axis, as P has turned it");
    await expectNose(page, 'pq', P, 'object, PQ after its first turn');
    await expectNose(page, 'qp', Q, 'object, QP after its first turn');
    // And at the end the same two results as before.
    await setProgress(page, root, 2);
    await expectNose(page, 'pq', P.clone().multiply(Q), 'object, PQ finished');
    await expectNose(page, 'qp', Q.clone().multiply(P), 'object, QP finished');
  });

  test('turns about one axis commute: both panes agree', async ({ page }) => {
    await page.goto('embed.html?demo=composition&axisP=0,0,1&angleP=90&axisQ=0,0,1&angleQ=45');
    await waitForPane(page, 'composition/qp');
    const root = page.locator('.demo');
    await expect(root.locator('.demo-summary')).toContainText('both orders give the same result');
    const both = q([0, 0, 1], 135);
    await expectNose(page, 'pq', both, 'PQ');
    await expectNose(page, 'qp', both, 'QP');
    await expect(root.locator('.readout', { hasText: 'Apart by' })).toContainText('PQ = QP: the same quaternion, so the same rotation.');
    // Half-turns about perpendicular axes: the same rotation, but PQ = −QP (issue 16: it said "parallel").
    await root.getByRole('button', { name: 'Half-turns about i and j' }).click();
    await refresh(page);
    await expect(root.locator('.readout', { hasText: 'Apart by' })).toContainText('PQ = −QP: the same rotation');
    await expect(root.locator('.readout', { hasText: 'Apart by' })).not.toContainText('parallel');
  });
});
