// The checker's rules, on fields made by hand: an exact answer typed as a decimal is accepted to the digits it has (at
// least two), a rotation accepts −q and a product does not, a vector is held to its tolerance, a known mistake is
// named before anything else is said, and bad input is a message, not a try. A set-demo answer goes through the
// demo's own schema.
import { describe, expect, it } from 'vitest';
import rotateVector from '../../../src/demos/rotate-vector/index.ts';
import { parseAnswer } from '../../../src/questions/answer.ts';
import { checkDemo, checkFields, closeness, field } from '../../../src/questions/check.ts';
import { NOTHING_HIDDEN, type Match, type Value4, type Variant } from '../../../src/questions/types.ts';
import { EXACT_MATCH, ROTATION_MATCH, within } from '../../../src/questions/words.ts';

const H = Math.SQRT1_2;

function close(text: string, target: Value4, match: Match = EXACT_MATCH, kind: 'number' | 'vector' | 'quaternion' = 'quaternion'): string {
  const r = parseAnswer(text, kind);
  if (!r.ok) throw new Error(r.message);
  return closeness(r.value, r.decimals, target, match);
}

describe('closeness', () => {
  it('takes an exact value typed exactly, or as decimals to the digits typed, at least two', () => {
    const target: Value4 = [H, 0, 0, 0];
    expect(close('√2/2', target)).toBe('equal');
    expect(close('1/√2', target)).toBe('equal');
    expect(close('0.707', target)).toBe('equal');
    expect(close('0.71', target)).toBe('equal');
    expect(close('0.7071', target)).toBe('equal');
    expect(close('0.7', target)).toBe('coarse');
    expect(close('0.708', target)).toBe('apart');
    expect(close('0.72', target)).toBe('apart');
    expect(close('0.6', target)).toBe('apart');
    expect(close('3', [3, 0, 0, 0])).toBe('equal');
    expect(close('3.0', [3, 0, 0, 0])).toBe('equal');
    expect(close('0.5', [0.5, 0, 0, 0])).toBe('equal');
  });
  it('holds every part to the two decimals at least, also where an exact part has fewer', () => {
    expect(close('0.5 + 0.7071i', [0.5, H, 0, 0])).toBe('equal');
    expect(close('0.5 + 0.7i', [0.5, H, 0, 0])).toBe('coarse');
    expect(close('0.5 + 0.71i', [0.5, H, 0, 0])).toBe('equal');
  });
  it('accepts −q for a rotation, never for a product', () => {
    expect(close('-0.5 - 0.866k', [0.5, 0, 0, Math.sqrt(3) / 2], ROTATION_MATCH)).toBe('equal');
    expect(close('-0.5 - 0.866k', [0.5, 0, 0, Math.sqrt(3) / 2], EXACT_MATCH)).toBe('apart');
    expect(close('cos 30° + k sin 30°', [-Math.sqrt(3) / 2, 0, 0, -0.5], ROTATION_MATCH)).toBe('equal');
  });
  it('holds a vector to its tolerance in each component, whatever the digits', () => {
    expect(close('(0.5, 0.87, 0)', [0, 0.5, Math.sqrt(3) / 2, 0], within(0.01), 'vector')).toBe('equal');
    expect(close('(0.5, 0.9, 0)', [0, 0.5, Math.sqrt(3) / 2, 0], within(0.01), 'vector')).toBe('apart');
    expect(close('(0.5, 0.9, 0)', [0, 0.5, Math.sqrt(3) / 2, 0], within(0.03), 'vector')).toBe('apart');
    expect(close('(0.5, 0.9, 0)', [0, 0.5, Math.sqrt(3) / 2, 0], within(0.04), 'vector')).toBe('equal');
  });
});

function variantWith(expected: Value4, mistakes: { id: 'other-order' | 'dot-sign'; value: Value4 }[], match: Match = EXACT_MATCH): Variant {
  const f = field('x', 'x =', 'quaternion', expected, match, mistakes.map((m) => ({ ...m, feedback: `feedback for ${m.id}` })));
  return { question: 'test', seed: 0, prompt: '', params: {}, hide: NOTHING_HIDDEN, answer: { type: 'fields', fields: [f] }, hint: 'Look at the demo.', right: 'Right.', solution: [] };
}

describe('checkFields', () => {
  const v = variantWith([1, 4, -3, 4], [
    { id: 'other-order', value: [1, 6, 1, -2] },
    { id: 'dot-sign', value: [3, 4, -3, 4] },
  ]);
  it('says right, names a known mistake by its value, and points at the demo for anything else', () => {
    expect(checkFields(v, { fields: { x: '1 + 4i - 3j + 4k' } })).toEqual({ correct: true, feedback: 'Right.' });
    expect(checkFields(v, { fields: { x: '1 + 6i + j - 2k' } })).toEqual({ correct: false, feedback: 'feedback for other-order', mistake: 'other-order' });
    expect(checkFields(v, { fields: { x: '3.00 + 4i − 3j + 4.000k' } })).toMatchObject({ mistake: 'dot-sign' });
    expect(checkFields(v, { fields: { x: '2 + 4i - 3j + 4k' } })).toEqual({ correct: false, feedback: 'Not right. Look at the demo.' });
  });
  it('answers bad input with the parser’s message, and too few decimals with a request for more: neither is a try', () => {
    expect(checkFields(v, { fields: { x: '' } })).toMatchObject({ unreadable: expect.stringContaining('empty') as unknown, field: 'x' });
    expect(checkFields(v, { fields: {} })).toMatchObject({ unreadable: expect.any(String) as unknown });
    expect(checkFields(v, { fields: { x: '1 + 4i +' } })).toMatchObject({ unreadable: expect.stringContaining('Write a quaternion') as unknown });
    expect(checkFields(v, { choice: 'a' })).toHaveProperty('unreadable');
    const surd = variantWith([H, 0, 0, 0], []);
    expect(checkFields(surd, { fields: { x: '0.7' } })).toMatchObject({ unreadable: expect.stringContaining('two decimals') as unknown });
  });
  it('keeps only the mistakes that can be told from the right answer and from each other', () => {
    const f = field('x', 'x', 'number', [1, 0, 0, 0], EXACT_MATCH, [
      { id: 'other-order', value: [1.004, 0, 0, 0], feedback: '' },
      { id: 'dot-sign', value: [2, 0, 0, 0], feedback: '' },
      { id: 'no-cross', value: [2.001, 0, 0, 0], feedback: '' },
    ]);
    expect(f.mistakes.map((m) => m.id)).toEqual(['dot-sign']);
    const r = field('q', 'q', 'quaternion', [0, 1, 0, 0], ROTATION_MATCH, [{ id: 'other-direction', value: [0, -1, 0, 0], feedback: '' }]);
    expect(r.mistakes).toEqual([]);
  });
});

describe('checkDemo', () => {
  const task = { requires: { operator: 'qvq*' }, tolerance: 0.01, target: [0, 0, 1], examples: { right: {}, wrong: [] } };
  const v: Variant = { question: 'test', seed: 0, prompt: '', params: { v: [0, 1, 0] }, hide: NOTHING_HIDDEN, answer: { type: 'demo', task }, hint: '', right: 'Right.', solution: [] };
  const judge = (_v: Variant, o: ReturnType<typeof rotateVector.compute>) =>
    o.w.every((x, i) => Math.abs(x - task.target[i]!) <= task.tolerance) ? { correct: true, feedback: 'Right.' } : { correct: false, feedback: 'No.' };
  it('reads the demo’s outputs for the parameters as set', () => {
    expect(checkDemo(rotateVector, judge, v, { params: { axis: [1, 0, 0], angle: 90 } })).toEqual({ correct: true, feedback: 'Right.' });
    expect(checkDemo(rotateVector, judge, v, { params: { axis: [1, 0, 0], angle: -90 } })).toEqual({ correct: false, feedback: 'No.' });
  });
  it('names a required setting the reader changed, and refuses settings the schema refuses', () => {
    expect(checkDemo(rotateVector, judge, v, { params: { axis: [1, 0, 0], angle: 90, operator: 'q*vq' } })).toMatchObject({ correct: false, mistake: 'given-changed' });
    expect(checkDemo(rotateVector, judge, v, { params: { axis: [0, 0, 0] } })).toMatchObject({ unreadable: expect.stringContaining('Axis u') as unknown });
    expect(checkDemo(rotateVector, judge, v, { params: { angle: 1000 } })).toHaveProperty('unreadable');
    expect(checkDemo(rotateVector, judge, v, { fields: {} })).toHaveProperty('unreadable');
  });
});
