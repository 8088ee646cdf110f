// "When the page is idle": requestIdleCallback where the browser has it, a short timeout where it
// does not (Safari). One definition for the components that defer work past a keystroke's frame.

const idleApi = typeof requestIdleCallback === 'function';

/** Runs `task` when the page is idle, and after `timeoutMs` at the latest (none: no bound). */
export function whenIdle(task: (deadline?: IdleDeadline) => void, timeoutMs?: number): number {
  if (!idleApi) return window.setTimeout(task, 50);
  return requestIdleCallback(task, timeoutMs === undefined ? undefined : { timeout: timeoutMs });
}

/** Cancels a {@link whenIdle} task that has not run yet. */
export function cancelIdle(id: number): void {
  if (idleApi) cancelIdleCallback(id);
  else clearTimeout(id);
}

/**
 * One task of deferred work takes at most about this long (half a frame: the frame after a slice
 * lays out what it put in, about as long again): a keystroke, a click or a frame waits for no
 * more than one slice.
 */
const SLICE_MS = 8;

/** Idle time left below which the next unit of work waits for another idle period. */
const IDLE_SLACK_MS = 4;

export interface IdleSlices {
  /** Asks for slices until `step` says the work is done (again after it was done). */
  start(): void;
  /** Runs one slice now (work the next frame should show), then goes on when idle. */
  runNow(budgetMs?: number): void;
  stop(): void;
}

/**
 * Runs `step` (one small unit of work; false when nothing is left) in slices of SLICE_MS while the
 * page is idle, each slice its own task, so that input and frames go between two slices. Work asked
 * for is started within `timeoutMs` even when the page is never idle (an animation); once overdue,
 * the slices follow one another as plain tasks.
 */
export function idleSlices(step: () => boolean, timeoutMs: number): IdleSlices {
  let id = 0;
  let since = 0;
  const slice = (budgetMs: number, deadline?: IdleDeadline): boolean => {
    const start = performance.now();
    for (;;) {
      if (!step()) return false;
      if (performance.now() - start >= budgetMs) return true;
      if (deadline && !deadline.didTimeout && deadline.timeRemaining() < IDLE_SLACK_MS) return true;
    }
  };
  const request = () => {
    if (id) return;
    const left = Math.max(1, timeoutMs - (performance.now() - since));
    id = whenIdle((deadline) => {
      id = 0;
      if (slice(SLICE_MS, deadline)) request();
    }, left);
  };
  const stop = () => {
    cancelIdle(id);
    id = 0;
  };
  return {
    start() {
      if (!id) since = performance.now();
      request();
    },
    runNow(budgetMs = SLICE_MS) {
      if (!id) since = performance.now();
      if (slice(budgetMs)) request();
      else stop();
    },
    stop,
  };
}
