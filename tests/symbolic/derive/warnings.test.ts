// Undefined letters used where a quaternion is meant are warned about; letters used as
// coefficients are not.
import { describe, expect, it } from 'vitest';
import { calculate } from '../../../src/symbolic';

const warned = (input: string): string[] => {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c.warnings.map((w) => w.name);
};

describe('warnings about undefined letters', () => {
  it.each([
    ['q·p', ['q', 'p']],
    ['q·p·q*', ['q', 'p']],
    ['conj(q)', ['q']],
    ['q*', ['q']],
    ['|q|', ['q']],
    ['inv(q)', ['q']],
    ['matrix(q)', ['q']],
    ['q = 1 + i; q·p', ['p']],
    ['r = q·p; r', ['q', 'p']],
  ])('%s warns about %j', (input, names) => {
    expect(warned(input)).toEqual(names);
  });

  it.each([
    '(a + bi + cj + dk)(e + fi + gj + hk)',
    '2a + 3',
    'ac - bd + (ad + bc)i',
    'q = 1 + i; p = 2j; q·p',
    'rot((0,0,1), θ)',
    'q = cos(θ) + sin(θ)k; conj(q)',
  ])('%s: letters as coefficients, no warning', (input) => {
    expect(warned(input)).toEqual([]);
  });

  it('says why, in both languages, with a way out', () => {
    const c = calculate('q·p');
    if (!c.ok) throw new Error('rejected');
    expect(c.warnings[0]).toMatchObject({ code: 'undefined-symbol', name: 'q' });
    expect(c.warnings[0]!.en).toContain('read as a real number (and real numbers commute)');
    expect(c.warnings[0]!.en).toContain('q = a + bi + cj + dk');
    expect(c.warnings[0]!.de).toContain('reelle Zahl');
  });
});
