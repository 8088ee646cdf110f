// Draws a derivation's steps: each step is its line of working (typeset with KaTeX) and its
// explanation. Highlighting is data-driven: a step names the marks it touched, and the marks carry
// CSS classes in the typeset math, so the same step list drives the all-steps and the one-step view.
import type { Lang } from '../../i18n/lang';
import { displayToLatex } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import { renderMath } from '../../render/katex';
import type { Derivation, Step } from '../../symbolic/derivation';
import { h } from '../dom';

export interface ListOptions extends Omit<RenderOptions, 'marks'> {
  readonly lang: Lang;
  /** How many steps to show (1-based count); all when undefined. */
  readonly shown?: number;
}

function stepLatex(step: Step, options: RenderOptions): string {
  const expr = displayToLatex(step.expr, options);
  return step.lhs ? `${displayToLatex(step.lhs, options)} = ${expr}` : `= ${expr}`;
}

/** Adds the `touched` class to the marks a step names, inside that step's typeset line. */
function highlightTouched(math: HTMLElement, step: Step): void {
  for (const id of step.touched) {
    for (const el of math.querySelectorAll(`.qlab-mark-${CSS.escape(id)}`)) el.classList.add('touched');
  }
}

/** Renders steps 1..shown of `derivation` into `list` (an <ol>), the last shown one marked current. */
export function renderDerivationList(list: HTMLElement, derivation: Derivation, options: ListOptions): void {
  const renderOptions: RenderOptions = { ...options, marks: 'html' };
  const shown = Math.min(options.shown ?? derivation.steps.length, derivation.steps.length);
  const items: HTMLElement[] = [];
  let stage: string | undefined;
  derivation.steps.slice(0, shown).forEach((step, index) => {
    const stageTitle = step.stage?.[options.lang];
    if (stageTitle && stageTitle !== stage) {
      items.push(h('li', { class: 'stage', 'aria-hidden': 'true' }, stageTitle));
    }
    stage = stageTitle ?? stage;
    const math = h('div', { class: 'step-math' });
    renderMath(math, stepLatex(step, renderOptions), { displayMode: true });
    highlightTouched(math, step);
    // Only the one-step reading has a current step; the all-steps reading shows every step alike.
    const current = options.shown !== undefined && index === shown - 1;
    items.push(
      h(
        'li',
        {
          class: current ? 'step current' : 'step',
          'data-testid': 'step',
          'data-rule': step.rule,
          'aria-current': current ? 'step' : undefined,
        },
        math,
        h('p', { class: 'step-explanation' }, step.explanation[options.lang]),
      ),
    );
  });
  list.replaceChildren(...items);
}
