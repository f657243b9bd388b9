// Responsibility: interpolation between unit quaternions (slerp, nlerp), always along the shorter arc.

import { fmt, requireArray, requireFinite } from './errors.ts';
import { result4 } from './result.ts';
import type { Quat, QuatOut } from './types.ts';

/** Above this a·b (half-angle below ~18°) slerp takes the angle from |a − b| by asin instead of from a·b by acos. */
const SLERP_ACOS_LIMIT = 0.95;
/** Below this sin(θ/2) = |a − b|/2 slerp falls back to nlerp; the two agree to ~1e-24 there. */
const SLERP_NLERP_LIMIT = 5e-9;

/** slerp's check that its result is unit, which fails when a or b is not unit or t is not finite: |N² − 1| ≤ this. */
const UNIT_TOLERANCE = 1e-6;

/**
 * Slerp from unit a (t = 0) to unit b (t = 1) at constant angular speed on the shorter arc (−b if a·b < 0), accurate
 * at every angle; t ∈ [0, 1] (other finite t extrapolate). RangeError naming a, b or t if a, b are not unit or t not finite.
 */
export function slerp(a: Quat, b: Quat, t: number): Quat;
export function slerp<O extends QuatOut>(a: Quat, b: Quat, t: number, out: O): O;
export function slerp(a: Quat, b: Quat, t: number, out?: QuatOut): Quat | QuatOut {
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = dot < 0 ? -1 : 1;
  const d = dot * sign;
  // A NaN d (from a bad input) takes the narrow branch, whose blend then fails its unit check.
  if (d < SLERP_ACOS_LIMIT) return wideArc(a, b, sign, d, t, out);
  return narrowArc(a, b, sign, d, t, out);
}

/**
 * Wide arcs: θ = acos(|a·b|) and w_a = sin((1 − t)θ)/sin θ, w_b = sin(tθ)/sin θ. For t ∈ [0, 1] one sine suffices:
 * the smaller of the two angles x ≤ θ/2 ≤ π/4 gets sin x, and the other weight is cos x − cos θ · sin x / sin θ.
 */
function wideArc(a: Quat, b: Quat, sign: number, d: number, t: number, out: QuatOut | undefined): Quat | QuatOut {
  const theta = Math.acos(d);
  const k = 1 / Math.sqrt((1 - d) * (1 + d));
  let wa: number, wb: number;
  if (t >= 0 && t <= 0.5) {
    const s = Math.sin(t * theta);
    wb = s * k;
    wa = Math.sqrt((1 - s) * (1 + s)) - d * wb;
  } else if (t > 0.5 && t <= 1) {
    const s = Math.sin((1 - t) * theta);
    wa = s * k;
    wb = Math.sqrt((1 - s) * (1 + s)) - d * wa;
  } else {
    wa = Math.sin((1 - t) * theta) * k;
    wb = Math.sin(t * theta) * k;
  }
  return blend(a, b, t, wa, wb * sign, out);
}

/** Narrow arcs (|a·b| ≥ SLERP_ACOS_LIMIT): θ = 2·asin(|a − sign·b|/2), or nlerp's weights below SLERP_NLERP_LIMIT. */
function narrowArc(a: Quat, b: Quat, sign: number, d: number, t: number, out: QuatOut | undefined): Quat | QuatOut {
  const d0 = a[0] - sign * b[0], d1 = a[1] - sign * b[1], d2 = a[2] - sign * b[2], d3 = a[3] - sign * b[3];
  const h = 0.5 * Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
  if (h > SLERP_NLERP_LIMIT) {
    const theta = 2 * Math.asin(h);
    const k = 1 / (2 * h * Math.sqrt(1 - h * h));
    return blend(a, b, t, Math.sin((1 - t) * theta) * k, Math.sin(t * theta) * k * sign, out);
  }
  const u = 1 - t;
  const f = 1 / Math.sqrt(u * u + t * t + 2 * u * t * d);
  return blend(a, b, t, u * f, t * f * sign, out);
}

/** w_a a + w_b b (w_b carrying the shorter-arc sign), checked to be unit: the check that catches bad a, b or t. */
function blend(a: Quat, b: Quat, t: number, wa: number, wb: number, out: QuatOut | undefined): Quat | QuatOut {
  const r0 = wa * a[0] + wb * b[0], r1 = wa * a[1] + wb * b[1], r2 = wa * a[2] + wb * b[2], r3 = wa * a[3] + wb * b[3];
  if (!(Math.abs(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3 - 1) <= UNIT_TOLERANCE)) slerpInvalid(a, b, t);
  return result4(out, r0, r1, r2, r3);
}

function slerpInvalid(a: Quat, b: Quat, t: number): never {
  requireArray('slerp', 'a', a, 4);
  requireArray('slerp', 'b', b, 4);
  requireFinite('slerp', 't', t);
  for (const [name, q] of [['a', a], ['b', b]] as const) {
    const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (!(Math.abs(n2 - 1) <= UNIT_TOLERANCE)) {
      throw new RangeError(`slerp: ${name} must be a unit quaternion (N² = ${n2}), got ${fmt(q)}; normalize it first`);
    }
  }
  throw new RangeError(`slerp: result is not a unit quaternion for a = ${fmt(a)}, b = ${fmt(b)}, t = ${t}`);
}

function nlerpInvalid(a: Quat, b: Quat, t: number): never {
  requireArray('nlerp', 'a', a, 4);
  requireArray('nlerp', 'b', b, 4);
  requireFinite('nlerp', 't', t);
  throw new RangeError(`nlerp: result is not finite (overflow) for a = ${fmt(a)}, b = ${fmt(b)}, t = ${t}`);
}

/**
 * Normalised linear interpolation: normalize((1 − t) a + t b), b negated when a·b < 0 (shorter arc).
 * Same path as slerp but not constant speed; a and b need not be unit. Throws if the blend is zero.
 */
export function nlerp(a: Quat, b: Quat, t: number): Quat;
export function nlerp<O extends QuatOut>(a: Quat, b: Quat, t: number, out: O): O;
export function nlerp(a: Quat, b: Quat, t: number, out?: QuatOut): Quat | QuatOut {
  const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
  let b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  if (a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3 < 0) {
    b0 = -b0; b1 = -b1; b2 = -b2; b3 = -b3;
  }
  const u = 1 - t;
  const n0 = u * a0 + t * b0, n1 = u * a1 + t * b1, n2 = u * a2 + t * b2, n3 = u * a3 + t * b3;
  const n = Math.sqrt(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3);
  if (!(n > 0 && n < Infinity)) {
    if (n === 0) {
      throw new RangeError(`nlerp: the blend (1 − t)a + tb is zero for a = ${fmt(a)}, b = ${fmt(b)}, t = ${t}`);
    }
    nlerpInvalid(a, b, t);
  }
  const f = 1 / n;
  return result4(out, n0 * f, n1 * f, n2 * f, n3 * f);
}
