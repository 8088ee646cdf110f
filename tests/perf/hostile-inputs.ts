// The hostile corpus (tests/fixtures/hostile-corpus.ts) against the production build, and against
// the CLI: the limits are a click answered within 100 ms, a result or a clear message
// within 1 s, and from the CLI no input under the limits taking over 2 s or printing megabytes.
// For each input, typed into the calculator and opened from `?view=calc&expr=…`, it measures:
// - shown: the input (keystroke, or navigation start) → its result or message painted;
// - whole: → every line of the derivation typeset and painted;
// - the longest task on the page's thread (wall, from PerformanceObserver 'longtask') and its CPU
//   time (from a trace, which a loaded machine hardly stretches);
// - click: a click on the input's label right after the keystroke (or as soon as the label is
//   there) → the next frame painted, measured in the page from the event's timestamp.
// Prints one table per part, the median of RUNS (3) runs, worst first, with ✗ where a bound is
// broken. Asserts nothing. It takes several minutes (about 70 inputs × 2 ways × 3 runs), so it is
// not part of `npm run bench`:
//   npx vite build --outDir /tmp/qlab-dist && npx tsx tests/perf/hostile-inputs.ts /tmp/qlab-dist
//   npx tsx tests/perf/hostile-inputs.ts --cli            (the CLI part alone, in-process)
//   ONLY='exp|five' RUNS=1 npx tsx tests/perf/hostile-inputs.ts DIST   (a subset, by name)
import type { BrowserContext, Page } from 'playwright-core';
import { preview } from 'vite';
import { main } from '../../src/cli/main';
import { type HostileInput, wholeCorpus } from '../fixtures/hostile-corpus';
import { launchChromium } from '../browser/chromium';
import { IN_PAGE_WAITS, longestCpu, TASK_CATEGORIES } from './five-quaternions';
import { startTrace, type TraceEvent } from './trace';
import { median } from './median';

const RUNS = Number(process.env.RUNS ?? 3);
const ONLY = process.env.ONLY ? new RegExp(process.env.ONLY, 'i') : null;
const CLICK_MS = 100;
const SHOWN_MS = 1000;
const CLI_MS = 2000;
const CLI_BYTES = 1_000_000;
/** Longer than this counts as frozen: the input is given up on. */
const GIVE_UP_MS = 20_000;
/** Where the page is between typed inputs: a result no input of the corpus has. */
const RESET = '1234 + 5678i';

interface PageFigures {
  shown: number;
  /** The CPU time of the page's thread and its worker until the answer was shown. */
  cpuToAnswer: number;
  whole: number;
  longest: number;
  longestCpu: number;
  click: number;
}

/**
 * In the page (a string, run as written: tsx would add helpers the page lacks): what counts as an
 * answer — a result other than `before`, a visible message, a collapsed line, or the note that
 * the calculation was stopped — and a promise that resolves once such an answer is painted.
 */
const ANSWERED = `
  ${IN_PAGE_WAITS}
  const answered = (before) => {
    const result = document.querySelector('[data-testid="result"]');
    const error = document.querySelector('[data-testid="error"]');
    const status = document.querySelector('[data-testid="calc-status"]');
    return (
      (result && result.getAttribute('data-components') !== null &&
        result.getAttribute('data-components') !== before) ||
      (error && !error.hidden && error.textContent.trim() !== '') ||
      document.querySelector('[data-testid="line-limit"]') ||
      (status && !status.hidden && /too long|zu lange/i.test(status.textContent))
    );
  };
  const settled = async () => {
    await when(() => !document.querySelector('.output [aria-busy]'));
    await painted();
  };
`;

/** Installed before the page's scripts: long tasks, and every click's event → next paint. */
const RECORD = `
  window.__long = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) window.__long.push(entry.duration);
  }).observe({ type: 'longtask', buffered: true });
  window.__clicks = [];
  addEventListener('click', (event) => {
    requestAnimationFrame(() => setTimeout(() => window.__clicks.push(performance.now() - event.timeStamp)));
  }, true);
`;

/**
 * Installed before the page's scripts of an opened URL: when the first answer is painted, in page
 * time (from the navigation's start), and when every line is.
 */
const RECORD_FIRST_ANSWER = `
  ${ANSWERED}
  performance.mark('qlab-five-start');
  window.__answer = (async () => {
    await when(() => answered(null));
    await painted();
    performance.mark('qlab-shown');
    const shown = performance.now();
    await settled();
    return { shown, whole: performance.now() };
  })();
`;

/** Clicks the input's label at once (no actionability waits), then waits for its paint. */
async function clickNow(page: Page): Promise<number> {
  const before = await page.evaluate('window.__clicks.length');
  const box = await page.locator('.input-label').boundingBox();
  if (box) await page.mouse.click(box.x + 4, box.y + box.height / 2);
  await page.waitForFunction(`window.__clicks.length > ${String(before)}`, undefined, {
    timeout: GIVE_UP_MS,
  });
  return page.evaluate('window.__clicks.at(-1)');
}

/**
 * The CPU time (ms) of the top-level tasks of the page's main thread and its workers between the
 * marks `qlab-five-start` and `qlab-shown`: what the answer cost, which a loaded machine (whose
 * wall times stretch several fold) hardly changes.
 */
function cpuToAnswer(events: TraceEvent[]): number {
  const threads = new Map<string, string>();
  for (const e of events)
    if (e.ph === 'M' && e.name === 'thread_name') threads.set(`${e.pid}:${e.tid}`, e.args?.name ?? '');
  const from = events.find((e) => e.name === 'qlab-five-start')?.ts ?? 0;
  const to = events.find((e) => e.name === 'qlab-shown')?.ts ?? Infinity;
  let cpu = 0;
  for (const e of events)
    if (
      e.ph === 'X' &&
      (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') &&
      e.ts >= from &&
      e.ts <= to &&
      /CrRendererMain|DedicatedWorker/.test(threads.get(`${e.pid}:${e.tid}`) ?? '')
    )
      cpu += (e.tdur ?? 0) / 1000;
  return cpu;
}

async function traced<T>(
  page: Page,
  work: () => Promise<T>,
): Promise<{ value: T; longestCpu: number; cpuToAnswer: number }> {
  const stop = await startTrace<TraceEvent>(page, TASK_CATEGORIES);
  const value = await work();
  const events = await stop();
  return { value, longestCpu: longestCpu(events), cpuToAnswer: cpuToAnswer(events) };
}

/** Types `expr` into the calculator on `page` (showing RESET) and measures the answer. */
async function measureTyped(page: Page, expr: string): Promise<PageFigures> {
  await page.locator('[data-testid="expr-input"]').fill(RESET);
  await page.waitForFunction(
    `document.querySelector('[data-testid="result"]')?.getAttribute('data-components') === '["1234","5678","0","0"]'`,
  );
  await page.evaluate(
    `(async () => { ${ANSWERED}; await settled(); await new Promise((d) => requestIdleCallback(d, { timeout: 2000 })); })()`,
  );
  const { value, ...cpu } = await traced(page, async () => {
    await page.evaluate(`(() => {
      window.__long = [];
      performance.mark('qlab-five-start');
      const input = document.querySelector('[data-testid="expr-input"]');
      const before = document.querySelector('[data-testid="result"]').getAttribute('data-components');
      const start = performance.now();
      input.value = ${JSON.stringify(expr)};
      input.dispatchEvent(new Event('input', { bubbles: true }));
      ${ANSWERED}
      window.__answer = (async () => {
        await when(() => answered(before));
        await painted();
        performance.mark('qlab-shown');
        const shown = performance.now() - start;
        await settled();
        return { shown, whole: performance.now() - start };
      })();
    })()`);
    return clickThenAnswer(page);
  });
  return { ...value, ...cpu };
}

/**
 * Clicks at once (the answer may still be coming), then waits for the answer the page script
 * records (`window.__answer`) and for idle time, and ends the traced span.
 */
async function clickThenAnswer(page: Page) {
  const click = await clickNow(page);
  const times = await page.evaluate<{ shown: number; whole: number }>('window.__answer');
  await page.evaluate(`new Promise((d) => requestIdleCallback(d, { timeout: 2000 }))`);
  await page.evaluate(`performance.mark('qlab-five-end')`);
  return { ...times, click, longest: await page.evaluate<number>('Math.max(0, ...window.__long)') };
}

/**
 * Opens `?view=calc&expr=…` on a new page of `context` (its cache warm, as on a student's second
 * visit) and measures from the navigation's start.
 */
async function measureUrl(context: BrowserContext, base: string, expr: string): Promise<PageFigures> {
  const page = await context.newPage();
  await page.addInitScript({ content: RECORD });
  try {
    await page.goto(`${base}?view=calc&lang=en`);
    await page.locator('[data-testid="expr-input"]').waitFor();
    const { value, ...cpu } = await traced(page, async () => {
      await page.addInitScript({ content: RECORD_FIRST_ANSWER });
      await page.goto(`${base}?view=calc&lang=en&expr=${encodeURIComponent(expr)}`, { waitUntil: 'commit' });
      await page.locator('.input-label').waitFor({ timeout: GIVE_UP_MS });
      return clickThenAnswer(page);
    });
    return { ...value, ...cpu };
  } finally {
    await page.close();
  }
}

/** A page that did not answer within GIVE_UP_MS (or not at all) counts as frozen for that long. */
async function frozenIfTimedOut(measure: () => Promise<PageFigures>): Promise<PageFigures> {
  try {
    return await measure();
  } catch (error) {
    if (!(error instanceof Error) || error.name !== 'TimeoutError') throw error;
    const frozen = GIVE_UP_MS;
    return {
      shown: frozen,
      cpuToAnswer: frozen,
      whole: frozen,
      longest: frozen,
      longestCpu: frozen,
      click: frozen,
    };
  }
}

function medians(all: PageFigures[]): PageFigures {
  const of = (key: keyof PageFigures) => median(all.map((f) => f[key]));
  return {
    shown: of('shown'),
    cpuToAnswer: of('cpuToAnswer'),
    whole: of('whole'),
    longest: of('longest'),
    longestCpu: of('longestCpu'),
    click: of('click'),
  };
}

const cell = (value: number, bound = Infinity) =>
  `${value.toFixed(0)}${value > bound ? ' ✗' : ''}`.padStart(8);
const label = (input: HostileInput) =>
  (input.name.length > 40 ? `${input.name.slice(0, 39)}…` : input.name).padEnd(40);

/** Worst first: by the largest share of a bound used. */
const badness = (f: PageFigures) =>
  Math.max(f.cpuToAnswer / SHOWN_MS, f.longestCpu / CLICK_MS, f.shown / SHOWN_MS / 4, f.click / CLICK_MS / 4);

function tableRow({
  input,
  way,
  figures: f,
}: {
  input: HostileInput;
  way: string;
  figures: PageFigures;
}): string {
  return `${label(input)} ${way.padEnd(5)}${cell(f.shown, SHOWN_MS)} ${cell(f.cpuToAnswer, SHOWN_MS).padStart(12)} ${cell(f.whole)} ${cell(f.longest)} ${cell(f.longestCpu, CLICK_MS)} ${cell(f.click, CLICK_MS)}`;
}

async function pageTable(dist: string, corpus: HostileInput[]): Promise<void> {
  const server = await preview({
    logLevel: 'error',
    build: { outDir: dist },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const base = server.resolvedUrls!.local[0]!;
  const chromium = await launchChromium();
  const rows: { input: HostileInput; way: string; figures: PageFigures }[] = [];
  try {
    const context = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
    const urlContext = await chromium.browser.newContext({ viewport: { width: 1280, height: 800 } });
    const freshPage = async () => {
      const fresh = await context.newPage();
      await fresh.addInitScript({ content: RECORD });
      await fresh.goto(`${base}?view=calc&lang=en&expr=${encodeURIComponent(RESET)}`);
      return fresh;
    };
    let page = await freshPage();
    for (const input of corpus) {
      const typed: PageFigures[] = [];
      const url: PageFigures[] = [];
      for (let run = 0; run < RUNS; run++) {
        typed.push(await frozenIfTimedOut(() => measureTyped(page, input.expr)));
        // a page that froze is not measured again
        if (typed.at(-1)!.shown >= GIVE_UP_MS) {
          await page.close();
          page = await freshPage();
        }
        url.push(await frozenIfTimedOut(() => measureUrl(urlContext, base, input.expr)));
      }
      rows.push(
        { input, way: 'typed', figures: medians(typed) },
        { input, way: 'url', figures: medians(url) },
      );
      // as it goes, for a run cut short
      for (const row of rows.slice(-2)) process.stderr.write(`${tableRow(row)}\n`);
    }
    await context.close();
    await urlContext.close();
  } finally {
    await chromium.close();
    server.httpServer.close();
  }
  rows.sort((a, b) => badness(b.figures) - badness(a.figures));
  console.log(
    `\n${dist}: median of ${String(RUNS)} (ms; ✗: over 1 s to the answer, over 100 ms for the click or a task's CPU)`,
  );
  console.log(`${'input'.padEnd(40)} way     shown    cpu→shown    whole  longest      cpu    click`);
  for (const row of rows) console.log(tableRow(row));
}

/** The CLI in-process (node's start-up aside), in each format: time (median) and bytes printed. */
async function cliTable(corpus: HostileInput[]): Promise<void> {
  const rows: { input: HostileInput; format: string; ms: number; bytes: number }[] = [];
  for (const input of corpus)
    for (const format of ['--json', '--latex', '--text']) {
      const times: number[] = [];
      let bytes = 0;
      for (let run = 0; run < RUNS; run++) {
        bytes = 0;
        const sink = { write: (s: string) => (bytes += Buffer.byteLength(s)) };
        const start = performance.now();
        await main([...(format === '--text' ? [] : [format]), '--', input.expr], '', sink, sink);
        times.push(performance.now() - start);
      }
      rows.push({ input, format, ms: median(times), bytes });
    }
  rows.sort(
    (a, b) => Math.max(b.ms / CLI_MS, b.bytes / CLI_BYTES) - Math.max(a.ms / CLI_MS, a.bytes / CLI_BYTES),
  );
  console.log(`\nCLI, in-process: median of ${String(RUNS)} (✗: over 2 s or 1 MB)`);
  console.log(`${'input'.padEnd(40)} format        ms      bytes`);
  for (const { input, format, ms, bytes } of rows.slice(0, 25))
    console.log(
      `${label(input)} ${format.padEnd(8)}${cell(ms, CLI_MS)} ${cell(bytes, CLI_BYTES).padStart(10)}`,
    );
  console.log(`(the ${String(rows.length - 25)} other rows are quicker and shorter)`);
}

const args = process.argv.slice(2);
const corpus = wholeCorpus().filter((input) => !ONLY || ONLY.test(input.name));
if (args.includes('--cli')) await cliTable(corpus);
for (const dist of args.filter((a) => !a.startsWith('--'))) await pageTable(dist, corpus);
