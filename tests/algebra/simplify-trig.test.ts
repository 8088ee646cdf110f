import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import {
  ONE,
  PI,
  add,
  cos,
  div,
  equals,
  int,
  isOne,
  mul,
  pow,
  simplifyTrig,
  sin,
  sub,
  symbol,
  termCount,
  toInfix,
  toNumber,
} from '../../src/algebra';
import { SYMBOL_VALUES, polynomialScalar } from './arbitraries';

const theta = symbol('θ');
const a = symbol('a');
const b = symbol('b');
const sq = (x: Scalar): Scalar => mul(x, x);

describe('simplifyTrig: sin²u + cos²u = 1 where it shortens', () => {
  it.each([
    ['θ', theta],
    ['θ/2', div(theta, int(2))],
    ['a + b', add(a, b)],
    ['π/8', div(PI, int(8))],
    ['2θ', mul(int(2), theta)],
  ])('sin²u + cos²u = 1 for u = %s', (_, u) => {
    expect(isOne(simplifyTrig(add(sq(sin(u)), sq(cos(u)))))).toBe(true);
  });

  it('a·sin²θ + a·cos²θ = a, 2 − sin²θ − cos²θ = 1, (sin²θ + cos²θ)² = 1', () => {
    expect(toInfix(simplifyTrig(add(mul(a, sq(sin(theta))), mul(a, sq(cos(theta))))))).toBe('a');
    expect(toInfix(simplifyTrig(sub(sub(int(2), sq(sin(theta))), sq(cos(theta)))))).toBe('1');
    expect(toInfix(simplifyTrig(pow(add(sq(sin(theta)), sq(cos(theta))), 2)))).toBe('1');
  });

  it('keeps the original when no form is shorter: cos²θ, cos a·cos b, a·cos²θ + b·sin²θ stay', () => {
    for (const x of [
      sq(cos(theta)),
      mul(cos(a), cos(b)),
      add(mul(a, sq(cos(theta))), mul(b, sq(sin(theta)))),
      sub(ONE, mul(a, sq(sin(theta)))),
    ])
      expect(simplifyTrig(x)).toBe(x);
  });

  it('rewrites in a denominator too: a/(sin²θ + cos²θ + b) = a/(b + 1)', () => {
    const x = div(a, add(add(sq(sin(theta)), sq(cos(theta))), b));
    expect(toInfix(simplifyTrig(x))).toBe('a/(b + 1)');
  });

  it('p·(sin²φ + cos²φ) simplifies like p, never gets longer, and keeps the value', () => {
    const phi = symbol('φ');
    const identity = add(sq(sin(phi)), sq(cos(phi)));
    fc.assert(
      fc.property(polynomialScalar, (p) => {
        const x = mul(p, identity);
        const s = simplifyTrig(x);
        expect(equals(s, simplifyTrig(p))).toBe(true);
        expect(termCount(simplifyTrig(p))).toBeLessThanOrEqual(termCount(p));
        const values = { ...SYMBOL_VALUES, φ: 1.1 };
        expect(toNumber(s, values)!).toBeCloseTo(toNumber(x, values)!, 8);
      }),
      { numRuns: 80 },
    );
  });
});
