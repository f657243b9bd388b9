// Build-time prerendering for the HTML pages, as a Vite plugin: expands
//   <!-- include article/s4-rotation.html -->   (a file under src/)
// fills the errata from their one source (src/demos/errata/notes.ts):
//   <aside class="erratum" data-erratum="eq5"></aside>   the note on eq. 5, where it stands in the text
//   <ol class="errata-list"></ol>                         the list of them all, each linking to its note
// puts a block for its questions (src/questions) after each demo that has some, for the article's script to fill:
//   <section class="questions" data-questions-for="<demo>" data-section="s4" data-questions="<id> <id>">
// writes every demo's outputs (the fields the host-page API posts), from the demos' own compute(), each field with
// its meaning (src/demos/<id>/outputs-doc.ts), where the instructors' page asks for them:
//   <div class="outputs-catalogue"></div>
// writes the table of contents from the article's own headings where the page asks for it:
//   <!-- contents -->   (each h3 without an id gets one, for the contents to link to)
// and typesets TeX as MathML with the site's own typesetter (src/tex/index.ts, the one the live
// equations use), so that the article reads, equations included, before any script:
//   \( … \) inline,   \[ … \] display (wrapped in a box that scrolls sideways on narrow screens,
//   with its \tag{n} number beside it). Inside TeX, write &lt; &gt; &amp; for < > &.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { runnerImport, type Plugin } from 'vite';
import type { AnyDemo, AnyParams, OutputValue } from '../src/demos/contract.ts';
import { defaults } from '../src/params/schema.ts';
import type { QuestionDef } from '../src/questions/types.ts';
import { ERRATA, type Erratum } from '../src/demos/errata/notes.ts';
import { LIVE_ITEMS } from '../src/demos/errata/data.ts';
import { parseTex, toMarkup } from '../src/tex/index.ts';

const INCLUDE = /<!--\s*include\s+([\w./-]+)\s*-->/g;

function decodeEntities(s: string): string {
  return s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, '&');
}

export function expandIncludes(html: string, root: string, seen: string[] = []): { html: string; files: string[] } {
  const files: string[] = [];
  const out = html.replace(INCLUDE, (_m, rel: string) => {
    const file = resolve(root, rel);
    if (seen.includes(file)) throw new Error(`prerender: include cycle through ${rel}`);
    files.push(file);
    const inner = expandIncludes(readFileSync(file, 'utf8'), dirname(file), [...seen, file]);
    files.push(...inner.files);
    return inner.html;
  });
  return { html: fillErrata(out), files };
}

const ERRATUM_MARK = /<aside class="erratum" data-erratum="([\w-]+)"><\/aside>/g;
const ERRATA_LIST_MARK = '<ol class="errata-list"></ol>';

function erratumById(id: string): Erratum {
  const e = ERRATA.find((x) => x.id === id);
  if (!e) throw new Error(`prerender: no erratum "${id}" in src/demos/errata/notes.ts`);
  return e;
}

/** What the list says of an erratum the errata demo shows: live on the reader's numbers, or with the paper's own. */
function demoWords(e: Erratum): string {
  if (e.cards.length === 0) return '';
  const live = e.cards.some((c) => (LIVE_ITEMS as readonly string[]).includes(c));
  return ` <span class="errata-demo">(${live ? 'checked on your numbers in the demo below' : 'shown in the demo below'})</span>`;
}

/** The notes (and the list of them) from src/demos/errata/notes.ts, in place of their empty markers. */
function fillErrata(html: string): string {
  const filled = html.replace(ERRATUM_MARK, (_m, id: string) => {
    const e = erratumById(id);
    return `<aside class="erratum" id="erratum-${e.id}" aria-label="Erratum: ${e.where}, ${e.title}">
    <p>
      <span class="erratum-tag">Erratum</span> ${e.note.trim()}
    </p>
  </aside>`;
  });
  if (!filled.includes(ERRATA_LIST_MARK)) return filled;
  const items = ERRATA.map((e) => `<li><a href="#erratum-${e.id}">${e.where}: ${e.title}</a>${demoWords(e)}</li>`);
  return filled.replace(ERRATA_LIST_MARK, `<ol class="errata-list">\n    ${items.join('\n    ')}\n  </ol>`);
}

const DEMO_FIGURE = /<figure class="demo" id="demo-([\w-]+)"[\s\S]*?<\/figure>(?!\s*<section class="questions")/g;

/**
 * The questions' definitions. They import the demos' models, whose views and panels load by import() with their
 * styles: this config's bundler cannot take those, so they are read through Vite's module runner, which runs only
 * what is imported at once.
 */
export async function loadQuestions(srcRoot: string): Promise<readonly QuestionDef[]> {
  const { module } = await runnerImport<{ QUESTIONS: readonly QuestionDef[] }>(resolve(srcRoot, 'questions/index.ts'), { configFile: false, logLevel: 'warn' });
  return module.QUESTIONS;
}

/** After each demo figure whose demo has questions, the block they load into (its heading and a note until then). */
export function addQuestionBlocks(html: string, questions: readonly QuestionDef[]): string {
  return html.replace(DEMO_FIGURE, (figure, demo: string) => {
    const qs = questions.filter((q) => q.demo === demo);
    if (qs.length === 0) return figure;
    const sections = [...new Set(qs.map((q) => q.section))];
    if (sections.length !== 1) throw new Error(`prerender: the questions on ${demo} belong to several parts (${sections.join(', ')})`);
    const count = qs.length === 1 ? 'One question' : `${qs.length} questions`;
    return `${figure}
  <section class="questions" data-questions-for="${demo}" data-section="${sections[0]}" data-questions="${qs.map((q) => q.id).join(' ')}" aria-labelledby="questions-${demo}-title demo-${demo}-title" aria-busy="true">
    <h3 class="questions-heading" id="questions-${demo}-title">Questions on this demo</h3>
    <p class="questions-loading">${count} on this demo, with your own numbers: they load as you reach them.</p>
  </section>`;
  });
}

const ALL_DEMOS = 'virtual:quaternion-explainer-all-demos';

/** What each field of a demo's outputs means, in one sentence: src/demos/<id>/outputs-doc.ts. */
export type OutputsDoc = Readonly<Record<string, string>>;

/** The demos' models, and each one's outputs-doc by its id. */
export interface DemoModels {
  readonly demos: readonly AnyDemo[];
  readonly docs: Readonly<Record<string, OutputsDoc>>;
}

/**
 * The demos' models, read through Vite's module runner for the same reason as the questions. The registry loads
 * them by import(), which the runner can follow only while it is open: a module of the plugin's own awaits them all.
 * It loads each demo's outputs-doc.ts beside it, by the registry's ids: no page imports those (they would weigh in
 * the demos' chunks), so only the build reads the meanings.
 */
export async function loadDemos(srcRoot: string): Promise<DemoModels> {
  const registry = JSON.stringify(resolve(srcRoot, 'demos/registry.ts'));
  const folder = JSON.stringify(resolve(srcRoot, 'demos'));
  const source = `import { DEMO_IDS, loadAllDemos } from ${registry};
const folder = ${folder};
const docOf = async (id) => [id, (await import(/* @vite-ignore */ \`\${folder}/\${id}/outputs-doc.ts\`)).OUTPUTS_DOC];
export const demos = await loadAllDemos();
export const docs = Object.fromEntries(await Promise.all(DEMO_IDS.map(docOf)));`;
  const allDemos: Plugin = {
    name: 'quaternion-explainer:all-demos',
    resolveId: (id) => (id === ALL_DEMOS ? `\0${ALL_DEMOS}` : null),
    load: (id) => (id === `\0${ALL_DEMOS}` ? source : null),
  };
  const { module } = await runnerImport<DemoModels>(ALL_DEMOS, { configFile: false, logLevel: 'warn', plugins: [allDemos] });
  return { demos: module.demos, docs: module.docs };
}

const OUTPUTS_MARK = '<div class="outputs-catalogue"></div>';

function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** A field's kind in words: "4 numbers", "a number", "true or false", "text". */
function kindWords(v: OutputValue): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `${v.length} number${v.length === 1 ? '' : 's'}`;
  return typeof v === 'number' ? 'a number' : typeof v === 'boolean' ? 'true or false' : 'text';
}

/** A value as the API posts it: every digit a number has (none rounded), a long list cut after its first numbers. */
function valueText(v: OutputValue): string {
  if (!Array.isArray(v)) return typeof v === 'string' ? JSON.stringify(v) : String(v);
  const nums = v as readonly number[];
  return nums.length > 9 ? `[${nums.slice(0, 6).map(String).join(', ')}, … ${nums.length - 6} more]` : `[${nums.map(String).join(', ')}]`;
}

/** The demo's example state, as its card on the instructors' page shows it: its first preset. */
export function exampleParams(demo: AnyDemo): AnyParams {
  return { ...defaults(demo.params), ...(demo.presets?.[0]?.params ?? {}) } as AnyParams;
}

/** Each field of a demo's outputs: its kinds over the defaults and every preset, and its value in the example state. */
export function outputFields(demo: AnyDemo): { name: string; kinds: string[]; example: OutputValue }[] {
  const states = [exampleParams(demo), defaults(demo.params) as AnyParams, ...(demo.presets ?? []).map((p) => ({ ...defaults(demo.params), ...p.params }) as AnyParams)];
  const results = states.map((p) => demo.compute(p));
  const names = [...new Set(results.flatMap((r) => Object.keys(r)))];
  return names.map((name) => ({
    name,
    kinds: [...new Set(results.flatMap((r) => (name in r ? [kindWords(r[name]!)] : [])))],
    example: results[0]![name] ?? null,
  }));
}

/** The meaning of each of a demo's fields, from its outputs-doc; throws on a field left out, or one it does not give. */
function meaningsOf(demo: AnyDemo, names: readonly string[], docs: DemoModels['docs']): OutputsDoc {
  const doc = docs[demo.id];
  const where = `src/demos/${demo.id}/outputs-doc.ts`;
  if (!doc) throw new Error(`prerender: no ${where}`);
  const missing = names.filter((n) => !doc[n]?.trim());
  if (missing.length) throw new Error(`prerender: ${where} says nothing of ${missing.join(', ')}`);
  const stale = Object.keys(doc).filter((n) => !names.includes(n));
  if (stale.length) throw new Error(`prerender: ${where} describes ${stale.join(', ')}, which ${demo.id}'s outputs do not have`);
  return doc;
}

/** The table of one demo's outputs, folded under its id. */
function outputsTable(demo: AnyDemo, docs: DemoModels['docs']): string {
  const fields = outputFields(demo);
  const meanings = meaningsOf(demo, fields.map((f) => f.name), docs);
  const rows = fields.map(
    (f) =>
      `<tr><th scope="row"><code>${escapeHtml(f.name)}</code></th><td>${f.kinds.join(', or ')}</td><td>${escapeHtml(meanings[f.name]!)}</td><td><code>${escapeHtml(valueText(f.example))}</code></td></tr>`,
  );
  return `<details class="outputs-demo" id="outputs-${demo.id}">
          <summary><code>${demo.id}</code>: ${fields.length} fields</summary>
          <div class="table-scroll" role="region" aria-label="Outputs of ${demo.id}" tabindex="0">
            <table class="param-table">
              <thead><tr><th scope="col">Field</th><th scope="col">Kind</th><th scope="col">Meaning</th><th scope="col">In the example state</th></tr></thead>
              <tbody>
                ${rows.join('\n                ')}
              </tbody>
            </table>
          </div>
        </details>`;
}

/** Every demo's outputs, what each field means and its value, in place of the page's marker. */
export function addOutputsCatalogue(html: string, { demos, docs }: DemoModels): string {
  if (!html.includes(OUTPUTS_MARK)) return html;
  return html.replace(OUTPUTS_MARK, `<div class="outputs-catalogue">\n        ${demos.map((d) => outputsTable(d, docs)).join('\n        ')}\n      </div>`);
}

const CONTENTS_MARK = '<!-- contents -->';
const HEADING = /<section id="([\w-]+)"|<(h[23])\b([^>]*)>([\s\S]*?)<\/\2>/g;

/** "Homogeneous coordinates: one 4×4 matrix…" as "homogeneous-coordinates-one-4": an id's tail. */
function slug(text: string): string {
  const words = text.toLowerCase().replace(/['’]/g, '').normalize('NFKD').replace(/[^a-z0-9]+/g, ' ').trim().split(' ');
  return words.slice(0, 4).join('-');
}

/** A heading's words for the contents: its markup without tags, but for its section number. */
function entryText(inner: string): string {
  return inner.replace(/<span class="secnum">([\s\S]*?)<\/span>\s*/, '<span class="toc-num">$1</span> ').replace(/<(?!\/?span\b)[^>]+>/g, '');
}

interface Entry {
  readonly href: string;
  readonly text: string;
  readonly subs: { href: string; text: string }[];
}

/**
 * Gives each h3 of the page an id (if it has none) and collects the sections and their h3s, in order,
 * for the table of contents. An h2 links to its section, whose box is what the reader's place is read from.
 */
function headings(html: string): { html: string; entries: Entry[] } {
  const entries: Entry[] = [];
  const ids = new Set([...html.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]!));
  let section = '';
  const out = html.replace(HEADING, (m, sectionId: string | undefined, tag: string, attrs: string, inner: string) => {
    if (sectionId) {
      section = sectionId;
      return m;
    }
    if (!section || attrs.includes('class="questions-heading"')) return m;
    if (tag === 'h2') {
      entries.push({ href: `#${section}`, text: entryText(inner), subs: [] });
      return m;
    }
    let id = /\sid="([^"]+)"/.exec(attrs)?.[1];
    if (!id) {
      id = `${section}-${slug(inner.replace(/<[^>]+>/g, ''))}`;
      if (ids.has(id)) throw new Error(`prerender: the id ${id} for the heading ${JSON.stringify(inner)} is taken`);
      ids.add(id);
      attrs = ` id="${id}"${attrs}`;
    }
    entries.at(-1)?.subs.push({ href: `#${id}`, text: entryText(inner) });
    return `<${tag}${attrs}>${inner}</${tag}>`;
  });
  return { html: out, entries };
}

/** The article's table of contents, from its own headings, where the page has the marker. */
export function addContents(html: string): string {
  const at = html.indexOf(CONTENTS_MARK);
  if (at < 0) return html;
  const { html: withIds, entries } = headings(html);
  const link = (e: { href: string; text: string }): string => `<a href="${e.href}">${e.text}</a>`;
  const items = entries.map((e) => {
    const subs = e.subs.length ? `<ol class="toc-sub">${e.subs.map((s) => `<li>${link(s)}</li>`).join('')}</ol>` : '';
    return `<li>${link(e)}${subs}</li>`;
  });
  const nav = `<nav class="toc" aria-label="Contents">
        <details class="toc-box">
          <summary class="toc-title">Contents</summary>
          <ol class="toc-list">
            ${items.join('\n            ')}
          </ol>
        </details>
      </nav>`;
  return withIds.replace(CONTENTS_MARK, nav);
}

/** One equation as MathML markup; throws on TeX outside the typesetter's subset. */
function typesetOne(tex: string, display: boolean): string {
  const { root, errors, tag } = parseTex(tex, display);
  if (errors.length) throw new Error(`prerender: ${errors.join('; ')} in ${JSON.stringify(tex)}`);
  const math = toMarkup(root);
  if (!display) return math;
  return tag === undefined ? `<div class="eq">${math}</div>` : `<div class="eq eq--tagged">${math}<span class="eq-tag">(${tag})</span></div>`;
}

/**
 * Replaces each \( … \) and \[ … \] outside <script>, <style>, <code> and <pre> by what `f`
 * makes of its TeX (entities decoded) and whether it is a display equation.
 */
export function replaceTex(html: string, f: (tex: string, display: boolean) => string): string {
  const parts = html.split(/(<script[\s\S]*?<\/script>|<style[\s\S]*?<\/style>|<pre[\s\S]*?<\/pre>|<code[\s\S]*?<\/code>)/);
  return parts
    .map((part, i) => {
      if (i % 2 === 1) return part;
      return part
        .replace(/\\\[([\s\S]+?)\\\]/g, (_m, tex: string) => f(decodeEntities(tex.trim()), true))
        .replace(/\\\(([\s\S]+?)\\\)/g, (_m, tex: string) => f(decodeEntities(tex.trim()), false));
    })
    .join('');
}

/** Typesets the page's TeX. Throws on a TeX error. */
export function typesetTex(html: string): string {
  return replaceTex(html, typesetOne);
}

/** What the prerender plugin offers other plugins: a page of src/ prerendered as the build writes it. */
export interface PrerenderApi {
  readonly render: (html: string) => Promise<string>;
}

export function prerender(srcRoot: string): Plugin<PrerenderApi> & { api: PrerenderApi } {
  let watched: string[] = [];
  let questions: Promise<readonly QuestionDef[]> | null = null;
  let demos: Promise<DemoModels> | null = null;
  async function render(html: string): Promise<string> {
    const { html: expanded, files } = expandIncludes(html, srcRoot);
    watched = files;
    questions ??= loadQuestions(srcRoot);
    const withOutputs = expanded.includes(OUTPUTS_MARK) ? addOutputsCatalogue(expanded, await (demos ??= loadDemos(srcRoot))) : expanded;
    return typesetTex(addContents(addQuestionBlocks(withOutputs, await questions)));
  }
  return {
    name: 'quaternion-explainer:prerender',
    // The single file carries the instructors' page inside the article's (vite.config.ts): it renders it here.
    api: { render },
    transformIndexHtml: { order: 'pre', handler: render },
    configureServer(server) {
      server.watcher.add(join(srcRoot, 'article'));
      server.watcher.on('change', (file) => {
        if (watched.includes(file) || file.startsWith(join(srcRoot, 'article'))) server.ws.send({ type: 'full-reload' });
      });
    },
  };
}
