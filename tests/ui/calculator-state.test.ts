import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import {
  answerHeldBack,
  answerShown,
  embedState,
  stepAfter,
  type CalculatorState,
} from '../../src/ui/calculator/calculator-state';
import type { Good } from '../../src/ui/calculator/result-panel';

const PRODUCT = '(1 + j + k)(1 + i)';

function good(expr: string): Good {
  const c = calculate(expr);
  if (!c.ok) throw new Error(`${expr} should calculate`);
  return c;
}

function state(changes: Partial<CalculatorState> = {}): CalculatorState {
  return {
    notation: 'sum',
    numbers: 'exact',
    mode: 'step',
    step: null,
    good: good(PRODUCT),
    written: null,
    failed: false,
    revealed: false,
    ...changes,
  };
}

const total = good(PRODUCT).derivation.steps.length;

describe('stepAfter', () => {
  it.each([
    [1, null, 2],
    [1, 2, 3],
    [-1, 1, 1],
    [1, total, total],
    ['first', 4, 1],
    ['last', null, total],
    [0, total + 5, total],
  ] as const)('move %j from step %j', (move, from, expected) => {
    expect(stepAfter(move, from, total)).toBe(expected);
  });
});

describe('the answer in step mode', () => {
  it('is held back before the last step and shown at it', () => {
    expect(total).toBeGreaterThan(2);
    for (let step = 1; step < total; step++) {
      expect(answerShown(state({ step }))).toBe(false);
      expect(answerHeldBack(state({ step }))).toBe(true);
    }
    expect(answerShown(state({ step: total }))).toBe(true);
    expect(answerHeldBack(state({ step: total }))).toBe(false);
    // A step beyond the end (from the URL) is the last one.
    expect(answerShown(state({ step: total + 3 }))).toBe(true);
  });

  it('is shown earlier when the reader asks, and always with all steps', () => {
    expect(answerShown(state({ step: 1, revealed: true }))).toBe(true);
    expect(answerHeldBack(state({ step: 1, revealed: true }))).toBe(true);
    expect(answerShown(state({ mode: 'all', step: 1 }))).toBe(true);
    expect(answerHeldBack(state({ mode: 'all', step: 1 }))).toBe(false);
  });
});

describe('embedState', () => {
  it('reports the step shown and the step count', () => {
    expect(embedState(state({ step: 2 }), PRODUCT)).toEqual({ step: 2, total, expr: PRODUCT });
    expect(embedState(state({ step: 99 }), PRODUCT)).toEqual({ step: total, total, expr: PRODUCT });
    expect(embedState(state({ mode: 'all' }), PRODUCT)).toEqual({ step: 0, total, expr: PRODUCT });
  });

  it('reports 0 of 0 while the expression has an error, though the old working stays on screen', () => {
    expect(embedState(state({ step: 3, failed: true }), '(1 + i')).toEqual({
      step: 0,
      total: 0,
      expr: '(1 + i',
    });
    expect(embedState(state({ good: null }), '')).toEqual({ step: 0, total: 0, expr: '' });
  });
});
