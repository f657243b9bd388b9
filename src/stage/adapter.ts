// The one place where src/math's tuples become three.js objects. Quat is scalar first
// [q0, q1, q2, q3]; three.js's Quaternion is (x, y, z, w) with the scalar last.
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { Mat3, Quat, Vec3 } from '../math/index.ts';

export function toVector3(v: Vec3, out = new Vector3()): Vector3 {
  return out.set(v[0], v[1], v[2]);
}

export function toQuaternion(q: Quat, out = new Quaternion()): Quaternion {
  return out.set(q[1], q[2], q[3], q[0]);
}

/** A row-major 3×3 rotation as a three.js Matrix4 (three's set() takes rows). */
export function toMatrix4(m: Mat3, out = new Matrix4()): Matrix4 {
  return out.set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
}
