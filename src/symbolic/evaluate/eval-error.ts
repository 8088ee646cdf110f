// Evaluation errors are values with the source range of the AST node being evaluated, the same
// shape as the parser's ParseError, so the UI marks both the same way. Inside the evaluator they
// travel as an EvalFailure exception that never leaves calculate().
import type { Span } from '../parse/ast';
import { isAlgebraError } from '../../algebra';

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
  /** q^x for a non-integer or symbolic x; params: {} */
  | 'power-not-integer'
  /** log of 0 or of a negative real number; params: {} */
  | 'log-undefined'
  /** slerp between opposite quaternions (no unique great arc); params: {} */
  | 'slerp-opposite'
  /** matrices of different sizes; params: op */
  | 'matrix-size'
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
  /** a bug in the engine, caught instead of thrown; params: detail */
  | 'internal-error';

export interface EngineError {
  readonly code: string;
  /** UTF-16 offsets into the input, end exclusive */
  readonly start: number;
  readonly end: number;
  readonly params: Readonly<Record<string, string | number>>;
}

export class EvalFailure extends Error {
  readonly error: EngineError;
  constructor(error: EngineError) {
    super(error.code);
    this.error = error;
  }
}

export function evalFail(
  code: EvalErrorCode,
  span: Span,
  params: Record<string, string | number> = {},
): EvalFailure {
  return new EvalFailure({ code, start: span.start, end: span.end, params });
}

/** An AlgebraError thrown while evaluating `span` as the EngineError to report there. */
export function fromAlgebraError(e: unknown, span: Span): EvalFailure | null {
  if (!isAlgebraError(e)) return null;
  const code = e.code === 'exponent-too-large' ? 'power-too-large' : e.code;
  return new EvalFailure({ code, start: span.start, end: span.end, params: { ...(e.params ?? {}) } });
}
