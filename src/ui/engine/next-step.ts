// Where a student's working stands in the calculator's own derivation, and so which of its steps
// comes next ("Show the next step"), and whether the working is finished. Lines and steps are
// compared as the calculator would print them (the same text printer on both sides), so spacing,
// `*` or `·` and a leading `=` do not matter; the order of terms does.
import { displayToText } from '../../render';
import { lineToDisplay, type Derivation } from '../../symbolic';

/** A line or a step as printed text, without spaces and product dots. */
function printed(text: string): string {
  return text.replace(/[\s·*]/g, '');
}

/** The printed form of a line as the student typed it, or null when it does not parse. */
export function printedLine(line: string): string | null {
  const display = lineToDisplay(line);
  return display === null ? null : printed(displayToText(display));
}

/** The index of the step that follows the student's last right line, or null when none is left. */
export function nextStepIndex(derivation: Derivation, rightLines: readonly string[]): number | null {
  const steps = derivation.steps.map((s) => printed(displayToText(s.expr)));
  // the task's given steps (q = …, p = …, the expression itself) are where everyone starts
  let start = -1;
  while (derivation.steps[start + 1]?.rule === 'given') start++;
  const lastIndexOf = (line: string | undefined): number => {
    const text = line === undefined ? null : printedLine(line);
    return text === null ? -1 : steps.lastIndexOf(text);
  };
  let reached = lastIndexOf(rightLines.at(-1));
  // the last right line is not one of the calculator's: the furthest earlier one that is, else one
  // step further for every right line written
  if (reached < 0) reached = Math.max(-1, ...rightLines.map(lastIndexOf));
  if (reached < 0) reached = Math.min(start + rightLines.length, steps.length - 1);
  reached = Math.max(reached, start);
  // steps that print the same as the one reached (a check that changes nothing) are no news
  let next = reached + 1;
  while (next < steps.length && steps[next] === steps[reached]) next++;
  return next < steps.length ? next : null;
}

/**
 * Finished: at least one line, every line right, and the last one printed as the calculator prints
 * the result, or as `finalLine` (an exercise's own last line, for a value the language cannot write
 * out, such as a matrix).
 */
export function isFinished(
  lines: readonly string[],
  allRight: boolean,
  result: string,
  finalLine: string | null,
): boolean {
  const last = lines.at(-1);
  if (!allRight || last === undefined) return false;
  const text = printedLine(last);
  if (text === null) return false;
  return text === printed(result) || (finalLine !== null && text === printedLine(finalLine));
}
