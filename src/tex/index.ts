// The site's one typesetter: the part of TeX that the article and the demos' readouts write,
// turned into MathML, which the browser lays out itself with the bundled math font (a subset of
// Latin Modern Math, whose MATH table places scripts, fractions and radicals). The article's fixed
// equations go through it at build time (scripts/prerender.ts, with toMarkup), the live ones on
// every slider move (renderTex): a converter for this subset is a few kilobytes of script.
//
// parseTex() is pure (a tree of plain objects, testable without a DOM); renderTex() builds the
// elements with createElementNS, never from markup. The TeX source is kept in an <annotation>, for
// copying and for tests. Anything outside the subset is shown as an <merror> and listed in
// `errors`: the build fails on one in the article, and a unit test runs every demo's readouts
// through it, so the subset is proved enough.

export interface MathNode {
  readonly tag: string;
  readonly attrs?: Readonly<Record<string, string>>;
  readonly children: readonly (MathNode | string)[];
}

export interface ParsedTex {
  readonly root: MathNode;
  readonly errors: readonly string[];
  /** The equation's number from \tag{…}, set beside a display equation by its page. */
  readonly tag?: string;
}

const el = (tag: string, children: (MathNode | string)[], attrs?: Record<string, string>): MathNode =>
  attrs ? { tag, attrs, children } : { tag, children };

const GREEK: Record<string, string> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', epsilon: 'ϵ', varepsilon: 'ε', zeta: 'ζ', eta: 'η',
  theta: 'θ', vartheta: 'ϑ', iota: 'ι', kappa: 'κ', lambda: 'λ', mu: 'μ', nu: 'ν', xi: 'ξ', pi: 'π',
  rho: 'ρ', sigma: 'σ', tau: 'τ', upsilon: 'υ', phi: 'ϕ', varphi: 'φ', chi: 'χ', psi: 'ψ', omega: 'ω',
  Gamma: 'Γ', Delta: 'Δ', Theta: 'Θ', Lambda: 'Λ', Xi: 'Ξ', Pi: 'Π', Sigma: 'Σ', Phi: 'Φ', Psi: 'Ψ', Omega: 'Ω',
};

const OPERATORS: Record<string, string> = {
  cdot: '⋅', times: '×', pm: '±', mp: '∓', ne: '≠', neq: '≠', ge: '≥', geq: '≥', le: '≤', leq: '≤',
  to: '→', mapsto: '↦', longmapsto: '⟼', rightarrow: '→', longrightarrow: '⟶', leftarrow: '←',
  Rightarrow: '⇒', Leftrightarrow: '⇔', approx: '≈', equiv: '≡', circ: '∘', in: '∈', lvert: '|',
  rvert: '|', vert: '|', lVert: '‖', rVert: '‖', '{': '{', '}': '}', langle: '⟨', rangle: '⟩',
  dots: '…', ldots: '…', cdots: '⋯', infty: '∞', partial: '∂', perp: '⊥', '|': '‖',
};

/** The brackets among them, which keep their size unless \left, \right or \big ask otherwise. */
const FENCE_COMMANDS = new Set(['lvert', 'rvert', 'vert', 'lVert', 'rVert', '{', '}', 'langle', 'rangle', '|']);

const FUNCTIONS = new Set(['sin', 'cos', 'tan', 'max', 'min', 'det', 'arccos', 'arcsin', 'arctan', 'exp', 'log', 'ln', 'sgn']);

const SPACES: Record<string, string> = { ',': '0.1667em', ':': '0.2222em', ';': '0.2778em', ' ': '0.3333em', quad: '1em', qquad: '2em', '!': '-0.1667em' };

/**
 * Letter styles, as the Unicode mathematical alphanumerics the math font has (MathML Core leaves
 * mathvariant other than "normal" to the characters themselves): the offset of capital A, of
 * small a, and the letters that sit elsewhere (Planck's ℎ, the double-struck ℝ, ℂ, ℍ …).
 */
const LETTER_STYLES: Record<string, { upper: number; lower: number; holes: Record<string, string> }> = {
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
const MATRICES: Record<string, string> = { matrix: 'tex-matrix', pmatrix: 'tex-pmatrix', bmatrix: 'tex-bmatrix', vmatrix: 'tex-vmatrix' };

type Token = { kind: 'cmd' | 'char' | 'num' | 'space'; value: string };

function tokenize(tex: string): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  while (i < tex.length) {
    const c = tex[i]!;
    if (c === '\\') {
      const m = /^[a-zA-Z]+/.exec(tex.slice(i + 1));
      const name = m ? m[0] : (tex[i + 1] ?? '');
      tokens.push({ kind: 'cmd', value: name });
      i += 1 + Math.max(name.length, 1);
    } else if (/\s/.test(c)) {
      tokens.push({ kind: 'space', value: ' ' });
      i += /^\s+/.exec(tex.slice(i))![0].length;
    } else if (/[0-9.]/.test(c)) {
      const m = /^(\d+\.?\d*|\.\d+)/.exec(tex.slice(i));
      const value = m ? m[0] : c;
      tokens.push({ kind: m ? 'num' : 'char', value });
      i += value.length;
    } else {
      tokens.push({ kind: 'char', value: c });
      i += 1;
    }
  }
  return tokens;
}

class Parser {
  private pos = 0;
  readonly errors: string[] = [];
  tag: string | undefined;
  constructor(private readonly tokens: Token[]) {}

  private peek(skipSpace = true): Token | undefined {
    if (skipSpace) while (this.tokens[this.pos]?.kind === 'space') this.pos++;
    return this.tokens[this.pos];
  }

  private next(): Token | undefined {
    const t = this.peek();
    if (t) this.pos++;
    return t;
  }

  private isEnd(t: Token | undefined, stops: readonly string[]): boolean {
    if (!t) return true;
    if (t.kind === 'char' && (t.value === '}' || stops.includes(t.value))) return true;
    return t.kind === 'cmd' && (stops.includes(`\\${t.value}`) || t.value === 'end' || t.value === 'right');
  }

  /** A run of atoms up to a closing brace, the end, or one of `stops` ('&', '\\\\'). */
  list(stops: readonly string[] = []): MathNode[] {
    const out: MathNode[] = [];
    for (let t = this.peek(); t && !this.isEnd(t, stops); t = this.peek()) {
      out.push(t.kind === 'char' && (t.value === '-' || t.value === '+') && isUnaryPosition(out) ? this.sign() : this.atom());
    }
    return out;
  }

  /** A sign at the start or after an operator: part of its number (−0.5), or a prefix (−k). */
  private sign(): MathNode {
    const symbol = this.next()!.value === '-' ? '−' : '+';
    const t = this.peek();
    if (t?.kind === 'num') {
      this.next();
      return this.atom(el('mn', [symbol + t.value]));
    }
    return el('mo', [symbol], { form: 'prefix' });
  }

  /** The whole input: stray closing braces, \\end or \\right are noted and skipped. */
  document(): MathNode[] {
    const out = this.list();
    while (this.peek()) {
      const t = this.next()!;
      this.errors.push(`unexpected ${t.kind === 'cmd' ? '\\' : ''}${t.value}`);
      out.push(...this.list());
    }
    return out;
  }

  /** A {group} or a single token, as one node (the argument of \frac, ^, \vec …). */
  argument(): MathNode {
    const t = this.peek();
    // One token is one digit: \tfrac12 is ½.
    if (t?.kind === 'num' && t.value.length > 1) {
      this.tokens.splice(this.pos + 1, 0, { kind: 'num', value: t.value.slice(1) });
      this.tokens[this.pos] = { kind: 'num', value: t.value[0]! };
    }
    if (t?.kind === 'char' && t.value === '{') {
      this.next();
      const inner = this.list();
      this.expect('}');
      return row(inner);
    }
    if (!t || this.isEnd(t, [])) {
      this.errors.push('missing argument');
      return el('mrow', []);
    }
    return this.primary();
  }

  /** The raw text of a {group}, for \text and \operatorname (or of one token, as in \mathsf T). */
  private rawGroup(): string {
    const t = this.peek();
    if (!(t?.kind === 'char' && t.value === '{')) {
      if (t && !this.isEnd(t, [])) {
        this.pos++;
        return t.value;
      }
      this.errors.push('expected {');
      return '';
    }
    this.pos++;
    let depth = 1;
    let text = '';
    while (this.pos < this.tokens.length) {
      const u = this.tokens[this.pos++]!;
      if (u.kind === 'char' && u.value === '{') depth++;
      if (u.kind === 'char' && u.value === '}' && --depth === 0) return text;
      text += u.kind === 'cmd' ? (u.value.length === 1 ? u.value : `\\${u.value}`) : u.value;
    }
    this.errors.push('unclosed {');
    return text;
  }

  private expect(value: string): void {
    const t = this.next();
    if (!(t && t.value === value)) this.errors.push(`expected ${value}`);
  }

  /** A base (the next primary, unless given) and its sub- and superscripts and primes. */
  private atom(first?: MathNode): MathNode {
    let base = first ?? this.primary();
    let sub: MathNode | undefined;
    let sup: MathNode | undefined;
    let primes = '';
    for (;;) {
      const t = this.peek();
      if (t?.kind === 'char' && t.value === '^' && !sup) {
        this.next();
        sup = this.argument();
      } else if (t?.kind === 'char' && t.value === '_' && !sub) {
        this.next();
        sub = this.argument();
      } else if (t?.kind === 'char' && t.value === "'") {
        this.next();
        primes += '′';
      } else break;
    }
    // The font's prime already sits high (a script-size prime would need its ssty glyphs): after
    // the base at full size, unless there is a superscript too.
    if (primes && sup) sup = row([mo(primes), sup]);
    // \underbrace{…}_{label}: the label goes under the brace.
    if (base.attrs?.class === 'tex-underbrace' && sub && !sup) return el('munder', [base, sub]);
    if (sub && sup) base = el('msubsup', [base, sub, sup]);
    else if (sub) base = el('msub', [base, sub]);
    else if (sup) base = el('msup', [base, sup]);
    return primes && !sup ? el('mrow', [base, el('mo', [primes], { lspace: '0', rspace: '0' })]) : base;
  }

  private primary(): MathNode {
    const t = this.next()!;
    if (t.kind === 'num') return el('mn', [t.value]);
    if (t.kind === 'char') {
      if (t.value === '{') {
        const inner = this.list();
        this.expect('}');
        return row(inner);
      }
      if (/[a-zA-Z]/.test(t.value)) return mi(t.value);
      if (t.value === '-') return mo('−');
      if (t.value === '~') return space('0.3333em');
      if (t.value === '&' || t.value === '}' || t.value === '^' || t.value === '_') {
        this.errors.push(`unexpected ${t.value}`);
        return el('merror', [el('mtext', [t.value])]);
      }
      // A bracket as typed keeps its size (TeX's rule; MathML would stretch it to the row); a bare
      // | or / is an ordinary symbol in TeX, where MathML would space it as a relation.
      if (t.value === '|' || t.value === '/') return el('mo', [t.value], { stretchy: 'false', lspace: '0', rspace: '0' });
      return FENCES.has(t.value) ? el('mo', [t.value], { stretchy: 'false' }) : mo(t.value);
    }
    return this.command(t.value);
  }

  private command(name: string): MathNode {
    if (name in GREEK) return /[A-Z]/.test(name[0]!) ? el('mi', [GREEK[name]!], { mathvariant: 'normal' }) : mi(GREEK[name]!);
    if (name in OPERATORS) {
      if (!FENCE_COMMANDS.has(name)) return mo(OPERATORS[name]!);
      // \lvert and \rvert open and close (no space inside), where a bare | would be a relation.
      const attrs: Record<string, string> = { stretchy: 'false' };
      if (/^l/.test(name)) attrs.form = 'prefix';
      else if (/^r/.test(name)) attrs.form = 'postfix';
      return el('mo', [OPERATORS[name]!], attrs);
    }
    if (name in SPACES) return space(SPACES[name]!);
    if (name === '\\') return el('mspace', [], { linebreak: 'newline' });
    if (name === '_' || name === '#' || name === '%' || name === '&' || name === '$') return mo(name);
    if (FUNCTIONS.has(name)) return this.fn(name);
    if (name === 'operatorname') return this.fn(this.rawGroup());
    // MathML trims a token's outer spaces, TeX's \text keeps them: no-break spaces keep them.
    if (name === 'text') return el('mtext', [this.rawGroup().replace(/^ +| +$/g, (m) => '\u00a0'.repeat(m.length))]);
    if (name in LETTER_STYLES) {
      const text = styledLetters(this.rawGroup(), name);
      return [...text].length === 1 ? el('mi', [text]) : el('mi', [text], { mathvariant: 'normal' });
    }
    if (name === 'mathrm') return el('mi', [this.rawGroup()], { mathvariant: 'normal' });
    if (name === 'texttt') return el('mtext', [this.rawGroup()], { class: 'tex-tt' });
    if (name === 'tag') {
      this.tag = this.rawGroup();
      return el('mrow', []);
    }
    if (name === 'underbrace') return el('munder', [this.argument(), el('mo', ['⏟'], { stretchy: 'true' })], { class: 'tex-underbrace', accentunder: 'true' });
    if (name === 'frac' || name === 'tfrac' || name === 'dfrac') {
      const frac = el('mfrac', [this.argument(), this.argument()]);
      return name === 'frac' ? frac : el('mstyle', [frac], { displaystyle: String(name === 'dfrac'), scriptlevel: name === 'dfrac' ? '0' : '1' });
    }
    if (name === 'sqrt') return el('msqrt', [this.argument()]);
    if (name === 'vec') return el('mover', [this.argument(), el('mo', ['→'], { stretchy: 'false', class: 'tex-vec' })], { accent: 'true' });
    if (name === 'hat') return el('mover', [this.argument(), el('mo', ['^'], { stretchy: 'false', class: 'tex-hat' })], { accent: 'true' });
    if (name === 'bar' || name === 'overline') return el('mover', [this.argument(), el('mo', ['‾'], { stretchy: 'true' })], { accent: 'true' });
    if (name === 'boxed') return el('mrow', [this.argument()], { class: 'tex-boxed' });
    if (name === 'left') return this.fenced();
    if (name === 'big' || name === 'Big' || name === 'bigl' || name === 'bigr') {
      const f = this.next();
      return el('mo', [delimiter(f)], { minsize: '1.2em', maxsize: '1.2em', stretchy: 'true' });
    }
    if (name === 'begin') return this.environment();
    this.errors.push(`unknown command \\${name}`);
    return el('merror', [el('mtext', [`\\${name}`])]);
  }

  /** A function's name, and TeX's thin space before its argument unless a bracket follows. */
  private fn(name: string): MathNode {
    const t = this.peek();
    const bracket = (t?.kind === 'char' && (t.value === '(' || t.value === '[')) || (t?.kind === 'cmd' && /^(left|big|Big|bigl)$/.test(t.value));
    const apply = bracket ? el('mo', ['\u2061']) : el('mo', ['\u2061'], { rspace: '0.1667em' });
    return el('mrow', [el('mi', [name], { mathvariant: 'normal' }), apply]);
  }

  private fenced(): MathNode {
    const open = delimiter(this.next());
    const inner = this.list();
    const t = this.next();
    if (!(t?.kind === 'cmd' && t.value === 'right')) this.errors.push('\\left without \\right');
    const close = t?.kind === 'cmd' && t.value === 'right' ? delimiter(this.next()) : '';
    const parts: MathNode[] = [];
    if (open) parts.push(el('mo', [open], { fence: 'true' }));
    parts.push(...inner);
    if (close) parts.push(el('mo', [close], { fence: 'true' }));
    return el('mrow', parts);
  }

  private environment(): MathNode {
    const name = this.rawGroup();
    const rows: MathNode[][] = [];
    for (;;) {
      const cells: MathNode[] = [];
      for (;;) {
        cells.push(row(this.list(['&', '\\\\'])));
        const t = this.peek();
        if (t?.kind === 'char' && t.value === '&') {
          this.next();
          continue;
        }
        break;
      }
      rows.push(cells);
      const t = this.next();
      if (t?.kind === 'cmd' && t.value === '\\') continue;
      if (!(t?.kind === 'cmd' && t.value === 'end')) this.errors.push(`\\begin{${name}} without \\end`);
      else if (this.rawGroup() !== name) this.errors.push(`\\begin{${name}} ended by another environment`);
      break;
    }
    const aligned = name === 'aligned' || name === 'align*';
    if (!aligned && !(name in MATRICES)) this.errors.push(`unknown environment ${name}`);
    const table = el(
      'mtable',
      rows.map((cells) =>
        el(
          'mtr',
          cells.map((c, i) => el('mtd', [c], aligned ? { class: i % 2 === 0 ? 'tex-right' : 'tex-left' } : undefined)),
        ),
      ),
      aligned ? { class: 'tex-aligned', displaystyle: 'true' } : undefined,
    );
    return aligned ? table : el('mrow', [table], { class: MATRICES[name] ?? 'tex-matrix' });
  }
}

const FENCES = new Set(['(', ')', '[', ']']);
const CLOSING = new Set([')', ']', '|', '}', '⟩', '‖', '′']);

/** True when a + or − would be a sign, not a binary operator: nothing before it but spaces or an operator. */
function isUnaryPosition(before: readonly MathNode[]): boolean {
  for (let i = before.length - 1; i >= 0; i--) {
    const n = before[i]!;
    if (n.tag === 'mspace') continue;
    return n.tag === 'mo' && !CLOSING.has(n.children[0] as string);
  }
  return true;
}

function row(children: MathNode[]): MathNode {
  return children.length === 1 ? children[0]! : el('mrow', children);
}

function mi(text: string): MathNode {
  return el('mi', [text]);
}

function mo(text: string): MathNode {
  return el('mo', [text]);
}

function space(width: string): MathNode {
  return el('mspace', [], { width });
}

function delimiter(t: Token | undefined): string {
  if (!t) return '';
  if (t.kind === 'cmd') return OPERATORS[t.value] ?? '';
  return t.value === '.' ? '' : t.value;
}

/** TeX (the subset above) → a MathML tree. `display` lays it out as a block. */
export function parseTex(tex: string, display = false): ParsedTex {
  const parser = new Parser(tokenize(tex));
  const body = parser.document();
  const root = el(
    'math',
    [el('semantics', [el('mrow', body), el('annotation', [tex], { encoding: 'application/x-tex' })])],
    display ? { class: 'tex', display: 'block' } : { class: 'tex' },
  );
  return parser.tag === undefined ? { root, errors: parser.errors } : { root, errors: parser.errors, tag: parser.tag };
}

const ESCAPES: Record<string, string> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
const escape = (s: string): string => s.replace(/[&<>"]/g, (c) => ESCAPES[c]!);

/** The tree as MathML markup, for pages written at build time (every text and value escaped). */
export function toMarkup(node: MathNode | string): string {
  if (typeof node === 'string') return escape(node);
  const attrs = Object.entries(node.attrs ?? {})
    .map(([k, v]) => ` ${k}="${escape(v)}"`)
    .join('');
  return `<${node.tag}${attrs}>${node.children.map(toMarkup).join('')}</${node.tag}>`;
}

const MATHML = 'http://www.w3.org/1998/Math/MathML';

function build(node: MathNode | string): Node {
  if (typeof node === 'string') return document.createTextNode(node);
  const element = document.createElementNS(MATHML, node.tag);
  for (const [k, v] of Object.entries(node.attrs ?? {})) element.setAttribute(k, v);
  for (const child of node.children) element.append(build(child));
  return element;
}

/** Typesets `tex` into `target`, replacing what was there. */
export function renderTex(target: Element, tex: string, display = false): void {
  const { root, errors } = parseTex(tex, display);
  // A demo wrote TeX outside the subset: a bug, said once on the console (which every browser test
  // watches), and shown in place as an <merror>.
  if (errors.length) console.warn(`tex: ${errors.join('; ')} in ${JSON.stringify(tex)}`);
  target.replaceChildren(build(root));
}
