// Demo rotate-vector (paper §4): a vector v turned about an axis u by the angle θ, as
// w = Q v Q* with Q = cos(θ/2) + u sin(θ/2); the operator toggle gives Q* v Q, the opposite turn.
// The encoding switch reads the angle as the paper's θ in Q = cos θ + u sin θ instead (a turn by
// 2θ), and the panel steps through the paper's algebra of §4 with the reader's numbers.
import { conjugate, degToRad, fromAxisAngle, length3, normalize3, sandwich } from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, texNum, texQuat, texVec, vecWords } from '../format.ts';
import { createStepsPanel } from './steps.ts';

const params = [
  basisAxis({ default: [1, 0, 0], help: 'The axis of rotation; any non-zero vector, normalised before use.' }),
  param.angle({
    name: 'angle',
    label: 'Angle θ',
    default: 90,
    min: -360,
    max: 360,
    step: 1,
    playSeconds: 12,
    help: 'The angle of the turn, counter-clockwise seen from the tip of the axis (with the paper\'s encoding: half the turn).',
  }),
  param.choice({
    name: 'encoding',
    label: 'Angle in Q',
    default: 'half',
    options: [
      { value: 'half', label: 'Q = cos(θ/2) + u sin(θ/2): θ is the turn' },
      { value: 'paper', label: "Q = cos θ + u sin θ (the paper's): the turn is 2θ" },
    ],
    help: "How the angle enters Q: the usual half angle, or the paper's §4 encoding, where Q v Q* turns by twice the angle.",
  }),
  param.vector({ name: 'v', label: 'Vector v', default: [0, 1, 0], min: -2, max: 2, step: 0.05, help: 'The vector to rotate.' }),
  param.choice({
    name: 'operator',
    label: 'Operator',
    default: 'qvq*',
    options: [
      { value: 'qvq*', label: 'Q v Q* (counter-clockwise)' },
      { value: 'q*vq', label: 'Q* v Q (clockwise)' },
    ],
    help: 'Q v Q* turns by +θ; Q* v Q turns the other way.',
  }),
] as const;

export type RotateVectorParams = ParamsOf<typeof params>;

export function compute(p: RotateVectorParams) {
  // The turn Q v Q* makes, in degrees: the angle itself, or twice it in the paper's encoding.
  const turn = p.encoding === 'paper' ? 2 * p.angle : p.angle;
  const q = fromAxisAngle(p.axis, degToRad(turn));
  const w = p.operator === 'qvq*' ? sandwich(q, p.v) : sandwich(conjugate(q), p.v);
  return { q, w, unitAxis: normalize3(p.axis), halfAngle: turn / 2, turn };
}
export type RotateVectorOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'rotate-vector',
  title: 'Rotating a vector with Q v Q*',
  summary: 'A vector v turned about an axis u by an angle θ with the quaternion Q = cos(θ/2) + u sin(θ/2): the rotated vector w, the arc its tip sweeps and the plane of the turn.',
  paperRef: '§4, eq. 9',
  params,
  presets: [
    {
      label: "The paper's example: θ = 45°, u = i, v = j",
      params: { axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'qvq*' },
    },
    { label: 'The same with Q* v Q', params: { axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'q*vq' } },
    { label: 'j about i by 90°, half-angle encoding', params: { axis: [1, 0, 0], angle: 90, v: [0, 1, 0], operator: 'qvq*' } },
    { label: 'A third of a turn about (1, 1, 1)', params: { axis: [1, 1, 1], angle: 120, v: [1, 0, 0], operator: 'qvq*' } },
  ],
  compute,
  readouts(p, o) {
    const op = p.operator === 'qvq*' ? 'Q\\,v\\,Q^{*}' : 'Q^{*}v\\,Q';
    const encoding =
      p.encoding === 'paper'
        ? {
            label: 'Quaternion',
            tex: `Q = \\cos\\theta + \\hat u\\sin\\theta = ${texQuat(o.q)},\\ \\theta = ${texNum(p.angle, 2)}^\\circ`,
          }
        : {
            label: 'Quaternion',
            tex: `Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)}`,
          };
    const other =
      p.encoding === 'paper'
        ? { label: 'The turn', tex: `2\\theta = ${texNum(o.turn, 2)}^\\circ` }
        : {
            label: "The paper's encoding",
            tex: `Q = \\cos\\varphi + \\hat u \\sin\\varphi,\\ \\varphi = ${texNum(o.halfAngle, 2)}^\\circ = \\tfrac{\\theta}{2}`,
          };
    return [
      { label: 'Unit axis', tex: `\\hat u = ${texVec(o.unitAxis)}` },
      encoding,
      other,
      { label: 'Rotated vector', tex: `w = ${op} = ${texVec(o.w)}` },
      { label: 'Length kept', tex: `|v| = ${texNum(length3(p.v))},\\ |w| = ${texNum(length3(o.w))}` },
    ];
  },
  describe(p, o) {
    const sense = p.operator === 'qvq*' ? '' : ' the other way (Q* v Q)';
    return `${vecWords(p.v)} rotated ${deg(o.turn)}${sense} about ${vecWords(o.unitAxis)} gives ${vecWords(o.w)}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  panel: createStepsPanel,
});

