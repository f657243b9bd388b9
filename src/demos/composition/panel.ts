// The composition panel: a table that reads each product as two turns in order, for the frame
// chosen, and where the aircraft's nose ends up.
import { h } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { deg, vecWords } from '../common/format.ts';
import type { CompositionOutputs, CompositionParams } from './index.ts';
import './style.css';

export function createPanel(_tools: PanelTools<CompositionParams>): DemoPanel<CompositionParams, CompositionOutputs> {
  const caption = h('caption', {}, 'Each product read as two turns');
  const rows = (['PQ', 'QP'] as const).map((name) => {
    const cells = [h('td'), h('td'), h('td')];
    return { name, cells, row: h('tr', { 'data-product': name }, h('th', { scope: 'row' }, name), ...cells) };
  });
  const table = h(
    'table',
    { class: 'co-table' },
    caption,
    h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'Product'), h('th', { scope: 'col' }, 'First'), h('th', { scope: 'col' }, 'Then'), h('th', { scope: 'col' }, 'Nose along'))),
    h('tbody', {}, ...rows.map((r) => r.row)),
  );
  const rule = h('p', { class: 'co-rule' });
  const element = h('div', { class: 'co-panel' }, table, rule);
  return {
    element,
    update(p, o) {
      const world = p.frame === 'world';
      const turn = (name: string, other: string, angle: number, turned: boolean): string =>
        `${name}: ${deg(angle)} about ${name}'s axis${turned ? `, as ${other} has turned it` : world ? ', fixed in the world' : ''}`;
      const data = [
        { first: o.leftFirst, second: o.leftSecond, a1: o.leftFirstAngle, a2: o.leftSecondAngle, nose: o.nosePQ },
        { first: o.rightFirst, second: o.rightSecond, a1: o.rightFirstAngle, a2: o.rightSecondAngle, nose: o.noseQP },
      ];
      rows.forEach((r, i) => {
        const d = data[i]!;
        r.cells[0]!.textContent = turn(d.first, d.second, d.a1, false);
        r.cells[1]!.textContent = turn(d.second, d.first, d.a2, !world);
        r.cells[2]!.textContent = vecWords(d.nose, 2);
      });
      rule.textContent = world
        ? 'About fixed world axes a product acts from right to left: in PQ the right-hand factor Q turns first, and P is applied to the result.'
        : 'About the aircraft’s own axes a product reads from left to right: in PQ, P turns first, then Q turns about the axis as P has moved it.';
    },
  };
}
