// Responsibility: tests of index.ts, the module's entry point: proves each convention pinned in its header, one
// describe per convention.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  EULER_ORDERS, IDENTITY, UNIT_I, UNIT_J, UNIT_K, conjugate, degToRad, equals, fromAxisAngle, fromEuler, gimbalLock,
  multiply, multiplyMat3Vec3, quat, rotateVector, sameRotation, sandwich, scalarPart, toAxisAngle, toEuler, toMatrix3,
  transpose4, axisAngleMatrix4, vectorPart,
} from '../../../src/math/index.ts';
import type { EulerOrder, Quat, Vec3 } from '../../../src/math/index.ts';
import { expectClose, expectSameRotation, real, unitQuatArb, vec3Arb } from './helpers.ts';

const AXIS: Record<string, Vec3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

describe('convention 1: scalar first, Q = q0 + q1 i + q2 j + q3 k', () => {
  it('quat(q0, q1, q2, q3) stores the scalar at index 0', () => {
    const q = quat(1, 2, 3, 4);
    expect(q).toEqual([1, 2, 3, 4]);
    expect(scalarPart(q)).toBe(1);
    expect(vectorPart(q)).toEqual([2, 3, 4]);
  });
  it('the units are i = [0,1,0,0], j = [0,0,1,0], k = [0,0,0,1]', () => {
    expect(UNIT_I).toEqual([0, 1, 0, 0]);
    expect(UNIT_J).toEqual([0, 0, 1, 0]);
    expect(UNIT_K).toEqual([0, 0, 0, 1]);
    expect(IDENTITY).toEqual([1, 0, 0, 0]);
  });
  it("is three.js's (x, y, z, w) read as [w, x, y, z]", () => {
    const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), 1);
    expectClose(fromAxisAngle([0, 0, 1], 1), [t.w, t.x, t.y, t.z], 1e-15, 'fromAxisAngle vs three');
  });
});

describe('convention 2: multiply(p, q) = PQ, apply Q first', () => {
  it('ij = k (and not −k)', () => {
    expect(multiply(UNIT_I, UNIT_J)).toEqual([0, 0, 0, 1]);
  });
  it('rotateVector(PQ, v) = rotateVector(P, rotateVector(Q, v))', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), vec3Arb(), (p, q, v) => {
        expectClose(rotateVector(multiply(p, q), v), rotateVector(p, rotateVector(q, v)), 1e-13, 'composed rotation');
      }),
      { numRuns: 500 },
    );
  });
  it('qz·qx turns y about x first (y → z), qx·qz about z first (y → −x)', () => {
    const qx = fromAxisAngle([1, 0, 0], Math.PI / 2);
    const qz = fromAxisAngle([0, 0, 1], Math.PI / 2);
    expectClose(rotateVector(multiply(qz, qx), [0, 1, 0]), [0, 0, 1], 1e-15, 'qz·qx applied to y');
    expectClose(rotateVector(multiply(qx, qz), [0, 1, 0]), [-1, 0, 0], 1e-15, 'qx·qz applied to y');
  });
});

describe('convention 3: active, right-handed, counter-clockwise rotations', () => {
  it('fromAxisAngle(z, +90°) takes x to y', () => {
    expectClose(rotateVector(fromAxisAngle([0, 0, 1], Math.PI / 2), [1, 0, 0]), [0, 1, 0], 1e-15, 'x → y');
  });
  it('fromAxisAngle(axis, θ) = cos(θ/2) + u sin(θ/2) with u normalised', () => {
    expectClose(fromAxisAngle([0, 3, 0], 1), [Math.cos(0.5), 0, Math.sin(0.5), 0], 1e-15, 'half-angle encoding');
  });
  it('rotateVector(q, v) is the vector part of Q v Q*, and Q* v Q turns the other way', () => {
    const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
    expectClose(sandwich(q, [1, 0, 0]), [0, 1, 0], 1e-15, 'Q v Q*');
    expectClose(sandwich(conjugate(q), [1, 0, 0]), [0, -1, 0], 1e-15, 'Q* v Q');
  });
});

describe('convention 4: row-major matrices acting on column vectors', () => {
  it('toMatrix3 of +90° about z is [0 −1 0; 1 0 0; 0 0 1] row by row', () => {
    expectClose(toMatrix3(fromAxisAngle([0, 0, 1], Math.PI / 2)), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-15, 'Rz(90°)');
  });
  it('toMatrix3(q) · v = rotateVector(q, v)', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), (q, v) => {
        expectClose(multiplyMat3Vec3(toMatrix3(q), v), rotateVector(q, v), 1e-14, 'M·v');
      }),
      { numRuns: 500 },
    );
  });
  it('three.js elements (column-major) are the transpose: transpose4 converts', () => {
    const m = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(0, 0, 1), Math.PI / 2);
    expectClose(transpose4(axisAngleMatrix4([0, 0, 1], Math.PI / 2)), m.elements, 1e-15, 'column-major');
    expect(m.elements[1]).toBeCloseTo(1, 15);
  });
});

describe('convention 5: radians', () => {
  it('fromAxisAngle(x, π) is a half turn; degToRad(180) = π', () => {
    expect(degToRad(180)).toBe(Math.PI);
    expectClose(rotateVector(fromAxisAngle([1, 0, 0], Math.PI), [0, 1, 0]), [0, -1, 0], 1e-15, 'half turn');
  });
});

describe('convention 6: Euler orders are intrinsic, q = qA(a) qB(b) qC(c)', () => {
  for (const order of EULER_ORDERS) {
    it(`${order}: fromEuler([a,b,c]) = q${order[0]}(a)·q${order[1]}(b)·q${order[2]}(c), as THREE.Euler`, () => {
      fc.assert(
        fc.property(real(-3, 3), real(-1.5, 1.5), real(-3, 3), (a, b, c) => {
          const axes = order.split('').map((l) => AXIS[l] as Vec3);
          const expected = multiply(
            multiply(fromAxisAngle(axes[0] as Vec3, a), fromAxisAngle(axes[1] as Vec3, b)),
            fromAxisAngle(axes[2] as Vec3, c),
          );
          const got = fromEuler([a, b, c], order);
          expectClose(got, expected, 1e-15, `fromEuler ${order}`);
          const byLetter: Record<string, number> = {};
          byLetter[order[0] as string] = a;
          byLetter[order[1] as string] = b;
          byLetter[order[2] as string] = c;
          const t = new THREE.Quaternion().setFromEuler(
            new THREE.Euler(byLetter['X'], byLetter['Y'], byLetter['Z'], order),
          );
          expectClose(got, [t.w, t.x, t.y, t.z], 1e-15, `three ${order}`);
        }),
        { numRuns: 200 },
      );
    });
  }
  it('toEuler ranges: a, c ∈ (−π, π], b ∈ [−π/2, π/2]; c = 0 at lock', () => {
    fc.assert(
      fc.property(unitQuatArb(), fc.constantFrom<EulerOrder>(...EULER_ORDERS), (q, order) => {
        const [a, b, c] = toEuler(q, order);
        expect(a).toBeGreaterThan(-Math.PI - 1e-15);
        expect(a).toBeLessThanOrEqual(Math.PI);
        expect(c).toBeGreaterThan(-Math.PI - 1e-15);
        expect(c).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(b)).toBeLessThanOrEqual(Math.PI / 2);
      }),
      { numRuns: 500 },
    );
    expect(toEuler(fromEuler([0.3, Math.PI / 2, 0.2], 'XYZ'), 'XYZ')[2]).toBe(0);
  });
  it('gimbalLock returns { locked, closeness = |sin b| }', () => {
    expect(gimbalLock(fromEuler([0.1, 0.5, 0.2], 'ZYX'), 'ZYX')).toEqual({ locked: false, closeness: expect.closeTo(Math.sin(0.5), 15) as unknown });
    expect(gimbalLock(fromEuler([0.1, -Math.PI / 2, 0.2], 'ZYX'), 'ZYX')).toEqual({ locked: true, closeness: expect.closeTo(1, 15) as unknown });
  });
});

describe('convention 7: toAxisAngle has q0 ≥ 0, angle ∈ [0, π]', () => {
  it('a 270° turn about z comes back as 90° about −z', () => {
    const { axis, angle } = toAxisAngle(fromAxisAngle([0, 0, 1], 1.5 * Math.PI));
    expectClose(axis, [0, 0, -1], 1e-15, 'axis');
    expect(angle).toBeCloseTo(Math.PI / 2, 14);
  });
  it('identity gives axis [1,0,0] and angle 0', () => {
    expect(toAxisAngle(IDENTITY)).toEqual({ axis: [1, 0, 0], angle: 0 });
    expect(toAxisAngle([-1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
  });
});

describe('convention 8: equals is componentwise, sameRotation also accepts −q', () => {
  it('q and −q', () => {
    const q: Quat = fromAxisAngle([1, 2, 3], 0.7);
    const m: Quat = [-q[0], -q[1], -q[2], -q[3]];
    expect(equals(q, m, 1e-12)).toBe(false);
    expect(sameRotation(q, m, 1e-12)).toBe(true);
    expectSameRotation(q, m, 1e-15);
  });
});

describe('convention 9: optional last out argument, filled and returned', () => {
  it('accepts number[], Float64Array and Float32Array and returns the same object', () => {
    for (const out of [[0, 0, 0, 0], new Float64Array(4), new Float32Array(4)]) {
      const r = multiply(UNIT_I, UNIT_J, out);
      expect(r).toBe(out);
      expect(Array.from(r)).toEqual([0, 0, 0, 1]);
    }
  });
  it('without out a new array is returned each call', () => {
    expect(multiply(UNIT_I, UNIT_J)).not.toBe(multiply(UNIT_I, UNIT_J));
  });
});

describe('convention 10: bad input throws RangeError / TypeError naming argument and value', () => {
  it('fromAxisAngle with a zero axis', () => {
    expect(() => fromAxisAngle([0, 0, 0], 1)).toThrow(new RangeError('fromAxisAngle: axis must be a non-zero finite vector, got [0,0,0]'));
  });
  it('quat with a string', () => {
    expect(() => quat('1' as unknown as number, 0, 0, 0)).toThrow(TypeError);
  });
});
