/**
 * The data of exact scalars. All plain, readonly, canonical: two equal values have the same data
 * (with the exceptions listed in README.md of this folder), so equality is structural.
 *
 * value of a Scalar = (Σ numerator terms) / (Σ denominator terms)
 * value of a Term   = coef · √radical · Π atomᵉˣᵖ
 */
import type { Rational } from '../number/rational';

/**
 * The functions whose values at non-exact arguments are kept as atoms: the trig functions, and
 * (for the polar form, log, exp and slerp of quaternions) arccos, exp and ln.
 */
export type TrigFunction = 'cos' | 'sin' | 'tan' | 'arccos' | 'exp' | 'ln';

/** The trig functions proper, whose argument is an angle (printed in degrees on request). */
export type AngleFunction = 'cos' | 'sin' | 'tan';

interface AtomBase {
  /** canonical text of the atom, independent of creation order; used for ordering and equality */
  readonly key: string;
  /** small integer unique to `key` within this process; only for fast map keys, never for order */
  readonly id: number;
}

/** A free variable: 'a', "x'", 'θ', 'q1'. */
export interface SymbolAtom extends AtomBase {
  readonly kind: 'symbol';
  readonly name: string;
}

/** The number π (not a free symbol). */
export interface PiAtom extends AtomBase {
  readonly kind: 'pi';
}

/** cos, sin, tan, arccos, exp or ln of an argument that has no exact value here (cos θ, cos(π/8), arccos(1/3)). */
export interface TrigAtom extends AtomBase {
  readonly kind: 'trig';
  readonly fn: TrigFunction;
  readonly arg: Scalar;
}

/**
 * √u for a radicand u that is not a non-negative rational (√(a² + b²)). Appears only to the first
 * power: √u·√u is replaced by u. The radicand is a polynomial (its denominator is moved out) with
 * rational content 1.
 */
export interface SqrtAtom extends AtomBase {
  readonly kind: 'sqrt';
  readonly radicand: Polynomial;
}

export type Atom = SymbolAtom | PiAtom | TrigAtom | SqrtAtom;

export interface Factor {
  readonly atom: Atom;
  /** nonzero integer; always 1 for a sqrt atom */
  readonly exp: number;
}

export interface Term {
  /** nonzero */
  readonly coef: Rational;
  /** squarefree integer ≥ 1; 1 means no root */
  readonly radical: bigint;
  /** sorted by atom order, no repeated atom */
  readonly factors: readonly Factor[];
  /** identity of the monomial (radical and factors, not coef); for combining like terms */
  readonly key: string;
  /** sum of the exponents, for the term order */
  readonly degree: number;
}

/** Terms in canonical order, no two with the same key, no zero coefficient. [] is 0. */
export type Polynomial = readonly Term[];

export interface Scalar {
  readonly num: Polynomial;
  /**
   * [ONE term] when the value is a polynomial. Otherwise at least two terms, integer coefficients
   * with gcd 1, a positive leading coefficient, no numeric radicals when they could be rationalized,
   * and no monomial factor.
   */
  readonly den: Polynomial;
}
