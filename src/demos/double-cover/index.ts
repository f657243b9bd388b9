// Demo double-cover (paper §4): q = cos(θ/2) + û sin(θ/2) and −q turn an object the same way, so
// as θ runs from 0° to 720° the object turns twice while q goes once round its circle: at 360° the
// object is back where it started, but q = −1; only at 720° is q = 1 again.
import {
  add3,
  cross,
  degToRad,
  dot3,
  fromAxisAngle,
  identity3,
  maxAbsDiff,
  negate,
  normalize3,
  rotateVector,
  scale3,
  sub3,
  toMatrix3,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, quatWords, texMatrix, texNum, texQuat, vecWords } from '../format.ts';

const params = [
  basisAxis({ default: [0, 0, 1], help: 'The axis of the turn; normalised before use.' }),
  param.angle({
    name: 'angle',
    label: 'Turn θ',
    default: 0,
    min: 0,
    max: 720,
    step: 1,
    playSeconds: 16,
    help: 'How far the object has turned, from 0° to two full turns (720°).',
  }),
  param.toggle({
    name: 'negate',
    label: 'Use −q instead of q',
    default: false,
    help: 'Turn the object with −q: the quaternion jumps to the other side of its circle, the object does not move.',
  }),
] as const;

export type DoubleCoverParams = ParamsOf<typeof params>;

/**
 * A unit vector perpendicular to u: the basis vector least along u, with its u part removed. The
 * object starts turned 30° from it about u, so that it does not lie on one of the drawn axes.
 */
export function perpendicular(u: Vec3): Vec3 {
  const basis: Vec3[] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  let best = basis[0]!;
  for (const b of basis) if (Math.abs(dot3(b, u)) < Math.abs(dot3(best, u)) - 1e-12) best = b;
  return normalize3(sub3(best, scale3(u, dot3(best, u))));
}

export function compute(p: DoubleCoverParams) {
  const u = normalize3(p.axis);
  const q = fromAxisAngle(u, degToRad(p.angle));
  const minusQ = negate(q);
  const used: Quat = p.negate ? minusQ : q;
  const other: Quat = p.negate ? q : minusQ;
  const matrix = toMatrix3(used);
  const otherMatrix = toMatrix3(other);
  const b1 = perpendicular(u);
  const b2 = cross(u, b1);
  const e1 = add3(scale3(b1, Math.cos(Math.PI / 6)), scale3(b2, Math.sin(Math.PI / 6)));
  const e2 = cross(u, e1);
  const w = rotateVector(used, e1);
  const flag = rotateVector(used, e2);
  const back = maxAbsDiff(matrix, identity3()) < 1e-9;
  return {
    q,
    minusQ,
    used,
    matrix,
    /** Largest difference between the rotation matrices of q and −q: always 0. */
    signDifference: maxAbsDiff(matrix, otherMatrix),
    unitAxis: u,
    start: e1,
    side: e2,
    w,
    flag,
    back,
    /** The angle of q on its circle, θ/2 in degrees. */
    qAngle: p.angle / 2,
    turns: p.angle / 360,
    qTurns: p.angle / 720,
  };
}
export type DoubleCoverOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'double-cover',
  title: 'Two turns of the object, one turn of q',
  summary:
    'The object turns by θ about u with q = cos(θ/2) + u sin(θ/2). From 0° to 720° the object goes round twice and q once; at 360° the object is back but q = −1. q and −q always turn it alike.',
  paperRef: '§4, eq. 9',
  params,
  presets: [
    { label: 'Half a turn: 180°', params: { angle: 180 } },
    { label: 'One turn: 360°, q = −1', params: { angle: 360 } },
    { label: 'Two turns: 720°, q = 1 again', params: { angle: 720 } },
    { label: '360° with −q', params: { angle: 360, negate: true } },
  ],
  compute,
  readouts(p, o) {
    const name = p.negate ? '-q' : 'q';
    const otherName = p.negate ? 'q' : '-q';
    return [
      { label: 'Quaternion', tex: `q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)},\\ \\tfrac{\\theta}{2} = ${texNum(o.qAngle, 1)}^\\circ` },
      { label: 'Its negative', tex: `-q = ${texQuat(o.minusQ)}` },
      { label: 'Turns so far', tex: `\\text{object: } ${texNum(o.turns, 3)},\\quad q\\text{ on its circle: } ${texNum(o.qTurns, 3)}` },
      { label: `Matrix of ${p.negate ? '−q' : 'q'}`, tex: `R(${name}) = ${texMatrix(o.matrix, 3, 3)}` },
      { label: 'Same turn', tex: `\\max\\lvert R(${otherName}) - R(${name})\\rvert = ${texNum(o.signDifference, 6)}` },
      { label: 'Object back?', text: o.back ? 'Yes: R is the identity, every point is where it started.' : 'No.' },
    ];
  },
  describe(p, o) {
    const name = p.negate ? '−q' : 'q';
    const count = num(o.turns, 2);
    const head = `Turned ${deg(p.angle)} about ${vecWords(o.unitAxis)} (${count} ${count === '1' ? 'turn' : 'turns'})`;
    const value = quatWords(o.used);
    let body: string;
    if (o.back && o.used[0] < 0) body = `the object is back where it started, but ${name} = ${value}`;
    else if (o.back) body = `the object is back where it started, and ${name} = ${value}`;
    else body = `${name} = ${value}`;
    const tail = p.negate ? ` q = ${quatWords(o.q)} gives the same turn.` : '';
    return `${head}: ${body}.${tail}`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
});
