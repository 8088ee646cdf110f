// The latest-wins worker client (src/ui/engine/latest-wins-worker.ts) against a worker the test
// drives by hand: which requests are posted, which answers reach the page, when the worker is
// stopped and replaced, and when the page's thread takes over.
import fc from 'fast-check';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  createLatestWinsClient,
  serveLatestWins,
  type LatestWinsAnswer,
  type LatestWinsOptions,
} from '../../src/ui/engine/latest-wins-worker';

interface Posted {
  readonly id: number;
  readonly request: string;
}

/** A worker whose messages the test sends: `ready()`, then `reply()` to what it was last given. */
class FakeWorker {
  readonly posted: Posted[] = [];
  terminated = false;
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onerror: ((event: unknown) => void) | null = null;
  postMessage(message: Posted): void {
    this.posted.push(message);
  }
  terminate(): void {
    this.terminated = true;
  }
  ready(): void {
    this.onmessage?.({ data: { ready: true } });
  }
  /** Answers the last request posted to it, as the engine would: with its own result. */
  reply(): void {
    const last = this.posted.at(-1)!;
    this.onmessage?.({ data: { id: last.id, result: `worker:${last.request}`, ms: 1 } });
  }
  /** The script failed to load (or threw). */
  fail(): void {
    this.onerror?.(new Error('script failed'));
  }
}

const BUDGET = 1000;
let workers: FakeWorker[];
const worker = () => workers.at(-1)!;
/** What the newest worker was given, in order. */
const postedTo = () => worker().posted.map((p) => p.request);

function client(options: Partial<LatestWinsOptions<string, string>> = {}) {
  return createLatestWinsClient<string, string>({
    startWorker: () => {
      const started = new FakeWorker();
      workers.push(started);
      return started as unknown as Worker;
    },
    runOnThread: (request) => `thread:${request}`,
    budgetMs: BUDGET,
    ...options,
  });
}

/** Collects every answer with the request it belongs to. */
function recorder() {
  const answers: [string, LatestWinsAnswer<string>][] = [];
  return {
    answers,
    for: (request: string) => (answer: LatestWinsAnswer<string>) => answers.push([request, answer]),
  };
}

/**
 * The set-up every test starts from: a client, a recorder of its answers and `ask(request)`, which
 * sends a request whose answers the recorder keeps. `warm`: the worker was started and has loaded
 * before the first request.
 */
function setUp(options: Partial<LatestWinsOptions<string, string>> = {}, warm = false) {
  const engine = client(options);
  const log = recorder();
  if (warm) {
    engine.warm();
    worker().ready();
  }
  return { engine, log, ask: (request: string) => engine.request(request, log.for(request)) };
}

beforeEach(() => {
  workers = [];
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'performance'] });
  vi.stubGlobal('Worker', FakeWorker);
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('the latest-wins client, newest request wins', () => {
  it('starts no worker before it is needed, and one on warm()', () => {
    const engine = client();
    expect(workers).toHaveLength(0);
    engine.warm();
    engine.warm();
    expect(workers).toHaveLength(1);
  });

  it('answers one request with the worker result', () => {
    const { log, ask } = setUp();
    ask('a');
    worker().ready();
    expect(postedTo()).toEqual(['a']);
    worker().reply();
    expect(log.answers).toEqual([['a', { kind: 'done', result: 'worker:a', ms: 1 }]]);
  });

  it('keeps only the newest waiting request and drops the answer a newer one made stale', () => {
    const { log, ask } = setUp({}, true);
    ask('a');
    ask('b');
    ask('c');
    // a runs; b was replaced by c before it was posted
    expect(postedTo()).toEqual(['a']);
    worker().reply();
    expect(log.answers).toEqual([]);
    expect(postedTo()).toEqual(['a', 'c']);
    worker().reply();
    expect(log.answers).toEqual([['c', { kind: 'done', result: 'worker:c', ms: 1 }]]);
    expect(workers).toHaveLength(1);
  });

  it('ignores an answer whose id is not the running request', () => {
    const { log, ask } = setUp({}, true);
    ask('a');
    worker().onmessage?.({ data: { id: 999, result: 'from elsewhere' } });
    expect(log.answers).toEqual([]);
    worker().reply();
    expect(log.answers).toEqual([['a', { kind: 'done', result: 'worker:a', ms: 1 }]]);
  });

  it('restarts the worker for a newer request when the running one is stale', () => {
    const { log, ask } = setUp({ staleAfterMs: 50 }, true);
    ask('a');
    vi.advanceTimersByTime(20);
    ask('b');
    // a has run only 20 ms: b waits for it
    expect(workers).toHaveLength(1);
    vi.advanceTimersByTime(40);
    ask('c');
    // a has run 60 ms: stopped, c goes to a fresh worker once it has loaded
    expect(workers).toHaveLength(2);
    expect(workers[0]!.terminated).toBe(true);
    expect(postedTo()).toEqual(['c']);
    worker().ready();
    worker().reply();
    expect(log.answers).toEqual([['c', { kind: 'done', result: 'worker:c', ms: 1 }]]);
  });

  it('never restarts without staleAfterMs: a newer request waits', () => {
    const { log, ask } = setUp({}, true);
    ask('a');
    vi.advanceTimersByTime(BUDGET - 1);
    ask('b');
    expect(workers).toHaveLength(1);
    worker().reply();
    worker().reply();
    expect(log.answers).toEqual([['b', { kind: 'done', result: 'worker:b', ms: 1 }]]);
  });
});

describe('the latest-wins client, time budget', () => {
  it('answers too-long when the budget is exceeded and replaces the worker', () => {
    const { log, ask } = setUp({}, true);
    ask('slow');
    vi.advanceTimersByTime(BUDGET - 1);
    expect(log.answers).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(log.answers).toEqual([['slow', { kind: 'too-long' }]]);
    expect(workers[0]!.terminated).toBe(true);
    // a fresh worker loads at once, and answers the next request
    expect(workers).toHaveLength(2);
    ask('next');
    worker().ready();
    worker().reply();
    expect(log.answers.at(-1)).toEqual(['next', { kind: 'done', result: 'worker:next', ms: 1 }]);
  });

  it('counts the budget from the worker ready message, not while its script loads', () => {
    const { log, ask } = setUp();
    ask('a');
    vi.advanceTimersByTime(5 * BUDGET);
    expect(log.answers).toEqual([]);
    worker().ready();
    vi.advanceTimersByTime(BUDGET - 1);
    worker().reply();
    expect(log.answers).toEqual([['a', { kind: 'done', result: 'worker:a', ms: 1 }]]);
  });

  it('answers the newer request, not too-long, when the stale one runs out of time', () => {
    const { log, ask } = setUp({}, true);
    ask('a');
    ask('b');
    vi.advanceTimersByTime(BUDGET);
    expect(log.answers).toEqual([]);
    expect(postedTo()).toEqual(['b']);
    worker().ready();
    worker().reply();
    expect(log.answers).toEqual([['b', { kind: 'done', result: 'worker:b', ms: 1 }]]);
  });
});

describe('the latest-wins client, on the page thread', () => {
  it('runs on the page when the browser has no Worker', () => {
    vi.stubGlobal('Worker', undefined);
    const { log, ask } = setUp();
    ask('a');
    expect(log.answers).toEqual([['a', { kind: 'done', result: 'thread:a', ms: expect.any(Number) }]]);
    expect(workers).toHaveLength(0);
  });

  it('runs on the page when the worker cannot be constructed', () => {
    const { log, ask } = setUp({
      startWorker: () => {
        throw new Error('blocked by the page policy');
      },
    });
    ask('a');
    ask('b');
    expect(log.answers.map(([, answer]) => answer)).toEqual([
      { kind: 'done', result: 'thread:a', ms: expect.any(Number) },
      { kind: 'done', result: 'thread:b', ms: expect.any(Number) },
    ]);
  });

  it('takes over the running request when the worker script fails, and stays on the page', () => {
    const { log, ask } = setUp();
    ask('a');
    worker().fail();
    expect(log.answers).toEqual([['a', { kind: 'done', result: 'thread:a', ms: expect.any(Number) }]]);
    expect(workers[0]!.terminated).toBe(true);
    ask('b');
    expect(log.answers.at(-1)).toEqual(['b', { kind: 'done', result: 'thread:b', ms: expect.any(Number) }]);
    expect(workers).toHaveLength(1);
  });

  it('runs only the newest request on the page when a newer one waited', () => {
    const { log, ask } = setUp({}, true);
    ask('a');
    ask('b');
    worker().fail();
    expect(log.answers).toEqual([['b', { kind: 'done', result: 'thread:b', ms: expect.any(Number) }]]);
  });
});

describe('the latest-wins client, disposed', () => {
  it('stops the worker and answers nothing more', () => {
    const { engine, log, ask } = setUp();
    ask('a');
    worker().ready();
    engine.dispose();
    expect(worker().terminated).toBe(true);
    worker().reply();
    ask('b');
    vi.advanceTimersByTime(10 * BUDGET);
    expect(log.answers).toEqual([]);
    expect(workers).toHaveLength(1);
  });
});

describe('the latest-wins client, any order of events', () => {
  type Step = { kind: 'request' } | { kind: 'ready' } | { kind: 'reply' } | { kind: 'wait'; ms: number };
  const step: fc.Arbitrary<Step> = fc.oneof(
    fc.constant({ kind: 'request' as const }),
    fc.constant({ kind: 'ready' as const }),
    fc.constant({ kind: 'reply' as const }),
    fc.integer({ min: 1, max: 1500 }).map((ms) => ({ kind: 'wait' as const, ms })),
  );

  it('answers each request at most once, never an older after a newer, and always the last', () => {
    fc.assert(
      fc.property(fc.array(step, { maxLength: 40 }), fc.boolean(), (steps, stale) => {
        workers = [];
        const engine = client(stale ? { staleAfterMs: 50 } : {});
        const answered: number[] = [];
        let sent = 0;
        const ask = () => {
          const n = sent++;
          engine.request(`r${n}`, (answer) => {
            answered.push(n);
            if (answer.kind === 'done') expect(answer.result).toBe(`worker:r${n}`);
          });
        };
        const current = () => workers.at(-1);
        for (const s of steps) {
          if (s.kind === 'request') ask();
          else if (s.kind === 'ready') current()?.ready();
          else if (s.kind === 'reply' && current()?.posted.length) current()!.reply();
          else if (s.kind === 'wait') vi.advanceTimersByTime(s.ms);
        }
        ask();
        // Drained: the worker loads and answers whatever it was given last, until nothing is new.
        for (let round = 0; round < 3 && !answered.includes(sent - 1); round++) {
          current()!.ready();
          current()!.reply();
        }
        expect(new Set(answered).size).toBe(answered.length);
        expect([...answered].sort((a, b) => a - b)).toEqual(answered);
        expect(answered.at(-1)).toBe(sent - 1);
        engine.dispose();
        vi.clearAllTimers();
      }),
    );
  });
});

describe('the worker side, serveLatestWins', () => {
  it('says it is ready, then answers each request under its id, sync or async', async () => {
    const posted: unknown[] = [];
    const scope: {
      onmessage: ((event: { data: Posted }) => void) | null;
      postMessage: (m: unknown) => void;
    } = {
      onmessage: null,
      postMessage: (message) => posted.push(message),
    };
    vi.stubGlobal('self', scope);
    serveLatestWins((request: string) =>
      request === 'later' ? Promise.resolve('async') : request.toUpperCase(),
    );
    expect(posted).toEqual([{ ready: true }]);
    scope.onmessage!({ data: { id: 4, request: 'abc' } });
    expect(posted.at(-1)).toEqual({ id: 4, result: 'ABC', ms: expect.any(Number) });
    scope.onmessage!({ data: { id: 5, request: 'later' } });
    await vi.waitFor(() => expect(posted.at(-1)).toEqual({ id: 5, result: 'async', ms: expect.any(Number) }));
  });
});
