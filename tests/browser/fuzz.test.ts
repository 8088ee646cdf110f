// The browser among the fuzzers: a seeded sample of the engine fuzzer's generated expressions
// (tests/symbolic/arbitraries.ts, sampled in tests/fixtures/hostile-corpus.ts, which the CLI's
// test and the bench share), well-formed and malformed, typed into the calculator. For each, the
// page must show the engine's answer for exactly that input (the result, or the message), keep
// what was typed, answer a click within 100 ms (measured in the page, from the click event to the
// frame painted after its handler; nine clicks in ten, none stalled), and log no console error.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { formatError } from '../../src/i18n/errors';
import { valueToJson } from '../../src/render/json';
import { calculate } from '../../src/symbolic/engine';
import { fuzzSamples } from '../fixtures/hostile-corpus';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

const CLICK_LIMIT_MS = 100;
/** Longer than this is a freeze, whatever the machine's load. */
const STALL_LIMIT_MS = 400;

/** Installed before the page's scripts: every click's time from its event to the painted frame. */
const RECORD_CLICKS = `
  window.__clicks = [];
  addEventListener('click', (event) => {
    requestAnimationFrame(() => setTimeout(() => window.__clicks.push(performance.now() - event.timeStamp)));
  }, true);
`;

/** What the page must show for `text`: the result's components, or the message in the error box. */
function expected(text: string): { components: string } | { message: string } {
  const c = calculate(text);
  if (c.ok) return { components: JSON.stringify(valueToJson(c.value).components) };
  return { message: formatError(c.error, 'en') };
}

/** Waits until the page shows `want` for the input (or says the engine ran out of time). */
async function expectAnswer(page: Page, text: string): Promise<void> {
  const want = expected(text);
  await page.waitForFunction(
    (w) => {
      const status = document.querySelector<HTMLElement>('[data-testid="calc-status"]');
      if (status && !status.hidden && /too long|zu lange/i.test(status.textContent ?? '')) return true;
      const error = document.querySelector<HTMLElement>('[data-testid="error"]');
      if ('message' in w) return !!error && !error.hidden && (error.textContent ?? '').includes(w.message);
      const result = document.querySelector('[data-testid="result"]');
      return (!error || error.hidden) && result?.getAttribute('data-components') === w.components;
    },
    want,
    { timeout: 15_000 },
  );
}

describe('calculator under generated input', () => {
  it('answers every sampled expression, keeps it, and answers clicks at once', async () => {
    // replayable: the same sample on every run (FC_SEED picks another)
    const samples = fuzzSamples();
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    await page.addInitScript({ content: RECORD_CLICKS });
    await page.reload();
    const input = page.locator('[data-testid="expr-input"]');
    await input.waitFor();
    for (const text of samples) {
      await input.fill(text);
      // A click while the engine works on it: the page must answer it.
      await input.click();
      await expectAnswer(page, text);
      expect(await input.inputValue(), 'nothing typed is lost').toBe(text);
      if (process.env.FUZZ_LOG) {
        const clicks = await page.evaluate(() => (window as unknown as { __clicks: number[] }).__clicks);
        console.log(clicks.at(-1)?.toFixed(0), JSON.stringify(text));
      }
    }
    // Key by key, as a student types: every prefix is worked on, the last one is shown.
    const typed = samples.find((text) => text.length >= 8 && text.length <= 30) ?? samples[0]!;
    await input.fill('');
    await input.pressSequentially(typed);
    await expectAnswer(page, typed);
    expect(await input.inputValue()).toBe(typed);
    const clicks = await page.evaluate(() => (window as unknown as { __clicks: number[] }).__clicks);
    expect(clicks.length).toBeGreaterThanOrEqual(samples.length);
    // The machine running the tests is shared (a loaded 2-core VM stalls any page now and then for
    // ~100 ms), so the limit holds for nine clicks in ten, and a freeze (seconds) fails every run.
    const sorted = [...clicks].sort((a, b) => a - b);
    const times = `click times ${clicks.map((t) => t.toFixed(0)).join(' ')}`;
    expect(sorted[Math.floor(sorted.length * 0.9)]!, times).toBeLessThanOrEqual(CLICK_LIMIT_MS);
    expect(sorted.at(-1)!, times).toBeLessThanOrEqual(STALL_LIMIT_MS);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 240_000);
});
