// What each question asks, in a few words, by the question's id: the instructors' list of questions and the embed
// page's list show these words, and the article's cards never do (a card shows the prompt itself), so they live apart
// from the questions the article loads, as the mistakes' words do (mistakes.ts): vite.config.ts leaves this module to
// the chunks of the pages that read it.

export const ASKS: Readonly<Record<string, string>> = {
  's1-glrotated-entry': 'An entry of the glRotated matrix of eq. 1 for a given axis and angle.',
  's1-120-about-111': 'Where a basis vector goes under glRotated(±120°, 1, 1, 1).',
  's1-swap-axes': 'Set an axis and an angle whose matrix swaps two basis vectors.',
  's1-not-euler-angles': 'What eq. 1 is built from: one axis and one angle, not Euler angles.',
  's2-table1-modulus': 'The squared length |z₁z₂|² of a product of triplets, as in Table 1.',
  's2-modulus-why': 'Why multiplying triplets breaks the law of the modulus.',
  's2-unit-product': 'The product of two of i, j, k in a given order (ij = k but ji = −k).',
  's2-ijk-cell': 'Pick the cell of the table whose product is a given signed unit.',
  's2-product-eq6': 'The Hamilton product PQ of two quaternions, by eq. 6.',
  's2-inverse': 'The inverse q⁻¹ = q*/N²(q) of a quaternion that is not a unit quaternion.',
  's3-qv-real': 'The real part of Q v, one quaternion times a vector.',
  's3-pure-v': 'Set a vector v for which Q v happens to be a vector.',
  's3-why-pure': 'Why Q v Q* is a vector for every v.',
  's4-j-about-i': 'Where Q v Q* takes j, with Q = cos α + i sin α in the paper’s encoding (the turn is 2α).',
  's4-half-angle': 'The unit quaternion Q = cos(θ/2) + û sin(θ/2) of a turn by θ.',
  's4-minus-q': 'What the object does when q is replaced by −q.',
  's4-full-turn': 'Set the turn so that the object is back where it started, with q = −1 (or q = 1 again).',
  's5-matrix-entry': 'An entry of the matrix M(Q) of Q v Q* for a given unit quaternion.',
  's5-transpose-turn': 'Where the transposed matrix M(Q)ᵀ takes a vector (the turn by −θ).',
  's5-transpose-meaning': 'What the transposed matrix M(Q)ᵀ is.',
  's6-incomplete-turn': 'Why the paper saw the turn about y as incomplete (and about x as a straight line).',
  's6-front-view': 'Where the paper’s simulation puts a point of the circle turned about y or x, depth included.',
  's6-blue-about-green': 'The colour flat blue becomes when turned about green, with RGB or BGR order and M or Mᵀ.',
  's7-gimbal-same-orientation': 'At gimbal lock, the roll that gives the same orientation with another yaw.',
  's7-euler-order': 'The quaternion of three Euler angles in the order ZYX, q = q_z(ψ) q_y(θ) q_x(φ).',
  's7-slerp-speed': 'The angular speed of slerp from A to B (the turn from A to B the short way).',
  's7-nlerp-vs-slerp': 'How nlerp differs from slerp between the same two orientations.',
  's7-pq-qp': 'Where the nose points after the rotation PQ (Q first, then P).',
  's7-3sphere-distance': 'Set the angle whose quaternion projects to a given distance from the centre.',
  's7-3sphere-point': 'The unit quaternion that the projection from −1 sends to a given point.',
};

/** What the question `id` asks, in a few words. Every question has them: without, its list entry would throw. */
export function asksOf(id: string): string {
  const words = ASKS[id];
  if (words === undefined) throw new RangeError(`asksOf: no words for the question ${id}`);
  return words;
}
