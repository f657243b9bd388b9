// The answer parser: what a reader types into a question's field, read in the site's own notation, into a value the
// checker compares with src/math. One grammar for every kind of answer:
//   numbers      0.5   -3   1/2   √2/2   sqrt(2)/2   3√2   2^2   2²   3.5 × 10⁻⁷   π/4   cos 60°   (1 + √3)/2
//   quaternions  -20 - 5i - 17j   0.5 + 0.5i - k   cos 30° + k sin 30°   (√2/2)(1 + i)
//   vectors      (1, 0, -1)   (√2/2, 0, √2/2)   and, where a question allows it, a pure quaternion i + k
// A value is a quaternion whose real part holds a number; i, j and k may each be multiplied by numbers but not by each
// other (a product of two units is a product to work out, not an answer). The angle of cos, sin and tan is in degrees
// unless it holds π (cos(π/3)). Nothing throws: an answer that cannot be read gets a message saying what is accepted.

export type AnswerKind = 'number' | 'quaternion' | 'vector';

export type ParsedAnswer =
  | {
      readonly ok: true;
      /** A number is [n, 0, 0, 0]; a vector (a, b, c) is [0, a, b, c]; a quaternion is [w, x, y, z]. */
      readonly value: readonly [number, number, number, number];
      /** The fewest decimals of any decimal number typed (0.707 → 3), or Infinity if every number was exact
       * (1/2, √2/2, 3): an exact answer typed as a decimal is accepted to the digits it has. */
      readonly decimals: number;
      /** Written as a tuple (a, b, c). */
      readonly tuple: boolean;
    }
  | { readonly ok: false; readonly message: string };

type Q = [number, number, number, number];

/** What each kind of field accepts, said in the message for an answer that cannot be read. */
export const ACCEPTED: Record<AnswerKind, string> = {
  number: 'a number such as 0.5, -3, 1/2, √2/2 or sqrt(2)/2',
  quaternion: 'a quaternion such as 0.5 + 0.5i - k, -20 - 5i - 17j or cos 30° + k sin 30°',
  vector: 'a vector such as (1, 0, -1) or (√2/2, 0, √2/2)',
};

const MAX_LENGTH = 200;

type Token =
  | { t: 'num'; v: number; decimals: number }
  | { t: 'unit'; i: 1 | 2 | 3 }
  | { t: 'op'; v: '+' | '-' | '*' | '/' | '^' | '(' | ')' | ',' | '√' | '°' }
  | { t: 'fn'; v: 'cos' | 'sin' | 'tan' | 'sqrt' }
  | { t: 'pi' };

class Unreadable extends Error {}

const WORDS: Record<string, Token> = {
  sqrt: { t: 'fn', v: 'sqrt' },
  cos: { t: 'fn', v: 'cos' },
  sin: { t: 'fn', v: 'sin' },
  tan: { t: 'fn', v: 'tan' },
  pi: { t: 'pi' },
  i: { t: 'unit', i: 1 },
  j: { t: 'unit', i: 2 },
  k: { t: 'unit', i: 3 },
  deg: { t: 'op', v: '°' },
};
const SYMBOLS: Record<string, Token> = {
  '+': { t: 'op', v: '+' },
  '-': { t: 'op', v: '-' },
  '−': { t: 'op', v: '-' },
  '–': { t: 'op', v: '-' },
  '*': { t: 'op', v: '*' },
  '·': { t: 'op', v: '*' },
  '⋅': { t: 'op', v: '*' },
  '×': { t: 'op', v: '*' },
  '/': { t: 'op', v: '/' },
  '÷': { t: 'op', v: '/' },
  '^': { t: 'op', v: '^' },
  '(': { t: 'op', v: '(' },
  ')': { t: 'op', v: ')' },
  '[': { t: 'op', v: '(' },
  ']': { t: 'op', v: ')' },
  ',': { t: 'op', v: ',' },
  ';': { t: 'op', v: ',' },
  '√': { t: 'op', v: '√' },
  '°': { t: 'op', v: '°' },
  'π': { t: 'pi' },
};
const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** Superscript digits as a power: 2² is 2^(2), 10⁻⁷ is 10^(-7). */
function powersOf(text: string): string {
  return text.replace(/[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+/g, (run) => `^(${[...run].map((c) => (c === '⁻' ? '-' : String(SUPERSCRIPTS.indexOf(c)))).join('')})`);
}

function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  const s = powersOf(text);
  for (let at = 0; at < s.length; ) {
    const c = s[at]!;
    if (/\s/.test(c)) {
      at++;
      continue;
    }
    const number = /^(?:\d+(?:\.\d*)?|\.\d+)/.exec(s.slice(at));
    if (number) {
      const digits = number[0];
      const point = digits.indexOf('.');
      tokens.push({ t: 'num', v: Number(digits), decimals: point < 0 ? Infinity : digits.length - point - 1 });
      at += digits.length;
      continue;
    }
    const word = /^[a-zA-Z]+/.exec(s.slice(at));
    if (word) {
      tokens.push(...splitWord(word[0].toLowerCase()));
      at += word[0].length;
      continue;
    }
    const symbol = SYMBOLS[c];
    if (!symbol) throw new Unreadable(`“${c}” is not part of the notation`);
    tokens.push(symbol);
    at++;
  }
  return tokens;
}

/** A run of letters: function names and units, which may be written together ("ksin", "2ij" is refused later). */
function splitWord(word: string): Token[] {
  const out: Token[] = [];
  for (let rest = word; rest; ) {
    const name = ['sqrt', 'cos', 'sin', 'tan', 'deg', 'pi', 'i', 'j', 'k'].find((n) => rest.startsWith(n));
    if (!name) throw new Unreadable(`“${word}” is not part of the notation`);
    out.push(WORDS[name]!);
    rest = rest.slice(name.length);
  }
  return out;
}

const isScalar = (q: Q): boolean => q[1] === 0 && q[2] === 0 && q[3] === 0;
const scale = (q: Q, s: number): Q => [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
const add = (a: Q, b: Q, sign = 1): Q => [a[0] + sign * b[0], a[1] + sign * b[1], a[2] + sign * b[2], a[3] + sign * b[3]];

/** A recursive-descent reader over the tokens; each rule returns the value it read. */
class Reader {
  private at = 0;
  /** Whether the last angle read was marked with °. */
  private sawDegrees = false;
  decimals = Infinity;
  constructor(private readonly tokens: Token[]) {}

  private peek(): Token | undefined {
    return this.tokens[this.at];
  }
  private isOp(v: string): boolean {
    const t = this.peek();
    return t?.t === 'op' && t.v === v;
  }
  private expectOp(v: string, what: string): void {
    if (!this.isOp(v)) throw new Unreadable(`expected ${what}`);
    this.at++;
  }
  done(): boolean {
    return this.at >= this.tokens.length;
  }

  /** A list of sums, bare or in one pair of brackets: one is a number or quaternion, three make a vector. */
  tuple(): Q[] {
    if (this.isOp('(') && this.bracketsHoldAList()) {
      this.at++;
      const items = this.list();
      this.expectOp(')', 'a closing bracket');
      return items;
    }
    return this.list();
  }

  /** True when the bracket at the cursor closes at the very end and holds a comma of its own: (1, 0, −1). */
  private bracketsHoldAList(): boolean {
    let depth = 0;
    let comma = false;
    for (let at = this.at; at < this.tokens.length; at++) {
      const t = this.tokens[at]!;
      if (t.t !== 'op') continue;
      if (t.v === '(') depth++;
      else if (t.v === ')' && --depth === 0) return comma && at === this.tokens.length - 1;
      else if (t.v === ',' && depth === 1) comma = true;
    }
    return false;
  }

  private list(): Q[] {
    const items = [this.sum()];
    while (this.isOp(',')) {
      this.at++;
      items.push(this.sum());
    }
    return items;
  }

  sum(): Q {
    let value = this.isOp('+') || this.isOp('-') ? ([0, 0, 0, 0] as Q) : this.product();
    while (this.isOp('+') || this.isOp('-')) {
      const sign = this.isOp('-') ? -1 : 1;
      this.at++;
      value = add(value, this.product(), sign);
    }
    return value;
  }

  private product(): Q {
    let value = this.power();
    for (;;) {
      if (this.isOp('*') || this.isOp('/')) {
        const divide = this.isOp('/');
        this.at++;
        value = divide ? this.divide(value, this.power()) : this.multiply(value, this.power());
      } else if (this.startsFactor()) value = this.multiply(value, this.power());
      else return value;
    }
  }

  /** Juxtaposition multiplies: 2i, 3√2, k sin 30°, (√2/2)(1 + i). A number after a value ("2 3", "i2") is refused as
   * a slip: write × or * between them. */
  private startsFactor(): boolean {
    const t = this.peek();
    if (t?.t === 'num') throw new Unreadable('two numbers side by side: write × or * between them');
    return !!t && (t.t === 'unit' || t.t === 'fn' || t.t === 'pi' || (t.t === 'op' && (t.v === '(' || t.v === '√')));
  }

  private multiply(a: Q, b: Q): Q {
    if (isScalar(a)) return scale(b, a[0]);
    if (isScalar(b)) return scale(a, b[0]);
    throw new Unreadable('a product of i, j or k with each other: write each part as a number times i, j or k');
  }

  private divide(a: Q, b: Q): Q {
    if (!isScalar(b)) throw new Unreadable('a division by i, j or k');
    if (b[0] === 0) throw new Unreadable('a division by zero');
    return scale(a, 1 / b[0]);
  }

  private power(): Q {
    const base = this.signed();
    if (!this.isOp('^')) return base;
    this.at++;
    const exponent = this.signed();
    if (!isScalar(base) || !isScalar(exponent)) throw new Unreadable('a power of i, j or k');
    return [base[0] ** exponent[0], 0, 0, 0];
  }

  private signed(): Q {
    if (this.isOp('-')) {
      this.at++;
      return scale(this.signed(), -1);
    }
    if (this.isOp('+')) this.at++;
    return this.primary();
  }

  private primary(): Q {
    const t = this.peek();
    if (!t) throw new Unreadable('the answer ends too soon');
    this.at++;
    if (t.t === 'num') {
      this.decimals = Math.min(this.decimals, t.decimals);
      return this.degrees([t.v, 0, 0, 0]);
    }
    if (t.t === 'pi') return [Math.PI, 0, 0, 0];
    if (t.t === 'unit') return t.i === 1 ? [0, 1, 0, 0] : t.i === 2 ? [0, 0, 1, 0] : [0, 0, 0, 1];
    if (t.t === 'fn') return this.apply(t.v);
    if (t.v === '√') return this.apply('sqrt');
    if (t.v === '(') {
      const inner = this.sum();
      this.expectOp(')', 'a closing bracket');
      return this.degrees(inner);
    }
    throw new Unreadable(t.v === ')' ? 'a closing bracket without its opening one' : `“${t.v}” in the wrong place`);
  }

  /** A number followed by ° is in degrees: converted to radians for cos, sin and tan, kept as is elsewhere. */
  private degrees(q: Q): Q {
    if (!this.isOp('°')) return q;
    this.at++;
    if (!isScalar(q)) throw new Unreadable('degrees of i, j or k');
    this.sawDegrees = true;
    return q;
  }
  private apply(fn: 'cos' | 'sin' | 'tan' | 'sqrt'): Q {
    const start = this.at;
    this.sawDegrees = false;
    const arg = this.power();
    if (!isScalar(arg)) throw new Unreadable(`${fn} of i, j or k`);
    const x = arg[0];
    if (fn === 'sqrt') {
      if (x < 0) throw new Unreadable('the square root of a negative number');
      return [Math.sqrt(x), 0, 0, 0];
    }
    const hasPi = this.tokens.slice(start, this.at).some((t) => t.t === 'pi');
    const radians = hasPi && !this.sawDegrees ? x : (x * Math.PI) / 180;
    return [fn === 'cos' ? Math.cos(radians) : fn === 'sin' ? Math.sin(radians) : Math.tan(radians), 0, 0, 0];
  }
}

/** Reads an answer of `kind` from what the reader typed; never throws. */
export function parseAnswer(text: string, kind: AnswerKind): ParsedAnswer {
  const accepted = `Write ${ACCEPTED[kind]}.`;
  const trimmed = text.trim();
  if (!trimmed) return { ok: false, message: `The answer is empty. ${accepted}` };
  if (trimmed.length > MAX_LENGTH) return { ok: false, message: `The answer is too long to be read. ${accepted}` };
  try {
    const reader = new Reader(tokenize(trimmed));
    const items = reader.tuple();
    if (!reader.done()) throw new Unreadable('something after the end of the answer');
    return finish(items, reader.decimals, kind, accepted);
  } catch (err) {
    if (!(err instanceof Unreadable)) throw err;
    return { ok: false, message: `This answer cannot be read: ${err.message}. ${accepted}` };
  }
}

function finish(items: Q[], decimals: number, kind: AnswerKind, accepted: string): ParsedAnswer {
  const tuple = items.length > 1;
  let value: Q;
  if (tuple) {
    if (items.length !== 3 || kind !== 'vector') return { ok: false, message: `This answer has ${items.length} parts separated by commas. ${accepted}` };
    if (!items.every(isScalar)) return { ok: false, message: `A vector's parts are numbers, without i, j or k. ${accepted}` };
    value = [0, items[0]![0], items[1]![0], items[2]![0]];
  } else {
    value = items[0]!;
    if (kind === 'number' && !isScalar(value)) return { ok: false, message: `The answer is a number, without i, j or k. ${accepted}` };
    if (kind === 'vector' && value[0] !== 0) return { ok: false, message: `A vector has no real part: write it as (a, b, c) or ai + bj + ck. ${accepted}` };
  }
  if (!value.every(Number.isFinite)) return { ok: false, message: `This answer is too large to be a number. ${accepted}` };
  return { ok: true, value: value.map((x) => (Object.is(x, -0) ? 0 : x)) as unknown as Q, decimals, tuple };
}
