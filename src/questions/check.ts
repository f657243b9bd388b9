// Checking by value, for every question alike. A typed answer is parsed (answer.ts) and compared with the expected
// value by the mathematics: a rotation accepts q and −q (sameRotation), a product does not (equals); a vector is
// compared to the tolerance its prompt states; an exact answer typed as a decimal is accepted to the digits it has,
// at least two. A wrong answer is compared with the question's known mistakes, by value too. A set-demo answer is the
// demo's own parameters: the demo's compute() gives its outputs, and the question's judge reads them.
import { equals, sameRotation } from '../math/index.ts';
import type { DemoDefinition, Outputs } from '../demos/contract.ts';
import { coerce, defaults, sameValue, serialize, type ParamsOf, type Schema } from '../params/schema.ts';
import { parseAnswer } from './answer.ts';
import type { Answer, CheckResult, DemoTask, Field, KnownMistake, Match, MistakeId, Params, Value4, Variant } from './types.ts';

/** Exact forms (1/2, √2/2, 3) compare to this; it also absorbs the rounding in a value computed with doubles. */
export const EXACT = 1e-9;
/** A decimal answer to an exact value needs at least this many decimals. */
export const MIN_DECIMALS = 2;

export type Closeness = 'equal' | 'coarse' | 'apart';

function near(typed: Value4, target: Value4, match: Match, tol: number): boolean {
  return match.by === 'rotation' ? sameRotation(typed, target, tol) : equals(typed, target, tol);
}

/**
 * How a typed value stands to a target. 'equal': within the tolerance (said in the prompt), or, for an exact target,
 * within ½·10⁻ᵈ of it for d decimals typed (d at least 2) or within EXACT when typed exactly. 'coarse': it would be
 * equal to the digits typed, but has fewer than two decimals (0.7 for √2/2). 'apart': anything else.
 */
export function closeness(typed: Value4, decimals: number, target: Value4, match: Match): Closeness {
  if (match.by === 'tolerance') return near(typed, target, match, match.tolerance + EXACT) ? 'equal' : 'apart';
  const fine = decimals === Infinity ? EXACT : 0.5 * 10 ** -Math.max(decimals, MIN_DECIMALS) + EXACT;
  if (near(typed, target, match, fine)) return 'equal';
  if (decimals < MIN_DECIMALS && near(typed, target, match, 0.5 * 10 ** -decimals + EXACT)) return 'coarse';
  return 'apart';
}

/** How far apart two values must be for a reader typing two decimals to tell them apart, under `match`. */
function separation(match: Match): number {
  return match.by === 'tolerance' ? 2 * match.tolerance + 1e-3 : 0.011;
}

/**
 * A field, with only the mistakes that can be told from the right answer and from each other at two decimals (a
 * mistake that coincides with the right value for these numbers is not one here), the first of equal ones kept.
 */
export function field(name: string, label: string, kind: Field['kind'], expected: Value4, match: Match, mistakes: readonly KnownMistake[]): Field {
  const apart = (a: Value4, b: Value4): boolean => !near(a, b, match, separation(match));
  const kept: KnownMistake[] = [];
  for (const m of mistakes) if (apart(m.value, expected) && kept.every((k) => apart(k.value, m.value))) kept.push(m);
  return { name, label, kind, expected, match, mistakes: kept };
}

const TOO_FEW_DECIMALS =
  'This is close, but too few decimals to check it: give at least two decimals (0.71), or the exact value (√2/2).';

/** The typed fields, each read by the parser and compared. */
export function checkFields(variant: Variant, answer: Answer): CheckResult {
  if (variant.answer.type !== 'fields') throw new TypeError(`checkFields: ${variant.question} has no fields`);
  if (!('fields' in answer)) return { unreadable: 'Type your answer in the field.' };
  const read: { field: Field; value: Value4; decimals: number }[] = [];
  for (const f of variant.answer.fields) {
    const parsed = parseAnswer(answer.fields[f.name] ?? '', f.kind);
    if (!parsed.ok) return { unreadable: parsed.message, field: f.name };
    read.push({ field: f, value: parsed.value, decimals: parsed.decimals });
  }
  for (const { field: f, value, decimals } of read) {
    const c = closeness(value, decimals, f.expected, f.match);
    if (c === 'equal') continue;
    const known = f.mistakes.find((m) => closeness(value, decimals, m.value, f.match) === 'equal');
    if (known) return { correct: false, feedback: known.feedback, mistake: known.id };
    if (c === 'coarse') return { unreadable: TOO_FEW_DECIMALS, field: f.name };
    return { correct: false, feedback: `Not right. ${variant.hint}` };
  }
  return { correct: true, feedback: variant.right };
}

/** One option chosen: right, or the misconception its explanation names. */
export function checkChoice(variant: Variant, answer: Answer): CheckResult {
  if (variant.answer.type !== 'choice') throw new TypeError(`checkChoice: ${variant.question} has no choices`);
  const chosen = 'choice' in answer ? variant.answer.choices.find((c) => c.id === answer.choice) : undefined;
  if (!chosen) return { unreadable: 'Choose one of the options.' };
  if (chosen.correct) return { correct: true, feedback: `${variant.right} ${chosen.explanation}` };
  return { correct: false, feedback: chosen.explanation, ...(chosen.mistake ? { mistake: chosen.mistake } : {}) };
}

export interface Verdict {
  readonly correct: boolean;
  readonly feedback: string;
  readonly mistake?: MistakeId;
}

/** The task of a set-demo variant (its judge reads the target from it). */
export function taskOf(variant: Variant): DemoTask {
  if (variant.answer.type !== 'demo') throw new TypeError(`${variant.question} is not a set-demo question`);
  return variant.answer.task;
}

/** A judge of a set-demo question: the demo's outputs for the reader's parameters, against the variant's task. */
export type Judge<S extends Schema, O extends Outputs> = (variant: Variant, outputs: O, params: ParamsOf<S>) => Verdict;

/**
 * The demo's parameters as the reader set them: read by the demo's own schema (defaults for any left out), the ones
 * the task requires compared with it, then the demo's compute() judged.
 */
export function checkDemo<S extends Schema, O extends Outputs>(model: DemoDefinition<S, O>, judge: Judge<S, O>, variant: Variant, answer: Answer): CheckResult {
  const task = taskOf(variant);
  if (!('params' in answer)) return { unreadable: 'Set the demo, then check.' };
  const merged: Record<string, unknown> = { ...defaults(model.params), ...variant.params, ...answer.params };
  for (const spec of model.params) {
    const r = coerce(spec, merged[spec.name], 'strict');
    if (!r.ok) return { unreadable: `The demo's “${spec.label}” ${r.reason}.` };
    merged[spec.name] = r.value;
  }
  const params = merged as ParamsOf<S>;
  for (const [name, value] of Object.entries(task.requires)) {
    const spec = model.params.find((s) => s.name === name);
    if (!spec) throw new RangeError(`checkDemo: ${variant.question} requires ${name}, which ${model.id} does not have`);
    if (!sameSetting(merged[name] as typeof value, value)) {
      return { correct: false, mistake: 'given-changed', feedback: `This question needs “${spec.label}” at ${serialize(spec, value)}: set it so, and move the other controls.` };
    }
  }
  return judge(variant, model.compute(params), params);
}

/** Two settings of one parameter alike, numbers to EXACT (a value that went through a field may have been rounded). */
function sameSetting(a: Params[string], b: Params[string]): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= EXACT;
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x: number, i) => Math.abs(x - b[i]!) <= EXACT);
  return sameValue(a, b);
}
