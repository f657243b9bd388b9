// Demo why-sandwich (paper §3): which products of a quaternion Q (and a second quaternion R) with
// a vector v give a vector again? Every product is computed literally, factor by factor, with the
// Hamilton product; its real part says whether the result is a vector (a pure quaternion). Only
// Q v Q*, Q* v Q (and Q v Q⁻¹, the same up to the factor N(Q)²) stay pure for every v. The panel
// runs the derivation of §3 with the reader's numbers; a non-unit Q shows the stretch by N(Q)².
import {
  conjugate,
  cross,
  degToRad,
  determinant3,
  dot3,
  fromAxisAngle,
  fromMatrix3,
  identity3,
  IDENTITY,
  inverse,
  length3,
  maxAbsDiff,
  multiply,
  multiplyMat3,
  normSquared,
  pure,
  radToDeg,
  sandwichQuat,
  scale3,
  add3,
  toAxisAngle,
  transpose3,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, quatWords, texNum, texQuat, texVec, vecWords } from '../format.ts';
import { createPanel } from './panel.ts';
import './style.css';

import { PRODUCTS, PRODUCT_IDS, type Factor } from './products.ts';

const params = [
  param.choice({
    name: 'product',
    label: 'Product',
    default: 'qv',
    options: PRODUCT_IDS.map((id) => ({ value: id, label: PRODUCTS[id].label })),
    help: 'Which product of Q (and R) with the vector v to compute, factor by factor from the left.',
  }),
  param.choice({
    name: 'input',
    label: 'Q given by',
    default: 'axis-angle',
    options: [
      { value: 'axis-angle', label: 'Axis and angle' },
      { value: 'components', label: 'Four components' },
    ],
    help: 'Axis and angle give the unit quaternion cos(θ/2) + u sin(θ/2); four components give any quaternion.',
  }),
  basisAxis({ default: [0, 0, 1], help: 'The axis of Q (when Q is given by axis and angle); normalised before use.' }),
  param.angle({
    name: 'angle',
    label: 'Turn θ',
    default: 90,
    min: -360,
    max: 360,
    step: 1,
    help: 'The angle of Q = cos(θ/2) + u sin(θ/2), in degrees (when Q is given by axis and angle).',
  }),
  param.quaternion({
    name: 'q',
    label: 'Q = q₀ + q₁i + q₂j + q₃k',
    default: [1, 1, 0, 0],
    min: -3,
    max: 3,
    step: 0.01,
    help: 'The four components of Q, scalar first (when Q is given by components); need not be a unit quaternion.',
  }),
  param.vector({ name: 'v', label: 'Vector v', default: [1, 0, 1], min: -2, max: 2, step: 0.05, help: 'The vector, as the pure quaternion 0 + v.' }),
  param.choice({
    name: 'r',
    label: 'R in the six orderings',
    default: 'conjugate',
    options: [
      { value: 'conjugate', label: 'R = Q*' },
      { value: 'free', label: 'R free' },
    ],
    help: 'The second quaternion of the products with R: the conjugate of Q, or any quaternion.',
  }),
  param.quaternion({
    name: 'rq',
    label: 'R = r₀ + r₁i + r₂j + r₃k',
    componentLabels: ['r₀', 'r₁', 'r₂', 'r₃'],
    default: [0.6, 0, 0.8, 0],
    min: -3,
    max: 3,
    step: 0.01,
    help: 'The components of a free R, scalar first.',
  }),
] as const;

export type WhySandwichParams = ParamsOf<typeof params>;

const E: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** The product of the factors, left to right; null when it needs Q⁻¹ and Q = 0. */
function evaluate(factors: readonly Factor[], q: Quat, r: Quat, v: Vec3, invertible: boolean): Quat | null {
  let acc: Quat = IDENTITY;
  for (const f of factors) {
    if (f === 'Q⁻¹' && !invertible) return null;
    const x = f === 'v' ? pure(v) : f === 'Q' ? q : f === 'Q*' ? conjugate(q) : f === 'R' ? r : inverse(q);
    acc = multiply(acc, x);
  }
  return acc;
}

/** The size the product's numbers have: the product of the factors' lengths (for a relative zero test). */
function magnitude(factors: readonly Factor[], q: Quat, r: Quat, v: Vec3): number {
  let m = 1;
  const nq = Math.sqrt(normSquared(q));
  for (const f of factors) m *= f === 'v' ? length3(v) : f === 'R' ? Math.sqrt(normSquared(r)) : f === 'Q⁻¹' ? 1 / nq : nq;
  return m;
}

const ZERO_TOL = 1e-9;

function isZeroRelative(x: number, size: number): boolean {
  return Math.abs(x) <= ZERO_TOL * Math.max(1, size);
}

export type EffectKind = 'none' | 'identity' | 'scale' | 'rotation' | 'rotation-scale' | 'collapse' | 'other';

interface Effect {
  kind: EffectKind;
  scale: number;
  angle: number;
  axis: Vec3;
}

/** What a product that is pure for every v does to v: M = s·N with N a rotation (or something else). */
function classify(m: Mat3): Effect {
  const none: Effect = { kind: 'other', scale: 0, angle: 0, axis: [1, 0, 0] };
  const det = determinant3(m);
  const size = Math.max(...m.map(Math.abs));
  if (size < 1e-12) return { ...none, kind: 'collapse' };
  if (Math.abs(det) < 1e-12 * size ** 3) return none;
  const s = Math.cbrt(det);
  const n = m.map((x) => x / s) as unknown as Mat3;
  if (maxAbsDiff(multiplyMat3(n, transpose3(n)), identity3()) > 1e-7) return none;
  const aa = toAxisAngle(fromMatrix3(n));
  const angle = radToDeg(aa.angle);
  const turns = angle > 1e-6;
  const stretches = Math.abs(s - 1) > 1e-9;
  const kind: EffectKind = turns ? (stretches ? 'rotation-scale' : 'rotation') : stretches ? 'scale' : 'identity';
  return { kind, scale: s, angle, axis: aa.axis };
}

export function compute(p: WhySandwichParams) {
  const q: Quat = p.input === 'components' ? p.q : fromAxisAngle(p.axis, degToRad(p.angle));
  const n2 = normSquared(q);
  const invertible = n2 > 1e-12;
  const r: Quat = p.r === 'conjugate' ? conjugate(q) : p.rq;
  const spec = PRODUCTS[p.product];
  const usesR = (spec.factors as readonly Factor[]).includes('R');
  const result = evaluate(spec.factors, q, r, p.v, invertible);
  const size = magnitude(spec.factors, q, r, p.v);
  const real = result ? result[0] : null;
  const vector: Vec3 | null = result ? [result[1], result[2], result[3]] : null;
  const isPure = real !== null && isZeroRelative(real, size);

  // Pure for every v? The real part is linear in v, so it is enough to try i, j and k.
  const images = E.map((e) => evaluate(spec.factors, q, r, e, invertible));
  const unitSize = magnitude(spec.factors, q, r, [1, 0, 0]);
  const alwaysPure = images.every((im) => im !== null && isZeroRelative(im[0], unitSize));
  let effect: Effect = { kind: 'none', scale: 0, angle: 0, axis: [1, 0, 0] };
  if (alwaysPure) {
    const cols = images as Quat[];
    const m = [0, 1, 2].flatMap((row) => cols.map((c) => c[row + 1]!)) as unknown as Mat3;
    effect = classify(m);
  }

  // §3's derivation with these numbers: Q v = x0 + x⃗, then the real part of (x0 + x⃗)(r0 + r⃗).
  const qv3: Vec3 = [q[1], q[2], q[3]];
  const r3: Vec3 = [r[1], r[2], r[3]];
  const qDotV = dot3(qv3, p.v);
  const qCrossV = cross(qv3, p.v);
  const x0 = -qDotV;
  const xVec = add3(scale3(p.v, q[0]), qCrossV);
  const realTerms = [-r[0] * qDotV, -q[0] * dot3(p.v, r3), -dot3(qCrossV, r3)];
  // The same with R = Q*: −q0(q⃗·v) + q0(v·q⃗) + (q⃗×v)·q⃗, each term shown so that the reader sees them cancel.
  const conjTerms = [-q[0] * qDotV, q[0] * dot3(p.v, qv3), dot3(qCrossV, qv3)];
  // The operator itself, for the last step: src/math's literal sandwich (it scales by N(Q)² when Q is not unit).
  const sandwichQ = sandwichQuat(q, p.v);

  return {
    q,
    r,
    n2,
    usesR,
    result,
    real,
    vector,
    pure: isPure,
    alwaysPure,
    effect: effect.kind,
    effectScale: effect.scale,
    effectAngle: effect.angle,
    effectAxis: effect.axis,
    qDotV,
    qCrossV,
    x0,
    xVec,
    realTerms,
    realOfQvR: realTerms[0]! + realTerms[1]! + realTerms[2]!,
    conjTerms,
    sandwich: sandwichQ,
  };
}
export type WhySandwichOutputs = ReturnType<typeof compute>;

/** What an always-pure product does to every v, in words. */
export function effectWords(o: WhySandwichOutputs): string {
  const about = vecWords(o.effectAxis);
  const by = num(o.effectScale);
  switch (o.effect) {
    case 'identity':
      return 'leaves every v as it is';
    case 'scale':
      return o.effectScale > 0 ? `only stretches every v by ${by}, with no turn` : `only multiplies every v by ${by}, with no turn`;
    case 'rotation':
      return `turns every v by ${deg(o.effectAngle)} about ${about}`;
    case 'rotation-scale':
      return `turns every v by ${deg(o.effectAngle)} about ${about} and multiplies it by ${by}`;
    case 'collapse':
      return 'sends every v to 0';
    default:
      return 'gives a vector for every v';
  }
}

export default defineDemo({
  id: 'why-sandwich',
  title: 'Why one quaternion is not enough',
  summary:
    'Products of a quaternion Q (and a second one R) with a vector v, computed factor by factor: the real part of the result says whether it is still a vector. Only Q v Q* and Q* v Q stay pure for every v.',
  paperRef: '§3',
  params,
  presets: [
    { label: 'Q v: one factor', params: { product: 'qv' } },
    { label: 'v Q: the other order', params: { product: 'vq' } },
    { label: 'Q v Q*: the operator', params: { product: 'qvq*' } },
    { label: 'Q v R with a free R', params: { product: 'qvr', r: 'free' } },
    { label: 'Q = 1 + i, not unit: Q v Q* stretches by 2', params: { input: 'components', q: [1, 1, 0, 0], v: [0, 1, 0], product: 'qvq*' } },
    { label: 'The same Q with Q v Q⁻¹', params: { input: 'components', q: [1, 1, 0, 0], v: [0, 1, 0], product: 'qvqinv' } },
  ],
  compute,
  readouts(p, o) {
    const name = PRODUCTS[p.product].tex;
    const lines: { label: string; tex: string }[] = [
      { label: 'Quaternion', tex: `Q = ${texQuat(o.q)},\\ N(Q)^2 = ${texNum(o.n2)}` },
    ];
    if (o.usesR) lines.push({ label: 'Second factor', tex: `R = ${texQuat(o.r)}${p.r === 'conjugate' ? ' = Q^{*}' : ''}` });
    lines.push({ label: 'Vector', tex: `v = 0 + ${texVec(p.v)}` });
    if (o.result === null) {
      lines.push({ label: 'Product', tex: `${name}\\ \\text{is not defined: } Q = 0 \\text{ has no inverse}` });
      return lines;
    }
    lines.push({ label: 'Product', tex: `${name} = ${texQuat(o.result)}` });
    lines.push({
      label: 'Real part',
      tex: o.pure ? `0 \\ \\text{(a vector)}` : `${texNum(o.real!)} \\ne 0 \\ \\text{(not a vector)}`,
    });
    lines.push({ label: 'Vector part', tex: texVec(o.vector!) });
    if (o.pure && length3(p.v) > 1e-9) {
      lines.push({
        label: 'Lengths',
        tex: `|v| = ${texNum(length3(p.v))},\\ |w| = ${texNum(length3(o.vector!))},\\ \\tfrac{|w|}{|v|} = ${texNum(length3(o.vector!) / length3(p.v))}`,
      });
    }
    return lines;
  },
  describe(p, o) {
    const name = PRODUCTS[p.product].label;
    const with_ = `${name} with v = ${vecWords(p.v)}`;
    if (o.result === null) return `Q = 0 has no inverse, so ${name} is not defined.`;
    if (!o.pure) {
      return `${with_} gives ${quatWords(o.result)}: its real part ${num(o.real!)} is not zero, so it is not a vector.`;
    }
    const head = `${with_} gives the vector ${vecWords(o.vector!)} (real part 0)`;
    if (!o.alwaysPure) return `${head}, but only for this v: for most others the real part is not zero.`;
    return `${head}; for every v, ${name} ${effectWords(o)}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  panel: createPanel,
});
