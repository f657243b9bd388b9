// Numbers as the paper writes them in its worked examples: ½, √2/2, √3/2 exactly when a value is one
// of those (to 1e-9), otherwise the shared decimal format; and quaternions written term by term with
// the zero terms left out ("√2/2 + √2/2 i", not "0.707 + 0.707 i + 0 j + 0 k"). Used by the
// step-by-step panels of rotate-vector, why-sandwich and matrix-form.
import type { Quat, Vec3 } from '../../math/index.ts';
import { num, texNum } from './format.ts';

const EXACT: readonly { value: number; tex: string; words: string }[] = [
  { value: 0.5, tex: '\\tfrac{1}{2}', words: '1/2' },
  { value: Math.SQRT1_2, tex: '\\tfrac{\\sqrt{2}}{2}', words: '√2/2' },
  { value: Math.sqrt(3) / 2, tex: '\\tfrac{\\sqrt{3}}{2}', words: '√3/2' },
  { value: Math.SQRT2, tex: '\\sqrt{2}', words: '√2' },
  { value: Math.sqrt(3), tex: '\\sqrt{3}', words: '√3' },
  { value: 1 / Math.sqrt(3), tex: '\\tfrac{1}{\\sqrt{3}}', words: '1/√3' },
  { value: 0.25, tex: '\\tfrac{1}{4}', words: '1/4' },
  { value: 0.75, tex: '\\tfrac{3}{4}', words: '3/4' },
];

const TOL = 1e-9;

/** A number in TeX: an integer or one of the common surds exactly, otherwise `digits` decimals. */
export function texExact(n: number, digits = 3): string {
  const a = Math.abs(n);
  if (a < TOL) return '0';
  const sign = n < 0 ? '-' : '';
  if (Math.abs(a - Math.round(a)) < TOL) return `${sign}${Math.round(a)}`;
  const hit = EXACT.find((e) => Math.abs(a - e.value) < TOL);
  return hit ? `${sign}${hit.tex}` : texNum(n, digits);
}

/** The same for reading aloud and for plain text. */
export function wordsExact(n: number, digits = 3): string {
  const a = Math.abs(n);
  if (a < TOL) return '0';
  const sign = n < 0 ? '−' : '';
  if (Math.abs(a - Math.round(a)) < TOL) return `${sign}${Math.round(a)}`;
  const hit = EXACT.find((e) => Math.abs(a - e.value) < TOL);
  return hit ? `${sign}${hit.words}` : num(n, digits);
}

function isZero(n: number, digits: number): boolean {
  return Math.abs(n) < TOL || texNum(n, digits) === '0';
}

/**
 * Terms c·unit in TeX with signs folded and zero terms dropped: "\tfrac{\sqrt2}{2}\,j - k". A lone
 * coefficient 1 is left out before a unit; all terms zero gives "0".
 */
function texTerms(coefficients: readonly number[], units: readonly string[], digits: number, exact: boolean): string {
  const parts: string[] = [];
  coefficients.forEach((c, i) => {
    if (isZero(c, digits)) return;
    const unit = units[i]!;
    const mag = exact ? texExact(Math.abs(c), digits) : texNum(Math.abs(c), digits);
    const body = unit === '' ? mag : mag === '1' ? unit : `${mag}\\,${unit}`;
    const neg = c < 0;
    if (parts.length === 0) parts.push(neg ? `-${body}` : body);
    else parts.push(`${neg ? '-' : '+'} ${body}`);
  });
  return parts.length ? parts.join(' ') : '0';
}

/** q0 + q1 i + q2 j + q3 k in TeX, zero terms left out: "\tfrac{\sqrt{2}}{2} + \tfrac{\sqrt{2}}{2}\,i". */
export function texQuatTerms(q: Quat, digits = 3, exact = true): string {
  return texTerms(q, ['', 'i', 'j', 'k'], digits, exact);
}

/** A vector as the pure quaternion v1 i + v2 j + v3 k in TeX, zero terms left out. */
export function texVecTerms(v: Vec3, digits = 3, exact = true): string {
  return texTerms(v, ['i', 'j', 'k'], digits, exact);
}

/** A tuple "(√2/2, 0, 1)" in TeX, each entry exact when it can be. */
export function texTupleExact(v: readonly number[], digits = 3): string {
  return `(${v.map((x) => texExact(x, digits)).join(',\\ ')})`;
}
