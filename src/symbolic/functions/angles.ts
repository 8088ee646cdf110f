// angles(q): the paper's Euler angles (α, β, γ) of the rotation of q, M = Rx(γ)·Ry(β)·Rz(α) (§3.4),
// as a vector in radians; the way back from euler(α, β, γ). Gimbal lock (β = ±90°): γ = 0.
import { anglesOf } from '../evaluate/quaternion-angles';
import { vectorValue } from '../evaluate/value';
import { deriveAngles } from '../derive/angles';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const angles = defineFunction({
  name: 'angles',
  aliases: ['eulerangles', 'toeuler'],
  args: ['quaternion'],
  evaluate: ([q], call) => {
    const { alpha, beta, gamma } = anglesOf(q, call.args[0]!).angles;
    return vectorValue(alpha, beta, gamma);
  },
  derivation: derivationRule(
    { de: 'Euler-Winkel einer Quaternion', en: 'Euler angles of a quaternion' },
    callOf('angles'),
    deriveAngles,
  ),
});
