// Nothing typed is lost, and the page keeps answering, in real Chromium: localStorage that throws,
// rapid typing, the examples menu, and an embed flooded with 3000 messages. Clicks are timed in
// the page (a click answered within 100 ms), and nothing may reach the console.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { saveScreenshot, waitForUrlParam } from './page';
import { clickLatency } from './hostile-page';

let chromium: LaunchedBrowser;
let page: Page;
const errors: string[] = [];

beforeAll(async () => {
  chromium = await launchChromium();
  const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
  // Storage as a browser with blocked storage has it: every write throws.
  await context.addInitScript(() => {
    Storage.prototype.setItem = () => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    };
  });
  page = await context.newPage();
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(new URL('/?lang=en', inject('baseUrl')).href);
  await input(page).waitFor();
});
afterAll(async () => {
  await chromium?.close();
});

function input(p: Page) {
  return p.getByTestId('expr-input');
}

/** Follows a link of the header, as a person would. */
async function goTo(name: string): Promise<void> {
  await page.locator('nav a', { hasText: name }).click();
  await page.waitForSelector('main .view > *', { state: 'attached' });
}

const TYPED = '(1 + 2i)(3 - j) + [1, (2, 3, 4)]*';

describe('storage that throws', () => {
  it('keeps the typed expression across Calculator → Rotation → Calculator, and says so once', async () => {
    await input(page).fill(TYPED);
    await waitForUrlParam(page, 'expr', TYPED);
    const notice = page.getByTestId('storage-notice');
    await notice.waitFor();
    await expect(notice.textContent()).resolves.toContain('kept for this session');
    await goTo('Rotation');
    await page.locator('[data-testid="scene"] canvas').waitFor();
    await goTo('Calculator');
    await expect(input(page).inputValue()).resolves.toBe(TYPED);
    await expect(page.getByTestId('storage-notice').count()).resolves.toBe(1);
    await saveScreenshot(page, 'hostile-storage-notice');
    expect(errors).toEqual([]);
  });
});

describe('the examples menu', () => {
  it('keeps the previous expression one undo away', async () => {
    await input(page).fill(TYPED);
    await page.locator('select.examples').selectOption({ label: '2.5 Norm' });
    await expect(input(page).inputValue()).resolves.toBe('|[1, (2, 3, 4)]|');
    await waitForUrlParam(page, 'expr', '|[1, (2, 3, 4)]|');
    await input(page).focus();
    await page.keyboard.press('Control+z');
    await expect(input(page).inputValue()).resolves.toBe(TYPED);
    await waitForUrlParam(page, 'expr', TYPED);
    expect(errors).toEqual([]);
  });
});

describe('rapid typing', () => {
  it('loses no key, and a click right after is answered within 100 ms', async () => {
    await input(page).fill('');
    const text = '(1 + i)(1 + j)(1 + k)(2 - i)(3 + 2j)(1 - k)';
    await input(page).pressSequentially(text, { delay: 0 });
    await expect(input(page).inputValue()).resolves.toBe(text);
    await waitForUrlParam(page, 'expr', text);
    expect(await clickLatency(page, '.input-label')).toBeLessThan(100);
    await page.locator('[data-testid="result"]').waitFor({ state: 'attached' });
    expect(errors).toEqual([]);
  });
});

describe('an embed flooded with messages', () => {
  it('stays responsive under 3000 messages and ends in the last state', async () => {
    const final = '(1 + j + k)(1 + i)';
    const embedUrl = `/?embed=1&view=calc&mode=step&input=full&lang=en&expr=${encodeURIComponent('i · j')}`;
    await page.goto(new URL('/?view=hamilton&lang=en', inject('baseUrl')).href);
    // The host: a same-origin page with the embed in an <iframe>, hearing its state messages.
    await page.evaluate((src) => {
      const frame = document.createElement('iframe');
      frame.src = src;
      frame.style.cssText = 'width:800px;height:600px';
      const w = window as unknown as { states: unknown[] };
      w.states = [];
      addEventListener('message', (event) => {
        if ((event.data as { type?: string })?.type === 'qlab:state') w.states.push(event.data);
      });
      document.body.replaceChildren(frame);
    }, embedUrl);
    const frame = page.frameLocator('iframe');
    await frame.locator('[data-testid="step"].current').waitFor();
    const embed = page.frames().find((f) => f.url().includes('embed=1'))!;

    await page.evaluate((expr) => {
      const target = document.querySelector('iframe')!.contentWindow!;
      for (let i = 0; i < 2997; i++)
        target.postMessage(
          i % 3 === 0
            ? { type: 'qlab:set-expression', expr: `(1 + i)^${(i % 7) + 2}` }
            : { type: 'qlab:next' },
          location.origin,
        );
      target.postMessage({ type: 'qlab:set-expression', expr }, location.origin);
      target.postMessage({ type: 'qlab:goto', step: 2 }, location.origin);
      target.postMessage({ type: 'qlab:next' }, location.origin);
    }, final);
    const latency = await clickLatency(embed, '.input-label');
    console.log(`embed flooded with 3000 messages: a click answered in ${latency.toFixed(0)} ms`);
    expect(latency).toBeLessThan(100);

    // the last state wins: the final expression at step 3, on screen and told to the host
    await page.waitForFunction(
      (expr) => {
        const states = (window as unknown as { states: { expr: string; step: number }[] }).states;
        const last = states.at(-1);
        return last?.expr === expr && last.step === 3;
      },
      final,
      { timeout: 20_000 },
    );
    await expect(embed.locator('[data-testid="expr-input"]').inputValue()).resolves.toBe(final);
    // One answer per batch, not per message: the flood cost a few updates, not 3000 (which took
    // the embed about a minute on a loaded machine before bursts were batched).
    const answers = await page.evaluate(() => (window as unknown as { states: unknown[] }).states.length);
    console.log(`embed flooded with 3000 messages: ${answers} state answers`);
    expect(answers).toBeLessThan(100);
    await expect(embed.getByTestId('step-count').textContent()).resolves.toMatch(/^Step 3 of /);
    expect(errors).toEqual([]);
  });
});
