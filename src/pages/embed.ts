// The embed page: one demo alone, filling its frame (embed.html?demo=<id>&<param>=<value>…), or questions under
// their demos (embed.html?question=<id> or ?questions=<part>, src/pages/embed-questions.ts).
// An unknown or missing id lists the demos there are, as links.
import { h } from '../dom/dom.ts';
import { buildDisplayControls, startDisplay } from '../ui/display.ts';
import { attachEmbedApi, readParentOrigin } from './embed-api.ts';
import { DEMO_IDS, isDemoId, loadAllDemos, mountById } from './mount.ts';

const search = new URLSearchParams(location.search);
const displayProblem = startDisplay(search);
const id = search.get('demo') ?? '';
/** The page's root: embed.html has one; the single-file build turns its article page into one. */
function embedRoot(): HTMLElement {
  const existing = document.getElementById('embed-root');
  if (existing) return existing;
  const root = h('main', { id: 'embed-root', class: 'embed-root' });
  document.documentElement.classList.add('embed');
  document.body.className = 'embed-body';
  document.body.replaceChildren(root);
  return root;
}
const main = embedRoot();
// "?" opens the list of keys: its code loads then, and decides (src/ui/keys-dialog.ts leaves a "?" typed into a field alone).
document.addEventListener('keydown', (e) => {
  if (e.key === '?') void import('../ui/keys-dialog.ts').then(({ keysHelp }) => keysHelp(e));
});

async function listDemos(message: string): Promise<void> {
  const demos = await loadAllDemos();
  const list = h('ul', { class: 'demo-list' });
  for (const d of demos) {
    list.append(h('li', {}, h('a', { href: `?demo=${encodeURIComponent(d.id)}` }, d.title), ` (${d.id}): ${d.summary}`));
  }
  main.replaceChildren(h('h1', {}, 'Quaternion explainer demos'), h('p', { class: 'notice notice-warn' }, message), list);
  document.title = 'Demos — Quaternions as rotations';
}

/** The page's look, under what it shows. */
const addDisplay = (): void => void main.append(buildDisplayControls(displayProblem));

if (search.has('question') || search.has('questions')) {
  void import('./embed-questions.ts').then(({ embedQuestions }) => embedQuestions(main, search)).then(addDisplay);
} else if (isDemoId(id)) {
  const figure = h('figure', { class: 'demo', id: `demo-${id}`, 'data-demo': id });
  main.replaceChildren(figure);
  const parent = readParentOrigin(search);
  void mountById(figure, id, { mode: 'embed', search }).then((demo) => {
    document.title = `${demo.title} — Quaternions as rotations`;
    main.setAttribute('aria-label', demo.title);
    if (parent.problem) figure.append(h('p', { class: 'notice notice-warn' }, parent.problem));
    attachEmbedApi(demo, parent.origin);
    addDisplay();
  });
} else {
  void listDemos(
    id === ''
      ? `Choose a demo: embed.html?demo=<id>. There are ${DEMO_IDS.length}.`
      : `There is no demo called “${id.slice(0, 40)}”. These are the demos there are:`,
  );
}
