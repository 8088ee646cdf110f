// log(q) = ln‖q‖ + arccos(s/‖q‖)·v/|v| for a quaternion (evaluate/exp-log.ts); ln x for a scalar.
import { ln } from '../../algebra';
import { quaternionLog } from '../evaluate/exp-log';
import { scalarValue } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { derivationRule } from '../derive/rule';
import { quaternionArgument } from '../derive/exp';
import { deriveLog } from '../derive/log';
import { argSpan, defineFunction } from './define';

export { quaternionLog } from '../evaluate/exp-log';

export const log = defineFunction({
  name: 'log',
  aliases: ['ln'],
  args: ['value'],
  evaluate: ([v], call) =>
    v.kind === 'scalar'
      ? scalarValue(ln(v.value))
      : fromQuat(quaternionLog(requireQuat(v, argSpan(call, 0), 'log'), call)),
  derivation: derivationRule(
    { de: 'Logarithmus einer Quaternion', en: 'Logarithm of a quaternion' },
    quaternionArgument('log'),
    deriveLog,
  ),
});
