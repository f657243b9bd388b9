// rotate-vector's compute() with both angle encodings, and the step-through of the paper's §4
// algebra: with the paper's example (u = i, α = 45° in Q = cos α + u sin α, v = j) its lines are the
// paper's, corrected, and for any numbers its pieces add up to three.js's rotation. θ is always the
// turn, α the paper's angle (half of it): the labels, readouts and notes are checked for that.
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, type RotateVectorParams } from '../../../src/demos/rotate-vector/index.ts';
import { stepsFor } from '../../../src/demos/rotate-vector/steps.ts';
import { texExact, texQuatTerms, wordsExact } from '../../../src/demos/common/exact.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as RotateVectorParams;
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

function threeTurn(ax: readonly number[], deg: number, v: readonly number[]): number[] {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...ax).normalize(), (deg * Math.PI) / 180);
  return new Vector3(...v).applyQuaternion(q).toArray();
}

describe('rotate-vector encodings', () => {
  it('keeps the sentence of the half-angle default: j rotated 90° about i gives k', () => {
    const o = compute(base);
    expect(demo.describe(base, o)).toBe('j rotated 90° about i gives k.');
    expect(o.turn).toBe(90);
  });

  it("reads the angle as the paper's α in Q = cos α + u sin α: a turn by θ = 2α", () => {
    fc.assert(
      fc.property(real(-360, 360), (angle) => {
        const o = compute({ ...base, encoding: 'paper', angle, v: [0.3, 1, -0.4] });
        expect(o.turn).toBe(2 * angle);
        const rad = (angle * Math.PI) / 180;
        // Q = cos α + i sin α, the paper's Q with its angle.
        [Math.cos(rad), Math.sin(rad), 0, 0].forEach((x, i) => expect(o.q[i]).toBeCloseTo(x, 12));
        threeTurn([1, 0, 0], 2 * angle, [0.3, 1, -0.4]).forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 9));
      }),
      { numRuns: 100 },
    );
  });

  it("the paper's preset turns j to k and says 90°; with Q* v Q to −k", () => {
    const preset = demo.presets!.find((p) => p.label.startsWith("The paper's example"))!;
    const p = { ...base, ...preset.params };
    expect(p.angle).toBe(45);
    const o = compute(p);
    expect(demo.describe(p, o)).toBe('j rotated 90° about i gives k.');
    const back = compute({ ...p, operator: 'q*vq' });
    [0, 0, -1].forEach((x, i) => expect(back.w[i]).toBeCloseTo(x, 12));
  });
});

describe("the step-through of §4's algebra", () => {
  it("writes the paper's example exactly: Q = √2/2 + √2/2 i, and ½j + ½k − ½j + ½k = k", () => {
    const p: RotateVectorParams = { ...base, axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'qvq*' };
    const steps = stepsFor(p, compute(p));
    expect(steps).toHaveLength(6);
    expect(steps[0]!.tex[1]).toBe('Q = \\tfrac{\\sqrt{2}}{2} + \\tfrac{\\sqrt{2}}{2}\\,i,\\qquad Q^{*} = \\tfrac{\\sqrt{2}}{2} - \\tfrac{\\sqrt{2}}{2}\\,i');
    // Q v = √2/2 j + √2/2 k (the paper's {0 + j√2/2 + √2/2 k}).
    expect(steps[2]!.tex[1]).toMatch(/= \\tfrac\{\\sqrt\{2\}\}\{2\}\\,j \+ \\tfrac\{\\sqrt\{2\}\}\{2\}\\,k$/);
    expect(steps[5]!.tex[0]).toBe('Q\\,v\\,Q^{*} = \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k - \\tfrac{1}{2}\\,j + \\tfrac{1}{2}\\,k = k');
    // It said "(twice the angle θ in Q)": θ is the turn; the angle in Q is the paper's α.
    expect(steps[5]!.note).toBe("So w = k: v turned by 90° about u, counter-clockwise seen from the tip of u (the turn θ = 2α = 90°, twice the paper's angle α in Q).");
    expect(steps[0]!.tex[0]).toBe('Q = \\cos \\alpha + \\hat u \\sin \\alpha,\\qquad \\alpha = 45^\\circ,\\quad \\hat u = i');
    // Step 3 names the parts it introduces before it uses them.
    expect(steps[2]!.text).toContain('its real part a₀ plus its vector part a⃗, Q = a₀ + a⃗');
    expect(steps[3]!.text).toContain('(its real part b₀, its vector part b⃗)');
  });

  it('Q* v Q takes the factors the other way round and ends at −k', () => {
    const p: RotateVectorParams = { ...base, axis: [1, 0, 0], angle: 45, encoding: 'paper', v: [0, 1, 0], operator: 'q*vq' };
    const steps = stepsFor(p, compute(p));
    expect(steps[1]!.tex[0]).toMatch(/^Q\^\{\*\}\\,v\\,Q = /);
    expect(steps[5]!.tex[0]).toMatch(/= -k$/);
    expect(steps[5]!.note).toContain('clockwise');
  });

  it('exact numbers: surds when they are, decimals otherwise, no zero terms', () => {
    expect(texExact(Math.SQRT1_2)).toBe('\\tfrac{\\sqrt{2}}{2}');
    expect(texExact(-Math.sqrt(3) / 2)).toBe('-\\tfrac{\\sqrt{3}}{2}');
    expect(texExact(0.3)).toBe('0.3');
    expect(texExact(-1e-17)).toBe('0');
    expect(wordsExact(0.5)).toBe('1/2');
    expect(texQuatTerms([0, 0, -1, 0])).toBe('-j');
    expect(texQuatTerms([0, 0, 0, 0])).toBe('0');
  });
});

const axisEdge = fc.oneof(
  fc.constantFrom<[number, number, number]>([1, 0, 0], [0, 1, 0], [0, 0, -1], [1, 1, 1], [-1, -1, -1], [1e-6, 0, 0], [1000, -1000, 3]),
  fc.tuple(real(-5, 5), real(-5, 5), real(-5, 5)).filter((a) => Math.hypot(...a) > 1e-3),
);
const angleEdge = fc.oneof(fc.constantFrom(0, 180, -180, 360, -360, 359, 45, -45, 90, 0.01), real(-360, 360));
const vEdge = fc.oneof(fc.constantFrom<[number, number, number]>([0, 1, 0], [1, 1, 1], [0, 0, 0]), fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2)));
const paramsArb = fc.record({
  axis: axisEdge,
  angle: angleEdge,
  encoding: fc.constantFrom('half' as const, 'paper' as const),
  v: vEdge,
  operator: fc.constantFrom('qvq*' as const, 'q*vq' as const),
});

describe('rotate-vector: one name for each angle', () => {
  it('names the slider plainly in each encoding: θ, the turn, or the paper’s α', () => {
    const angle = demo.params.find((s) => s.name === 'angle')!;
    expect(angle.label).toBe("Angle θ (α in the paper's encoding)");
    const encoding = demo.params.find((s) => s.name === 'encoding')!;
    if (encoding.kind !== 'choice') throw new Error('encoding is a choice');
    expect(encoding.options.map((o) => o.label)).toEqual([
      'Q = cos(θ/2) + u sin(θ/2): the slider is the turn θ',
      "Q = cos α + u sin α (the paper's): the slider is α, the turn is θ = 2α",
    ]);
    expect(encoding.help).toContain("the slider is the paper's angle α, Q = cos α + u sin α, and Q v Q* turns by θ = 2α");
    // The paper's example is α = 45° (a 90° turn), not θ = 45°.
    expect(demo.presets![0]!.label).toBe("The paper's example: α = 45°, u = i, v = j");
  });

  it('writes the paper’s angle as α in the readouts (it was φ in one encoding and θ in the other)', () => {
    const half = { ...base, angle: 90 };
    const other = demo.readouts(half, compute(half)).find((r) => r.label === "The paper's encoding")!;
    expect('tex' in other && other.tex).toBe('Q = \\cos\\alpha + \\hat u \\sin\\alpha,\\ \\alpha = \\tfrac{\\theta}{2} = 45^\\circ');
    const paper: RotateVectorParams = { ...base, angle: 45, encoding: 'paper' };
    const lines = demo.readouts(paper, compute(paper));
    const q = lines.find((r) => r.label === 'Quaternion')!;
    expect('tex' in q && q.tex).toBe('Q = \\cos\\alpha + \\hat u\\sin\\alpha = 0.707 + 0.707\\,i + 0\\,j + 0\\,k,\\ \\alpha = 45^\\circ');
    const turn = lines.find((r) => r.label === 'The turn')!;
    expect('tex' in turn && turn.tex).toBe('\\theta = 2\\alpha = 90^\\circ');
    fc.assert(
      fc.property(paramsArb, (p) => {
        const all = [...demo.readouts(p, compute(p)).map((r) => ('tex' in r ? r.tex : r.text)), ...stepsFor(p, compute(p)).flatMap((s) => [s.text, ...s.tex, s.note ?? ''])].join(' ');
        expect(all).not.toMatch(/varphi|φ/);
        // θ in Q only as its half, θ/2; the angle in Q itself is α.
        expect(all).not.toMatch(/\\(cos|sin) ?\\theta/);
      }),
      { numRuns: 200 },
    );
  });

  it('the last step says the turn w makes, its size and its sense, as three.js turns v', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const o = compute(p);
        const note = stepsFor(p, o)[5]!.note!;
        if (p.angle === 0) {
          expect(note).toMatch(/^So w = .+: a turn by 0° leaves v where it is\.$/);
          p.v.forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 12));
          return;
        }
        const m = /v turned by ([\d.]+)° about u, (counter-clockwise|clockwise) seen from the tip of u \((.*)\)\.$/.exec(note)!;
        expect(m, note).not.toBeNull();
        const size = Number(m[1]);
        const signed = m[2] === 'counter-clockwise' ? size : -size;
        const made = (p.operator === 'qvq*' ? 1 : -1) * (p.encoding === 'paper' ? 2 * p.angle : p.angle);
        expect(Math.abs(signed - made)).toBeLessThanOrEqual(0.05 + 1e-9);
        // three.js turns v by the signed angle about u (counter-clockwise seen from the tip of u when positive).
        threeTurn(p.axis, made, p.v).forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 9));
        expect(m[3]).toContain(p.encoding === 'paper' ? "θ = 2α = " : 'θ = ');
        if (p.encoding === 'paper') expect(m[3]).toContain("twice the paper's angle α in Q");
        if (p.operator === 'q*vq') expect(m[3]).toMatch(/^Q\* v Q turns by −θ; /);
      }),
      { numRuns: 300 },
    );
  });

  it('the sentence rotates v as three.js does, by the turn it names', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const o = compute(p);
        const words = demo.describe(p, o);
        const m = /rotated (−?[\d.]+)°( the other way \(Q\* v Q\))? about/.exec(words)!;
        const named = Number(m[1]!.replace('−', '-'));
        expect(Math.abs(named - o.turn)).toBeLessThanOrEqual(0.05 + 1e-9);
        expect(Boolean(m[2])).toBe(p.operator === 'q*vq');
        threeTurn(p.axis, m[2] ? -o.turn : o.turn, p.v).forEach((x, i) => expect(o.w[i]).toBeCloseTo(x, 9));
      }),
      { numRuns: 300 },
    );
  });
});

describe('rotate-vector: §4’s proof, live in the readouts', () => {
  const axisArb = fc.oneof(
    fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2)).filter((a) => Math.hypot(...a) > 0.05),
    fc.constantFrom([1, 0, 0], [0, 0, 1], [1, 1, 1], [-1, -1, -1], [1, -1, 1]),
  );
  const angleArb = fc.oneof(real(-360, 360), fc.constantFrom(0, 90, 180, -180, 270, 359, 360, -360));
  const vArb = fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2));

  it('“Axis kept” is û, and “Across the axis” is the part of w across û (three.js), for both operators and encodings', () => {
    fc.assert(
      fc.property(axisArb, angleArb, vArb, fc.constantFrom('qvq*', 'q*vq'), fc.constantFrom('half', 'paper'), (axis, angle, v, operator, encoding) => {
        const p = { ...base, axis, angle, v, operator, encoding } as RotateVectorParams;
        const o = compute(p);
        const u = new Vector3(...axis).normalize();
        o.axisImage.forEach((x, i) => expect(x).toBeCloseTo(u.getComponent(i), 12));
        const turn = (encoding === 'paper' ? 2 : 1) * angle * (operator === 'qvq*' ? 1 : -1);
        const w = new Vector3(...threeTurn(axis, turn, v));
        const across = w.clone().sub(u.clone().multiplyScalar(w.dot(u)));
        o.wAcross.forEach((x, i) => expect(x).toBeCloseTo(across.getComponent(i), 9));
        // v⊥ is across the axis, and the square of the left factor is the quaternion of the whole turn in the paper's form.
        expect(new Vector3(...o.vAcross).dot(u)).toBeCloseTo(0, 12);
        expect(o.leftSquared[0]).toBeCloseTo(Math.cos((turn * Math.PI) / 180), 12);
      }),
      { numRuns: 300 },
    );
  });

  it('shows the three steps by name', () => {
    const labels = demo.readouts(base, compute(base)).map((r) => r.label);
    expect(labels).toEqual(expect.arrayContaining(['Length kept', 'Axis kept', 'Across the axis']));
    const across = demo.readouts(base, compute(base)).find((r) => r.label === 'Across the axis')!;
    // j about i by 90°: v⊥ = j, Q² = i, Q² j = k.
    expect('tex' in across && across.tex).toBe('v_\\perp = (0,\\ 1,\\ 0),\\ Q^2 = 0 + 1\\,i + 0\\,j + 0\\,k,\\ Q^2\\,v_\\perp = (0,\\ 0,\\ 1) = w_\\perp');
  });
});
