// The claims table: every number and every verdict the article states that the math module can
// compute, each as the sentence (quoted as the source has it, see text.ts), the parameters, the
// computation with src/math and the tolerance. A sentence edited without its claim, or a claim whose
// computation no longer gives the sentence's numbers, fails here; and a number added to the article's
// prose that no claim quotes fails the coverage test at the end, so a new sentence cannot drift from
// the mathematics either. Identities claimed for every input are property-tested over random inputs and
// the edge cases (half-turns, axes along ±(1, 1, 1), whole turns).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  axisAngleMatrix,
  conjugate,
  cross,
  degToRad,
  determinant3,
  dot3,
  fromAxisAngle,
  fromEuler,
  gimbalLock,
  identity3,
  inverse,
  length3,
  maxAbsDiff,
  multiply,
  multiplyMat3,
  multiplyMat3Vec3,
  negate,
  norm,
  normalize,
  normSquared,
  pure,
  radToDeg,
  rotateVector,
  sameRotation,
  sandwich,
  slerp,
  nlerp,
  toMatrix3,
  transpose3,
  tripletModulusSquared,
  tripletMultiply,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math/index.ts';
import errata, { printedEq1, type ErrataParams } from '../../../src/demos/errata/index.ts';
import gimbal from '../../../src/demos/gimbal-lock/index.ts';
import { projectedDistance } from '../../../src/demos/hypersphere/index.ts';
import rotateVectorDemo, { type RotateVectorParams } from '../../../src/demos/rotate-vector/index.ts';
import { TURN_STEP, turnJump } from '../../../src/demos/gimbal-lock/angles.ts';
import { defaults } from '../../../src/params/schema.ts';
import { articleText, uncountedRanges } from './text.ts';

const TEXT = articleText();

interface Claim {
  /** The sentence or phrase, exactly as the folded source has it (see text.ts). */
  readonly says: string;
  /** Recomputes what it says with src/math; throws (an expect) where the sentence is false. */
  readonly check: () => void;
}

// ---- small tools of the checks
const R = (d: number): number => degToRad(d);
const EPS = 1e-12;
const SQRT2_2 = Math.SQRT2 / 2;
const ULP = 4e-16;
function close(actual: readonly number[], expected: readonly number[], tol = EPS): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((a, n) => void expect(Math.abs(a - expected[n]!), `component ${n}: ${a} vs ${expected[n]}`).toBeLessThanOrEqual(tol));
}
const vec = (q: Quat): Vec3 => [q[1], q[2], q[3]];
const column = (m: Mat3, c: number): Vec3 => [m[c]!, m[3 + c]!, m[6 + c]!];
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vecArb = fc.tuple(real(-3, 3), real(-3, 3), real(-3, 3));
const unitArb = vecArb.filter((v) => length3(v) > 0.05).map((v) => {
  const l = length3(v);
  return [v[0] / l, v[1] / l, v[2] / l] as Vec3;
});
/** Axes a reader reaches with the presets and the edges the verdicts turn on. */
const EDGE_AXES: Vec3[] = (
  [
    [1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1],
    [1, 1, 1], [-1, -1, -1], [1, -1, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1], [0, 1, 2], [1, 2, 3],
  ] as Vec3[]
).map((v) => v.map((x) => x / length3(v)) as unknown as Vec3);
const EDGE_ANGLES = [0, 45, 90, 120, 180, -90, -180, 270, 359, 360, -360, 720];
const axisArb = fc.oneof(unitArb, fc.constantFrom(...EDGE_AXES));
const angleArb = fc.oneof(real(-720, 720), fc.constantFrom(...EDGE_ANGLES));
const quatArb = fc.tuple(real(-3, 3), real(-3, 3), real(-3, 3), real(-3, 3));
const unitQuatArb = fc.tuple(axisArb, angleArb).map(([u, a]) => fromAxisAngle(u, R(a)));
/** The quaternion of a complex number or triplet a + b i + c j (+ d k). */
const Qof = (a: number, b: number, c = 0, d = 0): Quat => [a, b, c, d];
const ZYX = 'ZYX' as const;
const fromEulerDeg = (yaw: number, pitch: number, roll: number): Quat => fromEuler([R(yaw), R(pitch), R(roll)], ZYX);
/** The angle between two angles in degrees, the short way (−180, 180]. */
const wrap = (d: number): number => ((((d + 180) % 360) + 360) % 360) - 180;

const CLAIMS: Record<string, Claim[]> = {
  'What this page is': [
    {
      says: 'The imaginary units multiply as i^2 = j^2 = k^2 = ijk = -1 (§2.1).',
      check: () => {
        const [i, j, k]: [Quat, Quat, Quat] = [Qof(0, 1), Qof(0, 0, 1), Qof(0, 0, 0, 1)];
        for (const unit of [i, j, k]) close(multiply(unit, unit), [-1, 0, 0, 0]);
        close(multiply(multiply(i, j), k), [-1, 0, 0, 0]);
      },
    },
    {
      says: 'Their order matters: ij = k but ji = -k.',
      check: () => {
        close(multiply(Qof(0, 1), Qof(0, 0, 1)), [0, 0, 0, 1]);
        close(multiply(Qof(0, 0, 1), Qof(0, 1)), [0, 0, 0, -1]);
      },
    },
    {
      says: 'A unit quaternion Q turns a vector v by the sandwich w = Q\\,v\\,Q^{*}, where the conjugate Q^{*} is Q with its imaginary parts negated (§4).',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, vecArb, (q, v) => {
            close(conjugate(q), [q[0], -q[1], -q[2], -q[3]], 0);
            const w = multiply(multiply(q, pure(v)), conjugate(q));
            // A turn: the product is a vector again, of the same length, and it is the turn's matrix times v.
            expect(Math.abs(w[0])).toBeLessThan(1e-12);
            expect(length3(vec(w))).toBeCloseTo(length3(v), 12);
            close(vec(w), multiplyMat3Vec3(toMatrix3(q), v), 1e-12);
            expect(determinant3(toMatrix3(q))).toBeCloseTo(1, 12);
          }),
        ),
    },
    {
      says: 'It turns by twice its own angle: to turn by \\theta about the axis \\hat u, take the half angle, Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} (§4).',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, vecArb, (u, t, v) => {
            const half = R(t) / 2;
            const q: Quat = [Math.cos(half), u[0] * Math.sin(half), u[1] * Math.sin(half), u[2] * Math.sin(half)];
            close(sandwich(q, v), multiplyMat3Vec3(axisAngleMatrix(u, R(t)), v), 1e-11);
          }),
        ),
    },
  ],
  '§1': [
    {
      says: "About the z axis by an angle \\beta: x' = x\\cos\\beta - y\\sin\\beta, y' = x\\sin\\beta + y\\cos\\beta, z' = z.",
      check: () =>
        fc.assert(
          fc.property(angleArb, vecArb, (b, [x, y, z]) => {
            const c = Math.cos(R(b)), s = Math.sin(R(b));
            close(multiplyMat3Vec3(axisAngleMatrix([0, 0, 1], R(b)), [x, y, z]), [x * c - y * s, x * s + y * c, z], 1e-12);
          }),
        ),
    },
    {
      says: 'Take v = i = (1, 0, 0): then \\hat u \\cdot v = u_x and \\hat u\\times i = (0, u_z, -u_y), and the formula gives \\big(c + (1-c)u_x^2,(1-c)u_x u_y + s\\,u_z,(1-c)u_x u_z - s\\,u_y\\big), the first column of eq.',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, ([ux, uy, uz], b) => {
            const c = Math.cos(R(b)), s = Math.sin(R(b));
            close(cross([ux, uy, uz], [1, 0, 0]), [0, uz, -uy]);
            const first = [c + (1 - c) * ux * ux, (1 - c) * ux * uy + s * uz, (1 - c) * ux * uz - s * uy];
            close(column(axisAngleMatrix([ux, uy, uz], R(b)), 0), first, 1e-12);
          }),
        ),
    },
    {
      says: 'Try the preset “120° about (1, 1, 1)”: then c = -\\tfrac12, s = \\tfrac{\\sqrt3}{2}, and the matrix becomes a pure permutation, sending i to j, j to k and k to i.',
      check: () => {
        expect(Math.cos(R(120))).toBeCloseTo(-0.5, 14);
        expect(Math.sin(R(120))).toBeCloseTo(Math.sqrt(3) / 2, 14);
        const m = axisAngleMatrix([1, 1, 1], R(120));
        close(m, [0, 0, 1, 1, 0, 0, 0, 1, 0], 1e-15);
        close(multiplyMat3Vec3(m, [1, 0, 0]), [0, 1, 0], 1e-15);
        close(multiplyMat3Vec3(m, [0, 1, 0]), [0, 0, 1], 1e-15);
        close(multiplyMat3Vec3(m, [0, 0, 1]), [1, 0, 0], 1e-15);
      },
    },
    {
      says: 'With any axis, the check in the readouts stays the same: the columns are perpendicular unit vectors (R^{\\mathsf T}R = I) and \\det R = 1',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, (u, b) => {
            const m = axisAngleMatrix(u, R(b));
            expect(maxAbsDiff(multiplyMat3(transpose3(m), m), identity3())).toBeLessThan(1e-12);
            expect(determinant3(m)).toBeCloseTo(1, 12);
          }),
        ),
    },
    {
      says: 'The two printed entries differ from the correct ones by (1-c)\\,u_x(u_y - u_z) and (1-c)\\,u_z(u_x - u_y), so the printed matrix is right when the axis lies along i, j or k (two components are 0) or along \\pm(1, 1, 1) (all three are equal), and when \\beta is a whole number of turns (c = 1); for every other axis and angle it is wrong.',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, (u, b) => {
            const [ux, uy, uz] = u;
            const c = Math.cos(R(b));
            const printed = printedEq1(u, R(b));
            const correct = axisAngleMatrix(u, R(b));
            const diff = printed.map((x, n) => x - correct[n]!);
            // Entry (3,1) is index 6, (3,2) index 7; every other entry is printed right.
            expect(diff[6]).toBeCloseTo((1 - c) * ux * (uy - uz), 12);
            expect(diff[7]).toBeCloseTo((1 - c) * uz * (ux - uy), 12);
            diff.forEach((d, n) => n !== 6 && n !== 7 && expect(Math.abs(d)).toBeLessThan(1e-12));
            const alongAxis = [ux, uy, uz].filter((x) => Math.abs(x) < 1e-12).length >= 2;
            const alongDiagonal = Math.abs(ux - uy) < 1e-12 && Math.abs(uy - uz) < 1e-12;
            const wholeTurns = Math.abs(1 - c) < 1e-15;
            const agrees = Math.max(...diff.map(Math.abs)) < 1e-9;
            if (alongAxis || alongDiagonal || wholeTurns) expect(agrees).toBe(true);
            // The converse, where the difference is large enough to be told from rounding.
            if (Math.abs((1 - c) * ux * (uy - uz)) > 1e-6 || Math.abs((1 - c) * uz * (ux - uy)) > 1e-6) expect(agrees).toBe(false);
          }),
        ),
    },
    {
      says: "There the printed matrix sends i to 0, so its determinant is 0 and it squashes the F's thickness to nothing, and it stretches the F's bars, which lie along j, by \\sqrt2, while the stem keeps its length.",
      check: () => {
        // The preset “The misprint at work”: 120° about (1, −1, 1).
        const m = printedEq1([1, -1, 1].map((x) => x / Math.sqrt(3)) as unknown as Vec3, R(120));
        close(multiplyMat3Vec3(m, [1, 0, 0]), [0, 0, 0], 1e-15);
        expect(determinant3(m)).toBeCloseTo(0, 15);
        expect(length3(multiplyMat3Vec3(m, [0, 1, 0]))).toBeCloseTo(Math.SQRT2, 14);
        expect(length3(multiplyMat3Vec3(m, [0, 0, 1]))).toBeCloseTo(1, 14);
        // Bars and stem stay at right angles: it stretches, it does not shear.
        expect(dot3(multiplyMat3Vec3(m, [0, 1, 0]), multiplyMat3Vec3(m, [0, 0, 1]))).toBeCloseTo(0, 14);
      },
    },
    {
      says: 'Read from right to left, M = TRS acts in the fixed axes of the world: first S, then R, then T.',
      check: () => {
        // With 4×4 homogeneous matrices as functions: M v = T(R(S v)).
        const S = (v: Vec3): Vec3 => [2 * v[0], v[1], v[2]];
        const Rm = axisAngleMatrix([0, 0, 1], R(90));
        const T = (v: Vec3): Vec3 => [v[0] + 1, v[1], v[2]];
        // Frame reading: T moves the frame to (1, 0, 0), R turns it about its new origin, S scales along its turned x.
        const frameX: Vec3 = multiplyMat3Vec3(Rm, [1, 0, 0]);
        const v: Vec3 = [0.3, 0.7, 0.2];
        const world = T(multiplyMat3Vec3(Rm, S(v)));
        const frame: Vec3 = [1 + 2 * v[0] * frameX[0] - v[1], 2 * v[0] * frameX[1], v[2]];
        close(world, frame, 1e-15);
      },
    },
  ],
  '§2': [
    {
      says: 'For example (1 + 2i)(3 + 4i) =3 + 4i + 6i + 8i^2 =-5 + 10i, and indeed 5^2 + 10^2 = 125 =5 \\cdot 25 = |1 + 2i|^2\\,|3 + 4i|^2.',
      check: () => {
        const p = multiply(Qof(1, 2), Qof(3, 4));
        close(p, [-5, 10, 0, 0]);
        expect(normSquared(p)).toBe(125);
        expect(normSquared(Qof(1, 2)) * normSquared(Qof(3, 4))).toBe(125);
      },
    },
    {
      says: 'Worked by hand: (1+2i+6j)(-4+3i+7j) = \\{-4-6-42+14+18\\} + \\{3-8\\}i + \\{7-24\\}j = -20-5i-17j, with |z_1|^2|z_2|^2 = 41 \\cdot 74 = 3034 but |z_1z_2|^2 = 400 + 25 + 289 = 714.',
      check: () => {
        const z1: Vec3 = [1, 2, 6], z2: Vec3 = [-4, 3, 7];
        expect([1 * -4, -2 * 3, -6 * 7, 2 * 7, 6 * 3]).toEqual([-4, -6, -42, 14, 18]);
        expect(tripletMultiply(z1, z2, 1)).toEqual([-20, -5, -17]);
        expect([tripletModulusSquared(z1), tripletModulusSquared(z2)]).toEqual([41, 74]);
        expect(41 * 74).toBe(3034);
        expect(tripletModulusSquared([-20, -5, -17])).toBe(714);
      },
    },
    {
      says: 'The two sides of the law are 41 \\cdot 74 = 3034 and 20^2 + 5^2 + 17^2 = 714: the product is far shorter than |z_1|\\,|z_2| = \\sqrt{3034} \\approx 55.1.',
      check: () => {
        const p = tripletMultiply([1, 2, 6], [-4, 3, 7], 1);
        expect(tripletModulusSquared(p)).toBe(714);
        expect(Math.sqrt(3034)).toBeCloseTo(55.1, 1);
        expect(Math.sqrt(714)).toBeLessThan(Math.sqrt(3034));
      },
    },
    {
      says: 'With ij = ji = -1 it overshoots instead (7370).',
      check: () => void expect(tripletModulusSquared(tripletMultiply([1, 2, 6], [-4, 3, 7], -1))).toBe(7370),
    },
    {
      says: 'Erratum Table 1 computes 20^2 as 200 and so finds |z_1 z_2|^2 = 514. The correct sum is 400 + 25 + 289 = 714.',
      check: () => {
        expect(200 + 25 + 289).toBe(514);
        expect(20 ** 2 + 5 ** 2 + 17 ** 2).toBe(714);
      },
    },
    {
      says: 'the conclusion: 3034 \\ne 714.',
      check: () => void expect(tripletModulusSquared([1, 2, 6]) * tripletModulusSquared([-4, 3, 7])).not.toBe(tripletModulusSquared(tripletMultiply([1, 2, 6], [-4, 3, 7], 1))),
    },
    {
      says: '3 = 1^2 + 1^2 + 1^2 and 21 = 4^2 + 2^2 + 1^2, so z_1 = 1 + i + j and z_2 = 4 + 2i + j have |z_1|^2 = 3 and |z_2|^2 = 21.',
      check: () => void expect([tripletModulusSquared([1, 1, 1]), tripletModulusSquared([4, 2, 1])]).toEqual([3, 21]),
    },
    {
      says: 'the law would need 63 = 3 \\cdot 21 to be a sum of three whole squares. It is not: the squares below 63 are 0, 1, 4, 9, 16, 25, 36 and 49, and no three of them add up to 63 (try it).',
      check: () => {
        const squares = [0, 1, 2, 3, 4, 5, 6, 7].map((n) => n * n);
        expect(squares).toEqual([0, 1, 4, 9, 16, 25, 36, 49]);
        const sums = squares.flatMap((a) => squares.flatMap((b) => squares.map((c) => a + b + c)));
        expect(sums).not.toContain(63);
      },
    },
    {
      says: 'The preset “3 × 21 = 63” shows the rules ij = ji = \\pm 1 giving 77 and 65.',
      check: () => {
        expect(tripletModulusSquared(tripletMultiply([1, 1, 1], [4, 2, 1], 1))).toBe(77);
        expect(tripletModulusSquared(tripletMultiply([1, 1, 1], [4, 2, 1], -1))).toBe(65);
      },
    },
    {
      says: 'In Table 1 the products b_1 c_2\\,ij and c_1 b_2\\,ji (the terms 14 and 18) are thrown into the real part. Taking ij = -ji instead removes them from the real part, but leaves (b_1c_2 - c_1b_2)\\,ij, here 14 - 18 = -4 times ij',
      check: () => {
        const [, b1, c1] = [1, 2, 6], [, b2, c2] = [-4, 3, 7];
        expect([b1 * c2, c1 * b2, b1 * c2 - c1 * b2]).toEqual([14, 18, -4]);
      },
    },
    {
      says: 'the product of the same two triplets becomes -52 - 5i - 17j - 4k, and 52^2 + 5^2 + 17^2 + 4^2 = 3034 exactly.',
      check: () => {
        const p = multiply(Qof(1, 2, 6), Qof(-4, 3, 7));
        close(p, [-52, -5, -17, -4]);
        expect(normSquared(p)).toBe(3034);
      },
    },
    {
      says: 'The four brackets are exactly the four parts of the quaternion product (eq.',
      check: () =>
        fc.assert(
          fc.property(quatArb, quatArb, ([a1, b1, c1, d1], [a2, b2, c2, d2]) => {
            close(
              multiply([a1, b1, c1, d1], [a2, b2, c2, d2]),
              [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2, a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2],
              1e-12,
            );
          }),
        ),
    },
  ],
  '§2.1': [
    {
      says: 'For example, multiply ijk = -1 on the right by k: ij\\,k^2 = -k, that is -ij = -k, so ij = k.',
      check: () => {
        const [i, j, k]: [Quat, Quat, Quat] = [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
        close(multiply(multiply(i, j), k), [-1, 0, 0, 0]);
        close(multiply(i, j), k);
      },
    },
    {
      says: 'ij = k,\\quad jk = i,\\quad ki = j; \\qquad ji = -k,\\quad kj = -i,\\quad ik = -j .',
      check: () => {
        const [i, j, k]: [Quat, Quat, Quat] = [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
        close(multiply(i, j), k); close(multiply(j, k), i); close(multiply(k, i), j);
        close(multiply(j, i), negate(k)); close(multiply(k, j), negate(i)); close(multiply(i, k), negate(j));
      },
    },
    {
      says: 'PQ - QP = 2\\,\\vec p\\times\\vec q .',
      check: () =>
        fc.assert(
          fc.property(quatArb, quatArb, (p, q) => {
            const d = multiply(p, q).map((x, n) => x - multiply(q, p)[n]!);
            close(d, [0, ...cross(vec(p), vec(q)).map((x) => 2 * x)], 1e-11);
          }),
        ),
    },
    {
      says: 'With the default values, P = 1 + 2i - j and Q = 2 + i + j + k: \\vec p\\cdot\\vec q = 1 and \\vec p\\times\\vec q = (-1, -2, 3), so PQ = 1 + 4i - 3j + 4k and QP = 1 + 6i + j - 2k, which differ by 2(-1, -2, 3).',
      check: () => {
        const P: Quat = [1, 2, -1, 0], Q: Quat = [2, 1, 1, 1];
        expect(dot3(vec(P), vec(Q))).toBe(1);
        close(cross(vec(P), vec(Q)), [-1, -2, 3]);
        close(multiply(P, Q), [1, 4, -3, 4]);
        close(multiply(Q, P), [1, 6, 1, -2]);
      },
    },
  ],
  '§2.2': [
    {
      says: 'Norms multiply: N(PQ) = N(P)\\,N(Q).',
      check: () =>
        fc.assert(fc.property(quatArb, quatArb, (p, q) => void expect(norm(multiply(p, q))).toBeCloseTo(norm(p) * norm(q), 10))),
    },
    {
      says: '(A short proof: (PQ)^{*} = Q^{*}P^{*}, the order reversing',
      check: () => fc.assert(fc.property(quatArb, quatArb, (p, q) => close(conjugate(multiply(p, q)), multiply(conjugate(q), conjugate(p)), 1e-11))),
    },
    {
      says: 'With q = 1 + i + j + k, N(q) = 2, q^{*} = 1 - i - j - k and q^{-1} = \\tfrac14(1 - i - j - k).',
      check: () => {
        const q: Quat = [1, 1, 1, 1];
        expect(norm(q)).toBe(2);
        close(conjugate(q), [1, -1, -1, -1]);
        close(inverse(q), [0.25, -0.25, -0.25, -0.25]);
      },
    },
    {
      says: 'Press Normalise under q to get the unit quaternion \\tfrac12(1 + i + j + k): its inverse and its conjugate coincide',
      check: () => {
        const u = normalize([1, 1, 1, 1]);
        close(u, [0.5, 0.5, 0.5, 0.5]);
        close(inverse(u), conjugate(u), 1e-15);
      },
    },
  ],
  '§3': [
    {
      says: 'The real part -\\vec q\\cdot\\vec v is zero only when v happens to be perpendicular to \\vec q.',
      check: () => fc.assert(fc.property(quatArb, vecArb, (q, v) => void expect(multiply(q, pure(v))[0]).toBeCloseTo(-dot3(vec(q), v), 10))),
    },
    {
      says: 'That is false: (1 + i)(1 + i) =1 + 2i + i^2 = 2i is pure, although neither factor is.',
      check: () => close(multiply([1, 1, 0, 0], [1, 1, 0, 0]), [0, 2, 0, 0]),
    },
    {
      says: 'Nothing here depends on the numbers, so Q\\,v\\,Q^{*} is a pure quaternion for every v: a vector.',
      check: () =>
        fc.assert(
          fc.property(quatArb, vecArb, (q, v) => {
            const size = normSquared(q) * Math.max(1, length3(v));
            expect(Math.abs(multiply(multiply(q, pure(v)), conjugate(q))[0])).toBeLessThan(1e-12 * Math.max(1, size) * 10);
            expect(Math.abs(multiply(multiply(conjugate(q), pure(v)), q)[0])).toBeLessThan(1e-12 * Math.max(1, size) * 10);
          }),
        ),
    },
    {
      says: 'swapping two vectors in a triple product changes its sign, so it is -(\\vec p\\times\\vec r)\\cdot\\vec q.',
      check: () => fc.assert(fc.property(vecArb, vecArb, vecArb, (p, q, r) => void expect(dot3(cross(p, q), r)).toBeCloseTo(-dot3(cross(p, r), q), 10))),
    },
    {
      says: 'The two slips do not cancel: read as printed, the last line -q_0(\\vec q - \\vec r)\\cdot\\vec p + (\\vec p\\times\\vec r)\\cdot\\vec q vanishes for \\vec r = \\vec q and equals -2q_0(\\vec q\\cdot\\vec p) for \\vec r = -\\vec q.',
      check: () =>
        fc.assert(
          fc.property(real(-3, 3), vecArb, vecArb, (q0, p, q) => {
            const printed = (r: Vec3): number => -q0 * dot3([q[0] - r[0], q[1] - r[1], q[2] - r[2]], p) + dot3(cross(p, r), q);
            expect(printed(q)).toBeCloseTo(0, 10);
            expect(printed([-q[0], -q[1], -q[2]])).toBeCloseTo(-2 * q0 * dot3(q, p), 10);
          }),
        ),
    },
    {
      says: 'Then it groups -q_0(\\vec q\\cdot\\vec p) - q_0(\\vec p\\cdot\\vec r) as -q_0(\\vec q - \\vec r)\\cdot\\vec p, where -q_0(\\vec q + \\vec r)\\cdot\\vec p is meant: it is this form that vanishes for \\vec r = -\\vec q.',
      check: () =>
        fc.assert(
          fc.property(real(-3, 3), vecArb, vecArb, vecArb, (q0, p, q, r) => {
            expect(-q0 * dot3(q, p) - q0 * dot3(p, r)).toBeCloseTo(-q0 * dot3([q[0] + r[0], q[1] + r[1], q[2] + r[2]], p), 10);
            expect(-q0 * dot3([0, 0, 0], p)).toBeCloseTo(0, 15);
          }),
        ),
    },
    {
      says: 'With R = Q^{*} the first four become pure as well, but only because Q\\,Q^{*} = N(Q)^2 is a plain number: v\\,Q\\,Q^{*} is just v stretched by N(Q)^2, and nothing turns.',
      check: () =>
        fc.assert(
          fc.property(quatArb, vecArb, (q, v) => {
            close(multiply(q, conjugate(q)), [normSquared(q), 0, 0, 0], 1e-10);
            close(multiply(multiply(pure(v), q), conjugate(q)), pure(v).map((x) => x * normSquared(q)), 1e-9);
          }),
        ),
    },
  ],
  '§4': [
    {
      says: 'The paper\'s example takes \\hat u = i, \\alpha = 45^\\circ and v = j, so Q = \\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}\\,i.',
      check: () => close([Math.cos(R(45)), Math.sin(R(45)), 0, 0], [SQRT2_2, SQRT2_2, 0, 0], ULP),
    },
    {
      says: 'Q\\,v = \\left(\\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}\\,i\\right) j = \\tfrac{\\sqrt2}{2}\\,j + \\tfrac{\\sqrt2}{2}\\,k,',
      check: () => close(multiply([SQRT2_2, SQRT2_2, 0, 0], [0, 0, 1, 0]), [0, 0, SQRT2_2, SQRT2_2], ULP),
    },
    {
      says: '= \\tfrac12 j + \\tfrac12 k - \\tfrac12 j + \\tfrac12 k = k .',
      check: () => {
        // The second product by eq. 6, term by term: x = Q v is pure, so x Q* = −x·(−q⃗) + q₀ x⃗ + x⃗ × (−q⃗).
        const x: Vec3 = [0, SQRT2_2, SQRT2_2], minusQ: Vec3 = [-SQRT2_2, 0, 0];
        expect(dot3(x, minusQ)).toBe(0);
        close(x.map((c) => SQRT2_2 * c), [0, 0.5, 0.5], ULP);
        close(cross(x, minusQ), [0, -0.5, 0.5], ULP);
        close(rotateVector([SQRT2_2, SQRT2_2, 0, 0], [0, 1, 0]), [0, 0, 1], 1e-15);
      },
    },
    {
      says: 'The vector j has become k: it turned by 90^\\circ about i, counter-clockwise seen from the tip of i. That is twice the angle \\alpha = 45^\\circ in Q.',
      check: () => close(rotateVector(fromAxisAngle([1, 0, 0], R(90)), [0, 1, 0]), rotateVector([Math.cos(R(45)), Math.sin(R(45)), 0, 0], [0, 1, 0]), 1e-15),
    },
    {
      says: 'each printed \\sqrt2 times too large (\\tfrac{\\sqrt2}{2} where \\tfrac12 is meant): read literally, j\\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}k - j\\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}k would be \\sqrt2\\,k.',
      check: () => {
        expect(SQRT2_2 / 0.5).toBeCloseTo(Math.SQRT2, 15);
        close([0, SQRT2_2 - SQRT2_2, SQRT2_2 + SQRT2_2], [0, 0, Math.SQRT2], 1e-15);
      },
    },
    {
      says: 'Steps 3 to 5 are live in the demo below, with your own Q and v, as its readouts “Length kept”, “Axis kept” and “Across the axis”.',
      check: () => {
        const p = defaults(rotateVectorDemo.params) as RotateVectorParams;
        const labels = rotateVectorDemo.readouts(p, rotateVectorDemo.compute(p)).map((r) => r.label);
        expect(labels).toEqual(expect.arrayContaining(['Length kept', 'Axis kept', 'Across the axis']));
      },
    },
    {
      says: 'Q\\,(a\\,v + b\\,v\')\\,Q^{*} =a\\,Q\\,v\\,Q^{*} + b\\,Q\\,v\'\\,Q^{*} for any numbers a, b.',
      check: () =>
        fc.assert(
          fc.property(quatArb, vecArb, vecArb, real(-3, 3), real(-3, 3), (q, v, v2, a, b) => {
            const lhs = sandwich(q, [a * v[0] + b * v2[0], a * v[1] + b * v2[1], a * v[2] + b * v2[2]]);
            const w = sandwich(q, v), w2 = sandwich(q, v2);
            close(lhs, [0, 1, 2].map((n) => a * w[n]! + b * w2[n]!), 1e-9);
          }),
        ),
    },
    {
      says: 'so N(w) = N(Q)\\,N(v)\\,N(Q^{*}) = N(v). The norm of a pure quaternion is the length of its vector: |w| = |v|.',
      check: () => fc.assert(fc.property(unitQuatArb, vecArb, (q, v) => void expect(length3(rotateVector(q, v))).toBeCloseTo(length3(v), 12))),
    },
    {
      says: 'A linear map that keeps every length also keeps every angle between two vectors, because a\\cdot b = \\tfrac12\\big(|a + b|^2 - |a|^2 - |b|^2\\big) is made of lengths.',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, vecArb, vecArb, (q, a, b) => {
            const ab: Vec3 = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
            expect(dot3(a, b)).toBeCloseTo((length3(ab) ** 2 - length3(a) ** 2 - length3(b) ** 2) / 2, 10);
            expect(dot3(rotateVector(q, a), rotateVector(q, b))).toBeCloseTo(dot3(a, b), 10);
          }),
        ),
    },
    {
      says: '\\hat u commutes with Q: \\hat u\\,Q = \\cos\\tfrac{\\theta}{2}\\,\\hat u + \\sin\\tfrac{\\theta}{2}\\,\\hat u^2 = Q\\,\\hat u, since \\hat u^2 = -1 is a real number',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, (u, t) => {
            const q = fromAxisAngle(u, R(t));
            close(multiply(pure(u), pure(u)), [-1, 0, 0, 0], 1e-12);
            close(multiply(pure(u), q), multiply(q, pure(u)), 1e-12);
            close(multiply(pure(u), q), [-Math.sin(R(t) / 2), ...u.map((x) => x * Math.cos(R(t) / 2))], 1e-12);
          }),
        ),
    },
    {
      says: 'So Q\\,\\hat u\\,Q^{*} = \\hat u\\,Q\\,Q^{*} = \\hat u\\,N^2(Q) = \\hat u.',
      check: () => fc.assert(fc.property(axisArb, angleArb, (u, t) => close(rotateVector(fromAxisAngle(u, R(t)), u), u, 1e-12))),
    },
    {
      says: 'so v\\,Q^{*} = \\cos\\tfrac{\\theta}{2}\\,v + \\sin\\tfrac{\\theta}{2}\\,\\hat u\\times v = Q\\,v. Then Q\\,v\\,Q^{*} = Q\\,Q\\,v = Q^2\\,v, and Q^2 = \\cos\\theta + \\hat u\\sin\\theta',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, vecArb, (u, t, x) => {
            const q = fromAxisAngle(u, R(t));
            // v: the part of x across the axis.
            const v: Vec3 = [0, 1, 2].map((n) => x[n]! - dot3(x, u) * u[n]!) as unknown as Vec3;
            const h = R(t) / 2;
            close(multiply(pure(v), conjugate(q)), [0, ...[0, 1, 2].map((n) => Math.cos(h) * v[n]! + Math.sin(h) * cross(u, v)[n]!)], 1e-11);
            close(multiply(pure(v), conjugate(q)), multiply(q, pure(v)), 1e-11);
            close(multiply(q, q), [Math.cos(R(t)), ...u.map((c) => c * Math.sin(R(t)))], 1e-12);
            close(multiply(multiply(q, pure(v)), conjugate(q)), multiply(multiply(q, q), pure(v)), 1e-11);
          }),
        ),
    },
    {
      says: 'So w = \\cos\\theta\\;v + \\sin\\theta\\;\\hat u\\times v. The vector \\hat u\\times v is v turned by 90^\\circ about \\hat u',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, vecArb, (u, t, x) => {
            const v: Vec3 = [0, 1, 2].map((n) => x[n]! - dot3(x, u) * u[n]!) as unknown as Vec3;
            close(rotateVector(fromAxisAngle(u, R(t)), v), [0, 1, 2].map((n) => Math.cos(R(t)) * v[n]! + Math.sin(R(t)) * cross(u, v)[n]!), 1e-11);
            close(rotateVector(fromAxisAngle(u, R(90)), v), cross(u, v), 1e-11);
          }),
        ),
    },
    {
      says: 'That is w = \\cos\\theta\\;v +(1 - \\cos\\theta)(\\hat u\\cdot v)\\,\\hat u +\\sin\\theta\\;\\hat u\\times v, the formula of §1 behind eq.',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, vecArb, (u, t, v) => {
            const c = Math.cos(R(t)), s = Math.sin(R(t));
            const formula = [0, 1, 2].map((n) => c * v[n]! + (1 - c) * dot3(u, v) * u[n]! + s * cross(u, v)[n]!);
            close(rotateVector(fromAxisAngle(u, R(t)), v), formula, 1e-11);
            close(multiplyMat3Vec3(axisAngleMatrix(u, R(t)), v), formula, 1e-11);
          }),
        ),
    },
    {
      says: 'Its matrix keeps lengths and angles, so its columns are perpendicular unit vectors, M^{\\mathsf T}M = I',
      check: () =>
        fc.assert(fc.property(unitQuatArb, (q) => void expect(maxAbsDiff(multiplyMat3(transpose3(toMatrix3(q)), toMatrix3(q)), identity3())).toBeLessThan(1e-12))),
    },
    {
      says: 'Choose the operator Q^{*}vQ in the demo, or the preset “The same with Q^{*}vQ”: j then goes to -k. It is the same as turning by -\\theta, because Q^{*} is exactly the quaternion of the angle -\\theta.',
      check: () => {
        const q: Quat = [Math.cos(R(45)), Math.sin(R(45)), 0, 0];
        close(vec(multiply(multiply(conjugate(q), pure([0, 1, 0])), q)), [0, 0, -1], 1e-15);
        fc.assert(fc.property(axisArb, angleArb, (u, t) => close(conjugate(fromAxisAngle(u, R(t))), fromAxisAngle(u, R(-t)), 1e-15)));
      },
    },
    {
      says: 'Both factors change sign, and the two signs cancel: (-Q)\\,v\\,(-Q)^{*} = Q\\,v\\,Q^{*}.',
      check: () => fc.assert(fc.property(quatArb, vecArb, (q, v) => close(sandwich(negate(q), v), sandwich(q, v), 1e-10))),
    },
    {
      says: 'turning by \\theta + 360^\\circ is the same turn as by \\theta, but \\cos\\tfrac{\\theta + 360^\\circ}{2} = -\\cos\\tfrac{\\theta}{2} and likewise for the sine, so the quaternion has become -Q. After one full turn the object is back where it started while Q = -1; only after two full turns is Q = 1 again.',
      check: () => {
        fc.assert(
          fc.property(axisArb, angleArb, (u, t) => {
            close(fromAxisAngle(u, R(t + 360)), negate(fromAxisAngle(u, R(t))), 1e-12);
            expect(sameRotation(fromAxisAngle(u, R(t + 360)), fromAxisAngle(u, R(t)), 1e-12)).toBe(true);
          }),
        );
        close(fromAxisAngle([0, 0, 1], R(360)), [-1, 0, 0, 0], 1e-15);
        close(fromAxisAngle([0, 0, 1], R(720)), [1, 0, 0, 0], 1e-15);
      },
    },
    {
      says: '|Q\\,v\\,Q^{*}| = N(Q)\\,|v|\\,N(Q^{*}) =N(Q)^2\\,|v|: the sandwich still turns v, and also stretches it by N(Q)^2.',
      check: () => fc.assert(fc.property(quatArb, vecArb, (q, v) => void expect(length3(sandwich(q, v))).toBeCloseTo(normSquared(q) * length3(v), 9))),
    },
    {
      says: 'With Q = 1 + i, for example, N(Q)^2 = 2 and Q\\,j\\,Q^{*} = 2k: the right turn, twice as long.',
      check: () => {
        expect(normSquared([1, 1, 0, 0])).toBe(2);
        close(sandwich([1, 1, 0, 0], [0, 1, 0]), [0, 0, 2]);
        close(sandwich(normalize([1, 1, 0, 0]), [0, 1, 0]), rotateVector(fromAxisAngle([1, 0, 0], R(90)), [0, 1, 0]), 1e-15);
      },
    },
  ],
  '§5': [
    {
      says: 'w = (\\vec q\\cdot\\vec v)\\,\\vec q + q_0^2\\,\\vec v + 2q_0(\\vec q\\times\\vec v) - (\\vec q\\times\\vec v)\\times\\vec q .',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, vecArb, (q, v) => {
            const [q0] = q, qv = vec(q), qxv = cross(qv, v), last = cross(qxv, qv);
            close(rotateVector(q, v), [0, 1, 2].map((n) => dot3(qv, v) * qv[n]! + q0 * q0 * v[n]! + 2 * q0 * qxv[n]! - last[n]!), 1e-11);
          }),
        ),
    },
    {
      says: 'w = Q\\,v\\,Q^{*} = \\vec v\\,(2q_0^2 - 1) + 2(\\vec q\\cdot\\vec v)\\,\\vec q + 2q_0(\\vec q\\times\\vec v).',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, vecArb, (q, v) => {
            const [q0] = q, qv = vec(q), qxv = cross(qv, v);
            close(rotateVector(q, v), [0, 1, 2].map((n) => v[n]! * (2 * q0 * q0 - 1) + 2 * dot3(qv, v) * qv[n]! + 2 * q0 * qxv[n]!), 1e-11);
          }),
        ),
    },
    {
      says: 'the three coefficients are old friends: 2q_0^2 - 1 = \\cos\\theta, 2\\vec q\\,(\\vec q\\cdot\\vec v) = (1 - \\cos\\theta)(\\hat u\\cdot\\vec v)\\,\\hat u and 2q_0\\vec q = \\sin\\theta\\,\\hat u.',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, vecArb, (u, t, v) => {
            const q = fromAxisAngle(u, R(t)), [q0] = q, qv = vec(q);
            expect(2 * q0 * q0 - 1).toBeCloseTo(Math.cos(R(t)), 12);
            close(qv.map((x) => 2 * x * dot3(qv, v)), u.map((x) => (1 - Math.cos(R(t))) * dot3(u, v) * x), 1e-11);
            close(qv.map((x) => 2 * q0 * x), u.map((x) => Math.sin(R(t)) * x), 1e-12);
          }),
        ),
    },
    {
      says: 'Try \\theta = 90^\\circ, where t_1 disappears (\\cos 90^\\circ = 0), or a vector along the axis, where t_3 does.',
      check: () =>
        fc.assert(
          fc.property(axisArb, vecArb, real(-3, 3), angleArb, (u, v, a, t) => {
            const q = fromAxisAngle(u, R(90));
            expect(2 * q[0] * q[0] - 1).toBeCloseTo(0, 15);
            const q2 = fromAxisAngle(u, R(t));
            close(cross(vec(q2), u.map((x) => a * x) as unknown as Vec3).map((x) => 2 * q2[0] * x), [0, 0, 0], 1e-12);
            void v;
          }),
        ),
    },
    {
      says: 'Adding the three matrices gives the matrix of the turn',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, (q) => {
            const [q0, q1, q2, q3] = q, d = 2 * q0 * q0 - 1;
            const sum = [
              d + 2 * q1 * q1, 2 * q1 * q2 - 2 * q0 * q3, 2 * q1 * q3 + 2 * q0 * q2,
              2 * q1 * q2 + 2 * q0 * q3, d + 2 * q2 * q2, 2 * q2 * q3 - 2 * q0 * q1,
              2 * q1 * q3 - 2 * q0 * q2, 2 * q2 * q3 + 2 * q0 * q1, d + 2 * q3 * q3,
            ];
            close(toMatrix3(q), sum, 1e-14);
          }),
        ),
    },
    {
      says: 'The demo builds both from your axis and angle and shows their largest difference: zero, up to the last digit a computer keeps.',
      check: () => fc.assert(fc.property(axisArb, angleArb, (u, t) => void expect(maxAbsDiff(toMatrix3(fromAxisAngle(u, R(t))), axisAngleMatrix(u, R(t)))).toBeLessThan(1e-15))),
    },
    {
      says: 'So the matrix of Q^{*}v\\,Q, the turn by -\\theta (clockwise for a positive \\theta), is the transpose M(Q)^{\\mathsf T}, as the paper\'s last line says; it is eq. 1\'s matrix for the opposite angle, R_u(-\\theta). It is also the inverse, M(Q)^{\\mathsf T} M(Q) = I',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, vecArb, axisArb, angleArb, (q, v, u, t) => {
            expect(maxAbsDiff(transpose3(toMatrix3(fromAxisAngle(u, R(t)))), axisAngleMatrix(u, R(-t)))).toBeLessThan(1e-12);
            close(vec(multiply(multiply(conjugate(q), pure(v)), q)), multiplyMat3Vec3(transpose3(toMatrix3(q)), v), 1e-11);
            expect(maxAbsDiff(multiplyMat3(transpose3(toMatrix3(q)), toMatrix3(q)), identity3())).toBeLessThan(1e-12);
          }),
        ),
    },
    {
      says: 'With a tilted axis such as (1, 2, 3), every printed formula fails.',
      check: () => {
        const o = errata.compute(defaults(errata.params));
        expect((defaults(errata.params) as ErrataParams).axis).toEqual([1, 2, 3]);
        // Six formulas and one sentence (§3's closure claim) are tried on the reader's numbers; at β = 60° the
        // sentence is not contradicted (Q·Q is not pure), and every formula is wrong.
        expect(o.liveItems).toBe(7);
        expect(o.closureSquarePure).toBe(false);
        expect(o.failing).toBe(6);
      },
    },
    {
      says: "Table 1's slip is arithmetic (20^2 printed as 200)",
      check: () => void expect(20 ** 2).not.toBe(200),
    },
  ],
  '§6': [
    {
      says: 'In the demo the model-view matrix only moves the scene 5 units away from a camera that looks down the -z axis, so the drawn point is w moved back by 5.',
      check: () => {
        // GL_MODELVIEW × mat applied to (v, 1): the translation by −5k after the turn.
        const q = fromAxisAngle([0, 1, 0], R(70)), v: Vec3 = [0.6, 0.8, 0];
        const w = rotateVector(q, v);
        const m = toMatrix3(q);
        const drawn = multiplyMat3Vec3(m, v);
        close([drawn[0], drawn[1], drawn[2] - 5], [w[0], w[1], w[2] - 5], 1e-15);
      },
    },
    {
      says: 'about } z:\\ w = \\big(\\cos(t+\\theta),\\ \\sin(t+\\theta),\\ 0\\big), \\qquad \\text{about } y:\\ w = \\big(\\cos t\\cos\\theta,\\ \\sin t,\\ -\\cos t\\sin\\theta\\big), \\qquad \\text{about } x:\\ w = \\big(\\cos t,\\ \\sin t\\cos\\theta,\\ \\sin t\\sin\\theta\\big).',
      check: () =>
        fc.assert(
          fc.property(real(-7, 7), angleArb, (t, a) => {
            const v: Vec3 = [Math.cos(t), Math.sin(t), 0], th = R(a);
            close(rotateVector(fromAxisAngle([0, 0, 1], th), v), [Math.cos(t + th), Math.sin(t + th), 0], 1e-12);
            close(rotateVector(fromAxisAngle([0, 1, 0], th), v), [Math.cos(t) * Math.cos(th), Math.sin(t), -Math.cos(t) * Math.sin(th)], 1e-12);
            close(rotateVector(fromAxisAngle([1, 0, 0], th), v), [Math.cos(t), Math.sin(t) * Math.cos(th), Math.sin(t) * Math.sin(th)], 1e-12);
          }),
        ),
    },
    {
      says: 'at \\theta = 180^\\circ it stops at the far end and slides back.',
      check: () => {
        // About y the screen's x is cos t cos θ: its extreme over θ ∈ [0°, 360°] is at 180°, where it turns back.
        const x = (a: number): number => Math.cos(R(a));
        expect(x(179)).toBeGreaterThan(x(180));
        expect(x(181)).toBeGreaterThan(x(180));
        expect(x(180)).toBe(-1);
      },
    },
    {
      says: 'Its depth, z = \\sin t \\sin\\theta, is exactly the coordinate the front view drops.',
      check: () => fc.assert(fc.property(real(-7, 7), angleArb, (t, a) => void expect(rotateVector(fromAxisAngle([1, 0, 0], R(a)), [Math.cos(t), Math.sin(t), 0])[2]).toBeCloseTo(Math.sin(t) * Math.sin(R(a)), 12))),
    },
    {
      says: 'the trail is a full circle, and at 360^\\circ the point is back where it started.',
      check: () => fc.assert(fc.property(axisArb, vecArb, (u, v) => close(rotateVector(fromAxisAngle(u, R(360)), v), v, 1e-12))),
    },
    {
      says: 'Q = \\cos 45^\\circ + (0, 1, 0)\\sin 45^\\circ, \\qquad M = \\begin{bmatrix} 0 & 0 & 1 \\\\ 0 & 1 & 0 \\\\ -1 & 0 & 0 \\end{bmatrix}, \\qquad M\\begin{bmatrix} 0\\\\0\\\\1 \\end{bmatrix} = \\begin{bmatrix} 1\\\\0\\\\0 \\end{bmatrix}.',
      check: () => {
        const m = toMatrix3([Math.cos(R(45)), 0, Math.sin(R(45)), 0]);
        close(m, [0, 0, 1, 0, 1, 0, -1, 0, 0], 1e-15);
        close(multiplyMat3Vec3(m, [0, 0, 1]), [1, 0, 0], 1e-15);
      },
    },
    {
      says: 'every pixel pure blue b = (0, 0, 1), turned 90^\\circ about the green direction (0, 1, 0). A quarter turn about the second axis takes the third axis to the first, so blue becomes (1, 0, 0), red',
      check: () => close(rotateVector(fromAxisAngle([0, 1, 0], R(90)), [0, 0, 1]), [1, 0, 0], 1e-15),
    },
    {
      says: '(0, 0, -1) is shown black and (1, 0, 1.414) magenta.',
      check: () => {
        const clip = (c: Vec3): number[] => c.map((x) => Math.min(1, Math.max(0, x)));
        close(clip(rotateVector(fromAxisAngle([0, 1, 0], R(180)), [0, 0, 1])), [0, 0, 0], 1e-15);
        close(clip(rotateVector(fromAxisAngle([1, 0, 0], R(45)), [1, 1, 1])), [1, 0, 1], 1e-15);
      },
    },
    {
      says: 'in BGR order a counter-clockwise 90^\\circ turn about green sends blue (1, 0, 0)_{bgr} to (0, 0, -1)_{bgr}, minus red, which clips to black; the clockwise, transposed matrix of Table 4 sends it to plus red',
      check: () => {
        const m = toMatrix3(fromAxisAngle([0, 1, 0], R(90)));
        close(multiplyMat3Vec3(m, [1, 0, 0]), [0, 0, -1], 1e-15);
        close(multiplyMat3Vec3(transpose3(m), [1, 0, 0]), [0, 0, 1], 1e-15);
      },
    },
    {
      says: 'In RGB order the counter-clockwise turn Q\\,v\\,Q^{*} sends blue (0, 0, 1) to red (1, 0, 0).',
      check: () => close(rotateVector(fromAxisAngle([0, 1, 0], R(90)), [0, 0, 1]), [1, 0, 0], 1e-15),
    },
    {
      says: 'the grey diagonal \\hat u = (1, 1, 1)/\\sqrt 3.',
      check: () => expect(length3([1, 1, 1].map((x) => x / Math.sqrt(3)) as unknown as Vec3)).toBeCloseTo(1, 15),
    },
    {
      says: 'blue turned 180^\\circ about green is (0, 0, -1), and white turned 45^\\circ about red is (1,\\ 0,\\ 1.414).',
      check: () => {
        close(rotateVector(fromAxisAngle([0, 1, 0], R(180)), [0, 0, 1]), [0, 0, -1], 1e-15);
        close(rotateVector(fromAxisAngle([1, 0, 0], R(45)), [1, 1, 1]), [1, 0, 1.414], 5e-4);
      },
    },
    {
      says: 'The counter-clockwise matrix M sends it to the first column of M, which is (0, 0, -1): minus red, clipped to black. The transpose sends it to (0, 0, 1), which in this order is red.',
      check: () => {
        // In the order (b, g, r) green is still the second axis: the same M as in RGB.
        const m = toMatrix3(fromAxisAngle([0, 1, 0], R(90)));
        close(multiplyMat3Vec3(m, [1, 0, 0]), [0, 0, -1], 1e-15);
        close(multiplyMat3Vec3(transpose3(m), [1, 0, 0]), [0, 0, 1], 1e-15);
      },
    },
    {
      says: 'P\\,M(\\hat u, \\theta)\\,P = M(P\\hat u, -\\theta) :',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, (u, t) => {
            const P: Mat3 = [0, 0, 1, 0, 1, 0, 1, 0, 0];
            const lhs = multiplyMat3(multiplyMat3(P, toMatrix3(fromAxisAngle(u, R(t)))), P);
            close(lhs, toMatrix3(fromAxisAngle([u[2], u[1], u[0]], R(-t))), 1e-12);
          }),
        ),
    },
    {
      says: 'Turned by 120^\\circ, the matrix becomes a plain shuffle of the three numbers, \\[ M = \\begin{bmatrix} 0 & 0 & 1 \\\\ 1 & 0 & 0 \\\\ 0 & 1 & 0 \\end{bmatrix}, \\qquad (r, g, b) \\mapsto (b, r, g) : \\] red goes to green, green to blue and blue to red',
      check: () => close(toMatrix3(fromAxisAngle([1, 1, 1], R(120))), [0, 0, 1, 1, 0, 0, 0, 1, 0], 1e-15),
    },
    {
      says: 'by 60^\\circ, red goes to (\\tfrac23, \\tfrac23, -\\tfrac13)',
      check: () => close(rotateVector(fromAxisAngle([1, 1, 1], R(60)), [1, 0, 0]), [2 / 3, 2 / 3, -1 / 3], 1e-15),
    },
    {
      says: 'the sum r + g + b stays, the distance from grey (how saturated the colour is) stays',
      check: () =>
        fc.assert(
          fc.property(angleArb, fc.tuple(real(0, 1), real(0, 1), real(0, 1)), (t, c) => {
            const w = rotateVector(fromAxisAngle([1, 1, 1], R(t)), c);
            expect(w[0] + w[1] + w[2]).toBeCloseTo(c[0] + c[1] + c[2], 12);
            const grey = (x: Vec3): number => length3(x.map((y) => y - (x[0] + x[1] + x[2]) / 3) as unknown as Vec3);
            expect(grey(w)).toBeCloseTo(grey(c), 12);
          }),
        ),
    },
  ],
  'Beyond the paper': [
    {
      says: 'q_z(\\psi)\\,q_y(90^\\circ)\\,q_x(\\varphi) = q_z(\\psi - \\varphi)\\,q_y(90^\\circ),',
      check: () =>
        fc.assert(
          fc.property(angleArb, angleArb, (psi, phi) => {
            const lhs = fromEulerDeg(psi, 90, phi);
            const rhs = multiply(fromAxisAngle([0, 0, 1], R(psi - phi)), fromAxisAngle([0, 1, 0], R(90)));
            close(lhs, rhs, 1e-12);
          }),
        ),
    },
    {
      says: '(At −90°, where Locked: pitch −90° puts it, the sum \\psi + \\varphi takes its place.)',
      check: () => {
        fc.assert(
          fc.property(angleArb, angleArb, (psi, phi) => {
            const lhs = fromEulerDeg(psi, -90, phi);
            const rhs = multiply(fromAxisAngle([0, 0, 1], R(psi + phi)), fromAxisAngle([0, 1, 0], R(-90)));
            close(lhs, rhs, 1e-12);
          }),
        );
        // The preset sets that pitch, and it is the slider's other end (90° is its right end).
        const preset = gimbal.presets!.find((p) => p.label.startsWith('Locked: pitch −90°'))!;
        expect(preset.params.pitch).toBe(-90);
        const pitch = gimbal.params.find((s) => s.name === 'pitch')!;
        expect(pitch).toMatchObject({ min: -90, max: 90 });
      },
    },
    {
      says: 'Gimbal lock, the loss of one degree of freedom when the middle turn is ±90°, belongs to Euler angles',
      check: () =>
        fc.assert(
          fc.property(angleArb, angleArb, fc.constantFrom(90, -90), (a, c, b) => {
            expect(gimbalLock(fromEulerDeg(a, b, c), ZYX).locked).toBe(true);
            // Only one combination of the outer and inner angles matters: a and c change the same freedom.
            expect(sameRotation(fromEulerDeg(a + 10, b, c + 10 * Math.sign(b)), fromEulerDeg(a, b, c), 1e-9)).toBe(true);
          }),
        ),
    },
    {
      says: 'In formulas, with \\theta = 90^\\circ in the order ZYX,',
      check: () => expect(gimbalLock(fromEulerDeg(0, 90, 0), ZYX).locked).toBe(true),
    },
    {
      says: 'a turn r about a world axis is applied after everything before it, so it multiplies from the left, q \\leftarrow r\\,q.',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, axisArb, angleArb, vecArb, (q, u, t, v) => {
            const r = fromAxisAngle(u, R(t));
            close(rotateVector(multiply(r, q), v), rotateVector(r, rotateVector(q, v)), 1e-11);
          }),
        ),
    },
    {
      says: 'With the aircraft level (pitch 0°), a 10° turn changes each angle by at most 10°; at pitch ±30° by at most about 11.5°.',
      check: () => {
        const worst = (pitch: number): number => {
          let w = 0;
          for (let yaw = -180; yaw < 180; yaw += 15)
            for (let roll = -180; roll < 180; roll += 15)
              for (const axis of ['x', 'y', 'z'] as const)
                for (const step of [TURN_STEP, -TURN_STEP]) {
                  const { jump } = turnJump({ yaw, pitch, roll, order: ZYX }, axis, step);
                  w = Math.max(w, Math.abs(jump.yaw), Math.abs(jump.pitch), Math.abs(jump.roll));
                }
          return w;
        };
        expect(TURN_STEP).toBe(10);
        expect(worst(0)).toBeLessThanOrEqual(10 + 1e-3);
        expect(worst(30)).toBeGreaterThan(11.3);
        expect(worst(30)).toBeLessThan(11.7);
        expect(worst(-30)).toBeLessThan(11.7);
      },
    },
    {
      says: 'Near the lock the jumps grow without bound: at yaw −30°, pitch −80° and roll 20° (the preset “Near lock: pitch −80°”), the button “+10° about x” moves yaw to −59.6° and roll to 50.4°, about 30° each, and “−10° about x” moves each of them by about 60°.',
      check: () => {
        const preset = gimbal.presets!.find((p) => p.label === 'Near lock: pitch −80°')!.params;
        expect(preset).toMatchObject({ yaw: -30, pitch: -80, roll: 20, order: ZYX });
        const s = { yaw: -30, pitch: -80, roll: 20, order: ZYX };
        const plus = turnJump(s, 'x', 10), minus = turnJump(s, 'x', -10);
        expect(plus.after.yaw).toBeCloseTo(-59.6, 1);
        expect(plus.after.roll).toBeCloseTo(50.4, 1);
        for (const j of [plus.jump.yaw, plus.jump.roll]) expect(Math.abs(j)).toBeCloseTo(30, -0.5);
        for (const j of [minus.jump.yaw, minus.jump.roll]) expect(Math.abs(j)).toBeCloseTo(60, -0.5);
        // Without bound: closer to the lock, bigger.
        const at = (pitch: number): number => Math.abs(turnJump({ yaw: -30, pitch, roll: 20, order: ZYX }, 'x', 10).jump.roll);
        expect(at(-85)).toBeGreaterThan(at(-80));
        expect(at(-89.9)).toBeGreaterThan(at(-85));
      },
    },
    {
      says: 'So PQ = QP exactly when the axes of P and Q are parallel (or one of them is \\pm 1, a turn by a whole number of turns).',
      check: () =>
        fc.assert(
          fc.property(axisArb, angleArb, axisArb, angleArb, (u, a, w, b) => {
            const P = fromAxisAngle(u, R(a)), Q = fromAxisAngle(w, R(b));
            const commute = maxAbsDiff(multiply(P, Q), multiply(Q, P)) < 1e-9;
            const parallel = length3(cross(u, w)) < 1e-9;
            const trivial = length3(vec(P)) < 1e-9 || length3(vec(Q)) < 1e-9;
            if (parallel || trivial) expect(commute).toBe(true);
            if (length3(cross(vec(P), vec(Q))) > 1e-6) expect(commute).toBe(false);
          }),
        ),
    },
    {
      says: 'PQ and QP are the same rotation when PQ = -QP (§4: Q and -Q turn alike), and for unit quaternions that happens exactly when both are half-turns about perpendicular axes. With P = i and Q = j, PQ = k and QP = -k: the same half-turn about k',
      check: () => {
        const P = fromAxisAngle([1, 0, 0], R(180)), Q = fromAxisAngle([0, 1, 0], R(180));
        close(multiply(P, Q), [0, 0, 0, 1], 1e-15);
        close(multiply(Q, P), [0, 0, 0, -1], 1e-15);
        fc.assert(
          fc.property(axisArb, angleArb, axisArb, angleArb, (u, a, w, b) => {
            const p = fromAxisAngle(u, R(a)), q = fromAxisAngle(w, R(b));
            const anti = maxAbsDiff(multiply(p, q), negate(multiply(q, p))) < 1e-9;
            const halfTurns = Math.abs(p[0]) < 1e-9 && Math.abs(q[0]) < 1e-9 && Math.abs(dot3(vec(p), vec(q))) < 1e-9;
            expect(anti).toBe(halfTurns);
            expect(sameRotation(multiply(p, q), multiply(q, p), 1e-9)).toBe(anti || maxAbsDiff(multiply(p, q), multiply(q, p)) < 1e-9);
          }),
        );
      },
    },
    {
      says: 'With a quarter turn about k and a quarter turn about i, the nose ends along j in one pane and along k in the other.',
      check: () => {
        const P = fromAxisAngle([0, 0, 1], R(90)), Q = fromAxisAngle([1, 0, 0], R(90));
        close(rotateVector(multiply(P, Q), [1, 0, 0]), [0, 1, 0], 1e-15);
        close(rotateVector(multiply(Q, P), [1, 0, 0]), [0, 0, 1], 1e-15);
      },
    },
    {
      says: 'The two readings agree because turning by Q\'s angle about the moved axis P\\,\\hat u_Q\\,P^{*} is the quaternion P\\,Q\\,P^{*}, and (P\\,Q\\,P^{*})\\,P = PQ.',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, axisArb, angleArb, (P, u, b) => {
            const Q = fromAxisAngle(u, R(b));
            close(fromAxisAngle(rotateVector(P, u), R(b)), multiply(multiply(P, Q), conjugate(P)), 1e-11);
            close(multiply(multiply(multiply(P, Q), conjugate(P)), P), multiply(P, Q), 1e-11);
          }),
        ),
    },
    {
      says: 'For slerp it is flat, at exactly the angle of the turn from A to B. nlerp follows the same path, but it is faster in the middle and slower at the ends.',
      check: () => {
        const A = fromEulerDeg(0, 0, 0), B = fromEulerDeg(120, 30, 0);
        const turn = radToDeg(2 * Math.acos(Math.min(1, Math.abs(multiply(conjugate(A), B)[0]))));
        const speed = (f: (t: number) => Quat, t: number): number => {
          const d = 1e-5;
          return radToDeg(2 * Math.asin(Math.min(1, length3(vec(multiply(conjugate(f(t)), f(t + d))))))) / d;
        };
        const s = (t: number): Quat => slerp(A, B, t), n = (t: number): Quat => nlerp(A, B, t);
        for (const t of [0, 0.25, 0.5, 0.75]) expect(speed(s, t)).toBeCloseTo(turn, 2);
        expect(speed(n, 0.5)).toBeGreaterThan(turn);
        expect(speed(n, 0)).toBeLessThan(turn);
        // The same path: every nlerp point is a slerp point (at another t).
        for (const t of [0.1, 0.4, 0.8]) {
          const q = n(t), along = 2 * Math.acos(Math.min(1, Math.abs(multiply(conjugate(A), q)[0])));
          expect(maxAbsDiff(q, slerp(A, B, radToDeg(along) / turn))).toBeLessThan(1e-9);
        }
      },
    },
    {
      says: 'When A\\cdot B < 0, the point -B is nearer to A than B is. slerp and nlerp then use -B, and turn the short way, by less than 180°.',
      check: () =>
        fc.assert(
          fc.property(unitQuatArb, unitQuatArb, real(0.01, 0.99), (A, B, t) => {
            const d = A[0] * B[0] + A[1] * B[1] + A[2] * B[2] + A[3] * B[3];
            fc.pre(d < -1e-3);
            const dist = (p: Quat, q: Quat): number => Math.hypot(...p.map((x, n) => x - q[n]!));
            expect(dist(A, negate(B))).toBeLessThan(dist(A, B));
            expect(sameRotation(slerp(A, B, 1), B, 1e-9)).toBe(true);
            // Along the short arc towards −B: the 4D angle walked by t is t times the angle from A to −B (< 90°).
            const omega = Math.acos(Math.min(1, -d)), s = slerp(A, B, t); // -d can round past 1 when A = -B
            const walked = Math.acos(Math.min(1, A[0] * s[0] + A[1] * s[1] + A[2] * s[2] + A[3] * s[3]));
            expect(walked).toBeCloseTo(t * omega, 6);
            expect(radToDeg(2 * omega)).toBeLessThan(180);
          }),
          // The edge a random run once found: B = -A exactly, where A·B rounds to just below -1.
          { examples: [[[0.7071067811865476, -0.408248290463863, 0.408248290463863, -0.408248290463863], [-0.7071067811865475, 0.4082482904638631, -0.4082482904638631, 0.4082482904638631], 0.01]] },
        ),
    },
    {
      says: 'from yaw 170° to yaw −170° they sweep 340° the long way, where 20° would do',
      check: () => {
        expect(Math.abs(-170 - 170)).toBe(340);
        expect(Math.abs(wrap(-170 - 170))).toBe(20);
      },
    },
    {
      says: 'p = \\frac{(q_1,\\ q_2,\\ q_3)}{1 + q_0}.',
      check: () => {
        // The quaternion 1 lands at the centre, ±i, ±j, ±k on the unit sphere.
        const p = (q: Quat): Vec3 => vec(q).map((x) => x / (1 + q[0])) as unknown as Vec3;
        close(p([1, 0, 0, 0]), [0, 0, 0]);
        for (const u of [[0, 1, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]] as Quat[]) expect(length3(p(u))).toBe(1);
      },
    },
    {
      says: 'q = \\cos\\tfrac{\\theta}{2} + \\hat u\\,\\sin\\tfrac{\\theta}{2} \\;\\longmapsto\\; p = \\hat u\\,\\tan\\tfrac{\\theta}{4}.',
      check: () =>
        fc.assert(
          fc.property(axisArb, real(-359, 359), (u, t) => {
            const q = fromAxisAngle(u, R(t));
            close(vec(q).map((x) => x / (1 + q[0])), u.map((x) => x * Math.tan(R(t) / 4)), 1e-9 * (1 + Math.abs(Math.tan(R(t) / 4))));
          }),
        ),
    },
    {
      says: 'At 0° the point is at the centre. At 180° it reaches the unit sphere. Near 360° it runs away: at 359° it is 229 units out. At 360° exactly, q = -1, which goes to infinity.',
      check: () => {
        expect(Math.tan(0)).toBe(0);
        expect(Math.tan(R(180) / 4)).toBeCloseTo(1, 15);
        expect(Math.round(Math.tan(R(359) / 4))).toBe(229);
        // The demo's own distance, as its readout shows it.
        expect(Math.round(projectedDistance(359)!)).toBe(229);
        expect(projectedDistance(360)).toBeNull();
        close(fromAxisAngle([0, 0, 1], R(360)), [-1, 0, 0, 0], 1e-15);
      },
    },
    {
      says: 'Then it comes back from the opposite side, and at 720° it is home again. A full turn, 360°, moves nothing, yet its quaternion is -1, not 1.',
      check: () => {
        expect(Math.tan(R(361) / 4)).toBeLessThan(-100);
        close(fromAxisAngle([1, 2, 3], R(720)), [1, 0, 0, 0], 1e-15);
        fc.assert(fc.property(vecArb, (v) => close(rotateVector(fromAxisAngle([1, 2, 3], R(360)), v), v, 1e-12)));
      },
    },
    {
      says: 'The grey point marked -q is the other quaternion of the same rotation. It always lies on the other side of the centre, at distance 1/\\lvert p\\rvert.',
      check: () =>
        fc.assert(
          fc.property(axisArb, real(-350, 350).filter((t) => Math.abs(t) > 1), (u, t) => {
            const q = fromAxisAngle(u, R(t)), m = negate(q);
            const p = vec(q).map((x) => x / (1 + q[0])) as unknown as Vec3, pm = vec(m).map((x) => x / (1 + m[0])) as unknown as Vec3;
            expect(length3(pm)).toBeCloseTo(1 / length3(p), 6);
            expect(dot3(p, pm)).toBeLessThan(0);
          }),
        ),
    },
  ],
};

describe('the article’s claims, recomputed with src/math', () => {
  for (const [where, claims] of Object.entries(CLAIMS)) {
    describe(where, () => {
      for (const claim of claims) {
        it(claim.says.length > 90 ? `${claim.says.slice(0, 87)}…` : claim.says, () => {
          expect(TEXT.includes(claim.says), `the article no longer says: ${claim.says}`).toBe(true);
          claim.check();
        });
      }
    });
  }
});

/**
 * Numbers the article states that are not results of its mathematics, each with why: sizes of
 * matrices, counts of operations, dates, the paper's own figures and the demos' settings.
 */
const NOT_COMPUTED: readonly { says: string; why: string }[] = [
  { says: 'a single matrix–vector product (16 multiplications)', why: 'an operation count (4 × 4), not a value' },
  { says: 'four numbers instead of nine, 16 multiplications to compose two rotations instead of 27', why: 'operation counts of eq. 5 and of a 3×3 product' },
  { says: 'exists only in dimensions 1, 2, 4 and 8', why: 'Hurwitz’s theorem, cited, not computed' },
  { says: 'The paper’s Table 1 tries ij = ji = 1 on z_1 = 1 + 2i + 6j and z_2 = -4 + 3i + 7j.', why: 'the paper’s input; its results are claims above' },
  { says: 'The product is -20 - 5i - 17j.', why: 'repeats the product checked in the claim “Worked by hand …”' },
  { says: 'The product -20 - 5i - 17j and the other side, 41 \\cdot 74 = 3034, are right', why: 'repeats the numbers checked in the claim “Worked by hand …”' },
  { says: 'its references [8] and [10]', why: 'the paper’s reference numbers' },
  { says: 'That is why the preset “120° about (1, 1, 1)” above does not show it.', why: 'a preset’s parameters; the verdict is the claim before it' },
  { says: 'The preset “The misprint at work” (120° about (1, −1, 1))', why: 'a preset’s parameters; what it shows is the claim after it' },
  { says: 'About z the point went round the full 360^\\circ.', why: 'what the paper reports seeing' },
  { says: 'to within one step of 1/255 on every pixel', why: 'the tolerance of the browser test that checks it (tests/e2e/color-rotation.spec.ts)' },
  { says: "Set the pitch to 90°, the slider's right end.", why: 'an instruction; the lock at ±90° is a claim above (the slider’s range is checked in the claim on −90°)' },
  { says: 'Near the lock, at pitch 80° say, a small turn about the lost direction needs large, fast swings of yaw and roll.', why: 'an example of the claim with numbers below' },
  { says: 'The buttons turn it by 10° about one of the fixed world axes', why: 'the demo’s step (TURN_STEP, checked in the claim on the jumps)' },
  { says: 'so this works the same in every orientation, also at pitch 90°', why: 'restates the claim q ← r q, which holds for every q' },
  { says: 'memo of April 1963 (E-1344). During Apollo 11 in July 1969', why: 'history, with its source' },
  { says: 'with a dot at every 0.05 of t', why: 'how the demo draws, checked by its own tests' },
  { says: '(preset Across ±180°)', why: 'a preset’s name' },
];

/** Every number in the prose and the inline maths (not in display equations, not subscripts or powers). */
function statedNumbers(): { value: string; at: number }[] {
  const skip = uncountedRanges(TEXT);
  const found: { value: string; at: number }[] = [];
  for (const m of TEXT.matchAll(/(?<![\w.\\^_{])\d+(?:\.\d+)?(?![\w])/g)) {
    if (skip.some(([a, b]) => m.index >= a && m.index < b)) continue;
    const before = TEXT.slice(Math.max(0, m.index - 12), m.index);
    const after = TEXT.slice(m.index + m[0].length, m.index + m[0].length + 8);
    // 0, 1 and 2 are the coefficients and indices of every formula.
    if (/^[012]$/.test(m[0])) continue;
    // Names, not values: a section, equation, table or figure number (and ranges of them), a row or column, the 3-sphere.
    if (/(?:§|eq\.|Eq\.|eqs\.|Table|Fig\.|Figs\.|row|column)\s*(?:\d+–)?$/.test(before) || /^-sphere/.test(after)) continue;
    // Sizes: 3×3, 4\times 4, 600×400.
    if (/(?:×|\\times)\s*$/.test(before) || /^\s*(?:×|\\times)/.test(after)) continue;
    // Years (history, with its sources), where no arithmetic stands next to them.
    if (/^(?:1[6-9]\d\d|20\d\d)$/.test(m[0]) && !/[=+\-·]\s*$/.test(before) && !/^\s*[=+-]/.test(after)) continue;
    found.push({ value: m[0], at: m.index });
  }
  return found;
}

function covers(phrase: string, at: number): boolean {
  for (let from = TEXT.indexOf(phrase); from >= 0; from = TEXT.indexOf(phrase, from + 1)) {
    if (at >= from && at < from + phrase.length) return true;
  }
  return false;
}

describe('the claims table covers the article', () => {
  it('every number the article states is in a claim above, or listed with the reason it is not computed', () => {
    const phrases = [...Object.values(CLAIMS).flat().map((c) => c.says), ...NOT_COMPUTED.map((n) => n.says)];
    const uncovered = statedNumbers()
      .filter(({ at }) => !phrases.some((p) => covers(p, at)))
      .map(({ value, at }) => `${value} in “…${TEXT.slice(Math.max(0, at - 50), at + 30)}…”`);
    expect(uncovered, 'numbers stated without a claim').toEqual([]);
  });

  it('every reason for leaving a number out is still in the article', () => {
    for (const { says } of NOT_COMPUTED) expect(TEXT.includes(says), says).toBe(true);
  });
});
