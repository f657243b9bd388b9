// Demo triplet-modulus (paper §2, Table 1): Hamilton's problem. Multiply two triplets a + bi + cj
// with i² = j² = −1 and ij = ji = ±1, and the modulus law |z₁z₂|² = |z₁|²|z₂|² can fail (the squared
// lengths are 3034 against 714 for the paper's example). Add a fourth unit k with ij = −ji = k and
// the law holds for every input: it is Euler's four-square identity.
import { multiply, normSquared, tripletModulus, tripletMultiply, type Quat, type Triplet } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { quatWords, texNum } from '../common/format.ts';
import { log10Big, numSci, overCommonScale, sciFromLog10, texNumSci, texSciFromLog10, toNumber, twoNums } from '../common/numbers.ts';

/** Table 1's triplets, z₁ = 1 + 2i + 6j and z₂ = −4 + 3i + 7j: the defaults, and the presets that start from them. */
const PAPER_Z1: Triplet = [1, 2, 6];
const PAPER_Z2: Triplet = [-4, 3, 7];

const params = [
  param.vector({
    name: 'z1',
    label: 'z₁ = a₁ + b₁i + c₁j',
    default: PAPER_Z1,
    min: -10,
    max: 10,
    step: 0.5,
    componentLabels: ['a₁', 'b₁', 'c₁'],
    help: 'The first triplet; the paper’s is 1 + 2i + 6j.',
  }),
  param.vector({
    name: 'z2',
    label: 'z₂ = a₂ + b₂i + c₂j',
    default: PAPER_Z2,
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

/**
 * The modulus law decided exactly, on the numbers as set read as decimals (numbers.ts), with no
 * rounding tolerance: it holds for the complex numbers (0.1 + 0.2i)(0.3 + 0.6i), where the doubles
 * give 0.022500000000000003 against 0.0225, and fails for a gap of 10⁻²⁰. With the fourth unit it
 * holds for every input (Euler's four-square identity), here checked, not assumed.
 * Also the two mixed sums of Table 1, b₁c₂ + c₁b₂ (what ij = ji = ±1 puts in the real part) and
 * b₁c₂ − c₁b₂ (the k part a triplet has no room for), exactly.
 */
export function exactLaw(p: TripletModulusParams): {
  holds: boolean;
  gap: number;
  log10Gap: number;
  gapSign: -1 | 0 | 1;
  mixed: number;
  missing: number;
  /** The two mixed sums in words, from their exact values (never 0 unless 0); mixed times the rule's sign. */
  mixedWords: string;
  missingWords: string;
} {
  const { a, b } = factors(p);
  const { ns, scale } = overCommonScale([...a, ...b]);
  const n = a.length;
  const x = ns.slice(0, n);
  const y = ns.slice(n);
  const [a0, a1, a2, a3 = 0n] = x as [bigint, bigint, bigint, bigint?];
  const [b0, b1, b2, b3 = 0n] = y as [bigint, bigint, bigint, bigint?];
  const s = p.ij === '1' ? 1n : -1n;
  const product = p.fourth
    ? [
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
      ]
    : [a0 * b0 - a1 * b1 - a2 * b2 + s * (a1 * b2 + a2 * b1), a0 * b1 + a1 * b0, a0 * b2 + a2 * b0];
  const sq = (v: readonly bigint[]): bigint => v.reduce((t, c) => t + c * c, 0n);
  const gap = sq(product) - sq(x) * sq(y); // (|z₁z₂|² − |z₁|²|z₂|²)·10^(4·scale)
  return {
    holds: gap === 0n,
    gap: toNumber(gap, 4 * scale),
    /** log₁₀ |gap| (the gap may be below the doubles' range), −Infinity when it is 0. */
    log10Gap: gap === 0n ? -Infinity : log10Big(gap) - 4 * scale,
    gapSign: gap > 0n ? 1 : gap < 0n ? -1 : 0,
    mixed: toNumber(a1 * b2 + a2 * b1, 2 * scale),
    missing: toNumber(a1 * b2 - a2 * b1, 2 * scale),
    mixedWords: exactWords(s * (a1 * b2 + a2 * b1), 2 * scale),
    missingWords: exactWords(a1 * b2 - a2 * b1, 2 * scale),
  };
}

/** n / 10^scale for reading: numSci of the nearest double, or from its logarithm below the doubles' range. */
function exactWords(n: bigint, scale: number): string {
  const x = toNumber(n, scale);
  if (x !== 0 || n === 0n) return numSci(x);
  return `${n < 0n ? '−' : ''}${sciFromLog10(log10Big(n) - scale)}`;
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
    const t = tripletMultiply(p.z1, p.z2, p.ij === '1' ? 1 : -1);
    product = [...t];
    mod1 = tripletModulus(p.z1);
    mod2 = tripletModulus(p.z2);
    rhs = tripletModulus(t);
  }
  const lhs = mod1 * mod2;
  const law = exactLaw(p);
  return { product, mod1, mod2, lhs, rhs, ...law };
}
export type TripletModulusOutputs = ReturnType<typeof compute>;

/**
 * The two sides of the law as the demo writes them, in text or TeX: one number twice when the law
 * holds (it holds exactly, whatever rounding left in the doubles), else two numbers with enough
 * digits to differ. When even 17 digits cannot tell them apart, `gap` is |gap|, what they differ by.
 */
export function lawSides(o: TripletModulusOutputs, tex = false): { lhs: string; rhs: string; gap: string | null } {
  const f = tex ? texNumSci : numSci;
  if (o.holds) return { lhs: f(o.lhs), rhs: f(o.lhs), gap: null };
  const two = twoNums(o.lhs, o.rhs, tex);
  return { lhs: two.a, rhs: two.b, gap: two.same ? (tex ? texSciFromLog10 : sciFromLog10)(o.log10Gap) : null };
}

/** The verdict in words, as the panel and the description end: "3034 ≠ 714: the modulus law fails." */
export function verdictWords(o: TripletModulusOutputs): string {
  const t = lawSides(o);
  if (o.holds) return `${t.lhs} = ${t.rhs}: the modulus law holds.`;
  if (t.gap === null) return `${t.lhs} ≠ ${t.rhs}: the modulus law fails.`;
  return `Both sides round to ${t.lhs}, but |z₁z₂|² − |z₁|²|z₂|² = ${o.gapSign < 0 ? '−' : ''}${t.gap}: the modulus law fails.`;
}

/** a + bi + cj (+ dk) in words, zero parts left out: "1 + 2i + 6j", "−20 − 5i − 17j". */
export const polyWords = quatWords;

function texPoly(parts: readonly number[]): string {
  return polyWords(parts).replace(/−/g, '-');
}

export default defineDemo({
  id: 'triplet-modulus',
  title: 'Multiplying triplets: the modulus law fails (Table 1)',
  summary:
    'Two triplets a + bi + cj multiplied with ij = ji = +1 or −1, worked term by term as in Table 1: the squared length of the product, |z₁z₂|², need not be |z₁|²|z₂|² (714 against 3034 for the paper’s example). A fourth unit k with ij = −ji = k makes them equal for every input: Euler’s four-square identity.',
  paperRef: '§2, Table 1',
  params,
  presets: [
    { label: 'Table 1', params: { z1: PAPER_Z1, z2: PAPER_Z2, ij: '1', fourth: false } },
    { label: 'Table 1 with ij = −1', params: { z1: PAPER_Z1, z2: PAPER_Z2, ij: '-1', fourth: false } },
    { label: 'Complex numbers (no j)', params: { z1: [1, 2, 0], z2: [3, 4, 0], ij: '1', fourth: false } },
    { label: '3 × 21 = 63', params: { z1: [1, 1, 1], z2: [4, 2, 1], ij: '1', fourth: false } },
    { label: '(i − j)(i + j) = 0', params: { z1: [0, 1, -1], z2: [0, 1, 1], ij: '1', fourth: false } },
    { label: 'Table 1 with k', params: { z1: PAPER_Z1, z2: PAPER_Z2, fourth: true } },
  ],
  compute,
  readouts(p, o) {
    const t = lawSides(o, true);
    const rule = p.fourth ? 'i² = j² = k² = ijk = −1 (so ij = k, ji = −k)' : `i² = j² = −1, ij = ji = ${p.ij === '1' ? '+1' : '−1'}`;
    const rows: Readout[] = [
      { label: 'Rule', text: rule },
      { label: 'Product', tex: `z_1 z_2 = ${texPoly(o.product)}` },
      {
        label: 'Modulus law',
        tex:
          t.gap === null
            ? `|z_1|^2|z_2|^2 = ${texNumSci(o.mod1)} \\cdot ${texNumSci(o.mod2)} = ${t.lhs} \\;${o.holds ? '=' : '\\neq'}\\; ${t.rhs} = |z_1 z_2|^2`
            : `|z_1|^2|z_2|^2 = ${texNumSci(o.mod1)} \\cdot ${texNumSci(o.mod2)} \\;\\neq\\; |z_1 z_2|^2`,
      },
    ];
    if (t.gap !== null) rows.push({ label: 'Gap', text: verdictWords(o) });
    if (p.fourth) {
      const [a, b] = [[...p.z1, p.z1k], [...p.z2, p.z2k]];
      const sq = (xs: readonly number[]): string => xs.map((x) => (x < 0 ? `(${texNum(x)})^2` : `${texNum(x)}^2`)).join(' + ');
      rows.push({
        label: 'Euler’s four-square identity',
        tex: `(${sq(a)})(${sq(b)}) = ${sq(o.product)}`,
        display: true,
      });
    } else {
      const sign = p.ij === '1' ? '+' : '−';
      const both = `${sign}(b₁c₂ + c₁b₂) = ${o.mixedWords} lands in the real part, and b₁c₂ − c₁b₂ = ${o.missingWords} has no unit to go to`;
      if (!o.holds) rows.push({ label: 'What goes wrong', text: `${both}.` });
      else if (o.mixedWords === '0' && o.missingWords === '0')
        rows.push({ label: 'Why it holds', text: 'b₁c₂ + c₁b₂ = 0 and b₁c₂ − c₁b₂ = 0: no ij or ji term is left, so the rule for ij never comes into play.' });
      else rows.push({ label: 'Why it holds', text: `${both}; here the two happen to leave the squared length right.` });
    }
    return rows;
  },
  describe(p, o) {
    const rule = p.fourth ? 'With a fourth unit k (ij = k, ji = −k)' : `With ij = ji = ${p.ij === '1' ? '+1' : '−1'}`;
    const { a, b } = factors(p);
    const t = lawSides(o);
    const law = o.holds
      ? `|z₁|²|z₂|² = ${t.lhs} = |z₁z₂|²: the modulus law holds`
      : t.gap === null
        ? `|z₁|²|z₂|² = ${t.lhs} but |z₁z₂|² = ${t.rhs}: the modulus law fails`
        : `|z₁|²|z₂|² and |z₁z₂|² both round to ${t.lhs} but differ by ${t.gap}: the modulus law fails`;
    return `${rule}, (${polyWords(a)})(${polyWords(b)}) = ${polyWords(o.product)}, and ${law}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
