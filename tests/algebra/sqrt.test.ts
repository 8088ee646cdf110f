import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  add,
  div,
  equals,
  int,
  mul,
  neg,
  pow,
  rat,
  ratio,
  sqrt,
  sqrtOf,
  symbol,
  toInfix,
  toNumber,
  SQRT_TRIAL_DIVISION_LIMIT,
} from '../../src/algebra';
import { isqrt, squareDecomposition } from '../../src/algebra/number/integer-roots';

describe('square roots of rationals in normal form', () => {
  // expected forms worked by hand: 12 = 2²·3, 2·6 = 12, 1/√2 = √2/(√2·√2), 1/3 = 3/9, 72 = 6²·2
  it.each([
    ['√12', () => sqrtOf(12), '2*sqrt(3)'],
    ['√2·√6', () => mul(sqrtOf(2), sqrtOf(6)), '2*sqrt(3)'],
    ['1/√2', () => div(int(1), sqrtOf(2)), 'sqrt(2)/2'],
    ['√(1/3)', () => sqrtOf(rat(1, 3)), 'sqrt(3)/3'],
    ['√(1/2)', () => sqrt(ratio(1, 2)), 'sqrt(2)/2'],
    ['√72', () => sqrtOf(72), '6*sqrt(2)'],
    ['√(9/4)', () => sqrtOf(rat(9, 4)), '3/2'],
    ['√0', () => sqrtOf(0), '0'],
    ['√1', () => sqrtOf(1), '1'],
    ['√40 (paper §3.3)', () => sqrtOf(40), '2*sqrt(10)'],
    ['√3·√3', () => mul(sqrtOf(3), sqrtOf(3)), '3'],
    ['√6/√3', () => div(sqrtOf(6), sqrtOf(3)), 'sqrt(2)'],
    ['√(2/3)', () => sqrtOf(rat(2, 3)), 'sqrt(6)/3'],
    ['1/(1 + √2)', () => div(int(1), add(int(1), sqrtOf(2))), '-1 + sqrt(2)'],
    ['(√6 + √2)²', () => pow(add(sqrtOf(6), sqrtOf(2)), 2), '8 + 4*sqrt(3)'],
  ])('%s', (_, make, expected) => {
    expect(toInfix(make())).toBe(expected);
  });

  it('√(−4) is sqrt-of-negative', () => {
    expect(() => sqrtOf(-4)).toThrow(expect.objectContaining({ code: 'sqrt-of-negative' }));
    expect(() => sqrt(int(-4))).toThrow(expect.objectContaining({ code: 'sqrt-of-negative' }));
    // no symbol, clearly negative decimal value
    expect(() => sqrt(add(sqrtOf(2), int(-3)))).toThrow(
      expect.objectContaining({ code: 'sqrt-of-negative' }),
    );
  });

  it('(√n)² = n and √n ≥ 0 for random rationals', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 100000 }), fc.integer({ min: 1, max: 1000 }), (p, q) => {
        const r = sqrtOf(rat(p, q));
        expect(equals(mul(r, r), ratio(p, q))).toBe(true);
        expect(toNumber(r)!).toBeCloseTo(Math.sqrt(p / q), 9);
      }),
    );
  });
});

describe('integer square decomposition', () => {
  it('n = k²·r with r squarefree, against a brute-force check', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 200000 }), (n) => {
        const { outside, inside } = squareDecomposition(BigInt(n));
        expect(outside * outside * inside).toBe(BigInt(n));
        for (let d = 2n; d * d <= inside; d++) expect(inside % (d * d)).not.toBe(0n);
      }),
    );
  });

  it('takes a perfect-square cofactor beyond the trial-division limit out of the root', () => {
    const p = 1_000_003n; // prime, above the limit
    expect(BigInt(SQRT_TRIAL_DIVISION_LIMIT) < p).toBe(true);
    expect(squareDecomposition(p * p * 6n)).toEqual({ outside: p, inside: 6n });
    expect(squareDecomposition(p * 5n)).toEqual({ outside: 1n, inside: p * 5n });
  });

  it('is fast for a huge radicand (trial division is bounded)', () => {
    const huge = 10n ** 900n + 7n;
    const start = performance.now();
    const { outside, inside } = squareDecomposition(huge);
    expect(outside * outside * inside).toBe(huge);
    expect(performance.now() - start).toBeLessThan(2000);
  });

  it('isqrt(n) is ⌊√n⌋ (r² ≤ n < (r + 1)²), small and huge', () => {
    const check = (n: bigint): void => {
      const r = isqrt(n);
      expect(r * r <= n && (r + 1n) * (r + 1n) > n).toBe(true);
    };
    for (const n of [0n, 1n, 2n, 3n, 4n, 15n, 16n, 17n, 10n ** 40n, 10n ** 40n - 1n, 2n ** 127n, 10n ** 900n])
      check(n);
    fc.assert(fc.property(fc.bigInt({ min: 0n, max: 2n ** 2100n }), check));
  });
});

describe('square roots of symbolic values', () => {
  const a = symbol('a');
  const b = symbol('b');
  it('keeps √(a² + b²) as an atom whose square is the radicand', () => {
    const u = add(mul(a, a), mul(b, b));
    const r = sqrt(u);
    expect(toInfix(r)).toBe('sqrt(a^2 + b^2)');
    expect(equals(mul(r, r), u)).toBe(true);
  });

  it('takes the rational content out: √(4a² + 4b²) = 2√(a² + b²), √(a/2) = √2·√a/2', () => {
    expect(toInfix(sqrt(add(mul(int(4), mul(a, a)), mul(int(4), mul(b, b)))))).toBe('2*sqrt(a^2 + b^2)');
    expect(toInfix(sqrt(div(a, int(2))))).toBe('sqrt(2)*sqrt(a)/2');
  });

  it('1/√u is rationalized: √u/u', () => {
    const u = add(mul(a, a), int(1));
    expect(toInfix(div(int(1), sqrt(u)))).toBe('sqrt(a^2 + 1)/(a^2 + 1)');
    expect(toInfix(div(int(1), sqrt(a)))).toBe('sqrt(a)/a');
  });

  it('moves a polynomial denominator out of the root: √(1/(a² + 1)) = √(a² + 1)/(a² + 1)', () => {
    const u = add(mul(a, a), int(1));
    expect(equals(sqrt(div(int(1), u)), div(sqrt(u), u))).toBe(true);
  });

  it('√(−a) is allowed (a may be negative); its square is −a', () => {
    expect(equals(pow(sqrt(neg(a)), 2), neg(a))).toBe(true);
  });
});
