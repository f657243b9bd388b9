// The panel of why-sandwich: the chosen product's full result with its real part highlighted when
// it is not zero, and §3's derivation run with the reader's numbers, the step that concerns the
// chosen product marked.
import { add3, cross, scale3, type Quat, type Vec3 } from '../../math/index.ts';
import { h, keyboardScrollable } from '../../ui/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, texNum } from '../format.ts';
import { stepItem, texSlot, type StepContent } from '../rotate-vector/panel-kit.ts';
import { texExact, texQuatTerms, texTupleExact, texVecTerms } from '../rotate-vector/exact.ts';
import type { WhySandwichOutputs, WhySandwichParams } from './index.ts';
import { PRODUCTS, type ProductId } from './products.ts';

const STEP_COUNT = 7;

/** Which step of the derivation is about the chosen product (1-based). */
function stepFor(product: ProductId): number {
  switch (product) {
    case 'qv':
      return 2;
    case 'vq':
      return 3;
    case 'qvq':
      return 4;
    case 'qvq*':
    case 'q*vq':
    case 'qvqinv':
      return 7;
    default:
      return 5;
  }
}

function n(x: number): string {
  return texExact(x);
}

const texVec = texTupleExact;

/** "a + b + c = s" with signs folded. */
function sumTex(terms: readonly number[], total: number): string {
  const parts = terms.map((t, i) => (i === 0 ? n(t) : t < 0 && n(t) !== '0' ? `- ${n(-t)}` : `+ ${n(t)}`));
  return `${parts.join(' ')} = ${n(total)}`;
}

export function steps(p: WhySandwichParams, o: WhySandwichOutputs): StepContent[] {
  const q = o.q;
  const qv3: Vec3 = [q[1], q[2], q[3]];
  const r = o.r;
  const v = p.v;
  const qvQuat: Quat = [o.x0, o.xVec[0], o.xVec[1], o.xVec[2]];
  const vqVec = add3(scale3(v, q[0]), cross(v, qv3));
  const vqQuat: Quat = [o.x0, vqVec[0], vqVec[1], vqVec[2]];
  const realZero = Math.abs(o.x0) < 1e-9;
  const freeR = p.r === 'free';
  return [
    {
      text: 'Write v as a pure quaternion (real part 0), and Q as its real part q₀ and its vector part q⃗ (eq. 2).',
      tex: [
        `v = 0 + \\vec v = ${texVecTerms(v)}`,
        `Q = q_0 + \\vec q = ${texQuatTerms(q)},\\qquad q_0 = ${n(q[0])},\\quad \\vec q = ${texVec(qv3)}`,
      ],
    },
    {
      text: 'One factor, w = Q v: the product rule (eq. 6) with the real part of v equal to 0.',
      tex: [
        `Q\\,v = (q_0 + \\vec q)(0 + \\vec v) = -\\,\\vec q\\cdot\\vec v + q_0\\vec v + \\vec q\\times\\vec v`,
        `= ${n(o.x0)} + ${n(q[0])}\\,${texVec(v)} + ${texVec(o.qCrossV)} = ${texQuatTerms(qvQuat)}`,
      ],
      note: realZero
        ? 'Here q⃗·v = 0 (v is perpendicular to q⃗), so Q v happens to be pure; tilt v and its real part appears.'
        : `The real part −q⃗·v = ${num(o.x0)} is not 0, so Q v is not a vector.`,
    },
    {
      text: 'The other order, v Q: only the cross product changes sign, so the real part stays the same.',
      tex: [
        `v\\,Q = -\\,\\vec v\\cdot\\vec q + q_0\\vec v + \\vec v\\times\\vec q = ${texQuatTerms(vqQuat)}`,
      ],
    },
    {
      text: 'Three factors: call Q v = x₀ + x⃗ and multiply it by a quaternion R on the right.',
      tex: [
        `x_0 = -\\,\\vec q\\cdot\\vec v = ${n(o.x0)},\\qquad \\vec x = q_0\\vec v + \\vec q\\times\\vec v = ${texVec(o.xVec)}`,
        `Q\\,v\\,R = (x_0 + \\vec x)(r_0 + \\vec r),\\qquad R = ${texQuatTerms(r)}${freeR ? '' : ' = Q^{*}'}`,
      ],
      note: 'With R = Q the result, Q v Q, is not a vector either: try it.',
    },
    {
      text: `The real part of Q v R, by eq. 6 again${freeR ? ', with your R' : ', here with R = Q*'}:`,
      tex: [
        `x_0 r_0 - \\vec x\\cdot\\vec r = -r_0(\\vec q\\cdot\\vec v) - q_0(\\vec v\\cdot\\vec r) - (\\vec q\\times\\vec v)\\cdot\\vec r`,
        `= ${sumTex(o.realTerms, o.realOfQvR)}`,
      ],
      note:
        Math.abs(o.realOfQvR) < 1e-9
          ? 'It is 0 here.'
          : 'Not 0: with this R the product is not a vector. The paper asks which R makes it 0 for every v.',
    },
    {
      text: 'Choose R = Q*, that is r₀ = q₀ and r⃗ = −q⃗:',
      tex: [
        `-q_0(\\vec q\\cdot\\vec v) + q_0(\\vec v\\cdot\\vec q) + (\\vec q\\times\\vec v)\\cdot\\vec q = ${sumTex(o.conjTerms, o.conjTerms[0]! + o.conjTerms[1]! + o.conjTerms[2]!)}`,
      ],
      note: 'The first two terms cancel, and the third is 0 because q⃗ × v is perpendicular to q⃗. Nothing here depends on the numbers: Q v Q* is a vector for every v.',
    },
    {
      text: 'What is left is the vector part: the image w = Q v Q*.',
      tex: [
        `w = Q\\,v\\,Q^{*} = ${texQuatTerms(o.sandwich)},\\qquad N(Q)^2 = ${n(o.n2)}`,
      ],
      note:
        Math.abs(o.n2 - 1) < 1e-9
          ? 'Q is a unit quaternion, so w has the length of v: it is v turned.'
          : `Q is not a unit quaternion: w is v turned and stretched by N(Q)² = ${num(o.n2)}. Dividing by N(Q)², as Q v Q⁻¹ does, undoes the stretch.`,
    },
  ];
}

export function createPanel(_tools: PanelTools<WhySandwichParams>): DemoPanel<WhySandwichParams, WhySandwichOutputs> {
  const name = texSlot(false, 'ws-name');
  const realPart = texSlot(false, 'ws-real');
  const rest = texSlot(false, 'ws-rest');
  const verdict = h('p', { class: 'ws-verdict' });
  const result = h(
    'div',
    { class: 'ws-result', role: 'group', 'aria-label': 'The product' },
    keyboardScrollable(h('p', { class: 'ws-result-line' }, name.element, ' ', realPart.element, ' ', rest.element)),
    verdict,
  );
  const items = Array.from({ length: STEP_COUNT }, () => stepItem());
  const list = h('ol', { class: 'pk-steps ws-steps' }, ...items.map((i) => i.element));
  const element = h(
    'section',
    { class: 'ws-panel', 'aria-label': 'The product and the derivation of §3' },
    result,
    h('h3', { class: 'pk-heading' }, 'The derivation of §3, with your numbers'),
    list,
  );

  return {
    element,
    placement: 'below',
    update(p, o) {
      name.set(`${PRODUCTS[p.product].tex} =`);
      if (o.result === null) {
        realPart.set('\\text{undefined}');
        rest.set('');
        realPart.element.classList.remove('ws-real--nonzero');
        verdict.textContent = 'Q = 0 has no inverse, so Q v Q⁻¹ is not defined.';
      } else {
        const [a, b, c, d] = o.result;
        realPart.set(texNum(a));
        const vec = texVecTerms([b, c, d], 3, false);
        rest.set(vec === '0' ? '+ 0' : vec.startsWith('-') ? vec : `+ ${vec}`);
        realPart.element.classList.toggle('ws-real--nonzero', !o.pure);
        verdict.textContent = o.pure
          ? o.alwaysPure
            ? 'Real part 0: a vector, drawn as w. It stays a vector for every v.'
            : 'Real part 0 for this v only: change v and the real part comes back.'
          : 'Real part not 0 (highlighted): the result is not a vector. Only its vector part is drawn.';
      }
      result.dataset.pure = String(o.pure);
      const current = stepFor(p.product);
      const all = steps(p, o);
      items.forEach((item, i) => {
        item.set(all[i]!);
        const on = i + 1 === current || (current === 7 && i + 1 === 6);
        item.element.classList.toggle('pk-step--current', on);
        if (on) item.element.setAttribute('aria-current', 'step');
        else item.element.removeAttribute('aria-current');
      });
    },
  };
}
