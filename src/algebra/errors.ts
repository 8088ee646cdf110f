/**
 * The one error type of the exact algebra. Every failure (bad input such as a division by zero, or a
 * safety limit being hit) is thrown as an `AlgebraError` with a machine-readable `code`; the engine
 * catches it and turns it into a message with `describeAlgebraError` (German and English).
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
    super(describeAlgebraError(code, params).en);
    this.name = 'AlgebraError';
    this.code = code;
    if (params !== undefined) this.params = params;
  }
}

export function isAlgebraError(e: unknown): e is AlgebraError {
  return e instanceof AlgebraError;
}

/** A readable explanation of an error code, in German and English. */
export function describeAlgebraError(
  code: AlgebraErrorCode,
  params: Readonly<Record<string, string | number>> = {},
): { de: string; en: string } {
  const p = (name: string): string => String(params[name] ?? '?');
  switch (code) {
    case 'division-by-zero':
      return { de: 'Division durch null.', en: 'Division by zero.' };
    case 'sqrt-of-negative':
      return {
        de: `Die Quadratwurzel einer negativen Zahl (${p('value')}) ist nicht reell.`,
        en: `The square root of a negative number (${p('value')}) is not real.`,
      };
    case 'tan-undefined':
      return {
        de: `Der Tangens ist bei ${p('angle')} nicht definiert (der Kosinus ist dort 0).`,
        en: `The tangent is undefined at ${p('angle')} (the cosine is 0 there).`,
      };
    case 'too-many-terms':
      return {
        de: `Der Ausdruck würde zu viele Terme haben (mehr als ${p('limit')}).`,
        en: `The expression would have too many terms (more than ${p('limit')}).`,
      };
    case 'exponent-too-large':
      return {
        de: `Der Exponent ${p('exponent')} ist zu groß (höchstens ${p('limit')}).`,
        en: `The exponent ${p('exponent')} is too large (at most ${p('limit')}).`,
      };
    case 'exponent-not-integer':
      return {
        de: `Der Exponent ${p('exponent')} muss eine ganze Zahl sein.`,
        en: `The exponent ${p('exponent')} must be an integer.`,
      };
    case 'number-too-large':
      return {
        de: `Eine Zahl ist zu groß (mehr als ${p('limit')} Stellen).`,
        en: `A number is too large (more than ${p('limit')} digits).`,
      };
    case 'out-of-domain':
      return {
        de: `${p('fn')} ist bei ${p('value')} nicht (reell) definiert.`,
        en: `${p('fn')} is not defined (over the reals) at ${p('value')}.`,
      };
    case 'invalid-number':
      return {
        de: `„${p('text')}“ ist keine gültige Zahl.`,
        en: `"${p('text')}" is not a valid number.`,
      };
  }
}
