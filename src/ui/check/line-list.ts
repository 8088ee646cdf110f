// The student's lines as an editor: Enter in a line splits it at the caret and moves to the new
// line below, Backspace in an empty line removes it (and returns to the line above), every input
// and remove button is in the Tab order. The caller hears of every change and checks the lines.
import { check } from '../../i18n/check-strings';
import type { Lang } from '../../i18n/lang';
import { h } from '../dom';
import { createLineRow, type LineRow } from './check-line';

export interface LineList {
  readonly element: HTMLOListElement;
  readonly rows: readonly LineRow[];
  /** The lines' texts, in order. */
  lines(): string[];
  /** Adds an empty line at the end and focuses it. */
  append(): void;
}

export function createLineList(initial: readonly string[], lang: Lang, changed: () => void): LineList {
  const element = h('ol', { class: 'check-lines', 'aria-label': check.working[lang] });
  const rows: LineRow[] = [];

  const renumber = () => rows.forEach((row, n) => row.setNumber(n + 2));
  const focusEnd = (row: LineRow) => {
    row.input.focus();
    row.input.setSelectionRange(row.input.value.length, row.input.value.length);
  };

  function addRow(text: string, at: number): LineRow {
    const row = createLineRow(text, lang, removeRow);
    rows.splice(at, 0, row);
    element.insertBefore(row.element, element.children[at] ?? null);
    row.input.addEventListener('input', () => {
      row.typeset();
      changed();
    });
    row.input.addEventListener('keydown', (event) => onKey(row, event));
    row.typeset();
    renumber();
    return row;
  }

  function removeRow(row: LineRow): void {
    const at = rows.indexOf(row);
    if (at < 0) return;
    if (rows.length === 1) {
      // the last line stays (there is always one to type into), emptied
      row.input.value = '';
      row.typeset();
    } else {
      rows.splice(at, 1);
      row.element.remove();
      renumber();
    }
    focusEnd(rows[Math.max(0, at - 1)]!);
    changed();
  }

  function onKey(row: LineRow, event: KeyboardEvent): void {
    if (event.isComposing) return;
    const { input } = row;
    const plain = !event.shiftKey && !event.ctrlKey && !event.altKey && !event.metaKey;
    if (event.key === 'Enter' && plain) {
      // the text after the caret moves down with the new line, as in a text editor: nothing is lost
      event.preventDefault();
      const caret = input.selectionStart ?? input.value.length;
      const rest = input.value.slice(input.selectionEnd ?? caret);
      input.value = input.value.slice(0, caret);
      row.typeset();
      const next = addRow(rest, rows.indexOf(row) + 1);
      next.input.focus();
      next.input.setSelectionRange(0, 0);
      changed();
    } else if (event.key === 'Backspace' && plain && input.value === '' && rows.length > 1) {
      event.preventDefault();
      removeRow(row);
    }
  }

  for (const text of initial.length > 0 ? initial : ['']) addRow(text, rows.length);
  return {
    element,
    rows,
    lines: () => rows.map((r) => r.input.value),
    append() {
      focusEnd(addRow('', rows.length));
      changed();
    },
  };
}
