// What each field of interpolation's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page loads
// it, so the words weigh nothing in the demos' chunks. The nose is the point (1, 0, 0) of the aircraft's body.
import type { InterpolationOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof InterpolationOutputs, string>> = {
  qA: 'Orientation A as a unit quaternion, cos(angleA/2) + û sin(angleA/2) with û the axis of A normalised, scalar first.',
  qB: 'Orientation B likewise, scalar first.',
  qBUsed: 'The end slerp and nlerp go to: qB, or −qB (the same rotation) when A·B < 0, so that they take the shorter way.',
  dotAB: 'A·B, the 4D dot product of qA and qB: cos Ω, Ω the angle between them, and the two ways from A to B turn by 2Ω and 360° − 2Ω.',
  flipped: 'true when A·B < 0, so that qBUsed is −qB.',
  q: 'The aircraft’s orientation at t by the method chosen, scalar first.',
  qEuler: 'The orientation at t by Euler angles: A’s and B’s ZYX angles interpolated as numbers, A + t(B − A), turned back into a quaternion.',
  qNlerp: 'The orientation at t by nlerp: (1 − t)qA + t·qBUsed, normalised.',
  qSlerp: 'The orientation at t by slerp: along the great circle from qA to qBUsed, at constant speed.',
  eulerA: 'A’s Euler angles in order ZYX, in degrees: about z, then y, then x, each about the axis as already turned.',
  eulerB: 'B’s Euler angles in order ZYX, in degrees.',
  pathEuler: 'The nose’s path under Euler interpolation: its (x, y, z) at 61 times t = 0, 1/60, …, 1, one after the other (183 numbers).',
  pathNlerp: 'The nose’s path under nlerp, likewise (183 numbers).',
  pathSlerp: 'The nose’s path under slerp, likewise (183 numbers).',
  pathLong: 'The nose’s path the long way round (slerp from qA to qB itself, not −qB), 61 points as above, when A·B < −5e-7; [] otherwise, or when A = −B (the same orientation).',
  speedEuler: 'The angular speed of the Euler path against t, in degrees per unit of t: 120 values, each the angle of the turn between t = (i − 1)/120 and i/120, times 120.',
  speedNlerp: 'The angular speed of nlerp, likewise (120 values).',
  speedSlerp: 'The angular speed of slerp, likewise (120 values; all equal, up to rounding, to shortAngle).',
  speedNowEuler: 'The Euler path’s speed at t: the value of speedEuler for the interval t is in (the last for t = 1).',
  speedNowNlerp: 'nlerp’s speed at t, likewise.',
  speedNowSlerp: 'slerp’s speed at t, likewise.',
  noseEuler: 'Where the nose points at t under Euler interpolation.',
  noseNlerp: 'Where the nose points at t under nlerp.',
  noseSlerp: 'Where the nose points at t under slerp.',
  shortAngle: 'The angle of the turn from A to B the short way, what slerp sweeps, in degrees (0 to 180).',
  longAngle: 'The angle the long way round would sweep: 360 − shortAngle, in degrees.',
  arc: '"tie" when |A·B| < 5e-7 (both ways are half-turns, to a thousandth of a degree), "flip" when A·B < 0 (the short way goes to −B), "keep" otherwise.',
};
