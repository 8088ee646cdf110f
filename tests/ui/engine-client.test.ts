// The calculator's engine client (src/ui/calculator/engine/engine-client.ts) loads the worker's
// client on first use. Node has no Worker, so its requests run on this thread, which is what makes
// the answers here checkable against the engine itself; where the order of a worker's answer and
// the page's own matters, a worker the test answers by hand stands in for the engine worker.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createEngineClient, type EngineAnswer } from '../../src/ui/calculator/engine/engine-client';
import { calculate } from '../../src/symbolic';
import { derivationStepLines } from '../../src/render/latex';
import { workOut, type LatexOptions } from '../../src/ui/engine/written-output';
import { UNBOUNDED } from '../../src/ui/calculator/engine/thread-cost';

const OPTIONS = { budgetMs: 3000, staleAfterMs: 50 };
/** The reading options the LaTeX is asked for. */
const LATEX: LatexOptions = { notation: 'bracket', numbers: 'exact', lang: 'de' };

/** The request posted to a worker (latest-wins-worker.ts's message). */
interface Posted {
  readonly id: number;
  readonly request: { readonly text: string; readonly latex: LatexOptions };
}

/** A worker that answers only when the test says so, with the engine's own calculation. */
class FakeWorker {
  readonly posted: Posted[] = [];
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onerror: ((event: unknown) => void) | null = null;
  postMessage(message: Posted): void {
    this.posted.push(message);
  }
  terminate(): void {}
  /** Says it has loaded its script, as the engine worker does first. */
  ready(): void {
    this.onmessage?.({ data: { ready: true } });
  }
  /** Answers the last request posted to it. */
  reply(): void {
    const { id, request } = this.posted.at(-1)!;
    this.onmessage?.({ data: { id, result: workOut(request.text, request.latex), ms: 1 } });
  }
}

/** The fake workers started, newest last: the engine client's factory is replaced by one that starts them. */
const workers = vi.hoisted(() => [] as FakeWorker[]);
vi.mock('../../src/ui/engine/engine-worker-factory', () => ({
  createEngineWorker: () => {
    const worker = new FakeWorker();
    workers.push(worker);
    return worker;
  },
}));

/** The answer to `text` (the test times out if it never comes). */
function answerTo(client: ReturnType<typeof createEngineClient>, text: string) {
  return new Promise<EngineAnswer>((resolve) => client.request(text, LATEX, resolve));
}

describe('the engine client', () => {
  afterEach(() => {
    vi.restoreAllMocks();
    vi.unstubAllGlobals();
    workers.length = 0;
  });

  /** A client whose worker (a fake one) has loaded; requests go to it from now on. */
  async function withWorker() {
    vi.stubGlobal('Worker', FakeWorker);
    const client = createEngineClient(OPTIONS);
    client.warm();
    await vi.waitFor(() => expect(workers).toHaveLength(1));
    const worker = workers[0]!;
    worker.ready();
    return { client, worker };
  }

  it('passes on the worker’s answer to the newest request', async () => {
    const { client, worker } = await withWorker();
    const answered: EngineAnswer[] = [];
    client.request('(1 + i)(1 + j)', LATEX, (answer) => answered.push(answer));
    expect(worker.posted.map((p) => p.request)).toEqual([
      { kind: 'calculate', text: '(1 + i)(1 + j)', latex: LATEX },
    ]);
    worker.reply();
    const calculation = calculate('(1 + i)(1 + j)');
    expect(answered).toMatchObject([{ kind: 'done', calculation }]);
    // With the lines as the page would write them for the options asked for (bracket notation).
    const lines = calculation.ok && derivationStepLines(calculation.derivation, { ...LATEX, marks: 'html' });
    const answer = answered[0]!;
    expect(answer.kind === 'done' && answer.written?.lines).toEqual(lines);
    expect(lines && lines.at(-1)).toContain('\\left[');
    client.dispose();
  });

  it('drops a worker’s answer that comes after the page answered a newer input itself', async () => {
    const { client, worker } = await withWorker();
    const answered: string[] = [];
    client.request('(1 + i)(1 + j)', LATEX, () => answered.push('(1 + i)(1 + j)'));
    expect(client.calculateHere('2 + k', UNBOUNDED)).toEqual(calculate('2 + k'));
    worker.reply(); // late: the student sees 2 + k's answer, which must stay
    expect(answered).toEqual([]);
    client.dispose();
  });

  it('answers a request with the engine’s calculation once its client has loaded', async () => {
    const client = createEngineClient(OPTIONS);
    const answer = await answerTo(client, '(1 + j + k)(1 + i)');
    expect(answer).toMatchObject({ kind: 'done', calculation: calculate('(1 + j + k)(1 + i)') });
    client.dispose();
  });

  it('answers only the newest of the requests made while its client loads', async () => {
    const client = createEngineClient(OPTIONS);
    const answered: string[] = [];
    client.request('1 + i', LATEX, () => answered.push('1 + i'));
    client.request('2 + j', LATEX, () => answered.push('2 + j'));
    const last = await answerTo(client, '3 + k');
    expect(last.kind === 'done' && last.calculation.ok && last.calculation.derivation).toEqual(
      (calculate('3 + k') as Extract<ReturnType<typeof calculate>, { ok: true }>).derivation,
    );
    expect(answered).toEqual([]);
    client.dispose();
  });

  it('answers nothing after it was disposed', async () => {
    const client = createEngineClient(OPTIONS);
    const answered: string[] = [];
    client.request('1 + i', LATEX, () => answered.push('1 + i'));
    client.dispose();
    // Another client's answer comes after the first one's load would have: by then it had answered.
    await answerTo(createEngineClient(OPTIONS), '1 + i');
    expect(answered).toEqual([]);
  });

  it('calculates on this thread at once, and drops the answer to a request still out', async () => {
    const client = createEngineClient(OPTIONS);
    const answered: string[] = [];
    client.request('1 + i', LATEX, () => answered.push('1 + i'));
    expect(client.calculateHere('2 + j', UNBOUNDED)).toEqual(calculate('2 + j'));
    await answerTo(createEngineClient(OPTIONS), '1 + i');
    expect(answered).toEqual([]);
    client.dispose();
  });

  it('calculates here only within the work allowed, and answers null beyond', () => {
    const client = createEngineClient(OPTIONS);
    const text = '(a + bi)(c + dj)';
    // the least bound that holds it: at least the expansion's 2 × 2 term products
    const within = (work: number) => client.calculateHere(text, { ...UNBOUNDED, work });
    let needed = 0;
    while (within(needed) === null) needed++;
    expect(needed).toBeGreaterThanOrEqual(4);
    expect(within(needed)).toEqual(calculate(text));
    expect(within(needed - 1)).toBeNull();
    client.dispose();
  });

  it('does not try an input longer than the bound, and leaves its kind unjudged', () => {
    const client = createEngineClient(OPTIONS);
    const text = '1 + i';
    expect(client.calculateHere(text, { ...UNBOUNDED, length: text.length })).toEqual(calculate(text));
    expect(client.cheap('2 + i')).toBe(true);
    const longer = '1 + i + j';
    expect(client.calculateHere(longer, { ...UNBOUNDED, length: longer.length - 1 })).toBeNull();
    expect(client.cheap(longer)).toBe(false); // not seen: the worker's answer will tell
    client.dispose();
  });

  it('stops a calculation here that runs past the bound’s time, and calls its kind costly', () => {
    const client = createEngineClient(OPTIONS);
    // Each reading of the clock 100 ms after the last: every multiplication begins after 25 ms.
    let now = 0;
    vi.spyOn(performance, 'now').mockImplementation(() => (now += 100));
    const text = '(a + bi)(c + dj)';
    const within = (after: number) => client.calculateHere(text, { ...UNBOUNDED, time: { ms: 25, after } });
    expect(within(0)).toBeNull();
    expect(client.cheap(text)).toBe(false);
    // Not cut while it has spent fewer products than the bound lets it take its time for.
    expect(within(Infinity)).toEqual(calculate(text));
    client.dispose();
  });
});
