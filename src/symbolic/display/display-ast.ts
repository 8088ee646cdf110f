// The expression as the user typed it, as a Display (the 'given' step): bound names stay names,
// numbers become exact values, the user's grouping and notation are kept.
import { fromDecimalString, fromRational, symbol } from '../../algebra';
import type { Expr, VectorNode } from '../parse/ast';
import type { Display } from './display';
import type { Environment } from '../evaluate/evaluate';
import {
  callD,
  conjD,
  exact,
  fracD,
  groupD,
  nameD,
  negD,
  normD,
  productD,
  quatD,
  sqrtD,
  sumD,
  unit,
  vecD,
  matD,
} from './display-build';

/** Flattens a chain of + and − into signed terms. */
function sumTerms(node: Expr, env: Environment, out: Display[], negative: boolean, replace?: Replace): void {
  if (replace?.(node) === undefined && node.type === 'binary' && (node.op === '+' || node.op === '-')) {
    sumTerms(node.left, env, out, negative, replace);
    sumTerms(node.right, env, out, node.op === '-' ? !negative : negative, replace);
    return;
  }
  const d = astToDisplay(node, env, replace);
  out.push(negative ? negD(d) : d);
}

function productFactors(
  node: Expr,
  env: Environment,
  implicit: boolean,
  out: Display[],
  replace?: Replace,
): void {
  if (
    replace?.(node) === undefined &&
    node.type === 'binary' &&
    node.op === '*' &&
    node.implicit === implicit
  ) {
    productFactors(node.left, env, implicit, out, replace);
    productFactors(node.right, env, implicit, out, replace);
    return;
  }
  out.push(astToDisplay(node, env, replace));
}

/** Replaces a sub-expression by another display (its value, once a step has computed it). */
export type Replace = (node: Expr) => Display | undefined;

export function astToDisplay(node: Expr, env: Environment, replace?: Replace): Display {
  const replaced = replace?.(node);
  if (replaced !== undefined) return replaced;
  return plainDisplay(node, env, replace);
}

function plainDisplay(node: Expr, env: Environment, replace: Replace | undefined): Display {
  switch (node.type) {
    case 'number':
      return exact(fromRational(fromDecimalString(node.value)));
    case 'unit':
      return unit(node.name);
    case 'symbol':
      return env.has(node.name) ? nameD(node.name) : exact(symbol(node.name));
    case 'constant':
      return { type: 'pi' };
    case 'degrees':
      return { type: 'degrees', arg: astToDisplay(node.arg, env, replace) };
    case 'unary':
      return node.op === '-'
        ? negD(astToDisplay(node.arg, env, replace))
        : astToDisplay(node.arg, env, replace);
    case 'binary': {
      if (node.op === '+' || node.op === '-') {
        const terms: Display[] = [];
        sumTerms(node, env, terms, false, replace);
        return sumD(terms);
      }
      if (node.op === '/')
        return fracD(astToDisplay(node.left, env, replace), astToDisplay(node.right, env, replace));
      const factors: Display[] = [];
      productFactors(node, env, node.implicit, factors, replace);
      return productD(factors, !node.implicit);
    }
    case 'power':
      return {
        type: 'power',
        base: astToDisplay(node.base, env, replace),
        exponent: astToDisplay(node.exponent, env, replace),
      };
    case 'conjugate':
      return conjD(astToDisplay(node.arg, env, replace));
    case 'call': {
      const args = node.args.map((a) => astToDisplay(a, env, replace));
      if (node.name === 'sqrt') return sqrtD(args[0]!);
      if (node.name === 'norm') return normD(args[0]!);
      return callD(node.name, args);
    }
    case 'abs':
      return normD(astToDisplay(node.arg, env, replace));
    case 'quaternion': {
      const s = astToDisplay(node.scalar, env, replace);
      const v = node.vector;
      if (v.type === 'vector') {
        const [x, y, z] = v.items.map((item) => astToDisplay(item, env, replace));
        return quatD(s, x!, y!, z!);
      }
      // [s, v] with v a name: shown as the pair it is
      return { type: 'pair', scalar: s, vector: astToDisplay(v, env, replace) };
    }
    case 'vector': {
      // three tuples in a tuple: the rows of a matrix literal, shown as the matrix
      if (node.items.every((item) => item.type === 'vector'))
        return matD(
          node.items.map((row) => (row as VectorNode).items.map((a) => astToDisplay(a, env, replace))),
        );
      return vecD(node.items.map((item) => astToDisplay(item, env, replace)));
    }
    case 'group':
      return groupD(astToDisplay(node.arg, env, replace));
  }
}
