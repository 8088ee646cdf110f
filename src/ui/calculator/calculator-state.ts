// The calculator's state and the rules read off it: which step a move leads to, whether the answer
// (the result and its 3D preview) is on screen yet, and what a hosting deck is told. Plain data and
// functions, so the rules are tested without a DOM.
import type { EmbedState } from '../../embed/protocol';
import type { WrittenOutput } from '../engine/written-output';
import type { Reading } from './reading-toggles';
import type { Good } from './result-panel';
import type { StepMove } from './step-player';

/** Everything the calculator shows follows from this. */
export interface CalculatorState extends Reading {
  /** The step shown in step mode (1-based), null for the first. */
  step: number | null;
  /** The last expression that calculated; it stays on screen (dimmed) while the input has an error. */
  good: Good | null;
  /**
   * `good`'s output as text as the worker wrote it: its LaTeX for the reading options it was asked
   * with (its `key`), used while they are still the options (after a toggle the page writes the
   * LaTeX itself).
   */
  written: WrittenOutput | null;
  /** The expression in the input has an error (the derivation shown is an older one). */
  failed: boolean;
  /** The reader asked to see the answer before the last step. */
  revealed: boolean;
}

/** The step a move leads to, from `step` (null: the first) among `total`. */
export function stepAfter(move: StepMove, step: number | null, total: number): number {
  const current = Math.min(step ?? 1, total);
  const target = move === 'first' ? 1 : move === 'last' ? total : current + move;
  return Math.max(1, Math.min(target, total));
}

/** The step on screen in step mode (clamped to the steps there are), undefined with all steps shown. */
export function shownStep(state: CalculatorState): number | undefined {
  if (state.mode !== 'step' || !state.good) return undefined;
  return Math.min(state.step ?? 1, state.good.derivation.steps.length);
}

/**
 * Whether the answer is on screen. Step by step it is held back until the last step, so that a
 * class can work it out first, unless the reader asked for it.
 */
export function answerShown(state: CalculatorState): boolean {
  const shown = shownStep(state);
  return shown === undefined || state.revealed || shown >= (state.good?.derivation.steps.length ?? 0);
}

/** Whether the "show the answer now" toggle has something to do. */
export function answerHeldBack(state: CalculatorState): boolean {
  const shown = shownStep(state);
  return shown !== undefined && shown < (state.good?.derivation.steps.length ?? 0);
}

/** What the message API reports to a hosting deck: 0 of 0 while the expression has an error. */
export function embedState(state: CalculatorState, expr: string): EmbedState {
  if (state.failed || !state.good) return { step: 0, total: 0, expr };
  const total = state.good.derivation.steps.length;
  return { step: shownStep(state) ?? 0, total, expr };
}
