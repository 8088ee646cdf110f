// Parse errors are values, never exceptions: parse() returns { ok: false, error } with the exact
// source range to mark. The texts live in src/i18n/messages-parse.ts; an error carries only its code
// and the data its message needs.
import type { Program } from './ast';

export type { ParseError, ParseErrorCode } from '../../i18n/error-codes';
import type { ParseError, ParseErrorCode } from '../../i18n/error-codes';

export type ParseResult =
  { readonly ok: true; readonly program: Program } | { readonly ok: false; readonly error: ParseError };

export function parseError(
  code: ParseErrorCode,
  start: number,
  end: number,
  params: Record<string, string | number> = {},
): ParseError {
  return { code, start, end, params };
}

/**
 * Thrown inside the lexer/parser to unwind to parse(), which turns it into a result value; it never
 * leaves the module.
 */
export class ParseFailure extends Error {
  readonly error: ParseError;
  constructor(error: ParseError) {
    super(error.code);
    this.error = error;
  }
}

/**
 * Line and column (both 1-based, the column counted in characters as a student counts them, so a
 * character outside the BMP counts once) of a UTF-16 offset.
 */
export function lineColumn(input: string, offset: number): { line: number; column: number } {
  let line = 1;
  let column = 1;
  let i = 0;
  while (i < offset && i < input.length) {
    const code = input.codePointAt(i) ?? 0;
    const width = code > 0xffff ? 2 : 1;
    const ch = input[i];
    if (ch === '\n' || ch === '\u2028' || ch === '\u2029' || (ch === '\r' && input[i + 1] !== '\n')) {
      line += 1;
      column = 1;
    } else {
      column += 1;
    }
    i += width;
  }
  return { line, column };
}
