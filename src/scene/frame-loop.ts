/**
 * The canvas' frame loop (used by `renderer-host.ts`): draws on demand and, while an animation
 * runs, once per frame at most {@link MAX_FPS} times a second. Four parts, one job each: the pacer
 * asks for frames (and waits after a heavy one), the animation runner steps the animation with the
 * time since its last step, the resolution follows the measured frame intervals (see
 * `frame-budget.ts`), and the input yield skips the frame after a click or a key, so that the page
 * paints its answer without waiting for a frame of the scene (under software WebGL the main thread
 * waits for every drawn frame to be rasterized).
 */
import * as THREE from 'three';
import {
  MIN_FRAME_INTERVAL_MS,
  bufferRatio,
  createInputYield,
  createResolutionGovernor,
} from './frame-budget';

/** One animation step: gets the milliseconds since the last frame, returns whether to keep animating. */
export type AnimationStep = (deltaMs: number) => boolean;

/** Discrete input: its answer should be painted before the scene's next frame (see `InputYield`). */
const DISCRETE_INPUT = ['pointerdown', 'pointerup', 'keydown', 'keyup'] as const;

/**
 * Text typed without a key (pasted, dictated, composed, put in by a script) is discrete input too.
 * Not a slider's `input`: while it is dragged the scene's own frame is its answer.
 */
const typedText = (event: Event) =>
  event.target instanceof HTMLTextAreaElement ||
  (event.target instanceof HTMLInputElement && event.target.type !== 'range');

/** Chromium's `navigator.scheduling.isInputPending` where there is one (it is not in the DOM types). */
function inputPending(): boolean {
  const scheduling = (navigator as { scheduling?: { isInputPending?: () => boolean } }).scheduling;
  return scheduling?.isInputPending?.() ?? false;
}

/** Calls `noteInput` on every discrete input of the page; returns the function that stops it. */
function watchInput(noteInput: () => void): () => void {
  const options = { capture: true, passive: true };
  const onText = (event: Event) => {
    if (typedText(event)) noteInput();
  };
  for (const type of DISCRETE_INPUT) window.addEventListener(type, noteInput, options);
  window.addEventListener('input', onText, options);
  return () => {
    for (const type of DISCRETE_INPUT) window.removeEventListener(type, noteInput, options);
    window.removeEventListener('input', onText, options);
  };
}

/**
 * Asks for animation frames, one at a time: `schedule` does nothing while a frame is asked for,
 * during a pause or once stopped. After a frame whose own work took longer than a frame interval,
 * `next` waits as long again before asking for the next one.
 */
function framePacer(tick: (time: number) => void) {
  let frame = 0;
  let pause = 0;
  let stopped = false;
  const schedule = () => {
    if (!frame && !pause && !stopped)
      frame = requestAnimationFrame((time) => {
        frame = 0;
        tick(time);
      });
  };
  const cancel = () => {
    cancelAnimationFrame(frame);
    clearTimeout(pause);
    frame = 0;
    pause = 0;
  };
  return {
    schedule,
    /** Forgets a frame asked for since the tick began (the frame just drawn serves it). */
    drop() {
      cancelAnimationFrame(frame);
      frame = 0;
    },
    next(workMs: number) {
      if (workMs < MIN_FRAME_INTERVAL_MS) return schedule();
      pause = window.setTimeout(() => {
        pause = 0;
        schedule();
      }, workMs);
    },
    stop() {
      stopped = true;
      cancel();
    },
    start() {
      stopped = false;
    },
  };
}

/** The animation being run and its clock; the first step after a start or a rewind gets 0 ms. */
function animationRunner() {
  let animation: AnimationStep | null = null;
  let lastStep: number | null = null;
  return {
    get running() {
      return animation !== null;
    },
    /** True when the last frame stepped it too: the interval since then is one frame's. */
    get stepping() {
      return lastStep !== null;
    },
    set(next: AnimationStep | null) {
      animation = next;
      lastStep = null;
    },
    rewind() {
      lastStep = null;
    },
    step(time: number) {
      const current = animation!;
      const delta = lastStep === null ? 0 : time - lastStep;
      lastStep = time;
      // the step may have replaced itself by another animation: that one runs on
      if (!current(delta) && animation === current) animation = null;
    },
  };
}

/**
 * The pixel ratio of a canvas of the given CSS size, lowered or raised by the resolution governor as
 * frame intervals are recorded (its steps cap the buffer's pixels, so the ratio depends on the size).
 */
function followFrameTimes(renderer: THREE.WebGLRenderer) {
  const governor = createResolutionGovernor();
  const size = new THREE.Vector2();
  const pixelRatio = (width: number, height: number) =>
    bufferRatio(Math.min(window.devicePixelRatio, 2), width, height, governor.step);
  return {
    pixelRatio,
    record(intervalMs: number) {
      if (!governor.record(intervalMs)) return;
      renderer.getSize(size);
      const ratio = pixelRatio(size.x, size.y);
      if (ratio !== renderer.getPixelRatio()) renderer.setPixelRatio(ratio);
    },
    reset: () => governor.reset(),
  };
}

/**
 * The loop of `renderer`'s canvas (see the file's comment). Stopping the animation draws nothing
 * more unless something changed. Counts its frames in `data-frames` on the canvas, shows the
 * current pixel ratio in `data-pixel-ratio`, and `data-settled` is "true" while no frame is to come
 * (nothing asked for, no animation running; tests read all three).
 */
export function createFrameLoop(renderer: THREE.WebGLRenderer, draw: () => void) {
  const canvas = renderer.domElement;
  const resolution = followFrameTimes(renderer);
  const animation = animationRunner();
  const yieldToInput = createInputYield();
  const stopWatchingInput = watchInput(() => yieldToInput.noteInput(performance.now()));
  const pacer = framePacer((time) => tick(time));
  /** Something changed since the last frame (not only the animation's next step is due). */
  let changed = false;
  let lastDraw = -Infinity;
  /** The last frame was skipped for input: the interval since the last draw is not a frame's. */
  let yielded = false;
  let drawn = 0;
  let settled = false;
  /** Notes in `data-settled` whether the loop is idle (written only when that changes). */
  const settle = (now: boolean) => {
    if (now !== settled) canvas.dataset.settled = String((settled = now));
  };

  const request = () => {
    changed = true;
    settle(false);
    pacer.schedule();
  };
  const tick = (time: number) => {
    if (!animation.running && !changed) return settle(true);
    if (time - lastDraw < MIN_FRAME_INTERVAL_MS) return pacer.schedule();
    if (yieldToInput.skip(inputPending(), time)) return void ((yielded = true), pacer.schedule());
    const started = performance.now();
    if (animation.running) {
      if (animation.stepping && !yielded) resolution.record(time - lastDraw);
      yielded = false;
      animation.step(time);
    }
    lastDraw = time;
    draw();
    // A request made by the step (scenes call requestRender when they change) is served by this
    // draw; dropping it keeps exactly one frame scheduled and lets the pacer's wait take effect.
    pacer.drop();
    changed = false;
    canvas.dataset.frames = String(++drawn);
    canvas.dataset.pixelRatio = String(renderer.getPixelRatio());
    if (!animation.running) {
      settle(true);
      return animation.rewind();
    }
    pacer.next(performance.now() - started);
  };
  return {
    request,
    pixelRatio: resolution.pixelRatio,
    setAnimation: (next: AnimationStep | null) => {
      animation.set(next);
      resolution.reset();
      if (next) {
        settle(false);
        pacer.schedule();
      }
    },
    /** Stops drawing until `resume` (while the WebGL context is lost). */
    stop: () => pacer.stop(),
    resume() {
      pacer.start();
      animation.rewind();
      request();
    },
    /** Stops drawing for good. */
    dispose() {
      pacer.stop();
      stopWatchingInput();
    },
  };
}
