// circle-simulation's compute(): Table 3's rotation and its matrix pipeline, checked against three.js
// (an independent implementation), and the facts the §6 text rests on (ERRATA 8).
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, {
  axisWords,
  circlePoint,
  compute,
  EYE_DISTANCE,
  pathPoints,
  type CircleSimulationParams,
} from '../../../src/demos/circle-simulation/index.ts';
import { defaults, isValid } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as CircleSimulationParams;

/** The point (cos t, sin t, 0) turned by `angle` degrees about `axis`, with three.js. */
function expected(axis: [number, number, number], angle: number, t: number): Vector3 {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (angle * Math.PI) / 180);
  const r = (t * Math.PI) / 180;
  return new Vector3(Math.cos(r), Math.sin(r), 0).applyQuaternion(q);
}

const AXES: [number, number, number][] = [
  [0, 0, 1],
  [0, 1, 0],
  [1, 0, 0],
  [1, 2, -2],
];

describe('circle-simulation compute', () => {
  it('turns the point as three.js does, for every axis, several angles and points', () => {
    for (const axis of AXES)
      for (const angle of [0, 37, 90, 180, 251, 360])
        for (const t of [0, 45, 120, 300]) {
          const o = compute({ ...base, axis, angle, t });
          const e = expected(axis, angle, t);
          expect(o.w[0]).toBeCloseTo(e.x, 12);
          expect(o.w[1]).toBeCloseTo(e.y, 12);
          expect(o.w[2]).toBeCloseTo(e.z, 12);
        }
  });

  it('builds Q as Table 3 does: Q.w = cos(angle/2), Q.u = sin(angle/2)·axis', () => {
    const o = compute({ ...base, axis: [0, 0, 2], angle: 120 });
    expect(o.q[0]).toBeCloseTo(Math.cos(Math.PI / 3), 14);
    expect(o.q[3]).toBeCloseTo(Math.sin(Math.PI / 3), 14);
    expect(o.q[1]).toBe(0);
  });

  it('ExportToMatrix(Q) is the same rotation as a homogeneous 4×4 matrix, and GL_MODELVIEW × mat moves it 5 back', () => {
    for (const axis of AXES) {
      const o = compute({ ...base, axis, angle: 73, t: 200 });
      const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (73 * Math.PI) / 180);
      // three.js stores column-major; transpose to compare with the row-major matrices of compute().
      const m = new Matrix4().makeRotationFromQuaternion(q).transpose().toArray();
      o.mat.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 12));
      const view = new Matrix4().makeTranslation(0, 0, -EYE_DISTANCE).multiply(new Matrix4().makeRotationFromQuaternion(q));
      const mv = view.clone().transpose().toArray();
      o.mv.forEach((x, i) => expect(x).toBeCloseTo(mv[i]!, 12));
      // The drawn point: eye coordinates = w − 5k, with w = Q v Q*.
      expect(o.eye[0]).toBeCloseTo(o.w[0], 12);
      expect(o.eye[1]).toBeCloseTo(o.w[1], 12);
      expect(o.eye[2]).toBeCloseTo(o.w[2] - EYE_DISTANCE, 12);
      expect(o.eye[3]).toBe(1);
    }
  });

  it('about x the paper view sees a vertical segment, about y a horizontal one, about z the whole circle', () => {
    const t = 45;
    const xs = new Set<string>();
    const ys = new Set<string>();
    for (let angle = 0; angle <= 360; angle += 15) {
      const ox = compute({ ...base, axis: [1, 0, 0], angle, t });
      xs.add(ox.screen[0]!.toFixed(9));
      const oy = compute({ ...base, axis: [0, 1, 0], angle, t });
      ys.add(oy.screen[1]!.toFixed(9));
      // About z nothing leaves the screen plane.
      expect(compute({ ...base, axis: [0, 0, 1], angle, t }).depth).toBeCloseTo(0, 12);
    }
    expect([...xs]).toEqual([Math.cos(Math.PI / 4).toFixed(9)]);
    expect([...ys]).toEqual([Math.sin(Math.PI / 4).toFixed(9)]);
    // Yet the depth the paper view drops is there: about x at 90° it is all of sin t.
    expect(compute({ ...base, axis: [1, 0, 0], angle: 90, t }).depth).toBeCloseTo(Math.sin(Math.PI / 4), 12);
  });

  it('every turn is complete: at 360° the point is back, and its path is a circle about the axis', () => {
    for (const axis of AXES) {
      const o = compute({ ...base, axis, angle: 360, t: 45 });
      o.w.forEach((x, i) => expect(x).toBeCloseTo(o.v[i]!, 12));
      const path = pathPoints(o.unitAxis, 45, 360);
      expect(path.length).toBe(181);
      for (const p of path) {
        const d = new Vector3(...p).sub(new Vector3(...o.orbitCentre));
        expect(d.length()).toBeCloseTo(o.orbitRadius, 12);
        expect(d.dot(new Vector3(...o.unitAxis))).toBeCloseTo(0, 12);
      }
    }
  });

  it('the trail runs from the start point to the current point, the same every time', () => {
    const p = { ...base, axis: [0, 1, 0] as [number, number, number], angle: 133, t: 30 };
    const o = compute(p);
    const path = pathPoints(o.unitAxis, p.t, p.angle);
    path[0]!.forEach((x, i) => expect(x).toBeCloseTo(circlePoint(30)[i]!, 14));
    path.at(-1)!.forEach((x, i) => expect(x).toBeCloseTo(o.w[i]!, 12));
    expect(pathPoints(o.unitAxis, p.t, p.angle)).toEqual(path);
    expect(pathPoints(o.unitAxis, p.t, 0)).toHaveLength(2);
  });

  it('says in words what is seen', () => {
    const paper = { ...base, axis: [1, 0, 0] as [number, number, number], angle: 90, t: 90, view: 'paper' as const };
    expect(demo.describe(paper, compute(paper))).toBe(
      'The point j of the circle, turned 90° about the x axis, is at k. Seen down the z axis, as in the paper, it is drawn at (0, 0) and its depth z = 1 cannot be seen.',
    );
    const d3 = { ...paper, view: '3d' as const };
    expect(demo.describe(d3, compute(d3))).toBe('The point j of the circle, turned 90° about the x axis, is at k. In 3D its path is a full circle of radius 1 about the axis.');
    expect(axisWords([0, 0, -1])).toBe('the −z axis');
    expect(axisWords([0.6, 0.8, 0])).toBe('(0.6, 0.8, 0)');
  });

  it('has valid defaults and presets, and readouts for every stage of Table 3', () => {
    for (const preset of demo.presets ?? [])
      for (const [name, value] of Object.entries(preset.params)) {
        const spec = demo.params.find((s) => s.name === name)!;
        expect(isValid(spec, value as never), `${preset.label}: ${name}`).toBe(true);
      }
    const labels = demo.readouts(base, compute(base)).map((r) => r.label);
    expect(labels).toEqual(expect.arrayContaining(['Q (Table 3)', 'ExportToMatrix(Q)', 'GL_MODELVIEW', 'GL_MODELVIEW × mat']));
  });
});

describe('circle-simulation: the words, for every axis, angle and point', () => {
  it('a point on the axis does not move: no "full circle of radius 0"', () => {
    // Old: "The point i of the circle, turned 120° about the x axis, is at i. In 3D its path is a full circle of radius 0 about the axis."
    const p = { ...base, axis: [1, 0, 0] as [number, number, number], angle: 120, t: 0, view: '3d' as const };
    const o = compute(p);
    expect(demo.describe(p, o)).toBe('The point i of the circle, turned 120° about the x axis, is at i. It lies on the axis, so the turn does not move it.');
    const path = demo.readouts(p, o).find((r) => r.label === 'Whole path')!;
    expect('tex' in path && path.tex).toBe('\\text{a point: it lies on the axis and does not move}');
    // Old: "turned 360°" for 359.96°.
    const q = { ...base, angle: 359.96, view: '3d' as const };
    expect(demo.describe(q, compute(q))).toContain('turned 359.96° about the y axis');
    // A point 1e-8 off the axis still runs on a circle, however small: never "radius 0".
    const r = { ...base, axis: [1, 1e-8, 0] as [number, number, number], angle: 90, t: 0, view: '3d' as const };
    expect(demo.describe(r, compute(r))).toContain('In 3D its path is a full circle of radius less than 0.000001 about the axis.');
  });

  it('the sentence says where three.js puts the point, what the paper view shows, and the circle it runs on', () => {
    const axisArb = fc.oneof(
      fc.constantFrom<[number, number, number]>([1, 1, 1], [-1, -1, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1], [1, 1, 0]),
      fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })).filter((a) => Math.hypot(...a) > 0.01),
    );
    const angleArb = fc.oneof(fc.constantFrom(0, 90, 180, 359, 360), fc.double({ min: 0, max: 360, noNaN: true }));
    const tArb = fc.oneof(fc.constantFrom(0, 45, 90, 180, 270, 360), fc.double({ min: 0, max: 360, noNaN: true }));
    fc.assert(
      fc.property(axisArb, angleArb, tArb, fc.constantFrom('paper' as const, '3d' as const), (axis, angle, t, view) => {
        const p = { ...base, axis, angle, t, view };
        const o = compute(p);
        const words = demo.describe(p, o);
        const w = expected(axis, angle, t);
        w.toArray().forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 9));
        const u = new Vector3(...axis).normalize();
        const v = new Vector3(Math.cos((t * Math.PI) / 180), Math.sin((t * Math.PI) / 180), 0);
        const centre = u.clone().multiplyScalar(v.dot(u));
        const radius = v.clone().sub(centre).length();
        if (view === 'paper') {
          const m = /drawn at \((−?[\d.]+), (−?[\d.]+)\) and its depth z = (−?[\d.]+) cannot be seen\.$/.exec(words)!;
          [w.x, w.y, w.z].forEach((x, i) => expect(Math.abs(Number(m[i + 1]!.replace('−', '-')) - x)).toBeLessThanOrEqual(0.0005 + 1e-12));
          return;
        }
        // On the axis below 1e-9 (ON_AXIS); between 1e-10 and 1e-8 either sentence is true to rounding.
        if (radius < 1e-10) {
          expect(words).toContain('It lies on the axis, so the turn does not move it.');
          return;
        }
        if (radius > 1e-8) {
          const m = /In 3D its path is a full circle of radius (less than 0\.000001|[\d.]+) about the axis\.$/.exec(words)!;
          expect(m, words).not.toBeNull();
          if (m[1]!.startsWith('less')) expect(radius).toBeLessThan(1e-6);
          else {
            expect(Number(m[1])).toBeGreaterThan(0);
            expect(Math.abs(Number(m[1]) - radius)).toBeLessThanOrEqual(Math.max(0.0005, radius * 1e-3));
          }
          // Every turn, and the whole turn: the point stays at that distance from the axis and comes back.
          for (const a of [0, 73, 180, 290, 360]) expect(expected(axis, a, t).sub(centre).length()).toBeCloseTo(radius, 9);
          expect(expected(axis, 360, t).distanceTo(v)).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 400 },
    );
  });
});
