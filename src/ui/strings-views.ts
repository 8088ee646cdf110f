// Messages of the scene views that have not yet moved to src/i18n's tables.
import type { Bilingual } from '../i18n/lang';

export const viewMessages = {
  badKeys: {
    de: 'Bitte 2 bis 8 Tripel „α,β,γ“ mit ; getrennt.',
    en: 'Please give 2 to 8 triples “α,β,γ” separated by ;.',
  },
} satisfies Record<string, Bilingual>;
