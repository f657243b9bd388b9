// The instructors' list of questions (src/pages/question-catalogue.ts): its sections are named as the article names
// its parts, every part of the article with questions is named, and a question's iframe snippet has the one shape a
// demo's has (embedSnippet), so that an instructor pastes both alike.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadDemo } from '../../../src/demos/registry.ts';
import { defaults } from '../../../src/params/schema.ts';
import { embedAddress, SECTION_PARTS } from '../../../src/pages/question-catalogue.ts';
import { KIND_WORDS } from '../../../src/questions/types.ts';
import { QUESTIONS } from '../../../src/questions/index.ts';
import { SECTIONS } from '../../../src/questions/types.ts';
import { EMBED_SIZES, embedSnippet, frameSnippet } from '../../../src/ui/embed-dialog.ts';

const ARTICLE = resolve(import.meta.dirname, '../../../src/article');

/** The parts of one article file, as its h2 headings number and name them, with their sections' ids. */
function partsOf(file: string): { anchor: string; number: string; title: string }[] {
  const html = readFileSync(resolve(ARTICLE, file), 'utf8');
  return [...html.matchAll(/<h2 id="([\w-]+)-title"><span class="secnum">([^<]+)<\/span> ([^<]+)<\/h2>/g)].map((m) => ({ anchor: m[1]!, number: m[2]!, title: m[3]! }));
}

describe("the instructors' list of questions", () => {
  it('names each section as the article names its parts, and leaves none of them out', () => {
    for (const section of SECTIONS) {
      // s2 is two files (the history, then the algebra), in the article's order; every other section is one.
      const files = readdirSync(ARTICLE)
        .filter((f) => f.startsWith(`${section}-`))
        .sort((a, b) => (a.includes('history') ? -1 : b.includes('history') ? 1 : a.localeCompare(b)));
      expect(files.length, section).toBeGreaterThan(0);
      expect(SECTION_PARTS[section], section).toEqual(files.flatMap(partsOf));
      // Each links to its section of the article by that section's id.
      const html = files.map((f) => readFileSync(resolve(ARTICLE, f), 'utf8')).join('');
      for (const p of SECTION_PARTS[section]) expect(html).toContain(`<section id="${p.anchor}" aria-labelledby="${p.anchor}-title">`);
    }
  });

  it('has words for every kind of question', () => {
    for (const q of QUESTIONS) expect(KIND_WORDS[q.kind], q.id).toMatch(/^[A-Z]/);
  });

  it("gives a question's iframe the shape of a demo's, for every size", async () => {
    const demo = await loadDemo('rotate-vector');
    const base = 'https://courses.example/math101/quaternions/instructors.html#questions';
    for (const { value: size } of EMBED_SIZES) {
      const demoSnippet = embedSnippet(demo, defaults(demo.params), size, base);
      const src = /src="([^"]+)"/.exec(demoSnippet)![1]!.replace(/&amp;/g, '&');
      expect(frameSnippet(src, `${demo.title} (interactive demo)`, size)).toBe(demoSnippet);
    }
    expect(embedAddress({ question: 's4-j-about-i', seed: '1' }, base)).toBe('https://courses.example/math101/quaternions/embed.html?question=s4-j-about-i&seed=1');
    expect(frameSnippet(embedAddress({ questions: 's4', seed: '1' }, base), 'The questions of §4 "x" <y>', 'medium')).toContain(
      'src="https://courses.example/math101/quaternions/embed.html?questions=s4&amp;seed=1" title="The questions of §4 &quot;x&quot; &lt;y&gt;"',
    );
  });
});
