// Every question of every part, over many seeds (fast-check): the right answer is accepted in each equivalent form,
// each wrong answer it lists is rejected with its own feedback and mistake, bad input is no try, variants are the same
// for a seed and differ across seeds, every text parses with the site's typesetter, and every demo setting a question
// makes is valid for that demo's schema.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { AnyDemo } from '../../../src/demos/contract.ts';
import { DEMO_IDS, loadDemo } from '../../../src/demos/registry.ts';
import { defaults, isValid, type ParamValue } from '../../../src/params/schema.ts';
import { QUESTIONS, QUESTIONS_BY_SECTION, findQuestion } from '../../../src/questions/index.ts';
import { MISTAKES, SECTIONS, type Answer, type MistakeId, type Params, type QuestionDef, type Variant } from '../../../src/questions/types.ts';
import { parseTex } from '../../../src/tex/index.ts';
import { ASKS, asksOf } from '../../../src/questions/asks.ts';
import { parseAnswer } from '../../../src/questions/answer.ts';
import { closeness } from '../../../src/questions/check.ts';
import { equivalentForms, inlineTex, lastValue, negated, typed } from './forms.ts';

/** Seeds for the property runs: small ones, and any 32-bit seed a link may carry. */
const seeds = fc.oneof(fc.integer({ min: 0, max: 200 }), fc.integer({ min: 0, max: 2 ** 32 - 1 }));
const RUNS = 40;

const models = new Map<string, AnyDemo>();
beforeAll(async () => {
  for (const id of new Set(QUESTIONS.map((q) => q.demo))) if (DEMO_IDS.includes(id)) models.set(id, await loadDemo(id));
});

function eachVariant(q: QuestionDef, body: (v: Variant) => void, numRuns = RUNS): void {
  fc.assert(fc.property(seeds, (seed) => body(q.variant(seed))), { numRuns });
}

/** The right answers of a variant, each as an Answer, and its listed wrong ones with the mistake each names. */
function answersOf(v: Variant): { right: Answer[]; wrong: { answer: Answer; mistake: MistakeId; feedback?: string }[] } {
  const spec = v.answer;
  if (spec.type === 'choice') {
    return {
      right: spec.choices.filter((c) => c.correct).map((c) => ({ choice: c.id })),
      wrong: spec.choices.filter((c) => !c.correct).map((c) => ({ answer: { choice: c.id }, mistake: c.mistake!, feedback: c.explanation })),
    };
  }
  if (spec.type === 'demo') {
    const set = (p: Params): Answer => ({ params: { ...v.params, ...p } });
    return { right: [set(spec.task.examples.right)], wrong: spec.task.examples.wrong.map((w) => ({ answer: set(w.params), mistake: w.mistake })) };
  }
  // One field a question: every equivalent form of the expected value, and each mistake typed to 3 and 12 decimals.
  const [f] = spec.fields;
  if (!f || spec.fields.length !== 1) throw new Error(`${v.question}: one field expected`);
  const one = (text: string): Answer => ({ fields: { [f.name]: text } });
  const wrong = f.mistakes.flatMap((mk) => {
    const values = f.match.by === 'rotation' ? [mk.value, negated(mk.value)] : [mk.value];
    return values.flatMap((x) => [3, 12].map((d) => ({ answer: one(typed(x, f.kind, d)), mistake: mk.id, feedback: mk.feedback })));
  });
  return { right: equivalentForms(f.expected, f.kind, f.match).map(one), wrong };
}

function expectParses(text: string, where: string): void {
  const { tex, rest } = inlineTex(text);
  expect(rest, `${where}: a stray \\( or \\) in ${text}`).not.toMatch(/\\[()[\]]/);
  for (const t of tex) expect(parseTex(t).errors, `${where}: ${t}`).toEqual([]);
}

/** The plain-text parts of a variant (said in the live region): no TeX in them. */
function plainTexts(v: Variant): string[] {
  const out = [v.hint, v.right];
  if (v.answer.type === 'choice') out.push(...v.answer.choices.map((c) => c.explanation));
  if (v.answer.type === 'fields') for (const f of v.answer.fields) out.push(f.label, ...f.mistakes.map((m) => m.feedback));
  return out;
}

/** Every parameter setting a variant makes: the demo's own, what a task requires, and its examples. */
function settings(v: Variant): Params[] {
  const out: Params[] = [v.params];
  if (v.answer.type === 'demo') {
    const { requires, examples } = v.answer.task;
    out.push(requires, examples.right, ...examples.wrong.map((w) => w.params));
  }
  return out;
}

describe('the questions, as a set', () => {
  it('has stable, unique ids, at least two in every part and twenty in all, a third or more predict-then-reveal', () => {
    expect(QUESTIONS.map((q) => q.id)).toEqual([
      's1-glrotated-entry', 's1-120-about-111', 's1-swap-axes', 's1-not-euler-angles',
      's2-table1-modulus', 's2-modulus-why', 's2-unit-product', 's2-ijk-cell', 's2-product-eq6', 's2-inverse',
      's3-qv-real', 's3-pure-v', 's3-why-pure',
      's4-j-about-i', 's4-half-angle', 's4-minus-q', 's4-full-turn',
      's5-matrix-entry', 's5-transpose-turn', 's5-transpose-meaning',
      's6-incomplete-turn', 's6-front-view', 's6-blue-about-green',
      's7-gimbal-same-orientation', 's7-euler-order', 's7-slerp-speed', 's7-nlerp-vs-slerp', 's7-pq-qp', 's7-3sphere-distance', 's7-3sphere-point',
    ]);
    expect(new Set(QUESTIONS.map((q) => q.id)).size).toBe(QUESTIONS.length);
    for (const s of SECTIONS) {
      expect(QUESTIONS_BY_SECTION[s].length, s).toBeGreaterThanOrEqual(2);
      for (const q of QUESTIONS_BY_SECTION[s]) expect(q.section).toBe(s);
    }
    expect(QUESTIONS.length).toBeGreaterThanOrEqual(20);
    expect(QUESTIONS.filter((q) => q.kind === 'predict').length * 3).toBeGreaterThanOrEqual(QUESTIONS.length);
    for (const kind of ['compute', 'set-demo', 'choose'] as const) expect(QUESTIONS.some((q) => q.kind === kind), kind).toBe(true);
    expect(findQuestion('s4-j-about-i')?.demo).toBe('rotate-vector');
    expect(findQuestion('nope')).toBeUndefined();
  });

  it('sits every question beside a demo of the registry, and names only known mistakes', () => {
    for (const q of QUESTIONS) {
      expect(DEMO_IDS, q.id).toContain(q.demo);
      for (const id of q.mistakes) expect(MISTAKES, `${q.id}: ${id}`).toHaveProperty(id);
    }
    const used = new Set(QUESTIONS.flatMap((q) => q.mistakes));
    for (const id of Object.keys(MISTAKES)) expect(used, `no question recognises ${id}`).toContain(id);
  });
});

describe.each(SECTIONS.map((s) => [s, QUESTIONS_BY_SECTION[s]] as const))('%s', (_section, questions) => {
  describe.each(questions.map((q) => [q.id, q] as const))('%s', (_id, q) => {
    it('draws the same variant from a seed, and different ones across seeds', () => {
      eachVariant(q, (v) => {
        expect(q.variant(v.seed)).toEqual(v);
        expect(v.question).toBe(q.id);
        const answerType = { 'set-demo': ['demo'], choose: ['choice'], compute: ['fields'], predict: ['fields', 'choice'] }[q.kind];
        expect(answerType).toContain(v.answer.type);
      });
      expect(q.variant(-1)).toEqual(q.variant(2 ** 32 - 1));
      const distinct = new Set(Array.from({ length: 40 }, (_, s) => JSON.stringify(q.variant(s))));
      expect(distinct.size).toBeGreaterThanOrEqual(3);
    });

    it('accepts the right answer in each equivalent form', () => {
      eachVariant(q, (v) => {
        const { right } = answersOf(v);
        expect(right.length).toBeGreaterThan(0);
        for (const a of right) expect(q.check(v, a), JSON.stringify(a)).toMatchObject({ correct: true, feedback: expect.stringContaining(v.right) as unknown });
      });
    });

    it('rejects each wrong answer it lists, with that answer’s mistake and feedback', () => {
      const seen = new Set<MistakeId>();
      eachVariant(q, (v) => {
        for (const w of answersOf(v).wrong) {
          const r = q.check(v, w.answer);
          expect(r, `${JSON.stringify(w.answer)} should be ${w.mistake}`).toMatchObject({ correct: false, mistake: w.mistake, ...(w.feedback ? { feedback: w.feedback } : {}) });
          expect(q.mistakes).toContain(w.mistake);
          seen.add(w.mistake);
        }
      }, 80);
      // Every mistake the question says it recognises turns up in some variant (given-changed is tested below).
      for (const id of q.mistakes.filter((m) => m !== 'given-changed')) expect(seen, id).toContain(id);
    });

    it('answers bad input with a message, which is not a try', () => {
      eachVariant(q, (v) => {
        const bad: Answer[] =
          v.answer.type === 'fields'
            ? [{ fields: {} }, { fields: { [v.answer.fields[0]!.name]: '  ' } }, { fields: { [v.answer.fields[0]!.name]: '1 +' } }, { choice: 'a' }]
            : v.answer.type === 'choice'
              ? [{ choice: 'no-such-option' }, { fields: { x: '1' } }]
              : [{ fields: { x: '1' } }, { params: { ...v.params, [Object.keys(v.params)[0]!]: 'not a value' } }];
        for (const a of bad) expect(q.check(v, a), JSON.stringify(a)).toHaveProperty('unreadable', expect.any(String));
      }, 10);
    });

    it('writes its prompt, options and solution in the typesetter’s subset, and its feedback as plain text', () => {
      eachVariant(q, (v) => {
        expectParses(v.prompt, 'prompt');
        if (v.answer.type === 'choice') for (const c of v.answer.choices) expectParses(c.text, `option ${c.id}`);
        expect(q.solution(v).length).toBeGreaterThan(0);
        for (const line of q.solution(v)) expect(parseTex(line, true).errors, line).toEqual([]);
        for (const t of plainTexts(v)) {
          expect(t.length, v.question).toBeGreaterThan(0);
          expect(t, v.question).not.toMatch(/\\|undefined|NaN/);
        }
      });
    });

    it('ends its worked solution with the expected value', () => {
      eachVariant(q, (v) => {
        if (v.answer.type !== 'fields') return;
        const f = v.answer.fields[0]!;
        const text = lastValue(q.solution(v));
        const read = parseAnswer(text, f.kind);
        expect(read.ok, `${text}: ${read.ok ? '' : read.message}`).toBe(true);
        if (read.ok) expect(closeness(read.value, read.decimals, f.expected, f.match), text).toBe('equal');
      });
    });

    it('sets only parameters its demo has, to valid values, and hides only what the demo shows', () => {
      eachVariant(q, (v) => {
        const demo = models.get(q.demo)!;
        for (const setting of settings(v)) {
          for (const [name, value] of Object.entries(setting)) {
            const spec = demo.params.find((s) => s.name === name);
            expect(spec, `${q.demo} has no parameter ${name}`).toBeDefined();
            expect(isValid(spec!, value), `${name} = ${JSON.stringify(value)}`).toBe(true);
          }
        }
        const params = { ...defaults(demo.params), ...v.params };
        const labels = demo.readouts(params, demo.compute(params)).map((r) => r.label);
        for (const label of v.hide.readouts) expect(labels, label).toContain(label);
        if (v.hide.panel) expect(demo.loadPanel, 'a panel to hide').toBeDefined();
        if (q.kind === 'predict') expect(v.hide.view || v.hide.readouts.length > 0).toBe(true);
      }, 15);
    });
  });
});

describe('set-demo questions', () => {
  const setDemo = QUESTIONS.filter((q) => q.kind === 'set-demo');
  it.each(setDemo.map((q) => [q.id, q] as const))('%s: names a required setting the reader changed', (_id, q) => {
    eachVariant(q, (v) => {
      if (v.answer.type !== 'demo') throw new Error('a task expected');
      const { requires, examples } = v.answer.task;
      const demo = models.get(q.demo)!;
      for (const [name, value] of Object.entries(requires)) {
        const spec = demo.params.find((s) => s.name === name)!;
        const other = otherValue(spec, value);
        if (other === undefined) continue;
        const r = q.check(v, { params: { ...v.params, ...examples.right, [name]: other } });
        expect(r).toMatchObject({ correct: false, mistake: 'given-changed' });
      }
    }, 15);
  });
});

/** Another valid value of a parameter, or undefined when it has none to hand. */
function otherValue(spec: AnyDemo['params'][number], value: ParamValue): ParamValue | undefined {
  if (spec.kind === 'toggle') return !value;
  if (spec.kind === 'choice') return spec.options.find((o) => o.value !== value)?.value;
  if (spec.kind === 'number' || spec.kind === 'angle') return value === spec.min ? spec.max : spec.min;
  if (spec.kind === 'quaternion') return (value as readonly number[]).map((x) => (x === spec.min ? spec.max : spec.min)) as unknown as ParamValue;
  return undefined;
}

describe('what each question asks, in words (src/questions/asks.ts, apart from the questions the article loads)', () => {
  it('has a sentence for every question and none for a question that does not exist', () => {
    for (const q of QUESTIONS) expect(asksOf(q.id), q.id).toMatch(/^[A-Z].*\.$/);
    expect(Object.keys(ASKS).sort()).toEqual(QUESTIONS.map((q) => q.id).sort());
    expect(() => asksOf('no-such-question')).toThrow(RangeError);
  });
});
