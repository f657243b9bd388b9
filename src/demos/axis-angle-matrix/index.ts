// Demo axis-angle-matrix (paper §1, eq. 1): glRotated(β, u_x, u_y, u_z) as its 4×4 homogeneous
// matrix, with c = cos β and s = sin β put into every entry, turning an asymmetric letter F about
// the axis û through the origin. The printed eq. 1 has two wrong entries in its third row (ERRATA 1);
// the toggle draws what that matrix would do.
import { angle3, axisAngleMatrix4, degToRad, determinant3, length3, maxAbsDiff, normalize3, radToDeg } from '../../math/index.ts';
import type { Mat3, Mat4, Vec3 } from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { deg, degKeep, num, texNum, texVec, vecWords } from '../common/format.ts';
import { SHOWN_TOLERANCE, notRotationWhy, printedMatrix4, type MisprintVerdict } from '../common/eq1.ts';

const params = [
  basisAxis({ default: [2, 3, 6], help: 'The axis of glRotated; any non-zero vector, normalised to û before use.', morePresets: [{ label: '(2, 3, 6)', value: [2, 3, 6] }] }),
  param.angle({
    name: 'angle',
    label: 'Angle β',
    default: 60,
    min: -360,
    max: 360,
    step: 1,
    playSeconds: 12,
    help: 'The angle of glRotated, counter-clockwise seen from the tip of û.',
  }),
  param.toggle({
    name: 'printed',
    label: 'Also draw the F under eq. 1 as printed (with its misprint)',
    default: false,
    help: 'Adds the image of the F under the matrix exactly as the paper printed it, for comparison.',
  }),
] as const;

export type AxisAngleMatrixParams = ParamsOf<typeof params>;

/** The LocalState key of the matrix entry the reader picked (the panel sets it, the view highlights it). */
export const CELL_KEY = 'cell';

/** The upper-left 3×3 block of a row-major 4×4. */
export function block3(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/** Columns j of the 3×3 block: where i, j, k go. */
function column(m: Mat4, j: number): [number, number, number] {
  return [m[j]!, m[4 + j]!, m[8 + j]!];
}

/** How far RᵀR is from the identity (0 for a rotation). */
function orthogonalityError(m: Mat3): number {
  let worst = 0;
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) {
      let dot = 0;
      for (let r = 0; r < 3; r++) dot += m[r * 3 + a]! * m[r * 3 + b]!;
      worst = Math.max(worst, Math.abs(dot - (a === b ? 1 : 0)));
    }
  }
  return worst;
}

/**
 * Why the whole printed matrix is exactly right here, or null. Both misprinted entries vanish exactly
 * when c = 1, or when û = ±i, ±j, ±k or ±(1, 1, 1)/√3 (common/eq1.ts derives it); the axis is tested as the
 * reader set it (normalising keeps its zeros and equal components).
 */
export function exactAgreement(axis: Vec3, angleDeg: number): string | null {
  const [x, y, z] = axis;
  const sign = (a: number): string => (a > 0 ? '' : '−');
  const reasons: string[] = [];
  if (angleDeg % 360 === 0) reasons.push(`β = ${deg(angleDeg)}, a whole number of turns (c = 1)`);
  if (y === 0 && z === 0) reasons.push(`û = ${sign(x)}i`);
  else if (x === 0 && z === 0) reasons.push(`û = ${sign(y)}j`);
  else if (x === 0 && y === 0) reasons.push(`û = ${sign(z)}k`);
  else if (x === y && y === z) reasons.push(`û = ${sign(x)}(1, 1, 1)/√3`);
  return reasons.length ? reasons.join(' and ') : null;
}

export function compute(p: AxisAngleMatrixParams) {
  const unitAxis = normalize3(p.axis);
  const beta = degToRad(p.angle);
  const c = Math.cos(beta);
  const s = Math.sin(beta);
  const matrix = axisAngleMatrix4(p.axis, beta);
  const printed = printedMatrix4(unitAxis, c, s);
  const r3 = block3(matrix);
  const p3 = block3(printed);
  // Printed − correct, entry by entry, in the two entries that differ (row 3, columns 1 and 2).
  const diff31 = printed[8] - matrix[8];
  const diff32 = printed[9] - matrix[9];
  const misprintGap = maxAbsDiff(printed, matrix);
  const exact = exactAgreement(p.axis, p.angle);
  const misprintVerdict: MisprintVerdict['kind'] = exact !== null ? 'exact' : misprintGap < SHOWN_TOLERANCE ? 'hidden' : 'shown';
  const printedI = column(printed, 0);
  const printedJ = column(printed, 1);
  const printedK = column(printed, 2);
  return {
    unitAxis,
    c,
    s,
    matrix,
    printed,
    /** Largest difference between the printed and the correct matrix (0 when `exactReason` is not null). */
    misprintGap,
    diff31,
    diff32,
    /** Why the printed matrix is exactly right for these parameters, or null when it is not. */
    exactReason: exact,
    /** 'exact': right; 'hidden': wrong by less than SHOWN_TOLERANCE; 'shown': wrong by more. */
    misprintVerdict,
    det: determinant3(r3),
    orthogonality: orthogonalityError(r3),
    printedDet: determinant3(p3),
    printedOrthogonality: orthogonalityError(p3),
    /** Where the printed matrix sends i, j and k (its columns), and what that does to the F. */
    printedI,
    printedJ,
    printedK,
    /** The F lies in the j–k plane: its thickness is along i, its bars along j, its stem along k. */
    printedStretch: [length3(printedI), length3(printedJ), length3(printedK)] as const,
    /** The angle between the images of the bars (j) and the stem (k), degrees; null if one is 0. */
    printedBarStemAngle: length3(printedJ) > 1e-12 && length3(printedK) > 1e-12 ? radToDeg(angle3(printedJ, printedK)) : null,
    imageI: column(matrix, 0),
    imageJ: column(matrix, 1),
    imageK: column(matrix, 2),
  };
}
export type AxisAngleMatrixOutputs = ReturnType<typeof compute>;

/** The verdict on eq. 1 as printed, for the readout "As printed". */
export function printedVerdictWords(o: AxisAngleMatrixOutputs): string {
  switch (o.misprintVerdict) {
    case 'exact':
      return `Eq. 1 as printed agrees here: both differences are 0, because ${o.exactReason}.`;
    case 'hidden':
      return 'Eq. 1 as printed is off here by less than 0.001, which the three decimals shown can hide; it is not right, though: both differences are 0 only when û is ±i, ±j, ±k or ±(1, 1, 1)/√3, or β is a whole number of turns.';
    case 'shown': {
      const row = (m: Mat4): string => [m[8], m[9], m[10]].map((x) => num(x)).join(', ');
      return `Row 3 as printed is (${row(o.printed)}), not (${row(o.matrix)}): the printed matrix is not a rotation (${notRotationWhy(o.printedDet)}).`;
    }
  }
}

/** What the printed matrix does to the F, for the readout shown while the printed F is drawn. */
export function printedFWords(o: AxisAngleMatrixOutputs): string {
  const [ti, bj, sk] = o.printedStretch.map((x) => num(x));
  const angle = o.printedBarStemAngle;
  // Angles are written to one decimal: within 0.05° of 90° the sentence would show 90° anyway.
  const meet = angle === null ? '' : Math.abs(angle - 90) < 0.05 ? ', and bars and stem still meet at 90°' : `, and bars and stem meet at ${deg(angle)}, not 90°`;
  return `Eq. 1 as printed sends i to ${vecWords(o.printedI)}, j to ${vecWords(o.printedJ)} and k to ${vecWords(o.printedK)} (determinant ${num(o.printedDet)}): it multiplies the F's thickness (along i) by ${ti}, its bars (along j) by ${bj} and its stem (along k) by ${sk}${meet}.`;
}

export default defineDemo({
  id: 'axis-angle-matrix',
  title: 'glRotated as a matrix (eq. 1)',
  summary:
    'The 4×4 matrix that glRotated(β, uₓ, u_y, u_z) builds, with c = cos β and s = sin β substituted into every entry, turning a letter F about the axis û; each entry can be traced to its term, and the paper’s misprinted third row can be drawn beside the correct one.',
  paperRef: '§1, eq. 1',
  params,
  presets: [
    { label: 'Quarter turn about k', params: { axis: [0, 0, 1], angle: 90 } },
    { label: 'Half turn about i', params: { axis: [1, 0, 0], angle: 180 } },
    { label: '120° about (1, 1, 1): i → j → k', params: { axis: [1, 1, 1], angle: 120 } },
    { label: 'The misprint at work', params: { axis: [1, -1, 1], angle: 120, printed: true } },
  ],
  compute,
  readouts(p, o) {
    const rows: Readout[] = [
      { label: 'Unit axis', tex: `\\hat u = ${texVec(o.unitAxis)}` },
      { label: 'c', tex: `c = \\cos ${texNum(p.angle, 1)}^\\circ = ${texNum(o.c)}` },
      { label: 's', tex: `s = \\sin ${texNum(p.angle, 1)}^\\circ = ${texNum(o.s)}` },
      { label: 'A rotation?', tex: `\\det R = ${texNum(o.det)},\\ R^{\\mathsf T}R = I` },
    ];
    rows.push(
      // Printed − correct in the two misprinted entries, entry by entry.
      { label: 'Printed − correct, (3, 1)', tex: `(1-c)\\,u_x(u_y - u_z) = ${texNum(o.diff31)}` },
      { label: 'Printed − correct, (3, 2)', tex: `(1-c)\\,u_z(u_x - u_y) = ${texNum(o.diff32)}` },
      { label: 'As printed', text: printedVerdictWords(o) },
    );
    if (p.printed) rows.push({ label: 'The F as printed', text: printedFWords(o) });
    return rows;
  },
  describe(p, o) {
    return `glRotated(${num(p.angle, 1)}, ${o.unitAxis.map((x) => num(x)).join(', ')}) puts c = ${num(o.c)} and s = ${num(o.s)} into eq. 1 and turns the F ${degKeep(p.angle)} about ${vecWords(o.unitAxis)}: i goes to ${vecWords(o.imageI)}, j to ${vecWords(o.imageJ)}, k to ${vecWords(o.imageK)}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});

