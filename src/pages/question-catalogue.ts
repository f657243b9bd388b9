// The instructors' page's list of questions (issue 18), generated from the questions' own definitions as the demo
// catalogue is from the demos': for each part of the article its questions, each with its id, its kind, the demo it
// sits beside, what it asks, how it is answered, the mistakes it recognises, the prompt of seed 1 (typeset as the
// questions typeset it) and an example iframe; and one iframe for the part's whole set. instructors.ts imports this
// module lazily, so that the questions' code is a chunk of its own, which no other page loads.
import type { AnyDemo } from '../demos/contract.ts';
import { h } from '../dom/dom.ts';
import { ACCEPTED } from '../questions/answer.ts';
import { asksOf } from '../questions/asks.ts';
import { QUESTIONS_BY_SECTION } from '../questions/index.ts';
import { KIND_WORDS, MISTAKES, SECTIONS, type AnswerSpec, type Match, type QuestionDef, type SectionId } from '../questions/types.ts';
import { renderInlineText } from '../tex/index.ts';
import { frameSnippet, type EmbedSize } from '../ui/embed-dialog.ts';
import { articlePage, embedCodeAddress, embedPage } from '../ui/links.ts';
import './question-catalogue.css';

/** A part of the article as it numbers and names itself (its h2); tests/unit/questions/catalogue.test.ts holds these to src/article. */
export interface ArticlePart {
  /** The id of the part's section in the article. */
  readonly anchor: string;
  readonly number: string;
  readonly title: string;
}

/** The parts of the article each section's questions come from (s2 is the history and the algebra together). */
export const SECTION_PARTS: Readonly<Record<SectionId, readonly ArticlePart[]>> = {
  s1: [{ anchor: 's1', number: '§1', title: 'Rotation in computer graphics' }],
  s2: [
    { anchor: 's2', number: '§2', title: 'Hamilton’s problem: multiplying triplets' },
    { anchor: 's2-1', number: '§2.1', title: 'The quaternion algebra' },
    { anchor: 's2-2', number: '§2.2', title: 'Conjugate, norm and inverse' },
  ],
  s3: [{ anchor: 's3', number: '§3', title: 'Why one quaternion is not enough: Q v Q*' }],
  s4: [{ anchor: 's4', number: '§4', title: 'Turning a vector: the operator Q v Q*' }],
  s5: [{ anchor: 's5', number: '§5', title: 'The general formula and the matrix form' }],
  s6: [{ anchor: 's6', number: '§6', title: "The paper's two experiments, rerun" }],
  s7: [{ anchor: 'beyond', number: 'Beyond the paper', title: 'Gimbal lock, interpolation, order, and the 3-sphere' }],
};

/** The seed every example on this page uses: the one a class would share in its links. */
const EXAMPLE_SEED = '1';
const EXAMPLE_SIZE: EmbedSize = 'medium';

/** The address of the embed page with these search parameters, beside the page the reader is on (links.ts says which). */
export function embedAddress(search: Readonly<Record<string, string>>, base: string): string {
  const url = new URL(embedPage(base));
  url.search = new URLSearchParams(search).toString();
  return embedCodeAddress(url.href);
}

function matchWords(match: Match): string {
  switch (match.by) {
    case 'exact':
      return 'exactly (1/2, √2/2), or as a decimal of at least two digits, to the digits it has';
    case 'rotation':
      return 'exactly or to the digits typed, and −q counts as q (the same rotation)';
    case 'tolerance':
      return `each component within ${match.tolerance}`;
  }
}

/** How the reader answers, from the variant's answer: what is typed and how it is compared, or what is chosen or set. */
function answerWords(answer: AnswerSpec): string {
  switch (answer.type) {
    case 'fields':
      return answer.fields.map((f) => `Typed into “${f.label}”: ${ACCEPTED[f.kind]}; checked ${matchWords(f.match)}.`).join(' ');
    case 'choice':
      return `One of ${answer.choices.length} options; each wrong one is a known misconception, with its own explanation.`;
    case 'demo':
      return `With the demo's own controls: the check reads the demo's outputs, to within ${answer.task.tolerance}.`;
  }
}

/** A term and its description, for a question's list of facts. */
function fact(term: string, ...description: (Node | string | null)[]): Node[] {
  return [h('dt', {}, term), h('dd', {}, ...description)];
}

function demoLink(id: string, demos: ReadonlyMap<string, AnyDemo>): Node {
  const demo = demos.get(id);
  return h('span', {}, h('a', { href: `#catalogue-${id}` }, demo?.title ?? id), ' ', h('code', { class: 'demo-id' }, id));
}

/** A snippet in a code block, labelled for the reader who tabs to it. */
function snippetBlock(snippet: string, label: string): HTMLElement {
  return h('pre', { class: 'code-block', tabindex: 0, 'aria-label': label }, h('code', {}, snippet));
}

function questionEntry(q: QuestionDef, demos: ReadonlyMap<string, AnyDemo>, base: string): HTMLElement {
  const variant = q.variant(Number(EXAMPLE_SEED));
  const src = embedAddress({ question: q.id, seed: EXAMPLE_SEED }, base);
  const titleId = `question-${q.id}-title`;
  const prompt = h('span', { class: 'question-prompt' });
  renderInlineText(prompt, variant.prompt);
  return h(
    'article',
    { class: 'question-entry', id: `question-${q.id}`, 'aria-labelledby': titleId },
    h('h4', { id: titleId }, h('code', {}, q.id), ' ', h('span', { class: 'question-kind' }, KIND_WORDS[q.kind])),
    h('p', {}, asksOf(q.id)),
    h(
      'dl',
      { class: 'question-facts' },
      ...fact('Beside the demo', demoLink(q.demo, demos)),
      ...fact('How it is answered', answerWords(variant.answer)),
      ...fact('Mistakes it recognises', h('ul', {}, ...q.mistakes.map((m) => h('li', {}, MISTAKES[m])))),
      ...fact(`Example (seed=${EXAMPLE_SEED})`, prompt),
    ),
    h('p', { class: 'catalogue-links' }, h('a', { href: src }, 'Open alone (embed page)')),
    h('p', { class: 'control-label' }, 'Example iframe'),
    snippetBlock(frameSnippet(src, `Question ${q.id} (interactive question)`, EXAMPLE_SIZE), `Example iframe for ${q.id}`),
  );
}

/** A section's name as the article's headings give it: each part's number and title. */
function sectionName(section: SectionId): (Node | string)[] {
  return SECTION_PARTS[section].flatMap((p, i) => [...(i > 0 ? ['; '] : []), h('span', { class: 'secnum' }, p.number), ` ${p.title}`]);
}

function sectionGroup(section: SectionId, demos: ReadonlyMap<string, AnyDemo>, base: string): HTMLElement {
  const parts = SECTION_PARTS[section];
  const questions = QUESTIONS_BY_SECTION[section];
  const src = embedAddress({ questions: section, seed: EXAMPLE_SEED }, base);
  const links = parts.flatMap((p, i) => [...(i > 0 ? [' · '] : []), h('a', { href: `${articlePage(base)}#${p.anchor}` }, p.number)]);
  return h(
    'section',
    { class: 'question-part', id: `questions-${section}`, 'aria-labelledby': `questions-${section}-title` },
    h('h3', { id: `questions-${section}-title` }, ...sectionName(section)),
    h('p', {}, `${questions.length} question${questions.length === 1 ? '' : 's'} (section `, h('code', {}, section), '). In the article: ', ...links, '.'),
    h('p', { class: 'control-label' }, `The whole set of ${section} in one frame`),
    snippetBlock(frameSnippet(src, `The questions of ${parts[0]!.number} (interactive questions)`, EXAMPLE_SIZE), `Example iframe for the questions of ${section}`),
    ...questions.map((q) => questionEntry(q, demos, base)),
  );
}

/** The list: an index of the parts, then each part's questions. `demos` names the demo each question sits beside. */
export function questionCatalogue(demos: readonly AnyDemo[], base: string): Node[] {
  const byId = new Map(demos.map((d) => [d.id, d] as const));
  const index = h(
    'nav',
    { 'aria-label': 'Questions by part of the article' },
    h('ul', { class: 'catalogue-index' }, ...SECTIONS.map((s) => h('li', {}, h('a', { href: `#questions-${s}` }, ...sectionName(s)), ` (${QUESTIONS_BY_SECTION[s].length})`))),
  );
  return [index, ...SECTIONS.map((s) => sectionGroup(s, byId, base))];
}
