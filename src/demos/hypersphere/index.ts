// Demo hypersphere (beyond the paper): the unit quaternions form a sphere in four dimensions, the
// 3-sphere. Stereographic projection from −1 draws it in ordinary space: the unit quaternion
// q = q0 + q1 i + q2 j + q3 k goes to the point (q1, q2, q3) / (1 + q0). Then 1 sits at the centre,
// ±i, ±j, ±k on the unit sphere, and −1 alone has no image: it goes to infinity. The reader's
// q = cos(θ/2) + û sin(θ/2) lands at û tan(θ/4); as θ runs from 0° to 720° it travels the great
// circle through 1 and û, which the projection shows as the line along û, reaching −1 (infinity)
// at θ = 360°. Two insets build the same projection one and two dimensions lower.
import { degToRad, fromAxisAngle, length3, negate, normalize3, type Quat, type Vec3 } from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, degKeep, numKeep, texNum, texQuat, texVec, vecWords } from '../common/format.ts';

const params = [
  basisAxis({ default: [0.3, -0.6, 1], help: 'The axis of the rotation; q lies on the great circle through 1 and û.', label: 'Axis û' }),
  param.angle({
    name: 'angle',
    label: 'Angle θ',
    default: 120,
    min: 0,
    max: 720,
    step: 1,
    playSeconds: 16,
    help: 'The angle of the rotation: q = cos(θ/2) + û sin(θ/2). Two full turns, 720°, bring q back to 1.',
  }),
] as const;

export type HypersphereParams = ParamsOf<typeof params>;

/**
 * Stereographic projection from −1 of a unit quaternion: (q1, q2, q3) / (1 + q0), or null for q = −1
 * (and, in floating point, for anything within 1e-12 of it).
 */
export function stereographic(q: Quat): Vec3 | null {
  const d = 1 + q[0];
  if (d <= 1e-12) return null;
  return [q[1] / d, q[2] / d, q[3] / d];
}

/**
 * How far from the centre the rotation by `angleDeg` degrees (about any axis; `axis` only picks the
 * direction) lands: |p| = |tan(θ/4)|, computed as compute() does (stereographic of the quaternion),
 * or null for q = −1 (360°). At 359° it is tan(89.75°) = 229.18.
 */
export function projectedDistance(angleDeg: number, axis: Vec3 = [0, 0, 1]): number | null {
  const image = stereographic(fromAxisAngle(axis, degToRad(angleDeg)));
  return image === null ? null : length3(image);
}

export function compute(p: HypersphereParams) {
  const unitAxis = normalize3(p.axis);
  const q = fromAxisAngle(p.axis, degToRad(p.angle));
  const image = stereographic(q);
  const minus = negate(q);
  const minusImage = stereographic(minus);
  // The same point one dimension lower: q on the circle through 1 and û, at angle θ/2 from 1.
  const half = degToRad(p.angle) / 2;
  return {
    q,
    unitAxis,
    image,
    atInfinity: image === null,
    /** Signed distance along û: tan(θ/4) (negative past 360°: the point comes back from the −û side). */
    along: image === null ? null : Math.sin(half) / (1 + Math.cos(half)),
    distance: image === null ? null : length3(image),
    minusImage,
    minusDistance: minusImage === null ? null : length3(minusImage),
    /** The point on the unit circle of the 1D picture: (û-part, real part) = (sin θ/2, cos θ/2). */
    circlePoint: [Math.sin(half), Math.cos(half)] as const,
    turns: p.angle / 360,
  };
}
export type HypersphereOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'hypersphere',
  title: 'The unit quaternions as a sphere in four dimensions',
  summary:
    'Stereographic projection from −1 shows the 3-sphere of unit quaternions in ordinary space, with 1 at the centre and −1 at infinity: the reader’s rotation q = cos(θ/2) + û sin(θ/2) is a point that runs along the line of û as θ goes from 0° to 720°, reaching infinity at 360°. Built up from a circle onto a line and a sphere onto a plane.',
  paperRef: 'Beyond the paper (§4: unit quaternions, N(Q) = 1)',
  params,
  presets: [
    { label: '120° about (0.3, −0.6, 1)', params: { axis: [0.3, -0.6, 1], angle: 120 } },
    { label: 'A half-turn: on the unit sphere', params: { axis: [0.3, -0.6, 1], angle: 180 } },
    { label: '359°: very far out', params: { axis: [0.3, -0.6, 1], angle: 359 } },
    { label: '360°: q = −1, at infinity', params: { axis: [0.3, -0.6, 1], angle: 360 } },
    { label: '540°: back from the other side', params: { axis: [0.3, -0.6, 1], angle: 540 } },
  ],
  compute,
  readouts(p, o) {
    const lines = [
      { label: 'Quaternion', tex: `q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)}` },
      { label: 'Projection', tex: `p = \\frac{(q_1,\\,q_2,\\,q_3)}{1+q_0} = \\hat u\\,\\tan\\tfrac{\\theta}{4}` },
    ];
    if (o.image === null) {
      return [
        ...lines,
        { label: 'Image', text: 'q = −1: the projection sends it to infinity (1 + q₀ = 0). There is no point in space for it.' },
        { label: 'Rotation', text: `A turn of ${deg(p.angle)} is no turn at all, but its quaternion is −1, not 1. Another 360° brings q back to 1.` },
      ];
    }
    return [
      ...lines,
      { label: 'Image', tex: `p = ${texVec(o.image)}` },
      { label: 'Distance', tex: `|p| = \\left|\\tan\\tfrac{\\theta}{4}\\right| = ${texNum(o.distance ?? 0)}` },
      {
        label: 'The same rotation',
        tex:
          o.minusImage === null
            ? `-q = -1 \\;\\text{is at infinity}`
            : `-q \\mapsto ${texVec(o.minusImage)},\\ \\text{at } 1/|p| = ${texNum(o.minusDistance ?? 0)}`,
      },
    ];
  },
  describe(p, o) {
    if (o.image === null) {
      return `At ${deg(p.angle)} about ${vecWords(o.unitAxis)}, q = −1, which the projection from −1 sends to infinity: the point has left the picture, and comes back from the opposite side as θ grows past 360°.`;
    }
    const at = `At ${degKeep(p.angle)} about ${vecWords(o.unitAxis)}`;
    if (o.distance! < 1e-9) return `${at}, q = 1, which projects to the centre.`;
    // q = cos(θ/2) + û sin(θ/2), each number with the digits it needs not to read as −1, 0 or 1.
    const [s, c] = o.circlePoint;
    const q = `${numKeep(c)} ${s < 0 ? '−' : '+'} ${numKeep(Math.abs(s))} û`;
    return `${at}, q = ${q} projects at ${vecWords(o.image, 3)}, ${numKeep(o.distance!, 3)} from the centre.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  loadStyles: () => import('./styles.ts'),
});
