// log(q) = ln‖q‖ + arccos(s/‖q‖)·v/|v|, the inverse of exp on angles in [0, π]; ln x for a scalar.
import { ZERO, isZero, ln } from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from '../evaluate/eval-error';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { fromParts, qIsZero, quat4, vScale } from '../evaluate/quaternion-exact';
import { polarParts } from '../evaluate/rotation-formulas';
import { scalarValue } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { argSpan, defineFunction } from './define';

export function quaternionLog(q: Quat4, span: Span): Quat4 {
  if (qIsZero(q)) throw evalFail('log-undefined', span);
  const { norm, angle, axis } = polarParts(q, span);
  if (axis === null) {
    if (!isZero(angle)) throw evalFail('log-undefined', span); // a negative real: the axis is not determined
    return quat4(ln(norm), ZERO, ZERO, ZERO);
  }
  return fromParts(ln(norm), vScale(axis, angle));
}

export const log = defineFunction({
  name: 'log',
  aliases: ['ln'],
  args: ['value'],
  evaluate: ([v], call) =>
    v.kind === 'scalar'
      ? scalarValue(ln(v.value))
      : fromQuat(quaternionLog(requireQuat(v, argSpan(call, 0), 'log'), call)),
});
