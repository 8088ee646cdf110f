// The quaternion exponential and logarithm (shared by the functions exp and log and their
// derivations). exp(q) = eˢ·(cos|v| + sin|v|·v/|v|): the series of e^q, with v² = −|v|². Where
// |v|² = v·v is the square of an expression L (θ² for v = θ·n̂, a² for v = a·i), L is used instead
// of |v| = √(L²) = ±L: cos is even and so is sin(x)/x, so cos|v| = cos L and sin|v|/|v| = sin L/L
// whatever the sign of L, and exp(θ·n̂) reads cos θ + n̂ sin θ.
// log(q) = ln‖q‖ + arccos(s/‖q‖)·v/|v|, the inverse of exp on angles in [0, π].
import type { Scalar } from '../../algebra';
import { ZERO, cos, div, exp as expOf, isZero, ln, sin, sqrt, squareRootUpToSign } from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import type { Quat4 } from './quaternion-exact';
import { fromParts, qIsZero, qScale, quat4, vDot, vScale, vectorPart } from './quaternion-exact';
import { polarParts } from './rotation-formulas';

/** The angle of exp(s + v): L with L² = v·v where there is one, else |v| = √(v·v). */
export function expAngle(q: Quat4): Scalar {
  const v = vectorPart(q);
  const vSq = vDot(v, v);
  return squareRootUpToSign(vSq) ?? sqrt(vSq);
}

export function quaternionExp(q: Quat4): Quat4 {
  const es = expOf(q.s);
  const v = vectorPart(q);
  if (isZero(vDot(v, v))) return quat4(es, ZERO, ZERO, ZERO);
  const angle = expAngle(q);
  return qScale(fromParts(cos(angle), vScale(v, div(sin(angle), angle))), es);
}

export function quaternionLog(q: Quat4, span: Span): Quat4 {
  if (qIsZero(q)) throw evalFail('log-undefined', span);
  const { norm, angle, axis } = polarParts(q, span);
  if (axis === null) {
    if (!isZero(angle)) throw evalFail('log-undefined', span); // a negative real: the axis is not determined
    return quat4(ln(norm), ZERO, ZERO, ZERO);
  }
  return fromParts(ln(norm), vScale(axis, angle));
}
