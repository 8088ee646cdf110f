// An expression whose expansion is huge must not freeze the calculator, neither when it is opened
// nor on the next visit, when the calculator opens the expression it remembered.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { taskCpu, TASK_CATEGORIES } from '../perf/five-quaternions';
import { startTrace, type TraceEvent } from '../perf/trace';
import { openPage } from './page';
import type { Page } from 'playwright-core';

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
// Products of five quaternions: the general one has lines of 10 KB of LaTeX (15,000 nodes each),
// once typeset in one go each, and laid out in one go, 0.4 s of the page's thread at a time.
const FIVE_GENERAL = '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)';
/** A six-factor product, its first factor a number (in a trial it kept a click waiting 271 ms). */
const SIX_FACTORS = '(5-6)(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(v+wi+xj+yk)';
const FIVE_NUMERIC =
  '(1234+5678i+9012j+3456k)(7890+1234i+5678j+9012k)(3456+7890i+1234j+5678k)(9012+3456i+7890j+1234k)(5678+9012i+3456j+7890k)';
/**
 * The longest task allowed: this share of the page thread's CPU time from the keystroke until every
 * line is in (a share, not a time, holds on a machine of any speed and load), or, for a derivation
 * that takes little time in all, this many ms of CPU (the aim, with the rest for a slow machine);
 * never more than the cap (CPU time, which load hardly stretches: a share alone would loosen as
 * every task grew slower).
 */
const LONGEST_SHARE = 0.1;
const LONGEST_TASK_MS = 50;
const LONGEST_TASK_CAP_MS = 100;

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

  // The numeric product's components, multiplied out apart (Python's integers, Hamilton's rules).
  const NUMERIC_COMPONENTS = [
    '64333555089731913408',
    '-217179131339050624640',
    '-141798674576098454016',
    '-10205635752538028480',
  ];
  it.each([
    [FIVE_GENERAL, null],
    [FIVE_NUMERIC, NUMERIC_COMPONENTS],
  ])('typesets %s whole without holding the page', async (expr, components) => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)');
    const settled = () =>
      page.waitForFunction(() => !document.querySelector('.output [aria-busy]'), null, { timeout: 30_000 });
    await page.waitForSelector('[data-testid="result"][data-components]');
    await settled();
    await page.evaluate(() => {
      const w = window as unknown as { longTasks: number[] };
      w.longTasks = [];
      new PerformanceObserver((list) => {
        for (const entry of list.getEntries()) w.longTasks.push(entry.duration);
      }).observe({ type: 'longtask' });
    });
    // The thread's CPU time per task, from a trace: a loaded machine stretches the wall time that
    // 'longtask' reports (seen: 10 times), hardly the CPU time.
    const stopTrace = await startTrace<TraceEvent>(page, TASK_CATEGORIES);
    await page.evaluate(() => performance.mark('qlab-five-start'));
    await page.locator('[data-testid="expr-input"]').fill(expr);
    // (1 + i)(1 + j) = 1 + i + j + k: wait for the new result.
    await page.waitForFunction(
      (old) => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !== old,
      JSON.stringify(['1', '1', '1', '1']),
    );
    if (components)
      await expect(page.locator('[data-testid="result"]').getAttribute('data-components')).resolves.toBe(
        JSON.stringify(components),
      );
    await settled();
    // The checks that follow the last line (which lines scroll sideways) run once the page is idle.
    await page.evaluate(() => new Promise((done) => requestIdleCallback(done, { timeout: 2000 })));
    await page.evaluate(() => performance.mark('qlab-five-end'));
    const events = await stopTrace();
    const wall = await page.evaluate(() =>
      Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks),
    );
    const cpu = taskCpu(events);
    expect(cpu.longest, `longest task of ${cpu.total} ms (${wall} ms wall)`).toBeLessThan(
      Math.min(LONGEST_TASK_CAP_MS, Math.max(LONGEST_TASK_MS, LONGEST_SHARE * cpu.total)),
    );
    // Every line whole and readable by a screen reader: each formula (a line or a piece of one)
    // typeset with its MathML, or collapsed with its size as text; none fell back to its source.
    const lines = await page.locator('[data-testid="step"] .step-math').evaluateAll((all) =>
      all.map((line) => {
        const formulas = [...line.querySelectorAll('.katex')];
        const collapsed = line.querySelector('[data-testid="line-limit"]') !== null;
        const spoken = formulas.every((katex) => katex.querySelector('.katex-mathml math'));
        const failed = line.querySelector('.qlab-math-error') !== null;
        return (formulas.length > 0 || collapsed) && spoken && !failed;
      }),
    );
    expect(lines.length).toBeGreaterThan(10);
    expect(lines.every(Boolean)).toBe(true);
    // A line labelled as scrolling sideways does scroll (one not measured yet, out of sight, is a
    // tab stop without that label). Reading the widths here lays out the skipped lines too.
    const labelledWide = await page
      .locator('[data-testid="step"] .step-math[aria-label]')
      .evaluateAll((all) => all.map((box) => box.scrollWidth > box.clientWidth + 1));
    expect(labelledWide.filter((wide) => !wide)).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  /** Per step, the LaTeX of each formula in it (KaTeX's annotation) or a collapsed line's caption. */
  const shownLines = (page: Page) =>
    page
      .locator('[data-testid="step"] .step-math')
      .evaluateAll((all) =>
        all.map((line) =>
          [...line.querySelectorAll('annotation, [data-testid="line-limit"] > span')].map(
            (f) => f.textContent,
          ),
        ),
      );
  const settledPage = (page: Page) =>
    page.waitForFunction(() => !document.querySelector('.output [aria-busy]'), null, { timeout: 30_000 });

  it('shows only the newest derivation when a keystroke comes while pieces are going in', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)');
    await settledPage(page);
    await page.locator('[data-testid="expr-input"]').fill(SIX_FACTORS);
    await page.waitForFunction(() => document.querySelector('.steps .line-piece'), null, { timeout: 30_000 });
    // In one go, so that the pieces cannot all be in before the second expression is typed.
    const before = await page.evaluate((expr) => {
      const busy = document.querySelectorAll('.steps [aria-busy]').length;
      const components = document.querySelector('[data-testid="result"]')?.getAttribute('data-components');
      const input = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
      input.value = expr;
      input.dispatchEvent(new Event('input', { bubbles: true }));
      return { busy, components };
    }, FIVE_GENERAL);
    expect(before.busy).toBeGreaterThan(0);
    await page.waitForFunction(
      (old) => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !== old,
      before.components,
      { timeout: 30_000 },
    );
    await settledPage(page);
    const typed = await shownLines(page);
    // The same expression opened on a page of its own: what its derivation looks like.
    const fresh = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&expr=${encodeURIComponent(FIVE_GENERAL)}`,
    );
    await fresh.page.waitForSelector('[data-testid="result"][data-components]');
    await settledPage(fresh.page);
    const expected = await shownLines(fresh.page);
    expect(expected.flat().length).toBeGreaterThan(expected.length); // long lines, in pieces
    expect(typed).toEqual(expected);
    expect(errors).toEqual([]);
    expect(fresh.errors).toEqual([]);
    await page.context().close();
    await fresh.page.context().close();
  }, 180_000);

  it('writes the worker’s answer anew when the notation or the numbers change', async () => {
    // A power always goes to the worker (thread-cost.ts), which writes the LaTeX for the reading
    // options it was sent; after a toggle the page must write it for the new ones.
    const POWER = '(1/2 + 1/3 i + j)^3';
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)');
    await settledPage(page);
    const before = await page.locator('[data-testid="result"]').getAttribute('data-components');
    await page.locator('[data-testid="expr-input"]').fill(POWER);
    await page.waitForFunction(
      (old) => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !== old,
      before,
      { timeout: 30_000 },
    );
    await page.getByRole('button', { name: '[s, (x, y, z)]' }).click();
    await page.getByRole('button', { name: 'decimal', exact: true }).click();
    await page.waitForFunction(() => new URL(location.href).searchParams.get('numbers') === 'decimal');
    await settledPage(page);
    const resultLatex = (p: Page) => p.locator('[data-testid="result"] annotation').allTextContents();
    const toggled = { lines: await shownLines(page), result: await resultLatex(page) };
    const fresh = await openPage(
      chromium.browser,
      `/?view=calc&lang=en&notation=bracket&numbers=decimal&expr=${encodeURIComponent(POWER)}`,
    );
    await fresh.page.waitForSelector('[data-testid="result"][data-components]');
    await settledPage(fresh.page);
    const expected = { lines: await shownLines(fresh.page), result: await resultLatex(fresh.page) };
    expect(expected.lines.length).toBeGreaterThan(2);
    expect(expected.result.join('')).toMatch(/pmatrix/); // the bracket notation's column vector
    expect(toggled).toEqual(expected);
    expect(errors).toEqual([]);
    expect(fresh.errors).toEqual([]);
    await page.context().close();
    await fresh.page.context().close();
  }, 120_000);

  // Beyond what the page's thread tries itself on opening (thread-cost.ts's PAGE_RUN): 2,000
  // characters (q read as a real number: q* = q), and more term products, which also take longer
  // than its time.
  it.each([
    { name: 'a thousand conjugates', expr: 'q*'.repeat(1000), components: '["q^1000"]' },
    { name: 'matrix((a+bi+cj+dk)^8)', expr: 'matrix((a+bi+cj+dk)^8)', components: null },
  ])(
    'shows $name, opened or remembered, as the worker answers it typed',
    async ({ expr, components }) => {
      const { page, errors } = await openPage(
        chromium.browser,
        `/?view=calc&lang=en&expr=${encodeURIComponent(expr)}`,
      );
      const shown = async () => {
        await page.waitForSelector('[data-testid="result"][data-components]', { timeout: 30_000 });
        await settledPage(page);
        const status = page.locator('[data-testid="calc-status"]');
        const result = await page.locator('[data-testid="result"]').getAttribute('data-components');
        return { result, lines: await shownLines(page), busy: await status.isVisible() };
      };
      const opened = await shown();
      if (components) expect(opened.result).toBe(components);
      expect(opened.lines.length).toBeGreaterThan(2);
      expect(opened.busy).toBe(false);
      // Remembered: the same page without the expression in its URL opens the one last shown.
      const bare = new URL(page.url());
      bare.searchParams.delete('expr');
      await page.goto(bare.href);
      await expect(shown()).resolves.toEqual(opened);
      // Typed after another expression: the worker's answer.
      const input = page.locator('[data-testid="expr-input"]');
      await input.fill('1 + i');
      await page.waitForSelector('[data-testid="result"][data-components=\'["1","1","0","0"]\']');
      await input.fill(expr);
      await page.waitForFunction(
        () =>
          document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !==
          '["1","1","0","0"]',
        null,
        { timeout: 30_000 },
      );
      await expect(shown()).resolves.toEqual(opened);
      expect(errors).toEqual([]);
      await page.context().close();
    },
    120_000,
  );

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
