// Browser benchmark (part of `npm run bench`): builds the app (served by vite preview) and the
// single file, and measures in Chromium what a student feels: navigation → first derivation on
// screen, keystroke → the changed derivation painted (with the floor of that measurement, the
// frames it took and the main thread's CPU per key), the JavaScript bytes (gzip) loaded before the
// first derivation and in all of dist/, the single file from file://, and an expression whose
// expansion is huge (does the page keep answering?). Prints a table; asserts nothing (speed is
// reported, not unit-tested).
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import type { Browser, Page } from 'playwright-core';
import { build, preview } from 'vite';
import { launchChromium } from '../browser/chromium';
import { fiveQuaternionMedians } from './five-quaternions';
import { measureKeystrokes, type KeystrokeFigures } from './keystroke-script';
import { median } from './median';

const ROTATION = (k: number) => `q = cos(30°) - 0,5k; p = 2j + ${k}k; q · p · q*`;
const PRODUCT = (k: number) => `(1 + j + ${k}k)(1 + i)`;
const HUGE = '(1234567a+7654321b+999c)^40';
const RUNS = 5;
const KEYS = 20;
/** Longer than this counts as frozen (the page is given up on). */
const FREEZE_CAP_MS = 20_000;
/** Where the build goes (QLAB_BENCH_OUT: another folder, so that two checkouts can measure at once). */
const OUT_DIR = process.env.QLAB_BENCH_OUT ?? 'node_modules/.cache/qlab-bench-dist';
const OFFLINE_FILE = 'quaternion-lab.html';

const ms = (value: number) => `${value.toFixed(1)} ms`;

function gzipSize(file: string): number {
  return gzipSync(readFileSync(file), { level: 9 }).length;
}

function allJs(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return allJs(path);
    return name.endsWith('.js') ? [path] : [];
  });
}

/**
 * Installed before any page script: records (in page time, from navigation start) when a result
 * with components, or a message, first appears and has been painted. A string, not a function:
 * tsx would add helpers to a function's source that the page lacks.
 */
const RECORD_FIRST_DERIVATION = `
  const shown = () =>
    document.querySelector('[data-testid="result"][data-components]') ??
    document.querySelector('[data-testid="error"]:not([hidden])') ??
    document.querySelector('[data-testid="line-limit"]') ??
    document.querySelector('[data-testid="calc-status"]:not([hidden])');
  new MutationObserver(() => {
    if (window.__shown !== undefined || !shown()) return;
    window.__shown = -1;
    // The next frame's paint is done when a task queued from its rAF callback runs.
    requestAnimationFrame(() => setTimeout(() => (window.__shown = performance.now())));
  }).observe(document, { subtree: true, childList: true, attributes: true });
`;

/**
 * Installed before any page script: the durations the browser's Event Timing reports for clicks
 * (from the input event to the paint after its handlers, the measure behind INP). Entries under
 * the API's 16 ms threshold are not reported.
 */
const RECORD_CLICKS = `
  window.__clicks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) if (entry.name === 'click') window.__clicks.push(entry.duration);
  }).observe({ type: 'event', durationThreshold: 16, buffered: true });
`;

/**
 * A click on the input → the page painted its answer, from Event Timing (16 ms when it was quicker
 * than the API reports). Not Playwright's locator.click, which also waits until the element has
 * kept its place for two frames and so counted the tool's waits (60–100 ms even on a quiet page).
 */
async function clickLatency(page: Page): Promise<number> {
  const box = await page.locator('[data-testid="expr-input"]').boundingBox({ timeout: FREEZE_CAP_MS });
  if (!box) return FREEZE_CAP_MS;
  await page.mouse.click(box.x + box.width / 2, box.y + Math.min(box.height / 2, 20));
  // The entry is queued after the frame that follows the click: wait for it, or for a quiet 500 ms.
  return page.evaluate(`new Promise((done) => {
    const start = performance.now();
    const poll = () => {
      if (window.__clicks.length > 0) done(Math.max(...window.__clicks));
      else if (performance.now() - start > 500) done(16);
      else setTimeout(poll, 20);
    };
    poll();
  })`);
}

async function firstDerivationTime(page: Page): Promise<number> {
  await page.waitForFunction(() => ((window as unknown as { __shown?: number }).__shown ?? -1) > 0);
  return page.evaluate(() => (window as unknown as { __shown: number }).__shown);
}

interface FreezeFigures {
  /** Navigation → a result or a message painted (capped). */
  shown: number;
  /** A click on the input → its handler ran and the frame is painted (capped). */
  click: number;
}

/** Opens the huge expression from the URL, then (remembered in localStorage) a second time. */
async function freezeCase(
  browser: Browser,
  base: string,
): Promise<{ first: FreezeFigures; again: FreezeFigures }> {
  const context = await browser.newContext();
  await context.addInitScript({ content: RECORD_FIRST_DERIVATION });
  await context.addInitScript({ content: RECORD_CLICKS });
  const capped = <T>(promise: Promise<T>, fallback: T) =>
    Promise.race([promise, new Promise<T>((done) => setTimeout(() => done(fallback), FREEZE_CAP_MS))]);
  const visit = async (url: string): Promise<FreezeFigures> => {
    const page = await context.newPage();
    const start = Date.now();
    await page.goto(url, { waitUntil: 'commit' });
    const shown = await capped(
      firstDerivationTime(page).catch(() => FREEZE_CAP_MS),
      FREEZE_CAP_MS,
    );
    const click = await capped(clickLatency(page), FREEZE_CAP_MS);
    await capped(
      page.close().catch(() => {}),
      undefined,
    );
    return { shown: shown >= FREEZE_CAP_MS ? Date.now() - start : shown, click };
  };
  const first = await visit(`${base}?view=calc&lang=de&expr=${encodeURIComponent(HUGE)}`);
  // The same origin again, without the expression in the URL: the calculator opens what it remembers.
  const again = await visit(`${base}?view=calc&lang=de`);
  await capped(
    context.close().catch(() => {}),
    undefined,
  );
  return { first, again };
}

async function offlineFirstDerivation(browser: Browser): Promise<number> {
  const outDir = mkdtempSync(join(tmpdir(), 'qlab-bench-offline-'));
  try {
    await build({
      configFile: resolve('vite.offline.config.ts'),
      logLevel: 'error',
      build: { outDir, emptyOutDir: true },
    });
    const url = `${pathToFileURL(join(outDir, OFFLINE_FILE)).href}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION(6))}`;
    const times: number[] = [];
    for (let run = 0; run < RUNS; run++) {
      const context = await browser.newContext();
      await context.addInitScript({ content: RECORD_FIRST_DERIVATION });
      const page = await context.newPage();
      await page.goto(url, { waitUntil: 'commit' });
      times.push(await firstDerivationTime(page));
      await context.close();
    }
    return median(times);
  } finally {
    rmSync(outDir, { recursive: true, force: true });
  }
}

async function main(): Promise<void> {
  await build({ logLevel: 'error', build: { outDir: OUT_DIR, emptyOutDir: true } });
  const server = await preview({
    logLevel: 'error',
    build: { outDir: OUT_DIR },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const base = server.resolvedUrls?.local[0];
  if (!base) throw new Error('vite preview did not report an address');
  const chromium = await launchChromium();
  try {
    const firstDerivation: number[] = [];
    const floorKey: KeystrokeFigures[] = [];
    const rotationKey: KeystrokeFigures[] = [];
    const productKey: KeystrokeFigures[] = [];
    let bytesBeforeDerivation = 0;
    for (let run = 0; run < RUNS; run++) {
      const context = await chromium.browser.newContext();
      await context.addInitScript({ content: RECORD_FIRST_DERIVATION });
      const page = await context.newPage();
      // Warm cache: a first visit fills it, the second is measured.
      const url = `${base}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION(6))}`;
      await page.goto(url);
      await firstDerivationTime(page);
      await page.goto(url);
      firstDerivation.push(await firstDerivationTime(page));
      if (run === 0) {
        // The scripts the page had requested by the time the derivation was painted (Chromium lists
        // a dedicated worker's fetches here too, so an engine worker's scripts would count as well).
        const before = await page.evaluate<string[]>(`performance.getEntriesByType('resource')
          .filter((entry) => entry.startTime < window.__shown && entry.name.endsWith('.js'))
          .map((entry) => new URL(entry.name).pathname)`);
        bytesBeforeDerivation = [...new Set(before)].reduce(
          (sum, path) => sum + gzipSize(join(OUT_DIR, path.replace(/^\//, ''))),
          0,
        );
      }
      // Keystrokes that change the value (a coefficient typed as 7, 8, …): every key re-parses,
      // re-derives and re-typesets the lines that changed (keystroke-script.ts). First the floor:
      // the same measurement of a key whose answer costs nothing, in the same page.
      const keys = Array.from({ length: KEYS }, (_, i) => 7 + i);
      floorKey.push(await measureKeystrokes(page, keys.map(ROTATION), true));
      rotationKey.push(await measureKeystrokes(page, keys.map(ROTATION)));
      productKey.push(await measureKeystrokes(page, keys.map(PRODUCT)));
      await context.close();
    }
    const totalJs = allJs(OUT_DIR).reduce((sum, file) => sum + gzipSize(file), 0);
    const offline = await offlineFirstDerivation(chromium.browser);
    const freeze = await freezeCase(chromium.browser, base);
    const five = await fiveQuaternionMedians(chromium.browser, base, RUNS);
    const over = (runs: KeystrokeFigures[], figure: keyof KeystrokeFigures) =>
      median(runs.map((run) => run[figure]));
    const frames = (runs: KeystrokeFigures[]) => `${over(runs, 'frames')}, ${over(runs, 'late')} of ${KEYS}`;
    const cpu = (runs: KeystrokeFigures[]) => `${ms(over(runs, 'cpu'))} (${ms(over(runs, 'frameCpu'))})`;
    const kb = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;
    const capped = (value: number) =>
      value >= FREEZE_CAP_MS ? `> ${FREEZE_CAP_MS / 1000} s (frozen)` : ms(value);
    console.log('\nQuaternion Lab in Chromium (production build, median of %d runs)', RUNS);
    console.table({
      'keystroke → §3.3 rotation painted': ms(over(rotationKey, 'ms')),
      'keystroke → (1 + j + k)(1 + i) painted': ms(over(productKey, 'ms')),
      'keystroke floor (an answer that costs nothing) painted': ms(over(floorKey, 'ms')),
      'keystroke → §3.3 rotation: frames (1 = the first), keys > 1': frames(rotationKey),
      'keystroke → (1 + j + k)(1 + i): frames (1 = the first), keys > 1': frames(productKey),
      'keystroke floor: frames (1 = the first), keys > 1': frames(floorKey),
      'keystroke → §3.3 rotation: main-thread CPU (frame painting it)': cpu(rotationKey),
      'keystroke → (1 + j + k)(1 + i): main-thread CPU (frame painting it)': cpu(productKey),
      'keystroke floor: main-thread CPU (frame painting it)': cpu(floorKey),
      'navigation → §3.3 derivation painted (warm cache)': ms(median(firstDerivation)),
      'JS (gzip) before the first derivation': kb(bytesBeforeDerivation),
      'JS (gzip) in all of dist/': kb(totalJs),
      'single file (file://) → §3.3 derivation painted': ms(offline),
      [`${HUGE} from the URL → result or message`]: capped(freeze.first.shown),
      [`${HUGE} from the URL → a click answered`]: capped(freeze.first.click),
      [`${HUGE} remembered, next visit → result or message`]: capped(freeze.again.shown),
      [`${HUGE} remembered, next visit → a click answered`]: capped(freeze.again.click),
      // ('longtask' entries are tasks of 50 ms or more: none seen is a median of 0)
      '5-quaternion product typed → longest main-thread task (its CPU)': `${five.longest > 0 ? ms(five.longest) : 'none ≥ 50 ms'} (${ms(five.longestCpu)})`,
      '5-quaternion product typed → result painted': ms(five.result),
      '5-quaternion product typed → whole derivation painted': ms(five.whole),
    });
  } finally {
    await chromium.close();
    server.httpServer.close();
  }
}

await main();
