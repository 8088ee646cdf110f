// `calc --check`: a student's working read from standard input (the task on the first line, one
// line of working per further non-empty line), each line checked against the task.
import { formatError } from '../i18n/errors';
import type { Lang } from '../i18n/lang';
import { check } from '../i18n/check-strings';
import { valueToJson } from '../render/json';
import { displayToText } from '../render/text';
import { valueToDisplay } from '../symbolic';
import { checkWorking, type CheckedLine } from '../symbolic/checker';

const MARK: Record<CheckedLine['verdict'], string> = { right: '✓', wrong: '✗', error: '!' };

function lineJson(l: CheckedLine, lang: Lang): unknown {
  return {
    line: l.line,
    text: l.text,
    verdict: l.verdict,
    difference: l.difference === null ? null : valueToJson(l.difference, lang).components,
    message: l.message,
    ...(l.error && {
      error: { message: formatError(l.error, lang), start: l.error.start, end: l.error.end },
    }),
  };
}

function lineText(l: CheckedLine, lang: Lang): string {
  const head = `${String(l.line).padStart(3)} ${MARK[l.verdict]} ${l.text}`;
  const pointer = l.error
    ? `\n      ${' '.repeat(l.error.start)}${'^'.repeat(Math.max(1, l.error.end - l.error.start))}`
    : '';
  // the page typesets the difference under the message; a terminal has only this line for it
  const difference =
    l.difference === null
      ? ''
      : `\n      ${check.difference[lang]}: ${displayToText(valueToDisplay(l.difference), { lang })}`;
  return `${head}${pointer}\n      ${l.message[lang]}${difference}`;
}

/** Prints the check of `input` and returns the exit status: 0 when every line is right, else 1. */
export function runCheck(
  input: string,
  out: { write(text: string): unknown },
  json: boolean,
  lang: Lang,
): number {
  const [task = '', ...steps] = input.split(/\r\n|\r|\n/).filter((line) => line.trim() !== '');
  const checked = checkWorking(task, steps);
  if (json) {
    const lines = checked.lines.map((l) => lineJson(l, lang));
    out.write(`${JSON.stringify({ input: task, lines, firstWrong: checked.firstWrong })}\n`);
  } else {
    const title = lang === 'de' ? 'Aufgabe' : 'Task';
    out.write(`${title}: ${task}\n${checked.lines.map((l) => lineText(l, lang)).join('\n')}\n`);
    const summary =
      checked.firstWrong === null
        ? { de: 'Alle Zeilen stimmen.', en: 'Every line is right.' }
        : {
            de: `Die erste falsche Zeile ist Zeile ${checked.firstWrong}.`,
            en: `The first wrong line is line ${checked.firstWrong}.`,
          };
    out.write(`${summary[lang]}\n`);
  }
  return checked.firstWrong === null ? 0 : 1;
}
