// The article's entry: the text and its equations are already in the HTML; this small script only
// mounts each demo when it comes near the viewport (three.js and the demo's code load then).
import { keyboardScrollable } from '../dom/dom.ts';

const figures = [...document.querySelectorAll<HTMLElement>('figure.demo[data-demo]')];
const search = new URLSearchParams(location.search);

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

// Wide display equations scroll in their own box; such a box takes a tab stop while it overflows.
if ('ResizeObserver' in window) for (const eq of document.querySelectorAll<HTMLElement>('.eq')) keyboardScrollable(eq);

/** Starts watching once the page has loaded, so that the text paints before any demo's code runs. */
function watch(): void {
  if (!('IntersectionObserver' in window)) {
    for (const f of figures) mount(f);
    return;
  }
  const observer = new IntersectionObserver(
    (entries) => {
      for (const entry of entries) {
        if (!entry.isIntersecting) continue;
        observer.unobserve(entry.target);
        mount(entry.target as HTMLElement);
      }
    },
    { rootMargin: '400px 0px' },
  );
  for (const f of figures) observer.observe(f);
  // A figure passed while the page was busy (mounting another demo) may never be seen
  // intersecting; on the next quiet frame, mount whatever is within a screen of the viewport. (A jump
  // to a link far down mounts the demos there, not every demo above them.)
  let scheduled = false;
  const catchUp = (): void => {
    scheduled = false;
    for (const f of figures) {
      const r = f.getBoundingClientRect();
      if (f.dataset.mountStarted || r.top > innerHeight + 400 || r.bottom < -innerHeight - 400) continue;
      observer.unobserve(f);
      mount(f);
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

if (document.readyState === 'complete') watch();
else window.addEventListener('load', watch, { once: true });

export {};
