// euler(α, β, γ): the paper's Euler matrix M = Rx(γ)·Ry(β)·Rz(α) (§4).
import { eulerMatrix } from '../evaluate/euler-matrix';
import { matrixValue } from '../evaluate/value';
import { deriveEuler } from '../derive/euler';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const euler = defineFunction({
  name: 'euler',
  args: ['scalar', 'scalar', 'scalar'],
  evaluate: ([alpha, beta, gamma]) => matrixValue(eulerMatrix(alpha, beta, gamma)),
  derivation: derivationRule({ de: 'Euler-Matrix', en: 'Euler matrix' }, callOf('euler'), deriveEuler),
});
