// One question of the article, as a card under its demo: the prompt of its variant (drawn from the reader's seed),
// the answer fields or options, Check (and Reveal for a prediction), feedback in words that names the mistake, the
// worked solution after two tries, and the record kept in progress.ts. The question itself (src/questions) is data and
// pure functions: this module only shows a variant, sets the demo to it, hides what must be predicted, and reads the
// reader's answer back into check(). The demo is driven through its MountedDemo, as a host page drives it.
import { KIND_WORDS, type Answer, type CheckResult, type Choice, type Field, type QuestionDef, type Value4, type Variant } from '../questions/types.ts';
import { ACCEPTED } from '../questions/answer.ts';
import { defaults } from '../params/schema.ts';
import { num, quatWords } from '../demos/common/format.ts';
import { h, keyboardScrollable, prefersReducedMotion } from '../dom/dom.ts';
import { renderInlineText, renderTex } from '../tex/index.ts';
import type { MountedDemo } from './demo-api.ts';
import { answerOf, saveAnswer, type AnswerRecord } from './progress.ts';

/** Tries after which the worked solution is shown. */
export const SOLUTION_AFTER = 2;
const REVEAL_MS = 1400;

/** What a checked answer reports (to a course page, through the embed page). */
export interface AnswerReport {
  readonly question: string;
  readonly correct: boolean;
  readonly attempts: number;
  /** As the reader gave it: the text typed (an object of texts for several fields), the option's id, or the demo's parameters. */
  readonly answer: unknown;
  readonly seed: number;
}

export interface QuestionState {
  readonly seed: number;
  readonly attempts: number;
  readonly correct: boolean;
  readonly answered: boolean;
}

export interface QuestionCard {
  readonly id: string;
  readonly element: HTMLElement;
  state(): QuestionState;
  /** Sets the demo for this question (its numbers, and what it hides until the reader answers). */
  activate(): void;
  /** Another question has set the demo: this one no longer hides anything. */
  release(): void;
  /** Forget the reader's answer (progress was reset). */
  reset(): void;
}

export interface CardContext {
  readonly seed: number;
  /** The demo beside the question, once it has mounted. */
  demo(): MountedDemo | null;
  /** This card sets the demo: the block releases the card that had it. */
  claim(card: QuestionCard): void;
  report(report: AnswerReport): void;
}

const EMPTY: AnswerRecord = { attempts: 0, correct: false, answer: '', revealed: false };

/** A value as the reader would type it: a number, a vector in brackets, a quaternion in the demos' words. */
function valueWords(value: Value4, kind: Field['kind']): string {
  if (kind === 'number') return num(value[0]);
  if (kind === 'vector') return `(${[value[1], value[2], value[3]].map((x) => num(x)).join(', ')})`;
  return quatWords(value);
}

/** The first angle the variant sets away from 0: a prediction's result turns into place along it. */
function revealAngle(demo: MountedDemo, variant: Variant): { name: string; to: number } | null {
  for (const [name, value] of Object.entries(variant.params)) {
    const spec = demo.schema.find((s) => s.name === name);
    if (spec?.kind === 'angle' && typeof value === 'number' && value !== 0 && spec.min <= 0 && spec.max >= 0) return { name, to: value };
  }
  return null;
}

/** The answer's inputs: typed fields, options, or the demo itself; read back as an Answer, or a message. */
interface AnswerInputs {
  readonly element: HTMLElement;
  read(demo: MountedDemo | null): Answer | string;
  /** Puts a message beside the field (or the options) it is about, marking the field invalid. */
  complain(message: string, field?: string): void;
  clear(): void;
  restore(given: Answer): void;
  /** Marks the right option in words (once the question is done). */
  markRight(): void;
  empty(): void;
}

function fieldInputs(fields: readonly Field[], base: string, onEnter: () => void): AnswerInputs {
  const element = h('div', { class: 'question-answer' });
  const inputs = new Map<string, { input: HTMLInputElement; message: HTMLElement }>();
  for (const field of fields) {
    const inputId = `${base}-${field.name}`;
    const message = h('p', { class: 'question-message', id: `${inputId}-message`, hidden: true });
    const format = h('p', { class: 'question-format', id: `${inputId}-format` }, `Write ${ACCEPTED[field.kind]}.`);
    const input = h('input', { type: 'text', id: inputId, name: field.name, autocomplete: 'off', autocapitalize: 'off', spellcheck: 'false', 'aria-describedby': `${inputId}-format ${inputId}-message` });
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') onEnter();
    });
    inputs.set(field.name, { input, message });
    element.append(h('div', { class: 'question-field' }, h('label', { for: inputId }, field.label), input, format, message));
  }
  return {
    element,
    read: () => ({ fields: Object.fromEntries([...inputs].map(([name, f]) => [name, f.input.value])) }),
    complain(message, name) {
      const target = (name !== undefined ? inputs.get(name) : undefined) ?? [...inputs.values()][0];
      if (!target) return;
      target.message.textContent = message;
      target.message.hidden = false;
      target.input.setAttribute('aria-invalid', 'true');
      target.input.focus();
    },
    clear() {
      for (const f of inputs.values()) {
        f.message.hidden = true;
        f.input.removeAttribute('aria-invalid');
      }
    },
    restore(given) {
      if ('fields' in given) for (const [name, f] of inputs) f.input.value = String(given.fields[name] ?? '');
    },
    markRight: () => undefined,
    empty() {
      for (const f of inputs.values()) f.input.value = '';
    },
  };
}

function choiceInputs(choices: readonly Choice[], base: string): AnswerInputs {
  const list = h('fieldset', { class: 'question-choices' }, h('legend', {}, 'Choose one'));
  const message = h('p', { class: 'question-message', hidden: true });
  const options = choices.map((choice) => {
    const input = h('input', { type: 'radio', name: base, value: choice.id, id: `${base}-${choice.id}` });
    const text = h('span', { class: 'question-choice-text' });
    renderInlineText(text, choice.text);
    const mark = h('span', { class: 'question-choice-mark' });
    list.append(h('label', { class: 'question-choice', for: input.id }, input, text, mark));
    return { input, mark, choice };
  });
  return {
    element: h('div', { class: 'question-answer' }, list, message),
    read() {
      const picked = options.find((o) => o.input.checked);
      return picked ? { choice: picked.choice.id } : 'Choose one of the options first.';
    },
    complain(text) {
      message.textContent = text;
      message.hidden = false;
    },
    clear: () => void (message.hidden = true),
    restore(given) {
      if ('choice' in given) for (const o of options) o.input.checked = o.choice.id === given.choice;
    },
    markRight() {
      for (const o of options) o.mark.textContent = o.choice.correct ? ' — right' : '';
    },
    empty() {
      for (const o of options) {
        o.input.checked = false;
        o.mark.textContent = '';
      }
    },
  };
}

function demoInputs(): AnswerInputs {
  const message = h('p', { class: 'question-message', hidden: true });
  const task = h('p', { class: 'question-demo-task' }, 'Move the demo’s controls above until it does what the question asks, then press Check. The check reads the demo’s own numbers.');
  return {
    element: h('div', { class: 'question-answer' }, task, message),
    read: (demo) => (demo ? { params: demo.params() } : 'The demo is still loading: check again in a moment.'),
    complain(text) {
      message.textContent = text;
      message.hidden = false;
    },
    clear: () => void (message.hidden = true),
    restore: () => undefined,
    markRight: () => undefined,
    empty: () => undefined,
  };
}

function answerInputs(variant: Variant, base: string, onEnter: () => void): AnswerInputs {
  const a = variant.answer;
  return a.type === 'fields' ? fieldInputs(a.fields, base, onEnter) : a.type === 'choice' ? choiceInputs(a.choices, base) : demoInputs();
}

/** The answer as reported: a single field's text, several fields' texts, an option's id, the demo's parameters. */
function reported(a: Answer): unknown {
  if ('fields' in a) {
    const texts = Object.values(a.fields);
    return texts.length === 1 ? texts[0] : a.fields;
  }
  return 'choice' in a ? a.choice : a.params;
}

/** After Reveal: the prediction beside what the demo now shows, in words. */
function comparison(variant: Variant, given: Answer | null): string {
  const answer = variant.answer;
  if (answer.type === 'fields' && given && 'fields' in given) {
    return answer.fields.map((f) => `Your prediction: ${f.label} ${given.fields[f.name] ?? ''}. The demo: ${f.label} ${valueWords(f.expected, f.kind)}.`).join(' ');
  }
  if (answer.type === 'choice' && given && 'choice' in given) {
    const right = answer.choices.find((c) => c.correct);
    return given.choice === right?.id ? 'The demo shows what you chose (marked “right” above).' : `The demo shows the option marked “right” above, not the one you chose. ${right?.explanation ?? ''}`;
  }
  return '';
}

function parseRecord(record: AnswerRecord): Answer | null {
  try {
    return record.answer ? (JSON.parse(record.answer) as Answer) : null;
  } catch {
    return null;
  }
}

function statusText(record: AnswerRecord): string {
  const tries = record.attempts === 1 ? '1 try' : `${record.attempts} tries`;
  if (record.correct) return `Answered: right after ${tries}.`;
  if (record.revealed) return `Revealed after ${tries}.`;
  return record.attempts ? `${tries} so far, not yet right.` : '';
}

function solutionLines(def: QuestionDef, variant: Variant): HTMLElement[] {
  const lines = def.solution(variant).map((tex) => {
    const line = keyboardScrollable(h('div', { class: 'question-solution-line' }));
    renderTex(line, tex, true);
    return line;
  });
  return [h('p', { class: 'question-solution-title' }, 'Worked solution, with your numbers'), ...lines];
}

function cardElement(def: QuestionDef, number: number, base: string, parts: readonly (HTMLElement | null)[]): HTMLElement {
  const title = h('h4', { class: 'question-title', id: `${base}-title` }, `Question ${number}`, h('span', { class: 'question-kind' }, KIND_WORDS[def.kind]));
  return h('article', { class: 'question', 'data-question': def.id, 'data-kind': def.kind, id: base, 'aria-labelledby': `${base}-title` }, title, ...parts);
}

const hidesSomething = (v: Variant): boolean => v.hide.view || v.hide.panel || v.hide.sentence || v.hide.readouts.length > 0;

export function buildQuestion(def: QuestionDef, number: number, ctx: CardContext): QuestionCard {
  const variant = def.variant(ctx.seed);
  const id = def.id;
  const base = `question-${id}`;
  let record: AnswerRecord = answerOf(id, ctx.seed) ?? EMPTY;
  let active = false;
  /** What the last checked answer was told (a prediction's Reveal repeats it). */
  let lastFeedback = '';

  const prompt = h('div', { class: 'question-prompt', id: `${base}-prompt` });
  renderInlineText(prompt, variant.prompt);
  const setUp = h('button', { type: 'button', class: 'action question-setup' }, 'Set the demo for this question');
  const setNote = h('p', { class: 'question-set-note', hidden: true });
  const inputs = answerInputs(variant, base, () => runCheck());
  const check = h('button', { type: 'button', class: 'action action-primary question-check' }, 'Check');
  const reveal = def.kind === 'predict' ? h('button', { type: 'button', class: 'action question-reveal', disabled: true }, 'Reveal') : null;
  const feedback = h('div', { class: 'question-feedback', role: 'status', 'aria-live': 'polite', id: `${base}-feedback` });
  const status = h('p', { class: 'question-status' });
  const solution = h('div', { class: 'question-solution', hidden: true });
  const element = cardElement(def, number, base, [prompt, h('div', { class: 'question-setup-row' }, setUp, setNote), inputs.element, h('div', { class: 'question-actions' }, check, reveal), feedback, status, solution]);

  // ---- the demo: set to the variant, hiding what the reader must work out, until the question is done
  const done = (): boolean => record.correct || record.revealed;
  const say = (text: string): void => {
    setNote.hidden = false;
    setNote.textContent = text;
  };
  function activate(): void {
    const demo = ctx.demo();
    if (!demo) return say('The demo is still loading: press again in a moment.');
    ctx.claim(card);
    active = true;
    demo.set({ ...defaults(demo.schema), ...variant.params }, 'reader');
    const hide = !done() && hidesSomething(variant);
    demo.conceal(hide ? variant.hide : null);
    say(hide ? 'The demo above is set for this question, and hides its result until you answer.' : 'The demo above is set for this question.');
  }
  const lift = (): void => {
    if (active) ctx.demo()?.conceal(null);
  };
  setUp.addEventListener('click', activate);
  // Starting to answer sets the demo too (once), so that nothing the reader must work out is showing.
  inputs.element.addEventListener('focusin', () => {
    if (!active && !done()) activate();
  });

  function save(next: AnswerRecord): void {
    record = next;
    saveAnswer(id, ctx.seed, record);
  }
  function runCheck(): void {
    inputs.clear();
    const given = inputs.read(ctx.demo());
    const result: CheckResult | { unreadable: string; field?: string } = typeof given === 'string' ? { unreadable: given } : def.check(variant, given);
    if ('unreadable' in result) {
      inputs.complain(result.unreadable, result.field);
      feedback.textContent = `Not checked: ${result.unreadable}`;
      delete feedback.dataset.result;
      return;
    }
    const answer = given as Answer;
    save({ attempts: record.attempts + 1, correct: record.correct || result.correct, answer: JSON.stringify(answer), revealed: record.revealed });
    ctx.report({ question: id, correct: result.correct, attempts: record.attempts, answer: reported(answer), seed: ctx.seed });
    const next = result.correct ? (reveal && !record.revealed ? ' Press Reveal to see it in the demo.' : '') : record.attempts >= SOLUTION_AFTER ? ' The worked solution is below.' : '';
    lastFeedback = result.feedback;
    feedback.textContent = `${result.correct ? '✓ ' : '✗ '}${result.feedback}${next}`;
    feedback.dataset.result = result.correct ? 'right' : 'wrong';
    if (result.correct && !reveal) lift();
    show();
  }
  check.addEventListener('click', runCheck);

  // ---- Reveal: the result moves into place, and the prediction is compared with it
  reveal?.addEventListener('click', () => {
    const demo = ctx.demo();
    if (!demo) return;
    if (!active) activate();
    save({ ...record, revealed: true });
    demo.conceal(null);
    const sweep = revealAngle(demo, variant);
    if (sweep && !prefersReducedMotion()) turnIntoPlace(demo, sweep.name, sweep.to);
    const verdict = record.correct ? '✓ Your prediction was right.' : `✗ Your prediction was not right. ${lastFeedback}`;
    feedback.textContent = `${comparison(variant, parseRecord(record))} ${verdict}`.trim();
    feedback.dataset.result = record.correct ? 'right' : 'wrong';
    show();
  });

  /** The card's state on screen: tries, Reveal, the solution, the right option. */
  function show(): void {
    status.textContent = statusText(record);
    if (reveal) reveal.disabled = record.attempts === 0 || record.revealed;
    const showSolution = done() || record.attempts >= SOLUTION_AFTER;
    if (showSolution && solution.hidden) solution.replaceChildren(...solutionLines(def, variant));
    solution.hidden = !showSolution;
    if (done()) inputs.markRight();
  }
  inputs.restore(parseRecord(record) ?? { fields: {} });
  show();

  const card: QuestionCard = {
    id,
    element,
    state: () => ({ seed: ctx.seed, attempts: record.attempts, correct: record.correct, answered: record.attempts > 0 }),
    activate,
    release() {
      if (!active) return;
      active = false;
      say('The demo is set for another question now; press the button to set it for this one again.');
    },
    reset() {
      lift();
      record = EMPTY;
      active = false;
      inputs.empty();
      inputs.clear();
      feedback.textContent = '';
      delete feedback.dataset.result;
      setNote.hidden = true;
      show();
    },
  };
  return card;
}

/** Turns the demo's angle from 0 to its value, so that the result moves into place; the reader's own change stops it. */
function turnIntoPlace(demo: MountedDemo, name: string, to: number): void {
  const start = performance.now();
  let stopped = false;
  const unsubscribe = demo.subscribe((source) => {
    if (source === 'reader') stopped = true;
  });
  const step = (now: number): void => {
    if (stopped) return void unsubscribe();
    const t = Math.min(1, (now - start) / REVEAL_MS);
    const eased = t < 0.5 ? 2 * t * t : 1 - (-2 * t + 2) ** 2 / 2;
    demo.set({ [name]: Number((to * eased).toFixed(3)) }, 'animation');
    if (t < 1) requestAnimationFrame(step);
    else unsubscribe();
  };
  requestAnimationFrame(step);
}
