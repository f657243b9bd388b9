// The Embed dialog's code (src/ui/embed-dialog.ts): every parameter written, defaults included, and read back by the
// embed page as the same state (to the 6 decimals an address writes), for every demo at its defaults and at each preset; attributes only (no inline style,
// which a strict course page refuses), the clipboard allowed; and the auto-height script, run as a course page runs
// it, pasted twice for two frames: each frame takes the height its own window reports from the site's origin, and
// nothing else moves it.
import { describe, expect, it } from 'vitest';
import type { AnyParams } from '../../src/demos/contract.ts';
import { loadAllDemos } from '../../src/demos/registry.ts';
import { defaults, serialize } from '../../src/params/schema.ts';
import { readUrlParams } from '../../src/params/url.ts';
import { autoHeightScript, EMBED_SIZES, embedLink, embedSnippet } from '../../src/ui/embed-dialog.ts';

const BASE = 'https://courses.example/math101/quaternions/index.html#demo-x';

describe('the embed code', () => {
  it('names every parameter, defaults included, and the embed page reads back the same state', async () => {
    for (const demo of await loadAllDemos()) {
      const states: AnyParams[] = [defaults(demo.params), ...(demo.presets ?? []).map((p) => ({ ...defaults(demo.params), ...p.params }) as AnyParams)];
      for (const [i, state] of states.entries()) {
        const url = new URL(embedLink(demo, state, BASE));
        expect(url.pathname, demo.id).toBe('/math101/quaternions/embed.html');
        expect([...url.searchParams.keys()], `${demo.id} state ${i}`).toEqual(['demo', ...demo.params.map((s) => s.name)]);
        const read = readUrlParams(demo.params, url.searchParams);
        expect(read.notices, `${demo.id} state ${i}`).toEqual([]);
        // The same state, to the 6 decimals an address writes (a preset's √3/2 comes back as 0.866025).
        for (const spec of demo.params) expect(serialize(spec, read.values[spec.name]!), `${demo.id} state ${i}: ${spec.name}`).toBe(serialize(spec, state[spec.name]!));
      }
    }
  });

  it('is attributes only, with the clipboard and full screen allowed, at every size', async () => {
    const [demo] = await loadAllDemos();
    for (const { value: size, width, height } of EMBED_SIZES) {
      const code = embedSnippet(demo!, defaults(demo!.params), size, BASE);
      expect(code).toMatch(new RegExp(`^<iframe src="[^"]+" title="[^"]+" width="${width}" height="${height}" frameborder="0" allow="clipboard-write" loading="lazy" allowfullscreen></iframe>$`));
      expect(code).not.toMatch(/\sstyle=/);
      // The automatic height adds the script after the frame, for the frame's own origin.
      const auto = embedSnippet(demo!, defaults(demo!.params), size, BASE, 'auto');
      expect(auto.startsWith(`${code}\n<script>\n`)).toBe(true);
      expect(auto).toContain("event.origin !== 'https://courses.example'");
      expect(auto.endsWith('</script>')).toBe(true);
    }
  });

  it('writes what the reader may change (controls=) and the height its compact layout needs', async () => {
    const demo = (await loadAllDemos()).find((d) => d.id === 'rotate-vector')!;
    const state = defaults(demo.params);
    const none = embedSnippet(demo, state, 'medium', BASE, 'fixed', new Set());
    expect(new URL(/src="([^"]+)"/.exec(none)![1]!.replace(/&amp;/g, '&')).searchParams.get('controls')).toBe('none');
    expect(none).toContain('width="720" height="560"');
    const two = new URL(embedLink(demo, state, BASE, new Set(['axis', 'angle'])));
    // In the schema's order, after every parameter.
    expect([...two.searchParams.keys()]).toEqual(['demo', ...demo.params.map((s) => s.name), 'controls']);
    expect(two.searchParams.get('controls')).toBe('axis,angle');
    expect(embedSnippet(demo, state, 'medium', BASE, 'fixed', new Set(['axis', 'angle']))).toContain('width="720" height="760"');
    expect(embedSnippet(demo, state, 'full', BASE, 'fixed', new Set(['axis', 'angle']))).toContain('width="100%" height="760"');
    // All is the default: left out, and the size's own height.
    expect(embedLink(demo, state, BASE, null)).toBe(embedLink(demo, state, BASE));
    expect(embedSnippet(demo, state, 'medium', BASE, 'fixed', null)).toContain('height="760"');
  });
});

interface FakeFrame {
  contentWindow: object;
  height: string;
}

/** Runs the script's body as a course page would, `copies` times, over `frames`; returns a way to post to it. */
function runScript(origin: string, frames: FakeFrame[], copies: number): (event: { origin: string; source: object; data: unknown }) => void {
  const body = /^<script>\n([\s\S]*)<\/script>$/.exec(autoHeightScript(origin))![1]!;
  const listeners: ((e: unknown) => void)[] = [];
  const addEventListener = (type: string, listener: (e: unknown) => void): void => {
    if (type === 'message') listeners.push(listener);
  };
  const document = { querySelectorAll: (selector: string) => (selector === 'iframe' ? frames : []) };
  // The script is the text the dialog shows; run here with the page's two globals it uses.
  // eslint-disable-next-line @typescript-eslint/no-implied-eval
  const run = new Function('addEventListener', 'document', body) as (a: typeof addEventListener, d: typeof document) => void;
  for (let i = 0; i < copies; i++) run(addEventListener, document);
  return (event) => listeners.forEach((l) => l(event));
}

describe('the auto-height script', () => {
  const SITE = 'https://site.example';
  const resize = (height: unknown): unknown => ({ type: 'quaternion-explainer:resize', version: 1, demo: 'rotate-vector', height });

  it('sets the height of the frame that wrote, from the site’s origin, pasted twice for two frames', () => {
    const frames: FakeFrame[] = [
      { contentWindow: {}, height: '760' },
      { contentWindow: {}, height: '820' },
    ];
    const post = runScript(SITE, frames, 2);
    post({ origin: SITE, source: frames[1]!.contentWindow, data: resize(1234.2) });
    expect(frames.map((f) => f.height)).toEqual(['760', '1235']);
    post({ origin: SITE, source: frames[0]!.contentWindow, data: resize(640) });
    expect(frames.map((f) => f.height)).toEqual(['640', '1235']);
  });

  it('leaves every frame alone for another origin, another message, a height that is not a positive number', () => {
    const frames: FakeFrame[] = [{ contentWindow: {}, height: '760' }];
    const post = runScript(SITE, frames, 1);
    const source = frames[0]!.contentWindow;
    post({ origin: 'https://evil.example', source, data: resize(100) });
    post({ origin: SITE, source, data: { type: 'quaternion-explainer:state', height: 100 } });
    post({ origin: SITE, source, data: null });
    post({ origin: SITE, source: {}, data: resize(100) });
    for (const bad of ['100', -5, 0, Number.NaN, null, undefined]) post({ origin: SITE, source, data: resize(bad) });
    expect(frames[0]!.height).toBe('760');
  });
});
