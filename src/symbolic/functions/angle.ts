// angle(q): the rotation angle of q·p·q⁻¹, 2θ for q = ‖q‖[cos θ, n̂ sin θ].
import { int, mul } from '../../algebra';
import { polarParts } from '../evaluate/rotation-formulas';
import { scalarValue } from '../evaluate/value';
import { deriveAngle } from '../derive/angle';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const angle = defineFunction({
  name: 'angle',
  args: ['quaternion'],
  evaluate: ([q], call) => scalarValue(mul(int(2), polarParts(q, call).angle)),
  derivation: derivationRule({ de: 'Drehwinkel', en: 'Rotation angle' }, callOf('angle'), deriveAngle),
});
