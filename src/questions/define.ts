// The two ways a question is defined, both giving the one QuestionDef shape. A question draws a draft from its seeded
// generator; a typed or a choice question is checked by checkFields or checkChoice, a set-demo question by its judge
// on the demo's own outputs. The rest (the variant's identity, the solution) is the same for all.
import type { DemoDefinition, Outputs } from '../demos/contract.ts';
import type { Schema } from '../params/schema.ts';
import { checkChoice, checkDemo, checkFields, type Judge } from './check.ts';
import { rng, normaliseSeed, type Rng } from './seed.ts';
import { NOTHING_HIDDEN, type AnswerSpec, type Choice, type Hidden, type MistakeId, type QuestionDef, type Variant } from './types.ts';

/** What a question is, apart from its functions. */
type Common = Pick<QuestionDef, 'id' | 'section' | 'kind' | 'demo' | 'mistakes'>;

/** What a question's generator gives: a variant without its identity, and with nothing hidden unless it says so. */
export type Draft = Omit<Variant, 'question' | 'seed' | 'hide'> & { readonly hide?: Hidden };

function variantOf(common: Common, draw: (r: Rng) => Draft, seed: number): Variant {
  const s = normaliseSeed(seed);
  const { hide, ...draft } = draw(rng(s, common.id));
  return { question: common.id, seed: s, hide: hide ?? NOTHING_HIDDEN, ...draft };
}

/** A question answered in typed fields or by a choice. */
export function defineQuestion(spec: Common & { readonly draw: (r: Rng) => Draft }): QuestionDef {
  const { draw, ...common } = spec;
  return {
    ...common,
    variant: (seed) => variantOf(common, draw, seed),
    check: (variant, answer) => (variant.answer.type === 'choice' ? checkChoice(variant, answer) : checkFields(variant, answer)),
    solution: (variant) => variant.solution,
  };
}

/** A question answered by setting the demo: its judge reads the demo's compute() for the reader's parameters. */
export function defineSetDemo<S extends Schema, O extends Outputs>(
  spec: Common & { readonly model: DemoDefinition<S, O>; readonly draw: (r: Rng) => Draft; readonly judge: Judge<S, O> },
): QuestionDef {
  const { draw, model, judge, ...common } = spec;
  if (model.id !== common.demo) throw new RangeError(`defineSetDemo: ${common.id} sits beside ${common.demo} but reads ${model.id}`);
  return {
    ...common,
    variant: (seed) => variantOf(common, draw, seed),
    check: (variant, answer) => checkDemo(model, judge, variant, answer),
    solution: (variant) => variant.solution,
  };
}

type Option = Omit<Choice, 'correct' | 'mistake'>;

/** The options of a choice, in an order drawn from the seed: one right, each wrong one a known misconception. */
export function choices(r: Rng, right: Option, wrong: readonly (Option & { readonly mistake: MistakeId })[]): AnswerSpec {
  return { type: 'choice', choices: r.shuffle([{ ...right, correct: true }, ...wrong.map((w) => ({ ...w, correct: false }))]) };
}
