// Responsibility: the table of every math function that takes `out`, with random-argument generators, shared by
// aliasing.test.ts (out filled, out aliasing an input) and errors.test.ts (never a silent NaN).

import fc from 'fast-check';
import * as M from '../../../src/math/index.ts';
import { nonZeroQuatArb, nonZeroVec3Arb, real, unitQuatArb, vec3Arb } from './helpers.ts';

export type AnyFn = (...args: never[]) => unknown;
export interface Case {
  name: string;
  fn: AnyFn;
  /** Random arguments, without out. */
  args: fc.Arbitrary<unknown[]>;
  outLen: number;
  /** Indices of arguments with the same length as out (they may be passed as out). */
  alias: number[];
}

const q = unitQuatArb();
const g = nonZeroQuatArb();
const v = vec3Arb();
const nv = nonZeroVec3Arb();
const ang = real(-6, 6);
const mat = unitQuatArb().map((x) => M.toMatrix3(x));
const mat4 = fc.tuple(nonZeroVec3Arb(), ang).map(([a, t]) => M.axisAngleMatrix4(a, t));
const order = fc.constantFrom<M.EulerOrder>(...M.EULER_ORDERS);
const trip = fc.tuple(real(-9, 9), real(-9, 9), real(-9, 9));

export const cases: Case[] = [
  { name: 'quat', fn: M.quat, args: fc.tuple(real(-9, 9), real(-9, 9), real(-9, 9), real(-9, 9)), outLen: 4, alias: [] },
  { name: 'add', fn: M.add, args: fc.tuple(g, g), outLen: 4, alias: [0, 1] },
  { name: 'sub', fn: M.sub, args: fc.tuple(g, g), outLen: 4, alias: [0, 1] },
  { name: 'scale', fn: M.scale, args: fc.tuple(g, real(-9, 9)), outLen: 4, alias: [0] },
  { name: 'negate', fn: M.negate, args: fc.tuple(g), outLen: 4, alias: [0] },
  { name: 'multiply', fn: M.multiply, args: fc.tuple(g, g), outLen: 4, alias: [0, 1] },
  { name: 'conjugate', fn: M.conjugate, args: fc.tuple(g), outLen: 4, alias: [0] },
  { name: 'inverse', fn: M.inverse, args: fc.tuple(g), outLen: 4, alias: [0] },
  { name: 'normalize', fn: M.normalize, args: fc.tuple(g), outLen: 4, alias: [0] },
  { name: 'pure', fn: M.pure, args: fc.tuple(v), outLen: 4, alias: [] },
  { name: 'vectorPart', fn: M.vectorPart, args: fc.tuple(g), outLen: 3, alias: [] },
  { name: 'vec3', fn: M.vec3, args: fc.tuple(real(-9, 9), real(-9, 9), real(-9, 9)), outLen: 3, alias: [] },
  { name: 'add3', fn: M.add3, args: fc.tuple(v, v), outLen: 3, alias: [0, 1] },
  { name: 'sub3', fn: M.sub3, args: fc.tuple(v, v), outLen: 3, alias: [0, 1] },
  { name: 'scale3', fn: M.scale3, args: fc.tuple(v, real(-9, 9)), outLen: 3, alias: [0] },
  { name: 'negate3', fn: M.negate3, args: fc.tuple(v), outLen: 3, alias: [0] },
  { name: 'cross', fn: M.cross, args: fc.tuple(v, v), outLen: 3, alias: [0, 1] },
  { name: 'normalize3', fn: M.normalize3, args: fc.tuple(nv), outLen: 3, alias: [0] },
  { name: 'identity3', fn: M.identity3, args: fc.constant([]), outLen: 9, alias: [] },
  { name: 'transpose3', fn: M.transpose3, args: fc.tuple(mat), outLen: 9, alias: [0] },
  { name: 'multiplyMat3Vec3', fn: M.multiplyMat3Vec3, args: fc.tuple(mat, v), outLen: 3, alias: [1] },
  { name: 'multiplyMat3', fn: M.multiplyMat3, args: fc.tuple(mat, mat), outLen: 9, alias: [0, 1] },
  { name: 'mat3ToMat4', fn: M.mat3ToMat4, args: fc.tuple(mat), outLen: 16, alias: [] },
  { name: 'transpose4', fn: M.transpose4, args: fc.tuple(mat4), outLen: 16, alias: [0] },
  { name: 'fromAxisAngle', fn: M.fromAxisAngle, args: fc.tuple(nv, ang), outLen: 4, alias: [] },
  { name: 'sandwich', fn: M.sandwich, args: fc.tuple(g, v), outLen: 3, alias: [1] },
  { name: 'sandwichQuat', fn: M.sandwichQuat, args: fc.tuple(g, v), outLen: 4, alias: [0] },
  { name: 'rotateVector', fn: M.rotateVector, args: fc.tuple(q, v), outLen: 3, alias: [1] },
  { name: 'toMatrix3', fn: M.toMatrix3, args: fc.tuple(q), outLen: 9, alias: [] },
  { name: 'sandwichMatrix3', fn: M.sandwichMatrix3, args: fc.tuple(g), outLen: 9, alias: [] },
  { name: 'fromMatrix3', fn: M.fromMatrix3, args: fc.tuple(mat), outLen: 4, alias: [] },
  { name: 'axisAngleMatrix', fn: M.axisAngleMatrix, args: fc.tuple(nv, ang), outLen: 9, alias: [] },
  { name: 'axisAngleMatrix4', fn: M.axisAngleMatrix4, args: fc.tuple(nv, ang), outLen: 16, alias: [] },
  { name: 'slerp', fn: M.slerp, args: fc.tuple(q, q, real(0, 1)), outLen: 4, alias: [0, 1] },
  { name: 'nlerp', fn: M.nlerp, args: fc.tuple(q, q, real(0, 1)), outLen: 4, alias: [0, 1] },
  { name: 'fromEuler', fn: M.fromEuler, args: fc.tuple(v, order), outLen: 4, alias: [] },
  { name: 'toEuler', fn: M.toEuler, args: fc.tuple(q, order), outLen: 3, alias: [] },
  { name: 'tripletMultiply', fn: M.tripletMultiply, args: fc.tuple(trip, trip, fc.constantFrom(1, -1)), outLen: 3, alias: [0, 1] },
];

