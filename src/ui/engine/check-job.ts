// One check of a student's working, as plain data for the page: verdicts and messages per line,
// the difference typeset, whether the working is finished, and the calculator's next step. Runs in
// the engine worker (engine-worker.ts), or on the page's thread where no worker can start. The
// task's derivation is kept between checks, since only the lines change while the student types.
import type { Bilingual } from '../../i18n/lang';
import { displayToLatex, displayToText } from '../../render';
import { derivationStepLines } from '../../render/latex';
import { calculate, valueToDisplay, type Calculation } from '../../symbolic';
import { checkWorking, type CheckedLine } from '../../symbolic/checker';
import { isFinished, nextStepIndex } from './next-step';

export interface CheckRequest {
  readonly task: string;
  readonly lines: readonly string[];
  readonly lang: 'de' | 'en';
  /** An exercise's own last line (for a value the language cannot write out), or null. */
  readonly finalLine: string | null;
}

export interface LineReport {
  /** `empty`: nothing typed yet, so no verdict */
  readonly verdict: CheckedLine['verdict'] | 'empty';
  readonly message: Bilingual | null;
  readonly differenceLatex: string | null;
  /** for an error: its source range in the line's text */
  readonly error: { readonly start: number; readonly end: number } | null;
}

export type HintReport =
  | { readonly kind: 'step'; readonly latex: string; readonly explanation: Bilingual }
  | { readonly kind: 'done' }
  | { readonly kind: 'task-error' };

export interface CheckReport {
  /** The task's own error (message and range), or null when it calculates. */
  readonly taskError: { readonly message: Bilingual; readonly start: number; readonly end: number } | null;
  readonly lines: readonly LineReport[];
  /** 1-based line number as the CLI counts (the task is line 1), null when no line is wrong */
  readonly firstWrong: number | null;
  readonly finished: boolean;
  /** The next step after the last right line (computed with every check: it costs no new derivation). */
  readonly hint: HintReport;
}

const EMPTY: LineReport = { verdict: 'empty', message: null, differenceLatex: null, error: null };

function lineReport(checked: CheckedLine, lang: 'de' | 'en'): LineReport {
  return {
    verdict: checked.verdict,
    message: checked.message,
    differenceLatex:
      checked.difference === null ? null : displayToLatex(valueToDisplay(checked.difference), { lang }),
    error: checked.error ? { start: checked.error.start, end: checked.error.end } : null,
  };
}

function hintFor(calculation: Calculation, rightLines: readonly string[], lang: 'de' | 'en'): HintReport {
  if (!calculation.ok) return { kind: 'task-error' };
  const index = nextStepIndex(calculation.derivation, rightLines);
  if (index === null) return { kind: 'done' };
  const step = calculation.derivation.steps[index]!;
  const latex = derivationStepLines(calculation.derivation, { lang })[index]!;
  return { kind: 'step', latex, explanation: step.explanation };
}

export function createCheckJob(): (request: CheckRequest) => CheckReport {
  let last: Calculation | null = null;
  const derivationOf = (task: string): Calculation => {
    if (last?.input !== task) last = calculate(task);
    return last;
  };
  return (request) => {
    const { task, lines, lang } = request;
    const typed = lines.flatMap((text, index) => (text.trim() === '' ? [] : [{ text, index }]));
    const checked = checkWorking(
      task,
      typed.map((t) => t.text),
    );
    const reports: LineReport[] = lines.map(() => EMPTY);
    const taskLine = checked.lines[0];
    if (checked.firstWrong === 1 && taskLine?.line === 1) {
      const range = taskLine.error ?? { start: 0, end: task.length };
      return {
        taskError: { message: taskLine.message, start: range.start, end: range.end },
        lines: reports,
        firstWrong: 1,
        finished: false,
        hint: { kind: 'task-error' },
      };
    }
    typed.forEach((t, n) => (reports[t.index] = lineReport(checked.lines[n]!, lang)));
    const wrongAt = reports.findIndex((r) => r.verdict === 'wrong' || r.verdict === 'error');
    const rightLines = typed.filter((t) => reports[t.index]!.verdict === 'right').map((t) => t.text);
    const calculation = derivationOf(task);
    const result = calculation.ok ? displayToText(valueToDisplay(calculation.value)) : '';
    const allRight = wrongAt < 0 && typed.length === lines.length;
    return {
      taskError: null,
      lines: reports,
      firstWrong: wrongAt < 0 ? null : wrongAt + 2,
      finished: calculation.ok && isFinished(lines, allRight, result, request.finalLine),
      hint: hintFor(calculation, rightLines, lang),
    };
  };
}
