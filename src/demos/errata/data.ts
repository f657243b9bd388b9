// Constants of the errata demo: the items it shows, what Table 1 prints, and §4's worked example.
// The items' names, and which erratum of the article each belongs to, are in src/demos/errata/notes.ts,
// the one list of the errata the page notes.
import type { Triplet, Vec3 } from '../../math/index.ts';
import type { DemoCardId } from './notes.ts';

/** The cards, in the panel's order. */
export const ITEMS = ['eq1', 'term1', 'term2', 'term3', 'final', 'table1', 'closure', 'triple', 'example', 'table3'] as const satisfies readonly DemoCardId[];
export type ItemId = (typeof ITEMS)[number];

/**
 * The items whose check runs on the reader's own numbers (axis, angle, v), counted by the readout
 * "Printed formulas". Table 1's arithmetic, §4's worked example and §6's table number are the same
 * whatever the reader sets, so they are not counted (Table 1's card tries the reader's triplets on the
 * law of moduli, which is not the misprint).
 */
export const LIVE_ITEMS = ['eq1', 'term1', 'term2', 'term3', 'final', 'closure', 'triple'] as const satisfies readonly ItemId[];

/** Table 1's triplets, z1 = 1 + 2i + 6j and z2 = −4 + 3i + 7j. */
export const PAPER_Z1: Triplet = [1, 2, 6];
export const PAPER_Z2: Triplet = [-4, 3, 7];
/** What Table 1 prints for 20², and for the sum of the squares of −20 − 5i − 17j. */
export const PRINTED_TWENTY_SQUARED = 200;
export const PRINTED_SUM = 514;

/** §4's worked example: Q = cos 45° + i sin 45° (the paper's α = 45°, a turn by 90° about i) and v = j. */
export const EXAMPLE_AXIS: Vec3 = [1, 0, 0];
export const EXAMPLE_TURN_DEG = 90;
export const EXAMPLE_V: Vec3 = [0, 1, 0];
