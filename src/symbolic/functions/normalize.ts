// normalize(q) = q/‖q‖, the unit quaternion in the direction of q.
import { normalizeValue } from '../evaluate/value-ops';
import { defineFunction } from './define';

export const normalize = defineFunction({
  name: 'normalize',
  aliases: ['normalise', 'unit'],
  args: ['value'],
  evaluate: ([q], call) => normalizeValue(q, call),
});
