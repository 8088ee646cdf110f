/**
 * Exact rational numbers on BigInt, always normalized: gcd(num, den) = 1 and den > 0.
 * Immutable plain data; every function returns a new normalized value.
 */
import { AlgebraError } from './errors';
import { MAX_DIGITS } from './limits';

export interface Rational {
  readonly num: bigint;
  readonly den: bigint;
}

const DIGIT_BOUND = 10n ** BigInt(MAX_DIGITS);

export function gcd(a: bigint, b: bigint): bigint {
  if (a < 0n) a = -a;
  if (b < 0n) b = -b;
  while (b !== 0n) {
    const t = a % b;
    a = b;
    b = t;
  }
  return a;
}

function checkSize(n: bigint): void {
  if (n >= DIGIT_BOUND || n <= -DIGIT_BOUND)
    throw new AlgebraError('number-too-large', { limit: MAX_DIGITS });
}

/** Builds num/den without gcd reduction; the caller guarantees it is already normalized. */
function trusted(num: bigint, den: bigint): Rational {
  checkSize(num);
  checkSize(den);
  return { num, den };
}

function normalize(num: bigint, den: bigint): Rational {
  if (den === 0n) throw new AlgebraError('division-by-zero');
  if (den < 0n) {
    num = -num;
    den = -den;
  }
  if (den === 1n) return trusted(num, 1n);
  const g = gcd(num, den);
  return g === 1n ? trusted(num, den) : trusted(num / g, den / g);
}

function toBig(n: bigint | number): bigint {
  if (typeof n === 'bigint') return n;
  if (!Number.isSafeInteger(n)) throw new AlgebraError('invalid-number', { text: String(n) });
  return BigInt(n);
}

/** rat(3) = 3, rat(2, 4) = 1/2; numbers must be safe integers. */
export function rat(num: bigint | number, den: bigint | number = 1n): Rational {
  return normalize(toBig(num), toBig(den));
}

export const R_ZERO: Rational = { num: 0n, den: 1n };
export const R_ONE: Rational = { num: 1n, den: 1n };

export function isZero(a: Rational): boolean {
  return a.num === 0n;
}

export function isOne(a: Rational): boolean {
  return a.num === 1n && a.den === 1n;
}

export function isInteger(a: Rational): boolean {
  return a.den === 1n;
}

export function isNegative(a: Rational): boolean {
  return a.num < 0n;
}

export function add(a: Rational, b: Rational): Rational {
  if (a.den === 1n && b.den === 1n) return trusted(a.num + b.num, 1n);
  if (a.den === b.den) return normalize(a.num + b.num, a.den);
  return normalize(a.num * b.den + b.num * a.den, a.den * b.den);
}

export function neg(a: Rational): Rational {
  return { num: -a.num, den: a.den };
}

export function abs(a: Rational): Rational {
  return a.num < 0n ? neg(a) : a;
}

export function sub(a: Rational, b: Rational): Rational {
  return add(a, neg(b));
}

export function mul(a: Rational, b: Rational): Rational {
  if (a.den === 1n && b.den === 1n) return trusted(a.num * b.num, 1n);
  // Cross-cancel first so the products stay small (a.num/a.den and b.num/b.den are reduced).
  const g1 = gcd(a.num, b.den);
  const g2 = gcd(b.num, a.den);
  return trusted((a.num / g1) * (b.num / g2), (a.den / g2) * (b.den / g1));
}

/** a/b; throws AlgebraError 'division-by-zero' when b = 0. */
export function inv(a: Rational): Rational {
  if (a.num === 0n) throw new AlgebraError('division-by-zero');
  return a.num < 0n ? { num: -a.den, den: -a.num } : { num: a.den, den: a.num };
}

export function div(a: Rational, b: Rational): Rational {
  return mul(a, inv(b));
}

/** Negative, zero or positive as a < b, a = b, a > b. */
export function compare(a: Rational, b: Rational): -1 | 0 | 1 {
  const l = a.num * b.den;
  const r = b.num * a.den;
  return l < r ? -1 : l > r ? 1 : 0;
}

export function equals(a: Rational, b: Rational): boolean {
  return a.num === b.num && a.den === b.den;
}

/** Integer power, n any integer (negative needs a ≠ 0). The caller bounds |n|. */
export function pow(a: Rational, n: number): Rational {
  if (n < 0) return pow(inv(a), -n);
  let result = R_ONE;
  let base = a;
  let e = n;
  while (e > 0) {
    if (e & 1) result = mul(result, base);
    e >>= 1;
    if (e > 0) base = mul(base, base);
  }
  return result;
}

/** Largest integer ≤ a. */
export function floor(a: Rational): bigint {
  const q = a.num / a.den;
  return a.num < 0n && q * a.den !== a.num ? q - 1n : q;
}

/** a mod m into [0, m) for m > 0. */
export function mod(a: Rational, m: Rational): Rational {
  const q = floor(div(a, m));
  return sub(a, mul(m, { num: q, den: 1n }));
}

/** Least common multiple of two positive integers. */
export function lcm(a: bigint, b: bigint): bigint {
  return (a / gcd(a, b)) * b;
}

/** "3", "-1/2". */
export function toString(a: Rational): string {
  return a.den === 1n ? a.num.toString() : `${a.num}/${a.den}`;
}

/** Number of bits of |n| (0 for 0). */
function bitLength(n: bigint): number {
  if (n < 0n) n = -n;
  return n === 0n ? 0 : n.toString(2).length;
}

/** Nearest double (correct to about 1e-15 relative even when num and den exceed 2^53). */
export function toNumber(a: Rational): number {
  const MAX_SAFE = 9007199254740991n;
  if (a.num <= MAX_SAFE && a.num >= -MAX_SAFE && a.den <= MAX_SAFE) return Number(a.num) / Number(a.den);
  // Scale both to about 64 significant bits, divide, then restore the power of two.
  const shiftNum = Math.max(0, bitLength(a.num) - 64);
  const shiftDen = Math.max(0, bitLength(a.den) - 64);
  const n = Number(a.num >> BigInt(shiftNum));
  const d = Number(a.den >> BigInt(shiftDen));
  return (n / d) * 2 ** (shiftNum - shiftDen);
}

const DECIMAL = /^([+-]?)(\d*)(?:[.,](\d*))?(?:[eE]([+-]?\d+))?$/;

/**
 * Exact value of a decimal literal: '12', '0.5', '0,5' (German decimal comma), '.5', '-2.25',
 * '1e-3', '1.5E+3'. Throws AlgebraError 'invalid-number' for anything else and 'number-too-large'
 * when the exponent or the digits exceed MAX_DIGITS.
 * @example fromDecimalString('0,5') // { num: 1n, den: 2n }
 */
export function fromDecimalString(text: string): Rational {
  const m = DECIMAL.exec(text.trim());
  const intPart = m?.[2] ?? '';
  const fracPart = m?.[3] ?? '';
  if (!m || intPart.length + fracPart.length === 0) throw new AlgebraError('invalid-number', { text });
  if (intPart.length + fracPart.length > MAX_DIGITS)
    throw new AlgebraError('number-too-large', { limit: MAX_DIGITS });
  const exponent = m[4] === undefined ? 0 : Number(m[4]);
  if (!Number.isSafeInteger(exponent) || Math.abs(exponent) > MAX_DIGITS)
    throw new AlgebraError('number-too-large', { limit: MAX_DIGITS });
  const digits = BigInt((intPart + fracPart).replace(/^0+(?=\d)/, '') || '0');
  const scale = exponent - fracPart.length;
  const signed = m[1] === '-' ? -digits : digits;
  return scale >= 0 ? normalize(signed * 10n ** BigInt(scale), 1n) : normalize(signed, 10n ** BigInt(-scale));
}

/**
 * The decimal expansion of a when it terminates within maxDecimals places ('0.5', '-2.25', '3'),
 * else null. Used to print angles in degrees (22.5°).
 */
export function toTerminatingDecimal(a: Rational, maxDecimals = 6, separator = '.'): string | null {
  let den = a.den;
  let twos = 0;
  let fives = 0;
  while (den % 2n === 0n) {
    den /= 2n;
    twos++;
  }
  while (den % 5n === 0n) {
    den /= 5n;
    fives++;
  }
  if (den !== 1n) return null;
  const places = Math.max(twos, fives);
  if (places > maxDecimals) return null;
  if (places === 0) return a.num.toString();
  const scaled = (a.num * 10n ** BigInt(places)) / a.den;
  const negative = scaled < 0n;
  const digits = (negative ? -scaled : scaled).toString().padStart(places + 1, '0');
  return `${negative ? '-' : ''}${digits.slice(0, -places)}${separator}${digits.slice(-places)}`;
}
