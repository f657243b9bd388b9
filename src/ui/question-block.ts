// The questions under one demo: their cards, one of them at a time setting the demo, the note on the seed (the
// same numbers for a class, or the reader's own) and on storage (blocked: nothing is kept), and a reset of the
// reader's answers when progress is reset anywhere on the page.
import type { QuestionDef } from '../questions/types.ts';
import { h } from '../dom/dom.ts';
import type { MountedDemo } from './demo-api.ts';
import { kept, onAnswers, allAnswers } from './progress.ts';
import { buildQuestion, type AnswerReport, type QuestionCard } from './question.ts';
import './questions.css';

export interface QuestionBlockOptions {
  readonly seed: number;
  /** The seed came from the address (the same numbers for everyone with the link). */
  readonly shared: boolean;
  /** A problem with the address's seed=, said once above the questions. */
  readonly problem?: string | undefined;
  readonly demo: () => MountedDemo | null;
  /** Set the demo for the first question at once (a question alone in a frame). */
  readonly start?: boolean;
  readonly report: (report: AnswerReport) => void;
}

export interface QuestionBlock {
  readonly cards: readonly QuestionCard[];
  dispose(): void;
}

/** Fills `container` (the block's element, which may hold a heading already) with the cards of `defs`. */
export function mountQuestionBlock(container: HTMLElement, defs: readonly QuestionDef[], options: QuestionBlockOptions): QuestionBlock {
  let holder: QuestionCard | null = null;
  const cards: QuestionCard[] = [];
  const context = {
    seed: options.seed,
    demo: options.demo,
    report: options.report,
    claim(card: QuestionCard) {
      if (holder && holder !== card) holder.release();
      holder = card;
    },
  };
  defs.forEach((def, i) => cards.push(buildQuestion(def, i + 1, context)));
  const notes = [
    options.problem ? h('p', { class: 'notice notice-warn' }, options.problem) : null,
    kept ? null : h('p', { class: 'notice notice-info question-not-kept' }, 'This browser does not let the page store anything here, so your answers will not be kept when the page closes. The questions work as usual.'),
    h(
      'p',
      { class: 'questions-seed' },
      options.shared
        ? `These numbers come from the link (seed ${options.seed}): everyone who opens it gets the same ones.`
        : `These are your own numbers (seed ${options.seed}); a link with seed=${options.seed} gives the same ones to someone else.`,
    ),
  ];
  container.querySelector('.questions-loading')?.remove();
  container.append(...notes.filter((n) => n !== null), ...cards.map((c) => c.element));
  container.removeAttribute('aria-busy');
  if (options.start) cards[0]?.activate();

  // A reset elsewhere (the contents' progress box, another tab) empties the cards whose record is gone.
  const stop = onAnswers(() => {
    const records = allAnswers();
    for (const c of cards) if (!records[c.id]?.[String(options.seed)] && c.state().answered) c.reset();
  });
  return { cards, dispose: stop };
}
