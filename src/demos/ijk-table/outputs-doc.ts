// What each field of ijk-table's outputs means (the values the host-page API posts in ready and state), for the
// table on the instructors' page. Only the build (scripts/prerender.ts) and the tests read this file: no page
// loads it, so the words weigh nothing in the demos' chunks. The product is row times col, row on the left.
import type { IjkTableOutputs } from './index.ts';

export const OUTPUTS_DOC: Readonly<Record<keyof IjkTableOutputs, string>> = {
  product: 'The product row·col as text, by the Hamilton product: "1", "−1", "i", "−k" and so on (with the minus sign −).',
  reversed: 'The product the other way, col·row, as text.',
  sign: 'The sign of the product: 1 or −1.',
  unit: 'Which unit the product is plus or minus: 0 for 1, 1 for i, 2 for j, 3 for k.',
  vector: 'The product’s i, j and k parts: ±1 in one of them, or [0, 0, 0] when the product is ±1.',
  commute: 'true when row·col = col·row.',
  cycle: '"forward" when row → col goes with the cycle i → j → k → i (the product is plus the third unit), "backward" when against it (minus the third unit), "square" for one of i, j, k times itself (−1), "identity" when a factor is 1.',
};
