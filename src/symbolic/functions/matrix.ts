// matrix(q): the 3×3 matrix of the rotation p ↦ q·p·q⁻¹ (paper §3.4).
import { evalFail } from '../evaluate/eval-error';
import { qIsZero } from '../evaluate/quaternion-exact';
import { rotationMatrix } from '../evaluate/rotation-matrix';
import { matrixValue } from '../evaluate/value';
import { deriveMatrix } from '../derive/matrix';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const matrix = defineFunction({
  name: 'matrix',
  args: ['quaternion'],
  evaluate: ([q], call) => {
    if (qIsZero(q)) throw evalFail('inverse-of-zero', call);
    return matrixValue(rotationMatrix(q));
  },
  derivation: derivationRule(
    { de: 'Rotationsmatrix', en: 'Rotation matrix' },
    callOf('matrix'),
    deriveMatrix,
  ),
});
