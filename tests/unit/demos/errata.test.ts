// errata's compute(): each printed formula disagrees with its correction on random inputs (and the
// corrected ones agree with three.js), agrees exactly where the card says it does by luck, and
// Table 1's arithmetic: 3034 and 714, not 514.
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { ITEMS, LIVE_ITEMS } from '../../../src/demos/errata/data.ts';
import demo, { compute, printedEq1, type ErrataParams } from '../../../src/demos/errata/index.ts';
import { whereWords } from '../../../src/demos/errata/panel.ts';
import { closureVerdict, exampleVerdict, matrixVerdict, term3Verdict, tripleVerdict } from '../../../src/demos/errata/words.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as ErrataParams;
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
/** A "random" input: axis components, angle and v away from the special values that hide the slips. */
const axis = fc.tuple(real(0.2, 1), real(0.2, 1), real(0.2, 1)).map(([a, b, c]) => [a, -b, c] as [number, number, number]);
const angle = real(20, 80);
const vec = fc
  .tuple(real(0.3, 2), real(0.3, 2), real(0.3, 2))
  .filter(([a, b, c]) => Math.abs(a - b) > 0.1 && Math.abs(b - c) > 0.1 && Math.abs(a - c) > 0.1);

function threeMatrix(ax: readonly number[], deg: number): number[] {
  const e = new Matrix4().makeRotationAxis(new Vector3(...ax).normalize(), (deg * Math.PI) / 180).elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
}

describe('errata', () => {
  it('on random inputs every printed formula fails, and the corrected matrices agree with three.js', () => {
    fc.assert(
      fc.property(axis, angle, vec, (ax, a, v) => {
        const o = compute({ ...base, axis: ax, angle: a, v });
        // The five matrix formulas and §3's two steps (ERRATA 12) fail; §3's closure claim (ERRATA 11)
        // fails only at β = ±90° or ±270°, outside these angles. (The count was 5 before items 11–14.)
        expect(o.failing).toBe(6);
        for (const gap of [o.eq1Gap, o.term1Gap, o.term2Gap, o.term3Gap, o.finalGap, o.tripleGap]) expect(gap).toBeGreaterThan(1e-6);
        const m = threeMatrix(ax, a);
        o.eq1Correct.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 9));
        o.finalCorrect.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 9));
        const w = new Vector3(...v).applyMatrix4(new Matrix4().makeRotationAxis(new Vector3(...ax).normalize(), (a * Math.PI) / 180)).toArray();
        o.finalCorrectV.forEach((x, i) => expect(x).toBeCloseTo(w[i]!, 9));
        // The three corrected term matrices add up to the rotation.
        const sum = o.term1Correct.map((x, i) => x + o.term2Correct[i]! + o.term3Matrix[i]!);
        sum.forEach((x, i) => expect(x).toBeCloseTo(m[i]!, 9));
        // The printed eq. 1 is not even a rotation: its rows are not orthonormal.
        const P = o.eq1Printed;
        const row = (r: number) => [P[3 * r]!, P[3 * r + 1]!, P[3 * r + 2]!];
        const dot = (a: number[], b: number[]) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
        const err = Math.max(Math.abs(dot(row(2), row(2)) - 1), Math.abs(dot(row(0), row(2))), Math.abs(dot(row(1), row(2))));
        expect(err).toBeGreaterThan(1e-6);
      }),
      { numRuns: 150 },
    );
  });

  it('marks exactly the misprinted entries', () => {
    const o = compute(base);
    expect(o.eq1Mask).toEqual([0, 0, 0, 0, 0, 0, 1, 1, 0]);
    expect(o.term1Mask).toEqual([0, 0, 1, 0, 0, 0, 0, 0, 0]);
    expect(o.term2Mask).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 1]);
    expect(o.finalMask).toEqual([0, 0, 1, 0, 0, 0, 0, 0, 0]);
    expect(whereWords(o.eq1Mask)).toBe('row 3, columns 1 and 2');
  });

  it('eq. 1 as printed is right by luck for the axes i, j, k and (1, 1, 1)', () => {
    for (const ax of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]] as const) {
      const o = compute({ ...base, axis: [...ax] as [number, number, number] });
      expect(o.eq1Gap).toBeLessThan(1e-12);
      expect(o.eq1Mask.every((m) => m === 0)).toBe(true);
    }
    // …and printedEq1 is literally the paper's third row.
    const u: [number, number, number] = [1 / 3, 2 / 3, 2 / 3];
    const b = 1;
    const P = printedEq1(u, b);
    expect(P[6]).toBeCloseTo((1 - Math.cos(b)) * u[0] * u[1] - Math.sin(b) * u[1], 15);
    expect(P[7]).toBeCloseTo((1 - Math.cos(b)) * u[0] * u[2] + Math.sin(b) * u[0], 15);
  });

  it("the first term's stray entry is harmless at β = 90° (2q0² − 1 = 0) and when v3 = 0", () => {
    expect(compute({ ...base, angle: 90 }).term1Gap).toBeLessThan(1e-12);
    expect(compute({ ...base, v: [1, 0.5, 0] }).term1Gap).toBeLessThan(1e-12);
  });

  it("Table 1: (1 + 2i + 6j)(−4 + 3i + 7j) = −20 − 5i − 17j, 41 · 74 = 3034 and 400 + 25 + 289 = 714", () => {
    const o = compute(base);
    expect(o.paperProduct).toEqual([-20, -5, -17]);
    expect(o.paperLhs).toBe(3034);
    expect(o.paperRhs).toBe(714);
    expect(o.tableHolds).toBe(false);
    // With ij = ji = −1 the real part changes by −2 · 32.
    const minus = compute({ ...base, ij: '-1' });
    expect(minus.tableProduct).toEqual([-84, -5, -17]);
    // A real z1 keeps the law.
    expect(compute({ ...base, z1: [3, 0, 0] }).tableHolds).toBe(true);
  });

});

type V3 = [number, number, number];
const threeQ = (ax: readonly number[], deg: number) => new Quaternion().setFromAxisAngle(new Vector3(...ax).normalize(), (deg * Math.PI) / 180);
/** Hamilton product with three.js (x, y, z, w), returned scalar first. */
function hamilton(...qs: Quaternion[]): [number, number, number, number] {
  const r = qs.reduce((acc, q) => acc.clone().multiply(q));
  return [r.w, r.x, r.y, r.z];
}
const edgeAxis = fc.constantFrom<V3>([1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [1, 1, 1], [-1, -1, -1], [1, 1, 0], [0, 1, 2], [1, 2, 3], [1e-6, 0, 1], [1000, 1, -3]);
const edgeAngle = fc.constantFrom(0, 90, -90, 270, -270, 180, -180, 360, -360, 359, 60, 0.5);
const edgeV = fc.constantFrom<V3>([0, 0, 0], [1, 0, 0], [0, 0, 1], [1, 2, 3], [1, 0.5, 1], [0.5, 1, 0], [2, -2, 2]);
const anyAxis = fc.oneof(edgeAxis, fc.tuple(real(-3, 3), real(-3, 3), real(-3, 3)).filter((v) => Math.hypot(...v) > 1e-3));
const anyAngle = fc.oneof(edgeAngle, real(-360, 360), fc.integer({ min: -360, max: 360 }));
const anyV = fc.oneof(edgeV, fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2)));

describe('errata: the items added for ERRATA 11–14, and the count', () => {
  it('the Show choice lists every erratum, ten of them', () => {
    const show = demo.params.find((s) => s.name === 'show')!;
    expect(show.kind).toBe('choice');
    if (show.kind === 'choice') expect(show.options.map((o) => o.value)).toEqual(['all', ...ITEMS]);
    expect(ITEMS).toEqual(['eq1', 'term1', 'term2', 'term3', 'final', 'table1', 'closure', 'triple', 'example', 'table3']);
  });

  it('the readout counts the 7 items that take the reader’s numbers, and says so (the old one said “of 5”)', () => {
    const o = compute(base);
    expect(o.liveItems).toBe(7);
    expect(LIVE_ITEMS).toEqual(['eq1', 'term1', 'term2', 'term3', 'final', 'closure', 'triple']);
    const text = (demo.readouts(base, o).find((r) => r.label === 'Printed formulas') as { text: string }).text;
    expect(text).toBe(
      "6 of the 7 printed formulas and claims that can be tried on your numbers are wrong for them (largest error 3.495). The other errata (Table 1's arithmetic, §4's worked example, §6's table number) do not depend on your numbers.",
    );
    expect(demo.describe(base, o)).toContain('6 of the 7 printed formulas and claims that can be tried on these numbers are wrong for them');
    // At β = 90° the stray entry of §5's first term vanishes (cos β = 0) and Q·Q is pure.
    const at90 = compute({ ...base, angle: 90 });
    expect(at90.term1Gap).toBeLessThan(1e-12);
    expect(at90.closureSquarePure).toBe(true);
    expect(at90.failing).toBe(6);
    expect(demo.describe({ ...base, axis: [1, 0, 0], angle: 0, v: [0, 0, 0] }, compute({ ...base, axis: [1, 0, 0], angle: 0, v: [0, 0, 0] }))).toContain(
      'none of the 7 printed formulas and claims that can be tried on these numbers is wrong for them',
    );
  });

  it('failing counts exactly the live items whose check fails, for any numbers', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyV, (axis, angle, v) => {
        const p = { ...base, axis, angle, v };
        const o = compute(p);
        const fails = [
          o.eq1Gap > 1e-9, o.term1Gap > 1e-9, o.term2Gap > 1e-9, o.term3Gap > 1e-9, o.finalGap > 1e-9,
          closureVerdict(p, o).fails, tripleVerdict(p, o).fails,
        ];
        expect(o.failing).toBe(fails.filter(Boolean).length);
      }),
      { numRuns: 300 },
    );
  });

  it('ERRATA 11: (1 + i)² = 2i, and the reader’s Q·Q = cos β + û sin β is pure exactly at β = ±90°, ±270°', () => {
    expect(compute(base).closureOnePlusI).toEqual([0, 2, 0, 0]);
    fc.assert(
      fc.property(anyAxis, fc.oneof(edgeAngle, fc.integer({ min: -360, max: 360 })), (axis, angle) => {
        const p = { ...base, axis, angle };
        const o = compute(p);
        // Q·Q against three.js: the quaternion of the turn by 2β, (û sin β, cos β).
        const want = hamilton(threeQ(axis, angle), threeQ(axis, angle));
        o.closureSquare.forEach((x, i) => expect(x).toBeCloseTo(want[i]!, 12));
        const q2 = threeQ(axis, 2 * angle);
        expect(Math.abs(o.closureSquare[0] - q2.w)).toBeLessThan(1e-12);
        expect(o.closureFormulaGap).toBeLessThan(1e-12);
        const odd90 = [90, -90, 270, -270].includes(angle);
        expect(o.closureSquarePure).toBe(odd90);
        expect(o.closureQPure).toBe(angle === 180 || angle === -180);
        if (odd90) expect(Math.abs(want[0])).toBeLessThan(1e-12);
        else expect(Math.abs(want[0])).toBeGreaterThan(1e-3); // integer degrees: |cos β| ≥ sin 1°
        const v = closureVerdict(p, o);
        expect(v.fails).toBe(odd90);
        if (odd90) expect(v.text).toContain('so Q·Q is pure');
        else if (o.closureQPure) expect(v.text).toContain('Your Q is pure itself');
        else expect(v.text).toContain('your Q is no counterexample');
        expect(v.text).toContain('(1 + i)(1 + i) = 2i is a counterexample whatever you set.');
      }),
      { numRuns: 300 },
    );
  });

  it('ERRATA 12: on p⃗ = v, q⃗ = vec(Q), r⃗ = w the triple product changes sign, the grouping is q⃗ + r⃗, and R = Q* gives 0', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyV, (axis, angle, v) => {
        const p = { ...base, axis, angle, v };
        const o = compute(p);
        const Q = threeQ(axis, angle);
        const P = new Vector3(...v);
        const q = new Vector3(Q.x, Q.y, Q.z);
        const r = P.clone().applyQuaternion(Q);
        o.tripleR.forEach((x, i) => expect(x).toBeCloseTo(r.toArray()[i]!, 12));
        const pqr = new Vector3().crossVectors(P, q).dot(r);
        const prq = new Vector3().crossVectors(P, r).dot(q);
        expect(o.triplePQR).toBeCloseTo(pqr, 12);
        expect(o.triplePRQ).toBeCloseTo(prq, 12);
        expect(prq).toBeCloseTo(-pqr, 12); // the scalar triple product: (p × q)·r = −(p × r)·q
        const q0 = Q.w;
        expect(o.tripleUngrouped).toBeCloseTo(-q0 * q.dot(P) - q0 * P.dot(r), 12);
        expect(o.tripleGroupedCorrect).toBeCloseTo(o.tripleUngrouped, 12);
        expect(o.tripleGroupedPrinted).toBeCloseTo(-q0 * q.clone().sub(r).dot(P), 12);
        // The real part of Q p⃗ R, R = q0 + r⃗, by three.js's product (unnormalised R is fine).
        const R = new Quaternion(r.x, r.y, r.z, q0);
        const real = hamilton(Q, new Quaternion(P.x, P.y, P.z, 0), R)[0];
        expect(o.tripleReal).toBeCloseTo(real, 10);
        expect(o.tripleCorrectLine).toBeCloseTo(real, 10);
        // R = Q*: the real part is 0; the printed line is −2q0(q⃗·p⃗) there, and 0 at r⃗ = q⃗ instead.
        expect(Math.abs(o.tripleRealAtConjugate)).toBeLessThan(1e-12);
        expect(o.triplePrintedLineAtConjugate).toBeCloseTo(-2 * q0 * q.dot(P), 12);
        const printedAt = (rr: Vector3) => -q0 * q.clone().sub(rr).dot(P) + new Vector3().crossVectors(P, rr).dot(q);
        expect(Math.abs(printedAt(q))).toBeLessThan(1e-12);
        // The verdict: fails exactly when a printed step gives a different number; its reasons are true.
        const swap = Math.abs(prq - pqr) > 1e-9;
        const group = Math.abs(2 * q0 * P.dot(r)) > 1e-9;
        const verdict = tripleVerdict(p, o);
        expect(verdict.fails).toBe(swap || group);
        expect(verdict.text.includes('but minus it')).toBe(swap);
        expect(verdict.text.includes('which is −q₀(q⃗ + r⃗)·p⃗')).toBe(group);
        if (verdict.text.includes('at β = ')) {
          expect(Math.abs(angle % 360)).toBe(180);
          expect(Math.abs(pqr)).toBeLessThan(1e-9);
          expect(Math.abs(q0)).toBeLessThan(1e-12);
        }
        if (verdict.text.includes('p⃗ = v = 0')) expect(v.every((c) => c === 0)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('ERRATA 13: §4’s example by src/math: printed line √2 k, corrected ½j + ½k − ½j + ½k = k', () => {
    const o = compute(base);
    const h = Math.SQRT1_2;
    [h, h, 0, 0].forEach((x, i) => expect(o.exampleQ[i]).toBeCloseTo(x, 15));
    [0, 0, h, h].forEach((x, i) => expect(o.exampleQv[i]).toBeCloseTo(x, 15));
    [0, 0.5, 0.5].forEach((x, i) => expect(o.exampleScaled[i]).toBeCloseTo(x, 15));
    [0, -0.5, 0.5].forEach((x, i) => expect(o.exampleCross[i]).toBeCloseTo(x, 15));
    [0, 0, 1].forEach((x, i) => expect(o.exampleSum[i]).toBeCloseTo(x, 15));
    [0, 0.5, -0.5].forEach((x, i) => expect(o.examplePrintedCross[i]).toBeCloseTo(x, 15));
    [0, h, h].forEach((x, i) => expect(o.examplePrintedScaled[i]).toBeCloseTo(x, 15));
    [0, -h, h].forEach((x, i) => expect(o.examplePrintedCrossTerm[i]).toBeCloseTo(x, 15));
    [0, 0, Math.SQRT2].forEach((x, i) => expect(o.examplePrintedSum[i]).toBeCloseTo(x, 15));
    // Against three.js: Q j Q* with Q for 90° about i is k.
    const Q = threeQ([1, 0, 0], 90);
    const w = hamilton(Q, new Quaternion(0, 1, 0, 0), Q.clone().conjugate());
    o.exampleProduct.forEach((x, i) => expect(x).toBeCloseTo(w[i]!, 15));
    [0, 0, 0, 1].forEach((x, i) => expect(o.exampleProduct[i]).toBeCloseTo(x, 15));
    expect(exampleVerdict(o)).toBe(
      'Read literally, the printed line adds up to 1.414k = √2 k, not k; the corrected line adds up to k, as the Hamilton product gives: Q j Q* = k.',
    );
    // Fixed numbers: the same whatever the reader sets.
    expect(compute({ ...base, axis: [0, 1, 2], angle: -33, v: [2, 0, 1] }).examplePrintedSum).toEqual(o.examplePrintedSum);
  });

  it('ERRATA 14: the Show choice names §6’s wrong table number', () => {
    const show = demo.params.find((s) => s.name === 'show')!;
    if (show.kind === 'choice') expect(show.options.find((o) => o.value === 'table3')?.label).toBe('§6, “the Simulation Algorithm of Table 1”');
  });
});

describe('errata: every verdict sentence of the matrix cards is true', () => {
  /** Eq. 1's row 3 as ERRATA 1 prints it, minus the correct row from three.js, applied to v. */
  function eq1Error(axis: V3, angle: number, v: V3): number {
    const [x, y, z] = new Vector3(...axis).normalize().toArray();
    const c = Math.cos((angle * Math.PI) / 180);
    const s = Math.sin((angle * Math.PI) / 180);
    const m = threeMatrix(axis, angle);
    return v[0] * ((1 - c) * x * y - s * y - m[6]!) + v[1] * ((1 - c) * x * z + s * x - m[7]!);
  }

  it('eq. 1: fails exactly when the printed row 3 changes the result; each reason for agreeing holds', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyV, (axis, angle, v) => {
        const p = { ...base, axis, angle, v };
        const o = compute(p);
        const err = Math.abs(eq1Error(axis, angle, v));
        expect(Math.abs(o.eq1Gap - err)).toBeLessThan(1e-12);
        const verdict = matrixVerdict('eq1', p, o, whereWords(o.eq1Mask));
        expect(verdict.fails).toBe(o.eq1Gap > 1e-9);
        const t = verdict.text;
        const [x, y, z] = axis;
        const line = (y === 0 && z === 0) || (x === 0 && z === 0) || (x === 0 && y === 0) || (x === y && y === z);
        if (t.includes('Row 3 itself is right here')) expect(line || angle % 360 === 0).toBe(true);
        if (line || angle % 360 === 0) expect(err).toBeLessThan(1e-12);
        if (t.includes('entry (3, 1) multiplies v₁ = 0')) expect(v[0] === 0).toBe(true);
        if (t.includes('entry (3, 2) multiplies v₂ = 0')) expect(v[1] === 0).toBe(true);
        if (t.includes('entry (3, 1) is right for this axis')) expect(x === 0 || y === z).toBe(true);
        if (t.includes('entry (3, 2) is right for this axis')) expect(z === 0 || x === y).toBe(true);
        if (t.includes('It does not even keep lengths')) expect(Math.abs(o.eq1PrintedLength - Math.hypot(...v))).toBeGreaterThanOrEqual(1e-3);
      }),
      { numRuns: 400 },
    );
  });

  it('§5’s three term matrices and the final matrix: each reason for agreeing holds', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyV, (axis, angle, v) => {
        const p = { ...base, axis, angle, v };
        const o = compute(p);
        const q = threeQ(axis, angle);
        const t1 = matrixVerdict('term1', p, o, whereWords(o.term1Mask));
        // The stray entry adds (2q0² − 1)·v3 = cos β · v3.
        expect(o.term1Gap).toBeCloseTo(Math.abs(Math.cos((angle * Math.PI) / 180) * v[2]), 12);
        if (t1.text.includes('which is 0 here')) expect(v[2] === 0).toBe(true);
        if (t1.text.includes('which is 0 at β')) expect(Math.abs(angle % 180)).toBe(90);
        const t2 = matrixVerdict('term2', p, o, whereWords(o.term2Mask));
        expect(o.term2Gap).toBeCloseTo(Math.abs(2 * q.z * (1 - q.z) * v[2]), 12);
        if (t2.text.includes('û has no k component')) expect(axis[2] === 0).toBe(true);
        if (t2.text.includes('β is a whole number of turns')) expect(angle % 360 === 0).toBe(true);
        if (t2.text.includes('q₃ = 1 here')) expect(q.z).toBeCloseTo(1, 12);
        const t3 = term3Verdict(p, o);
        // Label minus matrix: 2q0²(v × q⃗) + 2q0(v × q⃗) = 2q0(q0 + 1)(v × q⃗).
        const vq = new Vector3().crossVectors(new Vector3(...v), new Vector3(q.x, q.y, q.z));
        expect(o.term3Gap).toBeCloseTo(Math.max(...vq.toArray().map((c) => Math.abs(2 * q.w * (q.w + 1) * c))), 12);
        expect(t3.fails).toBe(o.term3Gap > 1e-9);
        if (t3.text.includes('a half turn')) expect(Math.abs(q.w)).toBeLessThan(1e-12);
        if (t3.text.includes('q⃗ = û sin(β/2) is 0')) expect(angle % 360 === 0).toBe(true);
        if (t3.text.includes('v is along û')) expect(vq.length()).toBeLessThan(1e-9);
        const f = matrixVerdict('final', p, o, whereWords(o.finalMask));
        if (f.text.includes('which is 0 here')) expect(v[2] === 0).toBe(true);
        for (const verdict of [t1, t2, t3, f]) expect(verdict.text.startsWith(verdict.fails ? 'The printed' : 'The two agree for these numbers, by luck')).toBe(true);
      }),
      { numRuns: 400 },
    );
  });
});

