// The quaternion language as the layers above see it (render, ui, cli, the paper check): the
// engine, the data it returns and the parser bound to the language's functions. Everything else in
// this folder is how it works inside, but for the checker of a student's working (checker.ts).
import type { ParseResult } from './parse/parse-error';
import { parse as parseWith } from './parse/parser';
import { tokenize as tokenizeWith, type Token } from './parse/lexer';
import { GRAMMAR } from './functions';

export { calculate, calculateWithin, type Calculation, type EngineError } from './engine';
export type { TimeLimit } from '../algebra';
export type { Warning } from './derive/warnings';
export type { Derivation, RuleId, Step } from './derive/derivation';
export type { Display, Unit } from './display/display';
export type { Value } from './evaluate/value';
export { valueComponents, valueToText } from './evaluate/value';
export { valueToDisplay } from './display/display-value';
export { toQuat } from './evaluate/value-ops';
export { polarParts } from './evaluate/rotation-formulas';
export { MAX_INPUT_LENGTH } from './parse/limits';
export type { ParseError, ParseErrorCode, ParseResult } from './parse/parse-error';
export type { Expr, Program, Statement } from './parse/ast';
export type { Token } from './parse/lexer';
export { FUNCTIONS, GRAMMAR } from './functions';
export { exactDifference, exactlyEqual, frame as valueFrame } from './check/compare';
export { lineToDisplay } from './check/line-display';

/**
 * Parses an input of the language (one or more statements). Never throws.
 * @example parse('q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)')
 */
export function parse(input: string): ParseResult {
  return parseWith(input, GRAMMAR);
}

/** The tokens of an input; the last one is `end`, or an `error` token. */
export function tokenize(input: string): Token[] {
  return tokenizeWith(input, GRAMMAR);
}
