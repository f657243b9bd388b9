// The registry in plain Node: every demo's model (its index.ts) loads with no DOM, no styles and no
// three.js, has no panel of its own (loadPanel brings it), and computes, reads out and describes its
// defaults. The lint rule checks a model's own imports; here they are followed through every module
// they reach, since vitest would load a stylesheet or DOM code without complaint.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { DEMO_IDS, loadAllDemos } from '../../../src/demos/registry.ts';
import { defaults } from '../../../src/params/schema.ts';

const SRC = fileURLToPath(new URL('../../../src/', import.meta.url));
/** The module a static import or re-export names; `import type` and `export type` are left out (erased). */
const STATIC_IMPORT = /^\s*(?:import|export)(\s+type\b)?[^'";]*?\bfrom\s*'([^']+)'|^\s*import\s*'([^']+)'/gm;

/** Every file a module reaches through its static imports, itself included, as paths under src/ (or bare names). */
function reached(file: string, seen = new Set<string>()): Set<string> {
  seen.add(relative(SRC, file));
  for (const m of readFileSync(file, 'utf8').matchAll(STATIC_IMPORT)) {
    if (m[1]) continue;
    const spec = (m[2] ?? m[3])!;
    if (!spec.startsWith('.')) {
      seen.add(spec);
      continue;
    }
    const target = resolve(dirname(file), spec);
    if (seen.has(relative(SRC, target))) continue;
    if (target.endsWith('.ts')) reached(target, seen);
    else seen.add(relative(SRC, target));
  }
  return seen;
}

/** What a model must not reach: styles, DOM code, the typesetter, the stage, the host, three.js, a panel or a view. */
function forbidden(path: string): boolean {
  return (
    path.endsWith('.css') ||
    /^three(\/|$)/.test(path) ||
    /^(dom|tex|stage|ui|pages)\//.test(path) ||
    /^demos\/[^/]+\/(panel|steps|view|styles)\.ts$/.test(path)
  );
}

describe('the registry', () => {
  it('loads every demo in plain Node: no panel key, and compute, readouts and describe run on the defaults', async () => {
    expect(typeof document).toBe('undefined');
    const demos = await loadAllDemos();
    expect(demos.map((d) => d.id)).toEqual(DEMO_IDS);
    for (const demo of demos) {
      expect(demo, demo.id).not.toHaveProperty('panel');
      const params = defaults(demo.params);
      const outputs = demo.compute(params);
      for (const r of demo.readouts(params, outputs)) expect(typeof r.label, `${demo.id}: a readout's label`).toBe('string');
      expect(demo.describe(params, outputs), `${demo.id}: describe`).toMatch(/\S/);
    }
  });

  it("a model's static imports reach no styles, DOM code, three.js, panel or view", () => {
    for (const id of DEMO_IDS) {
      const bad = [...reached(join(SRC, 'demos', id, 'index.ts'))].filter(forbidden);
      expect(bad, id).toEqual([]);
    }
  });

  it('a demo with a panel module loads it, and a demo with styles has them loaded with its panel or on their own', async () => {
    for (const demo of await loadAllDemos()) {
      const has = (file: string): boolean => existsSync(join(SRC, 'demos', demo.id, file));
      expect(!!demo.loadPanel, `${demo.id}: loadPanel`).toBe(has('panel.ts') || has('steps.ts'));
      if (has('style.css')) expect(!!(demo.loadPanel ?? demo.loadStyles), `${demo.id}: its styles`).toBe(true);
    }
  });
});
