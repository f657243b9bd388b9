// The article's entry: the text and its equations are already in the HTML; this small script only
// mounts each demo when it comes near the viewport (three.js and the demo's code load then), fills the
// questions under it (their part's code loads then, src/pages/questions-page.ts), keeps
// the target of a link into the page at the top while the demos around it mount, and runs the table
// of contents.
import { keyboardScrollable, measureScrollable } from '../dom/dom.ts';
import { buildDisplayControls, startDisplay } from '../ui/display.ts';
import { progressSummary } from './progress-summary.ts';
import { contents } from './toc.ts';

const figures = [...document.querySelectorAll<HTMLElement>('figure.demo[data-demo]')];
const questionBlocks = [...document.querySelectorAll<HTMLElement>('section.questions[data-questions-for]')];
const search = new URLSearchParams(location.search);
const displayProblem = startDisplay(search);
document.querySelector('.site-header')?.append(buildDisplayControls(displayProblem));

/**
 * Marks a block of questions as growing until `filled` settles and two frames more have been laid out: main.css keeps
 * the browser's scroll anchoring off it meanwhile (it would keep the block's own top in place, and all after it would
 * move down by as much as it grew: 674 px under a block across the window's top).
 */
function growing(element: HTMLElement, filled: Promise<unknown>): void {
  element.dataset.growing = '';
  const done = (): void => void requestAnimationFrame(() => requestAnimationFrame(() => delete element.dataset.growing));
  filled.then(done, done);
}

function mount(figure: HTMLElement): void {
  if (figure.dataset.mountStarted) return;
  figure.dataset.mountStarted = 'true';
  const id = figure.dataset.demo ?? '';
  figure.setAttribute('aria-busy', 'true');
  import('./mount.ts')
    .then(({ mountById }) => mountById(figure, id, { mode: 'article', search }))
    .catch((err: unknown) => {
      const p = document.createElement('p');
      p.className = 'notice notice-warn';
      p.textContent = `This demo could not be loaded: ${err instanceof Error ? err.message : String(err)}`;
      figure.append(p);
    })
    .finally(() => figure.removeAttribute('aria-busy'));
}

/** Fills a block of questions (and mounts the demo it drives, if that has not started). */
function fillQuestions(block: HTMLElement): void {
  if (block.dataset.mountStarted) return;
  block.dataset.mountStarted = 'true';
  const figure = document.getElementById(`demo-${block.dataset.questionsFor ?? ''}`);
  if (figure) mount(figure);
  const filled = import('./questions-page.ts')
    .then(({ fillQuestionBlock }) => fillQuestionBlock(block))
    .catch((err: unknown) => {
      const p = document.createElement('p');
      p.className = 'notice notice-warn';
      p.textContent = `These questions could not be loaded: ${err instanceof Error ? err.message : String(err)}`;
      block.append(p);
      block.removeAttribute('aria-busy');
    });
  growing(block, filled);
}

/** A figure or a block of questions: each starts when it nears the viewport. */
function start(element: HTMLElement): void {
  if (element.matches('section.questions')) fillQuestions(element);
  else mount(element);
}

// Wide display equations scroll in their own box; such a box takes a tab stop while it overflows. A box in a section
// the browser has not laid out yet (content-visibility) is measured once the page is idle, so that every box that
// scrolls has its tab stop from the start, not only once the reader reaches it.
const equations = 'ResizeObserver' in window ? [...document.querySelectorAll<HTMLElement>('.eq')] : [];
for (const eq of equations) keyboardScrollable(eq);
function measureEquations(): void {
  for (const eq of equations) measureScrollable(eq);
}

/** Starts watching once the page has loaded, so that the text paints before any demo's code runs. */
function watch(): void {
  const watched = [...figures, ...questionBlocks];
  if (!('IntersectionObserver' in window)) {
    for (const f of watched) start(f);
    return;
  }
  const observer = new IntersectionObserver(
    (entries) => {
      for (const entry of entries) {
        if (!entry.isIntersecting) continue;
        observer.unobserve(entry.target);
        start(entry.target as HTMLElement);
      }
    },
    { rootMargin: '400px 0px' },
  );
  for (const f of watched) observer.observe(f);
  // A figure passed while the page was busy (mounting another demo) may never be seen
  // intersecting; on the next quiet frame, mount whatever is within a screen of the viewport. (A jump
  // to a link far down mounts the demos there, not every demo above them.)
  let scheduled = false;
  const catchUp = (): void => {
    scheduled = false;
    for (const f of watched) {
      const r = f.getBoundingClientRect();
      if (f.dataset.mountStarted || r.top > innerHeight + 400 || r.bottom < -innerHeight - 400) continue;
      observer.unobserve(f);
      start(f);
    }
  };
  window.addEventListener(
    'scroll',
    () => {
      if (scheduled) return;
      scheduled = true;
      requestAnimationFrame(catchUp);
    },
    { passive: true },
  );
}

// ---- a jump stays where it lands
// A link into the page (index.html#demo-<id>, the table of contents, a link to a note) puts its target at
// the top of the window; then the demos near it mount, and those above it grow from their placeholders.
// Chromium and Firefox keep the target in place (scroll anchoring); WebKit has none, and the target
// would slide a screen or two down. So the target is put back at the top on every frame in which it has
// moved, until the page has been still for a while, or the reader scrolls (their scroll wins).
const HOLD_QUIET_MS = 1200;
const HOLD_MAX_MS = 12_000;
/** What is still being filled in: a demo mounting, or a block of questions that has started (one not yet started is
 * busy from the start, in the HTML). */
const MOUNTING = 'figure.demo[aria-busy], section.questions[data-mount-started][aria-busy]';
/** The reader's own scrolling; a scroll the page did not cause ends a hold too (see hold). */
const READER_INPUT = ['wheel', 'touchstart', 'keydown', 'pointerdown'] as const;
let endHold: (() => void) | null = null;
let readerMoved = false;
for (const type of READER_INPUT) {
  window.addEventListener(type, () => ((readerMoved = true), endHold?.()), { capture: true, passive: true });
}

/** The element the address's fragment names, if any (a malformed escape in it names none). */
function jumpTarget(): HTMLElement | null {
  try {
    const id = decodeURIComponent(location.hash.slice(1));
    return id ? document.getElementById(id) : null;
  } catch {
    return null;
  }
}

function hold(target: HTMLElement): void {
  endHold?.();
  // Where a jump puts the target: its scroll-margin below the window's top.
  const margin = parseFloat(getComputedStyle(target).scrollMarginTop) || 0;
  const offset = (): number => target.getBoundingClientRect().top - margin;
  const start = performance.now();
  let still = start;
  let y = scrollY;
  // Where the target is in the document: it moves when something above it grows or shrinks.
  let at = offset() + y;
  let frame = 0;
  const end = (): void => {
    cancelAnimationFrame(frame);
    endHold = null;
  };
  endHold = end;
  const check = (now: number): void => {
    const off = offset();
    const atBottom = scrollY + innerHeight >= document.documentElement.scrollHeight - 1;
    // The window scrolled while the target stayed where it was in the document: someone else scrolled (a scrollbar,
    // a script). When the target moved too, the scroll was the browser's anchoring, which may have kept another element
    // in place, or fallen short when a slow frame brought several changes at once: held on.
    if (scrollY !== y && Math.abs(off) > 1 && Math.abs(off + scrollY - at) < 1) return end();
    if (Math.abs(off) > 1 && !(off > 0 && atBottom)) {
      window.scrollTo(scrollX, scrollY + off);
      still = now;
    }
    y = scrollY;
    at = offset() + y;
    // A demo or a block of questions still being filled will grow: on a busy machine the next one may start more
    // than a quiet spell after the last one ended, so the quiet spell counts only while none is.
    const busy = document.querySelector(MOUNTING) !== null;
    if ((!busy && now - still > HOLD_QUIET_MS) || now - start > HOLD_MAX_MS) return end();
    frame = requestAnimationFrame(check);
  };
  frame = requestAnimationFrame(check);
}

/** Holds the target of the address the page opened with (unless the reader has scrolled since), and of every later jump. */
function holdJumps(): void {
  const target = jumpTarget();
  if (target && !readerMoved) hold(target);
  window.addEventListener('hashchange', () => {
    const next = jumpTarget();
    if (next) hold(next);
  });
}

/** "?" and the intro's Keys button open the list of keys: its code loads then, and decides (src/ui/keys-dialog.ts
 * leaves a "?" typed into a field alone). */
function askForKeys(e: Event): void {
  const wanted = e instanceof KeyboardEvent ? e.key === '?' : e.target instanceof Element && e.target.closest('[data-keys-help]') !== null;
  if (wanted) void import('../ui/keys-dialog.ts').then(({ keysHelp }) => keysHelp(e));
}

contents();
progressSummary();
for (const type of ['keydown', 'click'] as const) document.addEventListener(type, askForKeys);

function begin(): void {
  watch();
  holdJumps();
  if ('requestIdleCallback' in window) requestIdleCallback(measureEquations, { timeout: 2000 });
  else setTimeout(measureEquations, 200);
}

if (document.readyState === 'complete') begin();
else window.addEventListener('load', begin, { once: true });

export {};
