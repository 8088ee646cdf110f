// Whether two values are equal: exactly (component by component, with sin²u + cos²u = 1), or, where
// free symbols leave a difference the exact algebra cannot cancel (quotients without a multivariate
// gcd), by evaluating it at random values of the symbols.
import type { Scalar } from '../../algebra';
import { freeSymbols, isZero, simplifyTrig, sub, toNumber } from '../../algebra';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { toQuat } from '../evaluate/value-ops';

export type Decision = 'exact' | 'numeric';

export interface Comparison {
  readonly equal: boolean;
  readonly decidedBy: Decision;
  /** a − b in the common frame ([s, x, y, z] for quaternions, scalars and vectors), or null when the shapes differ */
  readonly difference: readonly Scalar[] | null;
}

/** Components in a common frame: a scalar is [s, 0, 0, 0], a vector [0, v], a matrix row by row. */
export function frame(v: Value): readonly Scalar[] {
  if (v.kind === 'matrix') return valueComponents(v);
  const q = toQuat(v)!;
  return [q.s, q.x, q.y, q.z];
}

const POINTS = 6;

/** A deterministic spread of values in ±[0.3, 1.7], so a check gives the same answer every time. */
function samplePoints(names: readonly string[]): Map<string, number>[] {
  let seed = 12345;
  const next = (): number => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  return Array.from(
    { length: POINTS },
    () => new Map(names.map((n) => [n, (next() < 0.5 ? -1 : 1) * (0.3 + 1.4 * next())])),
  );
}

function vanishesNumerically(diff: readonly Scalar[]): boolean {
  const names = [...new Set(diff.flatMap((d) => [...freeSymbols(d)]))];
  if (names.length === 0) return false;
  return samplePoints(names).every((values) =>
    diff.every((d) => {
      const x = toNumber(d, values);
      return x !== null && Math.abs(x) < 1e-9;
    }),
  );
}

/** a − b in the common frame (with sin²u + cos²u = 1 applied), or null when the shapes differ. */
export function exactDifference(a: Value, b: Value): readonly Scalar[] | null {
  const fa = frame(a);
  const fb = frame(b);
  if ((a.kind === 'matrix') !== (b.kind === 'matrix') || fa.length !== fb.length) return null;
  return fa.map((x, n) => simplifyTrig(sub(x, fb[n]!)));
}

/** Exact equality only, as the paper check judges. */
export function exactlyEqual(a: Value, b: Value): boolean {
  return exactDifference(a, b)?.every(isZero) ?? false;
}

/** Compares a and b; `difference` is a − b. */
export function compareValues(a: Value, b: Value): Comparison {
  const difference = exactDifference(a, b);
  if (difference === null) return { equal: false, decidedBy: 'exact', difference: null };
  if (difference.every(isZero)) return { equal: true, decidedBy: 'exact', difference };
  const symbolic = difference.some((d) => freeSymbols(d).size > 0);
  if (symbolic && vanishesNumerically(difference)) return { equal: true, decidedBy: 'numeric', difference };
  return { equal: false, decidedBy: symbolic ? 'numeric' : 'exact', difference };
}
