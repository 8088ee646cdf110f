import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { derivationRows, derivationStepLines, displayToLatex } from '../../src/render/latex';
import { katexOptions } from '../../src/render/katex-settings';
import { calculate } from '../../src/symbolic/engine';

const EXAMPLES = [
  '(1 + j + k)(1 + i)',
  '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
  'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*',
  'inv([1, (2, 3, 4)])',
  'matrix(s + ix + jy + kz)',
];

function derive(expr: string) {
  const calculation = calculate(expr);
  if (!calculation.ok) throw new Error(`engine rejected ${expr}`);
  return calculation.derivation;
}

/** The aligned block without stage rows and alignment marks (the `&` before a relation), as one string. */
const flatten = (rows: string[]) =>
  rows
    .filter((r) => !r.includes('\\textbf'))
    .join(' ')
    .replace(/&(?=\\neq|\\approx|=)/g, '');

describe('derivationStepLines', () => {
  it.each(EXAMPLES)('gives one KaTeX-valid line per step of %s', (expr) => {
    const der = derive(expr);
    const lines = derivationStepLines(der, { marks: 'html' });
    expect(lines).toHaveLength(der.steps.length);
    for (const line of lines) expect(() => katex.renderToString(line, katexOptions(true))).not.toThrow();
  });

  it.each(EXAMPLES)('starts each step with its left side where it has one (%s)', (expr) => {
    const der = derive(expr);
    const lines = derivationStepLines(der);
    der.steps.forEach((step, index) => {
      if (step.lhs) expect(lines[index]!.startsWith(displayToLatex(step.lhs))).toBe(true);
    });
  });

  it.each(EXAMPLES)('says the same as the aligned block (%s)', (expr) => {
    const der = derive(expr);
    // Every row of the exported block appears, in order, in the step lines read one after another.
    const stepText = derivationStepLines(der).join(' ');
    expect(stepText.replace(/\s+/g, '')).toBe(flatten(derivationRows(der)).replace(/\s+/g, ''));
  });
});
