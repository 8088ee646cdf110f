// A fraction times a unit in plain text: `(b/(a² + b²))·i`, never `b/(a² + b²)i`, where a reader
// cannot tell whether i is in the denominator (issue 11). Checked on the engine's real results, in
// the result text, the JSON text and the CLI, and read back: the text means the value it prints.
import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { valueToDisplay } from '../../src/symbolic';
import { displayToText } from '../../src/render/text';
import { valueToJson } from '../../src/render/json';
import { exactlyEqual } from '../../src/symbolic/check/compare';
import { main } from '../../src/cli/main';

function resultText(input: string): string {
  const c = calculate(input);
  if (!c.ok) throw new Error(JSON.stringify(c.error));
  return displayToText(valueToDisplay(c.value));
}

/** A slash followed, without a bracket closing first, by a unit: `1/(a + b)i`, `2/5i`. */
const AMBIGUOUS = /\/(\([^()]*(\([^()]*\)[^()]*)*\)|[^\s()·]+)[ijk]\b/u;

describe('a fraction coefficient before a unit', () => {
  it.each([
    ['inv(a + bi + cj + dk)', '(b/(a² + b² + c² + d²))·i'],
    ['inv(1 + 2i)', '(2/5)·i'],
    ['i/a', '(1/a)·i'],
    ['-i/(a + b)', '−(1/(a + b))·i'],
    ['(a/b)j', '(a/b)·j'],
    ['rot((0, 0, 1), 30°)', '((√6 − √2)/4)·k'],
  ])('%s prints %s and reads back to the same value', (input, expected) => {
    const text = resultText(input);
    expect(text).toContain(expected);
    expect(text).not.toMatch(AMBIGUOUS);
    const original = calculate(input);
    const reread = calculate(text);
    expect(reread.ok && original.ok && exactlyEqual(reread.value, original.value)).toBe(true);
  });

  it('whole coefficients keep the short form', () => {
    expect(resultText('1 + 2i - 3k')).toBe('1 + 2i − 3k');
    expect(resultText('(a + b)i')).toBe('(a + b)i');
  });

  it('the JSON text and the CLI use the same form', async () => {
    const c = calculate('inv(a + bi + cj + dk)');
    if (!c.ok) throw new Error('failed');
    expect(valueToJson(c.value).text).not.toMatch(AMBIGUOUS);
    let out = '';
    await main(['inv(a + bi + cj + dk)'], '', { write: (s: string) => (out += s) }, { write: () => 0 });
    const result = out.split('\n').find((l) => l.startsWith('Result:'));
    expect(result).toContain('− (b/(a² + b² + c² + d²))·i');
    expect(out).not.toMatch(AMBIGUOUS);
  });
});
