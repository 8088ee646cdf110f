import { describe, expect, it } from 'vitest';
import { countTerms, exceedsTypesetLimit, MAX_TYPESET_LATEX } from '../../src/render/output-limits';

describe('output limits', () => {
  it('counts the terms of the longest top-level sum, unary signs and nested sums aside', () => {
    expect(countTerms('a + b - c')).toBe(3);
    expect(countTerms('-a + b')).toBe(2);
    expect(countTerms('x = 2a + \\frac{1}{2+b}')).toBe(2);
    expect(countTerms('(a + b)(c - d)')).toBe(1);
    expect(countTerms('q = a + b, p = c + d + e + f')).toBe(4);
    expect(countTerms('a = (-b) + c')).toBe(2);
  });

  it('counts the 861 terms of a trinomial to the 40th power', () => {
    // (a + b + c)^40 has C(42, 2) = 861 monomials.
    const monomials: string[] = [];
    for (let i = 0; i <= 40; i++)
      for (let j = 0; j <= 40 - i; j++) monomials.push(`a^{${i}}b^{${j}}c^{${40 - i - j}}`);
    expect(monomials).toHaveLength(861);
    expect(countTerms(monomials.join(' + '))).toBe(861);
  });

  it('typesets up to the limit and no further', () => {
    expect(exceedsTypesetLimit('x'.repeat(MAX_TYPESET_LATEX))).toBe(false);
    expect(exceedsTypesetLimit('x'.repeat(MAX_TYPESET_LATEX + 1))).toBe(true);
  });
});
