// The commands of the subset (src/tex/commands.ts): what each makes, and what is outside the subset
// (an unknown command, an optional argument), reported and shown in place as the source was typed.
import { describe, expect, it } from 'vitest';
import { parseTex } from '../../../src/tex/index.ts';
import { body, inner } from './show.ts';

/** The errors of a parse, and its tree. */
function rejected(tex: string): { errors: readonly string[]; tree: string } {
  const { root, errors } = parseTex(tex);
  return { errors, tree: inner(root) };
}

describe('tex → MathML', () => {
  it('letter styles are the Unicode mathematical letters; a number token is one digit as an argument', () => {
    expect(body('M^{\\mathsf T}')).toBe('msup(mi("M") mi("𝖳"))');
    expect(body('\\mathbb R \\mathbb H')).toBe('mi("ℝ") mi("ℍ")');
    expect(body('\\mathit{mat}')).toBe('mi[mathvariant=normal]("𝑚𝑎𝑡")');
    expect(body('\\mathit{h}')).toBe('mi("ℎ")');
    expect(body('\\texttt{GL\\_MODELVIEW}')).toBe('mtext[class=tex-tt]("GL_MODELVIEW")');
    expect(body('-\\tfrac12')).toBe('mo[form=prefix]("−") mstyle[displaystyle=false class=tex-tfrac](mfrac(mn("1") mn("2")))');
  });

  it('\\underbrace puts its label under a stretched brace; \\tag gives the number, not a node', () => {
    expect(body('\\underbrace{a+b}_{\\text{sum}}')).toBe(
      'munder(munder[class=tex-underbrace accentunder=true](mrow(mi("a") mo("+") mi("b")) mo[stretchy=true]("⏟")) mtext("sum"))',
    );
    const tagged = parseTex('x = 1 \\tag{6}', true);
    expect(tagged.tag).toBe('6');
    expect(parseTex('x = 1', true).tag).toBeUndefined();
  });

  it('fractions, roots, accents, functions and text', () => {
    expect(body('\\frac{a}{b}')).toBe('mfrac(mi("a") mi("b"))');
    expect(body('\\tfrac{\\theta}{2}')).toBe('mstyle[displaystyle=false class=tex-tfrac](mfrac(mi("θ") mn("2")))');
    expect(body('\\sqrt{2}')).toBe('msqrt(mn("2"))');
    expect(body('\\vec v')).toBe('mover[accent=true](mi("v") mo[stretchy=false lspace=0 rspace=0 class=tex-vec]("→"))');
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
});

describe('what the subset does not have', () => {
  it('an optional argument is an error, shown as an unknown command is, not set as brackets', () => {
    expect(rejected('\\sqrt[3]{x}')).toEqual({
      errors: ['optional argument of \\sqrt'],
      tree: 'merror(mtext("\\\\sqrt")) mo[stretchy=false]("[") mn("3") mo[stretchy=false]("]") mi("x")',
    });
    expect(rejected('\\foo{x}')).toEqual({ errors: ['unknown command \\foo'], tree: 'merror(mtext("\\\\foo")) mi("x")' });
    // TeX skips the spaces after a command's name, so this [ is its optional argument too.
    expect(parseTex('\\sqrt [3]{x}').errors).toEqual(['optional argument of \\sqrt']);
  });

  it('a [ after any command that reads arguments is an error', () => {
    for (const name of ['frac', 'tfrac', 'dfrac', 'vec', 'hat', 'bar', 'overline', 'boxed', 'underbrace', 'text', 'texttt', 'mathrm', 'mathbb', 'mathsf', 'operatorname', 'tag']) {
      expect(parseTex(`\\${name}[a]{b}{c}`).errors).toEqual([`optional argument of \\${name}`]);
    }
    expect(parseTex('\\begin[t]{matrix} 1 \\end{matrix}').errors[0]).toBe('optional argument of \\begin');
  });

  it('a [ stays a bracket where a command takes no argument, or a delimiter', () => {
    const brackets = 'mo[stretchy=false]("[") mi("a") mo[stretchy=false]("]")';
    const cases: [string, string][] = [
      ['\\left[ a \\right]', 'mrow(mo[fence=true]("[") mi("a") mo[fence=true]("]"))'],
      ['\\big[', 'mo[minsize=1.2em maxsize=1.2em stretchy=true]("[")'],
      ['\\max[a]', `mrow(mi[mathvariant=normal]("max") mo("\u2061")) ${brackets}`],
      ['\\alpha[a]', `mi("α") ${brackets}`],
      ['\\sqrt{x}[a]', `msqrt(mi("x")) ${brackets}`],
    ];
    for (const [tex, tree] of cases) expect(body(tex)).toBe(tree);
  });

  it('names an object inherits are not commands, environments or delimiters', () => {
    expect(parseTex('\\toString').errors).toEqual(['unknown command \\toString']);
    expect(parseTex('\\constructor x').errors).toEqual(['unknown command \\constructor']);
    expect(parseTex('\\begin{constructor} 1 \\end{constructor}').errors).toEqual(['unknown environment constructor']);
    expect(body('\\left\\constructor x \\right)')).toBe('mrow(mi("x") mo[fence=true](")"))');
  });
});
