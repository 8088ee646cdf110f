// The single-file build (vite.offline.config.ts) as a lecturer uses it from a USB stick: opened by
// file://, no server, the network blocked. Every view must work, with the KaTeX fonts from the file.
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BrowserContext, Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { OFFLINE_FILE_NAME } from '../../vite.offline.config';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { canvasPixelStats, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
let outDir: string;
let fileUrl: string;

beforeAll(async () => {
  outDir = mkdtempSync(join(tmpdir(), 'qlab-offline-'));
  await build({
    configFile: resolve('vite.offline.config.ts'),
    logLevel: 'error',
    build: { outDir, emptyOutDir: true },
  });
  fileUrl = pathToFileURL(join(outDir, OFFLINE_FILE_NAME)).href;
  chromium = await launchChromium(['--disable-background-networking']);
}, 120_000);
afterAll(async () => {
  await chromium?.close();
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

interface Offline {
  page: Page;
  context: BrowserContext;
  errors: string[];
  /** Every request that tried to leave the file (all are aborted). */
  network: string[];
}

/** Opens the single file with `query`, every request but file:, data: and blob: aborted. */
async function openOffline(query: string): Promise<Offline> {
  const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const network: string[] = [];
  await context.route('**', (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url)) return route.continue();
    network.push(url);
    return route.abort();
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(`${fileUrl}?${query}`);
  return { page, context, errors, network };
}

describe('single-file offline build', () => {
  it('is one file, with everything inside', () => {
    const size = statSync(join(outDir, OFFLINE_FILE_NAME)).size;
    expect(size).toBeGreaterThan(500_000); // KaTeX, three.js and 20 woff2 fonts: not a stub page
  });

  it('works a derivation out, typeset with the KaTeX fonts of the file', async () => {
    const expr = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';
    const { page, context, errors, network } = await openOffline(
      `view=calc&lang=de&expr=${encodeURIComponent(expr)}`,
    );
    // §3.3: P(0, 2, 6) turned 60° clockwise about z is (√3, 1, 6), the image quaternion 0 + √3 i + j + 6k.
    await page.waitForFunction(
      () => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !== null,
      undefined,
      { timeout: 20_000 },
    );
    const components = await page.locator('[data-testid="result"]').getAttribute('data-components');
    expect(JSON.parse(components ?? 'null')).toEqual(['0', 'sqrt(3)', '1', '6']);
    expect(await page.locator('[data-testid="step"] .katex').count()).toBeGreaterThan(3);
    const fonts = await page.evaluate(async () => {
      const main = await document.fonts.load('1em KaTeX_Main');
      await document.fonts.ready;
      const katexFaces = [...document.fonts].filter((face) => face.family.includes('KaTeX'));
      return {
        main: main.map((face) => face.status),
        check: document.fonts.check('1em KaTeX_Main'),
        failed: katexFaces.filter((face) => face.status === 'error').map((face) => face.family),
        loaded: katexFaces.filter((face) => face.status === 'loaded').length,
      };
    });
    expect(fonts.main).toEqual(['loaded']);
    expect(fonts.check).toBe(true);
    expect(fonts.failed).toEqual([]);
    expect(fonts.loaded).toBeGreaterThan(1); // Main and at least the math italic of the variables
    await saveScreenshot(page, 'offline-calc');
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it.each(['rotation', 'gimbal', 'interpolation'])('draws the %s scene', async (view) => {
    const { page, context, errors, network } = await openOffline(`view=${view}&lang=en&play=0`);
    const canvas = '[data-testid="scene"] canvas';
    await page.waitForSelector(canvas, { timeout: 20_000 });
    let stats = await canvasPixelStats(page, canvas);
    for (let i = 0; i < 50 && stats.distinctColors < 10; i++) {
      await page.waitForTimeout(200); // software WebGL draws slowly
      stats = await canvasPixelStats(page, canvas);
    }
    expect(stats.width).toBeGreaterThan(100);
    expect(stats.opaque).toBeGreaterThan(1000);
    expect(stats.distinctColors).toBeGreaterThanOrEqual(10);
    await saveScreenshot(page, `offline-${view}`);
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('shows the Hamilton triangle and the chapters', async () => {
    const { page, context, errors, network } = await openOffline('view=hamilton&lang=en');
    await page.waitForSelector('main svg', { timeout: 20_000 });
    for (const chapter of ['chapter-2', 'chapter-3', 'chapter-4', 'chapter-5']) {
      await page.goto(`${fileUrl}?view=${chapter}&lang=de`);
      await page.waitForFunction(
        () => (document.querySelector('main')?.textContent?.length ?? 0) > 500,
        undefined,
        {
          timeout: 20_000,
        },
      );
      expect(await page.locator('.load-error').count()).toBe(0);
    }
    await saveScreenshot(page, 'offline-chapter-5');
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});
