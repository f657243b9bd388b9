// Responsibility: tests of quat.ts, the quaternion algebra of the paper's §2 (eq. 3–8 and §2.2): worked examples,
// properties, and bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  IDENTITY, UNIT_I, UNIT_J, UNIT_K, add, conjugate, cross, dot, dot3, equals, inverse, multiply, negate, norm,
  normSquared, normalize, pure, quat, sameRotation, scalarPart, scale, sub, vectorPart,
} from '../../../src/math/index.ts';
import type { Quat } from '../../../src/math/index.ts';
import {
  bad, expectClose, expectNear, hypot4, nonZeroQuatArb, quatArb, real, throwsWith, unitQuatArb, vec3Arb,
} from './helpers.ts';

const ONE: Quat = IDENTITY;
const I = UNIT_I, J = UNIT_J, K = UNIT_K;
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

describe('add (eq. 3)', () => {
  it('adds componentwise: (1 + 2i + 3j + 4k) + (5 − i + 0j + 2k) = 6 + i + 3j + 6k', () => {
    expect(add([1, 2, 3, 4], [5, -1, 0, 2])).toEqual([6, 1, 3, 6]);
  });
  it('is commutative and associative', () => {
    fc.assert(
      fc.property(quatArb(), quatArb(), quatArb(), (p, q, r) => {
        expect(add(p, q)).toEqual(add(q, p));
        expectClose(add(add(p, q), r), add(p, add(q, r)), 1e-14, '(p+q)+r vs p+(q+r)');
      }),
      { numRuns: 1000 },
    );
  });
  it('sub is add of the negation, scale multiplies every component', () => {
    fc.assert(
      fc.property(quatArb(), quatArb(), real(-5, 5), (p, q, s) => {
        expect(sub(p, q)).toEqual(add(p, negate(q)));
        expect(scale(p, s)).toEqual([p[0] * s, p[1] * s, p[2] * s, p[3] * s]);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('multiply', () => {
  describe('the i, j, k table (eq. 4)', () => {
    const units: Record<string, Quat> = { '1': ONE, i: I, j: J, k: K };
    const table: Record<string, Record<string, Quat>> = {
      '1': { '1': ONE, i: I, j: J, k: K },
      i: { '1': I, i: neg(ONE), j: K, k: neg(J) },
      j: { '1': J, i: neg(K), j: neg(ONE), k: I },
      k: { '1': K, i: J, j: neg(I), k: neg(ONE) },
    };
    for (const a of Object.keys(table)) {
      for (const b of Object.keys(table)) {
        it(`${a}·${b} = ${fmtUnit(table[a]?.[b] as Quat)}`, () => {
          expectClose(multiply(units[a] as Quat, units[b] as Quat), (table[a] as Record<string, Quat>)[b] as Quat, 0, `${a}·${b}`);
        });
      }
    }
    it('ij = k but ji = −k (not commutative)', () => {
      expectClose(multiply(I, J), K, 0, 'ij');
      expectClose(multiply(J, I), [0, 0, 0, -1], 0, 'ji');
    });
    it('i² = j² = k² = ijk = −1', () => {
      expectClose(multiply(I, I), [-1, 0, 0, 0], 0, 'i²');
      expectClose(multiply(J, J), [-1, 0, 0, 0], 0, 'j²');
      expectClose(multiply(K, K), [-1, 0, 0, 0], 0, 'k²');
      expectClose(multiply(multiply(I, J), K), [-1, 0, 0, 0], 0, '(ij)k');
      expectClose(multiply(I, multiply(J, K)), [-1, 0, 0, 0], 0, 'i(jk)');
    });
  });

  describe('eq. 6: PQ = p0q0 − p⃗·q⃗ + p0q⃗ + q0p⃗ + p⃗×q⃗', () => {
    it('matches the scalar/vector form for random P, Q', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), (p, q) => {
          const pv = vectorPart(p), qv = vectorPart(q), c = cross(pv, qv);
          const expected = [
            p[0] * q[0] - dot3(pv, qv),
            p[0] * qv[0] + q[0] * pv[0] + c[0],
            p[0] * qv[1] + q[0] * pv[1] + c[1],
            p[0] * qv[2] + q[0] * pv[2] + c[2],
          ];
          expectClose(multiply(p, q), expected, 1e-13, 'PQ');
        }),
        { numRuns: 2000 },
      );
    });
    it('a worked example: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = −60 + 12i + 30j + 24k', () => {
      expect(multiply([1, 2, 3, 4], [5, 6, 7, 8])).toEqual([-60, 12, 30, 24]);
    });
  });

  describe('properties', () => {
    it('is associative: (pq)r = p(qr)', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), quatArb(), (p, q, r) => {
          const scaleOf = hypot4(p) * hypot4(q) * hypot4(r);
          const lhs = multiply(multiply(p, q), r), rhs = multiply(p, multiply(q, r));
          expectClose(lhs.map((x) => x / Math.max(1, scaleOf)), rhs.map((x) => x / Math.max(1, scaleOf)), 1e-14, '(pq)r vs p(qr)');
        }),
        { numRuns: 2000 },
      );
    });
    it('is not commutative: pq − qp = 2 (0 + p⃗ × q⃗)', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), (p, q) => {
          const c = cross(vectorPart(p), vectorPart(q));
          expectClose(sub(multiply(p, q), multiply(q, p)), [0, 2 * c[0], 2 * c[1], 2 * c[2]], 1e-12, 'commutator');
        }),
        { numRuns: 2000 },
      );
      expect(equals(multiply([1, 2, 3, 4], [5, 6, 7, 8]), multiply([5, 6, 7, 8], [1, 2, 3, 4]))).toBe(false);
    });
    it('distributes over addition', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), quatArb(), (p, q, r) => {
          expectClose(multiply(p, add(q, r)), add(multiply(p, q), multiply(p, r)), 1e-12, 'p(q+r)');
        }),
        { numRuns: 1000 },
      );
    });
    it('N(pq) = N(p) N(q)', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), (p, q) => {
          expectNear(norm(multiply(p, q)), norm(p) * norm(q), 1e-13, 'N(pq)');
        }),
        { numRuns: 2000 },
      );
    });
    it('(pq)* = q* p*', () => {
      fc.assert(
        fc.property(quatArb(), quatArb(), (p, q) => {
          expectClose(conjugate(multiply(p, q)), multiply(conjugate(q), conjugate(p)), 1e-13, '(pq)*');
        }),
        { numRuns: 2000 },
      );
    });
    it('1 is a two-sided identity', () => {
      fc.assert(
        fc.property(quatArb(), (q) => {
          expectClose(multiply(IDENTITY, q), q, 0, '1·q');
          expectClose(multiply(q, IDENTITY), q, 0, 'q·1');
        }),
        { numRuns: 500 },
      );
    });
  });
});

describe('conjugate (eq. 7)', () => {
  it('negates the vector part: (1 + 2i + 3j + 4k)* = 1 − 2i − 3j − 4k', () => {
    expect(conjugate([1, 2, 3, 4])).toEqual([1, -2, -3, -4]);
  });
  it('is an involution and Q + Q* = 2 q0', () => {
    fc.assert(
      fc.property(quatArb(), (q) => {
        expectClose(conjugate(conjugate(q)), q, 0, 'Q**');
        expectClose(add(q, conjugate(q)), [2 * q[0], 0, 0, 0], 0, 'Q + Q*');
      }),
      { numRuns: 1000 },
    );
  });
});

describe('normSquared and norm (eq. 8)', () => {
  it('N²(1 + 2i + 3j + 4k) = 30, not 0 (ERRATA item 4)', () => {
    expect(normSquared([1, 2, 3, 4])).toBe(30);
    expect(norm([1, 2, 3, 4])).toBe(Math.sqrt(30));
  });
  it('Q*Q = QQ* = N²(Q) as a real quaternion', () => {
    fc.assert(
      fc.property(quatArb(), (q) => {
        const n2 = normSquared(q);
        expectClose(multiply(conjugate(q), q), [n2, 0, 0, 0], 1e-13, 'Q*Q');
        expectClose(multiply(q, conjugate(q)), [n2, 0, 0, 0], 1e-13, 'QQ*');
        expectNear(dot(q, q), n2, 1e-15, 'dot(q, q)');
      }),
      { numRuns: 2000 },
    );
  });
  it('does not overflow or underflow at extreme magnitudes', () => {
    expect(norm([3e200, 4e200, 0, 0])).toBeCloseTo(5e200, -186);
    expect(norm([3e-200, 4e-200, 0, 0]) / 5e-200).toBeCloseTo(1, 14);
    expect(norm([0, 0, 0, 0])).toBe(0);
  });
});

describe('inverse (§2.2)', () => {
  it('q⁻¹ = q*/N²: (1 + i + j + k)⁻¹ = (1 − i − j − k)/4', () => {
    expect(inverse([1, 1, 1, 1])).toEqual([0.25, -0.25, -0.25, -0.25]);
  });
  it('q q⁻¹ = q⁻¹ q = 1', () => {
    fc.assert(
      fc.property(nonZeroQuatArb(), (q) => {
        expectClose(multiply(q, inverse(q)), IDENTITY, 1e-13, 'q q⁻¹');
        expectClose(multiply(inverse(q), q), IDENTITY, 1e-13, 'q⁻¹ q');
      }),
      { numRuns: 2000 },
    );
  });
  it('for a unit quaternion the inverse is the conjugate', () => {
    fc.assert(
      fc.property(unitQuatArb(), (q) => {
        expectClose(inverse(q), conjugate(q), 1e-15, 'inverse vs conjugate');
      }),
      { numRuns: 1000 },
    );
  });
  describe('at extreme magnitudes', () => {
    it('inverts 1e-200 and 1e200 quaternions without overflow', () => {
      expectClose(inverse([1e-200, 0, 0, 0]).map((x) => x / 1e200), [1, 0, 0, 0], 1e-15, 'tiny');
      expectClose(inverse([0, 2e200, 0, 0]).map((x) => x * 1e200), [0, -0.5, 0, 0], 1e-15, 'huge');
    });
  });
});

describe('normalize', () => {
  it('returns a unit quaternion in the same direction', () => {
    fc.assert(
      fc.property(nonZeroQuatArb(), (q) => {
        const u = normalize(q);
        expectNear(hypot4(u), 1, 1e-15, '|normalize(q)|');
        expect(sameRotation(scale(u, norm(q)), q, 1e-13 * Math.max(1, norm(q)))).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('pure, scalarPart, vectorPart (eq. 2)', () => {
  it('pure(v) = 0 + v and splits back into parts', () => {
    fc.assert(
      fc.property(vec3Arb(), (v) => {
        const p = pure(v);
        expect(p).toEqual([0, ...v]);
        expect(scalarPart(p)).toBe(0);
        expect(vectorPart(p)).toEqual([...v]);
      }),
      { numRuns: 200 },
    );
  });
  it('quat builds from four numbers', () => {
    expect(quat(0.5, -0.5, 0.5, -0.5)).toEqual([0.5, -0.5, 0.5, -0.5]);
  });
});

describe('equals and sameRotation', () => {
  it('equals uses an absolute per-component tolerance', () => {
    expect(equals([1, 0, 0, 0], [1 + 1e-13, 0, 0, 0])).toBe(true);
    expect(equals([1, 0, 0, 0], [1 + 1e-6, 0, 0, 0], 1e-7)).toBe(false);
    expect(equals([1, 0, 0, 0], [1 + 1e-6, 0, 0, 0], 1e-5)).toBe(true);
  });
  it('sameRotation accepts q and −q, equals does not', () => {
    fc.assert(
      fc.property(unitQuatArb(), (q) => {
        expect(sameRotation(q, negate(q), 0)).toBe(true);
        expect(equals(q, negate(q), 1e-3)).toBe(false);
      }),
      { numRuns: 500 },
    );
  });
});

describe('bad input', () => {
  describe('quat', () => {
    it('rejects a non-finite component, naming it', () => {
      throwsWith(() => quat(1, Number.NaN, 0, 0), RangeError, 'quat: q1 must be a finite number, got NaN');
      throwsWith(() => quat(1, 0, 0, Infinity), RangeError, 'quat: q3 must be a finite number, got Infinity');
    });
    it('rejects a non-number with TypeError', () => {
      throwsWith(() => quat(bad('1'), 0, 0, 0), TypeError, 'quat: q0 must be a finite number, got "1" (string)');
    });
  });

  describe('inverse', () => {
    it('of the zero quaternion', () => {
      throwsWith(() => inverse([0, 0, 0, 0]), RangeError, 'inverse: q must be a non-zero quaternion, got [0,0,0,0]');
    });
    it('of a non-finite quaternion', () => {
      throwsWith(() => inverse([1, Number.NaN, 0, 0]), RangeError, 'inverse: q must have finite components, got [1,NaN,0,0]');
    });
  });

  describe('normalize', () => {
    it('of zero and of non-finite quaternions', () => {
      throwsWith(() => normalize([0, 0, 0, 0]), RangeError, 'normalize: q must be a non-zero quaternion, got [0,0,0,0]');
      throwsWith(() => normalize([Infinity, 0, 0, 0]), RangeError, 'normalize: q must have finite components, got [Infinity,0,0,0]');
    });
  });

  describe('multiply (an unvalidated hot path, see src/math/index.ts convention 10)', () => {
    it('propagates NaN instead of throwing, by design', () => {
      expect(multiply([Number.NaN, 0, 0, 0], [1, 0, 0, 0])[0]).toBeNaN();
    });
    it('gets only validated values from the constructors', () => {
      throwsWith(() => multiply(quat(1, 0, 0, 0), quat(Number.NaN, 0, 0, 0)), RangeError, 'quat: q0 must be a finite number, got NaN');
    });
  });

  describe('the validating cheap functions', () => {
    it('name the non-finite argument', () => {
      throwsWith(() => add([Number.NaN, 0, 0, 0], [1, 0, 0, 0]), RangeError, 'add: p must have finite components, got [NaN,0,0,0]');
      throwsWith(() => conjugate([1, 0, -Infinity, 0]), RangeError, 'conjugate: q must have finite components, got [1,0,-Infinity,0]');
    });
    it('reject a non-array with TypeError', () => {
      throwsWith(() => add([1, 0, 0, 0], bad<Quat>('abcd')), TypeError, 'add: q must be an array of 4 numbers, got "abcd"');
      throwsWith(() => sub([1, 0, 0, 0], bad<Quat>([1, 2, 3])), TypeError, 'sub: q must be an array of 4 numbers, got [1,2,3]');
    });
    it('report an overflow of finite inputs', () => {
      throwsWith(() => scale([1e200, 0, 0, 0], 1e200), RangeError, 'scale: result is not finite (overflow) for q = [1e+200,0,0,0], s = 1e+200');
    });
    it('do not mistake a large finite sum for an overflow', () => {
      expect(add([1e308, 1e308, 1e308, 1e308], [0, 0, 0, 0])).toEqual([1e308, 1e308, 1e308, 1e308]);
    });
  });

  describe('small helpers', () => {
    it('reject non-finite input', () => {
      throwsWith(() => equals([1, 0, 0, 0], [1, 0, 0, 0], -1), RangeError, 'equals: tol must be a non-negative number, got -1');
      throwsWith(() => dot([1, 0, 0, 0], [Number.NaN, 0, 0, 0]), RangeError, 'dot: q must have finite components');
    });
  });
});

function fmtUnit(q: Quat): string {
  const names = ['1', 'i', 'j', 'k'];
  const idx = q.findIndex((x) => x !== 0);
  return `${(q[idx] as number) < 0 ? '−' : ''}${names[idx]}`;
}
