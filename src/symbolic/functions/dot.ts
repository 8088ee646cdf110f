// dot(a, b): the dot product, of 3-vectors (x x' + y y' + z z') or of quaternions as 4-vectors.
import { dot4, vDot } from '../evaluate/quaternion-exact';
import { scalarValue } from '../evaluate/value';
import { requireQuat, requireVector } from '../evaluate/value-ops';
import { argSpan, defineFunction } from './define';

export const dot = defineFunction({
  name: 'dot',
  args: ['value', 'value'],
  evaluate: ([a, b], call) => {
    const [sa, sb] = [argSpan(call, 0), argSpan(call, 1)];
    if (a.kind === 'quaternion' || b.kind === 'quaternion')
      return scalarValue(dot4(requireQuat(a, sa, 'dot'), requireQuat(b, sb, 'dot')));
    return scalarValue(vDot(requireVector(a, sa, 'dot'), requireVector(b, sb, 'dot')));
  },
});
