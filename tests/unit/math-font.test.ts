// The bundled math font (src/styles/fonts/qe-math.woff2, a subset made by
// scripts/subset-math-font.sh) has a glyph for every character the typesetter writes: in the
// article, and in every demo's readouts over its defaults and presets. Single letters count as the
// browser shows them: MathML sets a one-letter <mi> in the italic mathematical letters.
import { readFileSync } from 'node:fs';
import { brotliDecompressSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { expandIncludes, replaceTex } from '../../scripts/prerender.ts';
import { loadAllDemos } from '../../src/demos/registry.ts';
import { defaults, type ParamValue } from '../../src/params/schema.ts';
import { parseTex, type MathNode } from '../../src/tex/index.ts';

/** The code points of a WOFF2 font's cmap (format 4 and 12 subtables). */
function woff2CodePoints(file: Buffer): Set<number> {
  expect(file.toString('latin1', 0, 4)).toBe('wOF2');
  const numTables = file.readUInt16BE(12);
  let pos = 48;
  const base128 = (): number => {
    let n = 0;
    for (;;) {
      const b = file[pos++]!;
      n = n * 128 + (b & 0x7f);
      if (!(b & 0x80)) return n;
    }
  };
  const tables: { tag: number | string; length: number }[] = [];
  for (let i = 0; i < numTables; i++) {
    const flags = file[pos++]!;
    const tagIndex = flags & 0x3f;
    const tag = tagIndex === 63 ? file.toString('latin1', pos, (pos += 4)) : tagIndex;
    const transformed = (flags >> 6) !== 0; // this font has no glyf/loca, whose rule is the reverse
    const origLength = base128();
    tables.push({ tag, length: transformed ? base128() : origLength });
  }
  const data = brotliDecompressSync(file.subarray(pos, pos + file.readUInt32BE(20)));
  let offset = 0;
  let cmap: Buffer | undefined;
  for (const t of tables) {
    if (t.tag === 0) cmap = data.subarray(offset, offset + t.length); // known table 0 is 'cmap'
    offset += t.length;
  }
  if (!cmap) throw new Error('no cmap');
  const points = new Set<number>();
  for (let i = 0; i < cmap.readUInt16BE(2); i++) {
    const sub = cmap.subarray(cmap.readUInt32BE(4 + i * 8 + 4));
    if (sub.readUInt16BE(0) === 12) {
      for (let g = 0; g < sub.readUInt32BE(12); g++) {
        for (let c = sub.readUInt32BE(16 + g * 12); c <= sub.readUInt32BE(20 + g * 12); c++) points.add(c);
      }
    } else if (sub.readUInt16BE(0) === 4) {
      const segs = sub.readUInt16BE(6) / 2;
      for (let s = 0; s < segs; s++) {
        const end = sub.readUInt16BE(14 + s * 2);
        const start = sub.readUInt16BE(16 + segs * 2 + s * 2);
        if (start !== 0xffff) for (let c = start; c <= end; c++) points.add(c);
      }
    }
  }
  return points;
}

/** MathML's automatic italic for a one-letter <mi>: Latin and Greek to their mathematical italics. */
function italic(c: string): string {
  const code = c.codePointAt(0)!;
  if (c === 'h') return 'ℎ';
  if (code >= 0x41 && code <= 0x5a) return String.fromCodePoint(0x1d434 + code - 0x41);
  if (code >= 0x61 && code <= 0x7a) return String.fromCodePoint(0x1d44e + code - 0x61);
  if (code >= 0x391 && code <= 0x3a9) return String.fromCodePoint(0x1d6e2 + code - 0x391);
  if (code >= 0x3b1 && code <= 0x3c9) return String.fromCodePoint(0x1d6fc + code - 0x3b1);
  const variants: Record<string, number> = { 'ϵ': 0x1d716, 'ϑ': 0x1d717, 'ϰ': 0x1d718, 'ϕ': 0x1d719, 'ϱ': 0x1d71a, 'ϖ': 0x1d71b };
  return variants[c] !== undefined ? String.fromCodePoint(variants[c]) : c;
}

/** Every character a tree shows, the annotation (TeX source, not shown) left out. */
function shown(node: MathNode | string, out: Set<string>, inMi = false): void {
  if (typeof node === 'string') {
    const chars = [...node];
    for (const c of chars) out.add(inMi && chars.length === 1 ? italic(c) : c);
    return;
  }
  if (node.tag === 'annotation' || node.tag === 'mspace') return;
  for (const child of node.children) shown(child, out, node.tag === 'mi' && !node.attrs?.mathvariant);
}

describe('the math font', () => {
  const font = woff2CodePoints(readFileSync(new URL('../../src/styles/fonts/qe-math.woff2', import.meta.url)));
  const missing = (chars: Set<string>): string[] =>
    [...chars].filter((c) => !/\s/.test(c) && !font.has(c.codePointAt(0)!)).map((c) => `${c} U+${c.codePointAt(0)!.toString(16).toUpperCase()}`);

  it('is a subset: a few hundred characters, not the whole of Latin Modern Math', () => {
    expect(font.has(0x1d465), 'italic x').toBe(true);
    expect(font.has(0x2212), 'minus').toBe(true);
    expect(font.size).toBeGreaterThan(200);
    expect(font.size).toBeLessThan(1000);
  });

  it('has every character of the article’s equations', () => {
    const chars = new Set<string>();
    replaceTex(expandIncludes('<!-- include index.html -->', 'src').html, (tex, display) => {
      const { root, tag } = parseTex(tex, display);
      shown(root, chars);
      for (const c of tag === undefined ? '' : `(${tag})`) chars.add(c);
      return '';
    });
    expect(chars.size).toBeGreaterThan(50);
    expect(missing(chars)).toEqual([]);
  });

  it('has every character of every demo’s readouts, at the defaults and the presets', async () => {
    const chars = new Set<string>();
    for (const demo of await loadAllDemos()) {
      const base = defaults(demo.params) as Record<string, ParamValue>;
      for (const params of [base, ...(demo.presets ?? []).map((p) => ({ ...base, ...p.params }))]) {
        for (const r of demo.readouts(params as never, demo.compute(params as never))) if ('tex' in r) shown(parseTex(r.tex).root, chars);
      }
    }
    expect(missing(chars)).toEqual([]);
  });
});
