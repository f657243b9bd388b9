// Responsibility: tests of result.ts: a result is a new array, or the caller's out filled and returned.

import { describe, expect, it } from 'vitest';
import { result3, result4 } from '../../../src/math/result.ts';

describe('result4 and result3', () => {
  it('return a new array when out is undefined', () => {
    const a = result4(undefined, 1, 2, 3, 4);
    expect(a).toEqual([1, 2, 3, 4]);
    expect(result4(undefined, 1, 2, 3, 4)).not.toBe(a);
    expect(result3(undefined, 1, 2, 3)).toEqual([1, 2, 3]);
  });
  it('fill and return out, whatever its kind', () => {
    for (const out of [[0, 0, 0, 0], new Float64Array(4), new Float32Array(4)]) {
      expect(result4(out, 1, 2, 3, 0.5)).toBe(out);
      expect(Array.from(out)).toEqual([1, 2, 3, 0.5]);
    }
    const v = new Float32Array(3);
    expect(result3(v, 0.25, -1, 8)).toBe(v);
    expect(Array.from(v)).toEqual([0.25, -1, 8]);
  });
  it('may write over an input, since the values are computed before the call', () => {
    const q = [1, 2, 3, 4];
    result4(q, q[3] as number, q[2] as number, q[1] as number, q[0] as number);
    expect(q).toEqual([4, 3, 2, 1]);
  });
});
