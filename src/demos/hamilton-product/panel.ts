// PQ and QP side by side, each split into its scalar and vector parts with the numbers put in
// (eq. 6), their difference 2 p⃗×q⃗, and, on request, all sixteen terms of eq. 5 (Table 2).
import type { Quat, Vec3 } from '../../math/index.ts';
import { multiply } from '../../math/index.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, texNum, texQuat, texVec } from '../common/format.ts';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import { renderTex } from '../../tex/index.ts';
import type { HamiltonProductOutputs, HamiltonProductParams } from './index.ts';
import './style.css';

const UNITS = ['', 'i', 'j', 'k'];
const BASIS: readonly Quat[] = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

function paren(x: number): string {
  const t = texNum(x);
  return t.startsWith('-') ? `(${t})` : t;
}


interface Side {
  element: HTMLElement;
  update(a0: number, av: Vec3, b0: number, bv: Vec3, dot: number, crossAB: Vec3, result: Quat): void;
}

/** One column: XY = x0y0 − x⃗·y⃗ + x0y⃗ + y0x⃗ + x⃗×y⃗, for (X, Y) = (P, Q) or (Q, P). */
function side(x: 'p' | 'q', y: 'p' | 'q'): Side {
  const X = x.toUpperCase();
  const Y = y.toUpperCase();
  const formula = keyboardScrollable(h('div', { class: 'hp-line' }));
  renderTex(formula, `${X}${Y} = ${x}_0${y}_0 - \\vec ${x}\\cdot\\vec ${y} + ${x}_0\\vec ${y} + ${y}_0\\vec ${x} + \\vec ${x}\\times\\vec ${y}`);
  const scalar = keyboardScrollable(h('div', { class: 'hp-line' }));
  const vector = keyboardScrollable(h('div', { class: 'hp-line' }));
  const result = keyboardScrollable(h('div', { class: 'hp-line hp-result' }));
  const element = h(
    'section',
    { class: 'hp-side', 'aria-label': `The product ${X}${Y}` },
    h('p', { class: 'hp-title' }, `${X}${Y}`),
    formula,
    h('p', { class: 'hp-part' }, 'Scalar part'),
    scalar,
    h('p', { class: 'hp-part' }, 'Vector part'),
    vector,
    result,
  );
  return {
    element,
    update(a0, av, b0, bv, dot, crossAB, r) {
      renderTex(scalar, `${x}_0${y}_0 - \\vec ${x}\\cdot\\vec ${y} = ${paren(a0)} \\cdot ${paren(b0)} - ${paren(dot)} = ${texNum(r[0])}`);
      renderTex(
        vector,
        `${x}_0\\vec ${y} + ${y}_0\\vec ${x} + \\vec ${x}\\times\\vec ${y} = ${paren(a0)}\\,${texVec(bv)} + ${paren(b0)}\\,${texVec(av)} + ${texVec(crossAB)} = ${texVec([r[1], r[2], r[3]])}`,
      );
      renderTex(result, `${X}${Y} = ${texQuat(r)}`);
    },
  };
}

/** Eq. 5 / Table 2: the sixteen products p_a q_b with their units resolved, and the sum per unit. */
function sixteen(): { element: HTMLElement; update(p: Quat, q: Quat): void } {
  const box = keyboardScrollable(h('div', { class: 'hp-sixteen' }));
  const details = h('details', { class: 'hp-details' }, h('summary', {}, 'All sixteen terms of eq. 5 (Table 2)'), box);
  let last: { p: Quat; q: Quat } | null = null;
  const render = (): void => {
    if (!details.open || !last) return;
    const { p, q } = last;
    const head = h('tr', {}, h('td', {}));
    for (let b = 0; b < 4; b++) head.append(h('th', { scope: 'col' }, `q${'₀₁₂₃'[b]}${UNITS[b]} = ${num(q[b]!)}${UNITS[b]}`));
    const rows: HTMLElement[] = [];
    const sums: number[][] = [[], [], [], []];
    for (let a = 0; a < 4; a++) {
      const tr = h('tr', {}, h('th', { scope: 'row' }, `p${'₀₁₂₃'[a]}${UNITS[a]} = ${num(p[a]!)}${UNITS[a]}`));
      for (let b = 0; b < 4; b++) {
        const u = multiply(BASIS[a]!, BASIS[b]!);
        const unit = u.findIndex((v) => v !== 0);
        const sign = u[unit]!;
        const value = sign * p[a]! * q[b]!;
        sums[unit]!.push(value);
        const unitsName = a === 0 ? UNITS[b] || '1' : b === 0 ? UNITS[a] : a === b ? `${UNITS[a]}²` : `${UNITS[a]}${UNITS[b]}`;
        const resolved = `${sign < 0 ? '−' : ''}${UNITS[unit] || '1'}`;
        tr.append(
          h(
            'td',
            {},
            h('span', { class: 'hp-unit' }, unitsName === resolved ? resolved : `${unitsName} = ${resolved}`),
            h('span', { class: 'hp-val' }, `${num(value)}${UNITS[unit]}`),
          ),
        );
      }
      rows.push(tr);
    }
    const lines = sums.map((vals, unit) => {
      const terms = vals.map((v, n) => (n === 0 ? num(v) : v < 0 ? ` − ${num(-v)}` : ` + ${num(v)}`)).join('');
      const total = vals.reduce((s, v) => s + v, 0);
      return h('p', { class: 'hp-sum' }, `${unit === 0 ? 'Real part' : `${UNITS[unit]} part`}: ${terms} = ${num(total)}`);
    });
    box.replaceChildren(
      h('table', { class: 'hp-grid' }, h('caption', {}, 'Each part of P (row) times each part of Q (column), the units multiplied by eq. 4'), h('thead', {}, head), h('tbody', {}, ...rows)),
      ...lines,
    );
  };
  details.addEventListener('toggle', render);
  return {
    element: details,
    update(p, q) {
      last = { p, q };
      render();
    },
  };
}

export function createPanel(_tools: PanelTools<HamiltonProductParams>): DemoPanel<HamiltonProductParams, HamiltonProductOutputs> {
  const pq = side('p', 'q');
  const qp = side('q', 'p');
  const difference = keyboardScrollable(h('div', { class: 'hp-line hp-difference' }));
  const note = h('p', { class: 'hp-note' });
  const terms = sixteen();
  const element = h(
    'div',
    { class: 'hp-panel' },
    h('div', { class: 'hp-sides' }, pq.element, qp.element),
    h('div', { class: 'hp-diff-box' }, difference, note),
    terms.element,
  );
  return {
    element,
    placement: 'below',
    update(p, o) {
      pq.update(p.p[0], o.pv, p.q[0], o.qv, o.dot, o.pxq, o.pq);
      qp.update(p.q[0], o.qv, p.p[0], o.pv, o.dot, o.qxp, o.qp);
      renderTex(
        difference,
        `PQ - QP = \\vec p\\times\\vec q - \\vec q\\times\\vec p = 2\\,\\vec p\\times\\vec q = 2\\,${texVec(o.pxq)} = ${texQuat(o.difference)}`,
      );
      note.textContent = o.commute
        ? 'The cross product is zero here, so the two orders give the same quaternion.'
        : 'Everything else is the same in both orders: p₀q₀ = q₀p₀, p⃗·q⃗ = q⃗·p⃗, and p₀q⃗ + q₀p⃗ is symmetric. Only the cross product changes sign.';
      terms.update(p.p, p.q);
    },
  };
}
