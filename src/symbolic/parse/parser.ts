// The parser of the quaternion language: a hand-written recursive descent with one function per
// precedence level (as mathjs's src/expression/parse.js), over the tokens of ./lexer, building the
// plain-data AST of ./ast. parse() never throws: every problem is a ParseError value with the exact
// source range to mark.
//
// Grammar (EBNF; SEP is `;` or a newline outside brackets):
//
//   program    := statement (SEP statement)*                      empty statements are dropped
//   statement  := SYMBOL '=' sum | sum
//   sum        := product (('+' | '-') product)*
//   product    := unary (('*' | '·' | '/') unary | juxtaposed)*    one level, left-associative
//   juxtaposed := power                                            see "Juxtaposition" below
//   unary      := ('+' | '-') unary | power
//   power      := primary postfix*
//   postfix    := '°' | 'deg' | '*' (conjugate, see below) | '^' '*' | '^' exponent | SUPERSCRIPT
//   exponent   := ('+' | '-') exponent | primary ['^' exponent]    the inner `^` not followed by `*`
//   primary    := NUMBER | UNIT | SYMBOL | CONSTANT
//               | '(' sum ')' | '(' sum ',' sum ',' sum ')'        group | vector
//               | '[' sum ']' | '[' sum ',' sum ']' | '[' sum ',' sum ',' sum ',' sum ']'
//               | '|' sum '|' | '‖' sum '‖'
//               | FUNCTION [fpower] ('(' sum (',' sum)* ')' | tight)
//               | '√' ('(' sum ')' | tight)
//   fpower     := '^' INTEGER | SUPERSCRIPT                        only cos, sin, tan: cos²(30°)
//   tight      := '√' tight | (NUMBER | UNIT | SYMBOL | CONSTANT) ('°' | 'deg' | '^' exponent | SUPERSCRIPT)*
//
// How things bind, weakest first: `=`; `+ -`; `* · /` and juxtaposition (one level, left to right:
// `7/2x` = (7/2)·x, `1/2i` = (1/2)·i); unary sign (`-q^2` = −(q²), `-2i` = (−2)·i); postfix and `^`
// (`2i^2` = 2·(i²), `q^2*` = (q²)*, `q*^2` = (q*)², `a^b^c` = a^(b^c), `q^-1`, `2^-3^2` = 2^(−(3²))).
//
// Juxtaposition multiplies without an operator: `2i`, `xi`, `ix`, `(1 + j + k)(1 + i)`, `2√3`,
// `k cos(30°)`, `a(b + c)`. The right operand must not start with a sign or a number: `2 3` and
// `(1 + i) 2` are 'missing-operator' (write `2·3`).
//
// Conjugate star. A `*` written directly after an operand (no space before it) is the postfix
// conjugate when a space or the end follows it, or when what follows cannot start an operand:
// `q*`, `q · p · q*`, `(q*)`, `q*·p`, `q**` (conjugate twice), `q* - p` = q* − p, `q* p` = q*·p.
// Every other `*` multiplies: `q*p`, `q * p`, `q*-p` = q·(−p), `q * -p`, `q*p*conj(q)`.
// `q^*` is the conjugate too. `q**2` is 'double-star' (use `^` for powers).
//
// Functions. `f(a, b)` with the arity of the grammar ('wrong-arity' otherwise). A one-argument
// function may take a single tight operand without parentheses: a number, unit, symbol or constant
// with its degree sign and power (`cos 30°`, `cos θ`, `sinx`, `√3`, `√x`, `cos x^2` = cos(x²)); the
// product goes on outside (`sin α cos β` = sin(α)·cos(β), `√3 i` = √3·i, `√3x` = √3·x). When something
// follows such an operand with no space (`cos 2θ`, `cos θ(1 + i)`), it is 'ambiguous-function-argument'.
// cos, sin and tan may be raised to a positive whole power before the argument: `cos²(30°)`, `cos^2 θ`.
//
// Brackets. `(a)` is a group, `(x, y, z)` a vector; `[s, v]` and `[s, (x, y, z)]` a quaternion
// (form 'pair'), `[s, x, y, z]` a quaternion (form 'components'); `[a]` around a single expression is
// only a grouping, as the paper writes `[cos(30°) - 0,5k]` and `[2 · j + 6 · k]`. `|q|` and `‖q‖` are the
// norm. Where an operand must come (at the start, after an operator or an opening bracket) a bar
// opens (`||q||`, `|a - |b||`); after an operand it closes when a bar of its kind is open in the
// current bracket, and otherwise opens a juxtaposed norm (`2|q|`, `|p||q|`).
import type { FunctionSyntax, Grammar } from './grammar';
import { type Expr, type NumberNode, type Program, type Span, type Statement, type SymbolNode } from './ast';
import { lineColumn, parseError, ParseFailure, type ParseErrorCode, type ParseResult } from './parse-error';
import { normalizeDecimal, tokenize, type Token } from './lexer';
import { MAX_INPUT_LENGTH, MAX_NESTING, MAX_STATEMENTS } from './limits';

/**
 * Parses a whole input (one or more statements). Never throws.
 * @example parse('q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)')
 */
export function parse(input: string, grammar: Grammar): ParseResult {
  try {
    if (typeof input !== 'string') {
      return { ok: false, error: parseError('internal-error', 0, 0, { detail: 'input is not a string' }) };
    }
    if (input.length > MAX_INPUT_LENGTH) {
      const params = { length: input.length, max: MAX_INPUT_LENGTH };
      return { ok: false, error: parseError('too-long', MAX_INPUT_LENGTH, input.length, params) };
    }
    return { ok: true, program: new Parser(input, tokenize(input, grammar), grammar).parseProgram() };
  } catch (e) {
    if (e instanceof ParseFailure) return { ok: false, error: e.error };
    const detail = e instanceof Error ? e.message : 'unknown';
    const end = typeof input === 'string' ? input.length : 0;
    return { ok: false, error: parseError('internal-error', 0, end, { detail }) };
  }
}

function fail(code: ParseErrorCode, span: Span, params: Record<string, string | number> = {}): ParseFailure {
  return new ParseFailure(parseError(code, span.start, span.end, params));
}

function isOp(token: Token, ...ops: string[]): boolean {
  return token.kind === 'op' && ops.includes(token.op);
}

function isSign(token: Token): boolean {
  return isOp(token, '+', '-');
}

type Bar = '|' | '‖';

class Parser {
  private pos = 0;
  private depth = 0;
  /** bars of each kind open in the current bracket context (a `|` in operand position closes then) */
  private openBars: Record<Bar, number> = { '|': 0, '‖': 0 };

  constructor(
    private readonly input: string,
    private readonly tokens: readonly Token[],
    private readonly grammar: Grammar,
  ) {}

  private syntaxOf(name: string): FunctionSyntax {
    const syntax = this.grammar.functions.get(name);
    if (syntax === undefined)
      throw fail('internal-error', { start: 0, end: 0 }, { detail: `no function ${name}` });
    return syntax;
  }

  // ---- token access ----------------------------------------------------------------------------

  /** The token `offset` ahead; an error token from the lexer is reported as soon as it is looked at. */
  private token(offset = 0): Token {
    const index = Math.min(this.pos + offset, this.tokens.length - 1);
    const token = this.tokens[index];
    if (token === undefined) throw fail('internal-error', { start: 0, end: 0 }, { detail: 'no tokens' });
    if (token.kind === 'error') throw new ParseFailure(token.error);
    return token;
  }

  private advance(): Token {
    const token = this.token();
    if (token.kind !== 'end') this.pos += 1;
    return token;
  }

  private previous(): Token | undefined {
    return this.tokens[this.pos - 1];
  }

  private enter(at: Span): void {
    this.depth += 1;
    if (this.depth > MAX_NESTING) throw fail('too-deep', at, { max: MAX_NESTING });
  }

  private leave(): void {
    this.depth -= 1;
  }

  /** Runs `body` as a new bracket context: bars opened outside do not close inside. */
  private inBrackets<T>(body: () => T): T {
    const saved = this.openBars;
    this.openBars = { '|': 0, '‖': 0 };
    try {
      return body();
    } finally {
      this.openBars = saved;
    }
  }

  /** Can `token` start an operand that juxtaposition multiplies (so: no sign, no number)? */
  private startsJuxtaposed(token: Token): boolean {
    switch (token.kind) {
      case 'unit':
      case 'symbol':
      case 'constant':
      case 'function':
      case 'radical':
        return true;
      case 'open':
        return true;
      case 'bar':
        return this.openBars[token.bar] === 0;
      default:
        return false;
    }
  }

  private startsOperand(token: Token): boolean {
    return token.kind === 'number' || this.startsJuxtaposed(token);
  }

  private startsTight(token: Token): boolean {
    return ['number', 'unit', 'symbol', 'constant', 'radical'].includes(token.kind);
  }

  /** After consuming operator `op`, make sure an operand (possibly signed) follows. */
  private expectOperandAfter(op: Token): void {
    const next = this.token();
    // after an operator a bar can only open (`|a - |b||`)
    if (this.startsOperand(next) || isSign(next) || next.kind === 'bar') return;
    const params: Record<string, string | number> = { op: op.text };
    const before = this.tokens[this.pos - 2];
    const closes =
      next.kind === 'end' || next.kind === 'close' || next.kind === 'separator' || next.kind === 'comma';
    if (isOp(op, '*') && before !== undefined && before.end < op.start && closes)
      params.hint = 'conjugate-space';
    throw fail('missing-operand', op, params);
  }

  private positionParams(offset: number): Record<string, number> {
    const { line, column } = lineColumn(this.input, offset);
    return { open: offset, openLine: line, openColumn: column };
  }

  /** The error for a token that cannot start or continue anything here. */
  private unexpected(token: Token): ParseFailure {
    if (token.kind === 'close' || (token.kind === 'bar' && this.openBars[token.bar] === 0)) {
      return fail('unmatched-bracket', token, { found: token.text });
    }
    const params: Record<string, string | number> = { found: token.text };
    if (token.kind === 'comma') params.hint = 'comma';
    if (isOp(token, '=')) params.hint = 'one-assignment';
    return fail('unexpected-token', token, params);
  }

  /** Right after an opening bracket: the input must not end here. */
  private expectContent(open: Token, close: ')' | ']' | Bar): void {
    if (this.token().kind === 'end') {
      const params = { ...this.positionParams(open.start), bracket: open.text, close };
      throw fail('unclosed-paren', open, params);
    }
  }

  private expectClose(open: Token, close: ')' | ']' | Bar): Token {
    const token = this.token();
    const closes =
      close === '|' || close === '‖'
        ? token.kind === 'bar' && token.bar === close
        : token.kind === 'close' && token.bracket === close;
    if (closes) return this.advance();
    const params: Record<string, string | number> = {
      ...this.positionParams(open.start),
      bracket: open.text,
      close,
    };
    if (token.kind === 'end') throw fail('unclosed-paren', open, params);
    params.found = token.text;
    throw fail('unclosed-paren', token, params);
  }

  // ---- statements ------------------------------------------------------------------------------

  parseProgram(): Program {
    const statements: Statement[] = [];
    for (;;) {
      while (this.token().kind === 'separator') this.advance();
      const first = this.token();
      if (first.kind === 'end') break;
      if (statements.length >= MAX_STATEMENTS)
        throw fail('too-many-statements', first, { max: MAX_STATEMENTS });
      statements.push(this.parseStatement());
      const after = this.token();
      if (after.kind !== 'separator' && after.kind !== 'end') throw this.unexpected(after);
    }
    return { type: 'program', statements, start: 0, end: this.input.length };
  }

  private parseStatement(): Statement {
    const first = this.token();
    const second = this.token(1);
    if (isOp(second, '=')) {
      if (first.kind === 'symbol') {
        this.advance();
        const eq = this.advance();
        this.expectOperandAfter(eq);
        const value = this.parseSum();
        const target = this.symbolNode(first);
        return {
          type: 'assign',
          name: first.name,
          nameStart: first.start,
          nameEnd: first.end,
          target,
          value,
          start: first.start,
          end: value.end,
        };
      }
      if (first.kind === 'unit') throw fail('assign-to-unit', first, { name: first.name });
      if (first.kind === 'constant') throw fail('assign-to-constant', first, { name: first.text });
    }
    const value = this.parseSum();
    if (isOp(this.token(), '=')) throw fail('invalid-assignment', value);
    return { type: 'expression', value, start: value.start, end: value.end };
  }

  // ---- precedence levels -----------------------------------------------------------------------

  private parseSum(): Expr {
    let left = this.parseProduct();
    for (let op = this.token(); isOp(op, '+', '-'); op = this.token()) {
      this.advance();
      this.expectOperandAfter(op);
      const right = this.parseProduct();
      left = {
        type: 'binary',
        op: op.text === '+' ? '+' : '-',
        left,
        right,
        implicit: false,
        start: left.start,
        end: right.end,
      };
    }
    return left;
  }

  private parseProduct(): Expr {
    let left = this.parseUnary();
    for (;;) {
      const token = this.token();
      if (isOp(token, '*', '·', '/')) {
        this.advance();
        this.expectOperandAfter(token);
        const right = this.parseUnary();
        const op = isOp(token, '/') ? '/' : '*';
        left = { type: 'binary', op, left, right, implicit: false, start: left.start, end: right.end };
      } else if (this.startsJuxtaposed(token)) {
        const right = this.parsePower();
        left = { type: 'binary', op: '*', left, right, implicit: true, start: left.start, end: right.end };
      } else if (token.kind === 'number') {
        throw fail('missing-operator', token, { found: token.text });
      } else {
        return left;
      }
    }
  }

  private parseUnary(): Expr {
    const token = this.token();
    if (!isSign(token)) return this.parsePower();
    this.advance();
    this.enter(token);
    this.expectOperandAfter(token);
    const arg = this.parseUnary();
    this.leave();
    return { type: 'unary', op: token.text === '+' ? '+' : '-', arg, start: token.start, end: arg.end };
  }

  private parsePower(): Expr {
    return this.parsePostfix(this.parsePrimary());
  }

  private parsePostfix(base: Expr): Expr {
    let node = base;
    for (;;) {
      const token = this.token();
      if (token.kind === 'degree') {
        this.advance();
        node = { type: 'degrees', arg: node, start: node.start, end: token.end };
      } else if (isOp(token, '*') && this.isConjugateStar()) {
        const next = this.token(1);
        if (isOp(next, '*') && next.start === token.end) {
          const after = this.token(2);
          if (after.kind === 'number' && after.start === next.end)
            throw fail('double-star', { start: token.start, end: next.end });
        }
        this.advance();
        node = { type: 'conjugate', arg: node, start: node.start, end: token.end };
      } else if (isOp(token, '^')) {
        const next = this.token(1);
        this.advance();
        if (isOp(next, '*')) {
          this.advance();
          node = { type: 'conjugate', arg: node, start: node.start, end: next.end };
        } else {
          this.expectOperandAfter(token);
          this.enter(token);
          const exponent = this.parseExponent();
          this.leave();
          node = { type: 'power', base: node, exponent, start: node.start, end: exponent.end };
        }
      } else if (token.kind === 'superscript') {
        this.advance();
        const exponent = this.superscriptExponent(token);
        node = { type: 'power', base: node, exponent, start: node.start, end: token.end };
      } else {
        return node;
      }
    }
  }

  /** Is the `*` at the current position the postfix conjugate? (rule in the header) */
  private isConjugateStar(): boolean {
    const star = this.token();
    const previous = this.previous();
    if (previous === undefined || previous.end !== star.start) return false;
    const next = this.token(1);
    if (next.kind === 'end' || next.start !== star.end) return true;
    return !(this.startsOperand(next) || isSign(next));
  }

  private parseExponent(): Expr {
    const token = this.token();
    if (isSign(token)) {
      this.advance();
      this.enter(token);
      this.expectOperandAfter(token);
      const arg = this.parseExponent();
      this.leave();
      return { type: 'unary', op: token.text === '+' ? '+' : '-', arg, start: token.start, end: arg.end };
    }
    const base = this.parsePrimary();
    const hat = this.token();
    if (!isOp(hat, '^') || isOp(this.token(1), '*')) return base;
    this.advance();
    this.expectOperandAfter(hat);
    this.enter(hat);
    const exponent = this.parseExponent();
    this.leave();
    return { type: 'power', base, exponent, start: base.start, end: exponent.end };
  }

  private superscriptExponent(token: Token & { kind: 'superscript' }): Expr {
    const number: NumberNode = {
      type: 'number',
      value: normalizeDecimal(token.digits, ''),
      start: token.digitsStart,
      end: token.end,
    };
    if (!token.negative) return number;
    return { type: 'unary', op: '-', arg: number, start: token.start, end: token.end };
  }

  // ---- atoms -----------------------------------------------------------------------------------

  private parsePrimary(): Expr {
    const token = this.token();
    switch (token.kind) {
      case 'number':
      case 'unit':
      case 'symbol':
      case 'constant':
        this.advance();
        return this.atom(token);
      case 'function':
        return this.parseCall(token.name, false);
      case 'radical':
        return this.parseCall('sqrt', true);
      case 'open':
        return token.bracket === '(' ? this.parseParen() : this.parseBracket();
      case 'bar':
        return this.parseBars(token.bar);
      default:
        throw this.unexpected(token);
    }
  }

  private atom(token: Token): Expr {
    switch (token.kind) {
      case 'number':
        return { type: 'number', value: token.value, start: token.start, end: token.end };
      case 'unit':
        return { type: 'unit', name: token.name, start: token.start, end: token.end };
      case 'symbol':
        return this.symbolNode(token);
      case 'constant':
        return { type: 'constant', name: 'pi', start: token.start, end: token.end };
      default:
        throw this.unexpected(token);
    }
  }

  private symbolNode(token: Token & { kind: 'symbol' }): SymbolNode {
    const { name, base, subscript, primes, start, end } = token;
    return { type: 'symbol', name, base, subscript, primes, start, end };
  }

  /** `sum (',' sum)*` inside brackets; also reports whether a comma sat between two digits. */
  private parseList(): { items: Expr[]; digitComma: boolean } {
    const items = [this.parseSum()];
    let digitComma = false;
    for (let comma = this.token(); comma.kind === 'comma'; comma = this.token()) {
      digitComma ||= comma.betweenDigits;
      this.advance();
      this.expectOperandAfter(comma);
      items.push(this.parseSum());
    }
    return { items, digitComma };
  }

  private parseParen(): Expr {
    const open = this.advance();
    this.enter(open);
    this.expectContent(open, ')');
    const { items, digitComma, close } = this.inBrackets(() => {
      const closing = this.token();
      if (closing.kind === 'close' && closing.bracket === ')') {
        throw fail('empty-group', { start: open.start, end: closing.end }, { bracket: '(' });
      }
      const list = this.parseList();
      return { ...list, close: this.expectClose(open, ')') };
    });
    this.leave();
    const span = { start: open.start, end: close.end };
    const [a, b, c] = items;
    if (items.length === 1 && a) return { type: 'group', arg: a, bracket: '(', ...span };
    if (items.length === 3 && a && b && c) return { type: 'vector', items: [a, b, c], ...span };
    throw fail(
      'vector-size',
      span,
      digitComma ? { got: items.length, hint: 'decimal-comma' } : { got: items.length },
    );
  }

  private parseBracket(): Expr {
    const open = this.advance();
    this.enter(open);
    this.expectContent(open, ']');
    const { items, digitComma, close } = this.inBrackets(() => {
      const closing = this.token();
      if (closing.kind === 'close' && closing.bracket === ']') {
        throw fail('empty-group', { start: open.start, end: closing.end }, { bracket: '[' });
      }
      const list = this.parseList();
      return { ...list, close: this.expectClose(open, ']') };
    });
    this.leave();
    const span = { start: open.start, end: close.end };
    const [s, x, y, z] = items;
    if (items.length === 1 && s) return { type: 'group', arg: s, bracket: '[', ...span };
    if (items.length === 2 && s && x)
      return { type: 'quaternion', scalar: s, vector: x, form: 'pair', ...span };
    if (items.length === 4 && s && x && y && z) {
      const vector: Expr = { type: 'vector', items: [x, y, z], start: x.start, end: z.end };
      return { type: 'quaternion', scalar: s, vector, form: 'components', ...span };
    }
    throw fail(
      'bracket-entries',
      span,
      digitComma ? { got: items.length, hint: 'decimal-comma' } : { got: items.length },
    );
  }

  private parseBars(bar: Bar): Expr {
    const open = this.advance();
    this.enter(open);
    this.expectContent(open, bar);
    this.openBars[bar] += 1;
    const arg = this.parseSum();
    const close = this.expectClose(open, bar);
    this.openBars[bar] -= 1;
    this.leave();
    return { type: 'abs', arg, delimiter: bar, start: open.start, end: close.end };
  }

  /** A function call, or `√` (radical) as sqrt. */
  private parseCall(name: string, radical: boolean): Expr {
    const nameToken = this.advance();
    const syntax = this.syntaxOf(name);
    const power = radical ? null : this.parseFunctionPower(syntax);
    const { arity } = syntax;
    const displayName = radical ? '√' : name;
    const next = this.token();
    let args: Expr[];
    let end: number;
    if (next.kind === 'open' && next.bracket === '(') {
      this.advance();
      this.enter(next);
      this.expectContent(next, ')');
      const list = this.inBrackets(() => {
        const closing = this.token();
        const found =
          closing.kind === 'close' && closing.bracket === ')'
            ? { items: [], digitComma: false }
            : this.parseList();
        return { ...found, close: this.expectClose(next, ')') };
      });
      this.leave();
      args = list.items;
      end = list.close.end;
      if (args.length !== arity) {
        const params: Record<string, string | number> = {
          name: displayName,
          expected: arity,
          got: args.length,
        };
        if (list.digitComma) params.hint = 'decimal-comma';
        else if (syntax.arityHints?.[args.length] !== undefined)
          params.hint = syntax.arityHints[args.length]!;
        throw fail('wrong-arity', { start: nameToken.start, end }, params);
      }
    } else if (arity === 1 && this.startsTight(next)) {
      const operand = this.parseTight();
      const after = this.token();
      if (!radical && after.start === operand.end && this.startsOperand(after)) {
        const params = { name, operand: this.input.slice(operand.start, after.end) };
        throw fail('ambiguous-function-argument', { start: operand.start, end: after.end }, params);
      }
      args = [operand];
      end = operand.end;
    } else {
      throw fail('function-needs-argument', nameToken, { name: displayName, arity });
    }
    const call: Expr = {
      type: 'call',
      name,
      args,
      nameStart: nameToken.start,
      nameEnd: nameToken.end,
      start: nameToken.start,
      end,
    };
    if (power === null) return call;
    return { type: 'power', base: call, exponent: power, start: nameToken.start, end };
  }

  /** `cos²`, `sin^2`: a positive whole power written between a trig function and its argument. */
  private parseFunctionPower({ name, powerBeforeArgument }: FunctionSyntax): Expr | null {
    const token = this.token();
    if (token.kind === 'superscript') {
      if (!powerBeforeArgument || token.negative || /^0+$/.test(token.digits))
        throw fail('function-power', token, { name });
      this.advance();
      return this.superscriptExponent(token);
    }
    if (!isOp(token, '^')) return null;
    const exponent = this.token(1);
    const whole =
      exponent.kind === 'number' && /^[1-9][0-9]*$/.test(exponent.value) && exponent.start === token.end;
    if (!powerBeforeArgument || !whole) {
      throw fail(
        'function-power',
        { start: token.start, end: exponent.kind === 'end' ? token.end : exponent.end },
        { name },
      );
    }
    this.advance();
    this.advance();
    return this.atom(exponent);
  }

  /** A function's argument without parentheses (see the header). */
  private parseTight(): Expr {
    const token = this.token();
    if (token.kind === 'radical') {
      this.enter(token);
      const node = this.parseCall('sqrt', true);
      this.leave();
      return node;
    }
    this.advance();
    let node = this.atom(token);
    for (;;) {
      const next = this.token();
      if (next.kind === 'degree') {
        this.advance();
        node = { type: 'degrees', arg: node, start: node.start, end: next.end };
      } else if (isOp(next, '^') && !isOp(this.token(1), '*')) {
        this.advance();
        this.expectOperandAfter(next);
        this.enter(next);
        const exponent = this.parseExponent();
        this.leave();
        node = { type: 'power', base: node, exponent, start: node.start, end: exponent.end };
      } else if (next.kind === 'superscript') {
        this.advance();
        node = {
          type: 'power',
          base: node,
          exponent: this.superscriptExponent(next),
          start: node.start,
          end: next.end,
        };
      } else {
        return node;
      }
    }
  }
}
