import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { AlgebraError, MAX_DIGITS, rat, rational as Q, fromDecimalString } from '../../src/algebra';

const arbRational = fc
  .tuple(fc.bigInt({ min: -(10n ** 30n), max: 10n ** 30n }), fc.bigInt({ min: 1n, max: 10n ** 20n }))
  .map(([n, d]) => rat(n, d));

describe('Rational normal form', () => {
  it.each([
    [2, 4, 1n, 2n],
    [-2, 4, -1n, 2n],
    [2, -4, -1n, 2n],
    [-3, -9, 1n, 3n],
    [0, -5, 0n, 1n],
    [7, 1, 7n, 1n],
  ])('rat(%i, %i) = %s/%s', (n, d, num, den) => {
    expect(rat(n, d)).toEqual({ num, den });
  });

  it('division by zero is an AlgebraError with a code', () => {
    expect(() => rat(1, 0)).toThrow(AlgebraError);
    expect(() => Q.div(rat(1), rat(0))).toThrow(expect.objectContaining({ code: 'division-by-zero' }));
    expect(() => Q.inv(rat(0))).toThrow(expect.objectContaining({ code: 'division-by-zero' }));
  });

  it('every result is normalized (gcd 1, positive denominator)', () => {
    fc.assert(
      fc.property(arbRational, arbRational, (a, b) => {
        const results = [Q.add(a, b), Q.sub(a, b), Q.mul(a, b)];
        if (!Q.isZero(b)) results.push(Q.div(a, b));
        for (const r of results) {
          expect(r.den > 0n).toBe(true);
          expect(Q.gcd(r.num, r.den)).toBe(1n);
        }
      }),
    );
  });
});

describe('Rational field laws', () => {
  it('commutative, associative, distributive, inverses', () => {
    fc.assert(
      fc.property(arbRational, arbRational, arbRational, (a, b, c) => {
        expect(Q.add(a, b)).toEqual(Q.add(b, a));
        expect(Q.mul(a, b)).toEqual(Q.mul(b, a));
        expect(Q.add(Q.add(a, b), c)).toEqual(Q.add(a, Q.add(b, c)));
        expect(Q.mul(Q.mul(a, b), c)).toEqual(Q.mul(a, Q.mul(b, c)));
        expect(Q.mul(a, Q.add(b, c))).toEqual(Q.add(Q.mul(a, b), Q.mul(a, c)));
        expect(Q.add(a, Q.neg(a))).toEqual(Q.R_ZERO);
        if (!Q.isZero(a)) expect(Q.mul(a, Q.inv(a))).toEqual(Q.R_ONE);
      }),
    );
  });

  it('compare agrees with the sign of the difference and with toNumber', () => {
    fc.assert(
      fc.property(arbRational, arbRational, (a, b) => {
        const d = Q.sub(a, b);
        expect(Q.compare(a, b)).toBe(d.num < 0n ? -1 : d.num > 0n ? 1 : 0);
        const x = Q.toNumber(a);
        const y = Q.toNumber(b);
        if (Math.abs(x - y) > 1e-9 * Math.max(1, Math.abs(x))) expect(Math.sign(x - y)).toBe(Q.compare(a, b));
      }),
    );
  });
});

describe('Rational helpers', () => {
  it('isInteger, floor and mod', () => {
    expect(Q.isInteger(rat(4, 2))).toBe(true);
    expect(Q.isInteger(rat(3, 2))).toBe(false);
    expect(Q.floor(rat(-3, 2))).toBe(-2n);
    expect(Q.floor(rat(3, 2))).toBe(1n);
    expect(Q.floor(rat(-4, 2))).toBe(-2n);
    expect(Q.mod(rat(-1, 3), rat(2))).toEqual(rat(5, 3));
    expect(Q.mod(rat(25, 6), rat(2))).toEqual(rat(1, 6));
  });

  it('pow with negative exponents', () => {
    expect(Q.pow(rat(2, 3), 3)).toEqual(rat(8, 27));
    expect(Q.pow(rat(-2, 3), -3)).toEqual(rat(-27, 8));
    expect(Q.pow(rat(5), 0)).toEqual(rat(1));
  });

  it('toNumber is accurate for numbers beyond 2^53', () => {
    const big = rat(10n ** 40n + 1n, 3n * 10n ** 39n);
    expect(Q.toNumber(big)).toBeCloseTo(10 / 3, 12);
    expect(Q.toNumber(rat(1n, 10n ** 30n))).toBeCloseTo(1e-30, 40);
  });

  it('toTerminatingDecimal', () => {
    expect(Q.toTerminatingDecimal(rat(45, 2))).toBe('22.5');
    expect(Q.toTerminatingDecimal(rat(-45, 4), 6, ',')).toBe('-11,25');
    expect(Q.toTerminatingDecimal(rat(1, 40))).toBe('0.025');
    expect(Q.toTerminatingDecimal(rat(30))).toBe('30');
    expect(Q.toTerminatingDecimal(rat(180, 7))).toBeNull();
  });

  it('numbers beyond MAX_DIGITS raise number-too-large', () => {
    expect(() => Q.mul(rat(10n ** 600n), rat(10n ** 600n))).toThrow(
      expect.objectContaining({ code: 'number-too-large' }),
    );
    expect(() => Q.pow(rat(10), MAX_DIGITS + 1)).toThrow(
      expect.objectContaining({ code: 'number-too-large' }),
    );
  });
});

describe('fromDecimalString', () => {
  it.each([
    ['0.5', 1n, 2n],
    ['0,5', 1n, 2n],
    ['12', 12n, 1n],
    ['1e-3', 1n, 1000n],
    ['1.5E+3', 1500n, 1n],
    ['-2.25', -9n, 4n],
    ['.5', 1n, 2n],
    ['5.', 5n, 1n],
    ['0,125', 1n, 8n],
    ['007', 7n, 1n],
    ['-0', 0n, 1n],
    ['2.5e-1', 1n, 4n],
  ])('%s', (text, num, den) => {
    expect(fromDecimalString(text)).toEqual({ num, den });
  });

  it.each(['', '.', 'abc', '1.2.3', '1,2,3', '1e', '--1', '0x10', 'e5'])('rejects %j', (text) => {
    expect(() => fromDecimalString(text)).toThrow(expect.objectContaining({ code: 'invalid-number' }));
  });

  it('rejects exponents beyond the digit limit without computing them', () => {
    expect(() => fromDecimalString('1e999999999')).toThrow(
      expect.objectContaining({ code: 'number-too-large' }),
    );
    expect(() => fromDecimalString('1e-5000')).toThrow(expect.objectContaining({ code: 'number-too-large' }));
  });

  it('agrees with the decimal value of random decimals', () => {
    fc.assert(
      fc.property(fc.integer({ min: -1e9, max: 1e9 }), fc.integer({ min: 0, max: 6 }), (n, places) => {
        const text = (n / 10 ** places).toFixed(places);
        const r = fromDecimalString(text);
        expect(r).toEqual(rat(BigInt(text.replace('.', '')), 10n ** BigInt(places)));
        expect(fromDecimalString(text.replace('.', ','))).toEqual(r);
      }),
    );
  });
});
