// The site's typesetter (src/tex/index.ts): the MathML it builds for each construct, its markup, its
// errors for TeX outside the subset, and proof that the subset covers what the article and every
// demo write (the demos over the defaults, the presets and random valid parameters).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { AnyDemo } from '../../src/demos/contract.ts';
import { loadAllDemos } from '../../src/demos/registry.ts';
import { defaults, type ParamSpec, type ParamValue } from '../../src/params/schema.ts';
import { expandIncludes, typesetTex } from '../../scripts/prerender.ts';
import { parseTex, toMarkup, type MathNode } from '../../src/tex/index.ts';

/** A compact text form of a tree: tag(children), text in quotes, attributes in brackets. */
function show(node: MathNode | string): string {
  if (typeof node === 'string') return JSON.stringify(node);
  const attrs = node.attrs ? `[${Object.entries(node.attrs).map(([k, v]) => `${k}=${v}`).join(' ')}]` : '';
  return `${node.tag}${attrs}(${node.children.map(show).join(' ')})`;
}

/** The tree inside <math><semantics><mrow>…, without the annotation. */
function body(tex: string): string {
  const { root, errors } = parseTex(tex);
  expect(errors).toEqual([]);
  const semantics = root.children[0] as MathNode;
  const inner = semantics.children[0] as MathNode;
  return inner.children.map(show).join(' ');
}

describe('tex → MathML', () => {
  it('letters, numbers and operators; a minus sign is a true minus', () => {
    expect(body('q_0 = -0.707 + 2x')).toBe('msub(mi("q") mn("0")) mo("=") mn("−0.707") mo("+") mn("2") mi("x")');
    // A sign after an operator or an open bracket is part of the number, or a prefix; else binary.
    expect(body('(-1, -k) - 2')).toBe('mo[stretchy=false]("(") mn("−1") mo(",") mo[form=prefix]("−") mi("k") mo[stretchy=false](")") mo("−") mn("2")');
  });

  it('brackets keep their size unless \\left … \\right or \\big say otherwise', () => {
    expect(body('[x]')).toBe('mo[stretchy=false]("[") mi("x") mo[stretchy=false]("]")');
    expect(body('|z|')).toBe('mo[stretchy=false lspace=0 rspace=0]("|") mi("z") mo[stretchy=false lspace=0 rspace=0]("|")');
    expect(body('\\lvert x \\rvert')).toBe('mo[stretchy=false form=prefix]("|") mi("x") mo[stretchy=false form=postfix]("|")');
    expect(body('\\langle x \\rangle')).toBe('mo[stretchy=false form=prefix]("⟨") mi("x") mo[stretchy=false form=postfix]("⟩")');
    expect(body('\\left( x \\right)')).toBe('mrow(mo[fence=true]("(") mi("x") mo[fence=true](")"))');
    expect(body('\\big(')).toBe('mo[minsize=1.2em maxsize=1.2em stretchy=true]("(")');
  });

  it('letter styles are the Unicode mathematical letters; a number token is one digit as an argument', () => {
    expect(body('M^{\\mathsf T}')).toBe('msup(mi("M") mi("𝖳"))');
    expect(body('\\mathbb R \\mathbb H')).toBe('mi("ℝ") mi("ℍ")');
    expect(body('\\mathit{mat}')).toBe('mi[mathvariant=normal]("𝑚𝑎𝑡")');
    expect(body('\\mathit{h}')).toBe('mi("ℎ")');
    expect(body('\\texttt{GL\\_MODELVIEW}')).toBe('mtext[class=tex-tt]("GL_MODELVIEW")');
    expect(body('-\\tfrac12')).toBe('mo[form=prefix]("−") mstyle[displaystyle=false scriptlevel=1](mfrac(mn("1") mn("2")))');
  });

  it('\\underbrace puts its label under a stretched brace; \\tag gives the number, not a node', () => {
    expect(body('\\underbrace{a+b}_{\\text{sum}}')).toBe(
      'munder(munder[class=tex-underbrace accentunder=true](mrow(mi("a") mo("+") mi("b")) mo[stretchy=true]("⏟")) mtext("sum"))',
    );
    const tagged = parseTex('x = 1 \\tag{6}', true);
    expect(tagged.tag).toBe('6');
    expect(parseTex('x = 1', true).tag).toBeUndefined();
  });

  it('writes markup with every text and value escaped', () => {
    expect(toMarkup(parseTex('\\text{<b>&"}').root)).toBe(
      '<math class="tex"><semantics><mrow><mtext>&lt;b&gt;&amp;&quot;</mtext></mrow><annotation encoding="application/x-tex">\\text{&lt;b&gt;&amp;&quot;}</annotation></semantics></math>',
    );
  });

  it('sub- and superscripts in either order, groups as one argument, primes', () => {
    expect(body('x_1^2')).toBe('msubsup(mi("x") mn("1") mn("2"))');
    expect(body('x^{2}_{ab}')).toBe('msubsup(mi("x") mrow(mi("a") mi("b")) mn("2"))');
    expect(body("v'")).toBe('mrow(mi("v") mo[lspace=0 rspace=0]("′"))');
    expect(body("v''^2")).toBe('msup(mi("v") mrow(mo("′′") mn("2")))');
    expect(body('Q^{-1}')).toBe('msup(mi("Q") mn("−1"))');
    // A signed number takes its scripts as any base does.
    expect(body('(-60^\\circ)')).toBe('mo[stretchy=false]("(") msup(mn("−60") mo("∘")) mo[stretchy=false](")")');
  });

  it('fractions, roots, accents, functions and text', () => {
    expect(body('\\frac{a}{b}')).toBe('mfrac(mi("a") mi("b"))');
    expect(body('\\tfrac{\\theta}{2}')).toBe('mstyle[displaystyle=false scriptlevel=1](mfrac(mi("θ") mn("2")))');
    expect(body('\\sqrt{2}')).toBe('msqrt(mn("2"))');
    expect(body('\\vec v')).toBe('mover[accent=true](mi("v") mo[stretchy=false class=tex-vec]("→"))');
    expect(body('\\hat u')).toBe('mover[accent=true](mi("u") mo[stretchy=false class=tex-hat]("^"))');
    expect(body('\\cos\\theta')).toBe('mrow(mi[mathvariant=normal]("cos") mo[rspace=0.1667em]("\u2061")) mi("θ")');
    expect(body('\\sin(x)')).toBe('mrow(mi[mathvariant=normal]("sin") mo("\u2061")) mo[stretchy=false]("(") mi("x") mo[stretchy=false](")")');
    expect(body('\\text{not a vector}')).toBe('mtext("not a vector")');
    expect(body('\\text{use }B')).toBe('mtext("use\u00a0") mi("B")');
    expect(body('\\Omega\\,\\omega')).toBe('mi[mathvariant=normal]("Ω") mspace[width=0.1667em]() mi("ω")');
    expect(body('a \\ne b')).toBe('mi("a") mo("≠") mi("b")');
  });

  it('matrices have their fences drawn by CSS; aligned lines alternate right and left', () => {
    expect(body('\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}')).toBe(
      'mrow[class=tex-bmatrix](mtable(mtr(mtd(mn("1")) mtd(mn("0"))) mtr(mtd(mn("0")) mtd(mn("1")))))',
    );
    expect(body('\\begin{aligned} a &= b \\\\ &= c \\end{aligned}')).toBe(
      'mtable[class=tex-aligned displaystyle=true](mtr(mtd[class=tex-right](mi("a")) mtd[class=tex-left](mrow(mo("=") mi("b")))) mtr(mtd[class=tex-right](mrow()) mtd[class=tex-left](mrow(mo("=") mi("c")))))',
    );
    expect(body('\\left\\lvert x \\right\\rvert')).toBe('mrow(mo[fence=true]("|") mi("x") mo[fence=true]("|"))');
  });

  it('keeps the TeX source in an annotation, and displays as a block on request', () => {
    const { root } = parseTex('x', true);
    expect(root.attrs).toEqual({ class: 'tex', display: 'block' });
    expect(show(root)).toBe('math[class=tex display=block](semantics(mrow(mi("x")) annotation[encoding=application/x-tex]("x")))');
  });

  it('reports TeX outside the subset, and unbalanced input, without throwing', () => {
    expect(parseTex('\\foo x').errors).toEqual(['unknown command \\foo']);
    expect(parseTex('\\begin{cases} a \\end{cases}').errors).toEqual(['unknown environment cases']);
    expect(parseTex('{a').errors).toEqual(['expected }']);
    expect(parseTex('a}b').errors).toEqual(['unexpected }']);
    expect(parseTex('^2').errors).toEqual(['unexpected ^']);
    expect(parseTex('\\frac{a}').errors).toEqual(['missing argument']);
    expect(parseTex('\\begin{bmatrix} 1 \\end{pmatrix}').errors).toEqual(['\\begin{bmatrix} ended by another environment']);
    // Markup in the input stays text.
    expect(show(parseTex('\\text{<img src=x onerror=alert(1)>}').root)).toContain('mtext("<img src=x onerror=alert(1)>")');
  });
});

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
  const out = demo.compute(params as never);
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
