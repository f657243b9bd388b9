// What the smoke suite asks of a page, the same in each engine: functions that run in the page (each
// self-contained: it is sent to the browser as text) and the reading of a screenshot's pixels.
import type { Shot } from '../e2e/fixtures/pixels.ts';
import type { Box, Engine } from './engines.ts';

declare global {
  interface Window {
    /** Kept by probe.js, which the suite's server puts into every page. */
    __engineErrors?: string[];
  }
}

/** In the page: the errors the probe kept so far (a note if the probe is missing: then nothing was watched). */
export function pageErrors(): string[] {
  return window.__engineErrors ?? ['the error probe did not run in this page'];
}

/**
 * In the page: true once the demo is mounted and its view has drawn a frame, or shown its no-WebGL notice, or
 * is hidden (errata has no view).
 */
export function embedReady(): boolean {
  const box = document.querySelector<HTMLElement>('figure.demo--mounted .demo-view');
  if (!box) return false;
  if (box.hidden || box.querySelector('.view-fallback')) return true;
  return !!box.querySelector('[data-pane]') && (window.__quaternionExplainer?.stats().frames ?? 0) > 0;
}

/** Polls `fn` in the page every 100 ms until it is truthy; fails with `what` after `ms`. */
export async function waitInPage<A extends unknown[]>(engine: Engine, what: string, ms: number, fn: (...args: A) => unknown, ...args: A): Promise<void> {
  const deadline = Date.now() + ms;
  while (!(await engine.run(fn, ...args))) {
    if (Date.now() > deadline) throw new Error(`${engine.name}: ${what} (not within ${ms} ms)`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

/** In the page: waits for two animation frames (what was asked to be drawn is drawn). */
export function twoFrames(): Promise<boolean> {
  return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve(true))));
}

/** In the page: the size of the first `count` inline ½s' digits against their formula's, as set (computed). */
export function halfSizes(count: number): number[] {
  const halves = [...document.querySelectorAll('p math.tex:not([display="block"]) mfrac')].filter((f) => f.textContent === '12').slice(0, count);
  const size = (e: Element) => parseFloat(getComputedStyle(e).fontSize);
  return halves.map((f) => size(f.firstElementChild!) / size(f.closest('math')!));
}

/**
 * In the page: brings the first inline ½ to the middle of the window, again until it stays there (a section laid out
 * and a demo mounted as they come near move it); its box (3 px taller each way, for ink past it) and its line's height.
 */
export async function firstHalfOnScreen(): Promise<{ box: Box; line: number }> {
  const f = [...document.querySelectorAll('p math.tex:not([display="block"]) mfrac')].find((e) => e.textContent === '12')!;
  const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  let r = f.getBoundingClientRect();
  for (let i = 0; i < 40; i++) {
    f.scrollIntoView({ block: 'center' });
    await frames();
    await new Promise((done) => setTimeout(done, 100));
    const now = f.getBoundingClientRect();
    const quiet = !document.querySelector('figure.demo[aria-busy="true"]');
    if (quiet && Math.abs(now.top - r.top) < 1 && now.top > 0 && now.bottom < innerHeight) break;
    r = now;
  }
  r = f.getBoundingClientRect();
  return { box: { x: r.left, y: r.top - 3, width: r.width, height: r.height + 6 }, line: parseFloat(getComputedStyle(f.closest('p')!).lineHeight) };
}

/** In the page: the top of figure #demo-<id> against the window's, and whether it and every demo above it are mounted. */
export function landing(id: string): { top: number; settled: boolean } {
  const figure = document.getElementById(`demo-${id}`)!;
  const above = [...document.querySelectorAll('figure.demo')].filter((f) => f.compareDocumentPosition(figure) & Node.DOCUMENT_POSITION_FOLLOWING);
  const busy = [figure, ...above].some((f) => f.getAttribute('aria-busy') === 'true');
  return { top: Math.round(figure.getBoundingClientRect().top), settled: figure.classList.contains('demo--mounted') && !busy };
}

/** In the page: the 3D views on screen (inside their 1 px border), and the captions set over them, in CSS pixels. */
export function panesOnScreen(): { key: string; box: Box; masks: Box[] }[] {
  const box = (r: DOMRect, inset: number) => ({ x: r.left + inset, y: r.top + inset, width: r.width - 2 * inset, height: r.height - 2 * inset });
  return [...document.querySelectorAll<HTMLElement>('[data-pane]')]
    .filter((el) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.top >= 0 && r.bottom <= innerHeight;
    })
    .map((el) => ({
      key: `${el.closest('figure')!.getAttribute('data-demo')}/${el.dataset.pane}`,
      box: box(el.getBoundingClientRect(), 3),
      masks: [...el.parentElement!.querySelectorAll('.pane-caption')].map((c) => box(c.getBoundingClientRect(), -2)),
    }));
}

/**
 * The pixels of `box` (page coordinates) in the picture, less `masks`, that differ clearly from the box's most
 * common colour, its background: how many there are of those looked at, and the rows from the first to the last.
 */
function inkIn({ img, ox, oy }: Shot, box: Box, masks: readonly Box[] = []): { ink: number; total: number; top: number; bottom: number } {
  const inside = (b: Box, x: number, y: number) => x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height;
  const x0 = Math.max(ox, Math.ceil(box.x));
  const x1 = Math.min(ox + img.width, box.x + box.width);
  const y0 = Math.max(oy, Math.ceil(box.y));
  const y1 = Math.min(oy + img.height, box.y + box.height);
  const rgb = (x: number, y: number) => {
    const i = ((y - oy) * img.width + (x - ox)) * 4;
    return (img.data[i]! << 16) | (img.data[i + 1]! << 8) | img.data[i + 2]!;
  };
  const counts = new Map<number, number>();
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) if (!masks.some((m) => inside(m, x, y))) counts.set(rgb(x, y), (counts.get(rgb(x, y)) ?? 0) + 1);
  const background = [...counts].sort((a, b) => b[1] - a[1])[0]?.[0] ?? 0;
  const channel = (p: number, shift: number) => (p >> shift) & 255;
  const far = (p: number) => Math.hypot(channel(p, 16) - channel(background, 16), channel(p, 8) - channel(background, 8), channel(p, 0) - channel(background, 0)) > 48;
  const inks = new Set([...counts.keys()].filter(far));
  let ink = 0;
  let top = Infinity;
  let bottom = -Infinity;
  for (const colour of inks) ink += counts.get(colour)!;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      if (!inks.has(rgb(x, y)) || masks.some((m) => inside(m, x, y))) continue;
      top = Math.min(top, y);
      bottom = Math.max(bottom, y);
      break;
    }
  }
  return { ink, total: [...counts.values()].reduce((a, b) => a + b, 0), top, bottom };
}

/** The share of a view's pixels (captions left out) drawn: 0 on a blank view (the shared canvas is transparent, so it shows the page). */
export function drawnShare(shot: Shot, box: Box, masks: readonly Box[]): number {
  const { ink, total } = inkIn(shot, box, masks);
  return total ? ink / total : 0;
}

/** The height of the ink in `box` of the picture, from its top row to its bottom row. */
export function inkHeight(shot: Shot, box: Box): number {
  const { top, bottom } = inkIn(shot, box);
  return bottom >= top ? bottom - top + 1 : 0;
}

/** Each view on screen and the share of its pixels drawn, from one picture of the window's part that holds them. */
export async function viewsDrawn(engine: Engine): Promise<{ key: string; share: number }[]> {
  const panes = await engine.run(panesOnScreen);
  if (!panes.length) return [];
  const left = Math.min(...panes.map((p) => p.box.x));
  const top = Math.min(...panes.map((p) => p.box.y));
  const right = Math.max(...panes.map((p) => p.box.x + p.box.width));
  const bottom = Math.max(...panes.map((p) => p.box.y + p.box.height));
  const shot = await engine.screenshot({ x: left, y: top, width: right - left, height: bottom - top });
  return panes.map((p) => ({ key: p.key, share: drawnShare(shot, p.box, p.masks) }));
}

/** In the page: the text of the demo's readouts (their live equations with their TeX). */
export function readoutText(): string {
  return document.querySelector('.demo-readouts')?.textContent ?? '';
}

/**
 * In the page: marks the first slider that can go one step up (not at its maximum) with data-engine-slider, and
 * gives its value, or null if there is none.
 */
export function markSlider(): string | null {
  const slider = [...document.querySelectorAll<HTMLInputElement>('input[type="range"]')].find((s) => Number(s.value) < Number(s.max));
  slider?.setAttribute('data-engine-slider', '');
  return slider?.value ?? null;
}

/** In the page: true once the readouts' text differs from `before`. */
export function readoutChanged(before: string): boolean {
  return (document.querySelector('.demo-readouts')?.textContent ?? '') !== before;
}
