// TeX source → tokens: commands (\frac, and the one-character \, \{ \\ …), numbers (2, 0.707, .5),
// runs of white space (one token each), and every other character on its own. And the cursor the
// parser reads them with.

export interface Token {
  readonly kind: 'cmd' | 'char' | 'num' | 'space';
  readonly value: string;
}

/** True when `t` is the character `value` (not a command, a number or a space). */
export function isChar(t: Token | undefined, value: string): boolean {
  return t?.kind === 'char' && t.value === value;
}

export function tokenize(tex: string): Token[] {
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

/**
 * A position in a list of tokens, which it never changes. TeX reads an argument one digit at a time
 * (\tfrac12 is ½), so the cursor can also stand inside a number: `rest` holds what is left of it.
 */
export class Cursor {
  private pos = 0;
  private rest: Token | undefined;
  constructor(private readonly tokens: readonly Token[]) {}

  /** The next token, past any spaces unless `skipSpace` is false. */
  peek(skipSpace = true): Token | undefined {
    if (this.rest) return this.rest;
    if (skipSpace) while (this.tokens[this.pos]?.kind === 'space') this.pos++;
    return this.tokens[this.pos];
  }

  /** The next token, taken. */
  next(skipSpace = true): Token | undefined {
    const t = this.peek(skipSpace);
    if (this.rest) this.rest = undefined;
    else if (t) this.pos++;
    return t;
  }

  /** The first digit of the number ahead, taken, leaving the others to be read next. */
  digit(): string {
    const t = this.next()!;
    if (t.value.length > 1) this.rest = { kind: 'num', value: t.value.slice(1) };
    return t.value[0]!;
  }
}
