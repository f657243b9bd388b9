// What the typesetter's tests compare: a MathML tree in a compact text form.
import { expect } from 'vitest';
import { parseTex, type MathNode } from '../../../src/tex/index.ts';

/** A compact text form of a tree: tag(children), text in quotes, attributes in brackets. */
export function show(node: MathNode | string): string {
  if (typeof node === 'string') return JSON.stringify(node);
  const attrs = node.attrs ? `[${Object.entries(node.attrs).map(([k, v]) => `${k}=${v}`).join(' ')}]` : '';
  return `${node.tag}${attrs}(${node.children.map(show).join(' ')})`;
}

/** The tree inside <math><semantics><mrow>…, without the annotation (and a parse without errors). */
export function body(tex: string): string {
  const { root, errors } = parseTex(tex);
  expect(errors).toEqual([]);
  return inner(root);
}

/** The same for a parse that may have errors. */
export function inner(root: MathNode): string {
  const semantics = root.children[0] as MathNode;
  const mrow = semantics.children[0] as MathNode;
  return mrow.children.map(show).join(' ');
}
