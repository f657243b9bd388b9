// Responsibility: tests of rotation.ts, quaternions as rotation operators (paper §3–§5): the §4 example, eq. 1,
// eq. 10–11, matrices, axis–angle, and bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  IDENTITY, axisAngleMatrix, axisAngleMatrix4, conjugate, cross, determinant3, dot3, fromAxisAngle, fromMatrix3,
  identity3, length3, mat3ToMat4, multiply, multiplyMat3, multiplyMat3Vec3, negate, normSquared, rotateVector,
  sameRotation, sandwich, sandwichMatrix3, sandwichQuat, scale, scale3, toAxisAngle, toMatrix3, transpose3,
} from '../../../src/math/index.ts';
import type { Mat3, Quat, Vec3 } from '../../../src/math/index.ts';
import {
  angleArb, bad, expectClose, expectNear, expectSameRotation, hypot3, nonZeroQuatArb, nonZeroVec3Arb, real, throwsWith,
  unitQuatArb, unitVec3Arb, vec3Arb,
} from './helpers.ts';

const S = Math.SQRT1_2;

describe('the §4 worked example: u = i, paper θ = 45° (a 90° turn), v = j', () => {
  const q = fromAxisAngle([1, 0, 0], Math.PI / 2);
  it("fromAxisAngle(i, 90°) is the paper's cos 45° + i sin 45° = √2/2 + i √2/2", () => {
    expectClose(q, [S, S, 0, 0], 1e-15, 'Q');
    expectClose(conjugate(q), [S, -S, 0, 0], 1e-15, 'Q* (eq. 9)');
  });
  it('the first product Q (0 + j) = j √2/2 + k √2/2, as printed', () => {
    expectClose(multiply(q, [0, 0, 1, 0]), [0, 0, S, S], 1e-15, 'Q v');
  });
  it('Q v Q* = k via sandwich (two Hamilton products)', () => {
    expectClose(sandwichQuat(q, [0, 1, 0]), [0, 0, 0, 1], 1e-15, 'Q v Q*, scalar part included');
    expectClose(sandwich(q, [0, 1, 0]), [0, 0, 1], 1e-15, 'sandwich');
  });
  it('rotateVector and toMatrix3 also take j to k', () => {
    expectClose(rotateVector(q, [0, 1, 0]), [0, 0, 1], 1e-15, 'rotateVector');
    expectClose(multiplyMat3Vec3(toMatrix3(q), [0, 1, 0]), [0, 0, 1], 1e-15, 'toMatrix3 · j');
  });
  it('Q* v Q turns the other way: j → −k', () => {
    expectClose(sandwich(conjugate(q), [0, 1, 0]), [0, 0, -1], 1e-15, 'Q* v Q');
    expectClose(multiplyMat3Vec3(transpose3(toMatrix3(q)), [0, 1, 0]), [0, 0, -1], 1e-15, 'Qᵗ v');
  });
});

describe('sandwich (§3 operator, eq. 10)', () => {
  it('has a zero real part for every Q and v (§3: R = Q*)', () => {
    fc.assert(
      fc.property(nonZeroQuatArb(), vec3Arb(), (q, v) => {
        const r = sandwichQuat(q, v);
        expectNear(r[0] / (normSquared(q) * Math.max(1, hypot3(v))), 0, 1e-14, 'scalar part of Q v Q*');
      }),
      { numRuns: 1000 },
    );
  });
  it('equals rotateVector for unit Q', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), (q, v) => {
        expectClose(sandwich(q, v), rotateVector(q, v), 1e-13, 'sandwich vs rotateVector');
      }),
      { numRuns: 2000 },
    );
  });
  describe('with a non-unit Q', () => {
    it('scales the length by N(Q)² and rotates like normalize(Q)', () => {
      fc.assert(
        fc.property(unitQuatArb(), real(0.1, 5), vec3Arb(), (u, k, v) => {
          const q = scale(u, k);
          const w = sandwich(q, v);
          expectNear(length3(w), normSquared(q) * length3(v), 1e-12, '|Q v Q*|');
          expectClose(w, scale3(rotateVector(u, v), k * k), 1e-12, 'Q v Q* = N² · rotation');
        }),
        { numRuns: 2000 },
      );
    });
    it('sandwichMatrix3(Q) · v = sandwich(Q, v) = N(Q)² · toMatrix3(Q/N) v', () => {
      fc.assert(
        fc.property(nonZeroQuatArb(), vec3Arb(), (q, v) => {
          expectClose(multiplyMat3Vec3(sandwichMatrix3(q), v), sandwich(q, v), 1e-12, 'matrix of the sandwich');
        }),
        { numRuns: 1000 },
      );
      expectClose(sandwichMatrix3([2, 0, 0, 0]), [4, 0, 0, 0, 4, 0, 0, 0, 4], 0, 'N² I for a real Q');
    });
  });
});

describe('rotateVector', () => {
  it('preserves lengths and dot products (angles)', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), vec3Arb(), (q, a, b) => {
        const ra = rotateVector(q, a), rb = rotateVector(q, b);
        expectNear(length3(ra), length3(a), 1e-14, '|q a q*|');
        expectNear(dot3(ra, rb), dot3(a, b), 1e-13, 'dot product');
        expectClose(cross(ra, rb), rotateVector(q, cross(a, b)), 1e-12, 'handedness: R(a×b) = Ra × Rb');
      }),
      { numRuns: 2000 },
    );
  });
  it('q and −q rotate alike', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), (q, v) => {
        expectClose(rotateVector(negate(q), v), rotateVector(q, v), 1e-14, '−q');
      }),
      { numRuns: 2000 },
    );
  });
  it('matches eq. 11: w = v(2q0² − 1) + 2(q⃗·v)q⃗ − 2q0(v × q⃗)', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), (q, v) => {
        const qv: Vec3 = [q[1], q[2], q[3]];
        const a = 2 * q[0] * q[0] - 1, b = 2 * dot3(qv, v), c = cross(v, qv);
        const w = [0, 1, 2].map((i) => a * (v[i] as number) + b * (qv[i] as number) - 2 * q[0] * (c[i] as number));
        expectClose(rotateVector(q, v), w, 1e-13, 'eq. 11');
      }),
      { numRuns: 2000 },
    );
  });
  it('fixes the axis and turns a perpendicular vector by the angle', () => {
    fc.assert(
      fc.property(unitVec3Arb(), angleArb(), (u, theta) => {
        const q = fromAxisAngle(u, theta);
        expectClose(rotateVector(q, u), u, 1e-14, 'axis is fixed');
        const p = cross(u, Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]);
        const r = rotateVector(q, p);
        const c = cross(p, r);
        expectNear(Math.atan2(dot3(c, u), dot3(p, r)), Math.atan2(Math.sin(theta), Math.cos(theta)), 1e-12, 'signed angle, CCW');
      }),
      { numRuns: 2000 },
    );
  });
});

describe('toMatrix3 (eq. 11 matrix, corrected)', () => {
  it('toMatrix3(q) · v = rotateVector(q, v)', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec3Arb(), (q, v) => {
        expectClose(multiplyMat3Vec3(toMatrix3(q), v), rotateVector(q, v), 1e-13, 'M v');
      }),
      { numRuns: 2000 },
    );
  });
  it('is orthonormal with determinant +1', () => {
    fc.assert(
      fc.property(unitQuatArb(), (q) => {
        const m = toMatrix3(q);
        expectClose(multiplyMat3(m, transpose3(m)), identity3(), 1e-14, 'M Mᵀ');
        expectNear(determinant3(m), 1, 1e-14, 'det M');
      }),
      { numRuns: 1000 },
    );
  });
  it("equals the corrected final matrix of §5 (2q0² − 1 + 2q1², …; row 1, column 3 = 2q1q3 + 2q0q2)", () => {
    fc.assert(
      fc.property(unitQuatArb(), ([q0, q1, q2, q3]) => {
        const d = 2 * q0 * q0 - 1;
        const paperCorrected = [
          d + 2 * q1 * q1, 2 * q1 * q2 - 2 * q0 * q3, 2 * q1 * q3 + 2 * q0 * q2,
          2 * q1 * q2 + 2 * q0 * q3, d + 2 * q2 * q2, 2 * q2 * q3 - 2 * q0 * q1,
          2 * q1 * q3 - 2 * q0 * q2, 2 * q2 * q3 + 2 * q0 * q1, d + 2 * q3 * q3,
        ];
        expectClose(toMatrix3([q0, q1, q2, q3]), paperCorrected, 1e-14, 'eq. 11 matrix');
      }),
      { numRuns: 1000 },
    );
  });
  it('composes like the product: toMatrix3(pq) = toMatrix3(p) toMatrix3(q)', () => {
    fc.assert(
      fc.property(unitQuatArb(), unitQuatArb(), (p, q) => {
        expectClose(toMatrix3(multiply(p, q)), multiplyMat3(toMatrix3(p), toMatrix3(q)), 1e-14, 'M(pq)');
      }),
      { numRuns: 1000 },
    );
  });
});

describe('axisAngleMatrix (eq. 1, corrected)', () => {
  it('equals toMatrix3(fromAxisAngle(axis, angle)) (eq. 1 = eq. 11)', () => {
    fc.assert(
      fc.property(nonZeroVec3Arb(), angleArb(), (axis, angle) => {
        expectClose(axisAngleMatrix(axis, angle), toMatrix3(fromAxisAngle(axis, angle)), 1e-14, 'eq. 1 vs eq. 11');
      }),
      { numRuns: 2000 },
    );
  });
  it('is counter-clockwise: Rz(+90°) takes x to y', () => {
    expectClose(multiplyMat3Vec3(axisAngleMatrix([0, 0, 1], Math.PI / 2), [1, 0, 0]), [0, 1, 0], 1e-16, 'x → y');
  });
  it('axisAngleMatrix4 is the homogeneous form with last row 0 0 0 1', () => {
    fc.assert(
      fc.property(nonZeroVec3Arb(), angleArb(), (axis, angle) => {
        const m4 = axisAngleMatrix4(axis, angle);
        expect(m4).toEqual(mat3ToMat4(axisAngleMatrix(axis, angle)));
        expect(m4.slice(12)).toEqual([0, 0, 0, 1]);
        expect([m4[3], m4[7], m4[11]]).toEqual([0, 0, 0]);
      }),
      { numRuns: 500 },
    );
  });
});

describe('fromMatrix3', () => {
  it('round-trips toMatrix3 (sameRotation) and returns q0 ≥ 0', () => {
    fc.assert(
      fc.property(unitQuatArb(), (q) => {
        const r = fromMatrix3(toMatrix3(q));
        expectSameRotation(r, q, 1e-14, 'fromMatrix3(toMatrix3(q))');
        expect(r[0]).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 2000 },
    );
  });
  describe('at 180°', () => {
    it('recovers a half turn about random axes', () => {
      fc.assert(
        fc.property(unitVec3Arb(), (u) => {
          const m = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => 2 * (u[r] as number) * (u[c] as number) - (r === c ? 1 : 0))) as unknown as Mat3;
          const q = fromMatrix3(m);
          expectSameRotation(q, [0, u[0], u[1], u[2]], 1e-14, 'half turn from 2uuᵀ − I');
          expect(q[0]).toBe(0);
          expectSameRotation(fromMatrix3(axisAngleMatrix(u, Math.PI)), fromAxisAngle(u, Math.PI), 1e-14, 'eq. 1 at π');
        }),
        { numRuns: 2000 },
      );
    });
    it('about the coordinate axes', () => {
      expectClose(fromMatrix3([1, 0, 0, 0, -1, 0, 0, 0, -1]), [0, 1, 0, 0], 0, 'x');
      expectClose(fromMatrix3([-1, 0, 0, 0, 1, 0, 0, 0, -1]), [0, 0, 1, 0], 0, 'y');
      expectClose(fromMatrix3([-1, 0, 0, 0, -1, 0, 0, 0, 1]), [0, 0, 0, 1], 0, 'z');
    });
  });
  describe('near 0° and near 180°', () => {
    it('stays accurate', () => {
      fc.assert(
        fc.property(unitVec3Arb(), real(-1e-6, 1e-6), (u, eps) => {
          for (const angle of [eps, Math.PI - eps]) {
            const q = fromAxisAngle(u, angle);
            expectSameRotation(fromMatrix3(toMatrix3(q)), q, 1e-14, `angle ${angle}`);
          }
        }),
        { numRuns: 1000 },
      );
    });
  });
  it('of the identity is the identity', () => {
    expect(fromMatrix3(identity3())).toEqual(IDENTITY);
  });
});

describe('toAxisAngle', () => {
  it('round-trips fromAxisAngle with angle ∈ [0, π]', () => {
    fc.assert(
      fc.property(unitQuatArb(), (q) => {
        const { axis, angle } = toAxisAngle(q);
        expect(angle).toBeGreaterThanOrEqual(0);
        expect(angle).toBeLessThanOrEqual(Math.PI);
        expectNear(hypot3(axis), 1, 1e-15, '|axis|');
        expectSameRotation(fromAxisAngle(axis, angle), q, 1e-14, 'fromAxisAngle(toAxisAngle(q))');
      }),
      { numRuns: 2000 },
    );
  });
  describe('near 0', () => {
    it('recovers tiny angles to full relative precision', () => {
      fc.assert(
        fc.property(unitVec3Arb(), real(1e-12, 1e-6), (u, angle) => {
          const r = toAxisAngle(fromAxisAngle(u, angle));
          expectNear(r.angle / angle, 1, 1e-14, 'relative angle');
          expectClose(r.axis, u, 1e-12, 'axis');
        }),
        { numRuns: 1000 },
      );
    });
  });
  describe('near π', () => {
    it('recovers angles just below π and π itself', () => {
      fc.assert(
        fc.property(unitVec3Arb(), real(0, 1e-6), (u, eps) => {
          const r = toAxisAngle(fromAxisAngle(u, Math.PI - eps));
          expectNear(r.angle, Math.PI - eps, 1e-15, 'angle');
          expectClose(r.axis, u, 1e-15, 'axis');
        }),
        { numRuns: 1000 },
      );
    });
  });
  it('normalises a non-unit q first', () => {
    const r = toAxisAngle(scale(fromAxisAngle([0, 1, 0], 1), 7));
    expectNear(r.angle, 1, 1e-15, 'angle');
    expectClose(r.axis, [0, 1, 0], 1e-15, 'axis');
  });
  it('fills an { axis, angle } out object', () => {
    const out = { axis: new Float64Array(3), angle: 0 };
    expect(toAxisAngle(fromAxisAngle([0, 0, 2], 1), out)).toBe(out);
    expectClose([...out.axis, out.angle], [0, 0, 1, 1], 1e-15, 'axis and angle');
  });
});

describe('sameRotation of composed rotations', () => {
  it('fromAxisAngle(u, a) fromAxisAngle(u, b) = fromAxisAngle(u, a + b)', () => {
    fc.assert(
      fc.property(nonZeroVec3Arb(), angleArb(), angleArb(), (u, a, b) => {
        expect(sameRotation(multiply(fromAxisAngle(u, a), fromAxisAngle(u, b)), fromAxisAngle(u, a + b), 1e-14)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('bad input', () => {
  describe('fromAxisAngle', () => {
    it('rejects a zero axis', () => {
      throwsWith(() => fromAxisAngle([0, 0, 0], 1), RangeError, 'fromAxisAngle: axis must be a non-zero finite vector, got [0,0,0]');
    });
    it('rejects a non-finite axis', () => {
      throwsWith(() => fromAxisAngle([Number.NaN, 0, 1], 1), RangeError, 'fromAxisAngle: axis must be a non-zero finite vector, got [NaN,0,1]');
      throwsWith(() => fromAxisAngle([Infinity, 0, 0], 1), RangeError, 'got [Infinity,0,0]');
    });
    it('rejects a non-finite angle and a wrong-length axis', () => {
      throwsWith(() => fromAxisAngle([0, 0, 1], Number.NaN), RangeError, 'fromAxisAngle: angle must be a finite number, got NaN');
      throwsWith(() => fromAxisAngle(bad<Vec3>([0, 1]), 1), TypeError, 'fromAxisAngle: axis must be an array of 3 numbers, got [0,1]');
    });
  });

  describe('axisAngleMatrix', () => {
    it('rejects a zero axis', () => {
      throwsWith(() => axisAngleMatrix([0, 0, 0], 1), RangeError, 'axisAngleMatrix: axis must be a non-zero finite vector, got [0,0,0]');
      throwsWith(() => axisAngleMatrix4([0, 0, 0], 1), RangeError, 'axisAngleMatrix: axis must be a non-zero finite vector');
    });
  });

  describe('rotateVector (an unvalidated hot path, see src/math/index.ts convention 10)', () => {
    it('propagates NaN instead of throwing, by design', () => {
      expect(rotateVector([1, 0, 0, 0], [0, Number.NaN, 0])[1]).toBeNaN();
    });
  });

  describe('toMatrix3', () => {
    it('names the non-finite argument', () => {
      throwsWith(() => toMatrix3([1, Number.NaN, 0, 0]), RangeError, 'toMatrix3: q must have finite components, got [1,NaN,0,0]');
    });
  });

  describe('sandwich', () => {
    it('names the non-finite argument', () => {
      throwsWith(() => sandwich([1, 0, 0, 0], [0, 0, Number.NaN]), RangeError, 'sandwich: v must have finite components, got [0,0,NaN]');
      throwsWith(() => sandwich(bad<Quat>(null), [0, 0, 1]), TypeError, 'sandwich: q must be an array of 4 numbers, got null');
    });
  });

  describe('fromMatrix3', () => {
    it('rejects non-finite entries', () => {
      throwsWith(() => fromMatrix3([1, 0, 0, 0, 1, 0, 0, 0, Number.NaN]), RangeError, 'fromMatrix3: m must have finite components, got [1,0,0,0,1,0,0,0,NaN]');
    });
    it('rejects a scaled matrix and a reflection', () => {
      throwsWith(() => fromMatrix3([2, 0, 0, 0, 2, 0, 0, 0, 2]), RangeError, 'fromMatrix3: m must be a rotation matrix (orthonormal, det +1');
      throwsWith(() => fromMatrix3([1, 0, 0, 0, 1, 0, 0, 0, -1]), RangeError, /got \[1,0,0,0,1,0,0,0,-1\] .*det -1/);
    });
  });

  describe('toAxisAngle', () => {
    it('rejects the zero quaternion', () => {
      throwsWith(() => toAxisAngle([0, 0, 0, 0]), RangeError, 'toAxisAngle: q must be a non-zero quaternion, got [0,0,0,0]');
    });
  });
});
