// A Web Worker behind a "latest wins" queue, both sides of it: the page's client and the worker's
// loop. The page asks for one thing at a time; what the student typed last is what must be answered
// soon, so:
// - a request made while another runs waits, replacing any older waiting one, and the running
//   one's answer is then dropped as stale;
// - a running request older than `staleAfterMs` is not waited for: the worker is stopped, a fresh
//   one started, and the newest request goes to it (cancel by restart: a worker cannot be
//   interrupted otherwise);
// - a request that runs longer than `budgetMs` is stopped the same way and answered `too-long`; the
//   time counts from the worker's `ready` message, so that loading its script is not charged to it;
// - without workers (none in this browser, the constructor throws, or the script fails to load,
//   e.g. under a strict page policy) every request runs on the page's thread instead.

/**
 * What a request ends in: the worker's result and the time the work took where it ran (ms, without
 * the messages), or `too-long` when it ran out of time.
 */
export type LatestWinsAnswer<Result> =
  { readonly kind: 'done'; readonly result: Result; readonly ms: number } | { readonly kind: 'too-long' };

export interface LatestWinsOptions<Request, Result> {
  /** Starts the worker (a script that calls `serveLatestWins`); may throw. */
  readonly startWorker: () => Worker;
  /** The same work on the page's thread, for when no worker can run. */
  readonly runOnThread: (request: Request) => Result;
  /** A request running longer is stopped and answered `too-long`. */
  readonly budgetMs: number;
  /** A running request older than this is stopped when a newer one arrives (default: never). */
  readonly staleAfterMs?: number;
}

export interface LatestWinsClient<Request, Result> {
  /** Runs `request`; `answer` is called once, unless a newer request supersedes this one. */
  request(request: Request, answer: (answer: LatestWinsAnswer<Result>) => void): void;
  /** Starts the worker ahead of the first request (it loads its script meanwhile). */
  warm(): void;
  /** Stops the worker; later requests are not answered. */
  dispose(): void;
}

/** The messages between the two sides. */
interface Posted<Request> {
  readonly id: number;
  readonly request: Request;
}
type Reply<Result> =
  { readonly ready: true } | { readonly id: number; readonly result: Result; readonly ms: number };

interface Job<Request, Result> {
  readonly id: number;
  readonly request: Request;
  readonly answer: (answer: LatestWinsAnswer<Result>) => void;
}

/**
 * The worker's side: answers every posted request with `handle`, after saying it has loaded. A
 * handler that fails is rethrown as the worker's error, on which the page takes over the work.
 */
export function serveLatestWins<Request, Result>(
  handle: (request: Request) => Result | Promise<Result>,
): void {
  const post = (reply: Reply<Result>) => self.postMessage(reply);
  self.onmessage = (event: MessageEvent<Posted<Request>>) => {
    const { id, request } = event.data;
    const start = performance.now();
    const result = handle(request);
    if (!(result instanceof Promise)) return post({ id, result, ms: performance.now() - start });
    result.then(
      (value) => post({ id, result: value, ms: performance.now() - start }),
      (error: unknown) =>
        setTimeout(() => {
          throw error;
        }),
    );
  };
  // Loaded: from now on a request's time is the work's own (the page's budget starts here).
  post({ ready: true });
}

/** The page's side. The worker is started when first needed (or by `warm`), not before. */
export function createLatestWinsClient<Request, Result>(
  options: LatestWinsOptions<Request, Result>,
): LatestWinsClient<Request, Result> {
  const staleAfterMs = options.staleAfterMs ?? Infinity;
  let worker: Worker | null = null;
  /** The worker has loaded its script. */
  let ready = false;
  /** No worker can run here: every request runs on the page's thread from now on. */
  let onThread = false;
  let disposed = false;
  let running: (Job<Request, Result> & { startedAt: number }) | null = null;
  let waiting: Job<Request, Result> | null = null;
  let budget: ReturnType<typeof setTimeout> | undefined;
  let nextId = 1;

  const stopWorker = () => {
    clearTimeout(budget);
    worker?.terminate();
    worker = null;
    ready = false;
  };

  const startWorker = () => {
    if (worker || onThread || disposed) return;
    try {
      worker = typeof Worker === 'undefined' ? null : options.startWorker();
    } catch {
      worker = null;
    }
    if (!worker) {
      onThread = true;
      return;
    }
    worker.onmessage = (event: MessageEvent<Reply<Result>>) => onReply(event.data);
    // The worker's script could not load (or it threw): the page's thread takes over.
    worker.onerror = () => {
      stopWorker();
      onThread = true;
      if (running) waiting ??= running;
      running = null;
      runNext();
    };
  };

  const finish = (answer: LatestWinsAnswer<Result>) => {
    clearTimeout(budget);
    const job = running;
    running = null;
    // A newer request is waiting: this answer is stale, the newer one is what the student sees.
    if (job && !waiting) job.answer(answer);
    runNext();
  };

  const startBudget = () => {
    clearTimeout(budget);
    budget = setTimeout(() => {
      stopWorker();
      startWorker();
      finish({ kind: 'too-long' });
    }, options.budgetMs);
  };

  function onReply(reply: Reply<Result>): void {
    if ('ready' in reply) {
      ready = true;
      if (!running) return;
      running.startedAt = performance.now();
      startBudget();
    } else if (reply.id === running?.id) {
      finish({ kind: 'done', result: reply.result, ms: reply.ms });
    }
  }

  function runNext(): void {
    if (running || !waiting || disposed) return;
    const job = waiting;
    waiting = null;
    startWorker();
    if (!worker) {
      const start = performance.now();
      const result = options.runOnThread(job.request);
      job.answer({ kind: 'done', result, ms: performance.now() - start });
      return;
    }
    running = { ...job, startedAt: performance.now() };
    const posted: Posted<Request> = { id: job.id, request: job.request };
    worker.postMessage(posted);
    if (ready) startBudget();
  }

  return {
    request(request, answer) {
      if (disposed) return;
      waiting = { id: nextId++, request, answer };
      // (A worker still loading its script is left to load: a fresh one would only start over.)
      if (running && ready && performance.now() - running.startedAt > staleAfterMs) {
        running = null;
        stopWorker();
      }
      runNext();
    },
    warm: startWorker,
    dispose() {
      disposed = true;
      stopWorker();
      running = null;
      waiting = null;
    },
  };
}
