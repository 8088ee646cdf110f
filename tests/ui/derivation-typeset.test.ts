// The line typesetter (src/ui/calculator/derivation-typeset.ts) before a keystroke's frame: the
// whole lines in sight go in while its budget (24 ms) lasts, then one idle slice's worth (8 ms,
// src/ui/idle.ts), the rest in idle periods; an item's refill waits for idle time and the latest
// one asked for wins. Driven with a clock and an idle queue advanced by hand (as tests/ui/idle.test.ts),
// KaTeX replaced by a stand-in that "takes" a set time of the clock per formula, and the lines'
// boxes by stand-ins that hold what was typeset into them.
import { afterAll, beforeEach, describe, expect, it, vi } from 'vitest';

const queue = new Map<number, (deadline: IdleDeadline) => void>();
let nextId = 1;
let clock = 0;
/** The clock time each formula takes to typeset (ms). */
let formulaMs = 10;

// Stubbed before the modules are imported (below): idle.ts reads whether the browser has the API.
vi.stubGlobal('requestIdleCallback', (run: (deadline: IdleDeadline) => void) => {
  queue.set(nextId, run);
  return nextId++;
});
vi.stubGlobal('cancelIdleCallback', (id: number) => queue.delete(id));
vi.stubGlobal('addEventListener', () => {});
vi.stubGlobal('removeEventListener', () => {});
vi.spyOn(performance, 'now').mockImplementation(() => clock);

/** A line's box: what was typeset into it, and its attributes. */
interface Box {
  readonly typeset: string[];
  readonly attributes: Map<string, string>;
}

vi.mock('../../src/ui/calculator/limited-math', () => ({
  renderLimitedMath: (element: Box, latex: string) => {
    clock += formulaMs;
    element.typeset.push(latex);
    return false; // as a formula shown as its source: not kept in the typeset cache
  },
  putFormula: (
    element: Box,
    formulas: readonly string[],
    index: number,
    typeset: (into: Box, latex: string) => void,
  ) => typeset(element, formulas[index]!),
}));

function box(): Box & HTMLElement {
  const attributes = new Map<string, string>();
  const stand = {
    typeset: [] as string[],
    attributes,
    isConnected: true,
    setAttribute: (name: string, value: string) => attributes.set(name, value),
    removeAttribute: (name: string) => attributes.delete(name),
    hasAttribute: (name: string) => attributes.has(name),
    contains: (other: unknown) => other === stand,
  };
  return stand as unknown as Box & HTMLElement;
}

/** Runs the one idle callback waiting, with plenty of idle time. */
function idle(): void {
  expect(queue.size).toBe(1);
  const [id, run] = [...queue][0]!;
  queue.delete(id);
  run({ didTimeout: false, timeRemaining: () => 50 });
}

afterAll(() => {
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});
beforeEach(() => {
  queue.clear();
  clock = 0;
  formulaMs = 10;
});

describe('the line typesetter', async () => {
  const { createLineTypesetter } = await import('../../src/ui/calculator/derivation-typeset');

  /** `count` lines queued (one formula each, `latex 0` …), and those told typeset. */
  function queued(count: number, prefix = 'line') {
    const done: HTMLElement[] = [];
    const typesetter = createLineTypesetter((boxes) => done.push(...boxes));
    const boxes = Array.from({ length: count }, (_, i) => {
      const math = box();
      typesetter.line(math, `${prefix} ${i}`, 'en', false, [`${prefix} ${i}`]);
      return math;
    });
    return { typesetter, boxes, done };
  }
  const typesetCount = (boxes: Box[]) => boxes.filter((b) => b.typeset.length > 0).length;

  it('typesets the lines in sight while its budget lasts, then one slice, the rest when idle', () => {
    const { typesetter, boxes, done } = queued(6);
    expect(boxes.every((b) => b.attributes.get('aria-busy') === 'true')).toBe(true);
    typesetter.flush(() => true);
    // 10 ms a line: begun at 0, 10 and 20 ms (< 24), then the slice's one (10 ms ≥ its 8).
    expect(typesetCount(boxes)).toBe(4);
    expect(clock).toBe(40);
    expect(done).toEqual(boxes.slice(0, 4));
    idle(); // 8 ms a slice: one line each
    expect(typesetCount(boxes)).toBe(5);
    idle();
    expect(typesetCount(boxes)).toBe(6);
    expect(boxes.some((b) => b.attributes.has('aria-busy'))).toBe(false);
    idle(); // (that slice ended at its time: one more finds nothing left, and asks for no more)
    expect(queue.size).toBe(0);
  });

  it('puts cheap lines in sight all in before the frame, and none out of sight', () => {
    formulaMs = 1;
    const { typesetter, boxes } = queued(10);
    const inSight = new Set<HTMLElement>(boxes.slice(2, 7));
    typesetter.flush((b) => inSight.has(b));
    expect(boxes.map((b) => b.typeset.length)).toEqual([0, 0, 1, 1, 1, 1, 1, 0, 0, 0]);
    expect(clock).toBe(5);
    while (queue.size > 0) idle();
    expect(typesetCount(boxes)).toBe(10);
  });

  it('typesets a long line in sight in pieces: its first in the slice, not in the budget', () => {
    const done: HTMLElement[] = [];
    const typesetter = createLineTypesetter((boxes) => done.push(...boxes));
    const long = box();
    typesetter.line(long, 'long', 'en', false, ['piece 0', 'piece 1', 'piece 2', 'piece 3']);
    formulaMs = 3;
    typesetter.flush(() => true);
    expect(long.typeset).toEqual(['piece 0', 'piece 1', 'piece 2']); // 3 ms each, 9 ≥ 8
    expect(done).toEqual([]);
    idle();
    expect(long.typeset).toHaveLength(4);
    expect(done).toEqual([long]);
  });

  it('refills an item when idle, its line next, and gives up a refill replaced by a newer one', () => {
    const { typesetter, boxes } = queued(0);
    const item = box();
    const older = box();
    const fills: string[] = [];
    typesetter.refill(item, () => fills.push('first key'), true);
    typesetter.refill(item, () => fills.push('second key'), true);
    typesetter.refill(older, () => fills.push('older'), true);
    typesetter.refill(older, () => fills.push('now'), false);
    expect(fills).toEqual(['now']);
    expect(item.attributes.get('aria-busy')).toBe('true');
    expect(older.attributes.has('aria-busy')).toBe(false);
    const line = box();
    typesetter.refill(
      item,
      () => {
        fills.push('third key');
        typesetter.line(line, 'refilled', 'en', false, ['refilled']);
      },
      true,
    );
    typesetter.flush(() => true);
    expect(fills).toEqual(['now']); // nothing to typeset in sight: all waits for idle time
    while (queue.size > 0) idle();
    expect(fills).toEqual(['now', 'third key']);
    expect(item.attributes.has('aria-busy')).toBe(false);
    expect(line.typeset).toEqual(['refilled']);
    expect(boxes).toEqual([]);
  });
});
