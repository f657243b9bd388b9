// Responsibility: 3-vector helpers (construction, arithmetic, products, lengths) and angle-unit conversion.

import { finite3, fmt, invalid, requireArray, requireFinite, requireOut } from './errors.ts';
import { result3 } from './result.ts';
import type { Vec3, Vec3Out } from './types.ts';

/** Builds [x, y, z]; each component must be a finite number. */
export function vec3(x: number, y: number, z: number): Vec3;
export function vec3<O extends Vec3Out>(x: number, y: number, z: number, out: O): O;
export function vec3(x: number, y: number, z: number, out?: Vec3Out): Vec3 | Vec3Out {
  requireFinite('vec3', 'x', x);
  requireFinite('vec3', 'y', y);
  requireFinite('vec3', 'z', z);
  requireOut('vec3', out, 3);
  return result3(out, x, y, z);
}

/** Component-wise a + b. */
export function add3(a: Vec3, b: Vec3): Vec3;
export function add3<O extends Vec3Out>(a: Vec3, b: Vec3, out: O): O;
export function add3(a: Vec3, b: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const x = a[0] + b[0], y = a[1] + b[1], z = a[2] + b[2];
  if (!finite3(x, y, z)) invalid('add3', 'a', a, 3, 'b', b, 3);
  return result3(out, x, y, z);
}

/** Component-wise a − b. */
export function sub3(a: Vec3, b: Vec3): Vec3;
export function sub3<O extends Vec3Out>(a: Vec3, b: Vec3, out: O): O;
export function sub3(a: Vec3, b: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  if (!finite3(x, y, z)) invalid('sub3', 'a', a, 3, 'b', b, 3);
  return result3(out, x, y, z);
}

/** s · v for a finite scalar s. */
export function scale3(v: Vec3, s: number): Vec3;
export function scale3<O extends Vec3Out>(v: Vec3, s: number, out: O): O;
export function scale3(v: Vec3, s: number, out?: Vec3Out): Vec3 | Vec3Out {
  const x = v[0] * s, y = v[1] * s, z = v[2] * s;
  if (!finite3(x, y, z)) invalid('scale3', 'v', v, 3, 's', s, 0);
  return result3(out, x, y, z);
}

/** −v. */
export function negate3(v: Vec3): Vec3;
export function negate3<O extends Vec3Out>(v: Vec3, out: O): O;
export function negate3(v: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const x = -v[0], y = -v[1], z = -v[2];
  if (!finite3(x, y, z)) invalid('negate3', 'v', v, 3);
  return result3(out, x, y, z);
}

/** Dot product a · b (the p⃗ · q⃗ of eq. 6). */
export function dot3(a: Vec3, b: Vec3): number {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (!Number.isFinite(d)) invalid('dot3', 'a', a, 3, 'b', b, 3);
  return d;
}

/** Cross product a × b, right-handed (the p⃗ × q⃗ of eq. 6). */
export function cross(a: Vec3, b: Vec3): Vec3;
export function cross<O extends Vec3Out>(a: Vec3, b: Vec3, out: O): O;
export function cross(a: Vec3, b: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const a0 = a[0], a1 = a[1], a2 = a[2];
  const b0 = b[0], b1 = b[1], b2 = b[2];
  const x = a1 * b2 - a2 * b1;
  const y = a2 * b0 - a0 * b2;
  const z = a0 * b1 - a1 * b0;
  if (!finite3(x, y, z)) invalid('cross', 'a', a, 3, 'b', b, 3);
  return result3(out, x, y, z);
}

/** Euclidean length |v|, without overflow or underflow for extreme components. */
export function length3(v: Vec3): number {
  const x = v[0], y = v[1], z = v[2];
  const l2 = x * x + y * y + z * z;
  if (l2 > 1e-290 && l2 < 1e290) return Math.sqrt(l2);
  if (!finite3(x, y, z)) invalid('length3', 'v', v, 3);
  return Math.hypot(x, y, z);
}

/**
 * The unit vector of [x, y, z] (into `out` if given), or undefined when it has none: zero, or a NaN or infinite
 * component. Where |v|² would overflow or underflow it divides by the largest |v_i| first, so tiny and huge vectors
 * come out exact. normalize3 and the rotation axes of rotation.ts share it.
 */
export function unit3(x: number, y: number, z: number): Vec3 | undefined;
export function unit3<O extends Vec3Out>(x: number, y: number, z: number, out: O | undefined): O | undefined;
export function unit3(x: number, y: number, z: number, out?: Vec3Out): Vec3 | Vec3Out | undefined {
  let len = Math.sqrt(x * x + y * y + z * z);
  if (!(len > 1e-145 && len < 1e145)) {
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (!(m > 0 && m < Infinity)) return undefined;
    x /= m; y /= m; z /= m;
    len = Math.sqrt(x * x + y * y + z * z);
  }
  return result3(out, x / len, y / len, z / len);
}

/** v / |v|; throws RangeError for a zero or non-finite v. */
export function normalize3(v: Vec3): Vec3;
export function normalize3<O extends Vec3Out>(v: Vec3, out: O): O;
export function normalize3(v: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  requireArray('normalize3', 'v', v, 3);
  const u = unit3(v[0], v[1], v[2], out);
  if (u === undefined) throw new RangeError(`normalize3: v must be a non-zero finite vector, got ${fmt(v)}`);
  return u;
}

/** Unsigned angle between a and b in radians, in [0, π]; accurate near 0 and π (atan2 form). */
export function angle3(a: Vec3, b: Vec3): number {
  requireArray('angle3', 'a', a, 3);
  requireArray('angle3', 'b', b, 3);
  const c0 = a[1] * b[2] - a[2] * b[1];
  const c1 = a[2] * b[0] - a[0] * b[2];
  const c2 = a[0] * b[1] - a[1] * b[0];
  return Math.atan2(Math.hypot(c0, c1, c2), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/** True when |a_i − b_i| ≤ tol for every component (absolute tolerance, default 1e-12). */
export function equals3(a: Vec3, b: Vec3, tol = 1e-12): boolean {
  requireArray('equals3', 'a', a, 3);
  requireArray('equals3', 'b', b, 3);
  if (!(tol >= 0)) throw new RangeError(`equals3: tol must be a non-negative number, got ${String(tol)}`);
  return Math.abs(a[0] - b[0]) <= tol && Math.abs(a[1] - b[1]) <= tol && Math.abs(a[2] - b[2]) <= tol;
}

/** Degrees → radians. */
export function degToRad(deg: number): number {
  requireFinite('degToRad', 'deg', deg);
  return (deg * Math.PI) / 180;
}

/** Radians → degrees. */
export function radToDeg(rad: number): number {
  requireFinite('radToDeg', 'rad', rad);
  return (rad * 180) / Math.PI;
}
