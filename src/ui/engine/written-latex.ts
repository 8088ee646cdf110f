// A calculation's LaTeX as the calculator typesets it, written where the calculation ran. For a
// large derivation (a product of five quaternions: 16 lines, 139 KB) writing the lines and cutting
// them into pieces takes the page's thread tens of milliseconds, more while that code is cold; the
// worker does it beside the calculation, and the page only typesets the strings it gets.
import { derivationStepLines, displayToLatex } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import { calculate, valueToDisplay, type Calculation } from '../../symbolic';
import { lineFormulas, resultFormulas } from './line-pieces';

/** What the calculator's LaTeX depends on besides the calculation: the reading toggles, the language. */
export type LatexOptions = Pick<RenderOptions, 'notation' | 'numbers' | 'lang'>;

export interface WrittenLatex {
  /** The options it was written for ({@link latexKey}): other options need it written anew. */
  readonly key: string;
  /** One line per step (derivationStepLines, marks as HTML classes for the highlighting). */
  readonly lines: readonly string[];
  /** Each line's formulas (`lineFormulas`): null for a line shown collapsed. */
  readonly formulas: readonly (readonly string[] | null)[];
  /** The result's formulas (`resultFormulas` of its LaTeX). */
  readonly result: readonly string[];
}

/** A calculation with its LaTeX (null when it failed), and how long the calculation alone took. */
export interface WorkedCalculation {
  readonly calculation: Calculation;
  readonly latex: WrittenLatex | null;
  /** ms of the calculation, without the LaTeX: what the page's thread would spend on it. */
  readonly ms: number;
}

export const latexKey = (options: LatexOptions): string =>
  `${options.notation} ${options.numbers} ${options.lang}`;

/** The LaTeX the calculator typesets for the good calculation `good` under `options`. */
export function writeLatex(good: Extract<Calculation, { ok: true }>, options: LatexOptions): WrittenLatex {
  const render = { notation: options.notation, numbers: options.numbers, lang: options.lang };
  const lines = derivationStepLines(good.derivation, { ...render, marks: 'html' });
  const result = displayToLatex(valueToDisplay(good.value), { ...render, marks: 'none' });
  return { key: latexKey(render), lines, formulas: lines.map(lineFormulas), result: resultFormulas(result) };
}

/** Calculates `text` and writes its LaTeX for `options`. */
export function workOut(text: string, options: LatexOptions): WorkedCalculation {
  const start = performance.now();
  const calculation = calculate(text);
  const ms = performance.now() - start;
  return { calculation, ms, latex: calculation.ok ? writeLatex(calculation, options) : null };
}
