// Checks a student's own working: a task (anything the calculator accepts, statements included, so
// `q = …; p = …; q·p·q*` binds q and p for the lines below) and the student's lines, each a claimed
// equal expression with or without a leading `=`. Every line is compared with the task's value: right,
// wrong (with the difference and the likely slip) or an error (with its position in the line).
import type { Scalar } from '../../algebra';
import { formatError } from '../../i18n/errors';
import type { Bilingual } from '../../i18n/lang';
import type { Expr, Statement } from '../parse/ast';
import { parse } from '../parse/parser';
import { Bindings } from '../evaluate/environment';
import type { EngineError } from '../evaluate/eval-error';
import { EvalFailure, fromAlgebraError } from '../evaluate/eval-error';
import { evaluate } from '../evaluate/evaluate';
import { runStatements } from '../evaluate/statements';
import type { Value } from '../evaluate/value';
import { matrixValue, quaternionValue } from '../evaluate/value';
import { stripGroups } from '../derive/context';
import { FUNCTION_TABLE, GRAMMAR } from '../functions';
import { compareValues, type Decision } from './compare';
import { describeSlip, type TaskShape } from './slips';

export type Verdict = 'right' | 'wrong' | 'error';

export interface CheckedLine {
  /** the task is line 1, the student's lines count on from 2 */
  readonly line: number;
  readonly text: string;
  readonly verdict: Verdict;
  /**
   * task value − line value, for a wrong line of the task's shape: a quaternion (scalars and vectors
   * in the frame s, x, y, z) or a matrix. Shown beside the message, which does not repeat it.
   */
  readonly difference: Value | null;
  readonly message: Bilingual;
  /** how the verdict was reached: exactly, or at random values of the symbols */
  readonly decidedBy: Decision | null;
  /** for an error: its source range in `text` */
  readonly error?: EngineError;
}

export interface CheckedWorking {
  readonly task: string;
  readonly lines: readonly CheckedLine[];
  /** the first line that is not right (wrong or error), null when all are */
  readonly firstWrong: number | null;
}

type Evaluated =
  | { readonly ok: true; readonly value: Value; readonly statements: readonly Statement[] }
  | { readonly ok: false; readonly error: EngineError };

/** Evaluates `source` with `env`; the error's range points into `source`. */
function evaluateSource(source: string, env: Bindings, offset = 0): Evaluated {
  const parsed = parse(source, GRAMMAR);
  const shift = (e: EngineError): EngineError => ({ ...e, start: e.start + offset, end: e.end + offset });
  if (!parsed.ok) return { ok: false, error: shift(parsed.error) };
  const { statements } = parsed.program;
  if (statements.length === 0)
    return { ok: false, error: shift({ code: 'empty-input', start: 0, end: source.length, params: {} }) };
  try {
    return { ok: true, value: runStatements(statements, env)!, statements };
  } catch (e) {
    const failure = e instanceof EvalFailure ? e : fromAlgebraError(e, { start: 0, end: source.length });
    if (failure === null) throw e;
    return { ok: false, error: shift(failure.error) };
  }
}

/** The factors of a product a·b·c (through groups), for the slips that reorder or drop them. */
function factorsOf(node: Expr): Expr[] {
  const n = stripGroups(node);
  return n.type === 'binary' && n.op === '*' ? [...factorsOf(n.left), ...factorsOf(n.right)] : [node];
}

const RIGHT: Bilingual = { de: 'Richtig.', en: 'Right.' };
const RIGHT_NUMERIC: Bilingual = {
  de: 'Richtig (an zufälligen Werten der Variablen nachgerechnet: exakt ließ es sich nicht kürzen).',
  en: 'Right (checked at random values of the variables: it did not cancel exactly).',
};
const TASK_FAILED: Bilingual = {
  de: 'Die Aufgabe selbst hat einen Fehler: erst die Aufgabe korrigieren.',
  en: 'The task itself has an error: correct the task first.',
};

function errorMessage(error: EngineError): Bilingual {
  return { de: formatError(error, 'de'), en: formatError(error, 'en') };
}

function checkLine(line: number, text: string, task: TaskShape, env: Bindings): CheckedLine {
  const offset = /^\s*=?/.exec(text)![0].length;
  const result = evaluateSource(text.slice(offset), env, offset);
  if (!result.ok)
    return {
      line,
      text,
      verdict: 'error',
      difference: null,
      message: errorMessage(result.error),
      decidedBy: null,
      error: result.error,
    };
  const { equal, decidedBy, difference } = compareValues(task.value, result.value);
  if (equal)
    return {
      line,
      text,
      verdict: 'right',
      difference: null,
      message: decidedBy === 'exact' ? RIGHT : RIGHT_NUMERIC,
      decidedBy,
    };
  return {
    line,
    text,
    verdict: 'wrong',
    difference: difference === null ? null : differenceValue(task.value, difference),
    message: describeSlip(task, result.value, difference !== null),
    decidedBy,
  };
}

/** The difference in the common frame as a value: a quaternion, or a matrix of the task's shape. */
function differenceValue(task: Value, difference: readonly Scalar[]): Value {
  if (task.kind !== 'matrix')
    return quaternionValue(difference[0]!, difference[1]!, difference[2]!, difference[3]!);
  const width = task.rows[0]?.length ?? 1;
  return matrixValue(task.rows.map((_, r) => difference.slice(r * width, (r + 1) * width)));
}

/**
 * @example checkWorking('(1 + j + k)(1 + i)', ['= 1 + i + j + k + j·i + k·i', '= 1 + i + 2j']) // lines 2, 3 right
 */
export function checkWorking(task: string, lines: readonly string[]): CheckedWorking {
  const env = new Bindings(FUNCTION_TABLE);
  const evaluated = evaluateSource(task, env);
  if (!evaluated.ok) {
    const taskLine: CheckedLine = {
      line: 1,
      text: task,
      verdict: 'error',
      difference: null,
      message: {
        de: `${TASK_FAILED.de} ${errorMessage(evaluated.error).de}`,
        en: `${TASK_FAILED.en} ${errorMessage(evaluated.error).en}`,
      },
      decidedBy: null,
      error: evaluated.error,
    };
    return { task, lines: [taskLine], firstWrong: 1 };
  }
  const last = evaluated.statements.at(-1)!.value;
  const factors = factorsOf(last).map((node) => ({
    value: evaluate(node, env),
    text: task.slice(node.start, node.end),
  }));
  const shape: TaskShape = { value: evaluated.value, factors: factors.length > 1 ? factors : [] };
  // each line sees the task's bindings, not assignments made in the lines before it
  const checked = lines.map((text, n) => checkLine(n + 2, text, shape, env.clone()));
  const firstWrong = checked.find((l) => l.verdict !== 'right')?.line ?? null;
  return { task, lines: checked, firstWrong };
}
