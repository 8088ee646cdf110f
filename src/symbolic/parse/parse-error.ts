// Parse errors are values, never exceptions: parse() returns { ok: false, error } with the exact
// source range to mark. The texts live in src/i18n/messages-parse.ts; an error carries only its code
// and the data its message needs.
import type { Program } from './ast';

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
