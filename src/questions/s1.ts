// §1, glRotated and eq. 1 (demo axis-angle-matrix): an entry of the matrix, where a basis vector goes under a third
// of a turn about (1, 1, 1), a setting that swaps two axes, and what eq. 1 takes (an axis and an angle, not Euler
// angles).
import { add3, axisAngleMatrix, cross, degToRad, multiplyMat3Vec3, normalize3, type Vec3 } from '../math/index.ts';
import axisAngleMatrix_ from '../demos/axis-angle-matrix/index.ts';
import { PRINTED_RULES, RULES, ruleSubstitutedTex, ruleTex, ruleValue } from '../demos/common/eq1.ts';
import { texMatrix } from '../demos/common/format.ts';
import { choices, defineQuestion, defineSetDemo } from './define.ts';
import type { KnownMistake, QuestionDef } from './types.ts';
import { BASIS, UNIT_NAMES, asNumber, asVector, clean, EXACT_MATCH, hiding, m, signed, texDeg, texN, texV, within, wordsN, wordsV } from './words.ts';
import { field, taskOf } from './check.ts';

/** Axes whose unit vectors are rational: (2, 3, 6)/7 and the like, so that the prompt can give û exactly. */
const RATIONAL_AXES: readonly { axis: Vec3; length: number }[] = [
  { axis: [2, 3, 6], length: 7 },
  { axis: [1, 2, 2], length: 3 },
  { axis: [2, 1, 2], length: 3 },
  { axis: [1, 4, 8], length: 9 },
  { axis: [4, 4, 7], length: 9 },
  { axis: [6, 2, 3], length: 7 },
  { axis: [2, 6, 9], length: 11 },
];

const entryName = (r: number, c: number): string => `row ${r + 1}, column ${c + 1}`;

const glRotatedEntry = defineQuestion({
  id: 's1-glrotated-entry',
  section: 's1',
  kind: 'compute',
  demo: 'axis-angle-matrix',
  mistakes: ['transposed', 'not-normalised', 'printed'],
  draw(r) {
    const pick = r.pick(RATIONAL_AXES);
    const axis = pick.axis.map((x) => x * r.sign()) as unknown as Vec3;
    const u = axis.map((x) => x / pick.length) as unknown as Vec3;
    const beta = r.pick([30, 60, 90, 120, 150, -60, -90, -120]);
    const [row, col] = r.pick([[0, 1], [0, 2], [1, 0], [1, 2], [2, 0], [2, 1]] as const);
    const c = Math.cos(degToRad(beta));
    const s = Math.sin(degToRad(beta));
    const rule = RULES[row * 4 + col]!;
    const value = ruleValue(rule, u, c, s);
    const printed = PRINTED_RULES[row * 4 + col];
    const mistakes: KnownMistake[] = [
      { id: 'transposed', value: asNumber(ruleValue(RULES[col * 4 + row]!, u, c, s)), feedback: `That is the entry in ${entryName(col, row)}: the matrix transposed, which is the turn by −β.` },
      { id: 'not-normalised', value: asNumber(ruleValue(rule, axis, c, s)), feedback: `That uses the axis (${axis.join(', ')}) as it is. glRotated first normalises it to length 1: û = (${axis.join(', ')})/${pick.length}.` },
    ];
    if (printed) {
      mistakes.push({ id: 'printed', value: asNumber(ruleValue(printed, u, c, s)), feedback: 'That is the entry as the paper printed it, with its misprint in row 3 (see the erratum in §1): the corrected eq. 1 on this page is the one to use.' });
    }
    return {
      prompt: `glRotated(${beta}, ${axis.join(', ')}) turns by ${m(`\\beta = ${texDeg(beta)}`)} about the axis ${m(texV(axis))}, which it normalises to ${m(`\\hat u = \\tfrac{1}{${pick.length}}${texV(axis)}`)}. What is the entry in ${entryName(row, col)} of its matrix ${m('R_u(\\beta)')} (eq. 1)? Give it exactly, or to at least two decimals.`,
      params: { axis, angle: beta, printed: false },
      hide: hiding(['Printed − correct, (3, 1)', 'Printed − correct, (3, 2)', 'As printed'], false),
      answer: { type: 'fields', fields: [field('entry', `R(${row + 1}, ${col + 1}) =`, 'number', asNumber(value), EXACT_MATCH, mistakes)] },
      hint: `Find the entry of eq. 1 in ${entryName(row, col)}, then put in c = cos β, s = sin β and the components of û. The demo's matrix shows every entry once you have answered.`,
      right: `Right: the entry is ${wordsN(value)}.`,
      solution: [
        `\\hat u = \\tfrac{1}{${pick.length}}${texV(axis)},\\quad c = \\cos ${signed(texDeg(beta))} = ${texN(c)},\\quad s = \\sin ${signed(texDeg(beta))} = ${texN(s)}`,
        `R_{${row + 1}${col + 1}} = ${ruleTex(rule)}`,
        `= ${ruleSubstitutedTex(rule, u, c, s)}`,
      ],
    };
  },
});

/** The image of a basis vector under a turn, as a vector. */
function image(axis: Vec3, angle: number, v: Vec3): Vec3 {
  return clean(multiplyMat3Vec3(axisAngleMatrix(axis, degToRad(angle)), v));
}

const thirdTurn = defineQuestion({
  id: 's1-120-about-111',
  section: 's1',
  kind: 'predict',
  demo: 'axis-angle-matrix',
  mistakes: ['other-direction'],
  draw(r) {
    const e = r.int(0, 2);
    const beta = r.pick([120, -120, 240]);
    const axis: Vec3 = r.sign() > 0 ? [1, 1, 1] : [-1, -1, -1];
    const w = image(axis, beta, BASIS[e]!);
    const back = image(axis, -beta, BASIS[e]!);
    const matrix = clean(axisAngleMatrix(axis, degToRad(beta)));
    return {
      prompt: `glRotated(${beta}, ${axis.join(', ')}) turns by ${m(texDeg(beta))} about ${m(texV(axis))}. Where does ${m(UNIT_NAMES[e]!)} go? Type the vector, each component to within 0.01.`,
      params: { axis, angle: beta, printed: false },
      hide: hiding([], true),
      answer: {
        type: 'fields',
        fields: [field('w', `${UNIT_NAMES[e]!} goes to`, 'vector', asVector(w), within(0.01), [
          { id: 'other-direction', value: asVector(back), feedback: `That is where ${UNIT_NAMES[e]} goes under the turn the other way, by ${-beta}°. Seen from the tip of the axis, a positive angle turns counter-clockwise: i → j → k → i for +120° about (1, 1, 1).` },
        ])],
      },
      hint: 'A turn by 120° about the diagonal (1, 1, 1) shuffles the three axes; press Reveal to see the matrix of the demo.',
      right: `Right: ${UNIT_NAMES[e]} goes to ${wordsV(w)}.`,
      solution: [
        `c = \\cos ${signed(texDeg(beta))} = ${texN(Math.cos(degToRad(beta)))},\\quad s = \\sin ${signed(texDeg(beta))} = ${texN(Math.sin(degToRad(beta)))},\\quad \\hat u = ${texV(normalize3(axis))}`,
        `R = ${texMatrix(matrix, 3, 3, 0)}`,
        `R\\,${UNIT_NAMES[e]} = \\text{column ${e + 1} of } R = ${texV(w)}`,
      ],
    };
  },
});

const swapAxes = defineSetDemo({
  id: 's1-swap-axes',
  section: 's1',
  kind: 'set-demo',
  demo: 'axis-angle-matrix',
  model: axisAngleMatrix_,
  mistakes: ['quarter-turn'],
  draw(r) {
    const [a, b] = r.pick([[0, 1], [1, 2], [0, 2]] as const);
    const [na, nb] = [UNIT_NAMES[a], UNIT_NAMES[b]];
    const diagonal = add3(BASIS[a]!, BASIS[b]!);
    const third = cross(BASIS[a]!, BASIS[b]!);
    return {
      prompt: `Set the axis and the angle so that the matrix swaps ${m(na)} and ${m(nb)}: ${m(na)} goes to ${m(nb)} and ${m(nb)} goes to ${m(na)}, each to within 0.01 in every component (the demo's sentence says where i, j and k go).`,
      params: { axis: [2, 3, 6], angle: 0, printed: false },
      answer: {
        type: 'demo',
        task: {
          requires: {},
          tolerance: 0.01,
          target: [a, b],
          examples: { right: { axis: diagonal, angle: 180 }, wrong: [{ mistake: 'quarter-turn', params: { axis: third, angle: 90 } }] },
        },
      },
      hint: `Which axis is left alone by a swap of ${na} and ${nb}? A swap undone by doing it again is a half-turn.`,
      right: `Right: a half-turn about (${na} + ${nb})/√2 swaps them (and sends the third axis to its negative).`,
      solution: [
        `\\hat u = \\tfrac{1}{\\sqrt 2}(${na} + ${nb}),\\quad \\beta = 180^\\circ:\\quad c = -1,\\ s = 0`,
        `R = c\\,I + (1-c)\\,\\hat u\\hat u^{\\mathsf T} = 2\\,\\hat u\\hat u^{\\mathsf T} - I = ${texMatrix(clean(axisAngleMatrix(diagonal, Math.PI)), 3, 3, 0)}`,
      ],
    };
  },
  judge(variant, o) {
    const { target, tolerance } = taskOf(variant);
    const [a, b] = target;
    const images = [o.imageI, o.imageJ, o.imageK];
    const close = (v: Vec3, want: Vec3): boolean => v.every((x, i) => Math.abs(x - want[i]!) <= tolerance);
    const toB = close(images[a!]!, BASIS[b!]!);
    const toA = close(images[b!]!, BASIS[a!]!);
    if (toB && toA) return { correct: true, feedback: variant.right };
    const minusA = BASIS[a!]!.map((x) => -x) as unknown as Vec3;
    if (toB && close(images[b!]!, minusA)) {
      return { correct: false, mistake: 'quarter-turn', feedback: `${UNIT_NAMES[a!]} goes to ${UNIT_NAMES[b!]}, but ${UNIT_NAMES[b!]} goes on to −${UNIT_NAMES[a!]}: a quarter turn keeps going round. A swap is a half-turn, about the diagonal between them.` };
    }
    return { correct: false, feedback: `Not yet: ${UNIT_NAMES[a!]} goes to ${wordsV(images[a!]!)} and ${UNIT_NAMES[b!]} to ${wordsV(images[b!]!)}. ${variant.hint}` };
  },
});

const notEulerAngles = defineQuestion({
  id: 's1-not-euler-angles',
  section: 's1',
  kind: 'choose',
  demo: 'axis-angle-matrix',
  mistakes: ['misconception'],
  draw(r) {
    const beta = r.pick([30, 45, 60, 90, 120]);
    return {
      prompt: `The paper calls eq. 1 a “constructive Euler angles base” rotation operator. What does glRotated(${beta}, ux, uy, uz), the call behind eq. 1, take?`,
      params: { angle: beta },
      answer: choices(
        r,
        { id: 'axis-angle', text: `One axis ${m('\\hat u')} and one angle ${m(`\\beta = ${texDeg(beta)}`)}.`, explanation: 'By Euler’s rotation theorem every rotation is one turn about one axis, and eq. 1 is that turn’s matrix. Euler angles are three turns one after another, and gimbal lock belongs to them, not to eq. 1.' },
        [
          { id: 'three-angles', text: 'Three Euler angles, one turn about each coordinate axis.', mistake: 'misconception', explanation: 'That is what the paper’s words suggest, but eq. 1 has a single angle β and a single axis û. Three angles one after another are Euler angles, a different description (the last part of the article).' },
          { id: 'quaternion', text: 'A unit quaternion, which OpenGL turns into the matrix.', mistake: 'misconception', explanation: 'glRotated takes an angle and an axis. The quaternion comes later in the paper, and §5 shows that its matrix is eq. 1 again.' },
          { id: 'two-vectors', text: 'Two perpendicular vectors spanning the plane of the turn.', mistake: 'misconception', explanation: 'The plane across the axis appears inside the derivation of eq. 1 (v’s part across û and û × v), but the call takes only the angle and the axis.' },
        ],
      ),
      hint: 'Look at the arguments of glRotated and at what eq. 1 is written in.',
      right: 'Right.',
      solution: [`\\text{glRotated}(\\beta, u_x, u_y, u_z):\\ R_u(\\beta)\\,v = c\\,v + (1-c)(\\hat u\\cdot v)\\,\\hat u + s\\,(\\hat u\\times v),\\ c = \\cos\\beta,\\ s = \\sin\\beta`],
    };
  },
});

export const S1: readonly QuestionDef[] = [glRotatedEntry, thirdTurn, swapAxes, notEulerAngles];
