// The single file from file:// against another build of it: opens §3.3 in each HTML file in turn
// (interleaved, so that a busy machine hurts both alike), RUNS times, each in a fresh context, and
// prints per file the navigation → derivation painted and → painted with KaTeX's fonts (min, median,
// max), and the CPU time of the page's main thread until that paint (its top-level tasks' thread
// time from a trace: robust on a busy machine, where the wall times are not). With TRACE=1 also
// one more run's main-thread work before the paint by kind, and its compiles on other threads.
// An http(s) address in the list is the served app, measured as browser-speed.ts does (warm cache).
// `npx tsx tests/perf/offline-compare.ts A.html,B.html[,http://localhost:4173/] [runs]`
import { statSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchChromium } from '../browser/chromium';
import { backgroundCompileCpu, cpuByKind, mainThreadCpu } from './boot-trace';
import { startTrace, type TraceEvent } from './trace';

const files = (process.argv[2] ?? '').split(',').filter(Boolean);
const runs = Number(process.argv[3] ?? 7);
const EXPR = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';
if (files.length === 0) throw new Error('usage: offline-compare.ts A.html[,B.html…] [runs]');

/** As browser-speed.ts: the paint after the result appears; then the paint once the fonts are in. */
const RECORD = `
  new MutationObserver(() => {
    if (window.__shown !== undefined || !document.querySelector('[data-testid="result"][data-components]')) return;
    window.__shown = -1;
    const painted = (then) => requestAnimationFrame(() => setTimeout(then));
    painted(() => {
      window.__shown = performance.now();
      performance.mark('qlab-shown');
      document.fonts.ready.then(() => painted(() => (window.__visible = performance.now())));
    });
  }).observe(document, { subtree: true, childList: true, attributes: true });
`;

const CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'v8',
  'v8.execute',
  'blink.user_timing',
];
const KINDS =
  /^(v8\.compileModule|v8\.evaluateModule|v8\.compile|v8\.parseOnBackground|FunctionCall|EvaluateScript|Layout|UpdateLayoutTree|Paint|ParseHTML|ParseAuthorStyleSheet|RunMicrotasks|MajorGC|MinorGC|BlobRegistryImpl|.*Decode.*|ResourceFetcher::requestResource)$/;

/** The main thread's work before the paint by kind. */
function printTrace(events: TraceEvent[]): void {
  const kinds = cpuByKind(events, 'qlab-shown', KINDS, 16);
  if (kinds.length === 0) console.log('  (no trace)');
  for (const [kind, ms] of kinds) console.log(`  ${ms.toFixed(1).padStart(7)} ${kind}`);
  const background = backgroundCompileCpu(events, 'qlab-shown');
  console.log(`  ${background.toFixed(1).padStart(7)} compiles on other threads (not in the sums above)`);
}

const chromium = await launchChromium();

async function visit(file: string, detail: boolean): Promise<[number, number, number, number, number]> {
  const context = await chromium.browser.newContext();
  await context.addInitScript({ content: RECORD });
  const served = /^https?:/.test(file);
  const url = `${served ? file : pathToFileURL(resolve(file)).href}?view=calc&lang=de&expr=${encodeURIComponent(EXPR)}`;
  if (served) {
    // As browser-speed.ts measures the served app: warm cache, a first visit fills it.
    const first = await context.newPage();
    await first.goto(url);
    await first.waitForFunction('window.__visible > 0', undefined, { timeout: 60_000 });
    await first.close();
  }
  const page = await context.newPage();
  page.on('pageerror', (error) => console.log('page error', error.message));
  const cdp = await context.newCDPSession(page);
  const stopTrace = await startTrace<TraceEvent>(page, CATEGORIES);
  await page.goto(url, { waitUntil: 'commit' });
  await cdp.send('Performance.enable', { timeDomain: 'threadTicks' });
  await page.waitForFunction('window.__shown > 0', undefined, { timeout: 60_000, polling: 10 });
  // CPU time so far (the page idles once painted): the main thread's, and all threads' of the page's process.
  const metrics = Object.fromEntries(
    (await cdp.send('Performance.getMetrics')).metrics.map(({ name, value }) => [name, value]),
  );
  await page.waitForFunction('window.__visible > 0', undefined, { timeout: 60_000 });
  const [shown, visible] = await page.evaluate<[number, number]>('[window.__shown, window.__visible]');
  const events = await stopTrace();
  if (detail) printTrace(events);
  await context.close();
  return [
    shown,
    visible,
    mainThreadCpu(events, 'qlab-shown'),
    metrics.ThreadTime! * 1000,
    metrics.ProcessTime! * 1000,
  ];
}

const results = files.map(() => ({
  shown: [] as number[],
  visible: [] as number[],
  cpu: [] as number[],
  thread: [] as number[],
  process: [] as number[],
}));
await visit(files[0]!, false); // warms the browser process (not counted)
for (let run = 0; run < runs; run++)
  for (const [i, file] of files.entries()) {
    const [shown, visible, cpu, thread, process] = await visit(file, false);
    results[i]!.thread.push(thread);
    results[i]!.process.push(process);
    results[i]!.shown.push(shown);
    results[i]!.visible.push(visible);
    results[i]!.cpu.push(cpu);
  }
const spread = (values: number[]) => {
  const sorted = [...values].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)]!;
  return `${median.toFixed(0)} ms (${sorted[0]!.toFixed(0)}–${sorted.at(-1)!.toFixed(0)})`;
};
for (const [i, file] of files.entries()) {
  console.log(
    /^https?:/.test(file)
      ? `${file} (served, warm)`
      : `${file}: ${(statSync(file).size / 1024).toFixed(0)} KiB`,
  );
  console.log(
    `  → derivation painted ${spread(results[i]!.shown)}, with fonts ${spread(results[i]!.visible)}`,
  );
  console.log(`  main thread CPU until painted ${spread(results[i]!.cpu)} (trace)`);
  console.log(`  main thread CPU until painted ${spread(results[i]!.thread)} (Performance.getMetrics)`);
  console.log(`  renderer process CPU, all threads ${spread(results[i]!.process)}`);
  if (process.env.TRACE) await visit(file, true);
}
await chromium.close();
