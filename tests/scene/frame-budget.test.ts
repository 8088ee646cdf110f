import { describe, expect, it } from 'vitest';
import {
  MAX_FPS,
  MIN_FRAME_INTERVAL_MS,
  RESOLUTION_SCALES,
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
    expect(g.scale).toBe(1);
  });

  it('lowers the resolution one step per slow window of five frames, down to the last step', () => {
    const g = createResolutionGovernor();
    expect(feed(g, 80, 4)).toBe(0); // a window is not full yet
    expect(g.record(80)).toBe(true);
    expect(g.scale).toBe(RESOLUTION_SCALES[1]);
    feed(g, 80, 100);
    expect(g.scale).toBe(RESOLUTION_SCALES[RESOLUTION_SCALES.length - 1]);
    expect(feed(g, 80, 20)).toBe(0); // nothing lower to go to
  });

  it('judges the median, so one hiccup in a window of fast frames changes nothing', () => {
    const g = createResolutionGovernor();
    for (let round = 0; round < 20; round++) {
      expect(feed(g, 33, 4)).toBe(0);
      expect(g.record(150)).toBe(false);
    }
    expect(g.scale).toBe(1);
  });

  it('drops at once after a single frame four times too slow (a stalled machine adapts in one frame)', () => {
    const g = createResolutionGovernor();
    expect(g.record(1000)).toBe(true);
    expect(g.scale).toBe(RESOLUTION_SCALES[1]);
  });

  it('tries a higher resolution after eight fast windows, and waits twice as long after a failed try', () => {
    const g = createResolutionGovernor();
    feed(g, 80, 5);
    expect(g.scale).toBe(RESOLUTION_SCALES[1]);
    expect(feed(g, 30, 7 * 5)).toBe(0);
    expect(feed(g, 30, 5)).toBe(1); // the eighth fast window
    expect(g.scale).toBe(1);
    feed(g, 80, 5); // too slow at full resolution: back down, patience doubled
    expect(g.scale).toBe(RESOLUTION_SCALES[1]);
    expect(feed(g, 30, 15 * 5)).toBe(0);
    expect(feed(g, 30, 5)).toBe(1);
    expect(g.scale).toBe(1);
  });

  it('forgets a partial window on reset (a pause is not a slow frame)', () => {
    const g = createResolutionGovernor();
    feed(g, 80, 4);
    g.reset();
    expect(feed(g, 33, 5)).toBe(0);
    expect(g.scale).toBe(1);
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
