// The calculator's line to the engine worker (src/ui/engine): one expression at a time, the newest
// wins; a calculation that has run for long when the student types on is stopped (the worker is
// restarted), so that the newest input is always answered soon. Without workers the engine runs on
// the page's thread, as before. The queue, budget and fallback are latest-wins-worker.ts's.
import { calculate, type Calculation } from '../../../symbolic';
import type { EngineJob } from '../../engine/engine-worker';
import { createEngineWorker } from '../../engine/engine-worker-factory';
import { createLatestWinsClient } from '../../engine/latest-wins-worker';

/** What a request ends in: the calculation, or `too-long` when the engine ran out of time. */
export type EngineAnswer =
  { readonly kind: 'done'; readonly calculation: Calculation } | { readonly kind: 'too-long' };

export interface EngineOptions {
  /** A calculation running longer is stopped and answered `too-long`. */
  readonly budgetMs: number;
  /** A running calculation older than this is stopped when a newer expression arrives. */
  readonly staleAfterMs: number;
}

export interface EngineClient {
  /** Calculates `text`; `answer` is called once, unless a newer request supersedes this one. */
  request(text: string, answer: (result: EngineAnswer) => void): void;
  /** Starts the worker ahead of the first request. */
  warm(): void;
  dispose(): void;
}

type CalculateJob = Extract<EngineJob, { kind: 'calculate' }>;

export function createEngineClient(options: EngineOptions): EngineClient {
  const client = createLatestWinsClient<CalculateJob, Calculation>({
    startWorker: createEngineWorker,
    runOnThread: (job) => calculate(job.text),
    budgetMs: options.budgetMs,
    staleAfterMs: options.staleAfterMs,
  });
  return {
    request(text, answer) {
      client.request({ kind: 'calculate', text }, (result) =>
        answer(result.kind === 'done' ? { kind: 'done', calculation: result.result } : result),
      );
    },
    warm: () => client.warm(),
    dispose: () => client.dispose(),
  };
}
