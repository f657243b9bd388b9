// Responsibility: tests of interpolation.ts: slerp and nlerp (endpoints, shorter arc, constant angular speed, stability
// at tiny angles, bad input).

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { dot, fromAxisAngle, negate, nlerp, slerp } from '../../../src/math/index.ts';
import type { Quat } from '../../../src/math/index.ts';
import {
  expectClose, expectNear, expectSameRotation, hypot4, quatArcAngle, real, throwsWith, unitQuatArb, unitVec3Arb,
} from './helpers.ts';

/** b on the same hemisphere as a (the endpoint slerp actually reaches). */
const near = (a: Quat, b: Quat): Quat => (dot(a, b) < 0 ? negate(b) : b);

describe('slerp', () => {
  it('hits both endpoints (b up to sign: the shorter arc)', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), (a, b) => {
        expectClose(slerp(a, b, 0), a, 1e-15, 'slerp(a, b, 0)');
        expectClose(slerp(a, b, 1), near(a, b), 1e-15, 'slerp(a, b, 1)');
      }),
      { numRuns: 2000 },
    );
  });
  it('stays on the unit sphere', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), real(0, 1), (a, b, t) => {
        expectNear(hypot4(slerp(a, b, t)), 1, 1e-15, '|slerp|');
      }),
      { numRuns: 2000 },
    );
  });
  it('moves at constant angular speed: equal steps in t give equal angles', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), fc.integer({ min: 2, max: 12 }), (a, b, n) => {
        const total = quatArcAngle(a, b);
        const pts = Array.from({ length: n + 1 }, (_, i) => slerp(a, b, i / n));
        for (let i = 0; i < n; i++) {
          expectNear(quatArcAngle(pts[i] as Quat, pts[i + 1] as Quat), total / n, 1e-13, `step ${i} of ${n}`);
        }
      }),
      { numRuns: 1000 },
    );
  });
  it('takes the shorter arc: slerp(a, −b, t) is the same rotation as slerp(a, b, t)', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), real(0, 1), (a, b, t) => {
        fc.pre(Math.abs(dot(a, b)) > 1e-9);
        expectClose(slerp(a, negate(b), t), slerp(a, b, t), 1e-14, 'slerp with −b');
        expect(quatArcAngle(a, slerp(a, b, t))).toBeLessThanOrEqual(Math.PI / 2 + 1e-12);
      }),
      { numRuns: 1000 },
    );
  });
  it('halfway between 0° and 90° about z is 45° about z', () => {
    const r = slerp(fromAxisAngle([0, 0, 1], 0), fromAxisAngle([0, 0, 1], Math.PI / 2), 0.5);
    expectClose(r, fromAxisAngle([0, 0, 1], Math.PI / 4), 1e-15, 'slerp midpoint');
  });
  it('follows the great circle: slerp of two turns about u is a turn about u by the blended angle', () => {
    fc.assert(
      fc.property(unitVec3Arb(), real(-3, 3), real(-3, 3), real(0, 1), (u, x, y, t) => {
        fc.pre(Math.abs(x - y) < Math.PI);
        expectSameRotation(slerp(fromAxisAngle(u, x), fromAxisAngle(u, y), t), fromAxisAngle(u, x + t * (y - x)), 1e-13);
      }),
      { numRuns: 1000 },
    );
  });
  describe('when a ≈ b', () => {
    it('slerp(a, a, t) = a', () => {
      fc.assert(
        fc.property(unitQuatArb(), real(0, 1), (a, t) => {
          expectClose(slerp(a, a, t), a, 1e-15, 'slerp(a, a, t)');
        }),
        { numRuns: 1000 },
      );
    });
    it('is finite, unit and between a and b for angles down to 1e-300', () => {
      fc.assert(
        fc.property(unitQuatArb(), unitVec3Arb(), fc.constantFrom(1e-300, 1e-16, 1e-12, 1e-9, 1e-8, 2e-8, 1e-6), real(0, 1), (a, u, angle, t) => {
          const step = fromAxisAngle(u, angle);
          const bq: Quat = [
            step[0] * a[0] - step[1] * a[1] - step[2] * a[2] - step[3] * a[3],
            step[0] * a[1] + step[1] * a[0] + step[2] * a[3] - step[3] * a[2],
            step[0] * a[2] - step[1] * a[3] + step[2] * a[0] + step[3] * a[1],
            step[0] * a[3] + step[1] * a[2] - step[2] * a[1] + step[3] * a[0],
          ];
          const r = slerp(a, bq, t);
          expect(r.every(Number.isFinite)).toBe(true);
          expectNear(hypot4(r), 1, 1e-15, '|r|');
          expectNear(quatArcAngle(a, r), t * quatArcAngle(a, bq), 1e-14, 'angle from a');
        }),
        { numRuns: 1000 },
      );
    });
  });
});

describe('nlerp', () => {
  it('hits both endpoints and stays unit', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), real(0, 1), (a, b, t) => {
        expectClose(nlerp(a, b, 0), a, 1e-15, 'nlerp(a, b, 0)');
        expectClose(nlerp(a, b, 1), near(a, b), 1e-15, 'nlerp(a, b, 1)');
        expectNear(hypot4(nlerp(a, b, t)), 1, 1e-15, '|nlerp|');
      }),
      { numRuns: 2000 },
    );
  });
  it('takes the shorter arc and agrees with slerp at t = ½', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), (a, b) => {
        fc.pre(Math.abs(dot(a, b)) > 1e-9);
        expectClose(nlerp(a, negate(b), 0.3), nlerp(a, b, 0.3), 1e-15, 'nlerp with −b');
        expectClose(nlerp(a, b, 0.5), slerp(a, b, 0.5), 1e-14, 'midpoints agree');
      }),
      { numRuns: 1000 },
    );
  });
});

describe('bad input to slerp and nlerp', () => {
  it('name a non-finite t or quaternion', () => {
    throwsWith(() => slerp([1, 0, 0, 0], [0, 1, 0, 0], Number.NaN), RangeError, 'slerp: t must be a finite number, got NaN');
    throwsWith(() => slerp([1, 0, 0, Number.NaN], [0, 1, 0, 0], 0.5), RangeError, 'slerp: a must have finite components, got [1,0,0,NaN]');
    throwsWith(() => nlerp([1, 0, 0, 0], [Infinity, 1, 0, 0], 0.5), RangeError, 'nlerp: b must have finite components, got [Infinity,1,0,0]');
  });
  it('reject zero quaternions instead of returning NaN', () => {
    throwsWith(() => slerp([0, 0, 0, 0], [1, 0, 0, 0], 0.5), RangeError, 'slerp: a must be a unit quaternion (N² = 0), got [0,0,0,0]; normalize it first');
    throwsWith(() => slerp([1, 0, 0, 0], [2, 0, 0, 0], 0.5), RangeError, 'slerp: b must be a unit quaternion (N² = 4), got [2,0,0,0]');
    throwsWith(() => nlerp([0, 0, 0, 0], [0, 0, 0, 0], 0.5), RangeError, 'nlerp: the blend (1 − t)a + tb is zero for a = [0,0,0,0]');
  });
});
