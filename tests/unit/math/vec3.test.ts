// Responsibility: tests of vec3.ts, the 3-vector helpers: arithmetic, products, lengths, angles, unit conversion, bad input.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  add3, angle3, cross, degToRad, dot3, equals3, length3, negate3, normalize3, radToDeg, scale3, sub3, vec3,
} from '../../../src/math/index.ts';
import type { Vec3 } from '../../../src/math/index.ts';
import { unit3 } from '../../../src/math/vec3.ts';
import { expectClose, expectNear, nonZeroVec3Arb, real, throwsWith, vec3Arb } from './helpers.ts';

describe('vec3 arithmetic', () => {
  it('vec3, add3, sub3, scale3, negate3 work componentwise', () => {
    expect(vec3(1, 2, 3)).toEqual([1, 2, 3]);
    expect(add3([1, 2, 3], [4, 5, 6])).toEqual([5, 7, 9]);
    expect(sub3([1, 2, 3], [4, 5, 6])).toEqual([-3, -3, -3]);
    expect(scale3([1, 2, 3], 2)).toEqual([2, 4, 6]);
    expect(negate3([1, -2, 3])).toEqual([-1, 2, -3]);
  });
  it('cross is right-handed and orthogonal to both factors; dot3 is the scalar product', () => {
    expect(cross([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(dot3([1, 2, 3], [4, 5, 6])).toBe(32);
    fc.assert(
      fc.property(vec3Arb(), vec3Arb(), (a, b) => {
        const c = cross(a, b);
        expectNear(dot3(c, a) / Math.max(1, length3(a) ** 2 * length3(b)), 0, 1e-14, 'c·a');
        expectNear(dot3(c, b) / Math.max(1, length3(b) ** 2 * length3(a)), 0, 1e-14, 'c·b');
        expectClose(cross(b, a), negate3(c), 0, 'anticommutative');
      }),
      { numRuns: 1000 },
    );
  });
  it('length3 and normalize3, also for tiny and huge vectors', () => {
    expect(length3([3, 4, 12])).toBe(13);
    expectClose(normalize3([0, 3, 4]), [0, 0.6, 0.8], 1e-16, 'normalize3');
    expectClose(normalize3([0, 3e-320, 4e-320]), [0, 0.6, 0.8], 1e-15, 'tiny');
    expectClose(normalize3([0, 3e300, 4e300]), [0, 0.6, 0.8], 1e-15, 'huge');
    expect(length3([3e200, 4e200, 0])).toBeCloseTo(5e200, -186);
    fc.assert(
      fc.property(nonZeroVec3Arb(), (v) => expectNear(length3(normalize3(v)), 1, 1e-15, '|normalize3|')),
      { numRuns: 1000 },
    );
  });
  it('angle3 is accurate at 0, π/2 and π', () => {
    expect(angle3([1, 0, 0], [0, 1, 0])).toBe(Math.PI / 2);
    expect(angle3([1, 0, 0], [-1, 0, 0])).toBe(Math.PI);
    expectNear(angle3([1, 0, 0], [1, 1e-10, 0]), 1e-10, 1e-16, 'tiny angle');
  });
  it('equals3 uses an absolute tolerance', () => {
    expect(equals3([1, 2, 3], [1, 2, 3 + 1e-13])).toBe(true);
    expect(equals3([1, 2, 3], [1, 2, 3.1], 0.01)).toBe(false);
  });
  it('degToRad and radToDeg are inverse', () => {
    expect(degToRad(90)).toBe(Math.PI / 2);
    expect(radToDeg(Math.PI)).toBe(180);
    fc.assert(fc.property(real(-720, 720), (d) => expectNear(radToDeg(degToRad(d)), d, 1e-15, 'round trip')), { numRuns: 500 });
  });
});

describe('bad input', () => {
  it('normalize3 of zero', () => {
    throwsWith(() => normalize3([0, 0, 0]), RangeError, 'normalize3: v must be a non-zero finite vector, got [0,0,0]');
  });
  it('small helpers reject non-finite input', () => {
    throwsWith(() => degToRad(Number.NaN), RangeError, 'degToRad: deg must be a finite number, got NaN');
    throwsWith(() => cross([1, 0, 0], [0, Number.NaN, 0]), RangeError, 'cross: b must have finite components, got [0,NaN,0]');
  });
});

describe('unit3 (the unit vector behind normalize3 and the rotation axes)', () => {
  it('is undefined for a zero or non-finite vector, and exact for tiny and huge ones', () => {
    expect(unit3(0, 0, 0)).toBeUndefined();
    expect(unit3(Number.NaN, 0, 1)).toBeUndefined();
    expect(unit3(0, Infinity, 0)).toBeUndefined();
    expectClose(unit3(0, 3e-320, 4e-320) as Vec3, [0, 0.6, 0.8], 1e-15, 'tiny');
    expectClose(unit3(0, 3e300, 4e300) as Vec3, [0, 0.6, 0.8], 1e-15, 'huge');
    const out = new Float64Array(3);
    expect(unit3(0, 0, 2, out)).toBe(out);
    expect(Array.from(out)).toEqual([0, 0, 1]);
  });
});
