// Build-time prerendering for the HTML pages, as a Vite plugin: expands
//   <!-- include article/s4-rotation.html -->   (a file under src/)
// fills the errata from their one source (src/demos/errata/notes.ts):
//   <aside class="erratum" data-erratum="eq5"></aside>   the note on eq. 5, where it stands in the text
//   <ol class="errata-list"></ol>                         the list of them all, each linking to its note
// puts a block for its questions (src/questions) after each demo that has some, for the article's script to fill:
//   <section class="questions" data-questions-for="<demo>" data-section="s4" data-questions="<id> <id>">
// writes every demo's outputs (the fields the host-page API posts), from the demos' own compute(), where the
// instructors' page asks for them:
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

/**
 * The demos' models, read through Vite's module runner for the same reason as the questions. The registry loads
 * them by import(), which the runner can follow only while it is open: a module of the plugin's own awaits them all.
 */
export async function loadDemos(srcRoot: string): Promise<readonly AnyDemo[]> {
  const registry = JSON.stringify(resolve(srcRoot, 'demos/registry.ts'));
  const allDemos: Plugin = {
    name: 'quaternion-explainer:all-demos',
    resolveId: (id) => (id === ALL_DEMOS ? `\0${ALL_DEMOS}` : null),
    load: (id) => (id === `\0${ALL_DEMOS}` ? `import { loadAllDemos } from ${registry};\nexport const demos = await loadAllDemos();` : null),
  };
  const { module } = await runnerImport<{ demos: AnyDemo[] }>(ALL_DEMOS, { configFile: false, logLevel: 'warn', plugins: [allDemos] });
  return module.demos;
}

const OUTPUTS_MARK = '<div class="outputs-catalogue"></div>';

/**
 * What the fields of the two demos the example course page drives mean. The other demos' fields are listed with
 * their kind and value only: they are the values each demo's readouts and view are drawn from.
 */
export const OUTPUT_MEANINGS: Readonly<Record<string, Readonly<Record<string, string>>>> = {
  'rotate-vector': {
    q: 'The quaternion Q = cos(θ/2) + u sin(θ/2) of the turn θ about the unit axis u, scalar first.',
    w: 'The rotated vector: Q v Q*, or Q* v Q with operator=q*vq.',
    unitAxis: 'The axis u, normalised.',
    halfAngle: 'Half the turn, θ/2, in degrees: the angle in Q (the paper’s α).',
    turn: 'The turn θ in degrees: the angle parameter, or twice it in the paper’s encoding.',
    axisImage: 'The unit axis put through the same operator: it comes back unchanged.',
    vAcross: 'The part of v across the axis, v − (u·v)u.',
    leftSquared: 'The square of the left factor (Q, or Q* for Q* v Q), scalar first.',
    wAcross: 'The part of v across the axis multiplied by that square (§4’s proof): the part of w across the axis.',
  },
  'matrix-form': {
    q: 'The quaternion Q = cos(θ/2) + u sin(θ/2), scalar first.',
    matrix: 'The 3×3 matrix M(Q) of v ↦ Q v Q* (eq. 11, corrected), row by row.',
    w: 'The turned vector: matrix times v, or transposed times v when transpose is on.',
    unitAxis: 'The axis u, normalised.',
    glMatrix: 'Eq. 1’s (glRotated’s) matrix R_u(θ) for the same axis and angle, row by row: equal to matrix up to rounding.',
    maxDiff: 'The largest entry of |M(Q) − R_u(θ)|: 0 up to rounding.',
    paperMatrix: 'The final matrix of §5 written the paper’s way (2q0² − 1 + 2q1², …, its row 1, column 3 corrected), row by row.',
    transposed: 'The transpose of matrix, row by row: the matrix of Q* v Q, the turn by −θ.',
    applied: 'The matrix applied to v: matrix, or transposed when transpose is on.',
    t1: 'Eq. 10’s first term, v(2q0² − 1), with Q (Q* when transpose is on).',
    t2: 'Eq. 10’s second term, 2(q⃗·v)q⃗.',
    t3: 'Eq. 10’s third term, 2q0(q⃗×v).',
    afterT1: 'Where the second term’s arrow starts: t1.',
    afterT2: 'Where the third term’s arrow starts: t1 + t2.',
    sumError: 'The largest entry of |t1 + t2 + t3 − w|: 0 up to rounding.',
    sandwichError: 'The largest entry of |Q v Q* − w| (Q* v Q for the transpose), with quaternion products: 0 up to rounding.',
    inverseError: 'The largest entry of |M Mᵀ − I|: the transpose is the inverse, 0 up to rounding.',
    transposeVsOpposite: 'The largest entry of |Mᵀ − R_u(−θ)|: the transpose is eq. 1’s matrix for the opposite angle, 0 up to rounding.',
  },
};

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

/** The table of one demo's outputs, folded under its id. */
function outputsTable(demo: AnyDemo): string {
  const meanings = OUTPUT_MEANINGS[demo.id] ?? {};
  const fields = outputFields(demo);
  const rows = fields.map(
    (f) =>
      `<tr><th scope="row"><code>${escapeHtml(f.name)}</code></th><td>${f.kinds.join(', or ')}</td><td>${escapeHtml(meanings[f.name] ?? '')}</td><td><code>${escapeHtml(valueText(f.example))}</code></td></tr>`,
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

/** Every demo's outputs, in place of the page's marker. */
export function addOutputsCatalogue(html: string, demos: readonly AnyDemo[]): string {
  if (!html.includes(OUTPUTS_MARK)) return html;
  return html.replace(OUTPUTS_MARK, `<div class="outputs-catalogue">\n        ${demos.map(outputsTable).join('\n        ')}\n      </div>`);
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

export function prerender(srcRoot: string): Plugin {
  let watched: string[] = [];
  let questions: Promise<readonly QuestionDef[]> | null = null;
  let demos: Promise<readonly AnyDemo[]> | null = null;
  return {
    name: 'quaternion-explainer:prerender',
    transformIndexHtml: {
      order: 'pre',
      async handler(html) {
        const { html: expanded, files } = expandIncludes(html, srcRoot);
        watched = files;
        questions ??= loadQuestions(srcRoot);
        const withOutputs = expanded.includes(OUTPUTS_MARK) ? addOutputsCatalogue(expanded, await (demos ??= loadDemos(srcRoot))) : expanded;
        return typesetTex(addContents(addQuestionBlocks(withOutputs, await questions)));
      },
    },
    configureServer(server) {
      server.watcher.add(join(srcRoot, 'article'));
      server.watcher.on('change', (file) => {
        if (watched.includes(file) || file.startsWith(join(srcRoot, 'article'))) server.ws.send({ type: 'full-reload' });
      });
    },
  };
}
