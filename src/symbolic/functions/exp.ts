// exp(q) = eˢ·(cos|v| + n̂ sin|v|) for a quaternion (evaluate/exp-log.ts), e^x for a scalar.
import { exp as expOf } from '../../algebra';
import { quaternionExp } from '../evaluate/exp-log';
import { scalarValue } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { derivationRule } from '../derive/rule';
import { deriveExp, quaternionArgument } from '../derive/exp';
import { argSpan, defineFunction } from './define';

export { quaternionExp } from '../evaluate/exp-log';

export const exp = defineFunction({
  name: 'exp',
  args: ['value'],
  evaluate: ([v], call) =>
    v.kind === 'scalar'
      ? scalarValue(expOf(v.value))
      : fromQuat(quaternionExp(requireQuat(v, argSpan(call, 0), 'exp'))),
  derivation: derivationRule(
    { de: 'Exponentialfunktion einer Quaternion', en: 'Exponential of a quaternion' },
    quaternionArgument('exp'),
    deriveExp,
  ),
});
