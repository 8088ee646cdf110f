// The calculator's one entry point: text in, a Calculation out (value, derivation, bindings) or an
// error with its source range. Never throws: parse errors come from the parser as values,
// evaluation errors as EvalFailures caught here, and any bug as an 'internal-error'.
import { metered, type TimeLimit } from '../algebra';
import { parse } from './parse/parser';
import { DERIVATIONS, FUNCTION_TABLE, GRAMMAR } from './functions';
import type { Statement } from './parse/ast';
import type { Derivation } from './derive/derivation';
import { StepRecorder } from './derive/derivation';
import type { DeriveContext } from './derive/context';
import { derive, GENERIC_TITLE, type Derived } from './derive/choose';
import { deriveGeneric } from './derive/generic';
import { astToDisplay } from './display/display-ast';
import { nameD } from './display/display-build';
import type { EngineError } from './evaluate/eval-error';
import { EvalFailure, fromAlgebraError } from './evaluate/eval-error';
import { Bindings } from './evaluate/environment';
import { evaluate } from './evaluate/evaluate';
import { runStatements } from './evaluate/statements';
import type { Value } from './evaluate/value';
import { valueToDisplay } from './display/display-value';
import { looksSame } from './display/step-key';
import { rotationPattern } from './derive/rotation';
import { undefinedSymbolWarnings, type Warning } from './derive/warnings';

export type { EngineError } from './evaluate/eval-error';

export type Calculation =
  | {
      readonly ok: true;
      readonly input: string;
      readonly value: Value;
      readonly derivation: Derivation;
      readonly bindings: ReadonlyMap<string, Value>;
      /** When the last statement is a rotation q·p·q* (or q·p·q⁻¹): its q and p, for the 3D view. */
      readonly rotation: { readonly q: Value; readonly p: Value } | null;
      /** what the student may not expect, such as an undefined letter read as a real number */
      readonly warnings: readonly Warning[];
    }
  | { readonly ok: false; readonly input: string; readonly error: EngineError };

function failure(input: string, error: EngineError): Calculation {
  return { ok: false, input, error };
}

/**
 * The steps of a statement before the last: an assignment q = … shows the expression as given,
 * then its value; any other statement is a side calculation.
 */
function recordStatement(statement: Statement, value: Value, ctx: DeriveContext): void {
  if (statement.type !== 'assign') {
    ctx.rec.push('evaluate', valueToDisplay(value), SIDE_CALCULATION, {
      lhs: astToDisplay(statement.value, ctx.env),
    });
    return;
  }
  const { name } = statement;
  const given = astToDisplay(statement.value, ctx.env);
  ctx.rec.push('given', given, { de: `Gegeben: ${name}`, en: `Given: ${name}` }, { lhs: nameD(name) });
  const shown = valueToDisplay(value);
  if (!looksSame(given, shown))
    ctx.rec.push(
      'evaluate',
      shown,
      { de: `${name} ausrechnen`, en: `Compute ${name}` },
      { lhs: nameD(name) },
    );
}

const SIDE_CALCULATION = { de: 'Nebenrechnung', en: 'Side calculation' };

/**
 * Derives the last statement, whose `value` is known (its errors were raised at their node while
 * computing it); a derivation that fails after that falls back to the generic one.
 */
function deriveLast(statement: Statement, value: Value, ctx: DeriveContext): Derived {
  const lhs = statement.type === 'assign' ? nameD(statement.name) : undefined;
  const fresh = (): DeriveContext => ({ ...ctx, rec: new StepRecorder() });
  let attempt = fresh();
  let derived: Derived;
  try {
    derived = { ...derive(statement.value, attempt, DERIVATIONS), value };
  } catch {
    // a limit hit while showing the working (not while computing the value): show less working
    attempt = fresh();
    derived = { value, title: GENERIC_TITLE, rotation: rotationOf(statement.value, ctx) };
    try {
      deriveGeneric(statement.value, attempt, lhs ? { lhs } : {});
    } catch {
      attempt = fresh();
      attempt.rec.push(
        'given',
        astToDisplay(statement.value, ctx.env),
        { de: 'Gegeben', en: 'Given' },
        lhs ? { lhs } : {},
      );
      attempt.rec.push('result', valueToDisplay(value), { de: 'Ergebnis', en: 'Result' });
    }
  }
  ctx.rec.append(attempt.rec.steps);
  return derived;
}

/** The q and p of a rotation q·p·q*, found without recording its working. */
function rotationOf(node: Statement['value'], ctx: DeriveContext): Derived['rotation'] {
  const pattern = rotationPattern(node, ctx);
  return pattern && { q: evaluate(pattern.q, ctx.env), p: evaluate(pattern.p, ctx.env) };
}

/**
 * Parses and evaluates `input` (one or more statements; assignments bind names for the ones after
 * them) and derives the last statement step by step. Never throws.
 * @example calculate('(1 + j + k)(1 + i)') // value 1 + i + 2j, a multiplication in three stages
 */
export function calculate(input: string): Calculation {
  try {
    const parsed = parse(input, GRAMMAR);
    if (!parsed.ok) return failure(input, parsed.error);
    const statements = parsed.program.statements;
    const last = statements[statements.length - 1];
    if (last === undefined)
      return failure(input, { code: 'empty-input', start: 0, end: input.length, params: {} });
    const env = new Bindings(FUNCTION_TABLE);
    const rec = new StepRecorder();
    const ctx: DeriveContext = { input, env, rec };
    const warnings = new Map<string, Warning>();
    const warn = (statement: Statement) => {
      for (const w of undefinedSymbolWarnings(statement.value, env))
        if (!warnings.has(w.name)) warnings.set(w.name, w);
    };
    // `as`: the visitor sets it, which the compiler's narrowing of `null` does not see
    let derived = null as Derived | null;
    runStatements(statements, env, (statement, value) => {
      warn(statement);
      if (statement === last) derived = deriveLast(statement, value, ctx);
      else recordStatement(statement, value, ctx);
    });
    const { value, title, rotation } = derived!;
    const bindings = env.values();
    const derivation = { title, steps: rec.steps };
    return { ok: true, input, value, derivation, bindings, rotation, warnings: [...warnings.values()] };
  } catch (e) {
    if (e instanceof EvalFailure) return failure(input, e.error);
    const converted = fromAlgebraError(e, { start: 0, end: input.length });
    if (converted !== null) return failure(input, converted.error);
    const detail = e instanceof Error ? e.message : 'unknown';
    return failure(input, { code: 'internal-error', start: 0, end: input.length, params: { detail } });
  }
}

/**
 * `calculate(input)` if it needs at most `workLimit` term products of the exact algebra, and, with
 * `time`, begins none after its time (see `metered`), else null (then nothing of it is kept): for a
 * caller that must answer within a frame or hand the work on.
 * @example calculateWithin('(a+b+c+d)(e+f+g+h)', 10) // null: the expansion takes 16 products
 */
export function calculateWithin(input: string, workLimit: number, time?: TimeLimit): Calculation | null {
  return metered(workLimit, () => calculate(input), time);
}
