// Tokens → a MathML tree: atoms with their scripts and primes, signs, groups, and the commands of
// src/tex/commands.ts. Nothing throws: what is outside the subset is listed in `errors` and shown in
// place as an <merror>.

import { command, type CommandParser } from './commands.ts';
import { Cursor, isChar, tokenize, type Token } from './tokenize.ts';
import { el, merror, mi, mo, row, space, type MathNode } from './tree.ts';

export interface ParsedTex {
  readonly root: MathNode;
  readonly errors: readonly string[];
  /** The equation's number from \tag{…}, set beside a display equation by its page. */
  readonly tag?: string;
}

const FENCES = new Set(['(', ')', '[', ']']);
const CLOSING = new Set([')', ']', '|', '}', '⟩', '‖', '′']);

/** The parser is its own cursor over the tokens; the commands read through it (CommandParser). */
class Parser extends Cursor implements CommandParser {
  readonly errors: string[] = [];
  tag: string | undefined;

  error(message: string): void {
    this.errors.push(message);
  }

  private isEnd(t: Token | undefined, stops: readonly string[]): boolean {
    if (!t) return true;
    if (t.kind === 'char' && (t.value === '}' || stops.includes(t.value))) return true;
    return t.kind === 'cmd' && (stops.includes(`\\${t.value}`) || t.value === 'end' || t.value === 'right');
  }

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
      this.error(`unexpected ${t.kind === 'cmd' ? '\\' : ''}${t.value}`);
      out.push(...this.list());
    }
    return out;
  }

  argument(): MathNode {
    const t = this.peek();
    // One token is one digit: \tfrac12 is ½.
    if (t?.kind === 'num') return el('mn', [this.digit()]);
    if (isChar(t, '{')) return this.group();
    if (!t || this.isEnd(t, [])) {
      this.error('missing argument');
      return el('mrow', []);
    }
    return this.primary();
  }

  /** A {group} as one node, from its opening brace. */
  private group(): MathNode {
    this.next();
    const inner = this.list();
    this.expect('}');
    return row(inner);
  }

  rawGroup(): string {
    const t = this.peek();
    if (!isChar(t, '{')) {
      if (t && !this.isEnd(t, [])) return this.next()!.value;
      this.error('expected {');
      return '';
    }
    this.next();
    let depth = 1;
    let text = '';
    for (let u = this.next(false); u; u = this.next(false)) {
      if (isChar(u, '{')) depth++;
      if (isChar(u, '}') && --depth === 0) return text;
      text += u.kind === 'cmd' ? (u.value.length === 1 ? u.value : `\\${u.value}`) : u.value;
    }
    this.error('unclosed {');
    return text;
  }

  private expect(value: string): void {
    const t = this.next();
    if (!(t && t.value === value)) this.error(`expected ${value}`);
  }

  /** A base (the next primary, unless given) and its sub- and superscripts and primes. */
  private atom(first?: MathNode): MathNode {
    let base = first ?? this.primary();
    let sub: MathNode | undefined;
    let sup: MathNode | undefined;
    let primes = '';
    for (let t = this.peek(); ; t = this.peek()) {
      if (isChar(t, '^') && !sup) {
        this.next();
        sup = this.argument();
      } else if (isChar(t, '_') && !sub) {
        this.next();
        sub = this.argument();
      } else if (isChar(t, "'")) {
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
    const t = this.peek()!;
    if (t.kind === 'cmd') {
      this.next();
      const make = command(t.value);
      if (make) return make(this, t.value);
      this.error(`unknown command \\${t.value}`);
      return merror(`\\${t.value}`);
    }
    if (isChar(t, '{')) return this.group();
    this.next();
    if (t.kind === 'num') return el('mn', [t.value]);
    return character(t.value, this);
  }
}

/** A character as a node: a letter, a number's sign, a bracket, a symbol, or something misplaced. */
function character(c: string, p: Parser): MathNode {
  if (/[a-zA-Z]/.test(c)) return mi(c);
  if (c === '-') return mo('−');
  if (c === '~') return space('0.3333em');
  if (c === '&' || c === '}' || c === '^' || c === '_') {
    p.error(`unexpected ${c}`);
    return merror(c);
  }
  // A bracket as typed keeps its size (TeX's rule; MathML would stretch it to the row); a bare
  // | or / is an ordinary symbol in TeX, where MathML would space it as a relation.
  if (c === '|' || c === '/') return el('mo', [c], { stretchy: 'false', lspace: '0', rspace: '0' });
  return FENCES.has(c) ? el('mo', [c], { stretchy: 'false' }) : mo(c);
}

/** True when a + or − would be a sign, not a binary operator: nothing before it but spaces or an operator. */
function isUnaryPosition(before: readonly MathNode[]): boolean {
  for (let i = before.length - 1; i >= 0; i--) {
    const n = before[i]!;
    if (n.tag === 'mspace') continue;
    return n.tag === 'mo' && !CLOSING.has(n.children[0] as string);
  }
  return true;
}

/** TeX (the subset of src/tex/commands.ts) → a MathML tree. `display` lays it out as a block. */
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
