// The paper's Euler matrix M = Rx(γ)·Ry(β)·Rz(α) (§3.4) from the elementary rotations about the
// coordinate axes (right-handed, column vectors: M v applies Rz(α) first, then Ry(β), then Rx(γ)).
import type { Scalar } from '../../algebra';
import { ONE, ZERO, cos, neg, sin } from '../../algebra';
import { matrixProduct } from './value-ops';

export type Axis = 'x' | 'y' | 'z';

/** R_axis(t): Rx = [[1,0,0],[0,c,−s],[0,s,c]], Ry = [[c,0,s],[0,1,0],[−s,0,c]], Rz = [[c,−s,0],[s,c,0],[0,0,1]]. */
export function axisRotation(axis: Axis, angle: Scalar): Scalar[][] {
  const c = cos(angle);
  const s = sin(angle);
  switch (axis) {
    case 'x':
      return [
        [ONE, ZERO, ZERO],
        [ZERO, c, neg(s)],
        [ZERO, s, c],
      ];
    case 'y':
      return [
        [c, ZERO, s],
        [ZERO, ONE, ZERO],
        [neg(s), ZERO, c],
      ];
    case 'z':
      return [
        [c, neg(s), ZERO],
        [s, c, ZERO],
        [ZERO, ZERO, ONE],
      ];
  }
}

/** M = Rx(γ)·Ry(β)·Rz(α). */
export function eulerMatrix(alpha: Scalar, beta: Scalar, gamma: Scalar): Scalar[][] {
  return matrixProduct(
    axisRotation('x', gamma),
    matrixProduct(axisRotation('y', beta), axisRotation('z', alpha)),
  );
}
