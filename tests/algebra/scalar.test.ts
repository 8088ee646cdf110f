import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import {
  ONE,
  PI,
  ZERO,
  add,
  asRational,
  coefficientOf,
  cos,
  div,
  equals,
  freeSymbols,
  int,
  inverse,
  isNegativeLeading,
  isOne,
  isRational,
  isSum,
  isZero,
  mul,
  neg,
  pow,
  rat,
  ratio,
  sqrt,
  sqrtOf,
  sub,
  symbol,
  termCount,
  terms,
  toInfix,
  toNumber,
} from '../../src/algebra';
import { SYMBOL_VALUES, polynomialScalar, rationalScalar, unlessTooLarge } from './arbitraries';

const a = symbol('a');
const b = symbol('b');
const c = symbol('c');

function sameValue(x: Scalar, y: Scalar): void {
  expect(equals(x, y)).toBe(true);
  expect(toInfix(x)).toBe(toInfix(y));
}

describe('ring laws on random exact values (rationals, roots, symbols, π, trig and sqrt atoms)', () => {
  const params = { numRuns: 150 };
  it('addition is commutative and associative, 0 is neutral, x − x = 0', () => {
    fc.assert(
      fc.property(polynomialScalar, polynomialScalar, polynomialScalar, (x, y, z) => {
        sameValue(add(x, y), add(y, x));
        sameValue(add(add(x, y), z), add(x, add(y, z)));
        sameValue(add(x, ZERO), x);
        expect(isZero(sub(x, x))).toBe(true);
        expect(isZero(add(x, neg(x)))).toBe(true);
      }),
      params,
    );
  });

  it('multiplication is commutative and associative, 1 is neutral, and distributes over addition', () => {
    fc.assert(
      fc.property(polynomialScalar, polynomialScalar, polynomialScalar, (x, y, z) => {
        sameValue(mul(x, y), mul(y, x));
        sameValue(mul(mul(x, y), z), mul(x, mul(y, z)));
        sameValue(mul(x, ONE), x);
        sameValue(mul(x, add(y, z)), add(mul(x, y), mul(x, z)));
        sameValue(mul(neg(x), y), neg(mul(x, y)));
      }),
      params,
    );
  });

  it('x · x⁻¹ = 1 and x / x = 1 for nonzero x', () => {
    fc.assert(
      fc.property(polynomialScalar, (x) => {
        fc.pre(!isZero(x));
        const inv = unlessTooLarge(() => inverse(x));
        fc.pre(inv !== undefined);
        expect(isOne(mul(x, inv!))).toBe(true);
        expect(isOne(div(x, x))).toBe(true);
      }),
      params,
    );
  });

  it('(x · y) / y = x for nonzero y', () => {
    fc.assert(
      fc.property(polynomialScalar, polynomialScalar, (x, y) => {
        fc.pre(!isZero(y));
        const q = unlessTooLarge(() => div(mul(x, y), y));
        fc.pre(q !== undefined);
        sameValue(q!, x);
      }),
      params,
    );
  });

  it('toNumber is consistent with the operations', () => {
    const close = (u: number, v: number): void => {
      expect(Math.abs(u - v)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(u), Math.abs(v)));
    };
    fc.assert(
      fc.property(polynomialScalar, polynomialScalar, (x, y) => {
        const vx = toNumber(x, SYMBOL_VALUES)!;
        const vy = toNumber(y, SYMBOL_VALUES)!;
        close(toNumber(add(x, y), SYMBOL_VALUES)!, vx + vy);
        close(toNumber(mul(x, y), SYMBOL_VALUES)!, vx * vy);
        close(toNumber(sub(x, y), SYMBOL_VALUES)!, vx - vy);
        const q = isZero(y) ? undefined : unlessTooLarge(() => div(x, y));
        if (Math.abs(vy) > 1e-6 && q !== undefined) close(toNumber(q, SYMBOL_VALUES)!, vx / vy);
      }),
      params,
    );
  });

  it('pow agrees with repeated multiplication, and x^(−n) · x^n = 1', () => {
    fc.assert(
      fc.property(polynomialScalar, fc.integer({ min: 0, max: 4 }), (x, n) => {
        let expected = ONE;
        for (let i = 0; i < n; i++) expected = mul(expected, x);
        sameValue(pow(x, n), expected);
        const inv = isZero(x) ? undefined : unlessTooLarge(() => pow(x, -n));
        if (inv === undefined) return;
        // a quotient of large sums may reach the term limit when multiplied out: a limit, not a law
        const product = unlessTooLarge(() => mul(inv, pow(x, n)));
        if (product === undefined) return;
        // Without a multivariate gcd (src/algebra/README.md) a quotient of sums with square-root
        // atoms is not always cancelled to the literal 1; its value is still 1 (checked numerically).
        if (!isOne(product)) expect(toNumber(product, SYMBOL_VALUES)).toBeCloseTo(1, 9);
      }),
      { numRuns: 60 },
    );
  });

  it('rationals stay rational with the exact value', () => {
    fc.assert(
      fc.property(rationalScalar, rationalScalar, (x, y) => {
        const s = add(mul(x, y), x);
        expect(isRational(s)).toBe(true);
        const rx = asRational(x)!;
        const ry = asRational(y)!;
        const expected = rat(rx.num * ry.num * rx.den + rx.num * ry.den * rx.den, rx.den * ry.den * rx.den);
        expect(asRational(s)).toEqual(expected);
      }),
    );
  });
});

describe('canonical form: equal values print equally', () => {
  it('(a + b)² = a² + 2ab + b², structurally and as text', () => {
    const left = pow(add(a, b), 2);
    const right = add(add(mul(a, a), mul(int(2), mul(a, b))), mul(b, b));
    expect(equals(left, right)).toBe(true);
    expect(toInfix(left)).toBe('a^2 + 2*a*b + b^2');
    expect(toInfix(right)).toBe('a^2 + 2*a*b + b^2');
  });

  it('(a − b)(a + b) = a² − b² and (a² − b²)/(a + b) = a − b', () => {
    expect(toInfix(mul(sub(a, b), add(a, b)))).toBe('a^2 - b^2');
    expect(toInfix(div(sub(mul(a, a), mul(b, b)), add(a, b)))).toBe('a - b');
  });

  it('a/b · b = a, (a/b)⁻¹ = b/a, negative exponents cancel', () => {
    expect(toInfix(mul(div(a, b), b))).toBe('a');
    expect(toInfix(inverse(div(a, b)))).toBe('b/a');
    expect(toInfix(pow(a, -2))).toBe('1/a^2');
    expect(toInfix(mul(pow(a, -2), pow(a, 3)))).toBe('a');
  });

  it('fractions over polynomials: common rational and monomial factors cancel', () => {
    // (2a)/(2a² + 2ab) = 1/(a + b): the factor 2a is common
    expect(toInfix(div(mul(int(2), a), add(mul(int(2), mul(a, a)), mul(int(2), mul(a, b)))))).toBe(
      '1/(a + b)',
    );
    // num = c·den
    expect(toInfix(div(add(mul(int(3), a), mul(int(3), b)), add(a, b)))).toBe('3');
    // the denominator gets integer coefficients and a positive leading term
    expect(toInfix(div(ONE, sub(ratio(-1, 2), a)))).toBe('-2/(2*a + 1)');
    // a/(a+b) + b/(a+b) = 1
    expect(isOne(add(div(a, add(a, b)), div(b, add(a, b))))).toBe(true);
  });

  it('rationalizes numeric roots and sqrt atoms in a denominator', () => {
    expect(toInfix(div(ONE, add(sqrtOf(3), sqrtOf(2))))).toBe('sqrt(3) - sqrt(2)');
    expect(toInfix(div(ONE, add(ONE, sqrt(a))))).toBe('(sqrt(a) - 1)/(a - 1)');
  });

  it('a unit quaternion normalized: q/|q| has |q/|q||² = 1', () => {
    const n2 = add(add(mul(a, a), mul(b, b)), mul(c, c));
    const norm = sqrt(n2);
    const comps = [a, b, c].map((x) => div(x, norm));
    const sumSquares = comps.reduce((s, x) => add(s, mul(x, x)), ZERO);
    expect(isOne(sumSquares)).toBe(true);
  });
});

describe('queries', () => {
  it('isSum, isNegativeLeading, termCount, terms', () => {
    const s = sub(int(1), a);
    expect(isSum(s)).toBe(true);
    expect(isSum(mul(int(2), a))).toBe(false);
    expect(isSum(div(ONE, add(a, b)))).toBe(true);
    expect(isNegativeLeading(s)).toBe(true); // −a + 1: degree 1 comes first
    expect(isNegativeLeading(a)).toBe(false);
    expect(termCount(s)).toBe(2);
    expect(termCount(div(ONE, add(a, b)))).toBe(3);
    expect(terms(s).map(toInfix)).toEqual(['-a', '1']);
    expect(terms(ZERO)).toEqual([]);
    expect(terms(div(add(a, ONE), add(a, b))).map(toInfix)).toEqual(['a/(a + b)', '1/(a + b)']);
  });

  it('freeSymbols looks inside trig and sqrt atoms, and π is not free', () => {
    const s = add(mul(PI, a), add(cos(symbol('θ')), sqrt(add(mul(b, b), ONE))));
    expect([...freeSymbols(s)].sort()).toEqual(['a', 'b', 'θ']);
    expect(freeSymbols(mul(PI, sqrtOf(2))).size).toBe(0);
  });

  it('toNumber is null with a free symbol and a number otherwise', () => {
    expect(toNumber(a)).toBeNull();
    expect(toNumber(add(a, ONE), { a: 2 })).toBe(3);
    expect(toNumber(add(a, ONE), new Map([['a', 2]]))).toBe(3);
    expect(toNumber(div(PI, int(6)))).toBeCloseTo(Math.PI / 6, 15);
    expect(toNumber(sqrt(add(PI, ONE)))).toBeCloseTo(Math.sqrt(Math.PI + 1), 14);
  });

  it('coefficientOf reads a coefficient of a monomial', () => {
    const s = add(mul(int(3), mul(a, b)), mul(ratio(1, 2), mul(sqrtOf(2), a)));
    expect(coefficientOf(s, mul(a, b))).toEqual(rat(3));
    expect(coefficientOf(s, mul(sqrtOf(2), a))).toEqual(rat(1, 2));
    expect(coefficientOf(s, a)).toEqual(rat(0));
    expect(coefficientOf(s, mul(int(2), a))).toBeNull();
  });

  it('division by zero is an AlgebraError', () => {
    expect(() => div(a, ZERO)).toThrow(expect.objectContaining({ code: 'division-by-zero' }));
    expect(() => inverse(sub(a, a))).toThrow(expect.objectContaining({ code: 'division-by-zero' }));
    expect(() => pow(ZERO, -1)).toThrow(expect.objectContaining({ code: 'division-by-zero' }));
  });
});
