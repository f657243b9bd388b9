// Responsibility: Tait–Bryan Euler angles (six intrinsic orders) to and from quaternions, and gimbal-lock detection.

import { fmt, requireArray, requireFinite, requireOut } from './errors.ts';
import { result3, result4 } from './result.ts';
import type { Quat, QuatOut, Vec3, Vec3Out } from './types.ts';

/** The six Tait–Bryan orders. 'XYZ' means intrinsic X, then Y, then Z: q = qX(a)·qY(b)·qZ(c), R = Rx(a)Ry(b)Rz(c). */
export const EULER_ORDERS = Object.freeze(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const);
export type EulerOrder = (typeof EULER_ORDERS)[number];

/** [i, j, k, parity]: quaternion component indices of the three axes, and +1 for a cyclic order, −1 otherwise. */
type Axes = readonly [1 | 2 | 3, 1 | 2 | 3, 1 | 2 | 3, 1 | -1];
const AXES: Readonly<Record<EulerOrder, Axes>> = {
  XYZ: [1, 2, 3, 1],
  XZY: [1, 3, 2, -1],
  YXZ: [2, 1, 3, -1],
  YZX: [2, 3, 1, 1],
  ZXY: [3, 1, 2, 1],
  ZYX: [3, 2, 1, -1],
};

function axesOf(fn: string, order: unknown): Axes {
  if (typeof order !== 'string') {
    throw new TypeError(`${fn}: order must be one of ${EULER_ORDERS.join(', ')}, got ${fmt(order)} (${typeof order})`);
  }
  if (!Object.prototype.hasOwnProperty.call(AXES, order)) {
    throw new RangeError(`${fn}: order must be one of ${EULER_ORDERS.join(', ')}, got ${fmt(order)}`);
  }
  return AXES[order as EulerOrder];
}

/**
 * Unit quaternion of the Euler angles [a, b, c] (radians) about the axes named by `order`, intrinsic:
 * fromEuler([a, b, c], 'XYZ') = qX(a)·qY(b)·qZ(c), as THREE.Quaternion.setFromEuler(new Euler(a, b, c, 'XYZ')).
 */
export function fromEuler(angles: Vec3, order: EulerOrder): Quat;
export function fromEuler<O extends QuatOut>(angles: Vec3, order: EulerOrder, out: O): O;
export function fromEuler(angles: Vec3, order: EulerOrder, out?: QuatOut): Quat | QuatOut {
  requireArray('fromEuler', 'angles', angles, 3);
  const [i, j, , e] = axesOf('fromEuler', order);
  requireOut('fromEuler', out, 4);
  const ha = angles[0] / 2, hb = angles[1] / 2, hc = angles[2] / 2;
  const ca = Math.cos(ha), sa = Math.sin(ha);
  const cb = Math.cos(hb), sb = Math.sin(hb);
  const cc = Math.cos(hc), sc = e * Math.sin(hc);
  const r0 = ca * cb * cc - sa * sb * sc;
  const ri = sa * cb * cc + ca * sb * sc;
  const rj = ca * sb * cc - sa * cb * sc;
  const rk = e * (ca * cb * sc + sa * sb * cc);
  const r1 = i === 1 ? ri : j === 1 ? rj : rk;
  const r2 = i === 2 ? ri : j === 2 ? rj : rk;
  const r3 = i === 3 ? ri : j === 3 ? rj : rk;
  return result4(out, r0, r1, r2, r3);
}

/** Below this ratio of the two half-angle pair lengths toEuler treats q as exactly locked (|b| = π/2 in double precision). */
const LOCK_RATIO = 2e-15;

function wrapPi(x: number): number {
  if (x > Math.PI) return x - 2 * Math.PI;
  if (x <= -Math.PI) return x + 2 * Math.PI;
  return x;
}

/** Components of q rescaled by its largest |q_i| and permuted to the order's frame [w, x', y', z'] (z' sign-fixed by parity). */
function framed(fn: string, q: Quat, axes: Axes): Quat {
  requireArray(fn, 'q', q, 4);
  const m = Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
  if (m === 0) throw new RangeError(`${fn}: q must be a non-zero quaternion, got ${fmt(q)}`);
  const [i, j, k, e] = axes;
  return [q[0] / m, q[i] / m, q[j] / m, (e * q[k]) / m];
}

/**
 * Euler angles [a, b, c] (radians; a, c ∈ (−π, π], b ∈ [−π/2, π/2]) of any non-zero q for `order`, from atan2 of
 * (a ± c)/2 so accurate up to the lock; at gimbal lock (|b| = π/2, only a ± c defined) c = 0. Inverse of fromEuler.
 */
export function toEuler(q: Quat, order: EulerOrder): Vec3;
export function toEuler<O extends Vec3Out>(q: Quat, order: EulerOrder, out: O): O;
export function toEuler(q: Quat, order: EulerOrder, out?: Vec3Out): Vec3 | Vec3Out {
  const axes = axesOf('toEuler', order);
  requireOut('toEuler', out, 3);
  const [w, x, y, z] = framed('toEuler', q, axes);
  const pc = w + y, ps = x + z;
  const mc = w - y, ms = x - z;
  const lp = Math.sqrt(pc * pc + ps * ps);
  const lm = Math.sqrt(mc * mc + ms * ms);
  let a: number, b: number, c: number;
  if (lm <= LOCK_RATIO * lp) {
    b = Math.PI / 2;
    a = wrapPi(2 * Math.atan2(ps, pc));
    c = 0;
  } else if (lp <= LOCK_RATIO * lm) {
    b = -Math.PI / 2;
    a = wrapPi(2 * Math.atan2(ms, mc));
    c = 0;
  } else {
    const half = Math.atan2(ps, pc);
    const diff = Math.atan2(ms, mc);
    b = Math.atan2(2 * (w * y + x * z), lp * lm);
    a = wrapPi(half + diff);
    c = wrapPi(axes[3] * (half - diff));
  }
  return result3(out, a, b, c);
}

/** How close q is to gimbal lock for `order`. */
export interface GimbalLockInfo {
  /** closeness ≥ 1 − tol. */
  locked: boolean;
  /** |sin b| ∈ [0, 1] for the middle angle b: 0 far from lock, 1 at lock. */
  closeness: number;
}

/**
 * Gimbal-lock proximity of q (any non-zero q) for `order`: closeness = |sin(middle angle)| ∈ [0, 1],
 * locked when closeness ≥ 1 − tol (tol default 1e-9, i.e. the middle angle within ~4.5e-5 rad of ±90°).
 */
export function gimbalLock(q: Quat, order: EulerOrder, tol = 1e-9): GimbalLockInfo {
  const axes = axesOf('gimbalLock', order);
  requireFinite('gimbalLock', 'tol', tol);
  if (tol < 0 || tol > 1) throw new RangeError(`gimbalLock: tol must be in [0, 1], got ${tol}`);
  const [w, x, y, z] = framed('gimbalLock', q, axes);
  const n2 = w * w + x * x + y * y + z * z;
  const closeness = Math.min(1, Math.abs(2 * (w * y + x * z)) / n2);
  return { locked: closeness >= 1 - tol, closeness };
}
