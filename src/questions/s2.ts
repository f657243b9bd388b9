// §2, Hamilton's triplets and the quaternion algebra (demos triplet-modulus, ijk-table, hamilton-product and
// conjugate-norm-inverse): Table 1's modulus and why it fails, ij = k but ji = −k, a product by eq. 6, the inverse.
import {
  add,
  conjugate,
  cross,
  dot3,
  inverse,
  multiply,
  norm,
  normSquared,
  scale,
  scale3,
  tripletModulus,
  tripletMultiply,
  vectorPart,
  type Quat,
  type Triplet,
} from '../math/index.ts';
import ijkTable from '../demos/ijk-table/index.ts';
import { field, taskOf } from './check.ts';
import { choices, defineQuestion, defineSetDemo } from './define.ts';
import type { Rng } from './seed.ts';
import type { QuestionDef } from './types.ts';
import { UNIT_NAMES, asNumber, asQuat, EXACT_MATCH, hiding, m, signed, texN, texQ, texV, wordsN, wordsQ } from './words.ts';

/** A triplet a + bi + cj with small whole parts, none of b and c zero (so that both mixed terms are there). */
function triplet(r: Rng): Triplet {
  const part = (): number => r.sign() * r.int(1, 6);
  return [r.int(-6, 6), part(), part()];
}

const texTriplet = (z: Triplet): string => texQ([z[0], z[1], z[2], 0]);

/** Two triplets whose product breaks the law of the modulus under both rules, with every value told apart. */
function failingPair(r: Rng): { z1: Triplet; z2: Triplet } {
  for (;;) {
    const z1 = triplet(r);
    const z2 = triplet(r);
    const lhs = tripletModulus(z1) * tripletModulus(z2);
    const plus = tripletModulus(tripletMultiply(z1, z2, 1));
    const minus = tripletModulus(tripletMultiply(z1, z2, -1));
    if (new Set([lhs, plus, minus]).size === 3) return { z1, z2 };
  }
}

const tableOneModulus = defineQuestion({
  id: 's2-table1-modulus',
  section: 's2',
  kind: 'compute',
  demo: 'triplet-modulus',
  mistakes: ['modulus-assumed', 'other-rule'],
  draw(r) {
    const { z1, z2 } = failingPair(r);
    const s = r.pick([1, -1] as const);
    const product = tripletMultiply(z1, z2, s);
    const value = tripletModulus(product);
    const lhs = tripletModulus(z1) * tripletModulus(z2);
    const rule = s > 0 ? '+1' : '-1';
    return {
      prompt: `With ${m('i^2 = j^2 = -1')} and ${m(`ij = ji = ${rule}`)}, multiply ${m(`z_1 = ${texTriplet(z1)}`)} by ${m(`z_2 = ${texTriplet(z2)}`)} term by term, as Table 1 does. What is the squared length ${m('|z_1 z_2|^2')} of the product?`,
      params: { z1, z2, ij: s > 0 ? '1' : '-1', fourth: false },
      hide: hiding(['Product', 'Modulus law', 'What goes wrong'], false),
      answer: {
        type: 'fields',
        fields: [field('modulus', '|z₁z₂|² =', 'number', asNumber(value), EXACT_MATCH, [
          { id: 'modulus-assumed', value: asNumber(lhs), feedback: `That is |z₁|²|z₂|² = ${tripletModulus(z1)} · ${tripletModulus(z2)} = ${lhs}, what the law of the modulus would give. Multiply the triplets out and add the squares of the product's parts: for triplets the law fails.` },
          { id: 'other-rule', value: asNumber(tripletModulus(tripletMultiply(z1, z2, -s as 1 | -1))), feedback: `That is the squared length with ij = ji = ${s > 0 ? '−1' : '+1'}. Here the rule is ij = ji = ${s > 0 ? '+1' : '−1'}: the mixed terms b₁c₂ ij + c₁b₂ ji go into the real part with that sign.` },
        ])],
      },
      hint: 'Multiply term by term, put i² = j² = −1 and the rule for ij and ji into the real part, then add the squares of the three parts. The demo works it term by term once you have answered.',
      right: `Right: |z₁z₂|² = ${value}, while |z₁|²|z₂|² = ${lhs}: the law of the modulus fails.`,
      solution: [
        `z_1 z_2 = (a_1a_2 - b_1b_2 - c_1c_2 ${s > 0 ? '+' : '-'} (b_1c_2 + c_1b_2)) + (a_1b_2 + b_1a_2)\\,i + (a_1c_2 + c_1a_2)\\,j`,
        `= ${texTriplet(product)}`,
        `|z_1|^2\\,|z_2|^2 = ${tripletModulus(z1)} \\cdot ${tripletModulus(z2)} = ${lhs},\\ \\text{but}`,
        `|z_1z_2|^2 = ${product.map((x) => (x < 0 ? `(${x})^2` : `${x}^2`)).join(' + ')} = ${value}`,
      ],
    };
  },
});

const whyModulusFails = defineQuestion({
  id: 's2-modulus-why',
  section: 's2',
  kind: 'choose',
  demo: 'triplet-modulus',
  mistakes: ['misconception'],
  draw(r) {
    const { z1, z2 } = failingPair(r);
    const lhs = tripletModulus(z1) * tripletModulus(z2);
    const rhs = tripletModulus(tripletMultiply(z1, z2, 1));
    const [b1c2, c1b2] = [z1[1] * z2[2], z1[2] * z2[1]];
    return {
      prompt: `Multiply ${m(`z_1 = ${texTriplet(z1)}`)} by ${m(`z_2 = ${texTriplet(z2)}`)} with ${m('ij = ji = 1')}, as Table 1 does: ${m(`|z_1|^2|z_2|^2 = ${lhs}`)} but ${m(`|z_1 z_2|^2 = ${rhs}`)}. What makes the law of the modulus fail?`,
      params: { z1, z2, ij: '1', fourth: false },
      answer: choices(
        r,
        { id: 'no-room', text: `The mixed terms ${m('b_1c_2\\,ij + c_1b_2\\,ji')} have no proper place among ${m('1, i, j')}.`, explanation: `With ij = ji they are thrown into the real part (${b1c2} + ${wordsN(c1b2)} here); with ij = −ji they leave (${b1c2} − ${wordsN(c1b2)}) ij, which none of 1, i, j can hold. A fourth unit k = ij takes it, and then the law holds.` },
        [
          { id: 'commutativity', text: `Multiplication is not commutative: ${m('ij \\ne ji')}.`, mistake: 'misconception', explanation: 'That is the paper’s reason, but this product uses ij = ji and is commutative, and the law still fails. Giving up ij = ji was Hamilton’s way out, not the cause.' },
          { id: 'arithmetic', text: `An arithmetic slip: the paper wrote ${m('20^2')} as 200.`, mistake: 'misconception', explanation: 'The paper did write 200 for 20² in Table 1, but with 400 its sum is 714, still not 3034, and here too the two sides differ without any slip.' },
          { id: 'reals-only', text: 'The law of the modulus holds only for real numbers.', mistake: 'misconception', explanation: 'Complex numbers keep it: (1 + 2i)(3 + 4i) = −5 + 10i, and 5² + 10² = 125 = 5 · 25. Quaternions keep it too (Euler’s four-square identity).' },
        ],
      ),
      hint: 'Look at where the demo puts the terms with ij and ji.',
      right: 'Right.',
      solution: [`b_1c_2\\,ij + c_1b_2\\,ji = ${b1c2} + ${signed(String(c1b2))} = ${b1c2 + c1b2}\\ \\text{(with } ij = ji = 1\\text{, in the real part)}`, `|z_1|^2|z_2|^2 = ${lhs} \\ne ${rhs} = |z_1z_2|^2`],
    };
  },
});

const BASIS_Q: readonly Quat[] = [
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

/** Two different units among i, j, k, by index 0–2. */
function unitPair(r: Rng): [number, number] {
  const a = r.int(0, 2);
  return [a, (a + r.int(1, 2)) % 3];
}

const cycleLine = (a: number, b: number): string => {
  const forward = (b - a + 3) % 3 === 1;
  return `${UNIT_NAMES[a]} \\to ${UNIT_NAMES[b]}\\ \\text{goes ${forward ? 'with' : 'against'} the cycle } i \\to j \\to k \\to i`;
};

const unitProduct = defineQuestion({
  id: 's2-unit-product',
  section: 's2',
  kind: 'predict',
  demo: 'ijk-table',
  mistakes: ['other-order', 'square-rule'],
  draw(r) {
    const [a, b] = unitPair(r);
    const product = multiply(BASIS_Q[a]!, BASIS_Q[b]!);
    const [na, nb] = [UNIT_NAMES[a]!, UNIT_NAMES[b]!];
    return {
      prompt: `What is the product ${m(na + nb)} (${m(na)} on the left)? Type it as a quaternion, for example -k.`,
      params: { row: na, col: nb },
      hide: hiding(['Product', 'Reversed', 'Order', 'Cycle', 'Right-hand rule', 'Where it comes from'], true),
      answer: {
        type: 'fields',
        fields: [field('product', `${na}${nb} =`, 'quaternion', asQuat(product), EXACT_MATCH, [
          { id: 'other-order', value: asQuat(scale(product, -1)), feedback: `That is ${nb}${na}, the product the other way round. Reversing the order reverses the sign: ${na}${nb} = ${wordsQ(product)}, while ${nb}${na} = ${wordsQ(scale(product, -1))}.` },
          { id: 'square-rule', value: [-1, 0, 0, 0], feedback: `−1 is the square of one unit (i² = j² = k² = −1). The product of two different units is the third unit, with a sign from the cycle i → j → k → i.` },
        ])],
      },
      hint: 'Follow the cycle i → j → k → i: along it the product is the third unit, against it minus the third unit.',
      right: `Right: ${na}${nb} = ${wordsQ(product)}.`,
      solution: [cycleLine(a, b), `${nb}${na} = ${texQ(scale(product, -1))},\\qquad ${na}${nb} = ${texQ(product)}`],
    };
  },
});

const UNIT_LABELS = ['1', 'i', 'j', 'k'] as const;

const ijkCell = defineSetDemo({
  id: 's2-ijk-cell',
  section: 's2',
  kind: 'set-demo',
  demo: 'ijk-table',
  model: ijkTable,
  mistakes: ['other-order'],
  draw(r) {
    const [a, b] = unitPair(r);
    const target = multiply(BASIS_Q[a]!, BASIS_Q[b]!);
    const unit = target.findIndex((x) => x !== 0);
    const sign = target[unit]! > 0 ? 1 : -1;
    const name = `${sign < 0 ? '-' : ''}${UNIT_LABELS[unit]}`;
    return {
      prompt: `Pick the cell of the table (row: the left factor, column: the right factor) whose product is exactly ${m(name)}, with two different units.`,
      params: { row: '1', col: '1' },
      answer: {
        type: 'demo',
        task: {
          requires: {},
          tolerance: 0,
          target: [unit, sign],
          examples: { right: { row: UNIT_NAMES[a]!, col: UNIT_NAMES[b]! }, wrong: [{ mistake: 'other-order', params: { row: UNIT_NAMES[b]!, col: UNIT_NAMES[a]! } }] },
        },
      },
      hint: `Along the cycle i → j → k → i the product is plus the third unit, against it minus. ${name.replace('-', '−')} needs the two other units.`,
      right: `Right: ${UNIT_NAMES[a]}${UNIT_NAMES[b]} = ${name.replace('-', '−')}.`,
      solution: [cycleLine(a, b), `${UNIT_NAMES[a]}${UNIT_NAMES[b]} = ${name}`],
    };
  },
  judge(variant, o, p) {
    const [unit, sign] = taskOf(variant).target;
    if (p.row === p.col || p.row === '1' || p.col === '1') return { correct: false, feedback: `That cell is ${o.product}; ${variant.hint}` };
    if (o.unit === unit && o.sign === sign) return { correct: true, feedback: variant.right };
    if (o.unit === unit) return { correct: false, mistake: 'other-order', feedback: `That cell is ${p.row}${p.col} = ${o.product}: the right units in the wrong order. The row is the left factor; swapping the factors changes the sign.` };
    return { correct: false, feedback: `That cell is ${p.row}${p.col} = ${o.product}. ${variant.hint}` };
  },
});

/** A quaternion with small whole parts, its vector part not zero. */
function smallQuat(r: Rng): Quat {
  for (;;) {
    const q: Quat = [r.int(-3, 3), r.int(-3, 3), r.int(-3, 3), r.int(-3, 3)];
    if (q[1] !== 0 || q[2] !== 0 || q[3] !== 0) return q;
  }
}

const productEq6 = defineQuestion({
  id: 's2-product-eq6',
  section: 's2',
  kind: 'compute',
  demo: 'hamilton-product',
  mistakes: ['cross-sign', 'dot-sign', 'no-cross'],
  draw(r) {
    let p: Quat, q: Quat;
    do {
      p = smallQuat(r);
      q = smallQuat(r);
    } while (dot3(vectorPart(p), vectorPart(q)) === 0 || cross(vectorPart(p), vectorPart(q)).every((x) => x === 0));
    const pv = vectorPart(p);
    const qv = vectorPart(q);
    const d = dot3(pv, qv);
    const c = cross(pv, qv);
    const pq = multiply(p, q);
    const noCross: Quat = [pq[0], pq[1] - c[0], pq[2] - c[1], pq[3] - c[2]];
    return {
      prompt: `Let ${m(`P = ${texQ(p)}`)} and ${m(`Q = ${texQ(q)}`)}. Compute ${m('PQ')} with eq. 6, ${m('PQ = p_0q_0 - \\vec p\\cdot\\vec q + p_0\\vec q + q_0\\vec p + \\vec p\\times\\vec q')}.`,
      params: { p, q },
      hide: hiding(['PQ', 'QP', 'PQ − QP'], false),
      answer: {
        type: 'fields',
        fields: [field('pq', 'PQ =', 'quaternion', asQuat(pq), EXACT_MATCH, [
          { id: 'cross-sign', value: asQuat(multiply(q, p)), feedback: `The cross product has the wrong sign: q⃗ × p⃗ = −p⃗ × q⃗, which makes it QP, the product in the other order. For PQ the cross product is p⃗ × q⃗ = ${wordsQ([0, ...c])}.` },
          { id: 'dot-sign', value: asQuat(add(pq, [2 * d, 0, 0, 0])), feedback: `The real part has the wrong sign of the dot product: it is p₀q₀ − p⃗·q⃗ = ${p[0] * q[0]} − ${d} (from i² = j² = k² = −1).` },
          { id: 'no-cross', value: asQuat(noCross), feedback: `The cross product p⃗ × q⃗ = ${wordsQ([0, ...c])} is missing from the vector part: it comes from ij = k, jk = i, ki = j and their reverses.` },
        ])],
      },
      hint: 'Work out p⃗·q⃗ and p⃗ × q⃗ first (the demo shows both), then put the five terms of eq. 6 together.',
      right: `Right: PQ = ${wordsQ(pq)}.`,
      solution: [
        `\\vec p\\cdot\\vec q = ${texN(d)},\\qquad \\vec p\\times\\vec q = ${texV(c)}`,
        `PQ = (p_0q_0 - \\vec p\\cdot\\vec q) + p_0\\vec q + q_0\\vec p + \\vec p\\times\\vec q = (${texN(p[0] * q[0])} - ${signed(texN(d))}) + ${texV(scale3(qv, p[0]))} + ${texV(scale3(pv, q[0]))} + ${texV(c)}`,
        `= ${texQ(pq)}`,
      ],
    };
  },
});

const inverseQuestion = defineQuestion({
  id: 's2-inverse',
  section: 's2',
  kind: 'compute',
  demo: 'conjugate-norm-inverse',
  mistakes: ['conjugate-for-inverse', 'norm-not-squared'],
  draw(r) {
    let q: Quat;
    do q = smallQuat(r);
    while (normSquared(q) < 2);
    const n2 = normSquared(q);
    const inv = inverse(q);
    return {
      prompt: `Let ${m(`q = ${texQ(q)}`)}. Compute its inverse ${m('q^{-1}')}, the quaternion with ${m('q\\,q^{-1} = 1')}.`,
      params: { q },
      hide: hiding(['Inverse q*/N²(q)', 'Check'], false, false),
      answer: {
        type: 'fields',
        fields: [field('inverse', 'q⁻¹ =', 'quaternion', asQuat(inv), EXACT_MATCH, [
          { id: 'conjugate-for-inverse', value: asQuat(conjugate(q)), feedback: `That is the conjugate q*. It is the inverse only for a unit quaternion; here N²(q) = ${n2}, so q q* = ${n2}, not 1. Divide q* by N²(q).` },
          { id: 'norm-not-squared', value: asQuat(scale(conjugate(q), 1 / norm(q))), feedback: `That is q*/N(q). Since q q* = N²(q) = ${n2}, the inverse is q* divided by N²(q), the square of the norm.` },
        ])],
      },
      hint: 'Multiply q q⁻¹ = 1 on the left by q*: q* q = N²(q), so q⁻¹ = q*/N²(q).',
      right: `Right: q⁻¹ = q*/${n2} = ${wordsQ(inv)}.`,
      solution: [
        `q^{*} = ${texQ(conjugate(q))},\\qquad N^2(q) = ${q.map((x) => (x < 0 ? `(${x})^2` : `${x}^2`)).join(' + ')} = ${n2}`,
        `q^{-1} = \\frac{q^{*}}{N^2(q)} = \\tfrac{1}{${n2}}\\left(${texQ(conjugate(q))}\\right)`,
      ],
    };
  },
});

export const S2: readonly QuestionDef[] = [tableOneModulus, whyModulusFails, unitProduct, ijkCell, productEq6, inverseQuestion];
