// What each field of circle-simulation's outputs means (the values the host-page API posts in ready and state), for
// the table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks. 4×4 matrices are row by row, as Table 3's pipeline.
import type { CircleSimulationOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof CircleSimulationOutputs, string>> = {
  q: 'Table 3’s Q: Q.w = cos(angle/2), Q.u = sin(angle/2) times the unit axis; scalar first.',
  unitAxis: 'The axis, normalised.',
  v: 'The tracked point of the circle, (cos t, sin t, 0), t in degrees.',
  w: 'Q v Q*, the tracked point turned by the angle about the axis.',
  mat: 'ExportToMatrix(Q): the rotation matrix of Q as a 4×4 homogeneous matrix, last row and column 0, 0, 0, 1.',
  modelview: 'GL_MODELVIEW before the point’s matrix is multiplied in: a translation by −5 along z (the camera 5 units back), the same for every state.',
  mv: 'GL_MODELVIEW × mat, the matrix Table 3 draws the point with: the turn, then the camera’s translation by −5 along z.',
  eye: 'mv times (v, 1): the point in the camera’s coordinates, 4 numbers: w − 5k (up to rounding), then 1.',
  screen: 'Where the paper’s front view, down the z axis, draws the point: w’s x and y.',
  depth: 'w’s z, which the paper’s front view cannot show.',
  orbitCentre: 'The centre of the point’s whole path, a circle about the axis: the foot of v on the axis, (v·û)û.',
  orbitRadius: 'The radius of that path, |v − orbitCentre|: below 1e-9 the point counts as on the axis, and does not move.',
};
