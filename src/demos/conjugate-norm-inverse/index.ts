// Demo conjugate-norm-inverse (paper §2.2, eq. 7–8): a quaternion q, its conjugate q*, its norm N(q),
// its inverse q⁻¹ = q*/N²(q) and the check q q⁻¹ = 1; a second quaternion p shows N(pq) = N(p)N(q).
// The zero quaternion has no inverse, and says so.
import { conjugate, inverse, multiply, norm, normSquared, vectorPart, length3, type Quat } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { num, quatWords, texNum, texQuat } from '../format.ts';

const params = [
  param.quaternion({ name: 'q', label: 'q = q₀ + q₁i + q₂j + q₃k', default: [1, 1, 1, 1], min: -3, max: 3, step: 0.1, help: 'The quaternion to conjugate and invert.' }),
  param.quaternion({ name: 'p', label: 'p, a second quaternion', componentLabels: ['p₀', 'p₁', 'p₂', 'p₃'], default: [2, 1, 0, 2], min: -3, max: 3, step: 0.1, help: 'Used only for the norm of a product, N(pq) = N(p)N(q).' }),
] as const;

export type ConjugateNormInverseParams = ParamsOf<typeof params>;

export const UNIT_TOLERANCE = 1e-9;

export function compute(p: ConjugateNormInverseParams) {
  const q = p.q;
  const zero = q.every((x) => x === 0);
  // A q this close to 0 (N(q) below about 1e-154) has an inverse too large for double precision.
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
    isUnit: Math.abs(n - 1) < UNIT_TOLERANCE,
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
  return q.map((x) => (x < 0 ? `(${texNum(x)})^2` : `${texNum(x)}^2`)).join(' + ');
}

export default defineDemo({
  id: 'conjugate-norm-inverse',
  title: 'Conjugate, norm and inverse (eq. 7–8)',
  summary:
    'A quaternion q with its conjugate q*, its norm N(q) and its inverse q⁻¹ = q*/N²(q), drawn in the plane of 1 and q’s vector part, with the check q q⁻¹ = 1; a second quaternion p shows that norms multiply, N(pq) = N(p)N(q). The zero quaternion has no inverse.',
  paperRef: '§2.2, eq. 7–8',
  params,
  presets: [
    { label: 'A unit quaternion: cos 30° + k sin 30°', params: { q: [0.866025, 0, 0, 0.5] } },
    { label: 'A real number: q = 2', params: { q: [2, 0, 0, 0] } },
    { label: 'A pure quaternion: q = i + j', params: { q: [0, 1, 1, 0] } },
    { label: 'The zero quaternion', params: { q: [0, 0, 0, 0] } },
  ],
  compute,
  readouts(p, o) {
    const rows: Readout[] = [
      { label: 'Conjugate (eq. 7)', tex: `q^{*} = ${texQuat(o.conjugate)}` },
      { label: 'Norm² (eq. 8)', tex: `N^2(q) = ${squares(p.q)} = ${texNum(o.normSquared)}` },
      { label: 'Norm', tex: `N(q) = ${texNum(o.norm)}` },
      { label: 'q* q', tex: `q^{*}q = ${texQuat(o.conjugateTimesQ)}` },
    ];
    if (o.inverse && o.product) {
      rows.push(
        { label: 'Inverse q*/N²(q)', tex: `q^{-1} = ${texQuat(o.inverse)}` },
        { label: 'Check', tex: `q\\,q^{-1} = ${texQuat(o.product)}` },
      );
    } else if (o.overflow) {
      rows.push({
        label: 'Inverse',
        text: `q is not 0, so it has an inverse, but N(q) = ${num(o.norm, 6)} is so small that q* / N²(q) is too large for the computer’s numbers to hold.`,
      });
    } else {
      rows.push({
        label: 'Inverse',
        text: 'None. The zero quaternion has no inverse: N(0) = 0, so q*/N²(q) would divide by zero, and 0 times anything is 0, never 1. Every other quaternion has one.',
      });
    }
    rows.push({
      label: 'Unit?',
      text: o.zero
        ? 'No: the zero quaternion has norm 0.'
        : o.isUnit
          ? 'Yes: N(q) = 1, so q is a unit quaternion and its inverse is simply its conjugate, q⁻¹ = q*.'
          : `No: N(q) = ${num(o.norm)}. Dividing by the norm gives the unit quaternion q/N(q) = ${quatWords(p.q.map((x) => x / o.norm))}.`,
    });
    rows.push(
      { label: 'p q', tex: `pq = ${texQuat(o.pq)}` },
      { label: 'Norms multiply', tex: `N(pq) = ${texNum(o.normPQ)} = ${texNum(o.normP)} \\cdot ${texNum(o.norm)} = N(p)\\,N(q)` },
    );
    return rows;
  },
  describe(p, o) {
    const q = quatWords(p.q);
    if (o.zero) return 'q = 0 has conjugate 0 and norm 0, and no inverse: nothing times 0 gives 1.';
    if (o.overflow) return 'q is not 0, but so close to 0 that its inverse is too large to compute in double precision.';
    const unit = o.isUnit ? ' (a unit quaternion, so its inverse is its conjugate)' : '';
    return `q = ${q} has conjugate ${quatWords(o.conjugate)}, norm ${num(o.norm)}${unit} and inverse ${quatWords(o.inverse ?? [0, 0, 0, 0])}; q q⁻¹ = 1.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
});
