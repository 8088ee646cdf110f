// A bound on the exact algebra's work, for a caller that must not wait for it: the page's thread
// answering a keystroke itself. Work is counted in term products (polyMul's |a|·|b|), the measure
// of an expansion's size and so of its cost; and, since code not yet compiled on a page just opened
// takes several times longer per product, also bounded in time, checked at each multiplication.
// Once the bound is spent every further multiplication throws; whatever the engine makes of that
// (a fallback derivation, an internal error) is thrown away, because `metered` reports the bound as
// spent and the caller sends the work elsewhere.

/** Thrown by the multiplication that spends more than the bound `metered` set. */
export class WorkLimitReached extends Error {
  constructor() {
    super('work-limit-reached');
    this.name = 'WorkLimitReached';
  }
}

/** Term products left; unbounded outside `metered`. */
let left = Infinity;
/** When (performance.now()) the bound runs out; never outside `metered`. */
let deadline = Infinity;

/** Counts `products` term products against the bound, if one is set. */
export function spendWork(products: number): void {
  left -= products;
  if (deadline !== Infinity && performance.now() > deadline) left = -Infinity;
  if (left < 0) throw new WorkLimitReached();
}

/**
 * Runs `work` with at most `limit` term products, and no multiplication begun after `ms`
 * milliseconds; `null` when it needed more (then its result, or the error it ended in, is not to
 * be trusted: a catch inside may have taken another path).
 * @example metered(10, () => calculate('(a+b+c+d)(e+f+g+h)')) // null: 16 products
 */
export function metered<T>(limit: number, work: () => T, ms = Infinity): T | null {
  const outer = { left, deadline };
  left = limit;
  deadline = Math.min(outer.deadline, performance.now() + ms);
  try {
    const result = work();
    return left < 0 ? null : result;
  } catch (e) {
    if (left < 0) return null;
    throw e;
  } finally {
    ({ left, deadline } = outer);
  }
}
