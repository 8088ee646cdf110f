// A calculation's output as the calculator shows it, written as text where the calculation ran: the
// LaTeX it typesets and the result's components. For a large derivation (a product of five
// quaternions: 16 lines, 139 KB of LaTeX, components of 256 terms) writing the lines, cutting them
// into pieces and printing the components takes the page's thread tens of milliseconds, more while
// that code is cold; the worker does it beside the calculation, and the page only typesets and
// puts in the strings it gets.
import { componentTexts } from '../../render/components';
import { derivationStepLines, displayToLatex } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import { calculate, valueToDisplay, type Calculation } from '../../symbolic';
import { lineFormulas, resultFormulas, type LineFormulas } from './line-pieces';

/** What the calculator's LaTeX depends on besides the calculation: the reading toggles, the language. */
export type LatexOptions = Pick<RenderOptions, 'notation' | 'numbers' | 'lang'>;

export interface WrittenOutput {
  /** The options it was written for ({@link latexKey}): other options need it written anew. */
  readonly key: string;
  /** One line per step (derivationStepLines, marks as HTML classes for the highlighting). */
  readonly lines: readonly string[];
  /** What each line is typeset as (`lineFormulas`). */
  readonly formulas: readonly LineFormulas[];
  /** The result's formulas (`resultFormulas` of its LaTeX). */
  readonly result: readonly string[];
  /** The result's components (`componentTexts`; the same for every option). */
  readonly components: readonly string[];
}

/** A calculation with its output as text (null when it failed), and how long the calculation alone took. */
export interface WorkedCalculation {
  readonly calculation: Calculation;
  readonly written: WrittenOutput | null;
  /** ms of the calculation, without the LaTeX: what the page's thread would spend on it. */
  readonly ms: number;
}

export const latexKey = (options: LatexOptions): string =>
  `${options.notation} ${options.numbers} ${options.lang}`;

/** `written`'s LaTeX when it was written for `options` (else the page writes it itself). */
export const latexFor = (written: WrittenOutput | undefined, options: LatexOptions) =>
  written?.key === latexKey(options) ? written : undefined;

/** What the calculator shows as text of the good calculation `good` under `options`. */
export function writeOutput(good: Extract<Calculation, { ok: true }>, options: LatexOptions): WrittenOutput {
  const render = { notation: options.notation, numbers: options.numbers, lang: options.lang };
  const lines = derivationStepLines(good.derivation, { ...render, marks: 'html' });
  const result = displayToLatex(valueToDisplay(good.value), { ...render, marks: 'none' });
  return {
    key: latexKey(render),
    lines,
    formulas: lines.map(lineFormulas),
    result: resultFormulas(result),
    components: componentTexts(good.value),
  };
}

/** Calculates `text` and writes its output for `options`. */
export function workOut(text: string, options: LatexOptions): WorkedCalculation {
  const start = performance.now();
  const calculation = calculate(text);
  const ms = performance.now() - start;
  return { calculation, ms, written: calculation.ok ? writeOutput(calculation, options) : null };
}
