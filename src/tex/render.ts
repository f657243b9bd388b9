// A MathML tree → markup (for pages written at build time, by scripts/prerender.ts) or → DOM
// elements (for the live readouts, built with createElementNS, never from markup).

import { parseTex } from './parse.ts';
import { breakPieces } from './lines.ts';
import type { MathNode } from './tree.ts';

const ESCAPES: Record<string, string> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
const escape = (s: string): string => s.replace(/[&<>"]/g, (c) => ESCAPES[c]!);

/** The tree as MathML markup, for pages written at build time (every text and value escaped). */
export function toMarkup(node: MathNode | string): string {
  if (typeof node === 'string') return escape(node);
  const attrs = Object.entries(node.attrs ?? {})
    .map(([k, v]) => ` ${k}="${escape(v)}"`)
    .join('');
  return `<${node.tag}${attrs}>${node.children.map(toMarkup).join('')}</${node.tag}>`;
}

function build(node: MathNode | string): Node {
  if (typeof node === 'string') return document.createTextNode(node);
  const element = document.createElementNS('http://www.w3.org/1998/Math/MathML', node.tag);
  for (const [k, v] of Object.entries(node.attrs ?? {})) element.setAttribute(k, v);
  for (const child of node.children) element.append(build(child));
  return element;
}

/** The body of a parsed equation: the children of <math><semantics><mrow>. */
function bodyOf(root: MathNode): readonly MathNode[] {
  const semantics = root.children[0] as MathNode;
  return (semantics.children[0] as MathNode).children as MathNode[];
}

/**
 * Typesets `tex` into `target`, replacing what was there. An equation with places to break (lines.ts) becomes a run of
 * inline <math> pieces that wraps like words (a display equation's pieces keep display style, and the run is a block of
 * its own), in a <span class="tex-lines"> that keeps the whole TeX source in its data-tex (the pieces have no
 * annotation of their own).
 */
export function renderTex(target: Element, tex: string, display = false): void {
  const { root, errors } = parseTex(tex, display);
  // A demo wrote TeX outside the subset: a bug, said once on the console (which every browser test
  // watches), and shown in place as an <merror>.
  if (errors.length) console.warn(`tex: ${errors.join('; ')} in ${JSON.stringify(tex)}`);
  const pieces = breakPieces(bodyOf(root));
  if (pieces.length < 2) {
    target.replaceChildren(build(root));
    return;
  }
  const lines = document.createElement('span');
  lines.setAttribute('class', display ? 'tex-lines tex-lines--display' : 'tex-lines');
  lines.setAttribute('data-tex', tex);
  const attrs: Record<string, string> = display ? { class: 'tex', displaystyle: 'true' } : { class: 'tex' };
  pieces.forEach((piece, i) => {
    if (i > 0) lines.append(document.createElement('wbr'));
    lines.append(build({ tag: 'math', attrs, children: [{ tag: 'mrow', children: piece }] }));
  });
  target.replaceChildren(lines);
}

const INLINE_TEX = /\\\(([\s\S]*?)\\\)/g;

/** Writes text with inline TeX \( … \) into `target`: the words as text nodes, each formula typeset as renderTex does. */
export function renderInlineText(target: Element, text: string): void {
  const parts: Node[] = [];
  let at = 0;
  for (const match of text.matchAll(INLINE_TEX)) {
    if (match.index > at) parts.push(document.createTextNode(text.slice(at, match.index)));
    const slot = document.createElement('span');
    slot.className = 'tex-inline';
    renderTex(slot, match[1] ?? '');
    parts.push(slot);
    at = match.index + match[0].length;
  }
  if (at < text.length) parts.push(document.createTextNode(text.slice(at)));
  target.replaceChildren(...parts);
}
