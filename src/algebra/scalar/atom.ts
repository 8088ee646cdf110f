/**
 * Atoms (symbols, π, trig and sqrt atoms) are interned: one object per canonical key, so atoms are
 * compared by identity. `compareAtoms` is the one atom order used by terms and printers:
 * π, then symbols by name, then sqrt atoms, then trig atoms (so `2a cos θ` never reads as cos(θ)·…).
 */
import type { Atom, PiAtom, Polynomial, Scalar, SqrtAtom, SymbolAtom, TrigAtom, TrigFunction } from './types';
import { polyKey, scalarKey } from './keys';

const atomsByKey = new Map<string, Atom>();

function intern<A extends Atom>(key: string, make: (id: number) => A): A {
  const found = atomsByKey.get(key);
  if (found !== undefined) return found as A;
  const atom = make(atomsByKey.size + 1);
  atomsByKey.set(key, atom);
  return atom;
}

export function symbolAtom(name: string): SymbolAtom {
  return intern(`S${JSON.stringify(name)}`, (id) => ({
    kind: 'symbol',
    name,
    key: `S${JSON.stringify(name)}`,
    id,
  }));
}

export const PI_ATOM: PiAtom = intern('P', (id) => ({ kind: 'pi', key: 'P', id }));

/** The raw atom; evaluation and sign normalization live in trig.ts. */
export function trigAtom(fn: TrigFunction, arg: Scalar): TrigAtom {
  const key = `T${fn}(${scalarKey(arg)})`;
  return intern(key, (id) => ({ kind: 'trig', fn, arg, key, id }));
}

/** The raw atom; simplification lives in sqrt.ts. */
export function sqrtAtom(radicand: Polynomial): SqrtAtom {
  const key = `R(${polyKey(radicand)})`;
  return intern(key, (id) => ({ kind: 'sqrt', radicand, key, id }));
}

const RANK: Record<Atom['kind'], number> = { pi: 0, symbol: 1, sqrt: 2, trig: 3 };

const TRIG_RANK: Record<TrigFunction, number> = { cos: 0, sin: 1, tan: 2, arccos: 3, exp: 4, ln: 5 };

function compareStrings(a: string, b: string): number {
  return a < b ? -1 : a > b ? 1 : 0;
}

/** Total order on atoms, independent of the order in which they were created. */
export function compareAtoms(a: Atom, b: Atom): number {
  if (a === b) return 0;
  if (a.kind !== b.kind) return RANK[a.kind] - RANK[b.kind];
  if (a.kind === 'symbol' && b.kind === 'symbol') return compareStrings(a.name, b.name);
  if (a.kind === 'trig' && b.kind === 'trig' && a.fn !== b.fn) return TRIG_RANK[a.fn] - TRIG_RANK[b.fn];
  return compareStrings(a.key, b.key);
}
