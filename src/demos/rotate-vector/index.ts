// Demo rotate-vector (paper §4): a vector v turned about an axis u by the angle θ, as
// w = Q v Q* with Q = cos(θ/2) + u sin(θ/2); the operator toggle gives Q* v Q, the opposite turn.
// The encoding switch reads the slider as the paper's angle α in Q = cos α + u sin α instead (a
// turn by θ = 2α), and the panel steps through the paper's algebra of §4 with the reader's numbers.
// θ is always the turn; α (the site's name for the angle the paper writes θ in §4) is half of it.
import { conjugate, degToRad, dot3, fromAxisAngle, length3, multiply, normalize3, pure, sandwich, scale3, sub3, type Vec3 } from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, texNum, texQuat, texVec, vecWords } from '../common/format.ts';

const params = [
  basisAxis({ default: [1, 0, 0], help: 'The axis of rotation; any non-zero vector, normalised before use.' }),
  param.angle({
    name: 'angle',
    label: "Angle θ (α in the paper's encoding)",
    default: 90,
    min: -360,
    max: 360,
    step: 1,
    playSeconds: 12,
    help: "The angle the slider sets. With Q = cos(θ/2) + u sin(θ/2) it is the turn θ, counter-clockwise seen from the tip of the axis; in the paper's encoding it is the paper's angle α, half the turn.",
  }),
  param.choice({
    name: 'encoding',
    label: 'Angle in Q',
    default: 'half',
    options: [
      { value: 'half', label: 'Q = cos(θ/2) + u sin(θ/2): the slider is the turn θ' },
      { value: 'paper', label: "Q = cos α + u sin α (the paper's): the slider is α, the turn is θ = 2α" },
    ],
    help: "Which angle the slider is. Usual encoding: the slider is the turn θ, and Q = cos(θ/2) + u sin(θ/2). The paper's §4 encoding: the slider is the paper's angle α, Q = cos α + u sin α, and Q v Q* turns by θ = 2α.",
  }),
  param.vector({ name: 'v', label: 'Vector v', default: [0, 1, 0], min: -2, max: 2, step: 0.05, help: 'The vector to rotate.' }),
  param.choice({
    name: 'operator',
    label: 'Operator',
    default: 'qvq*',
    options: [
      { value: 'qvq*', label: 'Q v Q* (turns by θ)' },
      { value: 'q*vq', label: 'Q* v Q (turns by −θ, the other way)' },
    ],
    help: 'Q v Q* turns by θ, counter-clockwise seen from the tip of the axis when θ > 0; Q* v Q turns by −θ, the other way.',
  }),
] as const;

export type RotateVectorParams = ParamsOf<typeof params>;

export function compute(p: RotateVectorParams) {
  // The turn θ that Q v Q* makes, in degrees: the slider itself, or twice it (θ = 2α) in the paper's encoding.
  const turn = p.encoding === 'paper' ? 2 * p.angle : p.angle;
  const q = fromAxisAngle(p.axis, degToRad(turn));
  // The quaternion the operator multiplies by from the left: Q for Q v Q*, Q* for Q* v Q (which is Q* v (Q*)*).
  const left = p.operator === 'qvq*' ? q : conjugate(q);
  const w = sandwich(left, p.v);
  const unitAxis = normalize3(p.axis);
  // §4's proof, live: the axis is kept, and the part of v across the axis is multiplied by the square of the left factor.
  const axisImage = sandwich(left, unitAxis);
  const vAcross = sub3(p.v, scale3(unitAxis, dot3(unitAxis, p.v)));
  const leftSquared = multiply(left, left);
  const squaredTimesAcross = multiply(leftSquared, pure(vAcross));
  const wAcross: Vec3 = [squaredTimesAcross[1], squaredTimesAcross[2], squaredTimesAcross[3]];
  return { q, w, unitAxis, halfAngle: turn / 2, turn, axisImage, vAcross, leftSquared, wAcross };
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
      label: "The paper's example: α = 45°, u = i, v = j",
      params: { axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'qvq*' },
    },
    { label: 'The same with Q* v Q', params: { axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'q*vq' } },
    { label: 'j about i by 90°, half-angle encoding', params: { axis: [1, 0, 0], angle: 90, v: [0, 1, 0], operator: 'qvq*' } },
    { label: 'A third of a turn about (1, 1, 1)', params: { axis: [1, 1, 1], angle: 120, v: [1, 0, 0], operator: 'qvq*' } },
  ],
  compute,
  readouts(p, o) {
    const op = p.operator === 'qvq*' ? 'Q\\,v\\,Q^{*}' : 'Q^{*}v\\,Q';
    const [left, right] = p.operator === 'qvq*' ? ['Q', 'Q^{*}'] : ['(Q^{*})', 'Q'];
    const encoding =
      p.encoding === 'paper'
        ? {
            label: 'Quaternion',
            tex: `Q = \\cos\\alpha + \\hat u\\sin\\alpha = ${texQuat(o.q)},\\ \\alpha = ${texNum(p.angle, 2)}^\\circ`,
          }
        : {
            label: 'Quaternion',
            tex: `Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)}`,
          };
    const other =
      p.encoding === 'paper'
        ? { label: 'The turn', tex: `\\theta = 2\\alpha = ${texNum(o.turn, 2)}^\\circ` }
        : {
            label: "The paper's encoding",
            tex: `Q = \\cos\\alpha + \\hat u \\sin\\alpha,\\ \\alpha = \\tfrac{\\theta}{2} = ${texNum(o.halfAngle, 2)}^\\circ`,
          };
    return [
      { label: 'Unit axis', tex: `\\hat u = ${texVec(o.unitAxis)}` },
      encoding,
      other,
      { label: 'Rotated vector', tex: `w = ${op} = ${texVec(o.w)}` },
      { label: 'Length kept', tex: `|v| = ${texNum(length3(p.v))},\\ |w| = ${texNum(length3(o.w))}` },
      { label: 'Axis kept', tex: `${left}\\,\\hat u\\,${right} = ${texVec(o.axisImage)} = \\hat u` },
      {
        label: 'Across the axis',
        tex: `v_\\perp = ${texVec(o.vAcross)},\\ ${left}^2 = ${texQuat(o.leftSquared)},\\ ${left}^2\\,v_\\perp = ${texVec(o.wAcross)} = w_\\perp`,
      },
    ];
  },
  describe(p, o) {
    const sense = p.operator === 'qvq*' ? '' : ' the other way (Q* v Q)';
    return `${vecWords(p.v)} rotated ${deg(o.turn)}${sense} about ${vecWords(o.unitAxis)} gives ${vecWords(o.w)}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  loadPanel: () => import('./steps.ts').then((m) => m.createStepsPanel),
});

