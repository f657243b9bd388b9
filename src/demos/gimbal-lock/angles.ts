// The Euler angles of gimbal-lock as pure functions (src/math only, no DOM): the lock verdict, the
// axes of the three rings, and what a turn button does: q ← q_axis(±10°) · q, the new angles read
// back with toEuler, and how far each of yaw, pitch and roll had to jump. The panel shows these
// numbers, and a test of the article can recompute its claims with them.
import {
  composeNormalized,
  degToRad,
  dot3,
  fromAxisAngle,
  fromEuler,
  gimbalLock,
  multiply,
  radToDeg,
  rotateVector,
  toEuler,
  type EulerOrder,
  type Quat,
  type Vec3,
} from '../../math/index.ts';

/** The size of a turn button's turn, in degrees. */
export const TURN_STEP = 10;

/**
 * |sin θ| from which the state is "locked". gimbalLock's default (1e-9) called pitch 89.998° locked,
 * 0.002° away from it, where roll still turns about the lost direction. 1e-12 is pitch within
 * about 0.00008° of ±90°: pitch ±90° exactly gives 1 − |sin θ| of a few 1e-16 (rounding), and
 * ±89.9999°, the nearest value the turn buttons write (four decimals), gives 1.5e-12.
 */
export const LOCK_TOL = 1e-12;
/** |sin θ| from which the state is "near": θ within 10° of ±90° (minus rounding, so that pitch ±80° itself is near). */
export const NEAR_LOCK = Math.cos(degToRad(10)) - 1e-12;

export type LockState = 'locked' | 'near' | 'free';

export interface EulerAngles {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}
export interface EulerState extends EulerAngles {
  readonly order: EulerOrder;
}

export type WorldAxisName = 'x' | 'y' | 'z';
export const WORLD_AXES: Readonly<Record<WorldAxisName, Vec3>> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

const UNIT: Readonly<Record<string, Vec3>> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

/** The world axis named by a letter of the order. */
export function axisOf(letter: string): Vec3 {
  return UNIT[letter]!;
}

/** The quaternion of yaw, pitch and roll (degrees) as the first, middle and last angle of the order. */
export function quatOf(s: EulerState): Quat {
  return fromEuler([degToRad(s.yaw), degToRad(s.pitch), degToRad(s.roll)], s.order);
}

/** The lock verdict of an orientation, with |sin θ| of its middle angle θ. */
export function lockState(q: Quat, order: EulerOrder): { state: LockState; closeness: number } {
  const { locked, closeness } = gimbalLock(q, order, LOCK_TOL);
  return { state: locked ? 'locked' : closeness >= NEAR_LOCK ? 'near' : 'free', closeness };
}

/** The axes the three rings turn about now, in world coordinates (they depend on yaw and pitch only). */
export function ringAxes(order: EulerOrder, yaw: number, pitch: number): { outer: Vec3; middle: Vec3; inner: Vec3 } {
  const [a1, a2, a3] = [axisOf(order[0]!), axisOf(order[1]!), axisOf(order[2]!)];
  const qOuter = fromAxisAngle(a1, degToRad(yaw));
  const qOuterMiddle = multiply(qOuter, fromAxisAngle(a2, degToRad(pitch)));
  return { outer: a1, middle: rotateVector(qOuter, a2), inner: rotateVector(qOuterMiddle, a3) };
}

/** At the lock, +1 if roll turns the aircraft the same way as yaw (only yaw + roll matters), −1 if the opposite way (yaw − roll). */
export function lockSense(order: EulerOrder, yaw: number, pitch: number): number {
  const { outer, inner } = ringAxes(order, yaw, pitch);
  return Math.sign(dot3(inner, outer));
}

/** Keeps an angle in the slider's range and short in the link (four decimals of a degree). */
function tidy(d: number, limit: number): number {
  const r = Math.round(d * 1e4) / 1e4;
  return Math.max(-limit, Math.min(limit, Object.is(r, -0) ? 0 : r));
}

/** The Euler angles (degrees) after turning q by `step` degrees about a world axis. */
export function turnedAngles(q: Quat, order: EulerOrder, axis: Vec3, step: number): { yaw: number; pitch: number; roll: number } {
  const turned = composeNormalized(fromAxisAngle(axis, degToRad(step)), q);
  const [a, b, c] = toEuler(turned, order);
  return { yaw: tidy(radToDeg(a), 180), pitch: tidy(radToDeg(b), 90), roll: tidy(radToDeg(c), 180) };
}

/**
 * How far an angle moved from `from` to `to` (degrees), as a turn: the difference brought into
 * (−180°, 180°], so that yaw 175° → −175° is a change of +10°, not −350°.
 */
export function angleChange(from: number, to: number): number {
  const d = (((to - from) % 360) + 360) % 360;
  return d > 180 ? d - 360 : d;
}

export interface TurnJump {
  /** The angles the demo writes after the turn. */
  readonly after: EulerAngles;
  /** How far yaw, pitch and roll moved, each in (−180°, 180°]. */
  readonly jump: EulerAngles;
  /**
   * The lock verdict of the new angles. At 'locked' only yaw + roll (or yaw − roll, see lockSense)
   * is fixed, and the demo's choice of roll is one of many: the jumps were not forced. Elsewhere
   * (pitch strictly between −90° and 90°) the angles are the only ones for the new orientation, up
   * to whole turns, so the jumps are the smallest the sliders could make.
   */
  readonly state: LockState;
}

/** What the button "±step° about axis" does to a state: the new angles and the jump of each. */
export function turnJump(s: EulerState, axis: WorldAxisName, step: number): TurnJump {
  const after = turnedAngles(quatOf(s), s.order, WORLD_AXES[axis], step);
  const jump = { yaw: angleChange(s.yaw, after.yaw), pitch: after.pitch - s.pitch, roll: angleChange(s.roll, after.roll) };
  return { after, jump, state: lockState(quatOf({ ...after, order: s.order }), s.order).state };
}
