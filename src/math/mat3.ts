// Responsibility: row-major 3×3 / 4×4 matrix helpers (identity, transpose, products, embedding, comparison).

import { finite3, invalid, requireArray, requireOut } from './errors.ts';
import { result3 } from './result.ts';
import type { Mat3, Mat3Out, Mat4, Mat4Out, Vec3, Vec3Out } from './types.ts';

/** The 3×3 identity. */
export function identity3(): Mat3;
export function identity3<O extends Mat3Out>(out: O): O;
export function identity3(out?: Mat3Out): Mat3 | Mat3Out {
  requireOut('identity3', out, 9);
  const o = out ?? new Array<number>(9);
  o[0] = 1; o[1] = 0; o[2] = 0;
  o[3] = 0; o[4] = 1; o[5] = 0;
  o[6] = 0; o[7] = 0; o[8] = 1;
  return o;
}

/** Mᵀ of a row-major 3×3 matrix (the inverse of a rotation matrix). */
export function transpose3(m: Mat3): Mat3;
export function transpose3<O extends Mat3Out>(m: Mat3, out: O): O;
export function transpose3(m: Mat3, out?: Mat3Out): Mat3 | Mat3Out {
  requireArray('transpose3', 'm', m, 9);
  requireOut('transpose3', out, 9);
  const m01 = m[1], m02 = m[2], m10 = m[3], m12 = m[5], m20 = m[6], m21 = m[7];
  const o = out ?? m.slice();
  o[0] = m[0]; o[1] = m10; o[2] = m20;
  o[3] = m01; o[4] = m[4]; o[5] = m21;
  o[6] = m02; o[7] = m12; o[8] = m[8];
  return o;
}

/** M · v, v as a column vector. */
export function multiplyMat3Vec3(m: Mat3, v: Vec3): Vec3;
export function multiplyMat3Vec3<O extends Vec3Out>(m: Mat3, v: Vec3, out: O): O;
export function multiplyMat3Vec3(m: Mat3, v: Vec3, out?: Vec3Out): Vec3 | Vec3Out {
  const x = v[0], y = v[1], z = v[2];
  const rx = m[0] * x + m[1] * y + m[2] * z;
  const ry = m[3] * x + m[4] * y + m[5] * z;
  const rz = m[6] * x + m[7] * y + m[8] * z;
  if (!finite3(rx, ry, rz)) invalid('multiplyMat3Vec3', 'm', m, 9, 'v', v, 3);
  return result3(out, rx, ry, rz);
}

/** Matrix product A · B (apply B first, then A). */
export function multiplyMat3(a: Mat3, b: Mat3): Mat3;
export function multiplyMat3<O extends Mat3Out>(a: Mat3, b: Mat3, out: O): O;
export function multiplyMat3(a: Mat3, b: Mat3, out?: Mat3Out): Mat3 | Mat3Out {
  requireArray('multiplyMat3', 'a', a, 9);
  requireArray('multiplyMat3', 'b', b, 9);
  requireOut('multiplyMat3', out, 9);
  const [a00, a01, a02, a10, a11, a12, a20, a21, a22] = a;
  const [b00, b01, b02, b10, b11, b12, b20, b21, b22] = b;
  const o = out ?? new Array<number>(9);
  o[0] = a00 * b00 + a01 * b10 + a02 * b20;
  o[1] = a00 * b01 + a01 * b11 + a02 * b21;
  o[2] = a00 * b02 + a01 * b12 + a02 * b22;
  o[3] = a10 * b00 + a11 * b10 + a12 * b20;
  o[4] = a10 * b01 + a11 * b11 + a12 * b21;
  o[5] = a10 * b02 + a11 * b12 + a12 * b22;
  o[6] = a20 * b00 + a21 * b10 + a22 * b20;
  o[7] = a20 * b01 + a21 * b11 + a22 * b21;
  o[8] = a20 * b02 + a21 * b12 + a22 * b22;
  return o;
}

/** Determinant of a 3×3 matrix (+1 for a rotation). */
export function determinant3(m: Mat3): number {
  requireArray('determinant3', 'm', m, 9);
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  return m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
}

/** Embeds a 3×3 linear map into a 4×4 homogeneous matrix (row-major, last row and column 0 0 0 1). */
export function mat3ToMat4(m: Mat3): Mat4;
export function mat3ToMat4<O extends Mat4Out>(m: Mat3, out: O): O;
export function mat3ToMat4(m: Mat3, out?: Mat4Out): Mat4 | Mat4Out {
  requireArray('mat3ToMat4', 'm', m, 9);
  requireOut('mat3ToMat4', out, 16);
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  const o = out ?? new Array<number>(16);
  o[0] = m00; o[1] = m01; o[2] = m02; o[3] = 0;
  o[4] = m10; o[5] = m11; o[6] = m12; o[7] = 0;
  o[8] = m20; o[9] = m21; o[10] = m22; o[11] = 0;
  o[12] = 0; o[13] = 0; o[14] = 0; o[15] = 1;
  return o;
}

/** Transpose of a 4×4 matrix: converts row-major to column-major (WebGL / three.js `elements`) and back. */
export function transpose4(m: Mat4): Mat4;
export function transpose4<O extends Mat4Out>(m: Mat4, out: O): O;
export function transpose4(m: Mat4, out?: Mat4Out): Mat4 | Mat4Out {
  requireArray('transpose4', 'm', m, 16);
  requireOut('transpose4', out, 16);
  const c = m.slice();
  const o = out ?? c.slice();
  for (let r = 0; r < 4; r++) {
    for (let k = 0; k < 4; k++) o[r * 4 + k] = c[k * 4 + r] as number;
  }
  return o;
}

/** Largest |a_i − b_i| over two equally long numeric arrays (matrices, vectors, quaternions). */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) {
    throw new RangeError(`maxAbsDiff: a and b must have the same length, got ${a.length} and ${b.length}`);
  }
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs((a[i] as number) - (b[i] as number));
    if (d !== d) return NaN;
    if (d > m) m = d;
  }
  return m;
}
