import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  normalizeDecimal,
  suggestFunction as suggestWith,
  type Token,
} from '../../../src/symbolic/parse/lexer';
import { GRAMMAR, tokenize } from '../../../src/symbolic';

const suggestFunction = (word: string): string | null => suggestWith(word, GRAMMAR);

/** A token as `kind:text`, with the value for numbers and the name for words. */
function show(t: Token): string {
  switch (t.kind) {
    case 'number':
      return `num:${t.value}`;
    case 'symbol':
      return `sym:${t.name}`;
    case 'unit':
      return `unit:${t.name}`;
    case 'function':
      return `fn:${t.name}`;
    case 'op':
      return `op:${t.op}`;
    case 'error':
      return `error:${t.error.code}`;
    case 'end':
      return 'end';
    default:
      return `${t.kind}:${t.text}`;
  }
}

const kinds = (input: string): string[] => tokenize(input).map(show);

describe('tokens', () => {
  it.each([
    ['s + ix', ['sym:s', 'op:+', 'unit:i', 'sym:x', 'end']],
    ['2·j ⋅ k − 1', ['num:2', 'op:·', 'unit:j', 'op:·', 'unit:k', 'op:-', 'num:1', 'end']],
    ['cos(30°)', ['fn:cos', 'open:(', 'num:30', 'degree:°', 'close:)', 'end']],
    ['30deg', ['num:30', 'degree:deg', 'end']],
    ['√3π', ['radical:√', 'num:3', 'constant:π', 'end']],
    ['2pi', ['num:2', 'constant:pi', 'end']],
    ['|q|‖p‖', ['bar:|', 'sym:q', 'bar:|', 'bar:‖', 'sym:p', 'bar:‖', 'end']],
    ["q1'x''", ["sym:q_1'", "sym:x''", 'end']],
    ['q_12 q₃', ['sym:q_12', 'sym:q_3', 'end']],
    [
      'theta alpha beta gamma phi psi omega',
      ['sym:θ', 'sym:α', 'sym:β', 'sym:γ', 'sym:φ', 'sym:ψ', 'sym:ω', 'end'],
    ],
    ['kcos', ['unit:k', 'fn:cos', 'end']],
    ['xsqrt', ['sym:x', 'fn:sqrt', 'end']],
    ['normalize norm', ['fn:normalize', 'fn:norm', 'end']],
    ['expi', ['fn:exp', 'unit:i', 'end']],
    ['sinx', ['fn:sin', 'sym:x', 'end']],
    ['i2', ['unit:i', 'num:2', 'end']],
    ['cos30', ['fn:cos', 'num:30', 'end']],
    ['q^*', ['sym:q', 'op:^', 'op:*', 'end']],
    ['a;b', ['sym:a', 'separator:;', 'sym:b', 'end']],
    ['a\nb', ['sym:a', 'separator:\n', 'sym:b', 'end']],
    ['(a\nb)', ['open:(', 'sym:a', 'sym:b', 'close:)', 'end']],
    ['[a\r\nb]', ['open:[', 'sym:a', 'sym:b', 'close:]', 'end']],
    ['a\u00a0\u2009\u3000\tb', ['sym:a', 'sym:b', 'end']],
    ['', ['end']],
  ])('%j', (input, expected) => {
    expect(kinds(input)).toEqual(expected);
  });

  it('superscripts carry their digits, sign and where the digits start', () => {
    const [, sup] = tokenize('q⁻¹²');
    expect(sup).toMatchObject({
      kind: 'superscript',
      negative: true,
      digits: '12',
      digitsStart: 2,
      start: 1,
      end: 4,
    });
  });

  it('a symbol token spans its subscript and primes', () => {
    expect(tokenize("2q_1''")[1]).toMatchObject({
      kind: 'symbol',
      base: 'q',
      subscript: '1',
      primes: 2,
      start: 1,
      end: 6,
    });
  });

  it('every token covers its own text, in order, with no gaps but white space', () => {
    const alphabet = [..."0123456789 abijkqxy+-*/^()[]|,;°√π·²⁻_.'\n", 'cos', 'pi', 'theta', '0,5'];
    fc.assert(
      fc.property(fc.array(fc.constantFrom(...alphabet), { maxLength: 40 }), (parts) => {
        const input = parts.join('');
        const tokens = tokenize(input);
        let cursor = 0;
        tokens.forEach((t, index) => {
          expect(t.start).toBeGreaterThanOrEqual(cursor);
          expect(t.end).toBeGreaterThanOrEqual(t.start);
          expect(t.text).toBe(input.slice(t.start, t.end));
          expect(input.slice(cursor, t.start).trim()).toBe('');
          if (t.kind === 'end' || t.kind === 'error') expect(index).toBe(tokens.length - 1);
          cursor = t.end;
        });
      }),
      { numRuns: 2000 },
    );
  });
});

describe('the decimal comma', () => {
  const numbers = (input: string): string[] =>
    tokenize(input).flatMap((t) => (t.kind === 'number' ? [t.value] : t.kind === 'comma' ? [','] : []));
  it.each([
    ['0,5', ['0.5']],
    ['cos(30°) - 0,5k', ['30', '0.5']],
    ['[cos(30°) - 0,5k]', ['30', '0.5']],
    ['(cos(30°) - 0,5k) · (2j + 6k)', ['30', '0.5', '2', '6']],
    ['|0,5k|', ['0.5']],
    ['cos(0,5)', ['0.5']],
    ['i · 1,73', ['1.73']],
    ['rot((0,0,1), 60°)', ['0', ',', '0', ',', '1', ',', '60']],
    ['rot(1,5)', ['1', ',', '5']],
    ['slerp(a, b, 0,5)', [',', ',', '0', ',', '5']],
    ['[1,(0,1,1)]', ['1', ',', '0', ',', '1', ',', '1']],
    ['[1,2,3,4]', ['1', ',', '2', ',', '3', ',', '4']],
    ['[0,5, (1, 2, 3)]', ['0', ',', '5', ',', '1', ',', '2', ',', '3']],
    ['(0, 5)', ['0', ',', '5']],
    ['[[0,5], (1,2,3)]', ['0.5', ',', '1', ',', '2', ',', '3']],
  ])('%s', (input, expected) => {
    expect(numbers(input)).toEqual(expected);
  });

  it('marks a separator comma that sits between two digits', () => {
    const commas = tokenize('(1,2, 3)').filter((t) => t.kind === 'comma');
    expect(commas.map((t) => t.kind === 'comma' && t.betweenDigits)).toEqual([true, false]);
  });
});

describe('number normalisation', () => {
  it.each([
    ['0', '', '0'],
    ['007', '', '7'],
    ['12', '50', '12.5'],
    ['0', '000', '0'],
    ['', '5', '0.5'],
    ['10', '01', '10.01'],
  ])('(%s, %s) → %s', (int, frac, expected) => {
    expect(normalizeDecimal(int, frac)).toBe(expected);
  });

  it('turns what the student typed into the normal form', () => {
    expect(kinds('00,50 .25 3.0')).toEqual(['num:0.5', 'num:0.25', 'num:3', 'end']);
  });
});

describe('words we cannot read', () => {
  it.each([
    ['foo(1)', 0, 3, 'foo'],
    ['2 + xy(1)', 4, 6, 'xy'],
    ['conjugate q', 0, 9, 'conjugate'],
    ['sinxy', 0, 5, 'sinxy'],
    ['cossin', 0, 6, 'cossin'],
    ['cosh(x)', 0, 4, 'cosh'],
  ])('%s → unknown-function at [%i, %i)', (input, start, end, name) => {
    const last = tokenize(input).at(-1);
    expect(last?.kind === 'error' && last.error).toMatchObject({
      code: 'unknown-function',
      start,
      end,
      params: { name },
    });
  });

  it.each([
    ['a(b)', ['sym:a', 'open:(', 'sym:b', 'close:)', 'end']],
    ['kcos(x)', ['unit:k', 'fn:cos', 'open:(', 'sym:x', 'close:)', 'end']],
    ['pi(2)', ['constant:pi', 'open:(', 'num:2', 'close:)', 'end']],
  ])('%s is fine', (input, expected) => {
    expect(kinds(input)).toEqual(expected);
  });

  it.each([
    ['sqr', 'sqrt'],
    ['normalise', 'normalize'],
    ['conjugate', 'conj'],
    ['ln', 'log'],
    ['abs', 'norm'],
    ['cosh', 'cos'],
    ['slrep', 'slerp'],
    ['Sin', 'sin'],
    ['foo', null],
    ['xy', null],
  ])('suggests for %s: %s', (word, expected) => {
    expect(suggestFunction(word)).toBe(expected);
  });
});

describe('characters we cannot read', () => {
  it.each([
    ['1 × 2', 2, 3, 'cross'],
    ['1 ÷ 2', 2, 3, 'divide'],
    ['1 – 2', 2, 3, 'minus'],
    ['30º', 2, 3, 'degree'],
    ['\\cdot', 0, 1, 'latex'],
    ['{1}', 0, 1, 'braces'],
    ["(q)'", 3, 4, 'prime'],
    ['a 😀', 2, 4, undefined],
  ])('%j → error at [%i, %i) with hint %s', (input, start, end, hint) => {
    const tokens = tokenize(input);
    const last = tokens.at(-1);
    expect(last?.kind).toBe('error');
    if (last?.kind !== 'error') return;
    expect(last.error).toMatchObject({ code: 'unexpected-char', start, end });
    expect(last.error.params.hint).toBe(hint);
  });

  it('stops at the first character it cannot read', () => {
    expect(kinds('1 $ 2 3')).toEqual(['num:1', 'error:unexpected-char']);
  });
});

describe('scientific notation', () => {
  it.each([
    ['1e3', 0, 3, '1', '3'],
    ['2 + 2.5e10', 4, 10, '2.5', '10'],
    ['0,5e2', 0, 5, '0,5', '2'],
  ])(
    '%s is an exponent-notation error over the number, not 1·e₃',
    (input, start, end, mantissa, exponent) => {
      const last = tokenize(input).at(-1);
      expect(last?.kind === 'error' && last.error).toMatchObject({
        code: 'exponent-notation',
        start,
        end,
        params: { mantissa, exponent },
      });
    },
  );

  it.each([
    ['2e', ['num:2', 'sym:e', 'end']],
    ['2e-3', ['num:2', 'sym:e', 'op:-', 'num:3', 'end']],
    ['2 e3', ['num:2', 'sym:e_3', 'end']],
  ])("%s keeps e as a symbol (no digit right after the number's e)", (input, expected) => {
    expect(kinds(input)).toEqual(expected);
  });
});
