// arccos, exp, ln (added for the polar form, log, exp and slerp): exact where the value is known,
// atoms elsewhere with the right decimal value, domain errors, and their printing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  AlgebraError,
  ONE,
  PI,
  ZERO,
  add,
  arccos,
  cos,
  equals,
  exp,
  int,
  ln,
  mul,
  neg,
  ratio,
  simplifyTrig,
  sin,
  sqrt,
  sqrtOf,
  sub,
  symbol,
  toInfix,
  toLatex,
  toNumber,
  toText,
} from '../../src/algebra';

describe('arccos', () => {
  it.each([
    [ONE, 0],
    [mul(ratio(1, 2), sqrtOf(3)), 1 / 6], // cos 30° = √3/2
    [mul(ratio(1, 2), sqrtOf(2)), 1 / 4],
    [ratio(1, 2), 1 / 3],
    [ZERO, 1 / 2],
    [ratio(-1, 2), 2 / 3],
    [int(-1), 1],
    [mul(ratio(1, 4), add(sqrtOf(6), sqrtOf(2))), 1 / 12], // cos 15°
  ])('arccos(%s) is an exact multiple of π', (x, multiple) => {
    const angle = arccos(x);
    expect(toNumber(angle)).toBeCloseTo(multiple * Math.PI, 14);
    expect(equals(cos(angle), x)).toBe(true);
  });

  it('arccos of a reduced trig atom: arccos(−cos(π/8)) = 7π/8', () => {
    const c = cos(mul(ratio(1, 8), PI));
    expect(equals(arccos(c), mul(ratio(1, 8), PI))).toBe(true);
    expect(equals(arccos(neg(c)), mul(ratio(7, 8), PI))).toBe(true);
  });

  it('other values stay atoms with the right decimal value; cos and sin of them are exact', () => {
    fc.assert(
      fc.property(fc.integer({ min: -9, max: 9 }), (n) => {
        const x = ratio(n, 10);
        const a = arccos(x);
        expect(toNumber(a)).toBeCloseTo(Math.acos(n / 10), 12);
        expect(equals(cos(a), x)).toBe(true);
        // sin(arccos x) = √(1 − x²)
        expect(equals(sin(a), sqrt(sub(ONE, mul(x, x))))).toBe(true);
      }),
    );
  });

  it('outside [−1, 1] is an error; with a free symbol it stays an atom', () => {
    expect(() => arccos(int(2))).toThrow(AlgebraError);
    expect(toNumber(arccos(symbol('a')), { a: 0.5 })).toBeCloseTo(Math.PI / 3, 12);
  });
});

describe('exp and ln', () => {
  it('exp 0 = 1, ln 1 = 0, exp(ln u) = u, ln(exp u) = u', () => {
    expect(equals(exp(ZERO), ONE)).toBe(true);
    expect(equals(ln(ONE), ZERO)).toBe(true);
    const u = add(symbol('a'), int(2));
    expect(equals(exp(ln(u)), u)).toBe(true);
    expect(equals(ln(exp(u)), u)).toBe(true);
  });

  it('decimal values', () => {
    expect(toNumber(exp(int(2)))).toBeCloseTo(Math.exp(2), 12);
    expect(toNumber(ln(ratio(3, 2)))).toBeCloseTo(Math.log(1.5), 12);
  });

  it('ln of 0 or a negative number is an error', () => {
    expect(() => ln(ZERO)).toThrow(AlgebraError);
    expect(() => ln(int(-2))).toThrow(AlgebraError);
    expect(() => ln(neg(sqrtOf(2)))).toThrow(AlgebraError);
  });
});

describe('printing', () => {
  it('text, LaTeX and re-parseable infix (ln is log in the language)', () => {
    const a = arccos(ratio(1, 3));
    expect(toText(a)).toBe('arccos(1/3)');
    expect(toLatex(a)).toBe('\\arccos\\left(\\frac{1}{3}\\right)');
    expect(toInfix(ln(int(2)))).toBe('log(2)');
    expect(toInfix(exp(int(2)))).toBe('exp(2)');
  });

  it('degrees are printed only for angles, not for arguments of arccos or exp', () => {
    expect(toText(exp(mul(ratio(1, 7), PI)), { angles: 'degrees' })).toBe('exp(π/7)');
    expect(toText(cos(mul(ratio(1, 7), PI)), { angles: 'degrees' })).toMatch(/°/);
  });

  it('sin² + cos² = 1 is not applied to arccos, exp or ln atoms', () => {
    const e = exp(symbol('a'));
    expect(equals(simplifyTrig(mul(e, e)), mul(e, e))).toBe(true);
  });
});

describe('roots of even powers of π', () => {
  it('√(π²/4) = π/2 (π is positive), √(a²) stays a root', () => {
    expect(equals(sqrt(mul(ratio(1, 4), mul(PI, PI))), mul(ratio(1, 2), PI))).toBe(true);
    const a = symbol('a');
    expect(toText(sqrt(mul(a, a)))).toBe('√(a²)');
  });
});
