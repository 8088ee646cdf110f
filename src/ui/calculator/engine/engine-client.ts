// The calculator's line to the engine worker. One expression at a time: a newer one replaces the
// one waiting, and a calculation that has run for long when the student types on is stopped (the
// worker is terminated and a fresh one started), so that the newest input is always answered soon.
// Without workers (or if one cannot start) the engine runs on the page's thread, as before.
import { calculate, type Calculation } from '../../../symbolic';
import type { EngineRequest } from './engine-worker';
import { createEngineWorker } from './engine-worker-factory';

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

interface Job {
  readonly id: number;
  readonly text: string;
  readonly answer: (result: EngineAnswer) => void;
}

function startWorker(): Worker | null {
  try {
    return typeof Worker === 'undefined' ? null : createEngineWorker();
  } catch {
    return null;
  }
}

export function createEngineClient(options: EngineOptions): EngineClient {
  // Started when first needed (or warmed up once the page is idle), not before the first derivation.
  let worker: Worker | null = null;
  let started = false;
  let nextId = 1;
  let running: (Job & { readonly started: number }) | null = null;
  let waiting: Job | null = null;
  let budget = 0;
  /** The worker has loaded its script: a request's time is then the engine's own. */
  let ready = false;

  const listen = () => {
    if (!worker) return;
    worker.onmessage = onMessage;
    // The worker's script could not load (a strict page policy): the page's thread takes over.
    worker.onerror = () => {
      worker?.terminate();
      worker = null;
      if (running) waiting ??= running;
      running = null;
      clearTimeout(budget);
      runNext();
    };
  };
  const restart = () => {
    ready = false;
    worker?.terminate();
    worker = startWorker();
    listen();
  };

  const finish = (result: EngineAnswer) => {
    clearTimeout(budget);
    const job = running;
    running = null;
    // A newer expression is waiting: this answer is stale, the newer one is what the student sees.
    if (job && !waiting) job.answer(result);
    runNext();
  };

  const startBudget = () => {
    clearTimeout(budget);
    budget = window.setTimeout(() => {
      restart();
      finish({ kind: 'too-long' });
    }, options.budgetMs);
  };

  function onMessage(event: MessageEvent<{ id?: number; ready?: true; calculation: Calculation }>): void {
    if (event.data.ready) {
      ready = true;
      if (!running) return;
      running = { ...running, started: performance.now() };
      startBudget();
    } else if (event.data.id === running?.id) {
      finish({ kind: 'done', calculation: event.data.calculation });
    }
  }

  const start = () => {
    if (started) return;
    started = true;
    worker = startWorker();
    listen();
  };

  function runNext(): void {
    start();
    if (running || !waiting) return;
    const job = waiting;
    waiting = null;
    if (!worker) {
      job.answer({ kind: 'done', calculation: calculate(job.text) });
      return;
    }
    running = { ...job, started: performance.now() };
    const message: EngineRequest = { id: job.id, text: job.text };
    worker.postMessage(message);
    if (ready) startBudget();
  }

  return {
    warm: start,
    request(text, answer) {
      waiting = { id: nextId++, text, answer };
      // (A worker still loading its script is left to load: a fresh one would only start over.)
      if (running && ready && performance.now() - running.started > options.staleAfterMs) {
        clearTimeout(budget);
        running = null;
        restart();
      }
      runNext();
    },
    dispose() {
      clearTimeout(budget);
      worker?.terminate();
      worker = null;
    },
  };
}
