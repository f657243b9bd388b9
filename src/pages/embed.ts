// The embed page: one demo alone, filling its frame (embed.html?demo=<id>&<param>=<value>…), or questions under
// their demos (embed.html?question=<id> or ?questions=<part>, src/pages/embed-questions.ts).
// An unknown or missing id lists the demos there are, as links. The host-page API listens from the first moment
// (src/pages/embed-api.ts): a request that comes before the demo has mounted waits for it.
import { h } from '../dom/dom.ts';
import { buildDisplayControls, startDisplay } from '../ui/display.ts';
import { noticesIn, noticeTexts } from '../ui/notices.ts';
import { embedderOrigin, logParentOrigin, openEmbedApi, readParentOrigin, unknownParams } from './embed-api.ts';
import { DEMO_IDS, isDemoId, loadAllDemos, mountById } from './mount.ts';
import { loadDemo } from '../demos/registry.ts';
import { readControls, restrictControls, type ControlsReading } from '../ui/embed-controls.ts';
import type { MountedDemo } from '../ui/demo-api.ts';

/** What every embed page reads from its address, beside a demo's parameters or the questions'. */
const PAGE_PARAMS = ['parentOrigin', 'theme', 'projector', 'controls'] as const;

const search = new URLSearchParams(location.search);
const displayProblem = startDisplay(search);
const id = search.get('demo') ?? '';
const framed = window.parent !== window;
const parent = readParentOrigin(search, framed ? embedderOrigin(location.ancestorOrigins ? [...location.ancestorOrigins] : undefined, document.referrer) : null);
logParentOrigin(parent);
const api = openEmbedApi(parent);
/** Said at the top of the frame, whatever it shows: the address's look and parentOrigin, where an instructor looks. */
const pageProblems = [...(displayProblem ? [displayProblem] : []), ...parent.problems];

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

async function listDemos(message: string, why: string): Promise<void> {
  api.refuse(`This page shows no demo, only the list of them: ${why}`);
  const demos = await loadAllDemos();
  const list = h('ul', { class: 'demo-list' });
  for (const d of demos) {
    list.append(h('li', {}, h('a', { href: `?demo=${encodeURIComponent(d.id)}` }, d.title), ` (${d.id}): ${d.summary}`));
  }
  main.replaceChildren(h('h1', {}, 'Quaternion explainer demos'), h('p', { class: 'notice notice-warn' }, message), list);
  document.title = 'Demos — Quaternions as rotations';
}

/** The page's look, under what it shows (a problem with it is said at the top). */
const addDisplay = (): HTMLElement => main.appendChild(buildDisplayControls());

/**
 * Moves the demo's notices (the address's ignored values among them) from under its readouts to the top of the
 * frame, under the demo's title, adds the page's own, and gives them all.
 */
function noticesAtTop(figure: HTMLElement, own: readonly string[]): string[] {
  const list = figure.querySelector<HTMLElement>('.demo-notices');
  const body = figure.querySelector(':scope > .demo-body');
  if (!list || !body) return [...own];
  body.before(list);
  const show = noticesIn(list);
  for (const text of own) show(text, 'warn');
  return noticeTexts(list);
}

/**
 * Mounts the demo with what controls= lets the reader change (read against the demo's schema, so before it mounts);
 * restrict() then hides the rest and lays the demo out compactly, the page's look with it.
 */
async function mountRestricted(figure: HTMLElement, demoId: string): Promise<{ demo: MountedDemo; controls: ControlsReading; restrict: (display: HTMLElement) => void }> {
  const definition = await loadDemo(demoId);
  const controls = readControls(search.get('controls'), definition.params, demoId);
  const demo = await mountById(figure, demoId, { mode: 'embed', search, ...(controls.allowed ? { controls: controls.allowed } : {}) });
  const { allowed } = controls;
  return { demo, controls, restrict: (display) => allowed && restrictControls(figure, definition, allowed, display) };
}

if (search.has('question') || search.has('questions')) {
  void import('./embed-questions.ts')
    .then(({ embedQuestions }) => embedQuestions(main, search, { api, problems: pageProblems, pageParams: PAGE_PARAMS }))
    .then(addDisplay)
    .then(() => api.reportHeight());
} else if (isDemoId(id)) {
  const figure = h('figure', { class: 'demo', id: `demo-${id}`, 'data-demo': id });
  main.replaceChildren(figure);
  void mountRestricted(figure, id).then(
    ({ demo, controls, restrict }) => {
      document.title = `${demo.title} — Quaternions as rotations`;
      main.setAttribute('aria-label', demo.title);
      const known = ['demo', ...PAGE_PARAMS, ...demo.schema.map((s) => s.name)];
      const notices = noticesAtTop(figure, [...controls.notices, ...unknownParams(search, known, demo.id), ...pageProblems]);
      api.attach({ demo, notices });
      restrict(addDisplay());
      // From now on the frame tells the course page its content's height (resize), for an auto-height script.
      api.reportHeight();
    },
    (err: unknown) => {
      api.refuse(`The demo could not be loaded (${err instanceof Error ? err.message : String(err)}).`);
      throw err;
    },
  );
} else {
  void listDemos(
    id === ''
      ? `Choose a demo: embed.html?demo=<id>. There are ${DEMO_IDS.length}.`
      : `There is no demo called “${id.slice(0, 40)}”. These are the demos there are:`,
    id === '' ? 'its address names none (embed.html?demo=<id>).' : `there is no demo called “${id.slice(0, 40)}”.`,
  );
}
