// What each field of color-rotation's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page loads
// it, so the words weigh nothing in the demos' chunks. Colours are (red, green, blue) vectors of the cube [0, 1]³
// unless said otherwise; 3×3 matrices are row by row.
import type { ColorRotationOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof ColorRotationOutputs, string>> = {
  unitAxis: 'The colour axis, normalised, as (red, green, blue).',
  storedAxis: 'The axis as the code stores it: unitAxis, or (blue, green, red) in BGR order.',
  q: 'The code’s quaternion, cos(θ/2) + storedAxis·sin(θ/2), scalar first: about the axis in the stored channel order.',
  matrix: 'The matrix the code multiplies each stored colour by: M, the rotation matrix of q (Q v Q*), or its transpose Mᵀ (Q* v Q) with direction=cw.',
  effective: 'What matrix does to (red, green, blue) vectors: matrix itself in RGB order, P·matrix·P in BGR order (P swaps the first and third components).',
  effectiveAngle: 'The turn the colours really make about unitAxis, in degrees, counter-clockwise seen from its tip: θ, negated once for BGR order and once for the transposed matrix.',
  centre: 'The colour of the image’s centre pixel (bytes / 255); null for the reader’s own file, which compute() does not read.',
  centreTurned: 'That colour turned, before clipping (it may leave the cube); null for the reader’s file.',
  centreShown: 'centreTurned clipped to [0, 1]: what the pixel shows; null for the reader’s file.',
  clippedShare: 'The share, 0 to 1, of the image’s pixels whose turned colour leaves the cube by more than half a byte step (0.5/255) in a component, on the CPU path; null for the reader’s file.',
  clippedCount: 'How many pixels that is; null for the reader’s file.',
  pixelCount: 'How many pixels the image has, width × height; null for the reader’s file.',
  redTo: 'Where the code’s turn sends red, (1, 0, 0), before clipping.',
  greenTo: 'Where it sends green, (0, 1, 0), before clipping.',
  blueTo: 'Where it sends blue, (0, 0, 1), before clipping.',
};
