// One line of the student's working: the input, the line typeset as it is typed, and the verdict
// beside it (an icon and a word, never colour alone), with the message below: for a wrong line the
// slip and the difference, for an error the message and the place in the line it points to.
import { check, lineLabel } from '../../i18n/check-strings';
import type { Lang } from '../../i18n/lang';
import { displayToLatex } from '../../render';
import { lineToDisplay, MAX_INPUT_LENGTH } from '../../symbolic';
import { renderLimitedMath } from '../calculator/limited-math';
import { h } from '../dom';
import type { LineReport } from '../engine/check-job';

export interface LineRow {
  readonly element: HTMLLIElement;
  readonly input: HTMLInputElement;
  /** Numbers the line (the task is line 1, so the first line of working is 2). */
  setNumber(line: number): void;
  /** Typesets what is typed now (cheap: parsed, not evaluated). */
  typeset(): void;
  /** Shows a verdict; null: none yet (the check has not answered, or ran out of time). */
  showReport(report: LineReport | null): void;
  /** Dims the verdict while a newer check is on its way. */
  setPending(pending: boolean): void;
}

const ICON: Record<LineReport['verdict'], string> = { right: '✓', wrong: '✗', error: '!', empty: '·' };

function verdictWord(verdict: LineReport['verdict'], lang: Lang): string {
  return check[verdict][lang];
}

/** The line's text with the error's range marked, so the place is seen and not only counted. */
function markedText(text: string, start: number, end: number): HTMLElement {
  const to = Math.max(end, start + 1);
  return h(
    'code',
    { class: 'check-error-text' },
    text.slice(0, start),
    h('mark', {}, text.slice(start, to) || ' '),
    text.slice(to),
  );
}

export function createLineRow(text: string, lang: Lang, remove: (row: LineRow) => void): LineRow {
  const number = h('span', { class: 'check-line-number', 'aria-hidden': 'true' });
  const input = h('input', {
    type: 'text',
    class: 'check-input',
    'data-testid': 'check-input',
    spellcheck: 'false',
    autocomplete: 'off',
    autocapitalize: 'off',
    maxlength: String(MAX_INPUT_LENGTH),
  });
  input.value = text;
  const math = h('span', { class: 'check-line-math', 'aria-hidden': 'true' });
  const icon = h('span', { class: 'check-icon', 'aria-hidden': 'true' });
  const word = h('span', { class: 'check-word' });
  const verdict = h('span', { class: 'check-verdict', 'data-testid': 'check-verdict' }, icon, word);
  const message = h('div', { class: 'check-message', 'data-testid': 'check-message' });
  const removeButton = h('button', { type: 'button', class: 'check-remove' }, '×');
  const element = h(
    'li',
    { class: 'check-line', 'data-testid': 'check-line' },
    number,
    h(
      'div',
      { class: 'check-line-body' },
      h('div', { class: 'check-line-row' }, input, verdict),
      math,
      message,
    ),
    removeButton,
  );
  let current: LineReport | null = null;
  const row: LineRow = {
    element,
    input,
    setNumber(line) {
      number.textContent = String(line);
      input.setAttribute('aria-label', lineLabel(line)[lang]);
      removeButton.setAttribute('aria-label', `${check.removeLine[lang]} ${line}`);
      removeButton.title = check.removeLine[lang];
    },
    typeset() {
      const display = lineToDisplay(input.value);
      if (display === null) math.replaceChildren();
      else renderLimitedMath(math, displayToLatex(display, { lang }), lang);
    },
    showReport(report) {
      current = report;
      const shown = report?.verdict ?? 'empty';
      if (report && report.verdict !== 'empty') element.dataset.verdict = report.verdict;
      else delete element.dataset.verdict;
      icon.textContent = ICON[shown];
      word.textContent = report ? verdictWord(shown, lang) : '';
      message.replaceChildren(...messageParts(report, input.value, lang));
    },
    setPending(pending) {
      element.classList.toggle('pending', pending);
      if (pending) element.setAttribute('aria-busy', 'true');
      else element.removeAttribute('aria-busy');
      if (!pending && current === null) word.textContent = '';
    },
  };
  removeButton.addEventListener('click', () => remove(row));
  return row;
}

function messageParts(report: LineReport | null, text: string, lang: Lang): HTMLElement[] {
  if (!report?.message || report.verdict === 'right' || report.verdict === 'empty') return [];
  const parts: HTMLElement[] = [h('p', {}, report.message[lang])];
  if (report.error) {
    const { start, end } = report.error;
    parts.push(
      h(
        'p',
        { class: 'check-error-place' },
        `${check.atPosition[lang]} ${start + 1}: `,
        markedText(text, start, end),
      ),
    );
  }
  if (report.differenceLatex !== null) {
    const math = h('span', { class: 'check-difference-math' });
    renderLimitedMath(math, report.differenceLatex, lang);
    parts.push(h('p', { class: 'check-difference' }, `${check.difference[lang]}: `, math));
  }
  return parts;
}
