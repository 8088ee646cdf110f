/**
 * Exact scalars: construction, arithmetic and queries. All functions are pure and return canonical
 * values, so `equals` is structural. Failures throw AlgebraError (see errors.ts).
 */
import type { Polynomial, Scalar, Term } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { AlgebraError } from '../number/errors';
import { MAX_EXPONENT } from '../number/limits';
import { PI_ATOM, symbolAtom } from './atom';
import { scalarKey, polyKey } from './keys';
import {
  POLY_ONE,
  constantPoly,
  isConstantTerm,
  makeTerm,
  polyAdd,
  polyIsOne,
  polyMul,
  polyNeg,
  polyPow,
} from './polynomial';
import { SCALAR_ZERO, fraction, polynomialScalar } from './fraction';

export const ZERO: Scalar = SCALAR_ZERO;
export const ONE: Scalar = polynomialScalar(POLY_ONE);

export function fromRational(r: Rational): Scalar {
  return polynomialScalar(constantPoly(r));
}

/** An integer (a safe JS integer or a bigint). */
export function int(n: number | bigint): Scalar {
  return fromRational(Q.rat(n));
}

/** p/q as a Scalar. */
export function ratio(p: number | bigint, q: number | bigint): Scalar {
  return fromRational(Q.rat(p, q));
}

/** A free symbol: symbol('a'), symbol("x'"), symbol('θ'). */
export function symbol(name: string): Scalar {
  return polynomialScalar([makeTerm(Q.R_ONE, 1n, [{ atom: symbolAtom(name), exp: 1 }])]);
}

export const PI: Scalar = polynomialScalar([makeTerm(Q.R_ONE, 1n, [{ atom: PI_ATOM, exp: 1 }])]);

function hasUnitDen(s: Scalar): boolean {
  return s.den.length === 1;
}

export function add(x: Scalar, y: Scalar): Scalar {
  if (x.num.length === 0) return y;
  if (y.num.length === 0) return x;
  if (hasUnitDen(x) && hasUnitDen(y)) return polynomialScalar(polyAdd(x.num, y.num));
  if (polyKey(x.den) === polyKey(y.den)) return fraction(polyAdd(x.num, y.num), x.den);
  return fraction(polyAdd(polyMul(x.num, y.den), polyMul(y.num, x.den)), polyMul(x.den, y.den));
}

export function neg(x: Scalar): Scalar {
  return x.num.length === 0 ? x : { num: polyNeg(x.num), den: x.den };
}

export function sub(x: Scalar, y: Scalar): Scalar {
  return add(x, neg(y));
}

export function mul(x: Scalar, y: Scalar): Scalar {
  if (hasUnitDen(x) && hasUnitDen(y)) return polynomialScalar(polyMul(x.num, y.num));
  if (x.num.length === 0 || y.num.length === 0) return ZERO;
  const den = hasUnitDen(x) ? y.den : hasUnitDen(y) ? x.den : polyMul(x.den, y.den);
  return fraction(polyMul(x.num, y.num), den);
}

/** x / y; throws 'division-by-zero' when y = 0. */
export function div(x: Scalar, y: Scalar): Scalar {
  if (y.num.length === 0) throw new AlgebraError('division-by-zero');
  return fraction(polyMul(x.num, y.den), polyMul(x.den, y.num));
}

/** 1 / x; throws 'division-by-zero' when x = 0. */
export function inverse(x: Scalar): Scalar {
  return div(ONE, x);
}

/**
 * xⁿ for an integer n with |n| ≤ MAX_EXPONENT (negative n divides, so x must be nonzero). x⁰ = 1,
 * also for x = 0 (the usual convention for polynomials).
 */
export function pow(x: Scalar, n: number): Scalar {
  if (!Number.isInteger(n)) throw new AlgebraError('exponent-not-integer', { exponent: n });
  if (Math.abs(n) > MAX_EXPONENT)
    throw new AlgebraError('exponent-too-large', { exponent: n, limit: MAX_EXPONENT });
  if (n === 0) return ONE;
  if (n < 0) return div(ONE, pow(x, -n));
  if (n === 1) return x;
  if (hasUnitDen(x)) return polynomialScalar(polyPow(x.num, n));
  return fraction(polyPow(x.num, n), polyPow(x.den, n));
}

export function isZero(x: Scalar): boolean {
  return x.num.length === 0;
}

export function isOne(x: Scalar): boolean {
  return hasUnitDen(x) && polyIsOne(x.num);
}

/** Structural equality of canonical forms, which is equality of values (see types.ts). */
export function equals(x: Scalar, y: Scalar): boolean {
  return x === y || scalarKey(x) === scalarKey(y);
}

/** A text that two scalars share exactly when they are equal (for maps and memo tables). */
export function canonicalKey(x: Scalar): string {
  return scalarKey(x);
}

export function isRational(x: Scalar): boolean {
  return hasUnitDen(x) && (x.num.length === 0 || (x.num.length === 1 && isConstantTerm(x.num[0]!)));
}

export function asRational(x: Scalar): Rational | null {
  if (!isRational(x)) return null;
  return x.num.length === 0 ? Q.R_ZERO : x.num[0]!.coef;
}

/** Number of terms of the numerator (plus those of a non-trivial denominator). */
export function termCount(x: Scalar): number {
  return x.num.length + (hasUnitDen(x) ? 0 : x.den.length);
}

/** Needs parentheses as a factor: a sum in the numerator, or a non-trivial denominator. */
export function isSum(x: Scalar): boolean {
  return x.num.length > 1 || !hasUnitDen(x);
}

/** The first printed term has a minus sign (print "− …" and negate). */
export function isNegativeLeading(x: Scalar): boolean {
  const first = x.num[0];
  return first !== undefined && Q.isNegative(first.coef);
}

/** The numerator's terms as scalars, each over the (common) denominator; [] for 0. */
export function terms(x: Scalar): Scalar[] {
  return x.num.map((t) => (hasUnitDen(x) ? polynomialScalar([t]) : fraction([t], x.den)));
}

/** The rational coefficient of a single-term scalar (its numerator's), 0 for zero, else null. */
export function monomialCoefficient(x: Scalar): Rational | null {
  if (x.num.length === 0) return Q.R_ZERO;
  if (x.num.length !== 1 || !hasUnitDen(x)) return null;
  return x.num[0]!.coef;
}

/**
 * The coefficient of `monomial` (a single term with coefficient 1, such as a·b or √2·a) in x when x
 * is a polynomial, as a Rational (0 when absent); null when x has a denominator or `monomial` is not
 * a unit-coefficient term.
 */
export function coefficientOf(x: Scalar, monomial: Scalar): Rational | null {
  const m = monomial.num[0];
  if (!hasUnitDen(x) || !hasUnitDen(monomial) || monomial.num.length !== 1 || !Q.isOne(m!.coef)) return null;
  const found = x.num.find((t: Term) => t.key === m!.key);
  return found === undefined ? Q.R_ZERO : found.coef;
}

/** Names of the free symbols, including those inside trig and sqrt atoms (π is not free). */
export function freeSymbols(x: Scalar): ReadonlySet<string> {
  const out = new Set<string>();
  collectSymbols(x.num, out);
  collectSymbols(x.den, out);
  return out;
}

function collectSymbols(p: Polynomial, out: Set<string>): void {
  for (const t of p)
    for (const f of t.factors) {
      const a = f.atom;
      if (a.kind === 'symbol') out.add(a.name);
      else if (a.kind === 'trig') {
        collectSymbols(a.arg.num, out);
        collectSymbols(a.arg.den, out);
      } else if (a.kind === 'sqrt') collectSymbols(a.radicand, out);
    }
}

/** Σ xs (0 for none). */
export function sum(xs: readonly Scalar[]): Scalar {
  return xs.reduce(add, ZERO);
}

/** Π xs (1 for none). */
export function product(xs: readonly Scalar[]): Scalar {
  return xs.reduce(mul, ONE);
}
