// Responsibility: tests of batch.ts, the rotation of packed xyz buffers (rotateVectors, rotateVectorsMatrix), and bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { IDENTITY, rotateVector, rotateVectors, rotateVectorsMatrix, toMatrix3 } from '../../../src/math/index.ts';
import type { Vec3 } from '../../../src/math/index.ts';
import { bad, expectClose, real, throwsWith, unitQuatArb } from './helpers.ts';

const bufferArb = fc.array(real(-100, 100), { minLength: 0, maxLength: 60 }).map((a) => a.slice(0, a.length - (a.length % 3)));

describe('rotateVectors', () => {
  describe('Float64Array', () => {
    it('equals rotateVector per vector', () => {
      fc.assert(
        fc.property(unitQuatArb(), bufferArb, (q, xs) => {
          const src = Float64Array.from(xs);
          const dst = rotateVectors(q, src);
          expect(dst).toBeInstanceOf(Float64Array);
          expect(dst).not.toBe(src);
          for (let i = 0; i < src.length; i += 3) {
            const v: Vec3 = [src[i] as number, src[i + 1] as number, src[i + 2] as number];
            expectClose(dst.subarray(i, i + 3), rotateVector(q, v), 1e-13, `vector ${i / 3}`);
          }
        }),
        { numRuns: 500 },
      );
    });
    it('accepts dst === src', () => {
      const buf = Float64Array.of(1, 2, 3);
      expect(rotateVectors(IDENTITY, buf, buf)).toBe(buf);
      expect(Array.from(buf)).toEqual([1, 2, 3]);
    });
    it('works in place (dst = src)', () => {
      fc.assert(
        fc.property(unitQuatArb(), bufferArb, (q, xs) => {
          const expected = rotateVectors(q, Float64Array.from(xs));
          const buf = Float64Array.from(xs);
          expect(rotateVectors(q, buf, buf)).toBe(buf);
          expectClose(buf, expected, 0, 'in place');
        }),
        { numRuns: 500 },
      );
    });
  });
  describe('Float32Array', () => {
    it('equals rotateVector per vector to float32 precision, also in place', () => {
      fc.assert(
        fc.property(unitQuatArb(), bufferArb, (q, xs) => {
          const src = Float32Array.from(xs);
          const out = rotateVectors(q, src);
          expect(out).toBeInstanceOf(Float32Array);
          const inPlace = Float32Array.from(src);
          rotateVectors(q, inPlace, inPlace);
          expectClose(inPlace, out, 0, 'in place');
          for (let i = 0; i < src.length; i += 3) {
            const v: Vec3 = [src[i] as number, src[i + 1] as number, src[i + 2] as number];
            const r = rotateVector(q, v);
            expectClose(Array.from(out.subarray(i, i + 3), (x) => x / 100), r.map((x) => Math.fround(x) / 100), 2e-7, `vector ${i / 3}`);
          }
        }),
        { numRuns: 500 },
      );
    });
    it('writes a Float32 source into a Float64 destination', () => {
      const src = Float32Array.of(1, 0, 0, 0, 1, 0);
      const dst = rotateVectors([Math.SQRT1_2, 0, 0, Math.SQRT1_2], src, new Float64Array(6));
      expectClose(dst, [0, 1, 0, -1, 0, 0], 1e-15, '90° about z');
    });
  });
});

describe('rotateVectorsMatrix', () => {
  it('with toMatrix3(q) equals rotateVectors(q)', () => {
    fc.assert(
      fc.property(unitQuatArb(), bufferArb, (q, xs) => {
        const src = Float64Array.from(xs);
        expectClose(rotateVectorsMatrix(toMatrix3(q), src), rotateVectors(q, src), 0, 'matrix batch');
        const buf = Float64Array.from(xs);
        rotateVectorsMatrix(toMatrix3(q), buf, buf);
        expectClose(buf, rotateVectors(q, src), 0, 'in place');
      }),
      { numRuns: 300 },
    );
  });
});

describe('bad input to rotateVectors', () => {
  it('rejects bad buffers', () => {
    throwsWith(() => rotateVectors([1, 0, 0, 0], new Float32Array(4)), RangeError, 'rotateVectors: src length must be a multiple of 3 (packed xyz), got 4');
    throwsWith(() => rotateVectors([1, 0, 0, 0], new Float32Array(3), new Float32Array(6)), RangeError, 'rotateVectors: dst length must equal src length 3, got 6');
    throwsWith(() => rotateVectors([1, 0, 0, 0], bad([1, 2, 3])), TypeError, 'rotateVectors: src must be a Float32Array or Float64Array of packed xyz, got [1,2,3]');
    throwsWith(() => rotateVectors([1, 0, Number.NaN, 0], new Float32Array(3)), RangeError, 'rotateVectors: q must have finite components, got [1,0,NaN,0]');
  });
});
