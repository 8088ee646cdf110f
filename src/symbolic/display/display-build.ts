// Small constructors for Display nodes, so derivations read like the working they show.
import type { Scalar } from '../../algebra';
import { ONE, int, isNegativeLeading, isOne, isZero, neg as negScalar } from '../../algebra';
import type { Display, Unit } from './display';

/** 1, i, j, k: the basis a quaternion is a sum over. */
export type { Basis } from '../evaluate/hamilton';
import type { Basis } from '../evaluate/hamilton';
export const BASIS: readonly Basis[] = ['1', 'i', 'j', 'k'];

export const exact = (value: Scalar): Display => ({ type: 'exact', value });
export const unit = (name: Unit): Display => ({ type: 'unit', name });
export const nameD = (name: string): Display => ({ type: 'name', name });
export const negD = (arg: Display): Display => ({ type: 'neg', arg });
export const groupD = (arg: Display): Display => ({ type: 'group', arg });
export const mark = (id: string, arg: Display): Display => ({ type: 'mark', id, arg });
export const dotD = (left: Display, right: Display): Display => ({ type: 'dot', left, right });
export const crossD = (left: Display, right: Display): Display => ({ type: 'cross', left, right });
export const normD = (arg: Display): Display => ({ type: 'norm', arg });
export const sqrtD = (arg: Display): Display => ({ type: 'sqrt', arg });
export const conjD = (arg: Display): Display => ({ type: 'conjugate', arg });
export const callD = (name: string, args: readonly Display[]): Display => ({ type: 'call', name, args });
export const fracD = (num: Display, den: Display): Display => ({ type: 'fraction', num, den });
export const powD = (base: Display, exponent: number | Display): Display => ({
  type: 'power',
  base,
  exponent: typeof exponent === 'number' ? { type: 'exact', value: intScalar(exponent) } : exponent,
});
export const vecD = (items: readonly Display[]): Display => ({ type: 'vector', items });
export const matD = (rows: readonly (readonly Display[])[]): Display => ({ type: 'matrix', rows });
export const quatD = (s: Display, x: Display, y: Display, z: Display): Display => ({
  type: 'quaternion',
  s,
  x,
  y,
  z,
});
export const rel = (left: Display, op: '=' | '≠' | '≈', right: Display): Display => ({
  type: 'relation',
  op,
  left,
  right,
});

export function sumD(terms: readonly Display[]): Display {
  if (terms.length === 0) return exact(intScalar(0));
  if (terms.length === 1) return terms[0]!;
  return { type: 'sum', terms };
}

/** A product; one factor is itself, none is 1. */
export function productD(factors: readonly Display[], explicit = true): Display {
  if (factors.length === 0) return exact(ONE);
  if (factors.length === 1) return factors[0]!;
  return { type: 'product', factors, explicit };
}

function intScalar(n: number): Scalar {
  return int(n);
}

/** A scalar as a term of a sum: a leading minus becomes a `neg` (so a sum prints "a − b", not "a + −b"). */
export function signed(value: Scalar): Display {
  return isNegativeLeading(value) ? negD(exact(negScalar(value))) : exact(value);
}

/**
 * c·u as a term of a sum: `j` for 1·j, `−k` for −1·k, `0i` for a zero coefficient (kept visible
 * where a step shows it, as the paper writes 1 + 0i + j + k), `(a + b)i` for a sum.
 */
export function basisTerm(c: Scalar, u: Basis): Display {
  if (u === '1') return signed(c);
  if (isZero(c)) return productD([exact(c), unit(u)], false);
  if (isOne(c)) return unit(u);
  if (isNegativeLeading(c)) {
    const positive = negScalar(c);
    return negD(isOne(positive) ? unit(u) : productD([exact(positive), unit(u)], false));
  }
  return productD([exact(c), unit(u)], false);
}
