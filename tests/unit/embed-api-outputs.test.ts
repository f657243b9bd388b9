// The instructors' page documents every field of every demo's outputs (what the host-page API posts in ready and
// state), generated at build time from the demos' own compute(): each field the demo gives, at its defaults and
// at every preset, has its row, and each written meaning belongs to a field that exists.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { addOutputsCatalogue, OUTPUT_MEANINGS } from '../../scripts/prerender.ts';
import { loadAllDemos } from '../../src/demos/registry.ts';
import { defaults } from '../../src/params/schema.ts';
import type { AnyDemo, AnyParams } from '../../src/demos/contract.ts';

const demos = await loadAllDemos();
const html = addOutputsCatalogue('<div class="outputs-catalogue"></div>', demos);

/** The demo's table in the page, from its <details> to the next. */
function tableOf(id: string): string {
  const start = html.indexOf(`<details class="outputs-demo" id="outputs-${id}">`);
  expect(start, `a table for ${id}`).toBeGreaterThanOrEqual(0);
  return html.slice(start, html.indexOf('</details>', start));
}

/** The states a demo is read at: its defaults and each preset. */
function states(demo: AnyDemo): AnyParams[] {
  const base = defaults(demo.params) as AnyParams;
  return [base, ...(demo.presets ?? []).map((p) => ({ ...base, ...p.params }) as AnyParams)];
}

describe.each(demos.map((d) => [d.id, d] as const))('%s', (id, demo) => {
  test('every field of its outputs has a row', () => {
    const table = tableOf(id);
    const keys = new Set(states(demo).flatMap((p) => Object.keys(demo.compute(p))));
    for (const key of keys) expect(table, `${id}.${key}`).toContain(`<th scope="row"><code>${key}</code></th>`);
    expect(table.match(/<th scope="row">/g)).toHaveLength(keys.size);
  });
});

test('each meaning written belongs to a field the demo gives, and the course page’s two demos have one for each field', () => {
  for (const [id, meanings] of Object.entries(OUTPUT_MEANINGS)) {
    const demo = demos.find((d) => d.id === id)!;
    const keys = Object.keys(demo.compute(defaults(demo.params)));
    expect(Object.keys(meanings).sort(), id).toEqual([...keys].sort());
  }
  expect(Object.keys(OUTPUT_MEANINGS).sort()).toEqual(['matrix-form', 'rotate-vector']);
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
});
