// The tokenizer and its cursor (src/tex/tokenize.ts): commands, numbers, spaces and characters, and
// a cursor that can stand inside a number, for TeX's one-digit arguments.
import { describe, expect, it } from 'vitest';
import { Cursor, isChar, tokenize } from '../../../src/tex/tokenize.ts';

/** Tokens as kind:value, for short expectations. */
const kinds = (tex: string): string[] => tokenize(tex).map((t) => `${t.kind}:${t.value}`);

describe('tokenize', () => {
  it('commands: a word after the backslash, or one character', () => {
    expect(kinds('\\frac\\,\\\\\\{')).toEqual(['cmd:frac', 'cmd:,', 'cmd:\\', 'cmd:{']);
    expect(kinds('\\alpha2')).toEqual(['cmd:alpha', 'num:2']);
    expect(kinds('\\')).toEqual(['cmd:']);
  });

  it('numbers with their decimal point; a point alone is a character', () => {
    expect(kinds('0.707 12 .5 3.')).toEqual(['num:0.707', 'space: ', 'num:12', 'space: ', 'num:.5', 'space: ', 'num:3.']);
    expect(kinds('a.b')).toEqual(['char:a', 'char:.', 'char:b']);
  });

  it('a run of white space is one space; every other character is itself', () => {
    expect(kinds('a \n\t b')).toEqual(['char:a', 'space: ', 'char:b']);
    expect(kinds('x^{-1}')).toEqual(['char:x', 'char:^', 'char:{', 'char:-', 'num:1', 'char:}']);
    expect(isChar({ kind: 'char', value: '[' }, '[')).toBe(true);
    expect(isChar({ kind: 'cmd', value: '[' }, '[')).toBe(false);
  });
});

describe('the cursor', () => {
  it('skips spaces unless asked not to, and never changes the tokens', () => {
    const tokens = tokenize('a  b');
    const before = JSON.stringify(tokens);
    const cursor = new Cursor(tokens);
    expect(cursor.next()?.value).toBe('a');
    expect(cursor.peek(false)?.kind).toBe('space');
    expect(cursor.next()?.value).toBe('b');
    expect(cursor.next()).toBeUndefined();
    expect(JSON.stringify(tokens)).toBe(before);
  });

  it('takes a number one digit at a time, the rest read next as a number', () => {
    const tokens = tokenize('12.5x');
    const before = JSON.stringify(tokens);
    const cursor = new Cursor(tokens);
    expect(cursor.digit()).toBe('1');
    expect(cursor.peek()).toEqual({ kind: 'num', value: '2.5' });
    expect(cursor.digit()).toBe('2');
    expect(cursor.next()).toEqual({ kind: 'num', value: '.5' });
    expect(cursor.next()).toEqual({ kind: 'char', value: 'x' });
    expect(JSON.stringify(tokens)).toBe(before);
  });
});
