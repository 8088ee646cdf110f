// Step by step the answer waits for the last step; this toggle lets the reader see it earlier.
import type { Lang } from '../../i18n/lang';
import { h } from '../dom';
import { answerStrings } from '../../i18n/calc-strings';

export interface AnswerToggle {
  readonly element: HTMLElement;
  /** `heldBack`: the answer waits for a later step (else the toggle is hidden); `revealed`: pressed. */
  show(heldBack: boolean, revealed: boolean): void;
}

export function createAnswerToggle(lang: Lang, toggled: (revealed: boolean) => void): AnswerToggle {
  const button = h(
    'button',
    { type: 'button', class: 'copy answer-toggle', 'data-testid': 'show-result', 'aria-pressed': 'false' },
    answerStrings.showEarly[lang],
  );
  button.addEventListener('click', () => toggled(button.getAttribute('aria-pressed') !== 'true'));
  const note = h('span', { class: 'hint answer-note' }, answerStrings.heldBack[lang]);
  const element = h('p', { class: 'answer-held', hidden: true }, note, ' ', button);
  return {
    element,
    show(heldBack, revealed) {
      element.hidden = !heldBack;
      button.setAttribute('aria-pressed', String(revealed));
      note.hidden = revealed;
    },
  };
}
