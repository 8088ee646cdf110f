/**
 * Canonical keys: text that two values share exactly when their canonical data is equal. Built
 * from atom keys (never from the process-local atom ids), so they also give a deterministic order.
 */
import type { Polynomial, Scalar, Term } from './types';
import { toString as ratToString } from '../number/rational';

const polyKeys = new WeakMap<Polynomial, string>();
const scalarKeys = new WeakMap<Scalar, string>();

function termKey(t: Term): string {
  let s = `${ratToString(t.coef)}#${t.radical}`;
  for (const f of t.factors) s += `*${f.atom.key}^${f.exp}`;
  return s;
}

export function polyKey(p: Polynomial): string {
  let k = polyKeys.get(p);
  if (k === undefined) {
    k = p.map(termKey).join(';');
    polyKeys.set(p, k);
  }
  return k;
}

export function scalarKey(s: Scalar): string {
  let k = scalarKeys.get(s);
  if (k === undefined) {
    k = `${polyKey(s.num)}|${polyKey(s.den)}`;
    scalarKeys.set(s, k);
  }
  return k;
}
