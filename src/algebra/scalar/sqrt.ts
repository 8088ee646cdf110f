/**
 * Square roots in normal form. Of a rational: √(p/q) = √(p·q)/q = (k/q)·√r with p·q = k²·r and r
 * squarefree (√12 = 2√3, √(1/3) = √3/3). Of anything else: the rational content c is taken out,
 * √(c·u) = √c·√u, and √u stays a sqrt atom (√(a² + b²)); a denominator d is moved out first,
 * √(n/d) = √(n·d)/d.
 */
import type { Polynomial, Scalar, Term } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { AlgebraError } from '../number/errors';
import { squareDecomposition } from '../number/integer-roots';
import { sqrtAtom } from './atom';
import { makeTerm, polyContent, polyMul, polyScale } from './polynomial';
import { SCALAR_ZERO, polynomialScalar } from './fraction';
import { asRational, div, freeSymbols, mul, neg, sub, add, isZero, equals } from './scalar';
import { toNumber } from './numeric';

/** √r for a rational r ≥ 0; throws 'sqrt-of-negative' for r < 0. */
export function sqrtRational(r: Rational): Scalar {
  if (Q.isNegative(r)) throw new AlgebraError('sqrt-of-negative', { value: Q.toString(r) });
  if (Q.isZero(r)) return SCALAR_ZERO;
  const { outside, inside } = squareDecomposition(r.num * r.den);
  return polynomialScalar([makeTerm(Q.rat(outside, r.den), inside, [])]);
}

/** √n of a number: sqrtOf(12) = 2√3, sqrtOf(rat(1, 2)) = √2/2. */
export function sqrtOf(n: number | bigint | Rational): Scalar {
  return sqrtRational(typeof n === 'object' ? n : Q.rat(n));
}

/**
 * √s, exact when s is a rational, else with a sqrt atom. Throws 'sqrt-of-negative' when s is a
 * negative rational or has no free symbol and a clearly negative decimal value.
 */
export function sqrt(s: Scalar): Scalar {
  const r = asRational(s);
  if (r !== null) return sqrtRational(r);
  const piPower = sqrtOfPiMonomial(s);
  if (piPower !== null) return piPower;
  const value = toNumber(s);
  if (value !== null && value < -1e-12 * Math.max(1, Math.abs(value)))
    throw new AlgebraError('sqrt-of-negative', { value: String(value) });
  const known = rootOfKnownSign(s);
  if (known !== null) return known;
  const radicand = s.den.length === 1 ? s.num : polyMul(s.num, s.den);
  const content = polyContent(radicand);
  const primitive = polyScale(radicand, Q.inv(content));
  const root = polynomialScalar([makeTerm(Q.R_ONE, 1n, [{ atom: sqrtAtom(primitive), exp: 1 }])]);
  const scaled = mul(sqrtRational(content), root);
  return s.den.length === 1 ? scaled : div(scaled, polynomialScalar(s.den));
}

/**
 * √(c·π²ᵏ) = √c·πᵏ for a rational c ≥ 0: π is positive, so the root of its even power is exact
 * (√(π²/4) = π/2, as |v| of v = (π/2)·k in exp(v)). Symbols are not treated so (√(a²) = |a|).
 */
function sqrtOfPiMonomial(s: Scalar): Scalar | null {
  if (s.den.length !== 1 || s.num.length !== 1) return null;
  const t = s.num[0]!;
  if (t.radical !== 1n || Q.isNegative(t.coef) || t.factors.length !== 1) return null;
  const f = t.factors[0]!;
  if (f.atom.kind !== 'pi' || f.exp % 2 !== 0 || f.exp <= 0) return null;
  return mul(
    sqrtRational(t.coef),
    polynomialScalar([makeTerm(Q.R_ONE, 1n, [{ atom: f.atom, exp: f.exp / 2 }])]),
  );
}

/** Multi-term square roots are searched only in polynomials up to this size (they are rare). */
const MAX_SQUARE_ROOT_TERMS = 24;

/** √c·Π aᵉ/² for a term c·Π aᵉ with c > 0 rational, no root and even exponents, else null. */
function termRoot(t: Term): Scalar | null {
  if (t.radical !== 1n || Q.isNegative(t.coef)) return null;
  if (t.factors.some((f) => f.atom.kind === 'sqrt' || f.exp % 2 !== 0)) return null;
  const monomial = polynomialScalar([
    makeTerm(
      Q.R_ONE,
      1n,
      t.factors.map((f) => ({ atom: f.atom, exp: f.exp / 2 })),
    ),
  ]);
  return mul(sqrtRational(t.coef), monomial);
}

function polyRoot(p: Polynomial): Scalar | null {
  const lead = p[0];
  if (lead === undefined || p.length > MAX_SQUARE_ROOT_TERMS) return null;
  const r0 = termRoot(lead);
  if (r0 === null) return null;
  const target = polynomialScalar(p);
  const twiceLead = mul(r0, polynomialScalar([makeTerm(Q.rat(2), 1n, [])]));
  let root = r0;
  for (let step = 0; step <= p.length; step++) {
    const rest = sub(target, mul(root, root));
    if (isZero(rest)) return root;
    if (rest.den.length !== 1) return null;
    root = add(root, div(polynomialScalar([rest.num[0]!]), twiceLead));
  }
  return null;
}

/**
 * A square root L of s up to sign (L² = s, leading coefficient positive) when s is the square of a
 * polynomial or of a quotient of polynomials (a² → a, θ²/4 → θ/2, a² + 2ab + b² → a + b,
 * sin²(2) → sin 2), else null. Where only |L| is wanted it is L or −L; cos and sin(L)/L do not care.
 */
export function squareRootUpToSign(s: Scalar): Scalar | null {
  if (isZero(s)) return s;
  const num = polyRoot(s.num);
  if (num === null) return null;
  if (s.den.length === 1) return num;
  const den = polyRoot(s.den);
  if (den === null) return null;
  const root = div(num, den);
  return equals(mul(root, root), s) ? root : null;
}

/** √(L²) = |L| for an L without free symbols whose sign its decimal value decides (√(sin²2) = sin 2). */
function rootOfKnownSign(s: Scalar): Scalar | null {
  if (freeSymbols(s).size > 0) return null;
  const root = squareRootUpToSign(s);
  if (root === null) return null;
  const v = toNumber(root);
  if (v === null || Math.abs(v) < 1e-9) return null;
  return v > 0 ? root : neg(root);
}
