// The guided path through the paper, chapter by chapter, and the few words the chapter view needs.
import type { Bilingual } from '../lang';
import { chapter2 } from './chapter-2';
import { chapter3 } from './chapter-3';
import { chapter4 } from './chapter-4';
import { chapter5 } from './chapter-5';
import type { Chapter, ChapterNumber, ExerciseBlock } from './types';

export type { Block, Chapter, ChapterNumber, ExerciseBlock, Inline, Section, SceneViewName } from './types';

/** All chapters in reading order. */
export const CHAPTERS: readonly Chapter[] = [chapter2, chapter3, chapter4, chapter5];

/** The chapter of a `?view=chapter-N` value, or undefined. */
export function chapterOfView(view: string | null): Chapter | undefined {
  const match = /^chapter-([2-5])$/.exec(view ?? '');
  return match ? CHAPTERS.find((c) => c.number === (Number(match[1]) as ChapterNumber)) : undefined;
}

/** Every chapter's exercises, in reading order, each with its chapter. */
export function allExercises(): { readonly chapter: Chapter; readonly exercise: ExerciseBlock }[] {
  return CHAPTERS.flatMap((chapter) =>
    chapter.sections.flatMap((section) =>
      section.blocks.flatMap((block) => (block.type === 'exercise' ? [{ chapter, exercise: block }] : [])),
    ),
  );
}

/** The exercise with this id, or undefined. */
export function findExercise(id: string | null): ReturnType<typeof allExercises>[number] | undefined {
  return id === null ? undefined : allExercises().find((e) => e.exercise.id === id);
}

/** The `id` of a section's heading, used as its anchor (`#section-2-3`). */
export function sectionAnchor(number: string): string {
  return `section-${number.replace(/\./g, '-')}`;
}

export const chapterStrings = {
  chapter: { de: 'Kapitel', en: 'Chapter' },
  contents: { de: 'Inhalt dieses Kapitels', en: 'Contents of this chapter' },
  chapterNavigation: { de: 'Kapitel', en: 'Chapters' },
  previous: { de: 'Voriges Kapitel', en: 'Previous chapter' },
  next: { de: 'Nächstes Kapitel', en: 'Next chapter' },
  example: { de: 'Beispiel', en: 'Example' },
  wideFormula: { de: 'Breite Formel, seitlich scrollbar', en: 'Wide formula, scrolls sideways' },
  openView: { de: 'Ansicht öffnen', en: 'Open the view' },
  paperNote: { de: 'Hinweis zur Ausarbeitung', en: 'Note on the paper' },
  paperPrints: { de: 'Die Ausarbeitung schreibt', en: 'The paper prints' },
  correct: { de: 'Richtig ist', en: 'Correct' },
  paperChecked: {
    de: 'Nachgerechnet: Die Ausarbeitung stimmt hier.',
    en: 'Recomputed: the paper is right here.',
  },
  paperCheckedClaims: { de: 'Nachgerechnet und richtig:', en: 'Recomputed and right:' },
} satisfies Record<string, Bilingual>;
