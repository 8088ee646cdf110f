/**
 * The one error type of the exact algebra. Every failure (bad input such as a division by zero, or a
 * safety limit being hit) is thrown as an `AlgebraError` with a machine-readable `code`; the engine
 * catches it and reports it at the node being evaluated, and src/i18n/messages-eval.ts words it in
 * German and English (this layer has no user-facing text).
 */

export type AlgebraErrorCode =
  | 'division-by-zero'
  | 'sqrt-of-negative'
  | 'tan-undefined'
  | 'too-many-terms'
  | 'exponent-too-large'
  | 'exponent-not-integer'
  | 'number-too-large'
  | 'invalid-number'
  | 'out-of-domain';

export class AlgebraError extends Error {
  readonly code: AlgebraErrorCode;
  readonly params?: Readonly<Record<string, string | number>>;

  constructor(code: AlgebraErrorCode, params?: Record<string, string | number>) {
    super(params === undefined ? code : `${code} ${JSON.stringify(params)}`);
    this.name = 'AlgebraError';
    this.code = code;
    if (params !== undefined) this.params = params;
  }
}

export function isAlgebraError(e: unknown): e is AlgebraError {
  return e instanceof AlgebraError;
}
