// Demo hamilton-product (paper §2.1, eq. 5–6): two quaternions P and Q; PQ and QP side by side, each
// split into its scalar part p0q0 − p⃗·q⃗ and its vector part p0q⃗ + q0p⃗ + p⃗×q⃗. The two differ only in
// the cross product, so PQ − QP = 2 p⃗×q⃗: the product is not commutative.
import { dot3, length3, multiply, scale3, sub, vectorPart, type Vec3 } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { quatWords, texNum, texQuat, texVec, vecWords } from '../common/format.ts';
import { log10Big, numSci, overCommonScale, sciFromLog10, toNumber } from '../common/numbers.ts';

const params = [
  param.quaternion({ name: 'p', label: 'P = p₀ + p₁i + p₂j + p₃k', componentLabels: ['p₀', 'p₁', 'p₂', 'p₃'], default: [1, 2, -1, 0], min: -3, max: 3, step: 0.1, help: 'The left factor.' }),
  param.quaternion({ name: 'q', label: 'Q = q₀ + q₁i + q₂j + q₃k', default: [2, 1, 1, 1], min: -3, max: 3, step: 0.1, help: 'The right factor.' }),
] as const;

export type HamiltonProductParams = ParamsOf<typeof params>;

/**
 * p⃗ × q⃗ worked exactly on the numbers as set, read as decimals (numbers.ts): zero exactly when p⃗
 * and q⃗ are parallel or one is 0, with no tolerance, so (0.1, 0.3, 0) × (0.3, 0.9, 0) is 0 (the
 * doubles leave 1.4 × 10⁻¹⁷ there) and (1, 0, 0) × (1, 10⁻¹⁰, 0) is not. Also the nearest doubles, and
 * `scale` times 2 in words, each part from its exact value (so a part below the doubles' range, as
 * 5 × 10⁻³²⁴ times 0.5, is not written 0).
 */
export function exactCross(pv: Vec3, qv: Vec3, scale = 1): { zero: boolean; value: Vec3; words: string } {
  const { ns, scale: s } = overCommonScale([...pv, ...qv]);
  const [a, b, c, d, e, f] = ns as [bigint, bigint, bigint, bigint, bigint, bigint];
  const exact = [b * f - c * e, c * d - a * f, a * e - b * d].map((x) => x * BigInt(scale));
  const value = exact.map((x) => toNumber(x, 2 * s)) as unknown as Vec3;
  const tiny = exact.some((x, i) => x !== 0n && Math.abs(value[i]!) < 5e-4);
  const part = (x: bigint, i: number): string =>
    value[i] !== 0 || x === 0n ? numSci(value[i]!) : `${x < 0n ? '−' : ''}${sciFromLog10(log10Big(x) - 2 * s)}`;
  return { zero: exact.every((x) => x === 0n), value, words: tiny ? `(${exact.map(part).join(', ')})` : vecWords(value) };
}

export function compute(p: HamiltonProductParams) {
  const pv = vectorPart(p.p);
  const qv = vectorPart(p.q);
  const pq = multiply(p.p, p.q);
  const qp = multiply(p.q, p.p);
  const cross = exactCross(pv, qv);
  const pxq = cross.value;
  const qxp = scale3(pxq, -1);
  const dot = dot3(pv, qv);
  return {
    pv,
    qv,
    pq,
    qp,
    dot,
    pxq,
    qxp,
    difference: sub(pq, qp),
    twoCross: scale3(pxq, 2),
    /** PQ = QP exactly when p⃗ × q⃗ = 0 (p⃗ and q⃗ parallel, or one of them zero), decided exactly. */
    commute: cross.zero,
    /** p⃗ × q⃗ and 2 p⃗ × q⃗ in words, no non-zero part written as 0. */
    crossWords: cross.words,
    twoCrossWords: exactCross(pv, qv, 2).words,
  };
}
export type HamiltonProductOutputs = ReturnType<typeof compute>;

/** The view's scale: the longest of p⃗, q⃗, p⃗×q⃗ is drawn 1.4 long (no more than ×2.8 for short ones). */
export function viewScale(o: Pick<HamiltonProductOutputs, 'pv' | 'qv' | 'pxq'>): number {
  return 1.4 / Math.max(0.5, length3(o.pv), length3(o.qv), length3(o.pxq));
}

/** The "Commute?" readout. */
export function commuteWords(o: HamiltonProductOutputs): string {
  if (o.commute) return 'Yes: p⃗ × q⃗ = 0 (p⃗ and q⃗ are parallel, or one is zero), so PQ = QP.';
  // A cross product too small for the 3 decimals of the readouts is written out.
  const hidden = o.pxq.every((x) => Math.abs(x) < 5e-4);
  return `No: p⃗ × q⃗ ${hidden ? `= ${o.crossWords} ` : ''}≠ 0, so PQ and QP differ in their vector parts.`;
}

export default defineDemo({
  id: 'hamilton-product',
  title: 'The Hamilton product PQ and QP (eq. 5–6)',
  summary:
    'Two quaternions P and Q multiplied both ways, each product split into its scalar part p₀q₀ − p⃗·q⃗ and its vector part p₀q⃗ + q₀p⃗ + p⃗×q⃗, with p⃗, q⃗, p⃗×q⃗ and q⃗×p⃗ drawn as arrows: PQ − QP = 2 p⃗×q⃗.',
  paperRef: '§2.1, eq. 5–6',
  params,
  presets: [
    { label: 'i times j', params: { p: [0, 1, 0, 0], q: [0, 0, 1, 0] } },
    { label: 'Parallel vector parts: PQ = QP', params: { p: [1, 1, 1, 0], q: [-0.5, 2, 2, 0] } },
    { label: 'Real P: PQ = QP', params: { p: [2, 0, 0, 0], q: [2, 1, 1, 1] } },
    { label: 'P = Q*: PQ = QP = N²(Q), a real number', params: { p: [1, -1, -1, 0], q: [1, 1, 1, 0] } },
  ],
  compute,
  readouts(_p, o) {
    return [
      { label: 'p⃗ · q⃗', tex: `\\vec p\\cdot\\vec q = ${texNum(o.dot)}` },
      { label: 'p⃗ × q⃗', tex: `\\vec p\\times\\vec q = ${texVec(o.pxq)}` },
      { label: 'q⃗ × p⃗', tex: `\\vec q\\times\\vec p = ${texVec(o.qxp)}` },
      { label: 'PQ', tex: `PQ = ${texQuat(o.pq)}` },
      { label: 'QP', tex: `QP = ${texQuat(o.qp)}` },
      { label: 'PQ − QP', tex: `${texQuat(o.difference)} = 2\\,\\vec p\\times\\vec q` },
      { label: 'Commute?', text: commuteWords(o) },
    ];
  },
  describe(p, o) {
    const diff = o.commute ? 'they are equal, because p⃗ × q⃗ = 0' : `PQ − QP = 2 p⃗×q⃗ = ${o.twoCrossWords}`;
    return `PQ = ${quatWords(o.pq)} and QP = ${quatWords(o.qp)} for P = ${quatWords(p.p)}, Q = ${quatWords(p.q)}: ${diff}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
