// Responsibility: tests of euler.ts: fromEuler / toEuler / gimbalLock for the six Tait–Bryan orders, including at and
// near gimbal lock, and bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EULER_ORDERS, fromAxisAngle, fromEuler, gimbalLock, multiply, toEuler } from '../../../src/math/index.ts';
import type { EulerOrder, Vec3 } from '../../../src/math/index.ts';
import { bad, expectAnglesClose, expectNear, expectSameRotation, real, throwsWith, unitQuatArb } from './helpers.ts';

const orderArb = fc.constantFrom<EulerOrder>(...EULER_ORDERS);
const lim = Math.PI - 1e-9;

describe('EULER_ORDERS', () => {
  it('lists the six Tait–Bryan orders', () => {
    expect([...EULER_ORDERS]).toEqual(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
  });
});

describe('fromEuler', () => {
  it('with a single non-zero angle is a turn about that axis', () => {
    for (const order of EULER_ORDERS) {
      const axes: Record<string, Vec3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
      for (let slot = 0; slot < 3; slot++) {
        const angles: [number, number, number] = [0, 0, 0];
        angles[slot] = 0.7;
        expectSameRotation(fromEuler(angles, order), fromAxisAngle(axes[order[slot] as string] as Vec3, 0.7), 1e-15, `${order} slot ${slot}`);
      }
    }
  });
  it('is a unit quaternion', () => {
    fc.assert(
      fc.property(real(-10, 10), real(-10, 10), real(-10, 10), orderArb, (a, b, c, order) => {
        expectNear(Math.hypot(...fromEuler([a, b, c], order)), 1, 1e-15, '|q|');
      }),
      { numRuns: 1000 },
    );
  });
});

describe('toEuler', () => {
  describe('away from gimbal lock', () => {
    it('round-trips fromEuler for all six orders', () => {
      fc.assert(
        fc.property(real(-lim, lim), real(-1.5, 1.5), real(-lim, lim), orderArb, (a, b, c, order) => {
          expectAnglesClose(toEuler(fromEuler([a, b, c], order), order), [a, b, c], 1e-12, `toEuler(fromEuler) ${order}`);
        }),
        { numRuns: 2000 },
      );
    });
    it('fromEuler(toEuler(q)) is q for random q', () => {
      fc.assert(
        fc.property(unitQuatArb(), orderArb, (q, order) => {
          expectSameRotation(fromEuler(toEuler(q, order), order), q, 1e-14, `round trip ${order}`);
        }),
        { numRuns: 2000 },
      );
    });
    it('gives −q the same angles as q (mod 2π)', () => {
      fc.assert(
        fc.property(unitQuatArb(), orderArb, (q, order) => {
          fc.pre(!gimbalLock(q, order, 1e-6).locked);
          expectAnglesClose(toEuler([-q[0], -q[1], -q[2], -q[3]], order), toEuler(q, order), 1e-9, `−q ${order}`);
        }),
        { numRuns: 1000 },
      );
    });
  });

  describe('at gimbal lock (middle angle ±90°)', () => {
    it('is finite, puts the middle at ±π/2, sets c = 0, and fromEuler(toEuler(q)) = q', () => {
      fc.assert(
        fc.property(real(-lim, lim), fc.constantFrom(1, -1), real(-lim, lim), orderArb, (a, sign, c, order) => {
          const q = fromEuler([a, (sign * Math.PI) / 2, c], order);
          const e = toEuler(q, order);
          expect(e.every(Number.isFinite)).toBe(true);
          expect(e[1]).toBe((sign * Math.PI) / 2);
          expect(e[2]).toBe(0);
          expectSameRotation(fromEuler(e, order), q, 1e-14, `lock ${order}`);
        }),
        { numRuns: 2000 },
      );
    });
    it('keeps only a ± c: XYZ with b = +90° depends on a + c', () => {
      const q1 = fromEuler([0.5, Math.PI / 2, 0.25], 'XYZ');
      const q2 = fromEuler([0.75, Math.PI / 2, 0], 'XYZ');
      expectSameRotation(q1, q2, 1e-15, 'same a + c');
      expectAnglesClose(toEuler(q1, 'XYZ'), [0.75, Math.PI / 2, 0], 1e-14, 'a = a + c, c = 0');
      const q3 = fromEuler([0.5, -Math.PI / 2, 0.25], 'XYZ');
      expectAnglesClose(toEuler(q3, 'XYZ'), [0.25, -Math.PI / 2, 0], 1e-14, 'b = −90°: a = a − c');
    });
  });

  describe('near gimbal lock', () => {
    it('stays consistent: fromEuler(toEuler(q)) = q', () => {
      fc.assert(
        fc.property(real(-lim, lim), fc.constantFrom(1, -1), real(-lim, lim), fc.constantFrom(1e-15, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4), orderArb,
          (a, sign, c, eps, order) => {
            const q = fromEuler([a, sign * (Math.PI / 2 - eps), c], order);
            const e = toEuler(q, order);
            expect(e.every(Number.isFinite)).toBe(true);
            expectSameRotation(fromEuler(e, order), q, 1e-14, `near lock ${order}, eps ${eps}`);
          }),
        { numRuns: 2000 },
      );
    });
  });

  it('agrees with composing elemental rotations (ZYX: yaw, pitch, roll)', () => {
    const q = multiply(multiply(fromAxisAngle([0, 0, 1], 0.3), fromAxisAngle([0, 1, 0], -0.2)), fromAxisAngle([1, 0, 0], 0.1));
    expectAnglesClose(toEuler(q, 'ZYX'), [0.3, -0.2, 0.1], 1e-15, 'ZYX');
  });
});

describe('gimbalLock', () => {
  it('closeness is |sin(middle)| for every order', () => {
    fc.assert(
      fc.property(real(-3, 3), real(-1.5707, 1.5707), real(-3, 3), orderArb, (a, b, c, order) => {
        const g = gimbalLock(fromEuler([a, b, c], order), order);
        expectNear(g.closeness, Math.abs(Math.sin(b)), 1e-14, 'closeness');
        expect(g.locked).toBe(Math.abs(Math.sin(b)) >= 1 - 1e-9);
      }),
      { numRuns: 1000 },
    );
  });
  describe('at 90°', () => {
    it('is locked with closeness 1', () => {
      for (const order of EULER_ORDERS) {
        const g = gimbalLock(fromEuler([0.2, Math.PI / 2, -0.4], order), order);
        expect(g.locked).toBe(true);
        expectNear(g.closeness, 1, 1e-15, order);
      }
    });
  });
  it('honours the tolerance argument', () => {
    const q = fromEuler([0, Math.PI / 2 - 0.01, 0], 'YXZ');
    expect(gimbalLock(q, 'YXZ').locked).toBe(false);
    expect(gimbalLock(q, 'YXZ', 1e-3).locked).toBe(true);
  });
  it('depends on the order: a 90° pitch locks XYZ but not YXZ', () => {
    const q = fromEuler([0, Math.PI / 2, 0], 'XYZ');
    expect(gimbalLock(q, 'XYZ').locked).toBe(true);
    expect(gimbalLock(q, 'YXZ').locked).toBe(false);
  });
});

describe('bad input to fromEuler, toEuler, gimbalLock', () => {
  it('reject an unknown order, naming it', () => {
    throwsWith(() => fromEuler([0, 0, 0], bad('xyz')), RangeError, 'fromEuler: order must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX, got "xyz"');
    throwsWith(() => toEuler([1, 0, 0, 0], bad('XYX')), RangeError, 'toEuler: order must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX, got "XYX"');
    throwsWith(() => gimbalLock([1, 0, 0, 0], bad(42)), TypeError, 'gimbalLock: order must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX, got 42 (number)');
    throwsWith(() => fromEuler([0, 0, 0], bad('toString')), RangeError, 'got "toString"');
  });
  it('reject non-finite angles and the zero quaternion', () => {
    throwsWith(() => fromEuler([0, Number.NaN, 0], 'XYZ'), RangeError, 'fromEuler: angles must have finite components, got [0,NaN,0]');
    throwsWith(() => toEuler([0, 0, 0, 0], 'XYZ'), RangeError, 'toEuler: q must be a non-zero quaternion, got [0,0,0,0]');
    throwsWith(() => gimbalLock([1, 0, 0, 0], 'XYZ', -1), RangeError, 'gimbalLock: tol must be in [0, 1], got -1');
  });
});
