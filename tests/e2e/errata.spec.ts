// The errata demo on the built site: on random inputs (set through the URL) every printed formula
// disagrees with its correction in the boxed entries and in the live check, and the corrected
// matrices agree with three.js; real controls show the lucky cases and Table 1's numbers.
import type { Page } from '@playwright/test';
import { Matrix4, Vector3 } from 'three';
import { expect, settle, test, texOf } from './fixtures/index.ts';

function rowMajor(axis: number[], deg: number): number[] {
  const e = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (deg * Math.PI) / 180).elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]] as number[];
}

async function values(page: Page, item: string, role: 'printed' | 'correct'): Promise<number[]> {
  const raw = await page.locator(`.er-card[data-item="${item}"] [data-role="${role}"]`).getAttribute('data-values');
  return (raw ?? '').split(',').map(Number);
}

/** A small seeded generator, so that a failure can be replayed. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

const MISPRINTED: Record<string, number[]> = { eq1: [6, 7], term1: [2], term2: [8], final: [2] };

test.describe('errata', () => {
  test('random inputs: the printed formulas fail, in the boxed entries; the corrected ones agree with three.js', async ({ page }) => {
    const rnd = random(20190424);
    for (let run = 0; run < 3; run++) {
      const axis = [0.2 + rnd(), -(0.2 + rnd()), 0.3 + 2 * rnd()].map((x) => Number(x.toFixed(3)));
      const angle = Math.round(20 + 100 * rnd());
      const v = [0.3 + rnd(), 0.4 + 1.2 * rnd(), -0.5 - rnd()].map((x) => Number(x.toFixed(2)));
      await page.goto(`embed.html?demo=errata&axis=${axis.join(',')}&angle=${angle}&v=${v.join(',')}`);
      const expected = rowMajor(axis, angle);
      for (const item of ['eq1', 'final']) {
        (await values(page, item, 'correct')).forEach((x, i) => expect(x, `${item} corrected [${i}], run ${run}`).toBeCloseTo(expected[i]!, 9));
      }
      for (const [item, entries] of Object.entries(MISPRINTED)) {
        const p = await values(page, item, 'printed');
        const c = await values(page, item, 'correct');
        p.forEach((x, i) => {
          if (entries.includes(i)) expect(Math.abs(x - c[i]!), `${item}[${i}] differs, run ${run}`).toBeGreaterThan(1e-6);
          else expect(x, `${item}[${i}] agrees`).toBeCloseTo(c[i]!, 12);
        });
        // The printed version fails on these numbers, and the boxed entries are the misprinted ones.
        const card = page.locator(`.er-card[data-item="${item}"]`);
        await expect(card).toHaveAttribute('data-fails', 'true');
        await expect(card.locator('.er-verdict')).toContainText('The printed formula fails here');
        expect(await card.locator('[data-role="printed"] .tex-boxed').count()).toBe(entries.length);
      }
      await expect(page.locator('.er-card[data-item="term3"]')).toHaveAttribute('data-fails', 'true');
      // §3's two steps (ERRATA 12) fail too: (v × q⃗)·w = −sin β |v across û|² is not 0 for β in 20°–120°.
      await expect(page.locator('.er-card[data-item="triple"]')).toHaveAttribute('data-fails', 'true');
      // §3's closure claim (ERRATA 11) fails on the reader's Q only at β = ±90° or ±270°.
      const failing = angle === 90 ? 7 : 6;
      await expect(page.locator('.demo-summary')).toContainText(`${failing} of the 7 printed formulas and claims that can be tried on these numbers are wrong for them`);
    }
  });

  test('real controls: axis i makes eq. 1 agree by luck; Table 1 alone, with its own and the reader’s triplets', async ({ page }) => {
    await page.goto('embed.html?demo=errata');
    const eq1 = page.locator('.er-card[data-item="eq1"]');
    await expect(eq1).toHaveAttribute('data-fails', 'true');
    await page.getByRole('button', { name: 'i (x)' }).click();
    await expect(eq1).toHaveAttribute('data-fails', 'false');
    await expect(eq1.locator('.er-verdict')).toContainText('by luck');
    // q3 = 0 for the axis i, so the 2q3 slip is hidden too; the stray entry of the first term is not.
    await expect(page.locator('.er-card[data-item="term2"]')).toHaveAttribute('data-fails', 'false');
    await expect(page.locator('.er-card[data-item="term1"]')).toHaveAttribute('data-fails', 'true');

    await page.getByLabel('Show', { exact: true }).selectOption('table1');
    const table = page.locator('.er-card[data-item="table1"]');
    await expect(table).toBeVisible();
    await expect(page.locator('.er-card:visible')).toHaveCount(1);
    const printed = await texOf(table.locator('.er-formula').nth(0));
    const corrected = await texOf(table.locator('[data-role="paper-corrected"]'));
    expect(printed).toContain('\\boxed{200}');
    expect(printed).toContain('\\boxed{514}');
    expect(corrected).toContain('\\boxed{400}');
    expect(corrected).toContain('\\boxed{714}');
    await expect(table.locator('.er-verdict')).toContainText('3034 ≠ 714');
    // The reader's own triplets, typed into the real fields: (2 + i)(1 + 3j) with ij = ji = 1.
    for (const [name, value] of [['Triplet z₁ = a + b i + c j, a', '2'], ['Triplet z₁ = a + b i + c j, b', '1'], ['Triplet z₁ = a + b i + c j, c', '0'], ['Triplet z₂ = a + b i + c j, a', '1'], ['Triplet z₂ = a + b i + c j, b', '0'], ['Triplet z₂ = a + b i + c j, c', '3']]) {
      await page.getByRole('textbox', { name: name! }).fill(value!);
      await settle(page);
    }
    // (2 + i)(1 + 3j) = 2 + 6j + i + 3ij = 5 + i + 6j: |z1|²|z2|² = 5 · 10 = 50, |z1 z2|² = 25 + 1 + 36 = 62.
    await expect(table.locator('.er-verdict')).toContainText('50 ≠ 62');

    // ERRATA 11 on the real angle field: at β = 90° the reader's Q·Q is pure.
    await page.getByLabel('Show', { exact: true }).selectOption('closure');
    const closure = page.locator('.er-card[data-item="closure"]');
    await expect(closure).toBeVisible();
    await expect(closure).toHaveAttribute('data-fails', 'false');
    await page.getByRole('textbox', { name: 'Angle β in degrees' }).fill('90');
    await settle(page);
    await expect(closure).toHaveAttribute('data-fails', 'true');
    await expect(closure.locator('.er-verdict')).toContainText('so Q·Q is pure');
    // ERRATA 13 and 14: fixed numbers and a table number, the same for any settings.
    await page.getByLabel('Show', { exact: true }).selectOption('example');
    await expect(page.locator('.er-card[data-item="example"] .er-verdict')).toHaveText(
      'Read literally, the printed line adds up to 1.414k = √2 k, not k; the corrected line adds up to k, as the Hamilton product gives: Q j Q* = k.',
    );
    await page.getByLabel('Show', { exact: true }).selectOption('table3');
    await expect(page.locator('.er-card[data-item="table3"] .er-mark')).toHaveText(['Table 1', 'Table 3']);
  });

  test('article: the errata demo mounts in §5 with all ten cards', async ({ page }) => {
    await page.goto('index.html#demo-errata');
    const figure = page.locator('#demo-errata');
    await expect(figure.locator('.er-card')).toHaveCount(10);
    await expect(figure.locator('.demo-summary')).toContainText('printed formulas');
  });
});
