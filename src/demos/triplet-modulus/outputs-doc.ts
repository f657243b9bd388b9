// What each field of triplet-modulus's outputs means (the values the host-page API posts in ready and state), for
// the table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks. z₁ = a₁ + b₁i + c₁j (+ d₁k), z₂ likewise.
import type { TripletModulusOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof TripletModulusOutputs, string>> = {
  product: 'z₁z₂: 3 numbers (a + bi + cj) by Table 1’s rule, i² = j² = −1 and ij = ji = ±1; with the fourth unit, 4 numbers, the quaternion product, scalar first.',
  mod1: '|z₁|², the squared modulus: the sum of the squares of z₁’s parts (3, or 4 with the fourth unit).',
  mod2: '|z₂|², likewise.',
  lhs: '|z₁|²|z₂|² = mod1 × mod2.',
  rhs: '|z₁z₂|², the squared modulus of product.',
  holds: 'true when the modulus law |z₁z₂|² = |z₁|²|z₂|² holds, decided exactly on the parts as set, read as decimals (no rounding tolerance).',
  gap: '|z₁z₂|² − |z₁|²|z₂|², worked exactly, as the nearest double: 0 when the law holds (or when it is below the doubles’ range: see log10Gap).',
  log10Gap: 'log10 of the size of gap, exact also below the doubles’ range; −Infinity when the law holds.',
  gapSign: 'The sign of gap: 1, −1, or 0 when the law holds.',
  mixed: 'b₁c₂ + c₁b₂, worked exactly, as the nearest double: the mixed sum that ij = ji = ±1 puts, times ±1, into the real part of the triplet product (computed with the fourth unit too).',
  missing: 'b₁c₂ − c₁b₂, likewise: the k part a triplet has no unit for.',
  mixedWords: '±(b₁c₂ + c₁b₂), the mixed sum times the rule’s sign, in words from its exact value (never “0” unless it is 0).',
  missingWords: 'b₁c₂ − c₁b₂ in words, likewise.',
};
