// fast-check generators of exact scalars for the property tests.
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import {
  AlgebraError,
  PI,
  add,
  cos,
  div,
  int,
  mul,
  neg,
  ratio,
  sin,
  sqrt,
  sqrtOf,
  symbol,
  sub,
} from '../../src/algebra';

export const SYMBOLS = ['a', 'b', 'θ', "x'"] as const;

/** Values for the symbols when a test compares decimal values. */
export const SYMBOL_VALUES: Record<string, number> = { a: 0.7, b: -1.3, θ: 0.45, "x'": 2.1 };

export const rationalScalar = fc
  .tuple(fc.integer({ min: -12, max: 12 }), fc.integer({ min: 1, max: 9 }))
  .map(([p, q]) => ratio(p, q));

const leaf: fc.Arbitrary<Scalar> = fc.oneof(
  rationalScalar,
  fc.integer({ min: 2, max: 30 }).map((n) => sqrtOf(n)),
  fc.constantFrom(...SYMBOLS).map((name) => symbol(name)),
  fc.constant(PI),
  fc.constant(cos(symbol('θ'))),
  fc.constant(sin(symbol('θ'))),
  fc.constant(sqrt(add(mul(symbol('a'), symbol('a')), int(1)))),
);

/** Polynomials (sums of products of leaves, monomial denominators folded in). */
export const polynomialScalar: fc.Arbitrary<Scalar> = fc.letrec<{ s: Scalar }>((tie) => ({
  s: fc.oneof(
    { depthSize: 'small', maxDepth: 3, withCrossShrink: true },
    leaf,
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => add(x, y)),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => sub(x, y)),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => mul(x, y)),
    tie('s').map(neg),
    // division by a single symbol or root: folds into exponents / rationalizes
    fc.tuple(tie('s'), fc.constantFrom(symbol('a'), sqrtOf(2), symbol('θ'))).map(([x, y]) => div(x, y)),
  ),
})).s;

/**
 * Runs f, but turns the too-many-terms limit into undefined: rationalizing a denominator with many
 * different roots can legitimately exceed MAX_TERMS, and the property then has nothing to check.
 */
export function unlessTooLarge<T>(f: () => T): T | undefined {
  try {
    return f();
  } catch (e) {
    if (e instanceof AlgebraError && e.code === 'too-many-terms') return undefined;
    throw e;
  }
}
