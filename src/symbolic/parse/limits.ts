// Explicit limits of the quaternion language, so that no input can hang the page or exhaust the
// stack. The parser enforces the first four and reports them as ParseErrors; the evaluator enforces
// MAX_TERMS, MAX_POWER, the expansion estimate (MAX_EXPANSION_TERMS, MAX_EXPANSION_CHARS) and the
// size of every value (MAX_VALUE_CHARS).

/** Longest input the parser reads, in UTF-16 code units ('too-long'). */
export const MAX_INPUT_LENGTH = 2000;

/**
 * Deepest nesting the parser descends into ('too-deep'): brackets, bars, function arguments, signs,
 * radicals and exponents each count one level. Checked with an explicit counter, so deeply nested
 * input is an error message, never a stack overflow.
 */
export const MAX_NESTING = 64;

/** Most statements (separated by `;` or newlines) in one input ('too-many-statements'). */
export const MAX_STATEMENTS = 50;

/** Most digits in one number literal ('number-too-long'). */
export const MAX_NUMBER_DIGITS = 40;

/** Most terms an expansion may produce (enforced by the evaluator). */
export const MAX_TERMS = 2000;

/** Largest absolute integer exponent of q^n (enforced by the evaluator). */
export const MAX_POWER = 64;

/**
 * Most terms a power qⁿ may be expected to have, estimated before it is expanded (enforced by the
 * evaluator, 'expansion-too-large'): beyond this the expansion costs the engine seconds.
 */
export const MAX_EXPANSION_TERMS = 1000;

/**
 * Most characters of text a power's expansion may be expected to print, estimated before it is
 * expanded: twice the longest line the page typesets (MAX_TYPESET_LATEX in src/render), so that an
 * expansion whose working would be collapsed anyway is refused instead of computed for seconds.
 */
export const MAX_EXPANSION_CHARS = 32_000;

/**
 * Largest size of a value ('value-too-large', enforced by the evaluator at every node): the
 * characters of its canonical text plus those of its distinct atoms (valueSize in
 * evaluate/value-size.ts). Measured: the product of five general quaternions is 40,000, matrix of
 * a general quaternion to the 9th 126,000 (776 KB of JSON from the CLI: kept, as on earlier
 * versions, since q⁹ itself is shown); exp(exp(…exp(i)…)) ten deep is 86,000 (460 KB), eleven deep
 * 172,000 (1.1 MB), refused, as are six general quaternions (155,000) and slerp of two general
 * ones (470,000; 2.1 MB of text before).
 */
export const MAX_VALUE_CHARS = 150_000;
