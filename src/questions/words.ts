// What the questions share for writing their numbers: TeX for prompts and solutions (exact where the value is a
// common surd, as the article's worked examples write them), plain words for feedback (the demos' own format), and
// the values in the answer parser's shape.
import type { Quat, Vec3 } from '../math/index.ts';
import { texExact, texQuatTerms, texTupleExact, texVecTerms } from '../demos/common/exact.ts';
import { num, quatWords, texNum, vecWords } from '../demos/common/format.ts';
import type { Hidden, Match, Value4 } from './types.ts';

export const EXACT_MATCH: Match = { by: 'exact' };
export const ROTATION_MATCH: Match = { by: 'rotation' };
export const within = (tolerance: number): Match => ({ by: 'tolerance', tolerance });

export const asNumber = (n: number): Value4 => [n, 0, 0, 0];
export const asVector = (v: Vec3): Value4 => [0, v[0], v[1], v[2]];
export const asQuat = (q: Quat): Value4 => [q[0], q[1], q[2], q[3]];

/** Inline TeX for a prompt: \( … \). */
export const m = (tex: string): string => `\\(${tex}\\)`;
export const texN = (n: number): string => texExact(n);
export const texV = (v: readonly number[]): string => texTupleExact(v);
export const texQ = (q: Quat): string => texQuatTerms(q);
export const texPure = (v: Vec3): string => texVecTerms(v);
export const texDeg = (n: number): string => `${texNum(n, 1)}^\\circ`;
/** A number or an angle as a term after an operator: in brackets when negative, "(-70^\\circ)". */
export const signed = (tex: string): string => (tex.startsWith('-') ? `(${tex})` : tex);

const gcd = (a: number, b: number): number => (b === 0 ? Math.abs(a) : gcd(b, a % b));
/** a/b in TeX, in lowest terms: "\\tfrac{2}{3}", "-\\tfrac{1}{2}", "3". */
export function texFrac(a: number, b: number): string {
  const g = gcd(a, b) || 1;
  const [n, d] = [a / g, b / g];
  if (d === 1) return String(n);
  return `${n * d < 0 ? '-' : ''}\\tfrac{${Math.abs(n)}}{${Math.abs(d)}}`;
}

export const wordsN = (n: number): string => num(n);
export const wordsV = (v: Vec3): string => vecWords(v);
export const wordsQ = (q: readonly number[]): string => quatWords(q);

export const BASIS: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
export const UNIT_NAMES = ['i', 'j', 'k'] as const;

/** Hides the readouts named, the sentence and the panel, and the view's result too for a prediction. */
export function hiding(readouts: readonly string[], view: boolean, panel = true): Hidden {
  return { readouts, sentence: true, panel, view };
}

/** Rounds away the 1e-16 that doubles leave where the exact value is 0 (so that −0 and 1e-17 print as 0). */
export function clean<T extends readonly number[]>(xs: T): T {
  return xs.map((x) => (Math.abs(x) < 1e-12 ? 0 : x)) as unknown as T;
}
