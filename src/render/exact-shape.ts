/**
 * The printed shape of an exact scalar, read from its canonical data (see src/algebra/README.md:
 * a term prints as coefficient, root, then atoms π, symbols, sqrt atoms, trig atoms; negative
 * exponents and a coefficient's denominator go below a fraction bar). The renderers need it to
 * decide where a scalar needs parentheses inside a larger expression: `(a + b)i`, `(√3)²`.
 */
import type { Atom, Scalar, Term } from '../algebra';
import { rational as Q } from '../algebra';

export type ExactShape =
  /** 0 or a positive integer: 2 */
  | 'integer'
  /** one symbol or π to the first power: a, θ, π */
  | 'symbol'
  /** one symbol or π with an exponent: a² */
  | 'scripted'
  /** a root alone: √3, √(a² + b²) */
  | 'radical'
  /** a trig atom alone: cos θ, cos²(π/8) */
  | 'function'
  /** several factors side by side: 2√3, 2a, a·b */
  | 'juxtaposed'
  /** printed with a fraction bar: √3/2, (√6 + √2)/4, a/(a + b) */
  | 'over'
  /** several terms: a − b */
  | 'sum';

export interface ExactInfo {
  readonly shape: ExactShape;
  /** The printed text ends in a function argument without parentheses (cos θ), so a factor after it would be read as part of the argument. */
  readonly openRight: boolean;
  /** The one symbol, when the value is exactly one symbol (for LaTeX braces before a superscript). */
  readonly symbolName: string | null;
}

function isBareSymbolScalar(s: Scalar): boolean {
  const t = s.num[0];
  return (
    s.den.length === 1 &&
    s.num.length === 1 &&
    t !== undefined &&
    Q.isOne(t.coef) &&
    t.radical === 1n &&
    t.factors.length === 1 &&
    t.factors[0]!.atom.kind === 'symbol' &&
    t.factors[0]!.exp === 1
  );
}

function isBareTrig(a: Atom): boolean {
  return a.kind === 'trig' && isBareSymbolScalar(a.arg);
}

function singleTermInfo(t: Term): ExactInfo {
  const up = t.factors.filter((f) => f.exp > 0);
  const hasDown = t.coef.den !== 1n || t.factors.some((f) => f.exp < 0);
  const last = up[up.length - 1];
  const openRight = !hasDown && last !== undefined && isBareTrig(last.atom);
  if (hasDown) return { shape: 'over', openRight: false, symbolName: null };
  const absNum = t.coef.num < 0n ? -t.coef.num : t.coef.num;
  const numberPart = absNum !== 1n || (t.radical === 1n && up.length === 0) ? 1 : 0;
  const parts = numberPart + (t.radical !== 1n ? 1 : 0) + up.length;
  if (parts >= 2) return { shape: 'juxtaposed', openRight, symbolName: null };
  if (numberPart === 1) return { shape: 'integer', openRight: false, symbolName: null };
  if (t.radical !== 1n) return { shape: 'radical', openRight: false, symbolName: null };
  const f = up[0]!;
  switch (f.atom.kind) {
    case 'symbol':
      return f.exp === 1
        ? { shape: 'symbol', openRight: false, symbolName: f.atom.name }
        : { shape: 'scripted', openRight: false, symbolName: null };
    case 'pi':
      return { shape: f.exp === 1 ? 'symbol' : 'scripted', openRight: false, symbolName: null };
    case 'sqrt':
      return { shape: 'radical', openRight: false, symbolName: null };
    case 'trig':
      return { shape: 'function', openRight, symbolName: null };
  }
}

/** @example exactInfo(sqrtOf(3)).shape // 'radical' */
export function exactInfo(s: Scalar): ExactInfo {
  if (s.num.length === 0) return { shape: 'integer', openRight: false, symbolName: null };
  if (s.den.length > 1) return { shape: 'over', openRight: false, symbolName: null };
  if (s.num.length === 1) return singleTermInfo(s.num[0]!);
  // a sum whose coefficients share a denominator d > 1 is printed over d: (√6 + √2)/4
  const d = s.num[0]!.coef.den;
  const over = d > 1n && s.num.every((t) => t.coef.den === d);
  return { shape: over ? 'over' : 'sum', openRight: false, symbolName: null };
}
