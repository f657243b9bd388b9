// Responsibility: composing rotations repeatedly (an animation that turns by a small step each
// frame, the gimbal demo's nudges) without letting |q| drift away from 1.
import { multiply, scale } from './quat.ts';
import type { Quat, QuatOut } from './types.ts';

/**
 * step·q (apply q, then the step), brought back to unit length. Near unit length it renormalises
 * with one Newton step, 1/|r| ≈ (3 − |r|²)/2, which is exact to rounding there; far from it, by
 * division. Both arguments should be unit quaternions; `out` may alias either.
 */
export function composeNormalized(step: Quat, q: Quat): Quat;
export function composeNormalized<O extends QuatOut>(step: Quat, q: Quat, out: O): O;
export function composeNormalized(step: Quat, q: Quat, out?: QuatOut): Quat | QuatOut {
  // The product goes to a new array of doubles: a Float32Array out is rounded once, at the end, and out is left
  // as it was when the product has no direction.
  const r = multiply(step, q);
  const n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  if (!(n2 > 0) || !Number.isFinite(n2)) throw new RangeError(`composeNormalized: the product has no direction (|r|² = ${n2})`);
  const k = Math.abs(n2 - 1) < 1e-6 ? (3 - n2) / 2 : 1 / Math.sqrt(n2);
  return out === undefined ? scale(r, k) : scale(r, k, out);
}
