// The step-through panel of rotate-vector: the paper's algebra of §4 (Q v Q* worked out with the
// product rule of eq. 6, the cross product as a determinant) with the reader's numbers, one step at
// a time or all at once. With the preset "The paper's example" it is the paper's own computation
// (u = i, the paper's angle α = 45°, v = j), written exactly (√2/2), with the slips of the printed
// lines corrected.
import { conjugate, cross, dot3, multiply, pure, scale3, type Quat, type Vec3 } from '../../math/index.ts';
import { h } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { degKeep, vecWords } from '../common/format.ts';
import { texExact, texQuatTerms, texVecTerms, wordsExact } from '../common/exact.ts';
import type { RotateVectorOutputs, RotateVectorParams } from './index.ts';
import { stepItem, type StepContent } from '../common/panel-kit.ts';

/** Vector terms added up in TeX: "\tfrac12 j + \tfrac12 k - \tfrac12 j + \tfrac12 k" (zero terms left out). */
function sumOfTerms(vectors: readonly Vec3[]): string {
  const parts = vectors.map((v) => texVecTerms(v)).filter((t) => t !== '0');
  if (parts.length === 0) return '0';
  return parts.join(' + ').replace(/\+ -/g, '- ');
}

function paren(tex: string): string {
  return `(${tex})`;
}

export function stepsFor(p: RotateVectorParams, o: RotateVectorOutputs): StepContent[] {
  const forward = p.operator === 'qvq*';
  const q = o.q;
  const qc = conjugate(q);
  const a: Quat = forward ? q : qc;
  const b: Quat = forward ? qc : q;
  const aVec: Vec3 = [a[1], a[2], a[3]];
  const bVec: Vec3 = [b[1], b[2], b[3]];
  const v = p.v;
  const x = multiply(a, pure(v));
  const xVec: Vec3 = [x[1], x[2], x[3]];
  const whole = multiply(x, b);
  const aName = forward ? 'Q' : 'Q^{*}';
  const bName = forward ? 'Q^{*}' : 'Q';
  const op = `${aName}\\,v\\,${bName}`;
  const paper = p.encoding === 'paper';
  // The angle in Q: the paper's α, or half the turn θ (the same number, o.halfAngle).
  const sym = paper ? '\\alpha' : '\\tfrac{\\theta}{2}';
  const half = o.halfAngle;

  const b0x = scale3(xVec, b[0]);
  const x0b = scale3(bVec, x[0]);
  const xb = cross(xVec, bVec);
  const e = (n: number): string => texExact(n);
  // The turn w makes from v, counter-clockwise about u when positive: θ for Q v Q*, −θ for Q* v Q.
  const made = forward ? o.turn : -o.turn;
  const sense = made > 0 ? 'counter-clockwise' : 'clockwise';
  const which = paper ? `θ = 2α = ${degKeep(o.turn)}, twice the paper's angle α in Q` : `θ = ${degKeep(o.turn)}`;
  const result =
    made === 0
      ? `So w = ${vecWords(o.w)}: a turn by 0° leaves v where it is.`
      : `So w = ${vecWords(o.w)}: v turned by ${degKeep(Math.abs(made))} about u, ${sense} seen from the tip of u (${forward ? `the turn ${which}` : `Q* v Q turns by −θ; ${which}`}).`;
  return [
    {
      text: paper
        ? "The unit quaternion in the paper's encoding, with the paper's angle α (half the turn θ), and its conjugate (eq. 9): the same angle with the sign of u flipped."
        : 'The unit quaternion of the turn θ, with the half angle θ/2, and its conjugate (eq. 9).',
      tex: [
        `Q = \\cos ${sym} + \\hat u \\sin ${sym},\\qquad ${sym} = ${e(half)}^\\circ,\\quad \\hat u = ${texVecTerms(o.unitAxis)}`,
        `Q = ${texQuatTerms(q)},\\qquad Q^{*} = ${texQuatTerms(qc)}`,
      ],
    },
    {
      text: 'The product to compute, with v written as the pure quaternion 0 + v.',
      tex: [`${op} = ${paren(texQuatTerms(a))}\\,${paren(`0 + ${texVecTerms(v)}`)}\\,${paren(texQuatTerms(b))}`],
    },
    {
      text: `First ${forward ? 'Q v' : 'Q* v'}: write ${forward ? 'Q' : 'Q*'} as its real part a₀ plus its vector part a⃗, ${forward ? 'Q' : 'Q*'} = a₀ + a⃗, and use the product rule (eq. 6), with the real part of v equal to 0:`,
      tex: [
        `(a_0 + \\vec a)(0 + \\vec v) = a_0\\cdot 0 - \\vec a\\cdot\\vec v + 0\\,\\vec a + a_0\\vec v + \\vec a\\times\\vec v`,
        `= ${e(-dot3(aVec, v))} + ${paren(texVecTerms(scale3(v, a[0])))} + ${paren(texVecTerms(cross(aVec, v)))} = ${texQuatTerms(x)}`,
      ],
      note: `Call this x₀ + x⃗: x₀ = ${wordsExact(x[0])} and x⃗ = (${xVec.map((c) => wordsExact(c)).join(', ')}).`,
    },
    {
      text: `Then multiply by ${forward ? 'Q*' : 'Q'} = b₀ + b⃗ (its real part b₀, its vector part b⃗) on the right, with the same rule:`,
      tex: [
        `(x_0 + \\vec x)(b_0 + \\vec b) = x_0 b_0 - \\vec x\\cdot\\vec b + x_0\\vec b + b_0\\vec x + \\vec x\\times\\vec b`,
        `= ${e(x[0] * b[0])} - ${paren(e(dot3(xVec, bVec)))} + ${paren(texVecTerms(x0b))} + ${paren(texVecTerms(b0x))} + \\vec x\\times\\vec b`,
      ],
      note: 'The real part x₀b₀ − x⃗·b⃗ is 0: the result is a vector again, as §3 promised.',
    },
    {
      text: 'The cross product, as a determinant:',
      tex: [
        `\\vec x\\times\\vec b = \\begin{vmatrix} i & j & k \\\\ ${xVec.map(e).join(' & ')} \\\\ ${bVec.map(e).join(' & ')} \\end{vmatrix} = ${texVecTerms(xb)}`,
      ],
    },
    {
      text: 'Add the pieces:',
      tex: [`${op} = ${sumOfTerms([x0b, b0x, xb])} = ${texVecTerms([whole[1], whole[2], whole[3]])}`],
      note: result,
    },
  ];
}

export function createStepsPanel(_tools: PanelTools<RotateVectorParams>): DemoPanel<RotateVectorParams, RotateVectorOutputs> {
  let current = 0;
  let showAll = false;
  const items = Array.from({ length: 6 }, (_, i) => stepItem(i + 1));
  const list = h('ol', { class: 'pk-steps rv-steps' }, ...items.map((i) => i.element));
  const status = h('p', { class: 'rv-step-status', 'aria-live': 'polite' });
  const prev = h('button', { type: 'button', class: 'chip' }, 'Previous step');
  const next = h('button', { type: 'button', class: 'chip' }, 'Next step');
  const all = h('button', { type: 'button', class: 'chip', 'aria-pressed': 'false' }, 'Show all steps');
  const bar = h('div', { class: 'rv-step-bar', role: 'group', 'aria-label': 'Steps of the algebra' }, prev, next, all, status);
  const element = h(
    'section',
    { class: 'rv-panel', 'aria-label': "The paper's algebra of §4, step by step" },
    h('h3', { class: 'pk-heading' }, "The paper's algebra, with your numbers"),
    bar,
    list,
  );

  function show(): void {
    items.forEach((item, i) => {
      item.element.hidden = !showAll && i !== current;
      item.element.classList.toggle('pk-step--current', !showAll && i === current);
    });
    prev.disabled = showAll || current === 0;
    next.disabled = showAll || current === items.length - 1;
    all.setAttribute('aria-pressed', String(showAll));
    status.textContent = showAll ? `All ${items.length} steps` : `Step ${current + 1} of ${items.length}`;
  }
  prev.addEventListener('click', () => {
    current = Math.max(0, current - 1);
    show();
  });
  next.addEventListener('click', () => {
    current = Math.min(items.length - 1, current + 1);
    show();
  });
  all.addEventListener('click', () => {
    showAll = !showAll;
    show();
  });
  show();

  return {
    element,
    placement: 'below',
    update(p, o) {
      const content = stepsFor(p, o);
      items.forEach((item, i) => item.set(content[i]!));
    },
  };
}
