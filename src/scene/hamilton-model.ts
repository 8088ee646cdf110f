/**
 * The Hamilton triangle (paper §2.1, figure 1): i → j → k → i. The product of two units comes from
 * src/math's Hamilton product `mul` (the single source of truth); this module only reads off the
 * result and says which rule of the triangle explains it:
 * - with the arrow (i·j, j·k, k·i): the third unit, positive,
 * - against the arrow (j·i, k·j, i·k): the third unit, negative,
 * - the same unit twice: i² = j² = k² = −1,
 * - a factor ±1: the other factor (with the sign).
 */
import { mul, quat } from '../math';
import type { Quat } from '../math';

export type Unit = '1' | 'i' | 'j' | 'k';
export const UNITS: readonly Unit[] = ['1', 'i', 'j', 'k'];

/** A signed unit ±1, ±i, ±j, ±k. */
export interface SignedUnit {
  readonly unit: Unit;
  readonly negative: boolean;
}

export type Rule = 'identity' | 'square' | 'with-arrow' | 'against-arrow';

export interface HamiltonProduct {
  readonly a: SignedUnit;
  readonly b: SignedUnit;
  /** mul(a, b) as computed by src/math. */
  readonly value: Quat;
  /** The product read back as a signed unit (always one, the units form a group). */
  readonly result: SignedUnit;
  readonly rule: Rule;
}

/** The unit as a quaternion: 1 = [1, 0], i = [0, (1, 0, 0)], …, with its sign. */
export function unitQuat(u: SignedUnit): Quat {
  const k = u.negative ? -1 : 1;
  switch (u.unit) {
    case '1':
      return quat(k, 0, 0, 0);
    case 'i':
      return quat(0, k, 0, 0);
    case 'j':
      return quat(0, 0, k, 0);
    case 'k':
      return quat(0, 0, 0, k);
  }
}

/** Reads a quaternion that is ±1, ±i, ±j or ±k back as a signed unit (its one non-zero component). */
export function asSignedUnit(q: Quat): SignedUnit {
  const parts: [Unit, number][] = [
    ['1', q.s],
    ['i', q.x],
    ['j', q.y],
    ['k', q.z],
  ];
  let best = parts[0]!;
  for (const p of parts) if (Math.abs(p[1]) > Math.abs(best[1])) best = p;
  return { unit: best[0], negative: best[1] < 0 };
}

/** Position of i, j, k on the triangle, in arrow order. */
const CYCLE: readonly Unit[] = ['i', 'j', 'k'];

/** True when b follows a along the arrows (i→j, j→k, k→i). */
export function followsArrow(a: Unit, b: Unit): boolean {
  const ia = CYCLE.indexOf(a);
  const ib = CYCLE.indexOf(b);
  return ia >= 0 && ib >= 0 && (ia + 1) % 3 === ib;
}

/** The product a·b with the rule of the triangle that explains it. */
export function hamiltonProduct(a: SignedUnit, b: SignedUnit): HamiltonProduct {
  const value = mul(unitQuat(a), unitQuat(b));
  const rule: Rule =
    a.unit === '1' || b.unit === '1'
      ? 'identity'
      : a.unit === b.unit
        ? 'square'
        : followsArrow(a.unit, b.unit)
          ? 'with-arrow'
          : 'against-arrow';
  return { a, b, value, result: asSignedUnit(value), rule };
}

/** ±u as text: "i", "−k", "1", "−1" (with the minus sign U+2212). */
export function formatSignedUnit(u: SignedUnit): string {
  return `${u.negative ? '−' : ''}${u.unit}`;
}
