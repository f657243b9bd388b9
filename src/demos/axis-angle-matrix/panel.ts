// The live 4×4 matrix of eq. 1 as a table of buttons: each entry shows the term that makes it and
// its value; choosing one shows the term with c, s and û substituted, which column it belongs to
// (where i, j or k goes), and, for the two entries the paper misprinted, what the print would give.
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num } from '../common/format.ts';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import { renderTex } from '../../tex/index.ts';
import { CELL_KEY, type AxisAngleMatrixOutputs, type AxisAngleMatrixParams } from './index.ts';
import {
  MISPRINT,
  PRINTED_RULES,
  RULES,
  entryVerdictWords,
  misprintSubstitutedTex,
  ruleSubstitutedTex,
  ruleTex,
  ruleValue,
  type EntryRule,
  type MisprintedEntry,
} from '../common/eq1.ts';
import './style.css';

const UNITS = ['i', 'j', 'k'] as const;

function words(rule: EntryRule): string {
  const u = (a: number): string => `u${'xyz'[a]}`;
  switch (rule.kind) {
    case 'const':
      return String(rule.value);
    case 'diag':
      return `c + (1 − c) ${u(rule.a)} squared`;
    case 'off':
      return `(1 − c) ${u(rule.a)} ${u(rule.b)} ${rule.sign > 0 ? 'plus' : 'minus'} s ${u(rule.d)}`;
  }
}


export function createPanel(tools: PanelTools<AxisAngleMatrixParams>): DemoPanel<AxisAngleMatrixParams, AxisAngleMatrixOutputs> {
  let selected = tools.local.get<number>(CELL_KEY) ?? 0;
  const buttons: HTMLButtonElement[] = [];
  const values: HTMLElement[] = [];
  const saids: HTMLElement[] = [];
  const body = h('tbody');
  for (let r = 0; r < 4; r++) {
    const tr = h('tr');
    for (let c = 0; c < 4; c++) {
      const i = r * 4 + c;
      const rule = RULES[i]!;
      // The accessible name: a hidden "Row 1, column 1: <term in words> =" and then the visible value.
      const sym = rule.kind === 'const' ? null : h('span', { class: 'aam-sym', 'aria-hidden': 'true' });
      if (sym) renderTex(sym, ruleTex(rule));
      const said = h('span', { class: 'visually-hidden' });
      const value = h('span', { class: rule.kind === 'const' ? 'aam-val aam-val--const' : 'aam-val' });
      const misprinted = PRINTED_RULES[i] !== undefined;
      const button = h(
        'button',
        { type: 'button', class: `aam-cell${misprinted ? ' aam-cell--misprint' : ''}`, 'aria-pressed': 'false', 'data-cell': i },
        said,
        sym,
        value,
        misprinted ? h('span', { class: 'aam-tag' }, 'misprinted in the paper') : null,
      );
      saids.push(said);
      button.addEventListener('click', () => select(i));
      buttons.push(button);
      values.push(value);
      tr.append(h('td', {}, button));
    }
    body.append(tr);
  }
  const caption = h('caption', { class: 'visually-hidden' }, 'The matrix of eq. 1, entry by entry');
  const intro = h('p', { class: 'aam-intro' });
  const table = h('table', { class: 'aam-matrix' }, caption, body);
  const where = h('p', { class: 'aam-where' });
  const equation = keyboardScrollable(h('div', { class: 'aam-eq' }));
  const meaning = h('p', { class: 'aam-meaning' });
  const printed = h('div', { class: 'aam-printed' });
  const detail = h('div', { class: 'aam-detail', 'aria-live': 'polite' }, where, equation, meaning, printed);
  const element = h(
    'div',
    { class: 'aam-panel' },
    intro,
    h('div', { class: 'aam-scroll' }, table),
    detail,
  );

  let last: { p: AxisAngleMatrixParams; o: AxisAngleMatrixOutputs } | null = null;

  function select(i: number): void {
    selected = i;
    tools.local.set(CELL_KEY, i);
    if (last) update(last.p, last.o);
  }

  function update(p: AxisAngleMatrixParams, o: AxisAngleMatrixOutputs): void {
    last = { p, o };
    const u = o.unitAxis;
    intro.textContent = `Each entry of the matrix is one term of eq. 1, here with β = ${num(p.angle, 1)}°, c = cos β = ${num(o.c)}, s = sin β = ${num(o.s)} and û = (${u.map((x) => num(x)).join(', ')}). Choose an entry to see it with the numbers put in.`;
    const col = selected % 4;
    const row = Math.floor(selected / 4);
    RULES.forEach((rule, i) => {
      const v = ruleValue(rule, u, o.c, o.s);
      values[i]!.textContent = num(v);
      const b = buttons[i]!;
      b.setAttribute('aria-pressed', String(i === selected));
      b.classList.toggle('aam-cell--column', i % 4 === col && col < 3 && Math.floor(i / 4) < 3);
      saids[i]!.textContent = `Row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}: ${rule.kind === 'const' ? '' : `${words(rule)} = `}`;
    });
    const rule = RULES[selected]!;
    where.textContent = `Row ${row + 1}, column ${col + 1}:`;
    renderTex(equation, `R_{${row + 1}${col + 1}} = ${ruleTex(rule)}${rule.kind === 'const' ? '' : ` = ${ruleSubstitutedTex(rule, u, o.c, o.s)}`}`);
    if (col < 3 && row < 3) {
      const image = [o.imageI, o.imageJ, o.imageK][col]!;
      meaning.textContent = `Column ${col + 1} is where ${UNITS[col]} goes: R ${UNITS[col]} = (${image.map((x) => num(x)).join(', ')}), drawn as the arrow “R${UNITS[col]}”. This entry is its ${'xyz'[row]} component.`;
    } else if (col === 3 && row < 3) {
      meaning.textContent =
        'The last column would hold a translation (t_x, t_y, t_z): a homogeneous matrix can move a point as well as turn it. glRotated turns about the origin, so this entry is 0.';
    } else if (row === 3 && col < 3) {
      meaning.textContent =
        'The last row 0 0 0 1 keeps the fourth coordinate w as it was: 1 for a point, 0 for a direction. The paper prints only three numbers in this row; it should read 0 0 0 1.';
    } else {
      meaning.textContent = 'The corner 1 keeps w = 1, so a point stays a point.';
    }
    const wrong = PRINTED_RULES[selected];
    printed.replaceChildren();
    if (wrong) {
      const entry = selected as MisprintedEntry;
      const eq = h('span');
      renderTex(eq, `${ruleTex(wrong)} = ${ruleSubstitutedTex(wrong, u, o.c, o.s)}`);
      // Printed − correct, entry-wise (the formula of common/eq1.ts equals it).
      const difference = ruleValue(wrong, u, o.c, o.s) - ruleValue(rule, u, o.c, o.s);
      const gapEq = keyboardScrollable(h('div', { class: 'aam-eq' }));
      renderTex(gapEq, `P_{${row + 1}${col + 1}} - R_{${row + 1}${col + 1}} = ${MISPRINT[entry].tex} = ${misprintSubstitutedTex(entry, u, o.c, difference)}`);
      printed.append(
        h('p', {}, h('span', { class: 'erratum-tag' }, 'Erratum'), ' The paper prints this entry as ', eq, '. Printed minus correct:'),
        gapEq,
        h('p', {}, entryVerdictWords(entry, p.axis, p.angle, difference, o.printedDet)),
      );
    }
  }

  return {
    element,
    placement: 'below',
    update,
  };
}
