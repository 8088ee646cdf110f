/**
 * Terms and polynomials in canonical form (sums of coef·√radical·Π atomᵉˣᵖ, exponents may be
 * negative). The term order is graded lexicographic: higher total degree first, then by the atom
 * order of compareAtoms (a² before a·b before b²), then the rational part before roots and larger
 * roots first, so that (√6 + √2)/4 and 2 − √3 print the usual way.
 */
import type { Factor, Polynomial, Term } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { compareAtoms } from './atom';
import { AlgebraError } from '../number/errors';
import { MAX_TERMS, MAX_TERM_PRODUCTS } from '../number/limits';
import { spendWork } from './work-meter';

export function makeTerm(coef: Rational, radical: bigint, factors: readonly Factor[]): Term {
  let key = radical === 1n ? '' : radical.toString();
  let degree = 0;
  for (const f of factors) {
    key += `,${f.atom.id}^${f.exp}`;
    degree += f.exp;
  }
  return { coef, radical, factors, key, degree };
}

export function withCoef(t: Term, coef: Rational): Term {
  return { coef, radical: t.radical, factors: t.factors, key: t.key, degree: t.degree };
}

export const ONE_TERM: Term = makeTerm(Q.R_ONE, 1n, []);
export const POLY_ZERO: Polynomial = [];
export const POLY_ONE: Polynomial = [ONE_TERM];

export function constantPoly(r: Rational): Polynomial {
  return Q.isZero(r) ? POLY_ZERO : [withCoef(ONE_TERM, r)];
}

export function isConstantTerm(t: Term): boolean {
  return t.radical === 1n && t.factors.length === 0;
}

export function polyIsOne(p: Polynomial): boolean {
  return p.length === 1 && isConstantTerm(p[0]!) && Q.isOne(p[0]!.coef);
}

export function compareTerms(a: Term, b: Term): number {
  if (a.degree !== b.degree) return b.degree - a.degree;
  const af = a.factors;
  const bf = b.factors;
  let i = 0;
  let j = 0;
  while (i < af.length || j < bf.length) {
    const fa = af[i];
    const fb = bf[j];
    if (fa !== undefined && fb !== undefined && fa.atom === fb.atom) {
      if (fa.exp !== fb.exp) return fb.exp - fa.exp;
      i++;
      j++;
    } else if (fb === undefined || (fa !== undefined && compareAtoms(fa.atom, fb.atom) < 0)) {
      // fa.atom has exponent 0 in b
      return fa!.exp > 0 ? -1 : 1;
    } else {
      return fb.exp > 0 ? 1 : -1;
    }
  }
  if (a.radical === b.radical) return 0;
  if (a.radical === 1n) return -1;
  if (b.radical === 1n) return 1;
  return a.radical > b.radical ? -1 : 1;
}

/** Collects like terms; `finish` drops zeros and sorts. Throws when MAX_TERMS is exceeded. */
export class TermAccumulator {
  private readonly byKey = new Map<string, Term>();

  add(t: Term): void {
    const old = this.byKey.get(t.key);
    if (old === undefined) {
      this.byKey.set(t.key, t);
      if (this.byKey.size > MAX_TERMS) throw new AlgebraError('too-many-terms', { limit: MAX_TERMS });
    } else {
      this.byKey.set(t.key, withCoef(old, Q.add(old.coef, t.coef)));
    }
  }

  addAll(p: Polynomial): void {
    for (const t of p) this.add(t);
  }

  finish(): Polynomial {
    const out: Term[] = [];
    for (const t of this.byKey.values()) if (!Q.isZero(t.coef)) out.push(t);
    return out.sort(compareTerms);
  }
}

export function polyAdd(a: Polynomial, b: Polynomial): Polynomial {
  if (a.length === 0) return b;
  if (b.length === 0) return a;
  const acc = new TermAccumulator();
  acc.addAll(a);
  acc.addAll(b);
  return acc.finish();
}

export function polyScale(p: Polynomial, r: Rational): Polynomial {
  if (Q.isZero(r)) return POLY_ZERO;
  if (Q.isOne(r)) return p;
  return p.map((t) => withCoef(t, Q.mul(t.coef, r)));
}

export function polyNeg(p: Polynomial): Polynomial {
  return p.map((t) => withCoef(t, Q.neg(t.coef)));
}

export function polySub(a: Polynomial, b: Polynomial): Polynomial {
  return polyAdd(a, polyNeg(b));
}

/**
 * x·y into acc: coefficients multiply, √r·√s = g·√((r/g)(s/g)) with g = gcd(r, s) (r, s
 * squarefree), exponents add, and a sqrt atom met twice is replaced by its radicand.
 */
function mulTermsInto(x: Term, y: Term, acc: TermAccumulator): void {
  let coef = Q.mul(x.coef, y.coef);
  let radical: bigint;
  if (x.radical === 1n) radical = y.radical;
  else if (y.radical === 1n) radical = x.radical;
  else {
    const g = Q.gcd(x.radical, y.radical);
    if (g !== 1n) coef = Q.mul(coef, { num: g, den: 1n });
    radical = (x.radical / g) * (y.radical / g);
  }
  const xf = x.factors;
  const yf = y.factors;
  let factors: readonly Factor[];
  let squared: Polynomial[] | null = null;
  if (yf.length === 0) factors = xf;
  else if (xf.length === 0) factors = yf;
  else {
    const merged: Factor[] = [];
    let i = 0;
    let j = 0;
    while (i < xf.length && j < yf.length) {
      const a = xf[i]!;
      const b = yf[j]!;
      if (a.atom === b.atom) {
        const exp = a.exp + b.exp;
        if (a.atom.kind === 'sqrt' && exp === 2) (squared ??= []).push(a.atom.radicand);
        else if (exp !== 0) merged.push({ atom: a.atom, exp });
        i++;
        j++;
      } else if (compareAtoms(a.atom, b.atom) < 0) {
        merged.push(a);
        i++;
      } else {
        merged.push(b);
        j++;
      }
    }
    while (i < xf.length) merged.push(xf[i++]!);
    while (j < yf.length) merged.push(yf[j++]!);
    factors = merged;
  }
  const t = makeTerm(coef, radical, factors);
  if (squared === null) {
    acc.add(t);
    return;
  }
  let p: Polynomial = [t];
  for (const radicand of squared) p = polyMul(p, radicand);
  acc.addAll(p);
}

/** Checks the product-size estimate |a|·|b| before any work is done. */
export function polyMul(a: Polynomial, b: Polynomial): Polynomial {
  if (a.length === 0 || b.length === 0) return POLY_ZERO;
  if (a.length * b.length > MAX_TERM_PRODUCTS)
    throw new AlgebraError('too-many-terms', { limit: MAX_TERMS, products: a.length * b.length });
  spendWork(a.length * b.length);
  if (a.length === 1 && polyIsOne(a)) return b;
  if (b.length === 1 && polyIsOne(b)) return a;
  const acc = new TermAccumulator();
  for (const x of a) for (const y of b) mulTermsInto(x, y, acc);
  return acc.finish();
}

/** Integer power n ≥ 0 by repeated squaring. */
export function polyPow(p: Polynomial, n: number): Polynomial {
  let result: Polynomial = POLY_ONE;
  let base = p;
  let e = n;
  while (e > 0) {
    if (e & 1) result = polyMul(result, base);
    e >>= 1;
    if (e > 0) base = polyMul(base, base);
  }
  return result;
}

/**
 * The positive rational c with p = c·p' where p' has integer coefficients with gcd 1
 * (and the sign of p's leading coefficient when `signed`).
 */
export function polyContent(p: Polynomial, signed = false): Rational {
  let g = 0n;
  let l = 1n;
  for (const t of p) {
    g = Q.gcd(g, t.coef.num);
    l = Q.lcm(l, t.coef.den);
  }
  const c = Q.rat(g, l);
  return signed && p.length > 0 && Q.isNegative(p[0]!.coef) ? Q.neg(c) : c;
}
