// The panel of matrix-form: the live 3×3 matrix built from Q (eq. 11), the glRotated matrix of eq. 1
// for the same axis and angle, their largest difference, and the transpose (Q* v Q, the turn by −θ), with
// w = M v written out for the matrix in use. Each matrix also carries its entries at full precision
// in data-values, for checking against another library.
import { h } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, texMatrix, texNum } from '../common/format.ts';
import { texSlot } from '../common/panel-kit.ts';
import type { MatrixFormOutputs, MatrixFormParams } from './index.ts';
import './style.css';

interface Card {
  readonly element: HTMLElement;
  readonly tex: ReturnType<typeof texSlot>;
  readonly note: HTMLElement;
  readonly badge: HTMLElement;
}

function card(key: string, title: string): Card {
  const tex = texSlot(true);
  const note = h('p', { class: 'mf-note' });
  const badge = h('span', { class: 'mf-badge', hidden: true }, 'in use');
  const element = h('div', { class: 'mf-card', 'data-matrix': key }, h('h3', { class: 'mf-title' }, title, ' ', badge), tex.element, note);
  return { element, tex, note, badge };
}

function column(v: readonly number[]): string {
  return `\\begin{bmatrix} ${v.map((x) => texNum(x)).join(' \\\\ ')} \\end{bmatrix}`;
}

export function createMatrixPanel(_tools: PanelTools<MatrixFormParams>): DemoPanel<MatrixFormParams, MatrixFormOutputs> {
  const fromQ = card('quaternion', 'From Q (eq. 11)');
  const gl = card('glrotated', 'glRotated (eq. 1)');
  const tr = card('transpose', 'The transpose');
  const diff = h('p', { class: 'mf-diff' });
  const product = texSlot(true);
  const element = h(
    'section',
    { class: 'mf-panel', 'aria-label': 'The matrices of the turn' },
    h('div', { class: 'mf-cards' }, fromQ.element, gl.element, tr.element),
    diff,
    h('div', { class: 'mf-product' }, product.element),
  );

  return {
    element,
    placement: 'below',
    update(p, o) {
      fromQ.tex.set(`M(Q) = ${texMatrix(o.matrix, 3, 3)}`);
      fromQ.note.textContent = 'Built from q₀, q₁, q₂, q₃ alone: no sine or cosine of θ is needed once Q is known.';
      gl.tex.set(`R_u(\\theta) = ${texMatrix(o.glMatrix, 3, 3)}`);
      gl.note.textContent = `From the axis and c = cos θ = ${num(Math.cos((p.angle * Math.PI) / 180))}, s = sin θ = ${num(Math.sin((p.angle * Math.PI) / 180))}, with the third row corrected.`;
      tr.tex.set(`M(Q)^{\\mathsf T} = ${texMatrix(o.transposed, 3, 3)}`);
      tr.note.textContent = `Rows become columns. M Mᵀ = I (largest error ${num(o.inverseError, 6)}), so Mᵀ undoes M: it is the matrix of Q* v Q, the turn by −θ about the same axis, which is eq. 1's R_u(−θ) (largest difference ${num(o.transposeVsOpposite, 6)}).`;
      fromQ.element.dataset.values = o.matrix.join(',');
      gl.element.dataset.values = o.glMatrix.join(',');
      tr.element.dataset.values = o.transposed.join(',');
      fromQ.badge.hidden = p.transpose;
      tr.badge.hidden = !p.transpose;
      fromQ.element.classList.toggle('mf-card--applied', !p.transpose);
      tr.element.classList.toggle('mf-card--applied', p.transpose);
      diff.textContent = `Largest difference between M(Q) and R_u(θ): ${num(o.maxDiff, 6)}. The two matrices are the same turn, built two ways.`;
      diff.dataset.value = String(o.maxDiff);
      const name = p.transpose ? 'M^{\\mathsf T}' : 'M';
      product.set(`w = ${name}\\,v = ${texMatrix(o.applied, 3, 3)}${column(p.v)} = ${column(o.w)}`);
    },
  };
}
