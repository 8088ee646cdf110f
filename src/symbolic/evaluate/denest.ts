// √(a + b√r) with rational a, b and a squarefree r, denested where it can be:
//   √(a + b√r) = √((a + d)/2) + sign(b)·√((a − d)/2)   with d = √(a² − b²r) rational
// (square the right side: a + 2·sign(b)·√((a² − d²)/4) = a + b√r). So the half angles of rotations
// by multiples of 30° come out as (√6 + √2)/4 instead of √(2 + √3)/2, as the paper writes them.
import type { Rational, Scalar, Term } from '../../algebra';
import { add, asRational, fromRational, mul, neg, rational as Q, sqrt, sub } from '../../algebra';

const isConstant = (t: Term): boolean => t.factors.length === 0;

/** a, b and r of a + b√r (b ≠ 0), or null when s has another shape. */
function surdParts(s: Scalar): { a: Rational; b: Rational; r: bigint } | null {
  const den = s.den;
  if (den.length !== 1 || !isConstant(den[0]!) || den[0]!.radical !== 1n || !Q.isOne(den[0]!.coef))
    return null;
  if (!s.num.every(isConstant)) return null;
  const roots = s.num.filter((t) => t.radical !== 1n);
  const plain = s.num.filter((t) => t.radical === 1n);
  if (roots.length !== 1 || plain.length > 1) return null;
  return { a: plain[0]?.coef ?? Q.R_ZERO, b: roots[0]!.coef, r: roots[0]!.radical };
}

/** √s, denested when s = a + b√r allows it; otherwise as `sqrt` of the algebra gives it. */
export function denestedSqrt(s: Scalar): Scalar {
  const parts = surdParts(s);
  if (parts === null) return sqrt(s);
  const { a, b, r } = parts;
  const dSquared = Q.sub(Q.mul(a, a), Q.mul(Q.mul(b, b), Q.rat(r)));
  if (Q.isNegative(dSquared) || Q.isNegative(a)) return sqrt(s);
  const d = asRational(sqrt(fromRational(dSquared)));
  if (d === null) return sqrt(s);
  const half = fromRational(Q.rat(1, 2));
  const first = sqrt(mul(half, add(fromRational(a), fromRational(d))));
  const second = sqrt(mul(half, sub(fromRational(a), fromRational(d))));
  return add(first, Q.isNegative(b) ? neg(second) : second);
}
