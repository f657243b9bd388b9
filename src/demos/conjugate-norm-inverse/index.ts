// Demo conjugate-norm-inverse (paper §2.2, eq. 7–8): a quaternion q, its conjugate q*, its norm N(q),
// its inverse q⁻¹ = q*/N²(q) and the check q q⁻¹ = 1; a second quaternion p shows N(pq) = N(p)N(q).
// The zero quaternion has no inverse, and says so.
import { conjugate, inverse, multiply, norm, normSquared, vectorPart, length3, type Quat } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { texQuat } from '../common/format.ts';
import { log10Big, numSci, overCommonScale, sciFromLog10, texNumSci, texSciFromLog10 } from '../common/numbers.ts';

const params = [
  param.quaternion({ name: 'q', label: 'q = q₀ + q₁i + q₂j + q₃k', default: [1, 1, 1, 1], min: -3, max: 3, step: 0.1, help: 'The quaternion to conjugate and invert.' }),
  param.quaternion({ name: 'p', label: 'p, a second quaternion', componentLabels: ['p₀', 'p₁', 'p₂', 'p₃'], default: [2, 1, 0, 2], min: -3, max: 3, step: 0.1, help: 'Used only for the norm of a product, N(pq) = N(p)N(q).' }),
] as const;

export type ConjugateNormInverseParams = ParamsOf<typeof params>;

/** Decimals below which "unit" is never judged: the readouts show 3 (see unitVerdict). */
export const MIN_UNIT_DECIMALS = 3;

/**
 * Is q a unit quaternion, to the digits its parts are given with? Decided exactly, on the decimals
 * as typed (numbers.ts: 0.866025 is 866025/10⁶, not the double nearest to it).
 * - exact: N²(q) = 1 exactly (1, 0.6 + 0.8i, 0.5 + 0.5i + 0.5j + 0.5k).
 * - digits = d: not exactly, but q is what a unit quaternion u becomes when its parts are rounded
 *   to d decimals, d being the most decimals any part of q has (0.866025 + 0.5k: d = 6), or 3 if
 *   it has fewer. That is, the box |u_i − q_i| ≤ ½·10⁻ᵈ around q meets the unit sphere: its point
 *   nearest 0 is at most 1 from 0 and its farthest point at least 1. A reader cannot type a unit
 *   cos 30° + k sin 30° (√3/2 has no end), but 0.866025 + 0.5k is one to the 6 decimals typed, and
 *   the computer's own √3/2 (0.8660254037844386) one to 16. With 1 decimal the box is so large that
 *   1 + 0.3k (N = 1.044) would pass, so fewer than 3 decimals are judged at 3, as the readouts show.
 * - not unit otherwise (0, 1e-320, 2, 0.9 + 0.5k).
 * Also N(q) − 1, exactly as a fraction and as its log₁₀ (a tiny offset outlives the doubles' range).
 */
export function unitVerdict(q: Quat): {
  exact: boolean;
  digits: number | null;
  /** N(q) − 1 (nearest double), and log₁₀ |N(q) − 1| (−Infinity when N = 1). */
  normMinusOne: number;
  log10Off: number;
  /** log₁₀ |N²(q) − 1|, and its sign; log₁₀ N²(q). */
  log10SquaredOff: number;
  log10Squared: number;
  sign: -1 | 0 | 1;
} {
  const { ns, scale } = overCommonScale([...q]);
  const one = 10n ** BigInt(2 * scale);
  const n2 = ns.reduce((s, n) => s + n * n, 0n);
  const diff = n2 - one; // (N² − 1)·10^(2·scale)
  // N − 1 = (N² − 1)/(N + 1): its size from the exact N² − 1, N + 1 from the double N.
  const nPlusOne = norm(q) + 1;
  const log10Off = diff === 0n ? -Infinity : log10Big(diff) - 2 * scale - Math.log10(nPlusOne);
  const sign = diff > 0n ? 1 : diff < 0n ? -1 : 0;
  const normMinusOne = sign * 10 ** log10Off;
  const log10SquaredOff = diff === 0n ? -Infinity : log10Big(diff) - 2 * scale;
  const log10Squared = n2 === 0n ? -Infinity : log10Big(n2) - 2 * scale;
  const offsets = { normMinusOne, log10Off, log10SquaredOff, log10Squared, sign } as const;
  if (diff === 0n) return { exact: true, digits: null, ...offsets };
  const d = Math.max(scale, MIN_UNIT_DECIMALS);
  // In units of ½·10⁻ᵈ: q_i = 2·10^(d − scale)·n_i, the box half-width is 1, N = 1 is 2·10^d.
  const k = 2n * 10n ** BigInt(d - scale);
  const parts = ns.map((n) => (n < 0n ? -n : n) * k);
  const near = parts.reduce((s, a) => (a > 1n ? s + (a - 1n) * (a - 1n) : s), 0n);
  const far = parts.reduce((s, a) => s + (a + 1n) * (a + 1n), 0n);
  const r2 = (2n * 10n ** BigInt(d)) ** 2n;
  return { exact: false, digits: near <= r2 && r2 <= far ? d : null, ...offsets };
}

export function compute(p: ConjugateNormInverseParams) {
  const q = p.q;
  const zero = q.every((x) => x === 0);
  // A q this close to 0 (|q| below about 5.6e-309: inverse() scales q first, so only 1/|q| itself can pass the
  // largest double) has an inverse too large for double precision.
  let inv: Quat | null = null;
  let overflow = false;
  if (!zero) {
    try {
      inv = inverse(q);
    } catch {
      overflow = true;
    }
  }
  const pq = multiply(p.p, q);
  const n = norm(q);
  const unit = zero ? { exact: false, digits: null, normMinusOne: -1, log10Off: 0, log10SquaredOff: 0, log10Squared: -Infinity, sign: -1 as const } : unitVerdict(q);
  // q⁻¹ − q* = q* (1 − N²)/N²: its largest part, as a logarithm (it may be below the doubles' range).
  const log10InverseOff = unit.digits === null ? -Infinity : Math.log10(Math.max(...q.map((x) => Math.abs(x)))) + unit.log10SquaredOff - 2 * Math.log10(n);
  const vectorLength = length3(vectorPart(q));
  return {
    conjugate: conjugate(q),
    normSquared: normSquared(q),
    norm: n,
    /** q* q: a real number, N²(q). */
    conjugateTimesQ: multiply(conjugate(q), q),
    inverse: inv,
    /** q q⁻¹ (1 up to rounding), or null when there is no inverse. */
    product: inv ? multiply(q, inv) : null,
    productLeft: inv ? multiply(inv, q) : null,
    zero,
    /** The inverse exists but is too large to represent. */
    overflow,
    /** A unit quaternion, exactly or to the digits given (unitVerdict). */
    isUnit: unit.exact || unit.digits !== null,
    unitExact: unit.exact,
    unitDigits: unit.digits,
    normMinusOne: unit.normMinusOne,
    log10NormOff: unit.log10Off,
    log10NormSquaredOff: unit.log10SquaredOff,
    /** log₁₀ N²(q), exact (N²(q) itself underflows to 0 for a q below about 1e-162). */
    log10NormSquared: unit.log10Squared,
    /** The sign of N(q) − 1. */
    normSide: unit.sign,
    /** log₁₀ of the largest |q⁻¹ᵢ − q*ᵢ| = |qᵢ| |1 − N²|/N² for a q unit to some digits (else −Infinity). */
    log10InverseOff,
    vectorLength,
    pq,
    normP: norm(p.p),
    normPQ: norm(pq),
  };
}
export type ConjugateNormInverseOutputs = ReturnType<typeof compute>;

/** The view's scale: the longest of 1, N(q) and 1/N(q) is drawn 1.25 long. */
export function viewScale(n: number): number {
  return n > 0 ? 1.25 / Math.max(1, n, 1 / n) : 1.25;
}

function squares(q: readonly number[]): string {
  return q.map((x) => (x < 0 || texNumSci(x).includes('times') ? `(${texNumSci(x)})^2` : `${texNumSci(x)}^2`)).join(' + ');
}

/** A quaternion for reading, like quatWords, but a part is left out only when it is 0 (1 × 10⁻⁷i stays). */
function quatSci(q: readonly number[]): string {
  const parts: string[] = [];
  q.forEach((x, i) => {
    if (x === 0) return;
    const s = numSci(Math.abs(x));
    const body = i === 0 ? s : `${s === '1' ? '' : s.includes('×') ? `${s} ` : s}${'ijk'[i - 1]}`;
    parts.push(parts.length === 0 ? (x < 0 ? `−${body}` : body) : `${x < 0 ? '−' : '+'} ${body}`);
  });
  return parts.length ? parts.join(' ') : '0';
}

/** The same in TeX, with every part written: 0.866 + 0\,i + 0\,j + 0.5\,k. */
function texQuatSci(q: readonly number[]): string {
  const parts = [texNumSci(q[0]!)];
  ['i', 'j', 'k'].forEach((unit, i) => {
    const x = q[i + 1]!;
    parts.push(`${x < 0 ? '-' : '+'} ${texNumSci(Math.abs(x))}\\,${unit}`);
  });
  return parts.join(' ');
}

/**
 * A norm (N or N²) for reading: "1 − 3.5 × 10⁻⁷" when 3 decimals would round it to 1, else numSci
 * ("2", "1.732", "1 × 10⁻³²⁰"). `log10Off` = log₁₀ |x − 1| and `sign` its side; `log10x` = log₁₀ x,
 * used when x itself underflowed to 0 (an N² of 10⁻⁶⁴⁰).
 */
function nearOne(x: number, log10Off: number, sign: number, log10x: number, tex: boolean): string {
  if (log10Off === -Infinity) return '1';
  if (log10Off < Math.log10(5e-4)) {
    if (tex) return `1 ${sign > 0 ? '+' : '-'} ${texSciFromLog10(log10Off)}`;
    return `1 ${sign > 0 ? '+' : '−'} ${sciFromLog10(log10Off)}`;
  }
  if (x === 0 && log10x > -Infinity) return tex ? texSciFromLog10(log10x) : sciFromLog10(log10x);
  return tex ? texNumSci(x) : numSci(x);
}

/** The "Unit?" readout: exactly, to the decimals given (unitVerdict), or not, and how far N(q) is from 1. */
export function unitWords(p: ConjugateNormInverseParams, o: ConjugateNormInverseOutputs): string {
  if (o.zero) return 'No: the zero quaternion has norm 0.';
  if (o.unitExact) return 'Yes: N(q) = 1, so q is a unit quaternion and its inverse is simply its conjugate, q⁻¹ = q*.';
  const n = nearOne(o.norm, o.log10NormOff, o.normSide, o.log10NormSquared / 2, false);
  if (o.unitDigits !== null) {
    const d = o.unitDigits;
    return `Yes, to ${d} decimals: N(q) = ${n}, and a unit quaternion rounded to ${d} decimals gives this q. Its inverse q*/N²(q) is its conjugate q* to within ${sciFromLog10(o.log10InverseOff)} in each part.`;
  }
  return `No: N(q) = ${n}. Dividing by the norm gives the unit quaternion q/N(q) = ${quatSci(p.q.map((x) => x / o.norm))}.`;
}

export default defineDemo({
  id: 'conjugate-norm-inverse',
  title: 'Conjugate, norm and inverse (eq. 7–8)',
  summary:
    'A quaternion q with its conjugate q*, its norm N(q) and its inverse q⁻¹ = q*/N²(q), drawn in the plane of 1 and q’s vector part, with the check q q⁻¹ = 1; a second quaternion p shows that norms multiply, N(pq) = N(p)N(q). The zero quaternion has no inverse.',
  paperRef: '§2.2, eq. 7–8',
  params,
  presets: [
    { label: 'A unit quaternion: cos 30° + k sin 30°', params: { q: [Math.sqrt(3) / 2, 0, 0, 0.5] } },
    { label: 'A real number: q = 2', params: { q: [2, 0, 0, 0] } },
    { label: 'A pure quaternion: q = i + j', params: { q: [0, 1, 1, 0] } },
    { label: 'The zero quaternion', params: { q: [0, 0, 0, 0] } },
  ],
  compute,
  readouts(p, o) {
    const rows: Readout[] = [
      { label: 'Conjugate (eq. 7)', tex: `q^{*} = ${texQuatSci(o.conjugate)}` },
      { label: 'Norm² (eq. 8)', tex: `N^2(q) = ${squares(p.q)} = ${nearOne(o.normSquared, o.log10NormSquaredOff, o.normSide, o.log10NormSquared, true)}` },
      { label: 'Norm', tex: `N(q) = ${nearOne(o.norm, o.log10NormOff, o.normSide, o.log10NormSquared / 2, true)}` },
      // q*q = N²(q), a real number: its vector part is 0 (what the computer leaves there is rounding).
      { label: 'q* q', tex: `q^{*}q = ${nearOne(o.normSquared, o.log10NormSquaredOff, o.normSide, o.log10NormSquared, true)} + 0\\,i + 0\\,j + 0\\,k` },
    ];
    if (o.inverse && o.product) {
      rows.push(
        { label: 'Inverse q*/N²(q)', tex: `q^{-1} = ${texQuatSci(o.inverse)}` },
        { label: 'Check', tex: `q\\,q^{-1} = ${texQuat(o.product)}` },
      );
    } else if (o.overflow) {
      rows.push({
        label: 'Inverse',
        text: `q is not 0, so it has an inverse, but N(q) = ${numSci(o.norm)} is so small that q* / N²(q) is too large for the computer’s numbers to hold.`,
      });
    } else {
      rows.push({
        label: 'Inverse',
        text: 'None. The zero quaternion has no inverse: N(0) = 0, so q*/N²(q) would divide by zero, and 0 times anything is 0, never 1. Every other quaternion has one.',
      });
    }
    rows.push({ label: 'Unit?', text: unitWords(p, o) });
    rows.push(
      { label: 'p q', tex: `pq = ${texQuat(o.pq)}` },
      { label: 'Norms multiply', tex: `N(pq) = ${texNumSci(o.normPQ)} = ${texNumSci(o.normP)} \\cdot ${texNumSci(o.norm)} = N(p)\\,N(q)` },
    );
    return rows;
  },
  describe(p, o) {
    if (o.zero) return 'q = 0 has conjugate 0 and norm 0, and no inverse: nothing times 0 gives 1.';
    if (o.overflow) return 'q is not 0, but so close to 0 that its inverse is too large to compute in double precision.';
    const unit = o.unitExact
      ? ' (a unit quaternion, so its inverse is its conjugate)'
      : o.unitDigits !== null
        ? ` (a unit quaternion to ${o.unitDigits} decimals, whose inverse is its conjugate to within ${sciFromLog10(o.log10InverseOff)})`
        : '';
    const n = nearOne(o.norm, o.log10NormOff, o.normSide, o.log10NormSquared / 2, false);
    return `q = ${quatSci(p.q)} has conjugate ${quatSci(o.conjugate)}, norm ${n}${unit} and inverse ${quatSci(o.inverse ?? [0, 0, 0, 0])}; q q⁻¹ = 1.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
});
