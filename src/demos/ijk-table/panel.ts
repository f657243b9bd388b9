// The table of eq. 4 as buttons (row × column, the row on the left), and the cycle i → j → k → i
// drawn as a small diagram: with the arrows the product is +, against them −.
import type { DemoPanel, PanelTools } from '../contract.ts';
import { h } from '../../dom/dom.ts';
import { UNITS, unitProduct, unitText, type IjkTableOutputs, type IjkTableParams } from './index.ts';
import './style.css';

const SVG = 'http://www.w3.org/2000/svg';

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** The cycle i → j → k → i: three letters on a circle, an arrowhead between each pair. */
function cycleDiagram(): { element: SVGSVGElement; highlight(from: number, to: number, forward: boolean | null): void } {
  const cx = 60;
  const cy = 58;
  const r = 38;
  const at = (deg: number, rr = r): [number, number] => [cx + rr * Math.cos((deg * Math.PI) / 180), cy + rr * Math.sin((deg * Math.PI) / 180)];
  const angles = [-90, 30, 150]; // i at the top, then clockwise j, k (the screen's y points down)
  const root = svg('svg', { viewBox: '0 0 120 116', width: 150, height: 145, role: 'img', class: 'ijk-cycle' });
  root.append(svg('title', {}, 'The cycle i → j → k → i: a product along the arrows is positive (ij = k), against them negative (ji = −k).'));
  root.append(svg('circle', { cx, cy, r, class: 'ijk-cycle-ring' }));
  const arcs: SVGPathElement[] = [];
  for (let n = 0; n < 3; n++) {
    const a0 = angles[n]! + 16;
    const a1 = angles[n]! + 120 - 16;
    const [x0, y0] = at(a0);
    const [x1, y1] = at(a1);
    const arc = svg('path', { d: `M ${x0} ${y0} A ${r} ${r} 0 0 1 ${x1} ${y1}`, class: 'ijk-cycle-arc' });
    arcs.push(arc);
    const mid = angles[n]! + 60;
    const [mx, my] = at(mid);
    // An arrowhead pointing clockwise (the direction of increasing angle on screen).
    const t = ((mid + 90) * Math.PI) / 180;
    const tip: [number, number] = [mx + 6 * Math.cos(t), my + 6 * Math.sin(t)];
    const n1 = t + (Math.PI * 5) / 6;
    const n2 = t - (Math.PI * 5) / 6;
    root.append(
      arc,
      svg('polygon', {
        points: `${tip[0]},${tip[1]} ${tip[0] + 8 * Math.cos(n1)},${tip[1] + 8 * Math.sin(n1)} ${tip[0] + 8 * Math.cos(n2)},${tip[1] + 8 * Math.sin(n2)}`,
        class: 'ijk-cycle-head',
      }),
    );
  }
  (['i', 'j', 'k'] as const).forEach((u, n) => {
    const [x, y] = at(angles[n]!);
    root.append(svg('circle', { cx: x, cy: y, r: 11, class: 'ijk-cycle-dot' }), svg('text', { x, y: y + 5, class: 'ijk-cycle-letter', 'text-anchor': 'middle' }, u));
  });
  return {
    element: root,
    highlight(from, to, forward) {
      arcs.forEach((arc, n) => {
        // Arc n runs from unit n+1 to unit n+2 (cyclically), i.e. i→j, j→k, k→i.
        const a = n + 1;
        const b = ((n + 1) % 3) + 1;
        const on = forward !== null && ((forward && from === a && to === b) || (!forward && from === b && to === a));
        arc.classList.toggle('ijk-cycle-arc--on', on);
        arc.classList.toggle('ijk-cycle-arc--back', on && !forward);
      });
    },
  };
}

export function createPanel(tools: PanelTools<IjkTableParams>): DemoPanel<IjkTableParams, IjkTableOutputs> {
  const buttons = new Map<string, HTMLButtonElement>();
  const head = h('tr', {}, h('td', { class: 'ijk-corner' }, h('span', { class: 'visually-hidden' }, 'row times column'), h('span', { 'aria-hidden': 'true' }, '×')));
  for (const u of UNITS) head.append(h('th', { scope: 'col' }, u));
  const body = h('tbody');
  UNITS.forEach((row, a) => {
    const tr = h('tr', {}, h('th', { scope: 'row' }, row));
    UNITS.forEach((col, b) => {
      const { sign, unit } = unitProduct(a, b);
      const text = unitText(sign, unit);
      const button = h(
        'button',
        { type: 'button', class: `ijk-cell${sign < 0 ? ' ijk-cell--neg' : ''}`, 'aria-pressed': 'false', 'aria-label': `${row} times ${col} is ${text}` },
        text,
      );
      button.addEventListener('click', () => tools.set({ row, col }));
      buttons.set(`${row}${col}`, button);
      tr.append(h('td', {}, button));
    });
    body.append(tr);
  });
  const table = h(
    'table',
    { class: 'ijk-table' },
    h('caption', {}, 'Eq. 4: the row times the column (choose a cell)'),
    h('thead', {}, head),
    body,
  );
  const cycle = cycleDiagram();
  const note = h('p', { class: 'ijk-note' }, 'With the arrows: +. Against them: −.');
  const element = h('div', { class: 'ijk-panel' }, table, h('figure', { class: 'ijk-cycle-box' }, cycle.element, h('figcaption', {}, note)));
  return {
    element,
    update(p, o) {
      for (const [key, b] of buttons) {
        b.setAttribute('aria-pressed', String(key === `${p.row}${p.col}`));
        b.classList.toggle('ijk-cell--reverse', key === `${p.col}${p.row}` && p.row !== p.col);
      }
      const a = UNITS.indexOf(p.row);
      const b = UNITS.indexOf(p.col);
      cycle.highlight(a, b, o.cycle === 'forward' ? true : o.cycle === 'backward' ? false : null);
    },
  };
}
