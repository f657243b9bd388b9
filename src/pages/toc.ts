// The article's table of contents (written at build time from its headings, scripts/prerender.ts): open
// beside the text on a wide screen, folded at the top on a narrow one, and following the reader: the
// section in reading position, and its subsection, are marked (aria-current="location") and the
// section's subsections shown. Reading position is a line a third of the way down the window.
const WIDE = '(min-width: 80rem)';
/** The reading line, in per cent of the window's height from its top. */
const LINE = 33;

interface Section {
  readonly element: HTMLElement;
  readonly item: HTMLLIElement;
  readonly link: HTMLAnchorElement;
  readonly subs: { heading: HTMLElement; link: HTMLAnchorElement }[];
}

function targetOf(link: HTMLAnchorElement): HTMLElement | null {
  return document.getElementById(decodeURIComponent(link.hash.slice(1)));
}

function sectionsOf(list: HTMLElement): Section[] {
  const sections: Section[] = [];
  for (const item of list.querySelectorAll<HTMLLIElement>(':scope > li')) {
    const link = item.querySelector<HTMLAnchorElement>(':scope > a');
    const element = link && targetOf(link);
    if (!link || !element) continue;
    const subs = [...item.querySelectorAll<HTMLAnchorElement>('.toc-sub a')].flatMap((a) => {
      const heading = targetOf(a);
      return heading ? [{ heading, link: a }] : [];
    });
    sections.push({ element, item, link, subs });
  }
  return sections;
}

/** Scrolls the contents' own box (never the page) so that a marked entry is inside it. */
function keepInView(box: HTMLElement, link: HTMLElement): void {
  if (box.scrollHeight <= box.clientHeight) return;
  const b = box.getBoundingClientRect();
  const r = link.getBoundingClientRect();
  if (r.top < b.top) box.scrollTop -= b.top - r.top + 8;
  else if (r.bottom > b.bottom) box.scrollTop += r.bottom - b.bottom + 8;
}

/** Marks the section the reading line is in (from the sections' intersections) and, within it, the last subsection begun. */
function follow(nav: HTMLElement, sections: readonly Section[]): void {
  const crossing = new Set<Element>();
  let marked: HTMLAnchorElement | null = null;
  const mark = (): void => {
    const current = sections.find((s) => crossing.has(s.element));
    for (const s of sections) s.item.classList.toggle('toc-here', s === current);
    // Only the current section is laid out for certain (the others may skip layout: content-visibility),
    // so only its headings are measured.
    const line = (innerHeight * LINE) / 100;
    const sub = current?.subs.filter((s) => s.heading.getBoundingClientRect().top <= line).at(-1);
    const link = sub?.link ?? current?.link ?? null;
    if (link === marked) return;
    marked?.removeAttribute('aria-current');
    link?.setAttribute('aria-current', 'location');
    marked = link;
    if (link) keepInView(nav, link);
  };
  // The band from the line to 1% below it: the one section it crosses (two, for a moment, at a boundary).
  const band = `-${LINE}% 0px -${99 - LINE}% 0px`;
  const onSections = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        if (e.isIntersecting) crossing.add(e.target);
        else crossing.delete(e.target);
      }
      mark();
    },
    { rootMargin: band },
  );
  for (const s of sections) onSections.observe(s.element);
  // A subsection begins when its heading crosses the reading line: the top part of the window, down to it.
  const onHeadings = new IntersectionObserver(mark, { rootMargin: `0px 0px -${100 - LINE}% 0px` });
  for (const s of sections) for (const sub of s.subs) onHeadings.observe(sub.heading);
}

/** Open beside the text on a wide screen; on a narrow one folded, and folded again once an entry is chosen. */
function fold(nav: HTMLElement, details: HTMLDetailsElement): void {
  const wide = matchMedia(WIDE);
  details.open = wide.matches;
  wide.addEventListener('change', () => (details.open = wide.matches));
  // Folding before the jump (a click's default action follows its handlers) keeps the target where the jump puts it.
  nav.addEventListener('click', (e) => {
    if (!wide.matches && e.target instanceof Element && e.target.closest('a')) details.open = false;
  });
}

export function contents(): void {
  const nav = document.querySelector<HTMLElement>('nav.toc');
  const details = nav?.querySelector('details');
  const list = nav?.querySelector<HTMLElement>('.toc-list');
  if (!nav || !details || !list) return;
  fold(nav, details);
  if ('IntersectionObserver' in window) follow(nav, sectionsOf(list));
}
