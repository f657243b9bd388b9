// double-cover's compute(): q and −q give the same matrix; from 0° to 720° the object turns twice and
// q once; at 360° the object is back with q = −1, at 720° with q = 1. Checked against three.js.
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, type DoubleCoverParams } from '../../../src/demos/double-cover/index.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as DoubleCoverParams;
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const axis = fc.tuple(real(-1, 1), real(-1, 1), real(-1, 1)).filter((v) => Math.hypot(...v) > 1e-2);

describe('double-cover', () => {
  it('at 360° the object is back but q = −1; at 720° q = 1 again; at 180° about k, q = k', () => {
    const one = compute({ ...base, angle: 360 });
    expect(one.back).toBe(true);
    [-1, 0, 0, 0].forEach((x, i) => expect(one.used[i]).toBeCloseTo(x, 12));
    expect(demo.describe({ ...base, angle: 360 }, one)).toBe('Turned 360° about k (1 turn): the object is back where it started, but q = −1.');
    const two = compute({ ...base, angle: 720 });
    expect(two.back).toBe(true);
    [1, 0, 0, 0].forEach((x, i) => expect(two.used[i]).toBeCloseTo(x, 12));
    expect(demo.describe({ ...base, angle: 720 }, two)).toBe('Turned 720° about k (2 turns): the object is back where it started, and q = 1.');
    const half = compute({ ...base, angle: 180 });
    expect(half.back).toBe(false);
    [0, 0, 0, 1].forEach((x, i) => expect(half.used[i]).toBeCloseTo(x, 12));
  });

  it('−q gives the same matrix as q, equal to three.js’s rotation matrix, for any axis and angle', () => {
    fc.assert(
      fc.property(axis, real(0, 720), fc.boolean(), (ax, angle, neg) => {
        const o = compute({ axis: ax, angle, negate: neg });
        expect(o.signDifference).toBeLessThan(1e-12);
        const m = new Matrix4().makeRotationAxis(new Vector3(...ax).normalize(), (angle * Math.PI) / 180);
        const e = m.elements; // column-major
        const rowMajor = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
        o.matrix.forEach((x, i) => expect(x).toBeCloseTo(rowMajor[i]!, 9));
        // The object's pointer is turned by the same rotation.
        const w = new Vector3(...o.start).applyMatrix4(m).toArray();
        o.w.forEach((x, i) => expect(x).toBeCloseTo(w[i]!, 9));
      }),
      { numRuns: 150 },
    );
  });

  it('the pointer starts perpendicular to the axis and q goes round half as fast as the object', () => {
    fc.assert(
      fc.property(axis, real(0, 720), (ax, angle) => {
        const o = compute({ axis: ax, angle, negate: false });
        const u = new Vector3(...ax).normalize();
        expect(Math.abs(new Vector3(...o.start).dot(u))).toBeLessThan(1e-12);
        expect(o.qTurns * 2).toBeCloseTo(o.turns, 12);
        const q = new Quaternion().setFromAxisAngle(u, (angle * Math.PI) / 180);
        [q.w, q.x, q.y, q.z].forEach((x, i) => expect(o.q[i]).toBeCloseTo(x, 12));
      }),
      { numRuns: 100 },
    );
  });

  it('says which sign it uses when −q is chosen', () => {
    const p = { ...base, angle: 360, negate: true };
    expect(demo.describe(p, compute(p))).toBe('Turned 360° about k (1 turn): the object is back where it started, and −q = 1. q = −1 gives the same turn.');
  });
});

// Issue 16: "Object back?" and the description, true for every θ: back exactly when θ is a whole
// number of turns, and no number written as the whole number (360°, 1 turn, q = −1) it is not.
describe('double-cover: the verdicts (issue 16)', () => {
  const backText = (p: DoubleCoverParams): string => {
    const r = demo.readouts(p, compute(p)).find((x) => x.label === 'Object back?');
    return r && 'text' in r ? r.text : '';
  };

  it('a hair short of 360° is not back (a tolerance of 10⁻⁹ on R said it was)', () => {
    const p = { ...base, angle: 359.9999999999 };
    expect(backText(p)).toBe('No: θ is not a whole number of turns (360° each), so R is not the identity.');
    expect(demo.describe(p, compute(p))).toBe('Turned 359.9999999999° about k (1 − 2.8 × 10⁻¹³ turns): q = −1 + 8.7 × 10⁻¹³ k.');
    expect(backText({ ...base, angle: 360 })).toBe('Yes: R is the identity, every point is where it started.');
  });

  it('359.96° is not written "360°, 1 turn, q = −1"', () => {
    const p = { ...base, angle: 359.96 };
    expect(demo.describe(p, compute(p))).toBe('Turned 359.96° about k (0.9999 turns): q = −0.9999999 + 0.0003k.');
    const tiny = { ...base, angle: 1e-300 };
    expect(demo.describe(tiny, compute(tiny))).toBe('Turned (1 × 10⁻³⁰⁰)° about k (2.8 × 10⁻³⁰³ turns): q = 1 + 8.7 × 10⁻³⁰³ k.');
  });

  it('agrees with its definition, R against three.js, over random θ, axes and the edges', () => {
    const edgeAngle = fc.constantFrom(0, 180, 360, 359, 359.96, 359.9999999999, 360 - 1e-13, 540, 720, 719.99, 1e-300, 0.0001, 1);
    const edgeAxis = fc.constantFrom<[number, number, number]>([0, 0, 1], [1, 1, 1], [-1, -1, -1], [1, 0, 0], [0, -2, 0]);
    fc.assert(
      fc.property(fc.oneof(edgeAxis, axis), fc.oneof(edgeAngle, real(0, 720)), fc.boolean(), (ax, angle, neg) => {
        const p = { axis: ax, angle, negate: neg } as DoubleCoverParams;
        const o = compute(p);
        const m = new Matrix4().makeRotationAxis(new Vector3(...ax).normalize(), (angle * Math.PI) / 180).elements;
        const offIdentity = Math.max(...[0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => Math.abs(m[c * 4 + r]! - (r === c ? 1 : 0)))));
        // The definition: back ⇔ θ a whole number of turns; three.js's R then is the identity.
        expect(o.back).toBe(Number.isInteger(angle / 360) && (angle / 360) * 360 === angle);
        if (o.back) expect(offIdentity).toBeLessThan(1e-12);
        if (offIdentity > 1e-12) expect(o.back).toBe(false);
        expect(backText(p).startsWith(o.back ? 'Yes' : 'No')).toBe(true);
        const words = demo.describe(p, o);
        expect(words.includes('the object is back where it started')).toBe(o.back);
        // q and −q are written ±1 only when they are.
        const name = neg ? '−q' : 'q';
        const value = o.back ? null : new RegExp(`${name === 'q' ? '' : '−'}q = (−?1)[.]( |$)`).exec(words);
        expect(value).toBeNull();
        // "360°", "720°", "0°" or "1 turn" only for exactly those.
        const shown = /^Turned (.+?)° about/.exec(words)![1]!;
        if (/^\d+$/.test(shown)) expect(Number(shown)).toBe(angle);
        if (/\(1 turn\)/.test(words)) expect(angle).toBe(360);
      }),
      { numRuns: 600 },
    );
  });
});
