// What each field of hamilton-product's outputs means (the values the host-page API posts in ready and state), for
// the table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks.
import type { HamiltonProductOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof HamiltonProductOutputs, string>> = {
  pv: 'p⃗ = (p₁, p₂, p₃), the vector part of P.',
  qv: 'q⃗ = (q₁, q₂, q₃), the vector part of Q.',
  pq: 'PQ by the Hamilton product (eq. 6), scalar first.',
  qp: 'QP by the Hamilton product, scalar first.',
  dot: 'p⃗·q⃗.',
  pxq: 'p⃗ × q⃗, worked exactly on the components as set (read as decimals), as the nearest doubles.',
  qxp: 'q⃗ × p⃗ = −(p⃗ × q⃗).',
  difference: 'PQ − QP, scalar first: 0 + 2 p⃗ × q⃗ up to rounding.',
  twoCross: '2 p⃗ × q⃗.',
  commute: 'true when PQ = QP: exactly when p⃗ × q⃗ = 0 (p⃗ and q⃗ parallel, or one of them 0), decided on the exact cross product.',
  crossWords: 'p⃗ × q⃗ in words ("k", "(0.5, 0, −1)"), no part that is not 0 written as 0.',
  twoCrossWords: '2 p⃗ × q⃗ in words, likewise.',
};
