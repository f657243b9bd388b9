// Responsibility: quaternion algebra of the paper's §2 (construction, sum, Hamilton product, conjugate, norm, inverse, comparison).

import { finite4, invalid, requireArray, requireFinite, requireOut } from './errors.ts';
import { result3, result4 } from './result.ts';
import type { Quat, QuatOut, Vec3, Vec3Out } from './types.ts';

/** The multiplicative identity 1 = 1 + 0i + 0j + 0k (also the "no rotation" quaternion). */
export const IDENTITY: Quat = Object.freeze([1, 0, 0, 0] as const);
/** The quaternion units i, j, k as pure quaternions (Altmann's [0, i], [0, j], [0, k], paper §2). */
export const UNIT_I: Quat = Object.freeze([0, 1, 0, 0] as const);
export const UNIT_J: Quat = Object.freeze([0, 0, 1, 0] as const);
export const UNIT_K: Quat = Object.freeze([0, 0, 0, 1] as const);

/** Builds Q = q0 + q1 i + q2 j + q3 k (eq. 2); every component must be a finite number. */
export function quat(q0: number, q1: number, q2: number, q3: number): Quat;
export function quat<O extends QuatOut>(q0: number, q1: number, q2: number, q3: number, out: O): O;
export function quat(q0: number, q1: number, q2: number, q3: number, out?: QuatOut): Quat | QuatOut {
  requireFinite('quat', 'q0', q0);
  requireFinite('quat', 'q1', q1);
  requireFinite('quat', 'q2', q2);
  requireFinite('quat', 'q3', q3);
  requireOut('quat', out, 4);
  return result4(out, q0, q1, q2, q3);
}

/** P + Q, component-wise (eq. 3). */
export function add(p: Quat, q: Quat): Quat;
export function add<O extends QuatOut>(p: Quat, q: Quat, out: O): O;
export function add(p: Quat, q: Quat, out?: QuatOut): Quat | QuatOut {
  const r0 = p[0] + q[0], r1 = p[1] + q[1], r2 = p[2] + q[2], r3 = p[3] + q[3];
  if (!finite4(r0, r1, r2, r3)) invalid('add', 'p', p, 4, 'q', q, 4);
  return result4(out, r0, r1, r2, r3);
}

/** P − Q, component-wise. */
export function sub(p: Quat, q: Quat): Quat;
export function sub<O extends QuatOut>(p: Quat, q: Quat, out: O): O;
export function sub(p: Quat, q: Quat, out?: QuatOut): Quat | QuatOut {
  const r0 = p[0] - q[0], r1 = p[1] - q[1], r2 = p[2] - q[2], r3 = p[3] - q[3];
  if (!finite4(r0, r1, r2, r3)) invalid('sub', 'p', p, 4, 'q', q, 4);
  return result4(out, r0, r1, r2, r3);
}

/** s · Q for a finite real s. */
export function scale(q: Quat, s: number): Quat;
export function scale<O extends QuatOut>(q: Quat, s: number, out: O): O;
export function scale(q: Quat, s: number, out?: QuatOut): Quat | QuatOut {
  const r0 = q[0] * s, r1 = q[1] * s, r2 = q[2] * s, r3 = q[3] * s;
  if (!finite4(r0, r1, r2, r3)) invalid('scale', 'q', q, 4, 's', s, 0);
  return result4(out, r0, r1, r2, r3);
}

/** −Q (the same rotation as Q). */
export function negate(q: Quat): Quat;
export function negate<O extends QuatOut>(q: Quat, out: O): O;
export function negate(q: Quat, out?: QuatOut): Quat | QuatOut {
  const r0 = -q[0], r1 = -q[1], r2 = -q[2], r3 = -q[3];
  if (!finite4(r0, r1, r2, r3)) invalid('negate', 'q', q, 4);
  return result4(out, r0, r1, r2, r3);
}

/**
 * Hamilton product PQ = p0q0 − p⃗·q⃗ + p0q⃗ + q0p⃗ + p⃗×q⃗ (eq. 5–6, table eq. 4). As rotations: apply Q first,
 * then P. Not commutative. Hot path, not validated (a finite check cost 10–20% in bench/): inputs must be finite.
 */
export function multiply(p: Quat, q: Quat): Quat;
export function multiply<O extends QuatOut>(p: Quat, q: Quat, out: O): O;
export function multiply(p: Quat, q: Quat, out?: QuatOut): Quat | QuatOut {
  const p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3];
  const q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  return result4(
    out,
    p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
    p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2,
    p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1,
    p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0,
  );
}

/** Four-dimensional dot product p0q0 + p1q1 + p2q2 + p3q3 (cos of the angle between unit quaternions). */
export function dot(p: Quat, q: Quat): number {
  const d = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
  if (!Number.isFinite(d)) invalid('dot', 'p', p, 4, 'q', q, 4);
  return d;
}

/** Conjugate Q* = q0 − q1 i − q2 j − q3 k (eq. 7; for a unit Q, eq. 9: the opposite rotation). */
export function conjugate(q: Quat): Quat;
export function conjugate<O extends QuatOut>(q: Quat, out: O): O;
export function conjugate(q: Quat, out?: QuatOut): Quat | QuatOut {
  const r0 = q[0], r1 = -q[1], r2 = -q[2], r3 = -q[3];
  if (!finite4(r0, r1, r2, r3)) invalid('conjugate', 'q', q, 4);
  return result4(out, r0, r1, r2, r3);
}

/** N²(Q) = q0² + q1² + q2² + q3² = Q*Q (eq. 8, corrected per ERRATA item 4). */
export function normSquared(q: Quat): number {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!Number.isFinite(n2) && !finite4(q[0], q[1], q[2], q[3])) invalid('normSquared', 'q', q, 4);
  return n2;
}

/**
 * What to divide q by before squaring its components: 1 while N²(Q) lies between 1e-290 and 1e290, else the largest
 * |q_i|, so that the squares neither overflow to ∞ nor underflow to 0 (and 0 for the zero quaternion). Dividing by 1
 * is exact, so within that range the callers compute exactly the plain formula.
 */
function squaringScale(q: Quat): number {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (n2 > 1e-290 && n2 < 1e290) return 1;
  return Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
}

/** N(Q) = √(Q*Q), the length of Q (eq. 8); exact for extreme magnitudes (no overflow to ∞ or underflow to 0). */
export function norm(q: Quat): number {
  requireArray('norm', 'q', q, 4);
  const k = squaringScale(q);
  if (k === 0) return 0;
  const a = q[0] / k, b = q[1] / k, c = q[2] / k, d = q[3] / k;
  return k * Math.sqrt(a * a + b * b + c * c + d * d);
}

/** Q⁻¹ = Q* / N²(Q) (§2.2), so Q Q⁻¹ = Q⁻¹ Q = 1; throws RangeError for the zero quaternion. */
export function inverse(q: Quat): Quat;
export function inverse<O extends QuatOut>(q: Quat, out: O): O;
export function inverse(q: Quat, out?: QuatOut): Quat | QuatOut {
  requireArray('inverse', 'q', q, 4);
  requireOut('inverse', out, 4);
  const k = squaringScale(q);
  if (k === 0) throw new RangeError(`inverse: q must be a non-zero quaternion, got [0,0,0,0]`);
  const q0 = q[0] / k, q1 = q[1] / k, q2 = q[2] / k, q3 = q[3] / k;
  const f = 1 / ((q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3) * k);
  const r0 = q0 * f, r1 = -q1 * f, r2 = -q2 * f, r3 = -q3 * f;
  if (!finite4(r0, r1, r2, r3)) invalid('inverse', 'q', q, 4);
  return result4(out, r0, r1, r2, r3);
}

/** Q / N(Q), a unit quaternion; throws RangeError for the zero quaternion. */
export function normalize(q: Quat): Quat;
export function normalize<O extends QuatOut>(q: Quat, out: O): O;
export function normalize(q: Quat, out?: QuatOut): Quat | QuatOut {
  requireArray('normalize', 'q', q, 4);
  requireOut('normalize', out, 4);
  const k = squaringScale(q);
  if (k === 0) throw new RangeError(`normalize: q must be a non-zero quaternion, got [0,0,0,0]`);
  const q0 = q[0] / k, q1 = q[1] / k, q2 = q[2] / k, q3 = q[3] / k;
  const f = 1 / Math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
  return result4(out, q0 * f, q1 * f, q2 * f, q3 * f);
}

/** The pure quaternion 0 + v (a 3-vector as a quaternion, §3). */
export function pure(v: Vec3): Quat;
export function pure<O extends QuatOut>(v: Vec3, out: O): O;
export function pure(v: Vec3, out?: QuatOut): Quat | QuatOut {
  requireArray('pure', 'v', v, 3);
  requireOut('pure', out, 4);
  return result4(out, 0, v[0], v[1], v[2]);
}

/** The scalar (real) part q0 of Q = [q0 + q⃗] (eq. 2). */
export function scalarPart(q: Quat): number {
  requireArray('scalarPart', 'q', q, 4);
  return q[0];
}

/** The vector part q⃗ = [q1, q2, q3] of Q = [q0 + q⃗] (eq. 2). */
export function vectorPart(q: Quat): Vec3;
export function vectorPart<O extends Vec3Out>(q: Quat, out: O): O;
export function vectorPart(q: Quat, out?: Vec3Out): Vec3 | Vec3Out {
  requireArray('vectorPart', 'q', q, 4);
  requireOut('vectorPart', out, 3);
  return result3(out, q[1], q[2], q[3]);
}

function requireTol(fn: string, tol: unknown): asserts tol is number {
  requireFinite(fn, 'tol', tol);
  if (tol < 0) throw new RangeError(`${fn}: tol must be a non-negative number, got ${String(tol)}`);
}

/** |p_i − sign·q_i| ≤ tol for every component; sign is ±1, and multiplying by it is exact: |p_i − q_i| or |p_i + q_i|. */
function within(p: Quat, q: Quat, sign: 1 | -1, tol: number): boolean {
  return (
    Math.abs(p[0] - sign * q[0]) <= tol && Math.abs(p[1] - sign * q[1]) <= tol &&
    Math.abs(p[2] - sign * q[2]) <= tol && Math.abs(p[3] - sign * q[3]) <= tol
  );
}

/** True when |p_i − q_i| ≤ tol for every component (absolute tolerance, default 1e-12). Q and −Q differ here. */
export function equals(p: Quat, q: Quat, tol = 1e-12): boolean {
  requireArray('equals', 'p', p, 4);
  requireArray('equals', 'q', q, 4);
  requireTol('equals', tol);
  return within(p, q, 1, tol);
}

/** True when p and q are the same rotation: equals(p, q, tol) or equals(p, −q, tol) (Q and −Q rotate alike). */
export function sameRotation(p: Quat, q: Quat, tol = 1e-12): boolean {
  requireArray('sameRotation', 'p', p, 4);
  requireArray('sameRotation', 'q', q, 4);
  requireTol('sameRotation', tol);
  return within(p, q, 1, tol) || within(p, q, -1, tol);
}
