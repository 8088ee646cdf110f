// The calculator's label for the engine's warnings (Calculation.warnings, e.g. undefined-symbol);
// the warnings bring their own German and English texts.
import type { Bilingual } from './lang';

export const warningStrings = {
  label: { de: 'Hinweis', en: 'Note' },
} as const satisfies Record<string, Bilingual>;
