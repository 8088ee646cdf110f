// Keystroke → painted for several builds in one browser, measured in interleaved rounds so that a
// loaded machine slows every build alike (the ratios are what to read). Same method as the
// bench's keystroke figures (browser-speed.ts, keystroke-script.ts). Per build: the median over
// rounds of the wall time, the main thread's CPU per key, the CPU of the frame that paints the
// answer (what the latency adds to the wait for the next display refresh), the frames per key
// (1: painted in the first frame after the key) with how many keys took more, the range of the
// rounds' wall medians, and the floor: the same measurement of a key whose answer costs nothing,
// in the same page (what the wall time cannot go below).
// A diagnostic for speed work:
//   npx tsx tests/perf/keystroke-compare.ts DIST_A DIST_B …   (ROUNDS=5 by default; STILL=1)
import { preview } from 'vite';
import type { Browser } from 'playwright-core';
import { launchChromium } from '../browser/chromium';
import { measureKeystrokes, type KeystrokeFigures } from './keystroke-script';
import { median } from './median';

const ROTATION = (k: number) => `q = cos(30°) - 0,5k; p = 2j + ${k}k; q · p · q*`;
const PRODUCT = (k: number) => `(1 + j + ${k}k)(1 + i)`;
const KEYS = 20;
const ROUNDS = Number(process.env.ROUNDS ?? 5);
const dirs = process.argv.slice(2);

/** The lowest and highest of the rounds' medians (ms). */
const range = (values: number[]) => `${Math.min(...values).toFixed(1)}–${Math.max(...values).toFixed(1)}`;

/** A round's figures: the floor, and the two keystroke cases. */
type Round = Record<'floor' | 'rotation' | 'product', KeystrokeFigures>;

async function round(browser: Browser, base: string): Promise<Round> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  // STILL=1: no animated preview beside the result (its frames are the 3D view's cost, not the working's).
  if (process.env.STILL) await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto(`${base}?view=calc&lang=de&expr=${encodeURIComponent(ROTATION(6))}`);
  await page.waitForSelector('[data-testid="result"][data-components]');
  const keys = Array.from({ length: KEYS }, (_, i) => 7 + i);
  const floor = await measureKeystrokes(page, keys.map(ROTATION), true);
  const rotation = await measureKeystrokes(page, keys.map(ROTATION));
  const product = await measureKeystrokes(page, keys.map(PRODUCT));
  await context.close();
  return { floor, rotation, product };
}

const servers = await Promise.all(
  dirs.map((outDir) =>
    preview({ logLevel: 'error', build: { outDir }, preview: { port: 0, host: '127.0.0.1' } }),
  ),
);
const chromium = await launchChromium();
const rounds: Round[][] = dirs.map(() => []);
for (let r = 0; r < ROUNDS; r++) {
  for (const [i, server] of servers.entries())
    rounds[i]!.push(await round(chromium.browser, server.resolvedUrls!.local[0]!));
}
await chromium.close();
for (const server of servers) server.httpServer.close();

/** A figure of one case over a build's rounds (their median). */
const over = (i: number, kind: keyof Round, figure: keyof KeystrokeFigures) =>
  median(rounds[i]!.map((r) => r[kind][figure]));
const both = (i: number, figure: keyof KeystrokeFigures, digits = 1) =>
  `${over(i, 'rotation', figure).toFixed(digits)} / ${over(i, 'product', figure).toFixed(digits)}`;
console.log(
  `rotation / product, medians of ${ROUNDS} rounds of ${KEYS} keys; frames: 1 = painted in the first frame after the key`,
);
console.table(
  Object.fromEntries(
    dirs.map((dir, i) => [
      `${i} ${dir}`,
      {
        'rotation ms': over(i, 'rotation', 'ms').toFixed(1),
        'product ms': over(i, 'product', 'ms').toFixed(1),
        'rotation ÷ first': (over(i, 'rotation', 'ms') / over(0, 'rotation', 'ms')).toFixed(2),
        'product ÷ first': (over(i, 'product', 'ms') / over(0, 'product', 'ms')).toFixed(2),
        'rotation CPU ms': over(i, 'rotation', 'cpu').toFixed(1),
        'product CPU ms': over(i, 'product', 'cpu').toFixed(1),
        'CPU ÷ first': `${(over(i, 'rotation', 'cpu') / over(0, 'rotation', 'cpu')).toFixed(2)} / ${(over(i, 'product', 'cpu') / over(0, 'product', 'cpu')).toFixed(2)}`,
        'frame CPU ms': both(i, 'frameCpu'),
        range: `${range(rounds[i]!.map((r) => r.rotation.ms))} / ${range(rounds[i]!.map((r) => r.product.ms))}`,
        frames: both(i, 'frames', 0),
        'keys > 1 frame': `${both(i, 'late', 0)} of ${KEYS}`,
        'floor ms (CPU), frames': `${over(i, 'floor', 'ms').toFixed(1)} (${over(i, 'floor', 'cpu').toFixed(1)}), ${over(i, 'floor', 'frames')}`,
      },
    ]),
  ),
);
