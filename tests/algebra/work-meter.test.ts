// The bound on the exact algebra's work (src/algebra/scalar/work-meter.ts), which keeps a
// calculation on the page's thread within a frame.
import { afterEach, describe, expect, it, vi } from 'vitest';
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

describe('metered time', () => {
  afterEach(() => vi.restoreAllMocks());
  /** A clock that reads `step` ms later at each reading. */
  const ticking = (step: number) => {
    let now = 0;
    vi.spyOn(performance, 'now').mockImplementation(() => (now += step));
  };

  it('refuses a multiplication begun after the time allowed, though within the work', () => {
    ticking(10); // the bound is set at 10 ms; the products are begun at 20, 30, 40 …
    expect(metered(Infinity, () => mul(sumOf('ab'), sumOf('cd')), 15)).toEqual(mul(sumOf('ab'), sumOf('cd')));
    ticking(10);
    const three = () => mul(mul(sumOf('ab'), sumOf('cd')), sumOf('ef'));
    expect(metered(Infinity, three, 15)).toBeNull(); // its second product begins at 30 ms
    expect(metered(Infinity, three, 25)).not.toBeNull();
  });

  it('keeps an outer bound’s time inside an inner one, and bounds no time outside', () => {
    ticking(10);
    const inner = () => metered(Infinity, () => mul(sumOf('ab'), sumOf('cd')), 1000);
    expect(metered(Infinity, inner, 5)).toBeNull();
    ticking(1000);
    expect(() => mul(mul(sumOf('ab'), sumOf('cd')), sumOf('ef'))).not.toThrow();
  });
});
