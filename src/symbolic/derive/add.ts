// Addition and subtraction, componentwise (paper §2.2): q ± q' = [s ± s', v ± v'], in the
// notation the user chose (the renderers print a quaternion node as s + ix + jy + kz or [s, v]).
import type { Scalar } from '../../algebra';
import { ZERO, isNegativeLeading, isSum, isZero } from '../../algebra';
import type { BinaryNode, Expr } from '../parse/ast';
import type { Display } from '../display/display';
import { exact, groupD, mark, negD, quatD, signed, sumD, vecD } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay, isLiteral, sourceText, stripGroups } from './context';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';

interface Operand {
  readonly node: Expr;
  readonly negative: boolean;
}

function operands(node: Expr, negative: boolean, out: Operand[]): void {
  const n = stripGroups(node);
  if (n.type === 'binary' && (n.op === '+' || n.op === '-') && n === node) {
    operands(n.left, negative, out);
    operands(n.right, n.op === '-' ? !negative : negative, out);
    return;
  }
  out.push({ node, negative });
}

function flatten(node: BinaryNode): Operand[] {
  const out: Operand[] = [];
  operands(node, false, out);
  return out;
}

/** One typed-out term with at most one nonzero component (3, 2i, 0,5k): part of a literal, not an addend. */
function isTerm(op: Operand, ctx: DeriveContext): boolean {
  if (!isLiteral(op.node, ctx.env)) return false;
  const v = evaluate(op.node, ctx.env);
  return valueComponents(v).filter((c) => !isZero(c)).length <= 1;
}

/** A sum whose addends are quaternions or vectors, not just the terms of one typed-out quaternion. */
export function isQuaternionSum(node: BinaryNode, ctx: DeriveContext): boolean {
  const ops = flatten(node);
  const values = ops.map((o) => evaluate(o.node, ctx.env));
  if (values.some((v) => v.kind === 'matrix')) return false;
  if (!values.some((v) => v.kind === 'quaternion' || v.kind === 'vector')) return false;
  return !ops.every((o) => isTerm(o, ctx));
}

/** The four components s, x, y, z of an addend (a vector has s = 0, a scalar v = 0). */
function padded(v: Value): readonly Scalar[] {
  const c = valueComponents(v);
  if (v.kind === 'vector') return [ZERO, ...c];
  if (v.kind === 'scalar') return [c[0]!, ZERO, ZERO, ZERO];
  return c;
}

/** − c, with parentheses around a negative or compound c so the rule stays visible: 3 − (−2). */
export function minusTerm(c: Scalar): Display {
  return negD(isNegativeLeading(c) || isSum(c) ? groupD(exact(c)) : exact(c));
}

export function deriveAdd(node: BinaryNode, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  const ops = flatten(node);
  const values = ops.map((o) => evaluate(o.node, env));
  const value = evaluate(node, env);
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  if (ops.some((o) => !isLiteral(o.node, env))) {
    const shown = values.map((v, i) => {
      const d = valueToDisplay(v);
      return ops[i]!.negative ? negD(groupD(d)) : d;
    });
    const names = ops.filter((o) => !isLiteral(o.node, env)).map((o) => sourceText(o.node, ctx));
    rec.push('substitute', sumD(shown), {
      de: `Einsetzen: ${names.join(', ')}`,
      en: `Substitute ${names.join(', ')}`,
    });
  }
  const columns = values.map(padded);
  const component = (n: number): Display =>
    mark(
      `c${n}`,
      groupD(
        sumD(
          columns.map((col, i) => {
            const c = col[n]!;
            return ops[i]!.negative ? minusTerm(c) : i === 0 ? exact(c) : signed(c);
          }),
        ),
      ),
    );
  const allVectors = values.every((v) => v.kind === 'vector');
  const ids = allVectors ? ['c1', 'c2', 'c3'] : ['c0', 'c1', 'c2', 'c3'];
  const componentwise = allVectors
    ? vecD([component(1), component(2), component(3)])
    : quatD(component(0), component(1), component(2), component(3));
  const subtracts = ops.some((o) => o.negative);
  rec.push('componentwise', componentwise, componentwiseText(subtracts), { touched: ids });
  const result = valueToDisplay(value);
  rec.push('simplify', result, { de: 'Komponenten ausrechnen', en: 'Compute the components' });
  rec.push('result', result, RESULT);
  return value;
}

function componentwiseText(subtracts: boolean): { de: string; en: string } {
  return subtracts
    ? {
        de: "Komponentenweise: Real- und Imaginärteile getrennt, q − q' = [s − s', v − v'] (§2.2)",
        en: "Componentwise: real and imaginary parts separately, q − q' = [s − s', v − v'] (§2.2)",
      }
    : {
        de: "Komponentenweise: Real- und Imaginärteile getrennt, q + q' = [s + s', v + v'] (§2.2)",
        en: "Componentwise: real and imaginary parts separately, q + q' = [s + s', v + v'] (§2.2)",
      };
}
