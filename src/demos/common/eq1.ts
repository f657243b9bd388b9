// The sixteen entries of eq. 1, each as the term that produces it: its symbolic form, the same with
// c, s and û substituted, and its value. Also the matrix exactly as the paper printed it (ERRATA 1),
// the one source of it for axis-angle-matrix (which draws what the misprint does) and errata.
import type { Mat4, Vec3 } from '../../math/index.ts';
import { num, texNum } from './format.ts';

type Comp = 0 | 1 | 2;
const NAMES = ['x', 'y', 'z'] as const;

/** How one entry is built: c + (1−c)u_a², (1−c)u_a u_b ± s u_d, or a constant 0 / 1. */
export type EntryRule =
  | { readonly kind: 'diag'; readonly a: Comp }
  | { readonly kind: 'off'; readonly a: Comp; readonly b: Comp; readonly sign: 1 | -1; readonly d: Comp }
  | { readonly kind: 'const'; readonly value: 0 | 1 };

const diag = (a: Comp): EntryRule => ({ kind: 'diag', a });
const off = (a: Comp, b: Comp, sign: 1 | -1, d: Comp): EntryRule => ({ kind: 'off', a, b, sign, d });
const zero: EntryRule = { kind: 'const', value: 0 };
const one: EntryRule = { kind: 'const', value: 1 };

/** Eq. 1, corrected (ERRATA 1): row-major, the homogeneous 4×4 form of glRotated. */
export const RULES: readonly EntryRule[] = [
  diag(0), off(0, 1, -1, 2), off(0, 2, 1, 1), zero,
  off(0, 1, 1, 2), diag(1), off(1, 2, -1, 0), zero,
  off(0, 2, -1, 1), off(1, 2, 1, 0), diag(2), zero,
  zero, zero, zero, one,
];

/** The two entries of row 3 as the paper printed them (the rest of the printed matrix is right). */
export const PRINTED_RULES: Readonly<Record<number, EntryRule>> = {
  8: off(0, 1, -1, 1), // printed (1−c)u_x u_y − s u_y, correct (1−c)u_x u_z − s u_y
  9: off(0, 2, 1, 0), // printed (1−c)u_x u_z + s u_x, correct (1−c)u_y u_z + s u_x
};

export function ruleValue(rule: EntryRule, u: Vec3, c: number, s: number): number {
  switch (rule.kind) {
    case 'const':
      return rule.value;
    case 'diag':
      return c + (1 - c) * u[rule.a] * u[rule.a];
    case 'off':
      return (1 - c) * u[rule.a] * u[rule.b] + rule.sign * s * u[rule.d];
  }
}

/** Eq. 1 exactly as printed: a 4×4, row-major (its last row completed to 0 0 0 1). */
export function printedMatrix4(u: Vec3, c: number, s: number): Mat4 {
  return RULES.map((r, i) => ruleValue(PRINTED_RULES[i] ?? r, u, c, s)) as unknown as Mat4;
}

const sub = (a: Comp): string => `u_${NAMES[a]}`;

/** The symbolic term in TeX: c + (1-c)u_x^2, (1-c)u_x u_y - s u_z, 0, 1. */
export function ruleTex(rule: EntryRule): string {
  switch (rule.kind) {
    case 'const':
      return String(rule.value);
    case 'diag':
      return `c + (1-c)\\,${sub(rule.a)}^2`;
    case 'off':
      return `(1-c)\\,${sub(rule.a)}${sub(rule.b)} ${rule.sign > 0 ? '+' : '-'} s\\,${sub(rule.d)}`;
  }
}

/** A number in TeX, in brackets when negative so that it can follow an operator. */
function factor(x: number, digits = 3): string {
  const t = texNum(x, digits);
  return t.startsWith('-') ? `(${t})` : t;
}

/** The term with the numbers put in: 0.5 + (1 - 0.5) · 0.333² = 0.556. */
export function ruleSubstitutedTex(rule: EntryRule, u: Vec3, c: number, s: number): string {
  const value = texNum(ruleValue(rule, u, c, s));
  switch (rule.kind) {
    case 'const':
      return value;
    case 'diag':
      return `${factor(c)} + (1 - ${factor(c)}) \\cdot ${factor(u[rule.a])}^2 = ${value}`;
    case 'off':
      return `(1 - ${factor(c)}) \\cdot ${factor(u[rule.a])} \\cdot ${factor(u[rule.b])} ${rule.sign > 0 ? '+' : '-'} ${factor(s)} \\cdot ${factor(u[rule.d])} = ${value}`;
  }
}

// Where the misprint shows. Printed minus correct, entry by entry (the rest of the matrix is right):
//   row 3, column 1: [(1−c)u_x u_y − s u_y] − [(1−c)u_x u_z − s u_y] = (1−c)·u_x·(u_y − u_z),
//   row 3, column 2: [(1−c)u_x u_z + s u_x] − [(1−c)u_y u_z + s u_x] = (1−c)·u_z·(u_x − u_y).
// A product is 0 exactly when one of its factors is, so each entry's misprint vanishes exactly when
// β is a whole number of turns (c = 1) or one of its two axis factors is 0. Both vanish together for
// c = 1, or for (u_x = 0 or u_y = u_z) and (u_z = 0 or u_x = u_y): û = ±j, ±k, ±i or ±(1, 1, 1)/√3.
// The factors are tested on the reader's own numbers (the axis as set, before normalising, which
// keeps zeros and equalities; β in degrees), so these statements are exact, not rounded.

/** The two misprinted entries, by index in the row-major 4×4. */
export const MISPRINTED = [8, 9] as const;
export type MisprintedEntry = (typeof MISPRINTED)[number];

/** A factor of printed − correct, the words and TeX for it being 0, and whether it is 0 here. */
export interface ZeroFactor {
  readonly id: 'turn' | 'ux' | 'uz' | 'uy=uz' | 'ux=uy';
  readonly words: string;
  readonly tex: string;
  readonly holds: (axis: Vec3, angleDeg: number) => boolean;
}

const TURN: ZeroFactor = {
  id: 'turn',
  words: 'β is a whole number of turns (c = 1)',
  tex: '1 - c = 0',
  holds: (_axis, angle) => angle % 360 === 0,
};

export const MISPRINT: Readonly<Record<MisprintedEntry, { readonly tex: string; readonly factors: readonly ZeroFactor[] }>> = {
  8: {
    tex: '(1-c)\\,u_x(u_y - u_z)',
    factors: [
      TURN,
      { id: 'ux', words: 'the x component of û is 0', tex: 'u_x = 0', holds: (a) => a[0] === 0 },
      { id: 'uy=uz', words: 'the y and z components of û are equal', tex: 'u_y = u_z', holds: (a) => a[1] === a[2] },
    ],
  },
  9: {
    tex: '(1-c)\\,u_z(u_x - u_y)',
    factors: [
      TURN,
      { id: 'uz', words: 'the z component of û is 0', tex: 'u_z = 0', holds: (a) => a[2] === 0 },
      { id: 'ux=uy', words: 'the x and y components of û are equal', tex: 'u_x = u_y', holds: (a) => a[0] === a[1] },
    ],
  },
};

/** The factors of an entry's printed − correct that are exactly 0 for this axis and angle (none: it is not 0). */
export function vanishingFactors(entry: MisprintedEntry, axis: Vec3, angleDeg: number): ZeroFactor[] {
  return MISPRINT[entry].factors.filter((f) => f.holds(axis, angleDeg));
}

/**
 * A difference is called visible when it is at least one unit of the last decimal shown (the matrix
 * and the readouts show three): two numbers that far apart never round to the same three decimals,
 * while a smaller difference can vanish in the rounding.
 */
export const SHOWN_TOLERANCE = 1e-3;

/**
 * The difference printed − correct with the numbers put in, ending in `difference` (the entry-wise
 * difference of the two matrices, which the formula equals): (1 - 0.5) · 0.286 · (0.429 - 0.857) = -0.061.
 */
export function misprintSubstitutedTex(entry: MisprintedEntry, u: Vec3, c: number, difference: number): string {
  const [a, b, d] = entry === 8 ? [u[0], u[1], u[2]] : [u[2], u[0], u[1]];
  return `(1 - ${factor(c)}) \\cdot ${factor(a)} \\cdot (${texNum(b)} - ${factor(d)}) = ${texNum(difference)}`;
}

/**
 * What the reader is told about one misprinted entry. Whether its printed − correct is exactly 0 is
 * decided by its factors (a rounded difference cannot tell 0 from 1e-17); whether a non-zero one shows
 * is decided by the entry-wise difference of the two matrices against SHOWN_TOLERANCE.
 */
export type MisprintVerdict =
  | { readonly kind: 'exact'; readonly reasons: readonly ZeroFactor[] }
  | { readonly kind: 'hidden' }
  | { readonly kind: 'shown' };

export function entryVerdict(entry: MisprintedEntry, axis: Vec3, angleDeg: number, difference: number): MisprintVerdict {
  const reasons = vanishingFactors(entry, axis, angleDeg);
  if (reasons.length > 0) return { kind: 'exact', reasons };
  return Math.abs(difference) < SHOWN_TOLERANCE ? { kind: 'hidden' } : { kind: 'shown' };
}

/**
 * Why the printed matrix is not a rotation once its row 3 differs from the correct one. Rows 1 and 2
 * are right (orthonormal), and the only unit vectors at right angles to both are ± the correct row 3:
 * so a changed row 3 is either not such a vector, or it is minus the correct one and the determinant
 * is −1. The determinant is 1 + (printed − correct row 3)·(correct row 3), which can still be 1.
 */
export function notRotationWhy(printedDet: number): string {
  return Math.abs(printedDet - 1) >= SHOWN_TOLERANCE
    ? `its determinant is ${num(printedDet)}, not 1`
    : 'its determinant is 1 to three decimals, but its third row is no longer a unit vector at right angles to the other two';
}

/** The words for one misprinted entry, below its printed form in the panel. */
export function entryVerdictWords(entry: MisprintedEntry, axis: Vec3, angleDeg: number, difference: number, printedDet: number): string {
  const v = entryVerdict(entry, axis, angleDeg, difference);
  const factors = MISPRINT[entry].factors.map((f) => f.words);
  switch (v.kind) {
    case 'exact':
      return `Here the two agree: the difference is 0 because ${v.reasons.map((f) => f.words).join(' and ')}.`;
    case 'hidden':
      return `Here the printed entry is off by less than 0.001, which the three decimals shown can hide; it is not right, though: the difference is 0 only when ${factors[0]}, ${factors[1]}, or ${factors[2]}.`;
    case 'shown':
      return `That is off by ${num(Math.abs(difference))}: the printed matrix is not a rotation (${notRotationWhy(printedDet)}).`;
  }
}
