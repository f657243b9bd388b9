// Demo circle-simulation (paper §6, Table 3, Figs. 2–3): the paper's simulation rebuilt. A point
// (cos t, sin t, 0) of the unit circle, and the whole circle, are turned by Q v Q* with Q built as in
// Table 3 (Q.w = cos(angle/2), Q.u = sin(angle/2)·axis). The same rotation goes through Table 3's
// matrix pipeline, ExportToMatrix(Q) and GL_MODELVIEW × mat. Seen as the paper saw it (orthographic,
// down the z axis, no depth cues) the turns about y and x look "incomplete"; the 3D view shows that
// every one of them is a full circle (ERRATA 8).
import {
  degToRad,
  dot3,
  fromAxisAngle,
  length3,
  mat3ToMat4,
  normalize3,
  rotateVector,
  sandwich,
  scale3,
  sub3,
  toMatrix3,
  type Mat4,
  type Vec3,
} from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { degKeep, num, numKeep, texMatrix, texNum, texQuat, texVec, vecWords } from '../common/format.ts';

/** How far the paper's OpenGL camera stands back from the origin along +z (the model-view translation). */
export const EYE_DISTANCE = 5;

/** GL_MODELVIEW before the point's matrix is multiplied in: the camera 5 units back, i.e. a translation by −5 along z. */
export const MODELVIEW: Mat4 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -EYE_DISTANCE, 0, 0, 0, 1];

const params = [
  param.axis({
    name: 'axis',
    label: 'Axis of rotation',
    default: [0, 1, 0],
    help: 'The axis of rotation; any non-zero vector (type one in the fields), normalised before use.',
    presets: [
      { label: 'z (0, 0, 1)', value: [0, 0, 1] },
      { label: 'y (0, 1, 0)', value: [0, 1, 0] },
      { label: 'x (1, 0, 0)', value: [1, 0, 0] },
      { label: 'free: (1, 1, 1)', value: [1, 1, 1] },
    ],
  }),
  param.angle({
    name: 'angle',
    label: 'Angle',
    default: 120,
    min: 0,
    max: 360,
    step: 1,
    playSeconds: 9,
    help: 'How far the circle has turned; Play runs the simulation from 0° to 360°, as the paper did.',
  }),
  param.angle({
    name: 't',
    label: 'Point t on the circle',
    default: 45,
    min: 0,
    max: 360,
    step: 1,
    help: 'Which point of the circle is tracked: (cos t, sin t, 0).',
  }),
  param.choice({
    name: 'view',
    label: 'View',
    default: 'paper',
    options: [
      { value: 'paper', label: "The paper's view (down the z axis)" },
      { value: '3d', label: '3D, with depth cues' },
    ],
    help: "paper: fixed, orthographic, looking down the z axis as the paper's figures do; 3d: a perspective view you can turn, with a floor grid, a drop line and a fading trail.",
  }),
] as const;

export type CircleSimulationParams = ParamsOf<typeof params>;

/** The tracked point of the unit circle, (cos t, sin t, 0), t in degrees. */
export function circlePoint(tDeg: number): Vec3 {
  const t = degToRad(tDeg);
  return [Math.cos(t), Math.sin(t), 0];
}

/** Row-major 4×4 product a·b (src/math has no 4×4 product). */
export function multiply4(a: Mat4, b: Mat4): Mat4 {
  const o = new Array<number>(16).fill(0);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[r * 4 + k]! * b[k * 4 + c]!;
      o[r * 4 + c] = s;
    }
  return o as unknown as Mat4;
}

/** Row-major 4×4 matrix times a column 4-vector. */
export function apply4(m: Mat4, v: readonly [number, number, number, number]): [number, number, number, number] {
  const o: [number, number, number, number] = [0, 0, 0, 0];
  for (let r = 0; r < 4; r++) o[r] = m[r * 4]! * v[0] + m[r * 4 + 1]! * v[1] + m[r * 4 + 2]! * v[2] + m[r * 4 + 3]! * v[3];
  return o;
}

/**
 * The path of the tracked point for the angles 0 → angleDeg (one point every `stepDeg` degrees at most,
 * both ends included), each point Q(α) v Q(α)*. Computed from the parameters, not accumulated, so the
 * same settings always draw the same trail.
 */
export function pathPoints(axis: Vec3, tDeg: number, angleDeg: number, stepDeg = 2): Vec3[] {
  const v = circlePoint(tDeg);
  const n = Math.max(1, Math.ceil(Math.abs(angleDeg) / stepDeg));
  const out: Vec3[] = [];
  for (let i = 0; i <= n; i++) out.push(rotateVector(fromAxisAngle(axis, degToRad((angleDeg * i) / n)), v));
  return out;
}

export function compute(p: CircleSimulationParams) {
  const unitAxis = normalize3(p.axis);
  // Table 3: Q.w = cos(angle/2), Q.u = sin(angle/2)·axis.
  const q = fromAxisAngle(unitAxis, degToRad(p.angle));
  const v = circlePoint(p.t);
  // Table 3: v = Q v Q* (the literal product, pure quaternion in, pure quaternion out).
  const w = sandwich(q, v);
  // Table 3: mat := ExportToMatrix(q); mat := GL_MODELVIEW * mat.
  const mat = mat3ToMat4(toMatrix3(q));
  const mv = multiply4(MODELVIEW, mat);
  const eye = apply4(mv, [v[0], v[1], v[2], 1]);
  // The point's whole path: a circle about the axis, centred on the foot of v on the axis.
  const orbitCentre = scale3(unitAxis, dot3(v, unitAxis));
  const orbitRadius = length3(sub3(v, orbitCentre));
  return {
    q,
    unitAxis,
    v,
    w,
    mat,
    modelview: MODELVIEW,
    mv,
    eye,
    /** Where the paper's front view draws the point: x and y; z is lost. */
    screen: [w[0], w[1]] as readonly number[],
    depth: w[2],
    orbitCentre,
    orbitRadius,
  };
}
export type CircleSimulationOutputs = ReturnType<typeof compute>;

/**
 * Below this distance from the axis the tracked point counts as on it (it does not move). A point
 * on the axis comes out about 1e-16 off it from rounding; the circle's points are 1 from the centre.
 */
export const ON_AXIS = 1e-9;

/** A radius off the axis for reading: "1", "0.00002", or "less than 0.000001" (never "0"). */
export function radiusWords(r: number): string {
  return r < 5e-7 ? 'less than 0.000001' : numKeep(r);
}

/** "the x axis", "the −z axis" or "(0.577, 0.577, 0.577)". */
export function axisWords(u: Vec3): string {
  const words = vecWords(u);
  const letter = { i: 'x', j: 'y', k: 'z' }[words.replace('−', '')];
  return letter ? `the ${words.startsWith('−') ? '−' : ''}${letter} axis` : words;
}

export default defineDemo({
  id: 'circle-simulation',
  title: "The paper's simulation: a point on a circle, turned about z, y and x",
  summary:
    "Table 3's simulation rerun: a point of the circle (cos t, sin t, 0) and the circle itself turned by Q v Q* about z, y, x or any axis, seen as in the paper (down the z axis, no depth) or in 3D, with front, side and top views and the matrix pipeline ExportToMatrix(Q) → GL_MODELVIEW × mat.",
  paperRef: '§6, Table 3, Figs. 2–3',
  params,
  presets: [
    { label: 'About z, as in Fig. 2', params: { axis: [0, 0, 1], angle: 300, t: 45, view: 'paper' } },
    { label: 'About y, as in Fig. 3', params: { axis: [0, 1, 0], angle: 150, t: 45, view: 'paper' } },
    { label: 'About x: "a straight line"', params: { axis: [1, 0, 0], angle: 300, t: 45, view: 'paper' } },
    { label: 'The same turn about x, in 3D', params: { axis: [1, 0, 0], angle: 300, t: 45, view: '3d' } },
    { label: 'About y, in 3D', params: { axis: [0, 1, 0], angle: 300, t: 45, view: '3d' } },
  ],
  compute,
  readouts(p, o) {
    const [x, y, z] = o.w;
    const eye = o.eye;
    return [
      { label: 'Unit axis', tex: `\\hat u = ${texVec(o.unitAxis)}` },
      { label: 'Q (Table 3)', tex: `Q = \\cos\\tfrac{${texNum(p.angle, 1)}^\\circ}{2} + \\hat u\\sin\\tfrac{${texNum(p.angle, 1)}^\\circ}{2} = ${texQuat(o.q)}` },
      { label: 'The point', tex: `v = (\\cos t, \\sin t, 0) = ${texVec(o.v)}` },
      { label: 'Q v Q*', tex: `w = Q\\,v\\,Q^{*} = ${texVec(o.w)}` },
      { label: 'ExportToMatrix(Q)', tex: `\\mathit{mat} = ${texMatrix(o.mat, 4, 4)}`, display: true },
      { label: 'GL_MODELVIEW', tex: `${texMatrix(o.modelview, 4, 4, 0)}\\ \\text{(camera ${EYE_DISTANCE} back)}`, display: true },
      { label: 'GL_MODELVIEW × mat', tex: `${texMatrix(o.mv, 4, 4)}`, display: true },
      {
        label: 'Drawn point',
        tex: `(\\text{GL\\_MODELVIEW}\\times\\mathit{mat})\\begin{bmatrix}v\\\\1\\end{bmatrix} = ${texVec([eye[0], eye[1], eye[2]])} = w - ${EYE_DISTANCE}\\,k`,
      },
      {
        label: "The paper's screen",
        tex: `(x, y) = (${texNum(x)},\\ ${texNum(y)}),\\quad \\text{depth } z = ${texNum(z)}\\ \\text{not shown}`,
      },
      o.orbitRadius < ON_AXIS
        ? { label: 'Whole path', tex: `\\text{a point: it lies on the axis and does not move}` }
        : { label: 'Whole path', tex: `\\text{circle: radius } ${radiusWords(o.orbitRadius).replace('less than', '<')},\\ \\text{centre } ${texVec(o.orbitCentre)}` },
    ];
  },
  describe(p, o) {
    const start = `The point ${vecWords(o.v)} of the circle, turned ${degKeep(p.angle)} about ${axisWords(o.unitAxis)}, is at ${vecWords(o.w)}.`;
    if (p.view === 'paper')
      return `${start} Seen down the z axis, as in the paper, it is drawn at (${num(o.w[0])}, ${num(o.w[1])}) and its depth z = ${num(o.w[2])} cannot be seen.`;
    if (o.orbitRadius < ON_AXIS) return `${start} It lies on the axis, so the turn does not move it.`;
    return `${start} In 3D its path is a full circle of radius ${radiusWords(o.orbitRadius)} about the axis.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
});
