// Browser benchmark of the 3D views (part of `npm run bench`, after browser-speed.ts): each scene
// view opened under software WebGL (SwiftShader, the Chromium flags of tests/browser/chromium.ts)
// at 1280×800 and 1920×1080, measured while it plays: frames per second once the resolution
// governor has settled, the pixel ratio it settled at, a click on Pause → painted and a keypress in
// one of the view's fields → painted (both from Event Timing, as browser-speed.ts measures a click),
// then, paused, an arrow key on the view's slider → painted and a drag of one of its handles
// (ten mouse moves, until the canvas has caught up with them: input must not queue behind frames),
// and the CPU time a frame costs the GPU process (SwiftShader rasterizes there) and the page's
// renderer: on a loaded machine the frame rate is the machine's, the CPU time per frame stays the
// page's. Prints a table; asserts nothing.
//   npx tsx tests/perf/scene-speed.ts            build into the bench's folder, then measure
//   npx tsx tests/perf/scene-speed.ts --reuse    measure the build browser-speed.ts just made
//   npx tsx tests/perf/scene-speed.ts DIST_A DIST_B …   compare builds in interleaved rounds
// ROUNDS (default 1; 3 when comparing) runs per build, view and size; the median is printed, and
// the range when there are several. "< 16" ms: quicker than Event Timing reports; "—": not
// measured (a still view, or every run of a once-view ended before the click on Pause). ONLY=s3 (part of
// the view's URL) measures one view, WIDTH=1280 one of the sizes.
import { existsSync } from 'node:fs';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { build, preview } from 'vite';
import { launchChromium } from '../browser/chromium';
import { median } from './median';

/** The bench's build folder (see browser-speed.ts). */
const OUT_DIR = process.env.QLAB_BENCH_OUT ?? 'node_modules/.cache/qlab-bench-dist';
const SIZES = [
  [1280, 800],
  [1920, 1080],
] as const;
/** Frames per second are counted over this long, after the governor has settled. */
const COUNT_MS = 4000;
/** Longer than this for a frame, an answer or the governor: reported as given up. */
const CAP_MS = 30_000;

/**
 * A view under test. `loop`: it plays when opened and runs until paused; `once`: its Play button
 * runs the animation once (played until the pixel ratio stays the same over a whole run); `still`:
 * nothing animates, only the keypress is measured (each change draws one frame).
 */
interface ViewCase {
  readonly name: string;
  readonly query: string;
  readonly mode: 'loop' | 'once' | 'still';
  /** `data-testid` of a number field whose change redraws the scene. */
  readonly field: string;
  /** Two values typed into it by turns (each must be valid, so that the scene changes). */
  readonly values: readonly [string, string];
  /** `data-testid` of a range slider stepped with the arrow keys (none: not measured). */
  readonly slider?: string;
  /** A handle in the canvas' `data-handles` dragged ten steps (none: the view has no drag). */
  readonly drag?: { readonly canvas: string; readonly handle: string };
}

const VIEWS: readonly ViewCase[] = [
  {
    name: 'interpolation',
    query: 'view=interpolation',
    mode: 'loop',
    field: 'keyframe-alpha',
    values: ['5', '7'],
  },
  {
    name: 'rotation',
    query: 'view=rotation',
    mode: 'once',
    field: 'angle-number',
    values: ['50', '70'],
    slider: 'angle',
    drag: { canvas: '.rotation-scene canvas', handle: 'p' },
  },
  {
    name: 'S³',
    query: 'view=s3',
    mode: 'once',
    field: 'angle-number',
    values: ['50', '70'],
    slider: 'angle',
  },
  {
    name: 'gimbal',
    query: 'view=gimbal',
    mode: 'still',
    field: 'alpha-number',
    values: ['5', '7'],
    slider: 'alpha',
    drag: { canvas: '.gimbal-euler canvas', handle: 'gamma' },
  },
];

interface Figures {
  /** Frames drawn per second while playing (NaN: the view does not animate). */
  fps: number;
  /** The canvas' pixel ratio at the end (the device's times the governor's scale). */
  ratio: number;
  /** CPU ms per frame while playing: the GPU process's and the renderer's (NaN: still). */
  gpuCpu: number;
  rendererCpu: number;
  /** Click on Pause → painted, ms (NaN: nothing to pause). */
  click: number;
  /** Keypress in the field → painted, ms. */
  key: number;
  /** Arrow key on the slider → painted, ms, the longer of two (NaN: no slider). */
  slider: number;
  /** Ten mouse moves dragging a handle, until the canvas has caught up, ms (NaN: no drag). */
  drag: number;
}

/**
 * Installed before any page script: every Event Timing entry of an interaction (pointerdown,
 * pointerup, click, keydown, keyup …: input → the paint after its handlers). Entries under the
 * API's 16 ms threshold are not reported.
 */
const RECORD_EVENTS = `
  window.__events = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) if (entry.interactionId) window.__events.push(entry.duration);
  }).observe({ type: 'event', durationThreshold: 16, buffered: true });
`;

const CANVAS = '[data-testid="scene"] canvas';

/** Frames drawn so far and the pixel ratio, from the host's `data-frames` and `data-pixel-ratio`. */
async function canvasState(page: Page): Promise<{ frames: number; ratio: number }> {
  return page.evaluate(`(() => {
    const canvas = document.querySelector('${CANVAS}');
    return { frames: Number(canvas?.dataset.frames ?? 0), ratio: Number(canvas?.dataset.pixelRatio ?? 0) };
  })()`);
}

/** Waits until the canvas has drawn `count` frames in all. */
async function framesDrawn(page: Page, count: number): Promise<void> {
  await page.waitForFunction(
    `Number(document.querySelector('${CANVAS}')?.dataset.frames) >= ${count}`,
    undefined,
    {
      timeout: CAP_MS,
      polling: 50,
    },
  );
}

/** Waits until `more` frames have been drawn since now. */
async function framesLater(page: Page, more: number): Promise<void> {
  await framesDrawn(page, (await canvasState(page)).frames + more);
}

/**
 * The longest Event Timing entry of the input just given (0 when under the API's 16 ms), read once
 * the page has painted a frame after it and the observer has had its turn.
 */
async function interactionLatency(page: Page, give: () => Promise<void>): Promise<number> {
  await page.evaluate('window.__events.length = 0');
  await give();
  return page.evaluate(`new Promise((done) => {
    const painted = () => new Promise((next) => requestAnimationFrame(() => setTimeout(next)));
    painted().then(painted).then(() => setTimeout(() => done(Math.max(0, ...window.__events)), 100));
  })`);
}

const playText = (page: Page) => page.getByTestId('play').textContent();

/** A real click (mouse input) on the Play/Pause button → painted. */
async function clickPlay(page: Page): Promise<number> {
  const box = await page.getByTestId('play').boundingBox({ timeout: CAP_MS });
  if (!box) throw new Error('no Play button');
  return interactionLatency(page, () => page.mouse.click(box.x + box.width / 2, box.y + box.height / 2));
}

/** Selects the field's text (no input event) and types one of the view's values over it. */
async function keyLatency(page: Page, view: ViewCase, turn: number): Promise<number> {
  await page.evaluate(`document.querySelector('[data-testid="${view.field}"]').select()`);
  const text = view.values[turn % 2]!;
  return interactionLatency(page, () => page.keyboard.type(text));
}

/** The longer of two arrow keys on the view's slider (one up, one down) → painted. */
async function sliderLatency(page: Page, view: ViewCase): Promise<number> {
  if (!view.slider) return NaN;
  await page.getByTestId(view.slider).focus();
  const up = await interactionLatency(page, () => page.keyboard.press('ArrowRight'));
  return Math.max(up, await interactionLatency(page, () => page.keyboard.press('ArrowLeft')));
}

/**
 * A mouse drag of the view's handle (its screen position from the canvas' `data-handles`, as
 * tests/browser/drag.test.ts finds it) in ten moves, timed until the canvas has drawn since and
 * then three animation frames passed without a draw (the last three rAF intervals are in the
 * figure, the same for both builds): a move reaches the page only when its main thread is free,
 * so frames that block it make the drag lag behind the hand.
 */
async function dragLatency(page: Page, view: ViewCase): Promise<number> {
  if (!view.drag) return NaN;
  const selector = view.drag.canvas;
  await page.waitForSelector(`${selector}[data-handles]`, { timeout: CAP_MS });
  const at = await page.evaluate(`(() => {
    const canvas = document.querySelector('${selector}');
    const box = canvas.getBoundingClientRect();
    const handle = JSON.parse(canvas.dataset.handles)['${view.drag.handle}'];
    return { x: handle.x + box.left, y: handle.y + box.top };
  })()`);
  const { x, y } = at as { x: number; y: number };
  await page.mouse.move(x, y);
  await page.mouse.down();
  const { frames } = await canvasState(page);
  const started = Date.now();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + i * 4, y + i * 3);
  // caught up: it has drawn since the drag began, and three animation frames in a row drew nothing
  await page.waitForFunction(
    `(() => {
      const now = Number(document.querySelector('${selector}').dataset.frames);
      const still = now === window.__dragFrames ? (window.__dragStill ?? 0) + 1 : 0;
      [window.__dragFrames, window.__dragStill] = [now, still];
      return now > ${frames} && still >= 3;
    })()`,
    undefined,
    { timeout: CAP_MS, polling: 'raf' },
  );
  const elapsed = Date.now() - started;
  await page.mouse.up();
  return elapsed;
}

type Playing = Pick<Figures, 'fps' | 'ratio' | 'gpuCpu' | 'rendererCpu'>;

/** CPU seconds used so far by the GPU process and by the renderers (Chromium's SystemInfo). */
async function cpuSeconds(cdp: CDPSession): Promise<{ gpu: number; renderer: number }> {
  const { processInfo } = (await cdp.send('SystemInfo.getProcessInfo')) as {
    processInfo: { type: string; cpuTime: number }[];
  };
  const sum = (type: string) => processInfo.reduce((s, p) => s + (p.type === type ? p.cpuTime : 0), 0);
  return { gpu: sum('GPU'), renderer: sum('renderer') };
}

/** Frames per second and CPU per frame while `run` plays. */
async function playing(page: Page, cdp: CDPSession, run: () => Promise<void>): Promise<Playing> {
  const [first, cpu, started] = [await canvasState(page), await cpuSeconds(cdp), Date.now()];
  await run();
  const [last, cpuAfter, seconds] = [
    await canvasState(page),
    await cpuSeconds(cdp),
    (Date.now() - started) / 1000,
  ];
  const frames = last.frames - first.frames;
  return {
    fps: frames / seconds,
    ratio: last.ratio,
    gpuCpu: ((cpuAfter.gpu - cpu.gpu) * 1000) / frames,
    rendererCpu: ((cpuAfter.renderer - cpu.renderer) * 1000) / frames,
  };
}

/** Over COUNT_MS, once the pixel ratio has kept its value for 15 frames. */
async function settledLoop(page: Page, cdp: CDPSession): Promise<Playing> {
  for (let start = Date.now(); Date.now() - start < CAP_MS;) {
    const before = await canvasState(page);
    await framesLater(page, 15);
    if ((await canvasState(page)).ratio === before.ratio) break;
  }
  // counting frames over a stretch of time: the time is the point
  return playing(page, cdp, () => page.waitForTimeout(COUNT_MS));
}

/** Plays a once-view to its end. */
async function playRun(page: Page, cdp: CDPSession): Promise<Playing> {
  return playing(page, cdp, async () => {
    await page.getByTestId('play').click();
    await page.waitForFunction(
      `document.querySelector('[data-testid="play"]').textContent === 'Play'`,
      undefined,
      { timeout: CAP_MS, polling: 50 },
    );
  });
}

/** Runs until a whole run kept the pixel ratio it started with (at most four runs). */
async function settledRun(page: Page, cdp: CDPSession): Promise<Playing> {
  for (let tries = 1; ; tries++) {
    const before = (await canvasState(page)).ratio;
    const run = await playRun(page, cdp);
    if (run.ratio === before || tries === 4) return run;
  }
}

/** Starts a once-view if it is not playing, waits a frame, then gives the input. */
async function whilePlaying(page: Page, view: ViewCase, give: () => Promise<number>): Promise<number> {
  if ((await playText(page)) !== 'Pause') await page.getByTestId('play').click();
  await framesLater(page, 1);
  return give();
}

/**
 * A click on Pause while playing (again if a once-view's run ended just before the click); NaN
 * when that happened three times.
 */
async function pauseLatency(page: Page, view: ViewCase): Promise<number> {
  for (let tries = 0; tries < 3; tries++) {
    const click = await whilePlaying(page, view, () => clickPlay(page));
    if ((await playText(page)) === 'Play') return click;
  }
  return NaN; // the machine is so slow that every run ended before the click
}

async function measure(
  browser: Browser,
  cdp: CDPSession,
  base: string,
  view: ViewCase,
  [width, height]: readonly [number, number],
): Promise<Figures> {
  const context = await browser.newContext({ viewport: { width, height } });
  await context.addInitScript({ content: RECORD_EVENTS });
  const page = await context.newPage();
  try {
    await page.goto(`${base}?${view.query}&lang=en`);
    await framesDrawn(page, 1);
    if (view.mode === 'still') {
      const key = Math.max(await keyLatency(page, view, 0), await keyLatency(page, view, 1));
      const { ratio } = await canvasState(page);
      const [slider, drag] = [await sliderLatency(page, view), await dragLatency(page, view)];
      return { fps: NaN, ratio, gpuCpu: NaN, rendererCpu: NaN, click: NaN, key, slider, drag };
    }
    const played = view.mode === 'loop' ? await settledLoop(page, cdp) : await settledRun(page, cdp);
    // While it plays: a keypress (once-views are started again first), then a click on Pause.
    // (one frame in: a run lasts only two or three seconds, a frame may take one under SwiftShader)
    const key = await whilePlaying(page, view, () => keyLatency(page, view, 0));
    const click = await pauseLatency(page, view);
    const [slider, drag] = [await sliderLatency(page, view), await dragLatency(page, view)];
    return { ...played, click, key, slider, drag };
  } finally {
    await context.close();
  }
}

/** The median of the runs, and their range when there were several (NaN: not measured). */
function cell(values: number[], format: (value: number) => string): string {
  if (values.some(Number.isNaN)) return '—';
  const text = format(median(values));
  if (values.length < 2) return text;
  return `${text} (${format(Math.min(...values))}–${format(Math.max(...values))})`;
}

const ms = (value: number) => (value === 0 ? '< 16' : value.toFixed(0));

function row(runs: Figures[]): Record<string, string> {
  const all = (key: keyof Figures) => runs.map((r) => r[key]);
  return {
    'frames/s': cell(all('fps'), (v) => v.toFixed(1)),
    'pixel ratio': cell(all('ratio'), (v) => v.toFixed(2)),
    'CPU ms/frame GPU + page': cell(
      runs.map((r) => r.gpuCpu + r.rendererCpu),
      (v) => v.toFixed(1),
    ),
    'click Pause → painted, ms': cell(all('click'), ms),
    'keypress → painted, ms': cell(all('key'), ms),
    'slider step → painted, ms': cell(all('slider'), ms),
    'drag 10 moves → caught up, ms': cell(all('drag'), (v) => v.toFixed(0)),
  };
}

async function serve(outDir: string): Promise<{ base: string; close(): void }> {
  const server = await preview({
    logLevel: 'error',
    build: { outDir },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const base = server.resolvedUrls?.local[0];
  if (!base) throw new Error('vite preview did not report an address');
  return { base, close: () => server.httpServer.close() };
}

async function main(): Promise<void> {
  const args = process.argv.slice(2);
  const dirs = args.filter((a) => a !== '--reuse');
  if (dirs.length === 0) {
    if (!args.includes('--reuse') || !existsSync(OUT_DIR))
      await build({ logLevel: 'error', build: { outDir: OUT_DIR, emptyOutDir: true } });
    dirs.push(OUT_DIR);
  }
  const rounds = Number(process.env.ROUNDS ?? (dirs.length > 1 ? 3 : 1));
  const servers = await Promise.all(dirs.map(serve));
  const chromium = await launchChromium();
  const cdp = await chromium.browser.newBrowserCDPSession();
  const views = VIEWS.filter((view) => view.query.includes(process.env.ONLY ?? ''));
  const sizes = SIZES.filter(([width]) => String(width) === (process.env.WIDTH ?? String(width)));
  const cases = views.flatMap((view) => sizes.map((size) => ({ view, size })));
  const runs = dirs.map(() => cases.map((): Figures[] => []));
  try {
    for (let round = 0; round < rounds; round++)
      for (const [c, { view, size }] of cases.entries())
        for (const [d, server] of servers.entries())
          runs[d]![c]!.push(await measure(chromium.browser, cdp, server.base, view, size));
  } finally {
    await chromium.close();
    for (const server of servers) server.close();
  }
  for (const [d, dir] of dirs.entries()) {
    console.log(`\n3D views under SwiftShader (${dir}, median of ${rounds} run${rounds > 1 ? 's' : ''})`);
    console.table(
      Object.fromEntries(
        cases.map(({ view, size }, c) => [`${view.name} ${size[0]}×${size[1]}`, row(runs[d]![c]!)]),
      ),
    );
  }
}

await main();
