// Helpers of the hostile-input suites: switching a reused page to another URL of the app without a
// reload, and measuring in the page how fast a click is answered.
import type { Frame, Page } from 'playwright-core';

/**
 * Shows `query` in the already open app the way its own links do (pushState, then popstate, which
 * makes the shell mount the view afresh), and waits until the view has mounted.
 */
export async function showQuery(page: Page, query: string): Promise<void> {
  await page.evaluate((q) => {
    history.pushState(null, '', `/?${q}`);
    dispatchEvent(new PopStateEvent('popstate'));
  }, query);
  await page.waitForSelector('main .view > *', { state: 'attached' });
}

/**
 * Clicks `selector` and returns the milliseconds from the click's arrival in the browser (the
 * event's timestamp) to its handler running, measured in the page: a main thread kept busy by the
 * page would delay it.
 */
export async function clickLatency(target: Page | Frame, selector: string): Promise<number> {
  await target.evaluate((s) => {
    const w = window as unknown as { latency?: Promise<number> };
    w.latency = new Promise((resolve) => {
      document
        .querySelector(s)!
        .addEventListener('click', (event) => resolve(performance.now() - event.timeStamp), { once: true });
    });
  }, selector);
  await target.click(selector);
  return target.evaluate(() => (window as unknown as { latency: Promise<number> }).latency);
}
