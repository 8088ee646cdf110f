/**
 * arccos, exp and ln of exact scalars, for the polar form (θ = arccos(s/‖q‖), paper §3.1), the
 * quaternion exp and log, and slerp. Exact where the value is known, else an atom:
 * - arccos(cos(k·15°)) = k·15° for the table values (arccos(√3/2) = π/6), arccos(±cos(qπ)) for a
 *   reduced trig atom (arccos(−cos(π/8)) = π − π/8), since arccos takes values in [0, π], and
 *   arccos(±cos u) for any u without free symbols whose value lies in (0, π) (arccos(cos 2) = 2);
 * - exp(0) = 1, exp(ln u) = u; ln(1) = 0, ln(exp u) = u;
 * - arguments outside the real domain (|x| > 1 for arccos, x ≤ 0 for ln) throw 'out-of-domain'
 *   when that is decidable (no free symbol).
 * cos and sin of arccos(x) are simplified in trig.ts: cos(arccos x) = x, sin(arccos x) = √(1 − x²).
 */
import type { Scalar, TrigFunction } from './scalar/types';
import * as Q from './number/rational';
import { AlgebraError } from './number/errors';
import { trigAtom } from './scalar/atom';
import { makeTerm } from './scalar/polynomial';
import { polynomialScalar } from './scalar/fraction';
import {
  ONE,
  PI,
  ZERO,
  asRational,
  equals,
  freeSymbols,
  isOne,
  isZero,
  mul,
  ratio,
  sub,
} from './scalar/scalar';
import { cos } from './scalar/trig';
import { toNumber } from './scalar/numeric';
import { toText } from './print/text';

function atom(fn: TrigFunction, arg: Scalar): Scalar {
  return polynomialScalar([makeTerm(Q.R_ONE, 1n, [{ atom: trigAtom(fn, arg), exp: 1 }])]);
}

/** The argument u when s is exactly ±fn(u) (one term, coefficient ±1), with the sign. */
function singleAtom(s: Scalar, fn: TrigFunction): { arg: Scalar; negative: boolean } | null {
  if (s.den.length !== 1 || s.num.length !== 1) return null;
  const t = s.num[0]!;
  const f = t.factors[0];
  if (t.radical !== 1n || t.factors.length !== 1 || f === undefined || f.exp !== 1) return null;
  if (f.atom.kind !== 'trig' || f.atom.fn !== fn) return null;
  if (Q.isOne(t.coef)) return { arg: f.atom.arg, negative: false };
  if (Q.isOne(Q.neg(t.coef))) return { arg: f.atom.arg, negative: true };
  return null;
}

const TWELFTHS: readonly { angle: Scalar; cosine: Scalar }[] = Array.from({ length: 13 }, (_, k) => {
  const angle = mul(ratio(k, 12), PI);
  return { angle, cosine: cos(angle) };
});

/** arccos x in [0, π] (radians). */
export function arccos(x: Scalar): Scalar {
  for (const { angle, cosine } of TWELFTHS) if (equals(x, cosine)) return angle;
  const reduced = singleAtom(x, 'cos');
  const q = reduced === null ? null : asPiMultipleOf(reduced.arg);
  if (reduced !== null && q !== null) return reduced.negative ? sub(PI, reduced.arg) : reduced.arg;
  if (reduced !== null && inUpperHalfTurn(reduced.arg))
    return reduced.negative ? sub(PI, reduced.arg) : reduced.arg;
  const v = toNumber(x);
  if (v !== null && Math.abs(v) > 1 + 1e-12)
    throw new AlgebraError('out-of-domain', { fn: 'arccos', value: toText(x) });
  return atom('arccos', x);
}

/**
 * u is known to lie in [0, π]: no free symbols and a decimal value inside (with a margin far above
 * the rounding error), so arccos(cos u) = u and arccos(−cos u) = π − u (log(exp(2i)) = 2i).
 */
function inUpperHalfTurn(u: Scalar): boolean {
  if (freeSymbols(u).size > 0) return false;
  const v = toNumber(u);
  return v !== null && v > 1e-9 && v < Math.PI - 1e-9;
}

/** The argument is q·π with 0 ≤ q ≤ 1/2 (how trig.ts stores reduced atoms). */
function asPiMultipleOf(arg: Scalar): Q.Rational | null {
  if (arg.den.length !== 1 || arg.num.length !== 1) return null;
  const t = arg.num[0]!;
  const f = t.factors[0];
  if (t.radical !== 1n || t.factors.length !== 1 || f === undefined || f.atom.kind !== 'pi' || f.exp !== 1)
    return null;
  return Q.isNegative(t.coef) || Q.compare(t.coef, Q.R_ONE) > 0 ? null : t.coef;
}

/** eˣ. */
export function exp(x: Scalar): Scalar {
  if (isZero(x)) return ONE;
  const inner = singleAtom(x, 'ln');
  if (inner !== null && !inner.negative) return inner.arg;
  return atom('exp', x);
}

/** ln x for x > 0. */
export function ln(x: Scalar): Scalar {
  if (isOne(x)) return ZERO;
  const r = asRational(x);
  const nonPositive = r !== null ? Q.isNegative(r) || Q.isZero(r) : (toNumber(x) ?? 1) <= 0;
  if (nonPositive) throw new AlgebraError('out-of-domain', { fn: 'ln', value: toText(x) });
  const inner = singleAtom(x, 'exp');
  if (inner !== null && !inner.negative) return inner.arg;
  return atom('ln', x);
}
