// The single-file build (vite.offline.config.ts) as a lecturer uses it from a USB stick: opened by
// file://, no server, the network blocked. Every view must work, with the KaTeX fonts from the file.
import { mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { pathToFileURL } from 'node:url';
import type { BrowserContext, Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_STATE, VIEWS } from '../../src/ui/url-state';
import { OFFLINE_FILE_NAME } from '../../vite.offline.config';
import { EAGER_COMPILE_HINT } from '../../vite-inert-chunks';
import { KEPT_FONTS } from '../../vite-katex-trim';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { canvasPixelStats, saveScreenshot, waitForDrawnCanvas } from './page';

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

/**
 * Opens the single file with `query`, every request but file:, data: and blob: aborted (`page`
 * other than the file: that page's own requests are let through too).
 */
async function openOffline(query: string, page = fileUrl): Promise<Offline> {
  const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const network: string[] = [];
  const own = new URL(page).origin;
  await context.route('**', (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url) || (own !== 'null' && url.startsWith(own))) return route.continue();
    network.push(url);
    return route.abort();
  });
  const tab = await context.newPage();
  const errors: string[] = [];
  tab.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  tab.on('pageerror', (error) => errors.push(String(error)));
  await tab.goto(`${page}?${query}`);
  return { page: tab, context, errors, network };
}

/** §3.3 of the paper: P(0, 2, 6) turned 60° clockwise about z. */
const ROTATION_3_3 = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';

/**
 * The page (opened with ROTATION_3_3) shows (√3, 1, 6), the image quaternion 0 + √3 i + j + 6k, and
 * its derivation typeset with the KaTeX fonts the file brought.
 */
async function expectTypesetDerivation(page: Page): Promise<void> {
  await page.waitForFunction(
    () => document.querySelector('[data-testid="result"]')?.getAttribute('data-components') !== null,
    undefined,
    { timeout: 20_000 },
  );
  const components = await page.locator('[data-testid="result"]').getAttribute('data-components');
  expect(JSON.parse(components ?? 'null')).toEqual(['0', 'sqrt(3)', '1', '6']);
  // (The lines out of sight are typeset once the page is idle.)
  await page.waitForFunction(() => !document.querySelector('.steps [aria-busy]'));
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
  await expectKeptKatexFamilies(page);
}

/**
 * The KaTeX faces the page's typeset text is drawn in (`Main-Italic` for KaTeX_Main in italic): only
 * those the file keeps. Read from the elements that hold text themselves, in their computed style.
 */
async function expectKeptKatexFamilies(page: Page): Promise<void> {
  await page.waitForFunction(() => document.querySelectorAll('.katex').length > 0, undefined, {
    timeout: 20_000,
  });
  const asked = await page.evaluate(() => [
    ...new Set(
      [...document.querySelectorAll<HTMLElement>('.katex, .katex *')]
        .filter((el) => [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent!.trim() !== ''))
        .map((el) => {
          const style = getComputedStyle(el);
          const family = (style.fontFamily.split(',')[0] ?? '').trim().replace(/^["']|["']$/g, '');
          const bold = Number(style.fontWeight) >= 600 ? 'Bold' : '';
          const italic = style.fontStyle === 'italic' ? 'Italic' : '';
          return `${family}-${bold + italic || 'Regular'}`;
        }),
    ),
  ]);
  expect(asked).toContain('KaTeX_Main-Regular');
  const katexFaces = asked.filter((face) => face.startsWith('KaTeX_')).map((face) => face.slice(6));
  expect(katexFaces.filter((face) => !KEPT_FONTS.includes(face))).toEqual([]);
}

/**
 * The engine worker answers: a check of a working (1 + 2i)(3 − j) = 3 + 6i − j − 2k (i·j = k; the
 * second line has the j·i slip +2k) and a typed expression, (1 + j + k)(1 + i) = 1 + i + 2j. Returns
 * the URLs of the workers the page started.
 */
async function expectEngineWorker(page: Page, appUrl: string): Promise<string[]> {
  const workers: string[] = [];
  page.on('worker', (worker) => workers.push(worker.url()));
  const work = ['= 3 + 6i - j - 2k', '= 3 + 6i - j + 2k'].join('\n');
  await page.goto(
    `${appUrl}?${new URLSearchParams({ view: 'check', lang: 'en', expr: '(1 + 2i)(3 - j)', work })}`,
  );
  await expect
    .poll(
      () =>
        page.$$eval('[data-testid="check-line"]', (rows) =>
          rows.map((r) => (r as HTMLElement).dataset.verdict),
        ),
      { timeout: 20_000 },
    )
    .toEqual(['right', 'wrong']);
  await page.goto(`${appUrl}?view=calc&lang=en`);
  await page.locator('[data-testid="expr-input"]').fill('(1 + j + k)(1 + i)');
  await page.waitForFunction(
    () =>
      document.querySelector('[data-testid="result"]')?.getAttribute('data-components') ===
      '["1","1","2","0"]',
    undefined,
    { timeout: 20_000 },
  );
  await expect.poll(() => workers.length).toBeGreaterThanOrEqual(1);
  return workers;
}

/**
 * The scripts the page's V8 parses from now on (a list that grows), with a test of whether one
 * of them is three.js (which marks itself with `__THREE__`), read from V8: a packed chunk's text
 * is in the page only once it is unpacked.
 */
async function parsedScripts(page: Page) {
  const cdp = await page.context().newCDPSession(page);
  const scripts: { id: string; url: string }[] = [];
  cdp.on('Debugger.scriptParsed', (script) => scripts.push({ id: script.scriptId, url: script.url }));
  await cdp.send('Debugger.enable');
  const isThree = async (id: string) =>
    (await cdp.send('Debugger.getScriptSource', { scriptId: id })).scriptSource.includes('__THREE__');
  return {
    scripts,
    /** The URLs of the parsed scripts that are three.js. */
    three: async () =>
      (await Promise.all(scripts.map(async ({ id, url }) => ((await isThree(id)) ? [url] : [])))).flat(),
  };
}

/** The single file's chunks: file name, packed or not, and text (unpacked with node's zlib). */
function fileChunks(): { file: string; packed: boolean; text: string }[] {
  const html = readFileSync(join(outDir, OFFLINE_FILE_NAME), 'latin1');
  return [
    ...html.matchAll(/<script type="text\/x-qlab-chunk" data-file="([^"]+)"( data-gzip)?>([^<]*)/g),
  ].map(([, file, packed, body]) => ({
    file: file!,
    packed: packed !== undefined,
    text: packed ? gunzipSync(Buffer.from(body!, 'base64')).toString('utf8') : body!,
  }));
}

describe('single-file offline build', () => {
  it('is one file, with everything inside', () => {
    const size = statSync(join(outDir, OFFLINE_FILE_NAME)).size;
    expect(size).toBeGreaterThan(500_000); // KaTeX, three.js (packed) and 11 woff2 fonts: not a stub page
  });

  it('works a derivation out, typeset with the KaTeX fonts of the file', async () => {
    const { page, context, errors, network } = await openOffline(
      `view=calc&lang=de&expr=${encodeURIComponent(ROTATION_3_3)}`,
    );
    await expectTypesetDerivation(page);
    await saveScreenshot(page, 'offline-calc');
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it.each(['rotation', 'gimbal', 'interpolation', 's3'])('draws the %s scene', async (view) => {
    const { page, context, errors, network } = await openOffline(`view=${view}&lang=en&play=0`);
    const canvas = '[data-testid="scene"] canvas';
    await page.waitForSelector(canvas, { timeout: 20_000 });
    await waitForDrawnCanvas(page, canvas, { timeout: 10_000 });
    const stats = await canvasPixelStats(page, canvas);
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
      await expectKeptKatexFamilies(page);
    }
    await saveScreenshot(page, 'offline-chapter-5');
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('parses three.js only once a view asks for it, unpacked then', async () => {
    // The check view draws nothing in 3D. (The calculator and the chapters load three.js after their
    // first derivation, for the aeroplane beside a rotation; the Hamilton view with the 3D views'
    // controls.)
    const three = fileChunks().filter((chunk) => chunk.text.includes('__THREE__'));
    expect(three.length).toBeGreaterThanOrEqual(1);
    expect(three.every((chunk) => chunk.packed)).toBe(true);
    const { page, context, errors, network } = await openOffline('view=check&lang=en');
    const parsed = await parsedScripts(page);
    // (A module graph is parsed before it runs: once the view is up, its imports are all parsed.)
    await page.waitForSelector('[data-testid="check-task"]', { timeout: 20_000 });
    expect(await parsed.three()).toEqual([]);
    expect(parsed.scripts.length).toBeGreaterThan(2); // the entry and the check view's chunks
    await page.locator('nav a[href*="view=rotation"]').click();
    await waitForDrawnCanvas(page, '[data-testid="scene"] canvas', { timeout: 20_000 });
    const threeUrls = await parsed.three();
    expect(threeUrls.length).toBe(three.length);
    // From the blob: URL the loader made when it unpacked the chunk, not one of the import map.
    const mapped = await page.evaluate(
      () => document.querySelector('script[type="importmap"]')?.textContent ?? '',
    );
    for (const url of threeUrls) {
      expect(url).toMatch(/^blob:/);
      expect(mapped).not.toContain(url);
    }
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keeps plain only what the first derivation runs, in ASCII', () => {
    const html = readFileSync(join(outDir, OFFLINE_FILE_NAME), 'latin1');
    // Chromium decodes an ASCII page into one-byte text (faster); the escapes mean the same.
    expect([...html].filter((char) => char.charCodeAt(0) > 0x7f).slice(0, 5)).toEqual([]);
    const chunks = fileChunks();
    const plain = chunks
      .filter((chunk) => !chunk.packed)
      .map((chunk) => chunk.file.replace(/-[\w-]{8}\.js$/, ''));
    expect(plain.sort()).toEqual([
      'calculator-view',
      'derivation-list',
      'engine',
      'index',
      'katex',
      'limited-math',
      'limits',
    ]);
    // The loader knows every ?view= (read from the view registry at build time).
    const data = JSON.parse(/\}\)\((\{"preload".*\})\);<\/script>/.exec(html)![1]!);
    expect(Object.keys(data.preload).sort()).toEqual([...VIEWS].sort());
    expect(data.defaultView).toBe(DEFAULT_STATE.view);
  });

  it('asks V8 to compile the first paint eagerly, and starts it before the packed text', () => {
    const html = readFileSync(join(outDir, OFFLINE_FILE_NAME), 'latin1');
    // The compile hint must open the script; the packed chunks (not run by the first paint) have none.
    for (const chunk of fileChunks())
      expect(chunk.text.startsWith(EAGER_COMPILE_HINT), chunk.file).toBe(!chunk.packed);
    // Plain chunks, the loader, the app's start (async: it need not wait for the end of the
    // document), then the packed chunks, which the parser reads while the first paint compiles.
    const tags =
      /<script type="text\/x-qlab-chunk"[^>]*>|<script>\(function \(d\)|<script type="module"[^>]*>/g;
    const kind = ([tag]: RegExpExecArray) =>
      /data-gzip/.test(tag)
        ? 'packed'
        : /x-qlab-chunk/.test(tag)
          ? 'plain'
          : /type="module"/.test(tag)
            ? `entry${/ async/.test(tag) ? ', async' : ''}`
            : 'loader';
    const order = [...html.matchAll(tags)].map(kind);
    const runs = order.filter((kind, i) => kind !== order[i - 1]);
    expect(runs).toEqual(['plain', 'loader', 'entry, async', 'packed']);
  });

  it('says so where the browser cannot unpack, and calculates all the same', async () => {
    // Firefox 108-112 has import maps but no DecompressionStream.
    const context = await chromium.browser.newContext();
    await context.addInitScript(() => {
      delete (window as { DecompressionStream?: unknown }).DecompressionStream;
    });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(String(error)));
    await page.goto(`${fileUrl}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION_3_3)}`);
    await expectTypesetDerivation(page);
    await page.goto(`${fileUrl}?view=rotation&lang=en`);
    await expect.poll(() => page.locator('.load-error').count(), { timeout: 20_000 }).toBe(1);
    const alerts = await page.getByRole('alert').allTextContents();
    expect(alerts.some((text) => /cannot unpack.*Firefox 113/.test(text))).toBe(true);
    await saveScreenshot(page, 'offline-no-unpacking');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('runs three.js in the calculator only after the first derivation is on screen', async () => {
    const context = await chromium.browser.newContext();
    // three.js announces itself as window.__THREE__ when its module runs.
    await context.addInitScript(() => {
      Object.defineProperty(window, '__THREE__', {
        configurable: true,
        set(revision: string) {
          const shown = document.querySelector('[data-testid="result"][data-components]') !== null;
          Object.defineProperty(window, '__THREE__', { value: revision, configurable: true });
          Object.assign(window, { qlabThreeRanAfterResult: shown });
        },
      });
    });
    const page = await context.newPage();
    await page.goto(`${fileUrl}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION_3_3)}`);
    // The aeroplane beside the result is drawn with three.js, loaded once the derivation is there.
    await page.waitForFunction(() => 'qlabThreeRanAfterResult' in window, undefined, { timeout: 20_000 });
    expect(
      await page.evaluate(() => (window as { qlabThreeRanAfterResult?: boolean }).qlabThreeRanAfterResult),
    ).toBe(true);
    await context.close();
  });

  it('checks and calculates in the engine worker, inlined in the file', async () => {
    const { page, context, errors, network } = await openOffline('view=calc&lang=en');
    const workers = await expectEngineWorker(page, fileUrl);
    for (const url of workers) expect(url).toMatch(/^blob:/);
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.map': 'application/json',
};

interface StaticServer {
  origin: string;
  close(): Promise<void>;
}

/** `dir` from a plain static server at `sub`; anything else is 404, so an absolute /x path fails. */
async function serveFolder(dir: string, sub: string): Promise<StaticServer> {
  const server: Server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    const rest = path.slice(sub.length);
    const relative = normalize(rest === '' || rest.endsWith('/') ? `${rest}index.html` : rest);
    if (!path.startsWith(sub) || relative.startsWith('..')) {
      response.writeHead(404).end();
      return;
    }
    try {
      const body = readFileSync(join(dir, relative));
      response.writeHead(200, { 'content-type': TYPES[extname(relative)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  return {
    origin: `http://127.0.0.1:${(server.address() as AddressInfo).port}`,
    close: () => new Promise((done) => server.close(() => done())),
  };
}

// The single file put on a course page: served over http, it must work as from file://.
describe('the single file from a static host', () => {
  let server: StaticServer;
  let appUrl: string;
  beforeAll(async () => {
    server = await serveFolder(outDir, '/lab/');
    appUrl = `${server.origin}/lab/${OFFLINE_FILE_NAME}`;
  });
  afterAll(() => server?.close());

  it('works a derivation out and draws a scene', async () => {
    const { page, context, errors, network } = await openOffline(
      `view=calc&lang=de&expr=${encodeURIComponent(ROTATION_3_3)}`,
      appUrl,
    );
    await expectTypesetDerivation(page);
    await page.goto(`${appUrl}?view=interpolation&lang=en&play=0`);
    await waitForDrawnCanvas(page, '[data-testid="scene"] canvas', { timeout: 20_000 });
    await saveScreenshot(page, 'offline-http-interpolation');
    const workers = await expectEngineWorker(page, appUrl);
    for (const url of workers) expect(url).toMatch(/^blob:/);
    expect(network).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});

// The normal build (vite.config.ts) from a plain static server, below a sub-path as on a course page.
describe('dist/ from a static host at a sub-path', () => {
  const SUB = '/courses/cg/quaternion-lab/';
  let distDir: string;
  let server: StaticServer;
  let origin: string;

  beforeAll(async () => {
    distDir = mkdtempSync(join(tmpdir(), 'qlab-dist-'));
    await build({
      configFile: resolve('vite.config.ts'),
      logLevel: 'error',
      build: { outDir: distDir, emptyOutDir: true, sourcemap: false },
    });
    server = await serveFolder(distDir, SUB);
    origin = server.origin;
  }, 120_000);
  afterAll(async () => {
    await server?.close();
    if (distDir) rmSync(distDir, { recursive: true, force: true });
  });

  it('serves the app and the deck, whose embed steps with the deck', async () => {
    const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 860 } });
    const failed: string[] = [];
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(message.text());
    });
    page.on('pageerror', (error) => errors.push(String(error)));
    page.on('response', (response) => {
      if (response.status() >= 400) failed.push(response.url());
    });

    await page.goto(`${origin}${SUB}?view=calc&expr=${encodeURIComponent('(1 + j + k)(1 + i)')}`);
    await page.waitForFunction(
      () =>
        document.querySelector('[data-testid="result"]')?.getAttribute('data-components') ===
        '["1","1","2","0"]',
      undefined,
      { timeout: 20_000 },
    );

    await page.goto(`${origin}${SUB}src/deck/index.html#/1`);
    const frame = await (await page.waitForSelector('section[data-qlab-steps] iframe')).contentFrame();
    await frame!.waitForFunction(
      () =>
        /^Schritt 1 von \d+$/.test(document.querySelector('[data-testid="step-count"]')?.textContent ?? ''),
      undefined,
      { timeout: 20_000 },
    );
    await page.locator('section.present h2').click();
    await page.keyboard.press('ArrowRight');
    await frame!.waitForFunction(
      () =>
        /^Schritt 2 von \d+$/.test(document.querySelector('[data-testid="step-count"]')?.textContent ?? ''),
      undefined,
      { timeout: 10_000 },
    );
    await saveScreenshot(page, 'dist-subpath-deck');
    expect(failed).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('checks and calculates in the engine worker, served from the sub-path', async () => {
    const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(message.text());
    });
    page.on('pageerror', (error) => errors.push(String(error)));
    const workers = await expectEngineWorker(page, `${origin}${SUB}`);
    for (const url of workers) expect(url).toMatch(new RegExp(`^${origin}${SUB}assets/engine-worker-`));
    expect(errors).toEqual([]);
    await context.close();
  });
});
