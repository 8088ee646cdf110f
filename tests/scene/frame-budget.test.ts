import { describe, expect, it } from 'vitest';
import {
  MAX_FPS,
  MIN_FRAME_INTERVAL_MS,
  RESOLUTION_STEPS,
  bufferRatio,
  createInputYield,
  createResolutionGovernor,
} from '../../src/scene/frame-budget';

/** Feeds `count` frames of `ms` each; returns how often the scale changed. */
function feed(governor: ReturnType<typeof createResolutionGovernor>, ms: number, count: number): number {
  let changes = 0;
  for (let i = 0; i < count; i++) if (governor.record(ms)) changes++;
  return changes;
}

describe('frame cap', () => {
  it('lets a 60 Hz display draw every second vsync, not every one', () => {
    const vsync = 1000 / 60;
    expect(vsync).toBeLessThan(MIN_FRAME_INTERVAL_MS);
    expect(2 * vsync).toBeGreaterThanOrEqual(MIN_FRAME_INTERVAL_MS);
    expect(MAX_FPS).toBe(30);
  });
});

describe('resolution governor', () => {
  it('keeps full resolution while frames come at the cap', () => {
    const g = createResolutionGovernor();
    expect(feed(g, 1000 / MAX_FPS, 200)).toBe(0);
    expect(g.step).toBe(RESOLUTION_STEPS[0]);
  });

  it('lowers the resolution one step per slow window of five frames, down to the last step', () => {
    const g = createResolutionGovernor();
    expect(feed(g, 80, 4)).toBe(0); // a window is not full yet
    expect(g.record(80)).toBe(true);
    expect(g.step).toBe(RESOLUTION_STEPS[1]);
    feed(g, 80, 100);
    expect(g.step).toBe(RESOLUTION_STEPS[RESOLUTION_STEPS.length - 1]);
    expect(feed(g, 80, 20)).toBe(0); // nothing lower to go to
  });

  it('judges the median, so one hiccup in a window of fast frames changes nothing', () => {
    const g = createResolutionGovernor();
    for (let round = 0; round < 20; round++) {
      expect(feed(g, 33, 4)).toBe(0);
      expect(g.record(150)).toBe(false);
    }
    expect(g.step).toBe(RESOLUTION_STEPS[0]);
  });

  it('drops at once after a single frame four times too slow (a stalled machine adapts in one frame)', () => {
    const g = createResolutionGovernor();
    expect(g.record(1000)).toBe(true);
    expect(g.step).toBe(RESOLUTION_STEPS[1]);
  });

  it('tries a higher resolution after eight fast windows, and waits twice as long after a failed try', () => {
    const g = createResolutionGovernor();
    feed(g, 80, 5);
    expect(g.step).toBe(RESOLUTION_STEPS[1]);
    expect(feed(g, 30, 7 * 5)).toBe(0);
    expect(feed(g, 30, 5)).toBe(1); // the eighth fast window
    expect(g.step).toBe(RESOLUTION_STEPS[0]);
    feed(g, 80, 5); // too slow at full resolution: back down, patience doubled
    expect(g.step).toBe(RESOLUTION_STEPS[1]);
    expect(feed(g, 30, 15 * 5)).toBe(0);
    expect(feed(g, 30, 5)).toBe(1);
    expect(g.step).toBe(RESOLUTION_STEPS[0]);
  });

  it('forgets a partial window on reset (a pause is not a slow frame)', () => {
    const g = createResolutionGovernor();
    feed(g, 80, 4);
    g.reset();
    expect(feed(g, 33, 5)).toBe(0);
    expect(g.step).toBe(RESOLUTION_STEPS[0]);
  });
});

describe('pixel budget', () => {
  const [full, , smallest] = RESOLUTION_STEPS;
  const last = RESOLUTION_STEPS[RESOLUTION_STEPS.length - 1]!;
  // the interpolation view's canvas on a laptop (1280 × 800) and on a projector (1920 × 1080)
  const laptop = [590, 478] as const;
  const projector = [1454, 872] as const;

  it('goes down by steps: each gives no more pixels than the one before, for any canvas', () => {
    for (const [w, h] of [laptop, projector, [320, 240]] as const)
      for (const dpr of [1, 2])
        for (let i = 1; i < RESOLUTION_STEPS.length; i++)
          expect(bufferRatio(dpr, w, h, RESOLUTION_STEPS[i]!)).toBeLessThanOrEqual(
            bufferRatio(dpr, w, h, RESOLUTION_STEPS[i - 1]!),
          );
  });

  it('scales by the device ratio while the buffer keeps to the budget', () => {
    expect(bufferRatio(1, ...projector, full!)).toBe(1);
    expect(bufferRatio(2, ...laptop, full!)).toBe(2);
    expect(bufferRatio(1, ...laptop, smallest!)).toBe(0.6);
    // 590 × 478 × 0.36 = 101 527 pixels: under the last budget, so a laptop stays at 0.6
    expect(bufferRatio(1, ...laptop, last)).toBe(0.6);
  });

  it('gives a larger canvas a lower ratio, so its buffer has at most the budget', () => {
    // 1454 × 872 = 1 267 888 CSS pixels; 140 000 of them: ratio √(140 000 / 1 267 888) = 0.3323
    const ratio = bufferRatio(1, ...projector, last);
    expect(ratio).toBeCloseTo(0.3323, 4);
    expect(projector[0] * ratio * (projector[1] * ratio)).toBeCloseTo(last.maxPixels, 0);
    // a retina laptop (device ratio 2, 406 000 pixels at 0.6) is capped as well, but keeps more
    // pixels per CSS pixel than a plain laptop at 0.6
    expect(bufferRatio(2, ...laptop, last)).toBeCloseTo(Math.sqrt(140_000 / (590 * 478)), 6);
    expect(bufferRatio(2, ...laptop, last)).toBeGreaterThan(0.6);
  });

  it("draws the projector's scene, 1.82 times as tall, with no fewer pixels per unit than a laptop at 0.6", () => {
    // the scene is fitted to the canvas' height (the camera's vertical field of view is fixed)
    const enlargement = projector[1] / laptop[1];
    expect(enlargement * bufferRatio(1, ...projector, last)).toBeGreaterThanOrEqual(0.6);
  });
});

describe('input yield', () => {
  const frame = 1000 / 30;

  it('skips the one frame after an input, then draws again', () => {
    const y = createInputYield();
    expect(y.skip(false, 0)).toBe(false);
    y.noteInput(10);
    expect(y.skip(false, frame)).toBe(true);
    expect(y.skip(false, 2 * frame)).toBe(false);
    expect(y.skip(false, 3 * frame)).toBe(false);
  });

  it('skips while input waits to be handled', () => {
    const y = createInputYield();
    expect(y.skip(true, 0)).toBe(true);
  });

  it('never skips two frames in a row, so held keys or fast typing do not stop an animation', () => {
    const y = createInputYield();
    const drawn = Array.from({ length: 10 }, (_, i) => {
      y.noteInput(i * frame - 1); // an input before every frame
      return !y.skip(true, i * frame);
    });
    expect(drawn).toEqual([false, true, false, true, false, true, false, true, false, true]);
  });

  it('forgets an input once a frame was drawn after it', () => {
    const y = createInputYield();
    y.noteInput(0);
    expect(y.skip(false, 5)).toBe(true);
    y.noteInput(10); // handled before the frame that draws
    expect(y.skip(false, frame)).toBe(false);
    expect(y.skip(false, 2 * frame)).toBe(false);
  });

  it('does not skip for an input that came while the scene was idle, long before this frame', () => {
    const y = createInputYield();
    y.noteInput(0); // a key typed elsewhere on the page; the scene drew nothing then
    expect(y.skip(false, 1000)).toBe(false);
  });
});
