// matrix-form's compute(): the three terms of eq. 11 add up to w, the matrix from Q equals three.js's
// rotation matrix and the glRotated matrix of eq. 1 (corrected), and its transpose is Q* v Q.
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { axisAngleMatrix, degToRad, normalize3 } from '../../../src/math/index.ts';
import demo, { compute, type MatrixFormParams } from '../../../src/demos/matrix-form/index.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as MatrixFormParams;
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const axis = fc.tuple(real(-1, 1), real(-1, 1), real(-1, 1)).filter((v) => Math.hypot(...v) > 1e-2);
const vec = fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2));

function threeMatrix(ax: readonly number[], deg: number): number[] {
  const e = new Matrix4().makeRotationAxis(new Vector3(...ax).normalize(), (deg * Math.PI) / 180).elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
}

/** The glRotated matrix of eq. 1, written out here from the OpenGL definition (row-major). */
function glRotated(ax: readonly number[], deg: number): number[] {
  const l = Math.hypot(...ax);
  const [x, y, z] = ax.map((a) => a / l) as [number, number, number];
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  return [
    x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s,
    y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s,
    x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c,
  ];
}

describe('matrix-form', () => {
  it('defaults: 120° about k, v = i + k: t1 = −½v, t2 = 1.5k, t3 = (√3/2) j, w = (−½, √3/2, 1)', () => {
    const o = compute(base);
    [-0.5, 0, -0.5].forEach((x, i) => expect(o.t1[i]).toBeCloseTo(x, 12));
    [0, 0, 1.5].forEach((x, i) => expect(o.t2[i]).toBeCloseTo(x, 12));
    [0, Math.sqrt(3) / 2, 0].forEach((x, i) => expect(o.t3[i]).toBeCloseTo(x, 12));
    [-0.5, Math.sqrt(3) / 2, 1].forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 12));
    expect(o.q).toHaveLength(4);
    expect(o.matrix).toHaveLength(9);
  });

  it('for any axis, angle and v: the terms sum to w, and the matrix equals three.js and eq. 1', () => {
    fc.assert(
      fc.property(axis, real(-360, 360), vec, fc.boolean(), (ax, angle, v, transpose) => {
        const o = compute({ axis: ax, angle, v, transpose });
        expect(o.sumError).toBeLessThan(1e-12);
        expect(o.maxDiff).toBeLessThan(1e-12);
        const m = threeMatrix(ax, angle);
        o.matrix.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 9));
        const g = glRotated(ax, angle);
        o.glMatrix.forEach((x, i) => expect(x).toBeCloseTo(g[i]!, 12));
        const q = new Quaternion().setFromAxisAngle(new Vector3(...ax).normalize(), (angle * Math.PI) / 180);
        if (transpose) q.invert();
        const w = new Vector3(...v).applyQuaternion(q).toArray();
        o.w.forEach((x, i) => expect(x).toBeCloseTo(w[i]!, 9));
        expect(o.inverseError).toBeLessThan(1e-12);
        // Head to tail: the second and third arrows start where the one before ends.
        o.afterT2.forEach((x, i) => expect(x).toBeCloseTo(o.t1[i]! + o.t2[i]!, 12));
      }),
      { numRuns: 200 },
    );
  });

  it('the transpose flips only the third term', () => {
    const a = compute({ ...base, axis: [1, 2, 2], angle: 70, v: [0.5, 1, 0.5] });
    const b = compute({ ...base, axis: [1, 2, 2], angle: 70, v: [0.5, 1, 0.5], transpose: true });
    a.t1.forEach((x, i) => expect(b.t1[i]).toBeCloseTo(x, 12));
    a.t2.forEach((x, i) => expect(b.t2[i]).toBeCloseTo(x, 12));
    a.t3.forEach((x, i) => expect(b.t3[i]).toBeCloseTo(-x, 12));
    expect(demo.describe({ ...base, transpose: true }, compute({ ...base, transpose: true }))).toContain('clockwise');
  });

  it('the transpose is R_u(−θ), eq. 1 for the opposite angle, not eq. 1 for θ (the old sentence said so)', () => {
    const p = { ...base, transpose: true };
    const o = compute(p);
    const words = demo.describe(p, o);
    expect(words).toBe(
      'The transposed matrix (Q* v Q) turns (1, 0, 1) by −120° about k (120° clockwise, seen from the tip of the axis) to (−0.5, −0.866, 1), the sum of the three terms; it equals the glRotated matrix of eq. 1 for the opposite angle, −120°.',
    );
    expect(words).not.toMatch(/it equals the glRotated matrix of eq\. 1\.$/);
    // At 120° about k the transpose and eq. 1 for +120° differ by √3 in two entries.
    expect(Math.max(...o.transposed.map((x, i) => Math.abs(x - o.glMatrix[i]!)))).toBeCloseTo(Math.sqrt(3), 12);
  });

  it('never writes an angle that is not 360° as 360°', () => {
    const p = { ...base, angle: 359.96, transpose: true };
    const words = demo.describe(p, compute(p));
    expect(words).toContain('by −359.96° about k (359.96° clockwise, seen from the tip of the axis)');
    expect(words).toContain('for the opposite angle, −359.96°.');
  });

  const edgeAxis = fc.constantFrom<[number, number, number]>(
    [1, 0, 0], [0, -1, 0], [0, 0, 1], [1, 1, 1], [-1, -1, -1], [1, -1, 1], [1e-6, 0, 1], [1000, 1, -1000],
  );
  const edgeAngle = fc.constantFrom(0, 180, -180, 360, -360, 359, -359, 90, 0.1, -0.1);
  const anyAxis = fc.oneof(edgeAxis, axis);
  // Angles to one decimal, as the sentence writes them, so that the stated angle is the angle set.
  const anyAngle = fc.oneof(edgeAngle, fc.integer({ min: -3600, max: 3600 }).map((n) => n / 10));
  const anyV = fc.oneof(fc.constantFrom<[number, number, number]>([0, 0, 0], [1, 1, 1], [0, 0, 1], [1, 0, 0]), vec);

  it('Mᵀ equals axisAngleMatrix(u, −θ) and three.js’s matrix for −θ, for any axis and angle', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (ax, angle) => {
        const o = compute({ ...base, axis: ax, angle, transpose: true });
        const opposite = axisAngleMatrix(normalize3(ax), degToRad(-angle));
        o.transposed.forEach((x, i) => expect(x).toBeCloseTo(opposite[i]!, 12));
        const m = threeMatrix(ax, -angle);
        o.transposed.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 9));
        expect(o.transposeVsOpposite).toBeLessThan(1e-12);
      }),
      { numRuns: 300 },
    );
  });

  it('every sentence describe() writes is true: the angle and sense it states turn v to w (three.js)', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyV, fc.boolean(), (ax, angle, v, transpose) => {
        const p = { axis: ax, angle, v, transpose };
        const o = compute(p);
        const words = demo.describe(p, o);
        const stated = Number(/ by (−?[\d.]+)° about /.exec(words)![1]!.replace('−', '-'));
        expect(stated).toBeCloseTo(transpose ? -angle : angle, 9);
        // Turning v by the stated angle about the axis (three.js) gives w.
        const u = new Vector3(...ax).normalize();
        const w = new Vector3(...v).applyAxisAngle(u, (stated * Math.PI) / 180);
        o.w.forEach((x, i) => expect(x).toBeCloseTo(w.toArray()[i]!, 9));
        if (!transpose) {
          expect(words.endsWith('; it equals the glRotated matrix of eq. 1.')).toBe(true);
          expect(o.maxDiff).toBeLessThan(1e-12);
          expect(words).not.toContain('clockwise');
          return;
        }
        expect(words.endsWith(`; it equals the glRotated matrix of eq. 1 for the opposite angle, ${stated === 0 ? '0' : String(stated).replace('-', '−')}°.`)).toBe(true);
        expect(o.transposeVsOpposite).toBeLessThan(1e-12);
        const sense = /\(([\d.]+)° (clockwise|counter-clockwise), seen from the tip of the axis\)/.exec(words);
        if (angle === 0) {
          expect(sense).toBeNull();
          return;
        }
        expect(Number(sense![1])).toBeCloseTo(Math.abs(angle), 9);
        // Seen from the tip of u, a counter-clockwise turn by less than 180° makes (v × w)·u > 0.
        const V = new Vector3(...v);
        const spin = new Vector3().crossVectors(V, w).dot(u);
        const across = V.clone().sub(u.clone().multiplyScalar(V.dot(u))).length();
        if (Math.abs(angle) < 179 && Math.abs(angle) > 1 && across > 0.1) {
          expect(spin > 0 ? 'counter-clockwise' : 'clockwise').toBe(sense![2]);
        }
      }),
      { numRuns: 500 },
    );
  });
});

