// The engine's warnings beside the result: q·p with q and p never defined is read as a product of
// real numbers (pq), which the page must say; (a + bi)(c + di), where the letters are coefficients,
// gets no warning. In both languages, as a live region.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { valueToJson } from '../../src/render/json';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

/** Types `text` and waits until the result shows its value (the page re-typesets once per frame). */
async function calculateOnPage(page: Page, text: string): Promise<void> {
  const c = calculate(text);
  if (!c.ok) throw new Error(`engine rejected ${text}`);
  const expected = valueToJson(c.value).components;
  await page.locator('[data-testid="expr-input"]').fill(text);
  await page.waitForFunction(
    (want) => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') === want,
    JSON.stringify(expected),
    { timeout: 40_000 },
  );
}

describe('calculator: warnings beside the result', () => {
  it('q·p warns about q and p; (a + bi)(c + di) does not', { timeout: 90_000 }, async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    await calculateOnPage(page, 'q·p');
    const warnings = page.locator('[data-testid="warning"]');
    await expect(warnings.count()).resolves.toBe(2);
    await expect(page.locator('[data-testid="warnings"]').getAttribute('role')).resolves.toBe('status');
    const texts = await warnings.allTextContents();
    expect(texts.some((t) => t.includes('q is not defined'))).toBe(true);
    expect(await page.locator('[data-testid="warnings"]').isVisible()).toBe(true);
    await saveScreenshot(page, 'result-warnings-laptop');

    await calculateOnPage(page, '(a + bi)(c + di)');
    await expect(warnings.count()).resolves.toBe(0);
    expect(await page.locator('[data-testid="warnings"]').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('speaks German on a phone', { timeout: 90_000 }, async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de', {
      viewport: { width: 390, height: 844 },
    });
    await calculateOnPage(page, 'conj(q)');
    const text = await page.locator('[data-testid="warning"]').first().textContent();
    expect(text).toContain('Hinweis');
    expect(text).toContain('q ist nicht definiert');
    await page.locator('[data-testid="warning"]').first().scrollIntoViewIfNeeded();
    await saveScreenshot(page, 'result-warnings-phone-de');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
