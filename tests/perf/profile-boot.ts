// Where the first derivation's time goes: serves a build (the bench's by default), opens §3.3 with
// a warm cache RUNS times and prints the median navigation → derivation painted, the scripts and
// styles with their request/response times, and the long tasks (> 50 ms) before the paint.
// A diagnostic for boot work (`npx tsx tests/perf/profile-boot.ts [dist-dir,…] [runs]`); PROFILE=1
// adds the last run's JavaScript self time, TRACE=1 its main-thread tasks.
import { preview } from 'vite';
import { launchChromium } from '../browser/chromium';
import { cpuByKind, mainThreadCpu } from './boot-trace';
import { startTrace, type TraceEvent } from './trace';

/** One or more builds, comma-separated: their runs alternate, so that a busy machine hurts all alike. */
const dirs = (process.argv[2] ?? 'node_modules/.cache/qlab-bench-dist').split(',');
const runs = Number(process.argv[3] ?? 5);
const EXPR = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';

/** As in browser-speed.ts: the paint after the result appears; and the long tasks until then. */
const RECORD = `
  window.__long = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__long.push([Math.round(e.startTime), Math.round(e.duration)]);
  }).observe({ type: 'longtask', buffered: true });
  new MutationObserver(() => {
    if (window.__shown !== undefined || !document.querySelector('[data-testid="result"][data-components]')) return;
    window.__shown = -1;
    window.__inserted = performance.now();
    const painted = (then) => requestAnimationFrame(() => setTimeout(then));
    painted(() => {
      window.__shown = performance.now();
      performance.mark('qlab-shown');
      // KaTeX's fonts are font-display: block: the text is visible once they are in and painted.
      document.fonts.ready.then(() => painted(() => {
        window.__visible = performance.now();
        performance.mark('qlab-visible');
      }));
    });
  }).observe(document, { subtree: true, childList: true, attributes: true });
`;

interface Profile {
  nodes: { id: number; callFrame: { functionName: string; url: string; lineNumber: number } }[];
  samples?: number[];
  timeDeltas?: number[];
}

/** JavaScript self time by function (top 25) and by script. */
function printProfile(profile: Profile): void {
  const self = new Map<string, number>();
  const byScript = new Map<string, number>();
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  profile.samples!.forEach((id, i) => {
    const f = byId.get(id)!.callFrame;
    const script = f.url.split('/').pop() || f.functionName;
    const key = `${f.functionName || '(anon)'} ${script}:${f.lineNumber}`;
    const ms = (profile.timeDeltas![i] ?? 0) / 1000;
    self.set(key, (self.get(key) ?? 0) + ms);
    byScript.set(script, (byScript.get(script) ?? 0) + ms);
  });
  const top = (map: Map<string, number>, n: number) =>
    [...map.entries()]
      .sort((a, b) => b[1] - a[1])
      .slice(0, n)
      .forEach(([k, v]) => console.log(v.toFixed(1).padStart(7), k));
  // Who forces layout: the callers of the layout-reading getters.
  const parent = new Map<number, number>();
  for (const n of profile.nodes as (Profile['nodes'][number] & { children?: number[] })[])
    for (const c of n.children ?? []) parent.set(c, n.id);
  const callers = new Map<string, number>();
  profile.samples!.forEach((id, i) => {
    const name = byId.get(id)!.callFrame.functionName;
    if (!/scroll|client|offset|getComputedStyle|getBoundingClientRect/.test(name)) return;
    const chain: string[] = [name];
    for (let p = parent.get(id); p !== undefined && chain.length < 7; p = parent.get(p)) {
      const f = byId.get(p)!.callFrame;
      chain.push(`${f.functionName || '(anon)'}@${f.url.split('/').pop()}:${f.lineNumber}`);
    }
    const key = chain.join(' < ');
    callers.set(key, (callers.get(key) ?? 0) + (profile.timeDeltas![i] ?? 0) / 1000);
  });
  top(callers, 6);
  top(byScript, 15);
  top(self, 25);
}

const KINDS =
  /^(v8\.compileModule|v8\.evaluateModule|v8\.compile|FunctionCall|Layout|UpdateLayoutTree|Paint|ParseHTML|ParseAuthorStyleSheet|PrePaint|Layerize|RunMicrotasks|MajorGC|MinorGC)$/;

/** The main thread's work before the paint with the fonts by kind. */
function printTrace(events: TraceEvent[]): void {
  for (const [kind, ms] of cpuByKind(events, 'qlab-visible', KINDS, 20))
    console.log(ms.toFixed(1).padStart(7), kind);
}

const chromium = await launchChromium();
const servers = await Promise.all(
  dirs.map((dir) =>
    preview({ logLevel: 'error', build: { outDir: dir }, preview: { port: 0, host: '127.0.0.1' } }),
  ),
);

/**
 * Wall time to the paint, to the paint with KaTeX's fonts, and the main thread's CPU time until the
 * latter (robust on a busy machine).
 */
async function visit(base: string, detail: boolean): Promise<[number, number, number]> {
  const url = `${base}?view=calc&lang=de&expr=${encodeURIComponent(EXPR)}`;
  const context = await chromium.browser.newContext();
  await context.addInitScript({ content: RECORD });
  const page = await context.newPage();
  page.on('pageerror', (error) => console.log('page error', error.message));
  await page.goto(url);
  await page.waitForFunction('window.__visible > 0');
  const cdp = await context.newCDPSession(page);
  const profiling = detail && process.env.PROFILE;
  const stopTrace = await startTrace<TraceEvent>(
    page,
    process.env.TRACE
      ? ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8.execute', 'blink.user_timing']
      : ['devtools.timeline', 'toplevel', 'blink.user_timing'],
  );
  if (profiling) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
  }
  await page.goto(url);
  await page.waitForFunction('window.__visible > 0');
  const events = await stopTrace();
  if (detail && process.env.TRACE) printTrace(events);
  const cpu = mainThreadCpu(events, 'qlab-visible');
  if (profiling) printProfile((await cdp.send('Profiler.stop')).profile);
  const report = await page.evaluate<{
    shown: number;
    visible: number;
    inserted: number;
    long: number[][];
    nav: number[];
    resources: string[];
  }>(`({
    shown: window.__shown,
    visible: window.__visible,
    inserted: window.__inserted,
    long: window.__long.filter(([start]) => start < window.__shown + 2000),
    nav: (({ responseEnd, domInteractive, domContentLoadedEventEnd }) => [responseEnd, domInteractive, domContentLoadedEventEnd].map(Math.round))(performance.getEntriesByType('navigation')[0]),
    resources: performance.getEntriesByType('resource')
      .filter((e) => e.startTime < window.__shown)
      .map((e) => e.startTime.toFixed(0).padStart(5) + ' → ' + e.responseEnd.toFixed(0).padStart(5) + '  ' + new URL(e.name).pathname.split('/').pop()),
  })`);
  if (detail) {
    console.log(report.resources.join('\n'));
    console.log('navigation responseEnd, domInteractive, DOMContentLoaded:', report.nav.join(' '));
    console.log('long tasks [start, ms] until 2 s after the paint:', JSON.stringify(report.long));
    console.log(`inserted ${report.inserted.toFixed(0)} ms, painted ${report.shown.toFixed(0)} ms`);
  }
  await context.close();
  return [report.shown, report.visible, cpu];
}

const shown: number[][] = dirs.map(() => []);
const cpu: number[][] = dirs.map(() => []);
const visible: number[][] = dirs.map(() => []);
for (let run = 0; run < runs; run++) {
  for (const [i, server] of servers.entries()) {
    const last = run === runs - 1;
    if (last) console.log(`\n== ${dirs[i]}`);
    const [wall, seen, thread] = await visit(server.resolvedUrls!.local[0]!, last);
    shown[i]!.push(wall);
    visible[i]!.push(seen);
    cpu[i]!.push(thread);
  }
}
for (const [i, times] of shown.entries()) {
  times.sort((a, b) => a - b);
  console.log(
    `${dirs[i]}: navigation → painted, ms:`,
    times.map((t) => t.toFixed(0)).join(' '),
    'median',
    times[runs >> 1]!.toFixed(0),
  );
  const seen = visible[i]!.sort((a, b) => a - b);
  console.log(
    `${dirs[i]}: … and its fonts painted, ms:`,
    seen.map((t) => t.toFixed(0)).join(' '),
    'median',
    seen[runs >> 1]!.toFixed(0),
  );
  const threads = cpu[i]!.sort((a, b) => a - b);
  console.log(
    `${dirs[i]}: main-thread CPU until fonts painted, ms:`,
    threads.map((t) => t.toFixed(0)).join(' '),
    'median',
    threads[runs >> 1]!.toFixed(0),
  );
}
await chromium.close();
for (const server of servers) server.httpServer.close();
