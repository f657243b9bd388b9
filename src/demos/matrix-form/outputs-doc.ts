// What each field of matrix-form's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks.
import type { MatrixFormOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof MatrixFormOutputs, string>> = {
  q: 'The quaternion Q = cos(θ/2) + u sin(θ/2), scalar first, whether transpose is on or off.',
  matrix: 'The 3×3 matrix M(Q) of v ↦ Q v Q* (§5’s final matrix, corrected), row by row.',
  w: 'The turned vector: matrix times v, or transposed times v when transpose is on.',
  unitAxis: 'The axis u, normalised.',
  glMatrix: 'Eq. 1’s (glRotated’s) matrix R_u(θ) for the same axis and angle, row by row: equal to matrix up to rounding.',
  maxDiff: 'The largest entry of |M(Q) − R_u(θ)|: 0 up to rounding.',
  paperMatrix: 'The final matrix of §5 written the paper’s way (2q0² − 1 + 2q1², …, its row 1, column 3 corrected), row by row, from Q.',
  transposed: 'The transpose of matrix, row by row: the matrix of Q* v Q, the turn by −θ.',
  applied: 'The matrix applied to v: matrix, or transposed when transpose is on.',
  t1: 'Eq. 11’s first term, v(2q0² − 1), with q0 the real part of Q (the same for Q*).',
  t2: 'Eq. 11’s second term, 2(q⃗·v)q⃗, with q⃗ the vector part of Q (of Q* when transpose is on, which leaves the term as it is).',
  t3: 'Eq. 11’s third term, 2q0(q⃗×v), with the vector part of Q (of Q* when transpose is on, which turns its sign).',
  afterT1: 'Where the second term’s arrow starts: t1.',
  afterT2: 'Where the third term’s arrow starts: t1 + t2.',
  sumError: 'The largest entry of |t1 + t2 + t3 − w|: 0 up to rounding.',
  sandwichError: 'The largest entry of |Q v Q* − w| (Q* v Q for the transpose), with quaternion products: 0 up to rounding.',
  inverseError: 'The largest entry of |M Mᵀ − I|, M = matrix: the transpose is the inverse, 0 up to rounding.',
  transposeVsOpposite: 'The largest entry of |Mᵀ − R_u(−θ)|: the transpose is eq. 1’s matrix for the opposite angle, 0 up to rounding.',
};
