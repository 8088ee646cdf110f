// The algebra carries the paper's worked examples exactly (the expected values recomputed by hand).
import { describe, expect, it } from 'vitest';
import type { Scalar } from '../../src/algebra';
import {
  add,
  cos,
  equals,
  fromDecimalString,
  fromDegrees,
  fromRational,
  int,
  mul,
  neg,
  sin,
  sqrtOf,
  symbol,
  toInfix,
  simplifyTrig,
  isOne,
} from '../../src/algebra';
import type { Quat } from './quaternion-helper';
import { quatMul } from './quaternion-helper';

const quat = (...xs: (number | Scalar)[]): Quat =>
  xs.map((x) => (typeof x === 'number' ? int(x) : x)) as unknown as Quat;

describe('paper examples through exact scalars', () => {
  it('§2.3: [1, (0, 1, 1)]·[1, (1, 0, 0)] = [1, (1, 1, 0)]', () => {
    // by hand: (1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + j − k + k + j = 1 + i + 2j
    // (the paper drops one j and prints [1, (1, 1, 0)])
    const r = quatMul(quat(1, 0, 1, 1), quat(1, 1, 0, 0));
    expect(r.map(toInfix)).toEqual(['1', '1', '2', '0']);
  });

  it('§3.3: (cos 30° − 0,5k)(2j + 6k)(cos 30° + 0,5k) = √3 i + j + 6k exactly', () => {
    // by hand: a rotation of (0, 2, 6) by 60° about −z gives (2 sin 60°, 2 cos 60°, 6) = (√3, 1, 6)
    const c30 = cos(fromDegrees(int(30)));
    const half = fromRational(fromDecimalString('0,5'));
    const q = quat(c30, 0, 0, neg(half));
    const qConj = quat(c30, 0, 0, half);
    const r = quatMul(quatMul(q, quat(0, 0, 2, 6)), qConj);
    expect(equals(r[0], int(0))).toBe(true);
    expect(equals(r[1], sqrtOf(3))).toBe(true);
    expect(r.slice(2).map(toInfix)).toEqual(['1', '6']);
  });

  it('a unit quaternion cos(θ/2) + sin(θ/2)·k times its conjugate is 1 after simplifyTrig', () => {
    const half = mul(symbol('θ'), fromRational({ num: 1n, den: 2n }));
    const q = quat(cos(half), 0, 0, sin(half));
    const r = quatMul(q, quat(cos(half), 0, 0, neg(sin(half))));
    expect(isOne(simplifyTrig(r[0]))).toBe(true);
    expect(r.slice(1).map(toInfix)).toEqual(['0', '0', '0']);
    expect(toInfix(add(r[0], int(0)))).toBe('cos(θ/2)^2 + sin(θ/2)^2');
  });
});
