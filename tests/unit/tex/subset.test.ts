// The subset is enough (src/tex): it typesets every equation of the article, and every demo's live
// equations, over the defaults, the presets and random valid parameters, without an error.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { AnyDemo } from '../../../src/demos/contract.ts';
import { loadAllDemos } from '../../../src/demos/registry.ts';
import { defaults, type ParamSpec, type ParamValue } from '../../../src/params/schema.ts';
import { expandIncludes, typesetTex } from '../../../scripts/prerender.ts';
import { parseTex } from '../../../src/tex/index.ts';

/** A random valid value for one parameter. */
function arbitrary(spec: ParamSpec): fc.Arbitrary<ParamValue> {
  const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
  switch (spec.kind) {
    case 'number':
    case 'angle':
      return real(spec.min, spec.max);
    case 'axis':
      return fc.tuple(real(-5, 5), real(-5, 5), real(-5, 5)).filter((v) => Math.hypot(...v) > 1e-3);
    case 'vector':
      return fc.tuple(real(spec.min, spec.max), real(spec.min, spec.max), real(spec.min, spec.max));
    case 'quaternion':
      return fc.tuple(real(spec.min, spec.max), real(spec.min, spec.max), real(spec.min, spec.max), real(spec.min, spec.max));
    case 'choice':
      return fc.constantFrom(...spec.options.map((o) => o.value));
    case 'toggle':
      return fc.boolean();
  }
}

function texErrors(demo: AnyDemo, params: Record<string, ParamValue>): string[] {
  const out = demo.compute(params);
  return demo
    .readouts(params as never, out)
    .flatMap((r) => ('tex' in r ? parseTex(r.tex).errors.map((e) => `${e} in ${r.tex}`) : []));
}

describe('the article', () => {
  it('typesets every equation of the article at build time, numbered ones with their number', () => {
    const html = typesetTex(expandIncludes('<!-- include index.html -->', 'src').html);
    expect(/\\\(|\\\[/.test(html), 'TeX left untypeset').toBe(false);
    expect((html.match(/<math class="tex"/g) ?? []).length).toBeGreaterThan(600);
    expect(html.match(/<span class="eq-tag">\(\d+\)<\/span>/g)).toEqual(['1', '4', '6', '7', '8', '9'].map((n) => `<span class="eq-tag">(${n})</span>`));
    expect(() => typesetTex('\\(\\foo\\)')).toThrow(/unknown command \\foo/);
  });
});

describe('every demo’s live equations are inside the subset', async () => {
  const demos = await loadAllDemos();
  for (const demo of demos) {
    it(demo.id, () => {
      const base = defaults(demo.params) as Record<string, ParamValue>;
      expect(texErrors(demo, base)).toEqual([]);
      for (const preset of demo.presets ?? []) expect(texErrors(demo, { ...base, ...preset.params } as Record<string, ParamValue>)).toEqual([]);
      const record = fc.record(Object.fromEntries(demo.params.map((s) => [s.name, arbitrary(s)])));
      fc.assert(fc.property(record, (p) => texErrors(demo, p as unknown as Record<string, ParamValue>).length === 0), { numRuns: 150 });
    });
  }
});
