// The error messages are loaded on demand (src/i18n/errors-on-demand.ts): not before the first
// derivation, yet a message still shows in the user's language with its position on a fresh page,
// and a message that arrives after a newer answer never shows.
import { mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Page, Route } from 'playwright-core';
import { build, preview, type PreviewServer } from 'vite';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { OFFLINE_FILE_NAME } from '../../vite.offline.config';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

/** The modules that word the errors (the dev server serves each source file by its path). */
const MESSAGE_MODULES = /\/src\/i18n\/(errors|messages-parse|messages-eval)\.ts/;

const requested = (page: Page): Promise<string[]> =>
  page.evaluate(() => performance.getEntriesByType('resource').map((entry) => new URL(entry.name).pathname));

const errorBox = (page: Page) => page.locator('[data-testid="error"]');

/** Replaces the input's text without focusing it (so nothing asks for the messages ahead). */
async function setText(page: Page, text: string): Promise<void> {
  await page.evaluate((value) => {
    const area = document.querySelector<HTMLTextAreaElement>('[data-testid="expr-input"]')!;
    area.value = value;
    area.dispatchEvent(new Event('input', { bubbles: true }));
  }, text);
}

describe('error messages on demand', () => {
  it('are not loaded for the first derivation, and load when the student turns to the input', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de&expr=(1%2Bi)(1%2Bj)');
    await page.locator('[data-testid="result"][data-components]').waitFor();
    expect((await requested(page)).filter((path) => MESSAGE_MODULES.test(path))).toEqual([]);
    await page.locator('[data-testid="expr-input"]').focus();
    await page.waitForFunction(
      (source) =>
        performance.getEntriesByType('resource').some((entry) => new RegExp(source).test(entry.name)),
      MESSAGE_MODULES.source,
    );
    expect(errors).toEqual([]);
  });

  it('show in German with the position on a fresh page that opens with a broken input', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de&expr=(1%20%2B%20i');
    await errorBox(page).waitFor();
    await expect(errorBox(page).locator('.error-message').textContent()).resolves.toBe(
      "')' erwartet, um die '(' bei 1 zu schließen",
    );
    await expect(errorBox(page).locator('mark').textContent()).resolves.toBe('(');
    expect(errors).toEqual([]);
  });

  it('drop a message that arrives after the input was corrected', async () => {
    const context = await chromium.browser.newContext();
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
    page.on('pageerror', (error) => errors.push(String(error)));
    // The messages' module is held back until the input has been corrected.
    const held: Route[] = [];
    let asked = () => {};
    const askedFor = new Promise<void>((done) => (asked = done));
    await page.route(MESSAGE_MODULES, (route) => {
      held.push(route);
      asked();
    });
    await page.goto(new URL('/?view=calc&lang=en&expr=(1%2Bi)(1%2Bj)', inject('baseUrl')).href);
    await page
      .locator('[data-testid="result"][data-components="[\\"1\\",\\"1\\",\\"1\\",\\"1\\"]"]')
      .waitFor();
    await setText(page, '2i + sinn(3)');
    await askedFor;
    await setText(page, '2i · 3j');
    await page
      .locator('[data-testid="result"][data-components="[\\"0\\",\\"0\\",\\"0\\",\\"6\\"]"]')
      .waitFor();
    for (const route of held) await route.continue();
    await page.unroute(MESSAGE_MODULES);
    // Once the tables are in (and the callbacks queued before this one have run), the stale message
    // has not shown; a new mistake is then worded.
    // (A string: vitest would rewrite a function's dynamic import for Node.)
    await page.evaluate(`import('/src/i18n/errors-on-demand.ts').then((lazy) => lazy.loadErrorMessages())`);
    await expect(errorBox(page).isHidden()).resolves.toBe(true);
    await setText(page, 'rot(1)');
    await errorBox(page).waitFor();
    await expect(errorBox(page).locator('.error-message').textContent()).resolves.toBe(
      'rot takes 2 arguments, not 1: rot(axis, angle)',
    );
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});

// The same in the build a student gets: the messages are a chunk of their own, which the first
// derivation does not fetch; and the single file (its chunks inlined) words an error at once.
describe('error messages on demand, built', () => {
  let outDir: string;
  let server: PreviewServer;
  beforeAll(async () => {
    outDir = mkdtempSync(join(tmpdir(), 'qlab-errors-'));
    await build({ logLevel: 'error', build: { outDir, emptyOutDir: true } });
    await build({
      configFile: resolve('vite.offline.config.ts'),
      logLevel: 'error',
      build: { outDir, emptyOutDir: false },
    });
    server = await preview({ logLevel: 'error', build: { outDir }, preview: { port: 0, host: '127.0.0.1' } });
  }, 240_000);
  afterAll(async () => {
    await new Promise((done) => server?.httpServer.close(done));
    if (outDir) rmSync(outDir, { recursive: true, force: true });
  });

  /** The chunk that holds the message tables (named after errors.ts). */
  const messagesChunk = () => {
    const names = readdirSync(join(outDir, 'assets')).filter((name) => /^errors-[\w-]+\.js$/.test(name));
    expect(names).toHaveLength(1);
    return names[0]!;
  };

  it('leaves the messages out of what the first derivation loads', async () => {
    const chunk = messagesChunk();
    const context = await chromium.browser.newContext();
    const page = await context.newPage();
    await page.goto(`${server.resolvedUrls!.local[0]}?view=calc&lang=de&expr=(1%2Bi)(1%2Bj)`);
    await page.locator('[data-testid="result"][data-components]').waitFor();
    const scripts = (await requested(page)).filter((path) => path.endsWith('.js'));
    expect(scripts.some((path) => path.includes('/assets/calculator-view-'))).toBe(true);
    expect(scripts.filter((path) => path.endsWith(chunk))).toEqual([]);
    // Nor does the HTML ask for them ahead.
    expect(await page.content()).not.toContain(chunk);
    await context.close();
  });

  it('words an error in German with its position in the single file from file://', async () => {
    const context = await chromium.browser.newContext();
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
    page.on('pageerror', (error) => errors.push(String(error)));
    const file = pathToFileURL(join(outDir, OFFLINE_FILE_NAME)).href;
    await page.goto(`${file}?view=calc&lang=de&expr=${encodeURIComponent('2i + sinn(3)')}`);
    await errorBox(page).waitFor({ timeout: 20_000 });
    await expect(errorBox(page).locator('.error-message').textContent()).resolves.toBe(
      "unbekannte Funktion 'sinn'. Meintest du sin?",
    );
    await expect(errorBox(page).locator('mark').textContent()).resolves.toBe('sinn');
    expect(errors).toEqual([]);
    await context.close();
  });
});
