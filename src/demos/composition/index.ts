// Demo composition (beyond the paper): two rotations P and Q applied to an aircraft in both orders,
// the product PQ in one pane and QP in the other. As rotations, PQ means "Q first, then P" when both
// turn about the fixed world axes, and equally "P first, then Q about the aircraft's own, already
// turned axis" (the turned axis is P u_Q P*, and (P Q P*) P = PQ). The frame toggle picks which of
// the two stories the panes act out, step by step; the end result of each pane is the same either
// way. The two products differ by 2 p⃗ × q⃗ (eq. 6), so they agree only when the axes are parallel.
import {
  cross,
  degToRad,
  fromAxisAngle,
  multiply,
  normalize3,
  radToDeg,
  rotateVector,
  sameRotation,
  scale3,
  sub,
  toAxisAngle,
  conjugate,
  vectorPart,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, texQuat, texVec, vecWords } from '../format.ts';
import { createPanel } from './panel.ts';

const axisPresets = [
  { label: 'i (x)', value: [1, 0, 0] as const },
  { label: 'j (y)', value: [0, 1, 0] as const },
  { label: 'k (z)', value: [0, 0, 1] as const },
  { label: '(1, 1, 1)', value: [1, 1, 1] as const },
];

const params = [
  param.axis({ name: 'axisP', label: 'Axis of P', default: [0, 0, 1], presets: axisPresets, help: 'P turns about this axis.' }),
  param.angle({ name: 'angleP', label: 'Angle of P', default: 90, min: -360, max: 360, step: 1, help: 'The angle of P.' }),
  param.axis({ name: 'axisQ', label: 'Axis of Q', default: [1, 0, 0], presets: axisPresets, help: 'Q turns about this axis.' }),
  param.angle({ name: 'angleQ', label: 'Angle of Q', default: 90, min: -360, max: 360, step: 1, help: 'The angle of Q.' }),
  param.choice({
    name: 'frame',
    label: 'Turn about',
    default: 'world',
    options: [
      { value: 'world', label: 'the world’s fixed axes' },
      { value: 'object', label: 'the aircraft’s own axes' },
    ],
    help: 'World axes: PQ is Q first, then P. The aircraft’s own axes: PQ is P first, then Q about the turned axis.',
  }),
  param.number({
    name: 'progress',
    label: 'Progress (0–1 first turn, 1–2 second)',
    default: 2,
    min: 0,
    max: 2,
    step: 0.01,
    playSeconds: 6,
    help: 'Acts out the two turns one after the other; 2 is the finished product.',
  }),
] as const;

export type CompositionParams = ParamsOf<typeof params>;

const NOSE: Vec3 = [1, 0, 0];

/** One pane's story: which factor turns first, about which axis, and where the aircraft is now. */
function story(first: { name: 'P' | 'Q'; u: Vec3; angle: number }, second: { name: 'P' | 'Q'; u: Vec3; angle: number }, frame: string, s: number) {
  const s1 = Math.min(1, Math.max(0, s));
  const s2 = Math.min(1, Math.max(0, s - 1));
  const F = (f: number): Quat => fromAxisAngle(first.u, f * first.angle);
  const S = (f: number): Quat => fromAxisAngle(second.u, f * second.angle);
  const firstNow = F(s1);
  // About the world's axes the second turn multiplies from the left; about the aircraft's own axes
  // it multiplies from the right (the same as a left factor about the turned axis F u F*).
  const q = frame === 'world' ? multiply(S(s2), F(1)) : multiply(firstNow, S(s2));
  const secondAxis = frame === 'world' ? second.u : rotateVector(firstNow, second.u);
  return {
    q,
    firstName: first.name,
    secondName: second.name,
    firstAxis: first.u,
    secondAxis,
    firstAngle: radToDeg(first.angle),
    secondAngle: radToDeg(second.angle),
    step: s < 1 ? 1 : 2,
    /** How far each turn has gone (0–1), and the nose after the first turn (where the second starts). */
    firstDone: s1,
    secondDone: s2,
    noseAfterFirst: rotateVector(F(1), NOSE),
  };
}

export function compute(p: CompositionParams) {
  const P = fromAxisAngle(p.axisP, degToRad(p.angleP));
  const Q = fromAxisAngle(p.axisQ, degToRad(p.angleQ));
  const PQ = multiply(P, Q);
  const QP = multiply(Q, P);
  const fP = { name: 'P' as const, u: normalize3(p.axisP), angle: degToRad(p.angleP) };
  const fQ = { name: 'Q' as const, u: normalize3(p.axisQ), angle: degToRad(p.angleQ) };
  const world = p.frame === 'world';
  const left = world ? story(fQ, fP, p.frame, p.progress) : story(fP, fQ, p.frame, p.progress);
  const right = world ? story(fP, fQ, p.frame, p.progress) : story(fQ, fP, p.frame, p.progress);
  const diff = sub(PQ, QP);
  // How far apart the two results are: the angle of the turn PQ (QP)*.
  const apart = toAxisAngle(multiply(PQ, conjugate(QP)));
  return {
    P,
    Q,
    PQ,
    QP,
    commute: sameRotation(PQ, QP, 1e-9),
    difference: diff,
    crossTwice: scale3(cross(vectorPart(P), vectorPart(Q)), 2),
    apartAngle: radToDeg(apart.angle),
    qLeft: left.q,
    qRight: right.q,
    leftFirst: left.firstName,
    leftSecond: left.secondName,
    rightFirst: right.firstName,
    rightSecond: right.secondName,
    leftFirstAxis: left.firstAxis,
    leftSecondAxis: left.secondAxis,
    rightFirstAxis: right.firstAxis,
    rightSecondAxis: right.secondAxis,
    leftFirstAngle: left.firstAngle,
    leftSecondAngle: left.secondAngle,
    rightFirstAngle: right.firstAngle,
    rightSecondAngle: right.secondAngle,
    step: left.step,
    firstDone: left.firstDone,
    secondDone: left.secondDone,
    leftNoseAfterFirst: left.noseAfterFirst,
    rightNoseAfterFirst: right.noseAfterFirst,
    noseLeft: rotateVector(left.q, NOSE),
    noseRight: rotateVector(right.q, NOSE),
    nosePQ: rotateVector(PQ, NOSE),
    noseQP: rotateVector(QP, NOSE),
  };
}
export type CompositionOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'composition',
  layout: 'wide',
  title: 'PQ or QP: the order of two turns',
  summary:
    'Two rotations P and Q applied to an aircraft in both orders, PQ beside QP, acted out step by step about the world’s axes or about the aircraft’s own: the results differ unless the axes are parallel.',
  paperRef: 'Beyond the paper (eq. 6: p⃗ × q⃗ makes the product non-commutative)',
  params,
  presets: [
    { label: 'Quarter turns about k and i', params: { axisP: [0, 0, 1], angleP: 90, axisQ: [1, 0, 0], angleQ: 90, progress: 2 } },
    { label: 'The same axis: they commute', params: { axisP: [0, 0, 1], angleP: 90, axisQ: [0, 0, 1], angleQ: 45, progress: 2 } },
    { label: 'Half-turns about i and j', params: { axisP: [1, 0, 0], angleP: 180, axisQ: [0, 1, 0], angleQ: 180, progress: 2 } },
    { label: 'Small turns nearly commute', params: { axisP: [0, 0, 1], angleP: 10, axisQ: [1, 0, 0], angleQ: 10, progress: 2 } },
  ],
  compute,
  readouts(_p, o) {
    return [
      { label: 'P and Q', tex: `P = ${texQuat(o.P)},\\quad Q = ${texQuat(o.Q)}` },
      { label: 'PQ', tex: `PQ = ${texQuat(o.PQ)}` },
      { label: 'QP', tex: `QP = ${texQuat(o.QP)}` },
      { label: 'Difference', tex: `PQ - QP = 2\\,\\vec p\\times\\vec q = ${texVec(o.crossTwice)}` },
      {
        label: 'Apart by',
        text: o.commute ? 'PQ and QP are the same rotation: the axes are parallel (or a turn is trivial).' : `PQ and QP differ by a turn of ${deg(o.apartAngle)}.`,
      },
    ];
  },
  describe(p, o) {
    const how = p.frame === 'world' ? 'about the world’s axes' : 'about the aircraft’s own axes';
    const result = o.commute
      ? `both orders give the same result, nose along ${vecWords(o.nosePQ)}`
      : `PQ leaves the nose along ${vecWords(o.nosePQ)} but QP along ${vecWords(o.noseQP)}`;
    const stage = p.progress < 2 ? ` (acting out, turn ${o.step} of 2, ${num(p.progress, 2)})` : '';
    return `Turning ${how}, PQ is ${o.leftFirst} first, then ${o.leftSecond}; QP is ${o.rightFirst} first, then ${o.rightSecond}: ${result}${stage}.`;
  },
  panel: createPanel,
  loadView: () => import('./view.ts').then((m) => m.createView),
});
