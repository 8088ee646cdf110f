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
import { FUNCTION_ARITY, FUNCTION_NAMES, isFunctionName, type FunctionName, type UnitName } from './ast';
import { parseError, type ParseError } from './parse-error';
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
    | { readonly kind: 'function'; readonly name: FunctionName }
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

/** Spelled Greek letters and the character each one stands for. */
export const GREEK_NAMES: Readonly<Record<string, string>> = {
  theta: 'θ',
  alpha: 'α',
  beta: 'β',
  gamma: 'γ',
  phi: 'φ',
  psi: 'ψ',
  omega: 'ω',
};

/** Variant Greek letters, normalised to the usual form. */
const GREEK_VARIANTS: Readonly<Record<string, string>> = { ϑ: 'θ', ϕ: 'φ' };

type Piece =
  | { kind: 'function'; name: FunctionName; start: number; end: number }
  | { kind: 'constant'; start: number; end: number }
  | { kind: 'degree'; start: number; end: number }
  | { kind: 'unit'; name: UnitName; start: number; end: number }
  | { kind: 'symbol'; base: string; start: number; end: number };

/** Known words, longest first, so that `normalize` wins over `norm`. */
const KNOWN_WORDS: readonly string[] = [...FUNCTION_NAMES, 'pi', 'deg', ...Object.keys(GREEK_NAMES)].sort(
  (a, b) => b.length - a.length,
);

/** Words people type for a function we have under another name. */
const FUNCTION_ALIASES: Readonly<Record<string, FunctionName>> = {
  ln: 'log',
  abs: 'norm',
  length: 'norm',
  conjugate: 'conj',
  inverse: 'inv',
  root: 'sqrt',
  sqr: 'sqrt',
  rotate: 'rot',
  rotation: 'rot',
  lerp: 'slerp',
  normalise: 'normalize',
  unit: 'normalize',
};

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
};

function isDigit(ch: string | undefined): boolean {
  return ch !== undefined && ch >= '0' && ch <= '9';
}

function isGreek(ch: string): boolean {
  return (ch >= 'α' && ch <= 'ω') || ch in GREEK_VARIANTS;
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
export function suggestFunction(word: string): FunctionName | null {
  const lower = word.toLowerCase();
  if (isFunctionName(lower)) return lower;
  const alias = FUNCTION_ALIASES[lower];
  if (alias) return alias;
  const prefix = [...FUNCTION_NAMES]
    .sort((a, b) => b.length - a.length)
    .find((name) => name.length >= 3 && lower.startsWith(name));
  if (prefix) return prefix;
  let best: FunctionName | null = null;
  let bestDistance = lower.length <= 4 ? 1 : 2;
  for (const name of FUNCTION_NAMES) {
    const d = editDistance(lower, name);
    if (d <= bestDistance && (best === null || d < bestDistance)) {
      best = name;
      bestDistance = d;
    }
  }
  return best;
}

/** Splits a run of letters into known words and single letters (see the header). */
function splitLetters(run: string, offset: number): Piece[] {
  const pieces: Piece[] = [];
  let i = 0;
  while (i < run.length) {
    const start = offset + i;
    const word = KNOWN_WORDS.find((w) => run.startsWith(w, i));
    if (word !== undefined) {
      const end = start + word.length;
      if (isFunctionName(word)) pieces.push({ kind: 'function', name: word, start, end });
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
export function tokenize(input: string): Token[] {
  const tokens: Token[] = [];
  const bracketCommas = countBracketCommas(input);
  const stack: OpenBracket[] = [];
  let pos = 0;

  const push = (token: Token): void => {
    tokens.push(token);
  };
  const fail = (error: ParseError): Token[] => {
    tokens.push({
      kind: 'error',
      error,
      start: error.start,
      end: error.end,
      text: input.slice(error.start, error.end),
    });
    return tokens;
  };
  const decimalCommaAllowed = (): boolean => stack[stack.length - 1]?.decimalComma ?? true;

  while (pos < input.length) {
    const start = pos;
    const ch = input[pos] ?? '';

    if (WHITESPACE.test(ch)) {
      pos += 1;
      continue;
    }
    if (NEWLINE.test(ch)) {
      pos += ch === '\r' && input[pos + 1] === '\n' ? 2 : 1;
      if (stack.length === 0) push({ kind: 'separator', start, end: pos, text: input.slice(start, pos) });
      continue;
    }

    // numbers: 12, 0.5, .5, 0,5 (decimal comma, see header)
    if (isDigit(ch) || (ch === '.' && isDigit(input[pos + 1]))) {
      while (isDigit(input[pos])) pos += 1;
      const intDigits = input.slice(start, pos);
      let fracDigits = '';
      const sep = input[pos];
      if (sep === '.' && !isDigit(input[pos + 1])) {
        return fail(parseError('bad-number', start, pos + 1, { hint: 'trailing-point' }));
      }
      if ((sep === '.' || (sep === ',' && decimalCommaAllowed())) && isDigit(input[pos + 1])) {
        const fracStart = pos + 1;
        pos = fracStart;
        while (isDigit(input[pos])) pos += 1;
        fracDigits = input.slice(fracStart, pos);
        const again = input[pos];
        if ((again === '.' || (again === ',' && decimalCommaAllowed())) && isDigit(input[pos + 1])) {
          let end = pos + 1;
          while (isDigit(input[end])) end += 1;
          return fail(parseError('bad-number', start, end, { hint: 'two-points' }));
        }
      }
      // 1e3 would silently be 1·e₃ or 1·e·3: reject scientific notation instead of guessing
      if (input[pos] === 'e' && isDigit(input[pos + 1])) {
        let end = pos + 1;
        while (isDigit(input[end])) end += 1;
        return fail(
          parseError('exponent-notation', start, end, {
            text: input.slice(start, end),
            mantissa: input.slice(start, pos),
            exponent: input.slice(pos + 1, end),
          }),
        );
      }
      const digits = intDigits.length + fracDigits.length;
      if (digits > MAX_NUMBER_DIGITS) {
        return fail(parseError('number-too-long', start, pos, { digits, max: MAX_NUMBER_DIGITS }));
      }
      push({
        kind: 'number',
        value: normalizeDecimal(intDigits, fracDigits),
        start,
        end: pos,
        text: input.slice(start, pos),
      });
      continue;
    }

    if (isLetter(ch)) {
      while (isLetter(input[pos])) pos += 1;
      const run = input.slice(start, pos);
      const pieces = splitLetters(run, start);
      const error = checkWord(run, pieces, start, pos, input[pos] === '(');
      if (error) return fail(error);
      const last = pieces[pieces.length - 1];
      for (const piece of pieces.slice(0, -1)) push(pieceToken(piece, input, null, 0, piece.end));
      if (last === undefined) continue;
      if (last.kind !== 'symbol') {
        push(pieceToken(last, input, null, 0, last.end));
        continue;
      }
      // subscript and primes of a single-letter symbol
      let subscript: string | null = null;
      if (input[pos] === '_') {
        if (!isDigit(input[pos + 1])) {
          push(pieceToken(last, input, null, 0, pos));
          return fail(parseError('bad-subscript', pos, pos + 1));
        }
        const subStart = pos + 1;
        pos = subStart;
        while (isDigit(input[pos])) pos += 1;
        subscript = input.slice(subStart, pos);
      } else if (isDigit(input[pos])) {
        const subStart = pos;
        while (isDigit(input[pos])) pos += 1;
        subscript = input.slice(subStart, pos);
      } else if (SUBSCRIPT_DIGITS.includes(input[pos] ?? '?')) {
        subscript = '';
        while (SUBSCRIPT_DIGITS.includes(input[pos] ?? '?')) {
          subscript += String(SUBSCRIPT_DIGITS.indexOf(input[pos] ?? ''));
          pos += 1;
        }
      }
      let primes = 0;
      for (;;) {
        const p = input[pos];
        if (p === "'" || p === '′') primes += 1;
        else if (p === '″') primes += 2;
        else break;
        pos += 1;
      }
      push(pieceToken(last, input, subscript, primes, pos));
      continue;
    }

    const superDigit = SUPERSCRIPT_DIGITS.indexOf(ch);
    if (superDigit >= 0 || ch === '⁻') {
      const negative = ch === '⁻';
      if (negative) pos += 1;
      const digitsStart = pos;
      let digits = '';
      while (SUPERSCRIPT_DIGITS.includes(input[pos] ?? '?')) {
        digits += String(SUPERSCRIPT_DIGITS.indexOf(input[pos] ?? ''));
        pos += 1;
      }
      if (digits === '')
        return fail(
          parseError('unexpected-char', start, start + 1, {
            char: ch,
            codePoint: 'U+207B',
            hint: 'superscript',
          }),
        );
      if (digits.length > MAX_NUMBER_DIGITS) {
        return fail(
          parseError('number-too-long', digitsStart, pos, { digits: digits.length, max: MAX_NUMBER_DIGITS }),
        );
      }
      push({
        kind: 'superscript',
        negative,
        digits,
        digitsStart,
        start,
        end: pos,
        text: input.slice(start, pos),
      });
      continue;
    }

    pos += 1;
    const text = ch;
    switch (ch) {
      case '+':
      case '-':
      case '*':
      case '/':
      case '^':
      case '=':
        push({ kind: 'op', op: ch, start, end: pos, text });
        continue;
      case '−':
        push({ kind: 'op', op: '-', start, end: pos, text });
        continue;
      case '·':
      case '⋅':
        push({ kind: 'op', op: '·', start, end: pos, text });
        continue;
      case '√':
        push({ kind: 'radical', start, end: pos, text });
        continue;
      case '°':
        push({ kind: 'degree', start, end: pos, text });
        continue;
      case '(':
      case '[': {
        // the comma can be a separator in a call of a function of several arguments, or when the
        // bracket holds more than one comma: (x, y, z), [s, x, y, z], slerp(a, b, t)
        const previous = tokens[tokens.length - 1];
        const multiArgCall = previous?.kind === 'function' && FUNCTION_ARITY[previous.name] > 1;
        const decimalComma = !multiArgCall && bracketCommas.get(start) === 1;
        stack.push({ bracket: ch, decimalComma });
        push({ kind: 'open', bracket: ch, start, end: pos, text });
        continue;
      }
      case ')':
      case ']': {
        const top = stack[stack.length - 1];
        if (top && top.bracket === (ch === ')' ? '(' : '[')) stack.pop();
        push({ kind: 'close', bracket: ch, start, end: pos, text });
        continue;
      }
      case '|':
      case '‖':
        push({ kind: 'bar', bar: ch, start, end: pos, text });
        continue;
      case ',':
        push({
          kind: 'comma',
          betweenDigits: isDigit(input[start - 1]) && isDigit(input[pos]),
          start,
          end: pos,
          text,
        });
        continue;
      case ';':
        push({ kind: 'separator', start, end: pos, text });
        continue;
    }
    const codePoint = input.codePointAt(start) ?? 0;
    const char = String.fromCodePoint(codePoint);
    const params: Record<string, string | number> = {
      char,
      codePoint: `U+${codePoint.toString(16).toUpperCase().padStart(4, '0')}`,
    };
    const hint = CHAR_HINTS[char];
    if (hint !== undefined) params.hint = hint;
    return fail(parseError('unexpected-char', start, start + char.length, params));
  }
  push({ kind: 'end', start: input.length, end: input.length, text: '' });
  return tokens;
}

/** The rules for words (see the header): returns the error for a word we cannot read, or null. */
function checkWord(
  run: string,
  pieces: readonly Piece[],
  start: number,
  end: number,
  beforeParen: boolean,
): ParseError | null {
  if (beforeParen && pieces.length >= 2) {
    const last = pieces[pieces.length - 1];
    const factorsBefore = pieces.slice(0, -1).every(isValuePiece);
    if (last?.kind !== 'function' || !factorsBefore) {
      const suggestion = suggestFunction(run);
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
