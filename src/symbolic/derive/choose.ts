// Chooses the derivation for an expression by its shape (as KaTeX picks a function's handler):
// q·p·q* and q·p·q⁻¹ are rotations, a product of two rot() a composition, a product of two
// quaternions the full multiplication, a sum of quaternions the componentwise addition, conj, norm,
// inv, polar, matrix and euler their own; anything else the generic step-by-step evaluation.
import type { Bilingual } from '../../i18n/lang';
import type { Expr } from '../parse/ast';
import type { DeriveContext } from './context';
import { resolve, stripGroups } from './context';
import { deriveGeneric } from './generic';
import { deriveMultiply } from './multiply';
import { deriveAdd, isQuaternionSum } from './add';
import { deriveConjugate } from './conjugate';
import { deriveNorm } from './norm';
import { deriveInverse } from './inverse';
import { deriveRotation, rotationPattern } from './rotation';
import { deriveCompose } from './compose';
import { derivePolar } from './polar';
import { deriveMatrix } from './matrix';
import { deriveEuler } from './euler';
import { evaluate } from '../evaluate/evaluate';
import type { Value } from '../evaluate/value';

export interface Derived {
  readonly value: Value;
  readonly title: Bilingual;
}

const TITLES = {
  rotation: { de: 'Rotation q·p·q*', en: 'Rotation q·p·q*' },
  compose: { de: 'Zwei Rotationen nacheinander', en: 'Two rotations in a row' },
  multiply: { de: 'Multiplikation von Quaternionen', en: 'Multiplication of quaternions' },
  add: { de: 'Addition von Quaternionen', en: 'Addition of quaternions' },
  conjugate: { de: 'Konjugation', en: 'Conjugate' },
  norm: { de: 'Betrag', en: 'Norm' },
  inverse: { de: 'Inverse', en: 'Inverse' },
  polar: { de: 'Polarform', en: 'Polar form' },
  matrix: { de: 'Rotationsmatrix', en: 'Rotation matrix' },
  euler: { de: 'Euler-Matrix', en: 'Euler matrix' },
  generic: { de: 'Auswertung', en: 'Evaluation' },
} satisfies Record<string, Bilingual>;

export type DerivationKind = keyof typeof TITLES;

function isQuaternionLike(v: Value): boolean {
  return v.kind === 'quaternion' || v.kind === 'vector';
}

export function derivationKind(node: Expr, ctx: DeriveContext): DerivationKind {
  const n = stripGroups(node);
  if (rotationPattern(n, ctx) !== null) return 'rotation';
  if (n.type === 'binary' && n.op === '*') {
    const a = evaluate(n.left, ctx.env);
    const b = evaluate(n.right, ctx.env);
    if (isQuaternionLike(a) && isQuaternionLike(b)) {
      const l = resolve(n.left, ctx.env);
      const r = resolve(n.right, ctx.env);
      if (l.type === 'call' && l.name === 'rot' && r.type === 'call' && r.name === 'rot') return 'compose';
      return 'multiply';
    }
  }
  if (n.type === 'binary' && (n.op === '+' || n.op === '-') && isQuaternionSum(n, ctx)) return 'add';
  if (n.type === 'conjugate' || (n.type === 'call' && n.name === 'conj')) return 'conjugate';
  if (n.type === 'abs' || (n.type === 'call' && n.name === 'norm')) return 'norm';
  if (n.type === 'call' && n.name === 'inv') return 'inverse';
  if (n.type === 'power' && isMinusOne(n.exponent)) return 'inverse';
  if (n.type === 'call' && n.name === 'polar') return 'polar';
  if (n.type === 'call' && n.name === 'matrix') return 'matrix';
  if (n.type === 'call' && n.name === 'euler') return 'euler';
  return 'generic';
}

function isMinusOne(e: Expr): boolean {
  const n = stripGroups(e);
  return (
    n.type === 'unary' &&
    n.op === '-' &&
    stripGroups(n.arg).type === 'number' &&
    (stripGroups(n.arg) as { value: string }).value === '1'
  );
}

/** Records the derivation of `node` into ctx.rec and returns its value and title. */
export function derive(node: Expr, ctx: DeriveContext): Derived {
  const kind = derivationKind(node, ctx);
  const n = stripGroups(node);
  const title = TITLES[kind];
  switch (kind) {
    case 'rotation':
      return { value: deriveRotation(n, ctx), title };
    case 'compose':
      return { value: deriveCompose(n, ctx), title };
    case 'multiply':
      return { value: deriveMultiply(n as Extract<Expr, { type: 'binary' }>, ctx), title };
    case 'add':
      return { value: deriveAdd(n as Extract<Expr, { type: 'binary' }>, ctx), title };
    case 'conjugate':
      return { value: deriveConjugate(n, ctx), title };
    case 'norm':
      return { value: deriveNorm(n, ctx), title };
    case 'inverse':
      return { value: deriveInverse(n, ctx), title };
    case 'polar':
      return { value: derivePolar(n, ctx), title };
    case 'matrix':
      return { value: deriveMatrix(n, ctx), title };
    case 'euler':
      return { value: deriveEuler(n, ctx), title };
    case 'generic':
      return { value: deriveGeneric(node, ctx), title };
  }
}
