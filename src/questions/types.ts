// The questions' one shape (issue 18). A question is data and pure functions: from an integer seed it draws a variant
// (its numbers, its prompt, the demo setting beside it, the expected answer computed with src/math), it checks an
// answer against that variant by value, and it writes the worked solution with the variant's own numbers. The UI
// (a later step) shows a variant, sets its demo, hides what a prediction must not see, and prints the feedback.
import type { ParamValue } from '../params/schema.ts';
import type { AnswerKind } from './answer.ts';
import { MISTAKES } from './mistakes.ts';

/** The parts of the article, as its files are named: src/article/s1-graphics.html … s7-beyond.html. */
export const SECTIONS = ['s1', 's2', 's3', 's4', 's5', 's6', 's7'] as const;
export type SectionId = (typeof SECTIONS)[number];

/**
 * predict: the demo hides its result, the reader commits to an answer, then Reveal shows it.
 * compute: the reader works out a number, a vector or a quaternion and types it.
 * set-demo: the reader moves the demo's controls; the check reads the demo's own outputs.
 * choose: one option of several, each wrong one a known misconception with its own explanation.
 */
export type QuestionKind = 'predict' | 'compute' | 'set-demo' | 'choose';

/** The kinds in words, as a question's card and the instructors' page name them. */
export const KIND_WORDS: Readonly<Record<QuestionKind, string>> = {
  predict: 'Predict, then reveal',
  compute: 'Compute',
  'set-demo': 'Set the demo',
  choose: 'Choose, with a reason',
};

/** A value as the answer parser gives it: a number is [n, 0, 0, 0], a vector (a, b, c) is [0, a, b, c]. */
export type Value4 = readonly [number, number, number, number];

export type Params = Readonly<Record<string, ParamValue>>;

/** The mistakes a question can recognise from the value of a wrong answer (their words: src/questions/mistakes.ts). */
export { MISTAKES };
export type MistakeId = keyof typeof MISTAKES;

/** A wrong answer the question recognises from its value, and what to say about it. */
export interface KnownMistake {
  readonly id: MistakeId;
  readonly value: Value4;
  readonly feedback: string;
}

/**
 * How a typed value is compared with the expected one. 'exact': to ~1e-9 when typed exactly (1/2, √2/2), and to the
 * digits it has when typed as decimals (at least two). 'rotation': the same, and −q counts as q (one rotation).
 * 'tolerance': each component within the tolerance, which the prompt states.
 */
export type Match = { readonly by: 'exact' } | { readonly by: 'rotation' } | { readonly by: 'tolerance'; readonly tolerance: number };

/** One answer field: an input of the question. */
export interface Field {
  readonly name: string;
  /** Plain text, e.g. "w =". */
  readonly label: string;
  readonly kind: AnswerKind;
  readonly expected: Value4;
  readonly match: Match;
  readonly mistakes: readonly KnownMistake[];
}

/** One option of a choice; `text` may hold inline TeX \( … \). Its explanation is plain text. */
export interface Choice {
  readonly id: string;
  readonly text: string;
  readonly correct: boolean;
  readonly mistake?: MistakeId;
  readonly explanation: string;
}

/** What a set-demo question reads: the parameters it requires as given, and the target its judge compares with. */
export interface DemoTask {
  /** Parameters the reader must leave (or set) to these values; the others are the reader's to move. */
  readonly requires: Params;
  /** The tolerance on the demo's outputs, stated in the prompt. */
  readonly tolerance: number;
  /** The numbers the judge compares the outputs with. */
  readonly target: readonly number[];
  /**
   * Settings that answer it (the worked solution shows the first), and wrong settings the judge names, each with the
   * mistake it makes: the unit tests check both, and the instructors' page can show them.
   */
  readonly examples: { readonly right: Params; readonly wrong: readonly { readonly mistake: MistakeId; readonly params: Params }[] };
}

export type AnswerSpec =
  | { readonly type: 'fields'; readonly fields: readonly Field[] }
  | { readonly type: 'choice'; readonly choices: readonly Choice[] }
  | { readonly type: 'demo'; readonly task: DemoTask };

/**
 * What the demo beside a question must not show until the reader has answered (or pressed Reveal): readouts by their
 * label, the sentence in words (describe), the demo's own panel, and the result in the 3D view.
 */
export interface Hidden {
  readonly readouts: readonly string[];
  readonly sentence: boolean;
  readonly panel: boolean;
  readonly view: boolean;
}

export const NOTHING_HIDDEN: Hidden = { readouts: [], sentence: false, panel: false, view: false };

/** One variant of a question, drawn from a seed: plain data. */
export interface Variant {
  readonly question: string;
  readonly seed: number;
  /** Text with inline TeX \( … \) in the site's subset (src/tex/commands.ts). */
  readonly prompt: string;
  /** The demo's parameters for this variant (the others keep their defaults). */
  readonly params: Params;
  readonly hide: Hidden;
  readonly answer: AnswerSpec;
  /** Said for a wrong answer that is no known mistake: where to look in the demo. Plain text. */
  readonly hint: string;
  /** Said for a right answer. Plain text. */
  readonly right: string;
  /** The worked solution, one TeX line each, with the variant's own numbers. */
  readonly solution: readonly string[];
}

/** What the reader gives: the text of each field, an option's id, or the demo's parameters as set. */
export type Answer =
  | { readonly fields: Readonly<Record<string, string>> }
  | { readonly choice: string }
  | { readonly params: Params };

/**
 * A checked answer, or a message for one that cannot be read (an empty or unreadable field, too few decimals): that
 * is not a try, and the UI keeps what the reader typed.
 */
export type CheckResult =
  | { readonly unreadable: string; readonly field?: string }
  | { readonly correct: boolean; readonly feedback: string; readonly mistake?: MistakeId };

export interface QuestionDef {
  /** Stable: used in URLs, storage and messages to course pages. */
  readonly id: string;
  readonly section: SectionId;
  readonly kind: QuestionKind;
  /** The demo it sits beside (an id of src/demos/registry.ts). */
  readonly demo: string;
  /** The mistakes it recognises from the value. */
  readonly mistakes: readonly MistakeId[];
  variant(seed: number): Variant;
  check(variant: Variant, answer: Answer): CheckResult;
  solution(variant: Variant): readonly string[];
}
