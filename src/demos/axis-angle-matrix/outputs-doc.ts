// What each field of axis-angle-matrix's outputs means (the values the host-page API posts in ready and state), for
// the table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks. The F lies in the j–k plane: its thickness is along i,
// its bars along j, its stem along k.
import type { AxisAngleMatrixOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof AxisAngleMatrixOutputs, string>> = {
  unitAxis: 'The axis û, normalised.',
  c: 'c = cos β.',
  s: 's = sin β.',
  matrix: 'glRotated’s 4×4 homogeneous matrix (eq. 1, corrected) for û and β, row by row: its last row and column are 0, 0, 0, 1.',
  printed: 'Eq. 1 exactly as the paper prints it (row 3, columns 1 and 2 misprinted), 4×4, row by row.',
  misprintGap: 'The largest entry of |printed − matrix|.',
  diff31: 'Printed minus correct in row 3, column 1: (1 − c)u_x(u_y − u_z).',
  diff32: 'Printed minus correct in row 3, column 2: (1 − c)u_z(u_x − u_y).',
  exactReason: 'Why the printed matrix is exactly right here, in words: β a whole number of turns, or û = ±i, ±j, ±k or ±(1, 1, 1)/√3, tested exactly on the axis as set; null when it is not exactly right.',
  misprintVerdict: '"exact" (exactReason is not null), "hidden" (wrong, but misprintGap is below 0.001, which three decimals can hide) or "shown" (wrong by 0.001 or more).',
  det: 'The determinant of matrix’s 3×3 block: 1 up to rounding.',
  orthogonality: 'The largest entry of |RᵀR − I|, R matrix’s 3×3 block: 0 up to rounding.',
  printedDet: 'The determinant of printed’s 3×3 block.',
  printedOrthogonality: 'The largest entry of |PᵀP − I|, P printed’s 3×3 block: 0 up to rounding where the printed matrix is right.',
  printedI: 'Where the printed matrix sends i: the first column of its 3×3 block.',
  printedJ: 'Where the printed matrix sends j: its second column.',
  printedK: 'Where the printed matrix sends k: its third column.',
  printedStretch: 'The lengths of printedI, printedJ and printedK: what the printed matrix multiplies the F’s thickness, bars and stem by (1, 1, 1 for a rotation).',
  printedBarStemAngle: 'The angle between printedJ and printedK, in degrees: where the F’s bars and stem meet (90 for a rotation); null when one of them is shorter than 1e-12.',
  imageI: 'Where matrix sends i: the first column of its 3×3 block.',
  imageJ: 'Where matrix sends j: its second column.',
  imageK: 'Where matrix sends k: its third column.',
};
