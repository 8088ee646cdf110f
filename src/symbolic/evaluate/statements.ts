// A program's statements in order: each is evaluated with the bindings made so far, and an
// assignment q = … binds q for the statements after it. The calculator and the check of a student's
// working both run a task through this one loop, so a task means the same in both.
import type { Statement } from '../parse/ast';
import type { Bindings } from './environment';
import { evaluate } from './evaluate';
import type { Value } from './value';

/** Sees each statement with its value, before an assignment binds its name (to record its working). */
export type StatementVisitor = (statement: Statement, value: Value) => void;

/**
 * Evaluates `statements` in order in `env`, binding each assignment; returns the last value (null
 * for none). Evaluation errors are thrown as they come (EvalFailure, or the algebra's own).
 * @example runStatements(parse('q = 1 + i; q·q').statements, env) // 2i, with q bound in env
 */
export function runStatements(
  statements: readonly Statement[],
  env: Bindings,
  visit?: StatementVisitor,
): Value | null {
  let value: Value | null = null;
  for (const statement of statements) {
    value = evaluate(statement.value, env);
    visit?.(statement, value);
    if (statement.type === 'assign') env.set(statement.name, { value, expr: statement.value });
  }
  return value;
}
