// Responsibility: the public entry point of the quaternion math module; pins its conventions and re-exports the API.
//
// Conventions (each one is proved by tests/unit/math/index.test.ts):
//  1. Quat = [q0, q1, q2, q3], scalar FIRST: exactly the paper's Q = q0 + q1 i + q2 j + q3 k (eq. 2).
//     (three.js and gl-matrix store [x, y, z, w], scalar last.)
//  2. multiply(p, q) is the Hamilton product PQ (eq. 5–6) with ij = k, jk = i, ki = j (eq. 4). As rotations,
//     PQ applies Q first, then P.
//  3. Rotations are active and right-handed: fromAxisAngle(axis, θ) = cos(θ/2) + u sin(θ/2) turns vectors
//     counter-clockwise by θ about u, seen from the tip of u (§4, with the paper's θ being our θ/2: ERRATA 5).
//     rotateVector(q, v) = vector part of Q (0 + v) Q*; Q* v Q turns the other way.
//  4. Vec3 = [x, y, z]. Mat3 = 9 numbers, Mat4 = 16 numbers, both ROW-major, acting on column vectors:
//     toMatrix3(q) · v = rotateVector(q, v). (three.js `elements` and WebGL are column-major: use transpose4.)
//  5. Angles are in radians everywhere (degToRad / radToDeg convert).
//  6. Euler order 'XYZ' = intrinsic X then Y then Z: q = qX(a) qY(b) qZ(c), R = Rx(a) Ry(b) Rz(c), the same as
//     THREE.Euler with the same order string. toEuler returns a, c ∈ (−π, π], middle b ∈ [−π/2, π/2], and c = 0
//     at gimbal lock. gimbalLock(q, order, tol = 1e-9) → { locked, closeness = |sin b| }.
//  7. toAxisAngle picks the sign with q0 ≥ 0, so angle ∈ [0, π]; the identity gives axis [1, 0, 0], angle 0.
//  8. equals(p, q, tol) compares components (absolute tol); sameRotation(p, q, tol) also accepts q = −p.
//  9. Every function returns a new value, or fills and returns an optional LAST `out` argument
//     (number[], Float64Array or Float32Array; see the *Out types). Inputs are read into locals first, so `out`
//     may alias an input: multiply(a, b, a) is correct.
// 10. Bad input (non-finite component, zero axis, zero quaternion to invert, unknown Euler order, wrong type)
//     throws a RangeError or TypeError whose message names the function, the argument and the value.
//     Cheap functions (add, toMatrix3, cross, …) check their result and diagnose the arguments only on failure.
//     Exception: the two hottest functions, multiply and rotateVector, are NOT validated (the check cost 10–20%
//     of their speed in bench/, against the targets); every constructor validates, so NaN cannot come in
//     through the API, but hand-written arrays reach them unchecked.
// 11. Preconditions not checked (for speed): rotateVector, toMatrix3 and rotateVectors expect unit quaternions
//     (slerp does check: it throws unless its result is unit within 1e-6); sandwich and sandwichMatrix3 accept
//     any quaternion and scale by N(Q)².

export type {
  Mat3, Mat3Out, Mat4, Mat4Out, MutableMat3, MutableQuat, MutableVec3, NumericOut,
  Quat, QuatOut, Triplet, TripletOut, Vec3, Vec3Out, VectorBuffer,
} from './types.ts';

export {
  IDENTITY, UNIT_I, UNIT_J, UNIT_K,
  quat, add, sub, scale, negate, multiply, dot, conjugate, normSquared, norm, inverse, normalize,
  pure, scalarPart, vectorPart, equals, sameRotation,
} from './quat.ts';

export {
  vec3, add3, sub3, scale3, negate3, dot3, cross, length3, normalize3, angle3, equals3, degToRad, radToDeg,
} from './vec3.ts';

export {
  identity3, transpose3, multiplyMat3Vec3, multiplyMat3, determinant3, mat3ToMat4, transpose4, maxAbsDiff,
} from './mat3.ts';

export type { AxisAngle, AxisAngleOut } from './rotation.ts';
export {
  fromAxisAngle, toAxisAngle, sandwich, sandwichQuat, rotateVector, toMatrix3, sandwichMatrix3, fromMatrix3,
  axisAngleMatrix, axisAngleMatrix4, ROTATION_MATRIX_TOLERANCE,
} from './rotation.ts';

export { slerp, nlerp } from './interpolation.ts';

export type { EulerOrder, GimbalLockInfo } from './euler.ts';
export { EULER_ORDERS, fromEuler, toEuler, gimbalLock } from './euler.ts';

export type { TripletIJ } from './triplet.ts';
export { tripletMultiply, tripletModulus, tripletModulusSquared, tripletAbs } from './triplet.ts';

export { rotateVectors, rotateVectorsMatrix } from './batch.ts';
export { composeNormalized } from './compose.ts';
