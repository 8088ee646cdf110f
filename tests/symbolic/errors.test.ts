// Evaluation errors: the code and the exact source range of the node being evaluated, never an
// exception out of calculate(); the German and English messages; the limits.
import { describe, expect, it } from 'vitest';
import { toLatex, toText } from '../../src/algebra';
import { calculate, valueToText } from '../../src/symbolic';
import { formatError, describeError } from '../../src/i18n/errors';
import { MAX_POWER } from '../../src/symbolic/parse/limits';

function error(input: string) {
  const c = calculate(input);
  if (c.ok) throw new Error(`${input} should fail`);
  return c.error;
}

/** The marked text of an error. */
const marked = (input: string): string => {
  const e = error(input);
  return input.slice(e.start, e.end);
};

describe('evaluation errors point at their node', () => {
  it.each([
    ['(1 + i)/(1 + j)', 'divide-by-quaternion', '(1 + j)'],
    ['inv(0)', 'inverse-of-zero', 'inv(0)'],
    ['2 + (i - i)^-1', 'inverse-of-zero', '(i - i)^-1'],
    ['rot(1 + i, 30°)', 'type-mismatch', '1 + i'],
    ['matrix(1 + i) + (1 + i)', 'type-mismatch', 'matrix(1 + i) + (1 + i)'],
    ['(1 + i)^100', 'power-too-large', '100'],
    ['i^(1/2)', 'power-not-integer', '(1/2)'],
    ['1 + 1/0', 'division-by-zero', '0'],
    ['sqrt(-4)', 'sqrt-of-negative', 'sqrt(-4)'],
    ['2 tan(90°)', 'tan-undefined', 'tan(90°)'],
    ['rot((0, 0, 0), 30°)', 'zero-axis', '(0, 0, 0)'],
    ['normalize(0i)', 'zero-quaternion', 'normalize(0i)'],
    ['cos(i)', 'type-mismatch', 'i'],
    ['q = 1 + i; p = q/(2j); q', 'divide-by-quaternion', '(2j)'],
    ['log(0)', 'out-of-domain', 'log(0)'],
    ['log(0i)', 'log-undefined', 'log(0i)'],
    ['slerplong(1, -1, 1/2)', 'slerp-opposite', 'slerplong(1, -1, 1/2)'],
  ])('%s → %s at "%s"', (input, code, text) => {
    expect(error(input).code).toBe(code);
    expect(marked(input)).toBe(text);
  });

  it('an empty input and parse errors are errors too, with positions', () => {
    expect(error('  ').code).toBe('empty-input');
    const e = error('(1 + i');
    expect(e.code).toBe('unclosed-paren');
    expect(e.start).toBeGreaterThanOrEqual(0);
  });

  it('messages in both languages, with the hint about left and right division', () => {
    const e = error('(1 + i)/(1 + j)');
    expect(formatError(e, 'en')).toBe(
      'cannot divide by a quaternion; write inv(p)·q or q·inv(p): they differ, since quaternions do not commute',
    );
    expect(formatError(e, 'de')).toContain('inv(p)·q oder q·inv(p)');
    expect(describeError(error('rot(1 + i, 30°)'), 'en').message).toBe(
      'rot expects a vector here but got a quaternion',
    );
    expect(describeError(error('rot(1 + i, 30°)'), 'de').message).toBe(
      'rot erwartet hier einen Vektor, bekommt aber eine Quaternion',
    );
    // parse errors go through the parser's messages
    expect(formatError(error('(1 + i'), 'en')).toMatch(/\)/);
  });
});

describe('limits', () => {
  it(`powers above MAX_POWER = ${MAX_POWER} are refused before any work`, () => {
    expect(error(`i^${MAX_POWER + 1}`).code).toBe('power-too-large');
    expect(calculate(`i^${MAX_POWER}`).ok).toBe(true);
  });

  it('a product of many symbolic quaternions is refused as too large, quickly', () => {
    const letters = 'abcdefghlmnoprstuvwxyz'.split('');
    const factor = (n: number): string => {
      const [a, b, c, d] = [0, 1, 2, 3].map((k) => `${letters[(4 * n + k) % letters.length]}${n}`);
      return `(${a} + ${b} i + ${c} j + ${d} k)`;
    };
    const input = Array.from({ length: 8 }, (_, n) => factor(n)).join('');
    const t = performance.now();
    const e = error(input);
    // the sixth factor makes about 210 KB of text (before the value's size was checked, the
    // eighth reported too-many-terms once all the products were made)
    expect(e.code).toBe('value-too-large');
    expect(e.params).toMatchObject({ limit: 150 });
    expect(performance.now() - t).toBeLessThan(3000);
  });

  it('a symbolic power that grows too large is refused, not computed', () => {
    const t = performance.now();
    const c = calculate('(a + bi + cj + dk)^64 * (e + fi + gj + hk)^64');
    expect(c.ok).toBe(false);
    // refused by the estimate of its size, before any of the expansion is done
    if (!c.ok) expect(c.error.code).toBe('expansion-too-large');
    expect(performance.now() - t).toBeLessThan(5000);
  });
});

describe('formatError joins message and hint', () => {
  it('1e3: a capitalised hint after ". ", in both languages', () => {
    const c = calculate('1e3');
    if (c.ok) throw new Error('1e3 was accepted');
    expect(c.error.code).toBe('exponent-notation');
    expect(formatError(c.error, 'en')).toBe(
      "'1e3' looks like scientific notation, which is not supported. Write 1·10^3 or the number in full; for a multiple of the symbol e3 write 1·e3.",
    );
    expect(formatError(c.error, 'de')).toMatch(
      /^'1e3' sieht aus wie wissenschaftliche Schreibweise.*\. Schreibe 1·10\^3/,
    );
  });
});

describe('letters the renderers cannot typeset, and invisible characters', () => {
  it('final sigma ς is σ, which KaTeX typesets as \\sigma', () => {
    const c = calculate('ς + 1');
    if (!c.ok) throw new Error('ς was rejected');
    const sigma = calculate('σ + 1');
    if (!sigma.ok) throw new Error('σ was rejected');
    expect(valueToText(c.value, toText)).toBe(valueToText(sigma.value, toText));
    expect(valueToText(c.value, toText)).toContain('σ');
    expect(valueToText(c.value, toLatex)).toContain('\\sigma');
  });

  it('omicron ο is not a letter of the language: the message says to type o, at its position', () => {
    const c = calculate('2 + ο');
    expect(c.ok).toBe(false);
    if (c.ok) return;
    expect(c.error).toMatchObject({ code: 'unexpected-char', start: 4, end: 5 });
    expect(formatError(c.error, 'en')).toContain('type o');
    expect(formatError(c.error, 'de')).toContain('schreibe o');
  });

  it('a bidi override is named by its code point, never echoed into the message', () => {
    const c = calculate('1 + \u202Ei');
    expect(c.ok).toBe(false);
    if (c.ok) return;
    expect(c.error).toMatchObject({ code: 'unexpected-char', start: 4, end: 5 });
    for (const lang of ['de', 'en'] as const) {
      const text = formatError(c.error, lang);
      expect(text).not.toContain('\u202E');
      expect(text).toContain('U+202E');
    }
  });
});
