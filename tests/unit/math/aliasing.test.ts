// Responsibility: convention 9 across the module: every function that takes `out` fills and returns it, and stays
// correct when `out` aliases an input (toAxisAngle's object out and rotateVectors' dst are in their modules' tests).

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cases } from './cases.ts';
import type { AnyFn } from './cases.ts';
import { expectClose } from './helpers.ts';

const call = (fn: AnyFn, args: unknown[]): ArrayLike<number> => (fn as (...a: unknown[]) => ArrayLike<number>)(...args);

describe.each(cases)('$name', ({ fn, args, outLen, alias }) => {
  it('fills and returns a number[] or Float64Array out, equal to the fresh result', () => {
    fc.assert(
      fc.property(args, (a) => {
        const fresh = call(fn, a);
        for (const out of [new Array<number>(outLen).fill(0), new Float64Array(outLen)]) {
          const r = call(fn, [...a, out]);
          expect(r).toBe(out);
          expectClose(r, fresh, 0, `out ${out.constructor.name}`);
        }
        const f32 = new Float32Array(outLen);
        expectClose(call(fn, [...a, f32]), Array.from(fresh, Math.fround), 0, 'out Float32Array');
      }),
      { numRuns: 100 },
    );
  });
  if (alias.length > 0) {
    it.each(alias)('is correct when out is argument %i itself', (index) => {
      fc.assert(
        fc.property(args, (a) => {
          const fresh = call(fn, a);
          const copy = [...a];
          const shared = [...(a[index] as number[])];
          copy[index] = shared;
          const r = call(fn, [...copy, shared]);
          expect(r).toBe(shared);
          expectClose(r, fresh, 0, `out === argument ${index}`);
        }),
        { numRuns: 200 },
      );
    });
  }
});
