// Small DOM helpers. Text goes in as text (textContent), never as markup.
type Attrs = Record<string, string | number | boolean | undefined>;

/** Creates an element with attributes (false/undefined are left out) and children (strings become text). */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string | null | undefined | false)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

let counter = 0;
/** A page-unique id with a readable stem. */
export function uid(stem: string): string {
  counter += 1;
  return `${stem.replace(/[^a-z0-9-]/gi, '-')}-${counter}`;
}

const claimed = new Set<string>();
/**
 * A page-unique stem for a mounted demo's element ids: its own id while it is mounted once (so a
 * remount reuses the same ids and radio-group names), with a number only for a second copy.
 */
export function claimStem(base: string): { stem: string; release: () => void } {
  const clean = base.replace(/[^a-z0-9-]/gi, '-');
  let stem = clean;
  for (let n = 2; claimed.has(stem); n++) stem = `${clean}-${n}`;
  claimed.add(stem);
  return { stem, release: () => claimed.delete(stem) };
}

/** Calls fn at most once per animation frame, with the latest arguments. */
export function perFrame<A extends unknown[]>(fn: (...args: A) => void): (...args: A) => void {
  let pending: A | null = null;
  return (...args: A) => {
    const first = pending === null;
    pending = args;
    if (!first) return;
    requestAnimationFrame(() => {
      const a = pending as A;
      pending = null;
      fn(...a);
    });
  };
}

/** Calls fn once the calls have paused for `ms` milliseconds. */
export function debounce<A extends unknown[]>(fn: (...args: A) => void, ms: number): ((...args: A) => void) & { flush(): void } {
  let timer: ReturnType<typeof setTimeout> | undefined;
  let last: A | null = null;
  const run = (): void => {
    timer = undefined;
    if (last) fn(...last);
    last = null;
  };
  const wrapped = (...args: A): void => {
    last = args;
    if (timer !== undefined) clearTimeout(timer);
    timer = setTimeout(run, ms);
  };
  wrapped.flush = () => {
    if (timer !== undefined) clearTimeout(timer);
    run();
  };
  return wrapped;
}

export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

let overflowWatcher: ResizeObserver | null = null;
let contentWatcher: MutationObserver | null = null;
const scrollBoxes = new WeakMap<Element, string>();

/** Says on the box which of its sides hides more of its content (data-more="left right", or none), for the fade and
 * the hint that show a reader it scrolls (main.css). Changes no size, so it may run in the ResizeObserver's turn. */
function markHiddenSides(box: HTMLElement): void {
  const hidden = box.scrollWidth - box.clientWidth;
  const sides = [box.scrollLeft > 1 ? 'left' : '', hidden - box.scrollLeft > 1 ? 'right' : ''].filter(Boolean).join(' ');
  if (sides) box.dataset.more = sides;
  else delete box.dataset.more;
}

/** Gives a box made by keyboardScrollable its tab stop (and name) if its content runs past it now, or takes the stop
 * away; marks its hidden sides. Measuring a box in a section the browser skips lays that section out. */
export function measureScrollable(box: HTMLElement): void {
  const label = scrollBoxes.get(box);
  if (label === undefined) return;
  markHiddenSides(box);
  if (box.scrollWidth > box.clientWidth + 1) {
    box.tabIndex = 0;
    if (!box.hasAttribute('role')) box.setAttribute('role', 'group');
    if (!box.hasAttribute('aria-label')) box.setAttribute('aria-label', label);
  } else {
    box.removeAttribute('tabindex');
  }
}

/**
 * Makes a box that scrolls sideways (a wide equation) reachable from the keyboard, and visibly so: it takes a tab
 * stop only while its content is wider than it is, and says which side hides more (markHiddenSides). Checked when the
 * box is resized or scrolled and when anything inside it changes (a live equation typeset anew), just after the
 * ResizeObserver's turn, without forcing a layout. While it scrolls it is a group named by `label`.
 */
export function keyboardScrollable<T extends HTMLElement>(el: T, label = 'Wide formula: scroll sideways'): T {
  // The boxes are measured in a task just after the observer's turn, not in it: there WebKit lays the page out again
  // for a read of scrollWidth, and a section it had skipped (content-visibility) laid out then ends the turn with an
  // uncaught "ResizeObserver loop completed with undelivered notifications" (a link to a demo, in WebKitGTK 2.50).
  // The task still runs before the next frame.
  overflowWatcher ??= new ResizeObserver((entries) => setTimeout(() => {
    for (const entry of entries) {
      const box = entry.target as HTMLElement;
      // A box off screen in a section the browser skips (content-visibility: auto) is reported with no size: keep
      // what it was found to be when last laid out (a tool that measures it lays it out and finds it overflowing).
      if (entry.contentRect.width === 0 && entry.contentRect.height === 0) continue;
      measureScrollable(box);
    }
  }));
  // Observing again makes the ResizeObserver report the box once more, on the next frame.
  contentWatcher ??= new MutationObserver((records) => {
    const boxes = new Set<Element>();
    for (const r of records) {
      let node: Node | null = r.target;
      while (node && !(node instanceof Element && scrollBoxes.has(node))) node = node.parentNode;
      if (node) boxes.add(node);
    }
    for (const box of boxes) {
      overflowWatcher!.unobserve(box);
      overflowWatcher!.observe(box);
    }
  });
  scrollBoxes.set(el, label);
  el.addEventListener('scroll', () => markHiddenSides(el), { passive: true });
  overflowWatcher.observe(el);
  contentWatcher.observe(el, { childList: true, subtree: true, characterData: true });
  return el;
}
