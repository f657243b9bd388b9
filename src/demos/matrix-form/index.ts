// Demo matrix-form (paper §5, eq. 10–11): w = Q v Q* = v(2q0² − 1) + 2(q⃗·v)q⃗ + 2q0(q⃗×v), the three
// terms drawn head to tail; the 3×3 matrix of the map v ↦ w built from Q, next to the glRotated
// matrix of eq. 1 for the same axis and angle (they agree); and its transpose, which is Q* v Q, the
// turn by −θ: eq. 1's matrix for the opposite angle, R_u(−θ).
import {
  add3,
  axisAngleMatrix,
  conjugate,
  cross,
  degToRad,
  dot3,
  fromAxisAngle,
  identity3,
  maxAbsDiff,
  multiplyMat3,
  multiplyMat3Vec3,
  normalize3,
  sandwich,
  scale3,
  toMatrix3,
  transpose3,
  type Vec3,
} from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { degKeep, texNum, texQuat, texVec, vecWords } from '../common/format.ts';
import { paperFormMatrix } from '../common/paper-matrix.ts';

const params = [
  basisAxis({ default: [0, 0, 1], help: 'The axis of the turn; normalised before use.' }),
  param.angle({
    name: 'angle',
    label: 'Turn θ',
    default: 120,
    min: -360,
    max: 360,
    step: 1,
    help: 'The angle of the turn in degrees; Q = cos(θ/2) + u sin(θ/2). Eq. 1 and glRotated call the same angle β.',
  }),
  param.vector({ name: 'v', label: 'Vector v', default: [1, 0, 1], min: -2, max: 2, step: 0.05, help: 'The vector to turn.' }),
  param.toggle({
    name: 'transpose',
    label: 'Use the transpose: Q* v Q (the turn by −θ)',
    default: false,
    help: 'Apply the transposed matrix, which is the matrix of Q* v Q: the turn by −θ, the same turn the other way.',
  }),
] as const;

export type MatrixFormParams = ParamsOf<typeof params>;

export function compute(p: MatrixFormParams) {
  const u = normalize3(p.axis);
  const theta = degToRad(p.angle);
  const q = fromAxisAngle(u, theta);
  const matrix = toMatrix3(q);
  const glMatrix = axisAngleMatrix(u, theta);
  const transposed = transpose3(matrix);
  const applied = p.transpose ? transposed : matrix;
  // The quaternion actually sandwiching v: Q, or Q* for the transpose.
  const active = p.transpose ? conjugate(q) : q;
  const q0 = active[0];
  const qv: Vec3 = [active[1], active[2], active[3]];
  const t1 = scale3(p.v, 2 * q0 * q0 - 1);
  const t2 = scale3(qv, 2 * dot3(qv, p.v));
  const t3 = scale3(cross(qv, p.v), 2 * q0);
  const w = multiplyMat3Vec3(applied, p.v);
  const sum = add3(add3(t1, t2), t3);
  return {
    q,
    matrix,
    w,
    unitAxis: u,
    glMatrix,
    /** Largest entry of |M(Q) − R_u(θ)|: 0 up to rounding. */
    maxDiff: maxAbsDiff(matrix, glMatrix),
    paperMatrix: paperFormMatrix(q),
    transposed,
    applied,
    t1,
    t2,
    t3,
    /** Where the second and third arrows start. */
    afterT1: t1,
    afterT2: add3(t1, t2),
    sumError: maxAbsDiff(sum, w),
    sandwichError: maxAbsDiff(sandwich(active, p.v), w),
    /** Largest entry of |M Mᵀ − I|: the transpose is the inverse. */
    inverseError: maxAbsDiff(multiplyMat3(matrix, transposed), identity3()),
    /** Largest entry of |Mᵀ − R_u(−θ)|: the transpose is eq. 1's matrix for the opposite angle (0 up to rounding). */
    transposeVsOpposite: maxAbsDiff(transposed, axisAngleMatrix(u, -theta)),
  };
}
export type MatrixFormOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'matrix-form',
  title: 'The matrix form of Q v Q*',
  summary:
    'w = v(2q0² − 1) + 2(q⃗·v)q⃗ + 2q0(q⃗×v) (eq. 11) as three arrows head to tail, the 3×3 matrix built from Q beside the glRotated matrix of eq. 1 (they agree), and the transpose as the turn by −θ, the same turn the other way.',
  paperRef: '§5, eq. 10–11',
  params,
  presets: [
    { label: '120° about k', params: { axis: [0, 0, 1], angle: 120, v: [1, 0, 1] } },
    { label: 'The same, transposed', params: { axis: [0, 0, 1], angle: 120, v: [1, 0, 1], transpose: true } },
    { label: 'A third of a turn about (1, 1, 1)', params: { axis: [1, 1, 1], angle: 120, v: [1, 0, 0] } },
    { label: '§4’s example: j about i by 90°', params: { axis: [1, 0, 0], angle: 90, v: [0, 1, 0] } },
    { label: 'A tilted axis and vector', params: { axis: [1, 2, 2], angle: 70, v: [0.5, 1, 0.5] } },
  ],
  compute,
  readouts(p, o) {
    const qName = p.transpose ? 'Q^{*}' : 'Q';
    const sign = p.transpose ? '-' : '+';
    return [
      { label: 'Quaternion', tex: `Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)}` },
      { label: 'Term t₁', tex: `v\\,(2q_0^2 - 1) = ${texVec(o.t1)}` },
      { label: 'Term t₂', tex: `2(\\vec q\\cdot v)\\,\\vec q = ${texVec(o.t2)}` },
      { label: 'Term t₃', tex: `${sign}\\,2q_0(\\vec q\\times v) = ${texVec(o.t3)}` },
      { label: 'Their sum', tex: `w = ${qName === 'Q' ? 'Q\\,v\\,Q^{*}' : 'Q^{*}v\\,Q'} = t_1 + t_2 + t_3 = ${texVec(o.w)}` },
      { label: 'Against eq. 1', tex: `\\max\\lvert M(Q) - R_u(\\theta)\\rvert = ${texNum(o.maxDiff, 6)}` },
      ...(p.transpose
        ? [{ label: 'The transpose', tex: `\\max\\lvert M(Q)^{\\mathsf T} - R_u(-\\theta)\\rvert = ${texNum(o.transposeVsOpposite, 6)}` }]
        : []),
    ];
  },
  describe(p, o) {
    const end = `to ${vecWords(o.w)}, the sum of the three terms`;
    if (!p.transpose) {
      return `The matrix of Q turns ${vecWords(p.v)} by ${degKeep(p.angle)} about ${vecWords(o.unitAxis)} ${end}; it equals the glRotated matrix of eq. 1.`;
    }
    // Q* v Q = R_u(−θ) v: a positive θ seen counter-clockwise from the tip of û is turned back clockwise.
    // Angles with degKeep, so that 359.96° is not written as 360° (a turn that does nothing).
    const sense = p.angle > 0 ? ' clockwise' : ' counter-clockwise';
    const seen = p.angle === 0 ? '' : ` (${degKeep(Math.abs(p.angle))}${sense}, seen from the tip of the axis)`;
    return `The transposed matrix (Q* v Q) turns ${vecWords(p.v)} by ${degKeep(-p.angle)} about ${vecWords(o.unitAxis)}${seen} ${end}; it equals the glRotated matrix of eq. 1 for the opposite angle, ${degKeep(-p.angle)}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  loadPanel: () => import('./panel.ts').then((m) => m.createMatrixPanel),
});
