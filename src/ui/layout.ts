// Puts a mounted demo into its figure: the box for the view, the side column (its parts as the host
// lists them, top to bottom), a panel placed below across the whole demo, the figure's classes, and,
// alone on a page, the demo's own headings. remove() takes all of it away again.
import type { AnyDemo } from '../demos/contract.ts';
import { h } from '../dom/dom.ts';
import type { Page } from './links.ts';
import './phone-layout.css';

export interface DemoLayout {
  /** The box the 3D view goes into. */
  readonly viewBox: HTMLElement;
  remove(): void;
}

type Part = HTMLElement | null | undefined;

export function layOut(container: HTMLElement, demo: AnyDemo, page: Page, side: readonly Part[], below: Part): DemoLayout {
  const viewBox = h('div', { class: 'demo-view' });
  // The view and the side column have a box of their own, which ends where they end: the view sticks (on a wide
  // screen) only within it, so it never slides over a panel placed below.
  const main = h('div', { class: 'demo-main' }, viewBox, h('div', { class: 'demo-side' }, ...side));
  const body = h('div', { class: 'demo-body' }, main, below && h('div', { class: 'demo-below' }, below));
  const classes = ['demo--mounted', `demo--${page}`, ...(demo.layout === 'wide' ? ['demo--wide'] : [])];
  container.classList.add(...classes);
  const heading = ownHeading(container, demo);
  if (heading) container.append(heading);
  container.append(body);
  return {
    viewBox,
    remove() {
      body.remove();
      heading?.remove();
      container.classList.remove(...classes);
    },
  };
}

/**
 * Alone on a page (embed), the demo brings its own headings: the site as h1, the demo as h2, so that
 * a panel's h3 headings nest the same way as in the article (section h2, panel h3).
 */
function ownHeading(container: HTMLElement, demo: AnyDemo): HTMLElement | null {
  if (container.querySelector('.demo-title')) return null;
  return h('div', { class: 'demo-heading' }, h('h1', { class: 'embed-kicker' }, 'Quaternions as a rotation operator: a demo'), h('h2', { class: 'demo-title' }, demo.title));
}
