// Build-time prerendering for the HTML pages, as a Vite plugin: expands
//   <!-- include article/s4-rotation.html -->   (a file under src/)
// fills the errata from their one source (src/demos/errata/notes.ts):
//   <aside class="erratum" data-erratum="eq5"></aside>   the note on eq. 5, where it stands in the text
//   <ol class="errata-list"></ol>                         the list of them all, each linking to its note
// puts a block for its questions (src/questions) after each demo that has some, for the article's script to fill:
//   <section class="questions" data-questions-for="<demo>" data-section="s4" data-questions="<id> <id>">
// writes the table of contents from the article's own headings where the page asks for it:
//   <!-- contents -->   (each h3 without an id gets one, for the contents to link to)
// and typesets TeX as MathML with the site's own typesetter (src/tex/index.ts, the one the live
// equations use), so that the article reads, equations included, before any script:
//   \( … \) inline,   \[ … \] display (wrapped in a box that scrolls sideways on narrow screens,
//   with its \tag{n} number beside it). Inside TeX, write &lt; &gt; &amp; for < > &.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { runnerImport, type Plugin } from 'vite';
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
  return {
    name: 'quaternion-explainer:prerender',
    transformIndexHtml: {
      order: 'pre',
      async handler(html) {
        const { html: expanded, files } = expandIncludes(html, srcRoot);
        watched = files;
        questions ??= loadQuestions(srcRoot);
        return typesetTex(addContents(addQuestionBlocks(expanded, await questions)));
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
