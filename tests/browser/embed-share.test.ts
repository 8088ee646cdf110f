// The Share dialog as a lecturer uses it: its choices change the snippet and the live preview, and
// the snippet, pasted as it is into a slide on another origin, steps with PageDown, → and Space
// inside the frame and with the message API from the slide.
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { calculate } from '../../src/symbolic';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot } from './page';

const PRODUCT = '(1 + j + k)(1 + i)';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

/** The src of the one <iframe> in an HTML snippet, its entities decoded as a browser would. */
function iframeSrc(html: string): URL {
  const match = /<iframe src="([^"]*)"/.exec(html);
  if (!match) throw new Error(`no iframe in ${html}`);
  return new URL(
    match[1]!
      .replace(/&quot;/g, '"')
      .replace(/&lt;/g, '<')
      .replace(/&amp;/g, '&'),
  );
}

async function snippetOf(page: Page): Promise<string> {
  return page.locator('[data-testid="share-snippet"]').inputValue();
}

/** Pastes `snippet` into a slide of `width`×`height` on the localhost origin; returns the frame. */
async function paste(page: Page, snippet: string, width: number, height: number): Promise<Frame> {
  await page.setContent(
    `<!doctype html><body style="margin:0"><section style="width:${width}px;height:${height}px">${snippet}</section></body>`,
  );
  await page.evaluate(() => {
    const states: unknown[] = [];
    (window as unknown as { states: unknown[] }).states = states;
    window.addEventListener('message', (event) => states.push(event.data));
  });
  const frame = await (await page.waitForSelector('iframe'))!.contentFrame();
  if (!frame) throw new Error('the snippet made no frame');
  return frame;
}

async function expectStep(frame: Frame, n: number, total: number): Promise<void> {
  await frame.waitForFunction(
    (text) => document.querySelector('[data-testid="step-count"]')?.textContent === text,
    `Step ${n} of ${total}`,
    { timeout: 60_000 },
  );
}

describe('the Share dialog', () => {
  it('makes a step-by-step snippet by default, and one for each choice', async () => {
    const { page, errors } = await openPage(
      chromium.browser,
      `/?lang=en&expr=${encodeURIComponent(PRODUCT)}`,
      { viewport: { width: 1280, height: 900 } },
    );
    await page.locator('[data-testid="share"]').click();
    await page.locator('[data-testid="share-dialog"]').waitFor();
    const first = await snippetOf(page);
    const src = iframeSrc(first);
    expect(Object.fromEntries(src.searchParams)).toMatchObject({
      embed: '1',
      mode: 'step',
      show: 'derivation',
      input: 'hidden',
      lang: 'en',
      expr: PRODUCT,
    });
    expect(first).toContain('width="960" height="540"');
    const preview = page.locator('[data-testid="share-preview"]');
    await expect(preview.getAttribute('src')).resolves.toBe(src.href);
    await expect(page.locator('[data-testid="share-embed-link"]').inputValue()).resolves.toBe(src.href);
    // The dialog says in the app how the snippet goes on a slide and how the deck steps it.
    await expect(page.locator('[data-testid="share-how"]').textContent()).resolves.toContain(
      'quaternion-lab-reveal.js',
    );

    await page.locator('[data-testid="share-reading"] [data-value="all"]').click();
    await page.locator('[data-testid="share-input"] [data-value="compact"]').click();
    await page.locator('[data-testid="share-present"]').check();
    await page.locator('[data-testid="share-theme"] [data-value="dark"]').click();
    await page.locator('[data-testid="share-lang"] [data-value="de"]').click();
    await page.locator('[data-testid="share-frame"]').selectOption('fill');
    const changed = await snippetOf(page);
    expect(Object.fromEntries(iframeSrc(changed).searchParams)).toMatchObject({
      mode: 'all',
      input: 'compact',
      present: '1',
      theme: 'dark',
      lang: 'de',
    });
    expect(iframeSrc(changed).searchParams.has('show')).toBe(false);
    expect(changed).toContain('style="width:100%;height:100%;border:0"');
    await expect(preview.getAttribute('src')).resolves.toBe(iframeSrc(changed).href);

    await page.locator('[data-testid="share-view"]').selectOption('gimbal');
    const gimbal = iframeSrc(await snippetOf(page));
    expect(gimbal.searchParams.get('view')).toBe('gimbal');
    expect(gimbal.searchParams.has('expr')).toBe(false);
    await expect(page.locator('[data-testid="share-reading"]').isVisible()).resolves.toBe(false);
    await page.locator('[data-testid="share-view"]').selectOption('calc');
    await page.locator('[data-testid="share-frame"]').selectOption('800x600');
    await expect(snippetOf(page)).resolves.toContain('width="800" height="600"');
    await page.locator('[data-testid="share-preview"]').contentFrame().locator('.katex').first().waitFor();
    await saveScreenshot(page, 'share-dialog-choices');
    expect(errors).toEqual([]);
  });

  it('gives a snippet that steps as pasted: PageDown, →, Space in the frame, and messages', async () => {
    const c = calculate(PRODUCT);
    if (!c.ok) throw new Error('the engine rejected the example');
    const total = c.derivation.steps.length;
    const { page, errors } = await openPage(
      chromium.browser,
      `/?lang=en&expr=${encodeURIComponent(PRODUCT)}`,
      { viewport: { width: 1280, height: 900 } },
    );
    await page.locator('[data-testid="share"]').click();
    const snippet = await snippetOf(page);

    // The slide: on localhost, while the app is on 127.0.0.1.
    const app = new URL(inject('baseUrl'));
    await page.goto(`${app.protocol}//localhost:${app.port}/tests/browser/fixtures/embed-host.html`);
    const frame = await paste(page, snippet, 1280, 720);
    await expectStep(frame, 1, total);
    await page.locator('iframe').click({ position: { x: 400, y: 300 } }); // into the frame
    await page.keyboard.press('PageDown');
    await expectStep(frame, 2, total);
    await page.keyboard.press('ArrowRight');
    await expectStep(frame, 3, total);
    await page.keyboard.press(' ');
    await expectStep(frame, 4, total);
    await page.keyboard.press('PageUp');
    await expectStep(frame, 3, total);
    await page.evaluate(() =>
      document.querySelector('iframe')!.contentWindow!.postMessage({ type: 'qlab:next' }, '*'),
    );
    await expectStep(frame, 4, total);
    await page.waitForFunction(
      (n) =>
        (window as unknown as { states: { type: string; step: number }[] }).states.some(
          (m) => m.type === 'qlab:state' && m.step === n,
        ),
      4,
    );
    await saveScreenshot(page, 'share-snippet-pasted-1280x720');
    expect(errors).toEqual([]);
  });
});
