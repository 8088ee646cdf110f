/**
 * Safety limits of the exact algebra. Each one is checked before the work it guards is done, so no
 * input can make the algebra hang or exhaust memory; hitting one throws an `AlgebraError`.
 */

/** Most terms a polynomial (numerator or denominator) may have. */
export const MAX_TERMS = 2000;

/**
 * Most term-by-term products one polynomial multiplication may perform (|a|·|b|), checked before
 * multiplying: this is the estimate that stops a blow-up before it starts.
 */
export const MAX_TERM_PRODUCTS = 100_000;

/** Largest |n| accepted by `pow(s, n)`. */
export const MAX_EXPONENT = 64;

/** Most decimal digits of any integer (numerator, denominator or radicand). */
export const MAX_DIGITS = 1000;

/**
 * Square roots of integers are simplified by trial division by every integer up to this bound:
 * √(k²·r) = k·√r for every such k. After trial division the remaining cofactor is taken out of the
 * root only if it is a perfect square; a square of a prime above this bound hidden in a larger
 * cofactor stays under the root (the value is still exact, only not fully simplified).
 */
export const SQRT_TRIAL_DIVISION_LIMIT = 10_000;
