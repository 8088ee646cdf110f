import { describe, expect, it } from 'vitest';
import type { Scalar } from '../../src/algebra';
import {
  AlgebraError,
  MAX_DIGITS,
  MAX_EXPONENT,
  MAX_TERMS,
  MAX_TERM_PRODUCTS,
  add,
  div,
  int,
  mul,
  pow,
  sqrtOf,
  sum,
  symbol,
  termCount,
} from '../../src/algebra';

/** Σ of n distinct symbols s0 … s(n−1). */
function symbolSum(prefix: string, n: number): Scalar {
  return sum(Array.from({ length: n }, (_, i) => symbol(`${prefix}${i}`)));
}

function expectCode(f: () => unknown, code: string): void {
  const start = performance.now();
  try {
    f();
    expect.unreachable(`expected AlgebraError ${code}`);
  } catch (e) {
    expect(e).toBeInstanceOf(AlgebraError);
    expect((e as AlgebraError).code).toBe(code);
  }
  // a limit must stop the work early, not after it
  expect(performance.now() - start).toBeLessThan(3000);
}

describe('limits raise AlgebraError and never hang', () => {
  it('the limits are the documented constants', () => {
    expect([MAX_TERMS, MAX_EXPONENT, MAX_DIGITS]).toEqual([2000, 64, 1000]);
    expect(MAX_TERM_PRODUCTS).toBeGreaterThanOrEqual(MAX_TERMS);
  });

  it('a product whose term-count estimate is too large is refused before multiplying', () => {
    const x = symbolSum('x', 400);
    const y = symbolSum('y', 400); // 160 000 products > MAX_TERM_PRODUCTS
    expectCode(() => mul(x, y), 'too-many-terms');
  });

  it('a product that really has more than MAX_TERMS terms is refused while collecting', () => {
    const x = symbolSum('x', 60);
    const y = symbolSum('y', 60); // 3600 distinct terms, 3600 products (within the estimate)
    expectCode(() => mul(x, y), 'too-many-terms');
    expect(termCount(mul(symbolSum('x', 40), symbolSum('y', 40)))).toBe(1600);
  });

  it('(a + b + c + d)^64 is refused, not computed', () => {
    expectCode(() => pow(symbolSum('v', 4), 64), 'too-many-terms');
  });

  it('pow exponents beyond MAX_EXPONENT and non-integers are refused', () => {
    expectCode(() => pow(symbol('a'), MAX_EXPONENT + 1), 'exponent-too-large');
    expectCode(() => pow(symbol('a'), -(MAX_EXPONENT + 1)), 'exponent-too-large');
    expectCode(() => pow(symbol('a'), 1.5), 'exponent-not-integer');
    expect(termCount(pow(symbol('a'), MAX_EXPONENT))).toBe(1);
  });

  it('integers beyond MAX_DIGITS are refused', () => {
    expectCode(() => pow(int(10n ** 100n), 11), 'number-too-large');
    expectCode(() => pow(sqrtOf(10n ** 99n), 22), 'number-too-large');
    expectCode(() => div(int(1), pow(int(10n ** 100n), 11)), 'number-too-large');
  });

  it('an AlgebraError carries its code and parameters', () => {
    const e = new AlgebraError('too-many-terms', { limit: 2000 });
    expect(e.code).toBe('too-many-terms');
    expect(e.params).toEqual({ limit: 2000 });
    expect(e.message).toContain('2000');
  });

  it('a long sum is fine below the limit', () => {
    expect(termCount(add(symbolSum('x', 1000), symbolSum('y', 1000)))).toBe(2000);
  });
});
