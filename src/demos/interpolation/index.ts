// Demo interpolation (beyond the paper): two orientations A and B, and three ways of going from one
// to the other as t runs from 0 to 1. Euler: interpolate the three Euler angles (order ZYX) as
// numbers. nlerp: interpolate the quaternions as 4-vectors and normalise. slerp: move along the
// great circle of the unit quaternions at constant speed (Shoemake 1985). The nose of the aircraft
// (the point (1, 0, 0) of its body) traces each path on the unit sphere; the angular speed of
// each against t is plotted. slerp and nlerp take the shorter way: when A·B < 0 they use −B, which
// is the same rotation as B. At A·B = 0 (to six decimals) both ways are half-turns, and the words
// say so.
import {
  degToRad,
  dot,
  fromAxisAngle,
  fromEuler,
  negate,
  nlerp,
  normalize,
  radToDeg,
  rotateVector,
  slerp,
  toEuler,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, numKeep, texNum, texQuat, vecWords } from '../common/format.ts';

export const METHODS = ['euler', 'nlerp', 'slerp'] as const;
export type Method = (typeof METHODS)[number];
export const METHOD_NAMES: Readonly<Record<Method, string>> = { euler: 'Euler angles', nlerp: 'nlerp', slerp: 'slerp' };
/** The Euler order whose angles the "Euler" method interpolates. */
export const EULER_ORDER = 'ZYX';
/** Points on each drawn path, and intervals of the speed curves. */
export const PATH_POINTS = 61;
export const SPEED_SAMPLES = 120;

const axisPresets = [
  { label: 'x', value: [1, 0, 0] as const },
  { label: 'y', value: [0, 1, 0] as const },
  { label: 'z', value: [0, 0, 1] as const },
  { label: '(1, 1, 1)', value: [1, 1, 1] as const },
];

const params = [
  param.axis({ name: 'axisA', label: 'Axis of A', default: [0, 0, 1], presets: axisPresets, help: 'Orientation A is a turn about this axis.' }),
  param.angle({ name: 'angleA', label: 'Angle of A', default: -60, min: -360, max: 360, step: 1, help: 'The angle of orientation A.' }),
  param.axis({ name: 'axisB', label: 'Axis of B', default: [1, 0.2, 1], presets: axisPresets, help: 'Orientation B is a turn about this axis.' }),
  param.angle({ name: 'angleB', label: 'Angle of B', default: 110, min: -360, max: 360, step: 1, help: 'The angle of orientation B.' }),
  param.number({
    name: 't',
    label: 'Time t (A at 0, B at 1)',
    default: 0.3,
    min: 0,
    max: 1,
    step: 0.01,
    playSeconds: 5,
    help: 'How far along the way from A to B.',
  }),
  param.choice({
    name: 'method',
    label: 'The aircraft follows',
    default: 'slerp',
    options: [
      { value: 'euler', label: 'Euler angles' },
      { value: 'nlerp', label: 'nlerp' },
      { value: 'slerp', label: 'slerp' },
    ],
    help: 'Which of the three interpolations turns the aircraft (all three paths are drawn).',
  }),
] as const;

export type InterpolationParams = ParamsOf<typeof params>;

/** Angle in degrees of the rotation taking unit quaternion a to unit quaternion b (q and −q the same). */
export function rotationAngleBetween(a: Quat, b: Quat): number {
  const s = dot(a, b) < 0 ? -1 : 1;
  let d2 = 0;
  let s2 = 0;
  for (let i = 0; i < 4; i++) {
    d2 += (a[i]! - s * b[i]!) ** 2;
    s2 += (a[i]! + s * b[i]!) ** 2;
  }
  return radToDeg(4 * Math.atan2(Math.sqrt(d2), Math.sqrt(s2)));
}

/** The long way round from a to b on the unit quaternions (b not negated); null if a = −b. */
function longWay(a: Quat, b: Quat, t: number): Quat | null {
  const omega = Math.acos(Math.max(-1, Math.min(1, dot(a, b))));
  const s = Math.sin(omega);
  if (s < 1e-6) return null;
  const wa = Math.sin((1 - t) * omega) / s;
  const wb = Math.sin(t * omega) / s;
  return normalize([wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2], wa * a[3] + wb * b[3]]);
}

const NOSE: Vec3 = [1, 0, 0];

/**
 * |A·B| below which the two ways from A to B are called equally long. A·B = cos Ω, and the turns
 * the two ways are 2Ω and 360° − 2Ω: below 5e-7 (A·B is 0 to the six decimals the words can show)
 * they differ by less than 0.00012°, both 180° to a thousandth of a degree. Rounding alone gives
 * A·B of about 1e-16 for a true tie (a half-turn from 1, say).
 */
export const TIE = 5e-7;

export function compute(p: InterpolationParams) {
  const qA = fromAxisAngle(p.axisA, degToRad(p.angleA));
  const qB = fromAxisAngle(p.axisB, degToRad(p.angleB));
  const dotAB = dot(qA, qB);
  const flipped = dotAB < 0;
  const eulerA = toEuler(qA, EULER_ORDER);
  const eulerB = toEuler(qB, EULER_ORDER);
  const at: Record<Method, (t: number) => Quat> = {
    euler: (t) =>
      fromEuler(
        [eulerA[0] + t * (eulerB[0] - eulerA[0]), eulerA[1] + t * (eulerB[1] - eulerA[1]), eulerA[2] + t * (eulerB[2] - eulerA[2])],
        EULER_ORDER,
      ),
    nlerp: (t) => nlerp(qA, qB, t),
    slerp: (t) => slerp(qA, qB, t),
  };
  const paths = {} as Record<Method, number[]>;
  const speeds = {} as Record<Method, number[]>;
  const noses = {} as Record<Method, Vec3>;
  for (const m of METHODS) {
    const path: number[] = [];
    for (let i = 0; i < PATH_POINTS; i++) path.push(...rotateVector(at[m](i / (PATH_POINTS - 1)), NOSE));
    paths[m] = path;
    const speed: number[] = [];
    let prev = at[m](0);
    for (let i = 1; i <= SPEED_SAMPLES; i++) {
      const next = at[m](i / SPEED_SAMPLES);
      speed.push(rotationAngleBetween(prev, next) * SPEED_SAMPLES);
      prev = next;
    }
    speeds[m] = speed;
    noses[m] = rotateVector(at[m](p.t), NOSE);
  }
  const longPath: number[] = [];
  // The long way round, drawn when it is longer (not at a tie) and is one path (not for A = −B,
  // the same orientation, where every great circle through A reaches −A).
  if (dotAB < -TIE) {
    for (let i = 0; i < PATH_POINTS; i++) {
      const q = longWay(qA, qB, i / (PATH_POINTS - 1));
      if (!q) break;
      longPath.push(...rotateVector(q, NOSE));
    }
  }
  const method = p.method;
  const speedNow = (m: Method): number => speeds[m][Math.min(SPEED_SAMPLES - 1, Math.floor(p.t * SPEED_SAMPLES))]!;
  const shortAngle = rotationAngleBetween(qA, qB);
  return {
    qA,
    qB,
    qBUsed: flipped ? negate(qB) : qB,
    dotAB,
    flipped,
    q: at[method](p.t),
    qEuler: at.euler(p.t),
    qNlerp: at.nlerp(p.t),
    qSlerp: at.slerp(p.t),
    eulerA: eulerA.map(radToDeg),
    eulerB: eulerB.map(radToDeg),
    pathEuler: paths.euler,
    pathNlerp: paths.nlerp,
    pathSlerp: paths.slerp,
    pathLong: longPath,
    speedEuler: speeds.euler,
    speedNlerp: speeds.nlerp,
    speedSlerp: speeds.slerp,
    speedNowEuler: speedNow('euler'),
    speedNowNlerp: speedNow('nlerp'),
    speedNowSlerp: speedNow('slerp'),
    noseEuler: noses.euler,
    noseNlerp: noses.nlerp,
    noseSlerp: noses.slerp,
    /** The angle of the turn from A to B the short way (what slerp sweeps), in degrees. */
    shortAngle,
    /** The angle the long way round would sweep (360° − the short one). */
    longAngle: 360 - shortAngle,
    /** 'tie': both ways are 180° (|A·B| < TIE); 'flip': A·B < 0, −B is on the shorter arc; 'keep': B is. */
    arc: Math.abs(dotAB) < TIE ? ('tie' as const) : flipped ? ('flip' as const) : ('keep' as const),
  };
}
export type InterpolationOutputs = ReturnType<typeof compute>;

export function pathOf(o: InterpolationOutputs, m: Method): readonly number[] {
  return m === 'euler' ? o.pathEuler : m === 'nlerp' ? o.pathNlerp : o.pathSlerp;
}
export function speedOf(o: InterpolationOutputs, m: Method): readonly number[] {
  return m === 'euler' ? o.speedEuler : m === 'nlerp' ? o.speedNlerp : o.speedSlerp;
}
export function noseOf(o: InterpolationOutputs, m: Method): Vec3 {
  return m === 'euler' ? o.noseEuler : m === 'nlerp' ? o.noseNlerp : o.noseSlerp;
}

/** Two angles in degrees, with as many decimals as it takes to tell them apart (at least one). */
function twoAngles(a: number, b: number): [string, string] {
  let d = 1;
  while (d < 6 && num(a, d) === num(b, d)) d++;
  return [numKeep(a, d), numKeep(b, d)];
}

/** The sentence under the plot: which way slerp and nlerp go, and how far they turn. */
export function arcNote(o: InterpolationOutputs): string {
  if (o.arc === 'tie') {
    return `A·B = 0 to six decimals: the two ways from A to B are both 180° to a thousandth of a degree; slerp and nlerp go to ${o.flipped ? '−B, the same orientation as B' : 'B'}.`;
  }
  const [short, long] = twoAngles(o.shortAngle, o.longAngle);
  if (o.arc === 'keep') return `A·B = ${numKeep(o.dotAB)} > 0: B is already on the shorter arc; slerp turns ${short}°.`;
  const dashed = o.pathLong.length > 0 ? ' (the long way is the dashed path)' : '';
  return `A·B = ${numKeep(o.dotAB)} < 0, so slerp and nlerp go to −B, the same orientation as B: they turn ${short}° instead of ${long}°${dashed}.`;
}

function texEuler(e: readonly number[]): string {
  return `(${e.map((x) => `${texNum(x, 1)}^\\circ`).join(',\\ ')})`;
}

export default defineDemo({
  id: 'interpolation',
  title: 'From A to B: Euler angles, nlerp and slerp',
  summary:
    'Two orientations A and B and three ways between them: interpolated Euler angles, nlerp and slerp. The nose of the aircraft traces each path on the unit sphere, and a plot shows the angular speed of each against t: slerp’s is always flat.',
  paperRef: 'Beyond the paper (§1 claims it)',
  params,
  presets: [
    { label: 'A general pair', params: { axisA: [0, 0, 1], angleA: -60, axisB: [1, 0.2, 1], angleB: 110, t: 0.3, method: 'slerp' } },
    { label: 'From nothing to a third of a turn about (1, 1, 1)', params: { axisA: [1, 0, 0], angleA: 0, axisB: [1, 1, 1], angleB: 120, t: 0.5 } },
    { label: 'Across ±180°: yaw 170° to −170°', params: { axisA: [0, 0, 1], angleA: 170, axisB: [0, 0, 1], angleB: -170, t: 0.5, method: 'euler' } },
    { label: 'A·B < 0: the shorter arc', params: { axisA: [1, 0, 0], angleA: 0, axisB: [0.2, 0.3, 1], angleB: 250, t: 0.5 } },
  ],
  compute,
  readouts(p, o) {
    const m = p.method;
    return [
      { label: 'A and B', tex: `A = ${texQuat(o.qA)},\\quad B = ${texQuat(o.qB)}` },
      {
        label: 'Shorter arc',
        tex:
          o.arc === 'tie'
            ? `A\\cdot B = 0:\\ \\text{both arcs are } 180^\\circ,\\ \\text{use } ${o.flipped ? `{-B} = ${texQuat(o.qBUsed)}` : 'B \\text{ as it is}'}`
            : o.flipped
              ? `A\\cdot B = ${numKeep(o.dotAB).replace('−', '-')} < 0:\\ \\text{use } {-B} = ${texQuat(o.qBUsed)}`
              : `A\\cdot B = ${numKeep(o.dotAB)} > 0:\\ \\text{use } B \\text{ as it is}`,
      },
      { label: 'Euler angles (ZYX)', tex: `A: ${texEuler(o.eulerA)},\\ B: ${texEuler(o.eulerB)}` },
      {
        label: 'slerp',
        tex: `\\operatorname{slerp}(A,B;t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}A + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}${o.flipped ? '(-B)' : 'B'},\\ \\ 2\\Omega = ${texNum(o.shortAngle, 1)}^\\circ`,
      },
      { label: `Now (${METHOD_NAMES[m]})`, tex: `q(${texNum(p.t, 2)}) = ${texQuat(o.q)}` },
    ];
  },
  describe(p, o) {
    const m = p.method;
    const [short, long] = twoAngles(o.shortAngle, o.longAngle);
    const way =
      o.arc === 'tie'
        ? ` A·B = 0 to six decimals: both ways from A to B are 180° to a thousandth of a degree, and slerp and nlerp use ${o.flipped ? '−B' : 'B'}.`
        : o.flipped
          ? ` Because A·B = ${numKeep(o.dotAB)} is negative, slerp and nlerp use −B and turn ${short}°, not ${long}°.`
          : '';
    return (
      `At t = ${num(p.t, 2)} the aircraft (moved by ${METHOD_NAMES[m]}) points its nose along ${vecWords(noseOf(o, m), 2)}; ` +
      `slerp turns at a steady ${deg(o.speedNowSlerp)} per unit of t, nlerp at ${deg(o.speedNowNlerp)} and Euler angles at ${deg(o.speedNowEuler)} now.${way}`
    );
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
