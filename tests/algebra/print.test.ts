import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import {
  ONE,
  PI,
  add,
  cos,
  div,
  fromDegrees,
  int,
  latexSymbol,
  mul,
  neg,
  pow,
  ratio,
  sin,
  sqrt,
  sqrtOf,
  sub,
  symbol,
  toDecimal,
  toInfix,
  toLatex,
  toText,
  equals,
} from '../../src/algebra';
import { polynomialScalar } from './arbitraries';

const [a, b, e, f] = ['a', 'b', 'e', 'f'].map(symbol) as [Scalar, Scalar, Scalar, Scalar];
const theta = symbol('θ');

// [description, value, infix, text, latex] — the expected strings are written by hand.
const CASES: [string, () => Scalar, string, string, string][] = [
  ['√3/2', () => div(sqrtOf(3), int(2)), 'sqrt(3)/2', '√3/2', '\\frac{\\sqrt{3}}{2}'],
  ['−√3/2', () => neg(div(sqrtOf(3), int(2))), '-sqrt(3)/2', '−√3/2', '-\\frac{\\sqrt{3}}{2}'],
  ['1/2', () => ratio(1, 2), '1/2', '1/2', '\\frac{1}{2}'],
  ['−7', () => int(-7), '-7', '−7', '-7'],
  ['0', () => int(0), '0', '0', '0'],
  ['2√3', () => sqrtOf(12), '2*sqrt(3)', '2√3', '2\\sqrt{3}'],
  ['ae − bf', () => sub(mul(a, e), mul(b, f)), 'a*e - b*f', 'a·e − b·f', 'a e - b f'],
  [
    '(√6 + √2)/4',
    () => cos(fromDegrees(int(15))),
    '(sqrt(6) + sqrt(2))/4',
    '(√6 + √2)/4',
    '\\frac{\\sqrt{6} + \\sqrt{2}}{4}',
  ],
  ['2 − √3', () => sub(int(2), sqrtOf(3)), '2 - sqrt(3)', '2 − √3', '2 - \\sqrt{3}'],
  ['cos θ', () => cos(theta), 'cos(θ)', 'cos θ', '\\cos\\theta'],
  ['cos x', () => cos(symbol('x')), 'cos(x)', 'cos x', '\\cos x'],
  [
    'cos(θ/2)',
    () => cos(div(theta, int(2))),
    'cos(θ/2)',
    'cos(θ/2)',
    '\\cos\\left(\\frac{\\theta}{2}\\right)',
  ],
  ['cos²θ', () => pow(cos(theta), 2), 'cos(θ)^2', 'cos²θ', '\\cos^{2}\\theta'],
  [
    '2 cos θ sin θ',
    () => mul(int(2), mul(cos(theta), sin(theta))),
    '2*cos(θ)*sin(θ)',
    '2·cos θ·sin θ',
    '2 \\cos\\theta \\sin\\theta',
  ],
  ['π/6', () => div(PI, int(6)), 'pi/6', 'π/6', '\\frac{\\pi}{6}'],
  ['2π', () => mul(int(2), PI), '2*pi', '2π', '2\\pi'],
  ["x'", () => symbol("x'"), "x'", "x'", "x'"],
  ["x'²", () => pow(symbol("x'"), 2), "x'^2", "x'²", "{x'}^{2}"],
  ['q1', () => symbol('q1'), 'q1', 'q1', 'q_{1}'],
  ['(a + b)²', () => pow(add(a, b), 2), 'a^2 + 2*a*b + b^2', 'a² + 2a·b + b²', 'a^{2} + 2a b + b^{2}'],
  [
    'a/2 − b/3',
    () => sub(div(a, int(2)), div(b, int(3))),
    'a/2 - b/3',
    'a/2 − b/3',
    '\\frac{a}{2} - \\frac{b}{3}',
  ],
  ['(a + b)/2', () => div(add(a, b), int(2)), '(a + b)/2', '(a + b)/2', '\\frac{a + b}{2}'],
  [
    '3a/(2b²)',
    () => div(mul(int(3), a), mul(int(2), pow(b, 2))),
    '3*a/(2*b^2)',
    '3a/(2b²)',
    '\\frac{3a}{2b^{2}}',
  ],
  ['1/a', () => div(ONE, a), '1/a', '1/a', '\\frac{1}{a}'],
  [
    'a/(a² + b²)',
    () => div(a, add(pow(a, 2), pow(b, 2))),
    'a/(a^2 + b^2)',
    'a/(a² + b²)',
    '\\frac{a}{a^{2} + b^{2}}',
  ],
  [
    '(a/2)/(a + b)',
    () => div(div(a, int(2)), add(a, b)),
    'a/(2*a + 2*b)',
    'a/(2a + 2b)',
    '\\frac{a}{2a + 2b}',
  ],
  [
    '√(a² + b²)',
    () => sqrt(add(pow(a, 2), pow(b, 2))),
    'sqrt(a^2 + b^2)',
    '√(a² + b²)',
    '\\sqrt{a^{2} + b^{2}}',
  ],
  ['√a', () => sqrt(a), 'sqrt(a)', '√a', '\\sqrt{a}'],
  ['√3·a', () => mul(sqrtOf(3), a), 'sqrt(3)*a', '√3·a', '\\sqrt{3} a'],
  ['cos(π/8)', () => cos(div(PI, int(8))), 'cos(pi/8)', 'cos(π/8)', '\\cos\\left(\\frac{\\pi}{8}\\right)'],
  ['−sin θ + 1', () => sub(ONE, sin(theta)), '-sin(θ) + 1', '−sin θ + 1', '-\\sin\\theta + 1'],
];

describe('printers: exact strings', () => {
  it.each(CASES)('%s', (_, make, infix, text, latex) => {
    const s = make();
    expect(toInfix(s)).toBe(infix);
    expect(toText(s)).toBe(text);
    expect(toLatex(s)).toBe(latex);
  });

  it('angles in degrees, with a decimal comma for German', () => {
    const c = cos(fromDegrees(ratio(45, 2)));
    expect(toText(c, { angles: 'degrees' })).toBe('cos(22.5°)');
    expect(toText(c, { angles: 'degrees', decimalSeparator: ',' })).toBe('cos(22,5°)');
    expect(toLatex(c, { angles: 'degrees', decimalSeparator: ',' })).toBe(
      '\\cos\\left(22{,}5^{\\circ}\\right)',
    );
    expect(toText(cos(div(PI, int(7))), { angles: 'degrees' })).toBe('cos((180/7)°)');
    expect(toInfix(c)).toBe('cos(pi/8)');
  });

  it('latexSymbol: Greek letters, spelled-out names, subscripts, primes, other names', () => {
    expect(latexSymbol('θ').tex).toBe('\\theta');
    expect(latexSymbol('theta').tex).toBe('\\theta');
    expect(latexSymbol('φ').tex).toBe('\\varphi');
    expect(latexSymbol('x_12').tex).toBe('x_{12}');
    expect(latexSymbol("q1'").tex).toBe("q_{1}'");
    expect(latexSymbol('vel').tex).toBe('\\mathrm{vel}');
    expect(latexSymbol('a$b').tex).toBe('\\text{a\\$b}');
  });

  it('deterministic: the same value built in different orders prints the same', () => {
    fc.assert(
      fc.property(polynomialScalar, polynomialScalar, (x, y) => {
        const p = add(x, y);
        const q = add(y, x);
        expect(toInfix(p)).toBe(toInfix(q));
        expect(toText(p)).toBe(toText(q));
        expect(toLatex(p)).toBe(toLatex(q));
      }),
      { numRuns: 100 },
    );
  });
});

/**
 * A small reader for exactly the infix the printer emits (numbers, names, pi, sqrt/cos/sin/tan calls,
 * + - * / ^, parentheses), evaluating with the algebra: re-parsing must give the same value.
 */
function readInfix(text: string): Scalar {
  const tokens = text.match(/\d+|[A-Za-zθα-ω][A-Za-z0-9θα-ω']*|[-+*/^()]/g) ?? [];
  let i = 0;
  const peek = (): string | undefined => tokens[i];
  const next = (): string => tokens[i++]!;
  function expr(): Scalar {
    let v = termOf();
    while (peek() === '+' || peek() === '-') v = next() === '+' ? add(v, termOf()) : sub(v, termOf());
    return v;
  }
  function termOf(): Scalar {
    let v = unary();
    while (peek() === '*' || peek() === '/') v = next() === '*' ? mul(v, unary()) : div(v, unary());
    return v;
  }
  function unary(): Scalar {
    if (peek() === '-') {
      next();
      return neg(unary());
    }
    return power();
  }
  function power(): Scalar {
    const base = atom();
    if (peek() !== '^') return base;
    next();
    return pow(base, Number(next()));
  }
  function atom(): Scalar {
    const t = next();
    if (t === '(') {
      const v = expr();
      next();
      return v;
    }
    if (/^\d/.test(t)) return int(BigInt(t));
    if (t === 'pi') return PI;
    const fns: Record<string, (x: Scalar) => Scalar> = { sqrt, cos, sin, tan: (x) => div(sin(x), cos(x)) };
    if (fns[t] !== undefined && peek() === '(') {
      next();
      const v = expr();
      next();
      return fns[t](v);
    }
    return symbol(t);
  }
  return expr();
}

describe('toInfix is re-parseable', () => {
  it.each(CASES.filter(([name]) => !name.includes('tan')))('%s', (_, make) => {
    const s = make();
    expect(equals(readInfix(toInfix(s)), s)).toBe(true);
  });

  it('for random values', () => {
    fc.assert(
      fc.property(polynomialScalar, (x) => {
        expect(toInfix(readInfix(toInfix(x)))).toBe(toInfix(x));
      }),
      { numRuns: 150 },
    );
  });
});

describe('toDecimal', () => {
  it.each([
    [() => sqrtOf(3), 2, '.', '1.73'],
    [() => sqrtOf(3), 2, ',', '1,73'],
    [() => ratio(1, 2), 6, '.', '0.5'],
    [() => ratio(-1, 3), 4, '.', '-0.3333'],
    [() => ratio(2, 3), 0, '.', '1'],
    [() => ratio(-1, 1000), 2, '.', '0'],
    [() => int(5), 3, '.', '5'],
    [() => ratio(5, 8), 2, '.', '0.63'],
    [() => cos(fromDegrees(ratio(45, 2))), 6, ',', '0,92388'],
  ])('%#', (make, digits, separator, expected) => {
    expect(toDecimal(make(), digits, { decimalSeparator: separator })).toBe(expected);
  });

  it('is null with a free symbol', () => {
    expect(toDecimal(a)).toBeNull();
  });
});
