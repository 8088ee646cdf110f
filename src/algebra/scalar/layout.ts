/**
 * The printing layout shared by the three printers (infix, text, LaTeX), so they agree on the order
 * and grouping of everything: terms in canonical order; in a term the integer coefficient, the root,
 * then the atoms (π, symbols, sqrt atoms, trig atoms) over the coefficient's denominator and the
 * atoms with negative exponents. A sum whose coefficients share one denominator D > 1 is printed
 * over D, (√6 + √2)/4; a true fraction prints its numerator and denominator with integer
 * coefficients.
 */
import type { Atom, Polynomial, Scalar, Term } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { POLY_ONE } from './polynomial';

export type Part =
  | { readonly kind: 'number'; readonly value: bigint }
  | { readonly kind: 'radical'; readonly value: bigint }
  | { readonly kind: 'atom'; readonly atom: Atom; readonly exp: number };

export interface TermLayout {
  readonly negative: boolean;
  /** numerator factors; [] means 1 */
  readonly up: readonly Part[];
  /** denominator factors; [] means none */
  readonly down: readonly Part[];
}

export type ScalarLayout =
  | { readonly kind: 'sum'; readonly terms: readonly TermLayout[]; readonly over: bigint }
  | { readonly kind: 'fraction'; readonly num: readonly TermLayout[]; readonly den: readonly TermLayout[] };

export function layoutTerm(t: Term, scale: Rational = Q.R_ONE): TermLayout {
  const c = Q.mul(t.coef, scale);
  const up: Part[] = [];
  const down: Part[] = [];
  const n = c.num < 0n ? -c.num : c.num;
  const hasUpAtoms = t.radical !== 1n || t.factors.some((f) => f.exp > 0);
  if (n !== 1n || !hasUpAtoms) up.push({ kind: 'number', value: n });
  if (t.radical !== 1n) up.push({ kind: 'radical', value: t.radical });
  if (c.den !== 1n) down.push({ kind: 'number', value: c.den });
  for (const f of t.factors)
    if (f.exp > 0) up.push({ kind: 'atom', atom: f.atom, exp: f.exp });
    else down.push({ kind: 'atom', atom: f.atom, exp: -f.exp });
  // "1/a" keeps its 1; "1·a" does not
  if (up.length === 1 && up[0]!.kind === 'number' && up[0]!.value === 1n && hasUpAtoms) up.length = 0;
  return { negative: c.num < 0n, up, down };
}

function commonDenominator(p: Polynomial): bigint {
  const d = p[0]?.coef.den ?? 1n;
  return p.every((t) => t.coef.den === d) ? d : 1n;
}

export function layoutScalar(s: Scalar): ScalarLayout {
  if (s.den.length === 1) {
    const over = s.num.length > 1 ? commonDenominator(s.num) : 1n;
    const scale = Q.rat(over);
    return { kind: 'sum', terms: s.num.map((t) => layoutTerm(t, scale)), over };
  }
  let l = 1n;
  for (const t of s.num) l = Q.lcm(l, t.coef.den);
  const scale = Q.rat(l);
  return {
    kind: 'fraction',
    num: s.num.map((t) => layoutTerm(t, scale)),
    den: s.den.map((t) => layoutTerm(t, scale)),
  };
}

/** A polynomial (such as a radicand) laid out as a scalar. */
export function layoutPolynomial(p: Polynomial): ScalarLayout {
  return layoutScalar({ num: p, den: POLY_ONE });
}
