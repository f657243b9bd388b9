// The final matrix of §5 written the paper's way, shared by matrix-form and errata.
import type { Mat3, Quat } from '../../math/index.ts';

/** The final matrix of §5 in the paper's own form (2q0² − 1 + 2q1², …), with row 1, column 3 corrected. */
export function paperFormMatrix(q: Quat): Mat3 {
  const [q0, q1, q2, q3] = q;
  const d = 2 * q0 * q0 - 1;
  return [
    d + 2 * q1 * q1, 2 * q1 * q2 - 2 * q0 * q3, 2 * q1 * q3 + 2 * q0 * q2,
    2 * q1 * q2 + 2 * q0 * q3, d + 2 * q2 * q2, 2 * q2 * q3 - 2 * q0 * q1,
    2 * q1 * q3 - 2 * q0 * q2, 2 * q2 * q3 + 2 * q0 * q1, d + 2 * q3 * q3,
  ];
}
