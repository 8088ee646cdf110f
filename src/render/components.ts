// A value's components as exact infix strings, apart from json.ts: the calculator writes them into
// its result's `data-components` on every answer, without rendering the value's text and LaTeX.
import { toInfix } from '../algebra';
import type { Value } from '../symbolic';
import { valueComponents } from '../symbolic';

/** @example componentTexts(calculate('2i · 3j').value) // ['0', '0', '0', '6'] */
export function componentTexts(value: Value): string[] {
  return valueComponents(value).map(toInfix);
}
