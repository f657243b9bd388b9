// The seeded generator: the same numbers for the same seed and salt, others for another, within the ranges asked.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hashString, normaliseSeed, rng } from '../../../src/questions/seed.ts';

describe('rng', () => {
  it('repeats itself for a seed and a salt, and differs for another of either', () => {
    const draw = (seed: number, salt: string): number[] => {
      const r = rng(seed, salt);
      return Array.from({ length: 8 }, () => r.next());
    };
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 ** 32 - 1 }), fc.string({ maxLength: 12 }), (seed, salt) => {
        expect(draw(seed, salt)).toEqual(draw(seed, salt));
        expect(draw(seed, salt)).not.toEqual(draw((seed + 1) >>> 0, salt));
        expect(draw(seed, salt)).not.toEqual(draw(seed, `${salt}x`));
      }),
    );
  });
  it('keeps to its ranges, and every value of a small range turns up', () => {
    const r = rng(42, 'range');
    const seen = new Set<number>();
    for (let i = 0; i < 2000; i++) {
      const x = r.next();
      expect(x).toBeGreaterThanOrEqual(0);
      expect(x).toBeLessThan(1);
      const n = r.int(-3, 3);
      expect(Number.isInteger(n) && n >= -3 && n <= 3).toBe(true);
      seen.add(n);
      expect([-1, 1]).toContain(r.sign());
    }
    expect(seen.size).toBe(7);
  });
  it('shuffles into a permutation and picks from the items', () => {
    const r = rng(7);
    const items = ['a', 'b', 'c', 'd', 'e'];
    const shuffled = r.shuffle(items);
    expect([...shuffled].sort()).toEqual(items);
    expect(items).toContain(r.pick(items));
    expect(() => r.pick([])).toThrow(RangeError);
  });
  it('reads any seed as an unsigned 32-bit integer, and hashes as FNV-1a', () => {
    expect(normaliseSeed(-1)).toBe(2 ** 32 - 1);
    expect(normaliseSeed(3.9)).toBe(3);
    expect(normaliseSeed(Number.NaN)).toBe(0);
    expect(normaliseSeed(Infinity)).toBe(0);
    expect(hashString('')).toBe(0x811c9dc5);
    expect(hashString('a')).toBe(0xe40c292c);
  });
});
