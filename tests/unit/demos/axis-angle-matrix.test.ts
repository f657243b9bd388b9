// axis-angle-matrix: eq. 1 (corrected) against three.js's own axis–angle matrix, the traced terms
// against the matrix, and the misprinted third row (ERRATA 1) exactly where it differs.
import fc from 'fast-check';
import { Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, printedFWords, printedVerdictWords } from '../../../src/demos/axis-angle-matrix/index.ts';
import {
  PRINTED_RULES,
  RULES,
  SHOWN_TOLERANCE,
  entryVerdict,
  entryVerdictWords,
  ruleSubstitutedTex,
  ruleValue,
} from '../../../src/demos/common/eq1.ts';

/** Row-major 4×4 of a turn by `deg` about `axis`, from three.js (elements are column-major). */
function threeMatrix(axis: [number, number, number], deg: number): number[] {
  const m = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  const e = m.elements;
  return Array.from({ length: 16 }, (_, i) => e[(i % 4) * 4 + Math.floor(i / 4)]!);
}

const axisArb = fc
  .tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }))
  .filter((v) => Math.hypot(...v) > 1e-3);

describe('axis-angle-matrix compute', () => {
  it('builds the glRotated matrix of eq. 1, the same as three.js, for any axis and angle', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: -360, max: 360, noNaN: true }), (axis, angle) => {
        const o = compute({ axis, angle, printed: false });
        const want = threeMatrix(axis, angle);
        o.matrix.forEach((x, i) => expect(x).toBeCloseTo(want[i]!, 10));
        expect(o.det).toBeCloseTo(1, 10);
        expect(o.orthogonality).toBeLessThan(1e-12);
      }),
    );
  });

  it('the default: c = 1/2, s = √3/2, û = (2, 3, 6)/7, and the columns are where i, j, k go', () => {
    const o = compute({ axis: [2, 3, 6], angle: 60, printed: false });
    expect(o.c).toBeCloseTo(0.5, 12);
    expect(o.s).toBeCloseTo(Math.sqrt(3) / 2, 12);
    expect(o.unitAxis).toEqual([2 / 7, 3 / 7, 6 / 7].map((x): unknown => expect.closeTo(x, 12)));
    // First column by hand: (c + (1−c)ux², (1−c)ux uy + s uz, (1−c)ux uz − s uy).
    const [ux, uy, uz] = [2 / 7, 3 / 7, 6 / 7];
    const s = Math.sqrt(3) / 2;
    expect(o.imageI[0]).toBeCloseTo(0.5 + 0.5 * ux * ux, 12);
    expect(o.imageI[1]).toBeCloseTo(0.5 * ux * uy + s * uz, 12);
    expect(o.imageI[2]).toBeCloseTo(0.5 * ux * uz - s * uy, 12);
    const i = new Vector3(1, 0, 0).applyAxisAngle(new Vector3(2, 3, 6).normalize(), Math.PI / 3);
    expect(o.imageI[0]).toBeCloseTo(i.x, 12);
  });

  it('every traced term gives its matrix entry', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: -360, max: 360, noNaN: true }), (axis, angle) => {
        const o = compute({ axis, angle, printed: false });
        RULES.forEach((r, n) => expect(ruleValue(r, o.unitAxis, o.c, o.s)).toBeCloseTo(o.matrix[n]!, 12));
      }),
    );
  });

  it('shows the numbers put into a term', () => {
    const o = compute({ axis: [0, 0, 1], angle: 90, printed: false });
    expect(ruleSubstitutedTex(RULES[1]!, o.unitAxis, o.c, o.s)).toBe('(1 - 0) \\cdot 0 \\cdot 0 - 1 \\cdot 1 = -1');
    expect(ruleSubstitutedTex(RULES[0]!, o.unitAxis, o.c, o.s)).toBe('0 + (1 - 0) \\cdot 0^2 = 0');
  });

  it('the printed eq. 1 differs only in row 3, columns 1 and 2, and only off the coordinate axes', () => {
    const o = compute({ axis: [2, 3, 6], angle: 90, printed: true });
    const [ux, uy, uz] = [2 / 7, 3 / 7, 6 / 7];
    // Printed: (1−c)ux uy − s uy and (1−c)ux uz + s ux, with c = 0, s = 1.
    expect(o.printed[8]).toBeCloseTo(ux * uy - uy, 12);
    expect(o.printed[9]).toBeCloseTo(ux * uz + ux, 12);
    o.printed.forEach((x, n) => {
      if (!(n in PRINTED_RULES)) expect(x).toBeCloseTo(o.matrix[n]!, 12);
    });
    expect(Math.abs(o.printed[8] - o.matrix[8])).toBeGreaterThan(0.1);
    expect(Math.abs(o.printedDet - 1)).toBeGreaterThan(0.01);
    expect(o.printedOrthogonality).toBeGreaterThan(0.01);
    for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [number, number, number][]) {
      expect(compute({ axis, angle: 73, printed: true }).misprintGap).toBeLessThan(1e-15);
    }
  });

  it('reads out in words, with a true minus sign', () => {
    const p = { axis: [0, 0, 1] as [number, number, number], angle: 90, printed: false };
    expect(demo.describe(p, compute(p))).toBe(
      'glRotated(90, 0, 0, 1) puts c = 0 and s = 1 into eq. 1 and turns the F 90° about k: i goes to j, j to −i, k to k.',
    );
    const rows = demo.readouts(p, compute(p));
    expect(rows.find((r) => r.label === 'As printed')).toBeDefined();
  });
});

type V3 = [number, number, number];

/** The two misprinted entries as ERRATA 1 prints them, written out here, minus three.js's correct ones. */
function printedMinusCorrect(axis: V3, deg: number): [number, number] {
  const [x, y, z] = new Vector3(...axis).normalize().toArray();
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  const m = threeMatrix(axis, deg);
  return [(1 - c) * x * y - s * y - m[8]!, (1 - c) * x * z + s * x - m[9]!];
}

/** The axes and angles where the misprint hides or nearly hides, and some where it does not. */
const EDGE_AXES: V3[] = [
  [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1],
  [1, 1, 1], [-1, -1, -1], [2, 2, 2], [1, 1, 0], [0, 1, 1], [1, 0, 1], [0, 1, 2], [1, -1, 1], [2, 3, 6],
  [1, 1e-12, 0], [1e-300, 0, 1], [1000, 1000, 999.999], [1000, -1e-9, 3],
];
const EDGE_ANGLES = [0, 180, -180, 360, -360, 359, 120, 90, 0.01, -1e-9, 1]; // 720 is outside the angle's range
const edgeAxis = fc.constantFrom(...EDGE_AXES);
const edgeAngle = fc.constantFrom(...EDGE_ANGLES);
const anyAxis = fc.oneof(edgeAxis, axisArb);
const anyAngle = fc.oneof(edgeAngle, fc.double({ min: -360, max: 360, noNaN: true }));

// What each reason the words give means, checked on the axis as set and β in degrees: these are the
// factors of printed − correct, (1−c)·u_x·(u_y − u_z) and (1−c)·u_z·(u_x − u_y), being 0.
const FACTOR_HOLDS: Record<string, (a: V3, deg: number) => boolean> = {
  turn: (_a, deg) => deg % 360 === 0,
  ux: (a) => a[0] === 0,
  uz: (a) => a[2] === 0,
  'uy=uz': (a) => a[1] === a[2],
  'ux=uy': (a) => a[0] === a[1],
};
const ENTRY_FACTORS = { 8: ['turn', 'ux', 'uy=uz'], 9: ['turn', 'uz', 'ux=uy'] } as const;

describe('axis-angle-matrix: where eq. 1 as printed agrees (ERRATA 1)', () => {
  it('the old verdict was false at its own preset, 120° about (1, 1, 1): û is not along i, j or k', () => {
    const p = { axis: [1, 1, 1] as V3, angle: 120, printed: false };
    const text = (demo.readouts(p, compute(p)).find((r) => r.label === 'As printed') as { text: string }).text;
    expect(text).not.toContain('û lies along i, j or k');
    expect(text).toBe('Eq. 1 as printed agrees here: both differences are 0, because û = (1, 1, 1)/√3.');
  });

  it('the printed entries differ from the correct ones by (1−c)·u_x(u_y − u_z) and (1−c)·u_z(u_x − u_y)', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (axis, angle) => {
        const o = compute({ axis, angle, printed: false });
        const [x, y, z] = new Vector3(...axis).normalize().toArray();
        const [d31, d32] = printedMinusCorrect(axis, angle);
        expect(o.diff31).toBeCloseTo((1 - o.c) * x * (y - z), 12);
        expect(o.diff32).toBeCloseTo((1 - o.c) * z * (x - y), 12);
        expect(o.diff31).toBeCloseTo(d31, 12);
        expect(o.diff32).toBeCloseTo(d32, 12);
        expect(o.misprintGap).toBeCloseTo(Math.max(Math.abs(d31), Math.abs(d32)), 12);
      }),
      { numRuns: 300 },
    );
  });

  it('the verdict and every reason it gives are true, for random and edge axes and angles', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (axis, angle) => {
        const o = compute({ axis, angle, printed: false });
        const [d31, d32] = printedMinusCorrect(axis, angle);
        const gap = Math.max(Math.abs(d31), Math.abs(d32));
        const [x, y, z] = axis;
        const turn = angle % 360 === 0;
        const line =
          (y === 0 && z === 0) || (x === 0 && z === 0) || (x === 0 && y === 0) || (x === y && y === z);
        // Both products vanish exactly when a factor of each does.
        const zero = (e: 8 | 9) => ENTRY_FACTORS[e].some((f) => FACTOR_HOLDS[f]!(axis, angle));
        expect(turn || line).toBe(zero(8) && zero(9));
        const words = printedVerdictWords(o);
        if (turn || line) {
          expect(o.misprintVerdict).toBe('exact');
          expect(gap).toBeLessThan(1e-12);
          expect(words).toMatch(/^Eq\. 1 as printed agrees here: both differences are 0, because /);
          // Each reason named is true of these numbers.
          const s = (a: number) => (a > 0 ? '' : '−');
          const said = words.slice(words.indexOf('because ') + 8, -1).split(' and ');
          for (const r of said) {
            if (r.startsWith('β')) expect(turn && r === `β = ${angle === 0 ? 0 : String(angle).replace('-', '−')}°, a whole number of turns (c = 1)`).toBe(true);
            else if (r.endsWith('i')) expect(y === 0 && z === 0 && r === `û = ${s(x)}i`).toBe(true);
            else if (r.endsWith('j')) expect(x === 0 && z === 0 && r === `û = ${s(y)}j`).toBe(true);
            else if (r.endsWith('k')) expect(x === 0 && y === 0 && r === `û = ${s(z)}k`).toBe(true);
            else expect(x === y && y === z && r === `û = ${s(x)}(1, 1, 1)/√3`).toBe(true);
          }
          expect(said.length).toBe((turn ? 1 : 0) + (line ? 1 : 0));
        } else if (gap < SHOWN_TOLERANCE) {
          expect(o.misprintVerdict).toBe('hidden');
          expect(words).toContain('off here by less than 0.001');
          expect(words).toContain('it is not right');
        } else {
          expect(o.misprintVerdict).toBe('shown');
          expect(words).toMatch(/^Row 3 as printed is \(.*\), not \(.*\): the printed matrix is not a rotation \(its determinant is /);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('each entry’s verdict and its reasons are true, from that entry’s own difference', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (axis, angle) => {
        const o = compute({ axis, angle, printed: false });
        const diffs = printedMinusCorrect(axis, angle);
        ([8, 9] as const).forEach((entry, n) => {
          const difference = n === 0 ? o.diff31 : o.diff32;
          const v = entryVerdict(entry, axis, angle, difference);
          const holding = ENTRY_FACTORS[entry].filter((f) => FACTOR_HOLDS[f]!(axis, angle));
          const words = entryVerdictWords(entry, axis, angle, difference, o.printedDet);
          if (holding.length > 0) {
            expect(v.kind).toBe('exact');
            if (v.kind === 'exact') expect(v.reasons.map((r) => r.id)).toEqual(holding);
            expect(Math.abs(diffs[n]!)).toBeLessThan(1e-12);
            expect(words).toMatch(/^Here the two agree: the difference is 0 because /);
          } else if (Math.abs(diffs[n]!) < SHOWN_TOLERANCE) {
            expect(v.kind).toBe('hidden');
            expect(words).toContain('it is not right');
          } else {
            expect(v.kind).toBe('shown');
            expect(words).toContain(`That is off by ${Number(Math.abs(diffs[n]!).toFixed(3))}`);
          }
        });
      }),
      { numRuns: 500 },
    );
  });

  it('entry (3, 1) is right for the axis (0, 1, 2) because u_x = 0, entry (3, 2) is not', () => {
    const p = { axis: [0, 1, 2] as V3, angle: 60, printed: false };
    const o = compute(p);
    expect(entryVerdictWords(8, p.axis, p.angle, o.diff31, o.printedDet)).toBe('Here the two agree: the difference is 0 because the x component of û is 0.');
    // (1 − ½)·(2/√5)·(0 − 1/√5) = −0.2, and det = 1 + (printed − correct row 3)·(correct row 3) = 0.96.
    expect(o.diff32).toBeCloseTo(-0.2, 12);
    expect(o.printedDet).toBeCloseTo(0.96, 12);
    expect(entryVerdictWords(9, p.axis, p.angle, o.diff32, o.printedDet)).toBe('That is off by 0.2: the printed matrix is not a rotation (its determinant is 0.96, not 1).');
    expect(printedVerdictWords(o)).toBe(
      'Row 3 as printed is (−0.387, 0, 0.9), not (−0.387, 0.2, 0.9): the printed matrix is not a rotation (its determinant is 0.96, not 1).',
    );
  });

  it('the printed matrix is never a rotation once it differs: its determinant, or its third row, says so', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (axis, angle) => {
        const o = compute({ axis, angle, printed: true });
        if (o.misprintVerdict !== 'shown') return;
        const P = o.printed;
        const row3 = new Vector3(P[8], P[9], P[10]);
        const det = new Matrix4().set(P[0], P[1], P[2], 0, P[4], P[5], P[6], 0, P[8], P[9], P[10], 0, 0, 0, 0, 1).determinant();
        expect(o.printedDet).toBeCloseTo(det, 12);
        const words = printedVerdictWords(o);
        if (Math.abs(det - 1) >= SHOWN_TOLERANCE) {
          expect(words).toContain(`its determinant is ${String(Number(det.toFixed(3))).replace('-', '−')}, not 1`);
        } else {
          expect(words).toContain('its third row is no longer a unit vector at right angles to the other two');
          const r1 = new Vector3(P[0], P[1], P[2]);
          const r2 = new Vector3(P[4], P[5], P[6]);
          expect(Math.max(Math.abs(row3.length() - 1), Math.abs(row3.dot(r1)), Math.abs(row3.dot(r2)))).toBeGreaterThan(1e-4);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('the preset “The misprint at work”: the printed matrix flattens the F and stretches its bars by √2, no shear', () => {
    const p = demo.presets!.find((x) => x.label === 'The misprint at work')!.params as { axis: V3; angle: number; printed: boolean };
    expect(p).toEqual({ axis: [1, -1, 1], angle: 120, printed: true });
    const o = compute(p);
    // 120° about (1, −1, 1)/√3: c = −½, s = √3/2; written out from ERRATA 1's printed row 3 and three.js.
    const m = threeMatrix(p.axis, p.angle);
    const [d31, d32] = printedMinusCorrect(p.axis, p.angle);
    const P = [m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]! + d31, m[9]! + d32, m[10]!];
    P.forEach((x, n) => expect(o.printed[Math.floor(n / 3) * 4 + (n % 3)]).toBeCloseTo(x, 12));
    // Rows (0, −1, 0), (0, 0, −1), (0, 1, 0): row 3 is −row 1, so the rank is 2 and det = 0.
    [0, -1, 0, 0, 0, -1, 0, 1, 0].forEach((x, n) => expect(P[n]).toBeCloseTo(x, 12));
    expect(o.printedDet).toBeCloseTo(0, 12);
    // i (the F's thickness) goes to 0; j (its bars) to (−1, 0, 1), √2 long; k (its stem) to −j, 1 long;
    // the images of j and k are perpendicular: a flattening and a stretch, not a shear.
    expect(o.printedStretch[0]).toBeCloseTo(0, 12);
    expect(o.printedStretch[1]).toBeCloseTo(Math.SQRT2, 12);
    expect(o.printedStretch[2]).toBeCloseTo(1, 12);
    expect(o.printedBarStemAngle).toBeCloseTo(90, 10);
    expect(printedFWords(o)).toBe(
      "Eq. 1 as printed sends i to (0, 0, 0), j to (−1, 0, 1) and k to −j (determinant 0): it multiplies the F's thickness (along i) by 0, its bars (along j) by 1.414 and its stem (along k) by 1, and bars and stem still meet at 90°.",
    );
    expect(printedFWords(o)).not.toContain('shear');
    const rows = demo.readouts(p, o);
    expect(rows.find((r) => r.label === 'The F as printed')).toBeDefined();
    expect(demo.readouts({ ...p, printed: false }, o).find((r) => r.label === 'The F as printed')).toBeUndefined();
  });

  it('what the printed matrix does to the F is what its columns say, for any axis and angle', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, (axis, angle) => {
        const o = compute({ axis, angle, printed: true });
        const [d31, d32] = printedMinusCorrect(axis, angle);
        const m = threeMatrix(axis, angle);
        const cols = [new Vector3(m[0], m[4], m[8]! + d31), new Vector3(m[1], m[5], m[9]! + d32), new Vector3(m[2], m[6], m[10])];
        cols.forEach((c, n) => expect(o.printedStretch[n]).toBeCloseTo(c.length(), 12));
        const a = o.printedBarStemAngle;
        if (a !== null) expect(a).toBeCloseTo((cols[1]!.angleTo(cols[2]!) * 180) / Math.PI, 6);
        const words = printedFWords(o);
        if (a !== null && Math.abs(a - 90) >= 0.05) expect(words).toContain('not 90°');
      }),
      { numRuns: 200 },
    );
  });
});

