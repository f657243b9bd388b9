// The article on paper (issue 19, point 5): shown as printed (print media), at a page's width, it keeps each mounted
// demo's picture (copied into its figure, src/stage/print-pictures.ts), readouts and sentence, shows no slider, field
// or button (a table whose cells are buttons keeps its entries), scrolls nothing sideways (a wide equation of §6 is
// set smaller), and no figure breaks across pages; page.pdf() prints it, pictures and all.
import type { Page } from '@playwright/test';
import { colourDistance, decodePng, expect, test, waitForPane, type Image } from './fixtures/index.ts';

/** Three demos mounted by scrolling to them: one pane and a panel; a table of buttons; four panes and §6's wide
 * equations (the whole article would take far longer: fixtures' mountAll). */
const DEMOS = ['rotate-vector', 'ijk-table', 'circle-simulation'];

/** A page's text width: A4 (210 mm) less print.css's margins (2 × 14 mm), in CSS pixels. */
const PAPER_WIDTH = Math.round(((210 - 28) / 25.4) * 96);

async function mountByScrolling(page: Page, id: string): Promise<void> {
  await page.locator(`figure[data-demo="${id}"]`).scrollIntoViewIfNeeded();
  await expect(page.locator(`figure[data-demo="${id}"]`)).toHaveClass(/demo--mounted/);
  await waitForPane(page, `${id}/main`);
}

/** Pixels of a picture far from its most common colour (its background): a blank or one-colour picture has none. */
function drawnShare(img: Image): number {
  const counts = new Map<number, number>();
  for (let i = 0; i < img.data.length; i += 4) {
    const key = (img.data[i]! << 16) | (img.data[i + 1]! << 8) | img.data[i + 2]!;
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const background = [...counts].sort((a, b) => b[1] - a[1])[0]![0];
  const bg = [(background >> 16) & 255, (background >> 8) & 255, background & 255];
  let drawn = 0;
  for (let i = 0; i < img.data.length; i += 4) if (colourDistance([img.data[i]!, img.data[i + 1]!, img.data[i + 2]!], bg) > 60) drawn++;
  return drawn / (img.width * img.height);
}

/** What the printed page shows and hides, read in the page. */
function printedPage(ids: string[]) {
  const shown = (el: Element): boolean => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
  };
  const figures = ids.map((id) => document.querySelector<HTMLElement>(`figure[data-demo="${id}"]`)!);
  const clips = (el: Element): boolean => getComputedStyle(el).overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 1;
  const name = (el: Element): string => `${el.closest('figure')?.dataset.demo ?? el.closest('section')?.id}: “${(el.textContent ?? '').slice(0, 30)}”`;
  return {
    sliders: [...document.querySelectorAll('input[type="range"]')].filter(shown).length,
    buttons: figures.flatMap((f) => [...f.querySelectorAll('button')].filter((b) => shown(b) && !b.closest('td, th')).map((b) => b.textContent)),
    inputs: [...document.querySelectorAll('main input, main select, main textarea')].filter(shown).length,
    screenOnly: [...document.querySelectorAll('.toc, .stage-layer, .demo-actions, .view-tools, .demo-presets, .question-actions')].filter(shown).length,
    tableEntries: [...figures[1]!.querySelectorAll('td > button')].filter(shown).length,
    panes: figures.flatMap((f) =>
      [...f.querySelectorAll<HTMLElement>('[data-pane]')].map((pane) => {
        const copy = pane.querySelector<HTMLCanvasElement>('canvas.print-picture');
        const p = pane.getBoundingClientRect();
        const c = copy?.getBoundingClientRect();
        return { key: `${f.dataset.demo}/${pane.dataset.pane}`, png: copy?.toDataURL('image/png') ?? '', inside: !!c && c.width > 0.9 * p.width && c.top >= p.top - 1 && c.bottom <= p.bottom + 1 };
      }),
    ),
    readouts: figures.map((f) => [...f.querySelectorAll('.readout-value')].filter((v) => shown(v) && (v.textContent ?? '').trim() !== '').length),
    sentences: figures.map((f) => shown(f.querySelector('.demo-summary')!)),
    clipped: [...document.querySelectorAll('.eq, .readout-value')].filter((el) => shown(el) && clips(el)).map(name),
    wideEquation: (() => {
      const eq = [...document.querySelectorAll<HTMLElement>('#s6 .eq')].find((e) => e.textContent?.includes('about'));
      return eq ? { fontSize: parseFloat(getComputedStyle(eq).fontSize), body: parseFloat(getComputedStyle(document.body).fontSize) } : null;
    })(),
    unbroken: figures.map((f) => getComputedStyle(f).breakInside),
  };
}

test.describe('print', () => {
  test.use({ viewport: { width: PAPER_WIDTH, height: 900 } });

  test('the article as printed: pictures, readouts and words, no controls, nothing cut off; page.pdf() prints it', async ({ page }) => {
    await page.goto('index.html');
    for (const id of DEMOS) await mountByScrolling(page, id);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.emulateMedia({ media: 'print' });
    // The print media query reports the change on a later frame (the copies' absence is reported below).
    await page.waitForFunction(() => document.querySelectorAll('canvas.print-picture').length > 0, undefined, { timeout: 10_000 }).catch(() => undefined);
    const printed = await page.evaluate(printedPage, DEMOS);

    expect(printed.sliders, 'sliders shown').toBe(0);
    expect(printed.buttons, 'buttons shown in the figures').toEqual([]);
    expect(printed.inputs, 'fields shown').toBe(0);
    expect(printed.screenOnly, 'contents, stage layer, actions, view tools, presets, question buttons shown').toBe(0);
    expect(printed.tableEntries, "the ijk table's entries").toBe(16);
    // Every pane of the mounted demos (1 + 1 + 4) has its picture, in its box, with something drawn in it.
    expect(printed.panes.map((p) => p.key).sort()).toEqual(['circle-simulation/front', 'circle-simulation/main', 'circle-simulation/side', 'circle-simulation/top', 'ijk-table/main', 'rotate-vector/main']);
    for (const pane of printed.panes) {
      expect(pane.png, `${pane.key}: a picture`).toMatch(/^data:image\/png;base64,/);
      expect(pane.inside, `${pane.key}: the picture fills its pane`).toBe(true);
      const img = decodePng(Buffer.from(pane.png.slice(pane.png.indexOf(',') + 1), 'base64'));
      expect(drawnShare(img), `${pane.key}: drawn pixels`).toBeGreaterThan(0.01);
    }
    printed.readouts.forEach((n, i) => expect(n, `${DEMOS[i]}: readouts shown`).toBeGreaterThan(2));
    expect(printed.sentences, 'the sentences in words').toEqual([true, true, true]);
    expect(printed.clipped, 'equations cut off by their box').toEqual([]);
    // §6's three turns in one line are wider than the page: set smaller (on the screen, the box scrolls).
    expect(printed.wideEquation!.fontSize).toBeLessThan(printed.wideEquation!.body);
    expect(printed.unbroken, 'figures kept on one page').toEqual(['avoid', 'avoid', 'avoid']);

    const pdf = (await page.pdf({ format: 'A4' })).toString('latin1');
    expect(pdf.startsWith('%PDF-')).toBe(true);
    expect(pdf.match(/\/Type\s*\/Page\b/g)?.length ?? 0, 'pages').toBeGreaterThan(25);
    // The six pictures are in it (each an image, and its transparency a second one).
    expect(pdf.match(/\/Subtype\s*\/Image\b/g)?.length ?? 0, 'images').toBeGreaterThanOrEqual(6);
  });
});
