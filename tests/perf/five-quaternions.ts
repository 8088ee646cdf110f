// A product of five general quaternions typed into the calculator: its derivation has lines of
// 10 KB of LaTeX each. Measured: the longest task on the page's thread from the keystroke until the
// whole derivation is typeset (wall time from PerformanceObserver 'longtask', and the thread's CPU
// time from a trace, which a loaded machine hardly changes), and the times until the result and
// until the whole derivation are painted. Used by browser-speed.ts; as a diagnostic it compares
// builds in interleaved rounds, for the five-factor product and a six-factor one (whose first factor,
// (5-6), is a number: a kind the page's thread had not seen, so the worker answers):
//   npx tsx tests/perf/five-quaternions.ts DIST_A DIST_B …   (ROUNDS=3 by default)
import type { Browser, Page } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import { preview } from 'vite';
import { launchChromium } from '../browser/chromium';
import { startTrace, type TraceEvent } from './trace';
import { median } from './median';

export const FIVE_QUATERNIONS = '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)';
/** Six factors, as typed in a trial that left a click waiting 271 ms after the result. */
export const SIX_FACTORS = '(5-6)(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(v+wi+xj+yk)';
const START = '(1 + i)(1 + j)';

export interface FiveQuaternionFigures {
  /** The longest task (wall time, ms; 0 when none was over the API's 50 ms). */
  longest: number;
  /** The longest task's CPU time on the page's thread (ms). */
  longestCpu: number;
  /** Keystroke → the result painted (ms). */
  result: number;
  /** Keystroke → every line typeset and painted (ms). */
  whole: number;
}

/**
 * In the page (a string, run as written): `painted()`, which resolves once the next frame is
 * painted (a task queued from its rAF runs then), and `when(test)`, which resolves once `test()`
 * holds, checked at every change of the document (also one still loading, before its body exists).
 */
export const IN_PAGE_WAITS = `
  const painted = () => new Promise((done) => requestAnimationFrame(() => setTimeout(done)));
  const when = (test) => new Promise((done) => {
    if (test()) return done();
    const observer = new MutationObserver(() => {
      if (!test()) return;
      observer.disconnect();
      done();
    });
    observer.observe(document, { subtree: true, childList: true, attributes: true, characterData: true });
  });`;

/**
 * In the page: types `expr`, then waits until the result and then every line are in and painted
 * (a task queued from the next frame's rAF runs once that frame is painted). A string: the page
 * runs it as written.
 */
const typeAndWait = (expr: string) => `(async () => {
  const long = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) long.push(entry.duration);
  }).observe({ type: 'longtask' });
  const input = document.querySelector('[data-testid="expr-input"]');
  const result = document.querySelector('[data-testid="result"]');
  const before = result.getAttribute('data-components');
  ${IN_PAGE_WAITS}
  performance.mark('qlab-five-start');
  const start = performance.now();
  input.value = ${JSON.stringify(expr)};
  input.dispatchEvent(new Event('input', { bubbles: true }));
  await when(() => result.getAttribute('data-components') !== before);
  await painted();
  const shown = performance.now() - start;
  await when(() => !document.querySelector('.output [aria-busy]'));
  await painted();
  const whole = performance.now() - start;
  await new Promise((done) => requestIdleCallback(done, { timeout: 2000 }));
  performance.mark('qlab-five-end');
  return { result: shown, whole, longest: Math.max(0, ...long) };
})()`;

/** The trace categories that {@link longestCpu} reads: top-level tasks, the marks, thread names. */
export const TASK_CATEGORIES = ['toplevel', 'blink.user_timing', '__metadata'];

/**
 * The CPU time (ms) of the top-level tasks on the page's main thread between the marks
 * `qlab-five-start` and `qlab-five-end`: the longest one's, and all of them together.
 */
export function taskCpu(events: TraceEvent[]): { longest: number; total: number } {
  const names = new Map<string, string>();
  for (const e of events)
    if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args?.name ?? '');
  const from = events.find((e) => e.name === 'qlab-five-start')?.ts ?? 0;
  const to = events.find((e) => e.name === 'qlab-five-end')?.ts ?? Infinity;
  const tasks = events.filter(
    (e) =>
      e.ph === 'X' &&
      (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') &&
      e.ts >= from &&
      e.ts <= to &&
      /CrRendererMain/.test(names.get(`${e.pid}:${e.tid}`) ?? ''),
  );
  const cpu = tasks.map((e) => (e.tdur ?? 0) / 1000);
  return { longest: Math.max(0, ...cpu), total: cpu.reduce((sum, ms) => sum + ms, 0) };
}

/** The longest top-level task's CPU time (ms) between the marks (see {@link taskCpu}). */
export const longestCpu = (events: TraceEvent[]): number => taskCpu(events).longest;

/** One measurement on a fresh page of the calculator at `base`, typing `expr`. */
export async function measureFiveQuaternions(
  browser: Browser,
  base: string,
  expr = FIVE_QUATERNIONS,
): Promise<FiveQuaternionFigures> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page: Page = await context.newPage();
  await page.goto(`${base}?view=calc&lang=de&expr=${encodeURIComponent(START)}`);
  await page.waitForSelector('[data-testid="result"][data-components]');
  await page.waitForFunction(() => !document.querySelector('.output [aria-busy]'));
  await page.evaluate(() => new Promise((done) => requestIdleCallback(done, { timeout: 2000 })));
  const stopTrace = await startTrace<TraceEvent>(page, TASK_CATEGORIES);
  const figures = await page.evaluate<Omit<FiveQuaternionFigures, 'longestCpu'>>(typeAndWait(expr));
  const events = await stopTrace();
  await context.close();
  return { ...figures, longestCpu: longestCpu(events) };
}

/** The median of each figure over `runs` measurements. */
export async function fiveQuaternionMedians(
  browser: Browser,
  base: string,
  runs: number,
): Promise<FiveQuaternionFigures> {
  const all: FiveQuaternionFigures[] = [];
  for (let run = 0; run < runs; run++) all.push(await measureFiveQuaternions(browser, base));
  const of = (key: keyof FiveQuaternionFigures) => median(all.map((f) => f[key]));
  return { longest: of('longest'), longestCpu: of('longestCpu'), result: of('result'), whole: of('whole') };
}

async function compare(dirs: string[], rounds: number, expr: string): Promise<void> {
  const servers = await Promise.all(
    dirs.map((dir) =>
      preview({ logLevel: 'error', build: { outDir: dir }, preview: { port: 0, host: '127.0.0.1' } }),
    ),
  );
  const chromium = await launchChromium();
  try {
    const figures = dirs.map((): FiveQuaternionFigures[] => []);
    for (let r = 0; r < rounds; r++)
      for (const [i, server] of servers.entries())
        figures[i]!.push(
          await measureFiveQuaternions(chromium.browser, server.resolvedUrls!.local[0]!, expr),
        );
    console.log(expr);
    for (const [i, dir] of dirs.entries()) {
      const show = (key: keyof FiveQuaternionFigures) => {
        const values = figures[i]!.map((f) => f[key]);
        return `${median(values).toFixed(0)} (${Math.min(...values).toFixed(0)}–${Math.max(...values).toFixed(0)})`;
      };
      console.log(
        `${dir}: longest task ${show('longest')} ms, its CPU ${show('longestCpu')} ms; ` +
          `result painted ${show('result')} ms, whole derivation ${show('whole')} ms`,
      );
    }
  } finally {
    await chromium.close();
    for (const server of servers) server.httpServer.close();
  }
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href)
  for (const expr of [FIVE_QUATERNIONS, SIX_FACTORS])
    await compare(process.argv.slice(2), Number(process.env.ROUNDS ?? 3), expr);
