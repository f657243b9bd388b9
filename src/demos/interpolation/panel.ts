// The interpolation panel: a plot of angular speed (degrees of turn per unit of t) against t for the
// three methods, with a marker at the current t, and a table of the same numbers. Built with DOM
// calls (createElementNS for the SVG), never from markup strings.
import { h, keyboardScrollable, uid } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num } from '../common/format.ts';
import { arcNote, METHOD_NAMES, METHODS, SPEED_SAMPLES, speedOf, type InterpolationOutputs, type InterpolationParams, type Method } from './index.ts';
import './style.css';

const SVG_NS = 'http://www.w3.org/2000/svg';
const W = 440;
const H = 240;
const M = { left: 60, right: 58, top: 14, bottom: 40 };

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}, text?: string): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** A round top for the speed axis (at least x) and a tick step that gives four or five ticks. */
export function niceTop(x: number): { top: number; step: number } {
  const target = Math.max(x, 1);
  const rough = target / 4;
  const mag = 10 ** Math.floor(Math.log10(rough));
  const step = ([1, 2, 2.5, 5, 10].find((f) => f * mag >= rough) ?? 10) * mag;
  return { top: Math.ceil(target / step - 1e-9) * step, step };
}

/** Spread of a speed curve: (max − min) / mean, 0 for a flat one. */
export function spread(values: readonly number[]): { min: number; max: number; mean: number; spread: number } {
  let min = Infinity;
  let max = -Infinity;
  let sum = 0;
  for (const v of values) {
    min = Math.min(min, v);
    max = Math.max(max, v);
    sum += v;
  }
  const mean = sum / values.length;
  return { min, max, mean, spread: mean > 1e-9 ? (max - min) / mean : 0 };
}

export function createPanel(_tools: PanelTools<InterpolationParams>): DemoPanel<InterpolationParams, InterpolationOutputs> {
  const titleId = uid('interpolation-plot-title');
  const title = svg('title', { id: titleId });
  const plot = svg('svg', { class: 'ip-plot', viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': titleId, preserveAspectRatio: 'xMidYMid meet' });
  plot.append(title);
  const x0 = M.left;
  const x1 = W - M.right;
  const y0 = H - M.bottom;
  const y1 = M.top;
  const sx = (t: number): number => x0 + t * (x1 - x0);

  const grid = svg('g', { class: 'ip-grid' });
  const axesG = svg('g', { class: 'ip-axes' });
  axesG.append(svg('line', { x1: x0, y1: y0, x2: x1, y2: y0 }), svg('line', { x1: x0, y1: y0, x2: x0, y2: y1 }));
  for (const t of [0, 0.25, 0.5, 0.75, 1]) {
    axesG.append(svg('line', { x1: sx(t), y1: y0, x2: sx(t), y2: y0 + 5 }));
    axesG.append(svg('text', { x: sx(t), y: y0 + 19, 'text-anchor': 'middle' }, num(t, 2)));
  }
  axesG.append(svg('text', { x: (x0 + x1) / 2, y: H - 4, 'text-anchor': 'middle', class: 'ip-axis-title' }, 't'));
  const yTitle = svg('text', { x: 12, y: (y0 + y1) / 2, 'text-anchor': 'middle', class: 'ip-axis-title', transform: `rotate(-90 12 ${(y0 + y1) / 2})` }, 'speed (° per unit t)');
  axesG.append(yTitle);
  const now = svg('line', { class: 'ip-now', y1: y0, y2: y1 });
  plot.append(grid, axesG, now);

  const curves = new Map<Method, { line: SVGPolylineElement; dot: SVGCircleElement; label: SVGTextElement }>();
  // Drawn Euler first and slerp last, so slerp's line is on top where they coincide.
  for (const m of METHODS) {
    const line = svg('polyline', { class: `ip-curve ip-${m}`, 'data-method': m, fill: 'none' });
    const dot = svg('circle', { class: `ip-dot ip-${m}`, r: 4.5 });
    const label = svg('text', { class: `ip-label ip-${m}`, x: x1 + 8 });
    curves.set(m, { line, dot, label });
    plot.append(line);
  }
  for (const c of curves.values()) plot.append(c.dot, c.label);

  const table = h('table', { class: 'ip-table' });
  table.append(
    h(
      'thead',
      {},
      h('tr', {}, h('th', { scope: 'col' }, 'Method'), h('th', { scope: 'col' }, 'Speed now'), h('th', { scope: 'col' }, 'Slowest'), h('th', { scope: 'col' }, 'Fastest'), h('th', { scope: 'col' }, 'Spread')),
    ),
  );
  const tbody = h('tbody');
  const cells = new Map<Method, HTMLTableCellElement[]>();
  for (const m of [...METHODS].reverse()) {
    const tds = [0, 1, 2, 3].map(() => h('td'));
    cells.set(m, tds);
    tbody.append(h('tr', { 'data-method': m }, h('th', { scope: 'row' }, h('span', { class: `ip-swatch ip-${m}`, 'aria-hidden': 'true' }), METHOD_NAMES[m]), ...tds));
  }
  table.append(tbody);

  const note = h('p', { class: 'ip-note' });
  const element = h(
    'div',
    { class: 'ip-panel' },
    h('p', { class: 'ip-heading' }, 'Angular speed of the aircraft against t'),
    plot,
    keyboardScrollable(h('div', { class: 'ip-table-box' }, table), 'Speeds of the three methods: scroll sideways'),
    note,
  );

  return {
    element,
    placement: 'side',
    update(p, o) {
      const stats = new Map(METHODS.map((m) => [m, spread(speedOf(o, m))] as const));
      const peak = Math.max(...[...stats.values()].map((s) => s.max));
      const { top, step } = niceTop(peak * 1.05);
      const sy = (v: number): number => y0 - (v / top) * (y0 - y1);
      grid.replaceChildren();
      for (let v = 0; v <= top + 1e-9; v += step) {
        grid.append(svg('line', { x1: x0, y1: sy(v), x2: x1, y2: sy(v) }));
        grid.append(svg('text', { x: x0 - 6, y: sy(v) + 4, 'text-anchor': 'end' }, `${num(v, 0)}°`));
      }
      now.setAttribute('x1', String(sx(p.t)));
      now.setAttribute('x2', String(sx(p.t)));
      const idx = Math.min(SPEED_SAMPLES - 1, Math.floor(p.t * SPEED_SAMPLES));
      const ends: { m: Method; y: number }[] = [];
      for (const m of METHODS) {
        const c = curves.get(m)!;
        const values = speedOf(o, m);
        c.line.setAttribute('points', values.map((v, i) => `${sx((i + 0.5) / values.length).toFixed(2)},${sy(v).toFixed(2)}`).join(' '));
        c.line.classList.toggle('ip-chosen', p.method === m);
        c.dot.setAttribute('cx', String(sx(p.t)));
        c.dot.setAttribute('cy', String(sy(values[idx]!)));
        ends.push({ m, y: sy(values[values.length - 1]!) });
      }
      // End labels, pushed apart so that they never overlap.
      ends.sort((a, b) => a.y - b.y);
      for (let i = 1; i < ends.length; i++) ends[i]!.y = Math.max(ends[i]!.y, ends[i - 1]!.y + 15);
      for (const e of ends) {
        const label = curves.get(e.m)!.label;
        label.setAttribute('y', String(e.y + 4));
        label.textContent = e.m === 'euler' ? 'Euler' : METHOD_NAMES[e.m];
      }
      for (const m of METHODS) {
        const s = stats.get(m)!;
        const [nowCell, minCell, maxCell, spreadCell] = cells.get(m)!;
        nowCell!.textContent = `${num(speedOf(o, m)[idx]!, 1)}°`;
        minCell!.textContent = `${num(s.min, 1)}°`;
        maxCell!.textContent = `${num(s.max, 1)}°`;
        spreadCell!.textContent = `${num(s.spread * 100, 2)}\u00a0%`;
      }
      const sl = stats.get('slerp')!;
      const nl = stats.get('nlerp')!;
      const eu = stats.get('euler')!;
      title.textContent =
        `Angular speed against t. slerp: flat at ${num(sl.mean, 1)}° per unit t. ` +
        `nlerp: from ${num(nl.min, 1)}° to ${num(nl.max, 1)}°. Euler angles: from ${num(eu.min, 1)}° to ${num(eu.max, 1)}°.`;
      note.textContent = arcNote(o);
    },
  };
}
