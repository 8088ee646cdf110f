// What the boot benches (offline-compare.ts, profile-boot.ts) read from a Chromium trace of a
// page load (recorded with trace.ts): the page's main thread's CPU time until a mark, in all and by
// kind of work, and its compiles on other threads. Thread time, not wall time: a loaded machine
// stretches the one, hardly the other.
import type { TraceEvent } from './trace';

/**
 * The mark `until` and a test for the events of the page's main thread, the one that set the mark.
 * (Not the first to parse HTML: the browser's own pages, its omnibox popup among them, load in the
 * same trace, often first.)
 */
function pageThread(
  events: readonly TraceEvent[],
  until: string,
): { end: TraceEvent; onMain: (e: TraceEvent) => boolean } | null {
  const end = events.find((e) => e.name === until);
  return end ? { end, onMain: (e) => e.tid === end.tid && e.pid === end.pid && e.ph === 'X' } : null;
}

/** The main thread's CPU time (ms) before the mark `until`: its top-level tasks (which may nest). */
export function mainThreadCpu(events: readonly TraceEvent[], until: string): number {
  const page = pageThread(events, until);
  if (!page) return NaN;
  const { end, onMain } = page;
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
  const page = pageThread(events, until);
  if (!page) return [];
  const { end, onMain } = page;
  const sum = new Map<string, number>();
  for (const e of events) {
    if (!onMain(e) || e.ts > end.ts || !kinds.test(e.name)) continue;
    const url = e.name.startsWith('v8.') ? ` ${(e.args?.data?.url ?? '').split('/').pop()!.slice(-24)}` : '';
    sum.set(e.name + url, (sum.get(e.name + url) ?? 0) + (e.tdur ?? 0) / 1000);
  }
  return [...sum.entries()].sort((x, y) => y[1] - x[1]).slice(0, top);
}

/** Background compiles: off the main thread, yet on the first paint's path when it waits for them. */
const BACKGROUND_COMPILE = /^(v8\.parseOnBackground|V8\.CompileCodeBackground)$/;

/**
 * The CPU time (ms) of script compiles on the page's other threads before the mark `until` (the
 * streamed compile of a module, and the eager compile of its functions that V8 hands to workers;
 * the one may run inside the other, counted once).
 */
export function backgroundCompileCpu(events: readonly TraceEvent[], until: string): number {
  const end = events.find((e) => e.name === until);
  if (!end) return NaN;
  const compiles = events
    .filter((e) => e.pid === end.pid && e.tid !== end.tid && e.ph === 'X' && e.ts < end.ts)
    .filter((e) => BACKGROUND_COMPILE.test(e.name))
    .sort((a, b) => a.tid - b.tid || a.ts - b.ts);
  let cpu = 0;
  for (const [i, e] of compiles.entries()) {
    const outer = compiles.slice(0, i).some((o) => o.tid === e.tid && e.ts < o.ts + (o.dur ?? 0));
    if (!outer) cpu += (e.tdur ?? 0) / 1000;
  }
  return cpu;
}
