// Keystroke → painted for several builds in one browser, measured in interleaved rounds so that a
// loaded machine slows every build alike (the ratios are what to read). Same method as the
// bench's keystroke figures (browser-speed.ts). Per build: the median over rounds of the wall time,
// the main thread's CPU per key, the CPU of the frame that paints the answer (what the latency
// adds to the wait for the next display refresh), and the range of the rounds' wall medians.
// A diagnostic for speed work:
//   npx tsx tests/perf/keystroke-compare.ts DIST_A DIST_B …   (ROUNDS=5 by default; STILL=1)
import { preview } from 'vite';
import type { Browser } from 'playwright-core';
import { launchChromium } from '../browser/chromium';
import { keystrokeScript } from './keystroke-script';

const ROTATION = (k: number) => `q = cos(30°) - 0,5k; p = 2j + ${k}k; q · p · q*`;
const PRODUCT = (k: number) => `(1 + j + ${k}k)(1 + i)`;
const KEYS = 20;
const ROUNDS = Number(process.env.ROUNDS ?? 5);
const dirs = process.argv.slice(2);

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
/** The lowest and highest of the rounds' medians (ms). */
const range = (values: number[]) => `${Math.min(...values).toFixed(1)}–${Math.max(...values).toFixed(1)}`;

/** An event in the trace: `ts` wall time, `tts` the thread's CPU time, `tdur` its CPU duration (µs). */
interface TraceEvent {
  name: string;
  ts: number;
  tts?: number;
  tdur?: number;
  args?: { src_func?: string };
}

/**
 * The main thread's CPU time per keystroke (median): the difference of the thread clock between
 * the marks around each key. Unlike the wall time, it hardly changes when other work loads the
 * machine.
 */
function cpuPerKey(events: TraceEvent[]): number {
  const clock = (name: string) => events.filter((e) => e.name === name).map((e) => e.tts ?? NaN);
  const ends = clock('qlab-key-end');
  return median(clock('qlab-key-start').map((start, i) => ((ends[i] ?? NaN) - start) / 1000));
}

/**
 * The CPU time of the frame that paints the key's answer (median): the first main frame after the
 * answer is in the page. The key's own task runs while the browser waits for that frame, so it is
 * this frame's work (animation callbacks, style, layout, paint, commit) that the latency adds.
 */
function frameCpuPerKey(events: TraceEvent[]): number {
  const answers = events.filter((e) => e.name === 'qlab-key-answer').map((e) => e.ts);
  const frames = events
    .filter((e) => e.args?.src_func === 'ScheduledActionSendBeginMainFrame')
    .sort((a, b) => a.ts - b.ts);
  return median(answers.map((at) => (frames.find((f) => f.ts > at)?.tdur ?? NaN) / 1000));
}

type Figures = {
  rotation: number;
  product: number;
  rotationCpu: number;
  productCpu: number;
  rotationFrame: number;
  productFrame: number;
};

async function round(browser: Browser, base: string): Promise<Figures> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  // STILL=1: no animated preview beside the result (its frames are the 3D view's cost, not the working's).
  if (process.env.STILL) await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto(`${base}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION(6))}`);
  await page.waitForSelector('[data-testid="result"][data-components]');
  const cdp = await context.newCDPSession(page);
  const keys = Array.from({ length: KEYS }, (_, i) => 7 + i);
  const measure = async (expressions: string[]) => {
    const events: TraceEvent[] = [];
    const collect = (e: { value: object[] }) => events.push(...(e.value as TraceEvent[]));
    cdp.on('Tracing.dataCollected', collect);
    const complete = new Promise((done) => cdp.once('Tracing.tracingComplete', done));
    await cdp.send('Tracing.start', {
      transferMode: 'ReportEvents',
      traceConfig: { includedCategories: ['blink.user_timing', 'toplevel'] },
    });
    const wall = median(await page.evaluate<number[]>(keystrokeScript(expressions)));
    await cdp.send('Tracing.end');
    await complete;
    cdp.off('Tracing.dataCollected', collect);
    return { wall, cpu: cpuPerKey(events), frame: frameCpuPerKey(events) };
  };
  const rotation = await measure(keys.map(ROTATION));
  const product = await measure(keys.map(PRODUCT));
  await context.close();
  return {
    rotation: rotation.wall,
    product: product.wall,
    rotationCpu: rotation.cpu,
    productCpu: product.cpu,
    rotationFrame: rotation.frame,
    productFrame: product.frame,
  };
}

const servers = await Promise.all(
  dirs.map((outDir) =>
    preview({ logLevel: 'error', build: { outDir }, preview: { port: 0, host: '127.0.0.1' } }),
  ),
);
const chromium = await launchChromium();
const figures = dirs.map(
  () =>
    ({ rotation: [], product: [], rotationCpu: [], productCpu: [], rotationFrame: [], productFrame: [] }) as {
      [K in keyof Figures]: number[];
    },
);
for (let r = 0; r < ROUNDS; r++) {
  for (const [i, server] of servers.entries()) {
    const one = await round(chromium.browser, server.resolvedUrls!.local[0]!);
    for (const key of Object.keys(one) as (keyof Figures)[]) figures[i]![key].push(one[key]);
  }
}
await chromium.close();
for (const server of servers) server.httpServer.close();
const first = figures[0]!;
console.table(
  Object.fromEntries(
    dirs.map((dir, i) => {
      const f = figures[i]!;
      return [
        `${i} ${dir}`,
        {
          'rotation ms': median(f.rotation).toFixed(1),
          'product ms': median(f.product).toFixed(1),
          'rotation ÷ first': (median(f.rotation) / median(first.rotation)).toFixed(2),
          'product ÷ first': (median(f.product) / median(first.product)).toFixed(2),
          'rotation CPU ms': median(f.rotationCpu).toFixed(1),
          'product CPU ms': median(f.productCpu).toFixed(1),
          'CPU ÷ first': `${(median(f.rotationCpu) / median(first.rotationCpu)).toFixed(2)} / ${(median(f.productCpu) / median(first.productCpu)).toFixed(2)}`,
          'frame CPU ms': `${median(f.rotationFrame).toFixed(1)} / ${median(f.productFrame).toFixed(1)}`,
          range: `${range(f.rotation)} / ${range(f.product)}`,
        },
      ];
    }),
  ),
);
