// Responsibility: tests of mat3.ts, the row-major 3×3 and 4×4 matrix helpers.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  determinant3, identity3, mat3ToMat4, maxAbsDiff, multiplyMat3, multiplyMat3Vec3, toMatrix3, transpose3, transpose4,
} from '../../../src/math/index.ts';
import type { Mat3 } from '../../../src/math/index.ts';
import { expectClose, throwsWith, unitQuatArb, vec3Arb } from './helpers.ts';

describe('mat3 helpers (row-major)', () => {
  const A: Mat3 = [1, 2, 3, 4, 5, 6, 7, 8, 10];
  it('multiplyMat3Vec3 multiplies rows by the column vector', () => {
    expect(multiplyMat3Vec3(A, [1, 0, 0])).toEqual([1, 4, 7]);
    expect(multiplyMat3Vec3(A, [1, 1, 1])).toEqual([6, 15, 25]);
  });
  it('multiplyMat3 is the matrix product, and (AB)v = A(Bv)', () => {
    expect(multiplyMat3(identity3(), A)).toEqual([...A]);
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), vec3Arb(), (p, q, v) => {
        const a = toMatrix3(p), b = toMatrix3(q);
        expectClose(multiplyMat3Vec3(multiplyMat3(a, b), v), multiplyMat3Vec3(a, multiplyMat3Vec3(b, v)), 1e-13, '(AB)v');
      }),
      { numRuns: 500 },
    );
  });
  it('transpose3, determinant3, mat3ToMat4, transpose4', () => {
    expect(transpose3(A)).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 10]);
    expect(determinant3(A)).toBe(-3);
    const m4 = mat3ToMat4(A);
    expect(m4).toEqual([1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 10, 0, 0, 0, 0, 1]);
    const t4 = transpose4(m4);
    expect(t4).toEqual([1, 4, 7, 0, 2, 5, 8, 0, 3, 6, 10, 0, 0, 0, 0, 1]);
    expect(transpose4(t4)).toEqual(m4);
  });
  it('maxAbsDiff finds the largest difference and propagates NaN', () => {
    expect(maxAbsDiff([1, 2, 3], [1, 2.5, 2])).toBe(1);
    expect(maxAbsDiff(new Float32Array([1, 2]), [1, 2])).toBe(0);
    expect(maxAbsDiff([Number.NaN, 0], [0, 0])).toBeNaN();
  });
});

describe('bad input', () => {
  it('maxAbsDiff rejects arrays of different lengths', () => {
    throwsWith(() => maxAbsDiff([1, 2], [1]), RangeError, 'maxAbsDiff: a and b must have the same length, got 2 and 1');
  });
});
