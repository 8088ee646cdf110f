// Opening app pages in Chromium and collecting every console error and uncaught exception, so a test
// can assert that none reached the console.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, BrowserContextOptions, Frame, Page } from 'playwright-core';
import { expect, inject } from 'vitest';

export interface OpenedPage {
  page: Page;
  /** Console errors and uncaught exceptions seen so far. */
  errors: string[];
}

export async function openPage(
  browser: Browser,
  path: string,
  options: BrowserContextOptions = {},
): Promise<OpenedPage> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, ...options });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(new URL(path, inject('baseUrl')).href);
  return { page, errors };
}

/** Saves a screenshot under test-artifacts/ (kept by CI, looked at by us). */
export async function saveScreenshot(page: Page, name: string): Promise<string> {
  const dir = join(process.cwd(), 'test-artifacts');
  mkdirSync(dir, { recursive: true });
  const file = join(dir, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

/**
 * Statistics of a canvas' pixels, read in the page by drawing it onto a 2D canvas. WebGL canvases
 * need `preserveDrawingBuffer` for this, which our views set.
 */
export async function canvasPixelStats(
  page: Page | Frame,
  selector: string,
): Promise<{ width: number; height: number; opaque: number; distinctColors: number }> {
  return page.$eval(selector, (source) => {
    const canvas = source as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    if (!ctx) throw new Error('no 2D context');
    ctx.drawImage(canvas, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    let opaque = 0;
    const colors = new Set<number>();
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3]! > 0) opaque++;
      colors.add(((data[i]! >> 3) << 10) | ((data[i + 1]! >> 3) << 5) | (data[i + 2]! >> 3));
    }
    return { width: copy.width, height: copy.height, opaque, distinctColors: colors.size };
  });
}

/**
 * Waits until the canvas at `selector` shows a drawn scene (at least `minColors` distinct colours):
 * software WebGL may take many seconds for the first frame.
 */
export async function waitForDrawnCanvas(
  page: Page | Frame,
  selector: string,
  { minColors = 10, timeout = 15_000 } = {},
): Promise<void> {
  await expect
    .poll(async () => (await canvasPixelStats(page, selector)).distinctColors, { timeout, interval: 200 })
    .toBeGreaterThanOrEqual(minColors);
}

/** Waits until the page's URL has `name=value` (views write the URL batched, after a moment). */
export async function waitForUrlParam(
  page: Page,
  name: string,
  value: string,
  timeout = 10_000,
): Promise<void> {
  await page.waitForFunction(
    ([n, v]) => new URLSearchParams(location.search).get(n as string) === v,
    [name, value] as const,
    { timeout },
  );
}
