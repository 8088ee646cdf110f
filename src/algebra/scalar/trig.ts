/**
 * cos, sin, tan of exact angles (radians; `fromDegrees` converts).
 *
 * Exact values for every multiple of π/12 (15°), from the first-quadrant table below and the
 * symmetries cos(−x) = cos x, cos(2π − x) = cos x, cos(π − x) = −cos x, sin x = cos(π/2 − x),
 * tan x = sin x / cos x. The table: cos 30° = √3/2, cos 45° = √2/2, cos 60° = 1/2 (right triangles),
 * and cos 15° = √((1 + cos 30°)/2) = √((2 + √3)/4) = (√6 + √2)/4 because ((√6 + √2)/4)² =
 * (8 + 2√12)/16 = (2 + √3)/4 (half-angle formula); cos 75° = sin 15° = (√6 − √2)/4 likewise.
 *
 * Other rational multiples of π stay atoms, reduced to an angle in [0, π/2] by the same symmetries
 * (cos(7π/8) = −cos(π/8)); other angles stay atoms with the sign of the angle normalized so that its
 * leading coefficient is positive: cos(−θ) = cos θ, sin(−θ) = −sin θ, tan(−θ) = −tan θ.
 */
import type { AngleFunction, Scalar, TrigFunction } from './types';
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';
import { AlgebraError } from '../number/errors';
import { trigAtom } from './atom';
import { makeTerm } from './polynomial';
import { polynomialScalar } from './fraction';
import {
  PI,
  ZERO,
  ONE,
  add,
  div,
  fromRational,
  isNegativeLeading,
  isRational as isRationalScalar,
  isZero,
  mul,
  neg,
  ratio,
  sub,
} from './scalar';
import { sqrt, sqrtOf, squareRootUpToSign } from './sqrt';

export function isAngleFunction(fn: TrigFunction): fn is AngleFunction {
  return fn === 'cos' || fn === 'sin' || fn === 'tan';
}

/** cos(k·15°) for k = 0 … 6. */
const COS_FIRST_QUADRANT: readonly Scalar[] = [
  ONE,
  mul(ratio(1, 4), add(sqrtOf(6), sqrtOf(2))),
  mul(ratio(1, 2), sqrtOf(3)),
  mul(ratio(1, 2), sqrtOf(2)),
  ratio(1, 2),
  mul(ratio(1, 4), add(sqrtOf(6), neg(sqrtOf(2)))),
  ZERO,
];

/** cos(k·π/12) for any integer k. */
function cosOfTwelfths(k: number): Scalar {
  let m = ((k % 24) + 24) % 24; // cos has period 2π = 24 twelfths
  if (m > 12) m = 24 - m; // cos(2π − x) = cos x
  return m > 6 ? neg(COS_FIRST_QUADRANT[12 - m]!) : COS_FIRST_QUADRANT[m]!; // cos(π − x) = −cos x
}

/** The rational q with angle = q·π, or null (0 counts as 0·π). */
export function asPiMultiple(angle: Scalar): Rational | null {
  if (isZero(angle)) return Q.R_ZERO;
  if (angle.den.length !== 1 || angle.num.length !== 1) return null;
  const t = angle.num[0]!;
  const f = t.factors[0];
  if (t.radical !== 1n || t.factors.length !== 1 || f === undefined || f.atom.kind !== 'pi' || f.exp !== 1)
    return null;
  return t.coef;
}

function piTimes(q: Rational): Scalar {
  return mul(fromRational(q), PI);
}

function atomScalar(fn: TrigFunction, arg: Scalar, negative: boolean): Scalar {
  const s = polynomialScalar([
    makeTerm(negative ? Q.neg(Q.R_ONE) : Q.R_ONE, 1n, [{ atom: trigAtom(fn, arg), exp: 1 }]),
  ]);
  return s;
}

const TWO = Q.rat(2);
const HALF = Q.rat(1, 2);

/** fn(q·π) for q not a multiple of 1/12: an atom at an angle reduced into [0, π/2]. */
function reducedAtom(fn: TrigFunction, q: Rational): Scalar {
  let negative = false;
  if (fn === 'tan') {
    q = Q.mod(q, Q.R_ONE); // period π
    if (Q.compare(q, HALF) > 0) [q, negative] = [Q.sub(Q.R_ONE, q), true]; // tan(π − x) = −tan x
  } else {
    q = Q.mod(q, TWO); // period 2π
    if (fn === 'cos') {
      if (Q.compare(q, Q.R_ONE) > 0) q = Q.sub(TWO, q); // cos(2π − x) = cos x
      if (Q.compare(q, HALF) > 0) [q, negative] = [Q.sub(Q.R_ONE, q), true]; // cos(π − x) = −cos x
    } else {
      if (Q.compare(q, Q.R_ONE) > 0) [q, negative] = [Q.sub(q, Q.R_ONE), true]; // sin(x + π) = −sin x
      if (Q.compare(q, HALF) > 0) q = Q.sub(Q.R_ONE, q); // sin(π − x) = sin x
    }
  }
  return atomScalar(fn, piTimes(q), negative);
}

/**
 * The argument x when `angle` is exactly arccos(x) (one term, coefficient 1), else null: then
 * cos(arccos x) = x, and sin(arccos x) = √(1 − x²) (arccos takes values in [0, π], where sin ≥ 0)
 * when 1 − x² is a rational number (√(8/9) = 2√2/3); otherwise sin(arccos x) stays an atom, since a
 * root of a polynomial in a denominator is costly to rationalize (slerp divides by sin Ω).
 */
function arccosArgument(angle: Scalar): Scalar | null {
  if (angle.den.length !== 1 || angle.num.length !== 1) return null;
  const t = angle.num[0]!;
  const f = t.factors[0];
  if (!Q.isOne(t.coef) || t.radical !== 1n || t.factors.length !== 1 || f === undefined || f.exp !== 1)
    return null;
  return f.atom.kind === 'trig' && f.atom.fn === 'arccos' ? f.atom.arg : null;
}

function trig(fn: AngleFunction, angle: Scalar): Scalar {
  const x = arccosArgument(angle);
  if (x !== null && (fn === 'cos' || isRationalScalar(sub(ONE, mul(x, x))))) {
    const sine = sqrt(sub(ONE, mul(x, x)));
    if (fn === 'cos') return x;
    if (fn === 'sin') return sine;
    if (isZero(x)) throw new AlgebraError('tan-undefined', { angle: '90°' });
    return div(sine, x);
  }
  const q = asPiMultiple(angle);
  if (q !== null) {
    const twelfths = Q.mul(q, Q.rat(12));
    if (Q.isInteger(twelfths)) {
      const k = Number(twelfths.num % 24n);
      if (fn === 'cos') return cosOfTwelfths(k);
      if (fn === 'sin') return cosOfTwelfths(6 - k); // sin x = cos(π/2 − x)
      const c = cosOfTwelfths(k);
      if (isZero(c))
        throw new AlgebraError('tan-undefined', { angle: `${Q.toString(Q.mul(q, Q.rat(180)))}°` });
      return div(cosOfTwelfths(6 - k), c);
    }
    return reducedAtom(fn, q);
  }
  const unsigned = fn === 'cos' ? rootOfSquareAngle(angle) : null;
  if (unsigned !== null) return cos(unsigned); // cos(c·√(L²)) = cos(c·|L|) = cos(c·L), cos is even
  const shifted = shiftedAngle(fn, angle);
  if (shifted !== null) return shifted;
  if (isNegativeLeading(angle)) {
    const positive = neg(angle);
    return atomScalar(fn, positive, fn !== 'cos'); // cos is even, sin and tan are odd
  }
  return atomScalar(fn, angle, false);
}

/**
 * The normal form of an angle x + qπ with a non-constant part x and a rational q ≠ 0: q = r + k/2
 * with r in (−¼, ¼]; fn(u + kπ/2) for u = x + rπ by cos(u + π/2) = −sin u, sin(u + π/2) = cos u and
 * tan(u + π/2) = −1/tan u (applied k times), and where r is a multiple of 1/12 (15°) the exact
 * cos u = cos x cos rπ − sin x sin rπ, sin u = sin x cos rπ + cos x sin rπ. So cos(θ + π) = −cos θ,
 * sin(π/2 − θ) = cos θ, cos(θ + 95°) = −sin(θ + 5°), cos(θ + 60°) = cos θ/2 − (√3/2) sin θ: one value
 * has one form, whichever way its angle was reached. Null when there is nothing to rewrite.
 */
function shiftedAngle(fn: AngleFunction, angle: Scalar): Scalar | null {
  if (angle.den.length !== 1) return null;
  const piTerms = angle.num.filter((t) => asPiMultiple(polynomialScalar([t])) !== null);
  if (piTerms.length !== 1 || piTerms.length === angle.num.length) return null;
  const q = piTerms[0]!.coef;
  const k = -Q.floor(Q.neg(Q.sub(Q.mul(q, TWO), HALF))); // ⌈2q − ½⌉
  const r = Q.sub(q, Q.mul(Q.rat(k), HALF));
  const x = sub(angle, piTimes(q));
  const exactOffset = !Q.isZero(r) && Q.isInteger(Q.mul(r, Q.rat(12)));
  if (k === 0n && !exactOffset) return null;
  let c: Scalar;
  let s: Scalar;
  if (exactOffset) {
    const [cr, sr] = [cos(piTimes(r)), sin(piTimes(r))];
    c = sub(mul(cos(x), cr), mul(sin(x), sr));
    s = add(mul(sin(x), cr), mul(cos(x), sr));
  } else [c, s] = [cos(add(x, piTimes(r))), sin(add(x, piTimes(r)))]; // r = 0 or an atom's angle
  const quarters = Number(((k % 4n) + 4n) % 4n);
  if (fn === 'tan') {
    if (quarters % 2 === 1) return neg(div(c, s));
    return exactOffset ? div(s, c) : tan(add(x, piTimes(r)));
  }
  const [cosPart, sinPart] = [
    [c, s],
    [neg(s), c],
    [neg(c), neg(s)],
    [s, neg(c)],
  ][quarters]!;
  return fn === 'cos' ? cosPart! : sinPart!;
}

/** c·L for an angle c·√u (one term) whose radicand u is a square L², else null. */
function rootOfSquareAngle(angle: Scalar): Scalar | null {
  if (angle.den.length !== 1 || angle.num.length !== 1) return null;
  const t = angle.num[0]!;
  const f = t.factors[0];
  if (t.radical !== 1n || t.factors.length !== 1 || f === undefined || f.atom.kind !== 'sqrt') return null;
  const root = squareRootUpToSign(polynomialScalar(f.atom.radicand));
  return root === null ? null : mul(fromRational(t.coef), root);
}

/** cos of an angle in radians. */
export function cos(angle: Scalar): Scalar {
  return trig('cos', angle);
}

/** sin of an angle in radians. */
export function sin(angle: Scalar): Scalar {
  return trig('sin', angle);
}

/** tan of an angle in radians; throws 'tan-undefined' at odd multiples of π/2. */
export function tan(angle: Scalar): Scalar {
  return trig('tan', angle);
}

const PI_OVER_180 = mul(ratio(1, 180), PI);

/** Degrees to radians: d·π/180. */
export function fromDegrees(degrees: Scalar): Scalar {
  return mul(degrees, PI_OVER_180);
}

/** The angle in degrees when it is a rational multiple of π (π/8 → 45/2), else null. */
export function toDegreesIfNice(angle: Scalar): Rational | null {
  const q = asPiMultiple(angle);
  return q === null ? null : Q.mul(q, Q.rat(180));
}
