// What each field of rotate-vector's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks.
import type { RotateVectorOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof RotateVectorOutputs, string>> = {
  q: 'The quaternion Q = cos(θ/2) + u sin(θ/2) of the turn θ about the unit axis u, scalar first, whichever the operator (in the paper’s encoding it is cos α + u sin α, the same Q).',
  w: 'The rotated vector: Q v Q*, or Q* v Q with operator=q*vq.',
  unitAxis: 'The axis u, normalised.',
  halfAngle: 'Half the turn, θ/2, in degrees: the angle in Q (the paper’s α).',
  turn: 'The turn θ that Q v Q* makes, in degrees: the angle parameter, or twice it in the paper’s encoding (Q* v Q turns by −θ).',
  axisImage: 'The unit axis put through the same operator: it comes back unchanged, up to rounding.',
  vAcross: 'The part of v across the axis, v − (u·v)u.',
  leftSquared: 'The square of the left factor (Q, or Q* for Q* v Q), scalar first.',
  wAcross: 'The vector part of that square times vAcross (as a pure quaternion), §4’s proof: the part of w across the axis.',
};
