// Responsibility: how a function of the module hands back a result of three or four numbers: a new array, or the
// caller's `out` filled and returned (convention 9 in index.ts).

import type { NumericOut } from './types.ts';

/**
 * [a, b, c, d] as a new array when `out` is undefined, otherwise written into `out`, which is returned. The callers
 * pass values already computed, so `out` may be one of their inputs.
 */
export function result4(
  out: NumericOut | undefined, a: number, b: number, c: number, d: number,
): readonly [number, number, number, number] | NumericOut {
  if (out === undefined) return [a, b, c, d];
  out[0] = a;
  out[1] = b;
  out[2] = c;
  out[3] = d;
  return out;
}

/** [x, y, z] as a new array when `out` is undefined, otherwise written into `out`, which is returned (as result4). */
export function result3(out: NumericOut | undefined, x: number, y: number, z: number): readonly [number, number, number] | NumericOut {
  if (out === undefined) return [x, y, z];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}
