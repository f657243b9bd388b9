// Demo gimbal-lock (beyond the paper): three Euler angles as three nested gimbal rings carrying an
// aircraft. The outer ring turns about a fixed world axis, the middle ring about an axis carried by
// the outer ring, the inner ring about an axis carried by the middle one. When the middle angle
// (pitch) reaches ±90°, the inner ring's axis lies along the outer ring's axis: yaw and roll then
// turn the aircraft about the same line, and no slider turns it about a third direction. Beside it
// the same orientation as one quaternion, turned by small rotations about the world axes, which
// works in every orientation. The turn buttons write the new Euler angles back (toEuler), so the
// whole state stays in the params and therefore in the link.
import { cross, dot3, normalize3, radToDeg, rotateVector, type EulerOrder, type Vec3 } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { degKeep, numKeep, texNum, texQuat, vecWords } from '../common/format.ts';
import { lockState, quatOf, ringAxes } from './angles.ts';

export {
  angleChange,
  axisOf,
  LOCK_TOL,
  lockSense,
  lockState,
  NEAR_LOCK,
  quatOf,
  ringAxes,
  TURN_STEP,
  turnedAngles,
  turnJump,
  WORLD_AXES,
  type EulerAngles,
  type EulerState,
  type LockState,
  type TurnJump,
  type WorldAxisName,
} from './angles.ts';

export const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const satisfies readonly EulerOrder[];

const params = [
  param.angle({
    name: 'yaw',
    label: 'Yaw ψ (outer ring)',
    default: -30,
    min: -180,
    max: 180,
    step: 1,
    help: 'The first angle of the order: the outer ring turns about a fixed world axis (z for ZYX).',
  }),
  param.angle({
    name: 'pitch',
    label: 'Pitch θ (middle ring)',
    default: -35,
    min: -90,
    max: 90,
    step: 1,
    help: 'The middle angle: the middle ring turns inside the outer one. At ±90° the gimbal locks.',
  }),
  param.angle({
    name: 'roll',
    label: 'Roll φ (inner ring)',
    default: 20,
    min: -180,
    max: 180,
    step: 1,
    help: 'The last angle: the inner ring, which holds the aircraft, turns inside the middle one.',
  }),
  param.choice({
    name: 'order',
    label: 'Order of the axes',
    default: 'ZYX',
    options: ORDERS.map((o) => ({ value: o, label: `${o}: ${o[0]!.toLowerCase()}, then ${o[1]!.toLowerCase()}, then ${o[2]!.toLowerCase()}` })),
    help: 'Which axis each ring turns about, outer to inner (intrinsic Tait–Bryan angles: each turn is about the axis as already turned).',
  }),
] as const;

export type GimbalLockParams = ParamsOf<typeof params>;

/** "x", "−z" or "(0.5, 0.866, 0)": the words for a direction, with x, y, z for the basis. */
export function dirWords(v: Vec3): string {
  const w = vecWords(v);
  return w.replace(/^(−?)i$/, '$1x').replace(/^(−?)j$/, '$1y').replace(/^(−?)k$/, '$1z');
}

export function compute(p: GimbalLockParams) {
  const order = p.order;
  const q = quatOf({ yaw: p.yaw, pitch: p.pitch, roll: p.roll, order });
  const { state, closeness } = lockState(q, order);
  const locked = state === 'locked';
  // The axes the three rings turn about now, in world coordinates.
  const { outer: axisOuter, middle: axisMiddle, inner: axisInner } = ringAxes(order, p.yaw, p.pitch);
  // The direction no ring turns about at the lock (perpendicular to the outer and middle axes),
  // and how much of a turn about it the inner ring still gives (|cos θ|: 0 at the lock). Yaw and
  // pitch never turn about it (their axes are perpendicular to it): only roll does, by `reach`
  // degrees about it for each degree of roll.
  const lostAxis = normalize3(cross(axisOuter, axisMiddle));
  const reach = Math.abs(dot3(axisInner, lostAxis));
  // How far the middle angle θ is from ±90°, in degrees: 90° − |θ|.
  const fromLock = radToDeg(Math.acos(Math.min(1, closeness)));
  // At the lock, roll turns the same way as yaw (+1) or the opposite way (−1).
  const sense = Math.sign(dot3(axisInner, axisOuter));
  return {
    q,
    locked,
    closeness,
    state,
    axisOuter,
    axisMiddle,
    axisInner,
    lostAxis,
    reach,
    fromLock,
    sense,
    nose: rotateVector(q, [1, 0, 0]),
  };
}
export type GimbalLockOutputs = ReturnType<typeof compute>;

function lockWords(o: GimbalLockOutputs): string {
  if (o.state === 'locked') {
    const how = o.sense < 0 ? 'in opposite senses' : 'in the same sense';
    return `gimbal lock: yaw and roll now both turn the aircraft about ${dirWords(o.axisOuter)} (${how}), and no slider turns it about ${dirWords(o.lostAxis)}`;
  }
  const d = `${numKeep(o.fromLock, 1)}°`;
  const sin = `(|sin θ| = ${numKeep(o.closeness)})`;
  if (o.state === 'near') return `close to gimbal lock, ${d} from it ${sin}: a turn about ${dirWords(o.lostAxis)} needs large, fast swings of yaw and roll`;
  return `${d} from gimbal lock ${sin}`;
}

export default defineDemo({
  id: 'gimbal-lock',
  layout: 'wide',
  title: 'Gimbal lock: three rings, and one quaternion',
  summary:
    'Euler angles as three nested gimbal rings carrying an aircraft; at pitch ±90° two rings turn about the same axis and one direction of turning is lost. Beside it the same orientation as a quaternion, turned about the world axes, which never locks.',
  paperRef: 'Beyond the paper (§1 claims it)',
  params,
  presets: [
    { label: 'Free: yaw −30°, pitch −35°, roll 20°', params: { yaw: -30, pitch: -35, roll: 20, order: 'ZYX' } },
    { label: 'Near lock: pitch −80°', params: { yaw: -30, pitch: -80, roll: 20, order: 'ZYX' } },
    { label: 'Locked: pitch −90° (nose up)', params: { yaw: -30, pitch: -90, roll: 0, order: 'ZYX' } },
    { label: 'Locked in order XYZ', params: { yaw: 20, pitch: 90, roll: 0, order: 'XYZ' } },
  ],
  compute,
  readouts(p, o) {
    const [l1, l2, l3] = [p.order[0]!.toLowerCase(), p.order[1]!.toLowerCase(), p.order[2]!.toLowerCase()];
    return [
      {
        label: 'Three turns',
        tex: `q = q_{${l1}}(\\psi)\\,q_{${l2}}(\\theta)\\,q_{${l3}}(\\varphi) = q_{${l1}}(${texNum(p.yaw, 2)}^\\circ)\\,q_{${l2}}(${texNum(p.pitch, 2)}^\\circ)\\,q_{${l3}}(${texNum(p.roll, 2)}^\\circ)`,
      },
      { label: 'Quaternion', tex: `q = ${texQuat(o.q)}` },
      {
        label: 'Ring axes now',
        text: `outer ${dirWords(o.axisOuter)}, middle ${dirWords(o.axisMiddle)}, inner ${dirWords(o.axisInner)}`,
      },
      {
        label: 'Gimbal lock',
        text:
          o.state === 'locked'
            ? `Locked: |sin θ| = 1. The inner axis lies along the outer axis.`
            : `${o.state === 'near' ? 'Near' : 'Free'}: |sin θ| = ${numKeep(o.closeness)}; only roll turns the aircraft about ${dirWords(o.lostAxis)}, by ${numKeep(o.reach)}° for each degree of roll.`,
      },
    ];
  },
  describe(p, o) {
    return `Yaw ${degKeep(p.yaw)}, pitch ${degKeep(p.pitch)}, roll ${degKeep(p.roll)} in order ${p.order}: the nose points along ${dirWords(o.nose)}; ${lockWords(o)}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
