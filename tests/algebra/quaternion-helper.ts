// A minimal quaternion product over exact scalars, for tests and benchmarks of the algebra only
// (the engine's own quaternions live in src/symbolic).
import type { Scalar } from '../../src/algebra';
import { add, mul, sub } from '../../src/algebra';

export type Quat = readonly [Scalar, Scalar, Scalar, Scalar];

/** Hamilton product [s s' − v·v', s v' + s' v + v × v'] (paper §2.3), component by component. */
export function quatMul([a, b, c, d]: Quat, [e, f, g, h]: Quat): Quat {
  return [
    sub(sub(sub(mul(a, e), mul(b, f)), mul(c, g)), mul(d, h)),
    sub(add(add(mul(a, f), mul(b, e)), mul(c, h)), mul(d, g)),
    add(add(sub(mul(a, g), mul(b, h)), mul(c, e)), mul(d, f)),
    add(sub(add(mul(a, h), mul(b, g)), mul(c, f)), mul(d, e)),
  ];
}
