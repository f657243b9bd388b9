// §3, why one quaternion is not enough (demo why-sandwich): the real part of Q v, a v that makes Q v a vector, and
// why Q v Q* stays a vector for every v.
import { cross, dot3, length3, vectorPart, type Quat, type Vec3 } from '../math/index.ts';
import whySandwich from '../demos/why-sandwich/index.ts';
import { field, taskOf } from './check.ts';
import { choices, defineQuestion, defineSetDemo } from './define.ts';
import type { Rng } from './seed.ts';
import type { QuestionDef } from './types.ts';
import { asNumber, EXACT_MATCH, hiding, m, texN, texQ, texV, wordsN, wordsV } from './words.ts';

/** Q with small whole parts and a vector part of at most 2 in each component (the demo's v goes from −2 to 2). */
function smallQ(r: Rng): Quat {
  for (;;) {
    const q: Quat = [r.int(-2, 2), r.int(-2, 2), r.int(-2, 2), r.int(-2, 2)];
    if (length3(vectorPart(q)) > 0) return q;
  }
}

const realPartOfQv = defineQuestion({
  id: 's3-qv-real',
  section: 's3',
  kind: 'predict',
  demo: 'why-sandwich',
  mistakes: ['dot-sign', 'not-zero'],
  draw(r) {
    let q: Quat, v: Vec3;
    do {
      q = smallQ(r);
      v = [r.int(-2, 2), r.int(-2, 2), r.int(-2, 2)];
    } while (dot3(vectorPart(q), v) === 0);
    const d = dot3(vectorPart(q), v);
    return {
      prompt: `With ${m(`Q = ${texQ(q)}`)} and the vector ${m(`v = ${texV(v)}`)} (the pure quaternion ${m('0 + \\vec v')}), what is the real part of ${m('Q\\,v')}?`,
      params: { product: 'qv', input: 'components', q, v },
      hide: hiding(['Product', 'Real part', 'Vector part'], true),
      answer: {
        type: 'fields',
        fields: [field('real', 'real part =', 'number', asNumber(-d), EXACT_MATCH, [
          { id: 'dot-sign', value: asNumber(d), feedback: `That is q⃗·v = ${d} itself. By eq. 6 the real part of (q₀ + q⃗)(0 + v⃗) is q₀·0 − q⃗·v⃗: the dot product with a minus sign, from i² = j² = k² = −1.` },
          { id: 'not-zero', value: asNumber(0), feedback: `Q v is a vector only when v is perpendicular to q⃗. Here q⃗·v = ${d}, so its real part is not 0: one quaternion alone does not keep v a vector.` },
        ])],
      },
      hint: 'Use eq. 6 with p₀ = q₀, p⃗ = q⃗ and the real part of v equal to 0.',
      right: `Right: the real part is −q⃗·v = ${wordsN(-d)}, so Q v is not a vector.`,
      solution: [
        `Q\\,v = (q_0 + \\vec q)(0 + \\vec v) = -\\,\\vec q\\cdot\\vec v + q_0\\vec v + \\vec q\\times\\vec v`,
        `\\vec q\\cdot\\vec v = ${texV(vectorPart(q))}\\cdot${texV(v)} = ${texN(d)}`,
        `\\text{real part} = ${texN(-d)}`,
      ],
    };
  },
});

/** A whole-number vector perpendicular to u (u whole, not zero), each component at most 2 in size when u's are. */
function perpendicularTo(u: Vec3): Vec3 {
  const candidates: Vec3[] = [
    [u[1], -u[0], 0],
    [u[2], 0, -u[0]],
    [0, u[2], -u[1]],
  ];
  return candidates.find((c) => length3(c) > 0)!;
}

const PURE_TOL = 0.01;

const pureQv = defineSetDemo({
  id: 's3-pure-v',
  section: 's3',
  kind: 'set-demo',
  demo: 'why-sandwich',
  model: whySandwich,
  mistakes: ['along-axis', 'given-changed'],
  draw(r) {
    const q = smallQ(r);
    const qv = vectorPart(q);
    const start = ([[1, 0, 0], [0, 1, 0], [0, 0, 1]] as Vec3[]).find((e) => dot3(e, qv) !== 0)!;
    const along = qv.map((x) => Math.max(-2, Math.min(2, x))) as unknown as Vec3;
    return {
      prompt: `With ${m(`Q = ${texQ(q)}`)} and the product ${m('Q\\,v')}, set a vector ${m('v')} of length at least 0.5 for which ${m('Q\\,v')} is a vector: its real part within ${PURE_TOL} of 0.`,
      params: { product: 'qv', input: 'components', q, v: start },
      answer: {
        type: 'demo',
        task: {
          requires: { product: 'qv', input: 'components', q },
          tolerance: PURE_TOL,
          target: [...qv],
          examples: { right: { v: perpendicularTo(qv) }, wrong: [{ mistake: 'along-axis', params: { v: along } }] },
        },
      },
      hint: `The real part of Q v is −q⃗·v, with q⃗ = ${wordsV(qv)}. Which directions make a dot product 0?`,
      right: 'Right: v is perpendicular to q⃗, so −q⃗·v = 0 and Q v is a vector, but only for such v.',
      solution: [`\\text{real part of } Q\\,v = -\\,\\vec q\\cdot\\vec v = 0 \\Leftrightarrow \\vec v \\perp \\vec q = ${texV(qv)}`, `\\text{for example } \\vec v = ${texV(perpendicularTo(qv))}`],
    };
  },
  judge(variant, o, p) {
    const qv = taskOf(variant).target as unknown as Vec3;
    const length = length3(p.v);
    if (length < 0.5) return { correct: false, feedback: `v = ${wordsV(p.v)} is shorter than 0.5; make it longer, keeping its direction.` };
    if (Math.abs(o.real ?? 1) <= PURE_TOL) return { correct: true, feedback: variant.right };
    if (length3(cross(p.v, qv)) <= 0.1 * length * length3(qv)) {
      return { correct: false, mistake: 'along-axis', feedback: `v lies along q⃗, which makes the real part −q⃗·v = ${wordsN(o.real ?? 0)} as large as it can be. The real part is 0 when v is perpendicular to q⃗.` };
    }
    return { correct: false, feedback: `The real part is ${wordsN(o.real ?? 0)}, not 0. ${variant.hint}` };
  },
});

const whyPure = defineQuestion({
  id: 's3-why-pure',
  section: 's3',
  kind: 'choose',
  demo: 'why-sandwich',
  mistakes: ['misconception'],
  draw(r) {
    const [name, tex] = r.pick([['Q v Q*', 'Q\\,v\\,Q^{*}'], ['Q* v Q', 'Q^{*}v\\,Q']] as const);
    return {
      prompt: `Why is ${m(tex)} a vector (its real part 0) for every vector ${m('v')} and every quaternion ${m('Q')}?`,
      params: { product: name === 'Q v Q*' ? 'qvq*' : 'q*vq' },
      answer: choices(
        r,
        { id: 'cancel', text: `Its real part is ${m('-q_0(\\vec q\\cdot\\vec v) + q_0(\\vec v\\cdot\\vec q) + (\\vec q\\times\\vec v)\\cdot\\vec q')}: the first two terms cancel, and ${m('\\vec q\\times\\vec v')} is perpendicular to ${m('\\vec q')}.`, explanation: 'Nothing in it depends on the numbers, so the real part is 0 for every v: the choice R = Q* in Q v R makes it so.' },
        [
          { id: 'unit', text: `Because ${m('Q')} is a unit quaternion.`, mistake: 'misconception', explanation: 'It holds for any Q: with Q = 1 + i the product is still a vector, only stretched by N(Q)² = 2. Unit length is what keeps the length of v, not what keeps it a vector.' },
          { id: 'commute', text: `Because ${m('Q\\,Q^{*} = N(Q)^2')} is a real number, so the product is ${m('N(Q)^2\\,v')}.`, mistake: 'misconception', explanation: 'v sits between Q and Q*, and quaternions do not commute, so Q and Q* cannot be brought together: Q v Q* turns v. Only v Q Q* is N(Q)² v.' },
          { id: 'pure-products', text: 'Because a product of pure quaternions is pure.', mistake: 'misconception', explanation: 'It is not: i · i = −1 is real, and i · (i + j) = −1 + k has a real part. The cancellation comes from the conjugate on the other side.' },
        ],
      ),
      hint: 'Work out the real part of Q v R with R = Q*, as §3 does.',
      right: 'Right.',
      solution: [
        `\\text{real part of } Q\\,v\\,R = -\\,r_0(\\vec q\\cdot\\vec v) - q_0(\\vec v\\cdot\\vec r) - (\\vec q\\times\\vec v)\\cdot\\vec r`,
        `R = Q^{*}:\\ r_0 = q_0,\\ \\vec r = -\\vec q:\\quad -\\,q_0(\\vec q\\cdot\\vec v) + q_0(\\vec v\\cdot\\vec q) + (\\vec q\\times\\vec v)\\cdot\\vec q = 0`,
      ],
    };
  },
});

export const S3: readonly QuestionDef[] = [realPartOfQv, pureQv, whyPure];
