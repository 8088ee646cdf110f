/**
 * Decimal values of exact scalars: trig and sqrt atoms are evaluated with Math, so cos(π/8) has a
 * value; a free symbol anywhere makes the value unknown (null).
 */
import type { Atom, Polynomial, Scalar } from './types';
import * as Q from '../number/rational';

/** Values for free symbols, by name. */
export type SymbolValues = Readonly<Record<string, number>> | ReadonlyMap<string, number>;

function lookup(values: SymbolValues | undefined, name: string): number | null {
  if (values === undefined) return null;
  const v: unknown =
    values instanceof Map ? values.get(name) : (values as Readonly<Record<string, number>>)[name];
  return typeof v === 'number' ? v : null;
}

function atomValue(a: Atom, values: SymbolValues | undefined): number | null {
  switch (a.kind) {
    case 'symbol':
      return lookup(values, a.name);
    case 'pi':
      return Math.PI;
    case 'sqrt': {
      const v = polyValue(a.radicand, values);
      return v === null ? null : Math.sqrt(v);
    }
    case 'trig': {
      const v = toNumber(a.arg, values);
      if (v === null) return null;
      switch (a.fn) {
        case 'cos':
          return Math.cos(v);
        case 'sin':
          return Math.sin(v);
        case 'tan':
          return Math.tan(v);
        case 'arccos':
          return Math.acos(v);
        case 'exp':
          return Math.exp(v);
        case 'ln':
          return Math.log(v);
      }
    }
  }
}

function polyValue(p: Polynomial, values: SymbolValues | undefined): number | null {
  let total = 0;
  for (const t of p) {
    let v = Q.toNumber(t.coef);
    if (t.radical !== 1n) v *= Math.sqrt(Number(t.radical));
    for (const f of t.factors) {
      const a = atomValue(f.atom, values);
      if (a === null) return null;
      v *= a ** f.exp;
    }
    total += v;
  }
  return total;
}

/**
 * The decimal value, or null when a free symbol remains (one without a value in `values`).
 * @example toNumber(add(symbol('a'), int(1)), { a: 2 }) // 3
 */
export function toNumber(s: Scalar, values?: SymbolValues): number | null {
  const n = polyValue(s.num, values);
  if (n === null) return null;
  if (s.den.length === 1) return n;
  const d = polyValue(s.den, values);
  return d === null ? null : n / d;
}

export interface DecimalOptions {
  /** '.' (default) or ',' for German */
  readonly decimalSeparator?: string;
}

/**
 * The value rounded to `digits` decimal places with trailing zeros removed ('0.5', '1.732051', '2'),
 * or null when a free symbol remains. Rationals are rounded exactly (half away from zero).
 * @example toDecimal(sqrt(int(3)), 2, { decimalSeparator: ',' }) // '1,73'
 */
export function toDecimal(s: Scalar, digits = 6, options: DecimalOptions = {}): string | null {
  const places = Math.max(0, Math.min(100, Math.floor(digits)));
  let text: string;
  if (s.den.length === 1 && s.num.length <= 1 && (s.num[0] === undefined || isPlainConstant(s))) {
    text = roundRational(s.num[0]?.coef ?? Q.R_ZERO, places);
  } else {
    const v = toNumber(s);
    if (v === null) return null;
    if (!Number.isFinite(v)) return String(v);
    text = v.toFixed(places);
  }
  if (text.includes('.') && !text.includes('e')) text = text.replace(/\.?0+$/, '');
  if (/^-0*\.?0*$/.test(text)) text = text.slice(1);
  return text.replace('.', options.decimalSeparator ?? '.');
}

function isPlainConstant(s: Scalar): boolean {
  const t = s.num[0]!;
  return t.radical === 1n && t.factors.length === 0;
}

function roundRational(r: Q.Rational, places: number): string {
  const scale = 10n ** BigInt(places);
  const negative = r.num < 0n;
  const n = negative ? -r.num : r.num;
  const scaled = (2n * n * scale + r.den) / (2n * r.den);
  const digits = scaled.toString().padStart(places + 1, '0');
  const body = places === 0 ? digits : `${digits.slice(0, -places)}.${digits.slice(-places)}`;
  return negative && scaled !== 0n ? `-${body}` : body;
}
