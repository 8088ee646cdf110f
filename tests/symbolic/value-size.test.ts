// The size of every value, measured as it is made (src/symbolic/evaluate/value-size.ts): nested
// functions and products of long atoms are refused where they grow too large, with the position
// of that part and a message in both languages; what the page and the CLI show well stays.
import { describe, expect, it } from 'vitest';
import { canonicalKey } from '../../src/algebra';
import { formatError } from '../../src/i18n/errors';
import { calculate } from '../../src/symbolic';
import { valueComponents } from '../../src/symbolic/evaluate/value';
import { valueChars } from '../../src/symbolic/evaluate/value-size';
import { MAX_VALUE_CHARS } from '../../src/symbolic/parse/limits';

const nested = (depth: number, fn: string, core: string) => `${fn}(`.repeat(depth) + core + ')'.repeat(depth);

function refusal(input: string) {
  const c = calculate(input);
  if (c.ok) throw new Error(`${input} was worked out`);
  return c.error;
}

describe('nested functions', () => {
  it('works out exp(exp(…exp(i)…)) ten deep', () => {
    expect(calculate(nested(10, 'exp', 'i')).ok).toBe(true);
  });

  it('refuses the eleventh exp, marking that call, in both languages', () => {
    // 32 deep ran out of memory; the eleventh level from the inside is the one too large
    const input = nested(32, 'exp', 'i');
    const e = refusal(input);
    expect(e.code).toBe('value-too-large');
    expect(input.slice(e.start, e.end)).toBe(nested(11, 'exp', 'i'));
    expect(formatError(e, 'en')).toMatch(/^this result would be about \d+ KB of text \(at most 150 KB/);
    expect(formatError(e, 'de')).toMatch(/^dieses Ergebnis wäre etwa \d+ KB Text lang \(höchstens 150 KB/);
  });

  it('refuses nested logarithms the same way', () => {
    expect(refusal(nested(32, 'log', '1+2i+3j+4k')).code).toBe('value-too-large');
  });
});

describe('long atoms', () => {
  const longCos = 'cos((a+b+c+d)^14)';
  it('keeps one cosine of a long sum', () => {
    expect(calculate(longCos).ok).toBe(true);
  });

  it('refuses a product of four, marking the product', () => {
    // three are kept (240 KB of JSON from the CLI); four are not
    const input = `${longCos}·sin((a+b+c+e)^14)·cos((a+b+c+f)^14)·sin((a+b+c+g)^14)`;
    const e = refusal(input);
    expect(e.code).toBe('value-too-large');
    expect([e.start, e.end]).toEqual([0, input.length]);
  });

  it('counts their length in the estimate of a power, before it is expanded', () => {
    // 66 terms of five-digit coefficients were 0.3 KB by the old estimate (five characters a
    // letter); each prints the long sums, 8.7 MB of JSON from the CLI
    const e = refusal(`(${longCos}+sin((a+b+c+e)^14)+1)^10`);
    expect(e.code).toBe('expansion-too-large');
    expect(Number(e.params.kilobytes)).toBeGreaterThan(1000);
  });
});

describe('the limit', () => {
  it('keeps the matrix of q⁹, since q⁹ itself is shown', () => {
    expect(calculate('(a+bi+cj+dk)^9').ok).toBe(true);
    expect(calculate('matrix((a+bi+cj+dk)^9)').ok).toBe(true);
  });

  it('refuses slerp of two general quaternions (2.1 MB of text), marking the call', () => {
    const input = 'slerp(a+bi+cj+dk, e+fi+gj+hk, t)';
    const e = refusal(input);
    expect(e.code).toBe('value-too-large');
    expect([e.start, e.end]).toEqual([0, input.length]);
  });

  it('gives a hint that fits a product as well as nested functions', () => {
    const e = refusal('(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)(x+yi+zj+ak)');
    expect(formatError(e, 'en')).toMatch(/fewer or smaller factors, or nest fewer functions/);
    expect(formatError(e, 'de')).toMatch(/weniger oder kleinere Faktoren/);
  });
});

describe('the measure', () => {
  it('is about the length of the canonical text, and the five-quaternion product is within it', () => {
    const c = calculate('(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)');
    if (!c.ok) throw new Error('not worked out');
    const keys = valueComponents(c.value).reduce((sum, s) => sum + canonicalKey(s).length, 0);
    const counted = valueChars(c.value);
    expect(counted).toBeGreaterThan(keys * 0.8);
    expect(counted).toBeLessThan(keys * 1.2);
    expect(counted).toBeLessThan(MAX_VALUE_CHARS);
  });
});
