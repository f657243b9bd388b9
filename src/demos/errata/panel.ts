// The errata panel: one card per misprint. Each shows the formula as printed and as corrected, the
// entries that differ boxed (and named in words), the same two with the reader's numbers, and a
// live check: what the printed version gives for the reader's numbers against the corrected one
// (§4's worked example and §6's table number do not take the reader's numbers: their cards show
// the fixed values). The numeric matrices carry their entries at full precision in data-values.
import type { Mat3 } from '../../math/index.ts';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, texNum, texQuat, texVec } from '../common/format.ts';
import { texSlot, type TexSlot } from '../common/panel-kit.ts';
import { PRINTED_SUM, PRINTED_TWENTY_SQUARED, type ItemId } from './data.ts';
import type { ErrataOutputs, ErrataParams } from './index.ts';
import { closureVerdict, exampleVerdict, matrixVerdict, term3Verdict, tripleVerdict, type MatrixItemId } from './words.ts';
import './style.css';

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
  readonly id: MatrixItemId;
  readonly title: string;
  readonly what: string;
  readonly name: string;
  readonly printed: readonly string[];
  readonly correct: readonly string[];
  readonly mask: readonly number[];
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
  },
  {
    id: 'term2',
    title: '§5: the matrix of 2(q⃗·v)q⃗',
    what: 'The matrix is 2q⃗q⃗ᵀ, whose entries are 2qᵢqⱼ; row 3, column 3 is printed 2q₃ where 2q₃² is meant.',
    name: '2(\\vec q\\cdot v)\\,\\vec q',
    printed: [...T2, '2q_3'],
    correct: [...T2, '2q_3^2'],
    mask: [0, 0, 0, 0, 0, 0, 0, 0, 1],
  },
  {
    id: 'final',
    title: '§5: the final matrix, first row',
    what: 'The sum of the three matrices has 2q₁q₃ + 2q₀q₂ in row 1, column 3; the paper prints 2q₀² − 1 there. The other entries are right.',
    name: 'M(Q)',
    printed: ['2q_0^2 - 1 + 2q_1^2', '2q_1q_2 - 2q_0q_3', '2q_0^2 - 1', ...FINAL_REST],
    correct: ['2q_0^2 - 1 + 2q_1^2', '2q_1q_2 - 2q_0q_3', '2q_1q_3 + 2q_0q_2', ...FINAL_REST],
    mask: [0, 0, 1, 0, 0, 0, 0, 0, 0],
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

function showVerdict(el: HTMLElement, v: { readonly fails: boolean; readonly text: string }): void {
  setVerdict(el, v.fails, v.text, v.text);
}

/** A verdict shown on its line and on the card (data-fails), where the tests and the styles read it. */
function judge(card: HTMLElement, line: HTMLElement, v: { readonly fails: boolean; readonly text: string }): void {
  showVerdict(line, v);
  card.dataset.fails = String(v.fails);
}

/** A card's shell, the same for every misprint: its heading, what is wrong (in one text or a few), then its formulas
 * and checks. */
function cardShell(id: ItemId, title: string, what: string | readonly string[], ...parts: (HTMLElement | null)[]): HTMLElement {
  return h(
    'article',
    { class: 'er-card', 'data-item': id, 'aria-labelledby': `er-${id}-title` },
    h('h3', { class: 'er-title', id: `er-${id}-title` }, title),
    h('p', { class: 'er-what' }, ...(typeof what === 'string' ? [what] : what)),
    ...parts,
  );
}

/** The printed formula beside the corrected one (one above the other when `stack`, for the wide ones). */
function printedAndCorrected(printed: HTMLElement, corrected: HTMLElement, stack = false): HTMLElement {
  return h('div', { class: stack ? 'er-pair er-pair--stack' : 'er-pair' }, printed, corrected);
}

/** The live check under a card's formulas: what it computes, then the numbers and the verdict. */
function liveCheck(label: string, ...parts: HTMLElement[]): HTMLElement {
  return h('div', { class: 'er-check' }, h('p', { class: 'er-formula-label' }, label), ...parts);
}

/** A quoted sentence of the paper (or its correction), with some words marked as boxed. */
function quote(label: string, parts: readonly (string | { readonly mark: string })[], key?: string): HTMLElement {
  const body = h('p', { class: 'er-quote' }, ...parts.map((x) => (typeof x === 'string' ? x : h('span', { class: 'er-mark' }, x.mark))));
  return h('div', { class: 'er-formula', 'data-role': key }, h('p', { class: 'er-formula-label' }, label), body);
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
  const element = cardShell(
    spec.id,
    spec.title,
    [spec.what, ' Boxed: ', whereWords(spec.mask), '.'],
    printedAndCorrected(labelled('Printed', printedSym), labelled('Corrected', correctSym), true),
    printedAndCorrected(printedNumBox, correctNumBox),
    liveCheck('Live check: both applied to your v', check.element, verdict),
    spec.note ? h('p', { class: 'er-note' }, spec.note) : null,
  );
  const key = spec.id;
  return {
    id: spec.id,
    element,
    update(p, o) {
      const printed = o[`${key}Printed`];
      const correct = o[`${key}Correct`];
      const mask = o[`${key}Mask`];
      const pv = o[`${key}PrintedV`];
      const cv = o[`${key}CorrectV`];
      printedNum.set(numGrid(printed, mask));
      correctNum.set(numGrid(correct, mask));
      printedNumBox.dataset.values = printed.join(',');
      correctNumBox.dataset.values = correct.join(',');
      check.set(`\\text{printed: } ${texVec(pv)} \\qquad \\text{corrected: } ${texVec(cv)}`);
      judge(element, verdict, matrixVerdict(key, p, o, whereWords(mask)));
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
  const element = cardShell(
    'term3',
    '§5: the label of the third matrix',
    'The entries of the third matrix are right, but its label is not: the matrix gives 2q₀(q⃗ × v), which is −2q₀(v × q⃗), the last term of eq. 11. The printed label 2q₀²(v × q⃗) has q₀ squared and the cross product the wrong way round. Boxed: the labels.',
    printedAndCorrected(labelled('Printed', printedSym), labelled('Corrected', correctSym)),
    liveCheck('Live check: the label and the matrix on your v', check.element, verdict),
  );
  return {
    id: 'term3',
    element,
    update(p, o) {
      check.set(`2q_0^2(\\vec v\\times\\vec q) = ${texVec(o.term3LabelV)} \\qquad \\text{matrix}\\cdot v = 2q_0(\\vec q\\times\\vec v) = ${texVec(o.term3MatrixV)}`);
      judge(element, verdict, term3Verdict(p, o));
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
  const element = cardShell(
    'table1',
    'Table 1 (§2): the arithmetic',
    'The product −20 − 5i − 17j and 41 · 74 = 3034 are right, but 20² is printed as 200, so the sum of the squares comes out 514 instead of 714. The conclusion stands: 3034 ≠ 714. Boxed: the wrong numbers.',
    printedAndCorrected(labelled('Printed', printed), labelled('Corrected', corrected, 'paper-corrected'), true),
    liveCheck('Live check: your triplets', mine.element, verdict),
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

const SQ = '\\tfrac{\\sqrt{2}}{2}';

function closureCard(): Card {
  const check = texSlot(true);
  const always = texSlot(true);
  const verdict = verdictLine();
  const element = cardShell(
    'closure',
    '§3: “closed under multiplication”',
    'The paper says that the quaternions that are not pure (whose real part is not 0) are closed under multiplication. They are not: (1 + i)(1 + i) = 1 + 2i + i² = 2i, which is pure. The argument needs only that a product with a pure quaternion is in general not pure, which the section shows. Boxed: the wrong words.',
    printedAndCorrected(
      quote('Printed', ['“… the set of quaternions except pure quaternions … ', { mark: 'are closed under multiplication' }, '.”']),
      quote('Corrected', ['The quaternions that are not pure ', { mark: 'are not closed under multiplication' }, ': (1 + i)(1 + i) = 2i is pure.']),
    ),
    h('div', { class: 'er-formula', 'data-role': 'always' }, h('p', { class: 'er-formula-label' }, 'For any numbers'), always.element),
    liveCheck('Live check: your Q times itself', check.element, verdict),
  );
  return {
    id: 'closure',
    element,
    update(p, o) {
      always.set(`(1 + i)(1 + i) = ${texQuat(o.closureOnePlusI)}`);
      check.set(
        `\\begin{aligned} Q &= \\cos\\tfrac{\\beta}{2} + \\hat u\\sin\\tfrac{\\beta}{2} = ${texQuat(o.q)} \\\\ Q\\cdot Q &= ${texQuat(o.closureSquare)} = \\cos\\beta + \\hat u\\sin\\beta \\end{aligned}`,
      );
      judge(element, verdict, closureVerdict(p, o));
    },
  };
}

function tripleCard(): Card {
  const printed = texSlot(true);
  const corrected = texSlot(true);
  const numbers = texSlot(true);
  const check = texSlot(true);
  const verdict = verdictLine();
  const P = '\\vec p';
  const Qv = '\\vec q';
  const Rv = '\\vec r';
  const steps = (swap: string, sign: string, last: string): string =>
    `\\begin{aligned} (${P}\\times ${Qv})\\cdot ${Rv} &= \\boxed{${swap}} \\\\ -q_0(${Qv}\\cdot ${P}) - q_0(${P}\\cdot ${Rv}) &= -q_0(${Qv} \\boxed{${sign}} ${Rv})\\cdot ${P} \\\\ \\text{real part of } Q\\,${P}\\,R &= ${last} \\end{aligned}`;
  printed.set(steps(`(${P}\\times ${Rv})\\cdot ${Qv}`, '-', `-q_0(${Qv} - ${Rv})\\cdot ${P} + (${P}\\times ${Rv})\\cdot ${Qv}`));
  corrected.set(steps(`-(${P}\\times ${Rv})\\cdot ${Qv}`, '+', `-q_0(${Qv} + ${Rv})\\cdot ${P} - (${P}\\times ${Rv})\\cdot ${Qv}`));
  const element = cardShell(
    'triple',
    '§3: the real part of Q p⃗ R',
    'Two sign slips, with R = r₀ + r⃗ and the paper’s step r₀ = q₀. By the scalar triple product, (p⃗ × q⃗)·r⃗ = −(p⃗ × r⃗)·q⃗: the paper drops the minus. And −q₀(q⃗·p⃗) − q₀(p⃗·r⃗) is −q₀(q⃗ + r⃗)·p⃗: the paper writes q⃗ − r⃗. The conclusion R = Q* is right: with r⃗ = −q⃗ the corrected real part is 0 for every p⃗. It does not follow from the printed line, which is 0 for every p⃗ at r⃗ = q⃗ instead. Boxed: the slips.',
    printedAndCorrected(labelled('Printed', printed), labelled('Corrected', corrected), true),
    liveCheck(
      'Live check: p⃗ = v, q⃗ = the vector part of your Q, and r⃗ = w = Q v Q*, the turned v (out of the plane of p⃗ and q⃗ unless β is a multiple of 180° or v is 0 or along û)',
      numbers.element,
      check.element,
      verdict,
    ),
  );
  return {
    id: 'triple',
    element,
    update(p, o) {
      numbers.set(`${P} = ${texVec(p.v)},\\ ${Qv} = ${texVec(o.tripleQVector)},\\ ${Rv} = ${texVec(o.tripleR)},\\ r_0 = q_0 = ${texNum(o.tripleQ0)}`);
      check.set(
        `\\begin{aligned} (${P}\\times ${Qv})\\cdot ${Rv} &= ${texNum(o.triplePQR)}, & (${P}\\times ${Rv})\\cdot ${Qv} &= ${texNum(o.triplePRQ)} \\\\ -q_0(${Qv}\\cdot ${P}) - q_0(${P}\\cdot ${Rv}) &= ${texNum(o.tripleUngrouped)}, & -q_0(${Qv} - ${Rv})\\cdot ${P} &= ${texNum(o.tripleGroupedPrinted)} \\\\ \\text{real part of } Q\\,${P}\\,R &= ${texNum(o.tripleReal)}, & \\text{printed line} &= ${texNum(o.triplePrintedLine)} \\\\ \\text{real part of } Q\\,${P}\\,Q^{*} &= ${texNum(o.tripleRealAtConjugate)}, & \\text{printed line at } ${Rv} = -${Qv} &= ${texNum(o.triplePrintedLineAtConjugate)} \\end{aligned}`,
      );
      judge(element, verdict, tripleVerdict(p, o));
    },
  };
}

function exampleCard(): Card {
  const printed = texSlot(true);
  const corrected = texSlot(true);
  const check = texSlot(true);
  const verdict = verdictLine();
  const a = `\\left(j${SQ} + ${SQ}k\\right)`;
  const det = (row: string): string => `\\begin{vmatrix} i & j & k \\\\ 0 & ${SQ} & ${SQ} \\\\ ${row} & 0 & 0 \\end{vmatrix}`;
  printed.set(
    `\\begin{aligned} &= \\boxed{j${SQ} + ${SQ}k} + ${det(`\\boxed{${SQ}}`)} \\\\ &= \\boxed{j${SQ} + ${SQ}k} \\boxed{- j${SQ} + ${SQ}k} \\\\ &= k \\end{aligned}`,
  );
  corrected.set(
    `\\begin{aligned} &= ${SQ}${a} + ${det(`-${SQ}`)} \\\\ &= \\tfrac12 j + \\tfrac12 k - \\tfrac12 j + \\tfrac12 k \\\\ &= k \\end{aligned}`,
  );
  const element = cardShell(
    'example',
    '§4: the worked example Q j Q*',
    'The example turns j by 90° about i with Q = cos 45° + i sin 45° = √2/2 + (√2/2) i. After Q j = (√2/2) j + (√2/2) k comes the factor Q* = √2/2 − (√2/2) i: its scalar √2/2 times Q j is ½ j + ½ k, and the cross product takes −(√2/2) i. The paper writes the first as (√2/2) j + (√2/2) k, √2 times too large, and the cross product with +(√2/2) i; the next line has the cross product’s right signs but again √2/2 where ½ is meant. Read literally that line is √2 k; the result k is right. These are the paper’s fixed numbers, not yours. Boxed: the slips.',
    printedAndCorrected(labelled('Printed', printed), labelled('Corrected', corrected)),
    liveCheck('Computed (the same for any settings)', check.element, verdict),
  );
  return {
    id: 'example',
    element,
    update(_p, o) {
      check.set(
        `\\begin{aligned} Q &= ${texQuat(o.exampleQ)}, \\quad Q\\,j = ${texQuat(o.exampleQv)} \\\\ \\text{printed determinant, with } +${SQ}\\,i &= ${texVec(o.examplePrintedCross)} \\\\ \\text{printed line, read literally} &= ${texVec(o.examplePrintedScaled)} + ${texVec(o.examplePrintedCrossTerm)} = ${texVec(o.examplePrintedSum)} \\\\ \\text{corrected line} &= ${texVec(o.exampleScaled)} + ${texVec(o.exampleCross)} = ${texVec(o.exampleSum)} \\\\ Q\\,j\\,Q^{*} &= ${texQuat(o.exampleProduct)} \\end{aligned}`,
      );
      judge(element, verdict, { fails: true, text: exampleVerdict(o) });
    },
  };
}

function table3Card(): Card {
  const element = cardShell(
    'table3',
    '§6: “the Simulation Algorithm of Table 1”',
    '§6 sends the reader to Table 1 for the simulation algorithm. The algorithm is Table 3 (“Algorithm to simulate quaternion”); Table 1 is Hamilton’s triplets, in §2. A slip in the text: there is nothing to compute. Boxed: the table number.',
    printedAndCorrected(
      quote('Printed', ['“To Use Quaternion in a program, the Simulation Algorithm of ', { mark: 'Table 1' }, ' can be used.”']),
      quote('Corrected', ['To use quaternions in a program, the simulation algorithm of ', { mark: 'Table 3' }, ' can be used.']),
    ),
  );
  return { id: 'table3', element, update() {} };
}

export function createErrataPanel(_tools: PanelTools<ErrataParams>): DemoPanel<ErrataParams, ErrataOutputs> {
  const cards: Card[] = [
    ...MATRICES.slice(0, 3).map(matrixCard),
    term3Card(),
    matrixCard(MATRICES[3]!),
    table1Card(),
    closureCard(),
    tripleCard(),
    exampleCard(),
    table3Card(),
  ];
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

