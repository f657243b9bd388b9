// Numbers for verdicts. (1) Exact arithmetic on the numbers a reader sets: a finite double is read as
// the shortest decimal that reads back as it (what String() writes: what the reader typed, or what a
// link kept), so that "the axes are parallel" or "the law holds" is decided with no tolerance at all.
// (2) Numbers written so that a non-zero one never reads as 0, and two different ones never read
// alike. Used by the verdicts of composition, conjugate-norm-inverse, hamilton-product and triplet-modulus.
import { num } from './format.ts';

/** x = n / 10^scale exactly, for the decimal that String(x) writes. */
export function decimal(x: number): { n: bigint; scale: number } {
  const m = /^(-?)(\d+)(?:\.(\d+))?(?:e([+-]\d+))?$/.exec(String(x));
  if (!m) throw new RangeError(`decimal: x must be a finite number, got ${String(x)}`);
  const fraction = m[3] ?? '';
  let n = BigInt(`${m[1]}${m[2]}${fraction}`);
  let scale = fraction.length - Number(m[4] ?? 0);
  if (scale < 0) {
    n *= 10n ** BigInt(-scale);
    scale = 0;
  }
  return { n, scale };
}

/** The numbers as integers over one denominator: xs[i] = ns[i] / 10^scale exactly. */
export function overCommonScale(xs: readonly number[]): { ns: bigint[]; scale: number } {
  const ds = xs.map(decimal);
  const scale = Math.max(0, ...ds.map((d) => d.scale));
  return { ns: ds.map((d) => d.n * 10n ** BigInt(scale - d.scale)), scale };
}

/** n / 10^scale as the nearest double (0 or ±Infinity beyond the doubles' range). */
export function toNumber(n: bigint, scale: number): number {
  return Number(`${n}e${-scale}`);
}

/** log₁₀ |n| for a non-zero integer, however large (about 16 correct digits). */
export function log10Big(n: bigint): number {
  const s = (n < 0n ? -n : n).toString();
  const lead = Math.min(17, s.length);
  return Math.log10(Number(s.slice(0, lead))) + (s.length - lead);
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹',
};

/** x ≈ m × 10^e with `digits` significant digits (m without trailing zeros, as a string). */
function scientific(x: number, digits: number): { m: string; e: number } {
  const [mantissa, exponent] = x.toExponential(Math.max(0, digits - 1)).split('e') as [string, string];
  return { m: String(Number(mantissa)), e: Number(exponent) };
}

/** 10^l ≈ m × 10^e with `digits` significant digits, for l = log₁₀ of a positive number of any size. */
function fromLog10(l: number, digits: number): { m: number; e: number } {
  let e = Math.floor(l);
  let m = Number((10 ** (l - e)).toFixed(Math.max(0, digits - 1)));
  if (m >= 10) {
    m /= 10;
    e += 1;
  }
  return { m, e };
}

/** 10^l in scientific notation: "2.3 × 10⁻⁴⁰⁰" (l = log₁₀ of a positive number, however small or large). */
export function sciFromLog10(l: number, digits = 2): string {
  const { m, e } = fromLog10(l, digits);
  return e === 0 ? String(m) : `${m} × 10${[...String(e)].map((c) => SUPERSCRIPT[c]).join('')}`;
}

/** The same in TeX: 2.3 \times 10^{-400}. */
export function texSciFromLog10(l: number, digits = 2): string {
  const { m, e } = fromLog10(l, digits);
  return e === 0 ? String(m) : `${m} \\times 10^{${e}}`;
}

/** Scientific notation with `digits` significant digits: "3.5 × 10⁻⁷", "−1 × 10⁻²⁰", "0". */
export function sci(x: number, digits = 2): string {
  if (x === 0) return '0';
  const { m, e } = scientific(x, digits);
  const power = [...String(e)].map((c) => SUPERSCRIPT[c]).join('');
  return e === 0 ? m.replace('-', '−') : `${m.replace('-', '−')} × 10${power}`;
}

/** The same in TeX: 3.5 \times 10^{-7}. */
export function texSci(x: number, digits = 2): string {
  if (x === 0) return '0';
  const { m, e } = scientific(x, digits);
  return e === 0 ? m : `${m} \\times 10^{${e}}`;
}

/**
 * A number for reading that is never 0 unless it is 0: num(x, digits) from 0.001 to a million, and
 * scientific notation (digits − 1 significant digits, at least 2) outside that.
 */
export function numSci(x: number, digits = 3): string {
  const a = Math.abs(x);
  if (x === 0 || (a >= 1e-3 && a < 1e6)) return num(x, digits);
  return sci(x, Math.max(2, digits - 1));
}

/** The same in TeX. */
export function texNumSci(x: number, digits = 3): string {
  const a = Math.abs(x);
  if (x === 0 || (a >= 1e-3 && a < 1e6)) return num(x, digits).replace('−', '-');
  return texSci(x, Math.max(2, digits - 1));
}

/**
 * Two numbers written with numSci at the fewest digits (3 or more, up to 17) at which they read
 * differently, so that a ≠ b never reads "3034 ≠ 3034"; equal numbers are written at 3 digits.
 * `same` is true when even 17 digits cannot tell them apart.
 */
export function twoNums(a: number, b: number, tex = false): { a: string; b: string; same: boolean } {
  const f = tex ? texNumSci : numSci;
  for (let d = 3; d <= 17; d++) {
    const sa = f(a, d);
    const sb = f(b, d);
    if (a === b || sa !== sb) return { a: sa, b: sb, same: sa === sb };
  }
  return { a: f(a, 17), b: f(b, 17), same: true };
}
