// The one engine worker (src/ui/engine) in real Chromium: the calculator and the check view are
// answered by the same worker script, and both still answer where no worker can run (no Worker in
// the browser, or its script blocked), with no console error.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

// (1 + 2i)(3 − j) = 3 − j + 6i − 2ij = 3 + 6i − j − 2k, since i·j = k: components (3, 6, −1, −2).
const TASK = '(1 + 2i)(3 - j)';
const RIGHT = '= 3 + 6i - j - 2k';
// The j·i slip: +2k instead of −2k.
const WRONG = '= 3 + 6i - j + 2k';
// (1 + i)(1 + j) = 1 + j + i + ij = 1 + i + j + k: (1, 1, 1, 1). Not the calculator's default
// expression, whose result the first paint shows before anything reached the worker.
const TYPED = '(1 + i)(1 + j)';

const checkUrl = `/?${new URLSearchParams({ view: 'check', lang: 'en', expr: TASK, work: `${RIGHT}\n${WRONG}` })}`;

/** Types an expression into the calculator (through the engine, not the first paint) and waits for it. */
async function typeIntoCalculator(page: Page): Promise<void> {
  // (a cold dev server on a loaded machine may take long to compile the calculator)
  const input = page.locator('[data-testid="expr-input"]');
  await input.waitFor({ timeout: 45_000 });
  await input.fill(TYPED);
  await page.waitForFunction(
    () =>
      document.querySelector('[data-testid="result"]')?.getAttribute('data-components') ===
      '["1","1","1","1"]',
    undefined,
    { timeout: 45_000 },
  );
}

/** Waits for the check view's verdicts for the right and the wrong line. */
async function expectVerdicts(page: Page): Promise<void> {
  await expect
    .poll(
      () =>
        page.$$eval('[data-testid="check-line"]', (rows) =>
          rows.map((r) => (r as HTMLElement).dataset.verdict ?? ''),
        ),
      // The first check waits for the worker's script, which a cold dev server compiles first.
      { timeout: 45_000 },
    )
    .toEqual(['right', 'wrong']);
}

describe('the engine worker', () => {
  it('answers the calculator and the check view from one worker script', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    const scripts: string[] = [];
    page.on('worker', (worker) => scripts.push(new URL(worker.url()).pathname));
    await typeIntoCalculator(page);
    await page.goto(new URL(checkUrl, page.url()).href);
    await expectVerdicts(page);
    await expect.poll(() => scripts.length).toBeGreaterThanOrEqual(2);
    expect(new Set(scripts).size, scripts.join(' ')).toBe(1);
    expect(scripts[0]).toMatch(/engine-worker/);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('works on the page thread in a browser without Worker', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    await page.addInitScript(() => Reflect.deleteProperty(window, 'Worker'));
    await page.reload();
    expect(await page.evaluate(() => typeof Worker)).toBe('undefined');
    await typeIntoCalculator(page);
    await page.goto(new URL(checkUrl, page.url()).href);
    await expectVerdicts(page);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('takes over on the page thread when the worker script cannot load', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    const blocked: string[] = [];
    // the worker's own script (dev server: `engine-worker.ts`, build: a hashed file), not the
    // page's modules beside it
    await page.route(/\/engine-worker(\.ts|-[\w-]+\.js)$/, (route) => {
      blocked.push(route.request().url());
      return route.abort();
    });
    await page.reload();
    await typeIntoCalculator(page);
    await page.goto(new URL(checkUrl, page.url()).href);
    await expectVerdicts(page);
    expect(blocked.length).toBeGreaterThanOrEqual(1);
    // Only the blocked load itself is reported (by the browser, not by the app).
    expect(errors.filter((e) => !/Failed to load resource/.test(e))).toEqual([]);
    await page.context().close();
  }, 120_000);
});
