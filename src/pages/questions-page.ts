// The article's questions: each block (written after its demo at build time, scripts/prerender.ts) is filled with its
// part's questions when it nears the viewport, with the reader's seed, driving the demo above it once that has
// mounted. The code of a part's questions loads with that part (src/questions/load.ts).
import { loadSection } from '../questions/load.ts';
import { SECTIONS, type SectionId } from '../questions/types.ts';
import { readerSeed } from '../ui/progress.ts';
import { mountQuestionBlock } from '../ui/question-block.ts';
import { currentDemo } from './mount.ts';

const seed = readerSeed(new URLSearchParams(location.search));
let problemSaid = false;

const isSection = (s: string | undefined): s is SectionId => (SECTIONS as readonly (string | undefined)[]).includes(s);

export async function fillQuestionBlock(block: HTMLElement): Promise<void> {
  const section = block.dataset.section;
  const demo = block.dataset.questionsFor ?? '';
  const ids = (block.dataset.questions ?? '').split(' ').filter(Boolean);
  if (!isSection(section)) throw new RangeError(`questions: no part ${String(section)}`);
  const all = await loadSection[section]();
  const defs = ids.flatMap((id) => all.filter((q) => q.id === id));
  const problem = problemSaid ? undefined : seed.problem;
  problemSaid = true;
  mountQuestionBlock(block, defs, { ...seed, problem, demo: () => currentDemo(demo), report: () => undefined });
}
