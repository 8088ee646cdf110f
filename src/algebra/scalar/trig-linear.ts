/**
 * The product-to-sum normal form of the trig atoms: every product of cosines and sines is reduced
 * to a sum of single cosines and sines of sums of angles, by
 *   cos a · cos b = ½[cos(a − b) + cos(a + b)],   sin a · sin b = ½[cos(a − b) − cos(a + b)],
 *   sin a · cos b = ½[sin(a + b) + sin(a − b)],   cos a · sin b = ½[sin(a + b) − sin(a − b)]
 * (the angle-addition formulas added and subtracted). Powers are products of equal factors, so
 * cos²θ − sin²θ = cos 2θ, 2 sin θ cos θ = sin 2θ and cos³x − 3 cos x sin²x = cos 3x (de Moivre) come
 * out by themselves, and sin² + cos² = 1 too. The sums of angles are evaluated by trig.ts, so
 * cos 20° cos 25° − sin 20° sin 25° = cos 45° = √2/2 is exact.
 *
 * A term is split into its trig part (cos and sin atoms with positive exponents) and the rest (the
 * coefficient, roots, symbols, other atoms), which multiplies the harmonics of the trig part.
 * Harmonics of the same angle are collected before they are evaluated: cos(−x) = cos x and
 * sin(−x) = −sin x fix the sign of the angle, and a rational multiple of π is compared through
 * cos(qπ) with q reduced to [0, ½] (sin 10° and cos 80° are one harmonic), kept in the form in
 * which it first appeared.
 */
import type { Factor, Polynomial, Scalar, TrigAtom } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { makeTerm } from './polynomial';
import { AlgebraError } from '../number/errors';
import { polynomialScalar } from './fraction';
import { ZERO, add, div, isNegativeLeading, isZero, mul, neg, sub } from './scalar';
import { asPiMultiple, cos, sin } from './trig';
import { scalarKey } from './keys';

export type HarmonicFunction = 'cos' | 'sin';

/** coef · fn(angle); the angle 0 with fn = cos is the constant part. */
export interface Harmonic {
  readonly coef: Scalar;
  readonly fn: HarmonicFunction;
  readonly angle: Scalar;
}

/** A harmonic of a single term's trig part, with a rational coefficient. */
interface Wave {
  readonly c: Rational;
  readonly fn: HarmonicFunction;
  readonly angle: Scalar;
}

const HALF = Q.rat(1, 2);

function isHarmonicAtom(f: Factor): f is Factor & { atom: TrigAtom & { fn: HarmonicFunction } } {
  return f.atom.kind === 'trig' && (f.atom.fn === 'cos' || f.atom.fn === 'sin') && f.exp > 0;
}

/** Total exponent of cos and sin atoms in one term: 2 or more means a product to reduce. */
function trigDegree(factors: readonly Factor[]): number {
  let d = 0;
  for (const f of factors) if (isHarmonicAtom(f)) d += f.exp;
  return d;
}

/** Whether any term of s has a product of cos and sin atoms (a power counts). */
export function hasTrigProduct(s: Scalar): boolean {
  return [s.num, s.den].some((p) => p.some((t) => trigDegree(t.factors) >= 2));
}

/** Σ over terms of the cos and sin exponents: the tie-break between forms of equal length. */
export function trigWeight(s: Scalar): number {
  let w = 0;
  for (const p of [s.num, s.den]) for (const t of p) w += trigDegree(t.factors);
  return w;
}

/** fn(angle) with the sign of the angle made positive: cos(−x) = cos x, sin(−x) = −sin x. */
function normalized(c: Rational, fn: HarmonicFunction, angle: Scalar): Wave | null {
  if (isZero(angle)) return fn === 'sin' ? null : { c, fn, angle: ZERO };
  if (!isNegativeLeading(angle)) return { c, fn, angle };
  return { c: fn === 'sin' ? Q.neg(c) : c, fn, angle: neg(angle) };
}

/** The harmonics of w·fn(b) by the product-to-sum formulas. */
function times(w: Wave, fn: HarmonicFunction, b: Scalar): (Wave | null)[] {
  const h = Q.mul(w.c, HALF);
  const minus = sub(w.angle, b);
  const plus = add(w.angle, b);
  if (w.fn === 'cos' && fn === 'cos') return [normalized(h, 'cos', minus), normalized(h, 'cos', plus)];
  if (w.fn === 'sin' && fn === 'sin') return [normalized(h, 'cos', minus), normalized(Q.neg(h), 'cos', plus)];
  if (w.fn === 'sin') return [normalized(h, 'sin', plus), normalized(h, 'sin', minus)];
  return [normalized(h, 'sin', plus), normalized(Q.neg(h), 'sin', minus)];
}

/** The harmonics of a product of cos and sin atoms (a power is that many factors). */
function waves(factors: readonly Factor[]): Wave[] {
  let list: Wave[] = [{ c: Q.R_ONE, fn: 'cos', angle: ZERO }];
  for (const f of factors) {
    if (!isHarmonicAtom(f)) continue;
    for (let n = 0; n < f.exp; n++) {
      const next = new Map<string, Wave>();
      for (const w of list) {
        const products =
          isZero(w.angle) && w.fn === 'cos'
            ? [normalized(w.c, f.atom.fn, f.atom.arg)]
            : times(w, f.atom.fn, f.atom.arg);
        for (const p of products) {
          if (p === null) continue;
          const key = `${p.fn}|${scalarKey(p.angle)}`;
          const old = next.get(key);
          next.set(key, old === undefined ? p : { ...p, c: Q.add(old.c, p.c) });
        }
      }
      list = [...next.values()].filter((w) => !Q.isZero(w.c));
    }
  }
  return list;
}

/**
 * The key under which equal harmonics meet, and the sign of fn(angle) relative to it: a rational
 * multiple of π as cos(qπ) with q in [0, ½] (sin x = cos(π/2 − x), cos(2π − x) = cos x,
 * cos(π − x) = −cos x), anything else as itself.
 */
function canonical(fn: HarmonicFunction, angle: Scalar): { key: string; sign: 1 | -1 } {
  const q = asPiMultiple(angle);
  if (q === null) return { key: `${fn}|${scalarKey(angle)}`, sign: 1 };
  let r = Q.mod(fn === 'cos' ? q : Q.sub(HALF, q), Q.rat(2));
  if (Q.compare(r, Q.R_ONE) > 0) r = Q.sub(Q.rat(2), r);
  if (Q.compare(r, HALF) > 0) return { key: `pi|${Q.toString(Q.sub(Q.R_ONE, r))}`, sign: -1 };
  return { key: `pi|${Q.toString(r)}`, sign: 1 };
}

interface Slot {
  fn: HarmonicFunction;
  angle: Scalar;
  sign: 1 | -1;
  coef: Scalar;
}

/** The harmonics of a polynomial, collected by angle, in the order they first appear. */
export function harmonicsOf(p: Polynomial): Harmonic[] {
  const slots = new Map<string, Slot>();
  for (const t of p) {
    const rest = t.factors.filter((f) => !isHarmonicAtom(f));
    for (const w of waves(t.factors)) {
      const part = polynomialScalar([makeTerm(Q.mul(t.coef, w.c), t.radical, rest)]);
      const { key, sign } = canonical(w.fn, w.angle);
      const slot = slots.get(key);
      if (slot === undefined) slots.set(key, { fn: w.fn, angle: w.angle, sign, coef: part });
      else slot.coef = add(slot.coef, sign === slot.sign ? part : neg(part));
    }
  }
  return [...slots.values()]
    .filter((s) => !isZero(s.coef))
    .map(({ fn, angle, coef }) => ({ fn, angle, coef }));
}

/** Σ coef·fn(angle), with every angle evaluated (exact at multiples of 15°). */
export function sumOfHarmonics(hs: readonly Harmonic[]): Scalar {
  let total = ZERO;
  for (const h of hs) total = add(total, mul(h.coef, h.fn === 'cos' ? cos(h.angle) : sin(h.angle)));
  return total;
}

/**
 * Most harmonics the product-to-sum form may produce before collecting (a term of total trig power
 * d gives up to 2^(d−1)): beyond it the form is not tried, which keeps simplifyTrig fast on long
 * products of many different angles (a matrix power of euler(α, β, γ)), where it would not be
 * shorter anyway.
 */
export const MAX_HARMONICS = 256;

function harmonicEstimate(p: Polynomial): number {
  let total = 0;
  for (const t of p) total += 2 ** Math.max(0, Math.min(30, trigDegree(t.factors) - 1));
  return total;
}

/**
 * s in product-to-sum form (numerator and denominator each). Throws AlgebraError 'too-many-terms'
 * when the form would exceed MAX_HARMONICS or a limit of the arithmetic.
 */
export function linearize(s: Scalar): Scalar {
  if (harmonicEstimate(s.num) + harmonicEstimate(s.den) > MAX_HARMONICS)
    throw new AlgebraError('too-many-terms', { limit: MAX_HARMONICS });
  const num = sumOfHarmonics(harmonicsOf(s.num));
  if (s.den.length === 1) return num;
  return div(num, sumOfHarmonics(harmonicsOf(s.den)));
}
