// why-sandwich's compute(): the real part of each product (by hand and against three.js for the
// operator), which products stay pure for every v, what they do to v, the non-unit stretch by N(Q)²
// and the numbers of §3's derivation. Then issue 16: the turn said and drawn (the arc, as view.ts
// draws it with AngleArc) is the reader's θ, the non-unit turn and stretch, the panel's notes, and
// every verdict and sentence checked against its definition with three.js over random and edge
// parameters.
import fc from 'fast-check';
import { Matrix3, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, effectWords, type WhySandwichParams } from '../../../src/demos/why-sandwich/index.ts';
import { steps } from '../../../src/demos/why-sandwich/panel.ts';
import { PRODUCT_IDS } from '../../../src/demos/why-sandwich/products.ts';
import { scale3 } from '../../../src/math/index.ts';
import { defaults, isValid } from '../../../src/params/schema.ts';
import { AngleArc } from '../../../src/stage/primitives/index.ts';

/** The words with their no-break spaces (a sign held to its term) read as spaces. */
const spaced = (s: string): string => s.replace(/\u00a0/g, ' ');

const base = defaults(demo.params) as WhySandwichParams;
const S = Math.SQRT1_2;
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vec = fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2));
const axis = vec.filter((v) => Math.hypot(...v) > 1e-2);
const quat = fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2), real(-2, 2)).filter((q) => Math.hypot(...q) > 0.1);

/** v turned by `deg` about `axis` with three.js (independent of src/math). */
function threeTurn(ax: readonly number[], deg: number, v: readonly number[], inverse = false): number[] {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...ax).normalize(), (deg * Math.PI) / 180);
  if (inverse) q.invert();
  return new Vector3(...v).applyQuaternion(q).toArray();
}

const close = (a: readonly number[], b: readonly number[], digits = 9): void => {
  expect(a.length).toBe(b.length);
  a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, digits));
};

describe('why-sandwich', () => {
  it('has valid defaults and presets', () => {
    for (const spec of demo.params) expect(isValid(spec, base[spec.name] as never)).toBe(true);
    for (const preset of demo.presets ?? []) {
      for (const [k, v] of Object.entries(preset.params)) expect(isValid(demo.params.find((s) => s.name === k)!, v as never), k).toBe(true);
    }
  });

  it('Q v has the real part −q⃗·v: for the defaults, Q = cos 45° + k sin 45°, v = i + k, that is −√2/2', () => {
    const o = compute(base);
    close(o.q, [S, 0, 0, S]);
    expect(o.real).toBeCloseTo(-S, 12);
    // The vector part q0 v + q⃗×v = √2/2 (1, 0, 1) + √2/2 (k × (i + k)) = √2/2 (1, 1, 1).
    close(o.vector!, [S, S, S]);
    expect(o.pure).toBe(false);
    expect(o.alwaysPure).toBe(false);
    expect(spaced(demo.describe(base, o))).toBe('Q v with v = (1, 0, 1) gives −0.707 + 0.707i + 0.707j + 0.707k: its real part −0.707 is not zero, so it is not a vector.');
  });

  it('v Q has the same real part as Q v, and a perpendicular v makes Q v pure for that v only', () => {
    const vq = compute({ ...base, product: 'vq' });
    expect(vq.real).toBeCloseTo(-S, 12);
    const perp = compute({ ...base, v: [1, 1, 0] });
    expect(perp.pure).toBe(true);
    expect(perp.alwaysPure).toBe(false);
    expect(demo.describe({ ...base, v: [1, 1, 0] }, perp)).toContain('only for this v');
  });

  it('Q v Q* and Q* v Q are pure and equal three.js’s turn by ±θ, for any unit Q and v', () => {
    fc.assert(
      fc.property(axis, real(-360, 360), vec, (ax, angle, v) => {
        const p = { ...base, axis: ax, angle, v } as WhySandwichParams;
        const fwd = compute({ ...p, product: 'qvq*' });
        const back = compute({ ...p, product: 'q*vq' });
        expect(fwd.pure && fwd.alwaysPure && back.pure && back.alwaysPure).toBe(true);
        close(fwd.vector!, threeTurn(ax, angle, v));
        close(back.vector!, threeTurn(ax, angle, v, true));
      }),
      { numRuns: 200 },
    );
  });

  it('only the operators stay pure for every v, whatever Q is (a free R of general position)', () => {
    const p: WhySandwichParams = { ...base, input: 'components', q: [0.9, 0.3, -0.5, 0.7], r: 'free', rq: [0.2, 1.1, 0.4, -0.6] };
    const always = PRODUCT_IDS.filter((id) => compute({ ...p, product: id }).alwaysPure);
    expect(always.sort()).toEqual(['q*vq', 'qvq*', 'qvqinv'].sort());
  });

  it('with R = Q* all six orderings are pure, but the first four only stretch v by N(Q)²', () => {
    fc.assert(
      fc.property(quat, (q) => {
        const p: WhySandwichParams = { ...base, input: 'components', q, r: 'conjugate' };
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        for (const id of ['vqr', 'vrq', 'qrv', 'rqv'] as const) {
          const o = compute({ ...p, product: id });
          expect(o.alwaysPure).toBe(true);
          expect(['scale', 'identity']).toContain(o.effect);
          expect(o.effectScale).toBeCloseTo(n2, 9);
        }
        for (const id of ['rvq', 'qvr'] as const) expect(compute({ ...p, product: id }).alwaysPure).toBe(true);
      }),
      { numRuns: 100 },
    );
  });

  it('a non-unit Q = 1 + i stretches j to 2k under Q v Q*, and Q v Q⁻¹ gives k', () => {
    const p: WhySandwichParams = { ...base, input: 'components', q: [1, 1, 0, 0], v: [0, 1, 0] };
    const s = compute({ ...p, product: 'qvq*' });
    close(s.vector!, [0, 0, 2], 12);
    // The panel's last step uses src/math's sandwich: the same 2k, real part 0.
    close(s.sandwich, [0, 0, 0, 2], 12);
    expect(s.n2).toBe(2);
    expect(s.effect).toBe('rotation-scale');
    expect(s.effectAngle).toBeCloseTo(90, 9);
    close(s.effectAxis, [1, 0, 0]);
    expect(effectWords(s)).toBe('turns every v by 90° about i and multiplies it by 2');
    const inv = compute({ ...p, product: 'qvqinv' });
    close(inv.vector!, [0, 0, 1], 12);
    expect(inv.effect).toBe('rotation');
    // |Q v Q*| = N(Q)² |v| for random Q and v.
    fc.assert(
      fc.property(quat, vec, (q, v) => {
        const o = compute({ ...base, input: 'components', q, v, product: 'qvq*' });
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(Math.hypot(...o.vector!)).toBeCloseTo(n2 * Math.hypot(...v), 9);
      }),
      { numRuns: 100 },
    );
  });

  it('Q = 0 has no inverse: Q v Q⁻¹ is undefined, and the words say so', () => {
    const p: WhySandwichParams = { ...base, input: 'components', q: [0, 0, 0, 0], product: 'qvqinv' };
    const o = compute(p);
    expect(o.result).toBeNull();
    expect(demo.describe(p, o)).toBe('Q = 0 has no inverse, so Q v Q⁻¹ is not defined.');
    expect(compute({ ...p, product: 'qvq*' }).effect).toBe('collapse');
  });

  it("§3's real part of Q v R, −r0(q⃗·v) − q0(v·r⃗) − (q⃗×v)·r⃗, is the real part of the product; with R = Q* its terms cancel", () => {
    fc.assert(
      fc.property(quat, quat, vec, (q, r, v) => {
        const p: WhySandwichParams = { ...base, input: 'components', q, rq: r, r: 'free', v, product: 'qvr' };
        const o = compute(p);
        expect(o.realOfQvR).toBeCloseTo(o.real!, 9);
        // By hand: the triple product (q⃗×v)·r⃗ as a determinant.
        const [q0, a, b, c] = q;
        const [r0, d, e, f] = r;
        const dotQV = a * v[0] + b * v[1] + c * v[2];
        const dotVR = v[0] * d + v[1] * e + v[2] * f;
        const triple = d * (b * v[2] - c * v[1]) + e * (c * v[0] - a * v[2]) + f * (a * v[1] - b * v[0]);
        expect(o.realOfQvR).toBeCloseTo(-r0 * dotQV - q0 * dotVR - triple, 9);
        expect(o.conjTerms[0]! + o.conjTerms[1]! + o.conjTerms[2]!).toBeCloseTo(0, 9);
      }),
      { numRuns: 100 },
    );
  });
});

// ---- Issue 16: every sentence true for every parameter. ----

type Q4 = readonly [number, number, number, number];

/** Q scaled to length 1 in the test (by its largest component first, so that 1e-200 does not underflow). */
function unit4(q: readonly number[]): Q4 {
  const m = Math.max(...q.map(Math.abs));
  const s = q.map((x) => x / m);
  const n = Math.hypot(...s);
  return s.map((x) => x / n) as unknown as Q4;
}

function unit3(v: readonly number[]): number[] {
  const m = Math.max(...v.map(Math.abs));
  if (m === 0) return [0, 0, 0];
  const s = v.map((x) => x / m);
  const n = Math.hypot(...s);
  return s.map((x) => x / n);
}

/** three.js's quaternion of [q0, q1, q2, q3] (three.js writes x, y, z, w). */
const T = (q: Q4): Quaternion => new Quaternion(q[1], q[2], q[3], q[0]);
const back = (t: Quaternion): Q4 => [t.w, t.x, t.y, t.z];

const FACTORS: Record<string, readonly string[]> = {
  qv: ['Q', 'v'],
  vq: ['v', 'Q'],
  qvq: ['Q', 'v', 'Q'],
  'qvq*': ['Q', 'v', 'Q*'],
  'q*vq': ['Q*', 'v', 'Q'],
  qvqinv: ['Q', 'v', 'Q⁻¹'],
  vqr: ['v', 'Q', 'R'],
  vrq: ['v', 'R', 'Q'],
  qrv: ['Q', 'R', 'v'],
  rqv: ['R', 'Q', 'v'],
  rvq: ['R', 'v', 'Q'],
  qvr: ['Q', 'v', 'R'],
};

/** The Q the demo uses, worked out in the test: three.js's setFromAxisAngle, or the four components. */
function testQ(p: WhySandwichParams): Q4 {
  if (p.input === 'components') return p.q;
  return back(new Quaternion().setFromAxisAngle(new Vector3(...p.axis).normalize(), (p.angle * Math.PI) / 180));
}

const isZero4 = (q: readonly number[]) => q.every((x) => x === 0);

/**
 * The product with three.js's Hamilton product, on the factors scaled to length 1 (Q⁻¹ of a unit Q is Q*), and the
 * size |Q|^a |R|^b (as its log10 and its value) that scales it back; null for a zero factor.
 */
function oracle(p: WhySandwichParams, v: readonly number[]): { hat: Q4; log10: number; size: number } | null {
  const q = testQ(p);
  const r = p.r === 'conjugate' ? ([q[0], -q[1], -q[2], -q[3]] as Q4) : p.rq;
  const f = FACTORS[p.product]!;
  if (isZero4(q) || (f.includes('R') && isZero4(r))) return null;
  const qh = unit4(q);
  const rh = f.includes('R') ? unit4(r) : r;
  const conj = (x: Q4): Q4 => [x[0], -x[1], -x[2], -x[3]];
  const vq: Q4 = [0, v[0]!, v[1]!, v[2]!];
  let acc = new Quaternion();
  for (const x of f) acc = acc.multiply(T(x === 'v' ? vq : x === 'Q' ? qh : x === 'R' ? rh : conj(qh)));
  const a = f.filter((x) => x === 'Q' || x === 'Q*').length - f.filter((x) => x === 'Q⁻¹').length;
  const b = f.filter((x) => x === 'R').length;
  const log10 = a * log10Length(q) + (b > 0 ? b * log10Length(r) : 0);
  return { hat: back(acc), log10, size: 10 ** log10 };
}

/** log10 |x| of a tuple, by its largest component first (a subnormal length would be inexact). */
function log10Length(x: readonly number[]): number {
  const m = Math.max(...x.map(Math.abs));
  return Math.log10(m) + Math.log10(Math.hypot(...x.map((c) => c / m)));
}

/** A number as the words write it: "−0.707", "2", "7.07 × 10⁻¹³". */
function parseNumber(s: string): { value: number; log10: number; sign: number; power: boolean } {
  const t = s.replace(/−/g, '-');
  const m = /^(-?[\d.]+) × 10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/u.exec(t);
  if (m) {
    const e = Number([...m[2]!].map((c) => (c === '⁻' ? '-' : String('⁰¹²³⁴⁵⁶⁷⁸⁹'.indexOf(c)))).join(''));
    const mant = Number(m[1]);
    return { value: mant * 10 ** e, log10: Math.log10(Math.abs(mant)) + e, sign: Math.sign(mant), power: true };
  }
  const value = Number(t);
  expect(Number.isFinite(value), `a number: ${s}`).toBe(true);
  return { value, log10: Math.log10(Math.abs(value)), sign: Math.sign(value), power: false };
}

/** "k", "−i", "(0.577, 0.577, 0.577)" as a vector. */
function parseAxis(s: string): number[] {
  const t = s.replace(/−/g, '-');
  const letter = /^(-?)([ijk])$/.exec(t);
  if (letter) return [0, 1, 2].map((i) => (i === 'ijk'.indexOf(letter[2]!) ? (letter[1] ? -1 : 1) : 0));
  return t.slice(1, -1).split(', ').map(Number);
}

const turnBy = (u: readonly number[], angleDeg: number, axis: readonly number[]): number[] =>
  new Vector3(...u).applyQuaternion(new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (angleDeg * Math.PI) / 180)).toArray();

const dist = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((x, i) => x - b[i]!));

/** Test vectors for "every v": the basis and one in general position. */
const PROBES: readonly number[][] = [[1, 0, 0], [0, 1, 0], [0, 0, 1], unit3([0.3, -1.2, 0.7])];

/** The rounding the words allow: 3 decimals in an axis (an angle error of about 1e-3) and 1 decimal in degrees. */
const WORD_TOL = 5e-3;

/**
 * Checks the sentence about an always-pure product against its definition, computed with three.js: the product of
 * each probe (unit factors) is sign · (the probe turned by the said angle about the said axis), "the same as" names
 * the same turn, "multiplies it by s" and "stretches/shrinks by the factor s" give |Q|^a |R|^b with its sign.
 */
function checkEffectWords(p: WhySandwichParams, words: string): void {
  const probes = PROBES.map((u) => oracle(p, u));
  if (probes[0] === null) {
    expect(words).toBe('sends every v to 0');
    return;
  }
  const hats = probes.map((o) => o!.hat);
  for (const h of hats) expect(Math.abs(h[0]), 'pure for every probe').toBeLessThan(1e-9);
  const image = (i: number) => [hats[i]![1], hats[i]![2], hats[i]![3]];
  const { log10, size } = probes[0]!;
  const checkScale = (said: string, sign: number) => {
    const n = parseNumber(said);
    expect(n.sign, `the sign of ${said}`).toBe(sign);
    if (n.power) expect(Math.abs(n.log10 - log10), `${said} against 10^${log10}`).toBeLessThan(3e-3);
    else expect(Math.abs(Math.abs(n.value) - size), `${said} against ${size}`).toBeLessThanOrEqual(6e-4 * Math.max(1, size));
  };
  const sign = Math.sign(new Matrix3().set(...([0, 1, 2].flatMap((row) => [0, 1, 2].map((c) => image(c)[row]!)) as Parameters<Matrix3['set']>)).determinant());
  let m: RegExpExecArray | null;
  if (words === 'leaves every v as it is') {
    expect(sign).toBe(1);
    expect(Math.abs(size - 1)).toBeLessThan(1e-6);
    PROBES.forEach((u, i) => expect(dist(image(i), u)).toBeLessThan(1e-6));
  } else if ((m = /^only (stretches|shrinks) every v by the factor (\S+(?: × 10\S+)?), with no turn$/.exec(words))) {
    expect(sign).toBe(1);
    checkScale(m[2]!, 1);
    expect(m[1] === 'stretches').toBe(size > 1);
    PROBES.forEach((u, i) => expect(dist(image(i), u)).toBeLessThan(1e-6));
  } else if ((m = /^only multiplies every v by (\S+(?: × 10\S+)?), with no turn$/.exec(words))) {
    expect(sign).toBe(-1);
    checkScale(m[1]!, -1);
    PROBES.forEach((u, i) => expect(dist(image(i), u.map((x) => -x))).toBeLessThan(1e-6));
  } else if ((m = /^turns every v by (\S+)° about (\S+|\(.+?\))( \(the same as (\S+)° about (\S+|\(.+?\))\)| \(a full turn, the same as no turn\))?( and multiplies it by (\S+(?: × 10\S+)?))?$/.exec(words))) {
    const angle = parseNumber(m[1]!).value;
    const axis = parseAxis(m[2]!);
    PROBES.forEach((u, i) => expect(dist(image(i), turnBy(u, angle, axis).map((x) => sign * x)), `probe ${i} turned by ${angle}° about ${axis.join(',')}`).toBeLessThan(WORD_TOL));
    if (m[4]) {
      const same = parseNumber(m[4]).value;
      expect(same).toBeGreaterThanOrEqual(0);
      expect(same).toBeLessThanOrEqual(180);
      PROBES.forEach((u) => expect(dist(turnBy(u, same, parseAxis(m![5]!)), turnBy(u, angle, axis))).toBeLessThan(WORD_TOL));
    } else if (m[3]) {
      PROBES.forEach((u) => expect(dist(turnBy(u, angle, axis), u)).toBeLessThan(WORD_TOL));
    } else {
      // No "same as": the angle said is already the one of at most 180°, about the axis said.
      expect(angle).toBeGreaterThan(0);
      expect(angle).toBeLessThanOrEqual(180);
    }
    if (m[7]) checkScale(m[7], sign);
    else {
      expect(sign).toBe(1);
      expect(Math.abs(size - 1)).toBeLessThan(1e-6);
    }
  } else {
    throw new Error(`unexpected words: ${words}`);
  }
}

// Parameters, with the edge cases the brief names.
const edgeAxis = fc.constantFrom<[number, number, number]>([1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1], [1, 1, 1], [-1, -1, -1], [1, -1, 0], [1e-8, 0, 1e-8], [1000, -1000, 1]);
const edgeAngle = fc.constantFrom(0, 90, -90, 180, -180, 270, -270, 360, -360, 359, -359, 1, 1e-7, 179.9999);
const edgeVec = fc.constantFrom<[number, number, number]>([1, 0, 1], [0, 1, 0], [0, 0, 1], [0, 0, 0], [1, 1, 0], [1e-200, 0, 1e-200], [2, -2, 2], [0, 0, -0.05]);
const edgeQuat = fc.constantFrom<[number, number, number, number]>(
  [0, 1, 0, 0], [0, 0, 0, 1], [0, 1, 1, 1], [1, 0, 0, 0], [-1, 0, 0, 0], [2, 0, 0, 0], [0, 0, 0, 0], [1, 1, 0, 0], [-1, 1, 0, 0],
  [1e-200, 1e-200, 0, 0], [1e-8, 0, 1e-8, 0], [3, 3, 3, 3], [-3, 3, -3, 3], [0.5, 0.5, 0, 0], [1, 1e-13, 0, 0], [1e-320, 1e-320, 0, 0],
);
const anyAxis = fc.oneof(edgeAxis, axis);
const anyAngle = fc.oneof(edgeAngle, real(-360, 360));
const anyVec = fc.oneof(edgeVec, vec);
const anyQuat = fc.oneof(edgeQuat, fc.tuple(real(-3, 3), real(-3, 3), real(-3, 3), real(-3, 3)));
const anyParams: fc.Arbitrary<WhySandwichParams> = fc
  .record({
    product: fc.constantFrom(...PRODUCT_IDS),
    input: fc.constantFrom('axis-angle' as const, 'components' as const),
    axis: anyAxis,
    angle: anyAngle,
    q: anyQuat,
    v: anyVec,
    r: fc.constantFrom('conjugate' as const, 'free' as const),
    rq: anyQuat,
    // A free R that is a number times Q*, sometimes: the case where Q v R stays a vector for every v.
    rIsMultiple: fc.option(fc.constantFrom(-2, -1, 0.5, 1, 3)),
  })
  .map(({ rIsMultiple, ...p }) => {
    const params = { ...base, ...p } as WhySandwichParams;
    if (rIsMultiple !== null && p.r === 'free') {
      const q = testQ(params);
      params.rq = [q[0] * rIsMultiple, -q[1] * rIsMultiple, -q[2] * rIsMultiple, -q[3] * rIsMultiple];
    }
    return params;
  });

describe('why-sandwich: the turn said and drawn is the one the reader set', () => {
  const at = (angle: number, product: WhySandwichParams['product'] = 'qvq*'): WhySandwichParams => ({ ...base, product, axis: [0, 0, 1], angle, v: [1, 0, 1] });
  /** The arc the view draws from these outputs (AngleArc, as view.ts calls it): its middle and its last point. */
  function arcOf(p: WhySandwichParams, o: ReturnType<typeof compute>): { middle: number[]; end: number[] } {
    const arc = new AngleArc((x) => x, '#000000', 128).set(o.effectAxis, p.v, (o.effectAngle * Math.PI) / 180);
    const pos = arc.geometry.getAttribute('position');
    return { middle: [pos.getX(64), pos.getY(64), pos.getZ(64)], end: [pos.getX(128), pos.getY(128), pos.getZ(128)] };
  }

  it('θ = 270° about k: Q v Q* turns by 270° counter-clockwise (the same as 90° about −k), and so does its arc', () => {
    const p = at(270);
    const o = compute(p);
    expect(o.effectAngle).toBe(270);
    close(o.effectAxis, [0, 0, 1], 12);
    expect(effectWords(o)).toBe('turns every v by 270° about k (the same as 90° about −k)');
    expect(demo.describe(p, o)).toBe('Q v Q* with v = (1, 0, 1) gives the vector (0, −1, 1) (real part 0); for every v, Q v Q* turns every v by 270° about k (the same as 90° about −k).');
    const arc = arcOf(p, o);
    // Half-way along a 270° counter-clockwise turn: v turned by 135° (on the 90° clockwise arc it would be −45°).
    close(arc.middle, threeTurn([0, 0, 1], 135, p.v), 6);
    close(arc.end, threeTurn([0, 0, 1], 270, p.v), 6);
    close(arc.end, o.vector!, 6);
  });

  it('θ = 90° and θ = −90°: the arcs turn opposite ways to the same-looking words for −90°', () => {
    const ninety = compute(at(90));
    expect(effectWords(ninety)).toBe('turns every v by 90° about k');
    close(arcOf(at(90), ninety).middle, threeTurn([0, 0, 1], 45, [1, 0, 1]), 6);
    const minus = compute(at(-90));
    expect(minus.effectAngle).toBe(-90);
    expect(effectWords(minus)).toBe('turns every v by −90° about k (the same as 90° about −k)');
    close(arcOf(at(-90), minus).middle, threeTurn([0, 0, 1], -45, [1, 0, 1]), 6);
  });

  it('Q* v Q turns by −θ, Q v Q⁻¹ by θ; a full turn is said as one and drawn as a whole circle', () => {
    const conj = compute(at(90, 'q*vq'));
    expect(conj.effectAngle).toBe(-90);
    expect(effectWords(conj)).toBe('turns every v by −90° about k (the same as 90° about −k)');
    const inv = compute(at(270, 'qvqinv'));
    expect(effectWords(inv)).toBe('turns every v by 270° about k (the same as 90° about −k)');
    const full = compute(at(360));
    expect(full.effect).toBe('rotation');
    expect(effectWords(full)).toBe('turns every v by 360° about k (a full turn, the same as no turn)');
    const arc = arcOf(at(360), full);
    close(arc.middle, [-1, 0, 1], 6);
    close(arc.end, [1, 0, 1], 6);
    // −180° is said as such, with the same turn by 180°.
    expect(effectWords(compute(at(-180)))).toBe('turns every v by −180° about k (the same as 180° about k)');
    // v Q Q* does not turn, even at θ = 360° (Q Q* = 1): no full turn is said for it.
    expect(effectWords(compute({ ...at(360), product: 'vqr' }))).toBe('leaves every v as it is');
  });

  it('Q by four components: the turn is Q’s own, 2·atan2(|q⃗|, q0) about q⃗/|q⃗|, which may exceed 180°', () => {
    const p: WhySandwichParams = { ...base, input: 'components', q: [-1, 1, 0, 0], v: [0, 1, 0], product: 'qvq*' };
    const o = compute(p);
    expect(o.effectAngle).toBeCloseTo(270, 9);
    close(o.effectAxis, [1, 0, 0], 12);
    expect(effectWords(o)).toBe('turns every v by 270° about i (the same as 90° about −i) and multiplies it by 2');
    const arc = arcOf(p, o);
    close(arc.middle, threeTurn([1, 0, 0], 135, [0, 1, 0]), 6);
    close(arc.end, threeTurn([1, 0, 0], 270, [0, 1, 0]), 6);
  });

  it('for any axis, θ and v, the three operators say and draw ±θ about the reader’s axis, ending at w', () => {
    fc.assert(
      fc.property(anyAxis, anyAngle, anyVec, fc.constantFrom('qvq*' as const, 'q*vq' as const, 'qvqinv' as const), (ax, angle, v, product) => {
        const p: WhySandwichParams = { ...base, product, axis: ax, angle, v };
        const o = compute(p);
        const sense = product === 'q*vq' ? -1 : 1;
        if (Math.abs(angle) > 1e-6) {
          expect(o.effect).toBe('rotation');
          expect(o.effectAngle).toBe(sense * angle);
          close(o.effectAxis, new Vector3(...ax).normalize().toArray(), 9);
        } else expect(o.effect).toBe('identity');
        close(o.effectTurned, threeTurn(ax, sense * angle, v), 9);
        close(o.vector!, o.effectTurned, 9);
        if (o.effect === 'rotation' && Math.hypot(...new Vector3(...v).projectOnPlane(new Vector3(...ax).normalize()).toArray()) > 1e-6) {
          close(arcOf(p, o).end, o.vector!, 5);
          close(arcOf(p, o).middle, threeTurn(ax, (sense * angle) / 2, v), 5);
        }
      }),
      { numRuns: 300 },
    );
  });
});

describe('why-sandwich: a non-unit Q shows the turn and the stretch', () => {
  it('Q = 1 + i: the arc ends at v turned (j → k), and w = N(Q)² times it (2k)', () => {
    const p: WhySandwichParams = { ...base, input: 'components', q: [1, 1, 0, 0], v: [0, 1, 0], product: 'qvq*' };
    const o = compute(p);
    expect(o.effect).toBe('rotation-scale');
    close(o.effectTurned, [0, 0, 1], 12);
    expect(o.effectScale).toBeCloseTo(2, 12);
    close(scale3(o.effectTurned, o.effectScale), o.vector!, 12);
    const arc = new AngleArc((x) => x, '#000000', 128).set(o.effectAxis, p.v, (o.effectAngle * Math.PI) / 180);
    const pos = arc.geometry.getAttribute('position');
    close([pos.getX(128), pos.getY(128), pos.getZ(128)], o.effectTurned, 6);
  });

  it('for any Q: v turned has the length of v and is three.js’s turn by Q/|Q|, and w is that times N(Q)²', () => {
    fc.assert(
      fc.property(anyQuat.filter((q) => !isZero4(q)), anyVec, (q, v) => {
        const o = compute({ ...base, input: 'components', q, v, product: 'qvq*' });
        const u = unit4(q);
        const t = new Vector3(...v).applyQuaternion(T(u)).toArray();
        close(o.effectTurned, t, 9);
        const n2 = q.reduce((s, x) => s + x * x, 0);
        if (n2 > 1e-150) v.forEach((_, i) => expect(o.vector![i]).toBeCloseTo(n2 * t[i]!, 9));
        if (['rotation', 'rotation-scale'].includes(o.effect)) {
          // The turn said is Q's own, 2·atan2(|q⃗|, q0), in (0°, 360°).
          expect(o.effectAngle).toBeCloseTo((2 * Math.atan2(Math.hypot(u[1], u[2], u[3]), u[0]) * 180) / Math.PI, 9);
        }
      }),
      { numRuns: 200 },
    );
  });
});

describe('why-sandwich: Q v Q is a vector for every v exactly when q0 = 0 or q⃗ = 0, and the panel says which', () => {
  const note = (p: WhySandwichParams) => steps(p, compute(p))[3]!.note!;

  it('a half-turn (q0 = 0): Q v Q = −Q v Q*, a vector for every v; the panel says so', () => {
    const p: WhySandwichParams = { ...base, angle: 180, product: 'qvq' };
    // The old note said "Q v Q is not a vector either", which is false here.
    expect(note(p)).toBe('With R = Q the real part is −2q₀(q⃗·v), and here q₀ = 0 (Q is pure, and Q v Q* turns by 180°): then Q* = −Q, and Q v Q = −Q v Q* is a vector for every v.');
    const o = compute(p);
    expect(o.alwaysPure).toBe(true);
    expect(o.qvqAlwaysPure).toBe(true);
    const star = compute({ ...p, product: 'qvq*' });
    close(o.vector!, star.vector!.map((x) => -x), 12);
  });

  it('q⃗ = 0 (θ = 0 or 360°, or Q real): Q v Q = q0² v; in general Q v Q is not a vector', () => {
    expect(note({ ...base, angle: 360 })).toContain('here q⃗ = 0 (Q is a real number): then Q v Q = q₀² v is a vector for every v.');
    expect(note({ ...base, input: 'components', q: [2, 0, 0, 0] })).toContain('q₀² v is a vector for every v');
    expect(note(base)).toBe('With R = Q the real part is −2q₀(q⃗·v) = −1: Q v Q is not a vector. It is one for every v only when q₀ = 0 or q⃗ = 0.');
    expect(note({ ...base, v: [1, 1, 0] })).toBe('With R = Q the real part is −2q₀(q⃗·v): 0 here only because q⃗·v = 0. For most v, Q v Q is not a vector: try it.');
  });

  it('the note follows the verdict, and the verdict its definition (three.js), for any Q and v', () => {
    fc.assert(
      fc.property(anyParams, (p0) => {
        const p = { ...p0, product: 'qvq' as const };
        const o = compute(p);
        const n = note(p);
        const q = testQ(p);
        // −2 q0 (q⃗·v) vanishes for every v exactly when q0 |q⃗| = 0 (relative to |Q|²).
        const u = isZero4(q) ? null : unit4(q);
        const always = u === null || Math.abs(u[0]) * Math.hypot(u[1], u[2], u[3]) < 1e-13;
        const never = u !== null && Math.abs(u[0]) * Math.hypot(u[1], u[2], u[3]) > 1e-9;
        if (always) expect(o.qvqAlwaysPure).toBe(true);
        if (never) expect(o.qvqAlwaysPure).toBe(false);
        expect(n.includes('is a vector for every v')).toBe(o.qvqAlwaysPure);
        if (o.qvqAlwaysPure && u !== null) {
          if (n.includes('q₀ = 0')) expect(Math.abs(u[0])).toBeLessThan(1e-9);
          else expect(Math.hypot(u[1], u[2], u[3])).toBeLessThan(1e-9);
        }
        if (!o.qvqAlwaysPure) expect(n.includes('is not a vector')).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});

describe('why-sandwich: the summary and every verdict, against their definitions', () => {
  it('the summary names Q v Q⁻¹ with Q v Q* and Q* v Q, for a general Q', () => {
    expect(demo.summary).toContain('For a general Q, only Q v Q* and Q* v Q (and Q v Q⁻¹, which is Q v Q* divided by N(Q)²) both stay vectors for every v and turn them.');
    // … and it is so: for a Q with q0 ≠ 0 and q⃗ ≠ 0 and R = Q*, the products that stay vectors for every v and
    // turn them are exactly those three (Q v R and R v Q are Q v Q* and Q* v Q here).
    const p: WhySandwichParams = { ...base, input: 'components', q: [0.9, 0.3, -0.5, 0.7] };
    const turning = PRODUCT_IDS.filter((id) => {
      const o = compute({ ...p, product: id });
      return o.alwaysPure && ['rotation', 'rotation-scale'].includes(o.effect);
    });
    expect(turning.sort()).toEqual(['q*vq', 'qvq*', 'qvqinv', 'qvr', 'rvq'].sort());
  });

  it('"pure", "for every v", the real part shown and what the product does, for random and edge parameters', () => {
    fc.assert(
      fc.property(anyParams, (p) => {
        const o = compute(p);
        const words = demo.describe(p, o);
        const f = FACTORS[p.product]!;
        const q = testQ(p);
        if (f.includes('Q⁻¹') && isZero4(q)) {
          expect(o.result).toBeNull();
          expect(words).toBe('Q = 0 has no inverse, so Q v Q⁻¹ is not defined.');
          return;
        }
        expect(o.result).not.toBeNull();
        // "pure": the real part of the product of the unit factors, with three.js, is 0 (clearly one side of the
        // tolerance or the other; in between either verdict is allowed).
        const vUnit = unit3(p.v);
        const here = oracle(p, vUnit);
        const realHere = here === null || isZero4(p.v) ? 0 : here.hat[0];
        if (Math.abs(realHere) > 1e-9) expect(o.pure).toBe(false);
        if (Math.abs(realHere) < 1e-14) expect(o.pure).toBe(true);
        // "for every v": the real part is linear in v, so probes in general position decide it.
        const reals = PROBES.map((u) => oracle(p, u)?.hat[0] ?? 0);
        if (reals.some((x) => Math.abs(x) > 1e-9)) expect(o.alwaysPure).toBe(false);
        if (reals.every((x) => Math.abs(x) < 1e-14)) expect(o.alwaysPure).toBe(true);
        // The sentence follows the verdicts.
        expect(words.includes('is not a vector')).toBe(!o.pure);
        expect(words.includes('but only for this v')).toBe(o.pure && !o.alwaysPure);
        expect(words.includes('; for every v,')).toBe(o.pure && o.alwaysPure);
        if (!o.pure) {
          // The real part said is the product's, to its shown digits (or in powers of ten), and never "0".
          const said = /its real part (\S+(?: × 10\S+)?) is not zero/.exec(words)![1]!;
          expect(said).not.toBe('0');
          const n = parseNumber(said);
          expect(n.sign).toBe(Math.sign(realHere));
          const log10 = Math.log10(Math.abs(realHere)) + here!.log10 + log10Length(p.v);
          if (n.power) expect(Math.abs(n.log10 - log10)).toBeLessThan(3e-3);
          else expect(Math.abs(n.value - Math.sign(realHere) * 10 ** log10)).toBeLessThanOrEqual(6e-4);
          const line = demo.readouts(p, o).find((r) => r.label === 'Real part')!;
          expect('tex' in line && !line.tex.startsWith('0 \\ne')).toBe(true);
        }
        if (o.alwaysPure) checkEffectWords(p, effectWords(o));
        // N(Q)² in the readout reads 0 only for Q = 0, and 1 only for a unit Q (within the stretch tolerance, 1e-9).
        const first = demo.readouts(p, o)[0]!;
        const n2Shown = 'tex' in first ? first.tex.slice(first.tex.indexOf('N(Q)^2 = ') + 9) : '';
        if (!isZero4(q)) expect(n2Shown).not.toBe('0');
        if (isZero4(q) || Math.abs(10 ** (2 * log10Length(q)) - 1) > 1e-9) expect(n2Shown).not.toBe('1');
        // The turn said for the operators is the reader's (or Q's own) with the product's sense.
        const sense = ({ 'qvq*': 1, 'q*vq': -1, qvqinv: 1 } as Record<string, number>)[p.product];
        if (sense && p.input === 'axis-angle' && Math.abs(p.angle) > 1e-6) expect(o.effectAngle).toBe(sense * p.angle);
      }),
      { numRuns: 800 },
    );
  }, 30_000);

  it('the panel’s notes follow the verdicts: Q v (step 2), Q v R (step 5) and Q v Q* (step 7)', () => {
    fc.assert(
      fc.property(anyParams, (p) => {
        const o = compute(p);
        const s = steps(p, o);
        const q = testQ(p);
        const u = isZero4(q) ? null : unit4(q);
        // Step 2: Q v is a vector for every v exactly when q⃗ = 0 (or Q = 0).
        const qvAlways = u === null || Math.hypot(u[1], u[2], u[3]) < 1e-13;
        if (qvAlways) expect(s[1]!.note).toMatch(/for every v/);
        if (u !== null && Math.hypot(u[1], u[2], u[3]) > 1e-9) expect(s[1]!.note).not.toMatch(/for every v/);
        if (!o.qvPure) expect(s[1]!.note).toMatch(/^The real part −q⃗·v = (?!0 )\S+/);
        // Step 5: "not a vector" exactly when Q v R is not pure here.
        expect(s[4]!.note!.startsWith('Not 0')).toBe(!o.qvrPure);
        if (o.qvrAlwaysPure && p.r === 'free' && u !== null && !isZero4(p.rq)) {
          // "this R is a number times Q*": R Q is a real number.
          const rq = new Quaternion().multiplyQuaternions(T(unit4(p.rq)), T(u));
          expect(Math.hypot(rq.x, rq.y, rq.z)).toBeLessThan(1e-9);
          expect(s[4]!.note).toContain('a number times Q*');
        }
        // Step 7: unit, stretched or shrunk, as N(Q)² says.
        const n2 = u === null ? 0 : (Math.max(...q.map(Math.abs)) * Math.hypot(...q.map((x) => x / Math.max(...q.map(Math.abs))))) ** 2;
        const note7 = s[6]!.note!;
        if (u === null) expect(note7).toMatch(/^Q = 0/);
        else if (Math.abs(n2 - 1) < 1e-12) expect(note7).toMatch(/^Q is a unit quaternion/);
        else if (n2 > 1 + 1e-8) expect(note7).toMatch(/stretched by the factor N\(Q\)² = /);
        else if (n2 < 1 - 1e-8) expect(note7).toMatch(/shrunk by the factor N\(Q\)² = /);
      }),
      { numRuns: 500 },
    );
  });
});
