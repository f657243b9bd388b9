// The typesetter's output: a MathML tree of plain objects (testable without a DOM), and the small
// constructors the parser and the commands build it with.

export interface MathNode {
  readonly tag: string;
  readonly attrs?: Readonly<Record<string, string>>;
  readonly children: readonly (MathNode | string)[];
}

export function el(tag: string, children: (MathNode | string)[], attrs?: Record<string, string>): MathNode {
  return attrs ? { tag, attrs, children } : { tag, children };
}

/** One node for a run of nodes: itself if it is one, else an <mrow>. */
export function row(children: MathNode[]): MathNode {
  return children.length === 1 ? children[0]! : el('mrow', children);
}

export function mi(text: string): MathNode {
  return el('mi', [text]);
}

export function mo(text: string): MathNode {
  return el('mo', [text]);
}

export function space(width: string): MathNode {
  return el('mspace', [], { width });
}

/** Something outside the subset, shown in place as it was typed. */
export function merror(text: string): MathNode {
  return el('merror', [el('mtext', [text])]);
}
