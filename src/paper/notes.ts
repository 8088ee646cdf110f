// The note of a claim, chosen by its computed verdict: a claim gives a text for "right" and one for
// "wrong" (each may name the computed values), and "undecided" always gets the general note. So a
// note can never contradict the verdict: the explanation of a slip is shown only when the comparison
// finds the slip, and a value it names is the computed one.
import type { Bilingual } from '../i18n/lang';
import type { Verdict } from './compare';

/** The values a note may name: the engine's result and the printed value as evaluated (plain text). */
export interface NoteValues {
  readonly engine: string;
  readonly printed: string;
}

export type NoteText = Bilingual | ((values: NoteValues) => Bilingual);

/** The notes of a claim for the two decided verdicts (absent: the general note). */
export interface ClaimNotes {
  readonly right?: NoteText | undefined;
  readonly wrong?: NoteText | undefined;
}

export const RIGHT: Bilingual = { de: 'Nachgerechnet: stimmt.', en: 'Recomputed: right.' };

/** The general note for "wrong": both values, computed. */
export function differs(values: NoteValues): Bilingual {
  return {
    de: `Nachgerechnet: weicht ab. Gedruckt (ausgewertet): ${values.printed}; richtig: ${values.engine}.`,
    en: `Recomputed: differs. Printed (evaluated): ${values.printed}; right: ${values.engine}.`,
  };
}

/** The note for "undecided": not proved exactly, numerically equal at `points` random points. */
export function undecided(points: number, values: NoteValues): Bilingual {
  return {
    de: `Unentschieden: exakt nicht bewiesen, numerisch gleich an ${points} zufälligen Stellen (gedruckt ${values.printed}, berechnet ${values.engine}).`,
    en: `Undecided: not proved exactly, numerically equal at ${points} random points (printed ${values.printed}, computed ${values.engine}).`,
  };
}

function resolve(textOrFn: NoteText, values: NoteValues): Bilingual {
  return typeof textOrFn === 'function' ? textOrFn(values) : textOrFn;
}

/** The note for a computed verdict. */
export function noteFor(
  judged: { readonly verdict: Verdict; readonly numericPoints?: number },
  values: NoteValues,
  notes: ClaimNotes = {},
): Bilingual {
  switch (judged.verdict) {
    case 'right':
      return resolve(notes.right ?? RIGHT, values);
    case 'wrong':
      return resolve(notes.wrong ?? differs, values);
    case 'undecided':
      return undecided(judged.numericPoints ?? 0, values);
  }
}

/** Notes of a claim that the paper gets right: `text` if the check agrees, else the general note. */
export function onRight(text: NoteText): ClaimNotes {
  return { right: text };
}

/** Notes of a claim with a slip: `text` explains it if the check finds it, else the general note. */
export function onWrong(text: NoteText): ClaimNotes {
  return { wrong: text };
}
