/**
 * How fast the scene views draw, decided from measured frame times rather than guessed from the
 * device: lecture-room PCs and VMs often have software WebGL (SwiftShader), where a frame at full
 * resolution can take longer than the eye tolerates. No DOM and no three.js here, so the policy is
 * tested in Node; `renderer-host.ts` applies it.
 */

/** At most this many frames per second: smooth enough for the views, half the work of 60. */
export const MAX_FPS = 30;
/** The shortest time between two drawn frames (a little less than 1/MAX_FPS: vsync jitter). */
export const MIN_FRAME_INTERVAL_MS = 1000 / MAX_FPS - 2;

/**
 * One step of the resolution: the canvas' pixel ratio is the device's times `scale`, and lower still
 * if the drawing buffer would have more than `maxPixels` pixels.
 */
export interface ResolutionStep {
  readonly scale: number;
  readonly maxPixels: number;
}

/**
 * The steps the governor goes down when frames are slow, full resolution first. Under SwiftShader a
 * frame's cost grows with its pixels (about 24 ms per million at 1920 × 1080, measured in the
 * interpolation view; 1454 × 872 CSS pixels there against 590 × 478 on a laptop), so a large canvas
 * needs a lower scale than a small one: after the scale reaches 0.6, two pixel budgets follow. Not
 * below 0.6 of a small canvas: at 0.5 the labels blur and the path's tick dots vanish. The last
 * budget is about what a laptop's canvas has at 0.6 (101 000 pixels), so a larger canvas, whose
 * scene is drawn larger, never has fewer pixels per label or dot than a laptop's at 0.6.
 */
export const RESOLUTION_STEPS: readonly ResolutionStep[] = [
  { scale: 1, maxPixels: Infinity },
  { scale: 0.75, maxPixels: Infinity },
  { scale: 0.6, maxPixels: Infinity },
  { scale: 0.6, maxPixels: 250_000 },
  { scale: 0.6, maxPixels: 140_000 },
];

/**
 * The pixel ratio of a `width` × `height` CSS-pixel canvas at `step` on a device of `deviceRatio`:
 * the device's times the step's scale, lowered so that the buffer keeps to the step's pixel budget.
 */
export function bufferRatio(
  deviceRatio: number,
  width: number,
  height: number,
  step: ResolutionStep,
): number {
  const scaled = deviceRatio * step.scale;
  const area = width * height;
  if (area * scaled * scaled <= step.maxPixels) return scaled;
  return Math.sqrt(step.maxPixels / area);
}

export interface ResolutionGovernorOptions {
  /** A frame interval above this is slow (default 1000/20: fewer than 20 frames per second). */
  readonly slowMs?: number;
  /** A frame interval below this leaves room for more pixels (default 1.2/MAX_FPS s, near the cap). */
  readonly fastMs?: number;
  /** Frames per decision: the median of this many intervals is judged (default 5). */
  readonly window?: number;
  /** Fast windows in a row before a higher resolution is tried (default 8, doubled after each failed try). */
  readonly patience?: number;
}

export interface ResolutionGovernor {
  /** The current entry of {@link RESOLUTION_STEPS}. */
  readonly step: ResolutionStep;
  /**
   * Records the interval between two frames drawn in a row (ms); returns true when `step` changed.
   * A single frame four times slower than `slowMs` lowers the scale at once.
   */
  record(intervalMs: number): boolean;
  /** Forgets the intervals gathered so far (after a pause: the next interval is not a frame's). */
  reset(): void;
}

/**
 * Lowers the resolution one step when the median frame interval of a window is slow, and tries one
 * step higher after `patience` fast windows in a row; a try that turns out slow doubles the
 * patience, so a machine at its limit does not flip between two resolutions.
 */
export function createResolutionGovernor(options: ResolutionGovernorOptions = {}): ResolutionGovernor {
  const slowMs = options.slowMs ?? 1000 / 20;
  const fastMs = options.fastMs ?? 1200 / MAX_FPS;
  const size = options.window ?? 5;
  let patience = options.patience ?? 8;
  let level = 0;
  let fastWindows = 0;
  let justRaised = false;
  const samples: number[] = [];

  const lower = (): boolean => {
    samples.length = 0;
    fastWindows = 0;
    if (level === RESOLUTION_STEPS.length - 1) return false;
    if (justRaised) patience *= 2;
    justRaised = false;
    level++;
    return true;
  };

  return {
    get step() {
      return RESOLUTION_STEPS[level]!;
    },
    record(intervalMs) {
      if (intervalMs > 4 * slowMs) return lower();
      samples.push(intervalMs);
      if (samples.length < size) return false;
      const median = [...samples].sort((a, b) => a - b)[size >> 1]!;
      samples.length = 0;
      if (median > slowMs) return lower();
      justRaised = false;
      if (median >= fastMs || level === 0) {
        fastWindows = 0;
        return false;
      }
      if (++fastWindows < patience) return false;
      fastWindows = 0;
      justRaised = true;
      level--;
      return true;
    },
    reset() {
      samples.length = 0;
    },
  };
}

/**
 * When an animation frame gives way to input. Under software WebGL the page's main thread waits
 * for each drawn frame to be rasterized (its pixels are read back for the compositor), so a frame
 * that draws right after a click or a key delays that input's paint by a whole frame. The host
 * skips drawing in the frame after a discrete input (noted by `noteInput`) or while input waits
 * (`pending`), so the page answers first and the scene follows a frame later; never two frames in a
 * row, so typing or holding a key does not stop an animation.
 */
export interface InputYield {
  /** A press, release or key reached the page at time `at` (ms, the frame clock's origin). */
  noteInput(at: number): void;
  /** Called when a frame is about to be drawn at `now`: true when it should be skipped. */
  skip(pending: boolean, now: number): boolean;
}

/**
 * An input older than this when a frame comes has had its paint already (the scene was idle, or a
 * frame was skipped for it): drawing now delays nothing.
 */
const INPUT_FRESH_MS = 1000 / MAX_FPS;

export function createInputYield(): InputYield {
  let inputAt = -Infinity;
  let skipped = false;
  return {
    noteInput(at) {
      inputAt = at;
    },
    skip(pending, now) {
      const skip = (now - inputAt <= INPUT_FRESH_MS || pending) && !skipped;
      inputAt = -Infinity;
      skipped = skip;
      return skip;
    },
  };
}
