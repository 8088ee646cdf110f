// The derivations of the language's operators, in the order the chooser tries them: a rotation
// q·p·q* before any other product, two rot() in a row before a general product, then sums.
// The functions' own derivations (conj, norm, matrix, …) are declared with the functions.
import type { BinaryNode, Expr } from '../parse/ast';
import { evaluate } from '../evaluate/evaluate';
import type { Value } from '../evaluate/value';
import { deriveAdd, isQuaternionSum } from './add';
import { deriveCompose } from './compose';
import type { DeriveContext } from './context';
import { resolve } from './context';
import { deriveMultiply } from './multiply';
import { derivePower, powerPattern } from './power';
import { deriveRotation, rotationPattern } from './rotation';
import type { DerivationRule } from './rule';
import { derivationRule } from './rule';

function isQuaternionLike(v: Value): boolean {
  return v.kind === 'quaternion' || v.kind === 'vector';
}

function product(node: Expr): BinaryNode | null {
  return node.type === 'binary' && node.op === '*' ? node : null;
}

/** A product of two quaternions (or vectors, read as pure quaternions). */
function quaternionProduct(node: Expr, ctx: DeriveContext): BinaryNode | null {
  const n = product(node);
  if (n === null) return null;
  const bothQuaternions =
    isQuaternionLike(evaluate(n.left, ctx.env)) && isQuaternionLike(evaluate(n.right, ctx.env));
  return bothQuaternions ? n : null;
}

/** rot(…)·rot(…), also through variables bound to rot(…). */
function composition(node: Expr, ctx: DeriveContext): BinaryNode | null {
  const n = product(node);
  if (n === null) return null;
  const isRot = (e: Expr): boolean => {
    const r = resolve(e, ctx.env);
    return r.type === 'call' && r.name === 'rot';
  };
  return isRot(n.left) && isRot(n.right) ? quaternionProduct(n, ctx) : null;
}

function quaternionSum(node: Expr, ctx: DeriveContext): BinaryNode | null {
  return node.type === 'binary' && (node.op === '+' || node.op === '-') && isQuaternionSum(node, ctx)
    ? node
    : null;
}

export const OPERATOR_DERIVATIONS: readonly DerivationRule[] = [
  derivationRule({ de: 'Rotation q·p·q*', en: 'Rotation q·p·q*' }, rotationPattern, (pattern, ctx) => ({
    value: deriveRotation(pattern, ctx),
    rotation: { q: evaluate(pattern.q, ctx.env), p: evaluate(pattern.p, ctx.env) },
  })),
  derivationRule(
    { de: 'Zwei Rotationen nacheinander', en: 'Two rotations in a row' },
    composition,
    deriveCompose,
  ),
  derivationRule(
    { de: 'Multiplikation von Quaternionen', en: 'Multiplication of quaternions' },
    quaternionProduct,
    deriveMultiply,
  ),
  derivationRule({ de: 'Potenz einer Quaternion', en: 'Power of a quaternion' }, powerPattern, derivePower),
  derivationRule(
    { de: 'Addition von Quaternionen', en: 'Addition of quaternions' },
    quaternionSum,
    deriveAdd,
  ),
];
