// polar(q): q itself, worked out as ‖q‖(cos θ + n̂ sin θ) (paper §3.1).
import { fromQuat } from '../evaluate/value-ops';
import { derivePolar } from '../derive/polar';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const polar = defineFunction({
  name: 'polar',
  args: ['quaternion'],
  evaluate: ([q]) => fromQuat(q),
  derivation: derivationRule({ de: 'Polarform', en: 'Polar form' }, callOf('polar'), derivePolar),
});
