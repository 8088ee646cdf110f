// idleSlices (src/ui/idle.ts) cuts deferred work into slices, each its own task: a slice ends
// when its budget is spent or the idle period runs short, and the next one waits for the next idle
// period. Driven here with a clock and an idle queue the test advances by hand: each unit of work
// "takes" 3 ms of the clock.
import { afterAll, beforeEach, describe, expect, it, vi } from 'vitest';

/** Idle callbacks asked for and not yet run, by id. */
const queue = new Map<number, { run: (deadline: IdleDeadline) => void; timeout?: number }>();
let nextId = 1;
let clock = 0;

// Stubbed before the module is imported (below): it reads whether the browser has the API.
vi.stubGlobal(
  'requestIdleCallback',
  (run: (deadline: IdleDeadline) => void, options?: IdleRequestOptions) => {
    queue.set(nextId, { run, timeout: options?.timeout });
    return nextId++;
  },
);
vi.stubGlobal('cancelIdleCallback', (id: number) => queue.delete(id));
vi.spyOn(performance, 'now').mockImplementation(() => clock);

afterAll(() => {
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});
beforeEach(() => {
  queue.clear();
  clock = 0;
});

/** Runs the one idle callback waiting, with `remaining` ms of idle time (the clock does not stop). */
function idle(remaining: number, didTimeout = false): void {
  expect(queue.size).toBe(1);
  const [id, { run }] = [...queue][0]!;
  queue.delete(id);
  const end = clock + remaining;
  run({ didTimeout, timeRemaining: () => Math.max(0, end - clock) });
}

/** `units` units of work of 3 ms each; `done` counts those done. */
function work(units: number) {
  const state = { done: 0 };
  const step = () => {
    if (state.done === units) return false;
    state.done++;
    clock += 3;
    return true;
  };
  return { state, step };
}

describe('idleSlices', async () => {
  const { idleSlices } = await import('../../src/ui/idle');

  it('runs a slice now within its budget, the rest in idle periods, each within the slice time', () => {
    const { state, step } = work(10);
    const slices = idleSlices(step, 1000);
    slices.runNow(5); // 3 ms, then 6 ms ≥ 5: two units
    expect(state.done).toBe(2);
    idle(50); // a long idle period still ends the slice at its time (8 ms: three units)
    expect(state.done).toBe(5);
    idle(50);
    expect(state.done).toBe(8);
    idle(50); // the last two, then nothing more is asked for
    expect(state.done).toBe(10);
    expect(queue.size).toBe(0);
  });

  it('ends a slice early when the idle period runs short, and goes on in the next one', () => {
    const { state, step } = work(4);
    const slices = idleSlices(step, 1000);
    slices.start();
    expect(state.done).toBe(0); // nothing before the page is idle
    idle(6); // one unit leaves 3 ms, below the slack kept for the browser
    expect(state.done).toBe(1);
    idle(6);
    expect(state.done).toBe(2);
  });

  it('asks for the next idle period within what is left of its timeout', () => {
    const { step } = work(100);
    const slices = idleSlices(step, 1000);
    slices.start();
    expect([...queue.values()][0]!.timeout).toBe(1000);
    clock = 400;
    idle(2, true); // overdue: the slice runs its full time although the page is not idle
    expect(clock).toBe(409);
    expect([...queue.values()][0]!.timeout).toBe(1000 - 409);
  });

  it('does nothing more once stopped, and starts again when asked', () => {
    const { state, step } = work(10);
    const slices = idleSlices(step, 1000);
    slices.start();
    slices.stop();
    expect(queue.size).toBe(0);
    expect(state.done).toBe(0);
    slices.start();
    slices.start(); // one request at a time
    expect(queue.size).toBe(1);
    idle(50);
    expect(state.done).toBe(3);
  });
});
