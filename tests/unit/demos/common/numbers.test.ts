// src/demos/common/numbers.ts: exact decimals of what the reader typed, and numbers written so that a
// non-zero one never reads as 0 (the verdicts of composition, conjugate-norm-inverse, hamilton-product and
// triplet-modulus rest on them).
import { describe, expect, it } from 'vitest';
import { decimal, log10Big, numSci, overCommonScale, sci, sciFromLog10, texSci, twoNums } from '../../../../src/demos/common/numbers.ts';

describe('numbers.ts', () => {
  it('reads a double as its exact decimal, and writes tiny numbers without rounding them to 0', () => {
    expect(decimal(0.1)).toEqual({ n: 1n, scale: 1 });
    expect(decimal(-1.5e-7)).toEqual({ n: -15n, scale: 8 });
    expect(decimal(1e21)).toEqual({ n: 10n ** 21n, scale: 0 });
    expect(decimal(5e-324)).toEqual({ n: 5n, scale: 324 });
    expect(overCommonScale([0.5, 2, -0.25])).toEqual({ ns: [50n, 200n, -25n], scale: 2 });
    expect(sci(3.4977e-7)).toBe('3.5 × 10⁻⁷');
    expect(sci(-1e-20)).toBe('−1 × 10⁻²⁰');
    expect(texSci(3.4977e-7)).toBe('3.5 \\times 10^{-7}');
    expect(sciFromLog10(-600.2)).toBe('6.3 × 10⁻⁶⁰¹');
    expect(numSci(0.0004)).toBe('4 × 10⁻⁴');
    expect(numSci(2.5)).toBe('2.5');
    expect(twoNums(3034, 3034.0001)).toEqual({ a: '3034', b: '3034.0001', same: false });
    expect(twoNums(714, 714)).toEqual({ a: '714', b: '714', same: true });
    expect(log10Big(10n ** 400n * 3n)).toBeCloseTo(400 + Math.log10(3), 12);
  });
});
