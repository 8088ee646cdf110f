/**
 * The one WebGL host every scene view shares: it owns the renderer and its canvas, follows the
 * container's size (ResizeObserver) and the device pixel ratio, draws only when asked
 * (`requestRender`) or while an animation step wants more frames, and survives a lost WebGL context
 * (three.js restores its own state on `webglcontextrestored`; we show a note meanwhile and draw again).
 */
import * as THREE from 'three';

/**
 * True when the browser gives a WebGL2 context. Checked before three.js creates its renderer,
 * because three logs an error to the console when it cannot get one. The probe context is released
 * at once (browsers cap the number of live contexts).
 */
export function webgl2Available(): boolean {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return true;
  } catch {
    return false;
  }
}

/** One animation step: gets the milliseconds since the last frame, returns whether to keep animating. */
export type AnimationStep = (deltaMs: number) => boolean;

export interface RendererHost {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  /** What it draws (exports render them once more at another size). */
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** Draws once on the next animation frame (several requests in one frame draw once). */
  requestRender(): void;
  /** Runs `step` before every frame until it returns false or another animation replaces it; null stops. */
  setAnimation(step: AnimationStep | null): void;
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

/**
 * Creates the renderer in `container` (which should be `position: relative` and sized by CSS).
 * Call only after {@link webgl2Available} returned true.
 */
export function createRendererHost(
  container: HTMLElement,
  scene: THREE.Scene,
  camera: THREE.PerspectiveCamera,
  options: HostOptions,
): RendererHost {
  // preserveDrawingBuffer: tests and the PNG export read the canvas' pixels after drawing.
  const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
  const canvas = renderer.domElement;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', options.label);
  canvas.style.width = '100%';
  canvas.style.height = '100%';
  container.append(canvas);

  const lostNote = document.createElement('p');
  lostNote.className = 'scene-lost';
  lostNote.setAttribute('role', 'status');
  lostNote.hidden = true;
  lostNote.textContent = options.lostMessage;
  container.append(lostNote);

  let frame = 0;
  let animation: AnimationStep | null = null;
  let lastTime: number | null = null;
  let lost = false;
  let disposed = false;

  const draw = (time: number) => {
    frame = 0;
    if (disposed || lost) return;
    if (animation) {
      const delta = lastTime === null ? 0 : time - lastTime;
      lastTime = time;
      if (!animation(delta)) {
        animation = null;
        lastTime = null;
      }
    }
    renderer.render(scene, camera);
    if (animation) frame = requestAnimationFrame(draw);
  };
  const requestRender = () => {
    if (!frame && !disposed) frame = requestAnimationFrame(draw);
  };

  const resize = () => {
    const { clientWidth: w, clientHeight: h } = container;
    if (w === 0 || h === 0) return;
    if (renderer.getPixelRatio() !== window.devicePixelRatio) renderer.setPixelRatio(window.devicePixelRatio);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    options.onResize?.(w, h);
    // Draw synchronously: a resized canvas is cleared, and waiting a frame would flash it blank.
    if (!lost) renderer.render(scene, camera);
  };
  const observer = new ResizeObserver(resize);
  observer.observe(container);
  // Moving the window to a screen with another pixel ratio does not resize the container.
  let dprQuery: MediaQueryList | null = null;
  const watchPixelRatio = () => {
    dprQuery?.removeEventListener('change', onPixelRatio);
    dprQuery = window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    dprQuery.addEventListener('change', onPixelRatio);
  };
  function onPixelRatio() {
    resize();
    watchPixelRatio();
  }
  watchPixelRatio();

  const onLost = (event: Event) => {
    event.preventDefault(); // without this the browser never restores the context
    lost = true;
    lostNote.hidden = false;
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
  };
  const onRestored = () => {
    lost = false;
    lostNote.hidden = true;
    lastTime = null;
    resize();
    requestRender();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  resize();
  requestRender();

  const host: RendererHost = {
    renderer,
    canvas,
    scene,
    camera,
    requestRender,
    setAnimation(step) {
      animation = step;
      lastTime = null;
      if (step) requestRender();
    },
    get contextLost() {
      return lost;
    },
    dispose() {
      disposed = true;
      if (frame) cancelAnimationFrame(frame);
      observer.disconnect();
      dprQuery?.removeEventListener('change', onPixelRatio);
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      renderer.dispose();
      // Give the context back now rather than at garbage collection (browsers allow only a few).
      renderer.forceContextLoss();
      canvas.remove();
      lostNote.remove();
      hosts.delete(container);
    },
  };
  hosts.set(container, host);
  return host;
}

const hosts = new WeakMap<HTMLElement, RendererHost>();

/** The host drawing into `container`, if any (the PNG export finds a view's picture this way). */
export function hostOf(container: HTMLElement): RendererHost | undefined {
  return hosts.get(container);
}
