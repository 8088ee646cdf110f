// The calculator's engine client (src/ui/calculator/engine/engine-client.ts) loads the worker's
// client on first use. Node has no Worker, so its requests run on this thread, which is what makes
// the answers here checkable against the engine itself.
import { describe, expect, it } from 'vitest';
import { createEngineClient, type EngineAnswer } from '../../src/ui/calculator/engine/engine-client';
import { calculate } from '../../src/symbolic';

const OPTIONS = { budgetMs: 3000, staleAfterMs: 50 };

/** The answer to `text` (the test times out if it never comes). */
function answerTo(client: ReturnType<typeof createEngineClient>, text: string) {
  return new Promise<EngineAnswer>((resolve) => client.request(text, resolve));
}

describe('the engine client', () => {
  it('answers a request with the engine’s calculation once its client has loaded', async () => {
    const client = createEngineClient(OPTIONS);
    const answer = await answerTo(client, '(1 + j + k)(1 + i)');
    expect(answer).toEqual({ kind: 'done', calculation: calculate('(1 + j + k)(1 + i)') });
    client.dispose();
  });

  it('answers only the newest of the requests made while its client loads', async () => {
    const client = createEngineClient(OPTIONS);
    const answered: string[] = [];
    client.request('1 + i', () => answered.push('1 + i'));
    client.request('2 + j', () => answered.push('2 + j'));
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
    client.request('1 + i', () => answered.push('1 + i'));
    client.dispose();
    // Another client's answer comes after the first one's load would have: by then it had answered.
    await answerTo(createEngineClient(OPTIONS), '1 + i');
    expect(answered).toEqual([]);
  });

  it('calculates on this thread at once, and drops the answer to a request still out', async () => {
    const client = createEngineClient(OPTIONS);
    const answered: string[] = [];
    client.request('1 + i', () => answered.push('1 + i'));
    expect(client.calculateHere('2 + j', Infinity)).toEqual(calculate('2 + j'));
    await answerTo(createEngineClient(OPTIONS), '1 + i');
    expect(answered).toEqual([]);
    client.dispose();
  });

  it('calculates here only within the work allowed, and answers null beyond', () => {
    const client = createEngineClient(OPTIONS);
    const text = '(a + bi)(c + dj)';
    // the least bound that holds it: at least the expansion's 2 × 2 term products
    let needed = 0;
    while (client.calculateHere(text, needed) === null) needed++;
    expect(needed).toBeGreaterThanOrEqual(4);
    expect(client.calculateHere(text, needed)).toEqual(calculate(text));
    expect(client.calculateHere(text, needed - 1)).toBeNull();
    client.dispose();
  });
});
