// URL state: round trips of every kind of parameter, and hostile input left out with a notice.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaults, isValid, type ParamSpec } from '../../../src/params/schema.ts';
import { queryString, readUrlParams, writeUrlParams } from '../../../src/params/url.ts';
import { schema } from './specs.ts';

describe('URL state', () => {
  it('round-trips every kind through a query string', () => {
    const params = { angle: -37.5, axis: [1, 2, 3] as const, v: [0.25, -1, 2] as const, q: [0.5, 0.5, -0.5, 0.5] as const, operator: 'q*vq', k: true, t: 0.3 };
    const search = writeUrlParams(schema, params, new URLSearchParams(), 'rotate-vector.');
    const text = queryString(search);
    expect(text).toContain('rotate-vector.axis=1,2,3');
    const back = readUrlParams(schema, new URLSearchParams(text), 'rotate-vector.');
    expect(back.notices).toEqual([]);
    expect(back.values).toEqual(params);
  });
  it('leaves defaults out of the link', () => {
    expect(queryString(writeUrlParams(schema, defaults(schema), new URLSearchParams()))).toBe('');
  });
  it('ignores bad values with a notice and clamps huge ones', () => {
    const r = readUrlParams(schema, new URLSearchParams('angle=<script>alert(1)</script>&axis=0,0,0&v=9,9,9&operator=evil'));
    expect(r.values).toEqual({ v: [2, 2, 2] });
    expect(r.notices).toHaveLength(4);
    expect(r.notices.join(' ')).toMatch(/Ignored angle/);
    expect(r.notices.join(' ')).toMatch(/out of range/);
  });
  it('shortens long values in notices', () => {
    const r = readUrlParams(schema, new URLSearchParams(`angle=${'x'.repeat(5000)}`));
    expect(r.notices[0]!.length).toBeLessThan(120);
  });

  it('survives a few hundred random hostile strings, always leaving valid values', () => {
    const hostile = fc.oneof(
      fc.string({ maxLength: 60 }),
      fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e308', '-1e400', '<img src=x onerror=alert(1)>', '"><svg onload=1>', '%00', '\u0000', '__proto__', 'constructor', '1,2', '1,,2', ',,,', '0,0,0', '1e-400,0,0', ' ', '∞'),
      fc.array(fc.oneof(fc.double(), fc.string({ maxLength: 5 })), { maxLength: 5 }).map((a) => a.join(',')),
      fc.double().map(String),
    );
    fc.assert(
      fc.property(fc.record({ angle: hostile, axis: hostile, v: hostile, q: hostile, operator: hostile, k: hostile, t: hostile }), (raw) => {
        const search = new URLSearchParams();
        for (const [k, v] of Object.entries(raw)) search.set(k, v);
        const r = readUrlParams(schema, search);
        for (const spec of schema as readonly ParamSpec[]) {
          const value = r.values[spec.name];
          if (value !== undefined) expect(isValid(spec, value), `${spec.name}=${raw[spec.name as keyof typeof raw]}`).toBe(true);
        }
        expect(Object.keys(r.values).every((k) => schema.some((s) => s.name === k))).toBe(true);
      }),
      { numRuns: 400 },
    );
  });
});
