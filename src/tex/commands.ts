// The commands of the subset, one entry each: COMMANDS below is the list of what the typesetter can
// set, and adding a command is adding a line (a symbol: a line in its table). A command reads what
// follows it through the parser (its arguments, a delimiter, the rows of an environment) and gives
// one node. Any other command is an error, shown in place (src/tex/parse.ts).

import { isChar, type Token } from './tokenize.ts';
import { el, merror, mi, mo, row, space, type MathNode } from './tree.ts';

/** What a command may ask of the parser. */
export interface CommandParser {
  /** A {group} or a single token, as one node (the argument of \frac, \vec …). */
  argument(): MathNode;
  /** The raw text of a {group}, or of one token (\text, \operatorname, \mathsf T). */
  rawGroup(): string;
  /** A run of atoms up to a closing brace, the end, \end, \right or one of `stops` ('&', '\\\\'). */
  list(stops?: readonly string[]): MathNode[];
  /** The next token past spaces, left or taken. */
  peek(): Token | undefined;
  next(): Token | undefined;
  /** Notes TeX outside the subset (the build fails on one, the live page warns). */
  error(message: string): void;
  /** The equation's number from \tag{…}. */
  tag: string | undefined;
}

export type Command = (p: CommandParser, name: string) => MathNode;

// The symbols, as data: each entry one command (\alpha, \cdot, \quad …) or one letter style.

const GREEK: Readonly<Record<string, string>> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', epsilon: 'ϵ', varepsilon: 'ε', zeta: 'ζ', eta: 'η',
  theta: 'θ', vartheta: 'ϑ', iota: 'ι', kappa: 'κ', lambda: 'λ', mu: 'μ', nu: 'ν', xi: 'ξ', pi: 'π',
  rho: 'ρ', sigma: 'σ', tau: 'τ', upsilon: 'υ', phi: 'ϕ', varphi: 'φ', chi: 'χ', psi: 'ψ', omega: 'ω',
  Gamma: 'Γ', Delta: 'Δ', Theta: 'Θ', Lambda: 'Λ', Xi: 'Ξ', Pi: 'Π', Sigma: 'Σ', Phi: 'Φ', Psi: 'Ψ', Omega: 'Ω',
};

const OPERATORS: Readonly<Record<string, string>> = {
  cdot: '⋅', times: '×', pm: '±', mp: '∓', ne: '≠', neq: '≠', ge: '≥', geq: '≥', le: '≤', leq: '≤',
  to: '→', mapsto: '↦', longmapsto: '⟼', rightarrow: '→', longrightarrow: '⟶', leftarrow: '←',
  Rightarrow: '⇒', Leftrightarrow: '⇔', approx: '≈', equiv: '≡', circ: '∘', in: '∈', lvert: '|',
  rvert: '|', vert: '|', lVert: '‖', rVert: '‖', '{': '{', '}': '}', langle: '⟨', rangle: '⟩',
  dots: '…', ldots: '…', cdots: '⋯', infty: '∞', partial: '∂', perp: '⊥', '|': '‖',
};

/** The brackets among them, which keep their size unless \left, \right or \big ask otherwise. */
const FENCE_COMMANDS: ReadonlySet<string> = new Set(['lvert', 'rvert', 'vert', 'lVert', 'rVert', '{', '}', 'langle', 'rangle', '|']);

/** The functions, set upright: \sin, \cos … */
const FUNCTIONS: readonly string[] = ['sin', 'cos', 'tan', 'max', 'min', 'det', 'arccos', 'arcsin', 'arctan', 'exp', 'log', 'ln', 'sgn'];

const SPACES: Readonly<Record<string, string>> = { ',': '0.1667em', ':': '0.2222em', ';': '0.2778em', ' ': '0.3333em', quad: '1em', qquad: '2em', '!': '-0.1667em' };

/** The characters \_, \#, \%, \& and \$ stand for. */
const ESCAPED: readonly string[] = ['_', '#', '%', '&', '$'];

/**
 * Letter styles, as the Unicode mathematical alphanumerics the math font has (MathML Core leaves
 * mathvariant other than "normal" to the characters themselves): the offset of capital A, of
 * small a, and the letters that sit elsewhere (Planck's ℎ, the double-struck ℝ, ℂ, ℍ …).
 */
const LETTER_STYLES: Readonly<Record<string, { upper: number; lower: number; holes: Readonly<Record<string, string>> }>> = {
  mathit: { upper: 0x1d434, lower: 0x1d44e, holes: { h: 'ℎ' } },
  mathbf: { upper: 0x1d400, lower: 0x1d41a, holes: {} },
  mathsf: { upper: 0x1d5a0, lower: 0x1d5ba, holes: {} },
  mathbb: { upper: 0x1d538, lower: 0x1d552, holes: { C: 'ℂ', H: 'ℍ', N: 'ℕ', P: 'ℙ', Q: 'ℚ', R: 'ℝ', Z: 'ℤ' } },
};

/** `text` in a letter style: A–Z and a–z mapped, anything else kept. */
function styledLetters(text: string, style: string): string {
  const s = LETTER_STYLES[style]!;
  return [...text]
    .map((c) => s.holes[c] ?? (/[A-Z]/.test(c) ? String.fromCodePoint(s.upper + c.charCodeAt(0) - 65) : /[a-z]/.test(c) ? String.fromCodePoint(s.lower + c.charCodeAt(0) - 97) : c))
    .join('');
}

/** The matrix environments, with their fences drawn by CSS (one look, whatever the font has). */
const MATRICES: Readonly<Record<string, string>> = { matrix: 'tex-matrix', pmatrix: 'tex-pmatrix', bmatrix: 'tex-bmatrix', vmatrix: 'tex-vmatrix' };

/**
 * The commands that read arguments. TeX would take a [ right after one of them as an optional
 * argument (\sqrt[3]{x}), which the subset cannot set: that is an error, not a bracket.
 */
const WITH_ARGUMENTS: Readonly<Record<string, Command>> = {
  ...each(Object.keys(LETTER_STYLES), (p, name) => letters(styledLetters(p.rawGroup(), name))), // \mathbb R, \mathsf{T} …
  mathrm: (p) => el('mi', [p.rawGroup()], { mathvariant: 'normal' }),
  operatorname: (p) => fn(p, p.rawGroup()),
  text: (p) => el('mtext', [keepOuterSpaces(p.rawGroup())]),
  texttt: (p) => el('mtext', [p.rawGroup()], { class: 'tex-tt' }),
  tag, // the equation's number, which its page sets beside a display equation
  frac,
  // As in a line of text: not in display style, the fraction itself sets its parts a script's size down (a
  // scriptlevel of 1 besides shrank them twice, to half size); the class sizes them where the browser has no
  // math-depth (WebKit: the equations' CSS).
  tfrac: (p) => el('mstyle', [frac(p)], { displaystyle: 'false', class: 'tex-tfrac' }),
  dfrac: (p) => el('mstyle', [frac(p)], { displaystyle: 'true', scriptlevel: '0', class: 'tex-dfrac' }), // as in a display
  sqrt: (p) => el('msqrt', [p.argument()]), // the square root only: no \sqrt[3]
  // No operator spacing around the arrow (WebKit gave it a relation's, 8 px wider), and its CSS lets it overhang
  // its letter as TeX's accent does, so the arrow does not widen the letter.
  vec: (p) => accent(p, el('mo', ['→'], { stretchy: 'false', lspace: '0', rspace: '0', class: 'tex-vec' })),
  hat: (p) => accent(p, el('mo', ['^'], { stretchy: 'false', class: 'tex-hat' })),
  bar: overline,
  overline,
  underbrace: (p) => el('munder', [p.argument(), el('mo', ['⏟'], { stretchy: 'true' })], { class: 'tex-underbrace', accentunder: 'true' }), // its label is the _ after it
  boxed: (p) => el('mrow', [p.argument()], { class: 'tex-boxed' }),
  begin: environment, // \begin{pmatrix} … \end{pmatrix}: the matrices of MATRICES, aligned and align*
};

/** Every command of the subset, by name (without its backslash). */
const COMMANDS: Readonly<Record<string, Command>> = {
  ...each(Object.keys(GREEK), greek), // \alpha … \Omega
  ...each(Object.keys(OPERATORS), operator), // \cdot, \to, \lvert …
  ...each(Object.keys(SPACES), (_p, name) => space(SPACES[name]!)), // \, \: \; \quad …
  ...each(ESCAPED, (_p, name) => mo(name)), // \_ \# \% \& \$
  ...each(FUNCTIONS, fn), // \sin, \cos …
  '\\': () => el('mspace', [], { linebreak: 'newline' }), // the end of a row, in a matrix or aligned
  left: fenced, // \left( … \right): brackets as tall as what they enclose
  ...each(['big', 'Big', 'bigl', 'bigr'], big), // one bracket, a size up
  ...Object.fromEntries(Object.entries(WITH_ARGUMENTS).map(([name, make]) => [name, withoutOptional(make)])),
};

/** The command of that name, if the subset has it. */
export function command(name: string): Command | undefined {
  return lookup(COMMANDS, name);
}

/** One command for each of `names`. */
function each(names: readonly string[], make: Command): Record<string, Command> {
  return Object.fromEntries(names.map((name) => [name, make]));
}

/** `make`, unless an optional argument follows: then an error, shown as an unknown command is. */
function withoutOptional(make: Command): Command {
  return (p, name) => {
    if (!isChar(p.peek(), '[')) return make(p, name);
    p.error(`optional argument of \\${name}`);
    return merror(`\\${name}`);
  };
}

/** Greek capitals are upright, as TeX sets them. */
function greek(_p: CommandParser, name: string): MathNode {
  const letter = GREEK[name]!;
  return /[A-Z]/.test(name[0]!) ? el('mi', [letter], { mathvariant: 'normal' }) : mi(letter);
}

function operator(_p: CommandParser, name: string): MathNode {
  if (!FENCE_COMMANDS.has(name)) return mo(OPERATORS[name]!);
  // \lvert and \rvert open and close (no space inside), where a bare | would be a relation.
  const attrs: Record<string, string> = { stretchy: 'false' };
  if (/^l/.test(name)) attrs.form = 'prefix';
  else if (/^r/.test(name)) attrs.form = 'postfix';
  return el('mo', [OPERATORS[name]!], attrs);
}

/** A function's name, and TeX's thin space before its argument unless a bracket follows. */
function fn(p: CommandParser, name: string): MathNode {
  const t = p.peek();
  const bracket = isChar(t, '(') || isChar(t, '[') || (t?.kind === 'cmd' && /^(left|big|Big|bigl)$/.test(t.value));
  const apply = bracket ? el('mo', ['\u2061']) : el('mo', ['\u2061'], { rspace: '0.1667em' });
  return el('mrow', [el('mi', [name], { mathvariant: 'normal' }), apply]);
}

/** Styled letters: one is a letter (italic by MathML's rule, which the styled characters override), more are a word. */
function letters(text: string): MathNode {
  return [...text].length === 1 ? el('mi', [text]) : el('mi', [text], { mathvariant: 'normal' });
}

function tag(p: CommandParser): MathNode {
  p.tag = p.rawGroup();
  return el('mrow', []);
}

function frac(p: CommandParser): MathNode {
  return el('mfrac', [p.argument(), p.argument()]);
}

function accent(p: CommandParser, mark: MathNode): MathNode {
  return el('mover', [p.argument(), mark], { accent: 'true' });
}

function overline(p: CommandParser): MathNode {
  return accent(p, el('mo', ['‾'], { stretchy: 'true' }));
}

/** MathML trims a token's outer spaces, TeX's \text keeps them: no-break spaces keep them. */
function keepOuterSpaces(text: string): string {
  return text.replace(/^ +| +$/g, (m) => '\u00a0'.repeat(m.length));
}

/** The character of a delimiter after \left, \right or \big ('' for the invisible \left.). */
function delimiter(t: Token | undefined): string {
  if (!t) return '';
  if (t.kind === 'cmd') return lookup(OPERATORS, t.value) ?? '';
  return t.value === '.' ? '' : t.value;
}

function big(p: CommandParser): MathNode {
  return el('mo', [delimiter(p.next())], { minsize: '1.2em', maxsize: '1.2em', stretchy: 'true' });
}

function fenced(p: CommandParser): MathNode {
  const open = delimiter(p.next());
  const inner = p.list();
  const t = p.next();
  const closed = t?.kind === 'cmd' && t.value === 'right';
  if (!closed) p.error('\\left without \\right');
  const close = closed ? delimiter(p.next()) : '';
  const parts: MathNode[] = [];
  if (open) parts.push(el('mo', [open], { fence: 'true' }));
  parts.push(...inner);
  if (close) parts.push(el('mo', [close], { fence: 'true' }));
  return el('mrow', parts);
}

/** The rows of an environment, each a list of cells, up to its \end{…}. */
function rows(p: CommandParser, name: string): MathNode[][] {
  const out: MathNode[][] = [];
  for (;;) {
    const cells: MathNode[] = [row(p.list(['&', '\\\\']))];
    while (isChar(p.peek(), '&')) {
      p.next();
      cells.push(row(p.list(['&', '\\\\'])));
    }
    out.push(cells);
    const t = p.next();
    if (t?.kind === 'cmd' && t.value === '\\') continue;
    if (!(t?.kind === 'cmd' && t.value === 'end')) p.error(`\\begin{${name}} without \\end`);
    else if (p.rawGroup() !== name) p.error(`\\begin{${name}} ended by another environment`);
    return out;
  }
}

function environment(p: CommandParser): MathNode {
  const name = p.rawGroup();
  const body = rows(p, name);
  const aligned = name === 'aligned' || name === 'align*';
  const matrix = lookup(MATRICES, name);
  if (!aligned && !matrix) p.error(`unknown environment ${name}`);
  const cell = (c: MathNode, i: number): MathNode => el('mtd', [c], aligned ? { class: i % 2 === 0 ? 'tex-right' : 'tex-left' } : undefined);
  const table = el(
    'mtable',
    body.map((cells) => el('mtr', cells.map(cell))),
    aligned ? { class: 'tex-aligned', displaystyle: 'true' } : undefined,
  );
  return aligned ? table : el('mrow', [table], { class: matrix ?? 'tex-matrix' });
}

/** A table's own entry (never one an object inherits, such as "constructor"). */
function lookup<T>(table: Readonly<Record<string, T>>, key: string): T | undefined {
  return Object.hasOwn(table, key) ? table[key] : undefined;
}
