// The errata panel: one card per misprint. Each shows the formula as printed and as corrected, the
// entries that differ boxed (and named in words), the same two with the reader's numbers, and a
// live check: what the printed version gives for the reader's v against the corrected one. The
// numeric matrices carry their entries at full precision in data-values, for checking.
import type { Mat3 } from '../../math/index.ts';
import { h, keyboardScrollable } from '../../ui/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, texNum, texVec } from '../format.ts';
import { texSlot, type TexSlot } from '../rotate-vector/panel-kit.ts';
import { PRINTED_SUM, PRINTED_TWENTY_SQUARED, type ItemId } from './data.ts';
import type { ErrataOutputs, ErrataParams } from './index.ts';

/** A row-major 3×3 matrix of TeX entries, the masked ones boxed. */
function texGrid(entries: readonly string[], mask: readonly number[]): string {
  const cell = (i: number): string => (mask[i] ? `\\boxed{${entries[i]}}` : entries[i]!);
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => cell(r * 3 + c)).join(' & '));
  return `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
}

function numGrid(m: Mat3, mask: readonly number[]): string {
  return texGrid(m.map((x) => texNum(x)), mask);
}

/** "row 3, columns 1 and 2" for the entries a mask marks. */
export function whereWords(mask: readonly number[]): string {
  const byRow = new Map<number, number[]>();
  mask.forEach((m, i) => {
    if (!m) return;
    const r = Math.floor(i / 3);
    byRow.set(r, [...(byRow.get(r) ?? []), (i % 3) + 1]);
  });
  const parts = [...byRow].map(([r, cols]) => `row ${r + 1}, column${cols.length > 1 ? 's' : ''} ${cols.join(' and ')}`);
  return parts.join('; ');
}

interface MatrixSpec {
  readonly id: Exclude<ItemId, 'term3' | 'table1'>;
  readonly title: string;
  readonly what: string;
  readonly name: string;
  readonly printed: readonly string[];
  readonly correct: readonly string[];
  readonly mask: readonly number[];
  readonly luck: string;
  readonly note?: string;
}

const EQ1_TOP = [
  'c + (1-c)u_x^2', '(1-c)u_y u_x - s u_z', '(1-c)u_z u_x + s u_y',
  '(1-c)u_x u_y + s u_z', 'c + (1-c)u_y^2', '(1-c)u_z u_y - s u_x',
];
const D = '(2q_0^2 - 1)';
const T2 = ['2q_1^2', '2q_1q_2', '2q_1q_3', '2q_1q_2', '2q_2^2', '2q_2q_3', '2q_1q_3', '2q_2q_3'];
const FINAL_REST = [
  '2q_1q_2 + 2q_0q_3', '2q_0^2 - 1 + 2q_2^2', '2q_2q_3 - 2q_0q_1',
  '2q_1q_3 - 2q_0q_2', '2q_2q_3 + 2q_0q_1', '2q_0^2 - 1 + 2q_3^2',
];

const MATRICES: readonly MatrixSpec[] = [
  {
    id: 'eq1',
    title: 'Eq. 1 (§1): the third row of glRotated’s matrix',
    what: 'The first two entries of the third row are printed with the wrong subscripts: compare the boxed entries.',
    name: 'R_u(\\beta)',
    printed: [...EQ1_TOP, '(1-c)u_x u_y - s u_y', '(1-c)u_x u_z + s u_x', 'c + (1-c)u_z^2'],
    correct: [...EQ1_TOP, '(1-c)u_x u_z - s u_y', '(1-c)u_y u_z + s u_x', 'c + (1-c)u_z^2'],
    mask: [0, 0, 0, 0, 0, 0, 1, 1, 0],
    luck: 'The two rows agree when the axis is i, j or k, or along (1, 1, 1), or for a whole number of turns: try an axis like (1, 2, 3).',
    note: 'The printed 4×4 matrix also lacks a 0 in its last row: it reads 0 0 1 where 0 0 0 1 is meant.',
  },
  {
    id: 'term1',
    title: '§5: the matrix of v(2q₀² − 1)',
    what: 'A multiple of v is a multiple of the identity matrix, but the printed matrix has a stray (2q₀² − 1) in row 1, column 3.',
    name: 'v\\,(2q_0^2-1)',
    printed: [D, '0', D, '0', D, '0', '0', '0', D],
    correct: [D, '0', '0', '0', D, '0', '0', '0', D],
    mask: [0, 0, 1, 0, 0, 0, 0, 0, 0],
    luck: 'The stray entry multiplies v₃: it does nothing when v₃ = 0, or when 2q₀² − 1 = cos β = 0 (β = 90°).',
  },
  {
    id: 'term2',
    title: '§5: the matrix of 2(q⃗·v)q⃗',
    what: 'The matrix is 2q⃗q⃗ᵀ, whose entries are 2qᵢqⱼ; row 3, column 3 is printed 2q₃ where 2q₃² is meant.',
    name: '2(\\vec q\\cdot v)\\,\\vec q',
    printed: [...T2, '2q_3'],
    correct: [...T2, '2q_3^2'],
    mask: [0, 0, 0, 0, 0, 0, 0, 0, 1],
    luck: '2q₃ and 2q₃² agree only when q₃ is 0 or 1, and the entry multiplies v₃.',
  },
  {
    id: 'final',
    title: '§5: the final matrix, first row',
    what: 'The sum of the three matrices has 2q₁q₃ + 2q₀q₂ in row 1, column 3; the paper prints 2q₀² − 1 there. The other entries are right.',
    name: 'M(Q)',
    printed: ['2q_0^2 - 1 + 2q_1^2', '2q_1q_2 - 2q_0q_3', '2q_0^2 - 1', ...FINAL_REST],
    correct: ['2q_0^2 - 1 + 2q_1^2', '2q_1q_2 - 2q_0q_3', '2q_1q_3 + 2q_0q_2', ...FINAL_REST],
    mask: [0, 0, 1, 0, 0, 0, 0, 0, 0],
    luck: 'The wrong entry multiplies v₃, and 2q₀² − 1 equals 2q₁q₃ + 2q₀q₂ only by chance.',
  },
];

interface Card {
  readonly id: ItemId;
  readonly element: HTMLElement;
  update(p: ErrataParams, o: ErrataOutputs): void;
}

function labelled(label: string, slot: TexSlot, key?: string): HTMLElement {
  return keyboardScrollable(h('div', { class: 'er-formula', 'data-role': key }, h('p', { class: 'er-formula-label' }, label), slot.element));
}

function verdictLine(): HTMLElement {
  return h('p', { class: 'er-verdict' });
}

function setVerdict(el: HTMLElement, fails: boolean, failText: string, okText: string): void {
  el.textContent = fails ? failText : okText;
  el.classList.toggle('er-verdict--fails', fails);
}

function matrixCard(spec: MatrixSpec): Card {
  const printedSym = texSlot(true);
  const correctSym = texSlot(true);
  const printedNum = texSlot(true);
  const correctNum = texSlot(true);
  const check = texSlot(true);
  const verdict = verdictLine();
  printedSym.set(`${spec.name}:\\ ${texGrid(spec.printed, spec.mask)}`);
  correctSym.set(`${spec.name}:\\ ${texGrid(spec.correct, spec.mask)}`);
  const printedNumBox = labelled('Printed, with your numbers', printedNum, 'printed');
  const correctNumBox = labelled('Corrected, with your numbers', correctNum, 'correct');
  const element = h(
    'article',
    { class: 'er-card', 'data-item': spec.id, 'aria-labelledby': `er-${spec.id}-title` },
    h('h3', { class: 'er-title', id: `er-${spec.id}-title` }, spec.title),
    h('p', { class: 'er-what' }, spec.what, ' Boxed: ', whereWords(spec.mask), '.'),
    h('div', { class: 'er-pair er-pair--stack' }, labelled('Printed', printedSym), labelled('Corrected', correctSym)),
    h('div', { class: 'er-pair' }, printedNumBox, correctNumBox),
    h('div', { class: 'er-check' }, h('p', { class: 'er-formula-label' }, 'Live check: both applied to your v'), check.element, verdict),
    spec.note ? h('p', { class: 'er-note' }, spec.note) : null,
  );
  const key = spec.id;
  return {
    id: spec.id,
    element,
    update(_p, o) {
      const printed = o[`${key}Printed`];
      const correct = o[`${key}Correct`];
      const mask = o[`${key}Mask`];
      const pv = o[`${key}PrintedV`];
      const cv = o[`${key}CorrectV`];
      const gap = o[`${key}Gap`];
      printedNum.set(numGrid(printed, mask));
      correctNum.set(numGrid(correct, mask));
      printedNumBox.dataset.values = printed.join(',');
      correctNumBox.dataset.values = correct.join(',');
      check.set(`\\text{printed: } ${texVec(pv)} \\qquad \\text{corrected: } ${texVec(cv)}`);
      const fails = gap > 1e-9;
      const extra =
        key === 'eq1' ? ` It does not even keep lengths: |v| = ${num(o.vLength)}, but the printed matrix gives a vector of length ${num(o.eq1PrintedLength)}.` : '';
      const where = whereWords(mask);
      setVerdict(
        verdict,
        fails,
        `The printed formula fails here: its result is off by up to ${num(gap)} (the boxed entries, ${where}, differ).${extra}`,
        `The two agree for these numbers, by luck. ${spec.luck}`,
      );
      element.dataset.fails = String(fails);
    },
  };
}

function term3Card(): Card {
  const printedSym = texSlot(true);
  const correctSym = texSlot(true);
  const check = texSlot(true);
  const verdict = verdictLine();
  const M = '\\begin{bmatrix} 0 & -2q_0q_3 & 2q_0q_2 \\\\ 2q_0q_3 & 0 & -2q_0q_1 \\\\ -2q_0q_2 & 2q_0q_1 & 0 \\end{bmatrix} v';
  printedSym.set(`\\boxed{2q_0^2\\,(\\vec v\\times\\vec q)} = ${M}`);
  correctSym.set(`\\boxed{2q_0\\,(\\vec q\\times\\vec v)} = ${M}`);
  const element = h(
    'article',
    { class: 'er-card', 'data-item': 'term3', 'aria-labelledby': 'er-term3-title' },
    h('h3', { class: 'er-title', id: 'er-term3-title' }, '§5: the label of the third matrix'),
    h(
      'p',
      { class: 'er-what' },
      'The entries of the third matrix are right, but its label is not: the matrix gives 2q₀(q⃗ × v), which is −2q₀(v × q⃗), the last term of eq. 11. The printed label 2q₀²(v × q⃗) has q₀ squared and the cross product the wrong way round. Boxed: the labels.',
    ),
    h('div', { class: 'er-pair' }, labelled('Printed', printedSym), labelled('Corrected', correctSym)),
    h('div', { class: 'er-check' }, h('p', { class: 'er-formula-label' }, 'Live check: the label and the matrix on your v'), check.element, verdict),
  );
  return {
    id: 'term3',
    element,
    update(_p, o) {
      check.set(`2q_0^2(\\vec v\\times\\vec q) = ${texVec(o.term3LabelV)} \\qquad \\text{matrix}\\cdot v = 2q_0(\\vec q\\times\\vec v) = ${texVec(o.term3MatrixV)}`);
      const fails = o.term3Gap > 1e-9;
      setVerdict(
        verdict,
        fails,
        `The printed label fails here: it is off from what the matrix gives by up to ${num(o.term3Gap)}.`,
        'The two agree for these numbers, by luck: they are equal only when q₀ is 0 or −1, or when v is along q⃗.',
      );
      element.dataset.fails = String(fails);
    },
  };
}

/** "−4 − 6 − 42 + 14 + 18" in TeX. */
function signedSum(terms: readonly number[]): string {
  return terms.map((t, i) => (i === 0 ? texNum(t) : t < 0 ? `- ${texNum(-t)}` : `+ ${texNum(t)}`)).join(' ');
}

function tripletTex(z: readonly number[]): string {
  const [a, b, c] = z as [number, number, number];
  const term = (x: number, unit: string): string => (x < 0 ? ` - ${texNum(-x)}${unit}` : ` + ${texNum(x)}${unit}`);
  return `${texNum(a)}${term(b, 'i')}${term(c, 'j')}`;
}

function table1Card(): Card {
  const printed = texSlot(true);
  const corrected = texSlot(true);
  const mine = texSlot(true);
  const verdict = verdictLine();
  const head = '(1+2i+6j)(-4+3i+7j) = \\{-4-6-42+14+18\\} + \\{3-8\\}i + \\{7-24\\}j = -20-5i-17j';
  const lengths = '(1+4+36)(16+9+49) = (41)(74) = 3034';
  printed.set(
    `\\begin{aligned} &${head} \\\\ &${lengths} \\\\ &20^2+5^2+17^2 = \\boxed{${PRINTED_TWENTY_SQUARED}}+25+289 = \\boxed{${PRINTED_SUM}} \\\\ &3034 \\ne \\boxed{${PRINTED_SUM}} \\end{aligned}`,
  );
  const element = h(
    'article',
    { class: 'er-card', 'data-item': 'table1', 'aria-labelledby': 'er-table1-title' },
    h('h3', { class: 'er-title', id: 'er-table1-title' }, 'Table 1 (§2): the arithmetic'),
    h(
      'p',
      { class: 'er-what' },
      'The product −20 − 5i − 17j and 41 · 74 = 3034 are right, but 20² is printed as 200, so the sum of the squares comes out 514 instead of 714. The conclusion stands: 3034 ≠ 714. Boxed: the wrong numbers.',
    ),
    h('div', { class: 'er-pair er-pair--stack' }, labelled('Printed', printed), labelled('Corrected', corrected, 'paper-corrected')),
    h('div', { class: 'er-check' }, h('p', { class: 'er-formula-label' }, 'Live check: your triplets'), mine.element, verdict),
  );
  return {
    id: 'table1',
    element,
    update(p, o) {
      const [pa, pb, pc] = o.paperProduct;
      corrected.set(
        `\\begin{aligned} &${head} \\\\ &${lengths} \\\\ &20^2+5^2+17^2 = \\boxed{${texNum(pa * pa)}}+${texNum(pb * pb)}+${texNum(pc * pc)} = \\boxed{${texNum(o.paperRhs)}} \\\\ &${texNum(o.paperLhs)} \\ne \\boxed{${texNum(o.paperRhs)}} \\end{aligned}`,
      );
      const [a1, b1, c1] = p.z1;
      const [a2, b2, c2] = p.z2;
      const s = p.ij === '1' ? 1 : -1;
      const [x, y, z] = o.tableProduct;
      const real = signedSum([a1 * a2, -b1 * b2, -c1 * c2, s * b1 * c2, s * c1 * b2]);
      const n1 = [a1 * a1, b1 * b1, c1 * c1];
      const n2 = [a2 * a2, b2 * b2, c2 * c2];
      mine.set(
        `\\begin{aligned} z_1 z_2 &= (${tripletTex(p.z1)})(${tripletTex(p.z2)}) = \\{${real}\\} + \\{${signedSum([a1 * b2, b1 * a2])}\\}i + \\{${signedSum([a1 * c2, c1 * a2])}\\}j = ${tripletTex(o.tableProduct)} \\\\ |z_1|^2|z_2|^2 &= (${n1.map(texNum).join('+')})(${n2.map(texNum).join('+')}) = ${texNum(o.tableLhs)} \\\\ |z_1z_2|^2 &= ${[x, y, z].map((t) => `${t < 0 ? `(${texNum(t)})` : texNum(t)}^2`).join('+')} = ${[x * x, y * y, z * z].map(texNum).join('+')} = ${texNum(o.tableRhs)} \\end{aligned}`,
      );
      setVerdict(
        verdict,
        !o.tableHolds,
        `${num(o.tableLhs)} ≠ ${num(o.tableRhs)}: with ij = ji = ${s === 1 ? '1' : '−1'} the length of the product is not the product of the lengths, as the paper concludes.`,
        `${num(o.tableLhs)} = ${num(o.tableRhs)}: these triplets happen to keep the law (for instance when one of them is a real number); for most it fails.`,
      );
      element.dataset.fails = String(!o.tableHolds);
    },
  };
}

export function createErrataPanel(_tools: PanelTools<ErrataParams>): DemoPanel<ErrataParams, ErrataOutputs> {
  const cards: Card[] = [...MATRICES.slice(0, 3).map(matrixCard), term3Card(), matrixCard(MATRICES[3]!), table1Card()];
  const element = h('section', { class: 'er-panel', 'aria-label': "The paper's misprints" }, ...cards.map((c) => c.element));
  return {
    element,
    placement: 'below',
    update(p, o) {
      for (const c of cards) {
        c.element.hidden = p.show !== 'all' && p.show !== c.id;
        c.update(p, o);
      }
    },
  };
}

