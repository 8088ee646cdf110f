// Evaluation errors are values with the source range of the AST node being evaluated, the same
// shape as the parser's ParseError, so the UI marks both the same way. Inside the evaluator they
// travel as an EvalFailure exception that never leaves calculate().
import type { Span } from '../parse/ast';
import { isAlgebraError } from '../../algebra';

export type { EvalErrorCode } from '../../i18n/error-codes';
import type { EvalErrorCode } from '../../i18n/error-codes';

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
  // typed, so that every code of the algebra is a code the message tables know
  const code: EvalErrorCode = e.code === 'exponent-too-large' ? 'power-too-large' : e.code;
  return new EvalFailure({ code, start: span.start, end: span.end, params: { ...(e.params ?? {}) } });
}
