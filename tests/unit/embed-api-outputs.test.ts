// The instructors' page documents every field of every demo's outputs (what the host-page API posts in ready and
// state), generated at build time from the demos' own compute(): each field the demo gives, at its defaults and
// at every preset, has its row, with its meaning from the demo's outputs-doc.ts, which names exactly those fields.
// The demos and their docs are read as the build reads them (prerender's loadDemos, through Vite's module runner).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { addOutputsCatalogue, loadDemos, type DemoModels } from '../../scripts/prerender.ts';
import { defaults } from '../../src/params/schema.ts';
import type { AnyDemo, AnyParams } from '../../src/demos/contract.ts';

const MARK = '<div class="outputs-catalogue"></div>';
const models = await loadDemos(resolve(import.meta.dirname, '../../src'));
const { demos, docs } = models;
let page: string | undefined;

/** The catalogue as the build writes it, made on first use (it throws on a field without a meaning). */
function catalogue(): string {
  return (page ??= addOutputsCatalogue(MARK, models));
}

/** The demo's table in the page, from its <details> to the next. */
function tableOf(id: string): string {
  const html = catalogue();
  const start = html.indexOf(`<details class="outputs-demo" id="outputs-${id}">`);
  expect(start, `a table for ${id}`).toBeGreaterThanOrEqual(0);
  return html.slice(start, html.indexOf('</details>', start));
}

/** The states a demo is read at: its defaults and each preset. */
function states(demo: AnyDemo): AnyParams[] {
  const base = defaults(demo.params) as AnyParams;
  return [base, ...(demo.presets ?? []).map((p) => ({ ...base, ...p.params }) as AnyParams)];
}

/** The names of the fields a demo gives, over its defaults and every preset. */
function fieldNames(demo: AnyDemo): string[] {
  return [...new Set(states(demo).flatMap((p) => Object.keys(demo.compute(p))))].sort();
}

/** Each row of a table: its field and the text of its Meaning cell. */
function rows(table: string): { field: string; meaning: string }[] {
  return [...table.matchAll(/<tr><th scope="row"><code>([^<]+)<\/code><\/th><td>[^<]*<\/td><td>([^<]*)<\/td>/g)].map((m) => ({ field: m[1]!, meaning: m[2]! }));
}

/** The docs with one demo's doc replaced. */
function withDoc(id: string, doc: Record<string, string>): DemoModels {
  return { demos, docs: { ...docs, [id]: doc } };
}

describe.each(demos.map((d) => [d.id, d] as const))('%s', (id, demo) => {
  test('its outputs-doc names exactly the fields it gives, each with a sentence', () => {
    const doc = docs[id];
    expect(doc, `src/demos/${id}/outputs-doc.ts`).toBeDefined();
    expect(Object.keys(doc!).sort()).toEqual(fieldNames(demo));
    for (const [field, meaning] of Object.entries(doc!)) expect(meaning.trim(), `${id}.${field}`).toMatch(/^\S.*\.$/s);
  });

  test('every field of its outputs has a row, and every row its meaning', () => {
    const table = tableOf(id);
    const keys = fieldNames(demo);
    for (const key of keys) expect(table, `${id}.${key}`).toContain(`<th scope="row"><code>${key}</code></th>`);
    expect(table.match(/<th scope="row">/g)).toHaveLength(keys.length);
    const found = rows(table);
    expect(found.map((r) => r.field).sort()).toEqual(keys);
    for (const r of found) expect(r.meaning.trim(), `${id}.${r.field}`).not.toBe('');
  });
});

test('the build stops on a field its demo’s outputs-doc leaves out, and on one the demo does not give', () => {
  const { q: _left, ...withoutQ } = docs['rotate-vector']!;
  expect(() => addOutputsCatalogue(MARK, withDoc('rotate-vector', withoutQ))).toThrow(/rotate-vector\/outputs-doc\.ts says nothing of q$/);
  expect(() => addOutputsCatalogue(MARK, withDoc('rotate-vector', { ...withoutQ, q: ' ' }))).toThrow(/says nothing of q$/);
  expect(() => addOutputsCatalogue(MARK, withDoc('rotate-vector', { ...docs['rotate-vector']!, spin: 'No such field.' }))).toThrow(/describes spin/);
});

test('values are shown unrounded, and long lists cut', () => {
  // rotate-vector's example (the paper's α = 45° about i): Q = cos 45° + i sin 45°, every digit.
  expect(tableOf('rotate-vector')).toContain(`<code>[${Math.cos(Math.PI / 4)}, ${Math.sin(Math.PI / 4)}, 0, 0]</code>`);
  expect(tableOf('interpolation')).toMatch(/more\]<\/code>/);
  // The guide quotes one such value: it is the table's.
  const guide = readFileSync(new URL('../../src/article/instructors-guide.html', import.meta.url), 'utf8');
  const quoted = /<code>w<\/code> in its example state is <code>(\[[^\]]+\])<\/code>/.exec(guide)?.[1];
  expect(quoted).toBeDefined();
  expect(tableOf('rotate-vector')).toContain(`<th scope="row"><code>w</code></th><td>3 numbers</td><td>The rotated vector: Q v Q*, or Q* v Q with operator=q*vq.</td><td><code>${quoted}</code>`);
  // And it says that every field is described, not only those of two demos.
  expect(guide).toMatch(/each field's kind, what it means, and its value/);
  expect(guide).not.toMatch(/other demos' fields/);
});
