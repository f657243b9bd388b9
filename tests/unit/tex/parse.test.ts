// The parser (src/tex/parse.ts): atoms, signs, brackets, scripts and primes, groups, the <math>
// around them, and the errors it reports for unbalanced input, without throwing.
import { describe, expect, it } from 'vitest';
import { parseTex } from '../../../src/tex/index.ts';
import { body, inner, show } from './show.ts';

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

  it('sub- and superscripts in either order, groups as one argument, primes', () => {
    expect(body('x_1^2')).toBe('msubsup(mi("x") mn("1") mn("2"))');
    expect(body('x^{2}_{ab}')).toBe('msubsup(mi("x") mrow(mi("a") mi("b")) mn("2"))');
    expect(body("v'")).toBe('mrow(mi("v") mo[lspace=0 rspace=0]("′"))');
    expect(body("v''^2")).toBe('msup(mi("v") mrow(mo("′′") mn("2")))');
    expect(body('Q^{-1}')).toBe('msup(mi("Q") mn("−1"))');
    // A signed number takes its scripts as any base does.
    expect(body('(-60^\\circ)')).toBe('mo[stretchy=false]("(") msup(mn("−60") mo("∘")) mo[stretchy=false](")")');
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

  it('reads an argument one digit at a time, and leaves the rest of the number where it was', () => {
    expect(body('\\frac123')).toBe('mfrac(mn("1") mn("2")) mn("3")');
    expect(body('\\vec12.5^2')).toBe('mover[accent=true](mn("1") mo[stretchy=false lspace=0 rspace=0 class=tex-vec]("→")) msup(mn("2.5") mn("2"))');
    expect(body('x^12')).toBe('msup(mi("x") mn("1")) mn("2")');
  });

  it('reports each unbalanced construct, and sets the rest', () => {
    expect(parseTex('\\left( x').errors).toEqual(['\\left without \\right']);
    expect(parseTex('\\begin{matrix} 1 & 2').errors).toEqual(['\\begin{matrix} without \\end']);
    expect(parseTex('\\text{a b').errors).toEqual(['unclosed {']);
    expect(parseTex('x^').errors).toEqual(['missing argument']);
    expect(parseTex('\\text').errors).toEqual(['expected {']);
    expect(parseTex('a \\right) b').errors).toEqual(['unexpected \\right']);
    const { root, errors } = parseTex('a & b');
    expect(errors).toEqual(['unexpected &']);
    expect(inner(root)).toBe('mi("a") merror(mtext("&")) mi("b")');
  });
});
