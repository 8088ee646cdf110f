// The lexer of the quaternion language: input text → tokens with UTF-16 offsets. It never throws: a
// character it cannot read becomes an `error` token, which is the last token (the parser reports it
// when it gets there, so errors come out in source order).
//
// Letters. A run of letters (ASCII and lowercase Greek) is split left to right: at each position the
// longest known word (a function name, `pi`, `deg`, a spelled Greek letter) is taken, otherwise one
// letter. So `ix` = i·x, `xy` = x·y, `kcos` = k·cos, `2pi` = 2·π, `sinx` = sin x. A single-letter
// symbol takes directly following digits (or `_digits`, or ₀…₉) as its subscript and then its primes:
// `q1` = `q_1` = `q₁`, `xy'` = x·y', `xx'` = x·x'. A word followed directly by `(` must be a function
// name (possibly after single-letter factors, `kcos(30°)`) or a single letter (`a(b + c)` = a·(b + c));
// `foo(1)` is 'unknown-function'. A function name followed in the same run by more than one letter
// (`conjugate`, `sinxy`) is 'unknown-function' too.
//
// Decimal comma. `0,5` (a comma with a digit directly on each side) is a decimal comma wherever it
// cannot be a separator, decided by the innermost open bracket (`|…|` does not count): at top level
// always; inside `( )` or `[ ]` only when it is the one comma directly inside that bracket and the
// bracket is not the argument list of a function of several arguments. So `cos(30°) - 0,5k`,
// `(cos(30°) - 0,5k) · (2j + 6k)`, `[cos(30°) - 0,5k]` and `cos(0,5)` read 0.5, while
// `rot((0,0,1), 60°)`, `rot(1,5)`, `[1,(0,1,1)]`, `[0,5, (1, 2, 3)]` and `[1,2,3,4]` have separators.
//
// Newlines separate statements, except inside `(…)` or `[…]`, where they are white space.
import type { UnitName } from './ast';
import { GREEK_NAMES, type Grammar } from './grammar';
import { ParseFailure, parseError, type ParseError } from './parse-error';
import { MAX_NUMBER_DIGITS } from './limits';

interface TokenBase {
  readonly start: number;
  readonly end: number;
  /** the source text of the token */
  readonly text: string;
}

export type Token = TokenBase &
  (
    | { readonly kind: 'number'; readonly value: string }
    | { readonly kind: 'unit'; readonly name: UnitName }
    | {
        readonly kind: 'symbol';
        readonly name: string;
        readonly base: string;
        readonly subscript: string | null;
        readonly primes: number;
      }
    | { readonly kind: 'constant'; readonly name: 'pi' }
    | { readonly kind: 'function'; readonly name: string }
    /** √ */
    | { readonly kind: 'radical' }
    /** ° or deg */
    | { readonly kind: 'degree' }
    /** ² ³ ⁻¹ …: `digits` in ASCII; `digitsStart` is the offset of the first digit */
    | {
        readonly kind: 'superscript';
        readonly negative: boolean;
        readonly digits: string;
        readonly digitsStart: number;
      }
    /** `·` and `⋅` are 'dot'; `−` is '-' */
    | { readonly kind: 'op'; readonly op: '+' | '-' | '*' | '·' | '/' | '^' | '=' }
    | { readonly kind: 'open'; readonly bracket: '(' | '[' }
    | { readonly kind: 'close'; readonly bracket: ')' | ']' }
    | { readonly kind: 'bar'; readonly bar: '|' | '‖' }
    /** `betweenDigits`: a digit directly on each side (a decimal comma that was read as a separator) */
    | { readonly kind: 'comma'; readonly betweenDigits: boolean }
    /** `;` or a newline outside brackets */
    | { readonly kind: 'separator' }
    | { readonly kind: 'end' }
    | { readonly kind: 'error'; readonly error: ParseError }
  );

/** Variant Greek letters, normalised to the usual form. */
const GREEK_VARIANTS: Readonly<Record<string, string>> = { ϑ: 'θ', ϕ: 'φ', ς: 'σ' };

/** Omicron looks like the Latin o and has no LaTeX command: it is not a letter of the language. */
const OMICRON = 'ο';

type Piece =
  | { kind: 'function'; name: string; start: number; end: number }
  | { kind: 'constant'; start: number; end: number }
  | { kind: 'degree'; start: number; end: number }
  | { kind: 'unit'; name: UnitName; start: number; end: number }
  | { kind: 'symbol'; base: string; start: number; end: number };

const WHITESPACE = /[ \t\f\v\u00a0\u1680\u2000-\u200b\u202f\u205f\u3000\ufeff]/;
const NEWLINE = /[\n\r\u2028\u2029]/;
const SUPERSCRIPT_DIGITS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const SUBSCRIPT_DIGITS = '₀₁₂₃₄₅₆₇₈₉';

/** Characters we do not read but can say what to type instead (hint ids, see messages-parse.ts). */
const CHAR_HINTS: Readonly<Record<string, string>> = {
  '×': 'cross',
  '÷': 'divide',
  '–': 'minus',
  '—': 'minus',
  '‐': 'minus',
  '‑': 'minus',
  º: 'degree',
  '˚': 'degree',
  '{': 'braces',
  '}': 'braces',
  '\\': 'latex',
  "'": 'prime',
  '′': 'prime',
  '″': 'prime',
  _: 'subscript',
  '∙': 'dot',
  '•': 'dot',
  '∗': 'star',
  '"': 'prime',
  [OMICRON]: 'omicron',
};

function isDigit(ch: string | undefined): boolean {
  return ch !== undefined && ch >= '0' && ch <= '9';
}

function isGreek(ch: string): boolean {
  return ((ch >= 'α' && ch <= 'ω') || ch in GREEK_VARIANTS) && ch !== OMICRON;
}

function isLetter(ch: string | undefined): boolean {
  return ch !== undefined && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || isGreek(ch));
}

/** Exact decimal text without redundant zeros: ('007', '50') → '7.5'. */
export function normalizeDecimal(intDigits: string, fracDigits: string): string {
  const int = intDigits.replace(/^0+/, '') || '0';
  const frac = fracDigits.replace(/0+$/, '');
  return frac === '' ? int : `${int}.${frac}`;
}

/** Levenshtein distance, for "did you mean …?" */
function editDistance(a: string, b: string): number {
  let prev = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const row = [i];
    for (let j = 1; j <= b.length; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      row.push(Math.min((prev[j] ?? 0) + 1, (row[j - 1] ?? 0) + 1, (prev[j - 1] ?? 0) + cost));
    }
    prev = row;
  }
  return prev[b.length] ?? 0;
}

/** The function a mistyped word most likely means, or null. */
export function suggestFunction(word: string, grammar: Grammar): string | null {
  const lower = word.toLowerCase();
  if (grammar.functions.has(lower)) return lower;
  const alias = grammar.aliases.get(lower);
  if (alias !== undefined) return alias;
  const names = grammar.words.filter((w) => grammar.functions.has(w));
  const prefix = names.find((name) => name.length >= 3 && lower.startsWith(name));
  if (prefix) return prefix;
  let best: string | null = null;
  let bestDistance = lower.length <= 4 ? 1 : 2;
  for (const name of grammar.functions.keys()) {
    const d = editDistance(lower, name);
    if (d <= bestDistance && (best === null || d < bestDistance)) {
      best = name;
      bestDistance = d;
    }
  }
  return best;
}

/** Splits a run of letters into known words and single letters (see the header). */
function splitLetters(run: string, offset: number, grammar: Grammar): Piece[] {
  const pieces: Piece[] = [];
  let i = 0;
  while (i < run.length) {
    const start = offset + i;
    const word = grammar.words.find((w) => run.startsWith(w, i));
    if (word !== undefined) {
      const end = start + word.length;
      if (grammar.functions.has(word)) pieces.push({ kind: 'function', name: word, start, end });
      else if (word === 'pi') pieces.push({ kind: 'constant', start, end });
      else if (word === 'deg') pieces.push({ kind: 'degree', start, end });
      else pieces.push({ kind: 'symbol', base: GREEK_NAMES[word] ?? word, start, end });
      i += word.length;
      continue;
    }
    const ch = run[i] ?? '';
    if (ch === 'i' || ch === 'j' || ch === 'k')
      pieces.push({ kind: 'unit', name: ch, start, end: start + 1 });
    else if (ch === 'π') pieces.push({ kind: 'constant', start, end: start + 1 });
    else pieces.push({ kind: 'symbol', base: GREEK_VARIANTS[ch] ?? ch, start, end: start + 1 });
    i += 1;
  }
  return pieces;
}

/** A piece that is a value by itself (may be a factor before a function, or a function's operand). */
function isValuePiece(piece: Piece): boolean {
  return piece.kind === 'symbol' || piece.kind === 'unit' || piece.kind === 'constant';
}

interface OpenBracket {
  readonly bracket: '(' | '[';
  /** whether a comma between digits directly inside this bracket is a decimal comma */
  readonly decimalComma: boolean;
}

/** Commas directly inside each `(` and `[`, keyed by its offset (a first pass, for the decimal comma). */
function countBracketCommas(input: string): Map<number, number> {
  const counts = new Map<number, number>();
  const stack: { bracket: string; at: number }[] = [];
  for (let i = 0; i < input.length; i++) {
    const ch = input[i];
    if (ch === '(' || ch === '[') {
      stack.push({ bracket: ch, at: i });
      counts.set(i, 0);
    } else if (ch === ')' || ch === ']') {
      const top = stack[stack.length - 1];
      if (top && top.bracket === (ch === ')' ? '(' : '[')) stack.pop();
    } else if (ch === ',') {
      const top = stack[stack.length - 1];
      if (top) counts.set(top.at, (counts.get(top.at) ?? 0) + 1);
    }
  }
  return counts;
}

/**
 * Splits `input` into tokens. The last token is `end`, or an `error` token if a character could not
 * be read (nothing after it is lexed).
 */
export function tokenize(input: string, grammar: Grammar): Token[] {
  return new Lexer(input, grammar).run();
}

class Lexer {
  private readonly tokens: Token[] = [];
  private readonly bracketCommas: Map<number, number>;
  private readonly stack: OpenBracket[] = [];
  private pos = 0;

  constructor(
    private readonly input: string,
    private readonly grammar: Grammar,
  ) {
    this.bracketCommas = countBracketCommas(input);
  }

  run(): Token[] {
    try {
      while (this.pos < this.input.length) this.next();
      this.push({ kind: 'end', start: this.input.length, end: this.input.length, text: '' });
    } catch (e) {
      if (!(e instanceof ParseFailure)) throw e;
      const { error } = e;
      const text = this.input.slice(error.start, error.end);
      this.tokens.push({ kind: 'error', error, start: error.start, end: error.end, text });
    }
    return this.tokens;
  }

  private push(token: Token): void {
    this.tokens.push(token);
  }

  private char(offset = 0): string | undefined {
    return this.input[this.pos + offset];
  }

  private decimalCommaAllowed(): boolean {
    return this.stack[this.stack.length - 1]?.decimalComma ?? true;
  }

  /** Reads one token (or skips white space) at `pos`. */
  private next(): void {
    const ch = this.char() ?? '';
    if (WHITESPACE.test(ch)) this.pos += 1;
    else if (NEWLINE.test(ch)) this.newline(ch);
    else if (isDigit(ch) || (ch === '.' && isDigit(this.char(1)))) this.number();
    else if (isLetter(ch)) this.word();
    else if (SUPERSCRIPT_DIGITS.includes(ch) || ch === '⁻') this.superscript(ch);
    else this.punctuation(ch);
  }

  private newline(ch: string): void {
    const start = this.pos;
    this.pos += ch === '\r' && this.char(1) === '\n' ? 2 : 1;
    if (this.stack.length === 0)
      this.push({ kind: 'separator', start, end: this.pos, text: this.input.slice(start, this.pos) });
  }

  private digits(): string {
    const start = this.pos;
    while (isDigit(this.char())) this.pos += 1;
    return this.input.slice(start, this.pos);
  }

  /** 12, 0.5, .5, 0,5 (decimal comma, see the header). */
  private number(): void {
    const start = this.pos;
    const intDigits = this.digits();
    let fracDigits = '';
    const isPoint = (c: string | undefined): boolean =>
      (c === '.' || (c === ',' && this.decimalCommaAllowed())) && isDigit(this.char(1));
    if (this.char() === '.' && !isDigit(this.char(1)))
      throw new ParseFailure(parseError('bad-number', start, this.pos + 1, { hint: 'trailing-point' }));
    if (isPoint(this.char())) {
      this.pos += 1;
      fracDigits = this.digits();
      if (isPoint(this.char())) {
        this.pos += 1;
        this.digits();
        throw new ParseFailure(parseError('bad-number', start, this.pos, { hint: 'two-points' }));
      }
    }
    this.rejectExponentNotation(start);
    const digits = intDigits.length + fracDigits.length;
    if (digits > MAX_NUMBER_DIGITS)
      throw new ParseFailure(
        parseError('number-too-long', start, this.pos, { digits, max: MAX_NUMBER_DIGITS }),
      );
    const value = normalizeDecimal(intDigits, fracDigits);
    this.push({ kind: 'number', value, start, end: this.pos, text: this.input.slice(start, this.pos) });
  }

  /** 1e3 would silently be 1·e₃ or 1·e·3: reject scientific notation instead of guessing. */
  private rejectExponentNotation(start: number): void {
    if (this.char() !== 'e' || !isDigit(this.char(1))) return;
    const mantissaEnd = this.pos;
    this.pos += 1;
    this.digits();
    const params = {
      text: this.input.slice(start, this.pos),
      mantissa: this.input.slice(start, mantissaEnd),
      exponent: this.input.slice(mantissaEnd + 1, this.pos),
    };
    throw new ParseFailure(parseError('exponent-notation', start, this.pos, params));
  }

  /** A run of letters: known words and single letters, the last symbol with subscript and primes. */
  private word(): void {
    const start = this.pos;
    while (isLetter(this.char())) this.pos += 1;
    const run = this.input.slice(start, this.pos);
    const pieces = splitLetters(run, start, this.grammar);
    const error = checkWord(run, pieces, start, this.pos, this.char() === '(', this.grammar);
    if (error) throw new ParseFailure(error);
    const last = pieces[pieces.length - 1];
    for (const piece of pieces.slice(0, -1)) this.push(pieceToken(piece, this.input, null, 0, piece.end));
    if (last === undefined) return;
    if (last.kind !== 'symbol') {
      this.push(pieceToken(last, this.input, null, 0, last.end));
      return;
    }
    const subscript = this.subscript(last);
    const primes = this.primes();
    this.push(pieceToken(last, this.input, subscript, primes, this.pos));
  }

  /** `q1`, `q_1`, `q₁`: the digits of a single-letter symbol's subscript, or null. */
  private subscript(symbol: Piece): string | null {
    if (this.char() === '_') {
      if (!isDigit(this.char(1))) {
        this.push(pieceToken(symbol, this.input, null, 0, this.pos));
        throw new ParseFailure(parseError('bad-subscript', this.pos, this.pos + 1));
      }
      this.pos += 1;
      return this.digits();
    }
    if (isDigit(this.char())) return this.digits();
    if (!SUBSCRIPT_DIGITS.includes(this.char() ?? '?')) return null;
    let subscript = '';
    while (SUBSCRIPT_DIGITS.includes(this.char() ?? '?')) {
      subscript += String(SUBSCRIPT_DIGITS.indexOf(this.char() ?? ''));
      this.pos += 1;
    }
    return subscript;
  }

  private primes(): number {
    let primes = 0;
    for (;;) {
      const p = this.char();
      if (p === "'" || p === '′') primes += 1;
      else if (p === '″') primes += 2;
      else return primes;
      this.pos += 1;
    }
  }

  /** ² ³ ⁻¹ …: a power written in superscript digits. */
  private superscript(ch: string): void {
    const start = this.pos;
    const negative = ch === '⁻';
    if (negative) this.pos += 1;
    const digitsStart = this.pos;
    let digits = '';
    while (SUPERSCRIPT_DIGITS.includes(this.char() ?? '?')) {
      digits += String(SUPERSCRIPT_DIGITS.indexOf(this.char() ?? ''));
      this.pos += 1;
    }
    if (digits === '') {
      const params = { char: ch, codePoint: 'U+207B', hint: 'superscript' };
      throw new ParseFailure(parseError('unexpected-char', start, start + 1, params));
    }
    if (digits.length > MAX_NUMBER_DIGITS) {
      const params = { digits: digits.length, max: MAX_NUMBER_DIGITS };
      throw new ParseFailure(parseError('number-too-long', digitsStart, this.pos, params));
    }
    const text = this.input.slice(start, this.pos);
    this.push({ kind: 'superscript', negative, digits, digitsStart, start, end: this.pos, text });
  }

  /** Operators, brackets, bars, commas and `;`; anything else is an unexpected character. */
  private punctuation(ch: string): void {
    const start = this.pos;
    const token = this.punctuationToken(ch, start);
    if (token === null) throw new ParseFailure(unexpectedChar(this.input, start));
    this.pos += 1;
    this.push(token);
  }

  private punctuationToken(ch: string, start: number): Token | null {
    const span = { start, end: start + 1, text: ch };
    switch (ch) {
      case '+':
      case '-':
      case '*':
      case '/':
      case '^':
      case '=':
        return { kind: 'op', op: ch, ...span };
      case '−':
        return { kind: 'op', op: '-', ...span };
      case '·':
      case '⋅':
        return { kind: 'op', op: '·', ...span };
      case '√':
        return { kind: 'radical', ...span };
      case '°':
        return { kind: 'degree', ...span };
      case '(':
      case '[':
        this.stack.push({ bracket: ch, decimalComma: this.openHasDecimalComma(start) });
        return { kind: 'open', bracket: ch, ...span };
      case ')':
      case ']': {
        const top = this.stack[this.stack.length - 1];
        if (top && top.bracket === (ch === ')' ? '(' : '[')) this.stack.pop();
        return { kind: 'close', bracket: ch, ...span };
      }
      case '|':
      case '‖':
        return { kind: 'bar', bar: ch, ...span };
      case ',':
        return {
          kind: 'comma',
          betweenDigits: isDigit(this.input[start - 1]) && isDigit(this.char(1)),
          ...span,
        };
      case ';':
        return { kind: 'separator', ...span };
    }
    return null;
  }

  /**
   * The comma can be a separator in a call of a function of several arguments, or when the bracket
   * holds more than one comma: (x, y, z), [s, x, y, z], slerp(a, b, t).
   */
  private openHasDecimalComma(start: number): boolean {
    const previous = this.tokens[this.tokens.length - 1];
    const arity = previous?.kind === 'function' ? (this.grammar.functions.get(previous.name)?.arity ?? 1) : 1;
    return arity <= 1 && this.bracketCommas.get(start) === 1;
  }
}

function unexpectedChar(input: string, start: number): ParseError {
  const codePoint = input.codePointAt(start) ?? 0;
  const char = String.fromCodePoint(codePoint);
  const params: Record<string, string | number> = {
    char,
    codePoint: `U+${codePoint.toString(16).toUpperCase().padStart(4, '0')}`,
  };
  // an invisible format character (a bidi override, a zero-width joiner) is named, never echoed
  if (/\p{Cf}/u.test(char)) {
    params.char = params.codePoint!;
    params.hint = 'invisible';
  }
  const hint = CHAR_HINTS[char];
  if (hint !== undefined) params.hint = hint;
  return parseError('unexpected-char', start, start + char.length, params);
}

/** The rules for words (see the header): returns the error for a word we cannot read, or null. */
function checkWord(
  run: string,
  pieces: readonly Piece[],
  start: number,
  end: number,
  beforeParen: boolean,
  grammar: Grammar,
): ParseError | null {
  if (beforeParen && pieces.length >= 2) {
    const last = pieces[pieces.length - 1];
    const factorsBefore = pieces.slice(0, -1).every(isValuePiece);
    if (last?.kind !== 'function' || !factorsBefore) {
      const suggestion = suggestFunction(run, grammar);
      if (suggestion !== null) return parseError('unknown-function', start, end, { name: run, suggestion });
      const product = pieces.map((p) => run.slice(p.start - start, p.end - start)).join('·');
      return parseError('unknown-function', start, end, { name: run, hint: 'product', product });
    }
  }
  for (let idx = 0; idx < pieces.length - 1; idx++) {
    const piece = pieces[idx];
    const next = pieces[idx + 1];
    if (piece?.kind !== 'function' || next === undefined) continue;
    const operandIsLast = idx + 1 === pieces.length - 1;
    if (!operandIsLast || !isValuePiece(next)) {
      return parseError('unknown-function', start, end, {
        name: run,
        suggestion: piece.name,
        hint: 'parentheses',
      });
    }
  }
  return null;
}

function pieceToken(
  piece: Piece,
  input: string,
  subscript: string | null,
  primes: number,
  end: number,
): Token {
  const { start } = piece;
  const text = input.slice(start, end);
  switch (piece.kind) {
    case 'function':
      return { kind: 'function', name: piece.name, start, end, text };
    case 'constant':
      return { kind: 'constant', name: 'pi', start, end, text };
    case 'degree':
      return { kind: 'degree', start, end, text };
    case 'unit':
      return { kind: 'unit', name: piece.name, start, end, text };
    case 'symbol': {
      const name = piece.base + (subscript === null ? '' : `_${subscript}`) + "'".repeat(primes);
      return { kind: 'symbol', name, base: piece.base, subscript, primes, start, end, text };
    }
  }
}
