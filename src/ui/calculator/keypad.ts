// Buttons for the characters a keyboard lacks. Each inserts its text at the caret of the input and
// keeps the focus there, so typing goes on where it was.
import type { Lang } from '../../i18n/lang';
import { calc } from '../../i18n/calc-strings';
import { h } from '../dom';

const KEYS: readonly { readonly insert: string; readonly label: string; readonly caretBack?: number }[] = [
  { insert: 'i', label: 'i' },
  { insert: 'j', label: 'j' },
  { insert: 'k', label: 'k' },
  { insert: '°', label: '°' },
  { insert: '√', label: '√' },
  { insert: 'π', label: 'π' },
  { insert: '·', label: '·' },
  { insert: '*', label: 'q*' },
  { insert: 'conj()', label: 'conj( )', caretBack: 1 },
  { insert: '^-1', label: 'q⁻¹' },
  { insert: 'θ', label: 'θ' },
  { insert: '; ', label: ';' },
];

export function insertAtCaret(input: HTMLTextAreaElement, text: string, caretBack = 0): void {
  const { selectionStart: start, selectionEnd: end, value } = input;
  input.value = value.slice(0, start) + text + value.slice(end);
  const caret = start + text.length - caretBack;
  input.setSelectionRange(caret, caret);
  input.focus();
  input.dispatchEvent(new Event('input', { bubbles: true }));
}

export function renderKeypad(input: HTMLTextAreaElement, lang: Lang): HTMLElement {
  const buttons = KEYS.map((key) => {
    const button = h('button', { type: 'button', class: 'key', title: key.insert.trim() }, key.label);
    // mousedown would move the focus away from the input before click: keep the caret where it is.
    button.addEventListener('mousedown', (event) => event.preventDefault());
    button.addEventListener('click', () => insertAtCaret(input, key.insert, key.caretBack));
    return button;
  });
  return h('div', { class: 'keypad', role: 'group', 'aria-label': calc.keypad[lang] }, ...buttons);
}
