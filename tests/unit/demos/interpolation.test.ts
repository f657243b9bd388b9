// interpolation's compute(): slerp's speed is flat (to far better than 1%) at the angle from A to B,
// nlerp shares its path but not its speed, the Euler path is another path, the paths match three.js,
// and when A·B < 0 the shorter arc (−B) is taken.
import fc from 'fast-check';
import { Euler, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { arcNote, compute, PATH_POINTS, TIE, type InterpolationParams } from '../../../src/demos/interpolation/index.ts';
import { niceTop, spread } from '../../../src/demos/interpolation/panel.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as InterpolationParams;
const rad = (d: number): number => (d * Math.PI) / 180;
const presetParams = (label: string): InterpolationParams => ({ ...base, ...demo.presets!.find((p) => p.label.startsWith(label))!.params });

function threeQ(axis: readonly number[], deg: number): Quaternion {
  return new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), rad(deg));
}
const nose = (q: Quaternion): Vector3 => new Vector3(1, 0, 0).applyQuaternion(q);
const at = (flat: readonly number[], i: number): Vector3 => new Vector3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);

/** Euler-angle interpolation in three.js terms: ZYX angles of A and B, blended, back to a quaternion. */
function threeEulerLerp(a: Quaternion, b: Quaternion, t: number): Quaternion {
  const ea = new Euler().setFromQuaternion(a, 'ZYX');
  const eb = new Euler().setFromQuaternion(b, 'ZYX');
  const mix = (x: number, y: number): number => x + t * (y - x);
  return new Quaternion().setFromEuler(new Euler(mix(ea.x, eb.x), mix(ea.y, eb.y), mix(ea.z, eb.z), 'ZYX'));
}

const axisArb = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((v) => Math.hypot(...v) > 0.2);
const angleArb = fc.double({ min: -350, max: 350, noNaN: true });

describe('interpolation compute', () => {
  it('slerp turns at a constant speed, within 1% (in fact to 1e-6), equal to the angle from A to B', () => {
    fc.assert(
      fc.property(axisArb, angleArb, axisArb, angleArb, (axisA, angleA, axisB, angleB) => {
        const o = compute({ ...base, axisA, angleA, axisB, angleB });
        fc.pre(o.shortAngle > 1);
        const s = spread(o.speedSlerp);
        expect(s.spread).toBeLessThan(0.01);
        expect(s.spread).toBeLessThan(1e-6);
        expect(s.mean).toBeCloseTo(o.shortAngle, 6);
        // The short angle is at most a half-turn, and it is three.js's angle between A and B.
        expect(o.shortAngle).toBeLessThanOrEqual(180 + 1e-9);
        expect(o.shortAngle).toBeCloseTo((threeQ(axisA, angleA).angleTo(threeQ(axisB, angleB)) * 180) / Math.PI, 4);
      }),
      { numRuns: 150 },
    );
  });

  it('by default nlerp and the Euler angles are not flat, and the Euler path is another path', () => {
    const o = compute(base);
    expect(spread(o.speedNlerp).spread).toBeGreaterThan(0.1);
    expect(spread(o.speedEuler).spread).toBeGreaterThan(0.05);
    let most = 0;
    for (let i = 0; i < PATH_POINTS; i++) most = Math.max(most, at(o.pathEuler, i).distanceTo(at(o.pathSlerp, i)));
    expect(most).toBeGreaterThan(0.1);
    // nlerp runs on slerp's path: every nlerp point lies on the slerp arc (close to some slerp point).
    for (let i = 0; i < PATH_POINTS; i++) {
      let best = Infinity;
      for (let j = 0; j < PATH_POINTS; j++) best = Math.min(best, at(o.pathNlerp, i).distanceTo(at(o.pathSlerp, j)));
      expect(best).toBeLessThan(0.03);
    }
  });

  it('matches three.js: slerp, and Euler interpolation, point by point; all paths start at A and end at B', () => {
    const p = presetParams('A general pair');
    const qa = threeQ(p.axisA, p.angleA);
    const qb = threeQ(p.axisB, p.angleB);
    const o = compute(p);
    for (let i = 0; i < PATH_POINTS; i++) {
      const t = i / (PATH_POINTS - 1);
      expect(at(o.pathSlerp, i).distanceTo(nose(qa.clone().slerp(qb, t)))).toBeLessThan(1e-9);
      expect(at(o.pathEuler, i).distanceTo(nose(threeEulerLerp(qa, qb, t)))).toBeLessThan(1e-9);
    }
    for (const path of [o.pathEuler, o.pathNlerp, o.pathSlerp]) {
      expect(at(path, 0).distanceTo(nose(qa))).toBeLessThan(1e-9);
      expect(at(path, PATH_POINTS - 1).distanceTo(nose(qb))).toBeLessThan(1e-9);
    }
    const now = compute({ ...p, t: 0.3 });
    expect(new Vector3(...now.noseSlerp).distanceTo(nose(qa.clone().slerp(qb, 0.3)))).toBeLessThan(1e-9);
  });

  it('takes the shorter arc when A·B < 0, and draws the long way round', () => {
    const p = presetParams('A·B < 0');
    const o = compute(p);
    expect(o.dotAB).toBeLessThan(0);
    expect(o.flipped).toBe(true);
    expect(o.qBUsed.map((x, i) => x + o.qB[i]!)).toEqual([0, 0, 0, 0]);
    expect(o.shortAngle).toBeLessThan(180);
    expect(o.shortAngle + o.longAngle).toBeCloseTo(360, 9);
    expect(o.pathLong.length).toBe(3 * PATH_POINTS);
    // The long way ends at B too, but it is a different path.
    expect(at(o.pathLong, PATH_POINTS - 1).distanceTo(at(o.pathSlerp, PATH_POINTS - 1))).toBeLessThan(1e-9);
    expect(at(o.pathLong, (PATH_POINTS - 1) / 2).distanceTo(at(o.pathSlerp, (PATH_POINTS - 1) / 2))).toBeGreaterThan(0.1);
    expect(demo.describe(p, o)).toContain('use −B');
    const plain = compute(base);
    expect(plain.flipped).toBe(false);
    expect(plain.pathLong).toEqual([]);
  });

  it('Euler angles from yaw 170° to −170° sweep 340° the long way; slerp turns 20°', () => {
    const o = compute(presetParams('Across ±180°'));
    expect(spread(o.speedEuler).mean).toBeCloseTo(340, 6);
    expect(spread(o.speedSlerp).mean).toBeCloseTo(20, 6);
  });

  it('plot helpers: a round top with four or five ticks', () => {
    for (const x of [1, 7, 20, 155.8, 185.2, 340, 357]) {
      const { top, step } = niceTop(x);
      expect(top).toBeGreaterThanOrEqual(x);
      expect(top / step).toBeGreaterThanOrEqual(3);
      expect(top / step).toBeLessThanOrEqual(6);
    }
    expect(spread([2, 2, 2]).spread).toBe(0);
    expect(spread([1, 3]).spread).toBe(1);
  });
});

const axisEdge = fc.oneof(
  fc.constantFrom<[number, number, number]>([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [-1, -1, -1], [1, -1, 1], [1e-6, 0, 0], [1000, 0.001, -3]),
  axisArb,
);
const angleEdge = fc.oneof(fc.constantFrom(0, 180, -180, 360, -360, 359, -359, 90, 180.00001, 179.99999), fc.double({ min: -360, max: 360, noNaN: true }));
const pairArb = fc.record({ axisA: axisEdge, angleA: angleEdge, axisB: axisEdge, angleB: angleEdge, t: fc.double({ min: 0, max: 1, noNaN: true }) });
const read = (s: string): number => Number(s.replace('−', '-'));

describe('interpolation: the words about the two arcs', () => {
  it('says slerp’s speed is always flat, not that only slerp’s is: Euler angles are flat too for two turns about z', () => {
    const p = { ...base, axisA: [0, 0, 1] as [number, number, number], angleA: -60, axisB: [0, 0, 1] as [number, number, number], angleB: 110 };
    const o = compute(p);
    expect(spread(o.speedEuler).spread).toBeLessThan(1e-6);
    expect(demo.summary).not.toContain('only slerp');
    expect(demo.summary).toContain('slerp’s is always flat');
  });

  it('at A·B = 0 the two ways are equally long: no "shorter arc", no "180° instead of 180°"', () => {
    // A = 1, B a half-turn about z: A·B = 6e-17. The old note: "A·B = 0 ≥ 0: B is already on the shorter arc".
    const half = compute({ ...base, axisA: [1, 0, 0], angleA: 0, axisB: [0, 0, 1], angleB: 180 });
    expect(half.arc).toBe('tie');
    expect(arcNote(half)).toBe('A·B = 0 to six decimals: the two ways from A to B are both 180° to a thousandth of a degree; slerp and nlerp go to B.');
    // A hair past the half-turn A·B = −9e-8 < 0. The old note: "they turn 180° instead of 180° (the long way is the dashed path)".
    const past = compute({ ...base, axisA: [1, 0, 0], angleA: 0, axisB: [0, 0, 1], angleB: 180.00001 });
    expect(past.dotAB).toBeLessThan(0);
    expect(arcNote(past)).toBe('A·B = 0 to six decimals: the two ways from A to B are both 180° to a thousandth of a degree; slerp and nlerp go to −B, the same orientation as B.');
    expect(past.pathLong).toEqual([]);
    // Perpendicular half-turns: A·B = 0.
    expect(compute({ ...base, axisA: [1, 0, 0], angleA: 180, axisB: [0, 1, 0], angleB: 180 }).arc).toBe('tie');
    // A little further, the words show enough digits to tell the two turns apart.
    const near = compute({ ...base, axisA: [1, 0, 0], angleA: 0, axisB: [0, 0, 1], angleB: 180.01 });
    expect(arcNote(near)).toBe('A·B = −0.0001 < 0, so slerp and nlerp go to −B, the same orientation as B: they turn 179.99° instead of 180.01° (the long way is the dashed path).');
  });

  it('for B = −A (the same orientation) there is no one long way to draw, and the note does not point to it', () => {
    const o = compute({ ...base, axisA: [0, 0, 1], angleA: 0, axisB: [0.3, 1, 0], angleB: 360 });
    expect(o.dotAB).toBeCloseTo(-1, 12);
    expect(o.pathLong).toEqual([]);
    expect(arcNote(o)).toBe('A·B = −1 < 0, so slerp and nlerp go to −B, the same orientation as B: they turn 0° instead of 360°.');
  });

  it('every verdict on the arcs matches its definition over random pairs and the edge cases (three.js)', () => {
    fc.assert(
      fc.property(pairArb, (pair) => {
        const p = { ...base, ...pair };
        const o = compute(p);
        const qa = threeQ(p.axisA, p.angleA);
        const qb = threeQ(p.axisB, p.angleB);
        const d = qa.dot(qb);
        const shortDeg = (qa.angleTo(qb) * 180) / Math.PI;
        expect(o.dotAB).toBeCloseTo(d, 12);
        expect(Math.abs(o.shortAngle - shortDeg)).toBeLessThan(1e-4);
        const note = arcNote(o);
        const words = demo.describe(p, o);
        if (Math.abs(d) < TIE - 1e-12) expect(o.arc).toBe('tie');
        if (o.arc === 'tie') {
          expect(Math.abs(d)).toBeLessThan(TIE + 1e-12);
          // Both ways are 180° to a thousandth of a degree.
          expect(Math.abs(shortDeg - 180)).toBeLessThan(1e-3);
          expect(note).toContain('both 180° to a thousandth of a degree');
          expect(note.endsWith(o.flipped ? 'go to −B, the same orientation as B.' : 'go to B.')).toBe(true);
          expect(o.pathLong).toEqual([]);
          return;
        }
        const m = /^A·B = (−?[\d.]+) ([<>]) 0/.exec(note)!;
        expect(m, note).not.toBeNull();
        expect(m[2]).toBe(d < 0 ? '<' : '>');
        expect(read(m[1]!)).not.toBe(0);
        expect(Math.abs(read(m[1]!) - d)).toBeLessThan(1e-3);
        expect(o.flipped).toBe(d < 0);
        // slerp's result at t is on the shorter arc: three.js's slerp (which also flips) agrees.
        const mine = new Quaternion(o.qSlerp[1], o.qSlerp[2], o.qSlerp[3], o.qSlerp[0]);
        expect(mine.angleTo(qa.clone().slerp(qb, p.t))).toBeLessThan(1e-5);
        if (o.arc === 'keep') {
          expect(note).toMatch(/B is already on the shorter arc; slerp turns [\d.]+°\.$/);
          expect(shortDeg).toBeLessThan(180);
          return;
        }
        const turns = /they turn ([\d.]+)° instead of ([\d.]+)°/.exec(note)!;
        expect(turns[1]).not.toBe(turns[2]);
        expect(Math.abs(Number(turns[1]) - shortDeg)).toBeLessThan(0.06);
        expect(Math.abs(Number(turns[2]) - (360 - shortDeg))).toBeLessThan(0.06);
        expect(Number(turns[1])).toBeLessThan(Number(turns[2]));
        expect(note.includes('the dashed path')).toBe(o.pathLong.length > 0);
        expect(words).toContain(`slerp and nlerp use −B and turn ${turns[1]}°, not ${turns[2]}°.`);
      }),
      { numRuns: 400 },
    );
  });
});
