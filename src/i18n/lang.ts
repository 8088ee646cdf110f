/** The two languages of Quaternion Lab. German first: the course paper is German. */
export type Lang = 'de' | 'en';
export const LANGS: readonly Lang[] = ['de', 'en'];

/** A text in both languages; every string a person reads is one of these. */
export interface Bilingual {
  readonly de: string;
  readonly en: string;
}

export function isLang(value: unknown): value is Lang {
  return value === 'de' || value === 'en';
}

/** German when the browser prefers German, English otherwise. */
export function langFromNavigator(languages: readonly string[]): Lang {
  for (const tag of languages) {
    const primary = tag.toLowerCase().split('-')[0];
    if (primary === 'de') return 'de';
    if (primary === 'en') return 'en';
  }
  return 'en';
}
