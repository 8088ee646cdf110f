/**
 * The one bridge between `src/math` (immutable quaternions [s, (x, y, z)], row-major matrices) and
 * three.js (mutable objects; `Quaternion(x, y, z, w)` with the scalar w LAST, `Matrix4.elements`
 * column-major, `Euler(x, y, z, order)` with angles stored per axis). Functions that write into a
 * three.js object take an optional target, so a 60 fps loop can reuse its objects.
 */
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { createMat4, fromEuler, fromMat3, quat, toEuler, toMat4To, vec3 } from '../math';
import type { FromMatrixResult, Mat3, Quat, TaitBryanSequence, Vec3 } from '../math';

/** three.js Euler orders; all six are intrinsic Tait–Bryan sequences (three's setFromEuler builds q₁·q₂·q₃). */
export type ThreeEulerOrder = TaitBryanSequence;

/** [s, (x, y, z)] → three.js Quaternion(x, y, z, w = s), written into `target`. */
export function toThreeQuaternion(q: Quat, target: Quaternion = new Quaternion()): Quaternion {
  return target.set(q.x, q.y, q.z, q.s);
}

/** three.js Quaternion(x, y, z, w) → [w, (x, y, z)]. */
export function fromThreeQuaternion(t: Quaternion): Quat {
  return quat(t.w, t.x, t.y, t.z);
}

/** Vec3 → three.js Vector3, written into `target`. */
export function toThreeVector3(v: Vec3, target: Vector3 = new Vector3()): Vector3 {
  return target.set(v.x, v.y, v.z);
}

/** three.js Vector3 → Vec3. */
export function fromThreeVector3(t: Vector3): Vec3 {
  return vec3(t.x, t.y, t.z);
}

/** toThreeMatrix4's row-major matrix, reused so that a per-frame call allocates nothing of ours. */
const matrixScratch = createMat4();

/**
 * The 4×4 rotation matrix of q into a three.js Matrix4. Our Mat4 is row-major, which is the
 * argument order of `Matrix4.set` (three stores it column-major in `elements`).
 */
export function toThreeMatrix4(q: Quat, target: Matrix4 = new Matrix4()): Matrix4 {
  return target.set(...toMat4To(matrixScratch, q));
}

/**
 * The rotation part (upper-left 3×3) of a three.js Matrix4 as a quaternion, via `fromMat3`
 * (Shepperd's method); a matrix with scale, shear or a reflection is reported, not accepted.
 * `elements` is column-major: entry (row r, column c) is elements[4c + r].
 */
export function fromThreeMatrix4(m: Matrix4, tolerance?: number): FromMatrixResult {
  const e = m.elements;
  const rows: Mat3 = [
    e[0], e[4], e[8],
    e[1], e[5], e[9],
    e[2], e[6], e[10],
  ]; // prettier-ignore
  return tolerance === undefined ? fromMat3(rows) : fromMat3(rows, tolerance);
}

/**
 * Euler angles of q for a three.js order, as a three.js Euler. three's orders are intrinsic
 * ('XYZ' = first about x, then about the turned y, then the turned z; q = qx·qy·qz) and three keeps
 * the angle about each axis in the field of that axis, whatever the order.
 */
export function toThreeEuler(q: Quat, order: ThreeEulerOrder = 'XYZ', target: Euler = new Euler()): Euler {
  const { angles } = toEuler(q, order, 'intrinsic');
  const byAxis = { X: 0, Y: 0, Z: 0 };
  byAxis[order[0] as 'X' | 'Y' | 'Z'] = angles[0];
  byAxis[order[1] as 'X' | 'Y' | 'Z'] = angles[1];
  byAxis[order[2] as 'X' | 'Y' | 'Z'] = angles[2];
  return target.set(byAxis.X, byAxis.Y, byAxis.Z, order);
}

/** A three.js Euler → quaternion, reading it as the intrinsic sequence named by its order. */
export function fromThreeEuler(e: Euler): Quat {
  const order = e.order;
  const angleOf = (axis: string) => (axis === 'X' ? e.x : axis === 'Y' ? e.y : e.z);
  return fromEuler({
    sequence: order,
    convention: 'intrinsic',
    angles: [angleOf(order[0]!), angleOf(order[1]!), angleOf(order[2]!)],
  });
}
