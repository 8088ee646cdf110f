// A bound on the exact algebra's work, for a caller that must not wait for it: the page's thread
// answering a keystroke itself. Work is counted in term products (polyMul's |a|·|b|), the measure
// of an expansion's size and so of its cost; and, since code not yet compiled on a page just opened
// takes several times longer per product, optionally also in time, read at each multiplication once
// the run has multiplied in earnest. Once the bound is spent every further multiplication throws;
// whatever the engine makes of that (a fallback derivation, an internal error) is thrown away,
// because `metered` reports the bound as spent and the caller sends the work elsewhere.

/** Thrown by the multiplication that spends more than the bound `metered` set. */
export class WorkLimitReached extends Error {
  constructor() {
    super('work-limit-reached');
    this.name = 'WorkLimitReached';
  }
}

/** A bound in time on a metered run. */
export interface TimeLimit {
  /** Milliseconds from the run's start after which no multiplication begins. */
  readonly ms: number;
  /**
   * Term products spent before the clock is read at all: a run smaller than this is never cut,
   * however slow or busy the machine.
   */
  readonly after: number;
}

/** Term products left; unbounded outside `metered`. */
let left = Infinity;
/** Term products spent in the run; beyond `timedAfter` the clock is read (never outside a timed `metered`). */
let spent = 0;
let timedAfter = Infinity;
/** When (performance.now()) a timed run's time is up. */
let deadline = Infinity;

/** Counts `products` term products against the bound, if one is set. */
export function spendWork(products: number): void {
  left -= products;
  spent += products;
  if (spent > timedAfter && performance.now() > deadline) left = -Infinity;
  if (left < 0) throw new WorkLimitReached();
}

/**
 * Runs `work` with at most `limit` term products (and, with `time`, no multiplication begun after
 * its milliseconds once `time.after` products were spent); `null` when it needed more (then its
 * result, or the error it ended in, is not to be trusted: a catch inside may have taken another
 * path). An inner `metered` replaces the bound while it runs.
 * @example metered(10, () => calculate('(a+b+c+d)(e+f+g+h)')) // null: 16 products
 */
export function metered<T>(limit: number, work: () => T, time?: TimeLimit): T | null {
  const outer = { left, spent, timedAfter, deadline };
  left = limit;
  spent = 0;
  timedAfter = time ? time.after : Infinity;
  deadline = time ? performance.now() + time.ms : Infinity;
  try {
    const result = work();
    return left < 0 ? null : result;
  } catch (e) {
    if (left < 0) return null;
    throw e;
  } finally {
    ({ left, spent, timedAfter, deadline } = outer);
  }
}
