/**
 * Normal form of num/den. A constant or monomial denominator is folded into the numerator
 * (1/√2 = √2/2, a/b = a·b⁻¹). Otherwise the denominator is kept and
 *   1. numeric roots in it are rationalized with conjugates: d = A + B√p ↦ d·(A − B√p) = A² − p·B²,
 *      repeated for each prime p under a root (1/(1 + √2) = √2 − 1), and so are sqrt atoms
 *      (1/(1 + √a) = (1 − √a)/(1 − a));
 *   2. its monomial factor is moved into the numerator (so its exponents start at 0);
 *   3. it is made primitive: integer coefficients, gcd 1, positive leading coefficient;
 *   4. if it divides the numerator exactly (num = q·den for a polynomial q) the result is q.
 * Full multivariate gcd cancellation is not attempted.
 */
import type { Factor, Polynomial, Scalar, SqrtAtom, Term } from './types';
import * as Q from '../number/rational';
import { AlgebraError } from '../number/errors';
import { smallPrimeFactor } from '../number/integer-roots';
import {
  POLY_ONE,
  POLY_ZERO,
  TermAccumulator,
  makeTerm,
  polyContent,
  polyMul,
  polyScale,
  polySub,
  withCoef,
  compareTerms,
} from './polynomial';
import { compareAtoms } from './atom';

export const SCALAR_ZERO: Scalar = { num: POLY_ZERO, den: POLY_ONE };

export function polynomialScalar(num: Polynomial): Scalar {
  return { num, den: POLY_ONE };
}

/** The value num/den in normal form. Throws 'division-by-zero' when den = 0. */
export function fraction(num: Polynomial, den: Polynomial): Scalar {
  if (den.length === 0) throw new AlgebraError('division-by-zero');
  if (num.length === 0) return SCALAR_ZERO;
  if (den.length === 1) return divideByTerm(num, den[0]!);

  let n = num;
  let d = den;
  // 1. rationalize numeric roots; each pass removes one prime from every root of d.
  for (let p = rootPrimeOf(d); p !== null; p = rootPrimeOf(d)) {
    const prime = p;
    const conjugate = d.map((t) => (t.radical % prime === 0n ? withCoef(t, Q.neg(t.coef)) : t));
    n = polyMul(n, conjugate);
    d = polyMul(d, conjugate);
    if (d.length === 1) return divideByTerm(n, d[0]!);
  }
  // 1b. the same for sqrt atoms: d = A + B·√u ↦ d·(A − B·√u) = A² − u·B² (bounded for nested roots)
  for (
    let pass = 0, atom = sqrtAtomOf(d);
    atom !== null && pass < MAX_SQRT_RATIONALIZATIONS;
    pass++, atom = sqrtAtomOf(d)
  ) {
    const root = atom;
    const conjugate = d.map((t) => (t.factors.some((f) => f.atom === root) ? withCoef(t, Q.neg(t.coef)) : t));
    n = polyMul(n, conjugate);
    d = polyMul(d, conjugate);
    if (d.length === 0) throw new AlgebraError('division-by-zero');
    if (d.length === 1) return divideByTerm(n, d[0]!);
  }
  // 2. move the monomial factor of d into n
  const content = monomialContent(d);
  if (content.length > 0) {
    d = d.map((t) => shiftTerm(t, content, -1));
    n = n.map((t) => shiftTerm(t, content, -1));
  }
  // 3. primitive integer coefficients, positive leading coefficient
  const c = polyContent(d, true);
  if (!Q.isOne(c)) {
    const ci = Q.inv(c);
    d = polyScale(d, ci);
    n = polyScale(n, ci);
  }
  // 4. exact division
  const q = exactQuotient(n, d);
  if (q !== null) return polynomialScalar(q);
  return { num: n, den: d };
}

/**
 * num / t for a single term t = c·√r·Π fᵉ: 1/t = (1/(c·r))·√r·Π f⁻ᵉ, and for a sqrt atom √u in t
 * (1/√u = √u/u) the radicand u becomes a denominator.
 */
export function divideByTerm(num: Polynomial, t: Term): Scalar {
  const factors: Factor[] = [];
  let radicands: Polynomial | null = null;
  for (const f of t.factors) {
    if (f.atom.kind === 'sqrt') {
      factors.push(f);
      radicands = radicands === null ? f.atom.radicand : polyMul(radicands, f.atom.radicand);
    } else factors.push({ atom: f.atom, exp: -f.exp });
  }
  const coef = Q.inv(Q.mul(t.coef, { num: t.radical, den: 1n }));
  const n = polyMul(num, [makeTerm(coef, t.radical, factors)]);
  return radicands === null ? polynomialScalar(n) : fraction(n, radicands);
}

/** Rationalizing nested sqrt atoms in a denominator stops after this many conjugations. */
const MAX_SQRT_RATIONALIZATIONS = 4;

function sqrtAtomOf(d: Polynomial): SqrtAtom | null {
  for (const t of d) for (const f of t.factors) if (f.atom.kind === 'sqrt') return f.atom;
  return null;
}

function rootPrimeOf(d: Polynomial): bigint | null {
  for (const t of d) {
    if (t.radical === 1n) continue;
    const p = smallPrimeFactor(t.radical);
    if (p !== null) return p;
  }
  return null;
}

/** For each non-sqrt atom, its least exponent over the terms (0 where absent), where nonzero. */
function monomialContent(p: Polynomial): Factor[] {
  const first = p[0];
  if (first === undefined) return [];
  const mins = new Map<Factor['atom'], number>();
  const seen = new Map<Factor['atom'], number>();
  for (const t of p)
    for (const f of t.factors) {
      if (f.atom.kind === 'sqrt') continue;
      mins.set(f.atom, Math.min(mins.get(f.atom) ?? Infinity, f.exp));
      seen.set(f.atom, (seen.get(f.atom) ?? 0) + 1);
    }
  const out: Factor[] = [];
  for (const [atom, min] of mins) {
    const m = (seen.get(atom) ?? 0) < p.length ? Math.min(min, 0) : min;
    if (m !== 0) out.push({ atom, exp: m });
  }
  return out.sort((a, b) => compareAtoms(a.atom, b.atom));
}

/** t · Π fᵉˣᵖ·sign for the (non-sqrt) factors `by`, sign ±1. */
function shiftTerm(t: Term, by: readonly Factor[], sign: 1 | -1): Term {
  return makeTerm(t.coef, t.radical, mergeExponents(t.factors, by, sign));
}

function mergeExponents(a: readonly Factor[], b: readonly Factor[], sign: 1 | -1): Factor[] {
  const out: Factor[] = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    const fa = a[i];
    const fb = b[j];
    if (fa !== undefined && fb !== undefined && fa.atom === fb.atom) {
      const exp = fa.exp + sign * fb.exp;
      if (exp !== 0) out.push({ atom: fa.atom, exp });
      i++;
      j++;
    } else if (fb === undefined || (fa !== undefined && compareAtoms(fa.atom, fb.atom) < 0)) {
      out.push(fa!);
      i++;
    } else {
      out.push({ atom: fb.atom, exp: sign * fb.exp });
      j++;
    }
  }
  return out;
}

/** Order of the monomial parts only (degree, then atoms), ignoring coefficients and roots. */
function compareMonomials(a: Term, b: Term): number {
  return compareTerms(withRadicalOne(a), withRadicalOne(b));
}

function withRadicalOne(t: Term): Term {
  return t.radical === 1n ? t : makeTerm(t.coef, 1n, t.factors);
}

/**
 * q with num = q·den, by multivariate division on leading terms, or null. The term order is
 * compatible with multiplication for monomials, so every quotient term lies between
 * lead(num)/lead(den) and last(num)/last(den); a candidate below that bound means "not divisible".
 * Roots can break the compatibility, so the number of steps is capped as well.
 */
function exactQuotient(num: Polynomial, den: Polynomial): Polynomial | null {
  const lead = den[0]!;
  if (lead.radical !== 1n || lead.factors.some((f) => f.atom.kind === 'sqrt')) return null;
  const lastNum = num[num.length - 1]!;
  const lastDen = den[den.length - 1]!;
  const lowest = makeTerm(Q.R_ONE, 1n, mergeExponents(lastNum.factors, lastDen.factors, -1));
  const quotient = new TermAccumulator();
  let rest = num;
  const maxSteps = 64 + 4 * num.length;
  for (let step = 0; rest.length > 0; step++) {
    if (step >= maxSteps) return null;
    const r0 = rest[0]!;
    const qt = makeTerm(Q.div(r0.coef, lead.coef), r0.radical, mergeExponents(r0.factors, lead.factors, -1));
    if (compareMonomials(qt, lowest) > 0) return null;
    quotient.add(qt);
    rest = polySub(rest, polyMul([qt], den));
  }
  return quotient.finish();
}
