// The calculator's line to the engine worker (src/ui/engine): one expression at a time, the newest
// wins; a calculation that has run for long when the student types on is stopped (the worker is
// restarted), so that the newest input is always answered soon. Without workers the engine runs on
// the page's thread, as before. The queue, budget and fallback are latest-wins-worker.ts's.
//
// The worker's client is loaded with the first request or warm-up, not with the page: the first
// derivation is calculated on the page's thread (calculator-view.ts), so its paint need not wait
// for these scripts.
import { calculateWithin, type Calculation } from '../../../symbolic';
import type { EngineJob } from '../../engine/engine-worker';
import type { LatestWinsAnswer, LatestWinsClient } from '../../engine/latest-wins-worker';
import {
  workOut,
  type LatexOptions,
  type WorkedCalculation,
  type WrittenOutput,
} from '../../engine/written-output';
import { createThreadCost, type ThreadBound } from './thread-cost';

/**
 * What a request ends in: the calculation and its output as text (its LaTeX for the options asked
 * for; null when the calculation failed), or `too-long` when the engine ran out of time.
 */
export type EngineAnswer =
  | { readonly kind: 'done'; readonly calculation: Calculation; readonly written: WrittenOutput | null }
  | { readonly kind: 'too-long' };

export interface EngineOptions {
  /** A calculation running longer is stopped and answered `too-long`. */
  readonly budgetMs: number;
  /** A running calculation older than this is stopped when a newer expression arrives. */
  readonly staleAfterMs: number;
}

export interface EngineClient {
  /**
   * Calculates `text` and writes its output, the LaTeX for `latex`; `answer` is called once, unless a newer
   * request supersedes this one.
   */
  request(text: string, latex: LatexOptions, answer: (result: EngineAnswer) => void): void;
  /** Whether `text` is of a kind the page's thread calculated (or the worker answered) quickly. */
  cheap(text: string): boolean;
  /**
   * Calculates `text` on the page's thread now, within `bound` (null if it needs more: then the
   * kind counts as costly; or if it is longer than the bound, untried); supersedes any request
   * still out.
   */
  calculateHere(text: string, bound: ThreadBound): Calculation | null;
  /** Starts the worker ahead of the first request. */
  warm(): void;
  dispose(): void;
}

type CalculateJob = Extract<EngineJob, { kind: 'calculate' }>;
type Client = LatestWinsClient<CalculateJob, WorkedCalculation>;

const answerOf = (result: LatestWinsAnswer<WorkedCalculation>): EngineAnswer =>
  result.kind === 'done'
    ? { kind: 'done', calculation: result.result.calculation, written: result.result.written }
    : result;

async function loadClient(options: EngineOptions): Promise<Client> {
  const [{ createLatestWinsClient }, { createEngineWorker }] = await Promise.all([
    import('../../engine/latest-wins-worker'),
    import('../../engine/engine-worker-factory'),
  ]);
  return createLatestWinsClient<CalculateJob, WorkedCalculation>({
    startWorker: createEngineWorker,
    runOnThread: (job) => workOut(job.text, job.latex),
    budgetMs: options.budgetMs,
    staleAfterMs: options.staleAfterMs,
  });
}

/** The client on the page's thread alone, for when the worker's client cannot load. */
const onThread: Client = {
  request(job, answer) {
    const result = workOut(job.text, job.latex);
    answer({ kind: 'done', result, ms: result.ms });
  },
  warm() {},
  dispose() {},
};

export function createEngineClient(options: EngineOptions): EngineClient {
  let client: Promise<Client> | null = null;
  let disposed = false;
  /** The client once loaded: a request then goes to the worker before `request` returns. */
  let loaded: Client | null = null;
  /** The newest request: the only one answered (an older answer is stale). */
  let newest = 0;
  const costs = createThreadCost();
  const ready = () =>
    (client ??= loadClient(options)
      .catch(() => onThread)
      .then((c) => (loaded = c)));
  return {
    request(text, latex, answer) {
      if (disposed) return;
      const job = { kind: 'calculate', text, latex } as const;
      const mine = ++newest;
      const reply = (result: LatestWinsAnswer<WorkedCalculation>) => {
        if (mine !== newest) return; // answered on this thread since
        // The calculation's own time (the page would write the LaTeX of its own run as well).
        if (result.kind === 'done') costs.took(text, result.result.ms);
        answer(answerOf(result));
      };
      if (loaded) return loaded.request(job, reply);
      void ready().then((c) => {
        if (!disposed && mine === newest) c.request(job, reply); // else a newer request came
      });
    },
    cheap: (text) => costs.cheap(text),
    calculateHere(text, bound) {
      newest++;
      if (text.length > bound.length) return null;
      const start = performance.now();
      const calculation = calculateWithin(text, bound.work, bound.time);
      costs.took(text, calculation ? performance.now() - start : Infinity);
      return calculation;
    },
    warm() {
      if (!disposed) void ready().then((c) => !disposed && c.warm());
    },
    dispose() {
      disposed = true;
      void client?.then((c) => c.dispose());
    },
  };
}
