// What the question tests share: an answer written the ways a reader writes it (the site's own formatting, decimals
// to 3 digits, exact surds, −q for a rotation), and the inline TeX of a text pulled out for the typesetter.
import { wordsExact } from '../../../src/demos/common/exact.ts';
import { num, quatWords, vecWords } from '../../../src/demos/common/format.ts';
import type { AnswerKind } from '../../../src/questions/answer.ts';
import type { Match, Value4 } from '../../../src/questions/types.ts';

/** A value as the reader would type it, in the shared format with `digits` decimals. */
export function typed(value: Value4, kind: AnswerKind, digits: number): string {
  if (kind === 'number') return num(value[0], digits);
  if (kind === 'vector') return vecWords([value[1], value[2], value[3]], digits);
  return quatWords(value, digits);
}

/** The same with every part exact where it is a common surd or a whole number (√2/2, −1/2, 3), brackets before units. */
export function exactly(value: Value4, kind: AnswerKind): string {
  const parts = value.map((x) => wordsExact(x));
  if (kind === 'number') return parts[0]!;
  if (kind === 'vector') return `(${parts.slice(1).join(', ')})`;
  const terms = parts.flatMap((w, i) => (w === '0' ? [] : [i === 0 ? w : `(${w})${'ijk'[i - 1]}`]));
  return terms.length ? terms.join(' + ') : '0';
}

export const negated = (v: Value4): Value4 => v.map((x) => -x) as unknown as Value4;

/** Every form of `value` that must read as it: exactly, to 12 and to 3 decimals, and as −value for a rotation. */
export function equivalentForms(value: Value4, kind: AnswerKind, match: Match): string[] {
  const forms = (v: Value4): string[] => [exactly(v, kind), typed(v, kind, 12), typed(v, kind, 3)];
  const out = forms(value);
  if (kind === 'vector') out.push(quatWords(value, 3));
  if (match.by === 'rotation') out.push(...forms(negated(value)));
  return out;
}

/** The inline TeX of a text, \( … \), and the text outside it. */
export function inlineTex(text: string): { tex: string[]; rest: string } {
  const tex: string[] = [];
  const rest = text.replace(/\\\(([\s\S]*?)\\\)/g, (_m, t: string) => {
    tex.push(t);
    return '';
  });
  return { tex, rest };
}

/**
 * The value a worked solution ends with, its last "= …" read back from TeX into the answer parser's notation
 * (\tfrac{a}{b} as (a)/(b), \sqrt{2} as √(2), tuples as tuples), so that a test can hold it to the expected value.
 */
export function lastValue(solution: readonly string[]): string {
  const last = solution[solution.length - 1]!;
  const tail = last.slice(last.lastIndexOf('=') + 1);
  return tail
    .replace(/\\sqrt\{([^{}]*)\}/g, '√($1)')
    .replace(/\\[td]?frac\{([^{}]*)\}\{([^{}]*)\}/g, '($1)/($2)')
    .replace(/\^\\circ/g, '°')
    .replace(/\\left|\\right/g, '')
    .replace(/\\[,;:! ]/g, ' ')
    .trim();
}
