// The article's ways around itself, as the build writes them (scripts/prerender.ts): every erratum from its one
// source (src/demos/errata/notes.ts), each note in the text where its marker stands and in §5's list, which links to
// it and says which the errata demo checks on the reader's numbers; and the table of contents, written from the
// headings, so that it lists every section and subsection in order and links only to what exists.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { addContents, expandIncludes } from '../../../scripts/prerender.ts';
import { ITEMS, LIVE_ITEMS } from '../../../src/demos/errata/data.ts';
import { DEMO_CARD_NAMES, ERRATA } from '../../../src/demos/errata/notes.ts';
import errataDemo from '../../../src/demos/errata/index.ts';

const SRC = resolve(import.meta.dirname, '../../../src');
const page = expandIncludes(readFileSync(resolve(SRC, 'index.html'), 'utf8'), SRC).html;
const built = addContents(page);

const idsIn = (html: string, pattern: RegExp): string[] => [...html.matchAll(pattern)].map((m) => m[1]!);

describe('the errata, from one source', () => {
  it('every note in the text comes from the source, once each, in the order of the page', () => {
    // No note is written by hand any more, and no marker is left empty.
    expect(idsIn(page, /<aside class="erratum"([^>]*)>/g).every((attrs) => /id="erratum-/.test(attrs))).toBe(true);
    expect(page).not.toMatch(/data-erratum=/);
    expect(idsIn(page, /<aside class="erratum" id="erratum-([\w-]+)"/g)).toEqual(ERRATA.map((e) => e.id));
    for (const e of ERRATA) expect(page, e.id).toContain(`<span class="erratum-tag">Erratum</span> ${e.note.trim()}`);
  });

  it('§5 lists every one of them, each linking to its note, and says which the demo checks on your numbers', () => {
    const list = /<ol class="errata-list">([\s\S]*?)<\/ol>/.exec(page)?.[1] ?? '';
    const items = list.split('<li>').slice(1);
    expect(items.map((li) => /href="#erratum-([\w-]+)"/.exec(li)?.[1])).toEqual(ERRATA.map((e) => e.id));
    ERRATA.forEach((e, n) => {
      const live = e.cards.some((c) => (LIVE_ITEMS as readonly string[]).includes(c));
      expect(items[n]!.includes('checked on your numbers in the demo below'), e.id).toBe(live);
      expect(items[n]!.includes('shown in the demo below'), e.id).toBe(e.cards.length > 0 && !live);
    });
    // The list stands under "The misprints, checked", which the introduction's sentence on the notes links to.
    expect(page.indexOf('<h3 id="misprints">The misprints, checked</h3>')).toBeLessThan(page.indexOf('<ol class="errata-list">'));
    expect(page).toMatch(/note marked <span class="erratum-tag">Erratum<\/span>; <a href="#misprints">/);
  });

  it("the errata demo's cards each belong to one erratum, and its menu names them from the source", () => {
    const cards = ERRATA.flatMap((e) => e.cards);
    expect([...cards].sort()).toEqual([...ITEMS].sort());
    expect(Object.keys(DEMO_CARD_NAMES).sort()).toEqual([...ITEMS].sort());
    const show = errataDemo.params.find((p) => p.name === 'show');
    if (show?.kind !== 'choice') throw new Error('the errata demo has no "show" menu');
    expect(show.options.slice(1)).toEqual(ITEMS.map((id) => ({ value: id, label: DEMO_CARD_NAMES[id] })));
  });
});

describe('the table of contents, from the headings', () => {
  const nav = /<nav class="toc"[\s\S]*?<\/nav>/.exec(built)?.[0] ?? '';
  const main = built.slice(built.indexOf('<main'), built.indexOf('</main>'));

  it('stands in <main>, before the first section, in place of its marker', () => {
    expect(built).not.toContain('<!-- contents -->');
    expect(main.indexOf('<nav class="toc"')).toBeGreaterThan(0);
    expect(main.indexOf('<nav class="toc"')).toBeLessThan(main.indexOf('<section'));
  });

  it('lists every section and, under it, every h3 of it, in order, each linking to an id on the page', () => {
    const sections = idsIn(main, /<section id="([\w-]+)"/g);
    const top = idsIn(nav.replace(/<ol class="toc-sub">[\s\S]*?<\/ol>/g, ''), /href="#([\w-]+)"/g);
    expect(top).toEqual(sections);
    const h3s = idsIn(main, /<h3 id="([\w-]+)"/g);
    expect(idsIn(nav.match(/<ol class="toc-sub">[\s\S]*?<\/ol>/g)?.join('') ?? '', /href="#([\w-]+)"/g)).toEqual(h3s);
    // Every h3 of the article has an id (the build gives one where the source has none), and ids are unique.
    expect(main.match(/<h3\b/g)?.length).toBe(h3s.length);
    const ids = idsIn(built, /\sid="([^"]+)"/g);
    expect(new Set(ids).size).toBe(ids.length);
  });

  it("says each heading's words, with its section number", () => {
    expect(nav).toContain('<a href="#s4"><span class="toc-num">§4</span> Turning a vector: the operator Q v Q*</a>');
    expect(nav).toContain('<a href="#notation-title">Notation</a>');
  });
});
