// An expression whose expansion is huge must not freeze the calculator, neither when it is opened
// nor on the next visit, when the calculator opens the expression it remembered.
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

// (a + b + c)^40 has C(42, 2) = 861 monomials with up to 278 digits: refused before it is expanded.
const HUGE = '(1234567a+7654321b+999c)^40';
// (a + b + c + d)^14 has C(17, 3) = 680 monomials: worked out, but too long to typeset in one line.
const LARGE = '(a+b+c+d)^14';

describe('calculator: output limits', () => {
  it('refuses a power too large to work out, with the message at its position', async () => {
    const { page, errors } = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(`q = 1 + i; ${HUGE}`)}`,
    );
    const error = page.locator('[data-testid="error"]');
    await error.waitFor();
    await expect(error.textContent()).resolves.toContain('up to 861 terms');
    await expect(error.locator('mark').textContent()).resolves.toBe(HUGE);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('shows a large expansion collapsed, with its number of terms, and its source on request', async () => {
    const { page, errors } = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(LARGE)}`,
    );
    const collapsed = page.locator('[data-testid="line-limit"]');
    await collapsed.first().waitFor();
    await expect(collapsed.first().textContent()).resolves.toContain('680 terms');
    // The page answers: the input takes a keystroke and the derivation follows it.
    await page.locator('[data-testid="expr-input"]').fill('(1 + j + k)(1 + i)');
    await page.waitForFunction(
      () =>
        document.querySelector('[data-testid="result"]')?.getAttribute('data-components') ===
        '["1","1","2","0"]',
    );
    await expect(collapsed.count()).resolves.toBe(0);
    // Back to the large one: typed, so through the worker; then its line opened as text.
    await page.locator('[data-testid="expr-input"]').fill(LARGE);
    await collapsed.first().waitFor();
    await collapsed.first().getByRole('button').click();
    const source = page.locator('.line-source').first();
    await source.waitFor();
    await expect(source.textContent()).resolves.toContain('a^{14}');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('takes an expression that did not finish last time to the worker on the next visit', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de');
    // As a tab left behind that froze or crashed in the middle of its first calculation.
    await page.evaluate((expr) => {
      localStorage.setItem('qlab.expr', expr);
      localStorage.setItem('qlab.expr.pending', expr);
    }, LARGE);
    await page.reload();
    await page.locator('[data-testid="line-limit"]').first().waitFor();
    await expect(page.locator('[data-testid="line-limit"]').first().textContent()).resolves.toContain(
      '680 Terme',
    );
    // On the page's thread the mark would have been cleared after the calculation.
    await expect(page.evaluate(() => localStorage.getItem('qlab.expr.pending'))).resolves.toBe(LARGE);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
