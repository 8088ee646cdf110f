// The calculator as a student uses it: typing, reading every step, stepping with the keyboard,
// switching language and notation, reloading, and typing mistakes.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

const input = (page: Page) => page.locator('[data-testid="expr-input"]');
const components = async (page: Page): Promise<string[]> =>
  JSON.parse((await page.locator('[data-testid="result"]').getAttribute('data-components')) ?? 'null');

/** Replaces the input's text in one go (one input event), as pasting does. */
async function typeExpression(page: Page, text: string): Promise<void> {
  await input(page).fill(text);
}

/** Waits until the result shows `expected` (the page re-typesets once per animation frame). */
async function expectComponents(page: Page, expected: string[]): Promise<void> {
  await page.waitForFunction(
    (want) => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') === want,
    JSON.stringify(expected),
    { timeout: 10_000 },
  );
  expect(await components(page)).toEqual(expected);
}

// Expected components computed by hand (see tests/symbolic for the workings), not read from the app.
const PAPER_EXAMPLES: readonly { expr: string; components: string[] }[] = [
  { expr: '[3, (3, 4, 5)] + [2, (4, 6, 8)]', components: ['5', '7', '10', '13'] },
  // §2.3: the paper prints 1 + i + j; the j·1 and k·1 products it dropped give 2j and cancel −k + k.
  { expr: '(1 + 0i + j + k) · (1 + i + 0j + 0k)', components: ['1', '1', '2', '0'] },
  { expr: '[1, (2, 3, 4)]*', components: ['1', '-2', '-3', '-4'] },
  // §3.3: P(0, 2, 6) turned 60° clockwise about z is (√3, 1, 6).
  { expr: 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*', components: ['0', 'sqrt(3)', '1', '6'] },
];

describe('calculator: working and stepping', () => {
  it('works a typed product out step by step with no console error', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en');
    // Key by key, as a student types: every prefix is re-evaluated on the way.
    await input(page).fill('');
    await input(page).pressSequentially('(1 + j + k)(1 + i)');
    await expectComponents(page, ['1', '1', '2', '0']);
    const expectedSteps = calculate('(1 + j + k)(1 + i)');
    if (!expectedSteps.ok) throw new Error('engine rejected the example');
    await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(
      expectedSteps.derivation.steps.length,
    );
    // Every step is typeset (KaTeX) and explained; the lines out of sight follow in idle time.
    await page.waitForFunction(() => !document.querySelector('.steps [aria-busy]'));
    const rules = await page
      .locator('[data-testid="step"]')
      .evaluateAll((steps) =>
        steps.map((s) => [
          s.getAttribute('data-rule'),
          !!s.querySelector('.katex'),
          s.textContent?.length ?? 0,
        ]),
      );
    expect(rules.map((r) => r[0])).toEqual(expectedSteps.derivation.steps.map((s) => s.rule));
    expect(rules.every((r) => r[1] === true && (r[2] as number) > 10)).toBe(true);
    await saveScreenshot(page, 'calc-product-en');
    expect(errors).toEqual([]);
  });

  it.each(PAPER_EXAMPLES)('computes the paper example $expr', async ({ expr, components: expected }) => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de');
    await typeExpression(page, expr);
    await expectComponents(page, expected);
    const calculation = calculate(expr);
    if (!calculation.ok) throw new Error('engine rejected the example');
    await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(
      calculation.derivation.steps.length,
    );
    expect(errors).toEqual([]);
  });

  it('typesets a line that repeats an earlier one in both places', async () => {
    // The composition re-derives q, so one LaTeX line appears twice in one rendering: the typeset
    // cache must copy it, not move it out of the first row (it once left "Compute q" empty).
    const expr = 'q = rot((0,0,1), 50°); q*rot((0,0,1),40°)';
    const { page, errors } = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(expr)}`,
    );
    await page.waitForSelector('[data-testid="result"][data-components]');
    await page.waitForFunction(() => !document.querySelector('.steps [aria-busy]'));
    const untypeset = await page
      .locator('[data-testid="step"] .step-math')
      .evaluateAll((all) => all.filter((m) => !m.querySelector('.katex')).length);
    expect(untypeset).toBe(0);
    expect(errors).toEqual([]);
  });

  it('refills the lines a keystroke changed in place, as a fresh page shows them', async () => {
    // A changed coefficient changes the lines at the same positions: their items are reused (a new
    // item under content-visibility costs a second layout), and must then show exactly what a page
    // opened on the new expression shows.
    const open = async (expr: string) => {
      const opened = await openPage(chromium.browser, `/?view=calc&lang=en&expr=${encodeURIComponent(expr)}`);
      await opened.page.waitForSelector('[data-testid="result"][data-components]');
      return opened;
    };
    const steps = (page: Page) =>
      page
        .waitForFunction(() => !document.querySelector('.steps [aria-busy]'))
        .then(() =>
          page.locator('.steps > li').evaluateAll((all) =>
            all.map((li) => ({
              className: li.className,
              rule: li.getAttribute('data-rule'),
              current: li.getAttribute('aria-current'),
              text: li.textContent,
            })),
          ),
        );
    const { page, errors } = await open('(1 + j + k)(1 + i)');
    await expectComponents(page, ['1', '1', '2', '0']);
    await steps(page);
    await page.evaluate(() => {
      const items = [...document.querySelectorAll('.steps > li')];
      (window as unknown as { before: [Element, string | null][] }).before = items.map((li) => [
        li,
        li.textContent,
      ]);
    });
    await typeExpression(page, '(1 + j + 3k)(1 + i)');
    await expectComponents(page, ['1', '1', '4', '2']);
    const typed = await steps(page);
    const refilled = await page.evaluate(
      () =>
        (window as unknown as { before: [Element, string | null][] }).before.filter(
          ([li, text]) => li.isConnected && li.textContent !== text,
        ).length,
    );
    expect(refilled).toBeGreaterThan(0);
    const fresh = await open('(1 + j + 3k)(1 + i)');
    expect(typed).toEqual(await steps(fresh.page));
    expect([...errors, ...fresh.errors]).toEqual([]);
    await fresh.page.context().close();
  });

  it('steps through the derivation with the keyboard and keeps the step in the URL', async () => {
    const { page, errors } = await openPage(
      chromium.browser,
      '/?view=calc&lang=en&mode=step&expr=(1%2Bj%2Bk)(1%2Bi)',
    );
    const total = (() => {
      const c = calculate('(1+j+k)(1+i)');
      return c.ok ? c.derivation.steps.length : 0;
    })();
    expect(total).toBeGreaterThan(3);
    const count = page.locator('[data-testid="step-count"]');
    await expect(count.textContent()).resolves.toBe(`Step 1 of ${total}`);
    await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(1);
    await page.locator('.steps').click();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Space');
    await expect(count.textContent()).resolves.toBe(`Step 3 of ${total}`);
    await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(3);
    await expect(page.locator('[data-testid="step"].current').count()).resolves.toBe(1);
    await page.keyboard.press('ArrowLeft');
    await expect(count.textContent()).resolves.toBe(`Step 2 of ${total}`);
    await page.keyboard.press('End');
    await expect(count.textContent()).resolves.toBe(`Step ${total} of ${total}`);
    await saveScreenshot(page, 'calc-step-mode');
    await page.keyboard.press('Home');
    await expect(count.textContent()).resolves.toBe(`Step 1 of ${total}`);
    await page.keyboard.press('PageDown');
    expect(new URL(page.url()).searchParams.get('step')).toBe('2');
    await page.reload();
    await expect(page.locator('[data-testid="step-count"]').textContent()).resolves.toBe(
      `Step 2 of ${total}`,
    );
    expect(errors).toEqual([]);
  });
});

describe('calculator: state, errors and storage', () => {
  it('switches notation and language, and a reload shows the same state', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bj%2Bk)(1%2Bi)');
    await expectComponents(page, ['1', '1', '2', '0']);
    await page.getByRole('button', { name: '[s, (x, y, z)]' }).click();
    expect(new URL(page.url()).searchParams.get('notation')).toBe('bracket');
    // The bracket notation typesets a column vector (pmatrix) in the result (below the working it
    // may wait for idle time: aria-busy until then).
    await page
      .locator('[data-testid="result"]:not([aria-busy]) .katex-mathml mtable')
      .waitFor({ state: 'attached' });
    await expect(page.locator('[data-testid="result"] .katex-mathml').textContent()).resolves.toContain('2');
    await page.getByRole('button', { name: 'DE', exact: true }).click();
    await expect(page.locator('label[for="expr"]').textContent()).resolves.toBe('Ausdruck');
    expect(new URL(page.url()).searchParams.get('lang')).toBe('de');
    await page.reload();
    await expect(input(page).inputValue()).resolves.toBe('(1+j+k)(1+i)');
    await expect(
      page.getByRole('button', { name: '[s, (x, y, z)]' }).getAttribute('aria-pressed'),
    ).resolves.toBe('true');
    await expect(page.locator('label[for="expr"]').textContent()).resolves.toBe('Ausdruck');
    await saveScreenshot(page, 'calc-bracket-de');
    expect(errors).toEqual([]);
  });

  it('reports a broken input at its position and keeps the last good derivation, dimmed', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)');
    await expectComponents(page, ['1', '1', '1', '1']);
    await typeExpression(page, '(1 + i');
    const error = page.locator('[data-testid="error"]');
    await error.waitFor();
    await expect(error.textContent()).resolves.toMatch(/\)/);
    await expect(error.locator('mark').count()).resolves.toBe(1);
    await expect(page.locator('.output.stale').count()).resolves.toBe(1);
    // The last good result is still there, and what the user typed is kept.
    expect(await components(page)).toEqual(['1', '1', '1', '1']);
    await expect(input(page).inputValue()).resolves.toBe('(1 + i');
    await saveScreenshot(page, 'calc-error-en');
    await typeExpression(page, '(1 + i)');
    await page.locator('[data-testid="error"]').waitFor({ state: 'hidden' });
    expect(errors).toEqual([]);
  });

  it('keeps the last expression in localStorage', async () => {
    const { page } = await openPage(chromium.browser, '/?view=calc&lang=en');
    await typeExpression(page, '2i · 3j');
    await expectComponents(page, ['0', '0', '0', '6']);
    await page.goto(new URL('/?view=calc&lang=en', page.url()).href);
    await expect(input(page).inputValue()).resolves.toBe('2i · 3j');
  });

  it('restores what was typed when the page is reloaded right after the keystroke', async () => {
    // The URL and storage are written with the keystroke, not deferred: a reload straight after the
    // key (before any frame) must still find the new text, in the address and in storage.
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)');
    await expectComponents(page, ['1', '1', '1', '1']);
    const reloaded = page.waitForEvent('domcontentloaded');
    await page.evaluate(() => {
      const area = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
      area.value = '2i · 3j';
      area.dispatchEvent(new Event('input', { bubbles: true }));
      location.reload();
    });
    await reloaded;
    await page.waitForSelector('[data-testid="result"][data-components]');
    await expect(input(page).inputValue()).resolves.toBe('2i · 3j');
    expect(new URL(page.url()).searchParams.get('expr')).toBe('2i · 3j');
    await expectComponents(page, ['0', '0', '0', '6']);
    await page.goto(new URL('/?view=calc&lang=en', page.url()).href);
    await expect(input(page).inputValue()).resolves.toBe('2i · 3j');
    expect(errors).toEqual([]);
  });

  it('never runs script from the URL', async () => {
    const payload = '<img src=x onerror="window.__pwned=1">';
    const { page, errors } = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(payload)}`,
    );
    await page.locator('[data-testid="error"]').waitFor();
    await expect(
      page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned),
    ).resolves.toBeUndefined();
    await expect(page.locator('img').count()).resolves.toBe(0);
    expect(errors).toEqual([]);
  });
});

describe('calculator: step by step keeps the answer back', () => {
  const PRODUCT = encodeURIComponent('(1 + j + k)(1 + i)');
  const total = (() => {
    const c = calculate('(1 + j + k)(1 + i)');
    return c.ok ? c.derivation.steps.length : 0;
  })();
  const result = (page: Page) => page.locator('[data-testid="result"]');
  const toggle = (page: Page) => page.locator('[data-testid="show-result"]');

  it('shows the result and the 3D preview only at the last step, or earlier on request', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?lang=en&mode=step&expr=${PRODUCT}`);
    const count = page.locator('[data-testid="step-count"]');
    await expect(count.textContent()).resolves.toBe(`Step 1 of ${total}`);
    // Computed (for tools and the message API), but not on screen.
    await page.locator('[data-testid="result"][data-components]').waitFor({ state: 'attached' });
    await expect(result(page).isVisible()).resolves.toBe(false);
    await expect(page.locator('.result-heading').isVisible()).resolves.toBe(false);
    await expect(page.locator('.preview').isVisible()).resolves.toBe(false);
    await expect(toggle(page).textContent()).resolves.toBe('Show the result early');
    await expect(toggle(page).getAttribute('aria-pressed')).resolves.toBe('false');
    await saveScreenshot(page, 'calc-step-answer-held-back');

    await toggle(page).click();
    await result(page).waitFor({ state: 'visible' });
    await expect(toggle(page).getAttribute('aria-pressed')).resolves.toBe('true');
    await toggle(page).click();
    await result(page).waitFor({ state: 'hidden' });

    await page.locator('.steps').click();
    await page.keyboard.press('End');
    await expect(count.textContent()).resolves.toBe(`Step ${total} of ${total}`);
    await result(page).waitFor({ state: 'visible' });
    // 1 + i + 2j is a rotation: its preview is there beside the result.
    await page.locator('.preview').waitFor({ state: 'visible' });
    await expect(toggle(page).isVisible()).resolves.toBe(false);
    await page.keyboard.press('Home');
    await result(page).waitFor({ state: 'hidden' });

    // With all steps on screen the answer is there too.
    await page.getByRole('button', { name: 'All steps' }).click();
    await result(page).waitFor({ state: 'visible' });
    await expect(toggle(page).isVisible()).resolves.toBe(false);
    expect(errors).toEqual([]);
  });

  it.each([
    ['present mode', `/?present=1&lang=de&expr=${PRODUCT}`, 'Ergebnis vorab zeigen'],
    ['an embed', `/?embed=1&mode=step&show=derivation&lang=en&expr=${PRODUCT}`, 'Show the result early'],
  ])('holds the answer back in %s too', async (_name, url, label) => {
    const { page, errors } = await openPage(chromium.browser, url);
    await page.locator('[data-testid="step"].current').waitFor();
    await expect(result(page).isVisible()).resolves.toBe(false);
    await expect(toggle(page).textContent()).resolves.toBe(label);
    await page.keyboard.press('End');
    await result(page).waitFor({ state: 'visible' });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
