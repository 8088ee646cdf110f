// Recording a Chromium trace of a page over CDP, for the benches and the browser tests that read
// the page thread's CPU time (a loaded machine stretches wall time, hardly CPU time).
import type { Page } from 'playwright-core';

/** Starts tracing `page` with `categories`; the returned function ends the trace and gives its events. */
export async function startTrace<Event>(
  page: Page,
  categories: readonly string[],
): Promise<() => Promise<Event[]>> {
  const cdp = await page.context().newCDPSession(page);
  const events: Event[] = [];
  cdp.on('Tracing.dataCollected', (e: { value: object[] }) => events.push(...(e.value as Event[])));
  const complete = new Promise((done) => cdp.once('Tracing.tracingComplete', done));
  await cdp.send('Tracing.start', {
    transferMode: 'ReportEvents',
    traceConfig: { includedCategories: [...categories] },
  });
  return async () => {
    await cdp.send('Tracing.end');
    await complete;
    return events;
  };
}

/**
 * A Chromium trace event, as far as the benches read it: `ts` wall time, `tts` the thread's CPU
 * time, `dur`/`tdur` their durations (µs); `ph` the phase (X complete, M metadata, R/I marks).
 */
export interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  tts?: number;
  /** The thread's CPU time in the event (µs): unlike `dur`, hardly longer on a loaded machine. */
  tdur?: number;
  pid: number;
  tid: number;
  args?: {
    name?: string;
    src_func?: string;
    data?: { stackTrace?: unknown; functionName?: string; url?: string; lineNumber?: number; type?: string };
  };
}
