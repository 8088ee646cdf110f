/**
 * The Pythagorean identity sin²u + cos²u = 1, applied where it makes a scalar shorter. For each
 * angle u that occurs squared, both rewrites sin²ᵏ⁺ʳu → (1 − cos²u)ᵏ·sinʳu and
 * cos²ᵏ⁺ʳu → (1 − sin²u)ᵏ·cosʳu are tried on the whole scalar; the one with the fewest terms is kept,
 * and on a tie the scalar is left as it was (so the result is never longer than the input).
 */
import type { Polynomial, Scalar, Term, TrigAtom } from './types';
import { trigAtom } from './atom';
import { AlgebraError } from '../number/errors';
import { makeTerm } from './polynomial';
import { polynomialScalar, fraction } from './fraction';
import { ONE, mul, pow, sub, sum, termCount } from './scalar';
import { scalarKey } from './keys';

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

/** A rewrite that hits a limit (too many terms) is simply not taken. */
function tryRewrite(s: Scalar, from: TrigAtom, to: TrigAtom): Scalar | null {
  try {
    return rewrite(s, from, to);
  } catch (e) {
    if (e instanceof AlgebraError) return null;
    throw e;
  }
}

/** s with sin²u + cos²u = 1 applied where it reduces the number of terms. */
export function simplifyTrig(s: Scalar): Scalar {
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
        const candidate = tryRewrite(best, from, to);
        if (candidate !== null && termCount(candidate) < termCount(best)) best = candidate;
      }
    }
    if (best === before) break;
  }
  return best;
}
