// Small constructors for Display trees in the renderer tests.
import type { Scalar } from '../../src/algebra';
import { int, ratio } from '../../src/algebra';
import type { Display, Unit } from '../../src/symbolic/display/display';

export const e = (v: Scalar | number): Display => ({
  type: 'exact',
  value: typeof v === 'number' ? int(v) : v,
});
export const half = (n: number): Display => e(ratio(n, 2));
export const n = (name: string): Display => ({ type: 'name', name });
export const u = (name: Unit): Display => ({ type: 'unit', name });
export const sum = (...terms: Display[]): Display => ({ type: 'sum', terms });
export const neg = (arg: Display): Display => ({ type: 'neg', arg });
export const prod = (...factors: Display[]): Display => ({ type: 'product', factors, explicit: false });
export const dotProd = (...factors: Display[]): Display => ({ type: 'product', factors, explicit: true });
export const frac = (num: Display, den: Display): Display => ({ type: 'fraction', num, den });
export const pow = (base: Display, exponent: Display | number): Display => ({
  type: 'power',
  base,
  exponent: typeof exponent === 'number' ? e(exponent) : exponent,
});
export const deg = (arg: Display | number): Display => ({
  type: 'degrees',
  arg: typeof arg === 'number' ? e(arg) : arg,
});
export const conj = (arg: Display): Display => ({ type: 'conjugate', arg });
export const norm = (arg: Display): Display => ({ type: 'norm', arg });
export const sqrt = (arg: Display): Display => ({ type: 'sqrt', arg });
export const call = (name: string, ...args: Display[]): Display => ({ type: 'call', name, args });
export const group = (arg: Display): Display => ({ type: 'group', arg });
export const quat = (s: Display, x: Display, y: Display, z: Display): Display => ({
  type: 'quaternion',
  s,
  x,
  y,
  z,
});
export const vec = (...items: Display[]): Display => ({ type: 'vector', items });
export const mat = (...rows: Display[][]): Display => ({ type: 'matrix', rows });
export const pair = (scalar: Display, vector: Display): Display => ({ type: 'pair', scalar, vector });
export const dot = (left: Display, right: Display): Display => ({ type: 'dot', left, right });
export const cross = (left: Display, right: Display): Display => ({ type: 'cross', left, right });
export const rel = (left: Display, op: '=' | '≠' | '≈', right: Display): Display => ({
  type: 'relation',
  op,
  left,
  right,
});
export const mark = (id: string, arg: Display): Display => ({ type: 'mark', id, arg });
