// The article's source as one string a reader's sentence can be found in: src/index.html with its
// includes expanded and its errata notes filled in (as the build does), tags removed, the TeX delimiters \( \) dropped, entities
// decoded and white space folded, so that "the product is -20 - 5i - 17j" quotes
// "The product is \(-20 - 5i - 17j\)" as written. Display equations stay, fenced by \[ \], so that
// a check can tell prose and inline maths from them.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expandIncludes } from '../../../scripts/prerender.ts';

const SRC = resolve(import.meta.dirname, '../../../src');

/** Tags that sit inside a sentence (dropped without a space) and tags that end a block (a space). */
const INLINE_TAGS = /<\/?(?:b|i|em|strong|a|span|code|time|wbr|abbr|sub|sup|q|cite)\b[^>]*>/g;

/** The article's text, from <main> to its list of sources, folded as described above. */
export function articleText(): string {
  const page = expandIncludes(readFileSync(resolve(SRC, 'index.html'), 'utf8'), SRC).html;
  const main = page.slice(page.indexOf('<main'), page.indexOf('<section id="references"'));
  return main
    .replace(/<!--[\s\S]*?-->/g, ' ')
    .replace(INLINE_TAGS, '')
    .replace(/<[^>]+>/g, ' ')
    .replace(/\\\(|\\\)/g, '')
    .replace(/&lt;/g, '<')
    .replace(/&gt;/g, '>')
    .replace(/&quot;/g, '"')
    .replace(/&amp;/g, '&')
    .replace(/\s+/g, ' ');
}

/** [start, end) of every display equation (\[ … \]) and of the timeline, which states dates, not mathematics. */
export function uncountedRanges(text: string): [number, number][] {
  const ranges: [number, number][] = [];
  for (const m of text.matchAll(/\\\[[\s\S]*?\\\]/g)) ranges.push([m.index, m.index + m[0].length]);
  const timeline = text.indexOf('How it was found: a timeline');
  const after = text.indexOf('Where the paper’s history is loose');
  if (timeline >= 0 && after > timeline) ranges.push([timeline, after]);
  return ranges;
}
