// §4, the operator Q v Q* (demos rotate-vector and double-cover): where j goes about i in the paper's encoding, the
// half angle in Q, q and −q, and the full turn whose quaternion is −1.
import { conjugate, degToRad, fromAxisAngle, rotateVector, type Quat, type Vec3 } from '../math/index.ts';
import doubleCover from '../demos/double-cover/index.ts';
import { field, taskOf } from './check.ts';
import { choices, defineQuestion, defineSetDemo } from './define.ts';
import type { QuestionDef } from './types.ts';
import { BASIS, UNIT_NAMES, asQuat, asVector, clean, hiding, m, ROTATION_MATCH, signed, texDeg, texN, texPure, texQ, texV, within, wordsQ, wordsV } from './words.ts';

const I: Vec3 = [1, 0, 0];
const J: Vec3 = [0, 1, 0];

/** v turned by `turn` degrees about the axis, with Q v Q*. */
const turned = (axis: Vec3, turn: number, v: Vec3): Vec3 => clean(rotateVector(fromAxisAngle(axis, degToRad(turn)), v));

const jAboutI = defineQuestion({
  id: 's4-j-about-i',
  section: 's4',
  kind: 'predict',
  demo: 'rotate-vector',
  mistakes: ['turn-not-doubled', 'other-direction'],
  draw(r) {
    const alpha = r.pick([30, 45, 60, 90, 120, 135, 150, -30, -45, -60]);
    const w = turned(I, 2 * alpha, J);
    return {
      prompt: `In the paper's encoding ${m('Q = \\cos\\alpha + \\hat u\\sin\\alpha')} with ${m('\\hat u = i')} and ${m(`\\alpha = ${texDeg(alpha)}`)}. Where does ${m('w = Q\\,v\\,Q^{*}')} put ${m('v = j')}? Type the vector, each component to within 0.01.`,
      params: { axis: I, angle: alpha, encoding: 'paper', v: J, operator: 'qvq*' },
      hide: hiding(['The turn', 'Rotated vector', 'Across the axis'], true),
      answer: {
        type: 'fields',
        fields: [field('w', 'w =', 'vector', asVector(w), within(0.01), [
          { id: 'turn-not-doubled', value: asVector(turned(I, alpha, J)), feedback: `That is j turned by α = ${alpha}° only. Q acts twice, once from each side, and each factor turns by α: Q v Q* turns by 2α = ${2 * alpha}°.` },
          { id: 'other-direction', value: asVector(turned(I, -2 * alpha, J)), feedback: `That is the turn the other way, by ${-2 * alpha}° (what Q* v Q does). Q v Q* turns counter-clockwise seen from the tip of i when α > 0: j towards k.` },
        ])],
      },
      hint: 'The paper’s example has α = 45°, and j goes to k: a quarter turn. How large is the turn for your α?',
      right: `Right: j turns by 2α = ${2 * alpha}° about i, to ${wordsV(w)}.`,
      solution: [
        `Q = \\cos ${signed(texDeg(alpha))} + i\\sin ${signed(texDeg(alpha))},\\quad Q\\,v\\,Q^{*}\\ \\text{turns by}\\ \\theta = 2\\alpha = ${texDeg(2 * alpha)}`,
        `w = \\cos\\theta\\;j + \\sin\\theta\\;(i\\times j) = ${texN(Math.cos(degToRad(2 * alpha)))}\\,j + ${signed(texN(Math.sin(degToRad(2 * alpha))))}\\,k = ${texV(w)}`,
      ],
    };
  },
});

/** Axes whose unit vector is rational or a basis vector, so that Q has a short exact form. */
const HALF_ANGLE_AXES: readonly Vec3[] = [...BASIS, [0, 0.6, 0.8], [0.6, 0, -0.8], [-1, 0, 0], [0, -1, 0]];

const halfAngle = defineQuestion({
  id: 's4-half-angle',
  section: 's4',
  kind: 'compute',
  demo: 'rotate-vector',
  mistakes: ['full-angle', 'other-direction'],
  draw(r) {
    const u = r.pick(HALF_ANGLE_AXES);
    const theta = r.pick([60, 90, 120, 240, 300, -60, -90, -120]);
    const q = clean(fromAxisAngle(u, degToRad(theta)));
    const full = clean(fromAxisAngle(u, degToRad(2 * theta)));
    return {
      prompt: `Write the unit quaternion ${m('Q')} for which ${m('Q\\,v\\,Q^{*}')} turns every vector by ${m(`\\theta = ${texDeg(theta)}`)} about ${m(`\\hat u = ${texV(u)}`)}, as a quaternion such as cos 30° + k sin 30° or 0.5 + 0.5i.`,
      params: { axis: u, angle: theta, encoding: 'half', v: [0, 1, 0], operator: 'qvq*' },
      hide: hiding(['Quaternion', "The paper's encoding", 'Across the axis'], false),
      answer: {
        type: 'fields',
        fields: [field('q', 'Q =', 'quaternion', asQuat(q), ROTATION_MATCH, [
          { id: 'full-angle', value: asQuat(full), feedback: `That is cos θ + û sin θ, the whole angle in Q. It turns by 2θ = ${2 * theta}°: Q acts from both sides, so Q holds half the turn, cos(θ/2) + û sin(θ/2).` },
          { id: 'other-direction', value: asQuat(conjugate(q)), feedback: `That is Q*, which turns the other way, by ${-theta}°. The vector part of Q points along û for a turn counter-clockwise seen from its tip.` },
        ])],
      },
      hint: 'Q = cos(θ/2) + û sin(θ/2): put in half of the turn.',
      right: `Right: Q = ${wordsQ(q)} (and −Q = ${wordsQ(q.map((x) => -x))} is the same turn).`,
      solution: [
        `Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = \\cos ${signed(texDeg(theta / 2))} + (${texPure(u)})\\sin ${signed(texDeg(theta / 2))}`,
        `= ${texQ(q)}`,
      ],
    };
  },
});

const minusQ = defineQuestion({
  id: 's4-minus-q',
  section: 's4',
  kind: 'predict',
  demo: 'double-cover',
  mistakes: ['misconception', 'other-direction'],
  draw(r) {
    const e = r.int(0, 2);
    const theta = r.pick([40, 70, 100, 130, 210, 250, 290, 320]);
    const q: Quat = clean(fromAxisAngle(BASIS[e]!, degToRad(theta)));
    return {
      prompt: `The object is turned by ${m(`\\theta = ${texDeg(theta)}`)} about ${m(UNIT_NAMES[e]!)} with ${m(`q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQ(q)}`)}. What does the object do if you tick “Use −q instead of q”?`,
      params: { axis: BASIS[e]!, angle: theta, negate: false },
      hide: hiding(['Same turn'], true, false),
      answer: choices(
        r,
        { id: 'stays', text: 'It stays exactly where it is.', explanation: '(−q) v (−q)* = q v q*: the two minus signs cancel. The quaternion jumps to the other side of its circle; the object does not move.' },
        [
          { id: 'half-turn', text: `It turns a further ${m('180^\\circ')}.`, mistake: 'misconception', explanation: '−q = (−1) q, and −1 = cos 180° + û sin 180° is the quaternion of a full turn, 360°, which moves nothing. The half angle in q hides the factor 2.' },
          { id: 'back', text: `It turns back, to ${m(`-${texDeg(theta)}`)}.`, mistake: 'other-direction', explanation: 'That is what q* = cos(θ/2) − û sin(θ/2) does. −q changes the sign of the real part as well, and turns exactly as q does.' },
          { id: 'mirror', text: 'It is mirrored through the centre.', mistake: 'misconception', explanation: 'A sandwich q v q* keeps lengths and handedness: it is always a turn, never a mirror, and −q gives the same turn as q.' },
        ],
      ),
      hint: 'Put −q into q v q* and watch the signs.',
      right: 'Right.',
      solution: [`(-q)\\,v\\,(-q)^{*} = (-1)(-1)\\,q\\,v\\,q^{*} = q\\,v\\,q^{*}`, `-q = ${texQ(q.map((x) => -x) as unknown as Quat)}\\ \\text{turns by the same}\\ ${texDeg(theta)}\\ \\text{about}\\ ${UNIT_NAMES[e]}`],
    };
  },
});

const fullTurn = defineSetDemo({
  id: 's4-full-turn',
  section: 's4',
  kind: 'set-demo',
  demo: 'double-cover',
  model: doubleCover,
  mistakes: ['full-turn', 'given-changed'],
  draw(r) {
    const e = r.int(0, 2);
    const target = r.pick([-1, 1]);
    const want = target < 0 ? `but ${m('q = -1')}` : `and ${m('q = 1')} again, with ${m('\\theta > 0')}`;
    return {
      prompt: `Set the turn ${m('\\theta')} (with “Use −q” unticked) so that the object is back where it started ${want}: the real part of ${m('q')} within 0.001 of ${m(String(target))}.`,
      params: { axis: BASIS[e]!, angle: 0, negate: false },
      answer: {
        type: 'demo',
        task: {
          requires: { negate: false },
          tolerance: 0.001,
          target: [target],
          examples: { right: { angle: target < 0 ? 360 : 720 }, wrong: [{ mistake: 'full-turn', params: { angle: target < 0 ? 720 : 360 } }] },
        },
      },
      hint: 'q = cos(θ/2) + û sin(θ/2) goes once round its circle while the object turns twice. Press Play and watch both.',
      right: target < 0 ? 'Right: at θ = 360° the object is back, but q = cos 180° = −1.' : 'Right: only at θ = 720°, two full turns, is q = cos 360° = 1 again.',
      solution: [
        `q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2}`,
        target < 0 ? `\\theta = 360^\\circ:\\ q = \\cos 180^\\circ = -1,\\ R = I` : `\\theta = 720^\\circ:\\ q = \\cos 360^\\circ = 1,\\ R = I`,
      ],
    };
  },
  judge(variant, o, p) {
    const target = taskOf(variant).target[0]!;
    if (!o.back) return { correct: false, feedback: `At θ = ${p.angle}° the object is not back where it started: that takes a whole number of turns, 360° each.` };
    if (p.angle === 0) return { correct: false, feedback: 'θ = 0 does not turn at all; find a θ > 0.' };
    if (Math.abs(o.used[0] - target) <= 0.001) return { correct: true, feedback: variant.right };
    return {
      correct: false,
      mistake: 'full-turn',
      feedback: `The object is back, but q = ${o.used[0] < 0 ? '−1' : '1'}: ${o.used[0] < 0 ? 'one' : 'two'} full turn${o.used[0] < 0 ? '' : 's'}. q moves through half the angle, so it needs ${target < 0 ? 'one full turn of the object, 360°' : 'two full turns of the object, 720°'}.`,
    };
  },
});

export const S4: readonly QuestionDef[] = [jAboutI, halfAngle, minusQ, fullTurn];
