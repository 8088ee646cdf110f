// Speed of the exact algebra on what the engine does: quaternion products with fully symbolic
// components (16 scalar products and the sums), exact trig, printing.
import { bench, describe } from 'vitest';
import { quatMul } from './quaternion-helper';
import type { Quat } from './quaternion-helper';
import {
  add,
  cos,
  fromDegrees,
  int,
  mul,
  ratio,
  simplifyTrig,
  sin,
  sub,
  symbol,
  tan,
  toInfix,
  toLatex,
  div,
} from '../../src/algebra';

const q = (names: string): Quat => [...names].map(symbol) as unknown as Quat;
const q1 = q('abcd');
const q2 = q('efgh');
const q3 = q('ijkl');
const q4 = q('mnop');
const quarter: Quat = [cos(symbol('θ')), sin(symbol('θ')), int(0), int(0)];

describe('symbolic quaternion products', () => {
  bench('(a + bi + cj + dk)(e + fi + gj + hk)', () => {
    quatMul(q1, q2);
  });
  bench('product of four fully symbolic quaternions (256 terms per component)', () => {
    quatMul(quatMul(quatMul(q1, q2), q3), q4);
  });
  bench('q·p·q* with q = cos θ + i sin θ, then simplifyTrig', () => {
    const conj: Quat = [quarter[0], sub(int(0), quarter[1]), int(0), int(0)];
    quatMul(quatMul(quarter, q1), conj).map(simplifyTrig);
  });
});

describe('exact scalars', () => {
  bench('cos, sin, tan of 15°·k for k = −24 … 24', () => {
    for (let k = -24; k <= 24; k++) {
      const x = fromDegrees(int(15 * k));
      cos(x);
      sin(x);
      if (k % 6 !== 0 || k % 12 === 0) tan(x);
    }
  });
  bench('paper §3.3: (cos 30° − k/2)(2j + 6k)(cos 30° + k/2), exact', () => {
    const c30 = cos(fromDegrees(int(30)));
    const half = ratio(1, 2);
    const r: Quat = [c30, int(0), int(0), sub(int(0), half)];
    const p: Quat = [int(0), int(0), int(2), int(6)];
    const rc: Quat = [c30, int(0), int(0), half];
    quatMul(quatMul(r, p), rc);
  });
  bench('inverse of a symbolic quaternion component a/(a² + b² + c² + d²)', () => {
    const [a, b, c, d] = q1;
    div(a, add(add(mul(a, a), mul(b, b)), add(mul(c, c), mul(d, d))));
  });
});

describe('printing', () => {
  const product = quatMul(q1, q2);
  bench('toInfix and toLatex of a 4-term symbolic product component', () => {
    for (const c of product) {
      toInfix(c);
      toLatex(c);
    }
  });
});
