/**
 * The one printing driver: walks a ScalarLayout and asks a PrintStyle (infix, text or LaTeX) for
 * the pieces, so the three printers cannot disagree on order or grouping.
 */
import type { Atom, Polynomial, Scalar } from '../scalar/types';
import type { Part, ScalarLayout, TermLayout } from '../scalar/layout';
import { layoutPolynomial, layoutScalar } from '../scalar/layout';

export interface PrintOptions {
  /**
   * 'degrees' prints the angle of a trig atom that is a rational multiple of π in degrees,
   * cos(22.5°) (text and LaTeX only; infix is for machines and always uses radians). Default
   * 'radians'.
   */
  readonly angles?: 'radians' | 'degrees';
  /** decimal separator of degree values, '.' (default) or ',' */
  readonly decimalSeparator?: string;
}

export interface PrintStyle {
  readonly plus: string;
  readonly minus: string;
  readonly unaryMinus: string;
  number(n: bigint): string;
  radical(r: bigint): string;
  /** an atom raised to exp ≥ 1; `printer` prints nested scalars (trig args) and polynomials */
  atom(a: Atom, exp: number, printer: Printer): string;
  /** the text between two parts of a product */
  join(left: Part, right: Part): string;
  /** num over den; numIsSum: num has several terms; denIsCompound: den has several terms or factors */
  fraction(num: string, den: string, numIsSum: boolean, denIsCompound: boolean): string;
}

export interface Printer {
  readonly options: PrintOptions;
  scalar(s: Scalar): string;
  polynomial(p: Polynomial): string;
  layout(l: ScalarLayout): string;
}

export function makePrinter(style: PrintStyle, options: PrintOptions): Printer {
  const printer: Printer = {
    options,
    scalar: (s) => printLayout(layoutScalar(s)),
    polynomial: (p) => printLayout(layoutPolynomial(p)),
    layout: (l) => printLayout(l),
  };

  function product(parts: readonly Part[]): string {
    let out = '';
    parts.forEach((p, i) => {
      if (i > 0) out += style.join(parts[i - 1]!, p);
      out +=
        p.kind === 'number'
          ? style.number(p.value)
          : p.kind === 'radical'
            ? style.radical(p.value)
            : style.atom(p.atom, p.exp, printer);
    });
    return out;
  }

  function termBody(t: TermLayout): string {
    const up = t.up.length === 0 ? style.number(1n) : product(t.up);
    if (t.down.length === 0) return up;
    return style.fraction(up, product(t.down), false, t.down.length > 1);
  }

  function sum(terms: readonly TermLayout[]): string {
    if (terms.length === 0) return style.number(0n);
    return terms
      .map(
        (t, i) =>
          (i === 0 ? (t.negative ? style.unaryMinus : '') : t.negative ? style.minus : style.plus) +
          termBody(t),
      )
      .join('');
  }

  function printLayout(l: ScalarLayout): string {
    if (l.kind === 'sum') {
      const body = sum(l.terms);
      return l.over === 1n ? body : style.fraction(body, style.number(l.over), l.terms.length > 1, false);
    }
    return style.fraction(sum(l.num), sum(l.den), l.num.length > 1, l.den.length > 1);
  }

  return printer;
}

/** A layout that is one bare symbol (no coefficient, sign, power or denominator). */
export function isBareSymbol(l: ScalarLayout): boolean {
  if (l.kind !== 'sum' || l.over !== 1n || l.terms.length !== 1) return false;
  const t = l.terms[0]!;
  const p = t.up[0];
  return (
    !t.negative &&
    t.down.length === 0 &&
    t.up.length === 1 &&
    p?.kind === 'atom' &&
    p.atom.kind === 'symbol' &&
    p.exp === 1
  );
}

/** Parts written right after a coefficient without a multiplication sign: 2√3, 2a, 2π, 2√(a+b). */
export function juxtaposesAfterNumber(p: Part): boolean {
  return p.kind === 'radical' || (p.kind === 'atom' && p.atom.kind !== 'trig');
}
