// Draws a derivation's steps: each step is its line of working (typeset with KaTeX) and its
// explanation. Highlighting is data-driven: a step names the marks it touched, and the LaTeX
// renderer gives those marks the class `qlab-highlight`, which CSS shows for the current step.
import './lazy-steps.css';
import type { Lang } from '../../i18n/lang';
import { derivationStepLines } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import type { Derivation } from '../../symbolic';
import { h } from '../dom';
import { typesetLine, type LineTypesetter } from './derivation-typeset';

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
 * The items of a list's last rendering by what they show, so that a re-rendering keeps the
 * unchanged ones in place: the browser then styles, lays out and paints only the new lines.
 */
const previousItems = new WeakMap<HTMLElement, Map<string, HTMLElement>>();

/** Makes `list`'s children exactly `items`, touching only the positions that differ. */
function reconcile(list: HTMLElement, items: readonly HTMLElement[]): void {
  items.forEach((item, index) => {
    const at = list.children[index];
    if (at !== item) list.insertBefore(item, at ?? null);
  });
  while (list.children.length > items.length) list.lastElementChild!.remove();
}

/**
 * Renders steps 1..shown of `derivation` into `list` (an <ol>), the last shown one marked current.
 * Returns the items that are new in this rendering (the others were kept from the last one).
 * With `typesetter`, new lines other than the current one wait for it (call its `flush` once the
 * list is in the document); without, every line is typeset before this returns.
 */
export function renderDerivationList(
  list: HTMLElement,
  derivation: Derivation,
  options: ListOptions,
  typesetter?: LineTypesetter,
): HTMLElement[] {
  const renderOptions: RenderOptions = { ...options, marks: 'html' };
  const shown = Math.min(options.shown ?? derivation.steps.length, derivation.steps.length);
  const items: HTMLElement[] = [];
  const previous = previousItems.get(list) ?? new Map<string, HTMLElement>();
  const kept = new Map<string, HTMLElement>();
  const made: HTMLElement[] = [];
  /** The previous rendering's element for `key`, or a new one from `make`. */
  const item = (key: string, make: () => HTMLElement) => {
    let element = previous.get(key);
    if (!element) made.push((element = make()));
    previous.delete(key);
    kept.set(key, element);
    items.push(element);
  };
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
      item(`stage ${index} ${stageTitle}`, () => h('li', { class: 'stage' }, stageTitle));
    }
    stage = stageTitle ?? stage;
    const latex = `\\displaystyle ${lines[index] ?? ''}`;
    const explanation = step.explanation[options.lang];
    // Only the one-step reading has a current step; the all-steps reading shows every step alike.
    const current = options.shown !== undefined && index === shown - 1;
    item(`${current} ${step.rule} ${explanation} ${latex}`, () => {
      const math = h('div', { class: 'step-math' });
      if (typesetter) typesetter.line(math, latex, options.lang, current);
      else typesetLine(math, latex, options.lang);
      return h(
        'li',
        {
          class: current ? 'step current' : 'step',
          'data-testid': 'step',
          'data-rule': step.rule,
          'aria-current': current ? 'step' : undefined,
        },
        math,
        h('p', { class: 'step-explanation' }, explanation),
      );
    });
  });
  previousItems.set(list, kept);
  reconcile(list, items);
  return made;
}
