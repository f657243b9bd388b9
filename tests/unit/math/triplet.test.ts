// Responsibility: tests of triplet.ts, Hamilton's failed triplets (paper §2, Table 1, ERRATA item 2), and bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { tripletAbs, tripletModulus, tripletModulusSquared, tripletMultiply } from '../../../src/math/index.ts';
import type { Triplet, TripletIJ } from '../../../src/math/index.ts';
import { bad, expectClose, real, throwsWith } from './helpers.ts';

const z1: Triplet = [1, 2, 6];
const z2: Triplet = [-4, 3, 7];

/** Independent expansion: distribute over the basis {1, i, j} with a multiplication table. */
function distribute(a: Triplet, b: Triplet, s: TripletIJ): number[] {
  const table: number[][][] = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    [[0, 1, 0], [-1, 0, 0], [s, 0, 0]],
    [[0, 0, 1], [s, 0, 0], [-1, 0, 0]],
  ];
  const r = [0, 0, 0];
  for (let m = 0; m < 3; m++) {
    for (let n = 0; n < 3; n++) {
      const e = (table[m] as number[][])[n] as number[];
      for (let c = 0; c < 3; c++) r[c] = (r[c] as number) + (a[m] as number) * (b[n] as number) * (e[c] as number);
    }
  }
  return r;
}

describe('tripletMultiply', () => {
  describe('Table 1, ij = ji = +1', () => {
    it('(1 + 2i + 6j)(−4 + 3i + 7j) = −20 − 5i − 17j', () => {
      expect(tripletMultiply(z1, z2, 1)).toEqual([-20, -5, -17]);
    });
    it('the scalar part is −4 − 6 − 42 + 14 + 18 = −20 (as printed)', () => {
      expect(-4 - 6 - 42 + 14 + 18).toBe(tripletMultiply(z1, z2, 1)[0]);
    });
    it('|z1|²|z2|² = 41 · 74 = 3034', () => {
      expect(tripletModulusSquared(z1)).toBe(41);
      expect(tripletModulusSquared(z2)).toBe(74);
      expect(tripletModulusSquared(z1) * tripletModulusSquared(z2)).toBe(3034);
    });
    it('|z1 z2|² = 400 + 25 + 289 = 714, not the printed 514 (ERRATA item 2)', () => {
      expect(tripletModulusSquared(tripletMultiply(z1, z2, 1))).toBe(714);
      expect(tripletModulus(tripletMultiply(z1, z2, 1))).toBe(714);
      expect(tripletModulusSquared(tripletMultiply(z1, z2, 1))).not.toBe(514);
    });
    it('violates the law of modulus: 3034 ≠ 714', () => {
      expect(tripletModulusSquared(z1) * tripletModulusSquared(z2)).not.toBe(tripletModulusSquared(tripletMultiply(z1, z2, 1)));
    });
  });
  describe('ij = ji = −1', () => {
    it('(1 + 2i + 6j)(−4 + 3i + 7j) = −84 − 5i − 17j, and the modulus law fails too (7370 ≠ 3034)', () => {
      const p = tripletMultiply(z1, z2, -1);
      expect(p).toEqual([-4 - 6 - 42 - (14 + 18), -5, -17]);
      expect(p).toEqual([-84, -5, -17]);
      expect(tripletModulusSquared(p)).toBe(7370);
      expect(tripletModulusSquared(p)).not.toBe(3034);
    });
  });
  it('matches term-by-term distribution over {1, i, j} for both choices of ij', () => {
    const t = fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10));
    fc.assert(
      fc.property(t, t, fc.constantFrom<TripletIJ>(1, -1), (a, b, s) => {
        expectClose(tripletMultiply(a, b, s), distribute(a, b, s), 1e-13, `product with ij = ${s}`);
      }),
      { numRuns: 1000 },
    );
  });
  it('is commutative (ij = ji), unlike quaternions', () => {
    const t = fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10));
    fc.assert(
      fc.property(t, t, fc.constantFrom<TripletIJ>(1, -1), (a, b, s) => {
        expectClose(tripletMultiply(a, b, s), tripletMultiply(b, a, s), 1e-15, 'ab vs ba');
      }),
      { numRuns: 500 },
    );
  });
  it('restricted to complex numbers (z2 = 0) is complex multiplication and keeps the modulus law', () => {
    expect(tripletMultiply([1, 2, 0], [3, 4, 0], 1)).toEqual([-5, 10, 0]);
    expect(tripletModulusSquared([-5, 10, 0])).toBe(tripletModulusSquared([1, 2, 0]) * tripletModulusSquared([3, 4, 0]));
  });
});

describe('tripletModulus, tripletModulusSquared, tripletAbs', () => {
  it('tripletModulus and tripletModulusSquared are the SQUARED modulus, tripletAbs the unsquared', () => {
    expect(tripletModulus([1, 2, 2])).toBe(9);
    expect(tripletModulusSquared([1, 2, 2])).toBe(9);
    expect(tripletAbs([1, 2, 2])).toBe(3);
  });
});

describe('bad input to tripletMultiply', () => {
  it('rejects ij other than ±1', () => {
    throwsWith(() => tripletMultiply([1, 0, 0], [1, 0, 0], bad(2)), RangeError, 'tripletMultiply: ij must be 1 or -1 (the value of ij = ji), got 2');
    throwsWith(() => tripletMultiply([1, 0, 0], [1, 0, 0], bad('1')), TypeError, 'got "1"');
    throwsWith(() => tripletMultiply([1, Number.NaN, 0], [1, 0, 0], 1), RangeError, 'tripletMultiply: a must have finite components, got [1,NaN,0]');
  });
});
