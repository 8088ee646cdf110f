/** The command line's own texts in German and English: help and usage errors. */
import type { Bilingual, Lang } from '../i18n/lang';
import type { UsageError } from './args';

export const HELP: Bilingual = {
  de: `Quaternion Lab – Rechner für die Kommandozeile

Aufruf: npm run --silent calc -- [--json | --latex [--beamer] [--standalone] | --text] [--lang de|en] AUSDRUCK...

  AUSDRUCK           ein Ausdruck der Quaternionen-Sprache, z. B. "(1 + j + k)(1 + i)"
                     oder "q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)"
  -                  liest einen Ausdruck pro Zeile von der Standardeingabe
  --text             Rechenweg und Ergebnis lesbar (Voreinstellung)
  --latex            der Rechenweg als LaTeX (align*) zum Einfügen in eine Beamer-Folie
  --latex --beamer   ganze Beamer-Folien, eine pro Abschnitt: jede Zeile erscheint mit ihrer
                     Erklärung auf der nächsten Überblendung (\\onslide), lange Zeilen umbrochen
  --standalone       mit --latex: ein vollständiges Beamer-Dokument für pdflatex
  --aspect 169|43    Seitenverhältnis der Folien, 16:9 oder 4:3 (ohne: Zeilen passen auf beide;
                     --standalone nimmt 16:9)
  --json             ein JSON-Objekt pro Ausdruck und Zeile: {"input", "result", "steps"}
                     oder {"input", "error": {"message", "start", "end"}}
  --lang de|en       Sprache der Erklärungen und Meldungen (Voreinstellung: en)
  --notation sum|bracket   s + xi + yj + zk oder [s, (x, y, z)]
  --decimal          Zahlen im Text und LaTeX dezimal statt exakt
  --paper-check      prüft jedes Beispiel der Ausarbeitung (mit --json als JSON-Liste)
  --check            prüft einen Rechenweg von der Standardeingabe: erste Zeile die Aufgabe, jede
                     weitere eine Zeile „= …“; Exit-Status 0, wenn jede Zeile stimmt
  --                 alles danach sind Ausdrücke
  -h, --help         diese Hilfe

Ein Argument, das mit -- beginnt, ist eine Option; -i oder "-1 + i" sind Ausdrücke.
Exit-Status: 0 gut, 1 mindestens ein Ausdruck fehlerhaft (die anderen werden trotzdem berechnet),
2 falscher Aufruf.`,
  en: `Quaternion Lab – calculator for the command line

Usage: npm run --silent calc -- [--json | --latex [--beamer] [--standalone] | --text] [--lang de|en] EXPRESSION...

  EXPRESSION         an expression of the quaternion language, e.g. "(1 + j + k)(1 + i)"
                     or "q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)"
  -                  reads one expression per line from standard input
  --text             the working and the result, readably (default)
  --latex            the working as LaTeX (align*) to paste into a Beamer slide
  --latex --beamer   whole Beamer frames, one per stage: each row appears with its explanation
                     on the next overlay (\\onslide), long rows broken into lines
  --standalone       with --latex: a complete Beamer document for pdflatex
  --aspect 169|43    the slides' aspect ratio, 16:9 or 4:3 (without: lines fit both;
                     --standalone takes 16:9)
  --json             one JSON object per expression and line: {"input", "result", "steps"}
                     or {"input", "error": {"message", "start", "end"}}
  --lang de|en       language of explanations and messages (default: en)
  --notation sum|bracket   s + xi + yj + zk or [s, (x, y, z)]
  --decimal          numbers in text and LaTeX as decimals instead of exact
  --paper-check      checks every example of the paper (with --json as a JSON array)
  --check            checks a working from standard input: the task on the first line, each
                     further line one step "= …"; exit status 0 when every line is right
  --                 everything after it is an expression
  -h, --help         this help

An argument that starts with -- is an option; -i or "-1 + i" are expressions.
Exit status: 0 fine, 1 at least one expression had an error (the others are still evaluated),
2 wrong usage.`,
};

export function helpText(lang: Lang | null): string {
  return lang === null ? `${HELP.de}\n\n${HELP.en}` : HELP[lang];
}

export function usageMessage(error: UsageError, lang: Lang): string {
  const de = lang === 'de';
  const tail = de ? ' (Hilfe: --help)' : ' (help: --help)';
  switch (error.code) {
    case 'unknown-flag':
      return (de ? `unbekannte Option '${error.flag}'` : `unknown option '${error.flag}'`) + tail;
    case 'missing-value':
      return (de ? `'${error.flag}' braucht einen Wert` : `'${error.flag}' needs a value`) + tail;
    case 'bad-value':
      return (
        (de
          ? `'${error.value}' ist kein Wert für ${error.flag}; erlaubt: ${error.allowed}`
          : `'${error.value}' is not a value for ${error.flag}; allowed: ${error.allowed}`) + tail
      );
    case 'two-formats':
      return (
        (de
          ? `${error.first} und ${error.second} schließen einander aus`
          : `${error.first} and ${error.second} exclude each other`) + tail
      );
    case 'beamer-needs-latex': {
      const flag = error.flag ?? '--beamer';
      return (de ? `${flag} gibt es nur mit --latex` : `${flag} only works with --latex`) + tail;
    }
    case 'nothing-to-do':
      return (de ? 'kein Ausdruck angegeben' : 'no expression given') + tail;
  }
}
