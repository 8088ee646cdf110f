// The reveal.js plugin in a real deck, with the deck and the app on different origins (localhost and
// 127.0.0.1): the presenter's keys, sent to the deck, step the embedded derivation first and move
// to the next slide only after its last step; ← mirrors that; coming back to the slide shows the
// last step; the next slide's fragment still works.
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { calculate } from '../../src/symbolic';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { saveScreenshot } from './page';

const EXPR = '(1 + j + k)(1 + i)';

let chromium: LaunchedBrowser;
let page: Page;
const errors: string[] = [];

beforeAll(async () => {
  chromium = await launchChromium();
  const app = new URL(inject('baseUrl'));
  const deckOrigin = `${app.protocol}//localhost:${app.port}`;
  expect(deckOrigin).not.toBe(app.origin);
  const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
  page = await context.newPage();
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  const deckUrl = `${deckOrigin}/tests/browser/fixtures/reveal-plugin.html?app=${encodeURIComponent(app.origin)}#/1`;
  await page.goto(deckUrl);
  await page.waitForSelector('body[data-ready="1"]', { state: 'attached', timeout: 90_000 });
}, 150_000);
afterAll(async () => {
  await chromium?.close();
});

function totalSteps(): number {
  const c = calculate(EXPR);
  if (!c.ok) throw new Error('the engine rejected the example');
  return c.derivation.steps.length;
}

async function embed(): Promise<Frame> {
  const frame = await (await page.waitForSelector('iframe[data-qlab]', { state: 'attached' })).contentFrame();
  if (!frame) throw new Error('no embed frame');
  return frame;
}

async function expectEmbedStep(n: number, total: number): Promise<void> {
  const frame = await embed();
  await frame.waitForFunction(
    (text) => document.querySelector('[data-testid="step-count"]')?.textContent === text,
    `Schritt ${n} von ${total}`,
    { timeout: 60_000 },
  );
}

async function expectSlide(h: number): Promise<void> {
  await page.waitForFunction(
    (want) => (window as unknown as { deck: { getIndices(): { h: number } } }).deck.getIndices().h === want,
    h,
  );
}

describe('the reveal.js plugin', () => {
  it('steps the embed with the deck’s keys, then moves on, and back', async () => {
    const total = totalSteps();
    expect(total).toBeGreaterThan(2);
    await expectEmbedStep(1, total);
    await page.locator('section.present h2').click(); // the focus on the deck, as with a remote
    for (let n = 2; n <= total; n++) {
      await page.keyboard.press(n % 2 === 0 ? 'ArrowRight' : 'PageDown');
      await expectEmbedStep(n, total);
      await expectSlide(1);
    }
    await saveScreenshot(page, 'reveal-plugin-last-step');
    await page.keyboard.press('PageDown'); // after the last step: the next slide
    await expectSlide(2);
    await page.keyboard.press('ArrowRight'); // its fragment still works
    await page.waitForSelector('section.present .fragment.visible', { state: 'attached' });
    await page.keyboard.press('ArrowLeft'); // the fragment goes away first
    await page.waitForSelector('section.present .fragment:not(.visible)', { state: 'attached' });
    await page.keyboard.press('ArrowLeft'); // back on the slide: the last step, then backwards
    await expectSlide(1);
    await expectEmbedStep(total, total);
    await page.keyboard.press('PageUp');
    await expectEmbedStep(total - 1, total);
    await expectSlide(1);
    expect(errors).toEqual([]);
  }, 240_000);

  it('hands a key past the last step back to the deck when the focus is inside the frame', async () => {
    const total = totalSteps();
    await expectSlide(1);
    const frame = await embed();
    await frame.locator('[data-testid="step-count"]').click(); // the presenter clicked into the frame
    await page.keyboard.press('End');
    await expectEmbedStep(total, total);
    await page.keyboard.press('ArrowRight'); // past the last step: the deck moves on
    await expectSlide(2);
    await page.keyboard.press('ArrowRight'); // and has the focus again: its fragment shows
    await page.waitForSelector('section.present .fragment.visible', { state: 'attached' });
    expect(errors).toEqual([]);
  }, 240_000);
});
