// Demo triplet-modulus (paper §2, Table 1): Hamilton's problem. Multiply two triplets a + bi + cj
// with i² = j² = −1 and ij = ji = ±1, and the modulus law |z₁z₂|² = |z₁|²|z₂|² fails (3034 against
// 714 for the paper's example). Add a fourth unit k with ij = −ji = k and the law holds for every
// input: it is Euler's four-square identity.
import './style.css';
import { multiply, normSquared, tripletModulus, tripletMultiply, type Quat, type Triplet } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { num, quatWords, texNum } from '../format.ts';
import { createPanel } from './panel.ts';

const params = [
  param.vector({
    name: 'z1',
    label: 'z₁ = a₁ + b₁i + c₁j',
    default: [1, 2, 6],
    min: -10,
    max: 10,
    step: 0.5,
    componentLabels: ['a₁', 'b₁', 'c₁'],
    help: 'The first triplet; the paper’s is 1 + 2i + 6j.',
  }),
  param.vector({
    name: 'z2',
    label: 'z₂ = a₂ + b₂i + c₂j',
    default: [-4, 3, 7],
    min: -10,
    max: 10,
    step: 0.5,
    componentLabels: ['a₂', 'b₂', 'c₂'],
    help: 'The second triplet; the paper’s is −4 + 3i + 7j.',
  }),
  param.choice({
    name: 'ij',
    label: 'The rule for ij',
    default: '1',
    options: [
      { value: '1', label: 'ij = ji = +1' },
      { value: '-1', label: 'ij = ji = −1' },
    ],
    help: 'The two choices for the product of i and j that keep multiplication commutative.',
  }),
  param.toggle({
    name: 'fourth',
    label: 'Add a fourth unit k (ij = k, ji = −k)',
    default: false,
    help: 'Switches to quaternions: i² = j² = k² = ijk = −1.',
  }),
  param.number({
    name: 'z1k',
    label: 'd₁, the k part of z₁ (with the fourth unit)',
    default: 0,
    min: -10,
    max: 10,
    step: 0.5,
    help: 'Only used when the fourth unit k is on.',
  }),
  param.number({
    name: 'z2k',
    label: 'd₂, the k part of z₂ (with the fourth unit)',
    default: 0,
    min: -10,
    max: 10,
    step: 0.5,
    help: 'Only used when the fourth unit k is on.',
  }),
] as const;

export type TripletModulusParams = ParamsOf<typeof params>;

/** The two factors as the panel and the view read them: 3 parts, or 4 with the fourth unit. */
export function factors(p: TripletModulusParams): { a: number[]; b: number[] } {
  return p.fourth ? { a: [...p.z1, p.z1k], b: [...p.z2, p.z2k] } : { a: [...p.z1], b: [...p.z2] };
}

export function compute(p: TripletModulusParams) {
  let product: number[];
  let mod1: number;
  let mod2: number;
  let rhs: number;
  if (p.fourth) {
    const a: Quat = [p.z1[0], p.z1[1], p.z1[2], p.z1k];
    const b: Quat = [p.z2[0], p.z2[1], p.z2[2], p.z2k];
    const q = multiply(a, b);
    product = [...q];
    mod1 = normSquared(a);
    mod2 = normSquared(b);
    rhs = normSquared(q);
  } else {
    const t = tripletMultiply(p.z1 as Triplet, p.z2 as Triplet, p.ij === '1' ? 1 : -1);
    product = [...t];
    mod1 = tripletModulus(p.z1);
    mod2 = tripletModulus(p.z2);
    rhs = tripletModulus(t);
  }
  const lhs = mod1 * mod2;
  const holds = Math.abs(lhs - rhs) <= 1e-9 * Math.max(1, lhs);
  return { product, mod1, mod2, lhs, rhs, holds, gap: rhs - lhs };
}
export type TripletModulusOutputs = ReturnType<typeof compute>;

/** a + bi + cj (+ dk) in words, zero parts left out: "1 + 2i + 6j", "−20 − 5i − 17j". */
export const polyWords = quatWords;

function texPoly(parts: readonly number[]): string {
  return polyWords(parts).replace(/−/g, '-');
}

export default defineDemo({
  id: 'triplet-modulus',
  title: 'Multiplying triplets: the modulus law fails (Table 1)',
  summary:
    'Two triplets a + bi + cj multiplied with ij = ji = +1 or −1, worked term by term as in Table 1: the length of the product misses |z₁||z₂| (3034 against 714 for the paper’s example). A fourth unit k with ij = −ji = k repairs it for every input: Euler’s four-square identity.',
  paperRef: '§2, Table 1',
  params,
  presets: [
    { label: 'Table 1', params: { z1: [1, 2, 6], z2: [-4, 3, 7], ij: '1', fourth: false } },
    { label: 'Table 1 with ij = −1', params: { z1: [1, 2, 6], z2: [-4, 3, 7], ij: '-1', fourth: false } },
    { label: 'Complex numbers (no j)', params: { z1: [1, 2, 0], z2: [3, 4, 0], ij: '1', fourth: false } },
    { label: '3 × 21 = 63', params: { z1: [1, 1, 1], z2: [4, 2, 1], ij: '1', fourth: false } },
    { label: '(i − j)(i + j) = 0', params: { z1: [0, 1, -1], z2: [0, 1, 1], ij: '1', fourth: false } },
    { label: 'Table 1 with k', params: { z1: [1, 2, 6], z2: [-4, 3, 7], fourth: true } },
  ],
  compute,
  readouts(p, o) {
    const rule = p.fourth ? 'i² = j² = k² = ijk = −1 (so ij = k, ji = −k)' : `i² = j² = −1, ij = ji = ${p.ij === '1' ? '+1' : '−1'}`;
    const rows: Readout[] = [
      { label: 'Rule', text: rule },
      { label: 'Product', tex: `z_1 z_2 = ${texPoly(o.product)}` },
      {
        label: 'Modulus law',
        tex: `|z_1|^2|z_2|^2 = ${texNum(o.mod1)} \\cdot ${texNum(o.mod2)} = ${texNum(o.lhs)} \\;${o.holds ? '=' : '\\neq'}\\; ${texNum(o.rhs)} = |z_1 z_2|^2`,
      },
    ];
    if (p.fourth) {
      const [a, b] = [[...p.z1, p.z1k], [...p.z2, p.z2k]];
      const sq = (xs: readonly number[]): string => xs.map((x) => (x < 0 ? `(${texNum(x)})^2` : `${texNum(x)}^2`)).join(' + ');
      rows.push({
        label: 'Euler’s four-square identity',
        tex: `(${sq(a!)})(${sq(b!)}) = ${sq(o.product)}`,
        display: true,
      });
    } else {
      const s = p.ij === '1' ? 1 : -1;
      const mixed = p.z1[1] * p.z2[2] + p.z1[2] * p.z2[1];
      const missing = p.z1[1] * p.z2[2] - p.z1[2] * p.z2[1];
      rows.push({
        label: 'What goes wrong',
        text: `${s > 0 ? '+' : '−'}(b₁c₂ + c₁b₂) = ${num(s * mixed)} lands in the real part, and b₁c₂ − c₁b₂ = ${num(missing)} has no unit to go to.`,
      });
    }
    return rows;
  },
  describe(p, o) {
    const rule = p.fourth ? 'With a fourth unit k (ij = k, ji = −k)' : `With ij = ji = ${p.ij === '1' ? '+1' : '−1'}`;
    const { a, b } = factors(p);
    const law = o.holds
      ? `|z₁|²|z₂|² = ${num(o.lhs)} = |z₁z₂|²: the modulus law holds`
      : `|z₁|²|z₂|² = ${num(o.lhs)} but |z₁z₂|² = ${num(o.rhs)}: the modulus law fails`;
    return `${rule}, (${polyWords(a)})(${polyWords(b)}) = ${polyWords(o.product)}, and ${law}.`;
  },
  panel: createPanel,
  loadView: () => import('./view.ts').then((m) => m.createView),
});
