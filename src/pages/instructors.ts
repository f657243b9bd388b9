// The instructors' page: the catalogue of demos, generated from their own definitions (title,
// summary, parameters with kinds, ranges, defaults and units, presets), each with an example link
// and an example iframe, and the list of questions (question-catalogue.ts), generated from theirs.
// Nothing here is written twice: it reads the same schemas and definitions the demos and questions use.
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { loadAllDemos } from '../demos/registry.ts';
import { defaults, formatNumber, serialize, type ParamSpec } from '../params/schema.ts';
import { h } from '../dom/dom.ts';
import { embedSnippet } from '../ui/embed-dialog.ts';
import { embedCodeAddress, linkFor } from '../ui/links.ts';

function rangeText(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'angle':
      return `${formatNumber(spec.min)}° to ${formatNumber(spec.max)}°, step ${formatNumber(spec.step)}°`;
    case 'number':
      return `${formatNumber(spec.min)} to ${formatNumber(spec.max)}${spec.unit ? ` ${spec.unit}` : ''}, step ${formatNumber(spec.step)}`;
    case 'vector':
      return `3 numbers, each ${formatNumber(spec.min)} to ${formatNumber(spec.max)}`;
    case 'quaternion':
      return `4 numbers q0,q1,q2,q3 (scalar first), each ${formatNumber(spec.min)} to ${formatNumber(spec.max)}`;
    case 'axis':
      return `3 numbers, not all zero (normalised before use)${spec.presets?.length ? `; presets ${spec.presets.map((p) => serialize(spec, p.value)).join(' · ')}` : ''}`;
    case 'choice':
      return spec.options.map((o) => `${o.value} (${o.label})`).join(' · ');
    case 'toggle':
      return 'true or false';
  }
}

const KIND_NAMES: Record<ParamSpec['kind'], string> = {
  angle: 'angle (degrees)',
  number: 'number',
  vector: 'vector',
  quaternion: 'quaternion',
  axis: 'axis',
  choice: 'choice',
  toggle: 'toggle',
};

function paramTable(demo: AnyDemo): HTMLElement {
  const rows = demo.params.map((spec) =>
    h(
      'tr',
      {},
      h('th', { scope: 'row' }, h('code', {}, spec.name)),
      h('td', {}, spec.label, spec.help ? h('span', { class: 'param-help' }, ` — ${spec.help}`) : null),
      h('td', {}, KIND_NAMES[spec.kind]),
      h('td', {}, rangeText(spec)),
      h('td', {}, h('code', {}, serialize(spec, spec.default))),
    ),
  );
  return h(
    'div',
    { class: 'table-scroll', role: 'region', 'aria-label': `Parameters of ${demo.id}`, tabindex: 0 },
    h(
      'table',
      { class: 'param-table' },
      h('caption', { class: 'visually-hidden' }, `Parameters of ${demo.title}`),
      h('thead', {}, h('tr', {}, ...['Name', 'What it is', 'Kind', 'Values', 'Default'].map((t) => h('th', { scope: 'col' }, t)))),
      h('tbody', {}, ...rows),
    ),
  );
}

function card(demo: AnyDemo): HTMLElement {
  const example = demo.presets?.[0];
  const params = { ...defaults(demo.params), ...(example?.params ?? {}) } as AnyParams;
  // In the single file from disk, the same file by its own name (links.ts: embedCodeAddress), as a pasted code has it.
  const embedUrl = embedCodeAddress(linkFor(demo, params, 'embed', location.href));
  const articleUrl = linkFor(demo, params, 'article', location.href);
  const snippet = embedSnippet(demo, params, 'medium', location.href);
  return h(
    'article',
    { class: 'catalogue-card', id: `catalogue-${demo.id}`, 'aria-labelledby': `catalogue-${demo.id}-title` },
    h('h3', { id: `catalogue-${demo.id}-title` }, demo.title, ' ', h('code', { class: 'demo-id' }, demo.id)),
    h('p', {}, demo.summary, ' ', h('span', { class: 'paper-ref' }, `(Paper: ${demo.paperRef}.)`)),
    paramTable(demo),
    example ? h('p', {}, `Example state: “${example.label}”.`) : null,
    h(
      'p',
      { class: 'catalogue-links' },
      h('a', { href: embedUrl }, 'Open alone (embed page)'),
      ' · ',
      h('a', { href: articleUrl }, 'Open in the article'),
    ),
    h('p', { class: 'control-label' }, 'Example iframe'),
    h('pre', { class: 'code-block', tabindex: 0, 'aria-label': `Example iframe for ${demo.id}` }, h('code', {}, snippet)),
  );
}

/** Fills `root` with what `build` gives, or says why it could not; either way the region is no longer busy. */
function fill(root: HTMLElement | null, what: string, build: () => Promise<Node[]>): void {
  if (!root) return;
  build()
    .then((nodes) => root.replaceChildren(...nodes))
    .catch((err: unknown) => root.replaceChildren(h('p', { class: 'notice notice-warn' }, `${what} could not be built: ${String(err)}`)))
    .finally(() => root.removeAttribute('aria-busy'));
}

const demosLoaded = loadAllDemos();
fill(document.getElementById('demo-catalogue'), 'The catalogue', async () => {
  const demos = await demosLoaded;
  return [
    h('nav', { 'aria-label': 'Demos on this page' }, h('ul', { class: 'catalogue-index' }, ...demos.map((d) => h('li', {}, h('a', { href: `#catalogue-${d.id}` }, d.title))))),
    ...demos.map(card),
  ];
});
// The questions' code loads with its list only (a chunk of its own), beside the demos' models it names.
fill(document.getElementById('question-catalogue'), 'The list of questions', async () => {
  const [demos, { questionCatalogue }] = await Promise.all([demosLoaded, import('./question-catalogue.ts')]);
  return questionCatalogue(demos, location.href);
});
