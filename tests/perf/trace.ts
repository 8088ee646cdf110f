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
