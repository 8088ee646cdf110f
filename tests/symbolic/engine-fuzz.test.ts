// No input may throw out of calculate() or hang: random well-formed expressions from a small
// grammar of the language, and random strings over its alphabet.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { expr, languageString } from './arbitraries';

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

describe('calculate() never throws and never hangs', () => {
  it('random well-formed expressions', () => {
    fc.assert(fc.property(expr, check), { numRuns: 400 });
  });

  it('random strings over the alphabet of the language', () => {
    fc.assert(fc.property(languageString, check), { numRuns: 400 });
  });

  it('arbitrary unicode strings', () => {
    fc.assert(fc.property(fc.string({ maxLength: 60 }), check), { numRuns: 200 });
  });
});
