/**
 * The one WebGL host every scene view shares: it owns the renderer and its canvas, follows the
 * container's size (ResizeObserver) and the device pixel ratio, draws only when asked
 * (`requestRender`) or while an animation step wants more frames (capped, and at a lower
 * resolution when frames are slow: see `frame-budget.ts`), and survives a lost WebGL context
 * (three.js restores its own state on `webglcontextrestored`; we show a note meanwhile and draw again).
 */
import * as THREE from 'three';
import { MIN_FRAME_INTERVAL_MS, createInputYield, createResolutionGovernor } from './frame-budget';
import { WebglUnavailableError, probeGraphics } from './graphics-probe';
import { forgetHost, registerHost } from './host-registry';

/** One animation step: gets the milliseconds since the last frame, returns whether to keep animating. */
export type AnimationStep = (deltaMs: number) => boolean;

export interface RendererHost {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  /** What it draws (exports render them once more at another size). */
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** Draws once on the next animation frame (several requests in one frame draw once). */
  readonly requestRender: () => void;
  /** Runs `step` before every frame until it returns false or another animation replaces it; null stops. */
  readonly setAnimation: (step: AnimationStep | null) => void;
  /** True between webglcontextlost and webglcontextrestored. */
  readonly contextLost: boolean;
  dispose(): void;
}

export interface HostOptions {
  /** Accessible name of the canvas (it is focusable: arrow keys orbit the camera). */
  readonly label: string;
  /** Shown over the scene while the WebGL context is lost. */
  readonly lostMessage: string;
  /** Called after a size change, before the frame is drawn. */
  readonly onResize?: (width: number, height: number) => void;
}

/** Discrete input: its answer should be painted before the scene's next frame (see `InputYield`). */
const DISCRETE_INPUT = ['pointerdown', 'pointerup', 'keydown', 'keyup'] as const;

/** Chromium's `navigator.scheduling.isInputPending` where there is one (it is not in the DOM types). */
function inputPending(): boolean {
  const scheduling = (navigator as { scheduling?: { isInputPending?: () => boolean } }).scheduling;
  return scheduling?.isInputPending?.() ?? false;
}

/** Calls `noteInput` on every discrete input of the page; returns the function that stops it. */
function watchInput(noteInput: () => void): () => void {
  const options = { capture: true, passive: true };
  for (const type of DISCRETE_INPUT) window.addEventListener(type, noteInput, options);
  return () => {
    for (const type of DISCRETE_INPUT) window.removeEventListener(type, noteInput, options);
  };
}

/**
 * The canvas' frame loop: draws on demand (`request`) and, while an animation runs, once per frame
 * at most {@link MAX_FPS} times a second. The pixel ratio follows the measured frame intervals (see
 * `frame-budget.ts`); the frame after a click or a key is skipped, so that the page paints its
 * answer without waiting for a frame of the scene (under software WebGL the main thread waits for
 * every drawn frame to be rasterized); and after a frame whose own work took longer than a frame
 * interval the loop waits as long again before asking for the next one. Stopping the animation
 * draws nothing more unless something changed. Counts its frames in `data-frames` on the canvas
 * and shows the current pixel ratio in `data-pixel-ratio` (tests read both).
 */
function createFrameLoop(renderer: THREE.WebGLRenderer, draw: () => void) {
  const canvas = renderer.domElement;
  const governor = createResolutionGovernor();
  const yieldToInput = createInputYield();
  const stopWatchingInput = watchInput(() => yieldToInput.noteInput(performance.now()));
  let frame = 0;
  let pause = 0;
  /** Something changed since the last frame (not only the animation's next step is due). */
  let changed = false;
  let animation: AnimationStep | null = null;
  let lastStep: number | null = null;
  let lastDraw = -Infinity;
  /** The last frame was skipped for input: the interval since the last draw is not a frame's. */
  let yielded = false;
  let drawn = 0;
  let stopped = false;

  const pixelRatio = () => Math.min(window.devicePixelRatio, 2) * governor.scale;
  const schedule = () => {
    if (!frame && !pause && !stopped) frame = requestAnimationFrame(tick);
  };
  const request = () => {
    changed = true;
    schedule();
  };
  const step = (time: number) => {
    const current = animation!;
    const delta = lastStep === null ? 0 : time - lastStep;
    if (lastStep !== null && !yielded && governor.record(time - lastDraw))
      renderer.setPixelRatio(pixelRatio());
    yielded = false;
    lastStep = time;
    if (!current(delta) && animation === current) animation = null;
  };
  const tick = (time: number) => {
    frame = 0;
    if (!animation && !changed) return;
    if (time - lastDraw < MIN_FRAME_INTERVAL_MS) return schedule();
    if (yieldToInput.skip(inputPending(), time)) return void ((yielded = true), schedule());
    const started = performance.now();
    if (animation) step(time);
    lastDraw = time;
    draw();
    // A request made by the step (scenes call requestRender when they change) is served by this
    // draw; dropping it keeps exactly one frame scheduled and lets the pause below take effect.
    cancelAnimationFrame(frame);
    frame = 0;
    changed = false;
    canvas.dataset.frames = String(++drawn);
    canvas.dataset.pixelRatio = String(renderer.getPixelRatio());
    if (!animation) return void (lastStep = null);
    const work = performance.now() - started;
    if (work < MIN_FRAME_INTERVAL_MS) return schedule();
    pause = window.setTimeout(() => {
      pause = 0;
      schedule();
    }, work);
  };
  const cancel = () => {
    cancelAnimationFrame(frame);
    clearTimeout(pause);
    frame = 0;
    pause = 0;
  };
  return {
    request,
    pixelRatio,
    setAnimation: (next: AnimationStep | null) => {
      animation = next;
      lastStep = null;
      governor.reset();
      if (next) schedule();
    },
    /** Stops drawing until `resume` (while the WebGL context is lost). */
    stop() {
      stopped = true;
      cancel();
    },
    resume() {
      stopped = false;
      lastStep = null;
      request();
    },
    /** Stops drawing for good. */
    dispose() {
      stopped = true;
      cancel();
      stopWatchingInput();
    },
  };
}

/** The note shown over the scene while the WebGL context is lost. */
function makeLostNote(container: HTMLElement, message: string): HTMLParagraphElement {
  const note = document.createElement('p');
  note.className = 'scene-lost';
  note.setAttribute('role', 'status');
  note.hidden = true;
  note.textContent = message;
  container.append(note);
  return note;
}

/**
 * Calls `onChange` when the container's size or the device pixel ratio changes (moving the window
 * to another screen does not resize the container). Returns the function that stops watching.
 */
function watchSize(container: HTMLElement, onChange: () => void): () => void {
  const observer = new ResizeObserver(onChange);
  observer.observe(container);
  let query: MediaQueryList | null = null;
  const watchPixelRatio = () => {
    query?.removeEventListener('change', onPixelRatio);
    query = window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    query.addEventListener('change', onPixelRatio);
  };
  function onPixelRatio() {
    onChange();
    watchPixelRatio();
  }
  watchPixelRatio();
  return () => {
    observer.disconnect();
    query?.removeEventListener('change', onPixelRatio);
  };
}

function createRenderer(antialias: boolean): THREE.WebGLRenderer {
  try {
    return new THREE.WebGLRenderer({ antialias, alpha: true, preserveDrawingBuffer: true });
  } catch (error) {
    throw new WebglUnavailableError(error);
  }
}

/**
 * Creates the renderer in `container` (which should be `position: relative` and sized by CSS).
 * Call only after {@link webgl2Available} returned true.
 * @throws WebglUnavailableError when the browser still refuses the context.
 */
export function createRendererHost(
  container: HTMLElement,
  scene: THREE.Scene,
  camera: THREE.PerspectiveCamera,
  options: HostOptions,
): RendererHost {
  // preserveDrawingBuffer: tests and the PNG export read the canvas' pixels after drawing.
  // Multisampling is what a software rasterizer spends most of a frame on (measured under
  // SwiftShader: 2–4 frames/s with it, 10–16 without), and it cannot be switched off later.
  const antialias = !probeGraphics().software;
  const renderer = createRenderer(antialias);
  const canvas = renderer.domElement;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', options.label);
  canvas.style.width = '100%';
  canvas.style.height = '100%';
  container.append(canvas);
  const lostNote = makeLostNote(container, options.lostMessage);

  let lost = false;
  const loop = createFrameLoop(renderer, () => renderer.render(scene, camera));
  const resize = () => {
    const { clientWidth: w, clientHeight: h } = container;
    if (w === 0 || h === 0) return;
    const ratio = loop.pixelRatio();
    if (renderer.getPixelRatio() !== ratio) renderer.setPixelRatio(ratio);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    options.onResize?.(w, h);
    // Draw synchronously: a resized canvas is cleared, and waiting a frame would flash it blank.
    if (!lost) renderer.render(scene, camera);
  };
  const stopWatching = watchSize(container, resize);

  const onLost = (event: Event) => {
    event.preventDefault(); // without this the browser never restores the context
    lost = true;
    lostNote.hidden = false;
    loop.stop();
  };
  const onRestored = () => {
    lost = false;
    lostNote.hidden = true;
    resize();
    loop.resume();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  resize();
  loop.request();

  const host: RendererHost = {
    renderer,
    canvas,
    scene,
    camera,
    requestRender: loop.request,
    setAnimation: loop.setAnimation,
    get contextLost() {
      return lost;
    },
    dispose() {
      loop.dispose();
      stopWatching();
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      renderer.dispose();
      // Give the context back now rather than at garbage collection (browsers allow only a few).
      renderer.forceContextLoss();
      canvas.remove();
      lostNote.remove();
      forgetHost(container);
    },
  };
  registerHost(container, host);
  return host;
}
