// The size of a power before it is expanded. (t₁ + … + t_k)ⁿ has at most C(n + k − 1, k − 1)
// terms (one per multiset of n of the k monomials), and no coefficient larger than (Σ|cᵢ|)ⁿ. Both
// are cheap to compute from the base, so an expansion that would take the engine seconds and print
// hundreds of kilobytes is refused with a message before any of the work is done.
import type { Polynomial, Scalar } from '../../algebra';

export interface ExpansionEstimate {
  /** Upper bound of the terms of the expanded numerator and denominator together. */
  readonly terms: number;
  /** Upper bound of the decimal digits of one coefficient. */
  readonly digits: number;
  /** Rough length of the printed expansion, in characters. */
  readonly chars: number;
}

/** C(n + k − 1, k − 1) as a float (Infinity when huge), the number of multisets of size n from k. */
export function multisets(k: number, n: number): number {
  if (k <= 1 || n === 0) return 1;
  let c = 1;
  for (let i = 1; i < k; i++) c = (c * (n + i)) / i;
  return Math.round(c);
}

const log10 = (x: bigint): number => {
  const s = (x < 0n ? -x : x).toString();
  // the leading 15 digits are exact enough for an estimate of digits
  return s.length - 15 > 0 ? s.length - 15 + Math.log10(Number(s.slice(0, 15))) : Math.log10(Number(s));
};

/**
 * The polynomials' distinct monomials (radicals aside: √2·√2 is 2, they do not multiply out), and
 * the printed length of their atoms, longest first: cos(…) of a long sum prints that sum each time.
 */
function monomials(polys: readonly Polynomial[]): { count: number; atomChars: number[] } {
  const seen = new Set<string>();
  const atoms = new Map<number, number>();
  for (const poly of polys)
    for (const term of poly) {
      seen.add(term.factors.map((f) => `${f.atom.id}^${f.exp}`).join(','));
      // a letter with its exponent takes a few characters; a longer atom its key's length
      for (const f of term.factors) atoms.set(f.atom.id, Math.max(5, f.atom.key.length));
    }
  return { count: seen.size, atomChars: [...atoms.values()].sort((a, b) => b - a) };
}

/**
 * Decimal digits of the largest coefficient of (Σ cᵢ)ⁿ, from the bound
 * n·log10(Σ|numerators|·√radicals) + n·log10(max denominator): a number below 10^x has at most
 * ⌊x⌋ + 1 digits (10 itself has two), with a little slack for rounding in the logarithms.
 */
function coefficientDigits(polys: readonly Polynomial[], n: number): number {
  let sum = 0;
  let den = 0;
  for (const poly of polys)
    for (const { coef, radical } of poly) {
      sum += 10 ** Math.min(300, log10(coef.num)) * Math.sqrt(Number(radical));
      den = Math.max(den, log10(coef.den));
    }
  return Math.floor(n * (Math.log10(Math.max(1, sum)) + den) + 1e-9) + 1;
}

function estimatePart(polys: readonly Polynomial[], n: number): ExpansionEstimate {
  const { count, atomChars } = monomials(polys);
  const terms = multisets(count, n) * polys.length;
  const digits = coefficientDigits(polys, n);
  // a printed monomial: at most n of the atoms (the longest, to be safe), and the sign between terms
  const monomial = atomChars.slice(0, n).reduce((sum, chars) => sum + chars, 0) + 3;
  return { terms, digits, chars: terms * (digits + monomial) };
}

/** The estimated size of the components of vⁿ, for the components (scalars) of v. */
export function estimatePower(components: readonly Scalar[], n: number): ExpansionEstimate {
  const nums = estimatePart(
    components.map((c) => c.num).filter((p) => p.length > 0),
    n,
  );
  const dens = components.some((c) => c.den.length > 1)
    ? estimatePart(
        components.map((c) => c.den),
        n,
      )
    : { terms: 0, digits: 0, chars: 0 };
  return {
    terms: nums.terms + dens.terms,
    digits: Math.max(nums.digits, dens.digits),
    chars: nums.chars + dens.chars,
  };
}
