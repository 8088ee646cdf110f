// Reading a derivation one step at a time: buttons, and the keys presenters' remotes send.
import { calc, fill } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import { h } from '../dom';

/** A move of the one-step reading; 0 re-shows the current step (after it was set directly). */
export type StepMove = -1 | 0 | 1 | 'first' | 'last';

const KEY_MOVES: Record<string, StepMove> = {
  ArrowRight: 1,
  ' ': 1,
  PageDown: 1,
  ArrowLeft: -1,
  PageUp: -1,
  Home: 'first',
  End: 'last',
};

/** True where a key belongs to the element itself (typing, choosing), not to the step player. */
function ownsKeys(target: EventTarget | null): boolean {
  return (
    target instanceof HTMLElement &&
    (target.isContentEditable ||
      ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName) ||
      target.closest('[role="slider"], canvas') !== null)
  );
}

/**
 * Steps with →/Space/PageDown, ←/PageUp, Home/End anywhere in `scope` except in text fields and
 * other controls that use those keys themselves.
 * `move` returns false when it did not use the key, which is then left to the browser.
 */
export function attachStepKeys(scope: Document | HTMLElement, move: (step: StepMove) => boolean): () => void {
  const onKey = (event: Event) => {
    if (!(event instanceof KeyboardEvent)) return;
    const step = KEY_MOVES[event.key];
    if (step === undefined || event.altKey || event.ctrlKey || event.metaKey || ownsKeys(event.target))
      return;
    // A focused button handles Space itself (it clicks); don't step twice.
    if (event.key === ' ' && event.target instanceof HTMLButtonElement) return;
    if (move(step)) event.preventDefault();
  };
  scope.addEventListener('keydown', onKey);
  return () => scope.removeEventListener('keydown', onKey);
}

export interface StepPlayer {
  readonly element: HTMLElement;
  /** Shows step `current` of `total`; the buttons stay the same elements, so focus stays on them. */
  show(current: number, total: number): void;
}

export function createStepPlayer(lang: Lang, go: (step: StepMove) => void): StepPlayer {
  const button = (label: string, symbol: string, move: StepMove) => {
    const el = h(
      'button',
      { type: 'button', class: 'step-button', 'aria-label': label, title: label },
      symbol,
    );
    el.addEventListener('click', () => go(move));
    return el;
  };
  const first = button(calc.first[lang], '«', 'first');
  const previous = button(calc.previous[lang], '‹', -1);
  const next = button(calc.next[lang], '›', 1);
  const last = button(calc.last[lang], '»', 'last');
  const count = h('span', { class: 'step-count', 'data-testid': 'step-count', 'aria-live': 'polite' });
  const element = h(
    'div',
    { class: 'player' },
    h(
      'div',
      { class: 'player-buttons', role: 'group', 'aria-label': calc.oneStep[lang] },
      first,
      previous,
      count,
      next,
      last,
    ),
    h('p', { class: 'hint' }, calc.stepKeys[lang]),
  );
  return {
    element,
    show(current, total) {
      count.textContent = fill(calc.stepOf[lang], { n: current, total });
      // aria-disabled keeps the buttons focusable, so focus is not lost at either end.
      for (const el of [first, previous]) el.setAttribute('aria-disabled', String(current <= 1));
      for (const el of [next, last]) el.setAttribute('aria-disabled', String(current >= total));
    },
  };
}
