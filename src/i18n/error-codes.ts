// The codes of every error the engine can report, below every layer: the parser and the evaluator
// raise them, the message tables of this folder (messages-parse.ts, messages-eval.ts) are keyed by
// them. An error carries only its code, the source range to mark and the data its message needs.

/** Every way the parser can reject an input. */
export type ParseErrorCode =
  /** input longer than MAX_INPUT_LENGTH; params: length, max */
  | 'too-long'
  /** nesting deeper than MAX_NESTING; params: max */
  | 'too-deep'
  /** more than MAX_STATEMENTS statements; params: max */
  | 'too-many-statements'
  /** a number literal with more than MAX_NUMBER_DIGITS digits; params: digits, max */
  | 'number-too-long'
  /** a character the language does not use; params: char, codePoint ('U+00D7'), hint? */
  | 'unexpected-char'
  /** a malformed number ('5.', '1.2.3'); params: hint */
  | 'bad-number'
  /** `1e3`, `2.5e10`: digits directly followed by e and a digit (2e and 2e−3 stay 2·e, 2·e − 3 with the symbol e); params: text, mantissa, exponent */
  | 'exponent-notation'
  /** `q_` without digits; params: {} */
  | 'bad-subscript'
  /** a token that cannot stand here; params: found, hint? */
  | 'unexpected-token'
  /** a closing bracket with nothing to close; params: found */
  | 'unmatched-bracket'
  /** a bracket or bar left open; params: open (offset), openLine, openColumn, bracket, close, found? */
  | 'unclosed-paren'
  /** an operator without its right operand; params: op, hint? */
  | 'missing-operand'
  /** two operands with nothing between them that juxtaposition allows (`2 3`); params: found */
  | 'missing-operator'
  /** `()`, `[]`; params: bracket */
  | 'empty-group'
  /** a word that is not a function; params: name, suggestion?, hint */
  | 'unknown-function'
  /** a function called with the wrong number of arguments; params: name, expected, got, hint? */
  | 'wrong-arity'
  /** a function name with no argument after it; params: name, arity */
  | 'function-needs-argument'
  /** `cos 2θ`: unclear how far the argument reaches; params: name, operand */
  | 'ambiguous-function-argument'
  /** `cos^x`, `exp^2`: only cos/sin/tan take a positive whole power before the argument; params: name */
  | 'function-power'
  /** a tuple that is not a 3-vector; params: got, hint? */
  | 'vector-size'
  /** `[a, b, c]`: brackets hold one expression, [s, v] or [s, x, y, z]; params: got, hint? */
  | 'bracket-entries'
  /** `i = 3`; params: name */
  | 'assign-to-unit'
  /** `pi = 3`; params: name */
  | 'assign-to-constant'
  /** the left side of `=` is not a single symbol; params: {} */
  | 'invalid-assignment'
  /** `q**2`; params: {} */
  | 'double-star'
  /** a bug in the parser, caught instead of thrown; params: detail */
  | 'internal-error';

export interface ParseError {
  readonly code: ParseErrorCode;
  /** UTF-16 offsets into the input of the characters to mark, end exclusive (start = end: a caret) */
  readonly start: number;
  readonly end: number;
  readonly params: Readonly<Record<string, string | number>>;
}

/** Every way evaluation can reject an input (parse errors use ParseErrorCode). */
export type EvalErrorCode =
  /** a value of the wrong kind for an operation; params: op, expected, got */
  | 'type-mismatch'
  /** x / q for a quaternion q; params: {} (the message suggests inv(p)·q or q·inv(p)) */
  | 'divide-by-quaternion'
  /** inv(0), 0^-1; params: {} */
  | 'inverse-of-zero'
  /** normalize(0), axis(0), angle(0), polar(0); params: op */
  | 'zero-quaternion'
  /** rot with the zero vector as axis; params: {} */
  | 'zero-axis'
  /** q^n with |n| > MAX_POWER; params: exponent, limit */
  | 'power-too-large'
  /**
   * q^n whose expansion, estimated before it is done, would be too large to compute and show;
   * params: terms (upper bound), digits (of a coefficient, upper bound), kilobytes (of text), limit (kilobytes)
   */
  | 'expansion-too-large'
  /**
   * a value too large to work on and show (nested exp(exp(…)), products of long cos(…));
   * params: kilobytes (of text, estimated), limit (kilobytes)
   */
  | 'value-too-large'
  /** q^x for a non-integer or symbolic x; params: {} */
  | 'power-not-integer'
  /** log of 0 or of a negative real number; params: {} */
  | 'log-undefined'
  /** slerp between opposite quaternions (no unique great arc); params: {} */
  | 'slerp-opposite'
  /** matrices of different sizes; params: op */
  | 'matrix-size'
  /**
   * quat(M) of a matrix that is no rotation; params: reason 'size' (rows, cols), 'orthonormal'
   * (row, other, value: row·other of M, 1-based), 'determinant' (value, reflection: 1 for det M = −1)
   */
  | 'not-a-rotation-matrix'
  /** quat(M), angles(q) with free symbols: the case or the sign cannot be decided; params: op */
  | 'needs-numbers'
  /** kept for the contract: the language treats unknown names as free symbols, so it is not raised */
  | 'unknown-variable'
  /** AlgebraError codes (division-by-zero, too-many-terms, sqrt-of-negative, tan-undefined, ...) */
  | 'division-by-zero'
  | 'sqrt-of-negative'
  | 'tan-undefined'
  | 'too-many-terms'
  | 'exponent-not-integer'
  | 'number-too-large'
  | 'invalid-number'
  | 'out-of-domain'
  /** an input with no statement; params: {} */
  | 'empty-input'
  /** a bug in the engine, caught instead of thrown; params: detail */
  | 'internal-error';
