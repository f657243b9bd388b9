// The tree as MathML markup (toMarkup, for the pages written at build time) and as elements
// (renderTex, for the live readouts), here into a stand-in for the DOM that records what is built.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { parseTex, renderTex, toMarkup } from '../../../src/tex/index.ts';

describe('tex → MathML', () => {
  it('writes markup with every text and value escaped', () => {
    expect(toMarkup(parseTex('\\text{<b>&"}').root)).toBe(
      '<math class="tex"><semantics><mrow><mtext>&lt;b&gt;&amp;&quot;</mtext></mrow><annotation encoding="application/x-tex">\\text{&lt;b&gt;&amp;&quot;}</annotation></semantics></math>',
    );
  });
});

/** A stand-in for a DOM node: what renderTex creates, written back as markup to compare. */
class FakeNode {
  readonly attrs: [string, string][] = [];
  children: FakeNode[] = [];
  constructor(
    readonly namespace: string | null,
    readonly tag: string,
    readonly text = '',
  ) {}
  setAttribute(k: string, v: string): void {
    this.attrs.push([k, v]);
  }
  append(child: FakeNode): void {
    this.children.push(child);
  }
  replaceChildren(...children: FakeNode[]): void {
    this.children = children;
  }
  markup(): string {
    if (this.tag === '#text') return toMarkup(this.text);
    return `<${this.tag}${this.attrs.map(([k, v]) => ` ${k}="${toMarkup(v)}"`).join('')}>${this.children.map((c) => c.markup()).join('')}</${this.tag}>`;
  }
}

describe('renderTex', () => {
  afterEach(() => {
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
  });

  function render(tex: string, display = false): FakeNode {
    vi.stubGlobal('document', {
      createElementNS: (ns: string, tag: string) => new FakeNode(ns, tag),
      createElement: (tag: string) => new FakeNode('http://www.w3.org/1999/xhtml', tag),
      createTextNode: (text: string) => new FakeNode(null, '#text', text),
    });
    const target = new FakeNode(null, 'div');
    target.replaceChildren(new FakeNode(null, 'span'));
    renderTex(target as unknown as Element, tex, display);
    return target;
  }

  it('builds the same tree as the markup, in the MathML namespace, replacing what was there', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    for (const [tex, display] of [['q_0 \\tfrac{1}{2} {\\vec v + w}', false], ['\\left(a = b + c\\right)', false], ['q \\cdot i', true], ['\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix} \\tag{6}', true]] as const) {
      const target = render(tex, display);
      expect(target.children).toHaveLength(1);
      expect(target.children[0]!.markup()).toBe(toMarkup(parseTex(tex, display).root));
      const elements = (n: FakeNode): FakeNode[] => (n.tag === '#text' ? [] : [n, ...n.children.flatMap(elements)]);
      expect(new Set(elements(target.children[0]!).map((n) => n.namespace))).toEqual(new Set(['http://www.w3.org/1998/Math/MathML']));
    }
    expect(warn).not.toHaveBeenCalled();
  });

  it('cuts a live inline equation into pieces that wrap: after = and a comma between formulas, before a binary + or −, never inside a group', () => {
    const target = render('Q = \\cos 30^\\circ + k \\sin 30^\\circ = (0.5, -0.25) - {a + b}, v = i');
    expect(target.children).toHaveLength(1);
    const lines = target.children[0]!;
    expect(lines.tag).toBe('span');
    expect(lines.attrs).toEqual([
      ['class', 'tex-lines'],
      ['data-tex', 'Q = \\cos 30^\\circ + k \\sin 30^\\circ = (0.5, -0.25) - {a + b}, v = i'],
    ]);
    const maths = lines.children.filter((c) => c.tag === 'math');
    // Between pieces, a <wbr>: a place to break that takes no room.
    expect(lines.children.map((c) => c.tag)).toEqual(['math', 'wbr', 'math', 'wbr', 'math', 'wbr', 'math', 'wbr', 'math', 'wbr', 'math', 'wbr', 'math']);
    const text = (n: FakeNode): string => (n.tag === '#text' ? n.text.replace('\u2061', '') : n.children.map(text).join(''));
    // A comma inside brackets is not a place to break (the vector stays whole); one between formulas is.
    expect(maths.map(text)).toEqual(['Q=', 'cos30∘', '+ksin30∘=', '(0.5,−0.25)', '−a+b,', 'v=', 'i']);
    // The operators at a piece's edge keep the spacing they have between two terms.
    expect(maths[0]!.markup()).toContain('<mo form="infix">=</mo>');
    expect(maths[2]!.markup()).toContain('<mo form="infix">+</mo>');
    // A sign is not a place to break: −0.25 stays one number.
    expect(maths[3]!.markup()).toContain('<mn>−0.25</mn>');
  });

  it('cuts a display equation too, into pieces in display style that make a block of their own', () => {
    const target = render('M = \\begin{pmatrix} 1 & 0 \\\\ 0 & 1 \\end{pmatrix}', true);
    const lines = target.children[0]!;
    expect(lines.attrs[0]).toEqual(['class', 'tex-lines tex-lines--display']);
    const maths = lines.children.filter((c) => c.tag === 'math');
    expect(maths).toHaveLength(2);
    for (const m of maths) expect(m.attrs).toEqual([['class', 'tex'], ['displaystyle', 'true']]);
  });

  it('says TeX outside the subset once on the console, and shows it in place', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const target = render('\\sqrt[3]{x} + \\foo');
    expect(warn.mock.calls).toEqual([['tex: optional argument of \\sqrt; unknown command \\foo in "\\\\sqrt[3]{x} + \\\\foo"']]);
    expect(target.children[0]!.markup()).toContain('<merror><mtext>\\sqrt</mtext></merror>');
  });
});
