/**
 * The trig normal form used wherever the engine simplifies: of the scalar as it is, its
 * product-to-sum form (trig-linear.ts: cos a cos b − sin a sin b = cos(a + b), cos² − sin² = cos 2θ,
 * powers by de Moivre, exact at multiples of 15°) and its Pythagorean rewrites (sin²u + cos²u = 1),
 * the one with the fewest terms is kept, on a tie the one with the lower total power of cos and sin
 * (sin θ cos θ → sin(2θ)/2), and on a further tie the scalar as it was; an exact form (no cos or sin
 * left: 2 cos 7.5° sin 7.5° = (√6 − √2)/4) is taken unless it has more than 2n + 2 terms for n. The Pythagorean rewrites: for each angle u that occurs squared, both
 * sin²ᵏ⁺ʳu → (1 − cos²u)ᵏ·sinʳu and cos²ᵏ⁺ʳu → (1 − sin²u)ᵏ·cosʳu are tried on the whole scalar.
 * Every candidate is an identity, so the value never changes; a candidate that hits a limit (too
 * many terms) is simply not taken.
 */
import type { Polynomial, Scalar, Term, TrigAtom } from './types';
import { trigAtom } from './atom';
import { AlgebraError } from '../number/errors';
import { makeTerm } from './polynomial';
import { polynomialScalar, fraction } from './fraction';
import { ONE, mul, pow, sub, sum, termCount } from './scalar';
import { scalarKey } from './keys';
import { hasTrigProduct, linearize, trigWeight } from './trig-linear';

function squaredTrigArgs(s: Scalar): Scalar[] {
  const args = new Map<string, Scalar>();
  for (const p of [s.num, s.den])
    for (const t of p)
      for (const f of t.factors)
        if (f.atom.kind === 'trig' && (f.atom.fn === 'sin' || f.atom.fn === 'cos') && f.exp >= 2)
          args.set(scalarKey(f.atom.arg), f.atom.arg);
  return [...args.entries()].sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)).map(([, arg]) => arg);
}

function atomPower(atom: TrigAtom, exp: number): Scalar {
  return exp === 0 ? ONE : polynomialScalar([makeTerm({ num: 1n, den: 1n }, 1n, [{ atom, exp }])]);
}

/** Replaces from²ᵏ⁺ʳ by (1 − to²)ᵏ·fromʳ in every term of p. */
function rewritePoly(p: Polynomial, from: TrigAtom, to: TrigAtom): Scalar {
  const oneMinusToSquared = sub(ONE, atomPower(to, 2));
  return sum(
    p.map((t: Term) => {
      const f = t.factors.find((g) => g.atom === from);
      if (f === undefined || f.exp < 2) return polynomialScalar([t]);
      const rest = makeTerm(
        t.coef,
        t.radical,
        t.factors.filter((g) => g.atom !== from),
      );
      const k = Math.floor(f.exp / 2);
      return mul(mul(polynomialScalar([rest]), atomPower(from, f.exp % 2)), pow(oneMinusToSquared, k));
    }),
  );
}

function rewrite(s: Scalar, from: TrigAtom, to: TrigAtom): Scalar {
  const num = rewritePoly(s.num, from, to);
  if (s.den.length === 1) return num;
  const den = rewritePoly(s.den, from, to);
  return mul(num, fraction(den.den, den.num));
}

/** A rewrite that hits a limit (too many terms, a huge exponent) is simply not taken. */
function attempt(f: () => Scalar): Scalar | null {
  try {
    return f();
  } catch (e) {
    if (e instanceof AlgebraError) return null;
    throw e;
  }
}

/** Fewer terms, then a lower total power of cos and sin. */
function shorter(a: Scalar, b: Scalar): boolean {
  const ta = termCount(a);
  const tb = termCount(b);
  return ta < tb || (ta === tb && trigWeight(a) < trigWeight(b));
}

/** s with sin²u + cos²u = 1 applied where it reduces the number of terms. */
function pythagorean(s: Scalar): Scalar {
  let best = s;
  for (let pass = 0; pass < 3; pass++) {
    const before = best;
    for (const arg of squaredTrigArgs(best)) {
      const sinAtom = trigAtom('sin', arg);
      const cosAtom = trigAtom('cos', arg);
      for (const [from, to] of [
        [sinAtom, cosAtom],
        [cosAtom, sinAtom],
      ] as const) {
        const candidate = attempt(() => rewrite(best, from, to));
        if (candidate !== null && termCount(candidate) < termCount(best)) best = candidate;
      }
    }
    if (best === before) break;
  }
  return best;
}

/**
 * a is the better form: an exact form (no cos or sin left) beats one with trig atoms unless it is
 * much longer (2 cos 7.5° sin 7.5° = sin 15° = (√6 − √2)/4), otherwise the shorter one wins.
 */
function better(a: Scalar, b: Scalar): boolean {
  const exactA = trigWeight(a) === 0;
  const exactB = trigWeight(b) === 0;
  if (exactA && !exactB && termCount(a) <= 2 * termCount(b) + 2) return true;
  if (exactB && !exactA && termCount(b) <= 2 * termCount(a) + 2) return false;
  return shorter(a, b);
}

/** s in the trig normal form described above; s itself when no form is better. */
export function simplifyTrig(s: Scalar): Scalar {
  if (!hasTrigProduct(s)) return s;
  let best = pythagorean(s);
  const linear = attempt(() => linearize(s));
  if (linear !== null && better(linear, best)) best = linear;
  return better(best, s) ? best : s;
}
