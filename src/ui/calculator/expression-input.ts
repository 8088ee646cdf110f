// The calculator's input: the expression box, the keypad for characters a keyboard lacks, the
// paper's examples, the error message (with the offending characters marked) and the toggles.
import { calc } from '../../i18n/calc-strings';
import { loadErrorMessages, withErrorMessage } from '../../i18n/errors-on-demand';
import type { Lang } from '../../i18n/lang';
import type { Calculation } from '../../symbolic';
import { h } from '../dom';
import { PAPER_EXAMPLES, insertExample } from './examples';
import { renderKeypad } from './keypad';

export type Failed = Extract<Calculation, { ok: false }>;

export interface ExpressionInput {
  /** The input section (`hidden` when a slide shows the derivation alone). */
  readonly element: HTMLElement;
  readonly textarea: HTMLTextAreaElement;
  /** Shows the message and marks the offending characters; `stale` adds that the working shown is older. */
  showError(calculation: Failed, stale: boolean): void;
  clearError(): void;
}

export interface InputOptions {
  readonly lang: Lang;
  readonly initial: string;
  readonly hidden: boolean;
  /** Controls shown under the input (the reading toggles). */
  readonly toggles: HTMLElement;
  /** The text changed by typing (`typed`) or by picking an example. */
  changed(how: 'typed' | 'picked'): void;
}

function examplePicker(lang: Lang, pick: (expr: string) => void): HTMLSelectElement {
  const select = h(
    'select',
    { class: 'examples', 'aria-label': calc.examples[lang] },
    h('option', { value: '' }, calc.examplesPick[lang]),
    ...PAPER_EXAMPLES.map((example) => h('option', { value: example.expr }, example.label[lang])),
  );
  select.addEventListener('change', () => {
    if (!select.value) return;
    const expr = select.value;
    select.value = '';
    pick(expr);
  });
  return select;
}

export function createExpressionInput(options: InputOptions): ExpressionInput {
  const { lang } = options;
  const textarea = h('textarea', {
    id: 'expr',
    class: 'expr-input',
    rows: '2',
    spellcheck: 'false',
    autocapitalize: 'off',
    autocomplete: 'off',
    'data-testid': 'expr-input',
    'aria-describedby': 'expr-hint expr-error',
  });
  textarea.value = options.initial;
  textarea.addEventListener('input', () => options.changed('typed'));
  // The error messages are not on the first derivation's path: fetched when the student turns to
  // the input, so that a mistyped line is answered at once.
  textarea.addEventListener('focus', () => void loadErrorMessages().catch(() => {}), { once: true });
  /** Counts the errors shown and cleared: a message that arrives late shows only if still the latest. */
  let errorsShown = 0;
  const examples = examplePicker(lang, (expr) => {
    if (!insertExample(textarea, expr)) options.changed('picked');
  });
  const error = h('div', {
    id: 'expr-error',
    class: 'error',
    'data-testid': 'error',
    role: 'alert',
    hidden: true,
  });
  const element = h(
    'section',
    // A slide may show the derivation alone (?show=derivation); the input then stays out of sight.
    { class: 'calc-input', hidden: options.hidden },
    h('label', { for: 'expr', class: 'input-label' }, calc.inputLabel[lang]),
    textarea,
    h('p', { id: 'expr-hint', class: 'hint' }, calc.inputHint[lang]),
    h('div', { class: 'input-tools' }, renderKeypad(textarea, lang), examples),
    error,
    options.toggles,
  );
  return {
    element,
    textarea,
    showError(calculation, stale) {
      const { start, end } = calculation.error;
      const text = calculation.input;
      const from = Math.max(0, Math.min(start, text.length));
      const to = Math.max(from, Math.min(end, text.length));
      const marked = h('mark', {}, text.slice(from, to) || ' ');
      const shown = ++errorsShown;
      // (At once once the messages are loaded; a message that comes after a newer answer is dropped.)
      withErrorMessage(calculation.error, lang, (message) => {
        if (shown !== errorsShown) return;
        error.replaceChildren(
          h('p', { class: 'error-message' }, message),
          h('p', { class: 'error-source' }, h('code', {}, text.slice(0, from), marked, text.slice(to))),
          stale ? h('p', { class: 'error-stale' }, calc.staleNote[lang]) : '',
        );
        error.hidden = false;
        textarea.setAttribute('aria-invalid', 'true');
      });
    },
    clearError() {
      errorsShown++;
      error.hidden = true;
      error.replaceChildren();
      textarea.removeAttribute('aria-invalid');
    },
  };
}
