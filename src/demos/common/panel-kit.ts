// Small pieces for the derivation panels of part 2 (rotate-vector, why-sandwich, matrix-form,
// errata): a TeX slot that typesets only when its text changes, and a list of derivation steps
// whose lines are TeX. DOM is built with h(); src/tex writes the typeset MathML.
import './panel-kit.css';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import { renderTex } from '../../tex/index.ts';

export interface TexSlot {
  readonly element: HTMLElement;
  set(tex: string): void;
}

/** A span (or div, for display maths) holding one TeX expression, typeset again only when it changes. */
export function texSlot(display = false, className = ''): TexSlot {
  const element = h(display ? 'div' : 'span', { class: `${display ? 'pk-display' : 'pk-inline'} ${className}`.trim() });
  if (display) keyboardScrollable(element);
  let last: string | null = null;
  return {
    element,
    set(tex) {
      if (tex === last) return;
      last = tex;
      renderTex(element, tex, display);
    },
  };
}

export interface StepContent {
  /** A short sentence saying what the step does. */
  readonly text: string;
  /** Display lines, TeX. */
  readonly tex: readonly string[];
  /** An optional remark under the lines (plain text). */
  readonly note?: string;
}

export interface StepItem {
  readonly element: HTMLLIElement;
  set(content: StepContent): void;
}

/**
 * Step `number` of a derivation: its sentence, its TeX lines and a note, kept in step with set(). The number is its
 * own (the li's value): a stepper hides the other steps, and the list would number the one it shows “1.”.
 */
export function stepItem(number: number): StepItem {
  const text = h('p', { class: 'pk-step-text' });
  const lines = keyboardScrollable(h('div', { class: 'pk-step-lines' }));
  const note = h('p', { class: 'pk-step-note', hidden: true });
  const element = h('li', { class: 'pk-step', value: number }, text, lines, note);
  const slots: TexSlot[] = [];
  return {
    element,
    set(content) {
      if (text.textContent !== content.text) text.textContent = content.text;
      content.tex.forEach((t, i) => {
        let slot = slots[i];
        if (!slot) {
          slot = texSlot(true);
          slots.push(slot);
          lines.append(slot.element);
        }
        slot.set(t);
      });
      while (slots.length > content.tex.length) slots.pop()!.element.remove();
      note.hidden = !content.note;
      if ((note.textContent ?? '') !== (content.note ?? '')) note.textContent = content.note ?? '';
    },
  };
}
