// The engine off the page's thread, one script for every view that needs it: the calculator asks
// for a calculation, the check view for a check of the student's working (both answered as plain
// data, copied by structured clone). A slow request then holds up only this worker, which the page
// stops and replaces (latest-wins-worker.ts).
import { calculate, type Calculation } from '../../symbolic';
import type { CheckReport, CheckRequest } from './check-job';
import { createCheckJob } from './check-job';
import { serveLatestWins } from './latest-wins-worker';

/** A request to the engine worker, by kind; the answer is the kind's result (`EngineResult`). */
export type EngineJob =
  | { readonly kind: 'calculate'; readonly text: string }
  | { readonly kind: 'check'; readonly check: CheckRequest };

export type EngineResult<Job extends EngineJob> = Job extends { kind: 'calculate' }
  ? Calculation
  : CheckReport;

// (Created with the first check: it keeps the task's derivation between checks.)
let check: ReturnType<typeof createCheckJob> | null = null;

serveLatestWins((job: EngineJob): Calculation | CheckReport => {
  if (job.kind === 'calculate') return calculate(job.text);
  check ??= createCheckJob();
  return check(job.check);
});
