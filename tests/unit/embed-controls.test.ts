// The embed's controls= (src/ui/embed-controls.ts): all and none, a list of names (spaces, duplicates), unknown
// names noticed and ignored, a value naming no parameter ignored as a whole; which presets a restriction keeps; and
// the words and the value the Embed dialog writes for a choice, read back to the same choice.
import { describe, expect, it } from 'vitest';
import { loadDemo } from '../../src/demos/registry.ts';
import { compactHeight, controlsValue, presetAllowed, readControls, readerCanChange } from '../../src/ui/embed-controls.ts';

const demo = await loadDemo('rotate-vector');
const schema = demo.params;
const names = (raw: string | null): string[] | null => {
  const { allowed } = readControls(raw, schema, demo.id);
  return allowed && [...allowed];
};

describe('controls=', () => {
  it('is all when absent or all, nothing for none (in any case), with no notice', () => {
    for (const raw of [null, 'all', 'ALL', ' all ']) expect(readControls(raw, schema, demo.id)).toEqual({ allowed: null, notices: [] });
    for (const raw of ['none', 'None']) expect(readControls(raw, schema, demo.id)).toEqual({ allowed: new Set(), notices: [] });
  });

  it('reads a list of names, spaces around them allowed, a name twice counted once', () => {
    expect(names('angle,axis')).toEqual(['angle', 'axis']);
    expect(names(' angle , v ,angle,')).toEqual(['angle', 'v']);
    expect(readControls('angle,axis,angle', schema, demo.id).notices).toEqual([]);
  });

  it('ignores an unknown name in a list, with a notice that names it and what controls takes', () => {
    const r = readControls('angle,spin', schema, demo.id);
    expect([...r.allowed!]).toEqual(['angle']);
    expect(r.notices).toHaveLength(1);
    expect(r.notices[0]).toContain('“spin”');
    expect(r.notices[0]).toContain('rotate-vector has no such parameter');
    expect(r.notices[0]).toContain(`all, none or a comma-separated list of ${schema.map((s) => s.name).join(', ')}`);
  });

  it('ignores a value that names no parameter (unknown, empty, a keyword in a list): every control stays', () => {
    for (const raw of ['spin', '', ' , ', 'angle2', 'none,all']) {
      const r = readControls(raw, schema, demo.id);
      expect(r.allowed, raw).toBeNull();
      expect(r.notices, raw).toHaveLength(1);
      expect(r.notices[0], raw).toMatch(/^Ignored controls=“.*” from the link: .*The reader has every control\.$/);
    }
    expect(readControls('', schema, demo.id).notices[0]).toContain('it names no parameter');
  });

  it('keeps only the presets whose every parameter the reader may change', () => {
    const presets = demo.presets!;
    expect(presets.every((p) => presetAllowed(p, null))).toBe(true);
    expect(presets.some((p) => presetAllowed(p, new Set()))).toBe(false);
    const all = new Set(schema.map((s) => s.name));
    expect(presets.every((p) => presetAllowed(p, all))).toBe(true);
    // Every preset of rotate-vector sets v: without v, none is kept.
    expect(presets.some((p) => presetAllowed(p, new Set(['angle', 'axis'])))).toBe(false);
  });

  it('gives the dialog its sentence, its value (read back to the same choice) and its height', () => {
    expect(readerCanChange(schema, new Set())).toBe('The reader can change nothing; your page can still set every parameter.');
    expect(readerCanChange(schema, new Set(['axis', 'angle']))).toBe(`The reader can change: ${schema.filter((s) => s.name === 'angle' || s.name === 'axis').map((s) => s.label).join(', ')}.`);
    expect(controlsValue(schema, null)).toBeNull();
    expect(controlsValue(schema, new Set())).toBe('none');
    const value = controlsValue(schema, new Set(['v', 'angle']))!;
    expect(new Set(names(value))).toEqual(new Set(['v', 'angle']));
    expect(compactHeight(schema, new Set())).toBe(560);
    expect(compactHeight(schema, new Set(['angle', 'axis']))).toBe(760);
  });
});
