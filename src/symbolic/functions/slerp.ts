// slerp(a, b, t): spherical linear interpolation between the directions of a and b.
import type { Scalar } from '../../algebra';
import { ONE, arccos, cos, div, isZero, mul, simplifyTrig, sin, sqrt } from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from '../evaluate/eval-error';
import type { Quat4 } from '../evaluate/quaternion-exact';
import {
  dot4,
  fromParts,
  qConj,
  qIsZero,
  qMap,
  qMul,
  qNormSq,
  qScale,
  vScale,
  vectorPart,
} from '../evaluate/quaternion-exact';
import { fromQuat } from '../evaluate/value-ops';
import { defineFunction } from './define';

/**
 * slerp(a, b, t) = sin((1 − t)Ω)/sin Ω · â + sin(tΩ)/sin Ω · b̂ with cos Ω = â·b̂ (Shoemake 1985),
 * on the normalized inputs, along the great arc between them as given (no sign flip). Computed in
 * the equal form â·(â*·b̂)^t = â·(cos tΩ + n̂ sin tΩ), where â*·b̂ = cos Ω + n̂ sin Ω (its real part is
 * â·b̂): the weights sin((1 − t)Ω)/sin Ω are then never formed, so slerp(1, rot(k, 90°), 1/2) comes
 * out as cos 22.5° + sin 22.5°·k rather than (1 + √2)·sin 22.5° + sin 22.5°·k.
 */
export function quaternionSlerp(a: Quat4, b: Quat4, t: Scalar, span: Span): Quat4 {
  if (qIsZero(a) || qIsZero(b)) throw evalFail('zero-quaternion', span, { op: 'slerp' });
  const an = qScale(a, div(ONE, sqrt(qNormSq(a))));
  const bn = qScale(b, div(ONE, sqrt(qNormSq(b))));
  const cosOmega = dot4(an, bn);
  const omega = arccos(cosOmega);
  const sinOmega = sin(omega);
  if (isZero(sinOmega)) {
    if (isZero(omega)) return an;
    throw evalFail('slerp-opposite', span);
  }
  const axis = vScale(vectorPart(qMul(qConj(an), bn)), div(ONE, sinOmega));
  const tOmega = mul(t, omega);
  return qMap(qMul(an, fromParts(cos(tOmega), vScale(axis, sin(tOmega)))), simplifyTrig);
}

export const slerp = defineFunction({
  name: 'slerp',
  aliases: ['lerp'],
  args: ['quaternion', 'quaternion', 'scalar'],
  evaluate: ([a, b, t], call) => fromQuat(quaternionSlerp(a, b, t, call)),
});
