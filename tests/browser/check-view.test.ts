// "Check my working" in real Chromium: verdicts for a right, a wrong and an error line (the wrong
// one is the paper's own slip in §3.3, recomputed here), the task and lines kept in the URL, the
// keyboard (Enter adds a line and moves the focus, Backspace removes an empty one), the hint, the
// calculator's button, a chapter exercise that opens the checker and stays solved after a reload,
// no console error, and screenshots at phone, laptop and a 320×240 embed.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot, waitForUrlParam } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

// (cos 30° − 0.5k)(2j + 6k) = 2j·cos 30° + 6k·cos 30° − 0.5·(k·j)·2 − 0.5·6·k² = 2j·cos 30° + 6k·cos 30° + i + 3,
// since k·j = −i and k² = −1. The paper's second line drops the 2j of the first term (cos 30°
// instead of 2j·cos 30°), so task − line = 2j·cos 30° − cos 30° = √3 j − √3/2: not zero, wrong.
const TASK = '(cos(30°) - 0.5k)(2j + 6k)';
const RIGHT = '= 2j·cos(30°) + 6k·cos(30°) + i + 3';
const PAPER_SLIP = '= cos(30°) + 6k·cos(30°) - 0.5k·2j - 0.5k·6k';
const UNREADABLE = '= 3 + * i';

const checkUrl = (lines: string[], extra = '') =>
  `/?${new URLSearchParams({ view: 'check', lang: 'en', expr: TASK, work: lines.join('\n') })}${extra}`;

const verdicts = (page: Page) =>
  page.$$eval('[data-testid="check-line"]', (rows) =>
    rows.map((r) => (r as HTMLElement).dataset.verdict ?? ''),
  );

/** The first check waits for the worker's script, which a cold dev server compiles first: up to 45 s. */
async function waitForVerdicts(page: Page, expected: string[]): Promise<void> {
  await expect.poll(() => verdicts(page), { timeout: 45_000 }).toEqual(expected);
}

describe('check my working', () => {
  it(
    'shows a verdict for a right, a wrong and an error line, with the slip and the place',
    { timeout: 120_000 },
    async () => {
      const { page, errors } = await openPage(chromium.browser, checkUrl([RIGHT, PAPER_SLIP, UNREADABLE]));
      await waitForVerdicts(page, ['right', 'wrong', 'error']);
      const rows = page.locator('[data-testid="check-line"]');
      await expect
        .poll(() => rows.nth(0).locator('[data-testid="check-verdict"]').textContent())
        .toContain('Right');
      expect(await rows.nth(1).locator('[data-testid="check-verdict"]').textContent()).toContain('Wrong');
      expect(await rows.nth(1).locator('.check-difference .katex').count()).toBe(1);
      // the difference √3 j − √3/2 once, typeset: the words above it do not repeat it
      const words = await rows.nth(1).locator('[data-testid="check-message"] > p').first().textContent();
      expect(words?.length).toBeGreaterThan(10);
      expect(words).not.toMatch(/√3|task − line/);
      expect(await rows.nth(1).locator('.check-difference annotation').textContent()).toContain('\\sqrt{3}');
      expect(await rows.nth(2).locator('.check-error-place mark').count()).toBe(1);
      // every line is typeset as typed
      expect(await rows.nth(0).locator('.check-line-math .katex').count()).toBe(1);
      expect(await page.locator('[data-testid="check-summary"]').textContent()).toContain('line 3');
      await saveScreenshot(page, 'check-laptop-1280x800');
      expect(errors).toEqual([]);
      await page.context().close();
    },
  );

  it(
    'keeps the task and the lines in the URL, follows typing, and restores them on reload',
    { timeout: 120_000 },
    async () => {
      const { page, errors } = await openPage(chromium.browser, checkUrl([RIGHT]));
      await waitForVerdicts(page, ['right']);
      const first = page.locator('[data-testid="check-input"]').first();
      await first.click();
      await first.press('End');
      // Enter adds a line below and moves the focus into it
      await first.press('Enter');
      await expect.poll(() => page.locator('[data-testid="check-line"]').count()).toBe(2);
      expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe('Line 3');
      await page.keyboard.type(PAPER_SLIP);
      await waitForUrlParam(page, 'work', `${RIGHT}\n${PAPER_SLIP}`);
      await waitForVerdicts(page, ['right', 'wrong']);
      await page.reload();
      await waitForVerdicts(page, ['right', 'wrong']);
      expect(await page.locator('[data-testid="check-task"]').inputValue()).toBe(TASK);
      expect(await page.locator('[data-testid="check-input"]').nth(1).inputValue()).toBe(PAPER_SLIP);
      // Backspace in an empty line removes it and returns to the line above
      const second = page.locator('[data-testid="check-input"]').nth(1);
      await second.click();
      await second.press('End');
      await second.press('Enter');
      await expect.poll(() => page.locator('[data-testid="check-line"]').count()).toBe(3);
      await page.keyboard.press('Backspace');
      await expect.poll(() => page.locator('[data-testid="check-line"]').count()).toBe(2);
      expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe('Line 3');
      // Tab reaches the hint button from the lines
      let reached = false;
      for (let n = 0; n < 8 && !reached; n++) {
        await page.keyboard.press('Tab');
        reached = await page.evaluate(
          () => document.activeElement?.getAttribute('data-testid') === 'check-hint',
        );
      }
      expect(reached).toBe(true);
      expect(errors).toEqual([]);
      await page.context().close();
    },
  );

  it("shows the calculator's next step after the last right line", { timeout: 120_000 }, async () => {
    const { page, errors } = await openPage(chromium.browser, checkUrl(['']));
    await page.locator('[data-testid="check-view"]').waitFor();
    await page.locator('[data-testid="check-hint"]').click();
    const hint = page.locator('[data-testid="check-hint-step"]');
    await expect.poll(() => hint.locator('.katex').count(), { timeout: 45_000 }).toBeGreaterThan(0);
    // nothing written yet: the step after the task itself (line 1)
    expect(await hint.locator('.check-hint-title').textContent()).toContain('(Line 2)');
    const before = await hint.textContent();
    // after the result itself there is no further step
    const input = page.locator('[data-testid="check-input"]').first();
    // (cos 30° − 0.5k)(2j + 6k) = 3 + i + √3 j + 3√3 k (the right line above, with cos 30° = √3/2)
    await input.fill('= 3 + i + √3 j + 3√3 k');
    await waitForVerdicts(page, ['right']);
    await page.locator('[data-testid="check-hint"]').click();
    await expect.poll(() => hint.textContent()).not.toBe(before);
    expect(await hint.textContent()).toContain('no further step');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('opens from the calculator with its expression as the task', async () => {
    const expr = '(1 + 2i)(3 - j)';
    const { page, errors } = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(expr)}`,
    );
    const button = page.locator('[data-testid="calc-check"]');
    await button.waitFor();
    await button.click();
    await page.locator('[data-testid="check-view"]').waitFor();
    expect(await page.locator('[data-testid="check-task"]').inputValue()).toBe(expr);
    expect(new URL(page.url()).searchParams.get('view')).toBe('check');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it(
    'opens an exercise from a chapter and remembers it solved after a reload',
    { timeout: 150_000 },
    async () => {
      const { page, errors } = await openPage(chromium.browser, '/?view=chapter-2&lang=en', {
        viewport: { width: 390, height: 844 },
      });
      const exercise = page.locator('[data-testid="exercise"][data-exercise="2-1"]');
      await exercise.waitFor();
      expect(await exercise.getAttribute('data-solved')).toBe('false');
      await exercise.locator('[data-testid="exercise-open"]').click();
      await page.locator('[data-testid="check-view"]').waitFor();
      expect(await page.locator('[data-testid="check-task"]').inputValue()).toBe('(1 + 2i)(3 - j)');
      const input = page.locator('[data-testid="check-input"]').first();
      // (1 + 2i)(3 − j) = 3 − j + 6i − 2ij = 3 + 6i − j − 2k, since i·j = k
      await input.fill('= 3 - j + 6i - 2ij');
      await input.press('Enter');
      await page.keyboard.type('= 3 + 6i - j - 2k');
      await waitForVerdicts(page, ['right', 'right']);
      await expect
        .poll(() => page.locator('[data-testid="check-summary"]').getAttribute('data-finished'))
        .toBe('true');
      await saveScreenshot(page, 'check-phone-390x844');
      await page.goto(new URL('/?view=chapter-2&lang=en', page.url()).href);
      await page.reload();
      await exercise.waitFor();
      expect(await exercise.getAttribute('data-solved')).toBe('true');
      // the solution is hidden until asked for
      const details = exercise.locator('details');
      expect(await details.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      await details.locator('summary').click();
      expect(await details.locator('.katex').count()).toBeGreaterThan(0);
      expect(errors).toEqual([]);
      await page.context().close();
    },
  );

  it('works in a 320×240 embed', { timeout: 120_000 }, async () => {
    const { page, errors } = await openPage(chromium.browser, checkUrl([RIGHT, PAPER_SLIP], '&embed=1'), {
      viewport: { width: 320, height: 240 },
    });
    await waitForVerdicts(page, ['right', 'wrong']);
    expect(await page.locator('header.top').count()).toBe(0);
    await saveScreenshot(page, 'check-embed-320x240');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
