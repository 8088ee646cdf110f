import type { Bilingual } from './lang';

/** Strings of the calculator view. */
export const calc = {
  inputLabel: { de: 'Ausdruck', en: 'Expression' },
  inputHint: {
    de: 'z. B. (1 + j + k)(1 + i) · mehrere Anweisungen mit „;“ trennen: q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
    en: 'e.g. (1 + j + k)(1 + i) · separate statements with “;”: q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
  },
  keypad: { de: 'Sonderzeichen einfügen', en: 'Insert special characters' },
  examples: { de: 'Beispiele aus der Ausarbeitung', en: 'Examples from the paper' },
  examplesPick: { de: 'Beispiel wählen …', en: 'Choose an example …' },
  notation: { de: 'Schreibweise', en: 'Notation' },
  notationSum: { de: 's + ix + jy + kz', en: 's + ix + jy + kz' },
  notationBracket: { de: '[s, (x, y, z)]', en: '[s, (x, y, z)]' },
  numbers: { de: 'Zahlen', en: 'Numbers' },
  exact: { de: 'exakt', en: 'exact' },
  decimal: { de: 'dezimal', en: 'decimal' },
  reading: { de: 'Lesen', en: 'Reading' },
  allSteps: { de: 'alle Schritte', en: 'all steps' },
  oneStep: { de: 'Schritt für Schritt', en: 'step by step' },
  result: { de: 'Ergebnis', en: 'Result' },
  derivation: { de: 'Rechenweg', en: 'Working' },
  copyLatex: { de: 'LaTeX kopieren', en: 'Copy LaTeX' },
  exportSvg: { de: 'Rechenweg als SVG-Bild speichern', en: 'Save the working as an SVG image' },
  exportPng: { de: 'Rechenweg als PNG-Bild speichern', en: 'Save the working as a PNG image' },
  exportFailed: { de: 'Das Bild konnte nicht erzeugt werden.', en: 'Could not make the image.' },
  copied: { de: 'LaTeX kopiert.', en: 'LaTeX copied.' },
  copyFailed: {
    de: 'Kopieren nicht möglich – der Browser erlaubt keinen Zugriff auf die Zwischenablage.',
    en: 'Could not copy – the browser does not allow clipboard access.',
  },
  first: { de: 'Erster Schritt', en: 'First step' },
  previous: { de: 'Zurück', en: 'Back' },
  next: { de: 'Weiter', en: 'Next' },
  last: { de: 'Letzter Schritt', en: 'Last step' },
  stepOf: { de: 'Schritt {n} von {total}', en: 'Step {n} of {total}' },
  stepKeys: {
    de: 'Tasten: → oder Leertaste weiter, ← zurück, Pos1/Ende',
    en: 'Keys: → or Space next, ← back, Home/End',
  },
  errorAt: { de: 'Fehler bei Zeichen {from}–{to}', en: 'Error at characters {from}–{to}' },
  staleNote: {
    de: 'Unten steht noch das letzte gültige Ergebnis.',
    en: 'The last valid result is still shown below.',
  },
  wideLine: {
    de: 'Breite Zeile der Rechnung – mit den Pfeiltasten seitlich verschieben',
    en: 'Wide line of working – scroll sideways with the arrow keys',
  },
  asRotation: { de: 'Als Drehung gelesen (q/‖q‖):', en: 'Read as a rotation (q/‖q‖):' },
  asRotationLabel: {
    de: 'Flugzeug, gedreht um das Ergebnis als Einheitsquaternion',
    en: 'An aeroplane turned by the result as a unit quaternion',
  },
  webglLost: {
    de: 'Die 3D-Ansicht ist kurz nicht verfügbar (WebGL-Kontext verloren) …',
    en: '3D view briefly unavailable (WebGL context lost) …',
  },
  showInScene: { de: 'Als Drehung in 3D ansehen', en: 'See this rotation in 3D' },
  openInCalculator: { de: 'Im Rechner öffnen', en: 'Open in the calculator' },
  /** The link that opens "Check my working" (src/ui/check/) with the expression in the input. */
  checkWorking: { de: 'Rechnung prüfen', en: 'Check my working' },
} satisfies Record<string, Bilingual>;

/** Fills `{name}` placeholders. */
export function fill(template: string, values: Record<string, string | number>): string {
  return template.replace(/\{(\w+)\}/g, (whole, name: string) =>
    name in values ? String(values[name]) : whole,
  );
}

export const answerStrings = {
  /** The toggle that shows the result before the last step. */
  showEarly: { de: 'Ergebnis vorab zeigen', en: 'Show the result early' },
  /** Where the result would be, while it is held back. */
  heldBack: {
    de: 'Das Ergebnis erscheint beim letzten Schritt.',
    en: 'The result appears at the last step.',
  },
} satisfies Record<string, Bilingual>;
