// The bound on the exact algebra's work (src/algebra/scalar/work-meter.ts), which keeps a
// calculation on the page's thread within a frame.
import { describe, expect, it } from 'vitest';
import { metered, mul, sum, symbol } from '../../src/algebra';

/** (x₁ + … + xₙ): n terms. */
const sumOf = (names: string) => sum([...names].map(symbol));

describe('metered work', () => {
  it('gives the result when the term products stay within the bound', () => {
    const product = metered(16, () => mul(sumOf('abcd'), sumOf('efgh')));
    expect(product).toEqual(mul(sumOf('abcd'), sumOf('efgh')));
  });

  it('gives null when they exceed it, even if the work caught the failure and went on', () => {
    expect(metered(15, () => mul(sumOf('abcd'), sumOf('efgh')))).toBeNull();
    const swallowed = metered(15, () => {
      try {
        return mul(sumOf('abcd'), sumOf('efgh'));
      } catch {
        return sumOf('a'); // a fallback taken after the bound was spent is not trusted either
      }
    });
    expect(swallowed).toBeNull();
  });

  it('passes on any other error, and bounds nothing outside', () => {
    expect(() =>
      metered(100, () => {
        throw new RangeError('not the meter');
      }),
    ).toThrow('not the meter');
    expect(metered(1, () => 1)).toBe(1);
    // after a spent bound, an unmetered multiplication of any size runs
    expect(metered(1, () => mul(sumOf('abc'), sumOf('def')))).toBeNull();
    expect(() => mul(sumOf('abcdefgh'), sumOf('ijklmnop'))).not.toThrow();
  });
});
