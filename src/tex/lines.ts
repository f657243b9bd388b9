// Where a live inline equation may break across lines. MathML lays out one <math> as a single unbreakable box, so a
// long readout such as "Q = cos θ/2 + û sin θ/2 = 0.707 + 0.707k" either overflows its column or is cut off at its
// edge. TeX breaks an inline formula after a relation and at a binary operator of its outermost level; the live
// equations are cut into pieces at those places, each piece its own <math>, and the browser wraps between them like
// words. A piece ends with its relation (=, ≈, →, …), or a comma between formulas; a binary + or − starts the next
// piece, so that no line ends in "+" and the continued line says it continues. Nothing inside a group, a fraction,
// \left…\right or a matrix is cut.

import type { MathNode } from './tree.ts';

const RELATIONS = new Set(['=', '≈', '≠', '≡', '<', '>', '≤', '≥', '→', '↦', '⟼', '⟶', '⇒', '⇔', '∈']);
const BINARY = new Set(['+', '−', '±', '∓']);
const COMMA = new Set([',']);

const isMo = (n: MathNode, set: ReadonlySet<string>): boolean =>
  n.tag === 'mo' && n.children.length === 1 && set.has(n.children[0] as string) && n.attrs?.form !== 'prefix';

/** An operator at the edge of a piece is the first or the last of its row, where MathML would take it for a prefix or a
 * postfix (and space it so); it keeps its infix spacing. */
function asInfix(n: MathNode): MathNode {
  return { ...n, attrs: { ...n.attrs, form: 'infix' } };
}

const OPEN = new Set(['(', '[']);
const CLOSE = new Set([')', ']']);

/**
 * The outermost row of an inline equation cut where TeX would break it: after each relation, and before each binary
 * + or − (one that follows something, not a sign). A comma is a place to break only outside brackets, between two
 * formulas of a list ("v = i, w = k"), so that a vector (0.5, −1, 2) stays in one piece. One piece when there is
 * nowhere to break.
 */
export function breakPieces(body: readonly MathNode[]): MathNode[][] {
  const pieces: MathNode[][] = [];
  let current: MathNode[] = [];
  let depth = 0;
  const cut = (): void => {
    if (current.length) pieces.push(current);
    current = [];
  };
  body.forEach((node, i) => {
    const last = i === body.length - 1;
    if (isMo(node, OPEN)) depth++;
    else if (isMo(node, CLOSE)) depth = Math.max(0, depth - 1);
    if (isMo(node, BINARY) && current.length && !last) {
      cut();
      current.push(asInfix(node));
    } else if (isMo(node, RELATIONS) && i > 0 && !last) {
      current.push(asInfix(node));
      cut();
    } else if (isMo(node, COMMA) && depth === 0 && i > 0 && !last) {
      current.push(node);
      cut();
    } else current.push(node);
  });
  cut();
  return pieces;
}
