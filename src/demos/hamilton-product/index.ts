// Demo hamilton-product (paper §2.1, eq. 5–6): two quaternions P and Q; PQ and QP side by side, each
// split into its scalar part p0q0 − p⃗·q⃗ and its vector part p0q⃗ + q0p⃗ + p⃗×q⃗. The two differ only in
// the cross product, so PQ − QP = 2 p⃗×q⃗: the product is not commutative.
import './style.css';
import { cross, dot3, length3, multiply, scale3, sub, vectorPart } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { quatWords, texNum, texQuat, texVec, vecWords } from '../format.ts';
import { createPanel } from './panel.ts';

const params = [
  param.quaternion({ name: 'p', label: 'P = p₀ + p₁i + p₂j + p₃k', componentLabels: ['p₀', 'p₁', 'p₂', 'p₃'], default: [1, 2, -1, 0], min: -3, max: 3, step: 0.1, help: 'The left factor.' }),
  param.quaternion({ name: 'q', label: 'Q = q₀ + q₁i + q₂j + q₃k', default: [2, 1, 1, 1], min: -3, max: 3, step: 0.1, help: 'The right factor.' }),
] as const;

export type HamiltonProductParams = ParamsOf<typeof params>;

export function compute(p: HamiltonProductParams) {
  const pv = vectorPart(p.p);
  const qv = vectorPart(p.q);
  const pq = multiply(p.p, p.q);
  const qp = multiply(p.q, p.p);
  const pxq = cross(pv, qv);
  const qxp = cross(qv, pv);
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
    /** PQ = QP exactly when p⃗ × q⃗ = 0 (p⃗ and q⃗ parallel, or one of them zero). */
    commute: length3(pxq) < 1e-12,
  };
}
export type HamiltonProductOutputs = ReturnType<typeof compute>;

/** The view's scale: the longest of p⃗, q⃗, p⃗×q⃗ is drawn 1.4 long (no more than ×2.8 for short ones). */
export function viewScale(o: Pick<HamiltonProductOutputs, 'pv' | 'qv' | 'pxq'>): number {
  return 1.4 / Math.max(0.5, length3(o.pv), length3(o.qv), length3(o.pxq));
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
      {
        label: 'Commute?',
        text: o.commute
          ? 'Yes: p⃗ × q⃗ = 0 (p⃗ and q⃗ are parallel, or one is zero), so PQ = QP.'
          : 'No: p⃗ × q⃗ ≠ 0, so PQ and QP differ in their vector parts.',
      },
    ];
  },
  describe(p, o) {
    const diff = o.commute ? 'they are equal, because p⃗ × q⃗ = 0' : `PQ − QP = 2 p⃗×q⃗ = ${vecWords(o.twoCross)}`;
    return `PQ = ${quatWords(o.pq)} and QP = ${quatWords(o.qp)} for P = ${quatWords(p.p)}, Q = ${quatWords(p.q)}: ${diff}.`;
  },
  panel: createPanel,
  loadView: () => import('./view.ts').then((m) => m.createView),
});
