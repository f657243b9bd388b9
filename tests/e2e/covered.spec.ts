// Nothing is covered: on a laptop's screen the 3D view sticks beside its controls while the page scrolls, and it
// must never slide over a control, a readout line or a panel of its own demo (or of another). At common laptop
// sizes, the article is scrolled through every demo in steps of half the window, and at each step every
// control and readout line on screen must be the top element at its own centre, and no equation on screen may be cut
// off without a sign that it scrolls (issue 20, point 2: clippedFormulas in fixtures/tex.ts). On a phone's screen
// (360×780) a view stays at the top while its controls scroll under it, as a page's header would (issue 20, point 4:
// a view of one pane whole, a view of several its panes or its lead pane): what is under a view held there (or being
// pushed off by the end of its demo) counts as scrolled off, what is held takes at most 45% of the screen, nothing
// else may be covered, and every control must have been seen uncovered at some step.
import { expect, installFormulaCheck, mountAll, test } from './fixtures/index.ts';

const SIZES = [
  { width: 1280, height: 800 },
  { width: 1366, height: 768 },
  { width: 1440, height: 900 },
  { width: 1920, height: 1080 },
  { width: 360, height: 780 },
];

test('at four laptop sizes and a phone\'s, scrolling through every demo, no control or readout line is ever covered, no equation cut off', async ({ page }) => {
  test.setTimeout(240_000);
  await installFormulaCheck(page);
  await page.setViewportSize(SIZES[0]!);
  await page.goto('index.html');
  await mountAll(page);
  // Nothing here looks at a picture: the views are not drawn while the page is scrolled, on five screens, in steps.
  await page.evaluate(() => window.__quaternionExplainer!.hold(true));
  for (const size of SIZES) {
    await page.setViewportSize(size);
    const { covered, clipped } = await page.evaluate(async () => {
      const frame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
      const TARGETS = 'input, select, textarea, button, summary, a.action, .readout';
      const found = new Set<string>();
      const cut = new Set<string>();
      const clippedHere = (window as unknown as { __clippedFormulas: () => string[] }).__clippedFormulas;
      const describe = (el: Element, hit: Element): string => {
        const demo = el.closest('figure.demo')?.getAttribute('data-demo');
        const name = el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 30) ?? '';
        const by = hit.closest('figure.demo .demo-view') ? 'the 3D view' : `${hit.tagName.toLowerCase()}.${hit.className}`;
        return `${demo}: ${el.tagName.toLowerCase()} “${name}” under ${by}`;
      };
      /** The bottom of a view (or of its panes) held at the top of the screen, or pushed off it (0 if none is): the
       * screen starts below it. */
      const stuckBottom = (): number => {
        let bottom = 0;
        for (const view of document.querySelectorAll<HTMLElement>('.demo-view, .demo-panes, .pane-wrap--lead')) {
          const r = view.getBoundingClientRect();
          // (Beside the controls, on a wide screen, a view covers nothing under it: it is in a column of its own.)
          if (getComputedStyle(view).position !== 'sticky' || r.top > 1 || r.bottom <= 0 || r.width < innerWidth * 0.75) continue;
          if (r.height > innerHeight * 0.45) found.add(`${view.closest('figure.demo')?.getAttribute('data-demo')}: the view held at the top is ${Math.round(r.height)} px tall`);
          bottom = Math.max(bottom, r.bottom);
        }
        return bottom;
      };
      const seen = new Set<Element>();
      const sideways = new Set<Element>();
      const shown = (el: Element): boolean => {
        const r = el.getBoundingClientRect();
        return r.width >= 2 && r.height >= 2 && !el.closest('[hidden], .visually-hidden');
      };
      for (const figure of document.querySelectorAll<HTMLElement>('figure.demo')) {
        const top = figure.getBoundingClientRect().top + scrollY;
        // Half a window a step: a view that slides over a control does so over a stretch of scrolling far longer.
        const step = Math.round(innerHeight / 2);
        for (let y = top - innerHeight / 2; y < top + figure.offsetHeight; y += step) {
          scrollTo(0, y);
          await frame();
          // A section the browser skipped until now is laid out in this frame; its boxes say they scroll in the
          // ResizeObserver's turn, after the layout: one more frame before the equations are looked at.
          await frame();
          for (const f of clippedHere()) cut.add(f);
          const screenTop = stuckBottom();
          for (const el of figure.querySelectorAll<HTMLElement>(TARGETS)) {
            const r = el.getBoundingClientRect();
            if (r.width < 2 || r.height < 2 || el.closest('[hidden], .visually-hidden')) continue;
            const x = r.left + r.width / 2;
            const yc = r.top + r.height / 2;
            // (A box scrolled sideways shows the rest when scrolled; the clipped check above says that it does.)
            if (x < 0 || x >= innerWidth) sideways.add(el);
            // One pixel of slack at the held view's edge, where the point and the edge round differently.
            if (x < 0 || x >= innerWidth || yc < screenTop + 1 || yc >= innerHeight) continue;
            const hit = document.elementFromPoint(x, yc);
            // Its own text, its label (a radio chip's), or a box it sits in that paints nothing over it.
            if (!hit || el.contains(hit) || hit.contains(el) || hit.closest('label')?.contains(el)) {
              seen.add(el);
              continue;
            }
            found.add(describe(el, hit));
          }
        }
        for (const el of figure.querySelectorAll(TARGETS)) if (shown(el) && !seen.has(el) && !sideways.has(el)) found.add(`${figure.dataset.demo}: ${el.tagName.toLowerCase()} “${el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 30)}” never seen uncovered`);
      }
      return { covered: [...found], clipped: [...cut] };
    });
    expect(covered, `covered at ${size.width}×${size.height}`).toEqual([]);
    expect(clipped, `cut off at ${size.width}×${size.height}`).toEqual([]);
  }
});
