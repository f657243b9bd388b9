// The panel of why-sandwich: the chosen product's full result with its real part highlighted when
// it is not zero, and §3's derivation run with the reader's numbers, the step that concerns the
// chosen product marked.
import { add3, cross, scale3, type Quat, type Vec3 } from '../../math/index.ts';
import { h, keyboardScrollable } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { stepItem, texSlot, type StepContent } from '../common/panel-kit.ts';
import { texExact, texQuatTerms, texTupleExact, texVecTerms } from '../common/exact.ts';
import type { WhySandwichOutputs, WhySandwichParams } from './index.ts';
import { powerTex, PRODUCTS, realWords, scaleWords, type ProductId } from './products.ts';
import './style.css';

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

/** N(Q)² exactly when it is a common value (2, ½ …), but never 0 or 1 unless it is that. */
function n2Tex(o: WhySandwichOutputs): string {
  const shown = n(o.n2);
  const precise = powerTex(scaleWords(o.n2, o.n2Log10));
  return (shown === '0' || shown === '1') && precise !== shown ? precise : shown;
}

/** Step 2's note: why Q v is, or is not, a vector here. */
function qvNote(o: WhySandwichOutputs): string {
  if (o.qvAlwaysPure) {
    return o.qZero ? 'Here Q = 0, so Q v = 0 for every v.' : 'Here q⃗ = 0 (Q is a real number), so Q v = q₀ v is a vector for every v.';
  }
  if (o.qvPure) {
    return o.vZero
      ? 'Here v = 0, so Q v = 0: a vector, but only because v is 0; for any v not perpendicular to q⃗ the real part is not 0.'
      : 'Here q⃗·v = 0 (v is perpendicular to q⃗), so Q v happens to be pure; tilt v and its real part appears.';
  }
  return `The real part −q⃗·v = ${realWords({ real: o.x0, realLog10: o.qvRealLog10, realSign: o.qvRealSign })} is not 0, so Q v is not a vector.`;
}

/** Step 4's note: Q v Q, whose real part is −2q₀(q⃗·v), is a vector for every v only when q₀ = 0 or q⃗ = 0. */
function qvqNote(o: WhySandwichOutputs): string {
  const real = 'With R = Q the real part is −2q₀(q⃗·v)';
  switch (o.qvqWhy) {
    case 'zero':
      return 'With R = Q: here Q = 0, so Q v Q = 0, and it is a vector for every v.';
    case 'pure-q':
      return `${real}, and here q₀ = 0 (Q is pure, and Q v Q* turns by 180°): then Q* = −Q, and Q v Q = −Q v Q* is a vector for every v.`;
    case 'real-q':
      return `${real}, and here q⃗ = 0 (Q is a real number): then Q v Q = q₀² v is a vector for every v.`;
  }
  if (o.qvqPure) return `${real}: 0 here only because q⃗·v = 0. For most v, Q v Q is not a vector: try it.`;
  const value = realWords({ real: o.qvqReal, realLog10: o.qvqRealLog10, realSign: o.qvqRealSign });
  return `${real} = ${value}: Q v Q is not a vector. It is one for every v only when q₀ = 0 or q⃗ = 0.`;
}

/** Step 5's note: the real part of Q v R with this R, here and for every v. */
function qvrNote(o: WhySandwichOutputs, freeR: boolean): string {
  if (!o.qvrPure) return 'Not 0: with this R, Q v R is not a vector. The paper asks which R makes it 0 for every v.';
  if (!o.qvrAlwaysPure) return 'It is 0 for this v, but not for most others: with this R, Q v R is a vector only for some v.';
  if (!freeR) return 'It is 0 for every v, as the next step shows.';
  // Q v R is a vector for every v exactly when R Q is a real number, that is R = a number times Q*.
  if (o.qZero || o.rZero) return 'It is 0 for every v: a factor is 0, so Q v R = 0.';
  return 'It is 0 for every v: this R is a number times Q*, the choice the next step makes.';
}

/** Step 7's note: what Q v Q* does to v, from its verdict with these numbers. */
function operatorNote(o: WhySandwichOutputs): string {
  const by = `N(Q)² = ${scaleWords(o.operatorScale, o.operatorScaleLog10)}`;
  const undo = 'Dividing by N(Q)², as Q v Q⁻¹ does, undoes it.';
  switch (o.operatorEffect) {
    case 'collapse':
      return 'Q = 0, so w = 0 for every v; Q has no inverse, so Q v Q⁻¹ is not defined.';
    case 'identity':
      return 'Q is a unit quaternion, so w has the length of v; here Q = ±1, and w = v.';
    case 'rotation':
      return 'Q is a unit quaternion, so w has the length of v: it is v turned.';
    case 'scale':
      return `Q is not a unit quaternion: w is v ${o.operatorScale > 1 ? 'stretched' : 'shrunk'} by the factor ${by}, with no turn. ${undo}`;
    default:
      return `Q is not a unit quaternion: w is v turned and ${o.operatorScale > 1 ? 'stretched' : 'shrunk'} by the factor ${by}. ${undo}`;
  }
}

export function steps(p: WhySandwichParams, o: WhySandwichOutputs): StepContent[] {
  const q = o.q;
  const qv3: Vec3 = [q[1], q[2], q[3]];
  const r = o.r;
  const v = p.v;
  const qvQuat: Quat = [o.x0, o.xVec[0], o.xVec[1], o.xVec[2]];
  const vqVec = add3(scale3(v, q[0]), cross(v, qv3));
  const vqQuat: Quat = [o.x0, vqVec[0], vqVec[1], vqVec[2]];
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
      note: qvNote(o),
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
      note: qvqNote(o),
    },
    {
      text: `The real part of Q v R, by eq. 6 again${freeR ? ', with your R' : ', here with R = Q*'}:`,
      tex: [
        `x_0 r_0 - \\vec x\\cdot\\vec r = -r_0(\\vec q\\cdot\\vec v) - q_0(\\vec v\\cdot\\vec r) - (\\vec q\\times\\vec v)\\cdot\\vec r`,
        `= ${sumTex(o.realTerms, o.realOfQvR)}`,
      ],
      note: qvrNote(o, freeR),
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
        `w = Q\\,v\\,Q^{*} = ${texQuatTerms(o.sandwich)},\\qquad N(Q)^2 = ${n2Tex(o)}`,
      ],
      note: operatorNote(o),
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
  const items = Array.from({ length: STEP_COUNT }, (_, i) => stepItem(i + 1));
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
        const [, b, c, d] = o.result;
        realPart.set(o.pure ? '0' : powerTex(realWords(o)));
        const vec = texVecTerms([b, c, d], 3, false);
        rest.set(vec === '0' ? '+ 0' : vec.startsWith('-') ? vec : `+ ${vec}`);
        realPart.element.classList.toggle('ws-real--nonzero', !o.pure);
        verdict.textContent = o.pure
          ? o.alwaysPure
            ? 'Real part 0: a vector, drawn as w. It stays a vector for every v.'
            : 'Real part 0 for this v only: for most other v it is not 0.'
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
