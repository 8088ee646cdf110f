import { describe, expect, it } from 'vitest';
import { parse } from '../../../src/symbolic';
import { childrenOf, type Expr, type Program } from '../../../src/symbolic/parse/ast';
import type { ParseError, ParseErrorCode } from '../../../src/symbolic/parse/parse-error';
import {
  MAX_INPUT_LENGTH,
  MAX_NESTING,
  MAX_NUMBER_DIGITS,
  MAX_STATEMENTS,
} from '../../../src/symbolic/parse/limits';
import { describeParseError, formatParseError, parseMessages } from '../../../src/i18n/messages-parse';

// A compact s-expression printer, written for the tests (independent of the parser), so that the
// expected trees below are short and readable. `jx` is juxtaposition (implicit product), `star` the
// postfix conjugate q*, `(conj q)` the call, `paren`/`brack` a group in ( ) / [ ], `quat4` the
// bracket form [s, x, y, z].
function sx(e: Expr): string {
  switch (e.type) {
    case 'number':
    case 'unit':
    case 'symbol':
      return e.type === 'number' ? e.value : e.name;
    case 'constant':
      return 'pi';
    case 'degrees':
      return `(deg ${sx(e.arg)})`;
    case 'unary':
      return `(${e.op === '-' ? 'neg' : 'pos'} ${sx(e.arg)})`;
    case 'binary':
      return `(${e.implicit ? 'jx' : e.op} ${sx(e.left)} ${sx(e.right)})`;
    case 'power':
      return `(^ ${sx(e.base)} ${sx(e.exponent)})`;
    case 'conjugate':
      return `(star ${sx(e.arg)})`;
    case 'call':
      return `(${[e.name, ...e.args.map(sx)].join(' ')})`;
    case 'abs':
      return `(${e.delimiter === '|' ? 'abs' : 'norm‖'} ${sx(e.arg)})`;
    case 'quaternion':
      return `(${e.form === 'pair' ? 'quat' : 'quat4'} ${sx(e.scalar)} ${sx(e.vector)})`;
    case 'vector':
      return `(vec ${e.items.map(sx).join(' ')})`;
    case 'group':
      return `(${e.bracket === '(' ? 'paren' : 'brack'} ${sx(e.arg)})`;
  }
}

function sxProgram(program: Program): string {
  return program.statements
    .map((s) => (s.type === 'assign' ? `(= ${s.name} ${sx(s.value)})` : sx(s.value)))
    .join(' ; ');
}

function tree(input: string): string {
  const result = parse(input);
  if (!result.ok) throw new Error(`${input}: ${result.error.code} ${JSON.stringify(result.error)}`);
  return sxProgram(result.program);
}

function failure(input: string): ParseError {
  const result = parse(input);
  if (result.ok) throw new Error(`${input} parsed: ${sxProgram(result.program)}`);
  return result.error;
}

describe('the paper and the issue, verbatim', () => {
  it.each([
    ['s + ix + jy + kz', '(+ (+ (+ s (jx i x)) (jx j y)) (jx k z))'],
    ['s + xi + yj + zk', '(+ (+ (+ s (jx x i)) (jx y j)) (jx z k))'],
    ['[s, (x, y, z)]', '(quat s (vec x y z))'],
    ['[s, v]', '(quat s v)'],
    ['[3, (3, 4, 5)] + [2, (4, 6, 8)]', '(+ (quat 3 (vec 3 4 5)) (quat 2 (vec 4 6 8)))'],
    ["[s, v] - [s', v']", "(- (quat s v) (quat s' v'))"],
    [
      '(1 + 0i + j + k) · (1 + i + 0j + 0k)',
      '(* (paren (+ (+ (+ 1 (jx 0 i)) j) k)) (paren (+ (+ (+ 1 i) (jx 0 j)) (jx 0 k))))',
    ],
    ['[1, (0, 1, 1)] · [1, (1, 0, 0)]', '(* (quat 1 (vec 0 1 1)) (quat 1 (vec 1 0 0)))'],
    ['1 + i + j · i + k · i', '(+ (+ (+ 1 i) (* j i)) (* k i))'],
    ['cos(30°) - 0,5k', '(- (cos (deg 30)) (jx 0.5 k))'],
    ['[cos(30°) - 0,5k]', '(brack (- (cos (deg 30)) (jx 0.5 k)))'],
    ['2·j + 6·k', '(+ (* 2 j) (* 6 k))'],
    ['[2 · j + 6 · k]', '(brack (+ (* 2 j) (* 6 k)))'],
    ['q · p · q*', '(* (* q p) (star q))'],
    [
      'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
      '(= q (- (cos (deg 30)) (jx 0.5 k))) ; (= p (+ (jx 2 j) (jx 6 k))) ; (* (* q p) (conj q))',
    ],
    [
      '(cos(30°) - 0,5k) · (2j + 6k) · (cos(30°) + 0,5k)',
      '(* (* (paren (- (cos (deg 30)) (jx 0.5 k))) (paren (+ (jx 2 j) (jx 6 k)))) (paren (+ (cos (deg 30)) (jx 0.5 k))))',
    ],
    ['i · 1,73 + j · 1 + k · 6', '(+ (+ (* i 1.73) (* j 1)) (* k 6))'],
    [
      '(a + bi + cj + dk)(e + fi + gj + hk)',
      '(jx (paren (+ (+ (+ a (jx b i)) (jx c j)) (jx d k))) (paren (+ (+ (+ e (jx f i)) (jx g j)) (jx h k))))',
    ],
    ["s · s' - (xx' + yy' + zz')", "(- (* s s') (paren (+ (+ (jx x x') (jx y y')) (jx z z'))))"],
    ["i(sx' + s'x + yz' - zy')", "(jx i (paren (- (+ (+ (jx s x') (jx s' x)) (jx y z')) (jx z y'))))"],
    [
      "(s + ix + jy + kz) · (s' + ix' + jy' + kz')",
      "(* (paren (+ (+ (+ s (jx i x)) (jx j y)) (jx k z))) (paren (+ (+ (+ s' (jx i x')) (jx j y')) (jx k z'))))",
    ],
    ['q_2 · (q_1 · p · q_1^*) · q_2^*', '(* (* q_2 (paren (* (* q_1 p) (star q_1)))) (star q_2))'],
    ['(q_2 · q_1)^*', '(star (paren (* q_2 q_1)))'],
    ['1 - 2(y^2 + z^2)', '(- 1 (jx 2 (paren (+ (^ y 2) (^ z 2)))))'],
    ['2(xy - sz)', '(jx 2 (paren (- (jx x y) (jx s z))))'],
    ['2j · cos^2(30°)', '(* (jx 2 j) (^ (cos (deg 30)) 2))'],
    ['6k · cos²(30°)', '(* (jx 6 k) (^ (cos (deg 30)) 2))'],
    ['cos β cos α', '(jx (cos β) (cos α))'],
    ['-sin γ sin β sin α + cos γ cos α', '(+ (jx (jx (neg (sin γ)) (sin β)) (sin α)) (jx (cos γ) (cos α)))'],
    ['|q| · (cos(θ) + i · sin(θ))', '(* (abs q) (paren (+ (cos θ) (* i (sin θ)))))'],
    ['7/2', '(/ 7 2)'],
    ['√3', '(sqrt 3)'],
    ['sqrt(3)', '(sqrt 3)'],
    ['√40', '(sqrt 40)'],
    ['π/6', '(/ pi 6)'],
    ['pi/6', '(/ pi 6)'],
    ['30deg', '(deg 30)'],
    ['conj(q)', '(conj q)'],
    ['q^*', '(star q)'],
    ['inv(q)', '(inv q)'],
    ['q^-1', '(^ q (neg 1))'],
    ['q^(-1)', '(^ q (paren (neg 1)))'],
    ['q^*/|q|^2', '(/ (star q) (^ (abs q) 2))'],
    ['|q|', '(abs q)'],
    ['norm(q)', '(norm q)'],
    ['normalize(q)', '(normalize q)'],
    ['q^3', '(^ q 3)'],
    ['rot((0,0,1), 60°)', '(rot (vec 0 0 1) (deg 60))'],
    ['rot((0, 0, -1), 60°)', '(rot (vec 0 0 (neg 1)) (deg 60))'],
    ['slerp(a, b, 1/2)', '(slerp a b (/ 1 2))'],
    ['exp(q)', '(exp q)'],
    ['log(q)', '(log q)'],
    ['matrix(q)', '(matrix q)'],
    ['polar(q)', '(polar q)'],
    ['euler(α, β, γ)', '(euler α β γ)'],
    ['euler(alpha, beta, gamma)', '(euler α β γ)'],
    ['dot(a, b) + cross(a, b)', '(+ (dot a b) (cross a b))'],
    ['axis(q) + angle(q)', '(+ (axis q) (angle q))'],
    ['tan(π/4)', '(tan (/ pi 4))'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });
});

describe('how operators bind', () => {
  it.each([
    ['-q^2', '(neg (^ q 2))'],
    ['2i^2', '(jx 2 (^ i 2))'],
    ['-2i', '(jx (neg 2) i)'],
    ['a^b^c', '(^ a (^ b c))'],
    ['2^-3^2', '(^ 2 (neg (^ 3 2)))'],
    ['q^2*', '(star (^ q 2))'],
    ['q*^2', '(^ (star q) 2)'],
    ['q^2^*', '(star (^ q 2))'],
    ['q^-1*', '(star (^ q (neg 1)))'],
    ['7/2x', '(jx (/ 7 2) x)'],
    ['1/2i', '(jx (/ 1 2) i)'],
    ['a - b - c', '(- (- a b) c)'],
    ['a / b / c', '(/ (/ a b) c)'],
    ['a + b·c', '(+ a (* b c))'],
    ['a·b + c', '(+ (* a b) c)'],
    ['--a', '(neg (neg a))'],
    ['+a', '(pos a)'],
    ['a - -b', '(- a (neg b))'],
    ['2·-3', '(* 2 (neg 3))'],
    ['q²', '(^ q 2)'],
    ['q⁻¹', '(^ q (neg 1))'],
    ['x³ + y¹²', '(+ (^ x 3) (^ y 12))'],
    ['(45/2)°', '(deg (paren (/ 45 2)))'],
    ['-30°', '(neg (deg 30))'],
    ['2q^2p', '(jx (jx 2 (^ q 2)) p)'],
    ['1 − 2', '(- 1 2)'],
    ['2⋅3', '(* 2 3)'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });
});

describe('postfix conjugate * versus multiplication', () => {
  it.each([
    ['q*', '(star q)'],
    ['(q*)', '(paren (star q))'],
    ['q*·p', '(* (star q) p)'],
    ['q* p', '(jx (star q) p)'],
    ['q**', '(star (star q))'],
    ['q* - p', '(- (star q) p)'],
    ['q* -p', '(- (star q) p)'],
    ['q*-p', '(* q (neg p))'],
    ['q * -p', '(* q (neg p))'],
    ['q *-p', '(* q (neg p))'],
    ['q*p', '(* q p)'],
    ['q * p', '(* q p)'],
    ['q *p', '(* q p)'],
    ['(1+i)*', '(star (paren (+ 1 i)))'],
    ['(1+i)*(1+j)', '(* (paren (+ 1 i)) (paren (+ 1 j)))'],
    ['|q*|', '(abs (star q))'],
    ['q*|p|', '(* q (abs p))'],
    ['dot(q*, p*)', '(dot (star q) (star p))'],
    ['q*\np', '(star q) ; p'],
    ['q*; p', '(star q) ; p'],
    ['2*3', '(* 2 3)'],
    ['q*/2', '(/ (star q) 2)'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });
});

describe('letters, symbols and words', () => {
  it.each([
    ["xy'", "(jx x y')"],
    ['ab', '(jx a b)'],
    ["xx'", "(jx x x')"],
    ["x''", "x''"],
    ['x′', "x'"],
    ['q1', 'q_1'],
    ['q_1', 'q_1'],
    ['q₁', 'q_1'],
    ["q_12'", "q_12'"],
    ['q1q2', '(jx q_1 q_2)'],
    ["s'x", "(jx s' x)"],
    ['theta', 'θ'],
    ['θ', 'θ'],
    ['ϑ + ϕ', '(+ θ φ)'],
    ['2theta', '(jx 2 θ)'],
    ['xalpha', '(jx x α)'],
    ['omega1', 'ω_1'],
    ['phi + psi', '(+ φ ψ)'],
    ['2pi', '(jx 2 pi)'],
    ['2π', '(jx 2 pi)'],
    ['e', 'e'],
    ['2e', '(jx 2 e)'],
    ['ijk', '(jx (jx i j) k)'],
    ['Q + q', '(+ Q q)'],
    ['a(b+c)', '(jx a (paren (+ b c)))'],
    ['kcos(30°)', '(jx k (cos (deg 30)))'],
    ['k·cos(30°)', '(* k (cos (deg 30)))'],
    ['sinx', '(sin x)'],
    ['cosθ', '(cos θ)'],
    ['cos 30°', '(cos (deg 30))'],
    ['cos30°', '(cos (deg 30))'],
    ['cos θ', '(cos θ)'],
    ['cos x^2', '(cos (^ x 2))'],
    ['cos^2 θ', '(^ (cos θ) 2)'],
    ['sin²θ + cos²θ', '(+ (^ (sin θ) 2) (^ (cos θ) 2))'],
    ['cos (30°)', '(cos (deg 30))'],
    ['cos(x)^2', '(^ (cos x) 2)'],
    ['norm q', '(norm q)'],
    ['√3x', '(jx (sqrt 3) x)'],
    ['√3 i', '(jx (sqrt 3) i)'],
    ['2√3', '(jx 2 (sqrt 3))'],
    ['√(3)', '(sqrt 3)'],
    ['√x', '(sqrt x)'],
    ['√√x', '(sqrt (sqrt x))'],
    ['√2/2', '(/ (sqrt 2) 2)'],
    ['√(1 + 3)', '(sqrt (+ 1 3))'],
    ['cos √3', '(cos (sqrt 3))'],
    ['x deg', '(deg x)'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });

  it('keeps base, subscript and primes of a symbol apart', () => {
    const r = parse("q_12''");
    expect(r.ok && r.program.statements[0]?.value).toMatchObject({
      type: 'symbol',
      name: "q_12''",
      base: 'q',
      subscript: '12',
      primes: 2,
    });
  });
});

describe('brackets, tuples, bars', () => {
  it.each([
    ['[s, x, y, z]', '(quat4 s (vec x y z))'],
    ['[1,2,3,4]', '(quat4 1 (vec 2 3 4))'],
    ['[1,(0,1,1)]', '(quat 1 (vec 0 1 1))'],
    ['(x, y, z)', '(vec x y z)'],
    ['||q||', '(abs (abs q))'],
    ['‖q‖', '(norm‖ q)'],
    ['|p||q|', '(jx (abs p) (abs q))'],
    ['2|q|', '(jx 2 (abs q))'],
    ['|(a |b|)|', '(abs (paren (jx a (abs b))))'],
    ['[[0,5], (1,2,3)]', '(quat (brack 0.5) (vec 1 2 3))'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });
});

describe('numbers and the decimal comma', () => {
  it.each([
    ['0,5', '0.5'],
    ['0.5', '0.5'],
    ['.5', '0.5'],
    ['1.50', '1.5'],
    ['007', '7'],
    ['2.0', '2'],
    ['0,0', '0'],
    ['|0,5k|', '(abs (jx 0.5 k))'],
    ['[0,5]', '(brack 0.5)'],
    ['0,5k + 0,5j', '(+ (jx 0.5 k) (jx 0.5 j))'],
    ['rot((0,0,1), 60°)', '(rot (vec 0 0 1) (deg 60))'],
    ['cos(0,5)', '(cos 0.5)'],
    ['(0,5 + i)', '(paren (+ 0.5 i))'],
    ['√(1,73 + 1 + 6)', '(sqrt (+ (+ 1.73 1) 6))'],
    ['(1,2,3)', '(vec 1 2 3)'],
    ['[1, (0,5)]', '(quat 1 (paren 0.5))'],
  ])('%s', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });

  it('inside ( ) with several commas every comma separates: (1,5, 2, 3) has four entries, and the hint names the decimal', () => {
    expect(failure('(1,5, 2, 3)')).toMatchObject({
      code: 'vector-size',
      params: { got: 4, hint: 'decimal-comma' },
    });
  });

  it('inside [ ] a digit comma is a separator as soon as there are other commas', () => {
    expect(failure('[0,5, (1, 2, 3)]')).toMatchObject({
      code: 'bracket-entries',
      params: { got: 3, hint: 'decimal-comma' },
    });
  });

  it('a comma between digits in the arguments of a function of several arguments separates', () => {
    expect(tree('rot(1,5)')).toBe('(rot 1 5)');
    const error = failure('slerp(a, b, 0,5)');
    expect(error).toMatchObject({ code: 'wrong-arity', start: 0, end: 16, params: { expected: 3, got: 4 } });
    expect(describeParseError(error, 'en').hint).toContain('0.5');
  });
});

describe('statements', () => {
  it.each([
    ['q = 1\np = 2', '(= q 1) ; (= p 2)'],
    ['q = 1;', '(= q 1)'],
    ['q = 1;;p', '(= q 1) ; p'],
    ["q' = 2", "(= q' 2)"],
    ['q_1 = 2', '(= q_1 2)'],
    ['(1 +\n 2)', '(paren (+ 1 2))'],
    ['[1,\n (0, 1, 1)]', '(quat 1 (vec 0 1 1))'],
    ['1\r\n2', '1 ; 2'],
    ['1\u3000+\u00a02', '(+ 1 2)'],
    [';;', ''],
    ['', ''],
    ['   ', ''],
  ])('%j', (input, expected) => {
    expect(tree(input)).toBe(expected);
  });

  it('an assignment records its name and target', () => {
    const r = parse('  q1 = 2j');
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const s = r.program.statements[0];
    expect(s).toMatchObject({ type: 'assign', name: 'q_1', nameStart: 2, nameEnd: 4, start: 2, end: 9 });
    expect(s?.type === 'assign' && s.target).toMatchObject({ type: 'symbol', name: 'q_1', start: 2, end: 4 });
    expect(r.program).toMatchObject({ start: 0, end: 9 });
  });
});

/** All nodes of a tree, parents before children. */
function nodes(e: Expr): Expr[] {
  return [e, ...childrenOf(e).flatMap(nodes)];
}

describe('source offsets', () => {
  const input = 'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)';

  it('every node spans exactly its source text', () => {
    const r = parse(input);
    if (!r.ok) throw new Error('parse failed');
    const texts = r.program.statements
      .flatMap((s) => nodes(s.value))
      .map((n) => `${n.type}:${input.slice(n.start, n.end)}`);
    expect(texts).toEqual([
      'binary:cos(30°) - 0,5k',
      'call:cos(30°)',
      'degrees:30°',
      'number:30',
      'binary:0,5k',
      'number:0,5',
      'unit:k',
      'binary:2j + 6k',
      'binary:2j',
      'number:2',
      'unit:j',
      'binary:6k',
      'number:6',
      'unit:k',
      'binary:q*p*conj(q)',
      'binary:q*p',
      'symbol:q',
      'symbol:p',
      'call:conj(q)',
      'symbol:q',
    ]);
  });

  it.each([
    ['q · p · q*', 'conjugate', 'q*'],
    ['√3 + 1', 'call', '√3'],
    ['[s, x, y, z]', 'vector', 'x, y, z'],
    ['[s, (x, y, z)]', 'vector', '(x, y, z)'],
    ['cos²(30°)', 'power', 'cos²(30°)'],
    ['q⁻¹', 'unary', '⁻¹'],
    ['q^*', 'conjugate', 'q^*'],
    ['|q|·2', 'abs', '|q|'],
    ['-q', 'unary', '-q'],
    ['(q)', 'group', '(q)'],
    ['2x', 'binary', '2x'],
  ])('%s: the %s node is %j', (source, type, text) => {
    const r = parse(source);
    if (!r.ok) throw new Error('parse failed');
    const found = r.program.statements.flatMap((s) => nodes(s.value)).find((n) => n.type === type);
    expect(found && source.slice(found.start, found.end)).toBe(text);
  });

  it('a call records where its name is', () => {
    const r = parse('2 + rot((0,0,1), 60°)');
    const call = r.ok ? r.program.statements[0]?.value : undefined;
    expect(call?.type === 'binary' && call.right).toMatchObject({
      type: 'call',
      nameStart: 4,
      nameEnd: 7,
      start: 4,
      end: 21,
    });
  });
});

describe('errors: code and the exact characters to mark', () => {
  const long = 'x'.repeat(MAX_INPUT_LENGTH + 1);
  const nested = '('.repeat(100) + '1' + ')'.repeat(100);
  it.each<[string, ParseErrorCode, number, number]>([
    ['(1 + i', 'unclosed-paren', 0, 1],
    ['1 + (2 * 3', 'unclosed-paren', 4, 5],
    ['(1 + 2]', 'unclosed-paren', 6, 7],
    ['(1; 2)', 'unclosed-paren', 2, 3],
    ['|q', 'unclosed-paren', 0, 1],
    ['[1, 2', 'unclosed-paren', 0, 1],
    ['1 + ', 'missing-operand', 2, 3],
    ['1 ++', 'missing-operand', 3, 4],
    ['q =', 'missing-operand', 2, 3],
    ['q *', 'missing-operand', 2, 3],
    ['(1, )', 'missing-operand', 2, 3],
    ['2^', 'missing-operand', 1, 2],
    ['foo(1)', 'unknown-function', 0, 3],
    ['2 + sqr(2)', 'unknown-function', 4, 7],
    ['conjugate(q)', 'unknown-function', 0, 9],
    ['conjugate q', 'unknown-function', 0, 9],
    ['cosh(x)', 'unknown-function', 0, 4],
    ['xy(1 + i)', 'unknown-function', 0, 2],
    ['rot(1)', 'wrong-arity', 0, 6],
    ['slerp(a, b)', 'wrong-arity', 0, 11],
    ['euler(α, β)', 'wrong-arity', 0, 11],
    ['conj()', 'wrong-arity', 0, 6],
    ['rot(0, 0, 1, 60°)', 'wrong-arity', 0, 17],
    ['1 $ 2', 'unexpected-char', 2, 3],
    ['1 × 2', 'unexpected-char', 2, 3],
    ['😀', 'unexpected-char', 0, 2],
    ["i'", 'unexpected-char', 1, 2],
    ['q⁻', 'unexpected-char', 1, 2],
    ['[1, (2, 3)]', 'vector-size', 4, 10],
    ['(1, 2)', 'vector-size', 0, 6],
    ['[1, 2, 3]', 'bracket-entries', 0, 9],
    ['i = 3', 'assign-to-unit', 0, 1],
    ['pi = 3', 'assign-to-constant', 0, 2],
    ['xy = 3', 'invalid-assignment', 0, 2],
    ['i^2 = -1', 'invalid-assignment', 0, 3],
    ['q = p = 3', 'unexpected-token', 6, 7],
    ['1, 2', 'unexpected-token', 1, 2],
    ['* 3', 'unexpected-token', 0, 1],
    ['1 + 2)', 'unmatched-bracket', 5, 6],
    [']', 'unmatched-bracket', 0, 1],
    ['2 3', 'missing-operator', 2, 3],
    ['(1 + i) 2', 'missing-operator', 8, 9],
    ['()', 'empty-group', 0, 2],
    ['[ ]', 'empty-group', 0, 3],
    ['cos', 'function-needs-argument', 0, 3],
    ['cos + 1', 'function-needs-argument', 0, 3],
    ['rot 3', 'function-needs-argument', 0, 3],
    ['√-1', 'function-needs-argument', 0, 1],
    ['cos 2θ', 'ambiguous-function-argument', 4, 6],
    ['cos θ(1 + i)', 'ambiguous-function-argument', 4, 6],
    ['cos^x', 'function-power', 3, 5],
    ['exp^2(q)', 'function-power', 3, 5],
    ['cos⁻¹(x)', 'function-power', 3, 5],
    ['q**2', 'double-star', 1, 3],
    ['5.', 'bad-number', 0, 2],
    ['1.2.3', 'bad-number', 0, 5],
    ['0,5,5', 'bad-number', 0, 5],
    ['q_', 'bad-subscript', 1, 2],
    ['1'.repeat(MAX_NUMBER_DIGITS + 1), 'number-too-long', 0, MAX_NUMBER_DIGITS + 1],
    [long, 'too-long', MAX_INPUT_LENGTH, MAX_INPUT_LENGTH + 1],
    [nested, 'too-deep', MAX_NESTING, MAX_NESTING + 1],
    ['-'.repeat(100) + '1', 'too-deep', MAX_NESTING, MAX_NESTING + 1],
    ['2' + '^2'.repeat(100), 'too-deep', 2 * MAX_NESTING + 1, 2 * MAX_NESTING + 2],
    ['x + (', 'unclosed-paren', 4, 5],
    ['cos(', 'unclosed-paren', 3, 4],
    ['[', 'unclosed-paren', 0, 1],
    ['2|', 'unclosed-paren', 1, 2],
    ['1;'.repeat(MAX_STATEMENTS + 1), 'too-many-statements', 2 * MAX_STATEMENTS, 2 * MAX_STATEMENTS + 1],
  ])('%j → %s at [%i, %i)', (input, code, start, end) => {
    const error = failure(input);
    expect({ code: error.code, start: error.start, end: error.end }).toEqual({ code, start, end });
  });

  it('errors come in source order: a bad character after a bad bracket reports the bracket', () => {
    expect(failure('1 + 2) $')).toMatchObject({ code: 'unmatched-bracket', start: 5 });
  });

  it('exactly MAX_INPUT_LENGTH characters and MAX_NESTING levels are still fine', () => {
    expect(parse('x'.repeat(MAX_INPUT_LENGTH)).ok).toBe(true);
    expect(parse('('.repeat(MAX_NESTING) + '1' + ')'.repeat(MAX_NESTING)).ok).toBe(true);
    expect(parse('1;'.repeat(MAX_STATEMENTS)).ok).toBe(true);
    expect(parse('1'.repeat(MAX_NUMBER_DIGITS)).ok).toBe(true);
  });

  it('never throws on input that is not a string', () => {
    expect(parse(undefined as unknown as string)).toMatchObject({
      ok: false,
      error: { code: 'internal-error' },
    });
  });
});

describe('messages in German and English', () => {
  it('formats the unclosed parenthesis with the column a student counts (1-based)', () => {
    const error = failure('1 + (2 * 3');
    expect(error.params).toMatchObject({ open: 4, openColumn: 5, openLine: 1 });
    expect(formatParseError(error, 'en')).toBe("expected ')' to close the '(' at 5");
    expect(formatParseError(error, 'de')).toBe("')' erwartet, um die '(' bei 5 zu schließen");
  });

  it('names line and column on a later line, and what was found instead', () => {
    const error = failure('q = 1\np = (2; 3');
    expect(formatParseError(error, 'en')).toBe(
      "expected ')' to close the '(' at line 2, column 5, found ';'",
    );
    expect(formatParseError(error, 'de')).toBe(
      "')' erwartet, um die '(' bei Zeile 2, Spalte 5 zu schließen, gefunden: ';'",
    );
  });

  it('counts a character outside the BMP once in the column', () => {
    expect(failure('😀').params).toMatchObject({ codePoint: 'U+1F600' });
    const error = failure('x + (');
    expect(error.params.openColumn).toBe(5);
  });

  it.each<[string, 'de' | 'en', string]>([
    ['sqr(2)', 'en', "unknown function 'sqr'. Did you mean sqrt?"],
    ['sqr(2)', 'de', "unbekannte Funktion 'sqr'. Meintest du sqrt?"],
    ['normalise(q)', 'en', "unknown function 'normalise'. Did you mean normalize?"],
    ['foo(1)', 'en', "unknown function 'foo'. For a product write f·o·o·(…)."],
    [
      'conjugate q',
      'en',
      "unknown function 'conjugate'. A function's argument goes in parentheses: conj(…).",
    ],
    ['rot(1)', 'en', 'rot takes 2 arguments, not 1: rot(axis, angle)'],
    ['rot(1)', 'de', 'rot braucht 2 Argumente, nicht 1: rot(Achse, Winkel)'],
    ['inv(a, b)', 'en', 'inv takes 1 argument, not 2: inv(q)'],
    [
      '1 × 2',
      'en',
      "the character '×' (U+00D7) is not part of the language. For a product write * or ·; for the cross product write cross(a, b).",
    ],
    [
      'q *',
      'en',
      "'*' needs an operand after it. For the conjugate write * directly after the operand, without a space: q*.",
    ],
    [
      'i = 3',
      'de',
      "'i' ist eine imaginäre Einheit und kann keinen Wert bekommen. Wähle einen anderen Namen, z. B. q oder p.",
    ],
    ['[1, (2, 3)]', 'en', 'a vector needs exactly 3 components, found 2'],
    ['|q', 'de', "'|' erwartet, um den '|' bei 1 zu schließen"],
  ])('%j in %s', (input, lang, text) => {
    expect(formatParseError(failure(input), lang)).toBe(text);
  });

  // one input per error code the parser can produce
  const samples: Record<Exclude<ParseErrorCode, 'internal-error'>, string> = {
    'too-long': 'x'.repeat(MAX_INPUT_LENGTH + 5),
    'too-deep': '('.repeat(80),
    'too-many-statements': '1;'.repeat(MAX_STATEMENTS + 1),
    'number-too-long': '9'.repeat(MAX_NUMBER_DIGITS + 1),
    'unexpected-char': '1 ÷ 2',
    'bad-number': '5.',
    'exponent-notation': '1e3',
    'bad-subscript': 'q_',
    'unexpected-token': 'q = p = 1',
    'unmatched-bracket': ')',
    'unclosed-paren': '(1',
    'missing-operand': '1 +',
    'missing-operator': '2 3',
    'empty-group': '()',
    'unknown-function': 'foo(1)',
    'wrong-arity': 'slerp(a)',
    'function-needs-argument': 'cos',
    'ambiguous-function-argument': 'cos 2θ',
    'function-power': 'cos^x',
    'vector-size': '(1, 2)',
    'bracket-entries': '[1, 2, 3]',
    'assign-to-unit': 'k = 1',
    'assign-to-constant': 'π = 3',
    'invalid-assignment': '2 = 3',
    'double-star': 'q**2',
  };

  it.each(Object.entries(samples))(
    '%s has a German and an English text with its data filled in',
    (code, input) => {
      const error = failure(input);
      expect(error.code).toBe(code);
      const de = formatParseError(error, 'de');
      const en = formatParseError(error, 'en');
      expect(de).not.toBe(en);
      for (const text of [de, en]) {
        expect(text.length).toBeGreaterThan(10);
        expect(text).not.toMatch(/undefined|NaN|\[object|''/);
      }
    },
  );

  it('has a text for every code, including the internal error', () => {
    const error: ParseError = { code: 'internal-error', start: 0, end: 0, params: { detail: 'x' } };
    expect(formatParseError(error, 'en')).toContain('internal error');
    expect(Object.keys(parseMessages).sort()).toEqual([...Object.keys(samples), 'internal-error'].sort());
  });
});
