// axis(q): the unit axis n̂ = v/|v| of the rotation q·p·q⁻¹.
import { isZero } from '../../algebra';
import { evalFail } from '../evaluate/eval-error';
import { vDot, vectorPart } from '../evaluate/quaternion-exact';
import { unitAxis } from '../evaluate/rotation-formulas';
import { vectorValue } from '../evaluate/value';
import { defineFunction } from './define';

export const axis = defineFunction({
  name: 'axis',
  args: ['quaternion'],
  evaluate: ([q], call) => {
    const v = vectorPart(q);
    if (isZero(vDot(v, v))) throw evalFail('zero-quaternion', call, { op: 'axis' });
    return vectorValue(...unitAxis(v, call));
  },
});
