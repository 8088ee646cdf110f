// What every derivation gets: the environment of assignments, the input (for quoting sub-expressions
// in explanations) and the recorder of steps; plus helpers to look through groups and variables.
import type { Expr } from '../parse/ast';
import { childrenOf as childrenOfExpr } from '../parse/ast';
import type { Display } from '../display/display';
import { astToDisplay } from '../display/display-ast';
import { nameD } from '../display/display-build';
import type { Environment } from '../evaluate/evaluate';
import { evaluate } from '../evaluate/evaluate';
import type { StepRecorder } from './derivation';
import type { Value } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';

export interface DeriveContext {
  readonly input: string;
  readonly env: Environment;
  readonly rec: StepRecorder;
}

export function stripGroups(node: Expr): Expr {
  let n = node;
  while (n.type === 'group') n = n.arg;
  return n;
}

/** The expression behind groups and bound names (q = rot(…); q → rot(…)). */
export function resolve(node: Expr, env: Environment): Expr {
  let n = stripGroups(node);
  for (let depth = 0; depth < 64 && n.type === 'symbol'; depth++) {
    const bound = env.get(n.name);
    if (bound === undefined) break;
    n = stripGroups(bound.expr);
  }
  return n;
}

/** The bound variable a node is (behind groups), or null. */
export function boundName(node: Expr, env: Environment): string | null {
  const n = stripGroups(node);
  return n.type === 'symbol' && env.has(n.name) ? n.name : null;
}

export function valueOf(node: Expr, ctx: DeriveContext): Value {
  return evaluate(node, ctx.env);
}

export function sourceText(node: Expr, ctx: DeriveContext): string {
  return ctx.input.slice(node.start, node.end);
}

export function givenDisplay(node: Expr, ctx: DeriveContext): Display {
  return astToDisplay(node, ctx.env);
}

/** The operand's name as shown in formulas: the variable's name, else `fallback`. */
export function operandName(node: Expr, env: Environment, fallback: string): Display {
  return nameD(boundName(node, env) ?? freshName(env, fallback));
}

function containsBound(node: Expr, env: Environment): boolean {
  if (node.type === 'symbol') return env.has(node.name);
  return childrenOfExpr(node).some((c) => containsBound(c, env));
}

/**
 * A literal: typed-out numbers, units, angles and scalar functions of them, combined by + and −
 * and by products or quotients with a scalar literal (1 + 0,5k, [3, (3, 4, 5)], cos(30°) − 0,5k).
 * Its value needs no working beyond reading it.
 */
export function isLiteral(node: Expr, env: Environment): boolean {
  if (containsBound(node, env)) return false;
  return literal(node);
}

/** Whether a unit i, j, k occurs in each subtree: `literal` asks it at every product of a chain. */
const unitIn = new WeakMap<Expr, boolean>();

function hasUnitLetter(node: Expr): boolean {
  let found = unitIn.get(node);
  if (found === undefined) {
    found = node.type === 'unit' || childrenOfExpr(node).some(hasUnitLetter);
    unitIn.set(node, found);
  }
  return found;
}

function literal(node: Expr): boolean {
  switch (node.type) {
    case 'number':
    case 'unit':
    case 'symbol':
    case 'constant':
      return true;
    case 'degrees':
    case 'unary':
    case 'group':
      return literal(node.arg);
    case 'binary':
      if (!literal(node.left) || !literal(node.right)) return false;
      if (node.op === '+' || node.op === '-') return true;
      return !hasUnitLetter(node.left) || !hasUnitLetter(node.right);
    case 'quaternion':
      return literal(node.scalar) && literal(node.vector);
    case 'vector':
      return node.items.every(literal);
    case 'call':
      return (
        (node.name === 'cos' ||
          node.name === 'sin' ||
          node.name === 'tan' ||
          node.name === 'arccos' ||
          node.name === 'sqrt') &&
        node.args.every((a) => literal(a) && !hasUnitLetter(a))
      );
    case 'power':
      return literal(node.base) && literal(node.exponent) && !hasUnitLetter(node.base);
    case 'conjugate':
    case 'abs':
      return false;
  }
}

/**
 * Names the operand of a one-argument derivation: a variable keeps its name and is substituted; a
 * typed-out operand is called `fallback` ("let q = 1 + 2i + 3j + 4k"). Records that step.
 */
export function introduceOperand(
  node: Expr,
  ctx: DeriveContext,
  fallback: string,
): { name: Display; value: Value } {
  const value = evaluate(node, ctx.env);
  const bound = boundName(node, ctx.env);
  if (bound === null) fallback = freshName(ctx.env, fallback);
  const name = nameD(bound ?? fallback);
  const text = bound ?? sourceText(node, ctx);
  ctx.rec.push(
    'substitute',
    valueToDisplay(value),
    bound !== null
      ? { de: `${text} einsetzen`, en: `Substitute ${text}` }
      : { de: `Abkürzung: ${fallback} = ${text}`, en: `Let ${fallback} = ${text}` },
    { lhs: name },
  );
  return { name, value };
}

/** The only argument of a call, or the operand of a postfix/bar form. */
export function operandOf(node: Expr): Expr {
  if (node.type === 'call') return node.args[0]!;
  if (node.type === 'conjugate' || node.type === 'abs' || node.type === 'group') return node.arg;
  if (node.type === 'power') return node.base;
  return node;
}

/** A name for a working variable that no assignment uses: q, else q', q'', … */
export function freshName(env: Environment, preferred: string): string {
  let name = preferred;
  for (let primes = 0; primes < 8 && env.has(name); primes++) name += "'";
  return env.has(name) ? `${preferred}_0` : name;
}
