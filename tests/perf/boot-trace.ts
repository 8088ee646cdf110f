// What the boot benches (offline-compare.ts, profile-boot.ts) read from a Chromium trace of a
// page load (recorded with trace.ts): the page's main thread's CPU time until a mark, in all and by
// kind of work. Thread time, not wall time: a loaded machine stretches the one, hardly the other.

export interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  /** The thread's CPU time in the event (µs). */
  tdur?: number;
  tid: number;
  pid: number;
  args?: { data?: { url?: string } };
}

/** The page's main thread: the one that parsed the HTML. */
function onMainThread(events: readonly TraceEvent[]): ((e: TraceEvent) => boolean) | null {
  const main = events.find((e) => e.name === 'ParseHTML');
  return main ? (e) => e.tid === main.tid && e.pid === main.pid && e.ph === 'X' : null;
}

/** The main thread's CPU time (ms) before the mark `until`: its top-level tasks (which may nest). */
export function mainThreadCpu(events: readonly TraceEvent[], until: string): number {
  const onMain = onMainThread(events);
  const end = events.find((e) => e.name === until);
  if (!onMain || !end) return NaN;
  const tasks = events
    .filter((e) => onMain(e) && e.ts < end.ts)
    .filter((e) => e.name === 'ThreadControllerImpl::RunTask' || e.name === 'RunTask')
    .sort((a, b) => a.ts - b.ts);
  let counted = -1;
  let cpu = 0;
  for (const task of tasks) {
    if (task.ts < counted) continue; // inside a task already counted
    counted = task.ts + (task.dur ?? 0);
    cpu += (task.tdur ?? 0) / 1000;
  }
  return cpu;
}

/**
 * The main thread's CPU time (ms) before the mark `until` by kind of work (the event names that
 * match `kinds`; a V8 event's kind also names its script: the end of its file name, a blob: URL's
 * too), the `top` most costly first. Kinds nest: a FunctionCall includes the layouts it forced.
 */
export function cpuByKind(
  events: readonly TraceEvent[],
  until: string,
  kinds: RegExp,
  top: number,
): [kind: string, ms: number][] {
  const onMain = onMainThread(events);
  const end = events.find((e) => e.name === until);
  if (!onMain || !end) return [];
  const sum = new Map<string, number>();
  for (const e of events) {
    if (!onMain(e) || e.ts > end.ts || !kinds.test(e.name)) continue;
    const url = e.name.startsWith('v8.') ? ` ${(e.args?.data?.url ?? '').split('/').pop()!.slice(-24)}` : '';
    sum.set(e.name + url, (sum.get(e.name + url) ?? 0) + (e.tdur ?? 0) / 1000);
  }
  return [...sum.entries()].sort((x, y) => y[1] - x[1]).slice(0, top);
}
