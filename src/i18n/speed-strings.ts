import type { Bilingual } from './lang';

/** Strings of the calculator's guards against work too large for the page. */
export const speed = {
  calculating: { de: 'Rechnet …', en: 'Calculating …' },
  tooLong: {
    de: 'Die Rechnung dauert zu lange und wurde abgebrochen. Bitte einen kleineren Ausdruck eingeben (z. B. einen kleineren Exponenten).',
    en: 'The calculation takes too long and was stopped. Please enter a smaller expression (e.g. a smaller exponent).',
  },
  showLine: { de: 'Zeile als Text zeigen', en: 'Show the line as text' },
} satisfies Record<string, Bilingual>;

/** "… 256 Terme" / "… 256 terms": a line too long to typeset, shown collapsed. */
export function collapsedLine(terms: number, kilobytes: number): Bilingual {
  return {
    de: `… ${terms} Terme (${kilobytes} KB LaTeX) – zu lang zum Setzen`,
    en: `… ${terms} terms (${kilobytes} KB of LaTeX) – too long to typeset`,
  };
}
