// Table 1 worked as the reader would on paper: the grid of partial products (each unit product
// resolved by the rule in force), the terms collected unit by unit in the paper's order, and the two
// sides of the modulus law with every square written out. Plain text, so it reads exactly as shown.
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num } from '../common/format.ts';
import { numSci } from '../common/numbers.ts';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import { factors, lawSides, polyWords, verdictWords, type TripletModulusOutputs, type TripletModulusParams } from './index.ts';
import { expand, UNIT_NAMES, type Rule, type Term } from './terms.ts';
import './style.css';

/** Formula text with the units i, j, k and the letter z set in italics (as <var>). */
function formula(text: string): Node[] {
  return text.split(/([ijkz])/).filter((s) => s !== '').map((s) => (/^[ijkz]$/.test(s) ? h('var', {}, s) : document.createTextNode(s)));
}

function line(cls: string, text: string): HTMLElement {
  return h('p', { class: cls }, ...formula(text));
}

/** A coefficient and its unit: "−4", "3i", "−k", "0". */
function part(x: number, unit: number): string {
  if (unit === 0) return num(x);
  const r = Number(x.toFixed(3));
  if (r === 1) return UNIT_NAMES[unit]!;
  if (r === -1) return `−${UNIT_NAMES[unit]}`;
  return `${num(x)}${UNIT_NAMES[unit]}`;
}

/** Terms added one after another: "−4 − 6 − 42 + 14 + 18". */
function sumText(values: readonly number[]): string {
  return values
    .map((v, i) => {
      const s = num(Math.abs(v));
      if (i === 0) return num(v);
      return v < 0 && s !== '0' ? ` − ${s}` : ` + ${s}`;
    })
    .join('');
}

function squares(xs: readonly number[]): string {
  return xs.map((x) => (x < 0 || numSci(x).includes('×') ? `(${numSci(x)})²` : `${numSci(x)}²`)).join(' + ');
}

function cellText(t: Term): { raw: string | null; result: string } {
  const result = part(t.value, t.unit);
  if (t.row === 0 || t.col === 0) return { raw: null, result };
  const units = t.row === t.col ? `${UNIT_NAMES[t.row]}²` : `${UNIT_NAMES[t.row]}${UNIT_NAMES[t.col]}`;
  const c = Number(t.coeff.toFixed(3));
  const coeff = c === 1 ? '' : c === -1 ? '−' : num(t.coeff);
  return { raw: `${coeff}${units}`, result };
}

export function createPanel(_tools: PanelTools<TripletModulusParams>): DemoPanel<TripletModulusParams, TripletModulusOutputs> {
  const heading = h('p', { class: 'tm-heading' });
  const gridBox = keyboardScrollable(h('div', { class: 'tm-scroll' }));
  const work = keyboardScrollable(h('div', { class: 'tm-work' }));
  const element = h('div', { class: 'tm-panel' }, heading, h('div', { class: 'tm-body' }, gridBox, work));

  function update(p: TripletModulusParams, o: TripletModulusOutputs): void {
    const rule: Rule = p.fourth ? { kind: 'quaternion' } : { kind: 'triplet', ij: p.ij === '1' ? 1 : -1 };
    const { a, b } = factors(p);
    const ex = expand(a, b, rule);
    heading.replaceChildren(
      h('strong', {}, p.fourth ? 'Table 1 with the fourth unit, term by term' : 'Table 1, term by term'),
      ' (rule: ',
      ...formula(p.fourth ? 'i² = j² = k² = ijk = −1, so ij = k and ji = −k' : `i² = j² = −1 and ij = ji = ${p.ij === '1' ? '+1' : '−1'}`),
      ')',
    );

    const head = h('tr', {}, h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'part of z₁ times part of z₂'), h('span', { 'aria-hidden': 'true' }, '×')));
    for (let c = 0; c < ex.size; c++) head.append(h('th', { scope: 'col' }, ...formula(part(b[c]!, c))));
    const rows = [];
    for (let r = 0; r < ex.size; r++) {
      const tr = h('tr', {}, h('th', { scope: 'row' }, ...formula(part(a[r]!, r))));
      for (let c = 0; c < ex.size; c++) {
        const t = ex.grid[r * ex.size + c]!;
        const { raw, result } = cellText(t);
        tr.append(
          h(
            'td',
            { class: t.unit === 0 ? 'tm-real' : undefined },
            raw ? h('span', { class: 'tm-raw' }, ...formula(raw), ' = ') : null,
            h('span', { class: 'tm-res' }, ...formula(result)),
          ),
        );
      }
      rows.push(tr);
    }
    gridBox.replaceChildren(
      h(
        'table',
        { class: 'tm-grid' },
        h('caption', {}, 'Part of z₁ (row) times part of z₂ (column)'),
        h('thead', {}, head),
        h('tbody', {}, ...rows),
      ),
    );

    // Terms that vanish (a part is 0) are left out of the sums; the grid above still shows them.
    const braces = ex.collected.map(({ unit, terms }) => {
      const values = terms.map((t) => t.value).filter((v) => v !== 0);
      return `{${values.length ? sumText(values) : '0'}}${UNIT_NAMES[unit]}`;
    });
    const first = h('p', { class: 'tm-line' }, ...formula(`(${polyWords(a)})(${polyWords(b)}) = `));
    braces.forEach((group, n) => first.append(n ? ' + ' : '', h('span', { class: 'tm-nb' }, ...formula(group))));
    const m1 = a.map((x) => x * x);
    const m2 = b.map((x) => x * x);
    // The two sides with enough digits to differ when the law fails (never "3034 ≠ 3034").
    const sides = lawSides(o);
    const lhs = sides.lhs;
    const rhs = sides.rhs;
    work.replaceChildren(
      first,
      line('tm-line tm-indent', `= ${polyWords(o.product)}`),
      line('tm-line', `|z₁|² = ${squares(a)} = ${m1.map((x) => numSci(x)).join(' + ')} = ${numSci(o.mod1)}`),
      line('tm-line', `|z₂|² = ${squares(b)} = ${m2.map((x) => numSci(x)).join(' + ')} = ${numSci(o.mod2)}`),
      line('tm-line', `|z₁|²|z₂|² = ${numSci(o.mod1)} × ${numSci(o.mod2)} = ${lhs}`),
      line('tm-line', `|z₁z₂|² = ${squares(o.product)} = ${o.product.map((x) => numSci(x * x)).join(' + ')} = ${rhs}`),
      h(
        'p',
        { class: `tm-verdict ${o.holds ? 'tm-verdict--holds' : 'tm-verdict--fails'}` },
        verdictWords(o),
      ),
    );
  }

  return { element, placement: 'below', update };
}
