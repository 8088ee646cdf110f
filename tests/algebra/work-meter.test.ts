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
  /** ((a + b)(c + d))(e + f): 4, then 8 term products. */
  const three = () => mul(mul(sumOf('ab'), sumOf('cd')), sumOf('ef'));

  it('refuses a multiplication begun after the time allowed, though within the work', () => {
    ticking(10); // the bound is set at 10 ms; the clock is read again at 20, 30 …
    expect(metered(Infinity, three, { ms: 5, after: 0 })).toBeNull();
    ticking(10);
    expect(metered(Infinity, three, { ms: 15, after: 0 })).toBeNull(); // the second begins at 30 ms
    ticking(10);
    expect(metered(Infinity, three, { ms: 25, after: 0 })).toEqual(three());
  });

  it('lets a run take its time until it has spent the products given', () => {
    ticking(10);
    expect(metered(Infinity, three, { ms: 5, after: 12 })).toEqual(three());
    ticking(10);
    expect(metered(Infinity, three, { ms: 5, after: 11 })).toBeNull(); // the 12th product is late
    ticking(10);
    expect(metered(Infinity, three, { ms: 5, after: 4 })).toBeNull();
  });

  it('bounds no time outside, nor after it', () => {
    ticking(1000);
    expect(() => three()).not.toThrow();
    expect(metered(Infinity, three, { ms: 5, after: 0 })).toBeNull();
    expect(() => three()).not.toThrow();
    expect(metered(Infinity, three)).toEqual(three());
  });
});
