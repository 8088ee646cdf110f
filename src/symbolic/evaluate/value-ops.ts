// Arithmetic on Values with their type rules. Scalars promote to quaternions [s, 0] and 3-vectors
// to pure quaternions [0, v] where a quaternion is needed (the paper writes a point p = (0, 2, 6) as
// p = [0, (0, 2, 6)], §3.3); matrices only meet scalars, vectors and matrices. Every rule that
// fails throws an EvalFailure at the span of the node being evaluated.
import type { Scalar } from '../../algebra';
import {
  ONE,
  ZERO,
  add,
  asRational,
  div,
  isZero,
  mul,
  neg,
  pow,
  simplifyTrig,
  sqrt,
  sub,
  sum,
  termCount,
} from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import { MAX_EXPANSION_CHARS, MAX_EXPANSION_TERMS, MAX_POWER } from '../parse/limits';
import { estimatePower } from './expansion-estimate';
import type { Quat4 } from './quaternion-exact';
import {
  Q_ONE,
  qAdd,
  qConj,
  qDivScalar,
  qInverse,
  qIsZero,
  qMul,
  qNormSq,
  qSub,
  quat4,
} from './quaternion-exact';
import type { Value } from './value';
import { matrixValue, quaternionValue, scalarValue, vectorValue } from './value';

/** The value as a quaternion, or null for a matrix. */
export function toQuat(v: Value): Quat4 | null {
  switch (v.kind) {
    case 'scalar':
      return quat4(v.value, ZERO, ZERO, ZERO);
    case 'quaternion':
      return v;
    case 'vector':
      return quat4(ZERO, v.items[0], v.items[1], v.items[2]);
    case 'matrix':
      return null;
  }
}

export function fromQuat(q: Quat4): Value {
  return quaternionValue(q.s, q.x, q.y, q.z);
}

export function requireQuat(v: Value, span: Span, op: string): Quat4 {
  const q = toQuat(v);
  if (q === null) throw evalFail('type-mismatch', span, { op, expected: 'quaternion', got: v.kind });
  return q;
}

/** A scalar, or a quaternion whose vector part is exactly 0 (such as i·i = −1). */
export function asScalar(v: Value): Scalar | null {
  if (v.kind === 'scalar') return v.value;
  if (v.kind === 'quaternion' && isZero(v.x) && isZero(v.y) && isZero(v.z)) return v.s;
  return null;
}

export function requireScalar(v: Value, span: Span, op: string): Scalar {
  const s = asScalar(v);
  if (s === null) throw evalFail('type-mismatch', span, { op, expected: 'scalar', got: v.kind });
  return s;
}

/** A 3-vector, or a pure quaternion (s exactly 0) such as k used as an axis. */
export function asVector(v: Value): readonly [Scalar, Scalar, Scalar] | null {
  if (v.kind === 'vector') return v.items;
  if (v.kind === 'quaternion' && isZero(v.s)) return [v.x, v.y, v.z];
  return null;
}

export function requireVector(v: Value, span: Span, op: string): readonly [Scalar, Scalar, Scalar] {
  const items = asVector(v);
  if (items === null) throw evalFail('type-mismatch', span, { op, expected: 'vector', got: v.kind });
  return items;
}

function mapValue(v: Value, f: (s: Scalar) => Scalar): Value {
  switch (v.kind) {
    case 'scalar':
      return scalarValue(f(v.value));
    case 'quaternion':
      return quaternionValue(f(v.s), f(v.x), f(v.y), f(v.z));
    case 'vector':
      return vectorValue(f(v.items[0]), f(v.items[1]), f(v.items[2]));
    case 'matrix':
      return matrixValue(v.rows.map((row) => row.map(f)));
  }
}

/**
 * Every component in the trig normal form (simplifyTrig): the angles of products of cosines and
 * sines added up (rot(n, 50°)·rot(n, 40°) = rot(n, 90°), cos²θ − sin²θ = cos 2θ). Applied to the
 * value of each sum, product, quotient and power, so that results and bindings read as they would
 * by hand; a component without a product of trig atoms is left as it is at once.
 */
export function inTrigNormalForm(v: Value): Value {
  return mapValue(v, (x) => (termCount(x) > MAX_NORMALIZED_TERMS ? x : simplifyTrig(x)));
}

/**
 * Components longer than this are left as they are by the evaluator: the Pythagorean rewrites cost
 * a multiplication per squared angle, and a long product of many angles (a power of a symbolic
 * Euler matrix) is not made shorter by them; this keeps every evaluation fast.
 */
const MAX_NORMALIZED_TERMS = 32;

export function negValue(v: Value): Value {
  return mapValue(v, neg);
}

function sameShape(a: readonly (readonly Scalar[])[], b: readonly (readonly Scalar[])[]): boolean {
  return a.length === b.length && a.every((row, r) => row.length === b[r]!.length);
}

/** a + b or a − b. */
export function addValues(a: Value, b: Value, op: '+' | '-', span: Span): Value {
  const f = op === '+' ? add : sub;
  if (a.kind === 'scalar' && b.kind === 'scalar') return scalarValue(f(a.value, b.value));
  if (a.kind === 'vector' && b.kind === 'vector')
    return vectorValue(f(a.items[0], b.items[0]), f(a.items[1], b.items[1]), f(a.items[2], b.items[2]));
  if (a.kind === 'matrix' || b.kind === 'matrix') {
    if (a.kind !== 'matrix' || b.kind !== 'matrix')
      throw evalFail('type-mismatch', span, {
        op,
        expected: 'matrix',
        got: a.kind === 'matrix' ? b.kind : a.kind,
      });
    if (!sameShape(a.rows, b.rows)) throw evalFail('matrix-size', span, { op });
    return matrixValue(a.rows.map((row, r) => row.map((x, c) => f(x, b.rows[r]![c]!))));
  }
  const p = toQuat(a)!;
  const q = toQuat(b)!;
  return fromQuat(op === '+' ? qAdd(p, q) : qSub(p, q));
}

function matMul(a: readonly (readonly Scalar[])[], b: readonly (readonly Scalar[])[]): Scalar[][] {
  const cols = b[0]?.length ?? 0;
  return a.map((row) => Array.from({ length: cols }, (_, c) => sum(row.map((x, k) => mul(x, b[k]![c]!)))));
}

export function matrixProduct(
  a: readonly (readonly Scalar[])[],
  b: readonly (readonly Scalar[])[],
): Scalar[][] {
  return matMul(a, b);
}

/** a · b: scaling by scalars, the Hamilton product, matrix products. */
export function mulValues(a: Value, b: Value, span: Span): Value {
  if (a.kind === 'scalar') return mapValue(b, (x) => mul(a.value, x));
  if (b.kind === 'scalar') return mapValue(a, (x) => mul(x, b.value));
  if (a.kind === 'matrix') {
    if (b.kind === 'matrix') {
      if ((a.rows[0]?.length ?? 0) !== b.rows.length) throw evalFail('matrix-size', span, { op: '*' });
      return matrixValue(matMul(a.rows, b.rows));
    }
    if (b.kind === 'vector') {
      if ((a.rows[0]?.length ?? 0) !== 3) throw evalFail('matrix-size', span, { op: '*' });
      const [x, y, z] = matMul(
        a.rows,
        b.items.map((s) => [s]),
      ).map((row) => row[0]!);
      if (a.rows.length !== 3) throw evalFail('matrix-size', span, { op: '*' });
      return vectorValue(x!, y!, z!);
    }
    throw evalFail('type-mismatch', span, { op: '*', expected: 'matrix', got: b.kind });
  }
  if (b.kind === 'matrix')
    throw evalFail('type-mismatch', span, { op: '*', expected: 'matrix', got: a.kind });
  return fromQuat(qMul(toQuat(a)!, toQuat(b)!));
}

/** a / b for a scalar b; a quaternion divisor is an error (left or right division differ). */
export function divValues(a: Value, b: Value, span: Span): Value {
  const k = asScalar(b);
  if (k === null) {
    if (b.kind === 'matrix')
      throw evalFail('type-mismatch', span, { op: '/', expected: 'scalar', got: 'matrix' });
    throw evalFail('divide-by-quaternion', span);
  }
  if (isZero(k)) throw evalFail('division-by-zero', span);
  return mapValue(a, (x) => div(x, k));
}

export function conjValue(v: Value, span: Span): Value {
  switch (v.kind) {
    case 'scalar':
      return v;
    case 'quaternion':
      return fromQuat(qConj(v));
    case 'vector':
      return negValue(v);
    case 'matrix':
      throw evalFail('type-mismatch', span, { op: 'conj', expected: 'quaternion', got: 'matrix' });
  }
}

export function invValue(v: Value, span: Span): Value {
  if (v.kind === 'scalar') {
    if (isZero(v.value)) throw evalFail('inverse-of-zero', span);
    return scalarValue(div(ONE, v.value));
  }
  const q = requireQuat(v, span, 'inv');
  if (qIsZero(q)) throw evalFail('inverse-of-zero', span);
  return fromQuat(qInverse(q));
}

/** ‖q‖, |v|, |s| = √(s²). */
export function normValue(v: Value, span: Span): Scalar {
  const q = requireQuat(v, span, 'norm');
  return sqrt(qNormSq(q));
}

export function normalizeValue(v: Value, span: Span): Value {
  const q = requireQuat(v, span, 'normalize');
  if (qIsZero(q)) throw evalFail('zero-quaternion', span, { op: 'normalize' });
  const n = sqrt(qNormSq(q));
  if (v.kind === 'vector') return vectorValue(div(q.x, n), div(q.y, n), div(q.z, n));
  if (v.kind === 'scalar') return scalarValue(div(v.value, n));
  return fromQuat(qDivScalar(q, n));
}

/** The integer n of an exponent, within MAX_POWER. */
export function exponentOf(v: Value, span: Span): number {
  const s = asScalar(v);
  const r = s === null ? null : asRationalInteger(s);
  if (r === null) throw evalFail('power-not-integer', span);
  if (r > BigInt(MAX_POWER) || r < -BigInt(MAX_POWER))
    throw evalFail('power-too-large', span, { exponent: r.toString(), limit: MAX_POWER });
  return Number(r);
}

function asRationalInteger(s: Scalar): bigint | null {
  const r = asRational(s);
  return r === null || r.den !== 1n ? null : r.num;
}

/** vⁿ for an integer n (|n| ≤ MAX_POWER); a negative power of a quaternion is a power of its inverse. */
/**
 * Refuses vⁿ before expanding it when the estimate says it would be too large to compute and show
 * (the engine would work for seconds on hundreds of terms with hundreds of digits each).
 */
function checkExpansion(components: readonly Scalar[], n: number, span: Span): void {
  const estimate = estimatePower(components, Math.abs(n));
  if (estimate.terms <= MAX_EXPANSION_TERMS && estimate.chars <= MAX_EXPANSION_CHARS) return;
  throw evalFail('expansion-too-large', span, {
    terms: estimate.terms,
    digits: estimate.digits,
    kilobytes: Math.ceil(estimate.chars / 1000),
    limit: MAX_EXPANSION_CHARS / 1000,
  });
}

export function powValue(v: Value, n: number, span: Span): Value {
  if (v.kind === 'scalar') {
    if (n < 0 && isZero(v.value)) throw evalFail('inverse-of-zero', span);
    checkExpansion([v.value], n, span);
    return scalarValue(pow(v.value, n));
  }
  if (v.kind === 'matrix') {
    if (n < 0) throw evalFail('type-mismatch', span, { op: '^', expected: 'quaternion', got: 'matrix' });
    if (v.rows.length !== (v.rows[0]?.length ?? 0)) throw evalFail('matrix-size', span, { op: '^' });
    let m: readonly (readonly Scalar[])[] = v.rows.map((row, r) => row.map((_, c) => (r === c ? ONE : ZERO)));
    for (let i = 0; i < n; i++) m = matMul(m, v.rows);
    return matrixValue(m);
  }
  let base = toQuat(v)!;
  if (n < 0) {
    if (qIsZero(base)) throw evalFail('inverse-of-zero', span);
    base = qInverse(base);
  }
  checkExpansion([base.s, base.x, base.y, base.z], n, span);
  // binary exponentiation: powers of one quaternion commute, so the order of the factors is free
  let result = Q_ONE;
  let e = Math.abs(n);
  while (e > 0) {
    if (e & 1) result = qMul(result, base);
    e >>= 1;
    if (e > 0) base = qMul(base, base);
  }
  return fromQuat(result);
}
