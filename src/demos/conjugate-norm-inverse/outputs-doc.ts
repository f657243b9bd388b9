// What each field of conjugate-norm-inverse's outputs means (the values the host-page API posts in ready and state),
// for the table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no
// page loads it, so the words weigh nothing in the demos' chunks. "Exact" means worked on the parts as typed, read
// as decimals (0.866025 is 866025/10⁶, not the double nearest to it).
import type { ConjugateNormInverseOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof ConjugateNormInverseOutputs, string>> = {
  conjugate: 'q* = q₀ − q₁i − q₂j − q₃k (eq. 7), scalar first.',
  normSquared: 'N²(q) = q₀² + q₁² + q₂² + q₃² (eq. 8), by the plain formula: it underflows to 0 for a q below about 1e-162 (see log10NormSquared).',
  norm: 'N(q), the length of q, computed so that it neither overflows nor underflows.',
  conjugateTimesQ: 'q* q by the Hamilton product, scalar first: N²(q) + 0i + 0j + 0k up to rounding.',
  inverse: 'q⁻¹ = q*/N²(q), scalar first; null when q = 0 (no inverse) or when it is too large for a double (overflow).',
  product: 'q q⁻¹ by the Hamilton product, scalar first: 1 up to rounding; null when inverse is null.',
  productLeft: 'q⁻¹ q, likewise.',
  zero: 'true when q = 0 (every part 0).',
  overflow: 'true when q is not 0 but q*/N²(q) has a part too large for a double (above about 1.8e308), as for q = 1e-309; inverse is then null.',
  isUnit: 'true when q is a unit quaternion: exactly (unitExact), or to the decimals it is given with (unitDigits is not null).',
  unitExact: 'true when N²(q) = 1 exactly: 1 and 0.6 + 0.8i are, 0.8660254037844386 + 0.5k (with the double nearest √3/2) is not.',
  unitDigits: 'When q is not exactly a unit: d if q is what a unit quaternion becomes with its parts rounded to d decimals, d the most decimals a part of q has (at least 3); null otherwise, and when q is exactly a unit.',
  normMinusOne: 'N(q) − 1 from the exact N²(q) − 1, as the nearest double (0 when N(q) = 1 exactly, or when it is below the doubles’ range: see log10NormOff); −1 for q = 0.',
  log10NormOff: 'log10 |N(q) − 1|, from the exact N²(q) − 1; −Infinity when N(q) = 1 exactly.',
  log10NormSquaredOff: 'log10 |N²(q) − 1|, exact; −Infinity when N²(q) = 1.',
  log10NormSquared: 'log10 N²(q), exact (finite where normSquared underflows to 0); −Infinity for q = 0.',
  normSide: 'The sign of N(q) − 1: 1 (longer than 1), −1 (shorter) or 0 (exactly 1).',
  log10InverseOff: 'For a q that is a unit to unitDigits decimals: log10 of the largest |q⁻¹ᵢ − q*ᵢ| = |qᵢ|·|1 − N²(q)|/N²(q), how far its inverse is from its conjugate; −Infinity otherwise.',
  vectorLength: '|q⃗| = √(q₁² + q₂² + q₃²), the length of q’s vector part.',
  pq: 'p q by the Hamilton product, scalar first.',
  normP: 'N(p).',
  normPQ: 'N(pq): N(p)·N(q) up to rounding.',
};
