// KaTeX within the page's means: a formula beyond the typesetting limit (hundreds of terms) is
// shown collapsed, with its size, and on request as its LaTeX source in a scrolling box, instead of
// holding the page for seconds or minutes while KaTeX builds a node per symbol.
import { collapsedLine, speed } from '../../i18n/speed-strings';
import type { Lang } from '../../i18n/lang';
import { renderMath, type RenderMathOptions } from '../../render/katex';
import { countTerms, exceedsTypesetLimit } from '../../render/output-limits';
import { h } from '../dom';
import { idleSlices } from '../idle';

/** The pieces of a long formula are all in within this time even when the page is never idle. */
const PIECES_TIMEOUT_MS = 1000;

function collapsed(latex: string, lang: Lang, terms: number): HTMLElement {
  const kilobytes = Math.round(latex.length / 1024);
  const caption = collapsedLine(terms, kilobytes)[lang];
  const button = h('button', { type: 'button', class: 'line-limit-show' }, speed.showLine[lang]);
  const box = h(
    'div',
    { class: 'line-limit', 'data-testid': 'line-limit' },
    h('span', {}, caption),
    ' ',
    button,
  );
  button.addEventListener('click', () => {
    const source = h('pre', { class: 'line-source', tabindex: '0', 'aria-label': caption }, latex);
    box.replaceWith(source);
    source.focus();
  });
  return box;
}

/**
 * Typesets `latex` into `element`; true when KaTeX typeset it (false: collapsed, or the source on an
 * error). `terms`: how many terms a collapsed one has, when counted already (in the worker).
 */
export function renderLimitedMath(
  element: HTMLElement,
  latex: string,
  lang: Lang,
  opts: RenderMathOptions = {},
  terms?: number,
): boolean {
  if (!exceedsTypesetLimit(latex)) return renderMath(element, latex, opts).ok;
  element.replaceChildren(collapsed(latex, lang, terms ?? countTerms(latex)));
  return false;
}

/**
 * Puts formula `index` of `formulas` into `element` with `typeset`: a formula alone into the element
 * itself, one of several pieces into a box of its own after those before it (lazy-steps.css lays
 * them out one under the other).
 */
export function putFormula(
  element: HTMLElement,
  formulas: readonly string[],
  index: number,
  typeset: (into: HTMLElement, latex: string) => void,
): void {
  const latex = formulas[index]!;
  if (formulas.length === 1) return typeset(element, latex);
  const piece = h('span', { class: 'line-piece' });
  typeset(piece, latex);
  element.append(piece);
}

/** A formula being typeset in slices (see {@link renderLimitedMathInSlices}). */
export interface SlicedMath {
  /** Typesets what is left now (the page is printed, or the formula is about to be shown). */
  finish(): void;
  /** Stops: what is not typeset yet stays out. */
  cancel(): void;
}

/**
 * As {@link renderLimitedMath}, for a formula that may be long, given as its `formulas`
 * (`resultFormulas` of ../engine/line-pieces.ts): several pieces are typeset one under the other, a
 * slice of them now and the rest in idle slices, so that no task holds the page for longer than a
 * frame. Null when all of it is in already; else `done` is called once it is.
 */
export function renderLimitedMathInSlices(
  element: HTMLElement,
  formulas: readonly string[],
  lang: Lang,
  opts: RenderMathOptions,
  done: () => void,
): SlicedMath | null {
  if (formulas.length === 1) {
    renderLimitedMath(element, formulas[0]!, lang, opts);
    return null;
  }
  element.replaceChildren();
  let next = 0;
  let now = true;
  const step = () => {
    putFormula(element, formulas, next++, (into, latex) => renderMath(into, latex, opts));
    if (next < formulas.length) return true;
    if (!now) done();
    return false;
  };
  const slices = idleSlices(step, PIECES_TIMEOUT_MS);
  slices.runNow();
  now = false;
  if (next === formulas.length) return null;
  return {
    finish() {
      slices.stop();
      while (next < formulas.length && step());
    },
    cancel: () => slices.stop(),
  };
}
