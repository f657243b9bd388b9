// Live readouts: a demo's numbers and live equations (TeX typeset as MathML by ./tex.ts). The host
// calls update() at most once per animation frame; an unchanged line is not typeset again. A question may conceal
// lines by their label until the reader has answered (src/ui/question.ts): they say so instead of their value.
import type { Readout } from '../demos/contract.ts';
import { h, keyboardScrollable } from '../dom/dom.ts';
import { renderTex } from '../tex/index.ts';

export interface ReadoutPanel {
  readonly element: HTMLElement;
  update(readouts: readonly Readout[], concealed?: ReadonlySet<string>): void;
}

export const CONCEALED_TEXT = 'Hidden until you answer the question below';
const NONE: ReadonlySet<string> = new Set();

export function buildReadouts(): ReadoutPanel {
  const element = h('div', { class: 'demo-readouts' });
  const rows: { key: string; row: HTMLElement; value: HTMLElement }[] = [];
  return {
    element,
    update(readouts, concealed = NONE) {
      readouts.forEach((r, i) => {
        let slot = rows[i];
        if (!slot) {
          const value = keyboardScrollable(h('div', { class: 'readout-value' }));
          const row = h('div', { class: 'readout' }, h('div', { class: 'readout-label' }), value);
          element.append(row);
          slot = { key: '', row, value };
          rows.push(slot);
        }
        const hidden = concealed.has(r.label);
        const key = hidden ? 'concealed' : 'tex' in r ? `tex:${r.display ? 'd' : 'i'}:${r.tex}` : `text:${r.text}`;
        const label = slot.row.firstElementChild as HTMLElement;
        if (label.textContent !== r.label) label.textContent = r.label;
        if (slot.key === key) return;
        slot.key = key;
        slot.value.classList.toggle('readout-concealed', hidden);
        if (hidden) {
          slot.value.classList.remove('readout-display');
          slot.value.textContent = CONCEALED_TEXT;
        } else if ('tex' in r) {
          slot.value.classList.toggle('readout-display', !!r.display);
          renderTex(slot.value, r.tex, !!r.display);
        } else {
          slot.value.classList.remove('readout-display');
          slot.value.textContent = r.text;
        }
      });
      while (rows.length > readouts.length) rows.pop()!.row.remove();
    },
  };
}
