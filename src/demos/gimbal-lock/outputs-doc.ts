// What each field of gimbal-lock's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page loads
// it, so the words weigh nothing in the demos' chunks. θ is the middle angle, pitch; axes are in world coordinates.
import type { GimbalLockOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof GimbalLockOutputs, string>> = {
  q: 'The orientation as one unit quaternion, scalar first: the turns by yaw, pitch and roll about the order’s three axes, each about the axis as already turned (q = q₁(yaw) q₂(pitch) q₃(roll)).',
  locked: 'true when state is "locked".',
  closeness: '|sin θ|, read from q: 0 far from the lock, 1 at it.',
  state: '"locked" when closeness is at least 1 − 1e-12 (pitch within about 0.00008° of ±90°), "near" when it is at least cos 10° − 1e-12 (pitch within 10° of ±90°), else "free".',
  axisOuter: 'The axis the outer ring (yaw) turns about: the world axis of the order’s first letter, fixed.',
  axisMiddle: 'The axis the middle ring (pitch) turns about now: the order’s second axis, turned by yaw.',
  axisInner: 'The axis the inner ring (roll) turns about now: the order’s third axis, turned by yaw and pitch.',
  lostAxis: 'The unit vector along axisOuter × axisMiddle: the direction that, at the lock, no ring turns about.',
  reach: '|axisInner · lostAxis| = |cos θ|: the degrees roll turns the aircraft about lostAxis for each degree of roll (0 at the lock).',
  fromLock: 'How far pitch is from ±90°, in degrees: 90° − |θ|, from closeness.',
  sense: 'The sign of axisInner · axisOuter: at the lock, 1 when roll turns the aircraft the same way as yaw, −1 when the opposite way (0 when the two axes are at right angles).',
  nose: 'Where the aircraft’s nose points: the x axis, (1, 0, 0), turned by q.',
};
