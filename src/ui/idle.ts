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
