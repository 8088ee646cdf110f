// The calculator's line to the engine worker (src/ui/engine): one expression at a time, the newest
// wins; a calculation that has run for long when the student types on is stopped (the worker is
// restarted), so that the newest input is always answered soon. Without workers the engine runs on
// the page's thread, as before. The queue, budget and fallback are latest-wins-worker.ts's.
//
// The worker's client is loaded with the first request or warm-up, not with the page: the first
// derivation is calculated on the page's thread (calculator-view.ts), so its paint need not wait
// for these scripts.
import { calculate, type Calculation } from '../../../symbolic';
import type { EngineJob } from '../../engine/engine-worker';
import type { LatestWinsAnswer, LatestWinsClient } from '../../engine/latest-wins-worker';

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
type Client = LatestWinsClient<CalculateJob, Calculation>;

const answerOf = (result: LatestWinsAnswer<Calculation>): EngineAnswer =>
  result.kind === 'done' ? { kind: 'done', calculation: result.result } : result;

async function loadClient(options: EngineOptions): Promise<Client> {
  const [{ createLatestWinsClient }, { createEngineWorker }] = await Promise.all([
    import('../../engine/latest-wins-worker'),
    import('../../engine/engine-worker-factory'),
  ]);
  return createLatestWinsClient<CalculateJob, Calculation>({
    startWorker: createEngineWorker,
    runOnThread: (job) => calculate(job.text),
    budgetMs: options.budgetMs,
    staleAfterMs: options.staleAfterMs,
  });
}

/** The client on the page's thread alone, for when the worker's client cannot load. */
const onThread: Client = {
  request: (job, answer) => answer({ kind: 'done', result: calculate(job.text) }),
  warm() {},
  dispose() {},
};

export function createEngineClient(options: EngineOptions): EngineClient {
  let client: Promise<Client> | null = null;
  let disposed = false;
  /** The newest request made while the client loads: the only one it is then given. */
  let newest = 0;
  const ready = () => (client ??= loadClient(options).catch(() => onThread));
  return {
    request(text, answer) {
      const mine = ++newest;
      void ready().then((loaded) => {
        if (disposed || mine !== newest) return; // a newer request came while the client loaded
        loaded.request({ kind: 'calculate', text }, (result) => answer(answerOf(result)));
      });
    },
    warm: () => void ready().then((loaded) => !disposed && loaded.warm()),
    dispose() {
      disposed = true;
      void client?.then((loaded) => loaded.dispose());
    },
  };
}
