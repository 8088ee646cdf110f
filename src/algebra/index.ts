/**
 * Exact scalars for derivations a student reads: BigInt rationals, square roots in normal form,
 * symbols, π, trig atoms, canonical polynomials over a polynomial denominator, and three printers.
 * Every failure throws an `AlgebraError` with a `code` (see errors.ts); limits are in limits.ts.
 */
export type {
  Atom,
  Factor,
  PiAtom,
  Polynomial,
  Scalar,
  SqrtAtom,
  SymbolAtom,
  Term,
  TrigAtom,
  TrigFunction,
  AngleFunction,
} from './types';
export type { Rational } from './rational';
export { rat, fromDecimalString } from './rational';
export * as rational from './rational';
export { AlgebraError, isAlgebraError } from './errors';
export type { AlgebraErrorCode } from './errors';
export { MAX_TERMS, MAX_TERM_PRODUCTS, MAX_EXPONENT, MAX_DIGITS, SQRT_TRIAL_DIVISION_LIMIT } from './limits';
export {
  ZERO,
  ONE,
  PI,
  int,
  ratio,
  fromRational,
  symbol,
  add,
  sub,
  mul,
  div,
  neg,
  inverse,
  pow,
  sum,
  product,
  isZero,
  isOne,
  equals,
  canonicalKey,
  isRational,
  asRational,
  termCount,
  isSum,
  isNegativeLeading,
  terms,
  monomialCoefficient,
  coefficientOf,
  freeSymbols,
} from './scalar';
export { sqrt, sqrtOf, sqrtRational } from './sqrt';
export { cos, sin, tan, fromDegrees, toDegreesIfNice, asPiMultiple, isAngleFunction } from './trig';
export { arccos, exp, ln } from './transcendental';
export { simplifyTrig } from './simplify-trig';
export { toNumber, toDecimal } from './numeric';
export type { DecimalOptions, SymbolValues } from './numeric';
export type { PrintOptions } from './print-core';
export { toInfix } from './print-infix';
export { toText } from './print-text';
export { toLatex, latexSymbol, TEXT_ESCAPES } from './print-latex';
