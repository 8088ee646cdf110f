// A derivation shown in place (the chapters' worked examples): the same step list as the
// calculator, read-only, with a link that opens the example in the calculator.
import './calculator.css';
import { calc } from '../../i18n/calc-strings';
import { withErrorMessage } from '../../i18n/errors-on-demand';
import type { Lang } from '../../i18n/lang';
import { displayToLatex } from '../../render/latex';
import { renderMath } from '../../render/katex';
import { calculate } from '../../symbolic';
import { valueToDisplay } from '../../symbolic';
import { h } from '../dom';
import { watchOverflow } from '../overflow';
import { calculatorQuery, type Notation, type NumberMode } from '../url-state';
import { renderDerivationList } from './derivation-list';

export interface PanelOptions {
  readonly expr: string;
  readonly lang: Lang;
  readonly notation?: Notation;
  readonly numbers?: NumberMode;
  /** Result only, with the steps folded away behind a disclosure. */
  readonly compact?: boolean;
}

export function calculatorLink(expr: string, lang: Lang): string {
  return `?${calculatorQuery(expr, lang)}`;
}

export function mountDerivationPanel(container: HTMLElement, options: PanelOptions): { dispose(): void } {
  const { expr, lang } = options;
  const render = { notation: options.notation ?? 'sum', numbers: options.numbers ?? 'exact', lang } as const;
  const calculation = calculate(expr);
  const source = h('p', { class: 'panel-input' }, h('code', {}, expr));
  const link = h('a', { class: 'panel-link', href: calculatorLink(expr, lang) }, calc.openInCalculator[lang]);
  if (!calculation.ok) {
    // Our own examples are tested to calculate; this only guards against a future regression.
    // (the message may come after the panel was taken down: then it is not shown)
    let disposed = false;
    withErrorMessage(calculation.error, lang, (message) => {
      if (!disposed)
        container.replaceChildren(source, h('p', { class: 'error-message', role: 'alert' }, message));
    });
    return {
      dispose() {
        disposed = true;
      },
    };
  }
  const steps = h('ol', { class: 'steps', 'aria-label': calc.derivation[lang] });
  renderDerivationList(steps, calculation.derivation, render);
  const result = h('div', { class: 'result', 'data-testid': 'result' });
  renderMath(result, displayToLatex(valueToDisplay(calculation.value), { ...render, marks: 'none' }), {
    displayMode: true,
  });
  const body = options.compact ? h('details', {}, h('summary', {}, calc.derivation[lang]), steps) : steps;
  container.replaceChildren(
    h(
      'div',
      { class: 'derivation-panel output' },
      source,
      body,
      h('h4', { class: 'result-heading' }, calc.result[lang]),
      result,
      link,
    ),
  );
  const overflow = watchOverflow(container, '.step-math', calc.wideLine[lang]);
  return {
    dispose() {
      overflow.dispose();
      container.replaceChildren();
    },
  };
}
