// Demo why-sandwich (paper §3): which products of a quaternion Q (and a second quaternion R) with
// a vector v give a vector again? Every product is computed literally, factor by factor, with the
// Hamilton product; its real part says whether the result is a vector (a pure quaternion). For a
// general Q only Q v Q*, Q* v Q (and Q v Q⁻¹, which is Q v Q* divided by N(Q)²) stay pure for every v
// and turn it. The verdicts are taken on the factors scaled to length 1; the turn is said (and drawn)
// as the reader set it. The panel runs the derivation of §3 with the reader's numbers; a non-unit Q
// shows the stretch by N(Q)².
import {
  add3,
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
  multiplyMat3Vec3,
  norm,
  normalize,
  normalize3,
  normSquared,
  pure,
  radToDeg,
  sandwichQuat,
  scale3,
  toAxisAngle,
  toMatrix3,
  transpose3,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, quatWords, texNum, texQuat, texVec, vecWords } from '../common/format.ts';

import { powerTex, PRODUCTS, PRODUCT_IDS, realWords, scaleWords, STRETCH_TOL, type Factor, type ProductId } from './products.ts';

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

/**
 * Verdicts are taken on the factors scaled to length 1 (Q/|Q|, R/|R|, v/|v|): the product is then at most 1 in size
 * and rounding leaves at most about 1e-15 in it, so a real part of 1e-12 or less counts as 0. This keeps the
 * 6e-17 that cos 90° leaves in Q of a half-turn from counting, and a real part of 1e-12 of the factors' size or
 * more (tiny components included: scaling first keeps 1e-200 from underflowing to a false 0) from being missed.
 */
const ZERO_TOL = 1e-12;
/** The turn the reader set (or Q's own) is the product's when its matrix is within this of the product's rotation. */
const MATCH_TOL = 1e-9;
/** A turn by less than this (in degrees) is no turn. */
const TURN_TOL = 1e-6;

/** The product of the factors, left to right, with `inv` for Q⁻¹. */
function evaluate(factors: readonly Factor[], q: Quat, r: Quat, v: Vec3, inv: Quat): Quat {
  let acc: Quat = IDENTITY;
  for (const f of factors) {
    const x = f === 'v' ? pure(v) : f === 'Q' ? q : f === 'Q*' ? conjugate(q) : f === 'R' ? r : inv;
    acc = multiply(acc, x);
  }
  return acc;
}

export type EffectKind = 'none' | 'identity' | 'scale' | 'rotation' | 'rotation-scale' | 'collapse' | 'other';

interface Effect {
  kind: EffectKind;
  /** The product is scale · N v with N the turn (for 'scale', N = 1); 0 when it underflows, see scaleLog10. */
  scale: number;
  /** log10 |scale|, for a scale too small for a double. */
  scaleLog10: number;
  /** The turn N: its angle in degrees (the reader's θ or −θ when that is the product's turn, so it may exceed 180°). */
  angle: number;
  /** Its unit axis. */
  axis: Vec3;
  /** N v: v turned but not stretched (the end of the arc in the view). */
  turned: Vec3;
}

const NO_EFFECT: Effect = { kind: 'none', scale: 0, scaleLog10: -Infinity, angle: 0, axis: [1, 0, 0], turned: [0, 0, 0] };

/** A turn by `angle` degrees about the unit `axis`. */
interface Turn {
  axis: Vec3;
  angle: number;
}

/**
 * What a product that is pure for every v does to v, from its matrix m for unit factors (an orthogonal matrix) and
 * the size the factors' lengths give it (and its log10, for a size below a double's range): s N with N a rotation.
 * The turn is said as `wanted` (the reader's turn, or Q's own, with the product's sense) when that is N; otherwise
 * by N's own axis and angle (at most 180°).
 */
function classify(m: Mat3, size: number, sizeLog10: number, wanted: Turn | null, v: Vec3): Effect {
  const other: Effect = { ...NO_EFFECT, kind: 'other' };
  const det = determinant3(m);
  if (!(Math.abs(det) > 1e-6)) return other;
  const s = Math.cbrt(det);
  const n = m.map((x) => x / s) as unknown as Mat3;
  if (maxAbsDiff(multiplyMat3(n, transpose3(n)), identity3()) > 1e-7) return other;
  let turn: Turn;
  if (wanted && maxAbsDiff(toMatrix3(fromAxisAngle(wanted.axis, degToRad(wanted.angle))), n) <= MATCH_TOL) turn = wanted;
  else {
    const aa = toAxisAngle(fromMatrix3(n));
    turn = { axis: aa.axis, angle: radToDeg(aa.angle) };
  }
  const scaleLog10 = sizeLog10 + Math.log10(Math.abs(s));
  const scale = s * size;
  const turns = Math.abs(turn.angle) > TURN_TOL;
  const stretches = Math.abs(scale - 1) > STRETCH_TOL;
  const kind: EffectKind = turns ? (stretches ? 'rotation-scale' : 'rotation') : stretches ? 'scale' : 'identity';
  return { kind, scale, scaleLog10, angle: turn.angle, axis: turn.axis, turned: multiplyMat3Vec3(n, v) };
}

/** One product with these numbers: its value and the verdicts on it. */
interface Analysis {
  /** The product, computed literally factor by factor; null when it needs Q⁻¹ and Q = 0. */
  result: Quat | null;
  /** log10 of |its real part| (−Infinity when it is 0) and its sign, for a real part too small for a double. */
  realLog10: number;
  realSign: number;
  /** log10 of |Q|^a |R|^b, the size the factors' lengths give the product: |w| / |v| when it is a vector. */
  sizeLog10: number;
  /** Its real part is 0: it is a vector. */
  pure: boolean;
  /** It is a vector for every v. */
  alwaysPure: boolean;
  effect: Effect;
}

/** log10 of a tuple's length, exact also where the length itself would be a subnormal double (below 2e-308). */
function log10Length(x: readonly number[]): number {
  const m = Math.max(...x.map(Math.abs));
  return m === 0 ? -Infinity : Math.log10(m) + Math.log10(Math.hypot(...x.map((c) => c / m)));
}

function analyse(factors: readonly Factor[], sense: number, q: Quat, r: Quat, v: Vec3, own: Turn | null): Analysis {
  const nq = norm(q);
  const nr = norm(r);
  const usesR = factors.includes('R');
  const needsInverse = factors.includes('Q⁻¹');
  if (needsInverse && nq === 0) {
    return { result: null, realLog10: NaN, realSign: 0, sizeLog10: NaN, pure: false, alwaysPure: false, effect: NO_EFFECT };
  }
  // The degrees of the product in |Q| and |R|: Q and Q* count 1, Q⁻¹ counts −1.
  const a = factors.filter((f) => f === 'Q' || f === 'Q*').length - (needsInverse ? 1 : 0);
  const b = factors.filter((f) => f === 'R').length;
  const vLen = length3(v);
  let literal: Quat | null = null;
  try {
    const x = evaluate(factors, q, r, v, needsInverse ? inverse(q) : IDENTITY);
    if (x.every(Number.isFinite)) literal = x;
  } catch {
    // Q⁻¹ of a Q below about 1e-308 is beyond a double; the product is then taken from the unit factors below.
  }
  if (nq === 0 || (usesR && nr === 0)) {
    // A factor is 0, so the product is 0 for every v.
    const effect: Effect = { ...NO_EFFECT, kind: 'collapse' };
    return { result: literal ?? [0, 0, 0, 0], realLog10: -Infinity, realSign: 0, sizeLog10: -Infinity, pure: true, alwaysPure: true, effect };
  }
  const qHat = normalize(q);
  const rHat = usesR ? normalize(r) : r;
  const unitProduct = (x: Vec3): Quat => evaluate(factors, qHat, rHat, x, conjugate(qHat));
  const size = nq ** a * nr ** b;
  const sizeLog10 = a * log10Length(q) + (b > 0 ? b * log10Length(r) : 0);
  const hat = vLen > 0 ? unitProduct(normalize3(v)) : ([0, 0, 0, 0] as Quat);
  const result = literal ?? (hat.map((x) => x * size * vLen) as unknown as Quat);
  const realPure = Math.abs(hat[0]) <= ZERO_TOL;
  // The real part is linear in v, so it is 0 for every v when it is 0 for i, j and k.
  const images = E.map(unitProduct);
  const alwaysPure = images.every((im) => Math.abs(im[0]) <= ZERO_TOL);
  let effect = NO_EFFECT;
  if (alwaysPure) {
    const m = [0, 1, 2].flatMap((row) => images.map((c) => c[row + 1]!)) as unknown as Mat3;
    const wanted = own && sense !== 0 ? { axis: own.axis, angle: sense * own.angle } : null;
    effect = classify(m, size, sizeLog10, wanted, v);
  }
  return {
    result,
    realLog10: realPure ? -Infinity : Math.log10(Math.abs(hat[0])) + sizeLog10 + log10Length(v),
    realSign: realPure ? 0 : Math.sign(hat[0]),
    sizeLog10,
    pure: realPure,
    alwaysPure,
    effect,
  };
}

/** The turn Q was given by: the reader's axis and θ, or, for four components, 2·atan2(|q⃗|, q0) about q⃗/|q⃗| (up to 360°). */
function ownTurn(p: WhySandwichParams, q: Quat): Turn | null {
  if (p.input === 'axis-angle') return { axis: normalize3(p.axis), angle: p.angle };
  if (norm(q) === 0) return null;
  const [q0, q1, q2, q3] = normalize(q);
  const s = length3([q1, q2, q3]);
  if (s === 0) return null;
  return { axis: normalize3([q1, q2, q3]), angle: radToDeg(2 * Math.atan2(s, q0)) };
}

export function compute(p: WhySandwichParams) {
  const q: Quat = p.input === 'components' ? p.q : fromAxisAngle(p.axis, degToRad(p.angle));
  const n2 = normSquared(q);
  const r: Quat = p.r === 'conjugate' ? conjugate(q) : p.rq;
  const spec = PRODUCTS[p.product];
  const usesR = (spec.factors as readonly Factor[]).includes('R');
  const own = ownTurn(p, q);
  const run = (id: ProductId): Analysis => analyse(PRODUCTS[id].factors, PRODUCTS[id].turn, q, r, p.v, own);
  const main = run(p.product);
  const operator = run('qvq*');
  const qv = run('qv');
  const qvq = run('qvq');
  const qvr = run('qvr');
  const result = main.result;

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
  // Why Q v Q is a vector for every v when it is (its real part is −2 q0 (q⃗·v)): Q = 0, q0 = 0 (Q is pure) or
  // q⃗ = 0 (Q is a real number); of q0 and q⃗ (relative to |Q|) the one that is 0 is the smaller.
  const nq = norm(q);
  const qHat = nq > 0 ? normalize(q) : q;
  const qvqWhy = !qvq.alwaysPure ? '' : nq === 0 ? 'zero' : Math.abs(qHat[0]) < length3([qHat[1], qHat[2], qHat[3]]) ? 'pure-q' : 'real-q';

  return {
    q,
    r,
    n2,
    n2Log10: 2 * log10Length(q),
    usesR,
    result,
    real: result ? result[0] : null,
    realLog10: main.realLog10,
    realSign: main.realSign,
    sizeLog10: main.sizeLog10,
    vector: result ? ([result[1], result[2], result[3]] as Vec3) : null,
    pure: main.pure,
    alwaysPure: main.alwaysPure,
    effect: main.effect.kind,
    effectScale: main.effect.scale,
    effectScaleLog10: main.effect.scaleLog10,
    effectAngle: main.effect.angle,
    effectAxis: main.effect.axis,
    effectTurned: main.effect.turned,
    qDotV,
    qCrossV,
    x0,
    xVec,
    realTerms,
    realOfQvR: realTerms[0]! + realTerms[1]! + realTerms[2]!,
    conjTerms,
    sandwich: sandwichQ,
    qZero: nq === 0,
    rZero: norm(r) === 0,
    vZero: length3(p.v) === 0,
    // The verdicts on the products the panel's notes speak of, with these numbers.
    qvPure: qv.pure,
    qvAlwaysPure: qv.alwaysPure,
    qvRealLog10: qv.realLog10,
    qvRealSign: qv.realSign,
    qvqWhy,
    qvqPure: qvq.pure,
    qvqAlwaysPure: qvq.alwaysPure,
    qvqReal: qvq.result ? qvq.result[0] : 0,
    qvqRealLog10: qvq.realLog10,
    qvqRealSign: qvq.realSign,
    qvrPure: qvr.pure,
    qvrAlwaysPure: qvr.alwaysPure,
    operatorEffect: operator.effect.kind,
    operatorScale: operator.effect.scale,
    operatorScaleLog10: operator.effect.scaleLog10,
  };
}
export type WhySandwichOutputs = ReturnType<typeof compute>;

/** An angle in degrees for reading, with more decimals when one would show 0°, 180° or 360° for an angle that is not. */
function angleWords(x: number): string {
  for (let digits = 1; digits < 6; digits++) {
    const shown = Math.abs(Number(x.toFixed(digits)));
    if (![0, 180, 360].includes(shown) || Math.abs(Math.abs(x) - shown) <= 1e-9) return deg(x, digits);
  }
  return deg(x, 6);
}

/** "270° about k (the same as 90° about −k)": a turn, and the same turn by at most 180° when that reads differently. */
function turnWords(angle: number, axis: Vec3): string {
  const about = vecWords(axis);
  const said = `${angleWords(angle)} about ${about}`;
  // The same rotation by r in (−180°, 180°] about the same axis, then by |r| about ±axis.
  let r = ((((angle + 180) % 360) + 360) % 360) - 180;
  if (r === -180) r = 180;
  if (Math.abs(r) <= TURN_TOL) return `${said} (a full turn, the same as no turn)`;
  const same = `${angleWords(Math.abs(r))} about ${r < 0 ? vecWords(scale3(axis, -1)) : about}`;
  return same === said ? said : `${said} (the same as ${same})`;
}

/** What an always-pure product does to every v, in words. */
export function effectWords(o: WhySandwichOutputs): string {
  const by = scaleWords(o.effectScale, o.effectScaleLog10);
  switch (o.effect) {
    case 'identity':
      return 'leaves every v as it is';
    case 'scale':
      if (o.effectScale > 1) return `only stretches every v by the factor ${by}, with no turn`;
      // (A scale below a double's range is ±0 here, with its sign.)
      if (1 / o.effectScale > 0) return `only shrinks every v by the factor ${by}, with no turn`;
      return `only multiplies every v by ${by}, with no turn`;
    case 'rotation':
      return `turns every v by ${turnWords(o.effectAngle, o.effectAxis)}`;
    case 'rotation-scale':
      return `turns every v by ${turnWords(o.effectAngle, o.effectAxis)} and multiplies it by ${by}`;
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
    'Products of a quaternion Q (and a second one R) with a vector v, computed factor by factor: the real part of the result says whether it is still a vector. For a general Q, only Q v Q* and Q* v Q (and Q v Q⁻¹, which is Q v Q* divided by N(Q)²) both stay vectors for every v and turn them.',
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
      { label: 'Quaternion', tex: `Q = ${texQuat(o.q)},\\ N(Q)^2 = ${powerTex(scaleWords(o.n2, o.n2Log10))}` },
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
      tex: o.pure ? `0 \\ \\text{(a vector)}` : `${powerTex(realWords(o))} \\ne 0 \\ \\text{(not a vector)}`,
    });
    lines.push({ label: 'Vector part', tex: texVec(o.vector!) });
    if (o.pure && length3(p.v) > 1e-9) {
      lines.push({
        label: 'Lengths',
        tex: `|v| = ${texNum(length3(p.v))},\\ |w| = ${texNum(length3(o.vector!))},\\ \\tfrac{|w|}{|v|} = ${powerTex(scaleWords(length3(o.vector!) / length3(p.v), o.sizeLog10))}`,
      });
    }
    return lines;
  },
  describe(p, o) {
    const name = PRODUCTS[p.product].label;
    const with_ = `${name} with v = ${vecWords(p.v)}`;
    if (o.result === null) return `Q = 0 has no inverse, so ${name} is not defined.`;
    if (!o.pure) {
      // When 3 decimals hide the real part, say that the value shown is rounded.
      const shown = quatWords(o.result);
      const value = num(o.real!) !== '0' ? shown : shown === '0' ? 'a quaternion that rounds to 0' : `${shown} (to 3 decimals)`;
      return `${with_} gives ${value}: its real part ${realWords(o)} is not zero, so it is not a vector.`;
    }
    const head = `${with_} gives the vector ${vecWords(o.vector!)} (real part 0)`;
    if (!o.alwaysPure) return `${head}, but only for this v: for most others the real part is not zero.`;
    return `${head}; for every v, ${name} ${effectWords(o)}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
});
