// The exact formulas of rotations shared by the functions and the derivations: the unit axis, the
// axis–angle quaternion and the polar form (paper §3.1 and §3.3).
import type { Scalar } from '../../algebra';
import { arccos, cos, div, int, isZero, sin, sqrt } from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import type { Quat4, Vec3 } from './quaternion-exact';
import { fromParts, qIsZero, qNormSq, vDot, vScale, vectorPart } from './quaternion-exact';

/** n̂ = a/|a| for a nonzero axis a. */
export function unitAxis(axis: Vec3, span: Span): Vec3 {
  const lengthSq = vDot(axis, axis);
  if (isZero(lengthSq)) throw evalFail('zero-axis', span);
  const length = sqrt(lengthSq);
  return [div(axis[0], length), div(axis[1], length), div(axis[2], length)];
}

/** rot(axis, θ) = [cos(θ/2), sin(θ/2)·n̂] (paper §3.3: the angle is halved). */
export function rotationQuaternion(axis: Vec3, angle: Scalar, span: Span): Quat4 {
  const n = unitAxis(axis, span);
  const half = div(angle, int(2));
  return fromParts(cos(half), vScale(n, sin(half)));
}

/** Polar form q = ‖q‖(cos θ + n̂ sin θ) (§3.1, corrected): θ = arccos(s/‖q‖) ∈ [0, π], n̂ = v/|v|. */
export interface PolarParts {
  readonly norm: Scalar;
  readonly angle: Scalar;
  /** null when v = 0 (any axis will do) */
  readonly axis: Vec3 | null;
}

export function polarParts(q: Quat4, span: Span): PolarParts {
  if (qIsZero(q)) throw evalFail('zero-quaternion', span, { op: 'polar' });
  const norm = sqrt(qNormSq(q));
  const angle = arccos(div(q.s, norm));
  const v = vectorPart(q);
  const vSq = vDot(v, v);
  if (isZero(vSq)) return { norm, angle, axis: null };
  const length = sqrt(vSq);
  return { norm, angle, axis: [div(v[0], length), div(v[1], length), div(v[2], length)] };
}
