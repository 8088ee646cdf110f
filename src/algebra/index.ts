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
} from './scalar/types';
export type { Rational } from './number/rational';
export { rat, fromDecimalString } from './number/rational';
export * as rational from './number/rational';
export { AlgebraError, isAlgebraError } from './number/errors';
export type { AlgebraErrorCode } from './number/errors';
export { metered, type TimeLimit } from './scalar/work-meter';
export {
  MAX_TERMS,
  MAX_TERM_PRODUCTS,
  MAX_EXPONENT,
  MAX_DIGITS,
  SQRT_TRIAL_DIVISION_LIMIT,
} from './number/limits';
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
} from './scalar/scalar';
export { sqrt, sqrtOf, sqrtRational, squareRootUpToSign } from './scalar/sqrt';
export { cos, sin, tan, fromDegrees, toDegreesIfNice, asPiMultiple, isAngleFunction } from './scalar/trig';
export { arccos, exp, ln } from './transcendental';
export { simplifyTrig } from './scalar/simplify-trig';
export { harmonicsOf, hasTrigProduct, linearize, sumOfHarmonics } from './scalar/trig-linear';
export type { Harmonic, HarmonicFunction } from './scalar/trig-linear';
export { toNumber, toDecimal } from './scalar/numeric';
export type { DecimalOptions, SymbolValues } from './scalar/numeric';
export type { PrintOptions } from './print/core';
export { toInfix } from './print/infix';
export { toText, superscript } from './print/text';
export { toLatex, latexSymbol, TEXT_ESCAPES } from './print/latex';
