// conjugate-norm-inverse: eq. 7–8 by hand, q q⁻¹ = 1, N(pq) = N(p)N(q), the unit case, and the zero
// quaternion: a clear "no inverse", never NaN.
import fc from 'fast-check';
import { Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, viewScale } from '../../../src/demos/conjugate-norm-inverse/index.ts';
import { coerce, isValid, serialize } from '../../../src/params/schema.ts';

type Q4 = [number, number, number, number];

const part = fc.integer({ min: -30, max: 30 }).map((x) => x / 10);
const quat = fc.tuple(part, part, part, part);

describe('conjugate-norm-inverse compute', () => {
  it('the default q = 1 + i + j + k: q* = 1 − i − j − k, N = 2, q⁻¹ = (1 − i − j − k)/4', () => {
    const o = compute({ q: [1, 1, 1, 1], p: [2, 1, 0, 2] });
    expect(o.conjugate).toEqual([1, -1, -1, -1]);
    expect(o.normSquared).toBe(4);
    expect(o.norm).toBe(2);
    expect(o.inverse).toEqual([0.25, -0.25, -0.25, -0.25]);
    expect(o.product).toEqual([1, 0, 0, 0]);
    expect(o.conjugateTimesQ).toEqual([4, 0, 0, 0]);
    expect(o.normP).toBe(3);
    expect(o.normPQ).toBeCloseTo(6, 12);
    expect(o.isUnit).toBe(false);
  });

  it('for every non-zero q: q q⁻¹ = q⁻¹ q = 1, and N(pq) = N(p)N(q)', () => {
    fc.assert(
      fc.property(quat, quat, (q, p) => {
        const o = compute({ q, p });
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(o.normSquared).toBeCloseTo(n2, 12);
        expect(o.normPQ).toBeCloseTo(Math.sqrt(p[0] ** 2 + p[1] ** 2 + p[2] ** 2 + p[3] ** 2) * Math.sqrt(n2), 9);
        if (n2 === 0) return;
        expect(o.product).toEqual([1, 0, 0, 0].map((x): unknown => expect.closeTo(x, 9)));
        expect(o.productLeft).toEqual([1, 0, 0, 0].map((x): unknown => expect.closeTo(x, 9)));
      }),
    );
  });

  it('a unit quaternion is marked, and its inverse is its conjugate', () => {
    const o = compute({ q: [0.5, 0.5, 0.5, 0.5], p: [2, 1, 0, 2] });
    expect(o.isUnit).toBe(true);
    expect(o.inverse).toEqual(o.conjugate.map((x): unknown => expect.closeTo(x, 12)));
    expect(demo.describe({ q: [0.5, 0.5, 0.5, 0.5], p: [2, 1, 0, 2] }, o)).toContain('a unit quaternion');
  });

  it('the zero quaternion has no inverse, and nothing it shows is NaN', () => {
    const params = { q: [0, 0, 0, 0] as [number, number, number, number], p: [2, 1, 0, 2] as [number, number, number, number] };
    const o = compute(params);
    expect(o.zero).toBe(true);
    expect(o.inverse).toBeNull();
    expect(o.product).toBeNull();
    const shown = JSON.stringify([demo.readouts(params, o), demo.describe(params, o), o]);
    expect(shown).not.toMatch(/NaN|Infinity/);
    expect(demo.describe(params, o)).toBe('q = 0 has conjugate 0 and norm 0, and no inverse: nothing times 0 gives 1.');
    expect(demo.readouts(params, o).find((r) => r.label === 'Inverse')).toMatchObject({ text: expect.stringContaining('no inverse') as unknown });
    expect(viewScale(0)).toBe(1.25);
  });

  it('a q so close to 0 that its inverse overflows says so instead of throwing', () => {
    const params = { q: [1e-320, 0, 0, 0] as [number, number, number, number], p: [2, 1, 0, 2] as [number, number, number, number] };
    const o = compute(params);
    expect(o.zero).toBe(false);
    expect(o.overflow).toBe(true);
    expect(o.inverse).toBeNull();
    expect(JSON.stringify([demo.readouts(params, o), demo.describe(params, o)])).not.toMatch(/NaN|Infinity/);
  });
});

// Issue 16: "Unit?" must be true for every q. The verdict (unitVerdict): N(q) = 1 exactly, or q is what
// a unit quaternion becomes rounded to the decimals q is given with (at least 3), or not unit.
describe('conjugate-norm-inverse: the unit verdict (issue 16)', () => {
  const P: Q4 = [2, 1, 0, 2];
  const unitText = (q: Q4): string => {
    const o = compute({ q, p: P });
    const r = demo.readouts({ q, p: P }, o).find((x) => x.label === 'Unit?');
    return r && 'text' in r ? r.text : '';
  };

  it('the preset cos 30° + k sin 30° is unit (it said "No: N(q) = 1"), and stores √3/2', () => {
    const preset = demo.presets!.find((x) => x.label === 'A unit quaternion: cos 30° + k sin 30°')!;
    const q = preset.params.q as Q4;
    expect(unitText(q)).not.toMatch(/^No/);
    expect(q).toEqual([Math.sqrt(3) / 2, 0, 0, 0.5]);
    expect(isValid(demo.params[0], q)).toBe(true);
    expect(unitText(q)).toBe(
      'Yes, to 16 decimals: N(q) = 1 − 4 × 10⁻¹⁷, and a unit quaternion rounded to 16 decimals gives this q. Its inverse q*/N²(q) is its conjugate q* to within 7 × 10⁻¹⁷ in each part.',
    );
    // A copied link keeps 6 decimals: still unit, to those 6.
    const back = coerce(demo.params[0], serialize(demo.params[0], q), 'clamp');
    expect(back.ok && back.value).toEqual([0.866025, 0, 0, 0.5]);
    expect(unitText([0.866025, 0, 0, 0.5])).toBe(
      'Yes, to 6 decimals: N(q) = 1 − 3.5 × 10⁻⁷, and a unit quaternion rounded to 6 decimals gives this q. Its inverse q*/N²(q) is its conjugate q* to within 6.1 × 10⁻⁷ in each part.',
    );
  });

  it('exactly unit, unit to the digits typed, or not, with N(q) never written as a rounded 1 or 0', () => {
    expect(unitText([0.5, 0.5, 0.5, 0.5])).toBe('Yes: N(q) = 1, so q is a unit quaternion and its inverse is simply its conjugate, q⁻¹ = q*.');
    expect(unitText([0.6, 0.8, 0, 0])).toMatch(/^Yes: N\(q\) = 1,/);
    expect(unitText([0.866, 0, 0, 0.5])).toMatch(/^Yes, to 3 decimals: N\(q\) = 1 − 2\.2 × 10⁻⁵,/);
    // One decimal is judged at 3: 0.9 + 0.5k (N = 1.03) is not unit, nor 1 + 0.3k.
    expect(unitText([0.9, 0, 0, 0.5])).toBe('No: N(q) = 1.03. Dividing by the norm gives the unit quaternion q/N(q) = 0.874 + 0.486k.');
    expect(unitText([1, 0, 0, 0.3])).toMatch(/^No: N\(q\) = 1\.044\./);
    expect(unitText([1.0000001, 0, 0, 0])).toBe('No: N(q) = 1 + 1 × 10⁻⁷. Dividing by the norm gives the unit quaternion q/N(q) = 1.');
    expect(unitText([1e-7, 0, 0, 0])).toBe('No: N(q) = 1 × 10⁻⁷. Dividing by the norm gives the unit quaternion q/N(q) = 1.');
    expect(unitText([1e-320, 0, 0, 0])).toBe('No: N(q) = 1 × 10⁻³²⁰. Dividing by the norm gives the unit quaternion q/N(q) = 1.');
    expect(unitText([0, 0, 0, 0])).toBe('No: the zero quaternion has norm 0.');
    expect(unitText([3, 3, 3, 3])).toBe('No: N(q) = 6. Dividing by the norm gives the unit quaternion q/N(q) = 0.5 + 0.5i + 0.5j + 0.5k.');
    expect(unitText([1e300, 0, 0, 1e300])).toMatch(/^No: N\(q\) = 1\.4 × 10³⁰⁰\./);
  });

  const digitsArb = fc.integer({ min: 3, max: 12 });
  const unitArb = fc
    .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
    .filter((v) => Math.hypot(...v) > 0.1)
    .map((v) => new Vector4(...v).normalize());
  const round = (x: number, d: number): number => Number(x.toFixed(d));
  /** The decimals of the shortest decimal that reads back as x: 0.866025 → 6, 1e-11 → 11, 2 → 0. */
  const decimalsOf = (x: number): number => {
    const [m, e] = String(x).split('e');
    return Math.max(0, (m!.split('.')[1] ?? '').length - Number(e ?? 0));
  };

  it("a unit quaternion rounded to 3 decimals or more is unit to its decimals", () => {
    fc.assert(
      fc.property(unitArb, digitsArb, (u, d) => {
        const q: Q4 = [round(u.x, d), round(u.y, d), round(u.z, d), round(u.w, d)];
        if (q.every((x) => x === 0)) return;
        const o = compute({ q, p: P });
        expect(o.isUnit, JSON.stringify(q)).toBe(true);
        if (!o.unitExact) expect(o.unitDigits).toBe(Math.max(3, ...q.map(decimalsOf)));
        expect(unitText(q)).toMatch(/^Yes/);
      }),
      { numRuns: 500 },
    );
  });

  it('agrees with its definition, worked with three.js, over random q and the edges', () => {
    const edge = fc.constantFrom(0, 1, -1, 0.5, 0.866025, 0.8660254037844386, 0.707107, 1e-7, 1e-320, 3, -3, 0.1, 0.3);
    const part = fc.oneof(edge, fc.double({ min: -3, max: 3, noNaN: true }), fc.integer({ min: -3000, max: 3000 }).map((x) => x / 1000));
    fc.assert(
      fc.property(fc.tuple(part, part, part, part), (q) => {
        const o = compute({ q, p: P });
        const text = unitText(q);
        const v = new Vector4(...q);
        const zero = q.every((x) => x === 0);
        if (zero) {
          expect(text).toBe('No: the zero quaternion has norm 0.');
          return;
        }
        // The definition, in doubles: the box of half-width ½·10⁻ᵈ around q meets the unit sphere.
        const decimals = Math.max(...q.map(decimalsOf));
        const d = Math.max(3, decimals);
        const h = 0.5 * 10 ** -d;
        const near = Math.hypot(...q.map((x) => Math.max(0, Math.abs(x) - h)));
        const far = Math.hypot(...q.map((x) => Math.abs(x) + h));
        const clear = Math.abs(near - 1) > 1e-12 && Math.abs(far - 1) > 1e-12;
        if (clear && decimals <= 12) expect(o.isUnit, JSON.stringify(q)).toBe(near <= 1 && 1 <= far);
        if (o.unitExact) {
          expect(Math.abs(v.length() - 1)).toBeLessThan(1e-15);
          expect(text).toMatch(/^Yes: N\(q\) = 1,/);
        } else if (o.isUnit) {
          // The side of 1 (as three.js sees it, where doubles can tell).
          const side = Math.abs(v.length() - 1) > 1e-15 ? (v.length() > 1 ? '\\+' : '−') : '[+−]';
          expect(text).toMatch(new RegExp(`^Yes, to ${o.unitDigits} decimals: N\\(q\\) = 1 ${side} `));
          // q⁻¹ is q* to within the bound stated, and the bound is no more than 1.1 times the truth.
          const off = Math.max(...o.inverse!.map((x, i) => Math.abs(x - o.conjugate[i]!)));
          const stated = 10 ** o.log10InverseOff;
          if (stated > 1e-13) {
            expect(off).toBeLessThanOrEqual(stated * 1.06);
            expect(off).toBeGreaterThanOrEqual(stated * 0.94);
          }
        } else {
          expect(text.startsWith('No: N(q) = ')).toBe(true);
          // The norm shown is never "1" or "0" for a norm that is neither.
          expect(text).not.toMatch(/^No: N\(q\) = [01]\. /);
          if (Math.abs(v.length() - 1) > 1e-12 && v.length() > 1e-300) {
            const shown = text.slice('No: N(q) = '.length, text.indexOf('. Dividing'));
            const m = /^1 ([+−]) (\d+(?:\.\d+)?) × 10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(shown);
            if (m) {
              const exp = Number([...m[3]!].map((c) => ('⁻⁰¹²³⁴⁵⁶⁷⁸⁹'.indexOf(c) === 0 ? '-' : '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'.indexOf(c) - 1)).join(''));
              const offset = (m[1] === '+' ? 1 : -1) * Number(m[2]) * 10 ** exp;
              expect(Math.abs(offset - (v.length() - 1))).toBeLessThan(Math.abs(v.length() - 1) * 0.06 + 1e-15);
            }
          }
        }
      }),
      { numRuns: 3000 },
    );
  });
});
