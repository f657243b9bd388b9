// composition's compute(): PQ and QP against three.js's products, PQ − QP = 2 p⃗ × q⃗ (eq. 6), and the
// two readings of one product: about world axes the right-hand factor turns first, about the
// aircraft's own axes the left-hand one does, then the other about its turned axis. Same end.
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, type CompositionParams } from '../../../src/demos/composition/index.ts';
import { equals, sameRotation } from '../../../src/math/index.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as CompositionParams;
const rad = (d: number): number => (d * Math.PI) / 180;
const threeQ = (axis: readonly number[], deg: number): Quaternion => new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), rad(deg));
const toThree = (q: readonly number[]): Quaternion => new Quaternion(q[1], q[2], q[3], q[0]);
/** Largest component difference, allowing q = −q. */
function off(a: Quaternion, b: Quaternion): number {
  const s = a.dot(b) < 0 ? -1 : 1;
  return Math.max(Math.abs(a.x - s * b.x), Math.abs(a.y - s * b.y), Math.abs(a.z - s * b.z), Math.abs(a.w - s * b.w));
}
const axisArb = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((v) => Math.hypot(...v) > 0.2);
const angleArb = fc.double({ min: -360, max: 360, noNaN: true });

describe('composition compute', () => {
  it('PQ and QP are three.js’s products, and PQ − QP = 2 p⃗ × q⃗', () => {
    fc.assert(
      fc.property(axisArb, angleArb, axisArb, angleArb, (axisP, angleP, axisQ, angleQ) => {
        const o = compute({ ...base, axisP, angleP, axisQ, angleQ });
        const P = threeQ(axisP, angleP);
        const Q = threeQ(axisQ, angleQ);
        expect(off(toThree(o.PQ), P.clone().multiply(Q))).toBeLessThan(1e-12);
        expect(off(toThree(o.QP), Q.clone().multiply(P))).toBeLessThan(1e-12);
        const cross = new Vector3(P.x, P.y, P.z).cross(new Vector3(Q.x, Q.y, Q.z)).multiplyScalar(2);
        expect(o.difference[0]).toBeCloseTo(0, 12);
        expect(new Vector3(o.difference[1], o.difference[2], o.difference[3]).distanceTo(cross)).toBeLessThan(1e-12);
      }),
      { numRuns: 200 },
    );
  });

  it('the default quarter turns end with the nose along j (PQ) and along k (QP)', () => {
    const o = compute(base);
    expect(new Vector3(...o.nosePQ).distanceTo(new Vector3(0, 1, 0))).toBeLessThan(1e-12);
    expect(new Vector3(...o.noseQP).distanceTo(new Vector3(0, 0, 1))).toBeLessThan(1e-12);
    expect(o.commute).toBe(false);
    expect(o.apartAngle).toBeCloseTo(120, 9);
    expect(demo.describe(base, o)).toBe('Turning about the world’s axes, PQ is Q first, then P; QP is P first, then Q: PQ leaves the nose along j but QP along k.');
  });

  it('turns about parallel axes commute', () => {
    const o = compute({ ...base, axisP: [0, 0, 1], angleP: 90, axisQ: [0, 0, 2], angleQ: 45 });
    expect(o.commute).toBe(true);
  });

  it('acts out each reading: world axes right factor first, the aircraft’s axes left factor first; the same end', () => {
    const P = threeQ(base.axisP, base.angleP);
    const Q = threeQ(base.axisQ, base.angleQ);
    for (const frame of ['world', 'object'] as const) {
      const done = compute({ ...base, frame, progress: 2 });
      expect(off(toThree(done.qLeft), P.clone().multiply(Q))).toBeLessThan(1e-12);
      expect(off(toThree(done.qRight), Q.clone().multiply(P))).toBeLessThan(1e-12);
    }
    // Halfway through the first turn, in either reading, the aircraft has turned by half of it, and no more.
    for (const frame of ['world', 'object'] as const) {
      const first = compute({ ...base, frame, progress: 0.5 });
      const [leftFirst, rightFirst] = frame === 'world' ? [base.angleQ, base.angleP] : [base.angleP, base.angleQ];
      const [leftAxis, rightAxis] = frame === 'world' ? [base.axisQ, base.axisP] : [base.axisP, base.axisQ];
      expect(off(toThree(first.qLeft), threeQ(leftAxis, leftFirst / 2)), `${frame}: the left story at 0.5`).toBeLessThan(1e-12);
      expect(off(toThree(first.qRight), threeQ(rightAxis, rightFirst / 2)), `${frame}: the right story at 0.5`).toBeLessThan(1e-12);
    }
    const worldHalf = compute({ ...base, frame: 'world', progress: 1 });
    expect(off(toThree(worldHalf.qLeft), Q)).toBeLessThan(1e-12);
    expect(off(toThree(worldHalf.qRight), P)).toBeLessThan(1e-12);
    const objectHalf = compute({ ...base, frame: 'object', progress: 1 });
    expect(off(toThree(objectHalf.qLeft), P)).toBeLessThan(1e-12);
    // Halfway through the second turn about the aircraft's own axes: Q's angle/2 about the axis P has moved.
    const s = compute({ ...base, frame: 'object', progress: 1.5 });
    const turnedAxis = new Vector3(...base.axisQ).normalize().applyQuaternion(P);
    const expected = new Quaternion().setFromAxisAngle(turnedAxis, rad(base.angleQ / 2)).multiply(P);
    expect(off(toThree(s.qLeft), expected)).toBeLessThan(1e-12);
    expect(new Vector3(...s.leftSecondAxis).distanceTo(turnedAxis)).toBeLessThan(1e-12);
    // About the world's axes the second axis stays put.
    const w = compute({ ...base, frame: 'world', progress: 1.5 });
    expect(new Vector3(...w.leftSecondAxis).distanceTo(new Vector3(0, 0, 1))).toBeLessThan(1e-12);
    expect(off(toThree(w.qLeft), threeQ(base.axisP, base.angleP / 2).multiply(Q))).toBeLessThan(1e-12);
  });
});

// Issue 16: the verdict on PQ and QP, true for every parameter. Its definition: the same quaternion
// (PQ − QP = 0), opposite quaternions (PQ + QP = 0, the same rotation), or different rotations apart
// by the angle of PQ (QP)*, which three.js's angleTo measures as 2 acos |PQ · QP|.
const edgeAngle = fc.oneof(fc.constantFrom(0, 180, -180, 360, -360, 359, -359, 90, 1, 179, 181, 1e-9, 720 - 360.5), angleArb);
const edgeAxis = fc.oneof(
  fc.constantFrom<[number, number, number]>([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [-1, -1, -1], [1, -1, 0], [0, 0, -2], [0.2, 0.2, 0.2], [1, 1, 0], [0, 1, -1], [1, 1e-7, 0]),
  axisArb,
);

describe('composition: the verdict on PQ and QP (issue 16)', () => {
  const at = (axisP: number[], angleP: number, axisQ: number[], angleQ: number): CompositionParams => ({ ...base, axisP, angleP, axisQ, angleQ }) as unknown as CompositionParams;
  const apartBy = (p: CompositionParams): string => {
    const r = demo.readouts(p, compute(p)).find((x) => x.label === 'Apart by');
    return r && 'text' in r ? r.text : '';
  };

  it('half-turns about i and j: PQ = k, QP = −k, the same rotation but opposite quaternions (the old words said "parallel")', () => {
    const preset = demo.presets!.find((x) => x.label === 'Half-turns about i and j')!;
    const p = { ...base, ...preset.params };
    const o = compute(p);
    [0, 0, 0, 1].forEach((x, i) => expect(o.PQ[i]).toBeCloseTo(x, 12));
    [0, 0, 0, -1].forEach((x, i) => expect(o.QP[i]).toBeCloseTo(x, 12));
    expect(apartBy(p)).not.toContain('parallel');
    expect(apartBy(p)).toBe(
      'PQ = −QP: the same rotation (a quaternion and its negative turn alike), but not the same quaternion. That happens only for two half-turns about perpendicular axes, as here.',
    );
    expect(o.order).toBe('opposite');
  });

  it('says why two orders give the same quaternion, and how far apart different rotations are', () => {
    expect(apartBy(at([0, 0, 1], 90, [0, 0, 1], 45))).toBe('PQ = QP: the same quaternion, so the same rotation. p⃗ × q⃗ = 0 because the axes point the same way.');
    expect(apartBy(at([0, 0, 1], 90, [0, 0, -2], 45))).toBe('PQ = QP: the same quaternion, so the same rotation. p⃗ × q⃗ = 0 because the axes point opposite ways.');
    expect(apartBy(at([1, 0, 0], 90, [0, 1, 0], -360))).toBe('PQ = QP: the same quaternion, so the same rotation. p⃗ × q⃗ = 0 because Q turns by −360° (Q = −1, so q⃗ = 0).');
    expect(apartBy(at([1, 0, 0], 0, [0, 1, 0], 90))).toBe('PQ = QP: the same quaternion, so the same rotation. p⃗ × q⃗ = 0 because P turns by 0° (P = 1, so p⃗ = 0).');
    expect(apartBy(base)).toBe('PQ and QP are different rotations: they differ by a turn of 120°.');
    // Half-turns about axes 45° apart are not the same rotation: they differ by a half-turn.
    expect(apartBy(at([1, 0, 0], 180, [1, 1, 0], 180))).toBe('PQ and QP are different rotations: they differ by a turn of 180°.');
    // Nearly parallel axes: different, by a turn too small for one decimal.
    expect(apartBy(at([1, 0, 0], 90, [1, 1e-7, 0], 90))).toBe('PQ and QP are different rotations: they differ by a turn of 1.1 × 10⁻⁵°.');
    expect(apartBy(at([0, 0, 1], 1e-200, [1, 0, 0], 90))).toMatch(/^PQ and QP are different rotations: they differ by a turn of \d(\.\d)? × 10⁻²⁰⁰°\.$/);
  });

  it('the verdict at the edges: half-turns, whole turns (Q = −1), parallel and antiparallel axes', () => {
    const cases: [number[], number, number[], number, string][] = [
      [[1, 0, 0], 180, [0, 1, 0], 180, 'opposite'],
      [[1, 0, 0], -180, [0, 1, 0], 180, 'opposite'],
      [[1, 1, 1], 180, [1, -1, 0], -180, 'opposite'],
      [[1, 0, 0], 180, [1, 1, 0], 180, 'different'],
      [[1, 0, 0], 180, [1, 1, 1], 180, 'different'],
      [[1, 0, 0], 180, [0, 1, 0], 179, 'different'],
      [[1, 0, 0], 180, [0, 1, 0], 360, 'equal'],
      [[1, 0, 0], 359, [0, 1, 0], 90, 'different'],
      [[1, 0, 0], -360, [0, 1, 0], 90, 'equal'],
      [[0, 0, 1], 180, [0, 0, -2], 180, 'equal'],
      [[0.2, 0.2, 0.2], 30, [1, 1, 1], 200, 'equal'],
    ];
    for (const [axisP, angleP, axisQ, angleQ, order] of cases) expect(compute(at(axisP, angleP, axisQ, angleQ)).order, `${axisP.join(',')} ${angleP} / ${axisQ.join(',')} ${angleQ}`).toBe(order);
  });

  it('agrees with its definition, worked with three.js, over random parameters and the edges', () => {
    fc.assert(
      fc.property(edgeAxis, edgeAngle, edgeAxis, edgeAngle, (axisP, angleP, axisQ, angleQ) => {
        const p = at(axisP, angleP, axisQ, angleQ);
        const o = compute(p);
        const P = threeQ(axisP, angleP);
        const Q = threeQ(axisQ, angleQ);
        const PQ = P.clone().multiply(Q);
        const QP = Q.clone().multiply(P);
        const minus = Math.max(Math.abs(PQ.x - QP.x), Math.abs(PQ.y - QP.y), Math.abs(PQ.z - QP.z), Math.abs(PQ.w - QP.w));
        const plus = Math.max(Math.abs(PQ.x + QP.x), Math.abs(PQ.y + QP.y), Math.abs(PQ.z + QP.z), Math.abs(PQ.w + QP.w));
        const angle = (PQ.angleTo(QP) * 180) / Math.PI;
        const text = apartBy(p);
        // src/math's own comparisons say the same: equals for the quaternions, sameRotation for turns.
        if (o.order === 'equal') expect(equals(o.PQ, o.QP, 1e-12)).toBe(true);
        if (o.order === 'opposite') expect(sameRotation(o.PQ, o.QP, 1e-12) && !equals(o.PQ, o.QP, 0.5)).toBe(true);
        if (o.order === 'equal') {
          expect(minus).toBeLessThan(1e-12);
          expect(text.startsWith('PQ = QP: the same quaternion, so the same rotation.')).toBe(true);
          // Each reason given is true: a whole turn is ±1 (no vector part); axes along one line.
          const u = new Vector3(...axisP).normalize();
          const v = new Vector3(...axisQ).normalize();
          if (text.includes('P turns by')) expect(Math.hypot(P.x, P.y, P.z)).toBeLessThan(1e-12);
          if (text.includes('Q turns by')) expect(Math.hypot(Q.x, Q.y, Q.z)).toBeLessThan(1e-12);
          if (text.includes('the same way')) expect(u.distanceTo(v)).toBeLessThan(1e-12);
          if (text.includes('opposite ways')) expect(u.distanceTo(v.clone().negate())).toBeLessThan(1e-12);
          expect(text.includes('P turns by') || text.includes('Q turns by') || text.includes('the axes point')).toBe(true);
        } else if (o.order === 'opposite') {
          expect(plus).toBeLessThan(1e-12);
          expect(Math.hypot(PQ.x - QP.x, PQ.y - QP.y, PQ.z - QP.z, PQ.w - QP.w)).toBeCloseTo(2, 12); // = 2|PQ|: not the same quaternion
          expect(Math.abs(Math.abs(angleP) - 180)).toBe(0);
          expect(Math.abs(new Vector3(...axisP).normalize().dot(new Vector3(...axisQ).normalize()))).toBeLessThan(1e-12);
        } else {
          // Different rotations: as far apart as three.js measures them, and said so.
          expect(o.apartAngle).toBeCloseTo(angle, 4);
          expect(text.startsWith('PQ and QP are different rotations')).toBe(true);
        }
        // Far from the boundary three.js decides alone, and the verdict agrees with it.
        if (angle > 1e-4) expect(o.order).toBe('different');
        if (o.order !== 'different') expect(angle).toBeLessThan(1e-4);
        expect(o.commute).toBe(o.order !== 'different');
        // The words never claim 0° for two different rotations.
        if (o.order === 'different') expect(text).not.toMatch(/ 0°/);
      }),
      { numRuns: 1500 },
    );
  });

  it('the summary no longer says the results differ unless the axes are parallel', () => {
    expect(demo.summary).not.toContain('unless the axes are parallel');
    expect(demo.summary).toBe(
      'Two rotations P and Q applied to an aircraft in both orders, PQ beside QP, acted out step by step about the world’s axes or about the aircraft’s own. PQ = QP when the axes lie along one line or a turn is by a whole number of turns; two half-turns about perpendicular axes give PQ = −QP, the same rotation; any other two turns give different rotations.',
    );
  });

  it('describes the nose of the two results, and never says two different places alike', () => {
    const half = at([1, 0, 0], 180, [0, 1, 0], 180);
    expect(demo.describe(half, compute(half))).toBe('Turning about the world’s axes, PQ is Q first, then P; QP is P first, then Q: both orders give the same result, nose along −i.');
    const near = at([1, 0, 0], 90, [1, 1e-7, 0], 90);
    expect(demo.describe(near, compute(near))).toBe(
      'Turning about the world’s axes, PQ is Q first, then P; QP is P first, then Q: PQ leaves the nose along (1, 0.0000001, 0.0000001) but QP along (1, 0.0000001, −0.0000001).',
    );
  });
});
