// Responsibility: shared fast-check arbitraries and assertion helpers (with readable failure messages) for the math tests.

import fc from 'fast-check';
import { expect } from 'vitest';
import type { Quat, Vec3 } from '../../../src/math/index.ts';

/** A finite double in [min, max] (no NaN, no infinities). */
export function real(min: number, max: number): fc.Arbitrary<number> {
  return fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
}

export function vec3Arb(r = 10): fc.Arbitrary<Vec3> {
  return fc.tuple(real(-r, r), real(-r, r), real(-r, r));
}

/** A vector whose length is at least `minLen` (so normalising it is well conditioned). */
export function nonZeroVec3Arb(r = 10, minLen = 1e-3): fc.Arbitrary<Vec3> {
  return vec3Arb(r).filter((v) => Math.hypot(...v) >= minLen);
}

export function unitVec3Arb(): fc.Arbitrary<Vec3> {
  return nonZeroVec3Arb(1, 1e-2).map((v) => {
    const l = Math.hypot(...v);
    return [v[0] / l, v[1] / l, v[2] / l] as const;
  });
}

export function quatArb(r = 10): fc.Arbitrary<Quat> {
  return fc.tuple(real(-r, r), real(-r, r), real(-r, r), real(-r, r));
}

export function nonZeroQuatArb(r = 10, minLen = 1e-2): fc.Arbitrary<Quat> {
  return quatArb(r).filter((q) => Math.hypot(...q) >= minLen);
}

export function unitQuatArb(): fc.Arbitrary<Quat> {
  return nonZeroQuatArb(1, 1e-2).map((q) => {
    const l = Math.hypot(...q);
    return [q[0] / l, q[1] / l, q[2] / l, q[3] / l] as const;
  });
}

export function angleArb(max = 2 * Math.PI): fc.Arbitrary<number> {
  return real(-max, max);
}

const show = (a: ArrayLike<number>): string => `[${Array.from(a, (x) => x.toPrecision(17)).join(', ')}]`;

/** Asserts |actual_i − expected_i| ≤ tol·max(1, |expected_i|) (mixed absolute/relative), with a message naming the worst component. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number, label = 'value'): void {
  if (actual.length !== expected.length) {
    throw new Error(`${label}: length ${actual.length} ≠ expected length ${expected.length}\n  got      ${show(actual)}\n  expected ${show(expected)}`);
  }
  let worst = -1;
  let worstErr = 0;
  for (let i = 0; i < actual.length; i++) {
    const a = actual[i] as number, e = expected[i] as number;
    const err = Math.abs(a - e) / Math.max(1, Math.abs(e));
    if (!(err <= tol)) {
      if (Number.isNaN(err) || err > worstErr || worst < 0) {
        worst = i;
        worstErr = err;
      }
    }
  }
  if (worst >= 0) {
    throw new Error(
      `${label}: component ${worst} differs by ${worstErr.toExponential(3)} > tol ${tol}\n  got      ${show(actual)}\n  expected ${show(expected)}`,
    );
  }
}

/** Asserts |a − b| ≤ tol·max(1, |b|) for scalars. */
export function expectNear(actual: number, expected: number, tol: number, label = 'value'): void {
  expectClose([actual], [expected], tol, label);
}

/** Asserts p and q are the same rotation (q or −q), componentwise within tol. */
export function expectSameRotation(p: Quat, q: Quat, tol: number, label = 'rotation'): void {
  const sign = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0 ? -1 : 1;
  expectClose(p, [sign * q[0], sign * q[1], sign * q[2], sign * q[3]], tol, `${label} (up to sign)`);
}

/** Angle difference wrapped to (−π, π]. */
export function angleDiff(a: number, b: number): number {
  let d = (a - b) % (2 * Math.PI);
  if (d > Math.PI) d -= 2 * Math.PI;
  if (d <= -Math.PI) d += 2 * Math.PI;
  return d;
}

/** Asserts two angle triples agree modulo 2π per component. */
export function expectAnglesClose(actual: Vec3, expected: Vec3, tol: number, label = 'angles'): void {
  const d = [angleDiff(actual[0], expected[0]), angleDiff(actual[1], expected[1]), angleDiff(actual[2], expected[2])];
  expectClose(d, [0, 0, 0], tol, `${label} (mod 2π), got ${show(actual)} expected ${show(expected)}`);
}

/** Angle between two unit quaternions as rotations on S³, in [0, π/2], accurate at small angles. */
export function quatArcAngle(a: Quat, b: Quat): number {
  const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  const d = Math.hypot(a[0] - s * b[0], a[1] - s * b[1], a[2] - s * b[2], a[3] - s * b[3]);
  const p = Math.hypot(a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]);
  return 2 * Math.atan2(d, p);
}

export const hypot3 = (v: ArrayLike<number>): number => Math.hypot(v[0] as number, v[1] as number, v[2] as number);
export const hypot4 = (q: ArrayLike<number>): number =>
  Math.hypot(q[0] as number, q[1] as number, q[2] as number, q[3] as number);

/** Casts a deliberately wrong argument to the type a function expects, for the bad-input tests. */
export const bad = <T>(x: unknown): T => x as T;

/** Asserts that f throws an error of this kind whose message contains `message` (or matches it). */
export function throwsWith(f: () => unknown, kind: typeof RangeError | typeof TypeError, message: string | RegExp): void {
  expect(f).toThrow(kind);
  expect(f).toThrow(message);
}
