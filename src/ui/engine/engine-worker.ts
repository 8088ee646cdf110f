// The engine off the page's thread, one script for every view that needs it: the calculator asks
// for a calculation, the check view for a check of the student's working (both answered as plain
// data, copied by structured clone; a calculation with its LaTeX, so that the page only typesets).
// A slow request then holds up only this worker, which the page stops and replaces
// (latest-wins-worker.ts).
import type { CheckReport, CheckRequest } from './check-job';
import { serveLatestWins } from './latest-wins-worker';
import { workOut, type LatexOptions, type WorkedCalculation } from './written-output';

/** A request to the engine worker, by kind; the answer is the kind's result (`EngineResult`). */
export type EngineJob =
  | { readonly kind: 'calculate'; readonly text: string; readonly latex: LatexOptions }
  | { readonly kind: 'check'; readonly check: CheckRequest };

export type EngineResult<Job extends EngineJob> = Job extends { kind: 'calculate' }
  ? WorkedCalculation
  : CheckReport;

// Loaded and created with the first check (a calculator's worker never needs the checker and its
// error messages); it keeps the task's derivation between checks.
let check: Promise<(request: CheckRequest) => CheckReport> | null = null;

serveLatestWins<EngineJob, WorkedCalculation | CheckReport>((job) => {
  if (job.kind === 'calculate') return workOut(job.text, job.latex);
  check ??= import('./check-job').then(({ createCheckJob }) => createCheckJob());
  return check.then((run) => run(job.check));
});
