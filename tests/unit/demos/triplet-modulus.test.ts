// triplet-modulus: Table 1 exactly (product −20 − 5i − 17j, 3034 against 714), the other rule, the
// term-by-term collection in the paper's order, and the four-square identity with the fourth unit.
import fc from 'fast-check';
import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, type TripletModulusParams } from '../../../src/demos/triplet-modulus/index.ts';
import { expand } from '../../../src/demos/triplet-modulus/terms.ts';

/** The words with their no-break spaces (a sign held to its term) read as spaces. */
const spaced = (s: string): string => s.replace(/\u00a0/g, ' ');

const base: TripletModulusParams = { z1: [1, 2, 6], z2: [-4, 3, 7], ij: '1', fourth: false, z1k: 0, z2k: 0 };

describe('triplet-modulus compute', () => {
  it("reproduces Table 1 with the paper's product and the corrected 714", () => {
    const o = compute(base);
    expect(o.product).toEqual([-20, -5, -17]);
    expect(o.mod1).toBe(41);
    expect(o.mod2).toBe(74);
    expect(o.lhs).toBe(3034);
    expect(o.rhs).toBe(400 + 25 + 289);
    expect(o.rhs).toBe(714);
    expect(o.holds).toBe(false);
  });

  it('collects the terms as Table 1 writes them: {−4 − 6 − 42 + 14 + 18} + {3 − 8}i + {7 − 24}j', () => {
    const ex = expand([1, 2, 6], [-4, 3, 7], { kind: 'triplet', ij: 1 });
    expect(ex.collected.map((c) => c.terms.map((t) => t.value))).toEqual([[-4, -6, -42, 14, 18], [3, -8], [7, -24]]);
    expect(ex.collected.map((c) => c.sum)).toEqual([-20, -5, -17]);
  });

  it('fails the other way with ij = ji = −1 (7370)', () => {
    const o = compute({ ...base, ij: '-1' });
    expect(o.product).toEqual([-84, -5, -17]);
    expect(o.rhs).toBe(7370);
    expect(o.holds).toBe(false);
  });

  it('3 × 21 = 63 is not reached by either rule, and (i − j)(i + j) = 0', () => {
    expect(compute({ ...base, z1: [1, 1, 1], z2: [4, 2, 1] }).rhs).toBe(77);
    expect(compute({ ...base, z1: [1, 1, 1], z2: [4, 2, 1], ij: '-1' }).rhs).toBe(65);
    const zero = compute({ ...base, z1: [0, 1, -1], z2: [0, 1, 1] });
    expect(zero.product).toEqual([0, 0, 0]);
    expect(zero.lhs).toBe(4);
  });

  it('with the fourth unit: Table 1 becomes −52 − 5i − 17j − 4k, and 3034 = 3034', () => {
    const o = compute({ ...base, fourth: true });
    expect(o.product).toEqual([-52, -5, -17, -4]);
    expect(o.rhs).toBe(3034);
    expect(o.holds).toBe(true);
  });

  it('with the fourth unit the law holds for every input, and the product is the Hamilton product of three.js', () => {
    const n = fc.integer({ min: -20, max: 20 }).map((x) => x / 2);
    fc.assert(
      fc.property(fc.tuple(n, n, n), fc.tuple(n, n, n), n, n, (z1, z2, z1k, z2k) => {
        const o = compute({ ...base, z1, z2, z1k, z2k, fourth: true });
        expect(o.holds).toBe(true);
        const t = new Quaternion(z1[1], z1[2], z1k, z1[0]).multiply(new Quaternion(z2[1], z2[2], z2k, z2[0]));
        expect(o.product).toEqual([t.w, t.x, t.y, t.z].map((x): unknown => expect.closeTo(x, 9)));
      }),
    );
  });

  it('says what it shows in words', () => {
    expect(spaced(demo.describe(base, compute(base)))).toBe(
      'With ij = ji = +1, (1 + 2i + 6j)(−4 + 3i + 7j) = −20 − 5i − 17j, and |z₁|²|z₂|² = 3034 but |z₁z₂|² = 714: the modulus law fails.',
    );
    const q = { ...base, fourth: true };
    expect(spaced(demo.describe(q, compute(q)))).toBe(
      'With a fourth unit k (ij = k, ji = −k), (1 + 2i + 6j)(−4 + 3i + 7j) = −52 − 5i − 17j − 4k, and |z₁|²|z₂|² = 3034 = |z₁z₂|²: the modulus law holds.',
    );
  });
});

// Issue 16: 3034 and 714 are squared lengths, and every verdict is true for every input.
describe('triplet-modulus: the words and the verdict (issue 16)', () => {
  const readout = (p: TripletModulusParams, label: string): string | undefined => {
    const r = demo.readouts(p, compute(p)).find((x) => x.label === label);
    return r ? ('text' in r ? r.text : r.tex) : undefined;
  };

  it('the summary calls 3034 and 714 squared lengths (it said "the length of the product")', () => {
    expect(demo.summary).not.toMatch(/the length of the product/);
    expect(demo.summary).toBe(
      'Two triplets a + bi + cj multiplied with ij = ji = +1 or −1, worked term by term as in Table 1: the squared length of the product, |z₁z₂|², need not be |z₁|²|z₂|² (714 against 3034 for the paper’s example). A fourth unit k with ij = −ji = k makes them equal for every input: Euler’s four-square identity.',
    );
  });

  it('a tiny (i + j)² fails: 4 × 10⁻¹² against 0 (a tolerance of 10⁻⁹ called it held)', () => {
    const p = { ...base, z1: [0, 0.001, 0.001], z2: [0, 0.001, 0.001] } as TripletModulusParams;
    const o = compute(p);
    expect(o.holds).toBe(false);
    expect(spaced(demo.describe(p, o))).toBe('With ij = ji = +1, (0.001i + 0.001j)(0.001i + 0.001j) = 0, and |z₁|²|z₂|² = 4 × 10⁻¹² but |z₁z₂|² = 0: the modulus law fails.');
  });

  it('a gap below what doubles can show still fails, and says by how much', () => {
    const p = { ...base, z1: [1, 1e-10, 0], z2: [1, 0, 1e-10] } as TripletModulusParams;
    const o = compute(p);
    expect(o.holds).toBe(false);
    expect(o.lhs).toBe(o.rhs); // the doubles cannot tell
    expect(readout(p, 'Gap')).toBe('Both sides round to 1, but |z₁z₂|² − |z₁|²|z₂|² = 2 × 10⁻²⁰: the modulus law fails.');
    expect(demo.describe(p, o)).toBe('With ij = ji = +1, (1)(1) = 1, and |z₁|²|z₂|² and |z₁z₂|² both round to 1 but differ by 2 × 10⁻²⁰: the modulus law fails.');
    expect(readout(p, 'Modulus law')).toBe('|z_1|^2|z_2|^2 = 1 \\cdot 1 \\;\\neq\\; |z_1 z_2|^2');
  });

  it('holds exactly for complex numbers written as decimals, where the doubles disagree in the last bit', () => {
    const p = { ...base, z1: [0.1, 0.2, 0], z2: [0.3, 0.6, 0] } as TripletModulusParams;
    const o = compute(p);
    expect(o.lhs).not.toBe(o.rhs);
    expect(o.holds).toBe(true);
    expect(readout(p, 'Modulus law')).toContain('\\;=\\;');
  });

  it('says why the law holds when it holds, instead of "What goes wrong"', () => {
    const complex = { ...base, z1: [1, 2, 0], z2: [3, 4, 0] } as TripletModulusParams;
    expect(readout(complex, 'What goes wrong')).toBeUndefined();
    expect(readout(complex, 'Why it holds')).toBe('b₁c₂ + c₁b₂ = 0 and b₁c₂ − c₁b₂ = 0: no ij or ji term is left, so the rule for ij never comes into play.');
    // (2 + i + 2j)(2 + 3i + 2j): 8 lands in the real part and −4 is lost, and the squares still agree.
    const lucky = { ...base, z1: [2, 1, 2], z2: [2, 3, 2] } as TripletModulusParams;
    expect(compute(lucky).holds).toBe(true);
    expect(readout(lucky, 'Why it holds')).toBe('+(b₁c₂ + c₁b₂) = 8 lands in the real part, and b₁c₂ − c₁b₂ = −4 has no unit to go to; here the two happen to leave the squared length right.');
    expect(readout(base, 'What goes wrong')).toBe('+(b₁c₂ + c₁b₂) = 32 lands in the real part, and b₁c₂ − c₁b₂ = −4 has no unit to go to.');
  });

  it('agrees with its definition, worked independently, over random inputs and the edges', () => {
    // Halves up to ±10: every square and product is exact in doubles, so there the definition
    // |z₁|²|z₂|² = |z₁z₂|² can be worked in doubles (three.js multiplies with the fourth unit).
    const half = fc.integer({ min: -20, max: 20 }).map((x) => x / 2);
    const edge = fc.constantFrom(0, 1, -1, 0.001, -0.001, 1e-10, 10, -10, 0.1, 0.2, 0.3, 0.6);
    const any = fc.oneof(half, edge, fc.double({ min: -10, max: 10, noNaN: true }));
    fc.assert(
      fc.property(fc.tuple(any, any, any), fc.tuple(any, any, any), any, any, fc.constantFrom('1', '-1'), fc.boolean(), (z1, z2, z1k, z2k, ij, fourth) => {
        const p = { z1, z2, z1k, z2k, ij, fourth } as TripletModulusParams;
        const o = compute(p);
        const a = fourth ? [...z1, z1k] : [...z1];
        const b = fourth ? [...z2, z2k] : [...z2];
        let product: number[];
        if (fourth) {
          const t = new Quaternion(a[1], a[2], a[3], a[0]).multiply(new Quaternion(b[1], b[2], b[3], b[0]));
          product = [t.w, t.x, t.y, t.z];
        } else {
          const s = ij === '1' ? 1 : -1;
          product = [a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]! + s * (a[1]! * b[2]! + a[2]! * b[1]!), a[0]! * b[1]! + a[1]! * b[0]!, a[0]! * b[2]! + a[2]! * b[0]!];
        }
        const sq = (v: number[]): number => v.reduce((t, x) => t + x * x, 0);
        const lhs = sq(a) * sq(b);
        const rhs = sq(product);
        const exactInDoubles = [...a, ...b].every((x) => Number.isInteger(x * 2));
        if (exactInDoubles) expect(o.holds).toBe(lhs === rhs);
        if (fourth) expect(o.holds).toBe(true);
        // Elsewhere doubles only bound it (where their squares do not underflow).
        const representable = Math.max(lhs, rhs) > 1e-280;
        if (representable && Math.abs(lhs - rhs) > 1e-9 * Math.max(lhs, rhs)) expect(o.holds).toBe(false);
        if (representable && o.holds) expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-12 * Math.max(lhs, rhs));
        // The words: "holds" exactly when it holds, and two different numbers never read alike.
        const words = demo.describe(p, o);
        expect(words.endsWith(o.holds ? 'the modulus law holds.' : 'the modulus law fails.')).toBe(true);
        const m = /\|z₁\|²\|z₂\|² = (.+) but \|z₁z₂\|² = (.+): the modulus law fails\.$/.exec(words);
        if (m) expect(m[1]).not.toBe(m[2]);
        if (!o.holds && !m) expect(words).toMatch(/both round to .+ but differ by /);
      }),
      { numRuns: 800 },
    );
  });
});
