// The answer parser: the site's notation read back into values, the site's own formatting round-tripped through it,
// and hostile input answered with a message, never an exception.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { num, quatWords, vecWords } from '../../../src/demos/common/format.ts';
import { parseAnswer, type AnswerKind } from '../../../src/questions/answer.ts';

function value(text: string, kind: AnswerKind): readonly number[] {
  const r = parseAnswer(text, kind);
  if (!r.ok) throw new Error(`${text}: ${r.message}`);
  return r.value;
}
const close = (xs: readonly number[]): unknown[] => xs.map((x): unknown => expect.closeTo(x, 12));

describe('parseAnswer: numbers', () => {
  it.each([
    ['0.5', 0.5],
    ['-3', -3],
    ['−3', -3],
    ['1/2', 0.5],
    ['√2/2', Math.SQRT1_2],
    ['sqrt(2)/2', Math.SQRT1_2],
    ['sqrt 2 / 2', Math.SQRT1_2],
    ['3√2', 3 * Math.SQRT2],
    ['1/√2', Math.SQRT1_2],
    ['2^2', 4],
    ['2²', 4],
    ['-2^2', -4],
    ['3.5 × 10⁻⁷', 3.5e-7],
    ['π/4', Math.PI / 4],
    ['cos 60°', 0.5],
    ['cos 60', 0.5],
    ['cos(π/3)', 0.5],
    ['sin 30° · 2', 1],
    ['(1 + √3)/2', (1 + Math.sqrt(3)) / 2],
    ['  .25 ', 0.25],
  ])('%s = %d', (text, n) => {
    expect(value(text, 'number')).toEqual(close([n, 0, 0, 0]));
  });

  it('counts the decimals typed: an exact answer typed as a decimal is accepted to the digits it has', () => {
    expect(parseAnswer('0.707', 'number')).toMatchObject({ ok: true, decimals: 3 });
    expect(parseAnswer('0.7 + 0.25', 'number')).toMatchObject({ ok: true, decimals: 1 });
    expect(parseAnswer('√2/2', 'number')).toMatchObject({ ok: true, decimals: Infinity });
    expect(parseAnswer('2.', 'number')).toMatchObject({ ok: true, decimals: 0 });
  });
});

describe('parseAnswer: quaternions and vectors', () => {
  it.each([
    ['-20 - 5i - 17j', [-20, -5, -17, 0]],
    ['0.5 + 0.5i - k', [0.5, 0.5, 0, -1]],
    ['cos 30° + k sin 30°', [Math.cos(Math.PI / 6), 0, 0, 0.5]],
    ['(√2/2)(1 + i)', [Math.SQRT1_2, Math.SQRT1_2, 0, 0]],
    ['i', [0, 1, 0, 0]],
    ['-k', [0, 0, 0, -1]],
    ['2ij', null],
    ['1 + 2*i', [1, 2, 0, 0]],
    ['i/2', [0, 0.5, 0, 0]],
  ] as const)('%s', (text, q) => {
    if (q === null) expect(parseAnswer(text, 'quaternion').ok).toBe(false);
    else expect(value(text, 'quaternion')).toEqual(close(q));
  });

  it('reads a vector as a tuple or as a pure quaternion, and only three parts', () => {
    expect(value('(1, 0, -1)', 'vector')).toEqual(close([0, 1, 0, -1]));
    expect(value('(√2/2, 0, √2/2)', 'vector')).toEqual(close([0, Math.SQRT1_2, 0, Math.SQRT1_2]));
    expect(value('[1; 2; 3]', 'vector')).toEqual(close([0, 1, 2, 3]));
    expect(value('i + k', 'vector')).toEqual(close([0, 1, 0, 1]));
    expect(parseAnswer('(1, 0, -1)', 'vector')).toMatchObject({ tuple: true });
    expect(parseAnswer('(1, 0)', 'vector')).toMatchObject({ ok: false, message: expect.stringContaining('2 parts') as unknown });
    expect(parseAnswer('(1, i, 0)', 'vector')).toMatchObject({ ok: false });
    expect(parseAnswer('1 + k', 'vector')).toMatchObject({ ok: false, message: expect.stringContaining('no real part') as unknown });
    expect(parseAnswer('(1, 0, -1)', 'number')).toMatchObject({ ok: false });
    expect(parseAnswer('1 + i', 'number')).toMatchObject({ ok: false, message: expect.stringContaining('without i, j or k') as unknown });
  });
});

describe('parseAnswer: the site’s own formatting reads back', () => {
  const part = fc.double({ min: -50, max: 50, noNaN: true });
  it('quatWords → parseAnswer gives the quaternion to the digits shown', () => {
    fc.assert(
      fc.property(fc.tuple(part, part, part, part), fc.integer({ min: 0, max: 4 }), (q, digits) => {
        const shown = quatWords(q, digits);
        const read = value(shown, 'quaternion');
        read.forEach((x, i) => expect(Math.abs(x - Number(q[i]!.toFixed(digits)))).toBeLessThan(1e-9));
      }),
    );
  });
  it('vecWords and num read back', () => {
    fc.assert(
      fc.property(fc.tuple(part, part, part), (v) => {
        const read = value(vecWords(v), 'vector');
        read.slice(1).forEach((x, i) => expect(Math.abs(x - Number(v[i]!.toFixed(3)))).toBeLessThan(1e-9));
        expect(value(num(v[0]), 'number')[0]).toBeCloseTo(Number(v[0].toFixed(3)), 9);
      }),
    );
  });
});

describe('parseAnswer: bad input gets a message, never an exception', () => {
  it.each(['', '   ', 'abc', '1 +', '(1', '1)', '1/0', 'sqrt(-1)', '2**', '√', 'i^2', '10^400', '1,,2', '∞', '<script>', '1e5', '1 2 3 4', 'i2', '(1, 2) + 1'])(
    '%j',
    (text) => {
      const r = parseAnswer(text, 'quaternion');
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/Write a quaternion such as/);
    },
  );
  it('on any string at all', () => {
    fc.assert(
      fc.property(fc.string({ unit: fc.constantFrom(...'0123456789.+-−*/^()[],;√°πijkcosinqrtp² x'.split('')), maxLength: 40 }), fc.constantFrom<AnswerKind>('number', 'vector', 'quaternion'), (text, kind) => {
        const r = parseAnswer(text, kind);
        if (r.ok) expect(r.value.every(Number.isFinite)).toBe(true);
        else expect(r.message.length).toBeGreaterThan(10);
      }),
      { numRuns: 3000 },
    );
    fc.assert(fc.property(fc.string({ maxLength: 300 }), (text) => void parseAnswer(text, 'number')));
  });
  it('keeps a very long answer out', () => {
    expect(parseAnswer('1+'.repeat(200) + '1', 'number')).toMatchObject({ ok: false, message: expect.stringContaining('too long') as unknown });
    expect(parseAnswer('('.repeat(150) + ')'.repeat(50), 'number').ok).toBe(false);
  });
});
