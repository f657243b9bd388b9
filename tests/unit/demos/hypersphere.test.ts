// hypersphere's compute(): the stereographic image from −1 is û tan(θ/4), computed here directly;
// 360° (q = −1) has no image; 359° is far out; the half-turns lie on the unit sphere; −q lies on the
// other side at 1/|p|; and the projection inverts back to q.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import demo, { compute, projectedDistance, stereographic, type HypersphereParams } from '../../../src/demos/hypersphere/index.ts';
import { numKeep } from '../../../src/demos/common/format.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as HypersphereParams;
const unit = (v: readonly number[]): number[] => {
  const n = Math.hypot(...v);
  return v.map((x) => x / n);
};

describe('hypersphere compute', () => {
  it('puts the rotation by θ about û at û tan(θ/4)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 720, noNaN: true }).filter((a) => Math.abs(a - 360) > 0.5), (angle) => {
        const o = compute({ ...base, angle });
        const u = unit(base.axis);
        const r = Math.tan((angle * Math.PI) / 720);
        expect(o.image).not.toBeNull();
        o.image!.forEach((x, i) => expect(x).toBeCloseTo(u[i]! * r, 8));
        expect(o.along).toBeCloseTo(r, 8);
        expect(o.distance).toBeCloseTo(Math.abs(r), 8);
      }),
      { numRuns: 300 },
    );
  });

  it('sends q = −1 (360°) to infinity, and 359° very far out', () => {
    const at360 = compute({ ...base, angle: 360 });
    expect(at360.atInfinity).toBe(true);
    expect(at360.image).toBeNull();
    expect(at360.distance).toBeNull();
    expect(demo.describe({ ...base, angle: 360 }, at360)).toContain('infinity');
    const at359 = compute({ ...base, angle: 359 });
    expect(at359.distance).toBeCloseTo(Math.tan((89.75 * Math.PI) / 180), 6);
    expect(at359.distance!).toBeGreaterThan(200);
    // Past 360° the point comes back from the other side.
    expect(compute({ ...base, angle: 361 }).along!).toBeLessThan(-200);
  });

  it('puts 1 at the centre, the half-turns on the unit sphere, and −q at 1/|p| on the other side', () => {
    expect(compute({ ...base, angle: 0 }).distance).toBe(0);
    expect(compute({ ...base, angle: 720 }).distance!).toBeLessThan(1e-12);
    expect(compute({ ...base, angle: 180 }).distance).toBeCloseTo(1, 12);
    expect(compute({ ...base, angle: 540 }).distance).toBeCloseTo(1, 12);
    for (const angle of [30, 120, 250, 500]) {
      const o = compute({ ...base, angle });
      expect(o.distance! * o.minusDistance!).toBeCloseTo(1, 10);
      const dot = o.image!.reduce((s, x, i) => s + x * o.minusImage![i]!, 0);
      expect(dot).toBeLessThan(0);
    }
  });

  it('the projection inverts: q = ((1 − |p|²) + 2p) / (1 + |p|²)', () => {
    fc.assert(
      fc.property(fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((q) => Math.hypot(...q) > 0.1), (raw) => {
        const q = unit(raw) as [number, number, number, number];
        fc.pre(q[0] > -0.99);
        const p = stereographic(q)!;
        const n2 = p[0] ** 2 + p[1] ** 2 + p[2] ** 2;
        const back = [(1 - n2) / (1 + n2), (2 * p[0]) / (1 + n2), (2 * p[1]) / (1 + n2), (2 * p[2]) / (1 + n2)];
        back.forEach((x, i) => expect(x).toBeCloseTo(q[i]!, 9));
      }),
      { numRuns: 300 },
    );
  });
});

describe('hypersphere: the words, for every angle', () => {
  it("359° is 229 units out (the article's number): |tan(89.75°)| = 229.18", () => {
    expect(projectedDistance(359)).toBeCloseTo(229.18166, 4);
    expect(projectedDistance(359, [0.3, -0.6, 1])).toBeCloseTo(229.18166, 4);
    expect(Math.round(projectedDistance(359)!)).toBe(229);
    expect(projectedDistance(360)).toBeNull();
    expect(projectedDistance(180)).toBeCloseTo(1, 12);
  });

  it('at 359° it does not call q "−1 + …" (q₀ is −0.99996), and at 359.96° it does not say "360°"', () => {
    const p = { ...base, angle: 359 };
    // Old: "At 359° about (0.251, −0.503, 0.838), q = −1 + … projects at …".
    expect(demo.describe(p, compute(p))).toBe('At 359° about (0.249, −0.498, 0.83), q = −0.99996 + 0.009 û projects at (57.098, −114.195, 190.325), 229.182 from the centre.');
    const q = { ...base, angle: 359.96 };
    // Old: "At 360° about …, q = −1 + … projects at …, 5729.578 from the centre".
    expect(demo.describe(q, compute(q))).toMatch(/^At 359\.96° about .*, q = −0\.9999999 \+ 0\.0003 û projects at .*, 5729\.578 from the centre\.$/);
    expect(demo.describe({ ...base, angle: 0 }, compute({ ...base, angle: 0 }))).toBe('At 0° about (0.249, −0.498, 0.83), q = 1, which projects to the centre.');
    expect(numKeep(0.99996)).toBe('0.99996');
    expect(numKeep(-1)).toBe('−1');
    expect(numKeep(6e-17)).toBe('0');
  });

  it('the sentence and the readouts agree with the projection (three.js) for every angle, and never round to a special value', () => {
    const axisArb = fc.oneof(
      fc.constantFrom<[number, number, number]>([1, 1, 1], [-1, -1, -1], [0, 0, 1], [1, 0, 0], [0.3, -0.6, 1]),
      fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })).filter((a) => Math.hypot(...a) > 0.01),
    );
    const angleArb = fc.oneof(fc.constantFrom(0, 0.01, 90, 180, 359, 359.9, 359.96, 359.9998, 360, 360.04, 361, 540, 719.99, 720), fc.double({ min: 0, max: 720, noNaN: true }));
    fc.assert(
      fc.property(axisArb, angleArb, (axis, angle) => {
        const p = { ...base, axis, angle };
        const o = compute(p);
        const words = demo.describe(p, o);
        const tq = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (angle * Math.PI) / 180);
        if (o.image === null) {
          // q = −1 to double precision: θ within 0.0002° of 360°.
          expect(Math.abs(angle - 360)).toBeLessThan(2e-4);
          expect(tq.w).toBeCloseTo(-1, 11);
          expect(words).toContain('q = −1, which the projection from −1 sends to infinity');
          return;
        }
        // three.js's stereographic image, written out: (x, y, z) / (1 + w).
        const three = new Vector3(tq.x, tq.y, tq.z).divideScalar(1 + tq.w);
        expect(Math.abs(o.distance! - three.length())).toBeLessThan(1e-9 * Math.max(1, three.length() ** 2));
        expect(words).not.toMatch(/^At 360°/);
        if (words.includes('projects to the centre')) {
          expect(three.length()).toBeLessThan(1e-9);
          return;
        }
        const m = /, q = (−?[\d.]+) ([+−]) ([\d.]+) û projects at .*, ([\d.]+) from the centre\.$/.exec(words)!;
        expect(m, words).not.toBeNull();
        const q0 = Number(m[1]!.replace('−', '-'));
        expect(Math.abs(q0 - tq.w)).toBeLessThan(1e-3);
        // Only −1 and 1 (to the 12 decimals numKeep can show) read as −1 and 1.
        if (Math.abs(tq.w + 1) > 5e-13) expect(m[1]).not.toBe('−1');
        if (Math.abs(tq.w - 1) > 5e-13) expect(m[1]).not.toBe('1');
        expect(Math.abs(Number(m[4]) - three.length())).toBeLessThanOrEqual(0.0005 * Math.max(1, three.length() * 1e-6) + 1e-9);
      }),
      { numRuns: 400 },
    );
  });
});
