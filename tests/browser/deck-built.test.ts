// The demo deck as `vite build` ships it, whose reveal.js is trimmed (vite-reveal-trim.ts; the
// other deck tests run the dev server's whole reveal.js): what a lecturer does with it still works
// (fragments step the embed, the keys, the overview, the help and pause overlays, the URL hash),
// a phone gets reveal's scroll view, and nothing reaches the console.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { build, preview, type PreviewServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { newPage, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
let outDir: string;
let server: PreviewServer;
let deckUrl: string;

beforeAll(async () => {
  outDir = mkdtempSync(join(tmpdir(), 'qlab-deck-built-'));
  const configFile = resolve('vite.config.ts');
  await build({ configFile, logLevel: 'error', build: { outDir, emptyOutDir: true, sourcemap: false } });
  server = await preview({
    configFile,
    logLevel: 'error',
    build: { outDir },
    preview: { port: 0, host: '127.0.0.1', strictPort: false },
  });
  deckUrl = new URL('src/deck/index.html', server.resolvedUrls!.local[0]).href;
  chromium = await launchChromium();
}, 120_000);
afterAll(async () => {
  await chromium?.close();
  await server?.close();
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

async function openDeck(
  hash: string,
  viewport: { width: number; height: number },
  mobile = false,
): Promise<{ page: Page; errors: string[] }> {
  const { page, errors } = await newPage(chromium.browser, {
    viewport,
    ...(mobile ? { isMobile: true, hasTouch: true } : {}),
  });
  await page.goto(`${deckUrl}${hash}`);
  await page.waitForSelector('.reveal.ready', { state: 'attached', timeout: 60_000 });
  return { page, errors };
}

/** Waits until the deck's copy of the embed's step counter reads `Schritt n von …`. */
async function expectStep(page: Page, n: number): Promise<void> {
  await page.waitForFunction(
    (want) =>
      new RegExp(`^Schritt ${want} von \\d+$`).test(
        document.querySelector('section.present [data-testid="deck-step"]')?.textContent ?? '',
      ),
    n,
    { timeout: 60_000 },
  );
}

const hasClass = (page: Page, selector: string, name: string) =>
  page.$eval(selector, (element, cls) => element.classList.contains(cls), name);

describe('the built demo deck', () => {
  it('steps, navigates and overlays on a projector', async () => {
    const { page, errors } = await openDeck('#/1', { width: 1920, height: 1080 });
    await expectStep(page, 1);
    await page.locator('section.present h2').click();
    await page.keyboard.press('ArrowRight');
    await expectStep(page, 2);
    await page.keyboard.press('PageUp');
    await expectStep(page, 1);
    await saveScreenshot(page, 'deck-built-product');

    await page.keyboard.press('Escape');
    await page.waitForSelector('.reveal.overview');
    await saveScreenshot(page, 'deck-built-overview');
    await page.keyboard.press('Escape');
    await page.waitForSelector('.reveal:not(.overview)');

    // reveal's help lists the keys, G (jump to slide) among them
    await page.keyboard.press('Shift+Slash');
    const help = page.locator('.r-overlay-help .r-overlay-help-content');
    await help.waitFor();
    expect(await help.textContent()).toContain('Slide overview');
    expect(await help.textContent()).toContain('Jump to slide');
    await page.keyboard.press('Escape');
    await help.waitFor({ state: 'detached' });

    await page.keyboard.press('b');
    expect(await hasClass(page, '.reveal', 'paused')).toBe(true);
    await page.keyboard.press('b');
    expect(await hasClass(page, '.reveal', 'paused')).toBe(false);

    // The URL names the slide, both ways.
    await page.evaluate(() => (location.hash = '#/6'));
    await page.waitForSelector('.slides > section:nth-child(7).present');
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction(() => location.hash === '#/5');

    // G opens reveal's "jump to slide" field: 3 and Enter go to the third slide.
    await page.keyboard.press('g');
    await page.waitForSelector('.jump-to-slide-input');
    await page.keyboard.type('3');
    await page.keyboard.press('Enter');
    await page.waitForSelector('.slides > section:nth-child(3).present');
    expect(errors).toEqual([]);
    await page.context().close();
  }, 240_000);

  it('prints a page per slide for a handout (?print-pdf)', async () => {
    const { page, errors } = await openDeck('?print-pdf', { width: 1280, height: 860 });
    await page.waitForFunction(() => document.querySelectorAll('.pdf-page').length === 7);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('ignores options of trimmed features given in the URL', async () => {
    // reveal.js reads its options from the query too; these name parts the trim removed.
    const { page, errors } = await openDeck('?autoSlide=500&showNotes=true&shuffle=true&embedded=true', {
      width: 1280,
      height: 860,
    });
    expect(await page.locator('.slides > section').first().getAttribute('class')).toContain('present');
    await page.keyboard.press('ArrowRight');
    await page.waitForSelector('.slides > section:nth-child(2).present');
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('gives a phone the scroll view', async () => {
    const { page, errors } = await openDeck('', { width: 390, height: 844 }, true);
    await page.waitForSelector('.reveal-viewport.reveal-scroll');
    expect(await page.locator('.scroll-page').count()).toBe(7);
    await saveScreenshot(page, 'deck-built-phone');
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);
});
