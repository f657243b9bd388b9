// Demo axis-angle-matrix (paper §1, eq. 1): glRotated(β, u_x, u_y, u_z) as its 4×4 homogeneous
// matrix, with c = cos β and s = sin β put into every entry, turning an asymmetric letter F about
// the axis û through the origin. The printed eq. 1 has two wrong entries in its third row (ERRATA 1);
// the toggle draws what that matrix would do.
import './style.css';
import { axisAngleMatrix4, degToRad, determinant3, maxAbsDiff, normalize3 } from '../../math/index.ts';
import type { Mat3, Mat4 } from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';
import { deg, num, texNum, texVec, vecWords } from '../format.ts';
import { createPanel } from './panel.ts';
import { printedMatrix4 } from './terms.ts';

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

export function compute(p: AxisAngleMatrixParams) {
  const unitAxis = normalize3(p.axis);
  const beta = degToRad(p.angle);
  const c = Math.cos(beta);
  const s = Math.sin(beta);
  const matrix = axisAngleMatrix4(p.axis, beta);
  const printed = printedMatrix4(unitAxis, c, s);
  const r3 = block3(matrix);
  const p3 = block3(printed);
  return {
    unitAxis,
    c,
    s,
    matrix,
    printed,
    /** Largest difference between the printed and the correct matrix (0 for an axis along i, j or k). */
    misprintGap: maxAbsDiff(printed, matrix),
    det: determinant3(r3),
    orthogonality: orthogonalityError(r3),
    printedDet: determinant3(p3),
    printedOrthogonality: orthogonalityError(p3),
    imageI: column(matrix, 0),
    imageJ: column(matrix, 1),
    imageK: column(matrix, 2),
  };
}
export type AxisAngleMatrixOutputs = ReturnType<typeof compute>;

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
    rows.push({
      label: 'As printed',
      text:
        o.misprintGap < 1e-9
          ? 'Eq. 1 as printed agrees here: û lies along i, j or k (or β = 0).'
          : `Row 3 as printed is (${[o.printed[8], o.printed[9], o.printed[10]].map((x) => num(x)).join(', ')}), determinant ${num(o.printedDet)}: not a rotation.`,
    });
    return rows;
  },
  describe(p, o) {
    return `glRotated(${num(p.angle, 1)}, ${o.unitAxis.map((x) => num(x)).join(', ')}) puts c = ${num(o.c)} and s = ${num(o.s)} into eq. 1 and turns the F ${deg(p.angle)} about ${vecWords(o.unitAxis)}: i goes to ${vecWords(o.imageI)}, j to ${vecWords(o.imageJ)}, k to ${vecWords(o.imageK)}.`;
  },
  panel: createPanel,
  loadView: () => import('./view.ts').then((m) => m.createView),
});

