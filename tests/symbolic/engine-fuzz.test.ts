// No input may throw out of calculate() or hang: random well-formed expressions from a small
// grammar of the language, and random strings over its alphabet.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';

/** Each input must be answered well within this (ms); the limits make the worst case bounded. */
const BUDGET_MS = 4000;

function check(input: string): void {
  const t = performance.now();
  const c = calculate(input);
  const elapsed = performance.now() - t;
  expect(elapsed, input).toBeLessThan(BUDGET_MS);
  if (c.ok) {
    expect(c.derivation.steps.length).toBeGreaterThan(0);
    expect(c.derivation.steps.at(-1)!.rule).toBe('result');
  } else {
    expect(c.error.code).not.toBe('internal-error');
    expect(c.error.start).toBeGreaterThanOrEqual(0);
    expect(c.error.end).toBeLessThanOrEqual(input.length);
    expect(c.error.start).toBeLessThanOrEqual(c.error.end);
  }
}

const { expr } = fc.letrec<{ expr: string; atom: string }>((tie) => ({
  atom: fc.oneof(
    fc.constantFrom(
      '0',
      '1',
      '2',
      '0,5',
      '3/4',
      'i',
      'j',
      'k',
      'a',
      'b',
      'θ',
      'pi',
      '30°',
      '45°',
      '√3',
      '(0, 0, 1)',
      '[1, (0, 1, 1)]',
    ),
    fc.integer({ min: -9, max: 99 }).map(String),
  ),
  expr: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    tie('atom'),
    fc
      .tuple(tie('expr'), fc.constantFrom(' + ', ' - ', ' * ', ' · ', ' / ', ''), tie('expr'))
      .map(([a, op, b]) => `(${a})${op}(${b})`),
    tie('expr').map((a) => `(${a})*`),
    fc.tuple(tie('expr'), fc.integer({ min: -3, max: 4 })).map(([a, n]) => `(${a})^${n}`),
    fc
      .tuple(
        fc.constantFrom(
          'conj',
          'inv',
          'norm',
          'normalize',
          'sqrt',
          'cos',
          'sin',
          'tan',
          'exp',
          'log',
          'matrix',
          'polar',
          'axis',
          'angle',
        ),
        tie('expr'),
      )
      .map(([f, a]) => `${f}(${a})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `rot(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `dot(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `cross(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr'), tie('expr')).map(([a, b, c]) => `slerp(${a}, ${b}, ${c})`),
    fc.tuple(tie('expr'), tie('expr'), tie('expr')).map(([a, b, c]) => `euler(${a}, ${b}, ${c})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `q = ${a}; p = ${b}; q*p*conj(q)`),
    tie('expr').map((a) => `|${a}|`),
  ),
}));

describe('calculate() never throws and never hangs', () => {
  it('random well-formed expressions', () => {
    fc.assert(fc.property(expr, check), { numRuns: 400 });
  });

  it('random strings over the alphabet of the language', () => {
    const alphabet = fc.constantFrom(
      ...'0123456789 ,.+-*/^()[]|ijkabqpθπ°√·=;'.split(''),
      'cos',
      'rot',
      'conj',
      'inv',
      'slerp',
    );
    fc.assert(
      fc.property(
        fc.array(alphabet, { maxLength: 40 }).map((a) => a.join('')),
        check,
      ),
      { numRuns: 400 },
    );
  });

  it('arbitrary unicode strings', () => {
    fc.assert(fc.property(fc.string({ maxLength: 60 }), check), { numRuns: 200 });
  });
});
