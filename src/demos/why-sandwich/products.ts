// The products why-sandwich offers: the paper's first tries (§3), the operator, and §3's six
// orderings of Q, R and v. Each is a list of factors, multiplied from the left, with the sense of the
// turn it makes when it is a sandwich. Also what the sentence and the panel share: the tolerance of
// "stretches", and the number words, which never show 0 or 1 for a number that is not (more
// decimals, or powers of ten, down to numbers below a double's range given by their log10).
import { sciFromLog10 } from '../common/numbers.ts';
import { num } from '../common/format.ts';

export type Factor = 'Q' | 'v' | 'R' | 'Q*' | 'Q⁻¹';

/**
 * The products the reader can pick. `turn` is the sense of the turn the product makes when it is a
 * sandwich (R = Q*, or any R that keeps it a vector for every v, which is a number times Q*): +1 for
 * Q v Q*, −1 for Q* v Q (the turn by −θ), 0 when it does not turn v at all (v Q Q* = N(Q)² v, …) or
 * is no sandwich.
 */
export const PRODUCTS = {
  qv: { label: 'Q v', tex: 'Q\\,v', factors: ['Q', 'v'], turn: 0 },
  vq: { label: 'v Q', tex: 'v\\,Q', factors: ['v', 'Q'], turn: 0 },
  qvq: { label: 'Q v Q', tex: 'Q\\,v\\,Q', factors: ['Q', 'v', 'Q'], turn: 0 },
  'qvq*': { label: 'Q v Q*', tex: 'Q\\,v\\,Q^{*}', factors: ['Q', 'v', 'Q*'], turn: 1 },
  'q*vq': { label: 'Q* v Q', tex: 'Q^{*}\\,v\\,Q', factors: ['Q*', 'v', 'Q'], turn: -1 },
  qvqinv: { label: 'Q v Q⁻¹', tex: 'Q\\,v\\,Q^{-1}', factors: ['Q', 'v', 'Q⁻¹'], turn: 1 },
  vqr: { label: 'v Q R', tex: 'v\\,Q\\,R', factors: ['v', 'Q', 'R'], turn: 0 },
  vrq: { label: 'v R Q', tex: 'v\\,R\\,Q', factors: ['v', 'R', 'Q'], turn: 0 },
  qrv: { label: 'Q R v', tex: 'Q\\,R\\,v', factors: ['Q', 'R', 'v'], turn: 0 },
  rqv: { label: 'R Q v', tex: 'R\\,Q\\,v', factors: ['R', 'Q', 'v'], turn: 0 },
  rvq: { label: 'R v Q', tex: 'R\\,v\\,Q', factors: ['R', 'v', 'Q'], turn: -1 },
  qvr: { label: 'Q v R', tex: 'Q\\,v\\,R', factors: ['Q', 'v', 'R'], turn: 1 },
} as const satisfies Record<string, { label: string; tex: string; factors: readonly Factor[]; turn: -1 | 0 | 1 }>;
export type ProductId = keyof typeof PRODUCTS;
export const PRODUCT_IDS = Object.keys(PRODUCTS) as ProductId[];

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** sign · 10^log10 in words, "7.07 × 10⁻¹³": for numbers too small to show in decimals (or to hold in a double). */
export function powerWords(sign: number, log10: number): string {
  return `${sign < 0 ? '−' : ''}${sciFromLog10(log10, 3)}`;
}

/**
 * x for reading: 3 decimals, so that "0" or "1" is only shown for a value that is that: a non-zero x that
 * 3 decimals show as 0 in powers of ten, and more decimals (up to 12) when 3 would show one of the other
 * `marks` (1, −1 …) that x is not by more than `tol`.
 */
export function numPrecise(x: number, marks: readonly number[] = [0], tol = 0): string {
  const misleads = (shown: number) => marks.some((m) => shown === m && (m === 0 ? x !== 0 : Math.abs(x - m) > tol));
  if (Number(x.toFixed(3)) === 0 && misleads(0)) return powerWords(Math.sign(x), Math.log10(Math.abs(x)));
  for (let digits = 3; digits < 12; digits++) if (!misleads(Number(x.toFixed(digits)))) return num(x, digits);
  return num(x, 12);
}

/** Words from numPrecise or powerWords as TeX. */
export function powerTex(words: string): string {
  return words
    .replace(/−/g, '-')
    .replace(/ × 10(⁻?)([⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/, (_, minus: string, digits: string) => {
      const e = [...digits].map((d) => SUPERSCRIPT.indexOf(d)).join('');
      return `\\times 10^{${minus ? '-' : ''}${e}}`;
    });
}

/** A product that is s N v, with N a rotation (N(Q)² v, or N(Q)² times the turn), stretches when |s − 1| is above this. */
export const STRETCH_TOL = 1e-9;

/** Below this a double is subnormal (and inexact) or 0: such a value is written from its log10 instead. */
const TINY = 1e-300;

/** A product's real part (not 0) for reading: in powers of ten when it is too small for 3 decimals, from its log10 below a double's range. */
export function realWords(o: { real: number | null; realLog10: number; realSign: number }): string {
  const real = o.real ?? 0;
  return Math.abs(real) < TINY && Number.isFinite(o.realLog10) ? powerWords(o.realSign, o.realLog10) : numPrecise(real);
}

/** The scale s of a product that is s N v, for reading: never "0" or "1" unless it is that (from log10 |s| below a double's range, where s keeps its sign even as ±0). */
export function scaleWords(scale: number, scaleLog10: number): string {
  if (Math.abs(scale) < TINY && Number.isFinite(scaleLog10)) return powerWords(1 / scale < 0 ? -1 : 1, scaleLog10);
  return numPrecise(scale, [0, 1, -1], STRETCH_TOL);
}
