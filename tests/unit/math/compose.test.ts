// Responsibility: tests of compose.ts against numerical drift: a small rotation composed a million times stays a
// unit quaternion, and still describes the right rotation.
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { composeNormalized, fromAxisAngle, multiply, norm, type Quat } from '../../../src/math/index.ts';

describe('composeNormalized', () => {
  it('keeps |q| within 1e-12 of 1 over a million compositions of a small turn', () => {
    const step = fromAxisAngle([1, 2, 3], 1e-3);
    const q = new Float64Array([1, 0, 0, 0]);
    let worst = 0;
    for (let i = 0; i < 1_000_000; i++) {
      composeNormalized(step, q as unknown as Quat, q);
      if (i % 1000 === 0) worst = Math.max(worst, Math.abs(norm(q as unknown as Quat) - 1));
    }
    worst = Math.max(worst, Math.abs(norm(q as unknown as Quat) - 1));
    expect(worst).toBeLessThan(1e-12);
    // A million steps of 0.001 rad about (1, 2, 3) is 1000 rad about that axis (three.js as the oracle).
    const expected = new Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 1000);
    const sameSign = Math.sign(expected.w) === Math.sign(q[0]!) ? 1 : -1;
    expect(q[0]! * sameSign).toBeCloseTo(expected.w, 6);
    expect(q[1]! * sameSign).toBeCloseTo(expected.x, 6);
  });

  it('is what plain multiplication drifts away from', () => {
    const step = [1.0000001, 1e-3, 0, 0] as const; // a slightly non-unit step, as rounding makes them
    let plain: Quat = [1, 0, 0, 0];
    let kept: Quat = [1, 0, 0, 0];
    for (let i = 0; i < 100_000; i++) {
      plain = multiply(step, plain);
      kept = composeNormalized(step, kept);
    }
    expect(Math.abs(norm(plain) - 1)).toBeGreaterThan(1e-3);
    expect(Math.abs(norm(kept) - 1)).toBeLessThan(1e-12);
  });

  it('allows out to alias an input, and refuses a zero product', () => {
    const q: [number, number, number, number] = [0, 1, 0, 0];
    composeNormalized([0, 0, 1, 0], q, q);
    expect(q).toEqual([0, 0, 0, -1].map((x) => x + 0) as never);
    expect(() => composeNormalized([0, 0, 0, 0], [1, 0, 0, 0])).toThrow(RangeError);
  });
});
