import type { Bilingual } from './lang';

/** Titles of the views, keyed by the `?view=` names (the app shell checks that every view has one). */
export const viewTitles = {
  calc: { de: 'Rechner', en: 'Calculator' },
  rotation: { de: 'Drehung', en: 'Rotation' },
  gimbal: { de: 'Gimbal Lock', en: 'Gimbal lock' },
  interpolation: { de: 'Interpolation', en: 'Interpolation' },
  hamilton: { de: 'Hamilton-Dreieck', en: 'Hamilton triangle' },
  'chapter-2': { de: '2 Grundlagen', en: '2 Foundations' },
  'chapter-3': { de: '3 Rotation', en: '3 Rotation' },
  'chapter-4': { de: '4 Gimbal Lock', en: '4 Gimbal lock' },
  'chapter-5': { de: '5 Vor- und Nachteile', en: '5 Advantages and disadvantages' },
  check: { de: 'Rechnung prüfen', en: 'Check my working' },
  s3: { de: 'S³', en: 'S³' },
} satisfies Record<string, Bilingual>;

export const shell = {
  navigation: { de: 'Ansichten', en: 'Views' },
  language: { de: 'Sprache', en: 'Language' },
  chapters: { de: 'Kapitel', en: 'Chapters' },
  skipToContent: { de: 'Zum Inhalt springen', en: 'Skip to content' },
  loadFailed: {
    de: 'Diese Ansicht konnte nicht geladen werden. Bitte die Seite neu laden.',
    en: 'This view could not be loaded. Please reload the page.',
  },
} satisfies Record<string, Bilingual>;
