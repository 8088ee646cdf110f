// The working: the derivation's steps, and in step mode the player that moves through them.
import { calc } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import type { RenderOptions } from '../../render/options';
import type { Derivation } from '../../symbolic';
import { latexFor, type WrittenOutput } from '../engine/written-output';
import { h } from '../dom';
import { watchOverflow } from '../overflow';
import { renderDerivationList } from './derivation-list';
import { createLineTypesetter, inViewport } from './derivation-typeset';
import { createStepPlayer, type StepMove } from './step-player';

export interface WorkingView {
  /** The player (hidden unless in step mode), then the list of steps. */
  readonly elements: readonly HTMLElement[];
  /**
   * Shows `derivation`; with `shown`, steps 1…shown in step mode, of which only the current one and
   * `context` before it stay in sight (all when undefined). `written`: what the worker wrote of it
   * (its lines are used when written for `render`, else they are written here).
   */
  show(
    derivation: Derivation,
    render: RenderOptions,
    reading: { shown?: number; context?: number },
    written?: WrittenOutput,
  ): void;
  dispose(): void;
}

/**
 * Which lines of the new rendering of `list` are in sight (`box`), read from the old one's
 * positions before it changes (a layout at most of what changed since the last frame, such as the
 * input's message, not of the new lines; measured after the change, the new lines would be laid out
 * once more before the frame). A new line takes the place of the old one at its position; a line
 * past the old list's end is measured when that end was in sight. `unseen`: the old item at a
 * position was out of sight (its refill may wait). Undefined on the first rendering: nothing to
 * read from.
 */
function sightByPosition(list: HTMLElement) {
  const before = [...list.children].map(inViewport);
  if (before.length === 0) return undefined;
  let after: Map<Element, number> | undefined; // the new list's positions, read once
  return {
    box: (box: HTMLElement) => {
      after ??= new Map([...list.children].map((item, at) => [item, at]));
      const item = box.parentElement;
      const at = item ? (after.get(item) ?? -1) : -1;
      return before[at] ?? (before.at(-1) === true && inViewport(item ?? box));
    },
    unseen: (at: number) => before[at] === false,
  };
}

/** `scroll`: keep the current step in sight (a slide's frame has no page of its own to scroll). */
export function createWorking(lang: Lang, scroll: boolean, move: (move: StepMove) => void): WorkingView {
  const steps = h('ol', { class: 'steps', 'aria-label': calc.derivation[lang] });
  const overflow = watchOverflow(steps, '.step-math', calc.wideLine[lang]);
  const player = createStepPlayer(lang, move);
  const typesetter = createLineTypesetter((boxes) => overflow.measureLater(boxes));
  return {
    elements: [player.element, steps],
    show(derivation, render, { shown, context }, written) {
      // (In step mode the current step is scrolled to: the old positions say nothing then.)
      const sight = shown === undefined ? sightByPosition(steps) : undefined;
      const made = renderDerivationList(
        steps,
        derivation,
        { ...render, shown, context },
        { typesetter, unseen: sight?.unseen },
        latexFor(written, render),
      );
      const boxes = made.flatMap((item) => [...item.querySelectorAll<HTMLElement>('.step-math')]);
      // (A line still waiting is checked once the typesetter has put it in.)
      overflow.measureLater(boxes.filter((box) => !box.hasAttribute('aria-busy')));
      if (scroll) steps.querySelector('.current')?.scrollIntoView({ block: 'nearest' });
      typesetter.flush(sight?.box);
      player.element.hidden = shown === undefined;
      if (shown !== undefined) player.show(shown, derivation.steps.length);
    },
    dispose() {
      typesetter.dispose();
      overflow.dispose();
    },
  };
}
