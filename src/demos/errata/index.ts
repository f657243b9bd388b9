// Demo errata (paper §1 to §6, see ERRATA.md): each formula the paper prints wrongly, printed
// beside corrected, with the entries that differ marked, and a live check on the reader's numbers
// (an axis, an angle β, a vector v, and two triplets for Table 1) that shows the printed version
// failing where it does; the slips that do not depend on the reader's numbers (§4's worked example,
// §6's table number) are shown with their values. No 3D view: the panel is the demo.
import {
  add3,
  axisAngleMatrix,
  conjugate,
  cross,
  degToRad,
  dot3,
  fromAxisAngle,
  length3,
  maxAbsDiff,
  multiply,
  multiplyMat3Vec3,
  negate3,
  normalize3,
  pure,
  rotateVector,
  scale3,
  sub3,
  toMatrix3,
  tripletModulus,
  tripletMultiply,
  vectorPart,
  type Mat3,
  type Quat,
  type Triplet,
  type Vec3,
} from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { num, texNum, texVec, vecWords } from '../common/format.ts';
import { printedMatrix4 } from '../common/eq1.ts';
import { paperFormMatrix } from '../common/paper-matrix.ts';

import { DEMO_CARD_NAMES } from './notes.ts';
import { EXAMPLE_AXIS, EXAMPLE_TURN_DEG, EXAMPLE_V, ITEMS, LIVE_ITEMS, PAPER_Z1, PAPER_Z2 } from './data.ts';

const params = [
  param.choice({
    name: 'show',
    label: 'Show',
    default: 'all',
    options: [{ value: 'all', label: 'All of them' }, ...ITEMS.map((id) => ({ value: id, label: DEMO_CARD_NAMES[id] }))],
    help: 'All the misprinted formulas, or one of them.',
  }),
  param.axis({
    name: 'axis',
    label: 'Axis u',
    default: [1, 2, 3],
    help: 'The axis for eq. 1 and for Q = cos(β/2) + u sin(β/2); normalised before use.',
    presets: [
      { label: 'i (x)', value: [1, 0, 0] },
      { label: 'k (z)', value: [0, 0, 1] },
      { label: '(1, 2, 3)', value: [1, 2, 3] },
      { label: '(1, 1, 1)', value: [1, 1, 1] },
    ],
  }),
  param.angle({ name: 'angle', label: 'Angle β', default: 60, min: -360, max: 360, step: 1, help: 'The angle of the turn, in degrees.' }),
  param.vector({ name: 'v', label: 'Vector v', default: [1, 0.5, 1], min: -2, max: 2, step: 0.05, help: 'The vector the matrices act on.' }),
  param.vector({
    name: 'z1',
    label: 'Triplet z₁ = a + b i + c j',
    default: PAPER_Z1,
    min: -20,
    max: 20,
    step: 1,
    componentLabels: ['a', 'b', 'c'],
    help: "The first of Table 1's triplets (the paper's: 1 + 2i + 6j).",
  }),
  param.vector({
    name: 'z2',
    label: 'Triplet z₂ = a + b i + c j',
    default: PAPER_Z2,
    min: -20,
    max: 20,
    step: 1,
    componentLabels: ['a', 'b', 'c'],
    help: "The second of Table 1's triplets (the paper's: −4 + 3i + 7j).",
  }),
  param.choice({
    name: 'ij',
    label: 'Triplet rule',
    default: '1',
    options: [
      { value: '1', label: 'ij = ji = 1 (Table 1)' },
      { value: '-1', label: 'ij = ji = −1' },
    ],
    help: 'Which value Hamilton tried for the mixed products of i and j.',
  }),
] as const;

export type ErrataParams = ParamsOf<typeof params>;

/** Eq. 1's 3×3 part exactly as printed: the third row has u_x u_y − s u_y and u_x u_z + s u_x. */
export function printedEq1(u: Vec3, beta: number): Mat3 {
  const m = printedMatrix4(u, Math.cos(beta), Math.sin(beta));
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/** §5's first term matrix as printed: (2q0² − 1) on the diagonal and, by a slip, in row 1, column 3. */
export function printedTerm1(q0: number): Mat3 {
  const d = 2 * q0 * q0 - 1;
  return [d, 0, d, 0, d, 0, 0, 0, d];
}
export function correctTerm1(q0: number): Mat3 {
  const d = 2 * q0 * q0 - 1;
  return [d, 0, 0, 0, d, 0, 0, 0, d];
}

/** §5's matrix of 2(q⃗·v)q⃗ (2q⃗q⃗ᵀ), printed with 2q3 in row 3, column 3, or corrected with 2q3². */
export function term2Matrix(q1: number, q2: number, q3: number, printed: boolean): Mat3 {
  return [
    2 * q1 * q1, 2 * q1 * q2, 2 * q1 * q3,
    2 * q1 * q2, 2 * q2 * q2, 2 * q2 * q3,
    2 * q1 * q3, 2 * q2 * q3, printed ? 2 * q3 : 2 * q3 * q3,
  ];
}

/** §5's third matrix (its entries are right): the matrix of 2q0(q⃗×v). */
export function term3Matrix(q0: number, q1: number, q2: number, q3: number): Mat3 {
  return [0, -2 * q0 * q3, 2 * q0 * q2, 2 * q0 * q3, 0, -2 * q0 * q1, -2 * q0 * q2, 2 * q0 * q1, 0];
}

/** The final matrix of §5 as printed: row 1, column 3 reads 2q0² − 1. */
export function printedFinal(q: readonly [number, number, number, number]): Mat3 {
  const m = [...paperFormMatrix(q)];
  m[2] = 2 * q[0] * q[0] - 1;
  return m as unknown as Mat3;
}

// Agreement is judged to 1e-9: far above the rounding of these few products of numbers of size ≤ 2
// (about 1e-15), far below anything the cards show (three decimals).
const GAP_TOL = 1e-9;

/** 1 where two matrices differ (beyond rounding), else 0. */
function mask(a: Mat3, b: Mat3): number[] {
  return a.map((x, i) => (Math.abs(x - b[i]!) > GAP_TOL ? 1 : 0));
}

function matrixItem(printed: Mat3, correct: Mat3, v: Vec3) {
  const printedV = multiplyMat3Vec3(printed, v);
  const correctV = multiplyMat3Vec3(correct, v);
  const gap = maxAbsDiff(printedV, correctV);
  return { printed, correct, mask: mask(printed, correct), printedV, correctV, gap, fails: gap > GAP_TOL };
}

/** Table 1 worked out: the product, |z1|²|z2|² and |z1 z2|² (squared moduli, as the table uses them). */
function table1(z1: Triplet, z2: Triplet, ij: 1 | -1) {
  const product = tripletMultiply(z1, z2, ij);
  const lhs = tripletModulus(z1) * tripletModulus(z2);
  const rhs = tripletModulus(product);
  return { product, lhs, rhs, holds: Math.abs(lhs - rhs) <= GAP_TOL * Math.max(1, lhs) };
}

/**
 * ERRATA 11: §3 says the quaternions that are not pure are closed under multiplication. The reader's
 * Q = cos(β/2) + û sin(β/2) has Q·Q = cos β + û sin β, which is pure exactly when cos β = 0, that is
 * β = ±90° or ±270° (β in degrees, tested exactly); Q itself is pure when β = ±180°. (1 + i)² = 2i is
 * a counterexample whatever the reader sets.
 */
function closureCheck(angleDeg: number, u: Vec3, q: Quat) {
  const qq = multiply(q, q);
  const beta = degToRad(angleDeg);
  const formula: Quat = [Math.cos(beta), u[0] * Math.sin(beta), u[1] * Math.sin(beta), u[2] * Math.sin(beta)];
  const qPure = Math.abs(angleDeg % 360) === 180;
  const squarePure = Math.abs(angleDeg % 180) === 90;
  return {
    counterexample: squarePure,
    outputs: {
      /** Q·Q by the Hamilton product (src/math). */
      closureSquare: qq,
      /** cos β + û sin β, what Q·Q should be: 0 up to rounding from closureSquare. */
      closureFormulaGap: maxAbsDiff(qq, formula),
      closureQPure: qPure,
      closureSquarePure: squarePure,
      /** (1 + i)(1 + i) by the Hamilton product: 2i. */
      closureOnePlusI: multiply([1, 1, 0, 0], [1, 1, 0, 0]),
    },
  };
}

/**
 * ERRATA 12: §3's real part of Q p⃗ R, with the paper's own step r0 = q0. On the reader's numbers:
 * p⃗ = v, q⃗ = the vector part of Q, and r⃗ = w = Q v Q*, the turned v (any r⃗ outside the plane of p⃗
 * and q⃗ shows the first slip, any r⃗ not at right angles to p⃗ the second; w is the vector the other
 * cards already use). R = q0 + w is then a quaternion like any other; nothing needs it to be a unit.
 */
function tripleCheck(q: Quat, v: Vec3) {
  const q0 = q[0];
  const qv = vectorPart(q);
  const r = rotateVector(q, v);
  const pq_r = dot3(cross(v, qv), r); // (p⃗ × q⃗)·r⃗
  const pr_q = dot3(cross(v, r), qv); // (p⃗ × r⃗)·q⃗: the print says it equals (p⃗ × q⃗)·r⃗; it is minus it
  const ungrouped = -q0 * dot3(qv, v) - q0 * dot3(v, r); // −q0(q⃗·p⃗) − q0(p⃗·r⃗)
  const groupedPrinted = -q0 * dot3(sub3(qv, r), v); // −q0(q⃗ − r⃗)·p⃗
  const groupedCorrect = -q0 * dot3(add3(qv, r), v); // −q0(q⃗ + r⃗)·p⃗
  const R: Quat = [q0, r[0], r[1], r[2]];
  const real = multiply(multiply(q, pure(v)), R)[0];
  // At R = Q* (r⃗ = −q⃗): the real part by the Hamilton product, and the printed final line there.
  const minusQ = negate3(qv);
  const realAtConjugate = multiply(multiply(q, pure(v)), conjugate(q))[0];
  const printedLineAtConjugate = -q0 * dot3(sub3(qv, minusQ), v) + dot3(cross(v, minusQ), qv);
  const swapGap = Math.abs(pr_q - pq_r);
  const groupGap = Math.abs(groupedPrinted - ungrouped);
  return {
    fails: swapGap > GAP_TOL || groupGap > GAP_TOL,
    gap: Math.max(swapGap, groupGap),
    outputs: {
      tripleR: r,
      tripleQ0: q0,
      tripleQVector: qv,
      triplePQR: pq_r,
      triplePRQ: pr_q,
      tripleSwapFails: swapGap > GAP_TOL,
      tripleUngrouped: ungrouped,
      tripleGroupedPrinted: groupedPrinted,
      tripleGroupedCorrect: groupedCorrect,
      tripleGroupFails: groupGap > GAP_TOL,
      /** The real part of Q p⃗ R by the Hamilton product (src/math). */
      tripleReal: real,
      /** The paper's last line, −q0(q⃗ − r⃗)·p⃗ + (p⃗ × r⃗)·q⃗, and the correct one, −q0(q⃗ + r⃗)·p⃗ − (p⃗ × r⃗)·q⃗. */
      triplePrintedLine: groupedPrinted + pr_q,
      tripleCorrectLine: groupedCorrect - pr_q,
      tripleRealAtConjugate: realAtConjugate,
      triplePrintedLineAtConjugate: printedLineAtConjugate,
      tripleGap: Math.max(swapGap, groupGap),
    },
  };
}

/**
 * ERRATA 13: §4's worked example, Q j Q* with Q = √2/2 + (√2/2) i, by src/math: the two terms of
 * its last lines as they should be and as printed. The product (Q j) Q* is (0 + a⃗)(r0 + r⃗) with
 * a⃗ = Q j's vector part, r0 = √2/2 and r⃗ = −(√2/2) i: its vector part is r0 a⃗ + a⃗ × r⃗ (a⃗·r⃗ = 0).
 */
function workedExample() {
  const Q = fromAxisAngle(EXAMPLE_AXIS, degToRad(EXAMPLE_TURN_DEG));
  const Qv = multiply(Q, pure(EXAMPLE_V));
  const a = vectorPart(Qv);
  const star = conjugate(Q);
  const r0 = star[0];
  const r = vectorPart(star);
  const scaled = scale3(a, r0);
  const crossed = cross(a, r);
  // As printed: the cross product with +(√2/2) i, and the last line's terms √2 times too large.
  const printedCross = cross(a, negate3(r));
  const printedScaled = a;
  const printedCrossTerm = scale3(crossed, Math.SQRT2);
  const printedSum = add3(printedScaled, printedCrossTerm);
  return {
    exampleQ: Q,
    exampleQv: Qv,
    exampleScaled: scaled,
    exampleCross: crossed,
    exampleSum: add3(scaled, crossed),
    /** Q j Q* by the Hamilton product: 0 + 0i + 0j + 1k. */
    exampleProduct: multiply(Qv, star),
    /** The determinant as printed, with the row (√2/2, 0, 0): (0, ½, −½). */
    examplePrintedCross: printedCross,
    /** The printed last line's four terms, read literally: j√2/2 + (√2/2)k and −j√2/2 + (√2/2)k. */
    examplePrintedScaled: printedScaled,
    examplePrintedCrossTerm: printedCrossTerm,
    /** Their sum, read literally: √2 k. */
    examplePrintedSum: printedSum,
  };
}
const EXAMPLE = workedExample();

export function compute(p: ErrataParams) {
  const u = normalize3(p.axis);
  const beta = degToRad(p.angle);
  const q = fromAxisAngle(u, beta);
  const [q0, q1, q2, q3] = q;
  const eq1 = matrixItem(printedEq1(u, beta), axisAngleMatrix(u, beta), p.v);
  const term1 = matrixItem(printedTerm1(q0), correctTerm1(q0), p.v);
  const term2 = matrixItem(term2Matrix(q1, q2, q3, true), term2Matrix(q1, q2, q3, false), p.v);
  const final = matrixItem(printedFinal(q), paperFormMatrix(q), p.v);
  const t3 = term3Matrix(q0, q1, q2, q3);
  const term3MatrixV = multiplyMat3Vec3(t3, p.v);
  const term3LabelV = scale3(cross(p.v, [q1, q2, q3]), 2 * q0 * q0);
  const term3Gap = maxAbsDiff(term3MatrixV, term3LabelV);
  const ij = p.ij === '1' ? 1 : -1;
  const mine = table1(p.z1, p.z2, ij);
  const paper = table1(PAPER_Z1, PAPER_Z2, 1);
  const closure = closureCheck(p.angle, u, q);
  const triple = tripleCheck(q, p.v);
  const failsBy: Record<(typeof LIVE_ITEMS)[number], boolean> = {
    eq1: eq1.fails,
    term1: term1.fails,
    term2: term2.fails,
    term3: term3Gap > GAP_TOL,
    final: final.fails,
    closure: closure.counterexample,
    triple: triple.fails,
  };
  // The closure check is yes or no (is Q·Q pure?), so it has no error to add to the largest one.
  const gaps = [eq1.gap, term1.gap, term2.gap, term3Gap, final.gap, triple.gap];
  return {
    q,
    unitAxis: u,
    /** The true image of v (three.js or any library gives the same): the corrected final matrix times v. */
    w: rotateVector(q, p.v),
    vLength: length3(p.v),
    eq1Printed: eq1.printed,
    eq1Correct: eq1.correct,
    eq1Mask: eq1.mask,
    eq1PrintedV: eq1.printedV,
    eq1CorrectV: eq1.correctV,
    eq1Gap: eq1.gap,
    eq1PrintedLength: length3(eq1.printedV),
    term1Printed: term1.printed,
    term1Correct: term1.correct,
    term1Mask: term1.mask,
    term1PrintedV: term1.printedV,
    term1CorrectV: term1.correctV,
    term1Gap: term1.gap,
    term2Printed: term2.printed,
    term2Correct: term2.correct,
    term2Mask: term2.mask,
    term2PrintedV: term2.printedV,
    term2CorrectV: term2.correctV,
    term2Gap: term2.gap,
    term3Matrix: t3,
    term3MatrixV,
    term3LabelV,
    term3Gap,
    finalPrinted: final.printed,
    finalCorrect: final.correct,
    finalMask: final.mask,
    finalPrintedV: final.printedV,
    finalCorrectV: final.correctV,
    finalGap: final.gap,
    /** The corrected final matrix against the library's rotation matrix of Q: 0 up to rounding. */
    finalAgainstLibrary: maxAbsDiff(final.correct, toMatrix3(q)),
    tableProduct: mine.product,
    tableLhs: mine.lhs,
    tableRhs: mine.rhs,
    tableHolds: mine.holds,
    paperProduct: paper.product,
    paperLhs: paper.lhs,
    paperRhs: paper.rhs,
    ...closure.outputs,
    ...triple.outputs,
    ...EXAMPLE,
    failing: LIVE_ITEMS.filter((id) => failsBy[id]).length,
    /** How many items are counted in `failing`: those checked on the reader's axis, angle and v. */
    liveItems: LIVE_ITEMS.length,
    largestGap: Math.max(...gaps),
  };
}
export type ErrataOutputs = ReturnType<typeof compute>;

/** "5 of the 7 printed formulas and claims that can be tried on these numbers are wrong for them". */
function countWords(o: ErrataOutputs, these: string): string {
  const n = o.failing;
  const of = `of the ${o.liveItems} printed formulas and claims that can be tried on ${these} numbers`;
  return n === 0 ? `none ${of} is wrong for them` : `${n} ${of} ${n === 1 ? 'is' : 'are'} wrong for them`;
}

export default defineDemo({
  id: 'errata',
  title: "The paper's misprints, checked on your numbers",
  summary:
    "Each formula or statement the paper prints wrongly (eq. 1's third row, Table 1's arithmetic, §3's closure claim and triple product, §4's worked example, three matrices of §5, §6's table number), printed beside corrected with the differing parts marked, and tried on the reader's own axis, angle, vector and triplets where it depends on them.",
  paperRef: '§1 eq. 1, §2 Table 1, §3, §4, §5, §6',
  params,
  presets: [
    { label: 'A tilted axis: every printed formula fails', params: { axis: [1, 2, 3], angle: 60, v: [1, 0.5, 1] } },
    { label: 'Axis i: eq. 1 agrees by luck', params: { axis: [1, 0, 0], angle: 60, v: [1, 0.5, 1], show: 'eq1' } },
    { label: "Table 1's triplets", params: { show: 'table1', z1: PAPER_Z1, z2: PAPER_Z2, ij: '1' } },
    { label: 'β = 90°: Q·Q is pure', params: { show: 'closure', angle: 90 } },
  ],
  compute,
  readouts(p, o) {
    const words = countWords(o, 'your');
    return [
      { label: 'Your numbers', tex: `\\hat u = ${texVec(o.unitAxis)},\\ \\beta = ${texNum(p.angle)}^\\circ,\\ v = ${texVec(p.v)}` },
      {
        label: 'Printed formulas',
        text: `${words[0]!.toUpperCase()}${words.slice(1)} (largest error ${num(o.largestGap)}). The other errata (Table 1's arithmetic, §4's worked example, §6's table number) do not depend on your numbers.`,
      },
      {
        label: 'Table 1',
        text: `|z₁|²·|z₂|² = ${num(o.tableLhs)}, |z₁z₂|² = ${num(o.tableRhs)}: ${o.tableHolds ? 'equal here' : 'not equal, so the law of moduli fails'}.`,
      },
    ];
  },
  describe(p, o) {
    return `With u = ${vecWords(o.unitAxis)}, β = ${num(p.angle)}° and v = ${vecWords(p.v)}, ${countWords(o, 'these')}; in Table 1, |z₁|²|z₂|² = ${num(o.tableLhs)} and |z₁z₂|² = ${num(o.tableRhs)}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createErrataPanel),
});
