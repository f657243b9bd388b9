// hamilton-product: PQ and QP against three.js's quaternion product, their split into scalar and
// vector parts (eq. 6), and PQ − QP = 2 p⃗×q⃗.
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, viewScale } from '../../../src/demos/hamilton-product/index.ts';

/** The words with their no-break spaces (a sign held to its term) read as spaces. */
const spaced = (s: string): string => s.replace(/\u00a0/g, ' ');

type Q4 = [number, number, number, number];
const threeProduct = (a: Q4, b: Q4): number[] => {
  const r = new Quaternion(a[1], a[2], a[3], a[0]).multiply(new Quaternion(b[1], b[2], b[3], b[0]));
  return [r.w, r.x, r.y, r.z];
};
const part = fc.integer({ min: -30, max: 30 }).map((x) => x / 10);
const quat = fc.tuple(part, part, part, part);

describe('hamilton-product compute', () => {
  it('the default: PQ = 1 + 4i − 3j + 4k, QP = 1 + 6i + j − 2k', () => {
    const o = compute({ p: [1, 2, -1, 0], q: [2, 1, 1, 1] });
    expect(o.dot).toBe(1);
    expect(o.pxq).toEqual([-1, -2, 3]);
    expect(o.pq).toEqual([1, 4, -3, 4]);
    expect(o.qp).toEqual([1, 6, 1, -2]);
    expect(o.difference).toEqual([0, -2, -4, 6]);
    expect(o.commute).toBe(false);
  });

  it('i times j gives k and j times i gives −k', () => {
    const o = compute({ p: [0, 1, 0, 0], q: [0, 0, 1, 0] });
    expect(o.pq).toEqual([0, 0, 0, 1]);
    expect(o.qp).toEqual([0, 0, 0, -1]);
  });

  it('for any P and Q: both products are three.js’s, split as eq. 6, and differ by 2 p⃗×q⃗', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => {
        const o = compute({ p, q });
        const pv = new Vector3(p[1], p[2], p[3]);
        const qv = new Vector3(q[1], q[2], q[3]);
        const cross = pv.clone().cross(qv);
        expect(o.pq).toEqual(threeProduct(p, q).map((x): unknown => expect.closeTo(x, 9)));
        expect(o.qp).toEqual(threeProduct(q, p).map((x): unknown => expect.closeTo(x, 9)));
        expect(o.pq[0]).toBeCloseTo(p[0] * q[0] - pv.dot(qv), 9);
        const vec = qv.clone().multiplyScalar(p[0]).add(pv.clone().multiplyScalar(q[0])).add(cross);
        expect([o.pq[1], o.pq[2], o.pq[3]]).toEqual([vec.x, vec.y, vec.z].map((x): unknown => expect.closeTo(x, 9)));
        expect(o.difference).toEqual([0, 2 * cross.x, 2 * cross.y, 2 * cross.z].map((x): unknown => expect.closeTo(x, 9)));
      }),
    );
  });

  it('commutes exactly when the vector parts are parallel', () => {
    expect(compute({ p: [1, 1, 1, 0], q: [-0.5, 2, 2, 0] }).commute).toBe(true);
    expect(compute({ p: [2, 0, 0, 0], q: [2, 1, 1, 1] }).commute).toBe(true);
    const conj = compute({ p: [1, -1, -1, 0], q: [1, 1, 1, 0] });
    expect(conj.pq).toEqual([3, 0, 0, 0]);
  });

  it('draws the longest arrow 1.4 long, and says the result in words', () => {
    const o = compute({ p: [1, 2, -1, 0], q: [2, 1, 1, 1] });
    expect(viewScale(o)).toBeCloseTo(1.4 / Math.sqrt(14), 12);
    expect(spaced(demo.describe({ p: [1, 2, -1, 0], q: [2, 1, 1, 1] }, o))).toBe(
      'PQ = 1 + 4i − 3j + 4k and QP = 1 + 6i + j − 2k for P = 1 + 2i − j, Q = 2 + i + j + k: PQ − QP = 2 p⃗×q⃗ = (−2, −4, 6).',
    );
  });
});

// Issue 16: "Commute?" is decided exactly (PQ = QP ⇔ p⃗ × q⃗ = 0), for every P and Q.
describe('hamilton-product: the commute verdict (issue 16)', () => {
  const commuteText = (p: Q4, q: Q4): string => {
    const r = demo.readouts({ p, q }, compute({ p, q })).find((x) => x.label === 'Commute?');
    return r && 'text' in r ? r.text : '';
  };

  it('tiny perpendicular vector parts do not commute (a tolerance of 10⁻¹² said they were parallel)', () => {
    const p: Q4 = [1, 1e-7, 0, 0];
    const q: Q4 = [1, 0, 1e-7, 0];
    expect(commuteText(p, q)).toBe('No: p⃗ × q⃗ = (0, 0, 1 × 10⁻¹⁴) ≠ 0, so PQ and QP differ in their vector parts.');
    expect(demo.describe({ p, q }, compute({ p, q }))).toBe('PQ = 1 and QP = 1 for P = 1, Q = 1: PQ − QP = 2 p⃗×q⃗ = (0, 0, 2 × 10⁻¹⁴).');
  });

  it('parallel vector parts written as decimals commute, though the doubles leave 1.4 × 10⁻¹⁷ in p⃗ × q⃗', () => {
    const p: Q4 = [0, 0.1, 0.3, 0];
    const q: Q4 = [0, 0.3, 0.9, 0];
    expect(0.1 * 0.9 - 0.3 * 0.3).not.toBe(0);
    expect(compute({ p, q }).commute).toBe(true);
    expect(commuteText(p, q)).toBe('Yes: p⃗ × q⃗ = 0 (p⃗ and q⃗ are parallel, or one is zero), so PQ = QP.');
    expect(commuteText([1, 2, -1, 0], [2, 1, 1, 1])).toBe('No: p⃗ × q⃗ ≠ 0, so PQ and QP differ in their vector parts.');
  });

  it('agrees with its definition, PQ = QP worked by three.js, over random P, Q and the edges', () => {
    const edge = fc.constantFrom(0, 1, -1, 0.1, 0.3, 0.9, 1e-7, -1e-7, 3, -3, 1e-300);
    const any = fc.oneof(part, edge, fc.double({ min: -3, max: 3, noNaN: true }));
    // Parallel pairs by construction: q⃗ = k p⃗ (k a tenth), p⃗ = 0, and random pairs.
    const pair = fc.oneof(
      fc.tuple(fc.tuple(any, any, any, any), fc.tuple(any, any, any, any)),
      fc.tuple(fc.tuple(any, part, part, part), any, fc.integer({ min: -30, max: 30 })).map(([p, q0, k]) => [p, [q0, (p[1] * k) / 10, (p[2] * k) / 10, (p[3] * k) / 10]] as const),
    );
    fc.assert(
      fc.property(pair, ([p, q]) => {
        const P = p;
        const Q = q as Q4;
        const o = compute({ p: P, q: Q });
        const pq = threeProduct(P, Q);
        const qp = threeProduct(Q, P);
        const gap = Math.max(...pq.map((x, i) => Math.abs(x - qp[i]!)));
        const size = Math.hypot(P[1], P[2], P[3]) * Math.hypot(Q[1], Q[2], Q[3]);
        // Where doubles are exact (tenths times tenths, well inside 2⁵³), the definition decides alone.
        const tenths = [...P, ...Q].every((x) => x === Math.round(x * 10) / 10);
        if (tenths) expect(o.commute).toBe(new Vector3(Math.round(P[1] * 10), Math.round(P[2] * 10), Math.round(P[3] * 10)).cross(new Vector3(Math.round(Q[1] * 10), Math.round(Q[2] * 10), Math.round(Q[3] * 10))).lengthSq() === 0);
        if (gap > 1e-12 * size) expect(o.commute).toBe(false);
        if (o.commute) expect(gap).toBeLessThanOrEqual(1e-14 * Math.max(1, size));
        const text = commuteText(P, Q);
        expect(text.startsWith(o.commute ? 'Yes' : 'No')).toBe(true);
        expect(text).not.toContain('(0, 0, 0)');
        if (!o.commute) expect(demo.describe({ p: P, q: Q }, o)).not.toMatch(/= \(0, 0, 0\)\.$/);
      }),
      { numRuns: 1500 },
    );
  });
});
