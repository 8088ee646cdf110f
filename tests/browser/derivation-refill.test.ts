// A keystroke refills only the steps in sight; those out of sight keep the old working, marked
// `aria-busy`, until the page is idle or they come near (derivation-typeset.ts, `refill`). None may
// be left stale, none may be seen stale, and what is read at once (the result's components, step
// mode's current step) is the new answer's. Each is compared with a page opened on the new
// expression: what the working must show.
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, useChromium } from './page';

const axePath = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

const chromium = useChromium();

// §3.3: 21 lines, most of them below the fold of a 1280 × 800 window; a new k changes most lines.
const ROTATION = (k: number) => `q = cos(30°) - 0,5k; p = 2j + ${k}k; q · p · q*`;

async function opened(query: string, expr: string) {
  const { page, errors } = await openPage(
    chromium.browser,
    `/?view=calc&lang=en&${query}expr=${encodeURIComponent(expr)}`,
  );
  // (attached: step mode holds the result back until the last step)
  await page.waitForSelector('[data-testid="result"][data-components]', { state: 'attached' });
  await settled(page);
  return { page, errors };
}

const settled = (page: Page) =>
  page.waitForFunction(() => !document.querySelector('.output [aria-busy]'), null, { timeout: 30_000 });

/** Every item of the working as a person and a screen reader get it. */
const items = (page: Page) =>
  page.locator('.steps > li').evaluateAll((all) =>
    all.map((li) => ({
      className: li.className,
      rule: li.getAttribute('data-rule'),
      current: li.getAttribute('aria-current'),
      busy: li.getAttribute('aria-busy'),
      text: li.textContent,
    })),
  );

/** What is read in the answer's task (see `typeAndRead`). */
interface AtAnswer {
  /** The items waiting for their refill, and those of them in the viewport. */
  stale: number;
  staleInSight: number;
  /** Step mode's current items (their text), and whether any of them waits. */
  current: (string | null)[];
  currentBusy: boolean;
}

/**
 * Types `expr` in one input event and reads the working in the task that shows the answer (a
 * mutation observer's callback on the result's components), before any frame or idle time.
 * `scroll`: then scrolls to the end, and reads the items in the viewport in the next frame's
 * animation callbacks (after the page's own: registered later), before its paint.
 */
function typeAndRead(page: Page, expr: string, scroll: boolean) {
  return page.evaluate(
    ([text, scrollToEnd]) => {
      const inSight = (li: Element) => {
        const rect = li.getBoundingClientRect();
        return rect.bottom > 0 && rect.top < innerHeight;
      };
      const read = (): AtAnswer => {
        const stale = [...document.querySelectorAll('.steps > li[aria-busy]')];
        const current = [...document.querySelectorAll('.steps > li[aria-current="step"]')];
        return {
          stale: stale.length,
          staleInSight: stale.filter(inSight).length,
          current: current.map((li) => li.textContent),
          currentBusy: current.some((li) => li.matches('[aria-busy], [aria-busy] *')),
        };
      };
      const seen = () =>
        [...document.querySelectorAll('.steps > li')]
          .filter(inSight)
          .map((li) => ({ text: li.textContent, busy: li.hasAttribute('aria-busy') }));
      return new Promise<{ atAnswer: AtAnswer; seen: ReturnType<typeof seen> }>((done) => {
        const result = document.querySelector('[data-testid="result"]')!;
        const observer = new MutationObserver(() => {
          observer.disconnect();
          const atAnswer = read();
          if (!scrollToEnd) return done({ atAnswer, seen: [] });
          scrollTo(0, document.documentElement.scrollHeight);
          requestAnimationFrame(() => done({ atAnswer, seen: seen() }));
        });
        observer.observe(result, { attributes: true, attributeFilter: ['data-components'] });
        const input = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
        input.value = text as string;
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
    },
    [expr, scroll] as const,
  );
}

describe('calculator: the steps out of sight after a keystroke', () => {
  it('are refilled when the page is idle, each as a fresh page shows it', async () => {
    const { page, errors } = await opened('', ROTATION(6));
    const { atAnswer } = await typeAndRead(page, ROTATION(7), false);
    // The key left items out of sight to idle time (else this test tests nothing), none in sight.
    expect(atAnswer.stale).toBeGreaterThan(3);
    expect(atAnswer.staleInSight).toBe(0);
    await settled(page);
    const typed = await items(page);
    const fresh = await opened('', ROTATION(7));
    const expected = await items(fresh.page);
    expect(expected.length).toBeGreaterThan(15);
    expect(typed).toEqual(expected);
    expect([...errors, ...fresh.errors]).toEqual([]);
  });

  it('are refilled before the frame that scrolls them into sight', async () => {
    const { page, errors } = await opened('', ROTATION(6));
    // Scrolled to the end in the answer's task: what the first frame after it shows.
    const { atAnswer, seen } = await typeAndRead(page, ROTATION(8), true);
    expect(atAnswer.stale).toBeGreaterThan(3);
    const fresh = await opened('', ROTATION(8));
    const expected = (await items(fresh.page)).map((item) => item.text);
    expect(seen.length).toBeGreaterThan(3);
    expect(seen.filter((item) => item.busy)).toEqual([]);
    // The items at the end of the list, as the fresh page shows them.
    expect(seen.map((item) => item.text)).toEqual(expected.slice(-seen.length));
    await settled(page);
    expect(await items(page)).toEqual(await items(fresh.page));
    expect([...errors, ...fresh.errors]).toEqual([]);
  });

  it('leave step mode’s current step and the components right at once', async () => {
    const { page, errors } = await opened('mode=step&', ROTATION(6));
    const { atAnswer } = await typeAndRead(page, ROTATION(9), false);
    const fresh = await opened('mode=step&', ROTATION(9));
    const expected = await fresh.page
      .locator('.steps > li[aria-current="step"]')
      .evaluateAll((all) => all.map((li) => li.textContent));
    expect(expected).toHaveLength(1);
    expect(atAnswer.current).toEqual(expected);
    expect(atAnswer.currentBusy).toBe(false);
    const components = (p: Page) => p.locator('[data-testid="result"]').getAttribute('data-components');
    expect(await components(page)).toBe(await components(fresh.page));
    await settled(page);
    expect(await items(page)).toEqual(await items(fresh.page));
    expect([...errors, ...fresh.errors]).toEqual([]);
  });

  it('are refilled before a copy that selects them, not for a copy in the field', async () => {
    const { page, errors } = await opened('', ROTATION(6));
    // Both copies in the answer's task, while the items out of sight wait.
    const waiting = await page.evaluate(
      (expr) =>
        new Promise<{ inField: number; selected: number }>((done) => {
          const busy = () => document.querySelectorAll('.steps > li[aria-busy]').length;
          const input = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
          const observer = new MutationObserver(() => {
            observer.disconnect();
            input.select();
            input.dispatchEvent(new Event('copy', { bubbles: true }));
            const inField = busy();
            getSelection()!.selectAllChildren(document.querySelector('.steps')!);
            document.dispatchEvent(new Event('copy', { bubbles: true }));
            done({ inField, selected: busy() });
          });
          const result = document.querySelector('[data-testid="result"]')!;
          observer.observe(result, { attributes: true, attributeFilter: ['data-components'] });
          input.value = expr;
          input.dispatchEvent(new Event('input', { bubbles: true }));
        }),
      ROTATION(11),
    );
    expect(waiting.inField).toBeGreaterThan(3);
    expect(waiting.selected).toBe(0);
    const copied = await items(page);
    const fresh = await opened('', ROTATION(11));
    expect(copied).toEqual(await items(fresh.page));
    expect([...errors, ...fresh.errors]).toEqual([]);
  });

  it('leave the page without serious accessibility violations while they wait (axe-core)', async () => {
    const { page, errors } = await opened('', ROTATION(6));
    await page.addScriptTag({ path: axePath });
    // axe starts in the answer's task, while the items out of sight still wait for their refill.
    const { stale, violations } = await page.evaluate((expr) => {
      interface Violation {
        id: string;
        impact: string | null;
        nodes: { target: string[] }[];
      }
      const axe = (window as unknown as { axe: { run(d: Document): Promise<{ violations: Violation[] }> } })
        .axe;
      return new Promise<{ stale: number; violations: string[] }>((done) => {
        const observer = new MutationObserver(() => {
          observer.disconnect();
          const stale = document.querySelectorAll('.steps > li[aria-busy]').length;
          void axe.run(document).then((result) =>
            done({
              stale,
              violations: result.violations
                .filter((v) => v.impact === 'serious' || v.impact === 'critical')
                .map((v) => `${v.id} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
            }),
          );
        });
        const result = document.querySelector('[data-testid="result"]')!;
        observer.observe(result, { attributes: true, attributeFilter: ['data-components'] });
        const input = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
        input.value = expr;
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
    }, ROTATION(10));
    expect(stale).toBeGreaterThan(3);
    expect(violations).toEqual([]);
    expect(errors).toEqual([]);
  });
});
