// Responsibility: tests of errors.ts: the argument checks and the wording they give, and the module-wide rule they
// serve, never a silent NaN. Each function's own messages are tested with its module.

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { finite3, finite4, fmt, invalid, requireArray, requireFinite, requireOut } from '../../../src/math/errors.ts';
import { cases } from './cases.ts';
import { throwsWith } from './helpers.ts';

describe('fmt', () => {
  it('writes arrays as [a,b,c], strings quoted, objects as JSON', () => {
    expect(fmt([1, Number.NaN, -Infinity])).toBe('[1,NaN,-Infinity]');
    expect(fmt(Float32Array.of(0.5, 2))).toBe('[0.5,2]');
    expect(fmt('xyz')).toBe('"xyz"');
    expect(fmt({ a: 1 })).toBe('{"a":1}');
    expect(fmt(null)).toBe('null');
  });
});

describe('requireFinite, requireArray, requireOut', () => {
  it('throw TypeError for the wrong type and RangeError for a non-finite number', () => {
    throwsWith(() => requireFinite('f', 'x', '1'), TypeError, 'f: x must be a finite number, got "1" (string)');
    throwsWith(() => requireFinite('f', 'x', Number.NaN), RangeError, 'f: x must be a finite number, got NaN');
    throwsWith(() => requireArray('f', 'v', [1, 2], 3), TypeError, 'f: v must be an array of 3 numbers, got [1,2]');
    throwsWith(() => requireArray('f', 'v', [1, '2', 3], 3), TypeError, 'f: v must be an array of 3 numbers');
    throwsWith(() => requireArray('f', 'v', [1, Infinity, 3], 3), RangeError, 'f: v must have finite components, got [1,Infinity,3]');
    throwsWith(() => requireOut('f', new Float64Array(2), 3), TypeError, 'f: out must be a number[] or Float32Array/Float64Array of length 3');
    expect(() => requireOut('f', undefined, 3)).not.toThrow();
  });
});

describe('invalid', () => {
  it('names the first bad argument, or reports an overflow when every argument is fine', () => {
    throwsWith(() => invalid('f', 'p', [1, Number.NaN], 2, 's', 1, 0), RangeError, 'f: p must have finite components, got [1,NaN]');
    throwsWith(() => invalid('f', 'p', [1, 2], 2, 's', Infinity, 0), RangeError, 'f: s must be a finite number, got Infinity');
    throwsWith(() => invalid('f', 'p', [1e200], 1, 's', 1e200, 0), RangeError, 'f: result is not finite (overflow) for p = [1e+200], s = 1e+200');
  });
});

describe('finite4 and finite3', () => {
  it('are false when any number is NaN or ±Infinity, and true for finite numbers whose sum overflows', () => {
    const poison = fc.constantFrom(Number.NaN, Infinity, -Infinity);
    const x = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(fc.tuple(x, x, x, x), poison, fc.nat(3), (v, p, i) => {
        expect(finite4(v[0], v[1], v[2], v[3])).toBe(true);
        expect(finite3(v[0], v[1], v[2])).toBe(true);
        const w: number[] = [...v];
        w[i] = p;
        expect(finite4(w[0] as number, w[1] as number, w[2] as number, w[3] as number)).toBe(false);
        const u: number[] = [v[0], v[1], v[2]];
        u[i % 3] = p;
        expect(finite3(u[0] as number, u[1] as number, u[2] as number)).toBe(false);
      }),
      { numRuns: 500 },
    );
    expect(finite4(1e308, 1e308, 1e308, 1e308)).toBe(true);
    expect(finite3(-1.7e308, -1.7e308, 0)).toBe(true);
  });
});

describe('never a silent NaN', () => {
  const poison = fc.constantFrom(Number.NaN, Infinity, -Infinity);
  describe.each(cases.filter((c) => !['identity3', 'multiply', 'rotateVector'].includes(c.name)))('$name', ({ fn, args }) => {
    it('throws RangeError/TypeError when any numeric input is NaN or ±Infinity', () => {
      fc.assert(
        fc.property(args, poison, fc.nat(), fc.nat(), (a, p, argPick, compPick) => {
          const numericArgs = a.map((x, i) => [x, i] as const).filter(([x]) => typeof x === 'number' || Array.isArray(x));
          fc.pre(numericArgs.length > 0);
          const [target, index] = numericArgs[argPick % numericArgs.length] as readonly [unknown, number];
          const copy = [...a];
          if (Array.isArray(target)) {
            const arr = [...(target as number[])];
            arr[compPick % arr.length] = p;
            copy[index] = arr;
          } else {
            copy[index] = p;
          }
          let thrown: unknown;
          let result: unknown;
          try {
            result = (fn as (...x: unknown[]) => unknown)(...copy);
          } catch (e) {
            thrown = e;
          }
          if (thrown === undefined) {
            throw new Error(`no error for arguments ${JSON.stringify(copy, (_, x: unknown) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x))}, returned ${String(result)}`);
          }
          expect(thrown instanceof RangeError || thrown instanceof TypeError).toBe(true);
        }),
        { numRuns: 100 },
      );
    });
  });
});
