// Responsibility: quaternions as rotation operators (paper §3–§5): axis–angle, the sandwich Q v Q*, rotation matrices.

import { fmt, invalid, requireArray, requireFinite, requireOut } from './errors.ts';
import { mat3ToMat4 } from './mat3.ts';
import { conjugate, multiply, pure } from './quat.ts';
import { result3, result4 } from './result.ts';
import type { Mat3, Mat3Out, Mat4, Mat4Out, Quat, QuatOut, Vec3, Vec3Out } from './types.ts';
import { unit3 } from './vec3.ts';

/** Result of toAxisAngle: a unit axis and an angle in radians in [0, π]. */
export interface AxisAngle {
  axis: Vec3;
  angle: number;
}
/** Writable form of AxisAngle, for toAxisAngle's out argument. */
export interface AxisAngleOut {
  axis: Vec3Out;
  angle: number;
}

/** Validates a rotation axis and returns its unit vector (the axis need not be unit; see unit3 for tiny or huge ones). */
function toUnitAxis(fn: string, axis: unknown): Vec3 {
  if (!(Array.isArray(axis) || ArrayBuffer.isView(axis)) || (axis as ArrayLike<unknown>).length !== 3) {
    throw new TypeError(`${fn}: axis must be an array of 3 numbers, got ${fmt(axis)}`);
  }
  const a = axis as ArrayLike<unknown>;
  const x = a[0], y = a[1], z = a[2];
  if (typeof x !== 'number' || typeof y !== 'number' || typeof z !== 'number') {
    throw new TypeError(`${fn}: axis must be an array of 3 numbers, got ${fmt(axis)}`);
  }
  const u = unit3(x, y, z);
  if (u === undefined) throw new RangeError(`${fn}: axis must be a non-zero finite vector, got ${fmt(axis)}`);
  return u;
}

/**
 * Unit quaternion for a counter-clockwise turn by `angle` radians about `axis` (right-hand rule):
 * cos(angle/2) + u sin(angle/2), u = axis/|axis| (§4 with θ = angle/2, ERRATA item 5). Axis need not be unit.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat;
export function fromAxisAngle<O extends QuatOut>(axis: Vec3, angle: number, out: O): O;
export function fromAxisAngle(axis: Vec3, angle: number, out?: QuatOut): Quat | QuatOut {
  const u = toUnitAxis('fromAxisAngle', axis);
  requireFinite('fromAxisAngle', 'angle', angle);
  requireOut('fromAxisAngle', out, 4);
  const h = angle / 2;
  const s = Math.sin(h);
  return result4(out, Math.cos(h), u[0] * s, u[1] * s, u[2] * s);
}

/**
 * Unit axis and angle (radians, in [0, π]: the sign of q is chosen with q0 ≥ 0) of any non-zero q; the identity gives
 * axis [1,0,0], angle 0. angle = 2·atan2(|q⃗|, q0), accurate near 0 and π (inverse of §4's encoding).
 */
export function toAxisAngle(q: Quat): AxisAngle;
export function toAxisAngle<O extends AxisAngleOut>(q: Quat, out: O): O;
export function toAxisAngle(q: Quat, out?: AxisAngleOut): AxisAngle | AxisAngleOut {
  requireArray('toAxisAngle', 'q', q, 4);
  let w = q[0], x = q[1], y = q[2], z = q[3];
  if (w === 0 && x === 0 && y === 0 && z === 0) {
    throw new RangeError(`toAxisAngle: q must be a non-zero quaternion, got ${fmt(q)}`);
  }
  if (w < 0) {
    w = -w; x = -x; y = -y; z = -z;
  }
  let k = 1;
  let s = Math.sqrt(x * x + y * y + z * z);
  if (!(s > 1e-145 && s < 1e145)) {
    k = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (k > 0) {
      x /= k; y /= k; z /= k;
      s = Math.sqrt(x * x + y * y + z * z);
    } else {
      s = 0;
    }
  }
  const angle = 2 * Math.atan2(s * k, w);
  let ax = 1, ay = 0, az = 0;
  if (s > 0) {
    ax = x / s; ay = y / s; az = z / s;
  }
  if (out === undefined) return { axis: [ax, ay, az], angle };
  out.axis[0] = ax;
  out.axis[1] = ay;
  out.axis[2] = az;
  out.angle = angle;
  return out;
}

/** Q (0 + v) Q*, literally two Hamilton products (§3); q and v are checked first, in the name of `fn`. */
function sandwichProduct(fn: string, q: Quat, v: Vec3): Quat {
  requireArray(fn, 'q', q, 4);
  requireArray(fn, 'v', v, 3);
  return multiply(multiply(q, pure(v)), conjugate(q));
}

/**
 * The vector part of Q (0 + v) Q* (§3 operator, eq. 10), computed literally as two Hamilton products,
 * without normalising: for a non-unit Q the image is rotated and scaled by N(Q)².
 */
export function sandwich(q: Quat, v: Vec3): Vec3;
export function sandwich<O extends Vec3Out>(q: Quat, v: Vec3, out: O): O;
export function sandwich(q: Quat, v: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  requireOut('sandwich', out, 3);
  const r = sandwichProduct('sandwich', q, v);
  return result3(out, r[1], r[2], r[3]);
}

/** The whole quaternion Q (0 + v) Q*, scalar part included (it is 0 up to rounding: §3's "real part vanishes"). */
export function sandwichQuat(q: Quat, v: Vec3): Quat;
export function sandwichQuat<O extends QuatOut>(q: Quat, v: Vec3, out: O): O;
export function sandwichQuat(q: Quat, v: Vec3, out?: QuatOut): Quat | QuatOut {
  requireOut('sandwichQuat', out, 4);
  const r = sandwichProduct('sandwichQuat', q, v);
  return result4(out, r[0], r[1], r[2], r[3]);
}

/**
 * Rotates v by the unit quaternion q, the same result as sandwich(q, v), by the fast form t = 2 q⃗×v,
 * v' = v + q0 t + q⃗×t (eq. 11 rearranged). Hot path, not validated: q must be unit and finite, v finite.
 */
export function rotateVector(q: Quat, v: Vec3): Vec3;
export function rotateVector<O extends Vec3Out>(q: Quat, v: Vec3, out: O): O;
export function rotateVector(q: Quat, v: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const w = q[0], qx = q[1], qy = q[2], qz = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  return result3(
    out,
    vx + w * tx + (qy * tz - qz * ty),
    vy + w * ty + (qz * tx - qx * tz),
    vz + w * tz + (qx * ty - qy * tx),
  );
}

/**
 * Rotation matrix of the unit quaternion q, row-major, so toMatrix3(q)·v = rotateVector(q, v) (column v):
 * eq. 11's matrix corrected per ERRATA items 6–7, written with 2q0² − 1 = 1 − 2|q⃗|² (equal when N(q) = 1).
 */
export function toMatrix3(q: Quat): Mat3;
export function toMatrix3<O extends Mat3Out>(q: Quat, out: O): O;
export function toMatrix3(q: Quat, out?: Mat3Out): Mat3 | Mat3Out {
  const w = q[0], x = q[1], y = q[2], z = q[3];
  // One test of the sum (not of each component: this is a hot path) catches a NaN or infinite component, and
  // components so large that their sum overflows, a quaternion far from the unit ones this function expects.
  if (!Number.isFinite(w + x + y + z)) invalid('toMatrix3', 'q', q, 4);
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, xy = x * y2, xz = x * z2;
  const yy = y * y2, yz = y * z2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  if (out === undefined) {
    return [
      1 - (yy + zz), xy - wz, xz + wy,
      xy + wz, 1 - (xx + zz), yz - wx,
      xz - wy, yz + wx, 1 - (xx + yy),
    ];
  }
  out[0] = 1 - (yy + zz); out[1] = xy - wz; out[2] = xz + wy;
  out[3] = xy + wz; out[4] = 1 - (xx + zz); out[5] = yz - wx;
  out[6] = xz - wy; out[7] = yz + wx; out[8] = 1 - (xx + yy);
  return out;
}

/**
 * Matrix of the literal sandwich v ↦ vector part of Q (0 + v) Q* for any Q (row-major):
 * N(Q)² times the rotation matrix, e.g. diagonal q0² + q1² − q2² − q3².
 */
export function sandwichMatrix3(q: Quat): Mat3;
export function sandwichMatrix3<O extends Mat3Out>(q: Quat, out: O): O;
export function sandwichMatrix3(q: Quat, out?: Mat3Out): Mat3 | Mat3Out {
  requireArray('sandwichMatrix3', 'q', q, 4);
  requireOut('sandwichMatrix3', out, 9);
  const w = q[0], x = q[1], y = q[2], z = q[3];
  const ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  const o = out ?? new Array<number>(9);
  o[0] = ww + xx - yy - zz; o[1] = 2 * (x * y - w * z); o[2] = 2 * (x * z + w * y);
  o[3] = 2 * (x * y + w * z); o[4] = ww - xx + yy - zz; o[5] = 2 * (y * z - w * x);
  o[6] = 2 * (x * z - w * y); o[7] = 2 * (y * z + w * x); o[8] = ww - xx - yy + zz;
  return o;
}

/** Tolerance of fromMatrix3's check that m is a rotation (max |M Mᵀ − I| entry, and det > 0). */
export const ROTATION_MATRIX_TOLERANCE = 1e-6;

/**
 * Unit quaternion (q0 ≥ 0) of a row-major rotation matrix (inverse of eq. 11), by Shepperd's largest-pivot method: stable
 * at every angle, 180° included. RangeError unless m is orthonormal with det +1 within ROTATION_MATRIX_TOLERANCE.
 */
export function fromMatrix3(m: Mat3): Quat;
export function fromMatrix3<O extends QuatOut>(m: Mat3, out: O): O;
export function fromMatrix3(m: Mat3, out?: QuatOut): Quat | QuatOut {
  requireArray('fromMatrix3', 'm', m, 9);
  requireOut('fromMatrix3', out, 4);
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  const e = Math.max(
    Math.abs(m00 * m00 + m01 * m01 + m02 * m02 - 1),
    Math.abs(m10 * m10 + m11 * m11 + m12 * m12 - 1),
    Math.abs(m20 * m20 + m21 * m21 + m22 * m22 - 1),
    Math.abs(m00 * m10 + m01 * m11 + m02 * m12),
    Math.abs(m00 * m20 + m01 * m21 + m02 * m22),
    Math.abs(m10 * m20 + m11 * m21 + m12 * m22),
  );
  const det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  if (!(e <= ROTATION_MATRIX_TOLERANCE) || !(det > 0)) {
    throw new RangeError(
      `fromMatrix3: m must be a rotation matrix (orthonormal, det +1, within ${ROTATION_MATRIX_TOLERANCE}), ` +
        `got ${fmt(m)} (orthonormality error ${e.toExponential(2)}, det ${det})`,
    );
  }
  const tr = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    const s = 2 * Math.sqrt(1 + tr);
    w = s / 4; x = (m21 - m12) / s; y = (m02 - m20) / s; z = (m10 - m01) / s;
  } else if (m00 >= m11 && m00 >= m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = s / 4; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 >= m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = s / 4; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = s / 4;
  }
  let f = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
  if (w < 0) f = -f;
  return result4(out, w * f + 0, x * f + 0, y * f + 0, z * f + 0);
}

/**
 * glRotated's matrix R_u(β) of eq. 1, corrected per ERRATA item 1: 3×3 row-major, counter-clockwise for
 * positive `angle` (radians) about `axis` (normalised here). Equals toMatrix3(fromAxisAngle(axis, angle)).
 */
export function axisAngleMatrix(axis: Vec3, angle: number): Mat3;
export function axisAngleMatrix<O extends Mat3Out>(axis: Vec3, angle: number, out: O): O;
export function axisAngleMatrix(axis: Vec3, angle: number, out?: Mat3Out): Mat3 | Mat3Out {
  const [ux, uy, uz] = toUnitAxis('axisAngleMatrix', axis);
  requireFinite('axisAngleMatrix', 'angle', angle);
  requireOut('axisAngleMatrix', out, 9);
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  const o = out ?? new Array<number>(9);
  o[0] = c + t * ux * ux; o[1] = t * ux * uy - s * uz; o[2] = t * ux * uz + s * uy;
  o[3] = t * ux * uy + s * uz; o[4] = c + t * uy * uy; o[5] = t * uy * uz - s * ux;
  o[6] = t * ux * uz - s * uy; o[7] = t * uy * uz + s * ux; o[8] = c + t * uz * uz;
  return o;
}

/** The 4×4 homogeneous form of eq. 1 (row-major, last row and column 0 0 0 1, ERRATA item 1). */
export function axisAngleMatrix4(axis: Vec3, angle: number): Mat4;
export function axisAngleMatrix4<O extends Mat4Out>(axis: Vec3, angle: number, out: O): O;
export function axisAngleMatrix4(axis: Vec3, angle: number, out?: Mat4Out): Mat4 | Mat4Out {
  requireOut('axisAngleMatrix4', out, 16);
  const m = axisAngleMatrix(axis, angle);
  return out === undefined ? mat3ToMat4(m) : mat3ToMat4(m, out);
}
