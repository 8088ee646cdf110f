// The rotation matrix of q·p·q⁻¹ (paper §3.4). For q = [s, (x, y, z)] and p = [0, (u, v, w)],
// expanding q·p·q* and collecting the coefficients of u, v, w (derive-matrix.ts does this step by
// step) gives the columns of
//   ( s²+x²−y²−z²   2(xy − sz)     2(xz + sy)  )
//   ( 2(xy + sz)    s²−x²+y²−z²    2(yz − sx)  )
//   ( 2(xz − sy)    2(yz + sx)     s²−x²−y²+z² )
// and q⁻¹ = q*/‖q‖² divides it by ‖q‖². For a unit quaternion s² = 1 − x² − y² − z² turns the
// diagonal into 1 − 2(y² + z²), 1 − 2(x² + z²), 1 − 2(x² + y²), the paper's form (whose entry in
// row 1, column 3 is misprinted as s(xz − sy)).
import type { Scalar } from '../../algebra';
import { add, div, int, mul, simplifyTrig, sub, sum } from '../../algebra';
import type { Quat4 } from './quaternion-exact';
import { qNormSq } from './quaternion-exact';

const two = int(2);

/** The matrix of p ↦ q·p·q* (not divided by ‖q‖²). */
export function conjugationMatrix({ s, x, y, z }: Quat4): Scalar[][] {
  const sq = (a: Scalar): Scalar => mul(a, a);
  const twice = (a: Scalar, b: Scalar, c: Scalar, d: Scalar, plus: boolean): Scalar =>
    mul(two, (plus ? add : sub)(mul(a, b), mul(c, d)));
  return [
    [
      sum([sq(s), sq(x), mul(int(-1), sq(y)), mul(int(-1), sq(z))]),
      twice(x, y, s, z, false),
      twice(x, z, s, y, true),
    ],
    [
      twice(x, y, s, z, true),
      sum([sq(s), mul(int(-1), sq(x)), sq(y), mul(int(-1), sq(z))]),
      twice(y, z, s, x, false),
    ],
    [
      twice(x, z, s, y, false),
      twice(y, z, s, x, true),
      sum([sq(s), mul(int(-1), sq(x)), mul(int(-1), sq(y)), sq(z)]),
    ],
  ];
}

/**
 * The matrix of p ↦ q·p·q⁻¹ for q ≠ 0 (throws 'division-by-zero' for q = 0), with sin²u + cos²u = 1
 * applied to each entry where it shortens it (cos²(θ/2) + sin²(θ/2) on the axis of rot(n, θ) is 1).
 */
export function rotationMatrix(q: Quat4): Scalar[][] {
  const n = qNormSq(q);
  return conjugationMatrix(q).map((row) => row.map((e) => simplifyTrig(div(e, n))));
}
