// The engine off the page's thread, one script for every view that needs it: the calculator asks
// for a calculation, the check view for a check of the student's working (both answered as plain
// data, copied by structured clone). A slow request then holds up only this worker, which the page
// stops and replaces (latest-wins-worker.ts).
import { calculate, type Calculation } from '../../symbolic';
import type { CheckReport, CheckRequest } from './check-job';
import { serveLatestWins } from './latest-wins-worker';

/** A request to the engine worker, by kind; the answer is the kind's result (`EngineResult`). */
export type EngineJob =
  | { readonly kind: 'calculate'; readonly text: string }
  | { readonly kind: 'check'; readonly check: CheckRequest };

export type EngineResult<Job extends EngineJob> = Job extends { kind: 'calculate' }
  ? Calculation
  : CheckReport;

// Loaded and created with the first check (a calculator's worker never needs the checker and its
// error messages); it keeps the task's derivation between checks.
let check: Promise<(request: CheckRequest) => CheckReport> | null = null;

serveLatestWins<EngineJob, Calculation | CheckReport>((job) => {
  if (job.kind === 'calculate') return calculate(job.text);
  check ??= import('./check-job').then(({ createCheckJob }) => createCheckJob());
  return check.then((run) => run(job.check));
});
