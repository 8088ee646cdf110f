// quat(M): the unit quaternion of a rotation matrix, by Shepperd's method (the way back from
// matrix(q) and euler(α, β, γ)). M is a matrix value: matrix(q), euler(…), a variable, or the
// literal ((m₁₁, m₁₂, m₁₃), (m₂₁, m₂₂, m₂₃), (m₃₁, m₃₂, m₃₃)), row by row.
import { rotationMatrixArgument, shepperd } from '../evaluate/matrix-quaternion';
import { fromQuat } from '../evaluate/value-ops';
import { deriveQuat } from '../derive/quat';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction } from './define';

export const quat = defineFunction({
  name: 'quat',
  aliases: ['quaternion', 'frommatrix'],
  args: ['value'],
  evaluate: ([m], call) => fromQuat(shepperd(rotationMatrixArgument(m, call.args[0]!)).result),
  derivation: derivationRule(
    { de: 'Quaternion einer Drehmatrix (Shepperd)', en: 'Quaternion of a rotation matrix (Shepperd)' },
    callOf('quat'),
    deriveQuat,
  ),
});
