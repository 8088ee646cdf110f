// Opening app pages in Chromium and collecting every console error and uncaught exception, so a test
// can assert that none reached the console.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, BrowserContextOptions, Frame, Page } from 'playwright-core';
import { afterAll, afterEach, beforeAll, expect, inject } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';

export interface OpenedPage {
  page: Page;
  /** Console errors and uncaught exceptions seen so far. */
  errors: string[];
}

/**
 * The Chromium of a test file: launched before its first test, closed after its last, and every
 * test's pages closed after it (a view still animating in the background slows software WebGL).
 */
export function useChromium(): { readonly browser: Browser } {
  let chromium: LaunchedBrowser | undefined;
  beforeAll(async () => {
    chromium = await launchChromium();
  });
  afterAll(async () => {
    await chromium?.close();
  });
  afterEach(async () => {
    await Promise.all(chromium?.browser.contexts().map((c) => c.close()) ?? []);
  });
  return {
    get browser() {
      if (!chromium) throw new Error('Chromium is launched before the first test');
      return chromium.browser;
    },
  };
}

/** A new page in a context of its own (1280 × 800 unless `options` say otherwise), collecting errors. */
export async function newPage(browser: Browser, options: BrowserContextOptions = {}): Promise<OpenedPage> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, ...options });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  return { page, errors };
}

/** {@link newPage} at the app's `path` (relative to the test server; an absolute URL as it is). */
export async function openPage(
  browser: Browser,
  path: string,
  options: BrowserContextOptions = {},
): Promise<OpenedPage> {
  const opened = await newPage(browser, options);
  await opened.page.goto(new URL(path, inject('baseUrl')).href);
  return opened;
}

/** Saves a screenshot under test-artifacts/ (kept by CI, looked at by us). */
export async function saveScreenshot(page: Page, name: string): Promise<string> {
  const dir = join(process.cwd(), 'test-artifacts');
  mkdirSync(dir, { recursive: true });
  const file = join(dir, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

/** What {@link canvasPixelStats} tells of a canvas' pixels. */
export interface PixelStats {
  readonly width: number;
  readonly height: number;
  /** Pixels not fully transparent. */
  readonly opaque: number;
  /** Colours at 5 bits a channel. */
  readonly distinctColors: number;
  /** A fingerprint of every pixel: to see that a change reached the picture, or that two are the same. */
  readonly hash: number;
  /**
   * Opaque grey pixels (no hue) at 4.5 : 1 or more against the container's background: in a scene,
   * the labels (arrows, axes and arcs are coloured).
   */
  readonly contrastingGrey: number;
}

/**
 * Statistics of a canvas' pixels, read in the page by drawing it onto a 2D canvas. WebGL canvases
 * need `preserveDrawingBuffer` for this, which our views set.
 */
export async function canvasPixelStats(page: Page | Frame, selector: string): Promise<PixelStats> {
  return page.$eval(selector, (source) => {
    const canvas = source as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    if (!ctx) throw new Error('no 2D context');
    ctx.drawImage(canvas, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    // relative luminance (WCAG) of an sRGB colour
    const lin = (v: number) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4);
    const luminance = (r: number, g: number, b: number) =>
      0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
    const back = (getComputedStyle(canvas.parentElement ?? canvas).backgroundColor.match(/\d+/g) ?? []).map(
      Number,
    );
    const lb = luminance(back[0] ?? 0, back[1] ?? 0, back[2] ?? 0);
    let opaque = 0;
    let hash = 0;
    let contrastingGrey = 0;
    const colors = new Set<number>();
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b, a] = [data[i]!, data[i + 1]!, data[i + 2]!, data[i + 3]!];
      if (a > 0) opaque++;
      colors.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
      hash = (hash * 31 + r + 7 * g + 13 * b + 17 * a) | 0;
      if (a < 200 || Math.max(r, g, b) - Math.min(r, g, b) > 24) continue;
      const l = luminance(r, g, b);
      if ((Math.max(l, lb) + 0.05) / (Math.min(l, lb) + 0.05) >= 4.5) contrastingGrey++;
    }
    return {
      width: copy.width,
      height: copy.height,
      opaque,
      distinctColors: colors.size,
      hash,
      contrastingGrey,
    };
  });
}

/** The canvas' {@link PixelStats.hash}. */
export const canvasPixelHash = async (page: Page | Frame, selector: string) =>
  (await canvasPixelStats(page, selector)).hash;

/** The canvas' {@link PixelStats.contrastingGrey} pixels. */
export const contrastingGreyPixels = async (page: Page | Frame, selector: string) =>
  (await canvasPixelStats(page, selector)).contrastingGrey;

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
