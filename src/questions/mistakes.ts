// The mistakes a question can recognise, in words. The instructors' page alone shows these words (the article's cards
// name a mistake in each question's own feedback, with the variant's numbers), so they live apart from the types the
// article's question code loads: vite.config.ts leaves this module to the instructors' page's chunk.

/**
 * The mistakes a question can recognise from the value of a wrong answer, each with what it is, in words (for the
 * instructors' page). A question's feedback names the mistake with the variant's own numbers.
 */
export const MISTAKES = {
  'other-order': 'the product in the other order (QP for PQ, ji for ij)',
  'cross-sign': 'the cross product with its sign flipped',
  'dot-sign': 'the dot product with the wrong sign in the real part',
  'no-cross': 'the cross product left out of the product',
  'full-angle': 'the full angle where the half angle belongs (cos θ for cos θ/2)',
  'turn-not-doubled': 'the angle in Q taken as the turn, where Q v Q* turns by twice it',
  'half-of-turn': 'the half angle (the angle on the 3-sphere) where the turn belongs',
  'other-direction': 'the turn the other way (Q* v Q for Q v Q*, −θ for θ)',
  'conjugate-for-inverse': 'the conjugate taken for the inverse of a non-unit quaternion',
  'norm-not-squared': 'dividing by N(q) where the inverse divides by N²(q)',
  transposed: 'the transposed matrix (row and column swapped)',
  'not-normalised': 'the axis used without normalising it to length 1',
  printed: 'the formula as the paper printed it, with its misprint',
  'euler-order': 'the Euler angles multiplied in the other order',
  'euler-sum': 'the sum of yaw and roll where gimbal lock keeps their difference (or the other way round)',
  'bgr-as-rgb': 'a colour stored as BGR read as RGB (the turn goes the other way)',
  'modulus-assumed': 'the law of the modulus assumed, where Table 1 shows it fails',
  'other-rule': 'the other rule for ij = ji (−1 for +1)',
  'not-zero': 'zero, where only a perpendicular v makes it zero',
  'along-axis': 'v along q⃗, which makes the real part of Q v as large as it gets, where it must be perpendicular',
  'square-rule': 'the rule for a square (i² = −1) used for a product of two different units',
  'quarter-angle': 'tan(θ/2) where the projection of q = cos(θ/2) + û sin(θ/2) gives tan(θ/4)',
  'long-way': 'the long way round, 360° minus the short turn',
  'minus-q': 'the other quaternion of the same rotation, −q, where the point q itself is asked',
  'not-unit': 'a quaternion that is not of length 1',
  'quarter-turn': 'a quarter turn, where a half-turn is needed',
  'full-turn': 'the wrong number of full turns (q = 1 for q = −1, or the other way round)',
  'given-changed': 'a setting the question gives was changed',
  misconception: 'a known misconception, explained in the option itself',
} as const;
