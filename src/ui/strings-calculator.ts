// Calculator strings that have not yet moved to src/i18n's tables.
import type { Bilingual } from '../i18n/lang';

export const answerStrings = {
  /** The toggle that shows the result before the last step. */
  showEarly: { de: 'Ergebnis vorab zeigen', en: 'Show the result early' },
  /** Where the result would be, while it is held back. */
  heldBack: {
    de: 'Das Ergebnis erscheint beim letzten Schritt.',
    en: 'The result appears at the last step.',
  },
} satisfies Record<string, Bilingual>;
