// KaTeX within the page's means: a formula beyond the typesetting limit (hundreds of terms) is
// shown collapsed, with its size, and on request as its LaTeX source in a scrolling box, instead of
// holding the page for seconds or minutes while KaTeX builds a node per symbol.
import { collapsedLine, speed } from '../../i18n/speed-strings';
import type { Lang } from '../../i18n/lang';
import { renderMath, type RenderMathOptions } from '../../render/katex';
import { countTerms, exceedsTypesetLimit } from '../../render/output-limits';
import { h } from '../dom';

function collapsed(latex: string, lang: Lang): HTMLElement {
  const kilobytes = Math.round(latex.length / 1024);
  const caption = collapsedLine(countTerms(latex), kilobytes)[lang];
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

/** Typesets `latex` into `element`; true when KaTeX typeset it (false: collapsed, or the source on an error). */
export function renderLimitedMath(
  element: HTMLElement,
  latex: string,
  lang: Lang,
  opts: RenderMathOptions = {},
): boolean {
  if (!exceedsTypesetLimit(latex)) return renderMath(element, latex, opts).ok;
  element.replaceChildren(collapsed(latex, lang));
  return false;
}
