// Draws a derivation's steps: each step is its line of working (typeset with KaTeX) and its
// explanation. Highlighting is data-driven: a step names the marks it touched, and the LaTeX
// renderer gives those marks the class `qlab-highlight`, which CSS shows for the current step.
import type { Lang } from '../../i18n/lang';
import { derivationStepLines } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import { renderMath } from '../../render/katex';
import type { Derivation } from '../../symbolic';
import { h } from '../dom';

export interface ListOptions extends Omit<RenderOptions, 'marks'> {
  readonly lang: Lang;
  /** How many steps to show (1-based count); all when undefined. */
  readonly shown?: number;
  /**
   * Show only the current step and this many before it (projectors and small slide frames have no
   * room for the whole working); all shown steps when undefined.
   */
  readonly context?: number;
}

/**
 * Typeset lines by their LaTeX. While a student types, most lines of working stay the same (the
 * given values, the stages before the changed factor); KaTeX then runs only for the new ones.
 */
const typeset = new Map<string, Node>();
const TYPESET_CACHE_LIMIT = 400;

function renderLine(math: HTMLElement, latex: string): void {
  const cached = typeset.get(latex);
  if (cached) {
    math.append(cached.cloneNode(true));
    return;
  }
  const result = renderMath(math, latex);
  if (!result.ok) return; // the source is shown as text; not worth keeping
  if (typeset.size >= TYPESET_CACHE_LIMIT) typeset.clear();
  const first = math.firstChild;
  if (first) typeset.set(latex, first.cloneNode(true));
}

/** Renders steps 1..shown of `derivation` into `list` (an <ol>), the last shown one marked current. */
export function renderDerivationList(list: HTMLElement, derivation: Derivation, options: ListOptions): void {
  const renderOptions: RenderOptions = { ...options, marks: 'html' };
  const shown = Math.min(options.shown ?? derivation.steps.length, derivation.steps.length);
  const items: HTMLElement[] = [];
  // The same lines as the exported aligned block; typeset inline with \displaystyle, because KaTeX
  // breaks inline math after top-level + and =, so the 16 products of a distribution wrap.
  const lines = derivationStepLines(derivation, renderOptions);
  const first = options.context === undefined ? 0 : Math.max(0, shown - 1 - options.context);
  let stage: string | undefined;
  derivation.steps.slice(0, shown).forEach((step, index) => {
    const stageTitle = step.stage?.[options.lang];
    if (index < first) {
      stage = stageTitle ?? stage;
      return;
    }
    if (stageTitle && stageTitle !== stage) {
      items.push(h('li', { class: 'stage' }, stageTitle));
    }
    stage = stageTitle ?? stage;
    const math = h('div', { class: 'step-math' });
    renderLine(math, `\\displaystyle ${lines[index] ?? ''}`);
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
