// The check view's line to its worker. The newest working wins: a request made while another runs
// waits (replacing any older waiting one), and the running one's answer is then dropped as stale.
// A check that runs out of time is stopped (the worker is replaced) and answered `too-long`.
// Without workers (or if one cannot start) the check runs on the page's thread.
import { createCheckJob, type CheckReport, type CheckRequest } from './check-job';
import { createCheckWorker } from './check-worker-factory';

export type CheckAnswer =
  { readonly kind: 'done'; readonly report: CheckReport } | { readonly kind: 'too-long' };

export interface CheckClient {
  /** Checks `request`; `answer` is called once, unless a newer request supersedes this one. */
  request(request: Omit<CheckRequest, 'id'>, answer: (result: CheckAnswer) => void): void;
  dispose(): void;
}

interface Job {
  readonly request: CheckRequest;
  readonly answer: (result: CheckAnswer) => void;
}

function startWorker(): Worker | null {
  try {
    return typeof Worker === 'undefined' ? null : createCheckWorker();
  } catch {
    return null;
  }
}

export function createCheckClient(budgetMs: number): CheckClient {
  let worker: Worker | null = null;
  let ready = false;
  let running: Job | null = null;
  let waiting: Job | null = null;
  let budget = 0;
  let nextId = 1;
  let onThread: ReturnType<typeof createCheckJob> | null = null;

  const finish = (result: CheckAnswer) => {
    clearTimeout(budget);
    const job = running;
    running = null;
    if (job && !waiting) job.answer(result);
    runNext();
  };
  const startBudget = () => {
    clearTimeout(budget);
    budget = window.setTimeout(() => {
      worker?.terminate();
      worker = null;
      finish({ kind: 'too-long' });
    }, budgetMs);
  };
  const start = () => {
    ready = false;
    worker = startWorker();
    if (!worker) return;
    worker.onmessage = (event: MessageEvent<CheckReport | { ready: true }>) => {
      if ('ready' in event.data) {
        ready = true;
        if (running) startBudget();
      } else if (event.data.id === running?.request.id) {
        finish({ kind: 'done', report: event.data });
      }
    };
    // The worker's script could not load (a strict page policy): the page's thread takes over.
    worker.onerror = () => {
      worker?.terminate();
      worker = null;
      onThread ??= createCheckJob();
      if (running) waiting ??= running;
      running = null;
      clearTimeout(budget);
      runNext();
    };
  };

  function runNext(): void {
    if (running || !waiting) return;
    const job = waiting;
    waiting = null;
    if (onThread) {
      job.answer({ kind: 'done', report: onThread(job.request) });
      return;
    }
    if (!worker) start();
    if (!worker) {
      onThread = createCheckJob();
      job.answer({ kind: 'done', report: onThread(job.request) });
      return;
    }
    running = job;
    worker.postMessage(job.request);
    if (ready) startBudget();
  }

  return {
    request(request, answer) {
      waiting = { request: { ...request, id: nextId++ }, answer };
      runNext();
    },
    dispose() {
      clearTimeout(budget);
      worker?.terminate();
      worker = null;
      running = null;
      waiting = null;
    },
  };
}
