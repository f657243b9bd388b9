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
      createTextNode: (text: string) => new FakeNode(null, '#text', text),
    });
    const target = new FakeNode(null, 'div');
    target.replaceChildren(new FakeNode(null, 'span'));
    renderTex(target as unknown as Element, tex, display);
    return target;
  }

  it('builds the same tree as the markup, in the MathML namespace, replacing what was there', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    for (const [tex, display] of [['q_0 = \\tfrac{1}{2} + \\vec v', false], ['\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix} \\tag{6}', true]] as const) {
      const target = render(tex, display);
      expect(target.children).toHaveLength(1);
      expect(target.children[0]!.markup()).toBe(toMarkup(parseTex(tex, display).root));
      const elements = (n: FakeNode): FakeNode[] => (n.tag === '#text' ? [] : [n, ...n.children.flatMap(elements)]);
      expect(new Set(elements(target.children[0]!).map((n) => n.namespace))).toEqual(new Set(['http://www.w3.org/1998/Math/MathML']));
    }
    expect(warn).not.toHaveBeenCalled();
  });

  it('says TeX outside the subset once on the console, and shows it in place', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const target = render('\\sqrt[3]{x} + \\foo');
    expect(warn.mock.calls).toEqual([['tex: optional argument of \\sqrt; unknown command \\foo in "\\\\sqrt[3]{x} + \\\\foo"']]);
    expect(target.children[0]!.markup()).toContain('<merror><mtext>\\sqrt</mtext></merror>');
  });
});
