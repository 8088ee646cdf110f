// AST → Value. Numbers become exact rationals (0,5 → 1/2), degrees are multiplied by π/180, i j k
// are the units, a bound name is replaced by its value and an unbound one stays a symbol. Every
// AlgebraError is caught at the innermost node being evaluated and becomes an EngineError there.
import type { Scalar } from '../../algebra';
import { PI, fromDecimalString, fromDegrees, fromRational, symbol, ONE, ZERO } from '../../algebra';
import type { Expr } from '../parse/ast';
import { EvalFailure, evalFail, fromAlgebraError } from './eval-error';
import type { Value } from './value';
import { matrixValue, quaternionValue, scalarValue, vectorValue } from './value';
import {
  addValues,
  conjValue,
  divValues,
  exponentOf,
  mulValues,
  negValue,
  normValue,
  powValue,
  requireScalar,
  requireVector,
  inTrigNormalForm,
} from './value-ops';

import { withinValueLimit } from './value-size';
import type { Environment } from './environment';

export type { Binding, Environment } from './environment';

const UNITS: Record<'i' | 'j' | 'k', Value> = {
  i: quaternionValue(ZERO, ONE, ZERO, ZERO),
  j: quaternionValue(ZERO, ZERO, ONE, ZERO),
  k: quaternionValue(ZERO, ZERO, ZERO, ONE),
};

const BUILDS_VALUES = new Set<Expr['type']>(['binary', 'power', 'call', 'abs', 'quaternion', 'vector']);

/** Evaluates an expression; throws EvalFailure (never anything else for bad input). */
export function evaluate(node: Expr, env: Environment): Value {
  try {
    const value = evaluateNode(node, env);
    // what builds a value is measured; a literal is small, and a sign, a conjugate or a group is
    // the size of its operand (measured already)
    return BUILDS_VALUES.has(node.type) ? withinValueLimit(value, node) : value;
  } catch (e) {
    if (e instanceof EvalFailure) throw e;
    const converted = fromAlgebraError(e, node);
    if (converted !== null) throw converted;
    throw e;
  }
}

function scalarOf(node: Expr, env: Environment, op: string): Scalar {
  return requireScalar(evaluate(node, env), node, op);
}

function evaluateNode(node: Expr, env: Environment): Value {
  switch (node.type) {
    case 'number':
      return scalarValue(fromRational(fromDecimalString(node.value)));
    case 'unit':
      return UNITS[node.name];
    case 'symbol': {
      const bound = env.get(node.name);
      return bound !== undefined ? bound.value : scalarValue(symbol(node.name));
    }
    case 'constant':
      return scalarValue(PI);
    case 'degrees':
      return scalarValue(fromDegrees(scalarOf(node.arg, env, '°')));
    case 'unary': {
      const v = evaluate(node.arg, env);
      return node.op === '-' ? negValue(v) : v;
    }
    case 'binary': {
      const a = evaluate(node.left, env);
      const b = evaluate(node.right, env);
      if (node.op === '+' || node.op === '-') return inTrigNormalForm(addValues(a, b, node.op, node));
      if (node.op === '*') return inTrigNormalForm(mulValues(a, b, node));
      return inTrigNormalForm(divValues(a, b, node.right));
    }
    case 'power': {
      const base = evaluate(node.base, env);
      const n = exponentOf(evaluate(node.exponent, env), node.exponent);
      return inTrigNormalForm(powValue(base, n, node));
    }
    case 'conjugate':
      return conjValue(evaluate(node.arg, env), node);
    case 'call': {
      const fn = env.functions.get(node.name);
      if (fn === undefined) throw evalFail('internal-error', node, { detail: `no function ${node.name}` });
      return fn.apply(
        node.args.map((a) => evaluate(a, env)),
        node,
      );
    }
    case 'abs':
      return scalarValue(normValue(evaluate(node.arg, env), node.arg));
    case 'quaternion': {
      const s = scalarOf(node.scalar, env, '[s, v]');
      const [x, y, z] = requireVector(evaluate(node.vector, env), node.vector, '[s, v]');
      return quaternionValue(s, x, y, z);
    }
    case 'vector':
      return tupleValue(node.items, env);
    case 'group':
      return evaluate(node.arg, env);
  }
}

/**
 * (x, y, z) is a vector; three vectors in a tuple, ((1, 0, 0), (0, 0, −1), (0, 1, 0)), are the rows of
 * a 3×3 matrix, the one matrix literal of the language (for quat(M)).
 */
function tupleValue(items: readonly [Expr, Expr, Expr], env: Environment): Value {
  const values = items.map((item) => evaluate(item, env));
  if (values.every((v) => v.kind === 'vector')) return matrixValue(values.map((v) => v.items));
  const [x, y, z] = values.map((v, n) => requireScalar(v, items[n]!, '(x, y, z)'));
  return vectorValue(x!, y!, z!);
}
