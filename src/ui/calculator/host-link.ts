// Inside a slide's iframe the hosting page steps the derivation and sets the expression through
// the message API (src/embed/README.md); this maps its commands onto the calculator.
import { attachMessageApi, type MessageApi } from '../../embed/message-api';
import type { EmbedState } from '../../embed/protocol';
import type { StepMove } from './step-player';

export interface SteppedCalculator {
  /** Sets the step to show before `move(0)` re-shows it (the view clamps it). */
  setStep(step: number): void;
  move(move: StepMove): void;
  setExpression(expr: string): void;
  state(): EmbedState;
}

/** Listens to the framing page; null when the page is not framed. */
export function linkToHost(
  calculator: SteppedCalculator,
  allowedOrigins: readonly string[],
): MessageApi | null {
  if (window.parent === window) return null;
  return attachMessageApi(
    {
      next: () => calculator.move(1),
      prev: () => calculator.move(-1),
      goto(n) {
        calculator.setStep(n);
        calculator.move(0);
      },
      reset: () => calculator.move('first'),
      setExpression: (expr) => calculator.setExpression(expr),
      state: () => calculator.state(),
    },
    { allowedOrigins },
  );
}
