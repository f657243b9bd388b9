// Responsibility: Hamilton's failed triplet algebra z = z0 + z1 i + z2 j (paper §2, Table 1) and its modulus.

import { fmt, requireArray, requireOut } from './errors.ts';
import { result3 } from './result.ts';
import type { Triplet, TripletOut } from './types.ts';

/** The two choices Hamilton tried for the mixed product: ij = ji = +1 or ij = ji = −1. */
export type TripletIJ = 1 | -1;

/**
 * Product of triplets with i² = j² = −1 and ij = ji = s (s = ±1), Table 1:
 * (a0 + a1 i + a2 j)(b0 + b1 i + b2 j) = a0b0 − a1b1 − a2b2 + s(a1b2 + a2b1) + (a0b1 + a1b0) i + (a0b2 + a2b0) j.
 */
export function tripletMultiply(a: Triplet, b: Triplet, ij: TripletIJ): Triplet;
export function tripletMultiply<O extends TripletOut>(a: Triplet, b: Triplet, ij: TripletIJ, out: O): O;
export function tripletMultiply(a: Triplet, b: Triplet, ij: TripletIJ, out?: TripletOut): Triplet | TripletOut {
  requireArray('tripletMultiply', 'a', a, 3);
  requireArray('tripletMultiply', 'b', b, 3);
  if (ij !== 1 && ij !== -1) {
    const kind = typeof ij === 'number' ? RangeError : TypeError;
    throw new kind(`tripletMultiply: ij must be 1 or -1 (the value of ij = ji), got ${fmt(ij)}`);
  }
  requireOut('tripletMultiply', out, 3);
  const a0 = a[0], a1 = a[1], a2 = a[2];
  const b0 = b[0], b1 = b[1], b2 = b[2];
  return result3(
    out,
    a0 * b0 - a1 * b1 - a2 * b2 + ij * (a1 * b2 + a2 * b1),
    a0 * b1 + a1 * b0,
    a0 * b2 + a2 * b0,
  );
}

/** z0² + z1² + z2², with z checked in the name of `fn`. */
function squaredModulus(fn: string, z: Triplet): number {
  requireArray(fn, 'z', z, 3);
  return z[0] * z[0] + z[1] * z[1] + z[2] * z[2];
}

/** SQUARED modulus |z|² = z0² + z1² + z2² of a triplet (what Table 1 calls "length": 3034, 714). */
export function tripletModulusSquared(z: Triplet): number {
  return squaredModulus('tripletModulusSquared', z);
}

/**
 * SQUARED modulus |z|² = z0² + z1² + z2² — same value as tripletModulusSquared, named after Table 1's
 * "law of modulus" (|z1|²|z2|² = 3034 vs |z1 z2|² = 714). For the unsquared |z| use tripletAbs.
 */
export function tripletModulus(z: Triplet): number {
  return squaredModulus('tripletModulus', z);
}

/** Unsquared modulus |z| = √(z0² + z1² + z2²). */
export function tripletAbs(z: Triplet): number {
  requireArray('tripletAbs', 'z', z, 3);
  return Math.hypot(z[0], z[1], z[2]);
}
