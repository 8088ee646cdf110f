// Quaternion arithmetic on exact scalar components, the one place the Hamilton product is written
// out for the engine. q = [s, (x, y, z)] = s + ix + jy + kz (paper §2.1).
import type { Scalar } from '../../algebra';
import { ONE, ZERO, add, div, equals, isZero, mul, neg, simplifyTrig, sub, sum } from '../../algebra';

/** Components in the order s, x, y, z. */
export interface Quat4 {
  readonly s: Scalar;
  readonly x: Scalar;
  readonly y: Scalar;
  readonly z: Scalar;
}

export type Vec3 = readonly [Scalar, Scalar, Scalar];

export function quat4(s: Scalar, x: Scalar, y: Scalar, z: Scalar): Quat4 {
  return { s, x, y, z };
}

export const Q_ONE: Quat4 = quat4(ONE, ZERO, ZERO, ZERO);

export function vectorPart(q: Quat4): Vec3 {
  return [q.x, q.y, q.z];
}

export function fromParts(s: Scalar, v: Vec3): Quat4 {
  return quat4(s, v[0], v[1], v[2]);
}

export function qAdd(a: Quat4, b: Quat4): Quat4 {
  return quat4(add(a.s, b.s), add(a.x, b.x), add(a.y, b.y), add(a.z, b.z));
}

export function qSub(a: Quat4, b: Quat4): Quat4 {
  return quat4(sub(a.s, b.s), sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z));
}

export function qScale(q: Quat4, k: Scalar): Quat4 {
  return quat4(mul(q.s, k), mul(q.x, k), mul(q.y, k), mul(q.z, k));
}

/** q / k for a scalar k ≠ 0 (throws AlgebraError 'division-by-zero' otherwise). */
export function qDivScalar(q: Quat4, k: Scalar): Quat4 {
  return quat4(div(q.s, k), div(q.x, k), div(q.y, k), div(q.z, k));
}

export function qNeg(q: Quat4): Quat4 {
  return quat4(neg(q.s), neg(q.x), neg(q.y), neg(q.z));
}

/** q* = [s, −v] (paper §2.4). */
export function qConj(q: Quat4): Quat4 {
  return quat4(q.s, neg(q.x), neg(q.y), neg(q.z));
}

export function vDot(a: Vec3, b: Vec3): Scalar {
  return sum([mul(a[0], b[0]), mul(a[1], b[1]), mul(a[2], b[2])]);
}

/** a × b = (a_y b_z − a_z b_y, a_z b_x − a_x b_z, a_x b_y − a_y b_x). */
export function vCross(a: Vec3, b: Vec3): Vec3 {
  return [
    sub(mul(a[1], b[2]), mul(a[2], b[1])),
    sub(mul(a[2], b[0]), mul(a[0], b[2])),
    sub(mul(a[0], b[1]), mul(a[1], b[0])),
  ];
}

export function vAdd(a: Vec3, b: Vec3): Vec3 {
  return [add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2])];
}

export function vScale(a: Vec3, k: Scalar): Vec3 {
  return [mul(a[0], k), mul(a[1], k), mul(a[2], k)];
}

/**
 * The Hamilton product by the paper's formula (§2.3):
 * q·q' = [s s' − v·v', v × v' + s v' + s' v].
 */
export function qMul(a: Quat4, b: Quat4): Quat4 {
  const v = vectorPart(a);
  const w = vectorPart(b);
  const s = sub(mul(a.s, b.s), vDot(v, w));
  return fromParts(s, vAdd(vAdd(vCross(v, w), vScale(w, a.s)), vScale(v, b.s)));
}

/**
 * ‖q‖² = s² + x² + y² + z² (paper §2.5), with sin²u + cos²u = 1 applied where it shortens the sum, so
 * that ‖cos θ + k·sin θ‖² is 1 and the inverse (conjugate over ‖q‖²) of a rotation quaternion has no cos² + sin² denominator.
 */
export function qNormSq(q: Quat4): Scalar {
  return simplifyTrig(sum([mul(q.s, q.s), mul(q.x, q.x), mul(q.y, q.y), mul(q.z, q.z)]));
}

/** q⁻¹ = conj(q) / ‖q‖² (paper §2.6); throws 'division-by-zero' for q = 0. */
export function qInverse(q: Quat4): Quat4 {
  return qDivScalar(qConj(q), qNormSq(q));
}

export function qIsZero(q: Quat4): boolean {
  return isZero(q.s) && isZero(q.x) && isZero(q.y) && isZero(q.z);
}

export function qEquals(a: Quat4, b: Quat4): boolean {
  return equals(a.s, b.s) && equals(a.x, b.x) && equals(a.y, b.y) && equals(a.z, b.z);
}

export function qMap(q: Quat4, f: (s: Scalar) => Scalar): Quat4 {
  return quat4(f(q.s), f(q.x), f(q.y), f(q.z));
}

export function qComponents(q: Quat4): readonly [Scalar, Scalar, Scalar, Scalar] {
  return [q.s, q.x, q.y, q.z];
}

/** The 4D dot product a·b = s s' + x x' + y y' + z z'. */
export function dot4(a: Quat4, b: Quat4): Scalar {
  return sum([mul(a.s, b.s), mul(a.x, b.x), mul(a.y, b.y), mul(a.z, b.z)]);
}
