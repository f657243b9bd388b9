// hamilton-product on the built site: PQ and QP as three.js's quaternion product gives them, set
// through the real fields and through the URL, and the arrows p⃗×q⃗ and q⃗×p⃗ drawn where the cross
// product (computed here with three.js) and the view's scale put them.
import { Quaternion, Vector3 } from 'three';
import type { Page } from '@playwright/test';
import { LIGHT } from '../../src/stage/palette.ts';
import { countOnScreen, expect, hexToRgb, projectInTest, settle, test, waitForPane } from './fixtures/index.ts';

const KEY = 'hamilton-product/main';
const ORANGE = hexToRgb(LIGHT.output);
const GREY = hexToRgb(LIGHT.neutral);

/** The view draws the longest of p⃗, q⃗, p⃗×q⃗ 1.4 long (viewScale); a point just inside an arrow's head. */
function headOf(v: Vector3, p: Vector3, q: Vector3): Vector3 {
  const k = 1.4 / Math.max(0.5, p.length(), q.length(), p.clone().cross(q).length());
  const tip = v.clone().multiplyScalar(k);
  return tip.multiplyScalar(1 - 0.09 / tip.length());
}

async function count(page: Page, point: Vector3, rgb: number[]): Promise<number> {
  const at = await projectInTest(page, KEY, point);
  return await countOnScreen(page, at, rgb, 1, 45);
}

function words(q: Quaternion): string {
  const parts = [q.w, q.x, q.y, q.z].map((x) => Math.round(x * 1000) / 1000);
  const out: string[] = [];
  parts.forEach((x, i) => {
    if (x === 0) return;
    const unit = ['', 'i', 'j', 'k'][i]!;
    const mag = Math.abs(x) === 1 && unit ? '' : String(Math.abs(x));
    out.push(`${out.length ? (x < 0 ? '− ' : '+ ') : x < 0 ? '−' : ''}${mag}${unit}`);
  });
  return out.join(' ');
}

test.describe('hamilton-product', () => {
  test('URL: i times j gives p⃗×q⃗ = k up and q⃗×p⃗ = −k down', async ({ page }) => {
    await page.goto('embed.html?demo=hamilton-product&p=0,1,0,0&q=0,0,1,0');
    await waitForPane(page, KEY);
    await expect(page.locator('.demo-summary')).toHaveText('PQ = k and QP = −k for P = i, Q = j: PQ − QP = 2 p⃗×q⃗ = (0, 0, 2).');
    const p = new Vector3(1, 0, 0);
    const q = new Vector3(0, 1, 0);
    expect(await count(page, headOf(p.clone().cross(q), p, q), ORANGE), 'p×q head').toBeGreaterThanOrEqual(5);
    expect(await count(page, headOf(q.clone().cross(p), p, q), GREY), 'q×p head').toBeGreaterThanOrEqual(5);
  });

  test('article: typing P and Q in the fields gives three.js’s PQ and QP, and moves p⃗×q⃗', async ({ page }) => {
    await page.goto('index.html#demo-hamilton-product');
    const figure = page.locator('#demo-hamilton-product');
    await waitForPane(page, KEY);
    // P = 1 + 2i − j (default), change to P = 1 + 2i − j + 3k and Q to 0.5 + i + j + k.
    await figure.getByRole('textbox', { name: 'P = p₀ + p₁i + p₂j + p₃k, p₃' }).fill('3');
    await figure.getByRole('textbox', { name: 'Q = q₀ + q₁i + q₂j + q₃k, q₀' }).fill('0.5');
    await settle(page);
    const P = new Quaternion(2, -1, 3, 1);
    const Q = new Quaternion(1, 1, 1, 0.5);
    const pq = P.clone().multiply(Q);
    const qp = Q.clone().multiply(P);
    await expect(figure.locator('.demo-summary')).toContainText(`PQ = ${words(pq)} and QP = ${words(qp)} for P = 1 + 2i − j + 3k, Q = 0.5 + i + j + k`);
    await expect(figure.locator('.hp-side').first().locator('.hp-result')).toContainText('PQ');
    const p = new Vector3(2, -1, 3);
    const q = new Vector3(1, 1, 1);
    const c = p.clone().cross(q);
    expect(await count(page, headOf(c, p, q), ORANGE), 'p×q head after typing').toBeGreaterThanOrEqual(5);
    // The sixteen terms, real part: p₀q₀ − p₁q₁ − p₂q₂ − p₃q₃ = 0.5 − 2 + 1 − 3 = −3.5.
    await figure.getByText('All sixteen terms of eq. 5 (Table 2)').click();
    await expect(figure.locator('.hp-sum').first()).toHaveText('Real part: 0.5 − 2 + 1 − 3 = −3.5');
    expect(pq.w).toBeCloseTo(-3.5, 12);
  });
});
