// The paper's worked examples, typed as a student would type them. `section` links an example to
// the paper-check claims of that section.
import type { Bilingual } from '../../i18n/lang';

export interface Example {
  readonly id: string;
  readonly section: string;
  readonly label: Bilingual;
  readonly expr: string;
}

export const PAPER_EXAMPLES: readonly Example[] = [
  {
    id: 'add',
    section: '2.2',
    label: { de: '2.2 Addition', en: '2.2 Addition' },
    expr: '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
  },
  {
    id: 'multiply',
    section: '2.3',
    label: { de: '2.3 Multiplikation', en: '2.3 Multiplication' },
    expr: '(1 + 0i + j + k) · (1 + i + 0j + 0k)',
  },
  {
    id: 'multiply-symbolic',
    section: '2.3',
    label: { de: '2.3 Produkt allgemein', en: '2.3 General product' },
    expr: "(s + ix + jy + kz)(s' + ix' + jy' + kz')",
  },
  {
    id: 'conjugate',
    section: '2.4',
    label: { de: '2.4 Konjugation', en: '2.4 Conjugate' },
    expr: '[1, (2, 3, 4)]*',
  },
  {
    id: 'norm',
    section: '2.5',
    label: { de: '2.5 Betrag', en: '2.5 Norm' },
    expr: '|[1, (2, 3, 4)]|',
  },
  {
    id: 'inverse',
    section: '2.6',
    label: { de: '2.6 Inverse', en: '2.6 Inverse' },
    expr: 'inv([1, (2, 3, 4)])',
  },
  {
    id: 'polar',
    section: '3.1',
    label: { de: '3.1 Polarform', en: '3.1 Polar form' },
    expr: 'polar(cos(30°) - 0,5k)',
  },
  {
    id: 'rotation',
    section: '3.3',
    label: { de: '3.3 Drehung von P(0, 2, 6)', en: '3.3 Rotating P(0, 2, 6)' },
    expr: 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*',
  },
  {
    id: 'matrix',
    section: '3.4',
    label: { de: '3.4 Rotationsmatrix', en: '3.4 Rotation matrix' },
    expr: 'matrix(s + ix + jy + kz)',
  },
  {
    id: 'euler',
    section: '3.4',
    label: { de: '3.4 Euler-Matrix', en: '3.4 Euler matrix' },
    expr: 'euler(α, β, γ)',
  },
];

/**
 * Puts an example into the input as one edit in the browser's own undo history, so that Ctrl+Z
 * brings back what was typed before, whole. True when the browser made the edit (and fired
 * `input`); false when it could not, and the text was replaced without an undo step.
 */
export function insertExample(textarea: HTMLTextAreaElement, expr: string): boolean {
  textarea.focus();
  textarea.select();
  // execCommand is deprecated, yet it is the only edit of a text field the undo history records.
  if (document.execCommand('insertText', false, expr)) return true;
  textarea.value = expr;
  return false;
}
