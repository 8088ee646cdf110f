// exp(q) = eˢ·(cos|v| + sin|v|·v/|v|): the series of e^q, with v² = −|v|²; e^x for a scalar.
import { ZERO, cos, div, exp as expOf, isZero, sin, sqrt } from '../../algebra';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { fromParts, qScale, quat4, vDot, vScale, vectorPart } from '../evaluate/quaternion-exact';
import { scalarValue } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { argSpan, defineFunction } from './define';

export function quaternionExp(q: Quat4): Quat4 {
  const es = expOf(q.s);
  const v = vectorPart(q);
  const vSq = vDot(v, v);
  if (isZero(vSq)) return quat4(es, ZERO, ZERO, ZERO);
  const length = sqrt(vSq);
  return qScale(fromParts(cos(length), vScale(v, div(sin(length), length))), es);
}

export const exp = defineFunction({
  name: 'exp',
  args: ['value'],
  evaluate: ([v], call) =>
    v.kind === 'scalar'
      ? scalarValue(expOf(v.value))
      : fromQuat(quaternionExp(requireQuat(v, argSpan(call, 0), 'exp'))),
});
