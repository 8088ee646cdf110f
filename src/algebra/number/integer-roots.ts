/**
 * Integer square roots in normal form: n = k²·r with r squarefree, so √n = k·√r (√12 = 2√3).
 */
import { SQRT_TRIAL_DIVISION_LIMIT } from './limits';

/** ⌊√n⌋ for n ≥ 0 (Newton's method on BigInt). */
export function isqrt(n: bigint): bigint {
  if (n < 2n) return n;
  // Newton's iteration for ⌊√n⌋ must start at or above √n. g is a rough guess (a float while n fits
  // a double, else a power of two); (g + n/g)/2 ≥ √n by AM-GM, +1 covers the integer division.
  const asFloat = Number(n);
  const g =
    asFloat < 2 ** 1000
      ? BigInt(Math.max(1, Math.floor(Math.sqrt(asFloat))))
      : 1n << BigInt(n.toString(2).length >> 1);
  let x = ((g + n / g) >> 1n) + 1n;
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

export interface SquareDecomposition {
  /** k in n = k²·r */
  readonly outside: bigint;
  /** r in n = k²·r, squarefree up to the trial-division limit */
  readonly inside: bigint;
}

/**
 * n = k²·r for n > 0, by trial division up to SQRT_TRIAL_DIVISION_LIMIT (see limits.ts for what
 * happens beyond it).
 */
export function squareDecomposition(n: bigint): SquareDecomposition {
  let outside = 1n;
  let inside = 1n;
  let rest = n;
  let d = 2n;
  const limit = BigInt(SQRT_TRIAL_DIVISION_LIMIT);
  while (d <= limit && d * d <= rest) {
    if (rest % d === 0n) {
      let e = 0;
      while (rest % d === 0n) {
        rest /= d;
        e++;
      }
      if (e >= 2) outside *= d ** BigInt(e >> 1);
      if (e & 1) inside *= d;
    }
    d += d === 2n ? 1n : 2n;
  }
  if (rest > 1n) {
    const root = isqrt(rest);
    if (root * root === rest) outside *= root;
    else inside *= rest;
  }
  return { outside, inside };
}

/** The smallest prime factor of n > 1 if it is at most the trial-division limit, else null. */
export function smallPrimeFactor(n: bigint): bigint | null {
  if (n % 2n === 0n) return 2n;
  const limit = BigInt(SQRT_TRIAL_DIVISION_LIMIT);
  for (let d = 3n; d <= limit && d * d <= n; d += 2n) if (n % d === 0n) return d;
  return n <= limit * limit ? n : null;
}
