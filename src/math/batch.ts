// Responsibility: rotating many packed xyz vectors at once (Float32Array / Float64Array), allocation-free in the loop.

import { fmt, requireArray } from './errors.ts';
import { toMatrix3 } from './rotation.ts';
import type { Mat3, Quat, VectorBuffer } from './types.ts';

function checkBuffers(fn: string, src: unknown, dst: unknown): void {
  if (!(src instanceof Float32Array || src instanceof Float64Array)) {
    throw new TypeError(`${fn}: src must be a Float32Array or Float64Array of packed xyz, got ${fmt(src)}`);
  }
  if (src.length % 3 !== 0) {
    throw new RangeError(`${fn}: src length must be a multiple of 3 (packed xyz), got ${src.length}`);
  }
  if (dst === undefined) return;
  if (!(dst instanceof Float32Array || dst instanceof Float64Array)) {
    throw new TypeError(`${fn}: dst must be a Float32Array or Float64Array, got ${fmt(dst)}`);
  }
  if (dst.length !== src.length) {
    throw new RangeError(`${fn}: dst length must equal src length ${src.length}, got ${dst.length}`);
  }
}

/**
 * dst[v] = M · src[v] for each packed xyz vector, into dst or a new buffer of src's type (dst may be src); 9
 * multiplications and 6 additions per vector, the matrix read into locals once.
 */
function applyMat3(m: Mat3, src: VectorBuffer, dst: VectorBuffer | undefined): VectorBuffer {
  const out = dst ?? (src instanceof Float32Array ? new Float32Array(src.length) : new Float64Array(src.length));
  const m00 = m[0], m01 = m[1], m02 = m[2], m10 = m[3], m11 = m[4], m12 = m[5], m20 = m[6], m21 = m[7], m22 = m[8];
  const n = src.length;
  for (let i = 0; i < n; i += 3) {
    const x = src[i] as number, y = src[i + 1] as number, z = src[i + 2] as number;
    out[i] = m00 * x + m01 * y + m02 * z;
    out[i + 1] = m10 * x + m11 * y + m12 * z;
    out[i + 2] = m20 * x + m21 * y + m22 * z;
  }
  return out;
}

/**
 * Rotates every packed xyz vector of src by the unit quaternion q (same map as rotateVector) into dst
 * (default: a new array of src's type; dst may be src for in-place), through the matrix toMatrix3(q).
 */
export function rotateVectors<B extends VectorBuffer>(q: Quat, src: B): B;
export function rotateVectors<O extends VectorBuffer>(q: Quat, src: VectorBuffer, dst: O): O;
export function rotateVectors(q: Quat, src: VectorBuffer, dst?: VectorBuffer): VectorBuffer {
  requireArray('rotateVectors', 'q', q, 4);
  checkBuffers('rotateVectors', src, dst);
  return applyMat3(toMatrix3(q), src, dst);
}

/** Applies the row-major 3×3 matrix m to every packed xyz vector of src, into dst (default new; may be src). */
export function rotateVectorsMatrix<B extends VectorBuffer>(m: Mat3, src: B): B;
export function rotateVectorsMatrix<O extends VectorBuffer>(m: Mat3, src: VectorBuffer, dst: O): O;
export function rotateVectorsMatrix(m: Mat3, src: VectorBuffer, dst?: VectorBuffer): VectorBuffer {
  requireArray('rotateVectorsMatrix', 'm', m, 9);
  checkBuffers('rotateVectorsMatrix', src, dst);
  return applyMat3(m, src, dst);
}
