// The parameter schema: parsing, clamping and validation, including hostile input.
import { describe, expect, it } from 'vitest';
import { coerce, isValid, readNumber, serialize, type ParamSpec } from '../../../src/params/schema.ts';
import { angle, axis, choice, quaternion, schema, toggle, vector } from './specs.ts';

describe('readNumber', () => {
  it('reads plain decimals, exponents and a Unicode minus', () => {
    expect(readNumber('90')).toBe(90);
    expect(readNumber(' -1.5 ')).toBe(-1.5);
    expect(readNumber('\u22123')).toBe(-3);
    expect(readNumber('1e2')).toBe(100);
    expect(readNumber('.5')).toBe(0.5);
  });
  it('refuses text, NaN, Infinity, hex, empty and non-strings', () => {
    for (const bad of ['', ' ', 'abc', 'NaN', 'Infinity', '-Infinity', '0x10', '1,5', '1e999', '<b>1</b>', '1 2', null, undefined, {}, [], NaN, Infinity]) {
      expect(readNumber(bad), typeof bad === 'number' || typeof bad === 'string' || bad == null ? String(bad) : JSON.stringify(bad)).toBeUndefined();
    }
  });
});

describe('coerce', () => {
  describe('angle', () => {
    it('accepts a value in range', () => expect(coerce(angle, '45', 'strict')).toEqual({ ok: true, value: 45, clamped: false }));
    it('refuses out of range in strict mode, naming the range', () => {
      const r = coerce(angle, 1000, 'strict');
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.reason).toMatch(/between -360° and 360°/);
    });
    it('clamps out of range in clamp mode and says so', () => {
      expect(coerce(angle, '1e9', 'clamp')).toEqual({ ok: true, value: 360, clamped: true });
      expect(coerce(angle, '-1e9', 'clamp')).toEqual({ ok: true, value: -360, clamped: true });
    });
    it('refuses non-numbers in both modes', () => {
      expect(coerce(angle, 'ninety', 'clamp').ok).toBe(false);
      expect(coerce(angle, 'NaN', 'strict').ok).toBe(false);
    });
  });
  describe('axis', () => {
    it('reads "1,0,0" and [0, 1, 0]', () => {
      expect(coerce(axis, '1,0,0', 'strict')).toEqual({ ok: true, value: [1, 0, 0], clamped: false });
      expect(coerce(axis, [0, 1, 0], 'strict')).toEqual({ ok: true, value: [0, 1, 0], clamped: false });
    });
    it('refuses the zero axis with a reason', () => {
      const r = coerce(axis, '0,0,0', 'clamp');
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.reason).toMatch(/zero vector/);
    });
    it('refuses the wrong count and non-finite parts', () => {
      expect(coerce(axis, '1,0', 'clamp').ok).toBe(false);
      expect(coerce(axis, '1,0,0,0', 'clamp').ok).toBe(false);
      expect(coerce(axis, '1,NaN,0', 'clamp').ok).toBe(false);
      expect(coerce(axis, [1, Infinity, 0], 'clamp').ok).toBe(false);
    });
  });
  describe('vector and quaternion', () => {
    it('clamp each component into range in clamp mode', () => {
      expect(coerce(vector, '5,-5,1', 'clamp')).toEqual({ ok: true, value: [2, -2, 1], clamped: true });
      expect(coerce(vector, '5,-5,1', 'strict').ok).toBe(false);
    });
    it('allow the zero quaternion (it is a value; it only has no inverse)', () => {
      expect(coerce(quaternion, '0,0,0,0', 'strict')).toEqual({ ok: true, value: [0, 0, 0, 0], clamped: false });
    });
  });
  describe('choice and toggle', () => {
    it('accept only listed options', () => {
      expect(coerce(choice, 'q*vq', 'strict').ok).toBe(true);
      expect(coerce(choice, 'QVQ', 'strict').ok).toBe(false);
      expect(coerce(choice, 'toString', 'strict').ok).toBe(false);
      expect(coerce(choice, '__proto__', 'strict').ok).toBe(false);
    });
    it('read booleans and their usual spellings', () => {
      expect(coerce(toggle, 'true', 'strict')).toMatchObject({ ok: true, value: true });
      expect(coerce(toggle, '0', 'strict')).toMatchObject({ ok: true, value: false });
      expect(coerce(toggle, 'maybe', 'strict').ok).toBe(false);
    });
  });
  it('defaults are valid for every spec', () => {
    for (const spec of schema as readonly ParamSpec[]) expect(isValid(spec, spec.default), spec.name).toBe(true);
  });
});

describe('serialize', () => {
  it('writes numbers briefly and without -0', () => {
    expect(serialize(angle, 90)).toBe('90');
    expect(serialize(angle, -0)).toBe('0');
    expect(serialize(vector, [0.1 + 0.2, 1, -0])).toBe('0.3,1,0');
  });
});
