import type { Bilingual } from './lang';

/** Strings of "Check my working" (src/ui/check/) and of the chapters' exercises. */
export const check = {
  title: { de: 'Rechnung prüfen', en: 'Check my working' },
  intro: {
    de: 'Schreibe deine Rechnung Zeile für Zeile. Jede Zeile wird mit der Aufgabe verglichen: stimmt sie, ist sie falsch (mit dem wahrscheinlichen Fehler) oder lässt sie sich nicht lesen?',
    en: 'Write your working line by line. Each line is compared with the task: is it right, wrong (with the likely slip), or can it not be read?',
  },
  task: { de: 'Aufgabe', en: 'Task' },
  working: { de: 'Deine Rechnung', en: 'Your working' },
  line: { de: 'Zeile', en: 'Line' },
  right: { de: 'Richtig', en: 'Right' },
  wrong: { de: 'Falsch', en: 'Wrong' },
  error: { de: 'Nicht lesbar', en: 'Cannot be read' },
  empty: { de: 'Noch leer', en: 'Empty so far' },
  checking: { de: 'Wird geprüft …', en: 'Checking …' },
  difference: { de: 'Unterschied Aufgabe − Zeile', en: 'Difference task − line' },
  addLine: { de: 'Zeile hinzufügen', en: 'Add a line' },
  removeLine: { de: 'Zeile entfernen', en: 'Remove the line' },
  keys: {
    de: 'Enter: neue Zeile darunter. Rücktaste in einer leeren Zeile: Zeile entfernen.',
    en: 'Enter: new line below. Backspace in an empty line: remove the line.',
  },
  nextStep: { de: 'Nächsten Schritt zeigen', en: 'Show the next step' },
  hintTitle: { de: 'Nächster Schritt des Rechners', en: "The calculator's next step" },
  hintDone: {
    de: 'Deine letzte richtige Zeile ist schon das Ergebnis des Rechners: es gibt keinen weiteren Schritt.',
    en: "Your last right line is already the calculator's result: there is no further step.",
  },
  hintTaskError: {
    de: 'Erst die Aufgabe korrigieren: zu einer fehlerhaften Aufgabe gibt es keinen Schritt.',
    en: 'Correct the task first: a task with an error has no next step.',
  },
  hintTooLong: {
    de: 'Der Rechner braucht für diese Aufgabe zu lange; einen Schritt gibt es nur für eine kleinere.',
    en: 'The calculator takes too long for this task; a step is shown for a smaller one only.',
  },
  allRight: { de: 'Alle Zeilen stimmen.', en: 'Every line is right.' },
  solved: {
    de: 'Gelöst: Alle Zeilen stimmen, und die letzte ist das Ergebnis in einfachster Form.',
    en: 'Solved: every line is right, and the last one is the result in its simplest form.',
  },
  notFinished: {
    de: 'Alle Zeilen stimmen. Fertig ist die Rechnung, wenn die letzte Zeile das Ergebnis in einfachster Form ist.',
    en: 'Every line is right. The working is finished when the last line is the result in its simplest form.',
  },
  openCalculator: { de: 'Aufgabe im Rechner öffnen', en: 'Open the task in the calculator' },
  atPosition: { de: 'an Stelle', en: 'at position' },
  // The chapters' exercises
  exercise: { de: 'Übung', en: 'Exercise' },
  exerciseOpen: { de: 'Selbst rechnen und prüfen', en: 'Work it out and check it' },
  exerciseSolved: { de: 'Gelöst', en: 'Solved' },
  exerciseOpenStatus: { de: 'Noch nicht gelöst', en: 'Not solved yet' },
  showSolution: { de: 'Lösung zeigen', en: 'Show the solution' },
  backToChapter: { de: 'Zurück zum Kapitel', en: 'Back to the chapter' },
  levels: {
    de: ['leicht', 'mittel', 'schwer'],
    en: ['easy', 'medium', 'hard'],
  },
} as const;

/** "Line 3" / "Zeile 3": the accessible name of a line's input (the task is line 1, as in the CLI). */
export function lineLabel(line: number): Bilingual {
  return { de: `${check.line.de} ${line}`, en: `${check.line.en} ${line}` };
}

/** "The first wrong line is line 3." (as the CLI says it) */
export function firstWrongLine(line: number): Bilingual {
  return {
    de: `Die erste falsche Zeile ist Zeile ${line}.`,
    en: `The first wrong line is line ${line}.`,
  };
}
