/**
 * The one WebGL host every scene view shares: it owns the renderer and its canvas, follows the
 * container's size (ResizeObserver) and the device pixel ratio, draws only when asked
 * (`requestRender`) or while an animation step wants more frames (capped, and at a lower
 * resolution when frames are slow: see `frame-budget.ts`), and survives a lost WebGL context
 * (three.js restores its own state on `webglcontextrestored`; we show a note meanwhile and draw again).
 */
import * as THREE from 'three';
import { createFrameLoop, type AnimationStep } from './frame-loop';
import { WebglUnavailableError, probeGraphics } from './graphics-probe';
import { forgetHost, registerHost } from './host-registry';

export type { AnimationStep };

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
    const ratio = loop.pixelRatio(w, h);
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
