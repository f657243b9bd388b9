// The reader's progress through the questions, in the table of contents: how many of each part's questions are
// answered right (beside the part's entry) and in all, and a button that forgets every answer (pressed twice, so
// that one slip does not lose them). It reads the blocks the build wrote (their ids and part) and the answers kept
// in this browser (src/ui/progress.ts); it loads no question code.
import { h } from '../dom/dom.ts';
import { allAnswers, kept, onAnswers, readerSeed, resetAnswers } from '../ui/progress.ts';

interface Part {
  readonly ids: readonly string[];
  /** The count beside the part's entry; its words for a screen reader follow it, hidden. */
  readonly score: HTMLElement;
}

const CONFIRM_MS = 5000;

/** The questions of each top-level section of the article, with the score beside its entry in the contents. */
function partsOf(nav: HTMLElement): Part[] {
  const bySection = new Map<HTMLElement, string[]>();
  for (const block of document.querySelectorAll<HTMLElement>('section.questions[data-questions]')) {
    const section = block.closest<HTMLElement>('main > section');
    if (section) bySection.set(section, [...(bySection.get(section) ?? []), ...(block.dataset.questions ?? '').split(' ').filter(Boolean)]);
  }
  return [...bySection].flatMap(([section, ids]) => {
    const link = nav.querySelector<HTMLAnchorElement>(`.toc-list > li > a[href="#${CSS.escape(section.id)}"]`);
    if (!link) return [];
    const score = h('span', { class: 'toc-score-count' });
    link.after(h('span', { class: 'toc-score' }, score, h('span', { class: 'visually-hidden' }, ' questions right')));
    return [{ ids, score }];
  });
}

export function progressSummary(): void {
  const nav = document.querySelector<HTMLElement>('nav.toc .toc-box');
  if (!nav) return;
  const parts = partsOf(nav);
  const total = parts.reduce((n, p) => n + p.ids.length, 0);
  if (total === 0) return;
  const seed = String(readerSeed(new URLSearchParams(location.search)).seed);
  const line = h('p', { class: 'toc-progress-line' });
  const reset = h('button', { type: 'button', class: 'action toc-progress-reset' }, 'Forget my answers');
  const said = h('p', { class: 'toc-progress-said', role: 'status' });
  nav.append(h('div', { class: 'toc-progress' }, h('p', { class: 'toc-progress-title' }, 'Your answers'), line, reset, said));

  const rightOf = (ids: readonly string[]): number => ids.filter((id) => allAnswers()[id]?.[seed]?.correct).length;
  // The single file is also the SCORM package's launch file (scripts/build-scorm.mjs): there this count goes to the
  // LMS too, where one provides the SCORM API (scorm.ts). The folder build has no LMS to tell, and no such code.
  const lms = import.meta.env.MODE === 'single' ? import('./scorm.ts').then(({ connectLms }) => connectLms()) : null;
  function show(): void {
    const right = parts.reduce((n, p) => n + rightOf(p.ids), 0);
    for (const p of parts) p.score.textContent = `${rightOf(p.ids)}/${p.ids.length}`;
    line.textContent = `${right} of ${total} questions answered right${kept ? ', kept in this browser only.' : '. This browser does not let the page keep them.'}`;
    void lms?.then((report) => report?.(right, total));
  }
  let armed = 0;
  reset.addEventListener('click', () => {
    if (!armed) {
      reset.textContent = 'Press again to forget them all';
      armed = window.setTimeout(() => {
        armed = 0;
        reset.textContent = 'Forget my answers';
      }, CONFIRM_MS);
      return;
    }
    clearTimeout(armed);
    armed = 0;
    reset.textContent = 'Forget my answers';
    resetAnswers();
    said.textContent = 'Your answers are forgotten; the questions start again.';
  });
  onAnswers(show);
  show();
}
