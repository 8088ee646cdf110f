// The rows of the statements before the last: an assignment q = … is its given expression, then its
// value on a line of its own ("Compute q", with q = … beside it), so that a composition such as
// q = rot(z, 50°); q·rot(z, 40°) shows what q is before the working uses it. Every row has its
// formula: none is a heading without one (the calculator typesets these lines, derivationStepLines).
import { describe, expect, it } from 'vitest';
import { derivationStepLines } from '../../src/render/latex';
import { derivationToText } from '../../src/render/text';
import { calculate } from '../../src/symbolic/engine';

function derivationOf(input: string) {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c.derivation;
}

describe('statement rows', () => {
  const compose = 'q = rot((0,0,1), 50°); q*rot((0,0,1),40°)';

  it('q = rot(z, 50°) is given, then computed: q = cos 25° + sin 25° k (half of 50° about z)', () => {
    const [given, computed] = derivationOf(compose).steps;
    expect(given?.rule).toBe('given');
    expect(computed?.rule).toBe('evaluate');
    expect(computed?.explanation).toEqual({ de: 'q ausrechnen', en: 'Compute q' });
    const text = derivationToText({ title: { de: '', en: '' }, steps: [given!, computed!] }, { lang: 'en' });
    expect(text).toContain('q = cos(25°) + sin(25°)k');
  });

  it.each([
    compose,
    'q = rot((0,0,1), 50°); p = rot((1,0,0), 90°); q*p',
    'a = 2; q = a + i; q*q',
    'q = i; q',
  ])('%s: every row has its formula', (input) => {
    const lines = derivationStepLines(derivationOf(input), { lang: 'de' });
    for (const [n, line] of lines.entries()) expect(line.trim(), `row ${n + 1}`).not.toBe('');
  });
});
