// §5, the matrix of Q v Q* (demo matrix-form): an entry of M(Q), where the transposed matrix takes a vector, and what
// the transpose is.
import { degToRad, fromAxisAngle, multiplyMat3Vec3, radToDeg, toMatrix3, transpose3, type Quat, type Vec3 } from '../math/index.ts';
import { field } from './check.ts';
import { choices, defineQuestion } from './define.ts';
import type { Rng } from './seed.ts';
import type { KnownMistake, QuestionDef } from './types.ts';
import { BASIS, UNIT_NAMES, asNumber, asVector, clean, EXACT_MATCH, hiding, m, signed, texDeg, texFrac, texQ, texV, within, wordsN, wordsV } from './words.ts';

/** Whole 4-tuples of length n: Q = (a + bi + cj + dk)/n is a unit quaternion with rational parts, none of them 0. */
const RATIONAL_UNITS: readonly { parts: Quat; n: number }[] = [
  { parts: [1, 1, 1, 1], n: 2 },
  { parts: [1, 2, 2, 4], n: 5 },
  { parts: [1, 1, 3, 5], n: 6 },
  { parts: [2, 2, 4, 5], n: 7 },
  { parts: [2, 4, 5, 6], n: 9 },
];

/** A unit quaternion with rational parts, q₀ > 0, its vector part's components in a random order and with random signs. */
function rationalUnit(r: Rng): { whole: Quat; n: number; q: Quat } {
  const pick = r.pick(RATIONAL_UNITS);
  const order = r.shuffle([0, 1, 2, 3]);
  const parts = order.map((i) => pick.parts[i]!);
  const whole: Quat = [parts[0]!, r.sign() * parts[1]!, r.sign() * parts[2]!, r.sign() * parts[3]!];
  return { whole, n: pick.n, q: whole.map((x) => x / pick.n) as unknown as Quat };
}

/**
 * The off-diagonal entries of M(Q) (§5): 2 q_a q_b + sign · 2 q₀ q_c, by row and column (0-based). Their transposes
 * differ only in the sign of the q₀ term.
 */
const OFF_DIAGONAL: readonly { row: number; col: number; a: number; b: number; c: number; sign: 1 | -1 }[] = [
  { row: 0, col: 1, a: 1, b: 2, c: 3, sign: -1 },
  { row: 0, col: 2, a: 1, b: 3, c: 2, sign: 1 },
  { row: 1, col: 0, a: 1, b: 2, c: 3, sign: 1 },
  { row: 1, col: 2, a: 2, b: 3, c: 1, sign: -1 },
  { row: 2, col: 0, a: 1, b: 3, c: 2, sign: -1 },
  { row: 2, col: 1, a: 2, b: 3, c: 1, sign: 1 },
];

const matrixEntry = defineQuestion({
  id: 's5-matrix-entry',
  section: 's5',
  kind: 'compute',
  demo: 'matrix-form',
  mistakes: ['transposed', 'printed'],
  draw(r) {
    const { whole, n, q } = rationalUnit(r);
    const e = r.pick(OFF_DIAGONAL);
    const matrix = toMatrix3(q);
    const value = matrix[e.row * 3 + e.col]!;
    const mistakes: KnownMistake[] = [
      { id: 'transposed', value: asNumber(matrix[e.col * 3 + e.row]!), feedback: `That is the entry in row ${e.col + 1}, column ${e.row + 1}: the transposed matrix, which is Q* v Q, the turn the other way. The sign of the 2q₀ term is what differs.` },
    ];
    if (e.row === 0 && e.col === 2) {
      mistakes.push({ id: 'printed', value: asNumber(2 * q[0] * q[0] - 1), feedback: 'That is 2q₀² − 1, the paper’s misprint in row 1, column 3 of its final matrix (see the erratum): the entry is 2q₁q₃ + 2q₀q₂.' });
    }
    const angle = radToDeg(2 * Math.acos(q[0]));
    const formula = `2q_${e.a}q_${e.b} ${e.sign > 0 ? '+' : '-'} 2q_0q_${e.c}`;
    return {
      prompt: `Let ${m(`Q = \\tfrac{1}{${n}}(${texQ(whole)})`)}, a unit quaternion. What is the entry in row ${e.row + 1}, column ${e.col + 1} of its matrix ${m('M(Q)')}, the one with ${m('M(Q)\\,v = Q\\,v\\,Q^{*}')}? Give it exactly (a fraction) or to at least two decimals.`,
      params: { axis: [whole[1], whole[2], whole[3]], angle, transpose: false },
      hide: hiding([], false),
      answer: { type: 'fields', fields: [field('entry', `M(${e.row + 1}, ${e.col + 1}) =`, 'number', asNumber(value), EXACT_MATCH, mistakes)] },
      hint: `Find the entry in the matrix of §5 (row ${e.row + 1}, column ${e.col + 1}) and put in q₀, q₁, q₂, q₃.`,
      right: `Right: the entry is ${wordsN(value)}.`,
      solution: [
        `q_0 = ${texFrac(whole[0], n)},\\ q_1 = ${texFrac(whole[1], n)},\\ q_2 = ${texFrac(whole[2], n)},\\ q_3 = ${texFrac(whole[3], n)}`,
        `M_{${e.row + 1}${e.col + 1}} = ${formula} = \\tfrac{2}{${n * n}}\\left(${signed(String(whole[e.a]! * whole[e.b]!))} ${e.sign > 0 ? '+' : '-'} ${signed(String(whole[0] * whole[e.c]!))}\\right) = ${texFrac(2 * (whole[e.a]! * whole[e.b]! + e.sign * whole[0] * whole[e.c]!), n * n)}`,
      ],
    };
  },
});

const transposeTurn = defineQuestion({
  id: 's5-transpose-turn',
  section: 's5',
  kind: 'predict',
  demo: 'matrix-form',
  mistakes: ['other-direction'],
  draw(r) {
    const a = r.int(0, 2);
    const b = (a + r.int(1, 2)) % 3;
    const theta = r.pick([60, 90, 120, 150, -90]);
    const v = clean(BASIS[b]!.map((x, i) => x + (i === a ? r.int(0, 1) : 0)) as unknown as Vec3);
    const m3 = toMatrix3(fromAxisAngle(BASIS[a]!, degToRad(theta)));
    const w = clean(multiplyMat3Vec3(transpose3(m3), v));
    return {
      prompt: `The turn by ${m(`\\theta = ${texDeg(theta)}`)} about ${m(UNIT_NAMES[a]!)} has the matrix ${m('M(Q)')}. With “Use the transpose” ticked, the demo applies ${m('M(Q)^{\\mathsf T}')} to ${m(`v = ${texV(v)}`)}. Where does ${m('v')} go? Each component to within 0.01.`,
      params: { axis: BASIS[a]!, angle: theta, v, transpose: true },
      hide: hiding(['Term t₁', 'Term t₂', 'Term t₃', 'Their sum'], true),
      answer: {
        type: 'fields',
        fields: [field('w', 'w =', 'vector', asVector(w), within(0.01), [
          { id: 'other-direction', value: asVector(clean(multiplyMat3Vec3(m3, v))), feedback: `That is M(Q) v, the turn by +${theta}°. The transpose is the matrix of Q* v Q: it turns by −θ = ${-theta}°, the other way.` },
        ])],
      },
      hint: 'The transpose of a rotation matrix is its inverse: it undoes the turn.',
      right: `Right: Mᵀ turns by −θ = ${-theta}°, and v goes to ${wordsV(w)}.`,
      solution: [
        `M(Q)^{\\mathsf T} = M(Q^{*}) = R_u(-\\theta),\\quad -\\theta = ${texDeg(-theta)}`,
        `M(Q)^{\\mathsf T}\\,v = ${texV(w)}`,
      ],
    };
  },
});

const transposeMeaning = defineQuestion({
  id: 's5-transpose-meaning',
  section: 's5',
  kind: 'choose',
  demo: 'matrix-form',
  mistakes: ['misconception', 'minus-q'],
  draw(r) {
    const theta = r.pick([40, 70, 120, 150]);
    const axis = r.pick(BASIS);
    return {
      prompt: `${m('M(Q)')} is the matrix of ${m('Q\\,v\\,Q^{*}')}, the turn by ${m(`\\theta = ${texDeg(theta)}`)} about ${m(`\\hat u = ${texV(axis)}`)}. What is its transpose ${m('M(Q)^{\\mathsf T}')}?`,
      params: { axis, angle: theta, transpose: true },
      answer: choices(
        r,
        { id: 'inverse', text: `The matrix of ${m('Q^{*}v\\,Q')}: the turn by ${m(`-${texDeg(theta)}`)}, which undoes ${m('M(Q)')}.`, explanation: 'Putting −q⃗ for q⃗ changes only the cross-product part 2q₀(q⃗ × v), and that is exactly what swapping rows and columns changes: Mᵀ = R_u(−θ), and MᵀM = I.' },
        [
          { id: 'same', text: `${m('M(Q)')} itself: a rotation matrix is symmetric.`, mistake: 'misconception', explanation: 'Only the parts from v(2q₀² − 1) and 2(q⃗·v)q⃗ are symmetric; the cross-product part is antisymmetric and changes sign. A rotation matrix is symmetric only for a half-turn (or no turn).' },
          { id: 'minus-q', text: `The matrix of ${m('-Q')}.`, mistake: 'minus-q', explanation: '−Q gives the same matrix as Q (every entry is a product of two components of Q), so it turns by +θ; the transpose turns by −θ.' },
          { id: 'mirror', text: 'A mirror in the plane across the axis.', mistake: 'misconception', explanation: 'det Mᵀ = det M = 1, and a mirror has determinant −1: the transpose of a rotation is a rotation.' },
        ],
      ),
      hint: 'Compare the matrices of Q v Q* and Q* v Q: which terms change sign?',
      right: 'Right.',
      solution: [`M(Q^{*}) = M(Q)^{\\mathsf T} = R_u(-\\theta) = M(Q)^{-1},\\quad -\\theta = ${texDeg(-theta)}`],
    };
  },
});

export const S5: readonly QuestionDef[] = [matrixEntry, transposeTurn, transposeMeaning];
