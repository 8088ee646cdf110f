// A line of working as the student typed it, as a Display (what the 'given' step of the calculator
// shows): the check view typesets each line with it while the student types. Only parsed, never
// evaluated, so it is cheap and cannot fail on values; a line that does not parse has no display.
import type { Display } from '../display/display';
import { astToDisplay } from '../display/display-ast';
import { Bindings } from '../evaluate/environment';
import { FUNCTION_TABLE, GRAMMAR } from '../functions';
import { parse } from '../parse/parser';

/**
 * The last statement of `text` (a leading `=` allowed, as in a line of working) as typed, or null
 * when it does not parse or is empty.
 * @example lineToDisplay('= 3 - j + 6i - 2ij') // the sum as written, not its value
 */
export function lineToDisplay(text: string): Display | null {
  const source = text.replace(/^\s*=/, '');
  const parsed = parse(source, GRAMMAR);
  if (!parsed.ok) return null;
  const last = parsed.program.statements.at(-1);
  if (last === undefined) return null;
  try {
    return astToDisplay(last.value, new Bindings(FUNCTION_TABLE));
  } catch {
    // a construct the display builder refuses: the line is then shown as text
    return null;
  }
}
