// The size estimate of a power, made before the power is expanded: it must never be below the real
// size (or a huge expansion would slip through), and it must refuse the expansions that took the
// engine seconds, with a message at the power's position in both languages.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic';
import { formatError } from '../../src/i18n/errors';
import { estimatePower, multisets } from '../../src/symbolic/evaluate/expansion-estimate';
import { MAX_EXPANSION_CHARS, MAX_EXPANSION_TERMS } from '../../src/symbolic/parse/limits';

/** C(n, r) by Pascal's rule, independent of the product formula under test. */
function binomial(n: number, r: number): number {
  const row = [1];
  for (let i = 1; i <= n; i++) for (let j = i; j >= 1; j--) row[j] = (row[j] ?? 0) + row[j - 1]!;
  return row[r] ?? 0;
}

const scalarOf = (expr: string) => {
  const c = calculate(expr);
  if (!c.ok || c.value.kind !== 'scalar') throw new Error(`${expr} is not a scalar`);
  return c.value.value;
};

describe('the number of multisets C(n + k − 1, k − 1)', () => {
  it('equals the binomial coefficient from Pascal’s triangle', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 8 }), fc.integer({ min: 0, max: 30 }), (k, n) => {
        expect(multisets(k, n)).toBe(binomial(n + k - 1, k - 1));
      }),
    );
  });
});

describe('estimatePower bounds the real expansion', () => {
  const letters = ['a', 'b', 'c', 'd'];
  const sum = fc.record({
    coefs: fc.array(
      fc.integer({ min: -99, max: 99 }).filter((c) => c !== 0),
      { minLength: 1, maxLength: 4 },
    ),
    constant: fc.integer({ min: -9, max: 9 }),
    n: fc.integer({ min: 1, max: 7 }),
  });
  it('never fewer terms or digits than (c₁a + c₂b + … + c₀)ⁿ really has', () => {
    fc.assert(
      fc.property(sum, ({ coefs, constant, n }) => {
        const base = `${coefs.map((c, i) => `${c}${letters[i]}`).join(' + ')} + ${constant}`;
        const estimate = estimatePower([scalarOf(base)], n);
        const power = scalarOf(`(${base})^${n}`);
        expect(estimate.terms).toBeGreaterThanOrEqual(power.num.length);
        const digits = Math.max(
          ...power.num.map((t) => (t.coef.num < 0n ? -t.coef.num : t.coef.num).toString().length),
        );
        expect(estimate.digits).toBeGreaterThanOrEqual(digits);
      }),
    );
  });

  it('is exact in the number of terms for a sum of k distinct letters', () => {
    for (const [k, n] of [
      [2, 10],
      [3, 6],
      [4, 5],
    ] as const) {
      const base = letters.slice(0, k).join(' + ');
      const power = scalarOf(`(${base})^${n}`);
      expect(power.num.length).toBe(binomial(n + k - 1, k - 1));
      expect(estimatePower([scalarOf(base)], n).terms).toBe(power.num.length);
    }
  });
});

describe('a power too large to show is refused before it is expanded', () => {
  const HUGE = '(1234567a+7654321b+999c)^40';

  it(`${HUGE}: 861 = C(42, 2) terms, the message and its position`, () => {
    const c = calculate(`p = 1 + i; ${HUGE}`);
    if (c.ok) throw new Error('accepted');
    expect(c.error.code).toBe('expansion-too-large');
    expect(c.error.params.terms).toBe(binomial(42, 2));
    expect(`p = 1 + i; ${HUGE}`.slice(c.error.start, c.error.end)).toBe(HUGE);
    expect(formatError(c.error, 'de')).toMatch(/^diese Potenz ergäbe bis zu 861 Terme/);
    expect(formatError(c.error, 'en')).toMatch(/^this power would expand to up to 861 terms/);
    expect(formatError(c.error, 'en')).toContain(`at most ${MAX_EXPANSION_CHARS / 1000} KB`);
  });

  it.each([
    '(a+b+c+d)^20',
    '(a+b+c)^40',
    '(a + b i + c j + d k)^12',
    '(1234567a+7654321b+999c+5d)^64',
    'inv(a + b i + c j + d k)^20',
  ])('%s is refused', (input) => {
    const c = calculate(input);
    expect(c.ok ? 'ok' : c.error.code).toBe('expansion-too-large');
  });

  it.each([
    '(a+b)^64',
    '(a+b+c)^10',
    '(1+2i+3j+4k)^64',
    'inv(1234567+7654321i+999j+12345k)^20',
    '(a + b i)^20',
  ])('%s is still worked out', (input) => {
    expect(calculate(input).ok).toBe(true);
  });

  it('the estimate stays within the term limit for what is worked out', () => {
    expect(estimatePower([scalarOf('a + b + c')], 10).terms).toBeLessThanOrEqual(MAX_EXPANSION_TERMS);
  });
});
