// The bench's keystroke measurement, shared by browser-speed.ts, keystroke-compare.ts and
// trace-keystroke.ts: the script the page runs, and the figures read from it and from a trace.
import type { Page } from 'playwright-core';
import { startTrace, type TraceEvent } from './trace';
import { median } from './median';

/** One keystroke as measured in the page. */
export interface KeyTiming {
  /** Keystroke → its answer painted (ms). */
  readonly ms: number;
  /**
   * In which frame the answer was painted: 1 is the frame of the first vsync after the key, made
   * when its paint was done within one refresh interval of that vsync (as a free key's is: the
   * floor); 2 the next, … Read from the painting frame's timestamp (its vsync) and the interval, not
   * by counting rAF callbacks: a frame the browser could not begin while the page's thread was busy
   * is a frame the student waited for, but no callback.
   */
  readonly frames: number;
}

/**
 * Keystroke → painted, as a script for page.evaluate (a string: the page runs it as written, not
 * as tsx compiles it). For each expression the input event is dispatched; when the result shows
 * the new value (a mutation observer sees it at once, not at the next poll), the next animation
 * frame is awaited and a task queued from it, which runs once that frame was painted. The marks
 * `qlab-key-start` and `qlab-key-end` around each key let a trace read its CPU time.
 *
 * `floor`: the same chain on a probe put into the page, an input whose listener only writes the
 * value into its output's `data-components`: what the measurement gives for a key whose answer
 * costs nothing (the wait for the next frame and its paint), in the same page and under the same load.
 */
export const keystrokeScript = (expressions: readonly string[], floor = false) => `(async () => {
  let input = document.querySelector('[data-testid="expr-input"]');
  let result = document.querySelector('[data-testid="result"]');
  const probe = ${floor} ? document.createElement('div') : null;
  if (probe) {
    probe.style.cssText = 'position: fixed; left: 0; bottom: 0; z-index: 10; background: #fff';
    input = document.createElement('input');
    result = document.createElement('output');
    input.addEventListener('input', () => {
      result.dataset.components = input.value;
      result.textContent = input.value;
    });
    probe.append(input, result);
    document.body.append(probe);
  }
  const settle = () => new Promise((done) => requestAnimationFrame(() => setTimeout(done, 50)));
  // The refresh interval: the shortest step between the timestamps of a dozen frames (a frame
  // skipped on a loaded machine makes a step longer, never shorter).
  const stamps = await new Promise((done) => {
    const seen = [];
    const next = (at) => (seen.push(at) < 12 ? requestAnimationFrame(next) : done(seen));
    requestAnimationFrame(next);
  });
  const interval = Math.min(...stamps.slice(1).map((at, i) => at - stamps[i]));
  const out = [];
  for (const expr of ${JSON.stringify(expressions)}) {
    await settle();
    const painted = new Promise((done) => {
      const observer = new MutationObserver(() => {
        observer.disconnect();
        performance.mark('qlab-key-answer');
        requestAnimationFrame((at) => setTimeout(() => done({ end: performance.now(), at })));
      });
      observer.observe(result, { attributes: true, attributeFilter: ['data-components'] });
    });
    performance.mark('qlab-key-start');
    const start = performance.now();
    input.value = expr;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    const { end, at } = await painted;
    // The first vsync after the key, on the grid of the painting frame's timestamp; the answer
    // made the frame of that vsync when the paint was done within one interval of it.
    const first = at - interval * Math.floor((at - start) / interval);
    out.push({ ms: end - start, frames: Math.max(1, Math.ceil((end - first) / interval)) });
    performance.mark('qlab-key-end');
  }
  probe?.remove();
  return out;
})()`;

/**
 * The main thread's CPU time per keystroke: the difference of the thread clock between the marks
 * around each key. Unlike the wall time, it hardly changes when other work loads the machine.
 */
export function cpuPerKey(events: readonly TraceEvent[]): number[] {
  const clock = (name: string) => events.filter((e) => e.name === name).map((e) => e.tts ?? NaN);
  const ends = clock('qlab-key-end');
  return clock('qlab-key-start').map((start, i) => ((ends[i] ?? NaN) - start) / 1000);
}

/**
 * The CPU time of the frame that paints each key's answer: the first main frame after the answer
 * is in the page. The key's own task runs while the browser waits for that frame, so it is this
 * frame's work (animation callbacks, style, layout, paint, commit) that the latency adds.
 */
export function frameCpuPerKey(events: readonly TraceEvent[]): number[] {
  const answers = events.filter((e) => e.name === 'qlab-key-answer').map((e) => e.ts);
  const frames = events
    .filter((e) => e.args?.src_func === 'ScheduledActionSendBeginMainFrame')
    .sort((a, b) => a.ts - b.ts);
  return answers.map((at) => (frames.find((f) => f.ts > at)?.tdur ?? NaN) / 1000);
}

/** The medians of a run of keystrokes: wall time, frames, main-thread CPU, and the painting frame's CPU. */
export interface KeystrokeFigures {
  readonly ms: number;
  readonly frames: number;
  /** How many keys took more than one frame. */
  readonly late: number;
  readonly cpu: number;
  readonly frameCpu: number;
}

/** Types `expressions` into the page (or, `floor`, into the probe) with a trace of the main thread's CPU. */
export async function measureKeystrokes(
  page: Page,
  expressions: readonly string[],
  floor = false,
): Promise<KeystrokeFigures> {
  const stop = await startTrace<TraceEvent>(page, ['blink.user_timing', 'toplevel']);
  const keys = await page.evaluate<KeyTiming[]>(keystrokeScript(expressions, floor));
  const events = await stop();
  return {
    ms: median(keys.map((k) => k.ms)),
    frames: median(keys.map((k) => k.frames)),
    late: keys.filter((k) => k.frames > 1).length,
    cpu: median(cpuPerKey(events)),
    frameCpu: median(frameCpuPerKey(events)),
  };
}
