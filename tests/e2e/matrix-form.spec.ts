// matrix-form on the built site: the three terms of eq. 11 drawn head to tail (each arrow's head where
// the running sum computed in the test puts it, the last one at w), the matrices against three.js, and
// the transpose as the turn by −θ (eq. 1's matrix for the opposite angle), through the real checkbox and through the article's URL.
import type { Page } from '@playwright/test';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { TERM_COLOURS } from '../../src/demos/matrix-form/view.ts';
import { LIGHT } from '../../src/stage/palette.ts';
import { countNear, countOnScreen, expect, hexToRgb, projectInTest, settle, shot, test, waitForPane } from './fixtures/index.ts';

const KEY = 'matrix-form/main';

/** The three terms of eq. 11 for a turn by `deg` about `axis`, with Q from three.js (scalar w). */
function terms(axis: number[], deg: number, v: number[], clockwise = false): Vector3[] {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  if (clockwise) q.invert();
  const qv = new Vector3(q.x, q.y, q.z);
  const V = new Vector3(...v);
  const t1 = V.clone().multiplyScalar(2 * q.w * q.w - 1);
  const t2 = qv.clone().multiplyScalar(2 * qv.dot(V));
  const t3 = new Vector3().crossVectors(qv, V).multiplyScalar(2 * q.w);
  return [t1, t2, t3];
}

function rowMajor(axis: number[], deg: number): number[] {
  const e = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (deg * Math.PI) / 180).elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]] as number[];
}

async function values(page: Page, key: string): Promise<number[]> {
  const raw = await page.locator(`.mf-card[data-matrix="${key}"]`).getAttribute('data-values');
  return (raw ?? '').split(',').map(Number);
}

/** Counts pixels of `hex` around a point inside the wide end of the head of the arrow from `from` to `to`. */
async function headPixels(page: Page, from: Vector3, to: Vector3, hex: string, back = 0.09): Promise<number> {
  const dir = to.clone().sub(from).normalize();
  const at = await projectInTest(page, KEY, to.clone().sub(dir.multiplyScalar(back)));
  return await countOnScreen(page, at, hexToRgb(hex), 1, 45);
}

async function expectHeadToTail(page: Page, axis: number[], deg: number, v: number[], clockwise = false): Promise<void> {
  const [t1, t2, t3] = terms(axis, deg, v, clockwise);
  const ends = [t1!.clone(), t1!.clone().add(t2!), t1!.clone().add(t2!).add(t3!)];
  const starts = [new Vector3(), ends[0]!, ends[1]!];
  for (let i = 0; i < 3; i++) {
    const n = await headPixels(page, starts[i]!, ends[i]!, TERM_COLOURS.light[i]!);
    expect(n, `head of t${i + 1} at (${ends[i]!.toArray().map((x) => x.toFixed(2)).join(',')})`).toBeGreaterThanOrEqual(4);
  }
  // The sum: w from the origin ends where t3 does, the turn of v by three.js.
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  if (clockwise) q.invert();
  const w = new Vector3(...v).applyQuaternion(q);
  expect(ends[2]!.distanceTo(w)).toBeLessThan(1e-12);
  // w itself is drawn from the origin (its head meets t3's, which covers it): look along its shaft.
  const img = await shot(page);
  let best = 0;
  for (const f of [0.45, 0.6, 0.75]) {
    const at = await projectInTest(page, KEY, w.clone().multiplyScalar(f));
    best = Math.max(best, countNear(img, at.x, at.y, hexToRgb(LIGHT.output), 1, 45));
  }
  expect(best, "w's shaft").toBeGreaterThanOrEqual(4);
}

test.describe('matrix-form', () => {
  test('embed defaults: t1, t2, t3 head to tail end at w; M(Q) and eq. 1 equal three.js', async ({ page }) => {
    await page.goto('embed.html?demo=matrix-form');
    await waitForPane(page, KEY);
    await expectHeadToTail(page, [0, 0, 1], 120, [1, 0, 1]);
    const expected = rowMajor([0, 0, 1], 120);
    for (const key of ['quaternion', 'glrotated']) (await values(page, key)).forEach((x, i) => expect(x, `${key}[${i}]`).toBeCloseTo(expected[i]!, 12));
    await expect(page.locator('.mf-diff')).toContainText('Largest difference between M(Q) and R_u(θ): 0.');
    await expect(page.locator('.demo-summary')).toHaveText(
      'The matrix of Q turns (1, 0, 1) by 120° about k to (−0.5, 0.866, 1), the sum of the three terms; it equals the glRotated matrix of eq. 1.',
    );
  });

  test('the transpose checkbox gives Q* v Q: the clockwise turn, drawn head to tail', async ({ page }) => {
    await page.goto('embed.html?demo=matrix-form&axis=0.5,-0.3,1&angle=110&v=1,0.2,0.8');
    await waitForPane(page, KEY);
    await expectHeadToTail(page, [0.5, -0.3, 1], 110, [1, 0.2, 0.8]);
    await page.getByRole('checkbox', { name: /transpose/ }).check();
    await settle(page);
    await expectHeadToTail(page, [0.5, -0.3, 1], 110, [1, 0.2, 0.8], true);
    await expect(page.locator('.mf-card[data-matrix="transpose"] .mf-badge')).toBeVisible();
    await expect(page.locator('.demo-summary')).toContainText('by −110° about');
    await expect(page.locator('.demo-summary')).toContainText('(110° clockwise, seen from the tip of the axis)');
    await expect(page.locator('.demo-summary')).toContainText('it equals the glRotated matrix of eq. 1 for the opposite angle, −110°.');
    await expect(page.locator('.mf-card[data-matrix="transpose"] .mf-note')).toContainText("which is eq. 1's R_u(−θ)");
    const m = rowMajor([0.5, -0.3, 1], 110);
    const t = await values(page, 'transpose');
    [0, 3, 6, 1, 4, 7, 2, 5, 8].forEach((j, i) => expect(t[i]).toBeCloseTo(m[j]!, 12));
  });

  test('article: the URL sets the axis and angle, and the slider changes the matrix', async ({ page }) => {
    await page.goto('index.html?matrix-form.axis=-1,0.5,2&matrix-form.angle=-50#demo-matrix-form');
    const figure = page.locator('#demo-matrix-form');
    await waitForPane(page, KEY);
    let expected = rowMajor([-1, 0.5, 2], -50);
    (await values(page, 'quaternion')).forEach((x, i) => expect(x).toBeCloseTo(expected[i]!, 12));
    await figure.getByRole('slider', { name: 'Turn θ' }).fill('200');
    await settle(page);
    expected = rowMajor([-1, 0.5, 2], 200);
    (await values(page, 'quaternion')).forEach((x, i) => expect(x).toBeCloseTo(expected[i]!, 12));
    (await values(page, 'glrotated')).forEach((x, i) => expect(x).toBeCloseTo(expected[i]!, 12));
    await expectHeadToTail(page, [-1, 0.5, 2], 200, [1, 0, 1]);
  });
});
