// The embed page with questions: embed.html?question=<id> shows one question under its demo, ?questions=<part> a
// part's set (each demo once, its questions under it); both take seed=. The frame reports every checked answer to
// the course page (the `answer` message of src/pages/embed-api.ts), and its ready and state messages name the
// questions. An unknown id or part lists what there is.
import { h } from '../dom/dom.ts';
import { asksOf } from '../questions/asks.ts';
import { QUESTIONS, QUESTIONS_BY_SECTION, findQuestion } from '../questions/index.ts';
import { SECTIONS, type QuestionDef, type SectionId } from '../questions/types.ts';
import { readerSeed } from '../ui/progress.ts';
import { mountQuestionBlock, type QuestionBlock } from '../ui/question-block.ts';
import type { AnswerReport } from '../ui/question.ts';
import type { MountedDemo } from '../ui/demo-api.ts';
import { createNotices, noticeTexts } from '../ui/notices.ts';
import { unknownParams, type EmbedBridge, type QuestionsApi } from './embed-api.ts';
import { mountById } from './mount.ts';

const isSection = (s: string): s is SectionId => (SECTIONS as readonly string[]).includes(s);

/** The questions the address asks for, or a message listing what there is. */
function chosen(search: URLSearchParams): { defs: readonly QuestionDef[]; title: string } | { problem: string } {
  const one = search.get('question');
  if (one !== null) {
    const def = findQuestion(one);
    return def ? { defs: [def], title: `Question ${def.id}` } : { problem: `There is no question called “${one.slice(0, 40)}”.` };
  }
  const part = search.get('questions') ?? '';
  return isSection(part) ? { defs: QUESTIONS_BY_SECTION[part], title: `The questions of ${part}` } : { problem: `There is no part called “${part.slice(0, 20)}”: the parts are ${SECTIONS.join(', ')}.` };
}

/** Each demo once, in the order its first question comes, with its questions. */
function byDemo(defs: readonly QuestionDef[]): Map<string, QuestionDef[]> {
  const groups = new Map<string, QuestionDef[]>();
  for (const d of defs) groups.set(d.demo, [...(groups.get(d.demo) ?? []), d]);
  return groups;
}

function listQuestions(main: HTMLElement, message: string): void {
  const list = h('ul', { class: 'demo-list' });
  for (const q of QUESTIONS) list.append(h('li', {}, h('a', { href: `?question=${encodeURIComponent(q.id)}` }, q.id), ` (${q.section}, ${q.demo}): ${asksOf(q.id)}`));
  main.replaceChildren(h('h1', {}, 'Quaternion explainer questions'), h('p', { class: 'notice notice-warn' }, message), list);
  document.title = 'Questions — Quaternions as rotations';
}

/** What the embed page gives: its API bridge (listening since the page started), its problems, its own parameters. */
export interface EmbedPage {
  readonly api: EmbedBridge;
  /** Said at the top of the frame (parentOrigin's, the look's). */
  readonly problems: readonly string[];
  readonly pageParams: readonly string[];
}

/** The notices of the page at its top: the page's problems and the address's parameters it does not read. */
function topNotices(main: HTMLElement, search: URLSearchParams, page: EmbedPage): string[] {
  const notices = createNotices();
  const known = ['question', 'questions', 'seed', ...page.pageParams];
  for (const text of [...unknownParams(search, known, 'a page of questions'), ...page.problems]) notices.show(text, 'warn');
  main.prepend(notices.element);
  return noticeTexts(notices.element);
}

export async function embedQuestions(main: HTMLElement, search: URLSearchParams, page: EmbedPage): Promise<void> {
  const wanted = chosen(search);
  if ('problem' in wanted) {
    page.api.refuse(`This page shows no question, only the list of them: ${wanted.problem}`);
    return listQuestions(main, wanted.problem);
  }
  const seed = readerSeed(search);
  const answers = new Set<(report: AnswerReport) => void>();
  const blocks: QuestionBlock[] = [];
  const demos: MountedDemo[] = [];
  main.replaceChildren();
  let first = true;
  for (const [demoId, defs] of byDemo(wanted.defs)) {
    const figure = h('figure', { class: 'demo', id: `demo-${demoId}`, 'data-demo': demoId });
    const headingId = `questions-${demoId}-title`;
    const heading = h('h3', { class: 'questions-heading', id: headingId }, defs.length === 1 ? 'Question on this demo' : 'Questions on this demo');
    const block = h('section', { class: 'questions', 'aria-labelledby': headingId }, heading);
    main.append(figure, block);
    const demo = await mountById(figure, demoId, { mode: 'embed', search: new URLSearchParams() });
    demos.push(demo);
    blocks.push(
      mountQuestionBlock(block, defs, {
        ...seed,
        problem: first ? seed.problem : undefined,
        demo: () => demo,
        start: true,
        report: (r) => answers.forEach((l) => l(r)),
      }),
    );
    first = false;
  }
  document.title = `${wanted.title} — Quaternions as rotations`;
  // A course page with several frames has several of these pages' main landmarks: each is named by what it holds.
  main.setAttribute('aria-label', wanted.title);
  const notices = topNotices(main, search, page);
  const cards = blocks.flatMap((b) => b.cards);
  const questions: QuestionsApi = {
    ids: cards.map((c) => c.id),
    states: () => Object.fromEntries(cards.map((c) => [c.id, c.state()])),
    onAnswer(listener) {
      answers.add(listener);
      return () => answers.delete(listener);
    },
  };
  // The host page drives the first demo (a part's set may have several: the others are the reader's).
  if (demos[0]) page.api.attach({ demo: demos[0], questions, notices });
}
