// From a rotation matrix back to its unit quaternion, exactly, by Shepperd's method (Shepperd 1978,
// "Quaternion from rotation matrix", J. Guidance and Control 1(3)). For the matrix of p ↦ q·p·q*
// (rotation-matrix.ts) with s² + x² + y² + z² = 1:
//   1 + tr M = 4s²,  1 + 2m₁₁ − tr M = 4x²,  1 + 2m₂₂ − tr M = 4y²,  1 + 2m₃₃ − tr M = 4z²
//   m₃₂ − m₂₃ = 4sx,  m₁₃ − m₃₁ = 4sy,  m₂₁ − m₁₂ = 4sz,
//   m₁₂ + m₂₁ = 4xy,  m₁₃ + m₃₁ = 4xz,  m₂₃ + m₃₂ = 4yz.
// The largest of the four squares is at least 1 (they sum to 4), so its root is far from 0 and the
// other three components are the pair sums divided by four times it. q and −q give the same
// matrix; of the two, the one with s > 0 (or, for s = 0, the one the method finds) is returned.
import type { Scalar } from '../../algebra';
import {
  ONE,
  ZERO,
  add,
  div,
  freeSymbols,
  int,
  isZero,
  mul,
  simplifyTrig,
  sub,
  sum,
  toNumber,
  toText,
} from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import { denestedSqrt } from './denest';
import type { Quat4 } from './quaternion-exact';
import { qNeg, quat4 } from './quaternion-exact';
import type { MatrixValue, Value } from './value';

export type Matrix3 = readonly (readonly Scalar[])[];

/** The component whose square is largest: s (trace case), x, y or z. */
export type ShepperdCase = 's' | 'x' | 'y' | 'z';

export interface ShepperdParts {
  readonly trace: Scalar;
  /** 4s², 4x², 4y², 4z² as read off the diagonal */
  readonly squares: Readonly<Record<ShepperdCase, Scalar>>;
  readonly chosen: ShepperdCase;
  /** the chosen component, √(its 4·square)/2 */
  readonly root: Scalar;
  /** 4·(chosen)·(other) for the three other components, from the off-diagonal entries */
  readonly pairs: Readonly<Partial<Record<ShepperdCase, Scalar>>>;
  /** the quaternion the method finds */
  readonly found: Quat4;
  /** whether s < 0 there, so that −found is returned */
  readonly flipped: boolean;
  readonly result: Quat4;
}

const COMPONENTS: readonly ShepperdCase[] = ['s', 'x', 'y', 'z'];

/** Rows · rows of M (1-based in messages) must give the identity: the first entry that does not. */
function orthonormalityDefect(m: Matrix3): { row: number; other: number; value: Scalar } | null {
  for (let a = 0; a < 3; a++) {
    for (let b = a; b < 3; b++) {
      const dot = simplifyTrig(sum([0, 1, 2].map((n) => mul(m[a]![n]!, m[b]![n]!))));
      const defect = simplifyTrig(sub(dot, a === b ? ONE : ZERO));
      if (!vanishes(defect)) return { row: a + 1, other: b + 1, value: dot };
    }
  }
  return null;
}

/** Zero exactly, or (trig atoms the exact algebra cannot cancel) within rounding of zero. */
function vanishes(x: Scalar): boolean {
  if (isZero(x)) return true;
  const v = toNumber(x);
  return v !== null && Math.abs(v) < 1e-12;
}

export function determinant3(m: Matrix3): Scalar {
  const e = (r: number, c: number): Scalar => m[r]![c]!;
  const minor = (r: number, c1: number, c2: number): Scalar =>
    sub(mul(e(1, c1), e(2, c2)), mul(e(1, c2), e(2, c1)));
  return simplifyTrig(
    add(sub(mul(e(0, 0), minor(0, 1, 2)), mul(e(0, 1), minor(0, 0, 2))), mul(e(0, 2), minor(0, 0, 1))),
  );
}

/**
 * The checks quat(M) makes before converting: 3×3, numbers only, M·Mᵀ = I, det M = 1. Throws an
 * EvalFailure at `span` (the argument) naming what fails.
 */
export function requireRotationMatrix(value: MatrixValue, span: Span): Matrix3 {
  const m = value.rows;
  if (m.length !== 3 || m.some((row) => row.length !== 3))
    throw evalFail('not-a-rotation-matrix', span, {
      reason: 'size',
      rows: m.length,
      cols: m[0]?.length ?? 0,
    });
  if (m.some((row) => row.some((e) => freeSymbols(e).size > 0)))
    throw evalFail('needs-numbers', span, { op: 'quat' });
  const defect = orthonormalityDefect(m);
  if (defect !== null)
    throw evalFail('not-a-rotation-matrix', span, {
      reason: 'orthonormal',
      row: defect.row,
      other: defect.other,
      value: toText(defect.value),
    });
  const det = determinant3(m);
  if (!vanishes(sub(det, ONE)))
    throw evalFail('not-a-rotation-matrix', span, {
      reason: 'determinant',
      value: toText(det),
      reflection: vanishes(add(det, ONE)) ? 1 : 0,
    });
  return m;
}

/** 4·a·b for two different components a, b, from the off-diagonal entries (file comment). */
function pairTimesFour(m: Matrix3, a: ShepperdCase, b: ShepperdCase): Scalar {
  const e = (r: number, c: number): Scalar => m[r - 1]![c - 1]!;
  const key = [a, b].sort((u, v) => COMPONENTS.indexOf(u) - COMPONENTS.indexOf(v)).join('');
  switch (key) {
    case 'sx':
      return sub(e(3, 2), e(2, 3));
    case 'sy':
      return sub(e(1, 3), e(3, 1));
    case 'sz':
      return sub(e(2, 1), e(1, 2));
    case 'xy':
      return add(e(1, 2), e(2, 1));
    case 'xz':
      return add(e(1, 3), e(3, 1));
    default:
      return add(e(2, 3), e(3, 2));
  }
}

/** Shepperd's method on a checked rotation matrix (requireRotationMatrix). */
export function shepperd(m: Matrix3): ShepperdParts {
  const trace = simplifyTrig(add(add(m[0]![0]!, m[1]![1]!), m[2]![2]!));
  const oneMinusTrace = sub(ONE, trace);
  const squares: Record<ShepperdCase, Scalar> = {
    s: simplifyTrig(add(ONE, trace)),
    x: simplifyTrig(add(oneMinusTrace, mul(int(2), m[0]![0]!))),
    y: simplifyTrig(add(oneMinusTrace, mul(int(2), m[1]![1]!))),
    z: simplifyTrig(add(oneMinusTrace, mul(int(2), m[2]![2]!))),
  };
  // the largest square, compared as numbers: any positive one would give the right answer exactly,
  // the largest keeps the division well away from 0 (on a tie the first, the trace case)
  const size = (c: ShepperdCase): number => toNumber(squares[c]) ?? 0;
  const chosen = COMPONENTS.reduce((best, c) => (size(c) > size(best) ? c : best), 's' as ShepperdCase);
  const root = simplifyTrig(div(denestedSqrt(squares[chosen]), int(2)));
  const pairs: Partial<Record<ShepperdCase, Scalar>> = {};
  const component = (c: ShepperdCase): Scalar => {
    if (c === chosen) return root;
    const p = simplifyTrig(pairTimesFour(m, chosen, c));
    pairs[c] = p;
    return simplifyTrig(div(p, mul(int(4), root)));
  };
  const found = quat4(component('s'), component('x'), component('y'), component('z'));
  const flipped = (toNumber(found.s) ?? 0) < 0;
  return { trace, squares, chosen, root, pairs, found, flipped, result: flipped ? qNeg(found) : found };
}

/** The argument of quat(M) as a checked rotation matrix, or an error at it (`span`). */
export function rotationMatrixArgument(v: Value, span: Span): Matrix3 {
  if (v.kind !== 'matrix')
    throw evalFail('type-mismatch', span, { op: 'quat', expected: 'matrix', got: v.kind });
  return requireRotationMatrix(v, span);
}
