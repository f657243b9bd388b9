// Numbers, vectors and quaternions as words (for the live sentences) and as TeX (for the live
// equations), shared by every demo so that all of them write numbers the same way.
import type { Quat, Vec3 } from '../../math/index.ts';

/** A number for reading: up to `digits` decimals, a true minus sign, no "-0". */
export function num(n: number, digits = 3): string {
  const r = Number(n.toFixed(digits));
  if (r === 0) return '0';
  return String(r).replace('-', '−');
}

/**
 * The same, but never a whole number that n is not: when `digits` decimals would round n to an
 * integer (0.99996 to "1", 359.96 to "360", 0.0004 to "0"), more decimals are shown, up to `max`
 * (and up to six for numbers near 0, which String() would write with an exponent).
 * For numbers whose rounding would change what a sentence says (a verdict at 1, 0 or 360°).
 */
export function numKeep(n: number, digits = 3, max = 12): string {
  let s = num(n, digits);
  for (let d = digits + 1; d <= max && !s.includes('.') && Number(s.replace('−', '-')) !== n; d++) {
    const more = num(n, d);
    // Below 1e-6 String() writes "1e-7": stop at the last plain decimal.
    if (more.includes('e')) break;
    s = more;
  }
  return s;
}

/** The same in TeX. */
export function texNum(n: number, digits = 3): string {
  return num(n, digits).replace('−', '-');
}

const BASIS = ['i', 'j', 'k'] as const;

/** "i", "−k", or "(0.5, 1, 0)": a basis vector by its letter when it is one (to 3 decimals). */
export function vecWords(v: Vec3, digits = 3): string {
  const rounded = v.map((x) => Number(x.toFixed(digits)));
  const nonZero = rounded.map((x, i) => [x, i] as const).filter(([x]) => x !== 0);
  if (nonZero.length === 1 && Math.abs(nonZero[0]![0]) === 1) {
    return `${nonZero[0]![0] < 0 ? '−' : ''}${BASIS[nonZero[0]![1]]}`;
  }
  return `(${v.map((x) => num(x, digits)).join(', ')})`;
}

/** A quaternion (or a triplet a + bi + cj) for reading: "1 + 3i − j + 2k", zero parts left out, "0" if all are. A
 * sign is held to its term by a no-break space, so that a line in a sentence breaks before a sign, never after it. */
export function quatWords(q: readonly number[], digits = 3): string {
  const parts: string[] = [];
  q.forEach((x, i) => {
    const s = num(Math.abs(x), digits);
    if (s === '0') return;
    const body = i === 0 ? s : `${s === '1' ? '' : s}${'ijk'[i - 1]}`;
    parts.push(parts.length === 0 ? (x < 0 ? `−${body}` : body) : `${x < 0 ? '−' : '+'}\u00a0${body}`);
  });
  return parts.length ? parts.join(' ') : '0';
}

/** A vector as a TeX column-free tuple: (0.5, 1, 0). */
export function texVec(v: Vec3, digits = 3): string {
  return `(${v.map((x) => texNum(x, digits)).join(',\\ ')})`;
}

/** q0 + q1 i + q2 j + q3 k in TeX, with signs folded: 0.707 + 0.707i − 0.5j + 0k. */
export function texQuat(q: Quat, digits = 3): string {
  const parts = [texNum(q[0], digits)];
  ['i', 'j', 'k'].forEach((unit, i) => {
    const x = q[i + 1]!;
    const s = texNum(Math.abs(x), digits);
    parts.push(`${x < 0 && s !== '0' ? '-' : '+'} ${s}\\,${unit}`);
  });
  return parts.join(' ');
}

/** A row-major matrix as a TeX bmatrix. */
export function texMatrix(m: readonly number[], rows: number, cols: number, digits = 3): string {
  const lines: string[] = [];
  for (let r = 0; r < rows; r++) {
    lines.push(Array.from({ length: cols }, (_, c) => texNum(m[r * cols + c]!, digits)).join(' & '));
  }
  return `\\begin{bmatrix} ${lines.join(' \\\\ ')} \\end{bmatrix}`;
}

/** An angle in degrees for reading: "90°". */
export function deg(n: number, digits = 1): string {
  return `${num(n, digits)}°`;
}

/** An angle in degrees with numKeep: "359.96°", never "360°" for an angle that is not 360°. */
export function degKeep(n: number, digits = 1): string {
  return `${numKeep(n, digits)}°`;
}
