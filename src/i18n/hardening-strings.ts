import type { Bilingual, Lang } from './lang';

/** What the views say about values they could not use, failing storage and failed scenes. */
export const hardening = {
  tooLarge: {
    de: 'Bitte Zahlen zwischen −1 000 000 und 1 000 000 eingeben; gezeigt wird der letzte gültige Wert.',
    en: 'Please enter numbers between −1,000,000 and 1,000,000; the last valid value is shown.',
  },
  badKeys: {
    de: 'Bitte 2 bis 8 Tripel „α,β,γ“ mit ; getrennt, Winkel zwischen −720° und 720°; gezeigt werden die letzten gültigen.',
    en: 'Please give 2 to 8 triples “α,β,γ” separated by ;, angles between −720° and 720°; the last valid ones are shown.',
  },
  viewFailed: {
    de: 'Diese Ansicht konnte das Bild nicht zeichnen (ein Programmfehler, in der Konsole protokolliert). Die Werte daneben gelten trotzdem.',
    en: 'This view could not draw its picture (a bug in the program, logged to the console). The values beside it still hold.',
  },
  storageBlocked: {
    de: 'Dieser Browser lässt die Seite nichts speichern: Ihre Eingaben bleiben in dieser Sitzung und in der Adresse erhalten, aber nicht nach dem Schließen.',
    en: 'This browser does not let the page store anything: what you type is kept for this session and in the address, but not after closing it.',
  },
  dismiss: { de: 'Schließen', en: 'Dismiss' },
} satisfies Record<string, Bilingual>;

/** The message for URL parameters a view could not use as given (replaced or clamped). */
export function rejectedParamsMessage(names: readonly string[], lang: Lang): string {
  const list = names.join(', ');
  return lang === 'de'
    ? `Ungültige oder zu große Werte in der Adresse ersetzt (${list}): gezeigt werden Voreinstellungen oder die nächsten erlaubten Werte.`
    : `Invalid or out-of-range values in the address were replaced (${list}): defaults or the nearest allowed values are shown.`;
}
